"""The training configuration: :class:`TrainConfig`, a frozen dataclass validated once at
the entry point, and the transfer rules (``llc_from``, ``init_from``) shared by engine and
service.

``TrainConfig.resolve()`` fills task-dependent defaults (learning rate, step budget) and
checks every field, raising :class:`ConfigError` with a message that names the field.
The resolved config is what a run directory stores (``config.json``, nested form: the PPO
hyperparameters under ``ppo``); ``TrainConfig.from_dict`` also reads the flat form of older
run directories and of the service's API (``lr``, ``epochs``, ``gamma``, ... at the top).
Every field carries an attribute docstring (``worker.config.catalog.field_docs`` reads them).
"""

from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass, field, fields
from typing import Any, Final

from worker.agents.architectures import HIERARCHICAL, validate_arch, validate_task
from worker.agents.ppo.settings import (
    DEFAULT_LR,
    FLAT_PPO_KEYS,
    MAX_BATCH,
    PPO_ALIASES,
    PPO_FIELDS,
    PPOSettings,
)
from worker.checks import check_bools, check_float, check_int
from worker.errors import ConfigError
from worker.sim.backends import validate_backend

PAPER_STEPS: Final = 40_000_000
"""The reference's budget: 40M RLlib timesteps."""
HIERARCHICAL_FRACTION: Final = 5 / 6
"""RLlib counted the non-physics HLC calls too: 5 physics steps per 6 env calls (spec 6.3)."""
MAX_STEPS: Final = 10_000_000_000
MAX_ENVS: Final = 256


def default_steps(arch: str) -> int:
    """Physics-step budget matching the reference's compute (recommendation 6)."""
    return round(PAPER_STEPS * HIERARCHICAL_FRACTION) if arch in HIERARCHICAL else PAPER_STEPS


def default_lr(task: int) -> float:
    """3e-4 in Task 1, 3e-5 in Tasks 2 and 3 (spec 8.1)."""
    return DEFAULT_LR if task == 1 else 3e-5


@dataclass(frozen=True)
class TrainConfig:
    """One training run. ``resolve()`` validates it and fills the task-dependent defaults."""

    task: int = 1
    """1 navigate (dense), 2 seek (sparse), 3 maze."""
    arch: str = "cen"
    """One of ``worker.agents.architectures.ARCH_CODES``: cen, dec, cc, cd, dd, dc (the
    paper's), joint or cj (per-joint)."""
    seed: int = 0
    """Seeds environments, network initialisation, action noise and minibatch order."""
    total_steps: int | None = None
    """Physics-step budget (environment steps, recommendation 6); None resolves to 40M
    (flat) or 40M x 5/6 (hierarchical), see ``steps_rule``."""
    batch_size: int = 16_000
    """Physics steps collected per iteration (all environments together)."""
    n_envs: int = 8
    """Parallel environments."""
    ppo: PPOSettings = field(default_factory=PPOSettings)
    """PPO hyperparameters of every level (``recurrent`` is chosen per level)."""
    llc_from: str | None = None
    """Task-1 run directory whose low level is loaded and frozen (Tasks 2, 3, hierarchical
    architectures)."""
    init_from: str | None = None
    """Task-1 run directory of the same flat architecture whose networks initialise a flat
    Task-3 run ("TL", recommendation 12)."""
    hl_period: int = 5
    """High-level period tau, in physics steps."""
    bootstrap_timeouts: bool = False
    """Bootstrap values at the time limit (the reference did not)."""
    smoothness: float = 1.0
    """Training terrain (the reference trained on flat ground only)."""
    freeze_llc_normalizer: bool = True
    """Keep a transferred low level's normaliser fixed (recommendation 10)."""
    legacy_capsule_mass: bool = True
    """Model fidelity switch (spec 1.3): the reference's capsule masses."""
    stale_invweight: bool = True
    """Model fidelity switch (spec 1.3): the reference's stale inverse weights."""
    checkpoint_every: int = 1_000_000
    """Physics steps between milestone checkpoints (``checkpoints/step-<N>.pt``, N the steps
    trained; weights and normalisers only, about a third of the resume checkpoint): one at
    the first iteration at or past each multiple, and one when training ends; evaluations
    and comparisons at a common budget use them. 0: only the final one."""
    torch_threads: int = 1
    """Intra-op threads for PyTorch."""
    env_workers: int | None = 1
    """Processes that step the environments (1: in this process); None picks one per core
    (at most n_envs / 2). Results do not depend on it. Default 1: on a 2-core machine the
    learner and the workers compete and it did not pay."""
    env_threads: int | None = None
    """Threads stepping the environments in this process (``env_workers`` 1); None: one per
    CPU this process may use. Results do not depend on it."""
    backend: str = "mujoco"
    """Simulation backend: ``mujoco`` (C MuJoCo, exact) or ``warp`` (MuJoCo Warp, all envs
    of a pack as worlds of one batched simulation; the ``warp`` extra, docs/warp.md)."""
    device: str = "cpu"
    """Where the ``warp`` backend simulates: ``cpu``, ``cuda`` or ``cuda:N`` (``mujoco``:
    cpu only); the policy and PPO run on the same torch device."""
    cuda_graph: bool = True
    """On a CUDA device, replay the 5 substeps as one captured CUDA graph (false: launch
    their kernels one by one); a capture that fails is an error, never a silent fallback."""
    rollout: str = "host"
    """The training rollout loop: ``host`` (numpy, run by run) or ``device`` (batched over
    the runs of a pack as torch tensors on the simulation's device). The two draw their
    action noise differently, so a run keeps its loop (docs/warp.md)."""
    steps_rule: str = ""
    """How total_steps was chosen (recorded in the run)."""

    @property
    def hierarchical(self) -> bool:
        return self.arch in HIERARCHICAL

    @property
    def lr(self) -> float:
        """The resolved learning rate."""
        return default_lr(self.task) if self.ppo.lr is None else self.ppo.lr

    def resolve(self) -> TrainConfig:
        """Validate every field and fill task-dependent defaults."""
        try:
            task = validate_task(self.task)
            arch = validate_arch(self.arch)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        check_int(self, "seed", 0, 2**31 - 1)
        if not isinstance(self.ppo, PPOSettings):
            raise ConfigError(f"ppo must be a mapping of PPO settings, got {self.ppo!r}")
        steps_rule = self.steps_rule
        total = self.total_steps
        if total is None:
            total = default_steps(arch)
            steps_rule = (
                "40M x 5/6 physics steps (hierarchical: matches the reference's compute)"
                if arch in HIERARCHICAL else "40M physics steps"
            )
        elif not steps_rule:
            steps_rule = "given"
        ppo = self.ppo
        ppo.validate()
        if ppo.recurrent:
            raise ConfigError("recurrent is chosen per level by the task; leave it false")
        if ppo.lr is None:
            ppo = dataclasses.replace(ppo, lr=default_lr(task))
        cfg = dataclasses.replace(
            self, task=task, arch=arch, total_steps=total, steps_rule=steps_rule, ppo=ppo,
        )
        check_int(cfg, "total_steps", 1, MAX_STEPS)
        check_int(cfg, "batch_size", 1, MAX_BATCH)
        check_int(cfg, "n_envs", 1, MAX_ENVS)
        check_int(cfg, "hl_period", 1, 1000)
        check_int(cfg, "torch_threads", 1, 256)
        check_int(cfg, "checkpoint_every", 0, MAX_STEPS)
        for name in ("env_workers", "env_threads"):
            if getattr(cfg, name) is not None:
                check_int(cfg, name, 1, 256)
        if cfg.batch_size < cfg.n_envs:
            raise ConfigError(
                f"batch_size ({cfg.batch_size}) must be at least n_envs ({cfg.n_envs})"
            )
        check_float(cfg, "smoothness", 0.0, 1.0)
        try:
            validate_backend(cfg.backend, cfg.device)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        cfg = _resolve_rollout(cfg)
        check_bools(cfg, ("bootstrap_timeouts", "freeze_llc_normalizer", "legacy_capsule_mass",
                     "stale_invweight", "cuda_graph"))
        for name in ("llc_from", "init_from"):
            v = getattr(cfg, name)
            if v is not None and not isinstance(v, str):
                raise ConfigError(f"{name} must be a path, got {v!r}")
        if not isinstance(cfg.steps_rule, str):
            raise ConfigError(f"steps_rule must be a string, got {cfg.steps_rule!r}")
        _check_transfer(cfg)
        return cfg

    def to_dict(self) -> dict[str, Any]:
        """The nested form (PPO settings under ``ppo``), JSON-ready."""
        data = dataclasses.asdict(self)
        data["ppo"]["hidden"] = list(self.ppo.hidden)
        return data

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Build from the nested or the flat form, refusing unknown keys (known ones listed).

        Flat PPO keys (``lr``, ``epochs``, ``minibatch_size``, ``gamma``, ...) are what older
        run directories and the service's API hold; they load to the same config.
        """
        if not isinstance(data, dict):
            raise ConfigError(f"a config must be a mapping, got {type(data).__name__}")
        unknown = sorted(set(data) - CONFIG_KEYS)
        if unknown:
            raise ConfigError(
                f"unknown config field(s) {', '.join(unknown)}; known: "
                f"{', '.join(sorted(CONFIG_KEYS))}"
            )
        top = {k: v for k, v in data.items() if k in _TOP_FIELDS and k != "ppo"}
        nested = data.get("ppo", {})
        if not isinstance(nested, dict):
            raise ConfigError(f"ppo must be a mapping of PPO settings, got {nested!r}")
        bad = sorted(set(nested) - set(PPO_FIELDS))
        if bad:
            raise ConfigError(
                f"unknown ppo field(s) {', '.join(bad)}; known: {', '.join(PPO_FIELDS)}"
            )
        ppo = dict(nested)
        for key in sorted(set(data) & FLAT_PPO_KEYS):
            name = PPO_ALIASES.get(key, key)
            if name in ppo:
                raise ConfigError(f"{key} is given twice (flat and under ppo)")
            ppo[name] = data[key]
        if isinstance(ppo.get("hidden"), list):
            ppo["hidden"] = tuple(ppo["hidden"])
        return cls(**top, ppo=PPOSettings(**ppo))


_TOP_FIELDS: Final = frozenset(f.name for f in fields(TrainConfig))
CONFIG_KEYS: Final = _TOP_FIELDS | FLAT_PPO_KEYS
"""Every key :meth:`TrainConfig.from_dict` accepts at the top level (nested and flat forms)."""
def _resolve_rollout(cfg: TrainConfig) -> TrainConfig:
    if cfg.rollout not in ROLLOUTS:
        raise ConfigError(f"rollout must be one of {', '.join(ROLLOUTS)}, got {cfg.rollout!r}")
    return cfg


ROLLOUTS: Final = ("host", "device")
"""The training rollout loops (:attr:`TrainConfig.rollout`)."""
RUNTIME_FIELDS: Final = frozenset({"torch_threads", "env_workers", "env_threads", "device",
                                   "cuda_graph"})
"""Fields that change how fast a run goes, never what it computes (``device``: the same
Warp simulation on the CPU or a GPU; ``backend`` does change the physics)."""
OUTPUT_FIELDS: Final = frozenset({"checkpoint_every"})
"""Fields that change what a run keeps on disk, never what it computes."""


def flat_items(cfg: TrainConfig) -> dict[str, Any]:
    """Every field, PPO ones as ``ppo.<name>``: the unit of comparison between configs."""
    out = {f.name: getattr(cfg, f.name) for f in fields(cfg) if f.name != "ppo"}
    out.update({f"ppo.{f.name}": getattr(cfg.ppo, f.name) for f in fields(cfg.ppo)})
    return out


def config_diff(stored: TrainConfig, given: TrainConfig,
                ignore: frozenset[str] = frozenset()) -> list[str]:
    """``name (stored X, given Y)`` for each field that differs, except those in ``ignore``."""
    a, b = flat_items(stored), flat_items(given)
    return [f"{k} (stored {a[k]!r}, given {b[k]!r})" for k in a
            if k not in ignore and a[k] != b[k]]


def pack_key(cfg: TrainConfig) -> str:
    """Canonical string of the resolved config without the seed (and the runtime knobs).

    Runs with equal keys may train together in one pack: same task, architecture, budget and
    hyperparameters; only the seed differs. The runtime knobs (``torch_threads``,
    ``env_workers``, ``env_threads``) and the milestone interval are left out: they never
    change a run's results.
    """
    data = cfg.resolve().to_dict()
    for name in ("seed", *RUNTIME_FIELDS, *OUTPUT_FIELDS):
        data.pop(name)
    return json.dumps(data, sort_keys=True, separators=(",", ":"))


def resolve_env_workers(env_workers: int | None, n_envs: int) -> int:
    """Worker processes for stepping environments: None = one per core, at most 2 per env."""
    if env_workers is not None:
        return env_workers
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(cores or 1, n_envs // 2))


@dataclass(frozen=True)
class TransferSource:
    """What the transfer rules need to know of a source run (a directory or a service row)."""

    name: str
    """How messages name it: a run directory, or ``run <id>``."""
    task: int
    arch: str
    succeeded: bool
    """Training finished (a directory's ``run.json``) or the service's run succeeded."""
    state: str = "unfinished"
    """Why it is not usable yet (``queued``, ``unfinished (120 of 400 steps)``, ...)."""


TRANSFER_FIELDS: Final = ("llc_from", "init_from")
"""The config fields that name a transfer source."""


def check_transfer(what: str, task: int, arch: str, source: TransferSource | None = None) -> None:
    """The transfer rules, for engine and service alike; raise :class:`ConfigError`.

    ``llc_from``: a Task-2/3 run of a hierarchical architecture loads (and freezes) the low
    level of a succeeded Task-1 run of the same architecture. ``init_from``: a flat Task-3
    run starts from the networks of a succeeded Task-1 run of the same architecture.
    Without ``source`` only the target's side is checked.
    """
    if what == "llc_from":
        if arch not in HIERARCHICAL:
            raise ConfigError(
                f"llc_from: {arch} is a flat architecture and has no low level to load"
                "; a flat Task-3 run can start from a Task-1 run with init_from"
            )
        if task == 1:
            raise ConfigError(
                "llc_from: Task 1 trains its low level; transfer is for Tasks 2 and 3")
    elif what == "init_from":
        if arch in HIERARCHICAL or task != 3:
            raise ConfigError("init_from: only flat architectures (cen, dec) in Task 3 use it")
    else:
        raise ValueError(f"unknown transfer field {what!r}; known: {', '.join(TRANSFER_FIELDS)}")
    if source is None:
        return
    if source.task != 1:
        raise ConfigError(f"{what}: {source.name} is a Task-{source.task} run; use a Task-1 run")
    if source.arch != arch:
        raise ConfigError(
            f"{what}: {source.name} is a {source.arch} run; a {arch} run needs a {arch} source")
    if not source.succeeded:
        raise ConfigError(
            f"{what}: {source.name} is {source.state}; only a succeeded run can be a source")


def _check_transfer(cfg: TrainConfig) -> None:
    for what in TRANSFER_FIELDS:
        if getattr(cfg, what) is not None:
            check_transfer(what, cfg.task, cfg.arch)
