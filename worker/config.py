"""Training and evaluation configuration: frozen dataclasses, validated once at the entry point.

``TrainConfig.resolve()`` fills task-dependent defaults (learning rate, step budget) and
checks every field, raising :class:`ConfigError` with a message that names the field.
The resolved config is what a run directory stores (``config.json``, nested form: the PPO
hyperparameters under ``ppo``); ``TrainConfig.from_dict`` also reads the flat form of older
run directories and of the service's API (``lr``, ``epochs``, ``gamma``, ... at the top).
Every field carries an attribute docstring; :func:`field_docs` reads them.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import json
import math
import textwrap
from dataclasses import dataclass, field, fields
from functools import cache
from typing import Any, Final

import numpy as np

from worker.agents.architectures import HIERARCHICAL, validate_arch, validate_task
from worker.sim.backends import validate_backend

PAPER_STEPS: Final = 40_000_000
"""The reference's budget: 40M RLlib timesteps."""
HIERARCHICAL_FRACTION: Final = 5 / 6
"""RLlib counted the non-physics HLC calls too: 5 physics steps per 6 env calls (spec 6.3)."""
MAX_STEPS: Final = 10_000_000_000
MAX_BATCH: Final = 10_000_000
MAX_ENVS: Final = 256
DEFAULT_LR: Final = 3e-4
"""Task 1's learning rate; what a learner uses when its settings leave ``lr`` unset."""


class ConfigError(ValueError):
    """A configuration value is invalid; the message names the field."""


CONDITIONS: Final = ("nominal", "leg_disabled", "leg_weak", "payload", "obs_noise")
"""Robustness conditions of an evaluation (issue 13.4; the paper's future work)."""
LEG_NAMES: Final = ("FL", "HL", "HR", "FR")
"""Legs a condition may name (``worker.sim.constants.LEGS``)."""


EVAL_SEED_SALT: Final = 0x45564C31
"""Keeps derived evaluation seeds apart from any training seed stream ("EVL1")."""
PAIRED_SEED: Final = 12345
"""The one seed every evaluation used before seeds were derived; the dashboard's default
for paired evaluations."""


def evaluation_seed(*parts: int) -> int:
    """An evaluation seed in [0, 2^31) derived from a run's identity (the service: its id and
    training seed; the CLI: task, architecture index, variant and training seed)."""
    if not parts or any(isinstance(p, bool) or not isinstance(p, int) or p < 0 for p in parts):
        raise ConfigError(f"evaluation_seed: non-negative integers, got {parts!r}")
    ss = np.random.SeedSequence([EVAL_SEED_SALT, *parts])
    return int(ss.generate_state(1, dtype=np.uint32)[0] >> 1)


def default_steps(arch: str) -> int:
    """Physics-step budget matching the reference's compute (recommendation 6)."""
    return round(PAPER_STEPS * HIERARCHICAL_FRACTION) if arch in HIERARCHICAL else PAPER_STEPS


def default_lr(task: int) -> float:
    """3e-4 in Task 1, 3e-5 in Tasks 2 and 3 (spec 8.1)."""
    return DEFAULT_LR if task == 1 else 3e-5


@dataclass(frozen=True)
class PPOSettings:
    """PPO hyperparameters of one level; defaults reproduce RLlib 1.x PPO (spec 8.1, 13.5)."""

    lr: float | None = None
    """Adam learning rate (constant); None: the task's (3e-4 in Task 1, 3e-5 in Tasks 2, 3)."""
    n_epochs: int = 10
    """SGD passes over the train batch per iteration (RLlib ``num_sgd_iter``; flat key
    ``epochs``)."""
    minibatch_size: int = 128
    """Transitions per minibatch, per controller (RLlib ``sgd_minibatch_size``); recurrent:
    time steps."""
    gamma: float = 0.99
    """Discount per decision of this level (a high level discounts per window)."""
    gae_lambda: float = 0.95
    """GAE lambda, per decision of this level."""
    clip_range: float = 0.2
    """PPO ratio clip (RLlib ``clip_param``)."""
    vf_coef: float = 0.5
    """Value loss weight (RLlib ``vf_loss_coeff``); the value loss has no 1/2 factor."""
    ent_coef: float = 0.0
    """Entropy bonus weight (RLlib ``entropy_coeff``; 0 as in the reference)."""
    max_grad_norm: float = 0.5
    """Per-controller global gradient norm clip (RLlib ``grad_clip``)."""
    kl_coeff: float = 0.2
    """Initial coefficient of the KL(old || new) penalty added to the loss."""
    kl_target: float = 0.01
    """KL target of the adaptive coefficient."""
    adaptive_kl: bool = True
    """After each iteration: coeff x1.5 if KL > 2 target, x0.5 if KL < target / 2."""
    vf_clip: float | None = 10.0
    """Absolute clip of the value change around the old value; the loss is
    max(unclipped, clipped) squared error. None: unclipped squared error."""
    normalize_advantage: bool = True
    """Standardise advantages per controller over the whole train batch."""
    state_dependent_std: bool = True
    """Actor head outputs 2 * act_dim (mean, log-std); False: a free log-std per controller."""
    glorot_init: bool = True
    """Hidden xavier_uniform gain 1, both heads gain 0.1 (RLlib's 0.01-scaled
    VarianceScaling), zero biases. False: SB3 orthogonal init (sqrt 2, 0.01, 1)."""
    adam_eps: float = 1e-8
    """Adam epsilon (TF1 default)."""
    hidden: tuple[int, ...] = (64, 64)
    """Hidden layer widths of actor and critic (tanh)."""
    recurrent: bool = False
    """Dense-Dense-LSTM-head actor and a separate critic of the same layout (spec 8.2). Chosen
    per level by the engine (Task 3's high and flat levels); a TrainConfig leaves it false."""
    lstm_size: int = 64
    """LSTM cell size of the recurrent variant."""
    seq_len: int = 20
    """Truncated BPTT sequence length of the recurrent variant (RLlib ``max_seq_len``)."""

    def validate(self) -> None:
        """Check every field; errors name the field by its flat key (``lr``, ``epochs``, ...)."""
        if self.lr is not None:
            _float(self, "lr", 0.0, 1.0, open_low=True)
        _int(self, "n_epochs", 1, 1000, name="epochs")
        _int(self, "minibatch_size", 1, MAX_BATCH)
        _float(self, "gamma", 0.0, 1.0)
        _float(self, "gae_lambda", 0.0, 1.0)
        _float(self, "clip_range", 0.0, 10.0, open_low=True)
        _float(self, "vf_coef", 0.0, 1e6)
        _float(self, "ent_coef", 0.0, 1e6)
        _float(self, "max_grad_norm", 0.0, 1e9, open_low=True)
        _float(self, "kl_coeff", 0.0, 1e6)
        _float(self, "kl_target", 0.0, 1e6, open_low=True)
        _float(self, "adam_eps", 0.0, 1.0, open_low=True)
        if self.vf_clip is not None:
            _float(self, "vf_clip", 0.0, 1e9, open_low=True)
        _bools(self, ("adaptive_kl", "normalize_advantage", "state_dependent_std",
                      "glorot_init", "recurrent"))
        if not isinstance(self.hidden, tuple) or not self.hidden or not all(
            isinstance(h, int) and not isinstance(h, bool) and 1 <= h <= 4096
            for h in self.hidden
        ):
            raise ConfigError(f"hidden must list 1 to n layer widths in [1, 4096], got "
                              f"{self.hidden!r}")
        _int(self, "lstm_size", 1, 4096)
        _int(self, "seq_len", 1, 100_000)


PPO_FIELDS: Final = tuple(f.name for f in fields(PPOSettings))
PPO_ALIASES: Final = {"epochs": "n_epochs"}
"""Flat keys whose PPOSettings field has another name."""
FLAT_PPO_KEYS: Final = frozenset(
    {*PPO_FIELDS, *PPO_ALIASES} - {"recurrent"}
)
"""PPO keys accepted at the top level of a config mapping (the flat form)."""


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
    the runs of a pack as torch tensors on the simulation's device; feed-forward levels
    only: a Task-3 run, whose levels are recurrent, resolves to ``host``). The two draw
    their action noise differently, so a run keeps its loop (docs/warp.md)."""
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
        _int(self, "seed", 0, 2**31 - 1)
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
        _int(cfg, "total_steps", 1, MAX_STEPS)
        _int(cfg, "batch_size", 1, MAX_BATCH)
        _int(cfg, "n_envs", 1, MAX_ENVS)
        _int(cfg, "hl_period", 1, 1000)
        _int(cfg, "torch_threads", 1, 256)
        _int(cfg, "checkpoint_every", 0, MAX_STEPS)
        for name in ("env_workers", "env_threads"):
            if getattr(cfg, name) is not None:
                _int(cfg, name, 1, 256)
        if cfg.batch_size < cfg.n_envs:
            raise ConfigError(
                f"batch_size ({cfg.batch_size}) must be at least n_envs ({cfg.n_envs})"
            )
        _float(cfg, "smoothness", 0.0, 1.0)
        try:
            validate_backend(cfg.backend, cfg.device)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
        cfg = _resolve_rollout(cfg)
        _bools(cfg, ("bootstrap_timeouts", "freeze_llc_normalizer", "legacy_capsule_mass",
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
    if cfg.rollout == "device" and cfg.task == 3:
        # The device loop has no recurrent states yet: Task 3 keeps the host loop, recorded
        # as such in the run's config.
        return dataclasses.replace(cfg, rollout="host")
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


@cache
def field_docs(cls: type) -> dict[str, str]:
    """The attribute docstring of each field of a dataclass, whitespace-normalised."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(cls)))
    body = tree.body[0]
    assert isinstance(body, ast.ClassDef)
    docs: dict[str, str] = {}
    for node, nxt in zip(body.body, body.body[1:], strict=False):
        if (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)
                and isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant)
                and isinstance(nxt.value.value, str)):
            docs[node.target.id] = " ".join(nxt.value.value.split())
    return docs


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


def _int(cfg: object, attr: str, lo: int, hi: int, name: str | None = None) -> None:
    v = getattr(cfg, attr)
    name = name or attr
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


def _bools(cfg: object, names: tuple[str, ...]) -> None:
    for name in names:
        if not isinstance(getattr(cfg, name), bool):
            raise ConfigError(f"{name} must be true or false, got {getattr(cfg, name)!r}")


@dataclass(frozen=True)
class EvalConfig:
    """One evaluation of a finished (or checkpointed) run (spec section 9)."""

    episodes: int = 100
    """Episodes per smoothness value (the reference: 100 per seed)."""
    smoothness: tuple[float, ...] = (1.0, 0.8, 0.6)
    """Terrains to evaluate; a fresh random terrain before every episode."""
    deterministic: bool = False
    """Mean actions instead of the reference's stochastic sampling."""
    seed: int | None = None
    """Seeds terrains, start poses, targets and action noise. None: derived from the run
    (:func:`evaluation_seed`), so runs face independent draws; one value given to several
    runs evaluates them on the same draws (paired). Evaluations stored before seeds were
    derived used 12345."""
    n_envs: int = 10
    """Episodes run side by side (batched policy calls, physics in threads); an episode's
    result does not depend on it."""
    record: bool = True
    """Keep per-step trajectories (qpos, actions, power, latents) for replays."""
    condition: str = "nominal"
    """Robustness condition: nominal, leg_disabled (the leg's two actuators' control
    forced to 0), leg_weak (its actuators at ``weak_factor`` strength), payload (torso mass
    and inertia x ``payload_factor``), obs_noise (Gaussian noise of std ``obs_noise_std``
    on every observation the policy sees)."""
    leg: str = "FL"
    """The leg of leg_disabled and leg_weak: FL, HL, HR or FR."""
    weak_factor: float = 0.5
    """Control scale of the weak leg's actuators (leg_weak)."""
    payload_factor: float = 1.5
    """Torso mass multiplier (payload; 1.5: +50 %)."""
    obs_noise_std: float = 0.1
    """Std of the observation noise (obs_noise), in observation units."""
    step: int | None = None
    """Evaluate the checkpoint nearest this many physics steps (the run's milestones
    ``checkpoints/step-<N>.pt`` and its latest checkpoint); None: the latest checkpoint
    (the final one of a finished run)."""

    def resolve(self) -> EvalConfig:
        _int(self, "episodes", 1, 100_000)
        if self.step is not None:
            _int(self, "step", 0, MAX_STEPS)
        if self.seed is not None:
            _int(self, "seed", 0, 2**31 - 1)
        _int(self, "n_envs", 1, MAX_ENVS)
        if not self.smoothness:
            raise ConfigError("smoothness must list at least one value")
        for s in self.smoothness:
            if isinstance(s, bool) or not isinstance(s, int | float) or not 0.0 <= s <= 1.0:
                raise ConfigError(f"smoothness values must be in [0, 1], got {s!r}")
        if len(set(self.smoothness)) != len(self.smoothness):
            raise ConfigError(f"smoothness values must be distinct, got {list(self.smoothness)}")
        if self.condition not in CONDITIONS:
            raise ConfigError(f"condition must be one of {', '.join(CONDITIONS)}; "
                              f"got {self.condition!r}")
        if self.leg not in LEG_NAMES:
            raise ConfigError(f"leg must be one of {', '.join(LEG_NAMES)}; got {self.leg!r}")
        _float(self, "weak_factor", 0.0, 1.0)
        _float(self, "payload_factor", 0.0, 10.0, open_low=True)
        _float(self, "obs_noise_std", 0.0, 10.0)
        return dataclasses.replace(self, smoothness=tuple(float(s) for s in self.smoothness),
                                   weak_factor=float(self.weak_factor),
                                   payload_factor=float(self.payload_factor),
                                   obs_noise_std=float(self.obs_noise_std))

    @classmethod
    def from_record(cls, raw: dict[str, Any]) -> EvalConfig:
        """The config an evaluation recorded (the service's ``config``): records from before
        derived seeds have seed 12345, those from before conditions are nominal, those from
        before milestones evaluated the latest checkpoint."""
        cond = dict(raw.get("condition") or {"name": "nominal"})
        name = cond.pop("name", "nominal")
        unknown = set(cond) - {"leg", "weak_factor", "payload_factor", "obs_noise_std"}
        if unknown:
            raise ConfigError(f"condition: unknown parameter {sorted(unknown)[0]!r}")
        return cls(episodes=int(raw["episodes"]),
                   smoothness=tuple(float(s) for s in raw["smoothness"]),
                   deterministic=bool(raw.get("deterministic", False)),
                   seed=int(raw.get("seed", PAIRED_SEED)), condition=str(name),
                   step=None if raw.get("step") is None else int(raw["step"]), **cond)

    def condition_params(self) -> dict[str, Any]:
        """The condition and the parameters it uses (what an evaluation records)."""
        used = {"leg_disabled": ("leg",), "leg_weak": ("leg", "weak_factor"),
                "payload": ("payload_factor",), "obs_noise": ("obs_noise_std",)}
        return {"name": self.condition,
                **{k: getattr(self, k) for k in used.get(self.condition, ())}}
