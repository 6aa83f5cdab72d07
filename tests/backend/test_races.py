"""Races of the job queue, on SQLite and on PostgreSQL: recovery against new claims, cancel
against claims. Every transition must apply once, and a run must always show its job."""

from __future__ import annotations

import random
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.postgres import DATABASES, database_env
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

pytestmark = pytest.mark.slow

RACY = {"HDDRL_HEARTBEAT_TIMEOUT_S": "0.4", "HDDRL_RECOVERY_INTERVAL_S": "0.05",
        "HDDRL_MAX_ATTEMPTS": "100"}


@pytest.fixture(params=DATABASES)
def racing(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[ServerProcess]:
    with running_server(tmp_path / "data", **RACY, **database_env(request)) as s:
        yield s


@pytest.fixture(params=DATABASES)
def steady(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[ServerProcess]:
    """Heartbeats never time out during a test."""
    with running_server(tmp_path / "data", **database_env(request)) as s:
        yield s


def _consistent(c: httpx.Client, run_ids: list[int]) -> list[dict[str, Any]]:
    """Each run's status, worker and attempts are its training job's."""
    jobs = []
    for run_id in run_ids:
        run = c.get(f"/api/runs/{run_id}").json()
        (job,) = c.get(f"/api/runs/{run_id}/jobs").json()
        assert run["status"] == job["state"], (run, job)
        assert run["attempts"] == job["attempts"], (run, job)
        if job["state"] == "running":
            assert run["worker"] == job["worker"], (run, job)
        jobs.append(job)
    return jobs


def test_recovery_racing_claims_never_lets_two_attempts_hold_a_job(
        racing: ServerProcess) -> None:
    with racing.client() as c:
        run_ids = [create_run(c, seed=i)["id"] for i in range(6)]
        assert c.get("/api/health").json()["database"] in ("sqlite", "postgresql")
    leases: dict[int, list[tuple[str, float]]] = {}
    beats: list[tuple[int, str, float, int]] = []
    codes: list[int] = []
    lock = threading.Lock()
    stop = time.monotonic() + 6.0

    def worker(name: str, seed: int) -> None:
        rng = random.Random(seed)
        with racing.client() as c:
            w = ProtocolWorker(c, name)
            while time.monotonic() < stop:
                r = c.post("/api/worker/claim", json={"worker": name})
                with lock:
                    codes.append(r.status_code)
                if r.status_code != 200:
                    time.sleep(0.02)
                    continue
                job = r.json()
                with lock:
                    leases.setdefault(job["job_id"], []).append((job["lease"],
                                                                 time.monotonic()))
                # Beat for a while (sometimes past the timeout), then vanish.
                for _ in range(rng.randrange(0, 6)):
                    sent = time.monotonic()
                    hb = w.heartbeat(job)
                    with lock:
                        codes.append(hb.status_code)
                        beats.append((job["job_id"], job["lease"], sent, hb.status_code))
                    if hb.status_code != 200:
                        break
                    time.sleep(rng.choice([0.05, 0.1, 0.5]))

    threads = [threading.Thread(target=worker, args=(f"w{i}", i)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert set(codes) <= {200, 204, 409}, sorted(set(codes))
    assert sum(len(v) for v in leases.values()) > len(run_ids)  # jobs were requeued
    # A heartbeat sent after a newer attempt was handed out must be refused.
    for job_id, lease, sent, code in beats:
        newer = [t for (other, t) in leases[job_id] if other != lease and t >
                 next(t0 for (lz, t0) in leases[job_id] if lz == lease)]
        if newer and sent > min(newer):
            assert code == 409, (job_id, lease)
    time.sleep(1.0)  # every attempt is stale now: recovery requeues them all
    with racing.client() as c:
        for job in _consistent(c, run_ids):
            assert job["state"] == "queued" and job["worker"] is None


def test_cancel_racing_claims_cancels_every_run_once(steady: ServerProcess) -> None:
    racing = steady
    with racing.client() as c:
        run_ids = [create_run(c, seed=i)["id"] for i in range(24)]
    claimed: list[dict[str, Any]] = []
    codes: list[int] = []
    lock = threading.Lock()
    start = threading.Barrier(8)

    def claimer(name: str) -> None:
        with racing.client() as c:
            w = ProtocolWorker(c, name)
            start.wait()
            while (job := w.claim()) is not None:
                with lock:
                    claimed.append(job)

    def canceller(ids: list[int]) -> None:
        with racing.client() as c:
            start.wait()
            for run_id in ids:
                r = c.post(f"/api/runs/{run_id}/cancel")
                with lock:
                    codes.append(r.status_code)

    order = run_ids[:]
    random.Random(3).shuffle(order)
    threads = [threading.Thread(target=claimer, args=(f"c{i}",)) for i in range(4)]
    threads += [threading.Thread(target=canceller, args=(order[i::4],)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert codes == [200] * len(run_ids)
    with racing.client() as c:
        jobs = {j["run_id"]: j for j in _consistent(c, run_ids)}
        for job in jobs.values():
            assert job["state"] == "cancelled" or (job["state"] == "running"
                                                   and job["cancel_requested"]), job
        w = ProtocolWorker(c)
        for job in claimed:
            if jobs[job["run"]["id"]]["state"] == "running":
                assert w.heartbeat(job).json() == {"cancel": True}
                assert w.finish(job, "cancelled").status_code == 200
        final = _consistent(c, run_ids)
        assert {j["state"] for j in final} == {"cancelled"}
        assert all(r["status"] == "cancelled" for r in
                   (c.get(f"/api/runs/{i}").json() for i in run_ids))
