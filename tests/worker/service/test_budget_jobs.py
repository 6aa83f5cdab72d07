"""End to end: milestone checkpoints travel to the service with their steps, an evaluation
asks for a step, and Compare compares at a common budget (a real service, a real worker)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.server import create_run, running_server, wait_for
from tests.worker.service.test_jobs import Workers, wait_status

pytestmark = pytest.mark.slow


def _evaluated(c: httpx.Client, ev_id: int) -> dict[str, Any]:
    wait_for(lambda: c.get(f"/api/evaluations/{ev_id}").json()["status"] == "succeeded",
             120, f"evaluation {ev_id}", 0.5)
    out: dict[str, Any] = c.get(f"/api/evaluations/{ev_id}").json()
    return out


def test_milestones_evaluations_at_a_step_and_compare_at_a_budget(tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as service, service.client() as c:
        pool = Workers(service, tmp_path / "workers")
        try:
            pool.start("w1")
            # Iterations of 200 steps; a milestone every 400: at 400 and at the end (600).
            run = create_run(c, arch="cd", total_steps=600,
                             overrides={"batch_size": 200, "minibatch_size": 64, "epochs": 1,
                                        "n_envs": 2, "checkpoint_every": 400})
            other = create_run(c, arch="cd", seed=1, total_steps=200)  # never reaches 400
            for r in (run, other):
                wait_status(c, r["id"], "succeeded", 120)
            ckpts = {a["name"]: a["step"] for a in c.get(
                f"/api/runs/{run['id']}/artifacts", params={"kind": "checkpoint"}).json()}
            assert ckpts == {"checkpoints/latest.pt": 600, "checkpoints/step-400.pt": 400,
                             "checkpoints/step-600.pt": 600}, ckpts

            body = {"episodes": 2, "smoothness": [1.0], "seed": 7}
            # No checkpoint near the step asked for (409: the run's), or a bad one (422):
            # either names the field.
            for bad, why in ((1000, "no checkpoint within 10% of 1,000"), (0, ""),
                             ("400", ""), (-5, "")):
                r = c.post(f"/api/runs/{run['id']}/evaluations", json={**body, "step": bad})
                assert r.status_code == (409 if bad == 1000 else 422), (bad, r.text)
                assert r.json()["field"] == "step" and why in r.json()["detail"], r.text
            at = c.post(f"/api/runs/{run['id']}/evaluations", json={**body, "step": 390})
            assert at.status_code == 201, at.text
            assert at.json()["config"]["step"] == 400 and at.json()["checkpoint"] == "step"
            final = c.post(f"/api/runs/{run['id']}/evaluations", json=body).json()
            assert "step" not in final["config"] and final["checkpoint"] == "final"
            assert final["step"] is None  # known once it ran
            old = c.post(f"/api/runs/{other['id']}/evaluations", json=body).json()
            at_done, final_done = _evaluated(c, at.json()["id"]), _evaluated(c, final["id"])
            _evaluated(c, old["id"])
            assert (at_done["step"], final_done["step"]) == (400, 600)
            # Same draws (seed 7), another checkpoint: the policies differ.
            assert at_done["terrains"] != final_done["terrains"]

            def row(params: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
                res = c.get("/api/compare", params={"task": 1, **params})
                assert res.status_code == 200, res.text
                data = res.json()
                return data, next(x for x in data["rows"] if x["arch"] == "cd"
                                  and x["variant"] == "scratch" and x["runs"])

            data, _ = row({})
            assert data["budget"] is None and data["missing_at_budget"] == []
            # Final evaluations after 600 and after 200 steps: two experiments, two rows.
            cds = [x for x in data["rows"] if x["arch"] == "cd" and x["runs"]]
            assert sorted((x["runs"], x["steps"]) for x in cds) == [
                ([run["id"]], [600]), ([other["id"]], [200])]
            assert {"600 steps", "200 steps"} <= {s for x in cds for s in x["settings"]}
            # At a common budget the runs' totals are no difference: one row.
            data, cd = row({"budget": 410})
            assert data["budget"] == 410 and data["budget_tolerance"] == 0.1
            assert cd["runs"] == [run["id"]] and cd["steps"] == [400]
            assert cd["missing_at_budget"] == [other["id"]] == data["missing_at_budget"]
            assert cd["terrains"]["1.0"]["return_mean"] == at_done["terrains"]["1.0"][
                "return_mean"]
            # The aggregates follow the budget: one run of C_D at 400 steps.
            assert data["iqm"][cd["label"]]["1.0"]["success_ratio"]["runs"] == 1
            data, cd = row({"budget": 200})
            assert cd["runs"] == [other["id"]] and cd["steps"] == [200]
            assert data["missing_at_budget"] == [run["id"]]
            assert c.get("/api/compare", params={"task": 1, "budget": 0}).status_code == 422
            # The reproduction view at the same budget takes the same evaluations.
            rep = c.get("/api/reproduction", params={"budget": 410}).json()
            f2 = next(f for f in rep["findings"] if f["id"] == "F2")
            assert f2["budget"] == 410 and "410 physics steps" in f2["statistic"]
            low = next(g for g in f2["groups"] if g["label"].startswith("C_D"))
            assert low["runs"] == [run["id"]] and low["steps_min"] == low["steps_max"] == 400
            assert low["missing_at_budget"] == [other["id"]] == rep["missing_at_budget"]
            # The worker's log says which checkpoint each evaluation took.
            log = pool.log("w1")
            assert "(checkpoints/step-400.pt, 400 physics steps)" in log, log[-2000:]
            assert "Traceback" not in log
        finally:
            pool.stop_all()
