"""Reading stored replay files (``.npz``, ``worker.run.replay``'s format) with numpy alone:
sizes checked before anything is inflated, metas cached by content hash. Replays and
videos both read them here."""

from __future__ import annotations

import zipfile
from collections.abc import Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any, Final

import numpy as np

from backend.errors import ConflictError
from backend.models import Artifact
from backend.services.artifacts import ArtifactStore
from worker.run.replay import META_KEY, decode_meta


class ReplayUnreadableError(ConflictError):
    """The stored file is not a readable replay."""


class ReplayTooLargeError(ReplayUnreadableError):
    """The replay is larger, unpacked, than the service reads."""


MAX_META_BYTES: Final = 1 << 20


def _check_size(path: Path, keys: list[str] | None, max_bytes: int) -> None:
    """Refuse before inflating: a few kilobytes of zeros can unpack to gigabytes."""
    with zipfile.ZipFile(path) as zf:
        infos = [i for i in zf.infolist()
                 if keys is None or i.filename.removesuffix(".npy") in keys]
        total = sum(i.file_size for i in infos)
    if total > max_bytes:
        raise ReplayTooLargeError(
            f"{path.name} unpacks to {total} bytes; the service reads at most {max_bytes} "
            "(HDDRL_MAX_REPLAY_BYTES)")


def load(path: Path, *, meta_only: bool, max_bytes: int = MAX_META_BYTES) -> dict[str, Any]:
    try:
        _check_size(path, [META_KEY] if meta_only else None,
                    MAX_META_BYTES if meta_only else max_bytes)
        with np.load(path, allow_pickle=False) as z:
            keys = [META_KEY] if meta_only else list(z.files)
            out: dict[str, Any] = {k: z[k] for k in keys}
        meta = decode_meta(out.pop(META_KEY))
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, UnicodeDecodeError) as exc:
        raise ReplayUnreadableError(f"{path.name} is not a readable replay: {exc}") from None
    if not isinstance(meta, dict):
        raise ReplayUnreadableError(f"{path.name}: meta is not an object")
    out["meta"] = meta
    return out


@lru_cache(maxsize=4096)
def _cached_meta(path: str, sha256: str) -> Mapping[str, Any] | None:
    """Keyed by content hash, so a replaced file is read again."""
    del sha256
    try:
        meta: Mapping[str, Any] = load(Path(path), meta_only=True)["meta"]
    except ReplayUnreadableError:
        return None
    return meta


def meta_of_file(path: Path | None, sha256: str) -> Mapping[str, Any] | None:
    return None if path is None else _cached_meta(str(path), sha256)


def meta_of(store: ArtifactStore, art: Artifact) -> Mapping[str, Any] | None:
    """A stored replay's meta (None if its file is missing or unreadable)."""
    return meta_of_file(store.file_of(art), art.sha256)
