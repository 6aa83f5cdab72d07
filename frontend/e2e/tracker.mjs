// The tracker's pages and controls in Debian's Chromium against `hddrl up --workers 0`
// (runs stay queued, so nothing trains): the Queue page from the header's count (priority,
// cancel), inline names, multi-select tagging, the tag, config and state filters in the
// address, the column chooser, the config diff, names and tags in Compare's table and
// legends (a protocol worker reports two iterations), "Launch like this" from a study, and a
// run's notes, resume, archive, restore and delete with the storage it frees. Screenshots go to test-artifacts/e2e-tracker/.
//
//   npm run e2e:tracker      (needs `npm run build` and /usr/bin/chromium)
import { rmSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { check, log, started } from "./report.mjs";
import { artifactsDir, prepare, startService, stopServer } from "./serve.mjs";

const ARTIFACTS = artifactsDir("e2e-tracker");
const TINY = { batch_size: 200, minibatch_size: 64, epochs: 1, n_envs: 2 };

async function main() {
  prepare(ARTIFACTS);
  const svc = await startService({ workers: 0, logFile: join(ARTIFACTS, "server.log") });
  const { base, token } = svc;
  const auth = { Authorization: `Bearer ${token}`, "Content-Type": "application/json" };
  const post = (path, body) => fetch(base + path, { method: "POST", headers: auth, body: body ? JSON.stringify(body) : undefined }).then((r) => r.json());
  let browser;
  let page;
  let failed = null;
  const shot = async (name) => {
    await page.screenshot({ path: join(ARTIFACTS, `${name}.png`), fullPage: true });
    log(`screenshot ${name}.png`);
  };
  try {
    const a = await post("/api/runs", { task: 1, arch: "cen", seed: 0, total_steps: 400, overrides: TINY });
    const b = await post("/api/runs", { task: 1, arch: "cen", seed: 1, total_steps: 400, overrides: { ...TINY, lr: 5e-5 } });
    const c = await post("/api/runs", { task: 1, arch: "dec", seed: 2, total_steps: 400, overrides: TINY });
    check([a, b, c].every((r) => Number.isInteger(r.id)), "three runs are queued");
    browser = await launch();
    page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const pageErrors = [];
    page.on("pageerror", (e) => pageErrors.push(String(e)));
    await page.goto(`${base}/runs#token=${encodeURIComponent(token)}`);
    const runs = page.getByTestId("runs-table");
    await runs.locator(`a[href="/runs/${c.id}"]`).waitFor();

    // 1. The header's count opens the Queue page: three queued jobs in claim order.
    await page.getByRole("link", { name: /0 running · 3 queued/ }).click();
    await page.waitForURL(/\/queue$/);
    const queue = page.getByTestId("queue-table");
    await queue.locator("tbody tr").nth(2).waitFor();
    const jobs = await fetch(`${base}/api/jobs`).then((r) => r.json());
    const jobOf = (run) => jobs.items.find((j) => j.run_id === run.id);
    check((await queue.getByTestId(`job-${jobOf(a).id}`).locator("td").first().textContent()) === "1", "the oldest run is next");
    await page.getByRole("button", { name: `Raise job ${jobOf(c).id}` }).click();
    await queue.getByTestId(`job-${jobOf(c).id}`).locator("td").first().filter({ hasText: /^1$/ }).waitFor();
    await shot("01-queue");
    await queue.getByTestId(`job-${jobOf(a).id}`).getByRole("button", { name: "Cancel" }).click();
    await page.getByRole("dialog", { name: `Cancel job #${jobOf(a).id}` }).getByRole("button", { name: "Cancel job" }).click();
    await queue.getByTestId(`job-${jobOf(a).id}`).waitFor({ state: "detached" });
    check((await fetch(`${base}/api/runs/${a.id}`).then((r) => r.json())).status === "cancelled", "the cancelled job's run is cancelled");

    // 2. Runs: an inline name, tags on a selection, the tag filter in the address.
    await page.getByRole("link", { name: "Runs", exact: true }).first().click();
    await runs.getByRole("button", { name: `Edit name of run ${b.id}` }).click();
    await runs.getByLabel(`name of run ${b.id}`).fill("low lr");
    await runs.getByLabel(`name of run ${b.id}`).press("Enter");
    await runs.getByText("low lr").waitFor();
    await runs.getByLabel(`Select run ${a.id}`).check();
    await runs.getByLabel(`Select run ${b.id}`).check();
    await page.getByRole("button", { name: "Tag…" }).click();
    await page.getByLabel("Tags to add").fill("sweep, t23");
    await page.getByRole("button", { name: "Apply" }).click();
    await page.getByText("Tags changed on 2 runs.").waitFor();
    // The config diff of the selection: only the learning rate differs.
    await page.getByRole("button", { name: "Config diff" }).click();
    const diff = page.getByTestId("config-diff");
    await diff.waitFor();
    const keys = await diff.locator("tbody th").allTextContents();
    check(keys.length === 1 && keys[0] === "ppo.lr", `the diff shows only ppo.lr (got ${keys.join(", ")})`);
    await shot("02-config-diff");
    await page.getByRole("dialog").getByRole("button", { name: "Close" }).click();
    await page.getByRole("button", { name: "Clear selection" }).click();
    await runs.getByRole("button", { name: "sweep", exact: true }).first().click();
    await page.waitForURL(/tag=sweep/);
    await runs.locator(`a[href="/runs/${c.id}"]`).waitFor({ state: "detached" });
    // The refetch shows skeleton rows first: wait for the tagged runs themselves.
    await runs.locator(`a[href="/runs/${a.id}"]`).waitFor();
    await runs.locator(`a[href="/runs/${b.id}"]`).waitFor();
    const tagged = await runs.locator("tbody tr").allTextContents();
    check(tagged.length === 2, `the tag filter keeps the two tagged runs (got ${tagged.join(" | ")})`);
    await shot("03-runs-tag-filter");
    // The config filter, in the address too.
    await page.getByLabel("Config filter").fill("lr < 1e-4");
    await page.getByLabel("Config filter").press("Enter");
    await page.waitForURL(/config=lr/);
    await runs.locator(`a[href="/runs/${a.id}"]`).waitFor({ state: "detached" });
    await runs.locator(`a[href="/runs/${b.id}"]`).waitFor();
    check((await runs.locator("tbody tr").count()) === 1, "lr < 1e-4 keeps run b");
    await page.reload();
    await runs.locator(`a[href="/runs/${b.id}"]`).waitFor();
    check((await runs.locator("tbody tr").count()) === 1, "the filters survive a reload");
    // The column chooser hides a column, and remembers it.
    await page.getByRole("button", { name: "Columns ▾" }).click();
    await page.getByRole("group", { name: "Columns" }).getByLabel("Seed").uncheck();
    check((await runs.locator("th", { hasText: /^Seed/ }).count()) === 0, "the Seed column is hidden");
    await page.reload();
    await runs.locator(`a[href="/runs/${b.id}"]`).waitFor();
    check((await runs.locator("th", { hasText: /^Seed/ }).count()) === 0, "the choice survives a reload");
    check((await runs.locator("th", { hasText: /^Tags/ }).count()) === 1, "the Tags column shows");
    await shot("04-runs-columns");

    // 3. Several states at once, in the address: cancelled, then queued as well.
    await page.goto(`${base}/runs`);
    await runs.locator(`a[href="/runs/${c.id}"]`).waitFor();
    await page.getByRole("button", { name: "Filter by status" }).click();
    await page.getByRole("group", { name: "Status" }).getByLabel("cancelled").check();
    await page.waitForURL(/status=cancelled/);
    await runs.locator(`a[href="/runs/${c.id}"]`).waitFor({ state: "detached" });
    await runs.locator(`a[href="/runs/${a.id}"]`).waitFor();
    check((await runs.locator("tbody tr").count()) === 1, "cancelled alone keeps run a");
    await page.getByRole("group", { name: "Status" }).getByLabel("queued").check();
    await page.waitForURL(/status=queued(%2C|,)cancelled/);
    await runs.locator(`a[href="/runs/${c.id}"]`).waitFor();
    await page.reload();
    await runs.locator(`a[href="/runs/${b.id}"]`).waitFor();
    await runs.locator(`a[href="/runs/${a.id}"]`).waitFor();
    check((await runs.locator("tbody tr").count()) === 3, "queued and cancelled keep the three runs, after a reload too");
    check((await page.getByRole("button", { name: "Filter by status" }).textContent())?.includes("queued, cancelled"), "the menu says which states");
    await shot("05-runs-states");

    // 4. Compare labels rows and curves with the runs' names and tags. A protocol worker
    // takes run c (raised to the front above) and reports two iterations of it.
    await fetch(`${base}/api/runs/${c.id}`, { method: "PATCH", headers: auth, body: JSON.stringify({ name: "dec try", tags: ["legend"] }) });
    const claimed = await post("/api/worker/claim", { worker: "e2e-protocol" });
    check(claimed.run?.id === c.id, `the protocol worker takes run c (got ${JSON.stringify(claimed).slice(0, 200)})`);
    const records = [200, 400].map((step) => ({ step, wall_time: step / 100, values: { "episode/success_ratio": step / 1000, "episode/return": step / 10 } }));
    const sent = await fetch(`${base}/api/worker/jobs/${claimed.job_id}/metrics`, { method: "POST", headers: auth, body: JSON.stringify({ lease: claimed.lease, records }) });
    check(sent.ok, `the metrics are taken (${sent.status})`);
    await page.goto(`${base}/compare?runs=${b.id},${c.id}`);
    const table = page.getByTestId("compare-table");
    await table.getByTestId("row-note").first().waitFor();
    const notesText = (await table.getByTestId("row-note").allTextContents()).join(" | ");
    check(notesText.includes("low lr") && notesText.includes("sweep") && notesText.includes("dec try"), `the table's rows name their runs and tags (got ${notesText})`);
    const legend = page.getByTestId("compare-chart-episode/success_ratio").locator(".chart-legend li");
    await legend.first().waitFor();
    const legendText = (await legend.allTextContents()).join(" | ");
    check(legendText.includes("dec try · #legend"), `the curve's legend names run c and its tag (got ${legendText})`);
    await shot("06-compare-names");

    // 5. Launch like this, from a study: the form prefilled with its settings, seeds after its own.
    const study = await post("/api/studies", { name: "e2e study", tasks: [1], archs: ["cen", "dec"], seeds: [3, 4], total_steps: 400,
      overrides: { ...TINY, lr: 5e-5, gamma: 0.98 } });
    check(Number.isInteger(study.id), `the study is made (${JSON.stringify(study).slice(0, 200)})`);
    await page.goto(`${base}/runs?study=${study.id}`);
    await page.getByRole("link", { name: "Launch like this…" }).click();
    await page.waitForURL(new RegExp(`/launch\\?study=${study.id}$`));
    await page.getByTestId("prefilled-study").waitFor();
    const form = page.getByTestId("launch-form");
    await form.locator("#f-first-seed[value='5']").waitFor();
    check(await form.locator("input[name=arch][value=cen]").isChecked() && await form.locator("input[name=arch][value=dec]").isChecked(), "both architectures are chosen");
    check(await form.locator("#f-seeds").inputValue() === "2", "as many seeds as the study has");
    check(await form.locator("#f-steps").inputValue() === "400", "the study's steps");
    check(Number(await form.locator("#f-lr").inputValue()) === 5e-5, "the study's learning rate");
    check(JSON.parse(await form.locator("#f-extra").inputValue()).gamma === 0.98, "the other overrides as JSON");
    check(await form.locator("#f-name").inputValue() === "e2e study (again)", "the study's name, again");
    await shot("07-launch-like-study");
    await page.getByTestId("launch-submit").click();
    await page.waitForURL(/\/runs\?study=\d+/);
    const again = Number(new URL(page.url()).searchParams.get("study"));
    check(again !== study.id, "a new study is launched");
    const spec = (await fetch(`${base}/api/studies/${again}`).then((r) => r.json())).spec;
    check(JSON.stringify(spec.archs) === JSON.stringify(["cen", "dec"]) && JSON.stringify(spec.seeds) === JSON.stringify([5, 6])
      && spec.total_steps === 400 && spec.overrides.gamma === 0.98 && spec.overrides.lr === 5e-5 && spec.overrides.n_envs === 2,
      `the new study has the old one's settings (got ${JSON.stringify(spec)})`);

    // 6. The cancelled run's page: notes, resume, archive, restore, delete.
    await page.goto(`${base}/runs/${a.id}`);
    const notes = page.getByTestId("run-notes");
    await notes.getByRole("button", { name: "Edit run notes" }).click();
    await notes.getByLabel("run notes").fill("first try:\nlr too high");
    await notes.getByRole("button", { name: "Save" }).click();
    await notes.getByText("lr too high").waitFor();
    await page.getByRole("button", { name: "Resume…" }).click();
    await page.getByRole("dialog").getByText("no checkpoint stored").waitFor();
    await page.getByRole("dialog").getByRole("button", { name: "Resume" }).click();
    await page.locator(".page-head .status-queued").waitFor();
    await post(`/api/runs/${a.id}/cancel`);
    await page.locator(".page-head .status-cancelled").waitFor();
    await page.getByRole("button", { name: "Archive" }).click();
    await notes.getByText("archived").waitFor();
    await page.getByRole("button", { name: "Restore" }).click();
    await page.getByRole("button", { name: "Archive" }).waitFor();
    await shot("08-run-notes");
    await page.getByRole("button", { name: "Delete…" }).click();
    const freed = page.getByTestId("bytes-freed");
    await freed.waitFor();
    check(/B$/.test((await freed.textContent()) ?? ""), `the dialog says what it frees (${await freed.textContent()})`);
    await shot("09-delete-dialog");
    await page.getByTestId("delete-dialog").getByRole("button", { name: "Delete" }).click();
    await page.waitForURL(/\/runs$/);
    check((await fetch(`${base}/api/runs/${a.id}`)).status === 404, "the run is gone");
    check(pageErrors.length === 0, `no uncaught errors in the page: ${pageErrors.join(" | ")}`);
  } catch (exc) {
    failed = exc;
    if (page) await page.screenshot({ path: join(ARTIFACTS, "failure.png"), fullPage: true }).catch(() => undefined);
  } finally {
    if (browser) await browser.close();
    await stopServer(svc.proc, log);
    rmSync(svc.data, { recursive: true, force: true });
  }
  const summary = { e2e: failed ? "failed" : "passed", seconds: Math.round((Date.now() - started) / 1000) };
  writeFileSync(join(ARTIFACTS, "summary.json"), JSON.stringify(summary, null, 2) + "\n");
  if (failed) {
    console.error(`e2e tracker FAILED: ${failed.stack ?? failed}`);
    process.exitCode = 1;
  }
  console.log(JSON.stringify(summary));
}

await main();
