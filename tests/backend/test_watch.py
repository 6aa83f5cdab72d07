"""Watching runs side by side on one draw (issue 15.1), against a real server (a SQLite
file of its own) and a real worker process (``python -m worker.cli worker``): episodes not
recorded are rolled out by evaluation jobs and cached as replays; recorded ones are used
as they are; bad requests are 422s naming the field."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest

from tests.backend.postgres import DATABASES, database_env
from tests.backend.replay_fixtures import claim_own
from tests.backend.server import (
    ProtocolWorker,
    ServerProcess,
    create_run,
    running_server,
    wait_for,
)
from worker.engine.evaluate import episode_seed

pytestmark = pytest.mark.slow


@pytest.fixture
def worker(own_server: ServerProcess, tmp_path: Path) -> Iterator[subprocess.Popen[bytes]]:
    """A worker process, as ``hddrl up`` starts one."""
    log = (tmp_path / "worker.log").open("ab")
    proc = subprocess.Popen(
        [sys.executable, "-m", "worker.cli", "worker", "--server", own_server.url,
         "--token-file", str(own_server.token_file), "--name", "watch-worker"],
        env={**os.environ, "HDDRL_WORK_DIR": str(tmp_path / "work"),
             "HDDRL_CHECKPOINT_INTERVAL_S": "0", "HDDRL_POLL_S": "0.3",
             "HDDRL_LIVE_EVERY": "0"},
        stdout=log, stderr=log)
    try:
        yield proc
    finally:
        proc.kill()
        proc.wait()


def watch_until_ready(c: httpx.Client, watch_id: int, timeout: float) -> dict[str, Any]:
    def ready() -> dict[str, Any] | None:
        w: dict[str, Any] = c.get(f"/api/watch/{watch_id}").json()
        assert w["state"] != "failed", w
        return w if w["state"] == "ready" else None

    result: dict[str, Any] = wait_for(ready, timeout, f"watch {watch_id} to be ready", 0.5)
    return result


def evaluations_of(c: httpx.Client, run_id: int) -> list[dict[str, Any]]:
    evs: list[dict[str, Any]] = c.get(f"/api/runs/{run_id}/evaluations").json()
    return evs


@pytest.mark.timeout(300)
def test_runs_are_rolled_out_on_one_draw_then_cached(
        own_client: httpx.Client, own_server: ServerProcess, tmp_path: Path,
        worker: subprocess.Popen[bytes]) -> None:
    dec = create_run(own_client, arch="dec", seed=1)
    cd = create_run(own_client, arch="cd", seed=2)
    body = {"runs": [dec["id"], cd["id"]], "smoothness": 0.8, "seed": 77}
    r = own_client.post("/api/watch", json=body)
    assert r.status_code == 201, r.text
    w = r.json()
    # Asked for while the runs still train: each waits for its own rollout.
    assert w["task"] == 1 and w["smoothness"] == 0.8 and w["seed"] == 77 and w["episode"] == 0
    assert w["condition"] == {"name": "nominal"} and not w["deterministic"]
    assert [x["run_id"] for x in w["runs"]] == [dec["id"], cd["id"]]
    assert [x["colour"] for x in w["runs"]] == ["#E69F00", "#CC79A7"]  # Dec, C_D
    assert w["viewer_url"] == f"http://127.0.0.1:{own_server.port + 1}/?watch={w['id']}"
    assert w["ready"] == 0 and w["state"] in ("queued", "running")
    assert all(x["replay_id"] is None and x["evaluation_id"] for x in w["runs"])

    done = watch_until_ready(own_client, w["id"], 240)
    assert done["ready"] == 2
    replays = [own_client.get(f"/api/replays/{x['replay_id']}").json() for x in done["runs"]]
    for x, rp in zip(done["runs"], replays, strict=True):
        assert rp["run_id"] == x["run_id"] and rp["arch"] == x["arch"]
        assert rp["evaluation_id"] == x["evaluation_id"] and rp["episode"] == 0
        assert x["length"] == rp["length"] > 0 and x["return"] == pytest.approx(rp["return"])
        assert x["success"] == rp["success"] and x["fell"] == rp["fell"]
        assert x["power"] is not None
    # One draw: the same terrain, start pose and target for both robots.
    assert replays[0]["seed"] == replays[1]["seed"] == episode_seed(77, 0.8, 0)
    assert replays[0]["target_xy"] == replays[1]["target_xy"]
    assert np.allclose(replays[0]["qpos"][0], replays[1]["qpos"][0], atol=1e-5)
    assert replays[0]["terrain"] == replays[1]["terrain"]

    # The rollouts are evaluations of one episode, marked, and left out of Compare.
    for x in done["runs"]:
        (ev,) = evaluations_of(own_client, x["run_id"])
        assert ev["config"]["purpose"] == "watch" and ev["config"]["episodes"] == 1
        assert ev["config"]["smoothness"] == [0.8] and ev["config"]["seed"] == 77
    table = own_client.get("/api/compare", params={"runs": f"{dec['id']},{cd['id']}"}).json()
    assert table["rows"] == [] or all(not row["runs"] for row in table["rows"])

    # Asking again: the same watch at once, nothing queued.
    again = own_client.post("/api/watch", json=body)
    assert again.status_code == 200 and again.json()["id"] == w["id"]
    assert again.json()["state"] == "ready"
    # Another watch of the same draw (other order) reuses the cached replays.
    other = own_client.post("/api/watch", json={**body, "runs": [cd["id"], dec["id"]]}).json()
    assert other["id"] != w["id"] and other["state"] == "ready"
    assert [x["replay_id"] for x in other["runs"]] == [x["replay_id"] for x in
                                                       reversed(done["runs"])]
    assert all(len(evaluations_of(own_client, i)) == 1 for i in (dec["id"], cd["id"]))

    # A paired evaluation the user queued records episodes a watch then uses as they are.
    ev = own_client.post(f"/api/runs/{dec['id']}/evaluations",
                json={"episodes": 2, "smoothness": [0.6], "seed": 5}).json()
    wait_for(lambda: own_client.get(f"/api/evaluations/{ev['id']}").json()["status"] == "succeeded",
             120, "the paired evaluation", 0.5)
    third = create_run(own_client, arch="dec", seed=3)
    second = own_client.post("/api/watch", json={"runs": [dec["id"], third["id"]],
                                                "smoothness": 0.6, "seed": 5,
                                                "episode": 1}).json()
    assert second["runs"][0]["state"] == "ready"
    assert second["runs"][0]["evaluation_id"] == ev["id"]
    assert second["runs"][1]["state"] != "ready"
    assert second["runs"][1]["colour"] != second["runs"][0]["colour"]  # two Dec robots
    ready = watch_until_ready(own_client, second["id"], 180)
    rollout = evaluations_of(own_client, third["id"])[0]["config"]
    assert rollout["episodes"] == 2 and rollout["purpose"] == "watch"  # episodes 0 and 1
    seeds = {own_client.get(f"/api/replays/{x['replay_id']}").json()["seed"] for x in ready["runs"]}
    assert seeds == {episode_seed(5, 0.6, 1)}


@pytest.fixture(scope="module")
def three(own_server: ServerProcess) -> dict[str, int]:
    """Two queued runs of Task 1 and one of Task 2."""
    with own_server.client() as c:
        return {"a": create_run(c, arch="cen", seed=11)["id"],
                "b": create_run(c, arch="dd", seed=12)["id"],
                "task2": create_run(c, task=2, arch="cen", seed=13)["id"]}


@pytest.mark.parametrize(("change", "status", "field", "words"), [
    ({"runs": ["A", "TASK2"]}, 409, "runs", "one task"),
    ({"runs": [1, 2, 3, 4, 5]}, 422, "runs", "at most 4"),
    ({"runs": [1]}, 422, "runs", "at least 2"),
    ({"runs": ["A", "A"]}, 422, "runs", "at most once"),
    ({"runs": ["A", 999_999]}, 404, "runs", "run 999999 does not exist"),
    ({"seed": -1}, 422, "seed", "greater than or equal to 0"),
    ({"seed": 2**31}, 422, "seed", "less than or equal"),
    ({"seed": "7"}, 422, "seed", "integer"),
    ({"smoothness": 1.5}, 422, "smoothness", "less than or equal to 1"),
    ({"episode": 20}, 422, "episode", "less than or equal to 19"),
    ({"condition": "windy"}, 422, "condition", "leg_disabled"),
    ({"colour": "red"}, 422, "colour", "Extra inputs"),
])
def test_bad_watches_are_422s_naming_the_field(own_client: httpx.Client, three: dict[str, int],
                                               change: dict[str, Any], status: int,
                                               field: str, words: str) -> None:
    named = {"A": three["a"], "TASK2": three["task2"]}
    body: dict[str, Any] = {"runs": [three["a"], three["b"]], **change}
    body["runs"] = [named.get(x, x) if isinstance(x, str) else x for x in body["runs"]]
    r = own_client.post("/api/watch", json=body)
    assert r.status_code == status, r.text
    err = r.json()
    assert err["field"] == field and words in err["detail"], err


def test_watches_need_the_token_and_exist(own_server: ServerProcess,
                                          own_client: httpx.Client) -> None:
    a, b = create_run(own_client, seed=21), create_run(own_client, arch="dec", seed=22)
    with own_server.client(auth=False) as anon:
        r = anon.post("/api/watch", json={"runs": [a["id"], b["id"]]})
        assert r.status_code == 401
    r = own_client.get("/api/watch/999999")
    assert r.status_code == 404 and r.json()["field"] == "watch_id"


def test_a_failed_rollout_shows_and_is_queued_again(own_client: httpx.Client) -> None:
    """Through the worker protocol: a rollout that fails fails the watch, with its error;
    asking again queues it again. Runs that can never be rolled out are refused."""
    w = ProtocolWorker(own_client, "watch-protocol")
    runs = [create_run(own_client, arch="dd", seed=30 + k) for k in range(4)]
    for run in runs:
        w.complete_training(claim_own(own_client, run))
    body = {"runs": [r["id"] for r in runs], "seed": 4}
    first = own_client.post("/api/watch", json=body).json()
    shades = [x["colour"] for x in first["runs"]]  # four D_D robots: D_D's colour, shaded
    assert shades[0] == "#D55E00" and len(set(shades)) == 4
    job = claim_own(own_client, runs[0], kind="evaluate")
    assert job["evaluation_config"]["purpose"] == "watch"
    assert w.finish(job, "failed", error="RuntimeError: boom").status_code == 200
    failed = own_client.get(f"/api/watch/{first['id']}").json()
    assert failed["state"] == "failed" and failed["runs"][0]["state"] == "failed"
    assert "boom" in failed["runs"][0]["detail"]
    assert [x["state"] for x in failed["runs"][1:]] == ["queued"] * 3
    again = own_client.post("/api/watch", json=body)
    assert again.status_code == 200 and again.json()["id"] == first["id"]
    retry = again.json()["runs"][0]
    assert retry["state"] == "queued"
    assert retry["evaluation_id"] != first["runs"][0]["evaluation_id"]
    assert again.json()["runs"][1]["evaluation_id"] == first["runs"][1]["evaluation_id"]

    cancelled = create_run(own_client, arch="dec", seed=40)
    assert own_client.post(f"/api/runs/{cancelled['id']}/cancel").status_code == 200
    r = own_client.post("/api/watch", json={"runs": [runs[0]["id"], cancelled["id"]], "seed": 4})
    assert r.status_code == 409 and r.json()["field"] == "runs"
    assert "cancelled" in r.json()["detail"]


@pytest.fixture(params=DATABASES)
def each_database(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[ServerProcess]:
    """A service on SQLite, then one on PostgreSQL."""
    with running_server(tmp_path / "svc" / "data", **database_env(request)) as server:
        yield server


def test_requests_at_once_make_one_watch_and_one_rollout_per_run(
        each_database: ServerProcess) -> None:
    server = each_database
    with server.client() as c:
        w = ProtocolWorker(c, "watch-race")
        runs = [create_run(c, arch=arch, seed=50) for arch in ("cen", "dec")]
        for run in runs:
            w.complete_training(claim_own(c, run))
        body = {"runs": [r["id"] for r in runs], "smoothness": 0.6, "seed": 9}

        def ask(_: int) -> tuple[int, int]:
            with server.client() as own:
                r = own.post("/api/watch", json=body)
                return r.status_code, int(r.json().get("id", 0))

        with ThreadPoolExecutor(8) as pool:
            answers = list(pool.map(ask, range(8)))
        assert sorted(code for code, _ in answers) == [200] * 7 + [201], answers
        assert len({i for _, i in answers}) == 1
        for run in runs:
            assert len(evaluations_of(c, run["id"])) == 1
