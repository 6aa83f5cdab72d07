"""Replays that no reader should trust, planted as small files (nothing here allocates the
sizes they declare): a long episode of zeros, a zip bomb, a forged ``.npy`` header."""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
from numpy.lib import format as npy

from worker.run.replay import REPLAY_VERSION, Recording


def planted_replay(path: Path, steps: int = 10, meta_pad: int = 0) -> Path:
    """A replay of ``steps`` steps of zeros (Task 1, smoothness 1, seed 3)."""
    meta: dict[str, Any] = {"version": REPLAY_VERSION, "task": 1, "arch": "cen", "seed": 3,
                            "smoothness": 1.0, "index": 0, "length": steps,
                            "target_xy": [5.0, 0.0], "pad": "x" * meta_pad}
    Recording(qpos=[np.zeros(15, np.float32)] * (steps + 1),
              actions=[np.zeros(8, np.float32)] * steps, power=[0.0] * steps).save(path, meta)
    return path


def forged_header(path: Path, good: Path) -> Path:
    """``good`` with its qpos header declaring (2^32, 15) over 60 bytes of data."""
    header = io.BytesIO()
    npy.write_array_header_1_0(header, {"descr": "<f4", "fortran_order": False,
                                        "shape": (2**32, 15)})
    with zipfile.ZipFile(good) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            data = src.read(info)
            dst.writestr(info.filename, header.getvalue() + b"\0" * 60
                         if info.filename == "qpos.npy" else data)
    return path


def zip_bomb(path: Path, good: Path, mib: int = 80) -> Path:
    """``good`` plus an honest ``pad`` array of ``mib`` MiB of zeros (a few hundred KiB
    on disk), written a MiB at a time."""
    header = io.BytesIO()
    npy.write_array_header_1_0(header, {"descr": "|u1", "fortran_order": False,
                                        "shape": (mib << 20,)})
    with zipfile.ZipFile(good) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            dst.writestr(info.filename, src.read(info))
        with dst.open("pad.npy", "w", force_zip64=True) as fh:
            fh.write(header.getvalue())
            zeros = bytes(1 << 20)
            for _ in range(mib):
                fh.write(zeros)
    return path
