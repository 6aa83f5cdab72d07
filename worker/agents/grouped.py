"""Grouped PPO: the G identically shaped controllers of one level as one learner.

A level of an architecture (the 4 leg controllers of Dec, the central policy of
Cen, the HLCs of D_D, ...) is one :class:`GroupedPPO`. Every parameter carries a
leading group axis and forward passes are batched matmuls, but the controllers
stay independent learners (spec 6.1): own actor, critic, normaliser, advantages,
reward, KL coefficient and optimiser moments, no parameter sharing. The total
loss is the sum of the per-group losses, so each group's gradient is exactly
its own; gradient clipping is per group and Adam is elementwise, so one step
equals G separate PPO steps.

Public tensors are batch-major, ``(B, G, ...)``; the networks work group-major,
``(G, B, ...)``, internally. The module knows nothing about environments: an
external collector normalises observations with :class:`GroupedRunningMeanStd`,
fills :class:`GroupedRolloutBuffer` and calls :meth:`GroupedPPO.train`.

RLlib 1.x PPO behaviour reproduced (spec 8.1, 13.5): adaptive KL penalty,
absolute value clipping in the max form, whole-batch advantage standardisation,
state-dependent log-std head, 0.01-scaled Glorot heads, Adam epsilon 1e-8.
"""

from __future__ import annotations

import itertools
import math
from abc import abstractmethod
from collections.abc import Generator, Iterator
from dataclasses import asdict
from typing import Any, ClassVar, NamedTuple

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.buffers import BaseBuffer
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import Schedule
from stable_baselines3.common.utils import FloatSchedule
from stable_baselines3.common.vec_env import VecNormalize
from torch import nn

from worker.config import DEFAULT_LR, PPOSettings

FloatArray = npt.NDArray[np.floating[Any]]
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.integer[Any]]

LOG_2PI = math.log(2.0 * math.pi)
STD_EPS = 1e-8
"""Added to the running std before dividing (RLlib MeanStdFilter)."""
ADV_STD_MIN = 1e-4
"""Lower bound of the advantage std in standardisation (RLlib ``standardized``)."""
CLIP_EPS = 1e-6
"""Added to the gradient norm in the clip coefficient, as ``torch.nn.utils.clip_grad_norm_``."""

STAT_NAMES: tuple[str, ...] = (
    "policy_loss",
    "kl",
    "value_loss",
    "entropy",
    "clip_fraction",
    "grad_norm",
)
"""Per-minibatch statistics accumulated in :meth:`GroupedPPO.train` (in this order)."""


# --------------------------------------------------------------------------- normaliser


class GroupedRunningMeanStd:
    """Running mean / variance per group and input, shape (G, obs_dim) (RLlib MeanStdFilter).

    ``normalize`` is (x - mean) / (sqrt(var) + 1e-8) with no clipping. The
    variance is the population variance of everything seen so far (numpy's
    ``var``); batches are merged with Chan's parallel update.
    """

    def __init__(self, n_groups: int, obs_dim: int) -> None:
        self.mean: npt.NDArray[np.float64] = np.zeros((n_groups, obs_dim))
        self.var: npt.NDArray[np.float64] = np.ones((n_groups, obs_dim))
        self.count = 0.0
        self.frozen = False
        """True: ``update`` does nothing (evaluation, frozen transferred controllers)."""

    def update(self, x: FloatArray) -> None:
        """Merge a batch ``x`` of shape (N, G, obs_dim) into the statistics."""
        if self.frozen or x.shape[0] == 0:
            return
        x64 = np.asarray(x, dtype=np.float64).reshape(-1, *self.mean.shape)
        n = float(x64.shape[0])
        batch_mean = x64.mean(axis=0)
        batch_var = x64.var(axis=0)
        total = self.count + n
        delta = batch_mean - self.mean
        m2 = self.var * self.count + batch_var * n + delta * delta * (self.count * n / total)
        self.mean = self.mean + delta * (n / total)
        self.var = m2 / total
        self.count = total

    def normalize(self, x: FloatArray) -> npt.NDArray[np.float32]:
        """(x - mean) / (std + 1e-8) for x of shape (..., G, obs_dim), as float32."""
        return ((x - self.mean) / (np.sqrt(self.var) + STD_EPS)).astype(np.float32)

    def state_dict(self) -> dict[str, Any]:
        """Copies of mean, var (numpy, (G, obs_dim)) and count."""
        return {"mean": self.mean.copy(), "var": self.var.copy(), "count": self.count}

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict` (the frozen flag is left as it is)."""
        mean = np.asarray(state["mean"], dtype=np.float64)
        if mean.shape != self.mean.shape:
            raise ValueError(f"normaliser shape {mean.shape} != {self.mean.shape}")
        self.mean = mean.copy()
        self.var = np.asarray(state["var"], dtype=np.float64).copy()
        self.count = float(state["count"])


# --------------------------------------------------------------------------- math


def gaussian_log_prob(actions: th.Tensor, mean: th.Tensor, log_std: th.Tensor) -> th.Tensor:
    """Diagonal Gaussian log-density, summed over the last (action) axis."""
    z = (actions - mean) * th.exp(-log_std)
    return -(0.5 * z.square() + log_std).sum(-1) - 0.5 * LOG_2PI * actions.shape[-1]


def gaussian_entropy(log_std: th.Tensor) -> th.Tensor:
    """Diagonal Gaussian entropy, summed over the last axis."""
    return (log_std + 0.5 * (1.0 + LOG_2PI)).sum(-1)


def gaussian_kl(
    mean0: th.Tensor, log_std0: th.Tensor, mean1: th.Tensor, log_std1: th.Tensor
) -> th.Tensor:
    """KL(p0 || p1) of diagonal Gaussians in closed form, summed over the last axis.

    RLlib's PPO penalty is ``prev_dist.kl(curr_dist)``: p0 = old, p1 = new.
    """
    var_ratio = th.exp(2.0 * (log_std0 - log_std1))
    mahalanobis = (mean0 - mean1).square() * th.exp(-2.0 * log_std1)
    return (log_std1 - log_std0 + 0.5 * (var_ratio + mahalanobis) - 0.5).sum(-1)


def clipped_value_error(
    values: th.Tensor, old_values: th.Tensor, returns: th.Tensor, clip: float | None
) -> th.Tensor:
    """Elementwise RLlib value error: max((V - R)^2, (V_clipped - R)^2), no 1/2 factor.

    V_clipped = V_old + clip(V - V_old, -clip, clip) (absolute, not relative).
    """
    error = (values - returns).square()
    if clip is None:
        return error
    clipped = old_values + (values - old_values).clamp(-clip, clip)
    return th.maximum(error, (clipped - returns).square())


def adapt_kl_coeff(
    coeff: npt.NDArray[np.float64], kl: FloatArray, target: float
) -> npt.NDArray[np.float64]:
    """RLlib ``update_kl`` per group: x1.5 if kl > 2 target, x0.5 if kl < target / 2."""
    kl64 = np.asarray(kl, dtype=np.float64)
    factor = np.where(kl64 > 2.0 * target, 1.5, np.where(kl64 < 0.5 * target, 0.5, 1.0))
    return np.asarray(coeff * factor, dtype=np.float64)


def standardize_per_group(advantages: th.Tensor) -> th.Tensor:
    """(A - mean) / max(std, 1e-4) over axis 0 (RLlib ``standardized``, population std)."""
    mean = advantages.mean(0, keepdim=True)
    std = advantages.std(0, correction=0, keepdim=True).clamp_min(ADV_STD_MIN)
    return (advantages - mean) / std


def explained_variance_per_group(values: th.Tensor, returns: th.Tensor) -> npt.NDArray[np.float64]:
    """1 - Var(R - V) / Var(R) over axis 0 of (N, G) tensors; NaN where Var(R) = 0."""
    var_r = returns.var(0, correction=0)
    ev = 1.0 - (returns - values).var(0, correction=0) / var_r
    ev = th.where(var_r == 0, th.full_like(ev, float("nan")), ev)
    return ev.double().cpu().numpy()


def minibatch_indices(
    n: int, batch_size: int | None, generator: np.random.Generator
) -> Iterator[th.Tensor]:
    """One shuffled pass over range(n) in minibatches (the last one may be smaller)."""
    size = n if batch_size is None else batch_size
    perm = th.from_numpy(generator.permutation(n))
    for start in range(0, n, size):
        yield perm[start : start + size]


# --------------------------------------------------------------------------- networks


def grouped_affine(x: th.Tensor, weight: th.Tensor, bias: th.Tensor) -> th.Tensor:
    """x (G, B, in) @ weight (G, in, out) + bias (G, 1, out), one batched matmul."""
    if weight.shape[0] == 1:  # a plain GEMM is about twice as fast as bmm on CPU
        # squeeze rather than [0]: its backward is a view, not a zero-filled copy
        return th.addmm(bias.squeeze(0), x.squeeze(0), weight.squeeze(0)).unsqueeze(0)
    return th.baddbmm(bias, x, weight)


class GroupedLinear(nn.Module):
    """G independent affine maps: weight (G, in, out), bias (G, 1, out); x (G, B, in)."""

    def __init__(self, n_groups: int, in_features: int, out_features: int) -> None:
        super().__init__()
        self.weight = nn.Parameter(th.empty(n_groups, in_features, out_features))
        self.bias = nn.Parameter(th.zeros(n_groups, 1, out_features))

    def forward(self, x: th.Tensor) -> th.Tensor:
        """(G, B, in) -> (G, B, out)."""
        return grouped_affine(x, self.weight, self.bias)

    def reset_parameters(self, glorot: bool, gain: float) -> None:
        """Per group: xavier-uniform (glorot) or orthogonal weights with ``gain``; zero bias."""
        with th.no_grad():
            for w in self.weight:
                if glorot:
                    nn.init.xavier_uniform_(w, gain=gain)
                else:
                    # Orthogonal on the (out, in) layout of nn.Linear, as SB3.
                    nn.init.orthogonal_(w.T, gain=gain)
            self.bias.zero_()


class GroupedMLP(nn.Module):
    """tanh MLP body followed by a linear head, all grouped."""

    def __init__(
        self, n_groups: int, in_features: int, hidden: tuple[int, ...], out_features: int
    ) -> None:
        super().__init__()
        sizes = (in_features, *hidden)
        self.body = nn.ModuleList(
            GroupedLinear(n_groups, a, b) for a, b in itertools.pairwise(sizes)
        )
        self.head = GroupedLinear(n_groups, sizes[-1], out_features)

    def features(self, x: th.Tensor) -> th.Tensor:
        """(G, B, in) -> (G, B, hidden[-1]) (the body alone)."""
        for layer in self.body:
            x = th.tanh(layer(x))
        return x

    def forward(self, x: th.Tensor) -> th.Tensor:
        """(G, B, in) -> (G, B, out)."""
        out: th.Tensor = self.head(self.features(x))
        return out

    def reset_parameters(self, glorot: bool, head_gain: float) -> None:
        """Glorot gain 1 (or orthogonal sqrt 2) body; ``head_gain`` head; zero biases."""
        for layer in self.body:
            assert isinstance(layer, GroupedLinear)
            layer.reset_parameters(glorot, 1.0 if glorot else math.sqrt(2.0))
        self.head.reset_parameters(glorot, head_gain)


class SequenceInfo(NamedTuple):
    """Layout of a recurrent minibatch: S sequences of L steps, flattened time-major (L * S)."""

    initial_states: tuple[th.Tensor, ...]  # actor h, c, critic h, c; each (G, S, H)
    episode_starts: th.Tensor  # (L, S) float, 1 = reset the state before this step
    mask: th.Tensor  # (L * S,) float, 1 = real transition, 0 = padding


class Minibatch(NamedTuple):
    """Which rows of the training data form one minibatch."""

    indices: th.Tensor  # (B,) long; recurrent: (L * S,) time-major, padding rows point at 0
    sequences: SequenceInfo | None  # recurrent layout; None for the feed-forward policy


def head_gains(settings: PPOSettings) -> tuple[float, float]:
    """(actor head gain, critic head gain) of the chosen initialisation."""
    return (0.1, 0.1) if settings.glorot_init else (0.01, 1.0)


class GroupedPolicyBase(BasePolicy):
    """What the feed-forward and recurrent grouped policies share.

    Observation space Box(G, obs_dim), action space Box(G, act_dim) in [-1, 1];
    a Gaussian actor (state-dependent or free log-std) and a separate critic
    per group; one fused Adam over all parameters (elementwise, so it is G
    independent Adams). Subclasses build the networks and implement
    :meth:`evaluate_group_major`, the training loop's entry point.
    """

    def __init__(
        self,
        observation_space: spaces.Box,
        action_space: spaces.Box,
        lr_schedule: Schedule,
        settings: PPOSettings | None = None,
        use_sde: bool = False,
    ) -> None:
        if use_sde:
            raise ValueError("gSDE is not supported by the grouped policies")
        self.settings = settings or PPOSettings()
        super().__init__(observation_space, action_space, squash_output=False)
        self.n_groups, self.obs_dim = (int(s) for s in observation_space.shape)
        self.act_dim = int(action_space.shape[1])
        s, g, a = self.settings, self.n_groups, self.act_dim
        self.actor_out = 2 * a if s.state_dependent_std else a
        self.log_std = None if s.state_dependent_std else nn.Parameter(th.zeros(g, 1, a))
        self._build()
        self.reset_parameters()
        # Fused Adam: the same elementwise update in one kernel (about 4x faster on CPU).
        self.optimizer = th.optim.Adam(
            self.parameters(), lr=lr_schedule(1), eps=s.adam_eps, fused=True
        )

    @abstractmethod
    def _build(self) -> None:
        """Create the actor and critic networks."""

    @abstractmethod
    def reset_parameters(self) -> None:
        """Initialise as ``settings.glorot_init`` says (spec 8.2); free log-std 0."""

    @abstractmethod
    def evaluate_group_major(
        self, obs: th.Tensor, sequences: SequenceInfo | None = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Mean, log-std (G, B, A) and values (G, B) for group-major observations (G, B, obs_dim).

        The training loop's entry point; ``sequences`` gives the recurrent layout.
        """

    @abstractmethod
    def act_group_major(
        self, obs: th.Tensor, states: Any = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, Any]:
        """One acting step, the same call for both policies: mean, log-std (G, B, A),
        values (G, B) and the next recurrent states (None for the feed-forward policy) for
        observations (G, B, obs_dim). Recurrent ``states`` are used as given: the caller
        zeroes them where an episode starts."""

    def _reset_log_std(self) -> None:
        if self.log_std is not None:
            with th.no_grad():
                self.log_std.zero_()

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(lr_schedule=self._dummy_schedule, settings=self.settings)
        return data

    def _split_head(self, out: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        """Actor head output (G, B, 2A or A) -> mean, log_std (G, B, A)."""
        if self.log_std is None:
            mean, log_std = out.chunk(2, dim=-1)
            return mean, log_std
        return out, self.log_std.expand_as(out)

    def group_state(self, group: int) -> dict[str, th.Tensor]:
        """Copies of every parameter's slice for ``group`` (leading axis kept, size 1)."""
        return {k: v[group : group + 1].detach().clone() for k, v in self.state_dict().items()}

    def load_group_state(self, group: int, state: dict[str, th.Tensor]) -> None:
        """Write one group's parameters (as from :meth:`group_state`) into slot ``group``."""
        own = self.state_dict()
        with th.no_grad():
            for k, v in state.items():
                own[k][group : group + 1].copy_(v.reshape(own[k][group : group + 1].shape))


class GroupedActorCriticPolicy(GroupedPolicyBase):
    """G separate Gaussian actors and critics, tanh MLPs, evaluated in one batched pass.

    Actions are unclipped Gaussian samples; SB3's ``predict`` clips them.
    """

    def _build(self) -> None:
        s, g = self.settings, self.n_groups
        self.actor = GroupedMLP(g, self.obs_dim, s.hidden, self.actor_out)
        self.critic = GroupedMLP(g, self.obs_dim, s.hidden, 1)

    def reset_parameters(self) -> None:
        """Initialise as ``settings.glorot_init`` says (spec 8.2); free log-std 0."""
        actor_gain, critic_gain = head_gains(self.settings)
        self.actor.reset_parameters(self.settings.glorot_init, actor_gain)
        self.critic.reset_parameters(self.settings.glorot_init, critic_gain)
        self._reset_log_std()

    def evaluate_group_major(
        self, obs: th.Tensor, sequences: SequenceInfo | None = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Mean, log-std (G, B, A) and values (G, B) for observations (G, B, obs_dim)."""
        if sequences is not None:
            raise ValueError("the feed-forward policy takes no sequences")
        mean, log_std = self._split_head(self.actor(obs))
        values: th.Tensor = self.critic(obs)
        return mean, log_std, values.squeeze(-1)

    def act_group_major(
        self, obs: th.Tensor, states: Any = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, Any]:
        mean, log_std, values = self.evaluate_group_major(obs)
        return mean, log_std, values, None

    def distribution_params(self, obs: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        """Gaussian mean and log-std, each (B, G, A), for observations (B, G, obs_dim)."""
        mean, log_std = self._split_head(self.actor(obs.transpose(0, 1)))
        return mean.transpose(0, 1), log_std.transpose(0, 1)

    def forward(
        self, obs: th.Tensor, deterministic: bool = False
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Actions (B, G, A) (unclipped sample, or the mean), values (B, G), log-prob (B, G)."""
        mean, log_std, values = self.evaluate_group_major(obs.transpose(0, 1))
        actions = mean if deterministic else mean + th.exp(log_std) * th.randn_like(mean)
        log_prob = gaussian_log_prob(actions, mean, log_std)
        return actions.transpose(0, 1), values.T, log_prob.T

    def evaluate_actions(
        self, obs: th.Tensor, actions: th.Tensor
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Values, log-prob and entropy, each (B, G), of ``actions`` (B, G, A)."""
        mean, log_std, values = self.evaluate_group_major(obs.transpose(0, 1))
        log_prob = gaussian_log_prob(actions.transpose(0, 1), mean, log_std)
        return values.T, log_prob.T, gaussian_entropy(log_std).T

    def predict_values(self, obs: th.Tensor) -> th.Tensor:
        """Values (B, G) for observations (B, G, obs_dim)."""
        values: th.Tensor = self.critic(obs.transpose(0, 1))
        return values.squeeze(-1).T

    def _predict(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:  # type: ignore[override]
        actions: th.Tensor = self(observation, deterministic)[0]
        return actions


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
        self.observations[t, env_ids] = obs
        self.actions[t, env_ids] = actions
        self.values[t, env_ids] = values
        self.log_probs[t, env_ids] = log_probs
        self.episode_starts[t, env_ids] = episode_start
        self.opened[env_ids] += 1
        self.pending[env_ids] = True
        self._batch = None

    def set_outcome(self, env_ids: IntArray, rewards: FloatArray, dones: BoolArray) -> None:
        """Close the pending transition of each env in ``env_ids`` (k,).

        rewards (k, G); dones (k,) bool, True = terminal (no bootstrap). To
        bootstrap a timeout, the caller adds gamma * V(final obs) to the reward
        and passes done = True.
        """
        env_ids = np.asarray(env_ids, dtype=np.int64)
        if not np.all(self.pending[env_ids]):
            raise RuntimeError(f"envs {env_ids[~self.pending[env_ids]]} have no pending transition")
        t = self.opened[env_ids] - 1
        self.rewards[t, env_ids] = rewards
        self.dones[t, env_ids] = dones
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

    def get(
        self, batch_size: int | None = None, generator: np.random.Generator | None = None
    ) -> Generator[GroupedRolloutSamples, None, None]:
        """Shuffled minibatches over all closed transitions; the same indices for all groups."""
        batch = self.training_batch()
        for idx in minibatch_indices(self.size(), batch_size, generator or self.generator):
            yield GroupedRolloutSamples(*(x[idx] for x in batch))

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
        idx = th.as_tensor(batch_inds, dtype=th.long)
        return GroupedRolloutSamples(*(x[idx] for x in self.training_batch()))


# --------------------------------------------------------------------------- algorithm


class LossInputs(NamedTuple):
    """Per-transition constants of the PPO loss, group-major (G, B, ...).

    The old distribution enters only through these precomputed columns, so
    the loss needs few tensor operations (see :func:`ppo_terms`).
    """

    observations: th.Tensor  # (G, B, obs_dim)
    targets: th.Tensor  # (G, B, 2, A): [action taken, old mean]
    offsets: th.Tensor  # (G, B, 2, A): [0, old variance]
    old_log_prob: th.Tensor  # (G, B): old log-prob + A log(2 pi) / 2
    kl_offset: th.Tensor  # (G, B): -sum(old log-std) - A / 2
    value_low: th.Tensor  # (G, B): V_old - vf_clip (-inf without clipping)
    value_high: th.Tensor  # (G, B): V_old + vf_clip (+inf without clipping)
    returns: th.Tensor  # (G, B)
    advantages: th.Tensor  # (G, B), standardised if configured


def loss_inputs(
    observations: th.Tensor,
    actions: th.Tensor,
    old_mean: th.Tensor,
    old_log_std: th.Tensor,
    old_log_prob: th.Tensor,
    old_values: th.Tensor,
    returns: th.Tensor,
    advantages: th.Tensor,
    vf_clip: float | None,
) -> LossInputs:
    """Build :class:`LossInputs` from group-major tensors (G, N, ...)."""
    act_dim = actions.shape[-1]
    clip = math.inf if vf_clip is None else vf_clip
    return LossInputs(
        observations=observations,
        targets=th.stack([actions, old_mean], dim=-2),
        offsets=th.stack([th.zeros_like(old_mean), th.exp(2.0 * old_log_std)], dim=-2),
        old_log_prob=old_log_prob + 0.5 * LOG_2PI * act_dim,
        kl_offset=-old_log_std.sum(-1) - 0.5 * act_dim,
        value_low=old_values - clip,
        value_high=old_values + clip,
        returns=returns,
        advantages=advantages,
    )


def ppo_terms(
    x: LossInputs,
    mean: th.Tensor,
    log_std: th.Tensor,
    values: th.Tensor,
    clip_range: float,
    mask: th.Tensor | None = None,
) -> tuple[th.Tensor, th.Tensor]:
    """Minibatch means of the PPO loss terms, (4, G), and the clip fraction, (G,).

    Rows: -min(r A, clip(r) A); KL(old || new); max((V - R)^2, (V_clip - R)^2);
    sum of log-std (the entropy up to a constant). ``mean``, ``log_std``
    (G, B, A) and ``values`` (G, B) come from the current networks; ``mask``
    (B,) weights the transitions (recurrent padding). Equal to the readable
    :func:`gaussian_log_prob`, :func:`gaussian_kl`, :func:`clipped_value_error`.
    """
    log_std_sum = log_std.sum(-1)  # (G, B)
    inv_var = th.exp(-2.0 * log_std).unsqueeze(-2)  # (G, B, 1, A)
    # Squared Mahalanobis terms of the action (log-prob) and old mean + variance (KL).
    maha_action, maha_old = (
        (((x.targets - mean.unsqueeze(-2)).square() + x.offsets) * inv_var).sum(-1).unbind(-1)
    )
    log_ratio = -0.5 * maha_action - log_std_sum - x.old_log_prob  # (G, B)
    kl = 0.5 * maha_old + log_std_sum + x.kl_offset
    ratio = th.exp(log_ratio)
    surrogate = th.minimum(
        ratio * x.advantages, ratio.clamp(1 - clip_range, 1 + clip_range) * x.advantages
    )
    clipped = th.clamp(values, x.value_low, x.value_high)
    value_error = th.maximum((values - x.returns).square(), (clipped - x.returns).square())
    terms = th.stack([-surrogate, kl, value_error, log_std_sum])  # (4, G, B)
    with th.no_grad():
        clipped_ratio = ((ratio - 1.0).abs() > clip_range).float()
    if mask is None:
        return terms.mean(-1), clipped_ratio.mean(-1)
    weight = mask / mask.sum()
    return terms @ weight, clipped_ratio @ weight


class PackedSamples:
    """:class:`LossInputs` packed into one (G, N, F) tensor: a minibatch is one ``index_select``."""

    def __init__(self, inputs: LossInputs) -> None:
        g, n = inputs.returns.shape
        self._shapes = [x.shape[2:] for x in inputs]
        columns = [x.reshape(g, n, -1) for x in inputs]
        self._widths = [c.shape[-1] for c in columns]
        self.data = th.cat(columns, dim=-1)

    def __len__(self) -> int:
        return int(self.data.shape[1])

    def take(self, idx: th.Tensor) -> LossInputs:
        """The transitions ``idx`` (a 1-D long tensor), as views of one gathered tensor."""
        rows = self.data.index_select(1, idx.to(self.data.device))
        g, b = rows.shape[:2]
        parts = th.split(rows, self._widths, dim=-1)
        return LossInputs(
            *(p.reshape(g, b, *shape) for p, shape in zip(parts, self._shapes, strict=True))
        )


class GroupedPPO(PPO):
    """SB3 PPO for one level of G independent controllers, fed by an external collector.

    There is no env: spaces are Box(G, obs_dim) and Box(G, act_dim);
    ``collect_rollouts`` / ``learn`` are not used. An external collector, per
    iteration: normalises inputs with :attr:`obs_rms` (``update`` then
    ``normalize``), acts with :attr:`policy` and fills :attr:`rollout_buffer`
    (``add`` / ``set_outcome``), calls ``compute_returns_and_advantage``, then
    :meth:`train`, then ``rollout_buffer.reset()`` (pending decisions carry over).

    :attr:`trainable` is a per-group mask: a frozen group's parameters, Adam
    moments and KL coefficient are left bit-identical by :meth:`train`. Adam's
    step counter is per parameter tensor and therefore shared by the groups;
    it only differs from G separate Adams once some group has been frozen
    while others trained (bias correction of that group is then off).
    """

    policy: GroupedPolicyBase  # type: ignore[assignment]
    rollout_buffer: GroupedRolloutBuffer  # type: ignore[assignment]
    observation_space: spaces.Box
    action_space: spaces.Box
    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {}

    def __init__(
        self,
        n_groups: int,
        obs_dim: int,
        act_dim: int,
        n_envs: int,
        capacity_per_env: int,
        settings: PPOSettings,
        seed: int,
        device: th.device | str = "cpu",
    ) -> None:
        self.settings = settings
        policy_class: type[BasePolicy] = GroupedActorCriticPolicy
        if settings.recurrent:
            from worker.agents.recurrent import GroupedRecurrentActorCriticPolicy

            policy_class = GroupedRecurrentActorCriticPolicy
        super().__init__(
            policy_class,  # type: ignore[arg-type]
            None,  # type: ignore[arg-type]  # no env: spaces are set below
            learning_rate=DEFAULT_LR if settings.lr is None else settings.lr,
            n_steps=capacity_per_env,
            batch_size=settings.minibatch_size,
            n_epochs=settings.n_epochs,
            gamma=settings.gamma,
            gae_lambda=settings.gae_lambda,
            clip_range=settings.clip_range,
            clip_range_vf=None,  # value clipping: settings.vf_clip, RLlib max form
            normalize_advantage=settings.normalize_advantage,
            ent_coef=settings.ent_coef,
            vf_coef=settings.vf_coef,
            max_grad_norm=settings.max_grad_norm,
            policy_kwargs={"settings": settings},
            seed=seed,
            device=device,
            _init_setup_model=False,
        )
        self.n_groups = n_groups
        self.observation_space = spaces.Box(-np.inf, np.inf, (n_groups, obs_dim), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (n_groups, act_dim), np.float32)
        self.n_envs = n_envs
        self.set_logger(Logger(folder=None, output_formats=[]))
        self._setup_model()

    def _setup_model(self) -> None:
        self._setup_lr_schedule()
        self.set_random_seed(self.seed)
        common = (self.n_steps, self.observation_space, self.action_space, self.device)
        if self.settings.recurrent:
            from worker.agents.recurrent import GroupedRecurrentRolloutBuffer

            self.rollout_buffer = GroupedRecurrentRolloutBuffer(
                *common,
                gamma=self.gamma,
                gae_lambda=self.gae_lambda,
                n_envs=self.n_envs,
                lstm_size=self.settings.lstm_size,
                seq_len=self.settings.seq_len,
            )
        else:
            self.rollout_buffer = GroupedRolloutBuffer(
                *common,
                gamma=self.gamma,
                gae_lambda=self.gae_lambda,
                n_envs=self.n_envs,
            )
        self.policy = self.policy_class(  # type: ignore[assignment]
            self.observation_space, self.action_space, self.lr_schedule, **self.policy_kwargs
        )
        self.policy = self.policy.to(self.device)
        self.clip_range = FloatSchedule(self.clip_range)
        g = self.n_groups
        self.obs_rms = GroupedRunningMeanStd(g, self.observation_space.shape[1])
        """Observation normaliser of this level (applied and updated by the collector)."""
        self.kl_coeff: npt.NDArray[np.float64] = np.full(g, self.settings.kl_coeff)
        """Current KL penalty coefficient per group."""
        self.trainable: BoolArray = np.ones(g, dtype=bool)
        """Per-group mask; False = frozen (no update at all)."""
        self.minibatch_rng = np.random.default_rng(self.seed)
        """Draws the minibatch permutation of every epoch (seeded: reproducible, testable)."""

    # ---------------------------------------------------------------- training

    def _training_data(self, batch: GroupedRolloutSamples) -> PackedSamples:
        """The whole batch, group-major, with the old distribution and processed advantages."""
        obs = batch.observations.transpose(0, 1).contiguous()  # (G, N, obs_dim)
        everything = self.rollout_buffer.full_plan()
        old_mean = th.zeros(*obs.shape[:2], self.action_space.shape[1], device=obs.device)
        old_log_std = th.zeros_like(old_mean)
        with th.no_grad():
            # The data was collected with the current parameters, so this pass
            # reproduces the sampling distribution (RLlib stores it instead).
            mean, log_std, _ = self.policy.evaluate_group_major(
                obs.index_select(1, everything.indices.to(obs.device)), everything.sequences
            )
        if everything.sequences is None:  # (views of a free log-std still require grad)
            old_mean, old_log_std = mean.detach(), log_std.detach()
        else:  # scatter the real (unpadded) steps back to transition order
            real = everything.sequences.mask.bool()
            rows = everything.indices.to(obs.device)[real]
            old_mean[:, rows] = mean[:, real].detach()
            old_log_std[:, rows] = log_std[:, real].detach()
        adv = batch.advantages  # (N, G)
        if self.settings.normalize_advantage:
            adv = standardize_per_group(adv)
        return PackedSamples(
            loss_inputs(
                observations=obs,
                actions=batch.actions.transpose(0, 1),
                old_mean=old_mean,
                old_log_std=old_log_std,
                old_log_prob=batch.old_log_prob.T,
                old_values=batch.old_values.T,
                returns=batch.returns.T,
                advantages=adv.T,
                vf_clip=self.settings.vf_clip,
            )
        )

    def _clip_grad_per_group(self, params: list[nn.Parameter]) -> th.Tensor:
        """Scale each group's gradients to a global norm <= max_grad_norm; returns norms (G,)."""
        grads = [p.grad for p in params if p.grad is not None]
        g = self.n_groups
        norms: th.Tensor = th.linalg.vector_norm(
            th.cat([x.reshape(g, -1) for x in grads], 1), dim=1
        )
        coef = (self.max_grad_norm / (norms + CLIP_EPS)).clamp(max=1.0)
        for x in grads:
            x.mul_(coef.view(g, *([1] * (x.dim() - 1))))
        return norms

    def _group_snapshot(self, groups: IntArray) -> list[tuple[th.Tensor, dict[str, th.Tensor]]]:
        """Copies of the given groups' slices of every parameter and its Adam moments."""
        idx = th.as_tensor(groups, dtype=th.long, device=self.device)
        snapshot = []
        for p in self.policy.parameters():
            state = self.policy.optimizer.state.get(p, {})
            moments = {k: v[idx].clone() for k, v in state.items() if k != "step"}
            snapshot.append((p.detach()[idx].clone(), moments))
        return snapshot

    def _restore_groups(
        self, groups: IntArray, snapshot: list[tuple[th.Tensor, dict[str, th.Tensor]]]
    ) -> None:
        idx = th.as_tensor(groups, dtype=th.long, device=self.device)
        with th.no_grad():
            for p, (values, moments) in zip(self.policy.parameters(), snapshot, strict=True):
                p[idx] = values
                state = self.policy.optimizer.state.get(p, {})
                for k, v in moments.items():
                    state[k][idx] = v

    def train(self) -> dict[str, npt.NDArray[np.float64]]:  # type: ignore[override]
        """One PPO update on the whole buffer; per-group statistics, each of shape (G,).

        Keys: policy_loss, value_loss, entropy, clip_fraction, grad_norm (pre-clip)
        are means over all minibatches of all epochs (as SB3 logs them); kl is
        the mean over the last epoch's minibatches, the value RLlib 1.x feeds to
        ``update_kl`` (``do_minibatch_sgd`` returns the averages of the last of
        its ``num_sgd_iter`` passes); kl_coeff is the coefficient used in this
        update (adapted afterwards); explained_variance uses the rollout values.
        """
        s = self.settings
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)
        clip_range = float(self.clip_range(self._current_progress_remaining))  # type: ignore[operator]
        if self.rollout_buffer.size() == 0:
            raise ValueError("train() on an empty buffer: no closed transitions")
        batch = self.rollout_buffer.training_batch()
        data = self._training_data(batch)
        kl_used = self.kl_coeff.copy()
        frozen = np.flatnonzero(~self.trainable)
        snapshot = self._group_snapshot(frozen) if frozen.size else None
        params = list(self.policy.parameters())
        # Loss weights per term and group; frozen groups get zero weight (no gradient).
        weights = th.tensor([[1.0], [0.0], [s.vf_coef], [-s.ent_coef]]).repeat(1, self.n_groups)
        weights[1] = th.as_tensor(kl_used, dtype=th.float32)
        weights *= th.as_tensor(self.trainable, dtype=th.float32)
        weights = weights.to(self.device)
        per_epoch: list[list[th.Tensor]] = []
        for _ in range(self.n_epochs if self.trainable.any() else 0):
            epoch_stats = []
            for mb in self.rollout_buffer.minibatch_plan(self.batch_size, self.minibatch_rng):
                x = data.take(mb.indices)
                mean, log_std, values = self.policy.evaluate_group_major(
                    x.observations, mb.sequences
                )
                mask = None if mb.sequences is None else mb.sequences.mask
                terms, clip_fraction = ppo_terms(x, mean, log_std, values, clip_range, mask)
                for p in params:
                    p.grad = None
                th.autograd.backward((terms * weights).sum())
                norms = self._clip_grad_per_group(params)
                self.policy.optimizer.step()
                epoch_stats.append(th.cat([terms.detach(), clip_fraction[None], norms[None]]))
            per_epoch.append(epoch_stats)
            self._n_updates += 1
        if snapshot is not None:
            self._restore_groups(frozen, snapshot)
        return self._finish_train(per_epoch, kl_used, batch.old_values, batch.returns)

    def _finish_train(
        self,
        per_epoch: list[list[th.Tensor]],
        kl_used: npt.NDArray[np.float64],
        old_values: th.Tensor,
        returns: th.Tensor,
    ) -> dict[str, npt.NDArray[np.float64]]:
        """Reduce minibatch statistics, adapt the KL coefficients, log and return."""
        g = self.n_groups
        if per_epoch:
            every = th.stack([mb for epoch in per_epoch for mb in epoch]).double()  # (n, 6, G)
            means = every.mean(0).cpu().numpy()
            out = {name: means[i] for i, name in enumerate(STAT_NAMES)}
            last = th.stack(per_epoch[-1]).double()  # (n_last, 6, G)
            out["kl"] = last[:, STAT_NAMES.index("kl")].mean(0).cpu().numpy()
            out["entropy"] = out["entropy"] + 0.5 * (1.0 + LOG_2PI) * self.action_space.shape[1]
        else:  # every group frozen: nothing trained
            out = {name: np.full(g, np.nan) for name in STAT_NAMES}
        out["kl_coeff"] = kl_used
        out["explained_variance"] = explained_variance_per_group(old_values, returns)
        if self.settings.adaptive_kl and per_epoch:
            adapted = adapt_kl_coeff(self.kl_coeff, out["kl"], self.settings.kl_target)
            self.kl_coeff = np.where(self.trainable, adapted, self.kl_coeff)
        for name, values in out.items():
            for i, v in enumerate(values):
                self.logger.record(f"train/{name}" if g == 1 else f"train/{name}/{i}", float(v))
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        return out

    # ---------------------------------------------------------------- state

    def state_dict(self) -> dict[str, Any]:
        """Everything needed to resume this learner: networks, Adam, normaliser, KL, masks, RNG."""
        return {
            "settings": asdict(self.settings),
            "policy": self.policy.state_dict(),
            "optimizer": self.policy.optimizer.state_dict(),
            "obs_rms": self.obs_rms.state_dict(),
            "kl_coeff": self.kl_coeff.copy(),
            "trainable": self.trainable.copy(),
            "minibatch_rng": self.minibatch_rng.bit_generator.state,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict` (settings are not changed)."""
        self.policy.load_state_dict(state["policy"])
        self.policy.optimizer.load_state_dict(state["optimizer"])
        self.obs_rms.load_state_dict(state["obs_rms"])
        self.kl_coeff = np.asarray(state["kl_coeff"], dtype=np.float64).copy()
        self.trainable = np.asarray(state["trainable"], dtype=bool).copy()
        self.minibatch_rng.bit_generator.state = state["minibatch_rng"]
