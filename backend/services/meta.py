"""The catalogue (``GET /api/meta``) and the service's limits on what a run may ask for.

Everything comes from the engine's definitions (``worker.config.catalog``) and this service's
settings, so the dashboard's forms and legends, and the checks of ``POST /api/runs``,
follow one source.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from typing import Any, Final

from backend.errors import InvalidInputError
from backend.schemas import (
    ArchMeta,
    CurveMeta,
    FieldMeta,
    Meta,
    TaskMeta,
    TerrainMeta,
)
from backend.services.aggregates import COMPARE_CURVES, GRID_POINTS, LATEST_KEYS
from backend.settings import Settings
from worker.agents.architectures import TASKS
from worker.config import catalog
from worker.config.train import TrainConfig

SERVICE_LIMITS: Final = {"n_envs": "max_n_envs", "batch_size": "max_batch_size",
                         "epochs": "max_epochs", "total_steps": "max_total_steps",
                         "minibatch_size": "max_minibatch_size",
                         "lstm_size": "max_lstm_size", "seq_len": "max_seq_len",
                         "torch_threads": "max_torch_threads",
                         "env_workers": "max_env_workers", "env_threads": "max_env_threads",
                         "hidden": "max_hidden_width"}
"""Config key -> the setting that caps it on this service (``hidden``: each width)."""
LIST_LIMITS: Final = {"hidden": "max_hidden_layers"}
"""List-valued config key -> the setting that caps its length."""


def _field(f: catalog.FieldInfo, settings: Settings) -> FieldMeta:
    cap = getattr(settings, SERVICE_LIMITS[f.key]) if f.key in SERVICE_LIMITS else None
    maximum = f.maximum if cap is None else cap if f.maximum is None else min(f.maximum, cap)
    by_task = _defaults_by_task().get(f.path) if f.default is None else None
    minimum = f.minimum
    if f.key in LIST_LIMITS and minimum is None:
        minimum = 1  # widths (the engine checks them inline, so the catalogue has no bound)
    max_items = getattr(settings, LIST_LIMITS[f.key]) if f.key in LIST_LIMITS else None
    return FieldMeta(key=f.key, path=f.path, type=f.type, nullable=f.nullable,  # type: ignore[arg-type]
                     default=f.default, defaults_by_task=by_task, help=f.help,
                     minimum=minimum, maximum=maximum, exclusive_minimum=f.exclusive_minimum,
                     max_items=max_items)


@cache
def _defaults_by_task() -> dict[str, dict[str, Any]]:
    """path -> {task: resolved value} for fields whose default the task decides."""
    resolved = {t: _flat(TrainConfig(task=t).resolve()) for t in TASKS}
    out: dict[str, dict[str, Any]] = {}
    for path in resolved[TASKS[0]]:
        values = {str(t): resolved[t][path] for t in TASKS}
        if len({repr(v) for v in values.values()}) > 1:
            out[path] = values
    return out


def _flat(obj: Any, prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if dataclasses.is_dataclass(v):
            out.update(_flat(v, f"{prefix}{f.name}."))
        else:
            out[prefix + f.name] = v
    return out


@cache
def meta(settings: Settings) -> Meta:
    """The catalogue (settings are frozen: computed once per settings object)."""
    return Meta(
        tasks=[TaskMeta(**{k: v for k, v in t.items() if k != "default_lr"})
               for t in catalog.tasks()],
        architectures=[ArchMeta(**a) for a in catalog.architectures()],
        run_fields=[_field(catalog.run_field(k), settings) for k in ("seed", "total_steps")],
        fields=[_field(f, settings) for f in catalog.launch_fields()],
        evaluation=[_field(f, settings) for f in catalog.evaluation_fields()],
        terrains=[TerrainMeta(smoothness=k, name=v) for k, v in catalog.TERRAIN_NAMES.items()],
        compare_curves=[CurveMeta(key=k, label=v) for k, v in COMPARE_CURVES.items()],
        grid_points=list(GRID_POINTS), latest_keys=list(LATEST_KEYS),
    )


def check_limits(cfg: TrainConfig, settings: Settings, overrides: dict[str, Any]) -> None:
    """Refuse a resolved config beyond this service's limits, naming the request field."""
    paths = {f.key: f.path for f in catalog.walk_fields(TrainConfig)}
    flat = _flat(cfg)

    def refuse(key: str, setting: str, what: str) -> None:
        field = f"overrides.{key}" if key in overrides else key
        raise InvalidInputError(f"{field}: {what} (the operator sets HDDRL_{setting.upper()})",
                                field=field)

    for key, setting in LIST_LIMITS.items():
        value, cap = flat[paths[key]], getattr(settings, setting)
        if len(value) > cap:
            refuse(key, setting, f"at most {cap:,} layers on this service, got "
                   f"{len(value):,}")
    for key, setting in SERVICE_LIMITS.items():
        value, cap = flat[paths[key]], getattr(settings, setting)
        for v in value if isinstance(value, tuple) else (value,):
            if isinstance(v, int) and v > cap:
                refuse(key, setting, f"at most {cap:,} on this service, got {v:,}")
    every, total = cfg.checkpoint_every, int(cfg.total_steps or 0)
    if every > 0 and -(-total // every) > settings.max_milestones:
        refuse("checkpoint_every", "max_milestones",
               f"at most {settings.max_milestones:,} milestone checkpoints per run on this "
               f"service, and "
               f"total_steps {total:,} / checkpoint_every {every:,} makes "
               f"{-(-total // every):,}; raise checkpoint_every to at least "
               f"{-(-total // settings.max_milestones):,}")
