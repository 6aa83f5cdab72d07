"""Running an architecture on a batch of environments: observation routing, the
hierarchical step protocol, action assembly and reward routing.

Training, evaluation and the live feed all act through :mod:`worker.engine.rollout` (one batched
forward per level for a whole pack of runs), which holds the per-run :class:`LevelRuntime`
objects.
Hierarchical protocol (spec 6.3 with recommendation 7): when an env needs a high-level
decision (episode start, end of a tau-window, a maze subgoal entered), the
high level acts first and the low level then acts on the new latent *in the same
physics step*; there is no zero-reward dummy low-level transition at the boundary.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from worker.agents.architectures import Architecture, LevelSpec
from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.recurrent import GroupedLSTMStates, GroupedRecurrentActorCriticPolicy
from worker.sim import constants as C
from worker.sim import rewards as R

FloatArray = npt.NDArray[np.float32]
F64 = npt.NDArray[np.float64]


def reward_matrix(spec: LevelSpec, task: int) -> F64:
    """(G, n_terms) weights so that rewards = terms @ W.T (spec 7, :data:`R.ROUTES`)."""
    w = np.zeros((spec.n_groups, len(R.TERM_NAMES)))
    n = spec.n_groups
    for g, ctrl in enumerate(spec.controllers):
        for name in R.ROUTES[(task, spec.level)]:
            k = R.TERM_NAMES.index(name)
            if name in R.CTRL_ACTUATOR:
                w[g, k] = 1.0 if R.pays(name, ctrl.out) else 0.0
            else:
                w[g, k] = 1.0 / n
    return w


@dataclass
class LevelRuntime:
    """One level of a running architecture: its learner plus the index plumbing."""

    spec: LevelSpec
    learner: GroupedPPO
    obs_dim_env: int
    rewards: F64 = field(init=False)
    gather: npt.NDArray[np.int64] = field(init=False)
    """(G, k) indices into the concatenation [env obs, latent]."""
    states: GroupedLSTMStates | None = None
    """Recurrent states of every env, each (G, E, H) (recurrent levels only)."""

    def __post_init__(self) -> None:
        d = self.obs_dim_env
        rows = [list(c.obs) + [d + i for i in c.latent] for c in self.spec.controllers]
        self.gather = np.asarray(rows, dtype=np.int64)
        self.rewards = np.zeros((0, 0))

    @property
    def recurrent(self) -> bool:
        return self.learner.settings.recurrent

    def reset_states(self, n_envs: int) -> None:
        """Zero recurrent states for ``n_envs`` environments (recurrent levels only)."""
        policy = self.learner.policy
        if isinstance(policy, GroupedRecurrentActorCriticPolicy):
            self.states = policy.initial_state(n_envs)

    def inputs(self, obs_latent: F64) -> F64:
        """Raw controller inputs (E, G, k) from (E, D + latent)."""
        return obs_latent[:, self.gather]


def build_levels(
    arch: Architecture,
    learners: dict[str, GroupedPPO],
    obs_dim_env: int,
) -> dict[str, LevelRuntime]:
    levels = {}
    for spec in arch.levels:
        rt = LevelRuntime(spec, learners[spec.level], obs_dim_env)
        rt.rewards = reward_matrix(spec, arch.task)
        levels[spec.level] = rt
    return levels


def assemble(spec: LevelSpec, actions: F64, out: F64) -> None:
    """Write each controller's clipped action into its slice of ``out`` (E, width)."""
    for g, ctrl in enumerate(spec.controllers):
        out[:, ctrl.out] = actions[:, g, :]


LATENT_WIDTH = C.LATENT_DIM
