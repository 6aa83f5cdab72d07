"""The ``train`` job: train one run (or, from a claimed pack, several that differ only in
their seeds) with the engine, sending metrics and checkpoints as they come, then the run's
files, and finish each job."""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Mapping
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any

from worker.config.train import resolve_env_workers
from worker.errors import TrainingDiverged
from worker.run.rundir import CHECKPOINT, CONFIG_FILE, METRICS_FILE, RUN_FILE
from worker.service.context import Job, JobContext
from worker.service.errors import LeaseLostError, StoppedError, TransientError
from worker.service.live import LiveRecorder
from worker.service.protocol import Outcome
from worker.service.reports import Heartbeat, ServiceSink

if TYPE_CHECKING:
    from worker.config.train import TrainConfig

log = logging.getLogger("hddrl.worker")


def run(ctx: JobContext, job: Job) -> None:
    """Train the job's run alone."""
    from worker.engine.pack import train

    prepared = _prepare(ctx, job)
    if prepared is None:
        return
    cfg, out_dir = prepared
    sink = _sink(ctx, job, cfg, out_dir)
    outcome, error, steps = Outcome.SUCCEEDED, None, None
    try:
        result = train(cfg, out_dir, sink=sink, should_stop=job.should_stop)
        steps = result.steps
        if result.status != "finished":
            outcome = Outcome.CANCELLED if job.cancelled.is_set() else Outcome.RELEASED
    except TrainingDiverged as exc:
        outcome, error = Outcome.FAILED, f"training diverged: {exc}"
    except Exception as exc:
        outcome, error = Outcome.FAILED, f"{type(exc).__name__}: {exc}"
    _conclude(ctx, job, out_dir, sink, outcome, error, steps)


def run_pack(ctx: JobContext, jobs: list[Job]) -> None:
    """Train jobs whose runs differ only in their seeds together (``train_pack``); each
    keeps its own lease, heartbeat, cancel, checkpoint and finish."""
    log.info("pack of %d: jobs %s (runs %s)", len(jobs), [j.id for j in jobs],
             [j.run_id for j in jobs])
    beats = [Heartbeat(ctx.opts, j) for j in jobs]
    for b in beats:
        b.start()
    try:
        from worker.engine.pack import train_pack  # seconds to import: the leases beat meanwhile

        members: list[tuple[Job, TrainConfig, Path]] = []
        for job in jobs:
            prepared = ctx.guard(job, partial(_prepare, ctx, job))
            if prepared is not None:
                members.append((job, *prepared))
        if not members:
            return
        sinks = [_sink(ctx, j, c, d) for j, c, d in members]
        try:
            results = train_pack([c for _, c, _ in members], [d for _, _, d in members],
                                 sinks=list(sinks),
                                 should_stop=[j.should_stop for j, _, _ in members])
            ends: list[tuple[Outcome, str | None, int | None]] = [
                (Outcome.SUCCEEDED, None, r.steps) if r.status == "finished"
                    else (Outcome.FAILED, f"training failed: {r.error}", r.steps)
                    if r.status == "failed"
                    else (Outcome.CANCELLED if j.cancelled.is_set() else Outcome.RELEASED,
                          None, r.steps)
                    for (j, _, _), r in zip(members, results, strict=True)]
        except Exception as exc:  # the pack as a whole could not train
            log.exception("pack of %d failed", len(members))
            ends = [(Outcome.FAILED, f"{type(exc).__name__}: {exc}", None)] * len(members)
        for (job, _, out_dir), sink, (outcome, error, steps) in zip(members, sinks, ends,
                                                                     strict=True):
            ctx.guard(job, partial(_conclude, ctx, job, out_dir, sink, outcome, error, steps))
    finally:
        for b in beats:
            b.done.set()
        for b in beats:
            b.join(5)


def _prepare(ctx: JobContext, job: Job) -> tuple[TrainConfig, Path] | None:
    """The job's config and run directory, synced with the service; None (after finishing
    it as failed) if the job cannot start."""
    from worker.config.train import TrainConfig

    out_dir = ctx.work_dir / f"run-{job.run_id}"
    config = dict(job.claim.run.config)
    try:
        ctx.sync_run_dir(job, out_dir)
        source = job.claim.run.llc_from
        if source is not None:
            config["llc_from"] = str(ctx.fetch_run(int(source)))
        if ctx.opts.cpus is not None:
            config.update(thread_limits(config, ctx.opts.cpus))
        return TrainConfig.from_dict(config), out_dir
    except (LeaseLostError, StoppedError, TransientError):
        raise
    except Exception as exc:  # the job cannot start; say why instead of crashing
        ctx.finish(job, Outcome.FAILED, error=f"could not prepare the run: {exc}")
        return None


def _sink(ctx: JobContext, job: Job, cfg: TrainConfig, out_dir: Path) -> ServiceSink:
    live = (LiveRecorder(out_dir, ctx.opts.live_every, cfg.smoothness)
            if ctx.opts.live_every > 0 else None)
    return ServiceSink(ctx.opts, job, out_dir, live)


def _conclude(ctx: JobContext, job: Job, out_dir: Path, sink: ServiceSink, outcome: Outcome,
              error: str | None, steps: int | None) -> None:
    """Deliver what training left (metrics, then the checkpoint, then the run files) and
    finish the job."""
    if job.lost.is_set():
        raise LeaseLostError("lease lost while training")
    stopping = outcome == Outcome.RELEASED
    final = _checkpoint_step(out_dir) if (out_dir / CHECKPOINT).exists() else None
    # Metrics first, then the checkpoint they lead up to (the last good one on failure).
    sink.drain(final, timeout=ctx.opts.drain_on_stop_s if stopping else None)
    deadline = time.monotonic() + ctx.opts.drain_on_stop_s if stopping else None
    for name in (CONFIG_FILE, RUN_FILE, METRICS_FILE):
        path = out_dir / name
        if path.exists():
            ctx.upload(job, path, name, "file", None, deadline)
    ctx.finish(job, outcome, error=error, steps=steps, deadline=deadline)
    log.info("job %d: %s%s", job.id, outcome.value, f" ({error})" if error else "")


def thread_limits(config: Mapping[str, Any], cpus: int) -> dict[str, int]:
    """A run's torch threads and environment processes, bounded by the worker's CPUs.

    Both are resumable settings (``worker.engine.trainer.RESUMABLE_FIELDS``): results do not
    depend on them, so a worker may change them.
    """
    env_workers = resolve_env_workers(config.get("env_workers"), int(config["n_envs"]))
    # Physics threads default to every CPU the process may use: on a shared machine
    # (several local workers, Ray actors) that is more than this worker's share.
    env_threads = config.get("env_threads")
    return {"torch_threads": min(int(config.get("torch_threads", 1)), cpus),
            "env_workers": min(env_workers, cpus),
            "env_threads": cpus if env_threads is None else min(int(env_threads), cpus)}


def _checkpoint_step(out_dir: Path) -> int | None:
    """The step of the checkpoint on disk, from run.json written beside it."""
    try:
        data = json.loads((out_dir / RUN_FILE).read_text(encoding="utf-8"))
        return int(data["steps"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
