"""The comparison: pooled table cells as the paper computed them, seed spreads, bootstrap
intervals, the paper's numbers alongside, and curves averaged across seeds."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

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


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[ServerProcess,
                                                                      dict[int, Any]]]:
    with running_server(tmp_path_factory.mktemp("compare") / "data") as server:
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
                    recs = [{"step": s, "values": {"episode/return": s / 100 + off}}
                            for s in range(100, 1100, 100)]
                    assert w.metrics(job, recs).status_code == 200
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
    assert cd["seeds"] == [0, 1] and cd["label"] == "C_D" and len(cd["runs"]) == 2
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


def test_warmer_fills_the_cache_in_the_background(study: tuple[ServerProcess, dict[int, Any]]
                                                  ) -> None:
    """The warm-up the service runs after each evaluation, on the study's real database."""
    from backend.db import Database
    from backend.services.compare import CompareCache, CompareWarmer, compare
    from backend.services.metrics import KeyCache
    from backend.settings import load_settings

    server, runs = study
    db = Database(load_settings(data_dir=server.data_dir))
    try:
        keys, cache = KeyCache(), CompareCache()
        warmer = CompareWarmer(db, keys, cache)
        warmer.request_for_run(next(iter(runs)))
        warmer.request(1)  # coalesces with the one queued or running
        warmer.join(timeout=60)
        assert len(cache) == 1
        warm = compare(db, keys, cache, 1)
        assert len(cache) == 1  # served from the cache, nothing recomputed
        with server.client() as c:
            api = c.get("/api/compare", params={"task": 1}).json()
        assert [r["label"] for r in api["rows"]] == [r.label for r in warm.rows]
    finally:
        db.dispose()
