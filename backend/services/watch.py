"""Runs side by side on one episode draw (issue 15.1).

A watch is two to four runs of one task and one episode condition: the terrain
(smoothness), the evaluation seed and episode index that draw its height field, start pose
and target (``worker.engine.evaluate.episode_seed``: the same for every run given that seed), the
robustness condition and whether actions are deterministic.

Each run's episode is a replay it already has (any of its succeeded evaluations with that
seed, terrain, condition and mode that recorded the episode) or is rolled out on demand:
an evaluation job of the first ``episode + 1`` episodes on that one terrain, recorded as
replays like every evaluation and marked ``purpose: watch`` so that the comparison tables
leave it out. Asking again for the same watch returns the same row; its state is not
stored but read from the runs' evaluations and replays each time, so a replay that
appears (or a rollout that fails) shows at once, and a failed rollout is queued again by
the next request.

:func:`read` is the one place that says what a watch shows (which replay of which run, in
which colour): the viewer and the video renderer both draw from it.
"""

from __future__ import annotations

import colorsys
import enum
import hashlib
import json
from dataclasses import dataclass
from datetime import datetime
from typing import Any, Final, Literal

import sqlalchemy as sa
from pydantic import BaseModel, Field
from sqlalchemy.orm import Session

from backend.db import Database
from backend.errors import ConflictError, InvalidInputError, NotFoundError
from backend.models import (
    Artifact,
    ArtifactKind,
    Evaluation,
    EvaluationEpisode,
    Job,
    JobKind,
    JobState,
    Run,
    Watch,
)
from backend.schemas import MAX_SEED, ConditionName, Id, Input, Smoothness, StrictInt
from backend.services import caps
from backend.services.caps import WATCH_PURPOSE
from backend.services.caps import is_watch_rollout as is_watch_rollout  # where compare looks
from backend.services.evaluations import smoothness_key
from backend.settings import Settings
from backend.viewer.config import viewer_link
from worker.agents.architectures import ARCH_BY_CODE, ARCH_LABELS
from worker.config.eval import EvalConfig
from worker.errors import ConfigError
from worker.run.replay import episode_file, evaluation_name

MAX_RUNS: Final = 4
MAX_EPISODE: Final = 19
"""Highest episode index a watch may ask for: a rollout plays episodes 0 .. index."""
PURPOSE: Final = WATCH_PURPOSE
"""``Evaluation.config["purpose"]`` of the rollouts a watch queued."""


class WatchCreate(Input):
    runs: list[Id] = Field(min_length=2, max_length=MAX_RUNS,
                           json_schema_extra={"uniqueItems": True})
    """Run ids, all of one task; the first leads (the camera starts on it)."""
    smoothness: Smoothness = Field(default=1.0, strict=True)
    seed: StrictInt = Field(default=0, ge=0, le=MAX_SEED)
    """The evaluation seed of the draw: the same value gives every run the same terrain,
    start and target (as a paired evaluation with this seed)."""
    episode: StrictInt = Field(default=0, ge=0, le=MAX_EPISODE)
    """The episode index under ``seed`` (0: the first draw)."""
    condition: ConditionName = "nominal"
    leg: Literal["FL", "HL", "HR", "FR"] = "FL"
    weak_factor: float = Field(default=0.5, ge=0.0, le=1.0, allow_inf_nan=False, strict=True)
    payload_factor: float = Field(default=1.5, gt=0.0, le=10.0, allow_inf_nan=False,
                                  strict=True)
    obs_noise_std: float = Field(default=0.1, ge=0.0, le=10.0, allow_inf_nan=False,
                                 strict=True)
    deterministic: bool = Field(default=False, strict=True)
    """Mean actions instead of the evaluations' stochastic sampling."""


class WatchState(enum.StrEnum):
    QUEUED = "queued"
    """Waiting for a worker (or for the run to finish training)."""
    RUNNING = "running"
    READY = "ready"
    FAILED = "failed"


class WatchRun(BaseModel):
    """One robot of a watch: its run, its colour, where its episode stands."""

    run_id: int
    arch: str
    label: str
    run_seed: int
    """The run's training seed."""
    colour: str
    """The architecture's colour (``#rrggbb``); a second run of one architecture gets a
    lighter shade, a third a darker one."""
    state: WatchState
    detail: str | None
    """Why it waits, or why its rollout failed."""
    evaluation_id: int | None
    """The evaluation the episode comes (or will come) from."""
    replay_id: int | None
    """Set once the episode is ready."""
    success: bool | None = None
    fell: bool | None = None
    return_: float | None = Field(default=None, serialization_alias="return")
    length: int | None = None
    """Environment steps."""
    power: float | None = None
    """The episode's power, as the evaluation tables count it."""


class WatchPublic(BaseModel):
    id: int
    task: int
    state: WatchState
    """ready once every run's episode is; failed if a rollout failed."""
    ready: int
    """Runs whose episode is ready."""
    runs: list[WatchRun]
    smoothness: float
    seed: int
    episode: int
    condition: dict[str, Any]
    """The condition's name and the parameters it uses."""
    deterministic: bool
    created_at: datetime
    viewer_url: str


# ---------------------------------------------------------------------------- colours


def _shade(colour: str, k: int) -> str:
    """The k-th shade of a colour: itself, then lighter, darker, lighter still."""
    if k == 0:
        return colour
    r, g, b = (int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5))
    h, light, s = colorsys.rgb_to_hls(r, g, b)
    light = {1: light + (1 - light) * 0.45, 2: light * 0.6}.get(k, light + (1 - light) * 0.7)
    r, g, b = colorsys.hls_to_rgb(h, min(1.0, light), s)
    return "#" + "".join(f"{round(v * 255):02X}" for v in (r, g, b))


def colours(archs: list[str]) -> list[str]:
    """One colour per robot: its architecture's, shaded apart when an architecture repeats."""
    seen: dict[str, int] = {}
    out = []
    for arch in archs:
        info = ARCH_BY_CODE.get(arch)
        out.append(_shade(info.colour if info else "#777777", seen.get(arch, 0)))
        seen[arch] = seen.get(arch, 0) + 1
    return out


# ---------------------------------------------------------------------------- requests


def _spec(body: WatchCreate) -> tuple[dict[str, Any], EvalConfig]:
    if len(set(body.runs)) != len(body.runs):
        raise InvalidInputError(f"runs: each run at most once, got {body.runs}", field="runs")
    try:
        cfg = EvalConfig(episodes=body.episode + 1, smoothness=(body.smoothness,),
                         deterministic=body.deterministic, seed=body.seed,
                         condition=body.condition, leg=body.leg, weak_factor=body.weak_factor,
                         payload_factor=body.payload_factor,
                         obs_noise_std=body.obs_noise_std, n_envs=1).resolve()
    except ConfigError as exc:
        raise InvalidInputError(str(exc), field=str(exc).split(" ", 1)[0]) from None
    spec = {"runs": list(body.runs), "smoothness": cfg.smoothness[0], "seed": body.seed,
            "episode": body.episode, "condition": cfg.condition_params(),
            "deterministic": cfg.deterministic}
    return spec, cfg


def _key(spec: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()


def _runs(s: Session, ids: list[int]) -> list[Run]:
    """The runs, locked (in id order) on databases that lock rows: two requests for one run
    wait for each other, so a rollout is queued once (SQLite writes one at a time anyway)."""
    found = {r.id: r for r in s.scalars(sa.select(Run).where(Run.id.in_(ids))
                                        .order_by(Run.id).with_for_update())}
    missing = [i for i in ids if i not in found]
    if missing:
        raise NotFoundError(f"runs: run {missing[0]} does not exist", field="runs")
    runs = [found[i] for i in ids]
    tasks = sorted({r.task for r in runs})
    if len(tasks) > 1:
        by_task = ", ".join(f"#{r.id} Task {r.task}" for r in runs)
        raise ConflictError(f"runs: side by side needs runs of one task, got {by_task}",
                            field="runs")
    return runs


def create(db: Database, settings: Settings, body: WatchCreate, viewer_base: str = ""
           ) -> tuple[WatchPublic, bool]:
    """The watch of this request (made once), with a rollout queued for every run whose
    episode is neither recorded nor on its way; and whether the watch is new."""
    spec, cfg = _spec(body)
    key = _key(spec)
    with db.write() as s:
        runs = _runs(s, body.runs)
        watch = s.scalars(sa.select(Watch).where(Watch.key == key)).first()
        created = watch is None
        if watch is None:
            watch = Watch(key=key, task=runs[0].task, spec=spec)
            s.add(watch)
            s.flush()
        for run in runs:
            entry = _find(s, run, spec)
            if entry.state in (WatchState.READY, WatchState.QUEUED, WatchState.RUNNING):
                continue
            if run.status in (JobState.FAILED, JobState.CANCELLED):
                raise ConflictError(f"runs: run {run.id} {run.status.value} and has no "
                                    "episode on this draw; there is nothing to roll out",
                                    field="runs")
            caps.check_watch_rollout(s, settings, run.id)
            _queue(s, settings, run, cfg)
        s.flush()
        return _public(s, watch, viewer_base), created


def _queue(s: Session, settings: Settings, run: Run, cfg: EvalConfig) -> None:
    """An evaluation of the draw's terrain up to its episode, as ``evaluations.create``
    records one (its seed given: paired draws), marked as a watch's rollout."""
    config: dict[str, Any] = {
        "episodes": cfg.episodes, "smoothness": list(cfg.smoothness),
        "deterministic": cfg.deterministic, "seed": cfg.seed, "draws": "paired",
        "condition": cfg.condition_params(), "purpose": PURPOSE,
    }
    ev = Evaluation(run_id=run.id, status=JobState.QUEUED, config=config)
    s.add(ev)
    s.flush()
    s.add(Job(kind=JobKind.EVALUATE, run_id=run.id, evaluation_id=ev.id, state=JobState.QUEUED,
              max_attempts=settings.max_attempts))


def read(db: Database, watch_id: int, viewer_base: str = "") -> WatchPublic:
    """What the watch shows: per run its colour, its state and, once ready, its replay
    (``GET /api/replays/{replay_id}``) and outcome. The viewer and the video renderer draw
    from this."""
    with db.read() as s:
        watch = s.get(Watch, watch_id)
        if watch is None:
            raise NotFoundError(f"watch {watch_id} does not exist", field="watch_id")
        return _public(s, watch, viewer_base)


# ---------------------------------------------------------------------------- state


@dataclass(frozen=True)
class _Entry:
    state: WatchState | None
    """None: no episode and no rollout."""
    detail: str | None = None
    evaluation_id: int | None = None
    replay_id: int | None = None
    episode: EvaluationEpisode | None = None


def _draws(config: dict[str, Any], spec: dict[str, Any]) -> bool:
    """Whether an evaluation recorded the watch's episode on the watch's draw."""
    try:
        cfg = EvalConfig.from_record(config)
    except (ConfigError, KeyError, TypeError, ValueError):
        return False
    return (cfg.seed == spec["seed"] and cfg.episodes > spec["episode"]
            and smoothness_key(spec["smoothness"]) in {smoothness_key(v) for v in cfg.smoothness}
            and cfg.deterministic == spec["deterministic"]
            and cfg.condition_params() == spec["condition"]
            and config.get("step") is None  # the run's final policy, not a milestone's
            and config.get("record", True) is not False)


def _find(s: Session, run: Run, spec: dict[str, Any]) -> _Entry:
    evs = [e for e in s.scalars(sa.select(Evaluation).where(Evaluation.run_id == run.id)
                                .order_by(Evaluation.id.desc()))
           if _draws(e.config, spec)]
    smooth = smoothness_key(spec["smoothness"])
    cond = str(spec["condition"]["name"])
    for ev in evs:
        if ev.status != JobState.SUCCEEDED:
            continue
        name = evaluation_name(ev.id, episode_file(spec["smoothness"], spec["episode"], cond))
        art = s.scalars(sa.select(Artifact).where(
            Artifact.run_id == run.id, Artifact.name == name,
            Artifact.kind == ArtifactKind.REPLAY)).first()
        if art is not None:
            row = s.get(EvaluationEpisode, (ev.id, smooth, spec["episode"]))
            return _Entry(state=WatchState.READY, evaluation_id=ev.id, replay_id=art.id,
                          episode=row)
    pending = next((e for e in evs if e.status in (JobState.QUEUED, JobState.RUNNING)), None)
    if pending is not None:
        state = WatchState(pending.status.value)
        detail = "rolling out the episode" if state == WatchState.RUNNING else (
            "waiting for a worker" if run.status == JobState.SUCCEEDED
            else f"waiting for run {run.id} to finish training ({run.status.value})")
        return _Entry(state=state, detail=detail, evaluation_id=pending.id)
    failed = next((e for e in evs if e.status in (JobState.FAILED, JobState.CANCELLED)), None)
    if failed is not None:
        return _Entry(state=WatchState.FAILED, evaluation_id=failed.id,
                      detail=failed.error or f"evaluation {failed.id} {failed.status.value}")
    return _Entry(state=None)


def _public(s: Session, watch: Watch, viewer_base: str) -> WatchPublic:
    spec = watch.spec
    ids = [int(i) for i in spec["runs"]]
    runs = {r.id: r for r in s.scalars(sa.select(Run).where(Run.id.in_(ids)))}
    shades = colours([runs[i].arch if i in runs else "" for i in ids])
    out: list[WatchRun] = []
    for run_id, colour in zip(ids, shades, strict=True):
        run = runs.get(run_id)
        if run is None:  # not deletable today; shown rather than failing the watch
            out.append(WatchRun(run_id=run_id, arch="?", label="?", run_seed=0, colour=colour,
                                state=WatchState.FAILED, detail=f"run {run_id} is gone",
                                evaluation_id=None, replay_id=None))
            continue
        e = _find(s, run, spec)
        ep = e.episode
        out.append(WatchRun(
            run_id=run.id, arch=run.arch, label=ARCH_LABELS.get(run.arch, run.arch),
            run_seed=run.seed, colour=colour,
            state=e.state or WatchState.FAILED,
            detail=e.detail if e.state is not None else "no episode and no rollout queued: "
                                                        "ask for the watch again",
            evaluation_id=e.evaluation_id, replay_id=e.replay_id,
            success=ep.success if ep else None,
            fell=bool(ep.extra.get("fell")) if ep and "fell" in ep.extra else None,
            return_=ep.ret if ep else None, length=ep.length if ep else None,
            power=ep.power if ep else None))
    states = {r.state for r in out}
    state = (WatchState.READY if states == {WatchState.READY} else
             WatchState.FAILED if WatchState.FAILED in states else
             WatchState.RUNNING if WatchState.RUNNING in states or WatchState.READY in states
             else WatchState.QUEUED)
    return WatchPublic(
        id=watch.id, task=watch.task, state=state,
        ready=sum(r.state == WatchState.READY for r in out), runs=out,
        smoothness=float(spec["smoothness"]), seed=int(spec["seed"]),
        episode=int(spec["episode"]),
        condition=dict(spec["condition"]), deterministic=bool(spec["deterministic"]),
        created_at=watch.created_at,
        viewer_url=viewer_link(viewer_base, watch=watch.id) if viewer_base else "",
    )
