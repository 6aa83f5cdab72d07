// `hddrl up` for the browser tests: a free port, a fresh data directory, stopped with its
// whole process group.
import { spawn } from "node:child_process";
import { mkdtempSync, openSync, readFileSync } from "node:fs";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

export const FRONTEND = resolve(dirname(fileURLToPath(import.meta.url)), "..");
export const ROOT = resolve(FRONTEND, "..");
export const HDDRL = process.env.HDDRL_BIN ?? join(ROOT, ".venv", "bin", "hddrl");

export function freePort() {
  return new Promise((res, rej) => {
    const srv = createServer();
    srv.once("error", rej);
    srv.listen(0, "127.0.0.1", () => {
      const { port } = srv.address();
      srv.close(() => res(port));
    });
  });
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

/** `hddrl up` with `workers` local workers; resolves once healthy. */
export async function startService({ workers, logFile }) {
  const data = mkdtempSync(join(tmpdir(), "hddrl-e2e-"));
  const port = await freePort();
  const base = `http://127.0.0.1:${port}`;
  const logFd = openSync(logFile, "w");
  const proc = spawn(HDDRL, ["up", "--host", "127.0.0.1", "--port", String(port), "--data-dir", data, "--workers", String(workers)], {
    cwd: ROOT, detached: true, stdio: ["ignore", logFd, logFd],
    env: { ...process.env, HDDRL_DASHBOARD_DIR: join(FRONTEND, "dist"), HDDRL_WORK_DIR: join(data, "work") },
  });
  await waitHealthy(base, proc);
  const token = readFileSync(join(data, "token"), "utf8").trim();
  return { proc, base, data, token };
}
