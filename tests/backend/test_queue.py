"""The job queue through the worker protocol: atomic claims, leases, cancel, evaluations."""

from __future__ import annotations

import json
import stat
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.backend.postgres import DATABASES, database_env
from tests.backend.server import (
    TINY,
    ProtocolWorker,
    ServerProcess,
    create_run,
    running_server,
)
from worker.service.client import Api
from worker.service.errors import RefusedError
from worker.service.options import WorkerOptions


@pytest.fixture(scope="module", params=DATABASES)
def service(request: pytest.FixtureRequest,
            tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    """A service on SQLite, then one on PostgreSQL: every test here runs on both."""
    with running_server(tmp_path_factory.mktemp("queue") / "data",
                        **database_env(request)) as s:
        yield s


@pytest.fixture
def fresh(service: ServerProcess) -> ServerProcess:
    """The module's server; every test leaves no job queued, so each starts with none."""
    with service.client() as c:
        assert c.get("/api/health").json()["queued_jobs"] == 0
    return service


def test_concurrent_claims_hand_out_each_job_once(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        runs = [create_run(c, seed=i) for i in range(20)]
    claimed: list[tuple[str, int, int]] = []
    lock = threading.Lock()
    start = threading.Barrier(8)

    def claimer(name: str) -> None:
        with fresh.client() as c:
            w = ProtocolWorker(c, name)
            start.wait()
            while (job := w.claim()) is not None:
                with lock:
                    claimed.append((name, job["job_id"], job["run"]["id"]))

    threads = [threading.Thread(target=claimer, args=(f"w{i}",)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    run_ids = [r for _, _, r in claimed]
    assert sorted(run_ids) == sorted(r["id"] for r in runs)  # every job, each exactly once
    assert len({j for _, j, _ in claimed}) == 20
    with fresh.client() as c:
        for name, _, run_id in claimed:
            run = c.get(f"/api/runs/{run_id}").json()
            assert run["status"] == "running" and run["worker"] == name and run["attempts"] == 1


def test_leases_guard_every_worker_call(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c, "lease-test")
        job = w.claim()
        assert job is not None and job["kind"] == "train" and job["checkpoint"] is None
        assert job["run"]["config"]["batch_size"] == 200 and job["attempt"] == 1
        forged = {**job, "lease": "not-the-lease"}
        assert w.heartbeat(forged).status_code == 409
        assert w.metrics(forged, [{"step": 1, "values": {"a": 1.0}}]).status_code == 409
        assert w.upload(forged, "checkpoints/latest.pt", b"x").status_code == 409
        assert w.finish(forged, "succeeded").status_code == 409
        assert w.upload(job, ".hidden", b"x").status_code == 422
        assert w.upload(job, "%2E%2E/escape", b"x").status_code == 422
        r = w.finish(job, "succeeded")
        assert r.status_code == 409 and "no uploaded checkpoint" in r.json()["detail"]
        r = w.heartbeat(job, steps=200)
        assert r.status_code == 200 and r.json() == {"cancel": False}
        assert c.get(f"/api/runs/{run['id']}").json()["progress"] == 0.5
        w.complete_training(job)
        assert w.heartbeat(job).status_code == 409  # the job is over
        done = c.get(f"/api/runs/{run['id']}").json()
        assert done["status"] == "succeeded" and done["steps_done"] == 400
        assert done["finished_at"] is not None and done["error"] is None
        arts = c.get(f"/api/runs/{run['id']}/artifacts").json()
        assert [a["name"] for a in arts] == ["checkpoints/latest.pt"]
        blob = c.get(f"/api/artifacts/{arts[0]['id']}")
        assert blob.content == b"weights" and blob.headers["x-checksum-sha256"] == arts[0][
            "sha256"]
        assert w.claim() is None


def test_a_requeued_attempt_gets_the_latest_checkpoint(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None
        assert w.upload(job, "checkpoints/latest.pt", b"v1", step=200).status_code == 201
        assert w.upload(job, "checkpoints/latest.pt", b"v2", step=400).status_code == 201
        assert w.finish(job, "released").status_code == 200
        again = c.get(f"/api/runs/{run['id']}").json()
        assert again["status"] == "queued" and again["attempts"] == 0  # a shutdown is free
        job2 = w.claim()
        assert job2 is not None and job2["attempt"] == 1
        assert job2["checkpoint"]["step"] == 400 and job2["checkpoint"]["size"] == 2


def test_cancel_a_running_job(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None
        r = c.post(f"/api/runs/{run['id']}/cancel")
        assert r.status_code == 200 and r.json()["status"] == "running"  # until the worker stops
        assert w.heartbeat(job).json() == {"cancel": True}
        assert w.upload(job, "checkpoints/latest.pt", b"ckpt", step=200).status_code == 201
        assert w.finish(job, "cancelled", steps=200).status_code == 200
        final = c.get(f"/api/runs/{run['id']}").json()
        assert final["status"] == "cancelled" and final["steps_done"] == 200
        assert c.post(f"/api/runs/{run['id']}/cancel").json()["status"] == "cancelled"


def test_evaluations_wait_for_their_run_and_store_results(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        r = c.post(f"/api/runs/{run['id']}/evaluations",
                   json={"episodes": 2, "smoothness": [1.0, 0.6], "deterministic": True})
        assert r.status_code == 201, r.text
        ev = r.json()
        assert ev["status"] == "queued" and ev["config"]["smoothness"] == [1.0, 0.6]
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None and job["kind"] == "train"
        assert w.claim() is None  # the evaluation is not claimable before the run is done
        w.complete_training(job)
        ej = w.claim()
        assert ej is not None and ej["kind"] == "evaluate"
        assert ej["evaluation_id"] == ev["id"] and ej["evaluation_config"]["episodes"] == 2
        episodes = [{"smoothness": s, "index": i, "return": 1.0 + i, "success": i == 0,
                     "power": 10.0, "length": 50, "seed": 7}
                    for s in (1.0, 0.6) for i in range(2)]
        terrains = {k: {"episodes": 2, "return_mean": 1.5, "power_success_std": float("nan")}
                    for k in ("1.0", "0.6")}
        bad = w.finish(ej, "succeeded", result={"terrains": {"1.0": {}}, "episodes": []})
        assert bad.status_code == 422 and "missing 0.6" in bad.json()["detail"]
        assert w.upload(ej, f"evaluations/{ev['id']}/s1.00_ep0000.npz", b"npz",
                        kind="replay").status_code == 201
        # Python's json writes NaN, as a worker's evaluation result may hold one.
        body = json.dumps({"lease": ej["lease"], "outcome": "succeeded",
                           "result": {"terrains": terrains, "episodes": episodes}})
        assert "NaN" in body
        ok = c.post(f"/api/worker/jobs/{ej['job_id']}/finish", content=body,
                    headers={"Content-Type": "application/json"})
        assert ok.status_code == 200, ok.text
        got = c.get(f"/api/evaluations/{ev['id']}").json()
        assert got["status"] == "succeeded" and got["terrains"]["1.0"]["return_mean"] == 1.5
        assert got["terrains"]["1.0"]["power_success_std"] is None  # NaN is stored as null
        eps = c.get(f"/api/evaluations/{ev['id']}/episodes").json()
        assert len(eps) == 4 and eps[0]["return"] == 1.0 and eps[0]["extra"] == {"seed": 7}
        listed = c.get(f"/api/runs/{run['id']}/evaluations").json()
        assert [e["id"] for e in listed] == [ev["id"]]
        replays = c.get(f"/api/runs/{run['id']}/artifacts", params={"kind": "replay"}).json()
        assert len(replays) == 1 and replays[0]["evaluation_id"] == ev["id"]


def test_a_failed_run_ends_its_waiting_evaluations(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        ev = c.post(f"/api/runs/{run['id']}/evaluations",
                    json={"episodes": 1, "smoothness": [1.0]}).json()
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None
        assert w.finish(job, "failed").status_code == 422  # a failure must say why
        r = w.finish(job, "failed", error="training diverged: NaN in central_policy loss")
        assert r.status_code == 200
        final = c.get(f"/api/runs/{run['id']}").json()
        assert final["status"] == "failed" and "NaN" in final["error"]
        got = c.get(f"/api/evaluations/{ev['id']}").json()
        assert got["status"] == "cancelled" and f"run {run['id']} failed" in got["error"]
        assert w.claim() is None


def test_a_worker_fault_is_retried_until_the_maximum(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c)
        for attempt in (1, 2, 3):
            job = w.claim()
            assert job is not None and job["attempt"] == attempt
            r = w.finish(job, "retry", error="worker w: OSError: disk full")
            assert r.status_code == 200
            state = c.get(f"/api/runs/{run['id']}").json()
            assert f"attempt {attempt} of 3" in state["error"]
            assert state["status"] == ("queued" if attempt < 3 else "failed")
        assert w.claim() is None


def test_artifact_names_form_a_tree_and_errors_name_no_server_path(
        fresh: ServerProcess, tmp_path: Path) -> None:
    with fresh.client() as c:
        health = c.get("/api/health").json()
        assert health["database"] in ("sqlite", "postgresql")
        if health["database"] == "sqlite":
            assert stat.S_IMODE((fresh.data_dir / "hddrl.db").stat().st_mode) == 0o600
        run = create_run(c)
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None
        assert w.upload(job, "out/a", b"file", kind="file").status_code == 201
        for name in ("out/a/b", "out"):
            r = w.upload(job, name, b"x", kind="file")
            assert r.status_code == 409 and r.json()["error"] == "ConflictError", r.text
            assert "clashes" in r.json()["detail"]
        # A worker gives up on such an answer at once, and does not take it for a lost lease.
        opts = WorkerOptions(server=fresh.url, token=fresh.token, name="w",
                             work_dir=tmp_path, retry_max_s=0.1)
        api = Api(opts, gone=lambda: False)
        try:
            with pytest.raises(RefusedError, match="409"):
                api.request("PUT", f"/api/worker/jobs/{job['job_id']}/artifacts/out/a/b",
                            content=b"x", headers={"X-Lease": job["lease"]})
        finally:
            api.close()
        (art,) = [a for a in c.get(f"/api/runs/{run['id']}/artifacts").json()
                  if a["name"] == "out/a"]
        for blob in (fresh.data_dir / "artifacts").rglob(art["sha256"]):
            blob.unlink()
        r = c.get(f"/api/artifacts/{art['id']}")
        assert r.status_code == 404 and str(fresh.data_dir.parent) not in r.text
        assert "/" not in r.json()["detail"].replace("out/a", "")
        w.complete_training(job)


def test_a_pack_claim_takes_runs_differing_only_in_their_seeds(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        same = [create_run(c, seed=i)["id"] for i in range(5)]
        other = create_run(c, seed=9, overrides={**TINY, "lr": 1e-4})["id"]
        w = ProtocolWorker(c, "packer")

        def claim_pack(n: int) -> list[dict[str, Any]]:
            r = c.post("/api/worker/claim-pack", json={"worker": "packer", "max_jobs": n})
            assert r.status_code in (200, 204), r.text
            return r.json()["jobs"] if r.status_code == 200 else []

        first = claim_pack(3)
        assert [j["run"]["id"] for j in first] == same[:3]
        assert len({j["lease"] for j in first}) == 3  # each job its own lease
        for j in first:
            run = c.get(f"/api/runs/{j['run']['id']}").json()
            assert run["status"] == "running" and run["pack"] == same[:3]
        # Each member keeps its own heartbeat and cancel.
        c.post(f"/api/runs/{same[1]}/cancel")
        assert [w.heartbeat(j).json()["cancel"] for j in first] == [False, True, False]
        assert w.finish(first[1], "cancelled").status_code == 200
        assert c.get(f"/api/runs/{same[0]}").json()["pack"] == [same[0], same[2]]
        second = claim_pack(8)
        assert [j["run"]["id"] for j in second] == same[3:]  # not the other config's run
        third = claim_pack(8)
        assert [j["run"]["id"] for j in third] == [other]
        assert claim_pack(8) == []
        assert c.post("/api/worker/claim-pack", json={"worker": "p", "max_jobs": 0}
                      ).status_code == 422
        for j in first[::2] + second + third:
            w.complete_training(j)


def test_pack_claims_from_many_threads_hand_out_each_job_once(fresh: ServerProcess) -> None:
    with fresh.client() as c:
        keys = {create_run(c, seed=i)["id"]: 1 for i in range(12)}
        keys |= {create_run(c, seed=i, overrides={**TINY, "epochs": 2})["id"]: 2
                 for i in range(12)}
    packs: list[list[dict[str, Any]]] = []
    lock = threading.Lock()
    start = threading.Barrier(8)

    def claimer(name: str) -> None:
        with fresh.client() as c:
            start.wait()
            while True:
                r = c.post("/api/worker/claim-pack", json={"worker": name, "max_jobs": 4})
                assert r.status_code in (200, 204), r.text
                if r.status_code == 204:
                    return
                with lock:
                    packs.append(r.json()["jobs"])

    threads = [threading.Thread(target=claimer, args=(f"p{i}",)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    got = [j["run"]["id"] for p in packs for j in p]
    assert sorted(got) == sorted(keys)  # every job, each exactly once
    for p in packs:
        assert 1 <= len(p) <= 4 and len({keys[j["run"]["id"]] for j in p}) == 1
    with fresh.client() as c:
        w = ProtocolWorker(c)
        for p in packs:
            for j in p:
                w.complete_training(j)
