"""Training and evaluation configuration: frozen dataclasses, validated once at the entry point.

``TrainConfig.resolve()`` fills task-dependent defaults (learning rate, step budget) and
checks every field, raising :class:`ConfigError` with a message that names the field.
The resolved config is what a run directory stores (``config.json``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields
from typing import Any, Final

from worker.agents.architectures import HIERARCHICAL, validate_arch, validate_task

PAPER_STEPS: Final = 40_000_000
"""The reference's budget: 40M RLlib timesteps."""
HIERARCHICAL_FRACTION: Final = 5 / 6
"""RLlib counted the non-physics HLC calls too: 5 physics steps per 6 env calls (spec 6.3)."""
MAX_STEPS: Final = 10_000_000_000
MAX_BATCH: Final = 10_000_000
MAX_ENVS: Final = 256


class ConfigError(ValueError):
    """A configuration value is invalid; the message names the field."""


def default_steps(arch: str) -> int:
    """Physics-step budget matching the reference's compute (recommendation 6)."""
    return round(PAPER_STEPS * HIERARCHICAL_FRACTION) if arch in HIERARCHICAL else PAPER_STEPS


def default_lr(task: int) -> float:
    """3e-4 in Task 1, 3e-5 in Tasks 2 and 3 (spec 8.1)."""
    return 3e-4 if task == 1 else 3e-5


@dataclass(frozen=True)
class TrainConfig:
    """One training run.

    Attributes:
        task: 1 navigate (dense), 2 seek (sparse), 3 maze.
        arch: cen, dec, cc, cd, dd or dc.
        seed: seeds environments, network initialisation and minibatch order.
        total_steps: physics-step budget (environment steps, recommendation 6); None
            resolves to 40M (flat) or 40M x 5/6 (hierarchical), see ``steps_rule``.
        batch_size: physics steps collected per iteration (all environments together).
        minibatch_size: SGD minibatch size, per controller.
        epochs: SGD passes over each batch.
        n_envs: parallel environments.
        lr: Adam learning rate; None resolves to 3e-4 (Task 1) or 3e-5 (Tasks 2, 3).
        llc_from: Task-1 run directory whose low level is loaded and frozen (Tasks 2, 3,
            hierarchical architectures).
        init_from: Task-1 run directory of the same flat architecture whose networks
            initialise a flat Task-3 run ("TL", recommendation 12).
        gamma, gae_lambda: discount and GAE parameter, per decision of each level.
        clip_range: PPO ratio clip.
        vf_coef: value-loss weight.
        ent_coef: entropy bonus weight (0: RLlib default of the reference).
        max_grad_norm: global gradient-norm clip per controller.
        kl_coeff, kl_target, adaptive_kl: RLlib's adaptive KL penalty.
        vf_clip: absolute value clip (max form); None disables.
        normalize_advantage: standardise advantages per controller over the batch.
        state_dependent_std: log-std as a second head output (RLlib) vs a free parameter.
        glorot_init: RLlib's scaled Glorot initialisation vs SB3's orthogonal.
        hl_period: high-level period tau, in physics steps.
        bootstrap_timeouts: bootstrap values at the time limit (the reference did not).
        smoothness: training terrain (the reference trained on flat ground only).
        freeze_llc_normalizer: keep a transferred low level's normaliser fixed (rec. 10).
        legacy_capsule_mass, stale_invweight: model fidelity switches (spec 1.3).
        torch_threads: intra-op threads for PyTorch.
        env_workers: processes that step the environments (1: in this process); None
            picks one per core (at most n_envs / 2). Results do not depend on it. Default 1:
            on a 2-core machine the learner and the workers compete and it did not pay.
        steps_rule: how total_steps was chosen (recorded in the run).
    """

    task: int = 1
    arch: str = "cen"
    seed: int = 0
    total_steps: int | None = None
    batch_size: int = 16_000
    minibatch_size: int = 128
    epochs: int = 10
    n_envs: int = 8
    lr: float | None = None
    llc_from: str | None = None
    init_from: str | None = None
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    vf_coef: float = 0.5
    ent_coef: float = 0.0
    max_grad_norm: float = 0.5
    kl_coeff: float = 0.2
    kl_target: float = 0.01
    adaptive_kl: bool = True
    vf_clip: float | None = 10.0
    normalize_advantage: bool = True
    state_dependent_std: bool = True
    glorot_init: bool = True
    hl_period: int = 5
    bootstrap_timeouts: bool = False
    smoothness: float = 1.0
    freeze_llc_normalizer: bool = True
    legacy_capsule_mass: bool = True
    stale_invweight: bool = True
    torch_threads: int = 1
    env_workers: int | None = 1
    steps_rule: str = field(default="")

    @property
    def hierarchical(self) -> bool:
        return self.arch in HIERARCHICAL

    def resolve(self) -> TrainConfig:
        """Validate every field and fill task-dependent defaults."""
        try:
            task = validate_task(self.task)
            arch = validate_arch(self.arch)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        _int(self, "seed", 0, 2**31 - 1)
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
        cfg = dataclasses.replace(
            self, task=task, arch=arch, total_steps=total, steps_rule=steps_rule,
            lr=default_lr(task) if self.lr is None else self.lr,
        )
        _int(cfg, "total_steps", 1, MAX_STEPS)
        _int(cfg, "batch_size", 1, MAX_BATCH)
        _int(cfg, "minibatch_size", 1, MAX_BATCH)
        _int(cfg, "epochs", 1, 1000)
        _int(cfg, "n_envs", 1, MAX_ENVS)
        _int(cfg, "hl_period", 1, 1000)
        _int(cfg, "torch_threads", 1, 256)
        if cfg.env_workers is not None:
            _int(cfg, "env_workers", 1, 256)
        if cfg.batch_size < cfg.n_envs:
            raise ConfigError(
                f"batch_size ({cfg.batch_size}) must be at least n_envs ({cfg.n_envs})"
            )
        _float(cfg, "lr", 0.0, 1.0, open_low=True)
        _float(cfg, "gamma", 0.0, 1.0)
        _float(cfg, "gae_lambda", 0.0, 1.0)
        _float(cfg, "clip_range", 0.0, 10.0, open_low=True)
        _float(cfg, "vf_coef", 0.0, 1e6)
        _float(cfg, "ent_coef", 0.0, 1e6)
        _float(cfg, "max_grad_norm", 0.0, 1e9, open_low=True)
        _float(cfg, "kl_coeff", 0.0, 1e6)
        _float(cfg, "kl_target", 0.0, 1e6, open_low=True)
        _float(cfg, "smoothness", 0.0, 1.0)
        if cfg.vf_clip is not None:
            _float(cfg, "vf_clip", 0.0, 1e9, open_low=True)
        for name in ("adaptive_kl", "normalize_advantage", "state_dependent_std", "glorot_init",
                     "bootstrap_timeouts", "freeze_llc_normalizer", "legacy_capsule_mass",
                     "stale_invweight"):
            if not isinstance(getattr(cfg, name), bool):
                raise ConfigError(f"{name} must be true or false, got {getattr(cfg, name)!r}")
        if cfg.llc_from is not None and not cfg.hierarchical:
            raise ConfigError(
                f"llc_from: {cfg.arch} is a flat architecture and has no low level to load; "
                "use init_from for a flat Task-3 transfer"
            )
        if cfg.llc_from is not None and cfg.task == 1:
            raise ConfigError("llc_from: Task 1 trains its low level; transfer is for Tasks 2, 3")
        if cfg.init_from is not None and (cfg.hierarchical or cfg.task != 3):
            raise ConfigError("init_from: only flat architectures (cen, dec) in Task 3 use it")
        return cfg

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Build from a mapping, refusing unknown keys (with the known ones listed)."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ConfigError(
                f"unknown config field(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}"
            )
        return cls(**data)


def _int(cfg: object, name: str, lo: int, hi: int) -> None:
    v = getattr(cfg, name)
    if isinstance(v, bool) or not isinstance(v, int):
        raise ConfigError(f"{name} must be an integer, got {v!r}")
    if not lo <= v <= hi:
        raise ConfigError(f"{name} must be in [{lo}, {hi}], got {v}")


def _float(cfg: object, name: str, lo: float, hi: float, open_low: bool = False) -> None:
    v = getattr(cfg, name)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise ConfigError(f"{name} must be a finite number, got {v!r}")
    if v < lo or v > hi or (open_low and v == lo):
        bound = f"({lo}, {hi}]" if open_low else f"[{lo}, {hi}]"
        raise ConfigError(f"{name} must be in {bound}, got {v}")


@dataclass(frozen=True)
class EvalConfig:
    """One evaluation of a finished (or checkpointed) run (spec section 9).

    Attributes:
        episodes: episodes per smoothness value (the reference: 100 per seed).
        smoothness: terrains to evaluate; a fresh random terrain before every episode.
        deterministic: mean actions instead of the reference's stochastic sampling.
        seed: seeds terrains, start poses, targets and action noise.
        n_envs: episodes run side by side (batched policy calls).
        record: keep per-step trajectories (qpos, actions, power, latents) for replays.
    """

    episodes: int = 100
    smoothness: tuple[float, ...] = (1.0, 0.8, 0.6)
    deterministic: bool = False
    seed: int = 12345
    n_envs: int = 10
    record: bool = True

    def resolve(self) -> EvalConfig:
        _int(self, "episodes", 1, 100_000)
        _int(self, "seed", 0, 2**31 - 1)
        _int(self, "n_envs", 1, MAX_ENVS)
        if not self.smoothness:
            raise ConfigError("smoothness must list at least one value")
        for s in self.smoothness:
            if isinstance(s, bool) or not isinstance(s, int | float) or not 0.0 <= s <= 1.0:
                raise ConfigError(f"smoothness values must be in [0, 1], got {s!r}")
        if len(set(self.smoothness)) != len(self.smoothness):
            raise ConfigError(f"smoothness values must be distinct, got {list(self.smoothness)}")
        return dataclasses.replace(self, smoothness=tuple(float(s) for s in self.smoothness))
