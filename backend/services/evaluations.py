"""Evaluations (spec section 9): queued per run, run by a worker, stored per terrain and episode."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sqlalchemy as sa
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
    Run,
)
from backend.schemas import (
    MAX_EPISODES,
    EpisodePublic,
    EvaluationCreate,
    EvaluationPublic,
    EvaluationResult,
)
from backend.services import aggregates, caps
from backend.services.runs import get_run
from backend.settings import Settings
from worker.config.eval import EvalConfig, evaluation_seed
from worker.errors import ConfigError
from worker.jsonsafe import finite
from worker.run.rundir import (
    CHECKPOINT_NAME,
    MILESTONE_TOLERANCE,
    milestone_step,
    near_enough,
    nearest,
)


def smoothness_key(value: float | str) -> str:
    """Terrain keys as the paper's tables write them: "1.0", "0.8", "0.6"."""
    return str(float(value))


def condition_of(config: dict[str, Any] | None) -> str:
    """The condition an evaluation ran under (those stored before conditions: nominal)."""
    cond = (config or {}).get("condition")
    return str(cond.get("name", "nominal")) if isinstance(cond, dict) else "nominal"


def evaluated_step(config: dict[str, Any] | None, result: dict[str, Any] | None) -> int | None:
    """Physics steps of the checkpoint an evaluation evaluated: what its result reports,
    else the milestone it asked for (None: a final one not yet run)."""
    for value in ((result or {}).get("steps"), (config or {}).get("step")):
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    return None


def waiting_for(config: dict[str, Any] | None, status: JobState) -> int | None:
    """The step a queued evaluation waits for (its run has no checkpoint near it yet)."""
    cfg = config or {}
    wanted = cfg.get("requested_step")
    if status != JobState.QUEUED or cfg.get("step") is not None or not isinstance(wanted, int):
        return None
    return wanted


def public(ev: Evaluation, cells: list[EvaluationCell]) -> EvaluationPublic:
    wait = waiting_for(ev.config, ev.status)
    at_step = ev.config.get("step") is not None or ev.config.get("requested_step") is not None
    return EvaluationPublic(
        id=ev.id, run_id=ev.run_id, status=ev.status, config=ev.config,
        checkpoint="step" if at_step else "final",
        step=evaluated_step(ev.config, ev.result),
        requested_step=ev.config.get("requested_step"), waiting_for=wait,
        waiting=None if wait is None else (
            f"waits for the milestone at {wait:,} physics steps (run {ev.run_id}'s checkpoint "
            f"nearest it, within {MILESTONE_TOLERANCE:.0%}); it starts once that is uploaded"),
        terrains={c.smoothness: c.stats for c in cells}, error=ev.error,
        created_at=ev.created_at, finished_at=ev.finished_at,
    )


def checkpoint_artifacts(session: Session, run: Any) -> dict[int, Artifact]:
    """step -> checkpoint artifact an evaluation may take: the run's milestones, and its
    final checkpoint once it has succeeded (its step no longer moves; a run from before
    milestones has only that one)."""
    out: dict[int, Artifact] = {}
    for art in session.scalars(sa.select(Artifact).where(
            Artifact.run_id == run.id, Artifact.kind == ArtifactKind.CHECKPOINT,
            Artifact.step.is_not(None)).order_by(Artifact.id)):
        if art.step is None:
            continue
        if milestone_step(art.name) is not None:
            out[int(art.step)] = art
        elif art.name == CHECKPOINT_NAME and run.status == JobState.SUCCEEDED:
            out.setdefault(int(art.step), art)
    return out


def _listed(have: Sequence[int]) -> str:
    return ", ".join(f"{s:,}" for s in sorted(have)[:20]) or "none"


def no_checkpoint_near(run: Any, step: int, have: Sequence[int]) -> str:
    """Why run ``run`` cannot be evaluated at ``step``."""
    return (f"run {run.id} has no checkpoint within {MILESTONE_TOLERANCE:.0%} of {step:,} "
            f"physics steps (its checkpoints: {_listed(have)})")


def settled(run: Any, have: Sequence[int], step: int) -> bool:
    """Whether the checkpoint of ``run`` nearest ``step`` is known: the run has one at or
    past it (later ones lie farther), or it has ended (no more come)."""
    return run.status.terminal or max(have, default=-1) >= step


def resolve(session: Session, run: Any, step: int) -> tuple[Artifact | None, str | None]:
    """The checkpoint an evaluation of ``run`` at ``step`` takes (None while not known,
    :func:`settled`), or why there is none."""
    have = checkpoint_artifacts(session, run)
    if not settled(run, list(have), step):
        return None, None
    best = nearest(list(have), step)
    if best is None or not near_enough(best, step):
        return None, no_checkpoint_near(run, step, list(have))
    return have[best], None


def pin(session: Session, job: Job, art: Artifact) -> None:
    """Give a queued evaluation job its checkpoint: it may be claimed from now on."""
    job.checkpoint_id, job.wait_step = art.id, None
    ev = session.get_one(Evaluation, job.evaluation_id)
    ev.config = {**ev.config, "step": int(art.step or 0)}  # a new dict: the JSON is saved


def lock_run(session: Session, run_id: int) -> Run:
    """The run's row, held by this transaction (an evaluation request and a milestone upload
    of one run decide in turn whether the evaluation waits)."""
    run = session.scalars(sa.select(Run).where(Run.id == run_id).with_for_update()
                          .execution_options(populate_existing=True)).one_or_none()
    if run is None:
        get_run(session, run_id)  # raises the 404
        raise NotFoundError(f"run {run_id} does not exist", field="run_id")
    return run


def create(
    db: Database, settings: Settings, run_id: int, body: EvaluationCreate,
) -> EvaluationPublic:
    """Queue an evaluation per condition. At a ``step``: of the run's checkpoint nearest it,
    which may run at once if the service holds it (while the run trains too), or waits for
    it (a step the run has not reached yet); without: of the final checkpoint, once the run
    has succeeded."""
    if len(set(body.conditions)) != len(body.conditions):
        raise InvalidInputError(f"conditions: each at most once, got {body.conditions}",
                                field="conditions")
    if body.episodes * len(body.smoothness) * len(body.conditions) > MAX_EPISODES:
        raise InvalidInputError(
            f"episodes: {body.episodes} episodes x {len(body.smoothness)} terrains x "
            f"{len(body.conditions)} conditions is more than {MAX_EPISODES} episodes",
            field="episodes",
        )
    with db.write() as s:
        run = lock_run(s, run_id)
        caps.check_evaluations(s, settings, run_id, len(body.conditions))
        ckpt: Artifact | None = None
        if body.step is None:
            if run.status in (JobState.FAILED, JobState.CANCELLED):
                raise ConflictError(f"run {run_id} {run.status.value}; there is no final "
                                    "checkpoint to evaluate (a milestone may be: give step)",
                                    field="run_id")
        else:
            last = run.total_steps * (1 + MILESTONE_TOLERANCE)
            if body.step > last and not run.status.terminal:
                raise ConflictError(  # the request is fine; this run cannot serve it
                    f"step: run {run_id} trains {run.total_steps:,} physics steps; "
                    f"{body.step:,} lies past its end", field="step")
            ckpt, why = resolve(s, run, body.step)
            if why is not None:
                raise ConflictError(
                    f"step: {why}" + (f"; run {run_id} {run.status.value}"
                                      if run.status.terminal else ""), field="step")
        step = None if ckpt is None else int(ckpt.step or 0)
        paired = body.seed is not None
        seed = body.seed if body.seed is not None else evaluation_seed(run.id, run.seed)
        created: list[Evaluation] = []
        for condition in body.conditions:
            try:
                cfg = EvalConfig(episodes=body.episodes, smoothness=tuple(body.smoothness),
                                 deterministic=body.deterministic, seed=seed,
                                 condition=condition, leg=body.leg,
                                 weak_factor=body.weak_factor,
                                 payload_factor=body.payload_factor,
                                 obs_noise_std=body.obs_noise_std, step=step).resolve()
            except ConfigError as exc:
                raise InvalidInputError(str(exc), field=str(exc).split(" ", 1)[0]) from None
            # The seed is always recorded, so the worker (and a replay) needs no derivation.
            config: dict[str, Any] = {
                "episodes": cfg.episodes, "smoothness": list(cfg.smoothness),
                "deterministic": cfg.deterministic, "seed": cfg.seed,
                "draws": "paired" if paired else "run", "condition": cfg.condition_params(),
            }
            if body.step is not None:  # absent: the final checkpoint (as every older one)
                config["requested_step"] = body.step
                if step is not None:  # the checkpoint's step; set once known when waiting
                    config["step"] = step
            ev = Evaluation(run_id=run_id, status=JobState.QUEUED, config=config)
            s.add(ev)
            s.flush()
            s.add(Job(kind=JobKind.EVALUATE, run_id=run_id, evaluation_id=ev.id,
                      state=JobState.QUEUED, max_attempts=settings.max_attempts,
                      checkpoint_id=ckpt.id if ckpt is not None else None,
                      wait_step=body.step if body.step is not None and ckpt is None else None))
            created.append(ev)
        s.flush()
        out = public(created[0], [])
        out.batch = [e.id for e in created]
        return out


def list_for_run(db: Database, run_id: int) -> list[EvaluationPublic]:
    with db.read() as s:
        get_run(s, run_id)
        evs = s.scalars(sa.select(Evaluation).where(Evaluation.run_id == run_id)
                        .order_by(Evaluation.id)).all()
        cells = _cells(s, [e.id for e in evs])
        return [public(e, cells.get(e.id, [])) for e in evs]


def read(db: Database, evaluation_id: int) -> EvaluationPublic:
    with db.read() as s:
        ev = _get(s, evaluation_id)
        return public(ev, _cells(s, [ev.id]).get(ev.id, []))


def episodes(db: Database, evaluation_id: int) -> list[EpisodePublic]:
    with db.read() as s:
        _get(s, evaluation_id)
        rows = s.scalars(sa.select(EvaluationEpisode)
                         .where(EvaluationEpisode.evaluation_id == evaluation_id)
                         .order_by(EvaluationEpisode.smoothness.desc(),
                                   EvaluationEpisode.index)).all()
        return [EpisodePublic(smoothness=r.smoothness, index=r.index, return_=r.ret,
                              success=r.success, power=r.power, length=r.length, extra=r.extra)
                for r in rows]


def _get(session: Session, evaluation_id: int) -> Evaluation:
    ev = session.get(Evaluation, evaluation_id)
    if ev is None:
        raise NotFoundError(f"evaluation {evaluation_id} does not exist", field="evaluation_id")
    return ev


def _cells(session: Session, ids: list[int]) -> dict[int, list[EvaluationCell]]:
    out: dict[int, list[EvaluationCell]] = {}
    if not ids:
        return out
    for c in session.scalars(sa.select(EvaluationCell)
                             .where(EvaluationCell.evaluation_id.in_(ids))
                             .order_by(EvaluationCell.smoothness.desc())):
        out.setdefault(c.evaluation_id, []).append(c)
    return out


def store_result(session: Session, ev: Evaluation, result: EvaluationResult) -> None:
    """Cells and episodes of a finished evaluation (replacing a partial earlier attempt)."""
    wanted = {smoothness_key(x) for x in ev.config["smoothness"]}
    terrains = {smoothness_key(_parse_key(k)): v for k, v in result.terrains.items()}
    missing = wanted - set(terrains)
    if missing:
        raise InvalidInputError(f"result.terrains: missing {', '.join(sorted(missing))}",
                           field="result.terrains")
    session.execute(sa.delete(EvaluationEpisode)
                    .where(EvaluationEpisode.evaluation_id == ev.id))
    session.execute(sa.delete(EvaluationCell).where(EvaluationCell.evaluation_id == ev.id))
    session.add_all(EvaluationCell(evaluation_id=ev.id, smoothness=k, stats=finite(v))
                    for k, v in terrains.items())
    seen: set[tuple[str, int]] = set()
    rows = []
    for ep in result.episodes:
        key = (smoothness_key(ep.smoothness), ep.index)
        if key in seen:
            raise InvalidInputError(f"result.episodes: episode {key[1]} on terrain {key[0]} twice",
                               field="result.episodes")
        seen.add(key)
        rows.append({"evaluation_id": ev.id, "smoothness": key[0], "index": ep.index,
                     "ret": ep.return_, "success": ep.success, "power": ep.power,
                     "length": ep.length, "extra": finite(ep.model_extra or {})})
    if rows:
        session.execute(sa.insert(EvaluationEpisode), rows)
    aggregates.store_summaries(session, ev.id, rows)
    extra = {k: v for k, v in (result.model_extra or {}).items()}
    ev.result = finite(extra)


def _parse_key(key: str) -> float:
    try:
        value = float(key)
    except ValueError:
        raise InvalidInputError(f"result.terrains: {key!r} is not a smoothness",
                           field="result.terrains") from None
    if not 0.0 <= value <= 1.0:
        raise InvalidInputError(f"result.terrains: {key!r} is not in [0, 1]",
                                field="result.terrains")
    return value
