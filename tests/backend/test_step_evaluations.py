"""Evaluations at a step while the run trains (a real service over HTTP, a real SQLite file,
the worker protocol spoken by hand): runnable as soon as the milestone is stored, waiting
for a step not reached yet, failing when the run ends without a checkpoint near it."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
import sqlalchemy as sa
from alembic import command

from backend import migrate
from tests.backend.postgres import DATABASES, database_env
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

pytestmark = pytest.mark.slow

BODY = {"episodes": 2, "smoothness": [1.0], "seed": 7}


@pytest.fixture(params=DATABASES)
def service(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[ServerProcess]:
    """A service on SQLite, then one on PostgreSQL."""
    with running_server(tmp_path / "data", **database_env(request)) as server:
        yield server


def _evaluate(c: httpx.Client, run_id: int, step: int) -> httpx.Response:
    return c.post(f"/api/runs/{run_id}/evaluations", json={**BODY, "step": step})


def _ev(c: httpx.Client, ev_id: int) -> dict[str, Any]:
    out: dict[str, Any] = c.get(f"/api/evaluations/{ev_id}").json()
    return out


def test_an_evaluation_at_a_stored_milestone_runs_while_its_run_trains(
        service: ServerProcess) -> None:
    with service.client() as c:
        w = ProtocolWorker(c)
        run = create_run(c, total_steps=1000)
        train = w.claim()
        assert train is not None and train["kind"] == "train"
        m400 = b"milestone 400"
        assert w.upload(train, "checkpoints/step-400.pt", m400, step=400).status_code == 201
        assert w.upload(train, "checkpoints/latest.pt", b"latest 400", step=400
                        ).status_code == 201
        at = _evaluate(c, run["id"], 400)
        assert at.status_code == 201, at.text
        ev = at.json()
        assert ev["config"]["step"] == 400 and ev["requested_step"] == 400
        assert ev["waiting_for"] is None and ev["waiting"] is None
        # Training goes on: a later latest checkpoint does not change what it evaluates.
        assert w.upload(train, "checkpoints/latest.pt", b"latest 600", step=600
                        ).status_code == 201
        job = w.claim()
        assert job is not None and job["kind"] == "evaluate", job
        assert job["evaluation_id"] == ev["id"] and job["evaluation_config"]["step"] == 400
        assert job["checkpoint"]["name"] == "checkpoints/step-400.pt"
        assert job["checkpoint"]["sha256"] == hashlib.sha256(m400).hexdigest()
        assert c.get(f"/api/runs/{run['id']}").json()["status"] == "running"
        assert _ev(c, ev["id"])["status"] == "running"


def test_a_step_not_reached_waits_for_its_milestone(service: ServerProcess) -> None:
    with service.client() as c:
        w = ProtocolWorker(c)
        run = create_run(c, total_steps=1000)
        train = w.claim()
        assert train is not None
        assert w.upload(train, "checkpoints/step-400.pt", b"m400", step=400).status_code == 201
        # 800 is not reached; 400 lies too far from it. Accepted, and it waits.
        r = _evaluate(c, run["id"], 800)
        assert r.status_code == 201, r.text
        ev = r.json()
        assert ev["status"] == "queued" and ev["checkpoint"] == "step"
        assert ev["waiting_for"] == 800 and "step" not in ev["config"]
        assert "waits for the milestone at 800 physics steps" in ev["waiting"]
        # 760 lies within 10% of 800, but a nearer one may still come: it waits on.
        near = _evaluate(c, run["id"], 790).json()
        assert near["waiting_for"] == 790
        # A step past the run's end (more than 10%) can never come.
        past = _evaluate(c, run["id"], 1200)
        assert past.status_code == 409 and past.json()["field"] == "step", past.text
        assert "trains 1,000 physics steps" in past.json()["detail"]
        assert w.claim() is None  # nothing to claim: the train job is running, the rest waits
        listed = c.get(f"/api/runs/{run['id']}/evaluations").json()
        assert [e["waiting_for"] for e in listed] == [800, 790]
        assert w.upload(train, "checkpoints/step-760.pt", b"m760", step=760).status_code == 201
        assert w.claim() is None  # 760 < 790, 800: a milestone at or past them may be nearer
        m800 = b"m800"
        assert w.upload(train, "checkpoints/step-800.pt", m800, step=800).status_code == 201
        # Both are settled now (800 is the nearest of each); each takes exactly that file.
        for ev_id in (ev["id"], near["id"]):
            got = _ev(c, ev_id)
            assert got["waiting_for"] is None and got["config"]["step"] == 800, got
            job = w.claim()
            assert job is not None and job["evaluation_id"] == ev_id
            assert job["checkpoint"]["name"] == "checkpoints/step-800.pt"
            assert job["checkpoint"]["sha256"] == hashlib.sha256(m800).hexdigest()


def test_a_run_that_ends_without_the_milestone_fails_its_waiting_evaluations(
        tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as service, service.client() as c:
        w = ProtocolWorker(c)
        run = create_run(c, total_steps=1000)
        train = w.claim()
        assert train is not None
        assert w.upload(train, "checkpoints/step-400.pt", b"m400", step=400).status_code == 201
        waiting = _evaluate(c, run["id"], 900).json()
        near_400 = _evaluate(c, run["id"], 420).json()  # 400 lies within 10% of 420
        final = c.post(f"/api/runs/{run['id']}/evaluations", json=BODY).json()
        assert waiting["waiting_for"] == 900 and near_400["waiting_for"] == 420
        assert c.post(f"/api/runs/{run['id']}/cancel").status_code == 200
        beat = w.heartbeat(train, steps=500)
        assert beat.json()["cancel"] is True
        assert w.finish(train, "cancelled").status_code == 200
        assert c.get(f"/api/runs/{run['id']}").json()["status"] == "cancelled"
        failed = _ev(c, waiting["id"])
        assert failed["status"] == "failed" and failed["waiting_for"] is None
        assert failed["error"] == (f"run {run['id']} has no checkpoint within 10% of 900 "
                                   f"physics steps (its checkpoints: 400); run {run['id']} "
                                   "cancelled"), failed["error"]
        # The one with a milestone near its step takes it and still runs; the final one
        # has no checkpoint to take.
        assert _ev(c, near_400["id"])["config"]["step"] == 400
        assert _ev(c, final["id"])["status"] == "cancelled"
        job = w.claim()
        assert job is not None and job["evaluation_id"] == near_400["id"]
        assert job["checkpoint"]["name"] == "checkpoints/step-400.pt"
        # A milestone of the cancelled run can still be asked for; its end cannot.
        assert _evaluate(c, run["id"], 400).status_code == 201
        again = _evaluate(c, run["id"], 900)
        assert again.status_code == 409 and f"run {run['id']} cancelled" in again.json()["detail"]
        assert c.post(f"/api/runs/{run['id']}/evaluations", json=BODY).status_code == 409


def test_a_run_that_never_started_fails_its_waiting_evaluations_on_cancel(
        tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as service, service.client() as c:
        run = create_run(c, total_steps=1000)
        ev = _evaluate(c, run["id"], 500).json()
        assert ev["waiting_for"] == 500
        assert c.post(f"/api/runs/{run['id']}/cancel").status_code == 200
        got = _ev(c, ev["id"])
        assert got["status"] == "failed" and "its checkpoints: none" in got["error"]


def test_the_final_checkpoint_settles_a_step_near_the_end(tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as service, service.client() as c:
        w = ProtocolWorker(c)
        run = create_run(c, total_steps=1000)
        train = w.claim()
        assert train is not None
        ev = _evaluate(c, run["id"], 1050).json()  # within 10% past the end
        assert ev["waiting_for"] == 1050
        assert w.upload(train, "checkpoints/latest.pt", b"final", step=1000).status_code == 201
        assert w.claim() is None  # the latest of a running run is no milestone: it moves on
        assert w.finish(train, "succeeded", steps=1000).status_code == 200
        got = _ev(c, ev["id"])
        assert got["config"]["step"] == 1000 and got["waiting_for"] is None
        job = w.claim()
        assert job is not None and job["checkpoint"]["name"] == "checkpoints/latest.pt"


def test_an_older_database_upgrades_its_queued_step_evaluations(tmp_path: Path) -> None:
    """A database at revision 0006 with a running run, its milestone, an evaluation queued
    at that step and a final one: the service upgrades it on start, loses nothing, and the
    one at the step may run now (it used to wait for the run's end), the final one waits."""
    data = tmp_path / "data"
    data.mkdir()
    url = f"sqlite:///{data / 'hddrl.db'}"
    cfg = migrate.alembic_config(url)
    command.upgrade(cfg, "0006")
    engine = sa.create_engine(url)
    config = {**BODY, "draws": "paired", "condition": {"name": "nominal"}, "deterministic": False}
    with engine.begin() as conn:
        conn.execute(sa.text(
            "INSERT INTO runs (id, task, arch, seed, total_steps, variant, config, status, "
            "attempts, steps_done, metrics_version, created_at) VALUES (1, 1, 'cen', 0, 1000, "
            "'scratch', '{}', 'running', 1, 400, 0, '2026-01-01 00:00:00')"))
        conn.execute(sa.text(
            "INSERT INTO artifacts (id, run_id, kind, name, size, sha256, step, created_at) "
            "VALUES (1, 1, 'checkpoint', 'checkpoints/step-400.pt', 4, :sha, 400, "
            "'2026-01-01 00:00:00')"), {"sha": "a" * 64})
        for ev_id, ev_config in ((1, {**config, "step": 400}), (2, config)):
            conn.execute(sa.text(
                "INSERT INTO evaluations (id, run_id, status, config, created_at) VALUES "
                "(:id, 1, 'queued', :config, '2026-01-01 00:00:00')"),
                {"id": ev_id, "config": json.dumps(ev_config)})
        conn.execute(sa.text(
            "INSERT INTO jobs (id, kind, run_id, state, attempts, max_attempts, worker, lease, "
            "heartbeat_at, cancel_requested, created_at) VALUES (1, 'train', 1, 'running', 1, "
            "3, 'old', 'lease-1', '2026-01-01 00:00:00', 0, '2026-01-01 00:00:00')"))
        for job_id, ev_id in ((2, 1), (3, 2)):
            conn.execute(sa.text(
                "INSERT INTO jobs (id, kind, run_id, evaluation_id, state, attempts, "
                "max_attempts, cancel_requested, created_at) VALUES (:id, 'evaluate', 1, :ev, "
                "'queued', 0, 3, 0, '2026-01-01 00:00:00')"), {"id": job_id, "ev": ev_id})
    engine.dispose()
    with running_server(data) as service, service.client() as c:
        evs = c.get("/api/runs/1/evaluations").json()
        assert [(e["id"], e["status"], e["checkpoint"], e["step"]) for e in evs] == [
            (1, "queued", "step", 400), (2, "queued", "final", None)]
        assert evs[0]["config"] == {**config, "step": 400} and evs[1]["config"] == config
        job = ProtocolWorker(c).claim()
        assert job is not None and job["evaluation_id"] == 1, job
        assert job["checkpoint"]["name"] == "checkpoints/step-400.pt"
        assert ProtocolWorker(c).claim() is None  # the final one waits for the run's end
