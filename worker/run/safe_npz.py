"""Reading ``.npz`` files one did not write (uploaded replays) without trusting them: the
zip's declared sizes and each ``.npy`` header's declared shape are checked against the
limits, and against the bytes the file holds, before anything is inflated or allocated.

A few kilobytes of zeros can unpack to gigabytes, and a header may declare a shape of
(2^32, 15) over 60 bytes of data (numpy would allocate 240 GiB first). numpy and the
standard library only: the service and the workers both read replays through it.
"""

from __future__ import annotations

import math
import zipfile
from collections.abc import Collection
from pathlib import Path
from typing import IO, Final

import numpy as np
from numpy.lib import format as npy

MAX_HEADER_BYTES: Final = 10_000
"""numpy's own limit on an ``.npy`` header."""


class UnsafeNpzError(ValueError):
    """The file is no ``.npz`` that is safe to read; the message says why."""


class NpzTooLargeError(UnsafeNpzError):
    """The file unpacks to more than the reader allows."""


def check_npz(path: Path, max_bytes: int, keys: Collection[str] | None = None,
              limits: dict[str, int] | None = None) -> dict[str, tuple[int, ...]]:
    """Raise :class:`UnsafeNpzError` unless the arrays ``keys`` (all: None) of ``path``
    unpack to at most ``max_bytes`` together (``limits``: at most that many each, by key)
    and each ``.npy`` header's shape and dtype account exactly for the bytes stored.
    Reads the zip directory and the headers only. Returns each array's shape, by key."""
    try:
        with zipfile.ZipFile(path) as zf:
            infos = [i for i in zf.infolist()
                     if keys is None or i.filename.removesuffix(".npy") in keys]
            for info in infos:
                key = info.filename.removesuffix(".npy")
                cap = (limits or {}).get(key)
                if cap is not None and info.file_size > cap:
                    raise NpzTooLargeError(f"{path.name}: its {key} unpacks to "
                                           f"{info.file_size} bytes; at most {cap} are read")
            total = sum(i.file_size for i in infos)
            if total > max_bytes:
                raise NpzTooLargeError(f"{path.name} unpacks to {total} bytes; at most "
                                       f"{max_bytes} are read")
            shapes = {}
            for info in infos:
                with zf.open(info) as fh:
                    shapes[info.filename.removesuffix(".npy")] = _check_header(path.name,
                                                                               info, fh)
            return shapes
    except (zipfile.BadZipFile, OSError, EOFError) as exc:
        raise UnsafeNpzError(f"{path.name} is not a readable .npz: {exc}") from None


def _check_header(name: str, info: zipfile.ZipInfo, fh: IO[bytes]) -> tuple[int, ...]:
    key = info.filename.removesuffix(".npy")
    try:
        version = npy.read_magic(fh)
        if version == (1, 0):
            shape, _, dtype = npy.read_array_header_1_0(fh, max_header_size=MAX_HEADER_BYTES)
        else:
            shape, _, dtype = npy.read_array_header_2_0(fh, max_header_size=MAX_HEADER_BYTES)
    except (ValueError, TypeError, SyntaxError) as exc:
        raise UnsafeNpzError(f"{name}: {key} has no valid .npy header ({exc})") from None
    if dtype.hasobject:
        raise UnsafeNpzError(f"{name}: {key} holds Python objects (pickles); refused")
    declared = math.prod(shape) * dtype.itemsize
    present = info.file_size - fh.tell()
    if declared != present:
        raise UnsafeNpzError(
            f"{name}: {key} declares shape {tuple(shape)} of {np.dtype(dtype).name} "
            f"({declared} bytes) but holds {present} bytes of data")
    return tuple(int(n) for n in shape)
