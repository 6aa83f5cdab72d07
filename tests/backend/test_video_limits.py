"""Videos that no worker should render (issue 24.3-24.5): frames x pixels bounded by an
operator's limit, and replays the API refuses to read refused for videos too, at
``POST /api/videos`` and again by the worker before it inflates anything (a replay's content
can change after the video was asked for: a live slot is overwritten). Small planted files;
nothing allocates the sizes they declare."""

from __future__ import annotations

import threading
from pathlib import Path
from typing import Any

import httpx

from tests.backend.replay_fixtures import claim_own
from tests.backend.server import ProtocolWorker, create_run, running_server, wait_for
from tests.planted_replays import forged_header, planted_replay, zip_bomb
from worker.service.loop import Worker
from worker.service.options import WorkerOptions


def _replays(c: httpx.Client, job: dict[str, Any], files: dict[str, Path]) -> dict[str, int]:
    w = ProtocolWorker(c)
    for slot, path in enumerate(files.values()):
        r = w.upload(job, f"live/{slot:02d}.npz", path.read_bytes(), kind="replay")
        assert r.status_code == 201, r.text
    items = {i["name"]: i["id"] for i in c.get(f"/api/runs/{job['run']['id']}/replays").json()}
    return {name: items[f"live/{slot:02d}.npz"] for slot, name in enumerate(files)}


def test_videos_are_bounded_and_unreadable_replays_refused(tmp_path: Path) -> None:
    good = planted_replay(tmp_path / "good.npz")
    files = {"good": good, "long": planted_replay(tmp_path / "long.npz", steps=20_000),
             "forged": forged_header(tmp_path / "forged.npz", good),
             "bomb": zip_bomb(tmp_path / "bomb.npz", good, mib=80)}
    with running_server(tmp_path / "data") as server, server.client() as c:
        job = claim_own(c, create_run(c, seed=2424))
        ids = _replays(c, job, files)

        def video(replay: str, **look: Any) -> httpx.Response:
            return c.post("/api/videos", json={"replay_ids": [ids[replay]], **look})

        # 20,000 frames at 1920x1080: 41 G pixels, an hour of a worker. Refused, naming the
        # field and the limit; at the default resolution (3.5 G) it is within it.
        r = video("long", width=1920, height=1080)
        assert r.status_code == 422 and r.json()["field"] == "width", r.text
        assert "20,001 frames at 1920x1080" in r.json()["detail"]
        assert "at most 4,000,000,000 (HDDRL_MAX_VIDEO_PIXELS)" in r.json()["detail"]
        assert video("long").status_code == 202  # queued
        # What GET /api/replays/{id} refuses (409, with the reason) is no video either.
        for name, why in (("forged", "declares shape (4294967296, 15)"),
                          ("bomb", "unpacks to")):
            assert c.get(f"/api/replays/{ids[name]}").status_code == 409
            r = video(name)
            assert r.status_code == 409 and why in r.json()["detail"], (name, r.text)
        assert c.get("/api/jobs", params={"kind": "video"}).json()["total"] == 1


def test_the_worker_checks_the_replay_it_fetched_before_inflating(tmp_path: Path) -> None:
    """The API accepted the video of a good replay; the live slot is then overwritten with
    a forged one, and a real worker claims the job: it fails at once, saying why."""
    good = planted_replay(tmp_path / "good.npz")
    forged = forged_header(tmp_path / "forged.npz", good)
    with running_server(tmp_path / "data") as server, server.client() as c:
        job = claim_own(c, create_run(c, seed=2425))
        ids = _replays(c, job, {"good": good})
        r = c.post("/api/videos", json={"replay_ids": [ids["good"]]})
        assert r.status_code == 202, r.text
        video = r.json()
        w = ProtocolWorker(c)
        r = w.upload(job, "live/00.npz", forged.read_bytes(), kind="replay")
        assert r.status_code == 201, r.text
        opts = WorkerOptions(server=server.url, token=server.token, name="renderer",
                             work_dir=tmp_path / "work", poll_s=0.2)
        thread = threading.Thread(target=Worker(opts).run, args=(1,), daemon=True)
        thread.start()
        thread.join(300)
        assert not thread.is_alive()
        done = wait_for(lambda: (v := c.get(f"/api/videos/{video['id']}").json())["status"]
                        in ("failed", "succeeded") and v, 30, "the video job to end")
        assert done["status"] == "failed", done
        assert "declares shape (4294967296, 15)" in done["error"], done
        assert "OpenGL" not in done["error"] and "MemoryError" not in done["error"]
