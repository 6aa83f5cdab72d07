"""A worker's own directory, locked for its life."""

from __future__ import annotations

import contextlib
import fcntl
from pathlib import Path
from typing import TYPE_CHECKING

from worker.service.errors import WorkerError

if TYPE_CHECKING:
    pass

class WorkDir:
    """This worker's own directory under ``work_dir``: ``worker-<k>``, the first one no
    other live worker holds (an exclusive lock on its ``.lock`` for the worker's life).

    Local workers of one ``hddrl up`` share ``HDDRL_WORK_DIR``; without this, two of them
    fetching the same source run, or a requeued job and its old attempt, would write the
    same files. A restarted worker takes a free slot again and finds its caches there.
    """

    def __init__(self, root: Path) -> None:
        root.mkdir(parents=True, exist_ok=True)
        for k in range(10_000):
            path = root / f"worker-{k}"
            path.mkdir(exist_ok=True)
            fh = (path / ".lock").open("a")
            try:
                fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                fh.close()
                continue
            self.path, self._lock = path, fh
            return
        raise WorkerError(f"no free worker directory under {root}")

    def close(self) -> None:
        with contextlib.suppress(OSError):
            fcntl.flock(self._lock, fcntl.LOCK_UN)
        self._lock.close()
