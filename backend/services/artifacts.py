"""The artifact store: files under ``DATA_DIR/artifacts/run-<id>/``, one row each.

Uploads stream to a temporary file beside the target and are renamed into place only
when complete, so a reader never sees half a checkpoint and an interrupted upload
leaves the previous version intact.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Final

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import InvalidInputError, NotFoundError, PayloadTooLargeError
from backend.models import Artifact, ArtifactKind, utcnow
from backend.schemas import ArtifactPublic
from backend.services.runs import get_run

_PART: Final = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}$")
MAX_DEPTH: Final = 8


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


class ArtifactStore:
    def __init__(self, root: Path) -> None:
        self.root = root

    def path(self, run_id: int, name: str) -> Path:
        return self.root / f"run-{run_id}" / check_name(name)

    async def receive(
        self, run_id: int, name: str, chunks: AsyncIterator[bytes], max_bytes: int,
    ) -> tuple[Path, int, str]:
        """Write the upload to a temporary file; returns (temp path, size, sha256)."""
        target = self.path(run_id, name)
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp_name = tempfile.mkstemp(dir=target.parent, prefix=".upload-")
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
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
        return tmp, size, h.hexdigest()

    def commit(
        self, session: Session, tmp: Path, run_id: int, name: str, kind: ArtifactKind,
        size: int, sha256: str, step: int | None, evaluation_id: int | None,
    ) -> Artifact:
        """Move the file into place and record it (replacing an earlier version)."""
        os.replace(tmp, self.path(run_id, name))
        art = session.scalars(sa.select(Artifact).where(
            Artifact.run_id == run_id, Artifact.name == name)).one_or_none()
        if art is None:
            art = Artifact(run_id=run_id, name=name)
            session.add(art)
        art.kind, art.size, art.sha256, art.step = kind, size, sha256, step
        art.evaluation_id, art.created_at = evaluation_id, utcnow()
        session.flush()
        return art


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
        path = store.path(art.run_id, art.name)
        if not path.is_file():
            raise NotFoundError(f"artifact {artifact_id} has no file at {path}",
                                field="artifact_id")
        return public(art), path
