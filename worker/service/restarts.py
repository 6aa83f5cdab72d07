"""When a pool replaces a worker that ended: the one restart policy of ``hddrl up``'s local
worker processes (backend/cli.py) and ``hddrl ray-workers``' actors (worker/service/ray.py)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final

QUICK_EXIT_S: Final = 10.0
"""A worker that ends sooner than this after its start counts as failing to start."""
RESTART_BACKOFF_MAX_S: Final = 30.0


@dataclass
class Restarts:
    """One pool slot's restart bookkeeping (times from ``time.monotonic()``)."""

    started: float = 0.0
    failures: int = 0
    """Quick exits in a row."""
    next_start: float = 0.0

    def start(self, now: float) -> None:
        self.started = now

    def due(self, now: float) -> bool:
        return now >= self.next_start

    def ended(self, now: float) -> float:
        """Note an unexpected end; return the delay before its replacement starts: none
        after a worker that ran a while, doubling (2, 4, 8 ... 30 s) while it keeps dying."""
        quick = now - self.started < QUICK_EXIT_S
        self.failures = self.failures + 1 if quick else 0
        delay = min(RESTART_BACKOFF_MAX_S, 2.0 ** self.failures) if quick else 0.0
        self.next_start = now + delay
        return delay
