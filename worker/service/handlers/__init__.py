"""Job handlers, one module per job kind, looked up by the claimed job's kind (as
procrastinate finds a task by its name): the claim loop knows no kind.

A handler is ``run(ctx, job)``; a kind whose jobs may be claimed as a pack (``train``)
also has ``run_pack(ctx, jobs)``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Final

from worker.service.context import Job, JobContext
from worker.service.handlers import evaluate, train, video
from worker.service.protocol import JobKind

Handler = Callable[[JobContext, Job], None]
PackHandler = Callable[[JobContext, list[Job]], None]

HANDLERS: Final[dict[JobKind, Handler]] = {
    JobKind.TRAIN: train.run,
    JobKind.EVALUATE: evaluate.run,
    JobKind.VIDEO: video.run,
}
"""The handler of each job kind (every kind has one: a test checks)."""
PACK_HANDLERS: Final[dict[JobKind, PackHandler]] = {JobKind.TRAIN: train.run_pack}
"""Kinds whose jobs a worker claims as packs (``HDDRL_PACK_SIZE`` > 1)."""

