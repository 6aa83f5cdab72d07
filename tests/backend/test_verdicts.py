"""Issue 20 through the service: rows of like runs, one protocol per cell, and findings
judged by the exact test (F1 with 5 Dec against 5 Cen runs can be supported)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

PAPER = {"episodes": 100, "smoothness": [1.0, 0.8, 0.6]}
"""The paper's protocol (sampled actions, nominal, each run its own draws)."""
TERRAINS = ("1.0", "0.8", "0.6")


def _episodes(n: int, p: float, power: float, seed: int, terrains: tuple[str, ...] = TERRAINS
              ) -> list[dict[str, Any]]:
    """``n`` episodes per terrain, success ratio ``p`` on flat, less on rougher terrain."""
    rng = np.random.default_rng(seed)
    out = []
    for k, t in enumerate(terrains):
        wins = rng.random(n) < p - 0.1 * k
        for i in range(n):
            out.append({"smoothness": float(t), "index": i, "return": float(rng.normal(50, 5)),
                        "success": bool(wins[i]), "power": power + float(rng.normal(0, 5)),
                        "length": 100})
    return out


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory
          ) -> Iterator[tuple[ServerProcess, dict[str, list[int]]]]:
    """Task 1: five Dec runs that learn early and use little power, five Cen runs that do
    neither, a Dec run with another learning rate, a second run of Dec's seed 0, and a
    deterministic 5-episode evaluation of one Dec run beside its paper-protocol one."""
    with running_server(tmp_path_factory.mktemp("verdicts") / "data") as server:
        with server.client() as c:
            w = ProtocolWorker(c, "verdicts")
            made: dict[str, list[int]] = {"dec": [], "cen": [], "lr": [], "dup": []}
            for seed in range(5):
                made["dec"].append(create_run(c, arch="dec", seed=seed)["id"])
                made["cen"].append(create_run(c, arch="cen", seed=seed)["id"])
            made["lr"].append(create_run(c, arch="dec", seed=0,
                                         overrides={"lr": 1e-4, "batch_size": 200,
                                                    "minibatch_size": 64, "epochs": 1,
                                                    "n_envs": 2})["id"])
            made["dup"].append(create_run(c, arch="dec", seed=0)["id"])
            arch = {i: a for a, ids in made.items() for i in ids}
            while (job := w.claim()) is not None:
                rid = job["run"]["id"]
                good = arch[rid] != "cen"
                if job["kind"] == "train":
                    level = 0.8 if good else 0.2
                    recs = [{"step": s, "values": {"episode/success_ratio":
                                                   level * s / 400 + rid / 1000}}
                            for s in range(40, 440, 40)]
                    assert w.metrics(job, recs).status_code == 200
                    w.complete_training(job)
                    r = c.post(f"/api/runs/{rid}/evaluations", json=PAPER)
                    assert r.status_code == 201, r.text
                    if rid == made["dec"][0]:  # a quick look: not what the table pools
                        r = c.post(f"/api/runs/{rid}/evaluations",
                                   json={"episodes": 5, "smoothness": [1.0],
                                         "deterministic": True})
                        assert r.status_code == 201, r.text
                else:
                    quick = job["evaluation_config"]["episodes"] == 5
                    eps = (_episodes(5, 0.0, 900.0, rid, ("1.0",)) if quick else
                           _episodes(100, 0.9 if good else 0.5, 300.0 if good else 600.0, rid))
                    terr = {t: {"episodes": 5 if quick else 100}
                            for t in (("1.0",) if quick else TERRAINS)}
                    r = w.finish(job, "succeeded", result={"terrains": terr, "episodes": eps})
                    assert r.status_code == 200, r.text
        yield server, made


def test_rows_hold_like_runs_and_count_a_seed_once(study: tuple[ServerProcess, Any]) -> None:
    server, made = study
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"task": 1}).json()
    rows = {r["label"]: r for r in res["rows"]}
    dec = next(r for r in res["rows"] if r["arch"] == "dec" and "lr 0.0001" not in r["label"])
    lr = next(r for r in res["rows"] if "lr 0.0001" in r["label"])
    # The other learning rate is a row of its own, named by its difference.
    assert lr["runs"] == made["lr"] and "lr 0.0001" in lr["settings"]
    # Dec's seed 0 twice: counted once (the latest run), the other flagged.
    assert dec["seeds"] == [0, 1, 2, 3, 4] and len(dec["runs"]) == 5
    assert dec["duplicates"] == [made["dec"][0]] and made["dup"][0] in dec["runs"]
    assert res["iqm"][dec["label"]]["all"]["success_ratio"]["runs"] == 5
    assert len(rows) == len(res["rows"])  # labels tell rows apart
    # Rows with the spec's settings come first (here: none ran with them, so the paper's
    # rows without runs of their own follow ours).
    assert all(not r["spec"] for r in res["rows"] if r["runs"])


def test_a_cell_pools_one_protocol(study: tuple[ServerProcess, Any]) -> None:
    server, made = study
    with server.client(auth=False) as c:
        res = c.get("/api/compare", params={"task": 1}).json()
        quick_key = next(p["key"] for p in res["protocols"] if not p["paper"])
        quick = c.get("/api/compare", params={"task": 1, "protocol": quick_key}).json()
        bad = c.get("/api/compare", params={"task": 1, "protocol": "nonsense"})
    assert res["protocol"]["paper"] and res["protocol"]["label"] == (
        "100 sampled episodes on 1.0 / 0.8 / 0.6, nominal, own draws")
    dec = next(r for r in res["rows"] if r["arch"] == "dec" and "lr" not in r["label"])
    # The deterministic 5-episode look (newer) does not replace the 100-episode evaluation.
    first = made["dup"][0]
    assert first in dec["runs"] and dec["terrains"]["1.0"]["episodes"] == 500
    assert sorted(p["runs"] for p in res["protocols"]) == [1, 12]
    # Chosen explicitly, that protocol's cell alone, and every other run offered it.
    qdec = next(r for r in quick["rows"] if r["runs"])
    assert qdec["runs"] == [made["dec"][0]] and qdec["terrains"]["1.0"]["episodes"] == 5
    assert quick["protocol"]["label"].startswith("5 deterministic episodes on 1.0")
    assert len(quick["unevaluated"]) == 11 and made["dec"][0] not in quick["unevaluated"]
    # Any string is a key by the schema: one that names no protocol is not found (404).
    assert bad.status_code == 404 and "protocol" in bad.text


def test_findings_compare_what_the_paper_compares(study: tuple[ServerProcess, Any]) -> None:
    server, made = study
    with server.client(auth=False) as c:
        res = c.get("/api/reproduction").json()
    by = {(f["id"], f["task"]): f for f in res["findings"]}
    f1 = by[("F1", 1)]
    # 5 against 5, every Dec run ahead: supported after Holm across the findings.
    assert f1["verdict"] == "supported", f1
    assert f1["value"] == 1.0 and f1["p_value"] == pytest.approx(1 / 252)
    assert f1["p_adjusted"] is not None and f1["p_adjusted"] <= res["level"]
    dec_runs = sorted([*made["dec"][1:], *made["dup"]])
    assert sorted(f1["groups"][0]["runs"]) == dec_runs  # one run per seed, like runs only
    assert sorted(f1["groups"][1]["runs"]) == made["cen"]
    assert "400 physics steps" in f1["statistic"]  # one common budget
    f2 = by[("F2", 1)]  # Dec against Cen on power; the other pairs have no runs
    assert f2["verdict"] == "supported" and f2["parts"][0]["tested"]
    assert [p["tested"] for p in f2["parts"]] == [True, False, False]
    f5 = by[("F5", 1)]  # each run's drop from 1.0 to 0.6
    assert f5["verdict"] == "supported" and len(f5["groups"][0]["runs"]) == 11
    assert by[("F3", 2)]["verdict"] == "inconclusive" and by[("F3", 2)]["p_adjusted"] is None
    assert res["protocol"]["1"]["paper"] is True


def test_a_finding_below_its_budget_does_not_count(study: tuple[ServerProcess, Any]) -> None:
    """At a budget past what the runs trained, F1 has no runs (none trained that far)."""
    server, made = study
    with server.client(auth=False) as c:
        res = c.get("/api/reproduction", params={"budget": 4000}).json()
    f1 = next(f for f in res["findings"] if f["id"] == "F1")
    assert f1["verdict"] == "inconclusive" and f1["groups"][0]["runs"] == []
    assert sorted(f1["groups"][1]["missing_at_budget"]) == made["cen"]
