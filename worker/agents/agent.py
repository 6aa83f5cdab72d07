"""Running an architecture on a batch of environments: observation routing, the
hierarchical step protocol, action assembly and reward routing.

Evaluation acts through :class:`LevelRuntime`; training acts for a whole pack of runs
through :mod:`worker.rollout`, which holds the per-run :class:`LevelRuntime` objects.
Hierarchical protocol (spec 6.3 with recommendation 7): when an env needs a high-level
decision (episode start, end of a tau-window, a maze subgoal entered), the
high level acts first and the low level then acts on the new latent *in the same
physics step*; there is no zero-reward dummy low-level transition at the boundary.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.architectures import Architecture, LevelSpec
from worker.agents.ppo.core import gaussian_log_prob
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

    def _states(self, env_ids: npt.NDArray[np.int64],
                starts: npt.NDArray[np.bool_] | None) -> GroupedLSTMStates | None:
        """The recurrent states of envs ``env_ids``, zeroed where ``starts`` (None: ff)."""
        if not self.recurrent:
            return None
        assert self.states is not None, "reset_states() first"
        states = [s[:, env_ids] for s in self.states]
        if starts is not None and starts.any():
            keep = th.from_numpy(~starts).to(states[0].device, states[0].dtype)[None, :, None]
            states = [s * keep for s in states]
        return GroupedLSTMStates(*states)

    def act(
        self,
        x: FloatArray,
        env_ids: npt.NDArray[np.int64],
        starts: npt.NDArray[np.bool_],
        deterministic: bool,
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, GroupedLSTMStates | None]:
        """Actions unclipped (k, G, A), values (k, G), log-prob (k, G) for normalised x, on
        the host, and (recurrent levels) the input states of this step, which a buffer
        stores (on the policy's device)."""
        obs = th.from_numpy(x).to(self.learner.device).transpose(0, 1)
        before = self._states(env_ids, None)
        with th.no_grad():
            mean, log_std, values, nxt = self.learner.policy.act_group_major(
                obs, self._states(env_ids, starts))
            actions = mean if deterministic else mean + th.exp(log_std) * th.randn_like(mean)
            logp = gaussian_log_prob(actions, mean, log_std)
        if nxt is not None and self.states is not None:
            ids = th.from_numpy(env_ids).to(self.learner.device)
            for store, new in zip(self.states, nxt, strict=True):
                store[:, ids] = new
        return actions.transpose(0, 1).cpu(), values.T.cpu(), logp.T.cpu(), before

    def values(self, x: FloatArray, env_ids: npt.NDArray[np.int64],
               starts: npt.NDArray[np.bool_] | None = None) -> F64:
        """V (k, G) of normalised inputs, without advancing recurrent state."""
        obs = th.from_numpy(x).to(self.learner.device).transpose(0, 1)
        with th.no_grad():
            v = self.learner.policy.act_group_major(obs, self._states(env_ids, starts))[2]
        return np.asarray(v.T.cpu().numpy(), dtype=np.float64)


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
