// Screenshots of dashboard pages, for looking at a change: node scripts/shot.mjs BASE OUT_DIR PATH...
import { mkdirSync } from "node:fs";
import { launch } from "../e2e/browser.mjs";

const [base, out, ...paths] = process.argv.slice(2);
if (!base || !out || paths.length === 0) throw new Error("usage: node scripts/shot.mjs BASE OUT_DIR PATH...");
mkdirSync(out, { recursive: true });
const { context, close } = await launch();
try {
  const page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  for (const [i, p] of paths.entries()) {
    await page.goto(base + p, { waitUntil: "networkidle" }).catch(() => undefined);
    await page.waitForTimeout(1200);
    const file = `${out}/${String(i).padStart(2, "0")}-${p.replace(/[^\w]+/g, "_").slice(0, 60)}.png`;
    await page.screenshot({ path: file, fullPage: true });
    console.log(file);
  }
  if (errors.length) console.log("page errors:\n" + errors.join("\n"));
} finally {
  await close();
}
