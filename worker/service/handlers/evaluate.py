"""The ``evaluate`` job: fetch the run (or the one checkpoint its claim names), evaluate it
with the engine, upload the recorded episodes as replays and finish with the result."""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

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
        result = evaluate(run_dir, cfg, replay_dir=replay_dir, checkpoint=checkpoint)
        # Local paths mean nothing to the service; replays are artifacts of the run.
        payload = EvaluationResult.model_validate(finite(
            {k: v for k, v in result.items() if k not in {"run_dir", "replay_dir"}}))
    except (LeaseLostError, StoppedError, TransientError):
        raise
    except Exception as exc:
        ctx.finish(job, Outcome.FAILED, error=f"{type(exc).__name__}: {exc}")
        return
    if replay_dir.is_dir():
        for path in sorted(replay_dir.rglob("*.npz")):
            rel = path.relative_to(replay_dir).as_posix()
            ctx.upload(job, path, evaluation_name(ev_id, rel), "replay", None, None)
    ctx.finish(job, Outcome.SUCCEEDED, result=payload)
    shutil.rmtree(replay_dir, ignore_errors=True)
    log.info("job %d: evaluation %d stored (%s, %s physics steps)", job.id, ev_id,
             result.get("checkpoint"), result.get("steps"))
