// Headless Chromium on the viewer, driven line by line by tests/backend/test_viewer.py.
//   node viewer_browser.mjs URL...   opens each URL in a browser context of its own (two
// people, two windows: none is a throttled background tab), waits for each page's 3D
// canvas, then reads JSON commands from stdin, one per line, answering one JSON line each:
//   {"click": [page, "button name"]}   {"shot": [page, "file.png"]}   {"quit": true}
import { createRequire } from "node:module";
import { createInterface } from "node:readline";

// playwright-core comes with the dashboard's dependencies (Debian's Chromium, no download).
const require = createRequire(new URL("../../frontend/package.json", import.meta.url));
const { chromium } = require("playwright-core");

const say = (obj) => process.stdout.write(JSON.stringify(obj) + "\n");
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage"],
});
const errors = [];
try {
  const pages = [];
  for (const url of process.argv.slice(2)) {
    const context = await browser.newContext({ viewport: { width: 640, height: 400 } });
    const page = await context.newPage();
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto(url);
    pages.push(page);
  }
  const canvases = [];
  for (const page of pages) {
    const canvas = page.locator("canvas").first();
    await canvas.waitFor({ state: "visible", timeout: 60_000 });
    canvases.push(await canvas.boundingBox({ timeout: 60_000 }));
  }
  say({ ready: true, version: browser.version(), canvases, errors });
  for await (const line of createInterface({ input: process.stdin })) {
    const cmd = JSON.parse(line);
    if (cmd.quit) break;
    if (cmd.click) {
      const [i, name] = cmd.click;
      await pages[i].getByRole("button", { name, exact: true }).click({ timeout: 30_000 });
    }
    if (cmd.shot) await pages[cmd.shot[0]].screenshot({ path: cmd.shot[1] });
    say({ ok: true, errors });
  }
} catch (e) {
  say({ error: String(e), errors });
  process.exitCode = 1;
} finally {
  await browser.close().catch(() => undefined);
  process.exit(); // stdin would keep the process alive
}
