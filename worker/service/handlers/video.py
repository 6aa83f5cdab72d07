"""The ``video`` job: render the job's replays (``worker.render``, in a child process with
offscreen GL), reporting frames as they are done; upload the MP4 and the GIF preview."""

from __future__ import annotations

import logging
import shutil

from worker.service.context import Job, JobContext
from worker.service.errors import LeaseLostError
from worker.service.protocol import Outcome, video_artifact_names
from worker.service.reports import VideoProgressReporter

log = logging.getLogger("hddrl.worker")


def run(ctx: JobContext, job: Job) -> None:
    from worker.render.child import RenderRequest, render_in_subprocess
    from worker.render.spec import MAX_VIDEO_PIXELS, RendererUnavailableError, VideoError
    from worker.run.replay import MAX_REPLAY_BYTES

    task = job.claim.video
    if task is None or not task.replays:
        ctx.finish(job, Outcome.FAILED, error="a video job without replays to draw")
        return
    root = ctx.work_dir / "videos"
    paths = []
    for art in task.replays:
        path = root / "replays" / f"{art.sha256}.npz"  # content-addressed: a cache
        ctx.fetch(art, path)
        paths.append(str(path))
    out_dir = root / f"video-{task.video_id}"
    shutil.rmtree(out_dir, ignore_errors=True)
    reporter = VideoProgressReporter(ctx.api, job)
    try:
        files = render_in_subprocess(
            RenderRequest(replays=paths, out_dir=str(out_dir), config=task.config,
                          colors=task.colors, names=[f"replay {a.id}" for a in task.replays],
                          max_replay_bytes=task.max_replay_bytes or MAX_REPLAY_BYTES,
                          max_pixels=task.max_pixels or MAX_VIDEO_PIXELS),
            progress=reporter, should_stop=job.should_stop)
    except RendererUnavailableError as exc:
        ctx.finish(job, Outcome.FAILED, error=f"worker {ctx.opts.name}: {exc}")
        return
    except VideoError as exc:
        if job.lost.is_set():
            raise LeaseLostError("lease lost while rendering") from None
        if job.should_stop():
            outcome = Outcome.CANCELLED if job.cancelled.is_set() else Outcome.RELEASED
            ctx.finish(job, outcome)
            return
        ctx.finish(job, Outcome.FAILED, error=str(exc))
        return
    reporter(files.frames, files.frames, force=True)
    mp4_name, gif_name = video_artifact_names(task.video_id)
    ctx.upload(job, files.mp4, mp4_name, "video", None, None)
    ctx.upload(job, files.gif, gif_name, "video", None, None)
    ctx.finish(job, Outcome.SUCCEEDED)
    shutil.rmtree(out_dir, ignore_errors=True)
    log.info("job %d: video %d stored (%d frames, %.1f s)", job.id, task.video_id,
             files.frames, files.seconds)
