// Browser test of the example study, and the README's Compare screenshot.
//
// `hddrl up` (no workers) on a fresh data directory: the empty Runs page offers "Load the
// example study"; a click asks for the token, loads it and opens Compare, which shows the
// two rows (Cen, Dec; 5 seeds each) and the reproduction card naming F1. The offer is gone
// once the study is loaded.
//
//   npm run e2e:example                      (needs `npm run build` and /usr/bin/chromium)
//   npm run e2e:example -- --screenshot ../docs/img/compare-example.png   (refresh the README's)
import { spawn } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { parseArgs } from "node:util";
import { launch } from "./browser.mjs";
import { check } from "./report.mjs";
import { artifactsDir, FRONTEND, freePort, HDDRL, prepare, ROOT, stopServer, waitHealthy } from "./serve.mjs";

const ARTIFACTS = artifactsDir("e2e-example");
const { values } = parseArgs({ options: { screenshot: { type: "string" } } });


prepare(ARTIFACTS);
check(existsSync(join(ROOT, "examples", "task1-cen-dec.tar")), "examples/task1-cen-dec.tar is missing");
const data = mkdtempSync(join(tmpdir(), "hddrl-example-"));
const port = await freePort();
const base = `http://127.0.0.1:${port}`;
const logFd = openSync(join(ARTIFACTS, "server.log"), "w");
const proc = spawn(HDDRL, ["up", "--host", "127.0.0.1", "--port", String(port), "--data-dir", data, "--workers", "0"], {
  cwd: ROOT, detached: true, stdio: ["ignore", logFd, logFd],
  env: { ...process.env, HDDRL_DASHBOARD_DIR: join(FRONTEND, "dist") },
});
let browser;
let page;
try {
  await waitHealthy(base, proc);
  const token = readFileSync(join(data, "token"), "utf8").trim();
  browser = await launch();
  page = browser.context.pages()[0] ?? (await browser.context.newPage());
  await page.setViewportSize({ width: 1440, height: 1000 });
  await page.goto(base + "/runs");
  await page.getByRole("heading", { name: "No runs yet" }).waitFor();
  const offer = page.getByRole("button", { name: "Load the example study" });
  await offer.waitFor();
  await offer.click();
  await page.getByRole("dialog", { name: "API token" }).waitFor();
  await page.locator("#token-input").fill(token);
  await page.getByRole("button", { name: "Save token" }).click();
  await page.waitForURL(/\/compare\?task=1/, { timeout: 120_000 });
  await page.waitForFunction(() => document.documentElement?.dataset.compareReady, null, { timeout: 60_000 });
  // Rows of architectures with runs (the others show dashes).
  const all = await page.locator("[data-testid=compare-table] tbody tr.ours-row").allTextContents();
  const rows = all.filter((r) => !r.includes("–––"));
  check(rows.length === 2, `Compare shows two rows with runs (got ${rows.length}: ${all.join(" | ")})`);
  check(rows.some((r) => r.startsWith("Cen")) && rows.some((r) => r.startsWith("Dec")), `the rows are Cen and Dec (${rows.join(" | ")})`);
  const body = (await page.locator("body").textContent()) ?? "";
  check(body.includes("F1"), "the reproduction card names F1");
  await page.waitForTimeout(500);
  await page.screenshot({ path: join(ARTIFACTS, "compare.png"), fullPage: false });
  if (values.screenshot) {
    mkdirSync(dirname(resolve(values.screenshot)), { recursive: true });
    await page.screenshot({ path: values.screenshot, fullPage: false });
  }
  // Loaded: the Runs page lists the ten runs and offers the example no more.
  await page.goto(base + "/runs");
  await page.locator("[data-testid=runs-table] tbody tr").nth(9).waitFor();
  check(await page.getByTestId("example-offer").count() === 0, "the offer is gone once loaded");
  console.log(JSON.stringify({ ok: true, rows: rows.length, screenshot: values.screenshot ?? null }));
} catch (exc) {
  if (page) await page.screenshot({ path: join(ARTIFACTS, "failure.png"), fullPage: true }).catch(() => undefined);
  throw exc;
} finally {
  if (browser) await browser.close();
  await stopServer(proc);
  if (!process.env.HDDRL_E2E_KEEP) rmSync(data, { recursive: true, force: true });
}
