"""End to end with real worker processes: an evaluation at a milestone runs while its run
trains (on another worker), and milestones survive a worker killed mid-training."""

from __future__ import annotations

import signal
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.server import ServerProcess, create_run, running_server, wait_for
from tests.worker.service.test_jobs import Workers, run_state, wait_status

pytestmark = pytest.mark.slow

BODY = {"episodes": 2, "smoothness": [1.0], "seed": 7}
# Iterations of 200 physics steps; a milestone every 400 and at the end.
OVERRIDES = {"batch_size": 200, "minibatch_size": 64, "epochs": 1, "n_envs": 2,
             "checkpoint_every": 400}


@pytest.fixture
def service(tmp_path: Path) -> Iterator[ServerProcess]:
    """A short heartbeat timeout: a killed worker's job is requeued within seconds."""
    with running_server(tmp_path / "data", HDDRL_HEARTBEAT_TIMEOUT_S=3,
                        HDDRL_RECOVERY_INTERVAL_S=0.3) as server:
        yield server


def _milestones(c: httpx.Client, run_id: int) -> dict[str, dict[str, Any]]:
    return {a["name"]: a for a in c.get(f"/api/runs/{run_id}/artifacts",
                                        params={"kind": "checkpoint"}).json()}


def _done(c: httpx.Client, ev_id: int, timeout: float) -> dict[str, Any]:
    def finished() -> dict[str, Any] | None:
        ev: dict[str, Any] = c.get(f"/api/evaluations/{ev_id}").json()
        assert ev["status"] not in ("failed", "cancelled"), ev
        return ev if ev["status"] == "succeeded" else None

    out: dict[str, Any] = wait_for(finished, timeout, f"evaluation {ev_id}", 0.3)
    return out


def _time(value: str) -> datetime:
    return datetime.fromisoformat(value.replace("Z", "+00:00"))


def test_an_evaluation_at_a_milestone_runs_while_its_run_trains(
        service: ServerProcess, tmp_path: Path) -> None:
    with service.client() as c:
        pool = Workers(service, tmp_path / "workers")
        try:
            pool.start("trainer")
            run = create_run(c, arch="cd", total_steps=6000, overrides=OVERRIDES)
            wait_for(lambda: run_state(c, run["id"])["status"] == "running", 60, "training")
            pool.start("evaluator")  # the train job is taken: this one evaluates
            ev = c.post(f"/api/runs/{run['id']}/evaluations", json={**BODY, "step": 400})
            assert ev.status_code == 201, ev.text
            done = _done(c, ev.json()["id"], 180)
            assert done["step"] == 400 and done["config"]["step"] == 400
            assert done["terrains"]["1.0"]["episodes"] == 2
            final = wait_status(c, run["id"], "succeeded", 240)
            jobs = {j["kind"]: j for j in c.get(f"/api/runs/{run['id']}/jobs").json()}
            # It started before the run finished training (it used to wait for the end).
            assert _time(jobs["evaluate"]["started_at"]) < _time(final["finished_at"]), jobs
            assert jobs["evaluate"]["worker"] == "evaluator"
            log = pool.log("evaluator")
            assert "(checkpoints/step-400.pt, 400 physics steps)" in log, log[-2000:]
            assert "Traceback" not in log
        finally:
            pool.stop_all()


def test_milestones_survive_a_killed_worker_and_later_ones_follow(
        service: ServerProcess, tmp_path: Path) -> None:
    with service.client() as c:
        pool = Workers(service, tmp_path / "workers")
        try:
            a = pool.start("a")
            total = 3200
            run = create_run(c, arch="cd", total_steps=total, overrides=OVERRIDES)
            # Waits for a milestone of the second attempt (not reached when it is asked).
            waiting = c.post(f"/api/runs/{run['id']}/evaluations",
                             json={**BODY, "step": 2800}).json()
            assert waiting["waiting_for"] == 2800

            def two_milestones() -> dict[str, dict[str, Any]] | None:
                have = _milestones(c, run["id"])
                ok = "checkpoints/step-800.pt" in have and "checkpoints/latest.pt" in have
                return have if ok else None

            wait_for(two_milestones, 120, "two milestones on the service", 0.1)
            a.send_signal(signal.SIGKILL)
            a.wait()
            before = _milestones(c, run["id"])
            latest = before["checkpoints/latest.pt"]["step"]
            assert latest < total, "the run finished before the worker was killed"
            # Those up to the stored checkpoint are the ones the next attempt resumes after.
            kept = {n: x["sha256"] for n, x in before.items()
                    if n != "checkpoints/latest.pt" and x["step"] <= latest}
            assert "checkpoints/step-400.pt" in kept, before
            pool.start("b")  # another machine: an empty work directory
            done = wait_status(c, run["id"], "succeeded", 240)
            assert done["attempts"] == 2 and done["worker"] == "b"
            after = _milestones(c, run["id"])
            want = {f"checkpoints/step-{s}.pt": s for s in range(400, total + 1, 400)}
            got = {n: x["step"] for n, x in after.items() if n != "checkpoints/latest.pt"}
            assert got == want, got
            assert {n: after[n]["sha256"] for n in kept} == kept  # not written again
            assert after["checkpoints/latest.pt"]["step"] == total
            ev = _done(c, waiting["id"], 180)
            assert ev["step"] == 2800 and ev["config"]["requested_step"] == 2800
            assert "Traceback" not in pool.log("b")
        finally:
            pool.stop_all()
