"""Lost workers and a crashing service: requeue, attempts, and nothing lost across restarts."""

from __future__ import annotations

import signal
import time
from pathlib import Path

import pytest

from tests.backend.server import ProtocolWorker, ServerProcess, create_run, wait_for

pytestmark = pytest.mark.slow

FAST = {"HDDRL_HEARTBEAT_TIMEOUT_S": "1.0", "HDDRL_RECOVERY_INTERVAL_S": "0.2",
        "HDDRL_MAX_ATTEMPTS": "2"}


def test_lost_worker_is_requeued_then_failed_after_max_attempts(tmp_path: Path) -> None:
    server = ServerProcess(tmp_path / "data", env=FAST).start()
    try:
        with server.client() as c:
            run = create_run(c)
            w = ProtocolWorker(c, "doomed")
            job = w.claim()
            assert job is not None and job["heartbeat_interval_s"] < 1.0
            requeued = wait_for(lambda: (r := c.get(f"/api/runs/{run['id']}").json())[
                "status"] == "queued" and r, 10, "the stale job to be requeued")
            assert "lost its worker doomed" in requeued["error"]
            assert "attempt 1 of 2" in requeued["error"]
            assert w.heartbeat(job).status_code == 409  # the old lease is gone
            job2 = w.claim()
            assert job2 is not None and job2["job_id"] == job["job_id"]
            assert job2["attempt"] == 2
            # Heartbeats keep the lease well past the timeout.
            for _ in range(8):
                assert w.heartbeat(job2).status_code == 200
                time.sleep(0.25)
            assert c.get(f"/api/runs/{run['id']}").json()["status"] == "running"
            failed = wait_for(lambda: (r := c.get(f"/api/runs/{run['id']}").json())[
                "status"] == "failed" and r, 10, "the job to fail after its last attempt")
            assert "attempt 2 of 2" in failed["error"] and failed["attempts"] == 2
            assert w.claim() is None

            # A lost worker of a cancelled job ends it cancelled, not requeued.
            run2 = create_run(c, seed=1)
            job3 = w.claim()
            assert job3 is not None
            c.post(f"/api/runs/{run2['id']}/cancel")
            wait_for(lambda: c.get(f"/api/runs/{run2['id']}").json()["status"] == "cancelled",
                     10, "the cancelled job of a lost worker to end")
    finally:
        server.stop(signal.SIGKILL)


def test_a_crashed_service_loses_no_job_and_no_point(tmp_path: Path) -> None:
    server = ServerProcess(tmp_path / "data", env=FAST).start()
    try:
        with server.client() as c:
            queued = [create_run(c, seed=i) for i in range(3)]
            w = ProtocolWorker(c, "survivor")
            job = w.claim()
            assert job is not None
            records = [{"step": s, "wall_time": s / 10, "values": {"loss": 1 / s, "r": s * 2.0}}
                       for s in range(100, 2100, 100)]
            assert w.metrics(job, records).json() == {"received": 40, "inserted": 40}
        server.stop(signal.SIGKILL)  # no shutdown at all
        time.sleep(1.5)  # longer than the heartbeat timeout
        server.start()
        with server.client() as c:
            w = ProtocolWorker(c, "survivor")
            # The worker kept training meanwhile; its lease survived the outage.
            assert w.heartbeat(job).status_code == 200
            later = [{"step": 2100, "values": {"loss": 0.1, "r": 1.0}}]
            assert w.metrics(job, records + later).json() == {"received": 42, "inserted": 2}
            m = c.get(f"/api/runs/{job['run']['id']}/metrics",
                      params={"keys": "loss,r"}).json()
            assert m["loss"]["steps"] == list(range(100, 2200, 100))
            assert m["r"]["values"][:3] == [200.0, 400.0, 600.0]
            statuses = {r["id"]: r["status"] for r in c.get("/api/runs").json()["items"]}
            assert statuses[job["run"]["id"]] == "running"
            assert sorted(s for i, s in statuses.items() if i != job["run"]["id"]) == [
                "queued", "queued"]
            assert len([r for r in queued if statuses[r["id"]] == "queued"]) == 2
    finally:
        server.stop(signal.SIGKILL)
