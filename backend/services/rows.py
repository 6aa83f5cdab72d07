"""Rows of like runs: which runs a comparison pools as seeds of one experiment.

A row is (architecture, variant, transfer source, and every training setting that differs
from the spec's defaults). Runs that differ in anything that changes what they compute (the
learning rate, the batch, training terrain, ``bootstrap_timeouts``, the physics backend,
the model switches, ...) are separate rows, named by their difference ("Dec · lr 1e-4").
The budget (``total_steps``) is a difference only where each run's final evaluation is
compared; at a common budget every run is judged at the same step. Settings that change how
fast a run goes or what it keeps (threads, device, CUDA graphs, rollout loop, milestones) are
not differences. A transfer run's source is its source run's row (so seeds that each transfer
from their own Task-1 run stay one row). A Joint or C_J run rewarded under an older reward
scheme (its provenance's ``reward_scheme``; none recorded: scheme 1, from before each joint
paid only its own motor's control cost) is a row of its own, "Joint · reward scheme 1" (a run
still training has sent no provenance yet and is not split).
"""

from __future__ import annotations

import dataclasses
import functools
import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final

from worker.agents.architectures import ARCH_LABELS, ARCHITECTURES
from worker.agents.ppo.settings import PPO_ALIASES
from worker.config.train import (
    OUTPUT_FIELDS,
    RUNTIME_FIELDS,
    TrainConfig,
    default_lr,
    default_steps,
)
from worker.service.protocol import TERMINAL_STATES
from worker.sim.rewards import REWARD_SCHEME

NOT_SETTINGS: Final = frozenset({"task", "arch", "seed", "llc_from", "init_from", "steps_rule",
                                 "rollout", *RUNTIME_FIELDS, *OUTPUT_FIELDS})
"""Config fields that never make runs unlike (or are the row's other parts)."""
STEPS: Final = "total_steps"
JOINT_LOW: Final = frozenset(a.code for a in ARCHITECTURES if a.low == "joint")
"""Architectures whose controllers' rewards changed with the reward scheme (issue 20.8)."""
_FLAT_NAME: Final = {v: k for k, v in PPO_ALIASES.items()}


@dataclass(frozen=True)
class RowKey:
    arch: str
    variant: str
    source: str
    """A transfer run's source row's label ('' for scratch)."""
    settings: tuple[tuple[str, str], ...]
    """(setting, value as shown) of each setting that differs from the spec's defaults."""

    @property
    def base(self) -> str:
        name = ARCH_LABELS.get(self.arch, self.arch)
        return f"{name}_TL" if self.variant == "transfer" else name

    @property
    def label(self) -> str:
        """ "C_D_TL", "Dec · lr 0.0001 · 1M steps", "C_D_TL · from C_D · 1M steps"."""
        parts = [self.base, *(f"{k} {v}" if v else k for k, v in self.settings)]
        if self.source and self.source != ARCH_LABELS.get(self.arch, self.arch):
            parts.append(f"from {self.source}")
        return " · ".join(parts)

    @property
    def spec(self) -> bool:
        """Trained with the spec's settings (the transfer from a spec row)."""
        return not self.settings and (not self.source
                                      or self.source == ARCH_LABELS.get(self.arch, self.arch))

    @property
    def id(self) -> str:
        """A stable name for the API and URLs."""
        return json.dumps([self.arch, self.variant, self.source, [list(s) for s in self.settings]],
                          separators=(",", ":"))


def _flat(config: Mapping[str, Any]) -> dict[str, Any]:
    """Top-level and PPO settings in one mapping, PPO keys by their flat names."""
    out = {k: v for k, v in config.items() if k != "ppo"}
    for k, v in (config.get("ppo") or {}).items():
        out[_FLAT_NAME.get(k, k)] = v
    return out


@functools.lru_cache(maxsize=64)
def _defaults(task: int, arch: str) -> dict[str, Any]:
    cfg = TrainConfig(task=task, arch=arch)
    cfg = dataclasses.replace(cfg, total_steps=default_steps(arch),
                              ppo=dataclasses.replace(cfg.ppo, lr=default_lr(task)))
    return _flat(cfg.to_dict())


def _show(value: Any) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, list | tuple):
        return "x".join(_show(v) for v in value)
    return str(value)


def _steps(n: int) -> str:
    for unit, size in (("M", 1_000_000), ("k", 1_000)):
        if n >= size and n % (size // 100) == 0:
            return f"{n / size:g}{unit} steps"
    return f"{n:,} steps"


def settings_of(task: int, arch: str, config: Mapping[str, Any] | None, with_steps: bool
                ) -> tuple[tuple[str, str], ...]:
    """The settings of a run's stored config that differ from the spec's defaults."""
    base = _defaults(task, arch)
    got = _flat(config or {})
    out = []
    for name in sorted(set(base) | set(got)):
        if name in NOT_SETTINGS or (name == STEPS and not with_steps) or name not in got:
            continue
        value, default = got[name], base.get(name)
        if isinstance(value, list):
            value = tuple(value)
        if isinstance(default, list):
            default = tuple(default)
        if value == default:
            continue
        if name == STEPS:
            out.append((_steps(int(value)), ""))
        elif isinstance(value, bool):
            out.append((name if value else f"no {name}", ""))
        else:
            out.append((name, _show(value)))
    return tuple(out)


def row_keys(runs: Sequence[Any], sources: Mapping[int, Any], with_steps: bool
             ) -> dict[int, RowKey]:
    """run id -> its row. ``runs`` carry id, task, arch, variant, config, llc_from_run_id;
    ``sources`` the transfer sources (run id -> the same columns)."""
    out: dict[int, RowKey] = {}
    for r in runs:
        source = ""
        src_id = getattr(r, "llc_from_run_id", None)
        if src_id is not None:
            src = sources.get(int(src_id))
            source = (f"run #{src_id}" if src is None else RowKey(
                src.arch, _variant(src), "", settings_of(int(src.task), src.arch, src.config,
                                                         True)).label)
        out[int(r.id)] = RowKey(r.arch, _variant(r), source,
                                settings_of(int(r.task), r.arch, r.config, with_steps)
                                + scheme_of(r.arch, getattr(r, "provenance", None),
                                            getattr(r, "status", None)))
    return out


def scheme_of(arch: str, provenance: Mapping[str, Any] | None, status: Any = None
              ) -> tuple[tuple[str, str], ...]:
    """("reward scheme", N) for a Joint / C_J run rewarded under an older scheme than
    today's; a finished run that recorded none predates the scheme (1). A run still
    training has sent no provenance yet (it comes with the run's end): today's code, not
    split. Other architectures' rewards are the same sums under every scheme."""
    if arch not in JOINT_LOW:
        return ()
    if provenance is None and status is not None and status not in TERMINAL_STATES:
        return ()
    scheme = (provenance or {}).get("reward_scheme", 1)
    return () if scheme == REWARD_SCHEME else (("reward scheme", _show(scheme)),)


def _variant(r: Any) -> str:
    return str(getattr(r.variant, "value", r.variant))


def deduplicated(members: Sequence[Any]) -> tuple[list[Any], list[int]]:
    """One run per seed (the latest of equals): the runs kept, and the ids left out."""
    by_seed: dict[int, Any] = {}
    for r in members:
        if int(r.seed) not in by_seed or int(r.id) > int(by_seed[int(r.seed)].id):
            by_seed[int(r.seed)] = r
    kept = sorted(by_seed.values(), key=lambda r: int(r.id))
    ids = {int(r.id) for r in kept}
    return kept, sorted(int(r.id) for r in members if int(r.id) not in ids)
