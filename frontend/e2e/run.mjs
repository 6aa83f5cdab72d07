// End-to-end test in a real browser: Debian's Chromium (playwright-core) against
// `hddrl up` on a free port with a fresh data directory and one local worker.
//
// Launch a tiny run from the form (first with an invalid value: the API's message must
// appear at the field and nothing typed may be lost), give the token when asked, watch the
// run finish, see its curves, evaluate it, open Compare and see the table, export CSV and
// LaTeX. Screenshots and the server log go to test-artifacts/e2e/.
//
//   npm run e2e            (needs `npm run build` and /usr/bin/chromium)
//   HDDRL_BIN=... HDDRL_E2E_KEEP=1 npm run e2e     (other hddrl; keep the data directory)
import { spawn } from "node:child_process";
import { mkdtempSync, openSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { launch } from "./browser.mjs";
import { check, log, started } from "./report.mjs";
import { artifactsDir, FRONTEND, freePort, HDDRL, prepare, ROOT, stopServer, waitHealthy } from "./serve.mjs";

const ARTIFACTS = artifactsDir("e2e");
const TRAIN_TIMEOUT_MS = Number(process.env.HDDRL_E2E_TRAIN_TIMEOUT_MS ?? 300_000);

const steps = [];

async function main() {
  prepare(ARTIFACTS);

  const data = mkdtempSync(join(tmpdir(), "hddrl-e2e-"));
  const port = await freePort();
  const base = `http://127.0.0.1:${port}`;
  const logFd = openSync(join(ARTIFACTS, "server.log"), "w");
  log(`hddrl up on ${base}, data in ${data}`);
  const proc = spawn(HDDRL, ["up", "--host", "127.0.0.1", "--port", String(port), "--data-dir", data, "--workers", "1"], {
    cwd: ROOT, detached: true, stdio: ["ignore", logFd, logFd],
    env: { ...process.env, HDDRL_DASHBOARD_DIR: join(FRONTEND, "dist"), HDDRL_WORK_DIR: join(data, "work") },
  });
  let browser;
  let page;
  let failed = null;
  try {
    await waitHealthy(base, proc);
    const token = readFileSync(join(data, "token"), "utf8").trim();
    browser = await launch();
    page = browser.context.pages()[0] ?? (await browser.context.newPage());
    const pageErrors = [];
    page.on("pageerror", (e) => pageErrors.push(String(e)));
    const shot = async (name) => {
      await page.screenshot({ path: join(ARTIFACTS, `${name}.png`), fullPage: true });
      steps.push(name);
      log(`screenshot ${name}.png`);
    };

    // 1. Empty runs page.
    await page.goto(base + "/");
    await page.getByRole("heading", { name: "No runs yet" }).waitFor();
    check(page.url().endsWith("/runs"), `/ redirects to /runs (at ${page.url()})`);
    await shot("01-runs-empty");

    // 2. Launch with an invalid value: the token is asked for, then the API's message shows at the field.
    await page.getByRole("link", { name: "Launch", exact: true }).first().click();
    await page.getByTestId("launch-form").waitFor();
    await page.locator("#f-steps").fill("2000");
    await page.locator("#f-batch_size").fill("500");
    await page.locator("#f-minibatch_size").fill("0");
    await page.locator("#f-epochs").fill("1");
    await page.locator("#f-n_envs").fill("2");
    await page.getByTestId("launch-submit").click();
    await page.getByRole("dialog", { name: "API token" }).waitFor();
    await shot("02-token-dialog");
    await page.locator("#token-input").fill(token);
    await page.getByRole("button", { name: "Save token" }).click();
    const fieldError = page.locator(".field-invalid:has(#f-minibatch_size) .field-error");
    await fieldError.waitFor();
    const message = (await fieldError.textContent()) ?? "";
    check(/minibatch/i.test(message), `the minibatch field shows the API's message (got "${message}")`);
    check((await page.locator("#f-steps").inputValue()) === "2000", "typed steps survive the validation error");
    check((await page.locator("#f-batch_size").inputValue()) === "500", "typed batch size survives");
    await shot("03-launch-validation-error");

    // 3. Fix it and launch: the run page opens and the run finishes.
    await page.locator("#f-minibatch_size").fill("100");
    await page.getByTestId("launch-submit").click();
    await page.waitForURL(/\/runs\/\d+$/);
    const runId = Number(page.url().split("/").pop());
    log(`launched run #${runId}`);
    await page.locator(".page-head .status").waitFor();
    await shot("04-run-started");
    await page.locator(".page-head .status-succeeded").waitFor({ timeout: TRAIN_TIMEOUT_MS }).catch(async (e) => {
      const status = await page.locator(".page-head .status").textContent().catch(() => "?");
      throw new Error(`run #${runId} did not succeed in time (status ${status}): ${e.message}`);
    });
    log(`run #${runId} succeeded`);

    // 4. Its curves.
    await page.getByTestId("chart-episode/return").locator("canvas").first().waitFor();
    const charts = await page.locator("[data-testid=run-charts] .chart").count();
    check(charts >= 5, `the run page shows its curves (${charts} charts)`);
    // Reward terms the architecture is not trained on (Cen, Task 1: the high level's) are hidden until asked for.
    check(await page.getByTestId("chart-reward/window_progress").count() === 0, "unused reward terms are hidden");
    await page.getByTestId("all-reward-terms").check();
    await page.getByTestId("chart-reward/window_progress").waitFor();
    await page.getByTestId("all-reward-terms").uncheck();
    await page.getByRole("radio", { name: "Wall time" }).click();
    await page.waitForTimeout(500);
    await page.getByRole("radio", { name: "Steps" }).click();
    await shot("05-run-curves");

    // 5. Evaluate it from the run page.
    await page.getByRole("button", { name: "Evaluate…" }).click();
    await page.locator("#eval-episodes").fill("2");
    await page.getByTestId("condition-payload").check(); // a robustness condition beside nominal
    await page.getByRole("button", { name: /Queue 2 evaluations/ }).click();
    await page.getByRole("tab", { name: /Evaluations/ }).waitFor();
    await page.locator("[data-testid^=evaluation-] .status-succeeded").nth(1).waitFor({ timeout: TRAIN_TIMEOUT_MS });
    check(await page.getByText("0.8 uneven").first().isVisible(), "the evaluation shows per-terrain results");
    await shot("06-run-evaluation");

    // A second run of Task 1 (through the API), to watch side by side with the first: it
    // trains while the viewer below loads.
    const second = await fetch(`${base}/api/runs`, {
      method: "POST", headers: { Authorization: `Bearer ${token}`, "Content-Type": "application/json" },
      body: JSON.stringify({ task: 1, arch: "dec", seed: 2, total_steps: 1000, overrides: { batch_size: 500, minibatch_size: 100, epochs: 1, n_envs: 2 } }),
    }).then((r) => r.json());
    check(Number.isInteger(second.id), `the second run is queued (${JSON.stringify(second)})`);

    // 5b. Watch it inside the dashboard: the viewer in an iframe, unlocked by the token in the fragment.
    await page.locator("[data-testid^=evaluation-]").getByRole("link", { name: /Watch/ }).first().click();
    await page.getByTestId("viewer-embed").waitFor();
    const src = (await page.locator("iframe.viewer-frame").getAttribute("src")) ?? "";
    check(src.includes("#token=") && !src.split("#")[0].includes("token"), `the token rides in the fragment only (${src.split("#")[0]})`);
    const readToken = readFileSync(join(data, "token.read"), "utf8").trim();
    check(src.endsWith(`#token=${encodeURIComponent(readToken)}`) && !src.includes(encodeURIComponent(token)),
      "the viewer gets the read-only token, never the full one");
    const viewer = page.frameLocator("iframe.viewer-frame");
    await viewer.getByRole("button", { name: "Play" }).waitFor({ timeout: 180_000 });
    check(await viewer.getByText("needs the API token").count() === 0, "the embedded viewer is unlocked");
    await shot("06b-run-watch");

    // 5c. Export one of its episodes as a video: the worker renders it, the panel shows the
    // progress, then the GIF preview and the MP4 link.
    const videos = page.getByTestId("replay-videos");
    await videos.getByRole("button", { name: "Export video" }).first().click();
    const preview = videos.locator("img.video-preview").first();
    await preview.waitFor({ timeout: 180_000 });
    await page.waitForFunction((img) => img.complete && img.naturalWidth > 0, await preview.elementHandle());
    const mp4 = await videos.getByRole("link", { name: "Download MP4" }).first().getAttribute("href");
    const got = await page.request.get(new URL(mp4 ?? "", base).toString());
    check(got.ok() && got.headers()["content-type"] === "video/mp4" && (await got.body()).length > 1000,
      `the exported MP4 downloads (${got.status()} ${got.headers()["content-type"]})`);
    await preview.scrollIntoViewIfNeeded();
    await shot("06c-run-video");

    // 6. Compare: the table with our row and the paper's, and the curves.
    await page.getByRole("link", { name: "Compare", exact: true }).first().click();
    const table = page.getByTestId("compare-table");
    await table.waitFor();
    const cen = table.locator("tr.ours-row[data-arch=cen]");
    await cen.waitFor();
    const seeds = (await cen.locator("td").first().textContent())?.trim();
    check(seeds === "1", `the Cen row counts one seed (got ${seeds})`);
    const cell = (await cen.locator("td").nth(2).textContent())?.trim() ?? ""; // seeds, steps, return
    check(/^-?\d+\.\d\d \(\d+\.\d\d\)$/.test(cell), `the Cen return cell reads mean (std) (got "${cell}")`);
    check((await table.locator("tr.paper-row").count()) >= 6, "the paper's rows are beside ours");
    const budget = (await cen.getByTestId("row-steps").textContent())?.trim() ?? "";
    check(/^\d+(\.\d+)?[kM]?$/.test(budget), `the Cen row shows the steps it trained (got "${budget}")`);
    const paperBudget = (await table.locator("tr.paper-row[data-arch=cen]").getByTestId("row-steps").textContent())?.trim();
    check(paperBudget === "40M", `the paper's Cen row shows its 40M budget (got "${paperBudget}")`);
    // The evaluation drew its own episodes: a seed derived from the run, recorded.
    const evs = await fetch(`${base}/api/runs/${runId}/evaluations`).then((r) => r.json());
    check(evs[0]?.config?.draws === "run" && Number.isInteger(evs[0]?.config?.seed), `the evaluation records its own draws (${JSON.stringify(evs[0]?.config)})`);
    // The aggregates beside the table: IQM of the run's success ratios; one run has no
    // interval across runs.
    const iqm = page.getByTestId("iqm-table");
    await iqm.waitFor();
    const iqmCell = (await iqm.locator("tr[data-arch=cen] td").first().textContent())?.trim() ?? "";
    check(/^\d\.\d{3}$/.test(iqmCell), `the IQM cell of one run reads its value, no interval (got "${iqmCell}")`);
    await page.getByTestId("performance-profile").locator("canvas").first().waitFor();
    // The reproduction view: Task 1's findings, one run is no evidence either way.
    const repro = page.getByTestId("reproduction-table");
    await repro.waitFor();
    check((await repro.locator("tr[data-finding]").count()) === 3, "Task 1 lists F1, F2 and F5");
    check((await repro.locator("tr[data-finding=F5] .verdict-inconclusive").count()) === 1, "one run gives no verdict");
    await page.getByTestId("compare-charts").locator("canvas").first().waitFor();
    await shot("07-compare");
    // The payload condition's table: the same row, its own evaluation.
    await page.getByRole("radio", { name: "Torso payload" }).click();
    await page.waitForURL(/condition=payload/);
    await table.locator("tr.ours-row[data-arch=cen] td").first().filter({ hasText: "1" }).waitFor();
    await shot("07b-compare-payload");
    await page.getByRole("radio", { name: "Nominal" }).click();
    await page.waitForURL((u) => !u.search.includes("condition="));
    // A common budget: the run's evaluation at its own final step counts; at 1B it has none.
    const trained = (await fetch(`${base}/api/runs/${runId}`).then((r) => r.json())).steps_done;
    await page.getByTestId("budget-input").fill(String(trained));
    await page.getByTestId("budget-input").press("Enter");
    await page.waitForURL(new RegExp(`budget=${trained}`));
    await page.getByTestId("budget-banner").waitFor();
    await table.locator("tr.ours-row[data-arch=cen] td").first().filter({ hasText: "1" }).waitFor();
    await page.getByTestId("budget-input").fill("1B");
    await page.getByTestId("budget-input").press("Enter");
    await page.getByTestId("budget-missing").filter({ hasText: `#${runId}` }).waitFor();
    check((await table.locator("tr.ours-row[data-arch=cen] td").first().textContent())?.trim() === "0", "at 1B steps the run has no evaluation");
    await shot("07c-compare-budget");
    await page.getByTestId("budget-control").getByRole("radio", { name: "Final" }).click();
    await page.waitForURL((u) => !u.search.includes("budget="));
    // The reproduction view at a common budget: its own Budget control, in the URL; each
    // finding's evidence names it, and the run without an evaluation at it is listed.
    await page.getByTestId("repro-budget-input").fill("1B");
    await page.getByTestId("repro-budget-input").press("Enter");
    await page.waitForURL(/repro_budget=1000000000/);
    await page.getByTestId("repro-budget-banner").waitFor();
    await page.getByTestId("repro-budget-missing").filter({ hasText: `#${runId}` }).waitFor();
    const f5Evidence = (await repro.locator("tr[data-finding=F5] td").first().textContent()) ?? "";
    check(f5Evidence.includes("1,000,000,000 physics steps"), `F5's evidence names the budget (got "${f5Evidence}")`);
    check((await repro.locator("tr[data-finding=F5]").getByTestId("finding-missing").textContent())?.includes(`#${runId}`),
      "F5 lists the run missing at the budget");
    await shot("07e-reproduction-budget");
    await page.getByTestId("repro-budget-control").getByRole("radio", { name: "Final" }).click();
    await page.waitForURL((u) => !u.search.includes("repro_budget="));
    // The compared run in the embedded viewer.
    await page.getByTestId("compare-watch").getByRole("button", { name: /Watch/ }).click();
    await page.getByTestId("compare-watch").frameLocator("iframe.viewer-frame").getByRole("button", { name: "Play" }).waitFor({ timeout: 180_000 });
    await page.getByTestId("compare-watch").getByRole("button", { name: "Hide" }).click();
    // Side by side on one draw: the second run (never evaluated) is rolled out on demand,
    // both robots load on one terrain and advance with one clock.
    const sbs = page.getByTestId("side-by-side");
    await sbs.getByLabel(`Watch run ${second.id}`).check();
    check(await sbs.getByLabel(`Watch run ${runId}`).isChecked(), "the evaluated run is ticked");
    await sbs.getByRole("button", { name: /Watch side by side/ }).click();
    await page.waitForURL(/watch=\d+/);
    const watchView = sbs.getByTestId("watch-view");
    await watchView.waitFor();
    log(`side by side: watch ${await watchView.getAttribute("data-state")}`);
    await sbs.locator("[data-testid=watch-view][data-state=ready]").waitFor({ timeout: TRAIN_TIMEOUT_MS });
    check(await sbs.getByTestId("watch-table").locator("tbody tr").count() === 2, "the watch table lists two robots");
    const sideViewer = sbs.frameLocator("iframe.viewer-frame");
    await sideViewer.getByRole("button", { name: "Play" }).waitFor({ timeout: 180_000 });
    await sideViewer.getByText(`Dec #${second.id}`).first().waitFor();
    await sideViewer.getByText(`Cen #${runId}`).first().waitFor();
    await shot("07c-side-by-side");
    // The info table: per robot "playing (step k)" at the clock's step, or its outcome once
    // over. Read in one call: software WebGL keeps the viewer's page busy.
    const read = async () => {
      const text = await sideViewer.locator("body").evaluate((b) => b.innerText);
      const step = Number(/step (\d+) \/ \d+/.exec(text)?.[1] ?? NaN);
      const rows = [runId, second.id].map((id) => text.split("\n").find((l) => l.includes(`#${id}`) && /playing|success|failure/.test(l)) ?? "");
      return { step, rows };
    };
    const before = await read();
    await sideViewer.getByRole("button", { name: "Play" }).click();
    await page.waitForTimeout(4000);
    const after = await read();
    log(`side by side: step ${before.step} -> ${after.step}: ${after.rows.join(" | ")}`);
    check(after.step > before.step, `the clock advances (step ${before.step} -> ${after.step})`);
    for (const row of after.rows) {
      const m = /playing \(step (\d+)\)/.exec(row);
      check(m ? Math.abs(Number(m[1]) - after.step) <= 40 && Number(m[1]) > before.step : /success|failure/.test(row),
        `each robot advances with the clock (step ${after.step}: "${row}")`);
    }
    await sbs.locator("iframe.viewer-frame").screenshot({ path: join(ARTIFACTS, "07d-side-by-side-playing.png") });
    steps.push("07d-side-by-side-playing");
    // The view exports as one video (both robots in their colours): queued for the worker.
    await sbs.getByRole("button", { name: "Export video of this view" }).click();
    await sbs.locator(".video-state[data-status]").first().waitFor();
    const videoState = await sbs.locator(".video-state").first().getAttribute("data-status");
    check(["queued", "running", "succeeded"].includes(videoState ?? ""), `the side-by-side video is queued (${videoState})`);
    await sbs.getByRole("button", { name: "Close side by side" }).click();

    const [csv] = await Promise.all([page.waitForEvent("download"), page.getByTestId("export-csv").click()]);
    await csv.saveAs(join(ARTIFACTS, "compare-task1.csv"));
    const csvText = readFileSync(join(ARTIFACTS, "compare-task1.csv"), "utf8");
    check(csvText.startsWith("architecture,variant,source,seeds"), "the CSV export has its header");
    check(/\nCen[^,\n]*,scratch,ours,1,/.test(csvText), "the CSV export has our Cen row");
    check(csvText.includes("\nstatistic,row,versus,terrain,metric,tau,value,ci95 low,ci95 high,runs\n"), "the CSV export has the aggregates block");
    check(/\niqm,Cen[^,\n]*,,all,success_ratio,/.test(csvText) && csvText.includes("\nperformance_profile,Cen"), "the CSV export has IQM and profiles");
    const [tex] = await Promise.all([page.waitForEvent("download"), page.getByTestId("export-latex").click()]);
    await tex.saveAs(join(ARTIFACTS, "compare-task1.tex"));
    const texText = readFileSync(join(ARTIFACTS, "compare-task1.tex"), "utf8");
    check(texText.includes("\\begin{tabular}"), "the LaTeX export is a tabular");
    check(texText.includes("interquartile mean"), "the LaTeX export has the IQM table");

    // 7. The runs table shows the finished run; a deep link survives a reload.
    await page.getByRole("link", { name: "Runs", exact: true }).first().click();
    await page.getByTestId("runs-table").locator(`a[href="/runs/${runId}"]`).waitFor();
    check(await page.getByTestId("runs-table").locator(".status-succeeded").first().isVisible(), "the runs table shows the run succeeded");
    await shot("08-runs");

    // 7b. Evaluate a running run at a milestone it has stored, and at one it has not
    // reached: the first is ready (its checkpoint is stored), the second waits for its
    // milestone, and fails saying why when the run is cancelled before reaching it.
    const auth = { Authorization: `Bearer ${token}`, "Content-Type": "application/json" };
    const training = await fetch(`${base}/api/runs`, {
      method: "POST", headers: auth,
      body: JSON.stringify({ task: 1, arch: "dec", seed: 3, total_steps: 40_000, overrides: { batch_size: 500, minibatch_size: 100, epochs: 1, n_envs: 2, checkpoint_every: 1000 } }),
    }).then((r) => r.json());
    check(Number.isInteger(training.id), `the training run is queued (${JSON.stringify(training)})`);
    const milestoneDeadline = Date.now() + TRAIN_TIMEOUT_MS;
    for (;;) {
      const arts = await fetch(`${base}/api/runs/${training.id}/artifacts?kind=checkpoint`).then((r) => r.json());
      if (arts.some((a) => a.name === "checkpoints/step-1000.pt")) break;
      check(Date.now() < milestoneDeadline, `run #${training.id} stored its first milestone in time`);
      await new Promise((r) => setTimeout(r, 500));
    }
    await page.goto(`${base}/runs/${training.id}`);
    await page.locator(".page-head .status-running").waitFor();
    await page.getByRole("button", { name: "Evaluate…" }).click();
    await page.locator("#eval-episodes").fill("2");
    await page.getByTestId("eval-milestone-1000").click();
    check((await page.locator("#eval-step").inputValue()) === "1000", "picking a stored milestone fills the step");
    await shot("07f-evaluate-running-run");
    await page.getByRole("button", { name: /Queue 1 evaluation/ }).click();
    await page.getByTestId("evaluation-ready").first().waitFor();
    await page.getByRole("button", { name: "Evaluate…" }).click();
    await page.locator("#eval-episodes").fill("2");
    await page.getByTestId("eval-at-step").check();
    await page.locator("#eval-step").fill("36000");
    await page.getByRole("button", { name: /Queue 1 evaluation/ }).click();
    const waitingCard = page.getByTestId("evaluation-waiting");
    await waitingCard.waitFor();
    check(/Waiting for the milestone at 36k steps/.test((await waitingCard.textContent()) ?? ""), "the run page shows what the evaluation waits for");
    await shot("07g-run-evaluation-waiting");
    await fetch(`${base}/api/runs/${training.id}/cancel`, { method: "POST", headers: auth });
    await page.locator(".page-head .status-cancelled").waitFor({ timeout: 60_000 });
    await page.locator("[data-testid^=evaluation-] .banner-error").filter({ hasText: "no checkpoint within 10% of 36,000 physics steps" }).waitFor({ timeout: 30_000 });
    // The cancelled run's milestones can still be evaluated, from its Checkpoints tab.
    await page.getByRole("tab", { name: /Checkpoints/ }).click();
    await page.getByTestId("evaluate-checkpoint-1000").click();
    const evalDialog = page.getByRole("dialog");
    check((await page.locator("#eval-step").inputValue()) === "1000", "the Checkpoints tab preselects its milestone");
    check(await evalDialog.getByRole("radio", { name: /^Final/ }).isDisabled(), "a cancelled run offers no final checkpoint");
    await page.locator("#eval-episodes").fill("2");
    await evalDialog.getByRole("button", { name: /Queue 1 evaluation/ }).click();
    await page.locator("article[data-testid^=evaluation-]").nth(2).waitFor();
    log(`run #${training.id}: evaluations at a stored and at an unreached milestone`);
    await page.getByRole("link", { name: "Runs", exact: true }).first().click();
    await page.getByTestId("runs-table").waitFor();

    // 8. Select rows: compare a selection; cancel a long run (launched through the API).
    const long = await fetch(`${base}/api/runs`, {
      method: "POST", headers: { Authorization: `Bearer ${token}`, "Content-Type": "application/json" },
      body: JSON.stringify({ task: 1, arch: "dec", seed: 1, total_steps: 50_000_000, overrides: { batch_size: 500, minibatch_size: 100, epochs: 1, n_envs: 2 } }),
    }).then((r) => r.json());
    const runs = page.getByTestId("runs-table");
    await runs.locator(`a[href="/runs/${long.id}"]`).waitFor();
    await runs.getByLabel(`Select run ${long.id}`).check();
    await page.getByRole("button", { name: "Cancel runs…" }).click();
    await page.getByRole("dialog", { name: "Cancel runs" }).getByRole("button", { name: "Cancel runs" }).click();
    await page.getByText(/Cancelled 1 run/).waitFor();
    await runs.locator("tr", { has: page.locator(`a[href="/runs/${long.id}"]`) }).locator(".status-cancelled").waitFor({ timeout: 60_000 });
    log(`run #${long.id} cancelled from the table`);
    await runs.getByLabel(`Select run ${long.id}`).uncheck();
    await runs.getByLabel(`Select run ${runId}`).check();
    await shot("09-runs-selection");
    await page.getByRole("button", { name: "Compare", exact: true }).click();
    await page.waitForURL(new RegExp(`/compare\\?runs=${runId}$`));
    await page.getByTestId("compare-table").locator("tr.ours-row[data-arch=cen]").waitFor();
    check((await page.getByTestId("compare-table").locator("tr.ours-row").count()) === 1, "a selection compares only its runs");
    await shot("10-compare-selection");

    await page.goto(`${base}/runs/${runId}?tab=config`);
    await page.getByRole("button", { name: "Copy as JSON" }).waitFor();
    await shot("11-run-config-deep-link");

    check(pageErrors.length === 0, `no uncaught errors in the page: ${pageErrors.join(" | ")}`);
  } catch (exc) {
    failed = exc;
    if (page) await page.screenshot({ path: join(ARTIFACTS, "failure.png"), fullPage: true }).catch(() => undefined);
  } finally {
    if (browser) await browser.close();
    await stopServer(proc, log);
    if (process.env.HDDRL_E2E_KEEP) log(`data kept in ${data}`);
    else rmSync(data, { recursive: true, force: true });
  }
  const summary = { e2e: failed ? "failed" : "passed", seconds: Math.round((Date.now() - started) / 1000), screenshots: steps, artifacts: ARTIFACTS };
  writeFileSync(join(ARTIFACTS, "summary.json"), JSON.stringify(summary, null, 2) + "\n");
  if (failed) {
    console.error(`e2e FAILED: ${failed.stack ?? failed}`);
    console.error(`server log: ${join(ARTIFACTS, "server.log")}`);
    process.exitCode = 1;
  }
  console.log(JSON.stringify(summary));
}

await main();
