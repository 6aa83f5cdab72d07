"""Example studies shipped with the repository (``examples/<name>.tar``, bundles in the
format of :mod:`worker.bundle`): listed for the dashboard's empty Runs page and loaded
only when somebody asks (``POST /api/examples/{name}/load``, ``hddrl example load``).

Loading is an ordinary import (:func:`backend.services.bundles.import_bundle`), so it is
all-or-nothing and idempotent: a second load finds the runs by their keys and stores
nothing.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Final

import sqlalchemy as sa

from backend.db import Database
from backend.errors import InvalidInputError, NotFoundError
from backend.models import Run
from backend.schemas import ExamplePublic, ImportResult
from backend.services import bundles
from backend.services import metrics as metrics_service
from backend.services.artifacts import ArtifactStore
from backend.settings import Settings
from worker.run.bundle import BundleError, read_manifest

ROOT: Final = Path(__file__).resolve().parents[2]
NAME: Final = re.compile(r"^[a-z0-9][a-z0-9-]{0,63}$")


def examples_dir(settings: Settings) -> Path:
    return settings.examples_dir or ROOT / "examples"


def _path(settings: Settings, name: str) -> Path:
    if not NAME.match(name):
        raise InvalidInputError(f"name: {name!r} is not an example's name (lower-case "
                                "letters, digits and dashes)", field="name")
    path = examples_dir(settings) / f"{name}.tar"
    if not path.is_file():
        raise NotFoundError(f"no example named {name!r} on this service")
    return path


def _describe(db: Database, name: str, path: Path) -> ExamplePublic:
    try:
        manifest = read_manifest(path)
    except BundleError as exc:
        raise InvalidInputError(f"example {name}: {exc}", field="name") from None
    study = manifest.get("study") or {}
    keys = [str(r["key"]) for r in manifest["runs"]]
    with db.read() as s:
        found = s.execute(sa.select(Run.id, Run.study_id).where(
            Run.import_key.in_(keys))).all()
    return ExamplePublic(
        name=name,
        title=str(study.get("name") or name),
        runs=len(keys),
        size_bytes=path.stat().st_size,
        loaded_runs=len(found),
        study_id=next((sid for _, sid in found if sid is not None), None),
    )


def list_examples(db: Database, settings: Settings) -> list[ExamplePublic]:
    """Every example on this service, with whether (and where) it is loaded already."""
    root = examples_dir(settings)
    if not root.is_dir():
        return []
    return [_describe(db, p.stem, p) for p in sorted(root.glob("*.tar")) if NAME.match(p.stem)]


def load_example(db: Database, store: ArtifactStore, keys: metrics_service.KeyCache,
                 settings: Settings, name: str) -> ImportResult:
    """Import example ``name``; runs already here are named, not stored twice."""
    return bundles.import_bundle(db, store, keys, _path(settings, name),
                                 max_attempts=settings.max_attempts)
