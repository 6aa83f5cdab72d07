// `hddrl up` for the browser tests: a free port, a fresh data directory, stopped with its
// whole process group.
import { spawn } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { CHROMIUM } from "./browser.mjs";
import { check } from "./report.mjs";
import { freePort, stopServer, waitHealthy } from "./service.mjs";

export { freePort, stopServer, waitHealthy };

export const FRONTEND = resolve(dirname(fileURLToPath(import.meta.url)), "..");
export const ROOT = resolve(FRONTEND, "..");
export const HDDRL = process.env.HDDRL_BIN ?? join(ROOT, ".venv", "bin", "hddrl");

/** Where a browser test keeps its screenshots and logs: test-artifacts/<name>/. */
export function artifactsDir(name) {
  return resolve(ROOT, "test-artifacts", name);
}

/** Check what every browser test needs (Chromium, the built dashboard, hddrl) and empty its
 * artifacts directory. */
export function prepare(artifacts) {
  check(existsSync(CHROMIUM), `${CHROMIUM} is missing (apt-get install chromium)`);
  check(existsSync(join(FRONTEND, "dist", "index.html")), "frontend/dist is missing: run `npm run build` first");
  check(existsSync(HDDRL), `${HDDRL} is missing (set up the Python environment first)`);
  rmSync(artifacts, { recursive: true, force: true });
  mkdirSync(artifacts, { recursive: true });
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
