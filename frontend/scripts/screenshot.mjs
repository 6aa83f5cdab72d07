// A screenshot of one dashboard page in Debian's Chromium, for the README: waits until the
// page says it is drawn (Compare sets data-compare-ready; other pages: the main heading).
//   node scripts/screenshot.mjs --url http://127.0.0.1:8000 --path "/compare?task=1" --out ../docs/img/compare.png
//   [--width 1440] [--height 900] [--full]
// Reads only: it relies on the service's open local reads (no token), so run it on the
// service's machine.
import { parseArgs } from "node:util";
import { mkdirSync } from "node:fs";
import { dirname } from "node:path";
import { launch } from "../e2e/browser.mjs";

const { values } = parseArgs({
  options: {
    url: { type: "string" },
    path: { type: "string", default: "/compare?task=1" },
    out: { type: "string" },
    width: { type: "string", default: "1440" },
    height: { type: "string", default: "900" },
    full: { type: "boolean", default: false },
  },
});
if (!values.url) throw new Error("--url is required");
if (!values.out) throw new Error("--out is required");
const width = Number(values.width), height = Number(values.height);
if (!(width >= 320 && width <= 4096)) throw new Error(`--width: ${values.width} is not 320-4096`);
if (!(height >= 240 && height <= 4096)) throw new Error(`--height: ${values.height} is not 240-4096`);

const { context, close } = await launch();
try {
  const page = context.pages()[0] ?? (await context.newPage());
  await page.setViewportSize({ width, height });
  await page.goto(values.url + values.path, { waitUntil: "networkidle" });
  if (values.path.startsWith("/compare")) {
    await page.waitForFunction(() => document.documentElement?.dataset.compareReady, null, { timeout: 60_000 });
  } else {
    await page.locator("h1, h2").first().waitFor({ timeout: 60_000 });
  }
  await page.waitForTimeout(500); // charts settle after their first frame
  mkdirSync(dirname(values.out), { recursive: true });
  await page.screenshot({ path: values.out, fullPage: values.full });
  console.log(JSON.stringify({ out: values.out, width, height, path: values.path }));
} finally {
  await close();
}
