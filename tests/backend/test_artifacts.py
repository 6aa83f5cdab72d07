"""The artifact store on a real SQLite file and disk: a failed commit leaves the record
and its file in agreement, and what it left behind is collected."""

from __future__ import annotations

import asyncio
import hashlib
from collections.abc import AsyncIterator, Iterator
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa

from backend import migrate
from backend.db import Database
from backend.models import ArtifactKind
from backend.schemas import RunCreate
from backend.services import artifacts, runs
from backend.services.artifacts import ArtifactStore
from backend.settings import Settings
from tests.backend.server import TINY


class CommitFailedError(Exception):
    """The injected failure."""


@pytest.fixture
def store(tmp_path: Path) -> Iterator[tuple[Database, ArtifactStore, int]]:
    settings = Settings(data_dir=tmp_path / "data")
    migrate.upgrade(settings.db_url)
    db = Database(settings)
    run = runs.create_run(db, settings, RunCreate(task=1, arch="cen", total_steps=400,
                                                  overrides=TINY))
    try:
        yield db, ArtifactStore(settings.artifact_dir), run.id
    finally:
        db.dispose()


def _put(db: Database, store: ArtifactStore, run_id: int, name: str, data: bytes) -> int:
    async def chunks() -> AsyncIterator[bytes]:
        yield data

    tmp, size, sha = asyncio.run(store.receive(chunks(), 1 << 20))
    try:
        with db.write() as s:
            return store.commit(s, tmp, run_id, name, ArtifactKind.CHECKPOINT, size, sha, 1,
                                None).id
    finally:
        tmp.unlink(missing_ok=True)


def _sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_a_failed_commit_keeps_record_and_file_in_agreement(
        store: tuple[Database, ArtifactStore, int]) -> None:
    db, st, run_id = store
    art_id = _put(db, st, run_id, "checkpoints/latest.pt", b"version 1")
    failing = {"on": True}

    @sa.event.listens_for(db.engine, "commit")
    def _fail(_conn: Any) -> None:
        if failing["on"]:
            raise CommitFailedError("disk I/O error")

    with pytest.raises(CommitFailedError):
        _put(db, st, run_id, "checkpoints/latest.pt", b"version 2")
    failing["on"] = False
    art, path = artifacts.locate(db, st, art_id)
    assert path.read_bytes() == b"version 1" and _sha(path) == art.sha256
    # The retried upload succeeds; the blob the failed one left is collected later.
    assert _put(db, st, run_id, "checkpoints/latest.pt", b"version 2") == art_id
    art, path = artifacts.locate(db, st, art_id)
    assert path.read_bytes() == b"version 2" and _sha(path) == art.sha256
    assert artifacts.collect_orphans(db, st, grace_s=3600) == 0  # young files are kept
    assert artifacts.collect_orphans(db, st, grace_s=0) == 1  # version 1: no row names it
    assert artifacts.locate(db, st, art_id)[1].read_bytes() == b"version 2"
    assert not list((st.root / "tmp").iterdir())


def test_files_of_an_old_data_directory_are_still_served(
        store: tuple[Database, ArtifactStore, int]) -> None:
    db, st, run_id = store
    art_id = _put(db, st, run_id, "config.json", b"{}")
    # What the store before content addressing wrote: the file at run-<id>/<name>.
    art, blob = artifacts.locate(db, st, art_id)
    legacy = st.root / f"run-{run_id}" / "config.json"
    legacy.parent.mkdir(parents=True)
    legacy.write_bytes(blob.read_bytes())
    blob.unlink()
    assert artifacts.locate(db, st, art_id)[1] == legacy
