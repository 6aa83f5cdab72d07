"""Replays against a real server: record in the real env, store through the worker
protocol, load through the API, replay through the viewer's forward kinematics; and live
episodes recorded by a real worker while it trains."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest

from backend.viewer.episode import build_episode
from tests.backend.replay_fixtures import Recorded, claim_own, live_run, record_episode
from tests.backend.server import ProtocolWorker, ServerProcess, create_run
from worker.engine.evaluate import episode_seed
from worker.service.loop import Worker
from worker.service.options import WorkerOptions

pytestmark = pytest.mark.slow


def evaluated(c: httpx.Client, rec: Recorded) -> tuple[dict[str, Any], int]:
    """A run evaluated by a (protocol) worker that uploaded ``rec`` as its one episode."""
    task, s = rec.meta["task"], rec.meta["smoothness"]
    run = create_run(c, task=task, seed=100 + task)
    w = ProtocolWorker(c)
    w.complete_training(claim_own(c, run))
    ev = c.post(f"/api/runs/{run['id']}/evaluations",
                json={"episodes": 1, "smoothness": [s]}).json()
    job = claim_own(c, run, kind="evaluate")
    name = f"evaluations/{ev['id']}/s{s:.2f}_ep0000.npz"
    assert w.upload(job, name, rec.path.read_bytes(), kind="replay").status_code == 201
    episode = {k: rec.meta[k] for k in ("smoothness", "index", "return", "success", "length")}
    r = w.finish(job, "succeeded", result={"terrains": {str(s): {"episodes": 1}},
                                           "episodes": [{**episode, "power": 1.0}]})
    assert r.status_code == 200, r.text
    return run, ev["id"]


@pytest.mark.parametrize(("task", "smoothness"), [(1, 0.8), (3, 0.6)])
def test_round_trip_reproduces_the_recorded_body_positions(
        own_client: httpx.Client, own_server: ServerProcess, tmp_path: Path, task: int,
        smoothness: float) -> None:
    rec = record_episode(tmp_path, task, smoothness, seed=31 + task, steps=60)
    run, ev_id = evaluated(own_client, rec)
    (item,) = own_client.get(f"/api/runs/{run['id']}/replays").json()
    assert item["source"] == "evaluation" and item["evaluation_id"] == ev_id
    assert item["smoothness"] == smoothness and item["episode"] == 0 and item["task"] == task
    assert item["viewer_url"] == (f"http://127.0.0.1:{own_server.port + 1}/?replay={item['id']}"
                                  f"&run={run['id']}")

    replay = own_client.get(f"/api/replays/{item['id']}").json()
    frames = len(rec.xpos)
    assert np.asarray(replay["qpos"]).shape == (frames, 15)
    assert len(replay["power"]) == len(replay["actions"]) == frames - 1
    assert replay["target_xy"] == pytest.approx(rec.meta["target_xy"])
    assert replay["terrain"] == {"task": task, "smoothness": smoothness, "seed": 31 + task,
                                 "nrow": 400, "ncol": 4000, "size_x": 400.0, "size_y": 40.0,
                                 "elevation_z": 2.4}

    episode = build_episode(replay)  # a fresh model, the qpos as float32 through JSON
    np.testing.assert_allclose(episode.xpos, rec.xpos, atol=2e-4)
    sign = np.sign(np.sum(episode.xquat * rec.xquat, axis=-1, keepdims=True))
    np.testing.assert_allclose(episode.xquat * sign, rec.xquat, atol=2e-4)
    # The drawn terrain is the episode's exact height field, rebuilt from its seed.
    v = episode.terrain.vertices[:: max(1, len(episode.terrain.vertices) // 300)]
    ground = [rec.env.ground_height(float(x), float(y)) for x, y, _ in v]
    np.testing.assert_allclose(v[:, 2], ground, atol=1e-4)
    assert np.ptp(v[:, 2]) > 0.01  # not flat


def test_lists_put_live_first_and_survive_unreadable_files(own_client: httpx.Client,
                                                           tmp_path: Path) -> None:
    recs = [record_episode(tmp_path, 1, 1.0, seed=s, steps=10) for s in (1, 2)]
    run, _ = live_run(own_client, 1, recs)
    # A second run, to check the filter.
    job = claim_own(own_client, create_run(own_client, seed=77))
    w = ProtocolWorker(own_client)
    assert w.upload(job, "live/00.npz", b"not a zip", kind="replay").status_code == 201

    items = own_client.get(f"/api/runs/{run['id']}/replays").json()
    assert [i["name"] for i in items] == ["live/01.npz", "live/00.npz"]  # newest first
    assert [i["step"] for i in items] == [800, 400] and items[0]["seed"] == 2
    assert own_client.get(f"/api/runs/{run['id']}/replays",
                 params={"source": "evaluation"}).json() == []
    assert len(own_client.get(f"/api/runs/{run['id']}/replays", params={"limit": 1}).json()) == 1

    (bad,) = own_client.get(f"/api/runs/{job['run']['id']}/replays").json()
    assert bad["source"] == "live" and bad["success"] is None and bad["task"] is None
    r = own_client.get(f"/api/replays/{bad['id']}")
    assert r.status_code == 409 and "not a readable replay" in r.json()["detail"]
    assert own_client.get("/api/replays/999999").status_code == 404
    assert own_client.get(f"/api/runs/{run['id'] + 1000}/replays").status_code == 404


def test_a_replay_that_unpacks_to_too_much_is_refused_unread(own_client: httpx.Client,
                                                               tmp_path: Path) -> None:
    rec = record_episode(tmp_path, 1, 1.0, seed=5, steps=10)
    with np.load(rec.path, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["qpos"] = np.zeros((2_000_000, arrays["qpos"].shape[1]), np.float32)  # 120 MB
    bomb = tmp_path / "bomb.npz"
    np.savez_compressed(bomb, **arrays)
    assert bomb.stat().st_size < 1_000_000
    job = claim_own(own_client, create_run(own_client, seed=78))
    w = ProtocolWorker(own_client)
    assert w.upload(job, "live/00.npz", bomb.read_bytes(), kind="replay").status_code == 201
    (item,) = own_client.get(f"/api/runs/{job['run']['id']}/replays").json()
    assert item["task"] == 1  # the small meta is still read for the list
    r = own_client.get(f"/api/replays/{item['id']}")
    assert r.status_code == 409 and "HDDRL_MAX_REPLAY_BYTES" in r.json()["detail"]
    assert len(r.content) < 1000


def test_watch_redirects_to_the_viewer(own_server: ServerProcess) -> None:
    with own_server.client(auth=False) as anon:
        r = anon.get("/api/viewer", params={"run": 3, "evaluation": 5, "terrain": 0.8,
                                            "episode": 2})
        assert r.status_code == 307
        assert r.headers["location"] == (f"http://127.0.0.1:{own_server.port + 1}/?run=3"
                                         "&evaluation=5&terrain=0.8&episode=2")
        assert anon.get("/api/viewer", params={"terrain": 2}).status_code == 422
        r = anon.get("/api/viewer", params={"watch": 4, "play": 0, "frame": 9})
        assert r.headers["location"] == (f"http://127.0.0.1:{own_server.port + 1}/?watch=4"
                                         "&frame=9&play=0")


def test_a_training_worker_uploads_live_episodes(own_client: httpx.Client,
                                                 own_server: ServerProcess,
                                                 tmp_path: Path) -> None:
    run = create_run(own_client, seed=5, total_steps=400)  # two iterations of the tiny config
    opts = WorkerOptions(server=own_server.url, token=own_server.token, name="live",
                         work_dir=tmp_path,
                         checkpoint_interval_s=0.0, poll_s=0.2, live_every=1)
    assert Worker(opts).run(max_jobs=1) == 0  # the real job loop, in this process
    assert own_client.get(f"/api/runs/{run['id']}").json()["status"] == "succeeded"

    live = own_client.get(f"/api/runs/{run['id']}/replays", params={"source": "live"}).json()
    assert [i["name"] for i in live] == ["live/02.npz", "live/01.npz"]
    assert live[0]["step"] > live[1]["step"] > 0
    newest = own_client.get(f"/api/replays/{live[0]['id']}").json()
    assert newest["task"] == 1 and newest["arch"] == "cen"
    assert np.asarray(newest["qpos"]).shape == (newest["length"] + 1, 15)
    # Seeded by the iteration: a new terrain, start and target each time.
    assert newest["seed"] == episode_seed(2, 1.0, 0) != live[1]["seed"]
    assert not list((tmp_path / f"run-{run['id']}").glob(".live/*/*.npz"))  # cleaned up
