"""The comparison: pooled table cells as the paper computed them, seed spreads, bootstrap
intervals, the paper's numbers alongside, and curves averaged across seeds."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import sqlalchemy as sa

from tests.backend.postgres import DATABASES, database_env
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

RNG = np.random.default_rng(5)


def _episodes(n: int, p_success: float, shift: float) -> list[dict[str, Any]]:
    out = []
    for s in (1.0, 0.6):
        for i in range(n):
            success = bool(RNG.random() < p_success)
            out.append({"smoothness": s, "index": i, "return": float(RNG.normal(shift, 5)),
                        "success": success, "power": float(RNG.uniform(100, 900)),
                        "length": int(RNG.integers(20, 300))})
    return out


@pytest.fixture(scope="module", params=DATABASES)
def study(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
          ) -> Iterator[tuple[ServerProcess, dict[int, Any]]]:
    """Three runs, trained and evaluated through the worker protocol, on SQLite and then on
    PostgreSQL: every comparison test runs on both."""
    with running_server(tmp_path_factory.mktemp("compare") / "data",
                        **database_env(request)) as server:
        with server.client() as c:
            w = ProtocolWorker(c, "compare")
            runs = {r["id"]: r for r in (create_run(c, arch="cd", seed=0),
                                         create_run(c, arch="cd", seed=1),
                                         create_run(c, arch="cen", seed=0))}
            evals = {}
            while (job := w.claim()) is not None:
                if job["kind"] == "train":
                    rid = job["run"]["id"]
                    # Curves: seed 1 is offset by +2 from seed 0.
                    off = 2.0 * runs[rid]["seed"]
                    recs = [{"step": s, "values": {"episode/return": s / 100 + off,
                                                   "other/return": s / 100 + off}}
                            for s in range(100, 1100, 100)]
                    # Half, then all of it again (a retried, overlapping batch).
                    assert w.metrics(job, recs[:5]).status_code == 200
                    assert w.metrics(job, recs).json()["inserted"] == 10
                    # What made each run (config.json's provenance): the two C_D seeds
                    # were trained on different MuJoCo versions.
                    mj = "3.3.0" if runs[rid]["seed"] == 1 else "4.0.1"
                    cfg = {"provenance": {"versions": {"mujoco": mj}, "backend": "mujoco"}}
                    assert w.upload(job, "config.json", json.dumps(cfg).encode(),
                                    kind="file").status_code == 201
                    w.complete_training(job)
                    ev = c.post(f"/api/runs/{rid}/evaluations",
                                json={"episodes": 40, "smoothness": [1.0, 0.6]}).json()
                    evals[ev["id"]] = rid
                else:
                    rid = job["run"]["id"]
                    eps = _episodes(40, 0.5 + 0.2 * runs[rid]["seed"], 10 * runs[rid]["seed"])
                    runs[rid]["episodes"] = eps
                    terr = {k: {"episodes": 40} for k in ("1.0", "0.6")}
                    r = w.finish(job, "succeeded", result={"terrains": terr, "episodes": eps})
                    assert r.status_code == 200, r.text
            assert len(evals) == 3
        yield server, runs


def test_table_cells_pool_episodes_like_the_paper(study: tuple[ServerProcess, Any]) -> None:
    server, runs = study
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"task": 1}).json()
    rows = {(r["arch"], r["variant"]): r for r in res["rows"]}
    cd = rows[("cd", "scratch")]
    assert cd["seeds"] == [0, 1] and len(cd["runs"]) == 2
    # A row of like runs, named by how its settings differ from the spec's.
    assert cd["label"].startswith("C_D · ") and not cd["spec"] and cd["duplicates"] == []
    assert "batch_size 200" in cd["settings"] and "400 steps" in cd["settings"]
    # Its seeds ran on different physics: the row says so (the dashboard tags it).
    assert cd["physics"] == ["mujoco 3.3.0, mujoco", "mujoco 4.0.1, mujoco"]
    assert rows[("cen", "scratch")]["physics"] == ["mujoco 4.0.1, mujoco"]
    eps = [e for r in runs.values() if r["arch"] == "cd" for e in r["episodes"]
           if e["smoothness"] == 1.0]
    ret = np.array([e["return"] for e in eps])
    succ = np.array([e["success"] for e in eps])
    power = np.array([e["power"] for e in eps])[succ]
    cell = cd["terrains"]["1.0"]
    assert cell["episodes"] == 80
    assert cell["return_mean"] == pytest.approx(ret.mean())
    assert cell["return_std"] == pytest.approx(ret.std())  # population std, pooled
    assert cell["success_ratio"] == pytest.approx(succ.mean())
    assert cell["power_success_mean"] == pytest.approx(power.mean())
    assert cell["power_success_std"] == pytest.approx(power.std())
    seed_means = [np.mean([e["return"] for e in r["episodes"] if e["smoothness"] == 1.0])
                  for r in sorted(runs.values(), key=lambda r: r["seed"]) if r["arch"] == "cd"]
    spread = cell["per_seed"]["return_mean"]
    assert spread["n"] == 2 and spread["mean"] == pytest.approx(np.mean(seed_means))
    assert spread["std"] == pytest.approx(np.std(seed_means, ddof=1))
    for key in ("return_mean", "success_ratio", "power_success_mean"):
        ci = cell["ci95"][key]
        assert ci["low"] <= cell[key] <= ci["high"]
    assert "0.6" in cd["terrains"] and "bootstrap" in res["ci_method"]
    # The paper's values beside ours, and rows for what the paper reports but we did not run.
    assert cd["paper"]["1.0"]["success_ratio"] == 0.943 and cd["paper_label"] == "C_D"
    assert rows[("dd", "scratch")]["terrains"] == {} and rows[("dd", "scratch")]["paper"]
    single = rows[("cen", "scratch")]["terrains"]["1.0"]
    assert single["per_seed"]["return_mean"]["std"] is None  # one seed: no spread
    assert single["ci95"]["return_mean"]["low"] < single["return_mean"]  # episode bootstrap
    assert single["ci_over"] == "episodes" and cell["ci_over"] == "seeds"  # said which
    # Not the paper's protocol (40 episodes on two terrains): said, and the one pooled.
    assert res["protocol"]["paper"] is False and res["protocol"]["runs"] == 3
    assert res["protocol"]["label"] == "40 sampled episodes on 1.0 / 0.6, nominal, own draws"
    assert [p["runs"] for p in res["protocols"]] == [3] and res["unevaluated"] == []


def test_curves_average_seeds_on_a_common_grid(study: tuple[ServerProcess, Any]) -> None:
    server, _ = study
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"task": 1, "curve_keys": "episode/return",
                                            "grid_points": 10}).json()
        bad = c.get("/api/compare", params={"task": 4})
        empty = c.get("/api/compare", params={"task": 3}).json()
    curves = {(x["arch"], x["variant"]): x for x in res["curves"]["episode/return"]}
    cd = curves[("cd", "scratch")]
    assert cd["steps"] == list(range(100, 1100, 100)) and cd["n"] == [2] * 10
    # seed 0: s/100, seed 1: s/100 + 2 -> mean s/100 + 1, sample std sqrt(2)
    assert cd["mean"] == pytest.approx([s / 100 + 1 for s in range(100, 1100, 100)])
    assert cd["std"] == pytest.approx([np.sqrt(2)] * 10)
    assert curves[("cen", "scratch")]["std"] == [None] * 10
    assert bad.status_code == 422
    assert all(r["terrains"] == {} for r in empty["rows"]) and empty["curves"][
        "episode/return"] == []


def test_a_selection_is_compared_by_the_service(study: tuple[ServerProcess, Any]) -> None:
    server, runs = study
    cd0 = next(r for r in runs.values() if r["arch"] == "cd" and r["seed"] == 0)
    cen = next(r for r in runs.values() if r["arch"] == "cen")
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"runs": f"{cd0['id']},{cen['id']}",
                                            "curve_keys": "episode/return",
                                            "grid_points": 10}).json()
        other_task = c.get("/api/compare", params={"runs": str(cen["id"]), "task": 3}).json()
        unknown = c.get("/api/compare", params={"runs": f"{cen['id']},999999"})
        bad = c.get("/api/compare", params={"runs": "1,x"})
        neither = c.get("/api/compare")
    assert res["source"] == "selection" and res["tasks"] == [1]
    assert sorted(res["run_ids"]) == sorted([cd0["id"], cen["id"]])
    # Only the selected runs' rows (no paper-only rows), the paper's values beside them.
    assert [(r["arch"], r["seeds"]) for r in res["rows"]] == [("cen", [0]), ("cd", [0])]
    cell = res["rows"][1]["terrains"]["0.6"]
    eps = [e for e in cd0["episodes"] if e["smoothness"] == 0.6]
    assert cell["episodes"] == 40
    assert cell["return_mean"] == pytest.approx(np.mean([e["return"] for e in eps]))
    assert cell["ci95"]["return_mean"]["low"] < cell["return_mean"]  # one seed: episodes
    assert res["rows"][1]["paper"] is not None
    curve = {x["arch"]: x for x in res["curves"]["episode/return"]}["cd"]
    assert curve["runs"] == [cd0["id"]] and curve["n"] == [1] * 10
    assert curve["mean"] == pytest.approx([s / 100 for s in range(100, 1100, 100)])
    assert other_task["task"] == 1  # the selection has no Task-3 run
    assert unknown.status_code == 404 and unknown.json()["field"] == "runs"
    assert "999999" in unknown.json()["detail"]
    assert bad.status_code == 422 and bad.json()["field"] == "runs"
    assert neither.status_code == 200 and neither.json()["task"] == 1  # neither: Task 1


def test_grid_points_are_a_few_values(study: tuple[ServerProcess, Any]) -> None:
    server, _ = study
    with server.client(auth=False) as c:
        for g in (11, 1000, 2):
            r = c.get("/api/compare", params={"task": 1, "grid_points": g})
            assert r.status_code == 422 and r.json()["field"] == "grid_points", r.text
        ok = c.get("/api/compare", params={"task": 1, "grid_points": 500,
                                           "curve_keys": "episode/return"}).json()
    assert len(ok["curves"]["episode/return"][0]["steps"]) <= 500


def test_aggregates_are_stored_and_agree_with_the_raw_data(
        study: tuple[ServerProcess, dict[int, Any]]) -> None:
    """Summaries written with each evaluation, rollups with each metric batch (a retried
    batch counted once), and the curves from rollups equal to the curves from points."""
    from backend.db import Database
    from backend.services.compare import CompareCache, compare
    from backend.services.metrics import KeyCache
    from backend.settings import load_settings

    server, runs = study
    db = Database(load_settings(data_dir=server.data_dir,
                                database_url=server.env.get("HDDRL_DATABASE_URL")))
    try:
        with db.read() as s:
            n_summaries = s.execute(sa.text("SELECT COUNT(*) FROM evaluation_summaries")).scalar()
            rollups = s.execute(sa.text(
                "SELECT r.run_id, k.name FROM curve_rollups r JOIN metric_keys k "
                "ON k.id = r.key_id")).all()
        assert n_summaries == 3 * 2
        assert sorted(rollups) == sorted((rid, "episode/return") for rid in runs)
        res = compare(db, KeyCache(), CompareCache(), 1, ["episode/return", "other/return"], 10)
        rolled, from_points = res.curves["episode/return"], res.curves["other/return"]
        assert [c.model_dump() for c in rolled] == [c.model_dump() for c in from_points]
        assert {c.arch: c.n for c in rolled}["cd"] == [2] * 10  # overlapping batch: once
    finally:
        db.dispose()


def test_rollups_rebin_exactly() -> None:
    """A rollup widened as a run trains equals one binned at the final span; any offered
    grid gives the plain bucket means of the points."""
    from backend.services.aggregates import BINS, GRID_POINTS, Rollup, nice_span

    rng = np.random.default_rng(1)
    steps = np.sort(rng.choice(np.arange(0, 300_000), size=3000, replace=False))
    values = rng.normal(size=steps.size)
    grown = Rollup.of(steps[:100], values[:100])
    for lo in range(100, steps.size, 700):
        grown.add(steps[lo:lo + 700], values[lo:lo + 700])
    span = nice_span(int(steps.max()))
    direct = Rollup.of(steps, values, span=span)
    assert grown.span == direct.span == span
    np.testing.assert_allclose(grown.sums, direct.sums)
    np.testing.assert_array_equal(grown.counts, direct.counts)
    for g in GRID_POINTS:
        assert BINS % g == 0
        for task_span in (span, 4 * span):
            b = np.where(steps >= task_span, g - 1, np.maximum(steps * g - 1, 0) // task_span)
            want = [values[b == i].mean() if (b == i).any() else np.nan for i in range(g)]
            np.testing.assert_allclose(grown.means(task_span, g), want, equal_nan=True)


def test_the_cache_is_bounded_by_bytes() -> None:
    from backend.services.compare import CompareCache

    cache = CompareCache(max_bytes=10_000)
    for i in range(10):
        cache.put(i, np.zeros(250), 2_000)
    assert cache.nbytes <= 10_000
    assert cache.get(0) is None and cache.get(9) is not None
    cache.put("huge", b"", 20_000)  # larger than the budget: not kept
    assert cache.get("huge") is None


def test_the_migration_summarizes_stored_evaluations(tmp_path: Path) -> None:
    """A database from before the summaries gets them from its episodes on upgrade."""
    from alembic import command

    from backend import migrate
    from backend.services.aggregates import summarize

    url = f"sqlite:///{tmp_path / 'old.db'}"
    cfg = migrate.alembic_config(url)
    command.upgrade(cfg, "0001")
    eps = [{"smoothness": s, "index": i, "ret": float(RNG.normal(50, 9)),
            "success": bool(i % 3), "power": None if i % 5 == 0 else float(RNG.uniform(9, 99)),
            "length": int(i)} for s in ("1.0", "0.6") for i in range(30)]
    engine = sa.create_engine(url)
    with engine.begin() as conn:
        conn.execute(sa.text(
            "INSERT INTO runs (id, task, arch, seed, total_steps, variant, config, status, "
            "attempts, steps_done, metrics_version, created_at) VALUES (1, 1, 'cen', 0, 100, "
            "'scratch', '{}', 'succeeded', 1, 100, 0, '2026-01-01 00:00:00')"))
        conn.execute(sa.text(
            "INSERT INTO evaluations (id, run_id, status, config, created_at) "
            "VALUES (7, 1, 'succeeded', '{}', '2026-01-01 00:00:00')"))
        conn.execute(sa.text(
            'INSERT INTO evaluation_episodes (evaluation_id, smoothness, "index", "return", '
            "success, power, length, extra) VALUES (7, :smoothness, :index, :ret, :success, "
            ":power, :length, '{}')"), eps)
    command.upgrade(cfg, "head")
    with engine.connect() as conn:
        got = {r.smoothness: dict(r._mapping) for r in conn.execute(sa.text(
            "SELECT * FROM evaluation_summaries WHERE evaluation_id = 7"))}
    engine.dispose()
    want = {r["smoothness"]: r for r in summarize(7, eps)}
    assert got.keys() == want.keys() == {"1.0", "0.6"}
    for k, row in want.items():
        assert got[k] == pytest.approx(row)


def test_rliable_aggregates_and_budgets_from_the_runs(study: tuple[ServerProcess, Any]
                                                     ) -> None:
    """IQM, P(A > B) and profiles over each run's score, as worked out from its episodes."""
    server, runs = study
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"task": 1}).json()

    def score(arch: str, s: float) -> list[float]:
        return [float(np.mean([e["success"] for e in r["episodes"] if e["smoothness"] == s]))
                for r in sorted(runs.values(), key=lambda r: r["id"]) if r["arch"] == arch]

    label = {(r["arch"], r["variant"]): r["label"] for r in res["rows"]}
    lcd, lcen = label[("cd", "scratch")], label[("cen", "scratch")]
    cd, cen = score("cd", 1.0), score("cen", 1.0)
    iqm_cd = res["iqm"][lcd]["1.0"]["success_ratio"]
    assert iqm_cd["value"] == pytest.approx(np.mean(cd)) and iqm_cd["runs"] == 2  # n < 4
    assert iqm_cd["low"] <= iqm_cd["value"] <= iqm_cd["high"] and not iqm_cd["reliable"]
    both = score("cd", 1.0) + score("cd", 0.6)
    assert res["iqm"][lcd]["all"]["success_ratio"]["value"] == pytest.approx(
        np.sort(both)[1:3].mean())  # 4 scores over two terrains: the middle two
    # Runs are the unit: two runs, not two runs x two terrains.
    assert res["iqm"][lcd]["all"]["success_ratio"]["runs"] == 2
    one = res["iqm"][lcen]["all"]["success_ratio"]  # one run: no across-seed interval
    assert one["runs"] == 1 and one["low"] is None and one["high"] is None
    assert set(res["iqm"]) == {lcen, lcd}

    def poi(x: list[float], y: list[float]) -> float:
        return float(np.mean([(a > b) + 0.5 * (a == b) for a in x for b in y]))

    by = {(p["a"], p["b"], p["terrain"], p["metric"]): p
          for p in res["probability_of_improvement"]}
    p = by[(lcen, lcd, "1.0", "success_ratio")]
    assert p["value"] == pytest.approx(poi(cen, cd)) and (p["runs_a"], p["runs_b"]) == (1, 2)
    q = by[(lcd, lcen, "1.0", "success_ratio")]
    assert q["value"] == pytest.approx(1 - p["value"]) and q["low"] == pytest.approx(1 - p["high"])
    assert q["p_value"] is not None and not q["reliable"]
    # Over all terrains: each run's mean over them, whole runs compared.
    means = {a: [np.mean(v) for v in zip(score(a, 1.0), score(a, 0.6), strict=True)]
             for a in ("cen", "cd")}
    assert by[(lcen, lcd, "all", "success_ratio")]["value"] == pytest.approx(
        poi(means["cen"], means["cd"]))
    # Task 1's flat and hierarchical returns differ in kind: no P(A > B) between them.
    assert (lcen, lcd, "0.6", "return_mean") not in by
    prof = res["performance_profile"]
    assert prof["taus"][0] == 0.0 and prof["taus"][-1] == 1.0 and len(prof["taus"]) == 21
    curve = prof["rows"][lcd]["1.0"]
    for tau, f in zip(prof["taus"], curve["fraction"], strict=True):
        assert f == pytest.approx(np.mean([x > tau for x in cd]))
    assert "whole runs" in res["aggregate_method"]
    # Budgets: each evaluated run's steps and seeds, the paper's 40M (x 5/6 hierarchical).
    rows = {(r["arch"], r["variant"]): r for r in res["rows"]}
    # (These evaluation results name no checkpoint steps: the run's trained steps stand in.)
    with server.client(auth=False) as c:
        done = [c.get(f"/api/runs/{i}").json()["steps_done"]
                for i in rows[("cd", "scratch")]["runs"]]
    assert rows[("cd", "scratch")]["steps"] == done and all(d > 0 for d in done)
    assert rows[("cd", "scratch")]["paper_steps"] == 33_333_333
    assert rows[("cen", "scratch")]["paper_steps"] == 40_000_000
    assert rows[("cen", "scratch")]["paper_seeds"] == 10


def test_conditions_are_evaluated_stored_and_compared_apart(
        study: tuple[ServerProcess, Any]) -> None:
    """One evaluation per condition; Compare shows one condition's evaluations at a time."""
    server, runs = study
    cd = min(r["id"] for r in runs.values() if r["arch"] == "cd")
    with server.client() as c:
        before = c.get("/api/compare", params={"task": 1}).json()
        r = c.post(f"/api/runs/{cd}/evaluations", json={
            "episodes": 5, "smoothness": [1.0], "conditions": ["payload", "leg_weak"],
            "leg": "HR", "weak_factor": 0.25})
        assert r.status_code == 201, r.text
        made = r.json()
        assert len(made["batch"]) == 2 and made["batch"][0] == made["id"]
        configs = {e["config"]["condition"]["name"]: e["config"]
                   for e in c.get(f"/api/runs/{cd}/evaluations").json()
                   if e["id"] in made["batch"]}
        assert configs["payload"]["condition"] == {"name": "payload", "payload_factor": 1.5}
        assert configs["leg_weak"]["condition"] == {"name": "leg_weak", "leg": "HR",
                                                    "weak_factor": 0.25}
        assert configs["payload"]["seed"] == configs["leg_weak"]["seed"]  # the same draws
        w = ProtocolWorker(c, "conditions")
        while (job := w.claim()) is not None:
            eps = [{"smoothness": 1.0, "index": i, "return": 1.0 + i, "success": i < 2,
                    "power": 10.0, "length": 50} for i in range(5)]
            assert w.finish(job, "succeeded", result={
                "terrains": {"1.0": {"episodes": 5}}, "episodes": eps}).status_code == 200
        payload = c.get("/api/compare", params={"task": 1, "condition": "payload"}).json()
        nominal = c.get("/api/compare", params={"task": 1}).json()
        bad = c.get("/api/compare", params={"task": 1, "condition": "windy"})
        for body in ({"conditions": ["payload", "payload"]}, {"conditions": ["windy"]},
                     {"conditions": []}, {"leg": "XX"}, {"payload_factor": 0}):
            r = c.post(f"/api/runs/{cd}/evaluations",
                       json={"episodes": 2, "smoothness": [1.0], **body})
            assert r.status_code == 422, (body, r.text)
    rows = {(x["arch"], x["variant"]): x for x in payload["rows"]}
    assert payload["condition"] == "payload" and rows[("cd", "scratch")]["runs"] == [cd]
    assert rows[("cd", "scratch")]["terrains"]["1.0"]["success_ratio"] == 0.4
    assert rows[("cen", "scratch")]["runs"] == []
    assert nominal["rows"] == before["rows"]  # nominal evaluations unchanged
    assert nominal["conditions"] == ["nominal", "leg_weak", "payload"]
    assert bad.status_code == 422


def test_condition_names_are_the_engines() -> None:
    import typing

    from backend.schemas import ConditionName
    from worker.config.eval import CONDITIONS

    assert typing.get_args(ConditionName) == CONDITIONS


def test_reproduction_findings_from_the_runs(study: tuple[ServerProcess, Any]) -> None:
    """F1-F5 with their evidence; each finding compares what the paper compares, so two
    C_D runs against one Cen run are no evidence for F2 (Dec vs Cen, C_D vs C_C, D_D vs D_C)."""
    server, runs = study
    with server.client(auth=False) as c:
        res = c.get("/api/reproduction").json()
    by = {(f["id"], f["task"]): f for f in res["findings"]}
    assert set(by) == {("F1", 1), ("F2", 1), ("F5", 1), ("F3", 2), ("F4", 2), ("F5", 2),
                       ("F3", 3), ("F4", 3), ("F5", 3)}
    assert res["level"] == 0.05 and "Holm" in res["method"]

    def success(r: dict[str, Any], s: float) -> float:
        return float(np.mean([e["success"] for e in r["episodes"] if e["smoothness"] == s]))

    evaluated = [r for r in runs.values() if "episodes" in r]
    f5 = by[("F5", 1)]
    diffs = np.array([success(r, 1.0) - success(r, 0.6) for r in evaluated])
    assert f5["value"] == pytest.approx(np.mean((diffs > 0) + 0.5 * (diffs == 0)))
    assert f5["null"] == 0.5 and f5["p_value"] is not None
    assert sorted(f5["groups"][0]["runs"]) == sorted(r["id"] for r in evaluated)
    assert f5["low"] <= f5["value"] <= f5["high"]
    assert f5["verdict"] == "inconclusive" and f5["p_adjusted"] is None  # 3 runs: too few
    f2 = by[("F2", 1)]
    assert f2["verdict"] == "inconclusive" and f2["value"] is None
    assert [p["a"].split(" ")[0] + " " + p["b"].split(" ")[0] for p in f2["parts"]] == [
        "Dec Cen", "C_D C_C", "D_D D_C"]
    assert not any(p["tested"] for p in f2["parts"])
    assert by[("F1", 1)]["verdict"] == "inconclusive"  # no Dec run
    assert by[("F3", 2)]["value"] is None and by[("F3", 2)]["verdict"] == "inconclusive"
    assert res["protocol"]["1"]["paper"] is False


def test_a_budget_takes_each_runs_evaluation_near_it(study: tuple[ServerProcess, Any]) -> None:
    """Evaluations that report no checkpoint steps (stored before milestones) count at the
    run's trained steps: at that budget the table is the final one; far from it, every run
    is listed as missing and left out of the rows and the aggregates."""
    server, runs = study
    with server.client(auth=False) as c:
        final = c.get("/api/compare", params={"task": 1}).json()
        done = {i: c.get(f"/api/runs/{i}").json()["steps_done"] for i in runs}
        near = c.get("/api/compare", params={"task": 1, "budget": max(done.values()) + 30})
        far = c.get("/api/compare", params={"task": 1, "budget": 10 * max(done.values())})
        bad = [c.get("/api/compare", params={"task": 1, "budget": b}).status_code
               for b in (0, -1, "1M", 10**13)]
    assert near.status_code == far.status_code == 200, (near.text, far.text)
    assert final["budget"] is None and final["missing_at_budget"] == []
    # At a budget the rows no longer differ by their budgets (every run is judged at the
    # same step): the same runs and cells, the budget gone from their names.
    def cells(res: dict[str, Any]) -> list[Any]:
        return [(r["arch"], r["runs"], r["terrains"]) for r in res["rows"]]

    assert cells(near.json()) == cells(final)
    assert list(near.json()["iqm"].values()) == list(final["iqm"].values())
    assert all("400 steps" not in r["label"] for r in near.json()["rows"])
    assert near.json()["budget"] == max(done.values()) + 30
    f = far.json()
    assert f["missing_at_budget"] == sorted(runs)
    assert all(r["runs"] == [] and r["terrains"] == {} for r in f["rows"])
    assert sorted(i for r in f["rows"] for i in r["missing_at_budget"]) == sorted(runs)
    assert f["iqm"] == {} and f["probability_of_improvement"] == []
    assert bad == [422] * 4


def test_reproduction_at_a_common_budget(study: tuple[ServerProcess, Any]) -> None:
    """The findings at a budget take the evaluations the comparison takes at it; runs
    without one are listed as missing per side and overall; each finding names its budget."""
    server, runs = study
    with server.client(auth=False) as c:
        final = c.get("/api/reproduction").json()
        done = max(c.get(f"/api/runs/{i}").json()["steps_done"] for i in runs)
        near = c.get("/api/reproduction", params={"budget": done + 30})
        far = c.get("/api/reproduction", params={"budget": 10 * done})
        bad = [c.get("/api/reproduction", params={"budget": b}).status_code
               for b in (0, -1, "1M", 10**13)]
    assert near.status_code == far.status_code == 200, (near.text, far.text)
    assert bad == [422] * 4
    assert final["budget"] is None and final["missing_at_budget"] == []
    assert all("each run's final evaluation" in f["statistic"] or f["id"] == "F1"
               for f in final["findings"])
    n = near.json()
    assert n["budget"] == done + 30 and n["budget_tolerance"] == 0.1
    assert n["missing_at_budget"] == []
    for a, b in zip(final["findings"], n["findings"], strict=True):
        assert (a["id"], a["task"], a["value"], a["low"], a["high"]) == (
            b["id"], b["task"], b["value"], b["low"], b["high"])
        assert b["budget"] == done + 30
        assert f"{done + 30:,} physics steps" in b["statistic"], b["statistic"]
    f = far.json()
    assert f["missing_at_budget"] == sorted(runs)
    by = {(x["id"], x["task"]): x for x in f["findings"]}
    f5 = by[("F5", 1)]
    assert f5["value"] is None and f5["groups"][0]["runs"] == []
    assert f5["groups"][0]["missing_at_budget"] == sorted(runs)
    f2 = by[("F2", 1)]  # its sides list the runs without an evaluation at the budget
    cd = sorted(i for i, r in runs.items() if r["arch"] == "cd")
    cen = sorted(i for i, r in runs.items() if r["arch"] == "cen")
    missing = {g["label"].split(" ")[0]: g["missing_at_budget"] for g in f2["groups"]}
    assert missing["C_D"] == cd and missing["Cen"] == cen and missing["Dec"] == []
    f1 = by[("F1", 1)]  # training curves: the Cen run has not trained that far
    assert f1["groups"][1]["missing_at_budget"] == cen and f1["groups"][1]["runs"] == []
    assert f"{10 * done:,} physics steps" in f1["statistic"]


def test_joint_runs_of_an_older_reward_scheme_are_a_row_of_their_own(tmp_path: Path) -> None:
    """Joint runs from before the per-motor control cost (issue 20.8) were rewarded
    differently: they are not pooled with newer ones; other architectures are unaffected."""
    from worker.run.provenance import collect
    from worker.sim.rewards import REWARD_SCHEME

    assert collect("mujoco", "cpu")["reward_scheme"] == REWARD_SCHEME
    with running_server(tmp_path / "data") as server, server.client() as c:
        w = ProtocolWorker(c, "schemes")
        runs = {r["id"]: r for r in (create_run(c, arch="joint", seed=0),
                                     create_run(c, arch="joint", seed=1),
                                     create_run(c, arch="dec", seed=0),
                                     create_run(c, arch="dec", seed=1))}
        while (job := w.claim()) is not None:
            rid = job["run"]["id"]
            if job["kind"] == "train":
                if runs[rid]["seed"] == 1:  # seed 0 stands for runs trained before
                    prov = {"provenance": {"versions": {"mujoco": "4.0.1"},
                                           "reward_scheme": REWARD_SCHEME}}
                    assert w.upload(job, "config.json", json.dumps(prov).encode(),
                                    kind="file").status_code == 201
                w.complete_training(job)
                assert c.post(f"/api/runs/{rid}/evaluations",
                              json={"episodes": 4, "smoothness": [1.0]}).status_code == 201
            else:
                eps = [e for e in _episodes(4, 0.5, 0.0) if e["smoothness"] == 1.0]
                r = w.finish(job, "succeeded",
                             result={"terrains": {"1.0": {"episodes": 4}}, "episodes": eps})
                assert r.status_code == 200, r.text
        rows = [r for r in c.get("/api/compare", params={"task": 1}).json()["rows"]
                if r["runs"]]
    joint = {("reward scheme 1" in r["settings"]): r for r in rows if r["arch"] == "joint"}
    assert len(joint) == 2 and joint[True]["seeds"] == [0] and joint[False]["seeds"] == [1]
    assert " · reward scheme 1" in joint[True]["label"]
    dec = [r for r in rows if r["arch"] == "dec"]
    assert len(dec) == 1 and dec[0]["seeds"] == [0, 1]


def test_the_reward_scheme_rule() -> None:
    from backend.services.rows import scheme_of
    from worker.service.protocol import JobState
    from worker.sim.rewards import REWARD_SCHEME

    now = {"reward_scheme": REWARD_SCHEME}
    assert scheme_of("joint", now, JobState.SUCCEEDED) == ()
    assert scheme_of("cj", {"versions": {}}, JobState.SUCCEEDED) == (("reward scheme", "1"),)
    assert scheme_of("joint", None, JobState.CANCELLED) == (("reward scheme", "1"),)
    # Still training: its provenance comes when it ends, and it runs today's code.
    assert scheme_of("joint", None, JobState.RUNNING) == ()
    assert scheme_of("dec", None, JobState.SUCCEEDED) == ()
