"""Videos against a real server (its own SQLite file and HTTP port) and a real worker:
replays recorded in the real env and stored through the worker protocol; the worker renders
them offscreen in a child process (MuJoCo, EGL) and uploads an MP4 and a GIF preview."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

import httpx
import pytest
from PIL import Image

from tests.backend.replay_fixtures import claim_own, trained_with_replay
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, wait_for
from worker.engine.evaluate import episode_seed
from worker.render.encode import probe_mp4
from worker.run.replay import record_random as record
from worker.service.loop import Worker
from worker.service.options import WorkerOptions

pytestmark = pytest.mark.slow

SIZE = {"width": 192, "height": 144}


@pytest.fixture(scope="module")
def replays(own_server: ServerProcess, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A finished run with four live replays: a, b (one draw, 60 and 40 steps), other
    (another seed) and broken (not a replay file)."""
    tmp = tmp_path_factory.mktemp("eps")
    record(tmp / "a.npz", 60, seed=3, action_seed=1)
    record(tmp / "b.npz", 40, seed=3, action_seed=2)
    record(tmp / "other.npz", 10, seed=4)
    (tmp / "broken.npz").write_bytes(b"not a zip file")
    with own_server.client() as c:
        run = create_run(c, seed=77)
        job = claim_own(c, run)
        w = ProtocolWorker(c)
        for slot, name in enumerate(("a", "b", "other", "broken")):
            r = w.upload(job, f"live/{slot:02d}.npz", (tmp / f"{name}.npz").read_bytes(),
                         kind="replay", step=slot + 1)
            assert r.status_code == 201, r.text
        w.complete_training(job)
        items = c.get(f"/api/runs/{run['id']}/replays").json()
    ids = {i["name"]: i["id"] for i in items}
    return {"run": run, "a": ids["live/00.npz"], "b": ids["live/01.npz"],
            "other": ids["live/02.npz"], "broken": ids["live/03.npz"]}


def work(svc: ServerProcess, tmp: Path, jobs: int) -> threading.Thread:
    """The real job loop in a thread, for ``jobs`` jobs."""
    opts = WorkerOptions(server=svc.url, token=svc.token, name="renderer", work_dir=tmp,
                         poll_s=0.2)
    thread = threading.Thread(target=Worker(opts).run, args=(jobs,), daemon=True)
    thread.start()
    return thread


def follow(c: httpx.Client, video_id: int, thread: threading.Thread) -> list[dict[str, Any]]:
    """Every state of the video seen while the worker renders it (polled)."""
    seen = []
    while thread.is_alive():
        seen.append(c.get(f"/api/videos/{video_id}").json())
        thread.join(0.1)
    seen.append(c.get(f"/api/videos/{video_id}").json())
    return seen


def test_a_replay_exports_as_mp4_and_gif(own_client: httpx.Client, own_server: ServerProcess,
                                         replays: dict[str, Any], tmp_path: Path) -> None:
    rid = replays["a"]
    r = own_client.post(f"/api/replays/{rid}/video", json=SIZE)
    assert r.status_code == 202, r.text
    video = r.json()
    assert video["status"] == "queued" and video["replay_ids"] == [rid]
    assert video["video_url"] is None
    again = own_client.post(f"/api/replays/{rid}/video", json=SIZE)  # idempotent
    assert again.status_code == 202 and again.json()["id"] == video["id"]
    assert own_client.get(f"/api/replays/{rid}").json()["video"]["id"] == video["id"]

    seen = follow(own_client, video["id"], work(own_server, tmp_path, 1))
    done = seen[-1]
    assert done["status"] == "succeeded", done
    assert (done["frames_done"], done["frames_total"], done["progress"]) == (61, 61, 1.0)
    assert any(s["status"] == "running" for s in seen)
    progress = [s["frames_done"] for s in seen]
    assert progress == sorted(progress)

    # Done: the same request answers 200 with the files; the replay links them.
    r = own_client.post(f"/api/replays/{rid}/video", json=SIZE)
    assert r.status_code == 200 and r.json()["id"] == video["id"]
    replay = own_client.get(f"/api/replays/{rid}").json()
    assert replay["video_url"] == f"/api/videos/{video['id']}/video.mp4" == done["video_url"]
    assert replay["gif_url"] == f"/api/videos/{video['id']}/preview.gif"
    listed = {i["id"]: i
              for i in own_client.get(f"/api/runs/{replays['run']['id']}/replays").json()}
    assert listed[rid]["video_url"] == replay["video_url"]
    assert listed[replays["b"]]["video_url"] is None

    mp4 = own_client.get(done["video_url"])
    assert mp4.status_code == 200 and mp4.headers["content-type"] == "video/mp4"
    (tmp_path / "v.mp4").write_bytes(mp4.content)
    assert probe_mp4(tmp_path / "v.mp4") == (61, 192, 144)
    gif = own_client.get(done["gif_url"])
    assert gif.headers["content-type"] == "image/gif"
    (tmp_path / "v.gif").write_bytes(gif.content)
    with Image.open(tmp_path / "v.gif") as im:
        assert im.n_frames == 31 and im.size == (240, 180)
    # Stored as artifacts of the run (content-addressed like every artifact).
    arts = {a["name"]: a
            for a in own_client.get(f"/api/runs/{replays['run']['id']}/artifacts").json()}
    mp4_art = arts[f"videos/{video['id']}.mp4"]
    assert mp4_art["kind"] == "video" and mp4_art["id"] == done["mp4_artifact_id"]
    assert own_client.get(f"/api/artifacts/{mp4_art['id']}").content == mp4.content

    # Another look (colours) is another video; so is the default size.
    other = own_client.post(f"/api/replays/{rid}/video",
                            json={**SIZE, "colors": ["#ff00ff"]}).json()
    assert other["id"] != video["id"] and other["status"] == "queued"


def test_replays_of_one_draw_export_side_by_side(own_client: httpx.Client,
                                                 own_server: ServerProcess,
                                                 replays: dict[str, Any],
                                                 tmp_path: Path) -> None:
    # The previous test left one video queued (the coloured one): render both.
    body = {"replay_ids": [replays["a"], replays["b"]], "colors": ["#ff00ff", "#00ffff"],
            **SIZE}
    r = own_client.post("/api/videos", json=body)
    assert r.status_code == 202, r.text
    video = r.json()
    done = follow(own_client, video["id"], work(own_server, tmp_path, 2))[-1]
    assert done["status"] == "succeeded", done
    assert done["frames_total"] == 61  # the longer episode; the other robot stands
    (tmp_path / "v.mp4").write_bytes(own_client.get(done["video_url"]).content)
    assert probe_mp4(tmp_path / "v.mp4") == (61, 192, 144)
    # A side-by-side video is not "the" video of either replay.
    assert own_client.get(f"/api/replays/{replays['b']}").json()["video"] is None


def test_bad_requests_name_the_problem(own_client: httpx.Client, own_server: ServerProcess,
                                       replays: dict[str, Any]) -> None:
    def refused(method: str, path: str, status: int, words: str, **kw: Any) -> None:
        r = own_client.request(method, path, **kw)
        assert r.status_code == status, (path, r.status_code, r.text)
        assert words in r.json()["detail"], r.text

    a, b = replays["a"], replays["b"]
    refused("POST", "/api/replays/999999/video", 404, "replay 999999 does not exist")
    checkpoint = next(x["id"] for x in own_client.get(
        f"/api/runs/{replays['run']['id']}/artifacts").json() if x["kind"] == "checkpoint")
    refused("POST", f"/api/replays/{checkpoint}/video", 404, "does not exist")
    refused("POST", f"/api/replays/{replays['broken']}/video", 409, "not a readable replay")
    refused("POST", "/api/videos", 422, "another draw",
            json={"replay_ids": [a, replays["other"]]})
    refused("POST", "/api/videos", 422, "at most once", json={"replay_ids": [a, a]})
    refused("POST", "/api/videos", 422, "2 colours for 1 replays",
            json={"replay_ids": [a], "colors": ["#000000", "#ffffff"]})
    r = own_client.post("/api/videos", json={"replay_ids": [a, b], "width": 191})
    assert r.status_code == 422 and "width" in r.text
    refused("GET", "/api/videos/999999", 404, "video 999999 does not exist")
    with own_server.client(auth=False) as anon:
        assert anon.post(f"/api/replays/{a}/video").status_code == 401

    # A video not rendered yet has no file. Kinds take turns (docs/choices.md, "Fair
    # claiming"): of a queued training and a video, two claims take both, in either order;
    # progress reports go to video jobs only.
    older = create_run(own_client, seed=78)
    video = own_client.post(f"/api/replays/{b}/video").json()
    refused("GET", f"/api/videos/{video['id']}/video.mp4", 409, "queued")
    w = ProtocolWorker(own_client, "manual")
    both = {j["kind"]: j for j in (w.claim(), w.claim()) if j is not None}
    job, train = both["video"], both["train"]
    assert train["run"]["id"] == older["id"]
    assert job["video"]["video_id"] == video["id"]
    assert [x["id"] for x in job["video"]["replays"]] == [b]
    r = own_client.post(f"/api/worker/jobs/{job['job_id']}/progress",
               json={"lease": job["lease"], "frames_done": 10, "frames_total": 41})
    assert r.status_code == 204, r.text
    now = own_client.get(f"/api/videos/{video['id']}").json()
    assert (now["status"], now["frames_done"], now["frames_total"]) == ("running", 10, 41)
    refused("GET", f"/api/videos/{video['id']}/preview.gif", 409, "10 of 41 frames")
    # Finishing without the files is refused; a failure is shown and a new request requeues.
    refused("POST", f"/api/worker/jobs/{job['job_id']}/finish", 409, "upload videos/",
            json={"lease": job["lease"], "outcome": "succeeded"})
    assert w.finish(job, "failed", error="no GL here").status_code == 200
    failed = own_client.get(f"/api/videos/{video['id']}").json()
    assert failed["status"] == "failed" and failed["error"] == "no GL here"
    again = own_client.post(f"/api/replays/{b}/video").json()
    assert again["id"] == video["id"] and again["status"] == "queued"
    job = w.claim()
    assert job is not None and job["kind"] == "video"
    refused("POST", f"/api/worker/jobs/{train['job_id']}/progress", 422, "not a video job",
            json={"lease": train["lease"], "frames_done": 1, "frames_total": 2})
    for j in (job, train):
        assert w.finish(j, "failed", error="test over").status_code == 200


def test_a_side_by_side_watch_exports_in_its_colours(own_client: httpx.Client,
                                                     own_server: ServerProcess,
                                                     tmp_path: Path) -> None:
    # Two trained runs watched on one draw; their rollouts are played here by hand (the
    # episodes recorded in the real env on the draw the watch names), then rendered.
    runs = [create_run(own_client, arch="dec", seed=81), create_run(own_client, arch="cd", seed=82)]
    w = ProtocolWorker(own_client, "rollouts")
    for run in runs:
        w.complete_training(claim_own(own_client, run))
    watch = own_client.post("/api/watch", json={"runs": [r["id"] for r in runs], "smoothness": 1.0,
                                       "seed": 77}).json()
    r = own_client.post(f"/api/watch/{watch['id']}/video", json=SIZE)
    assert r.status_code == 409 and "once every episode is ready" in r.json()["detail"], r.text
    for k, (run, entry) in enumerate(zip(runs, watch["runs"], strict=True)):
        job = claim_own(own_client, run, kind="evaluate")
        meta = record(tmp_path / f"w{k}.npz", 20 + 10 * k, smoothness=1.0,
                      seed=episode_seed(77, 1.0, 0), action_seed=k)
        name = f"evaluations/{entry['evaluation_id']}/s1.00_ep0000.npz"
        assert w.upload(job, name, (tmp_path / f"w{k}.npz").read_bytes(),
                        kind="replay").status_code == 201
        episode = {"smoothness": 1.0, "index": 0, "return": 0.0, "success": False,
                   "length": meta["length"], "power": 1.0}
        assert w.finish(job, "succeeded", result={"terrains": {"1.0": {"episodes": 1}},
                                                  "episodes": [episode]}).status_code == 200
    ready = own_client.get(f"/api/watch/{watch['id']}").json()
    assert ready["state"] == "ready", ready

    r = own_client.post(f"/api/watch/{watch['id']}/video", json=SIZE)
    assert r.status_code == 202, r.text
    video = r.json()
    assert video["replay_ids"] == [x["replay_id"] for x in ready["runs"]]
    assert video["settings"]["colors"] == [x["colour"] for x in ready["runs"]]
    same = own_client.post("/api/videos", json={"replay_ids": video["replay_ids"],
                                       "colors": video["settings"]["colors"], **SIZE}).json()
    assert same["id"] == video["id"]  # the same view, however it is asked for
    done = follow(own_client, video["id"], work(own_server, tmp_path, 1))[-1]
    assert done["status"] == "succeeded", done
    (tmp_path / "w.mp4").write_bytes(own_client.get(done["video_url"]).content)
    assert probe_mp4(tmp_path / "w.mp4") == (31, 192, 144)


def test_a_cancelled_video_stops_its_worker_within_frames(
        own_client: httpx.Client, own_server: ServerProcess, tmp_path: Path) -> None:
    # A long replay (3001 frames); cancelled once the worker has reported frames.
    record(tmp_path / "long.npz", 3000, seed=5)
    run, rid = trained_with_replay(own_client, tmp_path / "long.npz", seed=78)
    video = own_client.post(f"/api/replays/{rid}/video", json=SIZE).json()
    thread = work(own_server, tmp_path / "work", 1)
    wait_for(lambda: own_client.get(f"/api/videos/{video['id']}").json()["frames_done"] > 0,
             120, "the first rendered frames", 0.1)
    vjob = next(j for j in own_client.get("/api/jobs", params={"run": run["id"]}).json()[
        "items"] if j["video_id"] == video["id"])
    assert own_client.post(f"/api/jobs/{vjob['id']}/cancel").json()["state"] == "cancelled"
    thread.join(60)
    assert not thread.is_alive()  # the worker dropped the render, it did not finish it
    got = own_client.get(f"/api/videos/{video['id']}").json()
    assert got["status"] == "cancelled" and got["video_url"] is None
    assert got["frames_done"] < got["frames_total"] // 2, got
    names = {a["name"] for a in own_client.get(f"/api/runs/{run['id']}/artifacts").json()}
    assert not any(n.startswith("videos/") for n in names), names
