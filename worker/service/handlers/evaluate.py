"""The ``evaluate`` job: fetch the run (or the one checkpoint its claim names), evaluate it
with the engine, upload the recorded episodes as replays and finish with the result.

A cancel reaches the worker while it plays: the service ends a cancelled evaluation at
once, so the next heartbeat is refused and the job is lost (``Job.should_stop``), which
the engine checks before every step. The worker then drops what it recorded and sends
nothing more; a shutdown hands the job back instead."""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

from worker.errors import EvaluationStopped
from worker.jsonsafe import finite
from worker.run.replay import evaluation_name
from worker.service.context import Job, JobContext
from worker.service.errors import LeaseLostError, StoppedError, TransientError
from worker.service.protocol import EvaluationResult, Outcome

log = logging.getLogger("hddrl.worker")


def run(ctx: JobContext, job: Job) -> None:
    from worker.config.eval import EvalConfig
    from worker.engine.evaluate import evaluate

    ev_id = int(job.claim.evaluation_id or 0)
    try:
        raw = dict(job.claim.evaluation_config or {})
        cfg = EvalConfig.from_record(raw)
        checkpoint: Path | None = None
        if cfg.step is not None and job.claim.checkpoint is not None:
            run_dir, checkpoint = ctx.fetch_checkpoint(job, job.claim.checkpoint)
        else:
            run_dir = ctx.fetch_run(job.run_id, cfg.step)
        replay_dir = ctx.work_dir / "evaluations" / f"evaluation-{ev_id}"
        shutil.rmtree(replay_dir, ignore_errors=True)
        result = evaluate(run_dir, cfg, replay_dir=replay_dir, checkpoint=checkpoint,
                          should_stop=job.should_stop)
        # Local paths mean nothing to the service; replays are artifacts of the run.
        payload = EvaluationResult.model_validate(finite(
            {k: v for k, v in result.items() if k not in {"run_dir", "replay_dir"}}))
    except EvaluationStopped as exc:
        shutil.rmtree(replay_dir, ignore_errors=True)
        _stopped(ctx, job, ev_id, exc)
        return
    except (LeaseLostError, StoppedError, TransientError):
        raise
    except Exception as exc:
        ctx.finish(job, Outcome.FAILED, error=f"{type(exc).__name__}: {exc}")
        return
    if job.lost.is_set():  # cancelled after its last step: its replays are not wanted
        shutil.rmtree(replay_dir, ignore_errors=True)
        raise LeaseLostError(f"evaluation {ev_id} ended elsewhere (cancelled?)")
    if replay_dir.is_dir():
        for path in sorted(replay_dir.rglob("*.npz")):
            rel = path.relative_to(replay_dir).as_posix()
            ctx.upload(job, path, evaluation_name(ev_id, rel), "replay", None, None)
    ctx.finish(job, Outcome.SUCCEEDED, result=payload)
    shutil.rmtree(replay_dir, ignore_errors=True)
    log.info("job %d: evaluation %d stored (%s, %s physics steps)", job.id, ev_id,
             result.get("checkpoint"), result.get("steps"))


def _stopped(ctx: JobContext, job: Job, ev_id: int, exc: EvaluationStopped) -> None:
    log.info("job %d: evaluation %d stopped after %d of %d episodes", job.id, ev_id,
             exc.done, exc.total)
    if job.lost.is_set():  # cancelled (or requeued): the service holds nothing of it
        raise LeaseLostError(f"evaluation {ev_id} cancelled or taken back ({exc})")
    if job.cancelled.is_set():
        ctx.finish(job, Outcome.CANCELLED)
        return
    raise StoppedError(str(exc))  # the worker shuts down: hand the job back
