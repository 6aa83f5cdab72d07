"""System metrics of a training process, sampled at each logged iteration and stored with
the run's other metrics under ``system/`` (issue 23.8).

Standard library only (``/proc`` where it exists, ``resource`` and ``os`` elsewhere):

* ``system/cpu_percent``: CPU time of this process (all its threads) per wall second since
  the last sample, x 100 (400 = four cores busy); environment worker processes are not in it;
* ``system/rss_mb``, ``system/rss_peak_mb``: resident memory now and at its peak (MiB);
* ``system/steps_per_second``: physics steps per wall second between samples (the engine's
  own ``steps_per_second`` counts its training clock only);
* ``system/cores``: CPU cores this process may run on;
* on CUDA, ``system/gpu_memory_mb`` and ``system/gpu_memory_peak_mb`` (PyTorch's allocator)
  and ``system/gpu_util`` (percent, where PyTorch can read NVML).

The worker's host is in the run's ``worker`` name (``<host>-<pid>`` by default). In a pack
every run reports the same process's figures.
"""

from __future__ import annotations

import contextlib
import os
import resource
import sys
import time
from pathlib import Path
from typing import Final

PREFIX: Final = "system/"
_MB: Final = 2**20


def cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def rss_bytes() -> int | None:
    """Resident memory of this process now (Linux: /proc/self/statm)."""
    try:
        pages = int(Path("/proc/self/statm").read_text().split()[1])
    except (OSError, IndexError, ValueError):
        return None
    return pages * os.sysconf("SC_PAGE_SIZE")


def peak_rss_bytes() -> int:
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return int(peak if sys.platform == "darwin" else peak * 1024)  # KiB on Linux


class SystemSampler:
    """One per run being trained: ``sample(step)`` at each logged iteration."""

    def __init__(self) -> None:
        self._wall = time.monotonic()
        self._cpu = time.process_time()
        self._step: int | None = None
        self._cores = float(cores())

    def sample(self, step: int) -> dict[str, float]:
        wall, cpu = time.monotonic(), time.process_time()
        dt = wall - self._wall
        out: dict[str, float] = {f"{PREFIX}cores": self._cores,
                                 f"{PREFIX}rss_peak_mb": peak_rss_bytes() / _MB}
        if dt > 0:
            out[f"{PREFIX}cpu_percent"] = 100.0 * (cpu - self._cpu) / dt
            if self._step is not None and step >= self._step:
                out[f"{PREFIX}steps_per_second"] = (step - self._step) / dt
        rss = rss_bytes()
        if rss is not None:
            out[f"{PREFIX}rss_mb"] = rss / _MB
        out.update(_gpu())
        self._wall, self._cpu, self._step = wall, cpu, step
        return out


def _gpu() -> dict[str, float]:
    """CUDA figures, only when PyTorch is loaded and has initialised CUDA (never imports
    it, never initialises a device)."""
    torch = sys.modules.get("torch")
    if torch is None or not torch.cuda.is_available() or not torch.cuda.is_initialized():
        return {}
    out = {f"{PREFIX}gpu_memory_mb": torch.cuda.memory_allocated() / _MB,
           f"{PREFIX}gpu_memory_peak_mb": torch.cuda.max_memory_allocated() / _MB}
    with contextlib.suppress(Exception):  # NVML missing (no pynvml): memory only
        out[f"{PREFIX}gpu_util"] = float(torch.cuda.utilization())
    return out
