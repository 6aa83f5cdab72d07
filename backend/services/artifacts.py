"""The artifact store: content-addressed files under ``DATA_DIR/artifacts/blobs/``, one
row per (run, name) pointing at its content by sha256.

An upload streams to a temporary file, is renamed to ``blobs/<sha[:2]>/<sha>`` (a name
no other content can have), and only then does the row switch to it, in the request's
transaction. Whatever step a crash or a failed commit interrupts, the row still points
at a complete file with its checksum: at worst a blob no row names is left, and
:func:`collect_orphans` removes those (and stale temporary files) later. Files of older
data directories at ``run-<id>/<name>`` are still served for rows without a blob.
"""

from __future__ import annotations

import errno
import hashlib
import os
import re
import tempfile
import time
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Final

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import (
    ConflictError,
    InsufficientStorageError,
    InvalidInputError,
    NotFoundError,
    PayloadTooLargeError,
)
from backend.models import Artifact, ArtifactKind, utcnow
from backend.schemas import ArtifactPublic
from backend.services.runs import get_run

_PART: Final = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}$")
MAX_DEPTH: Final = 8
ARTIFACT_NAME: Final = (r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}"
                        rf"(/[A-Za-z0-9_][A-Za-z0-9_.-]{{0,127}}){{0,{MAX_DEPTH - 1}}}$")
"""What :func:`check_name` accepts (at most 400 characters), as the API schema states it."""


def public(a: Artifact) -> ArtifactPublic:
    return ArtifactPublic(id=a.id, run_id=a.run_id, evaluation_id=a.evaluation_id, kind=a.kind,
                          name=a.name, size=a.size, sha256=a.sha256, step=a.step,
                          created_at=a.created_at)


def check_name(name: str) -> str:
    """A relative path inside a run directory, e.g. ``checkpoints/latest.pt``."""
    parts = name.split("/")
    if not name or len(name) > 400 or len(parts) > MAX_DEPTH or not all(
        _PART.match(p) for p in parts
    ):
        raise InvalidInputError(
            "name: an artifact name is a relative path of at most 8 parts of letters, digits "
            f"and _ . - (not starting with . or -); got {name[:100]!r}", field="name",
        )
    return name


FULL_DISK: Final = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG})


def disk_full(exc: OSError) -> InsufficientStorageError | None:
    """The 507 that an out-of-space error becomes (None for other OS errors)."""
    if exc.errno in FULL_DISK:
        return InsufficientStorageError(
            "the service's disk is full (or a size limit was reached); free space and retry")
    return None


class ArtifactStore:
    def __init__(self, root: Path) -> None:
        self.root = root

    def blob(self, sha256: str) -> Path:
        return self.root / "blobs" / sha256[:2] / sha256

    def legacy(self, run_id: int, name: str) -> Path:
        """Where stores before content addressing kept a run's file."""
        return self.root / f"run-{run_id}" / check_name(name)

    def file_of(self, art: Artifact) -> Path | None:
        """The file holding ``art``'s content, if there is one."""
        blob = self.blob(art.sha256)
        if blob.is_file():
            return blob
        old = self.legacy(art.run_id, art.name)
        return old if old.is_file() else None

    async def receive(
        self, chunks: AsyncIterator[bytes], max_bytes: int,
    ) -> tuple[Path, int, str]:
        """Write the upload to a temporary file; returns (temp path, size, sha256)."""
        tmp_dir = self.root / "tmp"
        try:
            tmp_dir.mkdir(parents=True, exist_ok=True)
            fd, tmp_name = tempfile.mkstemp(dir=tmp_dir, prefix="upload-")
        except OSError as exc:
            raise disk_full(exc) or exc from None
        tmp = Path(tmp_name)
        h = hashlib.sha256()
        size = 0
        try:
            with os.fdopen(fd, "wb") as fh:
                async for chunk in chunks:
                    size += len(chunk)
                    if size > max_bytes:
                        raise PayloadTooLargeError(f"artifact larger than {max_bytes} bytes")
                    h.update(chunk)
                    fh.write(chunk)
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:
            tmp.unlink(missing_ok=True)
            raise disk_full(exc) or exc from None
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
        return tmp, size, h.hexdigest()

    def commit(
        self, session: Session, tmp: Path, run_id: int, name: str, kind: ArtifactKind,
        size: int, sha256: str, step: int | None, evaluation_id: int | None,
    ) -> Artifact:
        """Store the content under its hash and point the run's ``name`` at it (replacing an
        earlier version); the caller's transaction makes the switch."""
        check_tree(session, run_id, name)
        blob = self.blob(sha256)
        try:
            blob.parent.mkdir(parents=True, exist_ok=True)
            if blob.is_file():
                os.utime(blob)  # fresh again: orphan collection leaves it alone
            else:
                os.replace(tmp, blob)
        except OSError as exc:
            raise disk_full(exc) or exc from None
        art = session.scalars(sa.select(Artifact).where(
            Artifact.run_id == run_id, Artifact.name == name)).one_or_none()
        if art is None:
            art = Artifact(run_id=run_id, name=name)
            session.add(art)
        art.kind, art.size, art.sha256, art.step = kind, size, sha256, step
        art.evaluation_id, art.created_at = evaluation_id, utcnow()
        session.flush()
        return art


def check_tree(session: Session, run_id: int, name: str) -> None:
    """A run's artifacts form a directory tree: ``a`` and ``a/b`` cannot both exist."""
    parts = name.split("/")
    parents = ["/".join(parts[:k]) for k in range(1, len(parts))]
    clash = session.scalar(sa.select(Artifact.name).where(
        Artifact.run_id == run_id,
        sa.or_(Artifact.name.in_(parents), Artifact.name.startswith(name + "/", autoescape=True)),
    ).limit(1))
    if clash is not None:
        raise ConflictError(
            f"name: {name!r} clashes with the run's artifact {clash!r} (a file cannot also be "
            "a folder)", field="name")


def collect_orphans(db: Database, store: ArtifactStore, grace_s: float = 3600.0) -> int:
    """Remove blobs no artifact names and stale upload files, both older than ``grace_s``
    (younger ones may belong to an upload whose transaction is still open)."""
    cutoff = time.time() - grace_s
    removed = 0
    tmp_dir = store.root / "tmp"
    for path in tmp_dir.glob("upload-*") if tmp_dir.is_dir() else ():
        if _older(path, cutoff):
            path.unlink(missing_ok=True)
            removed += 1
    blobs = store.root / "blobs"
    if not blobs.is_dir():
        return removed
    with db.read() as s:
        used = set(s.scalars(sa.select(Artifact.sha256).distinct()).all())
    for path in blobs.glob("*/*"):
        if path.name not in used and _older(path, cutoff):
            path.unlink(missing_ok=True)
            removed += 1
    return removed


def _older(path: Path, cutoff: float) -> bool:
    try:
        return path.stat().st_mtime < cutoff
    except FileNotFoundError:
        return False


def list_for_run(db: Database, run_id: int, kind: ArtifactKind | None,
                 evaluation_id: int | None) -> list[ArtifactPublic]:
    conds: list[sa.ColumnElement[bool]] = [Artifact.run_id == run_id]
    if kind is not None:
        conds.append(Artifact.kind == kind)
    if evaluation_id is not None:
        conds.append(Artifact.evaluation_id == evaluation_id)
    with db.read() as s:
        get_run(s, run_id)
        rows = s.scalars(sa.select(Artifact).where(*conds).order_by(Artifact.name)).all()
        return [public(a) for a in rows]


def locate(db: Database, store: ArtifactStore, artifact_id: int) -> tuple[ArtifactPublic, Path]:
    with db.read() as s:
        art = s.get(Artifact, artifact_id)
        if art is None:
            raise NotFoundError(f"artifact {artifact_id} does not exist", field="artifact_id")
        path = store.file_of(art)
        if path is None:
            raise NotFoundError(f"artifact {artifact_id} has no file on the service",
                                field="artifact_id")
        return public(art), path
