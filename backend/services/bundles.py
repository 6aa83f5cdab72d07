"""Import and export of runs as bundles (the format: :mod:`worker.run.bundle`).

:func:`import_bundle` reads a bundle file (``hddrl import`` uploads one, built from run
directories or exported by another service; a route or command may pass any local file)
and stores its runs as normal runs: config, metrics with their wall times, every
checkpoint, evaluations with their episodes and replays, live replays, the study. All
checks run before anything is stored, and the rows go in one transaction: a refused or
failed import leaves the database as it was. A run whose ``key`` is already here (the
same training imported before, or this service's own run) is not stored again.

:func:`export_bundle` writes ended runs (or a whole study) with the same content, so
another service imports them as they are here.

Why one module: import and export are the two directions of one format and check the
same things; the format itself is :mod:`worker.run.bundle`.
"""

from __future__ import annotations

import json
import math
import shutil
import tempfile
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import replace
from datetime import datetime
from pathlib import Path
from typing import Any

import sqlalchemy as sa
from pydantic import ValidationError
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, NotFoundError
from backend.models import (
    Artifact,
    ArtifactKind,
    Evaluation,
    EvaluationCell,
    EvaluationEpisode,
    Job,
    JobKind,
    JobState,
    MetricKey,
    MetricPoint,
    Run,
    Study,
    Variant,
    utcnow,
)
from backend.schemas import ImportedRun, ImportResult
from backend.services import evaluations as evaluations_service
from backend.services import metrics as metrics_service
from backend.services.artifacts import ArtifactStore, check_name
from backend.services.runs import get_run
from worker.config.train import TrainConfig
from worker.errors import TrainingError
from worker.jsonsafe import finite
from worker.run.bundle import (
    EVALUATIONS_DIR,
    KEY_FILES,
    BundleError,
    now_iso,
    origin_here,
    read_bundle,
    run_key,
    sha256_file,
    write_bundle,
)
from worker.run.replay import evaluation_name
from worker.run.rundir import (
    CHECKPOINT_NAME,
    load_run_config,
    milestone_name,
    milestone_step,
    read_checkpoint_file,
    read_json,
)
from worker.service.protocol import EvaluationResult

_TERMINAL = (JobState.SUCCEEDED, JobState.FAILED, JobState.CANCELLED)


def _refuse(message: str) -> InvalidInputError:
    return InvalidInputError(f"bundle: {message}", field="bundle")


@contextmanager
def _scratch(store: ArtifactStore, prefix: str) -> Iterator[Path]:
    """A temporary directory on the artifact store's disk (blobs move, not copy, from it)."""
    root = store.root / "tmp"
    root.mkdir(parents=True, exist_ok=True)
    path = Path(tempfile.mkdtemp(dir=root, prefix=prefix))
    try:
        yield path
    finally:
        shutil.rmtree(path, ignore_errors=True)


# ---------------------------------------------------------------------------- import


class _Plan:
    """One run of the bundle, checked: what its rows and artifacts will be."""

    def __init__(self, index: int, entry: dict[str, Any], work: Path,
                 files: Mapping[str, Any]) -> None:
        self.index, self.entry, self.work, self.files = index, entry, work, files
        self.base = str(entry["dir"])
        self.dir = work / self.base
        self.key = str(entry["key"])
        try:
            cfg = load_run_config(self.dir)
            self.run_json = read_json(self.dir / "run.json") if (
                self.dir / "run.json").is_file() else {}
        except TrainingError as exc:
            raise _refuse(str(exc).replace(str(work) + "/", "")) from None
        self.raw_config = read_json(self.dir / "config.json")
        self.cfg: TrainConfig = replace(cfg, llc_from=None, init_from=None)
        # Everything under the run's folder is the run's; evaluations are stored apart.
        prefix = self.base + "/"
        self.names = sorted(n[len(prefix):] for n in files if n.startswith(prefix))
        for name in self.names:
            try:
                check_name(name)
            except InvalidInputError:
                raise _refuse(f"{self.base}/{name}: not a name a run's file may have") from None
        self.sums = {n: str(files[prefix + n]["sha256"]) for n in self.names}
        if CHECKPOINT_NAME not in self.sums:
            raise _refuse(f"{self.base}: incomplete run: no {CHECKPOINT_NAME}")
        if run_key({n: s for n, s in self.sums.items()
                    if n in KEY_FILES or n.startswith("checkpoints/")}) != self.key:
            raise _refuse(f"{self.base}: its key does not match its files (changed after "
                          "export)")
        for name in self.names:
            if name.startswith("checkpoints/") and name.endswith(".pt"):
                try:
                    read_checkpoint_file(self.dir / name)
                except TrainingError as exc:
                    raise _refuse(str(exc).replace(str(work) + "/", "")) from None
        self.metrics = self._metrics()
        self.evaluations = [self._evaluation(k, ev)
                            for k, ev in enumerate(entry.get("evaluations") or [])]
        self.steps = int(self.run_json.get("steps") or entry.get("steps_done") or 0)

    def _metrics(self) -> list[tuple[int, float, dict[str, float]]]:
        path = self.dir / "metrics.jsonl"
        if not path.is_file():
            return []
        out: list[tuple[int, float, dict[str, float]]] = []
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
                step, values = int(rec["step"]), rec.get("metrics", rec.get("values"))
                wall = float(rec.get("wall_time") or 0.0)
                if not isinstance(values, dict) or step < 0:
                    raise ValueError("no metrics")
                kept = {str(k): float(v) for k, v in values.items()
                        if isinstance(v, int | float) and math.isfinite(float(v))}
            except (ValueError, KeyError, TypeError) as exc:
                raise _refuse(f"{self.base}/metrics.jsonl line {n} is unreadable ({exc})"
                              ) from None
            out.append((step, wall if math.isfinite(wall) else 0.0, kept))
        # One point per (key, step): a resumed run may have logged a step twice; last wins.
        merged: dict[int, tuple[float, dict[str, float]]] = {}
        for step, wall, values in out:
            old = merged.get(step, (wall, {}))[1]
            merged[step] = (wall, {**old, **values})
        return [(s, w, v) for s, (w, v) in sorted(merged.items())]

    def _evaluation(self, k: int, ev: dict[str, Any]) -> dict[str, Any]:
        where = f"{self.base} evaluations[{k}]"
        rel = str(ev.get("file", ""))
        path = self.work / rel
        if not rel.startswith(self.base + "/") or rel not in self.files or not path.is_file():
            raise _refuse(f"{where}: its result file {rel!r} is not in the bundle")
        try:
            raw = json.loads(path.read_text(encoding="utf-8"))
            result = EvaluationResult.model_validate(finite(raw))
        except (OSError, ValueError, ValidationError) as exc:
            first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise _refuse(f"{rel}: not an evaluation result ({first[:200]})") from None
        config = ev.get("config")
        if not isinstance(config, dict) or "smoothness" not in config:
            raise _refuse(f"{where}: no config")
        replays = str(ev.get("replays") or "")
        prefix = replays[len(self.base) + 1:] + "/" if replays.startswith(self.base + "/") \
            else None
        files = [n for n in self.names if prefix and n.startswith(prefix)]
        return {"result": result, "config": config, "replay_prefix": prefix,
                "replays": files, "file": rel[len(self.base) + 1:],
                "created_at": ev.get("created_at"), "finished_at": ev.get("finished_at")}


def import_bundle(db: Database, store: ArtifactStore, keys: metrics_service.KeyCache,
                  path: Path, *, max_attempts: int = 3) -> ImportResult:
    """Store the runs of the bundle at ``path`` (see the module docstring); a run already
    here is reported as such ("already imported as run N"). Raises
    :class:`InvalidInputError` (field ``bundle``, one line) for a bundle that is not
    complete, was changed after export, or is of an unknown version."""
    with _scratch(store, "import-") as work:
        try:
            manifest = read_bundle(path, work)
        except BundleError as exc:
            raise _refuse(str(exc)) from None
        files: dict[str, Any] = manifest["files"]
        plans = [_Plan(k, entry, work, files) for k, entry in enumerate(manifest["runs"])]
        try:
            return _store(db, store, keys, manifest, plans, work, max_attempts)
        except IntegrityError:
            # Another import of the same runs committed first: report what it stored.
            with db.read() as s:
                found = _existing(s, [p.key for p in plans])
            if len(found) == len(plans):
                return _result(manifest, plans, found, set(), None)
            raise ConflictError("bundle: another import of these runs is under way; retry",
                                field="bundle") from None


def _existing(s: Session, keys: Sequence[str]) -> dict[str, Run]:
    return {str(r.import_key): r for r in s.scalars(
        sa.select(Run).where(Run.import_key.in_(list(keys))))}


def _store(db: Database, store: ArtifactStore, keys: metrics_service.KeyCache,
           manifest: dict[str, Any], plans: list[_Plan], work: Path,
           max_attempts: int) -> ImportResult:
    with db.write() as s:
        found = _existing(s, [p.key for p in plans])
        new = [p for p in plans if p.key not in found]
        study_id = next((r.study_id for r in found.values() if r.study_id is not None), None)
        study = manifest.get("study")
        if new and isinstance(study, dict) and study_id is None:
            row = Study(name=str(study.get("name") or "imported study")[:200],
                        spec=dict(study.get("spec") or {}))
            s.add(row)
            s.flush()
            study_id = row.id
        ids = {p.index: found[p.key].id for p in plans if p.key in found}
        # Transfer sources first, so their new ids are known to the runs that name them.
        for plan in sorted(new, key=lambda p: p.entry.get("llc_from") is not None):
            in_study = study_id if plan.entry.get("in_study", True) else None
            ids[plan.index] = _store_run(s, store, keys, manifest, plan, work, ids,
                                         in_study, max_attempts)
        return _result(manifest, plans, found, {p.key for p in new}, study_id, ids)


def _llc_source(s: Session, plan: _Plan, ids: Mapping[int, int]) -> int | None:
    src = plan.entry.get("llc_from")
    if isinstance(src, int) and src in ids:
        return ids[src]
    key = plan.entry.get("llc_from_key")
    if isinstance(key, str):
        return s.scalar(sa.select(Run.id).where(Run.import_key == key))
    return None


def _when(value: Any, default: datetime | None) -> datetime | None:
    if isinstance(value, str):
        try:
            parsed = datetime.fromisoformat(value)
            return parsed if parsed.tzinfo is not None else default
        except ValueError:
            return default
    return default


def _store_run(s: Session, store: ArtifactStore, keys: metrics_service.KeyCache,
               manifest: dict[str, Any], plan: _Plan, work: Path, ids: Mapping[int, int],
               study_id: int | None, max_attempts: int) -> int:
    entry, cfg, now = plan.entry, plan.cfg, utcnow()
    try:
        status = JobState(str(entry.get("status") or "cancelled"))
    except ValueError:
        status = JobState.CANCELLED
    if status not in _TERMINAL:
        status = JobState.CANCELLED
    error = entry.get("error") if status != JobState.SUCCEEDED else None
    if status == JobState.CANCELLED and not error:
        error = (f"imported before it finished ({plan.steps:,} of "
                 f"{int(cfg.total_steps or 0):,} physics steps)")
    origin_src = manifest.get("origin") or {}
    origin = {
        "imported_at": now.isoformat(), "bundle_created_at": manifest.get("created_at"),
        "kind": origin_src.get("kind"), "service": origin_src.get("service"),
        "host": origin_src.get("host"), "hddrl": origin_src.get("hddrl"),
        "run_id": entry.get("origin_id"), "path": entry.get("path"),
        "earlier": entry.get("origin"),
    }
    prov = entry.get("provenance") or plan.raw_config.get("provenance")
    llc = _llc_source(s, plan, ids)
    transfer = entry.get("variant") == Variant.TRANSFER.value or llc is not None
    run = Run(
        study_id=study_id, task=cfg.task, arch=cfg.arch, seed=cfg.seed,
        total_steps=int(cfg.total_steps or 0), config=cfg.to_dict(),
        variant=Variant.TRANSFER if transfer else Variant.SCRATCH, llc_from_run_id=llc,
        status=status, attempts=0, worker=entry.get("worker") or origin_src.get("host"),
        steps_done=plan.steps, metrics_version=1, error=error,
        created_at=_when(entry.get("created_at"), now) or now,
        started_at=_when(entry.get("started_at"), None),
        finished_at=_when(entry.get("finished_at"), now),
        provenance=prov if isinstance(prov, dict) else None, origin=finite(origin),
        import_key=plan.key,
    )
    s.add(run)
    s.flush()
    s.add(Job(kind=JobKind.TRAIN, run_id=run.id, state=status, attempts=0,
              max_attempts=max_attempts, worker="import", error=error,
              created_at=run.created_at, started_at=run.started_at,
              finished_at=run.finished_at))
    if plan.metrics:
        metrics_service.store_points(s, keys, run.id, plan.metrics)
    by_eval = {name: ev for ev in plan.evaluations for name in ev["replays"]}
    skip = {ev["file"] for ev in plan.evaluations}
    own: dict[str, Artifact] = {}
    for name in plan.names:
        if name in by_eval or name in skip or name.startswith(EVALUATIONS_DIR + "/"):
            continue  # an evaluation's files go with it (named by its new id)
        kind = (ArtifactKind.CHECKPOINT if name.startswith("checkpoints/")
                else ArtifactKind.REPLAY if name.endswith(".npz") else ArtifactKind.FILE)
        step = milestone_step(name) if kind == ArtifactKind.CHECKPOINT \
            else None
        if name == CHECKPOINT_NAME:
            step = plan.steps
        own[name] = _put(s, store, run.id, plan, name, name, kind, step, None)
    for ev in plan.evaluations:
        _store_evaluation(s, store, plan, run, ev, own, max_attempts)
    return run.id


def _put(s: Session, store: ArtifactStore, run_id: int, plan: _Plan, src: str, name: str,
         kind: ArtifactKind, step: int | None, evaluation_id: int | None) -> Artifact:
    path = plan.dir / src
    return store.commit(s, path, run_id, name, kind, path.stat().st_size, plan.sums[src],
                        step, evaluation_id)


def _store_evaluation(s: Session, store: ArtifactStore, plan: _Plan, run: Run,
                      ev: dict[str, Any], own: Mapping[str, Artifact],
                      max_attempts: int) -> None:
    config = dict(ev["config"])
    row = Evaluation(run_id=run.id, status=JobState.SUCCEEDED, config=config,
                     created_at=_when(ev.get("created_at"), run.finished_at) or utcnow(),
                     finished_at=_when(ev.get("finished_at"), run.finished_at) or utcnow())
    s.add(row)
    s.flush()
    try:
        evaluations_service.store_result(s, row, ev["result"])
    except InvalidInputError as exc:
        raise _refuse(f"{plan.base}/{ev['file']}: {exc.message}") from None
    step = config.get("step")
    ckpt = own.get(milestone_name(int(step))) if isinstance(step, int) else None
    s.add(Job(kind=JobKind.EVALUATE, run_id=run.id, evaluation_id=row.id,
              state=JobState.SUCCEEDED, attempts=0, max_attempts=max_attempts,
              worker="import", checkpoint_id=ckpt.id if ckpt is not None else None,
              created_at=row.created_at, finished_at=row.finished_at))
    for src in ev["replays"]:
        file = src[len(ev["replay_prefix"]):]
        _put(s, store, run.id, plan, src, evaluation_name(row.id, file), ArtifactKind.REPLAY,
             None, row.id)


def _result(manifest: dict[str, Any], plans: list[_Plan], found: Mapping[str, Run],
            created: set[str], study_id: int | None,
            ids: Mapping[int, int] | None = None) -> ImportResult:
    items = []
    for p in plans:
        run_id = (ids or {}).get(p.index) or found[p.key].id
        label = p.entry.get("path") or (
            f"run {p.entry['origin_id']}" if p.entry.get("origin_id") is not None else p.base)
        items.append(ImportedRun(
            run_id=run_id, key=p.key, source=str(label), created=p.key in created,
            message=(f"{label}: imported as run {run_id}" if p.key in created
                     else f"{label}: already imported as run {run_id}")))
    return ImportResult(runs=items, study_id=study_id)


# ---------------------------------------------------------------------------- export


def _select_runs(s: Session, run_ids: Sequence[int], study_id: int | None) -> list[Run]:
    runs: list[Run] = []
    if study_id is not None:
        if s.get(Study, study_id) is None:
            raise NotFoundError(f"study {study_id} does not exist", field="study_id")
        runs = list(s.scalars(sa.select(Run).where(Run.study_id == study_id).order_by(Run.id)))
        if not runs:
            raise InvalidInputError(f"study_id: study {study_id} has no runs",
                                    field="study_id")
    for rid in run_ids:
        run = get_run(s, rid)
        if run not in runs:
            runs.append(run)
    if not runs:
        raise InvalidInputError("run_ids: name at least one run or a study", field="run_ids")
    # Transfer sources travel with the runs that load them (outside the study).
    k = 0
    while k < len(runs):
        src = runs[k].llc_from_run_id
        if src is not None and all(r.id != src for r in runs):
            runs.append(get_run(s, src))
        k += 1
    for run in runs:
        if run.status not in _TERMINAL:
            raise ConflictError(f"run {run.id} is {run.status.value}; export it once it has "
                                "ended", field="run_ids")
    return runs


def export_bundle(db: Database, store: ArtifactStore, out: Path, *,
                  run_ids: Sequence[int] = (), study_id: int | None = None,
                  service: str | None = None) -> dict[str, Any]:
    """Write the ended runs ``run_ids`` and/or every run of ``study_id`` (with the
    transfer sources they load) to the bundle ``out``; returns its manifest."""
    with db.write() as s, _scratch(store, "export-") as work:
        runs = _select_runs(s, run_ids, study_id)
        index = {r.id: k for k, r in enumerate(runs)}
        files: dict[str, Path] = {}
        entries = [_export_run(s, store, run, k, index, work, files, study_id)
                   for k, run in enumerate(runs)]
        study_row = s.get(Study, study_id) if study_id is not None else None
        manifest = {
            "created_at": now_iso(),
            "origin": origin_here(kind="service", service=service,
                                  run_ids=[r.id for r in runs], study_id=study_id),
            "study": None if study_row is None else {
                "name": study_row.name, "spec": study_row.spec, "origin_id": study_row.id},
            "runs": entries,
        }
        return write_bundle(out, manifest, files)


def _export_run(s: Session, store: ArtifactStore, run: Run, k: int, index: Mapping[int, int],
                work: Path, files: dict[str, Path], study_id: int | None) -> dict[str, Any]:
    base = f"runs/{k}"
    arts = list(s.scalars(sa.select(Artifact).where(Artifact.run_id == run.id)
                          .order_by(Artifact.name)))
    sums: dict[str, str] = {}
    for art in arts:
        if art.kind == ArtifactKind.VIDEO or art.name.startswith(EVALUATIONS_DIR + "/"):
            continue
        path = store.file_of(art)
        if path is None:
            raise ConflictError(f"run {run.id}: artifact {art.name} has no file on the "
                                "service", field="run_ids")
        files[f"{base}/{art.name}"] = path
        sums[art.name] = art.sha256
    if CHECKPOINT_NAME not in sums:
        raise ConflictError(f"run {run.id} has no checkpoint to export", field="run_ids")
    if "config.json" not in sums:  # a run that ended before uploading it
        path = work / f"{k}-config.json"
        path.write_text(json.dumps(run.config, indent=2, sort_keys=True), encoding="utf-8")
        files[f"{base}/config.json"] = path
        sums["config.json"] = sha256_file(path)
    metrics_path = work / f"{k}-metrics.jsonl"
    # The service's points when it holds any: the worker's file plus what its job loop adds
    # (the system/ metrics), i.e. what the dashboard shows; else the worker's own file.
    if _write_metrics(s, run.id, metrics_path):
        files[f"{base}/metrics.jsonl"] = metrics_path
    if run.import_key is None:
        run.import_key = run_key({n: v for n, v in sums.items()
                                  if n in KEY_FILES or n.startswith("checkpoints/")})
        s.flush()
    evs = []
    done = s.scalars(sa.select(Evaluation).where(
        Evaluation.run_id == run.id, Evaluation.status == JobState.SUCCEEDED)
        .order_by(Evaluation.id)).all()
    for j, ev in enumerate(done):
        evs.append(_export_evaluation(s, store, ev, f"{base}/{EVALUATIONS_DIR}/{j}", work,
                                      files))
    src = run.llc_from_run_id
    return {
        "dir": base, "key": run.import_key, "origin_id": run.id, "task": run.task,
        "arch": run.arch, "seed": run.seed, "variant": run.variant.value,
        "status": run.status.value, "error": run.error, "steps_done": run.steps_done,
        "worker": run.worker, "created_at": run.created_at.isoformat(),
        "started_at": run.started_at.isoformat() if run.started_at else None,
        "finished_at": run.finished_at.isoformat() if run.finished_at else None,
        "llc_from": index.get(src) if src is not None else None,
        "llc_from_key": s.scalar(sa.select(Run.import_key).where(Run.id == src))
        if src is not None else None,
        "in_study": study_id is not None and run.study_id == study_id,
        "provenance": run.provenance, "origin": run.origin, "evaluations": evs,
    }


def _write_metrics(s: Session, run_id: int, path: Path) -> bool:
    rows = s.execute(sa.select(MetricPoint.step, MetricKey.name, MetricPoint.value,
                               MetricPoint.wall_time)
                     .join(MetricKey, MetricKey.id == MetricPoint.key_id)
                     .where(MetricPoint.run_id == run_id)
                     .order_by(MetricPoint.step, MetricKey.name))
    by_step: dict[int, tuple[float, dict[str, float]]] = {}
    for step, name, value, wall in rows:
        wall0, values = by_step.setdefault(int(step), (float(wall), {}))
        values[str(name)] = float(value)
        by_step[int(step)] = (max(wall0, float(wall)), values)
    if not by_step:
        return False
    with path.open("w", encoding="utf-8") as fh:
        for step, (wall, values) in sorted(by_step.items()):
            fh.write(json.dumps({"step": step, "wall_time": wall, "metrics": values}) + "\n")
    return True


def _export_evaluation(s: Session, store: ArtifactStore, ev: Evaluation, base: str,
                       work: Path, files: dict[str, Path]) -> dict[str, Any]:
    cells = s.scalars(sa.select(EvaluationCell).where(EvaluationCell.evaluation_id == ev.id)
                      .order_by(EvaluationCell.smoothness.desc())).all()
    eps = s.scalars(sa.select(EvaluationEpisode)
                    .where(EvaluationEpisode.evaluation_id == ev.id)
                    .order_by(EvaluationEpisode.smoothness.desc(),
                              EvaluationEpisode.index)).all()
    result: dict[str, Any] = {
        **(ev.result or {}),
        "terrains": {c.smoothness: c.stats for c in cells},
        "episodes": [{**e.extra, "smoothness": float(e.smoothness), "index": e.index,
                      "return": e.ret, "success": e.success, "power": e.power,
                      "length": e.length} for e in eps],
    }
    path = work / f"{base.replace('/', '-')}.json"
    path.write_text(json.dumps(result), encoding="utf-8")
    files[f"{base}.json"] = path
    prefix = evaluation_name(ev.id, "")
    for art in s.scalars(sa.select(Artifact).where(Artifact.evaluation_id == ev.id,
                                                   Artifact.kind == ArtifactKind.REPLAY)):
        blob = store.file_of(art)
        if blob is not None and art.name.startswith(prefix):
            files[f"{base}/{art.name[len(prefix):]}"] = blob
    return {"file": f"{base}.json", "replays": base, "config": ev.config,
            "created_at": ev.created_at.isoformat(),
            "finished_at": ev.finished_at.isoformat() if ev.finished_at else None}
