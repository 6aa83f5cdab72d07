"""Where a training run's per-iteration metrics go: the engine knows nothing of files, HTTP
or SQL beyond these (the service's sink is ``worker.service.reports.ServiceSink``)."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Protocol


class MetricsSink(Protocol):
    """Where per-iteration metrics go (the engine knows nothing of files, HTTP or SQL)."""

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None: ...

    def close(self) -> None: ...


class JsonlSink:
    """Appends one JSON line per iteration to ``metrics.jsonl``."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fh = path.open("a", encoding="utf-8")

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        rec = {"step": step, "wall_time": wall_time, "metrics": dict(metrics)}
        self._fh.write(json.dumps(rec, allow_nan=True) + "\n")
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()


class FanoutSink:
    """Forwards to several sinks."""

    def __init__(self, *sinks: MetricsSink) -> None:
        self.sinks = sinks

    def log(self, step: int, metrics: Mapping[str, float], wall_time: float) -> None:
        for s in self.sinks:
            s.log(step, metrics, wall_time)

    def close(self) -> None:
        for s in self.sinks:
            s.close()
