"""Reading stored replay files (``.npz``, ``worker.run.replay``'s format) with numpy alone:
sizes checked before anything is inflated, metas cached by content hash. Replays and
videos both read them here."""

from __future__ import annotations

import threading
import zipfile
from collections import OrderedDict
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Final

import numpy as np

from backend.errors import ConflictError
from backend.models import Artifact
from backend.services.artifacts import ArtifactStore
from worker.run.replay import META_KEY, decode_meta
from worker.run.safe_npz import NpzTooLargeError, UnsafeNpzError, check_npz


class ReplayUnreadableError(ConflictError):
    """The stored file is not a readable replay."""


class ReplayTooLargeError(ReplayUnreadableError):
    """The replay is larger, unpacked, than the service reads."""


MAX_META_BYTES: Final = 64 << 10
"""Most meta a replay may carry (the engine writes well under 2 KiB); more: unreadable."""
META_CACHE_BYTES: Final = 16 << 20
"""What the cache of replays' metas (for the runs' lists) may hold, in bytes of meta."""


class ReplayMetaTooLargeError(ReplayUnreadableError):
    """The replay's meta is larger than a replay may carry."""


def _check_size(path: Path, keys: list[str] | None, max_bytes: int) -> None:
    """Refuse before inflating or allocating (``worker.run.safe_npz``): a few kilobytes of
    zeros can unpack to gigabytes, and a header may declare more rows than the file holds."""
    try:
        check_npz(path, max_bytes, keys, limits={META_KEY: MAX_META_BYTES})
    except NpzTooLargeError as exc:
        if f"its {META_KEY} unpacks" in str(exc):
            raise ReplayMetaTooLargeError(f"{exc} (the meta a replay may carry)") from None
        raise ReplayTooLargeError(f"{exc} (HDDRL_MAX_REPLAY_BYTES)") from None
    except UnsafeNpzError as exc:
        raise ReplayUnreadableError(f"not a readable replay: {exc}") from None


_UNREADABLE: Final = (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile,
                      UnicodeDecodeError)
"""What reading a file that is no replay raises."""


def load(path: Path, *, meta_only: bool, max_bytes: int = MAX_META_BYTES) -> dict[str, Any]:
    try:
        _check_size(path, [META_KEY] if meta_only else None,
                    MAX_META_BYTES if meta_only else max_bytes)
        with np.load(path, allow_pickle=False) as z:
            keys = [META_KEY] if meta_only else list(z.files)
            out: dict[str, Any] = {k: z[k] for k in keys}
        meta = decode_meta(out.pop(META_KEY))
    except _UNREADABLE as exc:
        raise ReplayUnreadableError(f"{path.name} is not a readable replay: {exc}") from None
    if not isinstance(meta, dict):
        raise ReplayUnreadableError(f"{path.name}: meta is not an object")
    out["meta"] = meta
    return out


class MetaCache:
    """Replays' metas by (file, content hash), least recently used dropped first, bounded by
    the bytes they take (not by their count: one meta may be 16 times another's size).

    It keeps the meta's JSON text and decodes it on each use: the text's size is what it
    costs (a decoded object costs several times its text, and how many is not knowable in
    advance), and no caller can change what another reads.
    """

    ENTRY_BYTES: Final = 256
    """What a key and its bookkeeping cost besides the text (unreadable files cost this)."""

    def __init__(self, max_bytes: int) -> None:
        self.max_bytes = max_bytes
        self.bytes = 0
        self._lock = threading.Lock()
        self._items: OrderedDict[tuple[str, str], bytes | None] = OrderedDict()

    def get(self, path: Path, sha256: str) -> Mapping[str, Any] | None:
        key = (str(path), sha256)
        with self._lock:
            found = key in self._items
            if found:
                self._items.move_to_end(key)
                text = self._items[key]
        if not found:
            text = _meta_text(path)
            self._put(key, text)
        return None if text is None else decode_meta(text)

    def _put(self, key: tuple[str, str], text: bytes | None) -> None:
        cost = self.ENTRY_BYTES + len(text or b"")
        with self._lock:
            if key in self._items or cost > self.max_bytes:
                return
            self._items[key] = text
            self.bytes += cost
            while self.bytes > self.max_bytes:
                _, old = self._items.popitem(last=False)
                self.bytes -= self.ENTRY_BYTES + len(old or b"")

    def __len__(self) -> int:
        return len(self._items)


def _meta_text(path: Path) -> bytes | None:
    """A replay's meta as JSON text, checked to be an object (None: unreadable)."""
    try:
        _check_size(path, [META_KEY], MAX_META_BYTES)
        with np.load(path, allow_pickle=False) as z:
            text = bytes(z[META_KEY])
        meta = decode_meta(text)
    except (ReplayUnreadableError, *_UNREADABLE):
        return None
    return text if isinstance(meta, dict) else None


META_CACHE: Final = MetaCache(META_CACHE_BYTES)


def meta_of_file(path: Path | None, sha256: str) -> Mapping[str, Any] | None:
    """Keyed by content hash, so a replaced file is read again."""
    return None if path is None else META_CACHE.get(path, sha256)


def meta_of(store: ArtifactStore, art: Artifact) -> Mapping[str, Any] | None:
    """A stored replay's meta (None if its file is missing or unreadable)."""
    return meta_of_file(store.file_of(art), art.sha256)
