"""Organising runs and steering the queue against a real service, on SQLite and PostgreSQL:
names, tags, notes and filters; archive and restore; resume and extend; delete with its
storage report; the queue's listing, positions, cancel of every kind, priorities, fair
claiming and caps; ``hddrl gc``."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.postgres import DATABASES, database_env
from tests.backend.replay_fixtures import claim_own, trained_with_replay
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

CAPS = {"HDDRL_MAX_ACTIVE_VIDEOS_PER_RUN": "3", "HDDRL_MAX_ACTIVE_WATCH_ROLLOUTS_PER_RUN": "1",
        "HDDRL_MAX_ACTIVE_EVALUATIONS_PER_RUN": "2"}


@pytest.fixture(scope="module", params=DATABASES)
def svc(request: pytest.FixtureRequest,
        tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    with running_server(tmp_path_factory.mktemp("tracker") / "data",
                        **database_env(request), **CAPS) as s:
        s.env["db"] = request.param
        yield s


@pytest.fixture
def c(svc: ServerProcess) -> Iterator[httpx.Client]:
    """A client; every job a test leaves queued is cancelled after it."""
    with svc.client() as client:
        yield client
        for job in client.get("/api/jobs", params={"state": "queued", "limit": 500}).json()[
                "items"]:
            client.post(f"/api/jobs/{job['id']}/cancel")


def finished_run(c: httpx.Client, content: bytes = b"weights", **body: Any) -> dict[str, Any]:
    run = create_run(c, **body)
    job = claim_own(c, run)
    w = ProtocolWorker(c)
    assert w.upload(job, "checkpoints/latest.pt", content, step=400).status_code == 201
    assert w.finish(job, "succeeded", steps=400).status_code == 200
    return c.get(f"/api/runs/{run['id']}").json()


def err(r: httpx.Response, status: int) -> dict[str, Any]:
    assert r.status_code == status, r.text
    body: dict[str, Any] = r.json()
    return body


# ---------------------------------------------------------------------------- organise


def test_name_tags_notes_and_the_filters_that_find_them(c: httpx.Client) -> None:
    a = create_run(c, seed=11, overrides={"batch_size": 200, "minibatch_size": 64,
                                          "epochs": 1, "n_envs": 2, "lr": 5e-5})
    b = create_run(c, seed=12)
    r = c.patch(f"/api/runs/{a['id']}", json={"name": "  low lr  ", "tags": ["sweep", "lr",
                                                                          "sweep"],
                                               "notes": "why: *smaller* steps"})
    got = err(r, 200)
    assert got["name"] == "low lr" and got["tags"] == ["lr", "sweep"]
    assert got["notes"] == "why: *smaller* steps"
    # Fields left out stay; "" clears the name.
    got = err(c.patch(f"/api/runs/{a['id']}", json={"name": ""}), 200)
    assert got["name"] is None and got["tags"] == ["lr", "sweep"]
    # Bulk tag and untag (the Runs table's multi-select), all or none.
    body = err(c.post("/api/runs/tags", json={"run_ids": [a["id"], b["id"]], "add": ["t23"],
                                              "remove": ["lr"]}), 200)
    assert {r["id"]: r["tags"] for r in body} == {a["id"]: ["sweep", "t23"], b["id"]: ["t23"]}
    assert err(c.post("/api/runs/tags", json={"run_ids": [a["id"], 10**9], "add": ["x"]}),
               404)["field"] == "run_ids"
    assert "x" not in c.get(f"/api/runs/{a['id']}").json()["tags"]

    def ids(**params: Any) -> list[int]:
        page = err(c.get("/api/runs", params={"limit": 500, **params}), 200)
        return [r["id"] for r in page["items"]]

    assert set(ids(tag="t23")) == {a["id"], b["id"]}
    assert ids(tag="t23,sweep") == [a["id"]]
    assert ids(tag=["t23", "sweep"]) == [a["id"]]
    assert a["id"] in ids(config="lr < 1e-4") and b["id"] not in ids(config="lr < 1e-4")
    assert b["id"] in ids(config=["n_envs = 2", "lr>=1e-4"], tag="t23")
    assert ids(config="hidden = [64, 64]", tag="t23") == [b["id"], a["id"]]
    c.patch(f"/api/runs/{b['id']}", json={"notes": "100% of it"})
    assert ids(q="100%") == [b["id"]] and ids(q="_") == []
    # Bad input: 422 naming the field.
    for params, field in (({"config": "lr ~ 3"}, "config"), ({"config": "nope = 1"}, "config"),
                          ({"config": "lr < big"}, "config"), ({"archived": "maybe"}, "archived")):
        assert err(c.get("/api/runs", params=params), 422)["field"] == field
    for body_, field in (({"tags": ["a,b"]}, "tags"), ({"tags": [" pad"]}, "tags"),
                         ({"tags": ["x"] * 33}, "tags"), ({"name": "n" * 201}, "name"),
                         ({"notes": "n" * 20_001}, "notes"), ({"colour": "red"}, "colour")):
        field_got = err(c.patch(f"/api/runs/{a['id']}", json=body_), 422)["field"]
        assert field_got.split(".")[0] == field
    assert err(c.patch("/api/runs/999999", json={"name": "x"}), 404)["field"] == "run_id"
    anon = httpx.Client(base_url=str(c.base_url), timeout=10)
    assert anon.patch(f"/api/runs/{a['id']}", json={"name": "x"}).status_code == 401
    anon.close()


def test_compare_carries_the_names_and_tags_of_its_runs(c: httpx.Client) -> None:
    a, b, d = create_run(c, seed=13), create_run(c, seed=14), create_run(c, seed=15)
    err(c.patch(f"/api/runs/{a['id']}", json={"name": "first try", "tags": ["legend"]}), 200)
    err(c.patch(f"/api/runs/{b['id']}", json={"tags": ["legend", "b"]}), 200)
    ids = ",".join(str(r["id"]) for r in (a, b, d))
    got = err(c.get("/api/compare", params={"runs": ids}), 200)
    # Only the runs with a name or tags; keys are run ids (strings in JSON).
    assert got["run_labels"] == {str(a["id"]): {"name": "first try", "tags": ["legend"]},
                                 str(b["id"]): {"name": None, "tags": ["b", "legend"]}}
    # A row names every run it holds, evaluated or not (the legends label it by them).
    assert sorted(m for r in got["rows"] for m in r["members"]) == sorted(
        r["id"] for r in (a, b, d))


def test_runs_filter_by_several_states_at_once(c: httpx.Client) -> None:
    done = finished_run(c, seed=18)  # first: its claim takes the oldest queued job
    queued, cancelled = create_run(c, seed=16), create_run(c, seed=17)
    err(c.post(f"/api/runs/{cancelled['id']}/cancel"), 200)

    def ids(*states: str) -> set[int]:
        page = err(c.get("/api/runs", params={"status": list(states), "limit": 500}), 200)
        assert {r["status"] for r in page["items"]} <= set(states)
        return {r["id"] for r in page["items"]}

    mine = {queued["id"], cancelled["id"], done["id"]}
    assert ids("queued", "cancelled") & mine == {queued["id"], cancelled["id"]}
    assert ids("succeeded") & mine == {done["id"]}
    assert ids("queued", "succeeded", "queued") & mine == {queued["id"], done["id"]}
    assert err(c.get("/api/runs", params={"status": ["queued", "paused"]}),
               422)["field"].split(".")[0] == "status"


def test_archive_hides_and_restore_shows_again(c: httpx.Client) -> None:
    run = create_run(c, seed=21)
    assert err(c.post(f"/api/runs/{run['id']}/archive"), 409)["field"] == "run_id"
    c.post(f"/api/runs/{run['id']}/cancel")
    got = err(c.post(f"/api/runs/{run['id']}/archive"), 200)
    assert got["archived"] and got["archived_at"]
    listed = [r["id"] for r in c.get("/api/runs", params={"limit": 500}).json()["items"]]
    assert run["id"] not in listed
    only = [r["id"] for r in c.get("/api/runs", params={"archived": "only"}).json()["items"]]
    assert run["id"] in only
    assert err(c.post(f"/api/runs/{run['id']}/resume"), 409)["field"] == "run_id"
    assert not err(c.post(f"/api/runs/{run['id']}/restore"), 200)["archived"]
    listed = [r["id"] for r in c.get("/api/runs", params={"limit": 500}).json()["items"]]
    assert run["id"] in listed


def test_studies_take_names_tags_notes_archive_and_delete(c: httpx.Client) -> None:
    r = c.post("/api/studies", json={"name": "s23", "tasks": [1], "archs": ["cen"],
                                     "seeds": [1, 2], "total_steps": 400,
                                     "overrides": {"batch_size": 200, "minibatch_size": 64,
                                                   "epochs": 1, "n_envs": 2}})
    study = err(r, 201)
    got = err(c.patch(f"/api/studies/{study['id']}", json={"name": "renamed", "tags": ["a"],
                                                          "notes": "n"}), 200)
    assert (got["name"], got["tags"], got["notes"]) == ("renamed", ["a"], "n")
    assert err(c.patch(f"/api/studies/{study['id']}", json={"name": ""}), 422)["field"] == "name"
    assert err(c.post(f"/api/studies/{study['id']}/archive"), 409)["field"] == "run_id"
    assert err(c.delete(f"/api/studies/{study['id']}"), 409)["field"] == "study_id"
    for run_id in study["run_ids"]:
        c.post(f"/api/runs/{run_id}/cancel")
    assert err(c.post(f"/api/studies/{study['id']}/archive"), 200)["archived"]
    assert study["id"] not in [s["id"] for s in c.get("/api/studies").json()["items"]]
    assert c.get(f"/api/runs/{study['run_ids'][0]}").json()["archived"]
    err(c.post(f"/api/studies/{study['id']}/restore"), 200)
    dry = err(c.delete(f"/api/studies/{study['id']}", params={"dry_run": True}), 200)
    assert dry["deleted"] is False and dry["runs"] == study["run_ids"]
    assert c.get(f"/api/studies/{study['id']}").status_code == 200
    done = err(c.delete(f"/api/studies/{study['id']}"), 200)
    assert done["deleted"] and done["studies"] == [study["id"]]
    assert c.get(f"/api/studies/{study['id']}").status_code == 404
    for run_id in study["run_ids"]:
        assert c.get(f"/api/runs/{run_id}").status_code == 404


# ---------------------------------------------------------------------------- resume


def test_resume_continues_from_the_checkpoint_and_extends(c: httpx.Client) -> None:
    run = create_run(c, seed=31)
    assert err(c.post(f"/api/runs/{run['id']}/resume"), 409)["field"] == "run_id"
    w = ProtocolWorker(c)
    job = claim_own(c, run)
    assert w.upload(job, "checkpoints/latest.pt", b"half", step=200).status_code == 201
    assert w.metrics(job, [{"step": 200, "values": {"a": 1.0}}]).status_code == 200
    assert err(c.post(f"/api/runs/{run['id']}/cancel"), 200)["status"] == "running"
    assert w.heartbeat(job, steps=200).json()["cancel"] is True
    assert w.finish(job, "cancelled", steps=200).status_code == 200
    got = c.get(f"/api/runs/{run['id']}").json()
    assert got["status"] == "cancelled" and got["resume"]["from_step"] == 200
    assert "200" in got["resume"]["detail"]
    for body, status in (({"total_steps": 100}, 422), ({"total_steps": 0}, 422),
                         ({"total_steps": 10**13}, 422), ({"steps": 5}, 422)):
        field = err(c.post(f"/api/runs/{run['id']}/resume", json=body), status)["field"]
        assert field in ("total_steps", "steps")
    got = err(c.post(f"/api/runs/{run['id']}/resume", json={"total_steps": 800}), 200)
    assert got["status"] == "queued" and got["total_steps"] == 800
    assert got["config"]["total_steps"] == 800 and got["error"] is None
    again = claim_own(c, run)
    assert again["checkpoint"]["sha256"] == hashlib.sha256(b"half").hexdigest()
    assert again["run"]["total_steps"] == 800 and again["attempt"] == 2
    assert c.get(f"/api/runs/{run['id']}/metrics", params={"keys": "a"}).json()["a"][
        "steps"] == [200]
    assert w.upload(again, "checkpoints/latest.pt", b"full", step=800).status_code == 201
    assert w.finish(again, "succeeded", steps=800).status_code == 200
    # A finished run resumes only to more steps.
    assert err(c.post(f"/api/runs/{run['id']}/resume"), 409)["field"] == "total_steps"
    got = err(c.post(f"/api/runs/{run['id']}/resume", json={"total_steps": 1200}), 200)
    assert got["status"] == "queued"
    c.post(f"/api/runs/{run['id']}/cancel")


# ---------------------------------------------------------------------------- delete


def test_delete_frees_storage_keeps_shared_content_and_refuses_mistakes(
        c: httpx.Client, svc: ServerProcess) -> None:
    unique = os.urandom(4096)
    run = finished_run(c, content=unique, seed=41)
    other = finished_run(c, content=b"shared-41", seed=42)
    shared = finished_run(c, content=b"shared-41", seed=43)
    blob = svc.data_dir / "artifacts" / "blobs"
    sha = hashlib.sha256(unique).hexdigest()
    assert (blob / sha[:2] / sha).is_file()
    dry = err(c.delete(f"/api/runs/{run['id']}", params={"dry_run": True}), 200)
    assert dry == {**dry, "deleted": False, "runs": [run["id"]], "artifacts": 1,
                   "bytes_freed": 4096, "bytes_kept": 0}
    assert c.get(f"/api/runs/{run['id']}").status_code == 200
    done = err(c.delete(f"/api/runs/{run['id']}"), 200)
    assert done["deleted"] and done["bytes_freed"] == 4096
    assert c.get(f"/api/runs/{run['id']}").status_code == 404
    assert not (blob / sha[:2] / sha).exists()
    # The same content under another run stays.
    report = err(c.delete(f"/api/runs/{other['id']}"), 200)
    assert report["bytes_freed"] == 0 and report["bytes_kept"] == len(b"shared-41")
    assert _ckpt(c, shared["id"])
    shared_sha = hashlib.sha256(b"shared-41").hexdigest()
    assert (blob / shared_sha[:2] / shared_sha).is_file()
    # Refused: a queued or running run; a transfer source in use.
    src = finished_run(c, arch="cd", seed=45)
    live = create_run(c, seed=44)
    assert "cancel it first" in err(c.delete(f"/api/runs/{live['id']}"), 409)["detail"]
    user = create_run(c, task=2, arch="cd", seed=46, llc_from=src["id"])
    detail = err(c.delete(f"/api/runs/{src['id']}"), 409)["detail"]
    assert f"run {user['id']} takes its low level from run {src['id']}" in detail
    assert err(c.delete("/api/runs/999999"), 404)["field"] == "run_id"


def _ckpt(c: httpx.Client, run_id: int) -> int:
    arts = c.get(f"/api/runs/{run_id}/artifacts").json()
    return int(next(a["id"] for a in arts if a["name"] == "checkpoints/latest.pt"))


# ---------------------------------------------------------------------------- the queue


def test_queue_lists_positions_that_claims_follow_and_training_is_not_starved(
        c: httpx.Client, tmp_path: Path) -> None:
    from worker.run.replay import record_random as record

    record(tmp_path / "a.npz", 12, seed=3)
    _, replay = trained_with_replay(c, tmp_path / "a.npz", seed=51)
    first = create_run(c, seed=52)
    videos = [err(c.post("/api/videos", json={"replay_ids": [replay], "width": 64 + 2 * k}),
                  202) for k in range(3)]
    # The per-run cap: a fourth video of this run's replays is refused, naming the field.
    over = err(c.post("/api/videos", json={"replay_ids": [replay], "width": 200}), 429)
    assert over["field"] == "replay_ids" and "at most 3" in over["detail"]
    later = create_run(c, seed=53)
    queue = err(c.get("/api/jobs"), 200)["items"]
    assert [j["state"] for j in queue] == ["queued"] * 5
    assert [j["position"] for j in queue] == [1, 2, 3, 4, 5]
    assert {j["purpose"] for j in queue} == {"train", "video"}
    order = [(j["kind"], j["run_id"] if j["kind"] == "train" else j["video_id"])
             for j in queue]
    # Round-robin between kinds: the training queued before the videos goes within the
    # first two claims and the later one before the last video, whatever kind went last.
    assert order.index(("train", first["id"])) < 2
    assert order.index(("train", later["id"])) < 4
    # Claims follow the listed order.
    claimed = []
    w = ProtocolWorker(c)
    while (j := w.claim()) is not None:
        claimed.append((j["kind"], j["run"]["id"] if j["kind"] == "train"
                        else j["video"]["video_id"]))
        assert w.finish(j, "failed", error="test").status_code == 200
    assert claimed == order
    assert {v["id"] for v in videos} == {i for k, i in order if k == "video"}


def test_cancel_every_kind_leaves_nothing_half_written(c: httpx.Client) -> None:
    run = finished_run(c, seed=61)
    w = ProtocolWorker(c)
    ev = err(c.post(f"/api/runs/{run['id']}/evaluations",
                    json={"episodes": 1, "smoothness": [1.0]}), 201)
    queued = err(c.post(f"/api/runs/{run['id']}/evaluations",
                        json={"episodes": 2, "smoothness": [1.0]}), 201)
    # The per-run cap of evaluations (2 here): a third is refused, naming the field.
    assert err(c.post(f"/api/runs/{run['id']}/evaluations",
                      json={"episodes": 3, "smoothness": [1.0]}), 429)["field"] == "conditions"
    listed = {j["evaluation_id"]: j for j in c.get("/api/jobs", params={"run": run["id"]})
              .json()["items"]}
    job = claim_own(c, run, kind="evaluate")
    assert job["evaluation_id"] == ev["id"]
    name = f"evaluations/{ev['id']}/s1.00_ep0000.npz"
    assert w.upload(job, name, b"partial", kind="replay").status_code == 201
    got = err(c.post(f"/api/jobs/{job['job_id']}/cancel"), 200)
    assert got["state"] == "cancelled" and got["error"] == "cancelled"
    # The worker lost its lease: nothing it sends lands; what it had sent is gone.
    assert w.upload(job, name, b"more", kind="replay").status_code == 409
    assert w.finish(job, "failed", error="late").status_code == 409
    assert c.get(f"/api/evaluations/{ev['id']}").json()["status"] == "cancelled"
    assert [a for a in c.get(f"/api/runs/{run['id']}/artifacts").json()
            if a["evaluation_id"] == ev["id"]] == []
    # A queued one at once; again is no error; an ended job cannot be cancelled.
    qid = listed[queued["id"]]["id"]
    assert err(c.post(f"/api/jobs/{qid}/cancel"), 200)["error"] == "cancelled before it started"
    assert err(c.post(f"/api/jobs/{qid}/cancel"), 200)["state"] == "cancelled"
    train = next(j for j in c.get("/api/jobs", params={"run": run["id"], "state": "succeeded"})
                 .json()["items"] if j["kind"] == "train")
    assert err(c.post(f"/api/jobs/{train['id']}/cancel"), 409)["field"] == "run_id"
    assert err(c.post("/api/jobs/999999/cancel"), 404)["field"] == "job_id"
    # Training: a running job is told on its next heartbeat and keeps its checkpoint.
    live = create_run(c, seed=62)
    tj = claim_own(c, live)
    assert err(c.post(f"/api/jobs/{tj['job_id']}/cancel"), 200)["cancel_requested"] is True
    assert w.heartbeat(tj).json()["cancel"] is True
    assert w.finish(tj, "cancelled").status_code == 200


def test_priorities_reorder_the_queue(c: httpx.Client) -> None:
    a, b = create_run(c, seed=71), create_run(c, seed=72)
    jobs = {j["run_id"]: j for j in c.get("/api/jobs").json()["items"]}
    assert jobs[a["id"]]["position"] < jobs[b["id"]]["position"]
    got = err(c.patch(f"/api/jobs/{jobs[b['id']]['id']}", json={"priority": 5}), 200)
    assert got["priority"] == 5 and got["position"] == 1
    for body in ({"priority": 101}, {"priority": 1.5}, {"priority": "high"}, {}):
        assert err(c.patch(f"/api/jobs/{jobs[b['id']]['id']}", json=body),
                   422)["field"] == "priority"
    w = ProtocolWorker(c)
    first = w.claim()
    assert first is not None and first["run"]["id"] == b["id"]
    assert err(c.patch(f"/api/jobs/{first['job_id']}", json={"priority": 1}),
               409)["field"] == "job_id"
    assert w.finish(first, "failed", error="test").status_code == 200
    assert err(c.get("/api/jobs", params={"state": "bogus"}), 422)["field"].startswith("state")


def test_watch_rollouts_are_capped_per_run(c: httpx.Client) -> None:
    runs = [finished_run(c, seed=81 + k) for k in range(2)]
    ids = [r["id"] for r in runs]
    err(c.post("/api/watch", json={"runs": ids, "weak_factor": 0.5, "condition": "leg_weak"}),
        201)
    over = err(c.post("/api/watch", json={"runs": ids, "weak_factor": 0.4,
                                          "condition": "leg_weak"}), 429)
    assert over["field"] == "runs" and "watch rollouts" in over["detail"]
    purposes = {j["purpose"] for j in c.get("/api/jobs", params={"kind": "evaluate"})
                .json()["items"] if j["run_id"] in ids}
    assert purposes == {"watch"}


def test_gc_reports_then_removes_orphaned_files(svc: ServerProcess, c: httpx.Client) -> None:
    if svc.env["db"] != "sqlite":
        pytest.skip("gc reads the database directly; the SQLite variant covers it")
    kept = finished_run(c, content=b"kept-91", seed=91)
    orphan = svc.data_dir / "artifacts" / "blobs" / "ab" / ("ab" + "0" * 62)
    orphan.parent.mkdir(parents=True, exist_ok=True)
    orphan.write_bytes(b"x" * 1000)

    def gc(*flags: str) -> str:
        out = subprocess.run([sys.executable, "-m", "hddrl", "gc", "--data-dir",
                              str(svc.data_dir), "--min-age-s", "0", *flags],
                             capture_output=True, text=True, timeout=600,
                             env={**os.environ, **{k: v for k, v in svc.env.items()
                                                   if k.startswith("HDDRL_")}})
        assert out.returncode == 0, out.stderr
        return out.stdout

    report = gc("--dry-run")
    assert orphan.name in report and "would free" in report and "1,000" in report
    assert orphan.exists()
    assert "freed" in gc() and not orphan.exists()
    sha = hashlib.sha256(b"kept-91").hexdigest()
    assert (svc.data_dir / "artifacts" / "blobs" / sha[:2] / sha).is_file()
    assert c.get(f"/api/runs/{kept['id']}").status_code == 200


def test_the_launch_estimate_uses_recent_throughput_and_connected_workers(
        c: httpx.Client) -> None:
    import time

    got = err(c.get("/api/estimate", params={"task": 3, "arch": "dc", "total_steps": 1000}), 200)
    assert got["seconds"] is None and "no measurement" in got["detail"]
    run = create_run(c, arch="cc", seed=95)
    job = claim_own(c, run)  # the protocol worker asked for work: it is connected
    time.sleep(1.5)
    w = ProtocolWorker(c)
    assert w.upload(job, "checkpoints/latest.pt", b"cc-95", step=400).status_code == 201
    assert w.finish(job, "succeeded", steps=400).status_code == 200
    got = err(c.get("/api/estimate", params={"task": 1, "arch": "cc", "total_steps": 4000,
                                             "runs": 3}), 200)
    assert got["measured_runs"] == [run["id"]] and got["workers"] >= 1
    speed = got["steps_per_second"]
    assert 0 < speed < 400 / 1.5 * 1.01
    rounds = -(-3 // got["workers"])
    assert got["seconds"] == pytest.approx(rounds * 4000 / speed)
    assert "steps/s" in got["detail"]
    for params, field in (({"task": 1, "arch": "nope", "total_steps": 1}, "arch"),
                          ({"task": 1, "arch": "cc", "total_steps": 0}, "total_steps"),
                          ({"task": 1, "arch": "cc"}, "total_steps")):
        assert err(c.get("/api/estimate", params=params), 422)["field"] == field
