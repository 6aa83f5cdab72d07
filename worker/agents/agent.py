"""Running an architecture on a batch of environments: observation routing, the
hierarchical step protocol, action assembly and reward routing.

Shared by training (which also writes the transitions into each level's buffer) and
evaluation. Hierarchical protocol (spec 6.3 with recommendation 7): when an env needs a
high-level decision (episode start, end of a tau-window, a maze subgoal entered), the
high level acts first and the low level then acts on the new latent *in the same
physics step*; there is no zero-reward dummy low-level transition at the boundary.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.architectures import Architecture, LevelSpec
from worker.agents.grouped import GroupedPPO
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
            if name.startswith("ctrl_cost_"):
                w[g, k] = 1.0 if name[len("ctrl_cost_") :] in ctrl.legs else 0.0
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
    hidden: tuple[th.Tensor, ...] | None = None
    """Recurrent state per env (recurrent levels only)."""

    def __post_init__(self) -> None:
        d = self.obs_dim_env
        rows = [list(c.obs) + [d + i for i in c.latent] for c in self.spec.controllers]
        self.gather = np.asarray(rows, dtype=np.int64)
        self.rewards = np.zeros((0, 0))

    @property
    def recurrent(self) -> bool:
        return self.learner.settings.recurrent

    def inputs(self, obs_latent: F64) -> F64:
        """Raw controller inputs (E, G, k) from (E, D + latent)."""
        return obs_latent[:, self.gather]

    def act(
        self, x: FloatArray, env_ids: npt.NDArray[np.int64], starts: npt.NDArray[np.bool_],
        deterministic: bool,
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """(actions unclipped (k, G, A), values (k, G), log-prob (k, G)) for normalised x."""
        obs = th.from_numpy(x)
        policy: Any = self.learner.policy
        with th.no_grad():
            if self.recurrent:
                return policy.step(obs, env_ids, starts, deterministic)  # type: ignore[no-any-return]
            return policy(obs, deterministic)  # type: ignore[no-any-return]

    def values(self, x: FloatArray, env_ids: npt.NDArray[np.int64]) -> F64:
        """V (k, G) of normalised inputs, without advancing recurrent state."""
        obs = th.from_numpy(x)
        policy: Any = self.learner.policy
        with th.no_grad():
            if self.recurrent:
                v = policy.peek_values(obs, env_ids)
            else:
                v = policy.predict_values(obs)
        return np.asarray(v.numpy(), dtype=np.float64)


def build_levels(arch: Architecture, learners: dict[str, GroupedPPO], obs_dim_env: int,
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


def action_width(spec: LevelSpec) -> int:
    return max(int(c.out.stop) for c in spec.controllers)


LATENT_WIDTH = C.LATENT_DIM
