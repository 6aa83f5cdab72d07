"""Runs and studies: validation against the engine's config, creation, listing, cancel."""

from __future__ import annotations

import hashlib
import itertools
from collections.abc import Mapping
from typing import Any, Final, Literal, TypeVar

import sqlalchemy as sa
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, NotFoundError
from backend.models import (
    Artifact,
    Job,
    JobKind,
    JobState,
    Run,
    RunTag,
    Study,
    Variant,
    utcnow,
)
from backend.schemas import (
    MAX_STUDY_RUNS,
    Page,
    ResumeInfo,
    RunCreate,
    RunPublic,
    StudyCreate,
    StudyPublic,
)
from backend.services import aggregates, caps, filters, meta
from backend.settings import Settings
from worker.agents.architectures import ARCH_LABELS
from worker.config.catalog import IDENTITY_FIELDS
from worker.config.train import CONFIG_KEYS, TrainConfig, TransferSource, check_transfer, pack_key
from worker.errors import ConfigError
from worker.run.rundir import CHECKPOINT_NAME

CONFIG_FIELDS: Final = CONFIG_KEYS
"""Keys a config override may set: TrainConfig fields and the flat PPO keys (lr, epochs, ...)."""
_T = TypeVar("_T")
LLC_PREFIX: Final = "run:"
"""How the API shows a run's transfer source inside its config (``run:<id>``). The one stored
reference is ``Run.llc_from_run_id``; the stored config leaves ``llc_from`` unset and each worker
sets it to the directory it fetched the source into (migration 0003)."""


def shown_config(run: Run) -> dict[str, Any]:
    """The run's config as the API shows it: the source named as ``run:<id>``."""
    config = dict(run.config)
    if run.llc_from_run_id is not None:
        config["llc_from"] = f"{LLC_PREFIX}{run.llc_from_run_id}"
    return config


def public(run: Run, latest: dict[str, float] | None = None,
           tags: list[str] | None = None) -> RunPublic:
    return RunPublic(
        id=run.id, study_id=run.study_id, task=run.task, arch=run.arch,
        label=ARCH_LABELS.get(run.arch, run.arch), seed=run.seed, total_steps=run.total_steps,
        variant=run.variant, config=shown_config(run), llc_from=run.llc_from_run_id,
        status=run.status, attempts=run.attempts, worker=run.worker, steps_done=run.steps_done,
        progress=min(1.0, run.steps_done / run.total_steps) if run.total_steps else 0.0,
        error=run.error, created_at=run.created_at, started_at=run.started_at,
        finished_at=run.finished_at, latest=latest or {}, provenance=run.provenance,
        origin=run.origin, name=run.name,
        tags=tags or [], notes=run.notes, archived=run.archived_at is not None,
        archived_at=run.archived_at,
    )


def tags_of(session: Session, run_ids: list[int]) -> dict[int, list[str]]:
    """Each run's tags, sorted."""
    out: dict[int, list[str]] = {}
    for chunk in _chunks(run_ids):
        for run_id, tag in session.execute(sa.select(RunTag.run_id, RunTag.tag).where(
                RunTag.run_id.in_(chunk)).order_by(RunTag.run_id, RunTag.tag)):
            out.setdefault(int(run_id), []).append(tag)
    return out


def _chunks(ids: list[int], n: int = 500) -> list[list[int]]:
    return [ids[i:i + n] for i in range(0, len(ids), n)]


def get_run(session: Session, run_id: int) -> Run:
    run = session.get(Run, run_id)
    if run is None:
        raise NotFoundError(f"run {run_id} does not exist", field="run_id")
    return run


# ---------------------------------------------------------------------------- validation


def check_llc_source(session: Session, src_id: int, task: int, arch: str) -> Run:
    """The Task-1 run a Task-2/3 hierarchical run takes its frozen low level from
    (the engine's :func:`check_transfer`, on the database's row)."""
    try:
        check_transfer("llc_from", task, arch)
    except ConfigError as exc:  # the request alone is wrong (the schema says so too)
        raise InvalidInputError(str(exc), field="llc_from") from None
    src = session.get(Run, src_id)
    if src is None:
        raise NotFoundError(f"llc_from: run {src_id} does not exist", field="llc_from")
    try:
        check_transfer("llc_from", task, arch, TransferSource(
            name=f"run {src_id}", task=src.task, arch=src.arch,
            succeeded=src.status == JobState.SUCCEEDED, state=src.status.value,
        ))
    except ConfigError as exc:  # the run named is no source for it (yet): its state
        raise ConflictError(str(exc), field="llc_from") from None
    return src


def _integer_keys() -> frozenset[str]:
    from worker.config import catalog

    keys = {f.key for f in catalog.walk_fields(TrainConfig) if f.type.startswith("integer")}
    return frozenset(keys | ({"n_epochs"} if "epochs" in keys else set()))


def _json_integers(overrides: Mapping[str, Any]) -> dict[str, Any]:
    """Integer fields written as JSON Schema allows (``400.0``) as the integers they are,
    as at the top level of a request (a fraction stays, and the engine refuses it)."""
    def whole(v: Any) -> Any:
        if isinstance(v, float) and v.is_integer():
            return int(v)
        return [whole(x) for x in v] if isinstance(v, list) else v

    ints = _integer_keys()
    return {k: whole(v) if k in ints else v for k, v in overrides.items()}


def resolve_config(
    task: int, arch: str, seed: int, total_steps: int | None,
    overrides: Mapping[str, Any],
) -> TrainConfig:
    """The engine's own validation, with errors naming the request field (the transfer
    source is checked by :func:`check_llc_source` and stored beside the config)."""
    for key in overrides:
        if key in IDENTITY_FIELDS:
            raise InvalidInputError(
                f"overrides.{key}: set {key} at the top level of the request"
                if key in {"task", "arch", "seed", "total_steps", "llc_from"}
                else f"overrides.{key}: not settable through the service",
                field=f"overrides.{key}",
            )
    unknown = sorted(set(overrides) - CONFIG_FIELDS)
    if unknown:
        settable = ", ".join(sorted(CONFIG_FIELDS - IDENTITY_FIELDS))
        raise InvalidInputError(
            f"overrides.{unknown[0]}: unknown config field(s) {', '.join(unknown)}; "
            f"known: {settable}", field=f"overrides.{unknown[0]}",
        )
    data: dict[str, Any] = {**_json_integers(overrides), "task": task, "arch": arch,
                            "seed": seed}
    if total_steps is not None:
        data["total_steps"] = total_steps
    try:
        return TrainConfig.from_dict(data).resolve()
    except ConfigError as exc:
        field = _config_field(str(exc), overrides)
        message = str(exc) if field == str(exc).split(" ", 1)[0] else f"{field}: {exc}"
        raise InvalidInputError(message, field=field) from None
    except (TypeError, ValueError, OverflowError) as exc:
        # Values of a type the dataclass checks do not anticipate (e.g. huge integers).
        raise InvalidInputError(f"overrides: {exc}", field="overrides") from None


def _config_field(message: str, overrides: Mapping[str, Any]) -> str:
    head = message.split(" ", 1)[0].rstrip(":")
    if head in overrides:
        return f"overrides.{head}"
    if head in CONFIG_FIELDS:
        return head
    return "overrides"


# ---------------------------------------------------------------------------- creation


def _new_run(
    session: Session, settings: Settings, task: int, arch: str, seed: int,
    total_steps: int | None, overrides: Mapping[str, Any], llc_from: int | None,
    study_id: int | None = None,
) -> Run:
    if llc_from is not None:
        check_llc_source(session, llc_from, task, arch)
    cfg = resolve_config(task, arch, seed, total_steps, overrides)
    meta.check_limits(cfg, settings, dict(overrides))
    run = Run(
        study_id=study_id, task=cfg.task, arch=cfg.arch, seed=cfg.seed,
        total_steps=int(cfg.total_steps or 0), config=cfg.to_dict(),
        variant=Variant.TRANSFER if llc_from is not None else Variant.SCRATCH,
        llc_from_run_id=llc_from, status=JobState.QUEUED,
    )
    session.add(run)
    session.flush()
    session.add(Job(kind=JobKind.TRAIN, run_id=run.id, state=JobState.QUEUED,
                    max_attempts=settings.max_attempts, pack_key=pack_hash(cfg)))
    return run


def pack_hash(cfg: TrainConfig) -> str:
    """What jobs that may share a pack have in common (``worker.config.train.pack_key``)."""
    return hashlib.sha256(pack_key(cfg).encode()).hexdigest()


def create_run(db: Database, settings: Settings, body: RunCreate) -> RunPublic:
    with db.write() as s:
        caps.check_training(s, settings, 1, "task")
        run = _new_run(s, settings, body.task, body.arch, body.seed, body.total_steps,
                       body.overrides, body.llc_from)
        s.flush()
        return public(run)


def create_study(db: Database, settings: Settings, body: StudyCreate) -> StudyPublic:
    """One run per (task, arch, seed); Task-2/3 hierarchical runs take ``llc_from[arch]``."""
    tasks, archs, seeds = _unique(body.tasks), _unique(body.archs), _unique(body.seeds)
    n = len(tasks) * len(archs) * len(seeds)
    if n > MAX_STUDY_RUNS:
        raise InvalidInputError(
            f"seeds: a study may hold at most {MAX_STUDY_RUNS} runs; "
            f"{len(tasks)} tasks x {len(archs)} archs x {len(seeds)} seeds = {n}",
            field="seeds",
        )
    with db.write() as s:
        caps.check_training(s, settings, n, "seeds")
        study = Study(name=body.name or f"study {utcnow():%Y-%m-%d %H:%M}",
                      spec=body.model_dump(mode="json"))
        s.add(study)
        s.flush()
        runs = []
        for task, arch, seed in itertools.product(tasks, archs, seeds):
            src = body.llc_from.get(arch) if task != 1 else None
            try:
                runs.append(_new_run(s, settings, task, arch, seed, body.total_steps,
                                     body.overrides, src, study_id=study.id))
            except (InvalidInputError, NotFoundError, ConflictError) as exc:
                field = exc.field or ""
                if field == "llc_from":
                    field = f"llc_from.{arch}"
                raise type(exc)(f"task {task}, {arch}, seed {seed}: {exc.message}",
                                field=field) from None
        s.flush()
        return _study_public(study, runs)


def _unique(items: list[_T]) -> list[_T]:
    return list(dict.fromkeys(items))


def _study_public(study: Study, runs: list[Run]) -> StudyPublic:
    counts: dict[str, int] = {}
    for r in runs:
        counts[r.status.value] = counts.get(r.status.value, 0) + 1
    return StudyPublic(id=study.id, name=study.name, spec=study.spec,
                       created_at=study.created_at, run_ids=[r.id for r in runs],
                       status_counts=counts, tags=list(study.tags or []), notes=study.notes,
                       archived=study.archived_at is not None)


def get_study(db: Database, study_id: int) -> StudyPublic:
    with db.read() as s:
        study = s.get(Study, study_id)
        if study is None:
            raise NotFoundError(f"study {study_id} does not exist", field="study_id")
        runs = s.scalars(sa.select(Run).where(Run.study_id == study_id).order_by(Run.id)).all()
        return _study_public(study, list(runs))


def list_studies(db: Database, offset: int, limit: int,
                 archived: ArchivedFilter = "exclude") -> Page[StudyPublic]:
    conds = _archived_conds(Study.archived_at, archived)
    with db.read() as s:
        total = s.scalar(sa.select(sa.func.count()).select_from(Study).where(*conds)) or 0
        studies = s.scalars(sa.select(Study).where(*conds).order_by(Study.id.desc())
                            .offset(offset).limit(limit)).all()
        items = []
        for study in studies:
            runs = s.scalars(sa.select(Run).where(Run.study_id == study.id)).all()
            items.append(_study_public(study, list(runs)))
        return Page[StudyPublic](items=items, total=total, offset=offset, limit=limit)


# ---------------------------------------------------------------------------- reading


def read_run(db: Database, run_id: int) -> RunPublic:
    with db.read() as s:
        run = get_run(s, run_id)
        out = public(run, aggregates.latest_values(s, [run.id]).get(run.id),
                     tags_of(s, [run.id]).get(run.id))
        out.resume = resume_info(s, run)
        return out


def resume_info(session: Session, run: Run) -> ResumeInfo | None:
    """What resuming this run would do (None while it is queued or running)."""
    if not run.status.terminal:
        return None
    step = session.scalar(sa.select(Artifact.step).where(
        Artifact.run_id == run.id, Artifact.name == CHECKPOINT_NAME))
    if step is None:
        detail = "no checkpoint stored: a retry trains from the start"
    else:
        detail = (f"continues from its checkpoint at {int(step):,} physics steps, keeping "
                  "its metrics")
    if run.status == JobState.SUCCEEDED:
        detail += "; it has finished, so give a larger total_steps to extend it"
    if run.archived_at is not None:
        detail += " (restore it first: it is archived)"
    return ResumeInfo(from_step=None if step is None else int(step), detail=detail)


ArchivedFilter = Literal["exclude", "include", "only"]


def _archived_conds(column: Any, archived: ArchivedFilter) -> list[sa.ColumnElement[bool]]:
    if archived == "exclude":
        return [column.is_(None)]
    if archived == "only":
        return [column.is_not(None)]
    return []


MAX_FILTERED_RUNS: Final = 100_000
"""Most runs a config filter reads (they are matched in Python)."""


def list_runs(
    db: Database, *, task: int | None = None, arch: str | None = None,
    statuses: list[JobState] | None = None, study: int | None = None, offset: int = 0,
    limit: int = 50,
    tags: list[str] | None = None, q: str | None = None,
    config: list[filters.ConfigFilter] | None = None, archived: ArchivedFilter = "exclude",
    run_ids: list[int] | None = None,
) -> Page[RunPublic]:
    """Newest first. ``statuses``: runs in any of them; ``tags``: runs with every one of
    them; ``q``: in the name or notes (any case); ``config``: every filter holds;
    ``archived``: left out by default."""
    conds: list[sa.ColumnElement[bool]] = _archived_conds(Run.archived_at, archived)
    if task is not None:
        conds.append(Run.task == task)
    if arch is not None:
        conds.append(Run.arch == arch)
    if statuses:
        conds.append(Run.status.in_(sorted(set(statuses))))
    if study is not None:
        conds.append(Run.study_id == study)
    if run_ids is not None:
        conds.append(Run.id.in_(run_ids))
    wanted = list(dict.fromkeys(tags or []))
    if wanted:  # runs with every one: one grouped query (one EXISTS each nests too deep)
        conds.append(Run.id.in_(
            sa.select(RunTag.run_id).where(RunTag.tag.in_(wanted)).group_by(RunTag.run_id)
            .having(sa.func.count(sa.distinct(RunTag.tag)) == len(wanted))))
    if q:
        escaped = q.lower().replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_")
        pattern = f"%{escaped}%"
        conds.append(sa.or_(sa.func.lower(Run.name).like(pattern, escape="\\"),
                            sa.func.lower(Run.notes).like(pattern, escape="\\")))
    with db.read() as s:
        if config:
            matched = [r for r in s.scalars(sa.select(Run).where(*conds)
                                            .order_by(Run.id.desc()).limit(MAX_FILTERED_RUNS))
                       if all(f.matches(shown_config(r)) for f in config)]
            total, rows = len(matched), matched[offset:offset + limit]
        else:
            total = s.scalar(sa.select(sa.func.count()).select_from(Run).where(*conds)) or 0
            rows = list(s.scalars(sa.select(Run).where(*conds).order_by(Run.id.desc())
                                  .offset(offset).limit(limit)))
        ids = [r.id for r in rows]
        latest = aggregates.latest_values(s, ids)
        tagged = tags_of(s, ids)
        return Page[RunPublic](items=[public(r, latest.get(r.id), tagged.get(r.id))
                                      for r in rows], total=total, offset=offset, limit=limit)
