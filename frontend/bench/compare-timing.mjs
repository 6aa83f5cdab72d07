// Time the Compare page in Chromium: navigation start -> table and charts drawn (the page
// sets a "compare-ready" performance mark). The first load is cold (empty cache), the
// others warm. Prints one JSON line. Used by bench/dashboard.py.
//   node bench/compare-timing.mjs --url http://127.0.0.1:8000 [--path /compare?task=1] [--repeats 5]
import { parseArgs } from "node:util";
import { launch } from "../e2e/browser.mjs";

const { values } = parseArgs({
  options: { url: { type: "string" }, path: { type: "string", default: "/compare?task=1" }, repeats: { type: "string", default: "5" } },
});
if (!values.url) throw new Error("--url is required");

const { context, close } = await launch();
const loads = [];
let version = "chromium";
try {
  const page = context.pages()[0] ?? (await context.newPage());
  version = `chromium ${page.context().browser()?.version() ?? ""}`.trim();
  for (let i = 0; i <= Number(values.repeats); i++) {
    await page.goto("about:blank");
    await page.goto(values.url + values.path, { waitUntil: "commit" });
    await page.waitForFunction(() => document.documentElement?.dataset.compareReady, null, { timeout: 60_000, polling: 50 });
    const r = await page.evaluate(() => {
      const ready = performance.getEntriesByName("compare-ready").at(-1)?.startTime ?? NaN;
      const api = performance.getEntriesByType("resource").filter((e) => e.name.includes("/api/compare")).at(-1);
      return {
        ready_ms: ready,
        api_ms: api ? api.responseEnd - api.startTime : NaN,
        render_ms: api ? ready - api.responseEnd : NaN,
        rows: document.querySelectorAll("[data-testid=compare-table] tbody tr.ours-row").length,
        charts: document.querySelectorAll("[data-testid=compare-charts] canvas").length,
      };
    });
    loads.push(r);
  }
} finally {
  await close();
}
if (!loads.every((l) => l.rows > 0 && l.charts > 0)) throw new Error(`the page did not show its data: ${JSON.stringify(loads)}`);
console.log(JSON.stringify({ browser: version, loads }));
