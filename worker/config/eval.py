"""The evaluation configuration (:class:`EvalConfig`, spec section 9), its robustness
conditions and how evaluation seeds are derived from a run's identity."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Final

import numpy as np

from worker.checks import check_float, check_int
from worker.config.train import MAX_ENVS, MAX_STEPS
from worker.errors import ConfigError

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
    """Torso mass and inertia multiplier (payload): the torso only, so 1.5 takes the robot
    from 8.79 to 10.42 kg (+19 %)."""
    obs_noise_std: float = 0.1
    """Std of the observation noise (obs_noise), the same on every input in its raw unit
    (0.1: about 6 degrees on a joint angle, nothing on joint forces of order 100)."""
    step: int | None = None
    """Evaluate the checkpoint nearest this many physics steps (the run's milestones
    ``checkpoints/step-<N>.pt`` and its latest checkpoint); None: the latest checkpoint
    (the final one of a finished run)."""

    def resolve(self) -> EvalConfig:
        check_int(self, "episodes", 1, 100_000)
        if self.step is not None:
            check_int(self, "step", 0, MAX_STEPS)
        if self.seed is not None:
            check_int(self, "seed", 0, 2**31 - 1)
        check_int(self, "n_envs", 1, MAX_ENVS)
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
        check_float(self, "weak_factor", 0.0, 1.0)
        check_float(self, "payload_factor", 0.0, 10.0, open_low=True)
        check_float(self, "obs_noise_std", 0.0, 10.0)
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
