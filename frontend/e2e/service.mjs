// `hddrl up` for the browser tests: a free port, waiting for health, stopping the whole
// process group (the service and its workers).
import { createServer } from "node:net";

function listenOn(port) {
  return new Promise((res) => {
    const srv = createServer();
    srv.once("error", () => res(null));
    srv.listen(port, "127.0.0.1", () => {
      const got = srv.address().port;
      srv.close(() => res(got));
    });
  });
}

/** A free port whose next one is free too: `hddrl up` serves the viewer on port + 1. */
export async function freePort() {
  for (let i = 0; i < 50; i++) {
    const port = await listenOn(0);
    if (port !== null && port < 65535 && (await listenOn(port + 1)) !== null) return port;
  }
  throw new Error("no free pair of ports (the API's and the viewer's)");
}

export async function waitHealthy(base, proc, timeoutMs = 120_000) {
  const deadline = Date.now() + timeoutMs;
  while (Date.now() < deadline) {
    if (proc.exitCode !== null) throw new Error(`hddrl up exited with ${proc.exitCode} (see server.log)`);
    try {
      const r = await fetch(`${base}/api/health`);
      if (r.ok) return;
    } catch {
      /* not up yet */
    }
    await new Promise((r) => setTimeout(r, 300));
  }
  throw new Error("hddrl up did not answer /api/health in time");
}

export async function stopServer(proc, log = console.log) {
  if (proc.exitCode !== null) return;
  const exited = new Promise((r) => proc.once("exit", r));
  try {
    process.kill(-proc.pid, "SIGTERM"); // the whole group: up and its workers
  } catch {
    proc.kill("SIGTERM");
  }
  const timer = new Promise((r) => setTimeout(() => r("timeout"), 30_000));
  if ((await Promise.race([exited, timer])) === "timeout") {
    log("hddrl up did not stop in 30 s; killing it");
    try {
      process.kill(-proc.pid, "SIGKILL");
    } catch {
      proc.kill("SIGKILL");
    }
    await exited;
  }
}
