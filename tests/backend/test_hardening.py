"""Who the service answers and what it reads, against real servers: foreign Host headers,
anonymous and oversized bodies, a locked database and a full disk."""

from __future__ import annotations

import sqlite3
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from tests.backend.server import (
    TINY,
    ProtocolWorker,
    ServerProcess,
    create_run,
    running_server,
    wait_for,
)

pytestmark = pytest.mark.slow


def _rss_kib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise AssertionError("no VmRSS")


def test_only_the_services_own_host_names_are_answered(server: ServerProcess,
                                                       anon: httpx.Client) -> None:
    for host in ("attacker.example", f"attacker.example:{server.port}", "127.0.0.2"):
        r = anon.get("/api/runs", headers={"Host": host})
        assert r.status_code == 400 and "Host" in r.json()["detail"], host
        r = anon.get("/api/viewer", params={"run": 1}, headers={"Host": host},
                     follow_redirects=False)
        assert r.status_code == 400 and "attacker" not in r.headers.get("location", "")
    for host in (f"127.0.0.1:{server.port}", f"localhost:{server.port}", "LOCALHOST",
                 f"[::1]:{server.port}"):
        assert anon.get("/api/runs", headers={"Host": host}).status_code == 200, host
    r = anon.get("/api/viewer", params={"run": 1}, headers={"Host": f"localhost:{server.port}"},
                 follow_redirects=False)
    assert r.status_code == 307 and r.headers["location"].startswith("http://localhost:")


def test_configured_host_names_are_answered(tmp_path: Path) -> None:
    with running_server(tmp_path / "data", HDDRL_ALLOWED_HOSTS="lab.example, 10.0.0.7") as s, \
            s.client() as c:
        assert c.get("/api/runs", headers={"Host": "lab.example:8000"}).status_code == 200
        assert c.get("/api/runs", headers={"Host": "10.0.0.7"}).status_code == 200
        assert c.get("/api/runs", headers={"Host": "other.example"}).status_code == 400
        r = c.get("/api/viewer", params={"replay": 3}, headers={"Host": "lab.example:8000"},
                  follow_redirects=False)
        assert r.headers["location"] == "http://lab.example:8001/?replay=3"


def test_anonymous_bodies_are_refused_unread(server: ServerProcess, anon: httpx.Client) -> None:
    assert server.proc is not None
    body = b'{"task": 1, "arch": "cen", "pad": "' + b"x" * (15 * 2**20) + b'"}'
    before = _rss_kib(server.proc.pid)
    for _ in range(3):
        try:
            r = anon.post("/api/runs", content=body, headers={"Content-Type":
                                                               "application/json"})
        except httpx.TransportError:  # the server answered and closed before reading it all
            continue
        assert r.status_code == 401
    grown_mib = (_rss_kib(server.proc.pid) - before) / 1024
    assert grown_mib < 40, f"the server grew by {grown_mib:.0f} MiB"
    assert anon.post("/api/worker/claim", json={"worker": "w"}).status_code == 401


def test_bodies_are_bounded_also_when_chunked(client: httpx.Client) -> None:
    def chunks(n: int) -> Iterator[bytes]:
        yield b'{"task": 1, "arch": "cen", "pad": "'
        for _ in range(n):
            yield b"x" * 65536
        yield b'"}'

    # Launching takes small bodies; the limit holds without a Content-Length too.
    r = client.post("/api/runs", content=chunks(8), headers={"Content-Type":
                                                              "application/json"})
    assert r.status_code == 413 and "larger than" in r.json()["detail"]
    r = client.post("/api/runs", content=b"{" + b" " * (300 * 1024) + b"}",
                    headers={"Content-Type": "application/json"})
    assert r.status_code == 413
    # The worker protocol keeps its larger limit (a metric batch of a megabyte is fine) ...
    w = ProtocolWorker(client, "bounded")
    records = [{"step": s, "values": {f"k{i}": 1.0 for i in range(40)}} for s in range(1000)]
    run = create_run(client, seed=31337)
    while (job := w.claim()) is not None and job["run"]["id"] != run["id"]:
        pass
    assert job is not None
    assert w.metrics(job, records).status_code == 200
    # ... and refuses a chunked body past it.
    r = client.post(f"/api/worker/jobs/{job['job_id']}/metrics", content=chunks(300),
                    headers={"Content-Type": "application/json"})
    assert r.status_code == 413


FAST = {"HDDRL_HEARTBEAT_TIMEOUT_S": "2", "HDDRL_RECOVERY_INTERVAL_S": "0.1",
        "HDDRL_SQLITE_BUSY_TIMEOUT_MS": "200"}


def test_a_locked_database_is_503_and_costs_no_live_job(tmp_path: Path) -> None:
    with running_server(tmp_path / "data", **FAST) as s, s.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None
        lock = sqlite3.connect(s.data_dir / "hddrl.db", isolation_level=None)
        try:
            lock.execute("BEGIN EXCLUSIVE")
            r = c.post("/api/runs", json={"task": 1, "arch": "cen", "total_steps": 400,
                                          "overrides": TINY})
            assert r.status_code == 503 and int(r.headers["retry-after"]) >= 1
            assert "busy" in r.json()["detail"]
            # Longer than the heartbeat timeout: every beat of the worker fails meanwhile.
            until = time.monotonic() + 3.0
            while time.monotonic() < until:
                assert w.heartbeat(job).status_code == 503
                time.sleep(0.3)
            shown = c.get(f"/api/runs/{run['id']}").json()  # reads go on (WAL)
            assert shown["status"] == "running" and "busy" in shown["stalled"]
        finally:
            lock.execute("ROLLBACK")
            lock.close()
        time.sleep(0.5)  # recovery sweeps every 0.1 s: it must not take the job away
        assert w.heartbeat(job).status_code == 200
        assert c.get(f"/api/runs/{run['id']}").json()["status"] == "running"
        w.complete_training(job)


def test_a_full_disk_is_507_and_the_run_says_why(tmp_path: Path) -> None:
    server = ServerProcess(tmp_path / "data", env=FAST, max_file_bytes=4 * 2**20)
    server.start()
    try:
        with server.client() as c:
            run = create_run(c)
            w = ProtocolWorker(c)
            job = w.claim()
            assert job is not None
            r = w.upload(job, "checkpoints/latest.pt", b"w" * (6 * 2**20), step=1)
            assert r.status_code == 507 and "disk is full" in r.json()["detail"], r.text
            assert str(server.data_dir) not in r.text
            shown = c.get(f"/api/runs/{run['id']}").json()
            assert shown["status"] == "running" and "disk is full" in shown["stalled"]
            assert w.upload(job, "checkpoints/latest.pt", b"small", step=1).status_code == 201
            assert not list((server.data_dir / "artifacts" / "tmp").iterdir())
            wait_for(lambda: c.get(f"/api/runs/{run['id']}").json()["stalled"] is None, 10,
                     "the stall to clear")
    finally:
        assert server.proc is not None
        server.proc.kill()
        server.proc.wait()


