"""How long what the Launch form is about to queue would take (issue 23.9).

From the measured wall-clock throughput of recent runs of the same task and architecture
(physics steps over the time from their start to their end, or to now while they train:
the median of the last ``RECENT``), and the workers connected now (those that asked for
work within ``SEEN_S``, and those running a job). Runs are spread over the workers; one
run never speeds up with more of them. Says so when there is no measurement.
"""

from __future__ import annotations

import statistics
import threading
import time
from typing import Final

import sqlalchemy as sa
from pydantic import BaseModel

from backend.db import Database
from backend.models import Job, JobState, Run, utcnow

RECENT: Final = 10
SEEN_S: Final = 60.0


class WorkersSeen:
    """Worker names and when each last asked for work (kept in memory: a restart forgets
    idle workers until they poll again, within seconds)."""

    def __init__(self) -> None:
        self._seen: dict[str, float] = {}
        self._lock = threading.Lock()

    def saw(self, name: str) -> None:
        with self._lock:
            self._seen[name] = time.monotonic()
            if len(self._seen) > 10_000:  # forget the oldest names, not the service's memory
                for old in sorted(self._seen, key=self._seen.__getitem__)[:5_000]:
                    del self._seen[old]

    def recent(self, within_s: float = SEEN_S) -> set[str]:
        cutoff = time.monotonic() - within_s
        with self._lock:
            return {n for n, t in self._seen.items() if t >= cutoff}


class Estimate(BaseModel):
    seconds: float | None
    """Wall time of the whole request; None without a measurement."""
    steps_per_second: float | None
    """The median wall-clock throughput of one run."""
    measured_runs: list[int]
    """The runs it is measured on."""
    workers: int
    """Workers connected now (0: the estimate assumes one)."""
    detail: str


def estimate(db: Database, seen: WorkersSeen, task: int, arch: str, total_steps: int,
             runs: int) -> Estimate:
    now = utcnow()
    with db.read() as s:
        rows = s.execute(sa.select(Run.id, Run.steps_done, Run.started_at, Run.finished_at)
                         .where(Run.task == task, Run.arch == arch, Run.steps_done > 0,
                                Run.started_at.is_not(None))
                         .order_by(Run.id.desc()).limit(RECENT)).all()
        busy = set(s.scalars(sa.select(Job.worker).where(Job.state == JobState.RUNNING,
                                                        Job.worker.is_not(None))))
    workers = len(seen.recent() | {w for w in busy if w})
    speeds, used = [], []
    for run_id, steps, start, end in rows:
        secs = ((end or now) - start).total_seconds() if start is not None else 0.0
        if secs > 1:
            speeds.append(steps / secs)
            used.append(int(run_id))
    if not speeds:
        return Estimate(seconds=None, steps_per_second=None, measured_runs=[], workers=workers,
                        detail=f"no measurement: no run of {arch} on Task {task} has trained "
                               "yet")
    speed = statistics.median(speeds)
    rounds = -(-runs // max(1, workers))  # runs in turn on each worker
    seconds = rounds * total_steps / speed
    on = f"on {workers} worker{'s' if workers != 1 else ''}" if workers else (
        "on one worker (none is connected now)")
    return Estimate(seconds=seconds, steps_per_second=speed, measured_runs=used,
                    workers=workers,
                    detail=f"{on}, from {len(used)} recent run(s) at {speed:,.0f} steps/s each")
