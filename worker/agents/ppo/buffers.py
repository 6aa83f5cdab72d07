"""The rollout buffer of one level: asynchronous decisions per env, GAE per decision."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import BaseBuffer
from stable_baselines3.common.vec_env import VecNormalize

from worker.agents.ppo.core import (
    BoolArray,
    FloatArray,
    IntArray,
    Minibatch,
    minibatch_indices,
)

# --------------------------------------------------------------------------- buffer


class GroupedRolloutSamples(NamedTuple):
    """A minibatch of transitions, batch-major; the same transitions for every group."""

    observations: th.Tensor  # (B, G, obs_dim), normalised
    actions: th.Tensor  # (B, G, A), unclipped
    old_values: th.Tensor  # (B, G)
    old_log_prob: th.Tensor  # (B, G)
    advantages: th.Tensor  # (B, G), raw GAE
    returns: th.Tensor  # (B, G)


class GroupedRolloutBuffer(BaseBuffer):
    """Transitions of ``n_envs`` environments whose decisions need not be synchronous.

    Each env has its own sequence of this level's decisions: ``add`` opens a
    pending transition for some envs, ``set_outcome`` closes it with the reward
    received until the env's next decision. Arrays are preallocated as
    (capacity_per_env, n_envs, G, ...) with one counter per env.
    """

    observation_space: spaces.Box
    action_space: spaces.Box

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Box,
        action_space: spaces.Box,
        device: th.device | str = "cpu",
        gamma: float = 0.99,
        gae_lambda: float = 0.95,
        n_envs: int = 1,
    ) -> None:
        super().__init__(buffer_size, observation_space, action_space, device=device, n_envs=n_envs)
        self.gamma = gamma
        self.gae_lambda = gae_lambda
        self.n_groups, self.obs_dim = (int(s) for s in observation_space.shape)
        self.act_dim = int(action_space.shape[1])
        self.generator = np.random.default_rng()
        """Default minibatch shuffling of :meth:`get` (the learner passes its own)."""
        cap, e, g = buffer_size, n_envs, self.n_groups
        self.observations = np.zeros((cap, e, g, self.obs_dim), dtype=np.float32)
        self.actions = np.zeros((cap, e, g, self.act_dim), dtype=np.float32)
        self.values = np.zeros((cap, e, g), dtype=np.float32)
        self.log_probs = np.zeros((cap, e, g), dtype=np.float32)
        self.rewards = np.zeros((cap, e, g), dtype=np.float32)
        self.advantages = np.zeros((cap, e, g), dtype=np.float32)
        self.returns = np.zeros((cap, e, g), dtype=np.float32)
        self.episode_starts = np.zeros((cap, e), dtype=bool)
        self.dones = np.zeros((cap, e), dtype=bool)
        self._every = np.arange(e)
        self.opened = np.zeros(e, dtype=np.int64)
        """Transitions opened per env (closed ones plus the pending one, if any)."""
        self.pending = np.zeros(e, dtype=bool)
        """Whether each env's last opened transition still waits for its outcome."""
        self._batch: GroupedRolloutSamples | None = None

    def reset(self, carry_pending: bool = True) -> None:
        """Forget the closed transitions (the arrays are reused).

        By default each env's pending transition moves to slot 0: a decision
        taken before the rollout cut is closed by ``set_outcome`` in the next
        rollout. ``carry_pending=False`` empties the buffer completely.
        """
        super().reset()
        if carry_pending:
            envs = np.flatnonzero(self.pending)
            t = self.opened[envs] - 1
            for array in self._opened_arrays():
                array[0, envs] = array[t, envs]
            self.opened[:] = self.pending
        else:
            self.opened[:] = 0
            self.pending[:] = False
        self._batch = None

    def _opened_arrays(self) -> list[npt.NDArray[Any]]:
        """The per-transition arrays that ``add`` fills (what a pending transition holds)."""
        return [self.observations, self.actions, self.values, self.log_probs, self.episode_starts]

    def closed_counts(self) -> IntArray:
        """Closed (complete) transitions per env, shape (n_envs,)."""
        return self.opened - self.pending

    def size(self) -> int:
        """Number of valid (closed) transitions over all envs."""
        return int(self.closed_counts().sum())

    def add(
        self,
        env_ids: IntArray,
        obs: FloatArray,
        actions: FloatArray,
        values: FloatArray,
        log_probs: FloatArray,
        episode_start: BoolArray,
    ) -> None:
        """Open a pending transition for each env in ``env_ids`` (k,).

        obs (k, G, obs_dim) already normalised, actions (k, G, A) unclipped,
        values and log_probs (k, G), episode_start (k,) bool.
        """
        env_ids = np.asarray(env_ids, dtype=np.int64)
        if np.any(self.pending[env_ids]):
            raise RuntimeError(f"envs {env_ids[self.pending[env_ids]]} have a pending transition")
        t = self.opened[env_ids]
        if np.any(t >= self.buffer_size):
            raise RuntimeError(f"buffer full for envs {env_ids[t >= self.buffer_size]}")
        at = self._rows(t, env_ids)
        self.observations[at] = obs
        self.actions[at] = actions
        self.values[at] = values
        self.log_probs[at] = log_probs
        self.episode_starts[at] = episode_start
        self.opened[env_ids] += 1
        self.pending[env_ids] = True
        self._batch = None

    def _rows(self, t: IntArray, env_ids: IntArray) -> Any:
        """Index of slots ``t`` of envs ``env_ids``: a plain row where every env is at the
        same slot (the usual case; advanced indexing costs several times more)."""
        if env_ids.size == self.n_envs and t.size and (t == t[0]).all() and np.array_equal(
                env_ids, self._every):
            return int(t[0])
        return t, env_ids

    def set_outcome(self, env_ids: IntArray, rewards: FloatArray, dones: BoolArray) -> None:
        """Close the pending transition of each env in ``env_ids`` (k,).

        rewards (k, G); dones (k,) bool, True = terminal (no bootstrap). To
        bootstrap a timeout, the caller adds gamma * V(final obs) to the reward
        and passes done = True.
        """
        env_ids = np.asarray(env_ids, dtype=np.int64)
        if not np.all(self.pending[env_ids]):
            raise RuntimeError(f"envs {env_ids[~self.pending[env_ids]]} have no pending transition")
        at = self._rows(self.opened[env_ids] - 1, env_ids)
        self.rewards[at] = rewards
        self.dones[at] = dones
        self.pending[env_ids] = False
        self._batch = None

    def compute_returns_and_advantage(self, last_values: FloatArray, last_dones: BoolArray) -> None:
        """GAE per env over its closed transitions, gamma / lambda per decision.

        Pending transitions are ignored (discarded). An env's last closed
        transition bootstraps with ``last_values`` (n_envs, G), the value of
        the observation after it, unless it is done or ``last_dones`` (n_envs,)
        says that observation starts a new episode. Inside an env's sequence, a
        done or a following episode start cuts the bootstrap.
        """
        n = self.closed_counts()
        e, g = self.n_envs, self.n_groups
        last_v = np.asarray(last_values, dtype=np.float32).reshape(e, g)
        last_d = np.asarray(last_dones, dtype=bool).reshape(e)
        gl = self.gamma * self.gae_lambda
        last_gae = np.zeros((e, g), dtype=np.float32)
        self.advantages[:] = 0.0
        for t in range(int(n.max(initial=0)) - 1, -1, -1):
            is_last = n - 1 == t
            if t + 1 < self.buffer_size:
                next_values = np.where(is_last[:, None], last_v, self.values[t + 1])
                cut = self.dones[t] | np.where(is_last, last_d, self.episode_starts[t + 1])
            else:
                next_values, cut = last_v, self.dones[t] | last_d
            non_terminal = (~cut).astype(np.float32)[:, None]
            delta = self.rewards[t] + self.gamma * non_terminal * next_values - self.values[t]
            last_gae = delta + gl * non_terminal * last_gae
            last_gae *= (t < n)[:, None]  # envs with fewer transitions start later
            self.advantages[t] = last_gae
        self.returns = self.advantages + self.values
        self._batch = None

    def use_batch(self, batch: GroupedRolloutSamples, closed: IntArray) -> None:
        """Take the closed transitions from a collector that keeps them itself (the
        device-resident pack rollout): ``batch`` holds them env-major as
        :meth:`training_batch` would, ``closed`` (n_envs,) counts them per env. The arrays
        are not filled; :meth:`size`, the minibatch plans and ``train()`` read these."""
        closed = np.asarray(closed, dtype=np.int64).reshape(self.n_envs)
        if int(closed.sum()) != batch.observations.shape[0]:
            raise ValueError(f"{int(closed.sum())} closed transitions but a batch of "
                             f"{batch.observations.shape[0]}")
        self.opened[:] = closed
        self.pending[:] = False
        self._batch = batch

    def load(self, arrays: dict[str, npt.NDArray[Any]], opened: IntArray,
             pending: BoolArray) -> None:
        """Take the transitions of a collector that keeps them itself, as whole arrays
        (``observations``, ``actions``, ``values``, ``log_probs``, ``rewards``,
        ``episode_starts``, ``dones``, each (capacity, n_envs, ...)) and the per-env
        counters; then :meth:`compute_returns_and_advantage` as usual."""
        for name in self._loaded_names():
            if name not in arrays:
                raise ValueError(f"load() needs the {name} array")
            own = getattr(self, name)
            if arrays[name].shape != own.shape:
                raise ValueError(f"{name}: shape {arrays[name].shape} != {own.shape}")
            own[...] = arrays[name]
        self.opened[:] = np.asarray(opened, dtype=np.int64)
        self.pending[:] = np.asarray(pending, dtype=bool)
        self._batch = None

    def _loaded_names(self) -> list[str]:
        return ["observations", "actions", "values", "log_probs", "rewards", "episode_starts",
                "dones"]

    def valid_indices(self) -> tuple[IntArray, IntArray]:
        """(time, env) indices of all closed transitions, env-major (env 0 first, in time order)."""
        n = self.closed_counts()
        t_idx = np.concatenate([np.arange(k, dtype=np.int64) for k in n])
        e_idx = np.repeat(np.arange(self.n_envs, dtype=np.int64), n)
        return t_idx, e_idx

    def training_batch(self) -> GroupedRolloutSamples:
        """All closed transitions as one batch of tensors (N, G, ...), built once and cached."""
        if self._batch is None:
            t, e = self.valid_indices()
            arrays = (
                self.observations,
                self.actions,
                self.values,
                self.log_probs,
                self.advantages,
                self.returns,
            )
            self._batch = GroupedRolloutSamples(
                *(self.to_torch(a[t, e], copy=False) for a in arrays)
            )
        return self._batch

    def minibatch_plan(
        self, batch_size: int, generator: np.random.Generator
    ) -> Iterator[Minibatch]:
        """One epoch of shuffled minibatches over the closed transitions (for the learner)."""
        for idx in minibatch_indices(self.size(), batch_size, generator):
            yield Minibatch(idx, None)

    def full_plan(self) -> Minibatch:
        """All closed transitions in order, as one minibatch."""
        return Minibatch(th.arange(self.size()), None)

    def _get_samples(  # type: ignore[override]
        self, batch_inds: IntArray, env: VecNormalize | None = None
    ) -> GroupedRolloutSamples:
        raise NotImplementedError("the learner reads training_batch() and minibatch_plan()")
