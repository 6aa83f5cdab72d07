"""End to end: a real service, real worker processes (``hddrl worker``), tiny training jobs.

Each worker has its own work directory, as if it ran on another machine: checkpoints
and transfer sources travel over HTTP.
"""

from __future__ import annotations

import hashlib
import os
import signal
import stat
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.postgres import DATABASES, database_env
from tests.backend.server import (
    TINY,
    ProtocolWorker,
    ServerProcess,
    children,
    create_run,
    free_port,
    gone,
    healthy,
    is_worker_process,
    running_server,
    wait_for,
    wait_healthy,
)
from worker.service.client import Api
from worker.service.options import WorkerOptions
from worker.service.protocol import ArtifactPublic
from worker.service.workdir import WorkDir

pytestmark = pytest.mark.slow

FAST_WORKER = {"HDDRL_CHECKPOINT_INTERVAL_S": "0", "HDDRL_POLL_S": "0.3",
               "HDDRL_RETRY_MAX_S": "0.5"}


class Workers:
    """Worker processes started with the real command line."""

    def __init__(self, server: ServerProcess, root: Path) -> None:
        self.server = server
        self.root = root
        self.procs: dict[str, subprocess.Popen[bytes]] = {}

    def start(self, name: str, **env: str) -> subprocess.Popen[bytes]:
        work = self.root / name
        work.mkdir(parents=True, exist_ok=True)
        log = (self.root / f"{name}.log").open("ab")
        proc = subprocess.Popen(
            [sys.executable, "-m", "worker.cli", "worker", "--server", self.server.url,
             "--token-file", str(self.server.token_file), "--name", name],
            env={**os.environ, **FAST_WORKER, "HDDRL_WORK_DIR": str(work), **env},
            stdout=log, stderr=log,
        )
        self.procs[name] = proc
        return proc

    def stop_all(self) -> None:
        for p in self.procs.values():
            if p.poll() is None:
                p.kill()
                p.wait()

    def log(self, name: str) -> str:
        return (self.root / f"{name}.log").read_text(errors="replace")


@pytest.fixture(scope="module")
def service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    """One service for the module; a short heartbeat timeout so lost workers show fast."""
    with running_server(tmp_path_factory.mktemp("e2e") / "data", HDDRL_HEARTBEAT_TIMEOUT_S=3,
                        HDDRL_RECOVERY_INTERVAL_S=0.3) as server:
        yield server


@pytest.fixture
def workers(tmp_path: Path) -> Iterator[Any]:
    made: list[Workers] = []

    def make(server: ServerProcess) -> Workers:
        w = Workers(server, tmp_path / "workers")
        made.append(w)
        return w

    yield make
    for w in made:
        w.stop_all()


def run_state(c: httpx.Client, run_id: int) -> dict[str, Any]:
    r: dict[str, Any] = c.get(f"/api/runs/{run_id}").json()
    return r


def wait_status(c: httpx.Client, run_id: int, status: str, timeout: float) -> dict[str, Any]:
    def done() -> dict[str, Any] | None:
        r = run_state(c, run_id)
        assert r["status"] not in {"failed", "cancelled"} - {status}, r
        return r if r["status"] == status else None

    result: dict[str, Any] = wait_for(done, timeout, f"run {run_id} to be {status}", 0.3)
    return result


def steps_of(c: httpx.Client, run_id: int, key: str = "physics_steps") -> list[int]:
    steps: list[int] = c.get(f"/api/runs/{run_id}/metrics",
                             params={"keys": key}).json()[key]["steps"]
    return steps


def test_queue_train_transfer_evaluate_compare(service: ServerProcess, workers: Any) -> None:
    with service.client() as c:
        pool = workers(service)
        pool.start("w1")
        src = create_run(c, arch="cd", total_steps=400)
        ev = c.post(f"/api/runs/{src['id']}/evaluations",
                    json={"episodes": 1, "smoothness": [1.0], "deterministic": True}).json()
        done = wait_status(c, src["id"], "succeeded", 90)
        assert done["attempts"] == 1 and done["worker"] == "w1" and done["progress"] == 1.0
        assert steps_of(c, src["id"]) == [200, 400]
        names = {a["name"] for a in c.get(f"/api/runs/{src['id']}/artifacts").json()}
        assert {"checkpoints/latest.pt", "config.json", "run.json", "metrics.jsonl"} <= names
        # The worker's system metrics go with every batch; the runs list carries the peak.
        keys = set(c.get(f"/api/runs/{src['id']}/metric-keys").json())
        assert {"system/cpu_percent", "system/rss_mb", "system/rss_peak_mb",
                "system/cores"} <= keys
        assert done["latest"]["system/rss_peak_mb"] > 0 and done["latest"]["system/cores"] >= 1
        # A Task-2 run on top of the finished Task-1 low level (fetched over HTTP).
        t2 = create_run(c, task=2, arch="cd", total_steps=400, llc_from=src["id"])
        wait_for(lambda: c.get(f"/api/evaluations/{ev['id']}").json()["status"] == "succeeded",
                 120, "the evaluation", 0.5)
        result = c.get(f"/api/evaluations/{ev['id']}").json()
        assert result["terrains"]["1.0"]["episodes"] == 1
        eps = c.get(f"/api/evaluations/{ev['id']}/episodes").json()
        assert [e["index"] for e in eps] == [0] and eps[0]["length"] > 0
        replays = c.get(f"/api/runs/{src['id']}/artifacts", params={"kind": "replay"}).json()
        assert len(replays) == 1 and replays[0]["evaluation_id"] == ev["id"]
        table = c.get("/api/compare", params={"task": 1, "curve_keys": "physics_steps"}).json()
        row = next(r for r in table["rows"] if r["arch"] == "cd")
        assert row["runs"] == [src["id"]] and row["terrains"]["1.0"]["episodes"] == 1
        assert row["paper"]["1.0"]["success_ratio"] == 0.943
        curve = table["curves"]["physics_steps"][0]
        assert curve["arch"] == "cd" and curve["mean"][-1] == 400.0
        t2_done = wait_status(c, t2["id"], "succeeded", 90)
        assert t2_done["variant"] == "transfer" and steps_of(c, t2["id"]) == [200, 400]
        t2_cfg = c.get(f"/api/runs/{t2['id']}/artifacts").json()
        assert any(a["name"] == "checkpoints/latest.pt" for a in t2_cfg)


@pytest.fixture(params=DATABASES)
def each_database(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[ServerProcess]:
    """A service on SQLite, then one on PostgreSQL."""
    with running_server(tmp_path / "svc" / "data", HDDRL_HEARTBEAT_TIMEOUT_S=3,
                        HDDRL_RECOVERY_INTERVAL_S=0.3, **database_env(request)) as server:
        yield server


def test_killed_worker_run_resumes_and_keeps_every_point(each_database: ServerProcess,
                                                         workers: Any) -> None:
    service = each_database
    with service.client() as c:
        pool = workers(service)
        a = pool.start("a")
        run = create_run(c, total_steps=4000)
        wait_for(lambda: run_state(c, run["id"])["steps_done"] >= 1000 and c.get(
            f"/api/runs/{run['id']}/artifacts").json(), 90, "progress and a checkpoint", 0.1)
        a.send_signal(signal.SIGKILL)
        a.wait()
        at_kill = run_state(c, run["id"])["steps_done"]
        assert at_kill < 4000, "the run finished before the worker was killed"
        pool.start("b")  # another machine: an empty work directory
        done = wait_status(c, run["id"], "succeeded", 120)
        assert done["attempts"] == 2 and done["worker"] == "b"
        steps = steps_of(c, run["id"])
        assert steps == list(range(200, 4200, 200))  # ordered, unique, none missing
        jobs = c.get(f"/api/runs/{run['id']}/jobs").json()
        assert len(jobs) == 1 and jobs[0]["attempts"] == 2 and jobs[0]["state"] == "succeeded"
        assert "(attempt 2)" in pool.log("b")


def test_up_with_four_workers_racing_for_twenty_jobs(tmp_path: Path) -> None:
    """``hddrl up --workers 4``: each of twenty jobs runs exactly once; a killed worker is
    replaced; SIGTERM stops everything within 20 s."""
    port = free_port()
    data = tmp_path / "data"
    log = (tmp_path / "up.log").open("wb")
    proc = subprocess.Popen(
        [sys.executable, "-m", "hddrl", "up", "--port", str(port), "--data-dir", str(data),
         "--workers", "4"], stdout=log, stderr=subprocess.STDOUT,
        env={**os.environ, **FAST_WORKER, "HDDRL_POLL_S": "0.1"})
    url = f"http://127.0.0.1:{port}"
    try:
        wait_healthy(url, 180, "the API", proc)
        token = data / "token"
        assert stat.S_IMODE(token.stat().st_mode) == 0o600
        assert str(token.resolve()) in (tmp_path / "up.log").read_text()  # the path is shown
        with httpx.Client(base_url=url, timeout=30,
                          headers={"Authorization": f"Bearer {token.read_text().strip()}"}) as c:
            r = c.post("/api/studies", json={
                "tasks": [1], "archs": ["cen", "dec"], "seeds": list(range(10)),
                "total_steps": 100, "overrides": {**TINY, "batch_size": 100, "n_envs": 1}})
            assert r.status_code == 201
            study = r.json()
            assert len(study["run_ids"]) == 20

            def all_done() -> list[dict[str, Any]] | None:
                page = c.get("/api/runs", params={"study": study["id"], "limit": 50}).json()
                assert not [x for x in page["items"] if x["status"] in ("failed", "cancelled")]
                items: list[dict[str, Any]] = page["items"]
                return items if all(x["status"] == "succeeded" for x in items) else None

            runs = wait_for(all_done, 150, "twenty runs to succeed", 0.5)
            assert all(x["attempts"] == 1 for x in runs)  # each run exactly once
            for x in runs:
                assert steps_of(c, x["id"]) == [100]
                jobs = c.get(f"/api/runs/{x['id']}/jobs").json()
                assert [(j["state"], j["attempts"]) for j in jobs] == [("succeeded", 1)]
            assert len({x["worker"] for x in runs}) > 1  # the four really shared the queue

        def local_workers() -> set[int]:
            return {p for p in children(proc.pid) if is_worker_process(p)}

        workers = wait_for(lambda: len(local_workers()) == 4 and local_workers(), 30,
                           "four local workers")
        victim = min(workers)
        os.kill(victim, signal.SIGKILL)
        replaced = wait_for(lambda: (w := local_workers()) and len(w) == 4 and victim not in w
                            and w, 30, "a replacement worker")
        assert len(replaced & workers) == 3
        started = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(25) == 0
        assert time.monotonic() - started < 20
        assert all(gone(p) for p in replaced)
        assert not healthy(url)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_cancel_and_shutdown_stop_a_running_job(service: ServerProcess, workers: Any) -> None:
    with service.client() as c:
        pool = workers(service)
        w = pool.start("busy")
        run = create_run(c, total_steps=10_000_000)
        wait_for(lambda: run_state(c, run["id"])["steps_done"] >= 400, 90, "progress", 0.1)
        assert c.post(f"/api/runs/{run['id']}/cancel").status_code == 200
        done = wait_status(c, run["id"], "cancelled", 30)
        ckpt = [a for a in c.get(f"/api/runs/{run['id']}/artifacts").json()
                if a["name"] == "checkpoints/latest.pt"]
        assert ckpt and ckpt[0]["step"] == done["steps_done"]  # checkpointed before stopping
        # SIGTERM: the worker checkpoints and hands its job back (attempt not counted).
        second = create_run(c, total_steps=10_000_000, seed=1)
        wait_for(lambda: run_state(c, second["id"])["steps_done"] >= 400, 90, "progress", 0.1)
        w.send_signal(signal.SIGTERM)
        assert w.wait(30) == 0
        back = run_state(c, second["id"])
        assert back["status"] == "queued" and back["attempts"] == 0
        ckpt = [a for a in c.get(f"/api/runs/{second['id']}/artifacts").json()
                if a["name"] == "checkpoints/latest.pt"]
        assert ckpt and ckpt[0]["step"] == max(steps_of(c, second["id"]))
        c.post(f"/api/runs/{second['id']}/cancel")  # leave the module's queue empty


def test_a_cancelled_evaluation_stops_its_worker_within_a_few_episodes(
        service: ServerProcess, workers: Any, tmp_path: Path) -> None:
    episodes = 2000
    with service.client() as c:
        pool = workers(service)
        pool.start("judge")
        run = create_run(c, total_steps=400, seed=7)
        wait_status(c, run["id"], "succeeded", 90)
        ev = c.post(f"/api/runs/{run['id']}/evaluations",
                    json={"episodes": episodes, "smoothness": [1.0]}).json()
        # Its worker has recorded episodes (it plays them ten at a time): it is mid-way.
        recorded = tmp_path / "workers" / "judge"
        wait_for(lambda: list(recorded.glob(f"worker-*/evaluations/evaluation-{ev['id']}/*.npz")),
                 120, "the first recorded episodes", 0.2)
        job = next(j for j in c.get("/api/jobs", params={"run": run["id"]}).json()["items"]
                   if j["evaluation_id"] == ev["id"])
        assert job["state"] == "running"
        assert c.post(f"/api/jobs/{job['id']}/cancel").json()["state"] == "cancelled"
        line = wait_for(lambda: next((ln for ln in pool.log("judge").splitlines()
                                      if f"evaluation {ev['id']} stopped after" in ln), None),
                        60, "the worker to stop the evaluation", 0.2)
        played = int(line.split("stopped after ")[1].split(" of ")[0])
        assert played < episodes // 10, line  # a few rounds of ten, not the whole evaluation
        assert not list(recorded.glob(f"worker-*/evaluations/evaluation-{ev['id']}"))
        assert c.get(f"/api/evaluations/{ev['id']}").json()["status"] == "cancelled"
        assert c.get(f"/api/jobs/{job['id']}").json()["state"] == "cancelled"
        assert [a for a in c.get(f"/api/runs/{run['id']}/artifacts").json()
                if a["evaluation_id"] == ev["id"]] == []
        assert c.get(f"/api/evaluations/{ev['id']}/episodes").json() == []
        # The worker is free again: the next evaluation runs to its end.
        again = c.post(f"/api/runs/{run['id']}/evaluations",
                       json={"episodes": 1, "smoothness": [1.0]}).json()
        wait_for(lambda: c.get(f"/api/evaluations/{again['id']}").json()["status"]
                 == "succeeded", 120, "the next evaluation", 0.3)


def test_service_restart_mid_run_loses_no_point(service: ServerProcess, workers: Any) -> None:
    """Runs after the other tests that use ``service``: it stops and restarts it."""
    pool = workers(service)
    with service.client() as c:
        pool.start("steady")
        run = create_run(c, total_steps=4000)
        wait_for(lambda: run_state(c, run["id"])["steps_done"] >= 600, 90, "progress", 0.1)
    assert service.stop(signal.SIGTERM) == 0
    # The service is down: the worker trains on and buffers its reports.
    with pytest.raises(httpx.TransportError):
        httpx.get(f"{service.url}/api/health", timeout=1)
    time.sleep(4)  # longer than the heartbeat timeout
    service.start()
    with service.client() as c:
        done = wait_status(c, run["id"], "succeeded", 120)
        assert done["attempts"] == 1  # never requeued: the lease survived the outage
        assert steps_of(c, run["id"]) == list(range(200, 4200, 200))
        assert len(steps_of(c, run["id"], "steps_per_second")) == 20


def test_local_workers_never_share_files(service: ServerProcess, tmp_path: Path) -> None:
    # Each worker of one work directory takes a directory of its own, held while it lives.
    first, second = WorkDir(tmp_path / "work"), WorkDir(tmp_path / "work")
    assert first.path != second.path and first.path.parent == second.path.parent
    first.close()
    third = WorkDir(tmp_path / "work")
    assert third.path == first.path  # a restarted worker finds its caches again
    second.close()
    third.close()
    # Downloads of one artifact to one path at once (parallel evaluations of one run, a
    # shared transfer source) each end with the complete, checked file.
    data = os.urandom(3 * 2**20)
    with service.client() as c:
        run = create_run(c, seed=4711)
        w = ProtocolWorker(c, "files")
        while (job := w.claim()) is not None and job["run"]["id"] != run["id"]:
            w.finish(job, "released")
        assert job is not None
        assert w.upload(job, "checkpoints/latest.pt", data, step=1).status_code == 201
        (art,) = c.get(f"/api/runs/{run['id']}/artifacts").json()
        assert w.finish(job, "failed", error="only its checkpoint is needed").status_code == 200
    opts = WorkerOptions(server=service.url, token=service.token, name="dl", work_dir=tmp_path)
    dest = tmp_path / "shared" / "latest.pt"
    errors: list[BaseException] = []

    def fetch() -> None:
        api = Api(opts, gone=lambda: False)
        try:
            for _ in range(4):
                api.download(ArtifactPublic.model_validate(art), dest)
        except BaseException as exc:
            errors.append(exc)
        finally:
            api.close()

    threads = [threading.Thread(target=fetch) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not errors, errors
    assert hashlib.sha256(dest.read_bytes()).hexdigest() == art["sha256"]
    assert [p.name for p in dest.parent.iterdir()] == ["latest.pt"]  # no temporary files left


def test_a_worker_trains_a_pack_of_seeds_together(service: ServerProcess, workers: Any) -> None:
    with service.client() as c:
        same = [create_run(c, seed=70 + i, total_steps=1000)["id"] for i in range(3)]
        other = create_run(c, seed=80, total_steps=400, overrides={**TINY, "epochs": 2})["id"]
        pool = workers(service)
        pool.start("packer", HDDRL_PACK_SIZE="4")
        shown = wait_for(lambda: (r := run_state(c, same[0]))["pack"] and r, 120,
                         "the pack to be running", 0.1)
        assert shown["pack"] == same  # the run names its pack-mates while they train
        for run_id in same:
            done = wait_status(c, run_id, "succeeded", 180)
            assert done["worker"] == "packer" and done["attempts"] == 1
            assert steps_of(c, run_id) == list(range(200, 1200, 200))
        assert wait_status(c, other, "succeeded", 120)["pack"] == []
        assert steps_of(c, other) == [200, 400]
        assert f"runs {same}" in pool.log("packer")  # one claim, one process


def test_thread_limits_keep_a_run_within_the_workers_cpus() -> None:
    from worker.service.handlers.train import thread_limits

    cfg = {"n_envs": 8, "torch_threads": 4, "env_workers": 1, "env_threads": None}
    # Physics threads default to all CPUs of the machine: a worker bounds them to its share.
    assert thread_limits(cfg, 2) == {"torch_threads": 2, "env_workers": 1, "env_threads": 2}
    assert thread_limits({**cfg, "env_threads": 1}, 2)["env_threads"] == 1
    assert thread_limits({**cfg, "env_threads": 16}, 3)["env_threads"] == 3
