"""Recurrent variant of the grouped learner (spec 8.2, 13.13): Dense-Dense-LSTM-head.

Task 3 HLCs and flat policies use RLlib's "fc_glorot_uniform_init_lstm": input
-> Dense 64 tanh -> Dense 64 tanh -> LSTM 64 -> linear head, and a critic that
is a separate copy with its own LSTM. States are zero at episode start. The
buffer stores each transition's input LSTM states; training runs truncated
BPTT over sequences of at most ``seq_len`` consecutive transitions of one env,
cut at episode boundaries, padded and masked, starting from the stored states
(RLlib ``max_seq_len`` 20). :class:`worker.agents.ppo.learner.GroupedPPO` picks
these classes when ``PPOSettings.recurrent`` is set; its ``train`` is shared.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces
from torch import nn

from worker.agents.ppo.buffers import GroupedRolloutBuffer
from worker.agents.ppo.core import (
    BoolArray,
    FloatArray,
    GroupedLinear,
    IntArray,
    Minibatch,
    SequenceInfo,
    gaussian_entropy,
    gaussian_log_prob,
    grouped_affine,
    head_gains,
)
from worker.agents.ppo.policies import GroupedPolicyBase

N_STATES = 4
"""LSTM state tensors per transition: actor h, c and critic h, c."""


class GroupedLSTMStates(NamedTuple):
    """LSTM states of actor and critic, each (G, B, lstm_size)."""

    actor_h: th.Tensor
    actor_c: th.Tensor
    critic_h: th.Tensor
    critic_c: th.Tensor


def lstm_recurrence(
    xw: th.Tensor,
    weight_hh: th.Tensor,
    state: tuple[th.Tensor, th.Tensor],
    episode_starts: th.Tensor,
) -> tuple[th.Tensor, tuple[th.Tensor, th.Tensor]]:
    """Step G LSTM cells (gates i, f, g, o as torch) over time with batched matmuls.

    xw (G, L, S, 4H): input projections x W_ih + b; weight_hh (G, H, 4H);
    state (h, c) each (G, S, H); episode_starts (L, S) float: the state is
    zeroed before every step where it is 1. Returns outputs (G, L, S, H) and
    the final state.
    """
    resets = episode_starts.bool().any(dim=1).tolist()
    keep = (1.0 - episode_starts).unsqueeze(-1)  # (L, S, 1)
    h, c = state
    outputs = []
    for t in range(xw.shape[1]):
        if resets[t]:
            h, c = h * keep[t], c * keep[t]
        i, f, g, o = grouped_affine(h, weight_hh, xw[:, t]).chunk(4, dim=-1)  # (G, S, H) each
        c = th.sigmoid(f) * c + th.sigmoid(i) * th.tanh(g)
        h = th.sigmoid(o) * th.tanh(c)
        outputs.append(h)
    return th.stack(outputs, dim=1), (h, c)


class GroupedLSTM(nn.Module):
    """G independent LSTM cells: weight_ih (G, in, 4H), weight_hh (G, H, 4H), bias (G, 1, 4H).

    Keras initialisation (spec 8.2): Glorot-uniform input kernel, orthogonal
    recurrent kernel, zero bias except 1 on the forget gate.
    """

    def __init__(self, n_groups: int, in_features: int, hidden: int) -> None:
        super().__init__()
        self.hidden = hidden
        self.weight_ih = nn.Parameter(th.empty(n_groups, in_features, 4 * hidden))
        self.weight_hh = nn.Parameter(th.empty(n_groups, hidden, 4 * hidden))
        self.bias = nn.Parameter(th.zeros(n_groups, 1, 4 * hidden))

    def reset_parameters(self) -> None:
        """Keras defaults, per group."""
        with th.no_grad():
            for w_ih, w_hh in zip(self.weight_ih, self.weight_hh, strict=True):
                nn.init.xavier_uniform_(w_ih)
                nn.init.orthogonal_(w_hh)
            self.bias.zero_()
            self.bias[..., self.hidden : 2 * self.hidden] = 1.0

    def input_projection(self, x: th.Tensor) -> th.Tensor:
        """x (G, L, S, in) -> x W_ih + b, (G, L, S, 4H), for all steps at once."""
        g, steps, s, _ = x.shape
        xw = grouped_affine(x.reshape(g, steps * s, -1), self.weight_ih, self.bias)
        return xw.view(g, steps, s, -1)

    def forward(
        self, x: th.Tensor, state: tuple[th.Tensor, th.Tensor], episode_starts: th.Tensor
    ) -> tuple[th.Tensor, tuple[th.Tensor, th.Tensor]]:
        """x (G, L, S, in) -> outputs (G, L, S, H) and the final state (see lstm_recurrence)."""
        return lstm_recurrence(self.input_projection(x), self.weight_hh, state, episode_starts)


class GroupedRecurrentNet(nn.Module):
    """tanh Dense layers -> LSTM -> linear head, grouped; one actor or one critic."""

    def __init__(
        self, n_groups: int, in_features: int, hidden: tuple[int, ...], lstm: int, out: int
    ) -> None:
        super().__init__()
        sizes = (in_features, *hidden)
        self.body = nn.ModuleList(
            GroupedLinear(n_groups, a, b) for a, b in itertools.pairwise(sizes)
        )
        self.lstm = GroupedLSTM(n_groups, sizes[-1], lstm)
        self.head = GroupedLinear(n_groups, lstm, out)

    def reset_parameters(self, glorot: bool, head_gain: float) -> None:
        """Dense layers and head as the feed-forward net; the LSTM with Keras defaults."""
        for layer in self.body:
            assert isinstance(layer, GroupedLinear)
            layer.reset_parameters(glorot, 1.0 if glorot else math.sqrt(2.0))
        self.lstm.reset_parameters()
        self.head.reset_parameters(glorot, head_gain)

    def lstm_inputs(self, x: th.Tensor) -> th.Tensor:
        """Dense layers and the LSTM input projection: (G, L, S, in) -> (G, L, S, 4H)."""
        g, steps, s, _ = x.shape
        z = x.reshape(g, steps * s, -1)
        for layer in self.body:
            z = th.tanh(layer(z))
        return self.lstm.input_projection(z.view(g, steps, s, -1))

    def output(self, y: th.Tensor) -> th.Tensor:
        """The head on LSTM outputs: (G, L, S, H) -> (G, L, S, out)."""
        g, steps, s, _ = y.shape
        out: th.Tensor = self.head(y.reshape(g, steps * s, -1))
        return out.view(g, steps, s, -1)

    def forward(
        self, x: th.Tensor, state: tuple[th.Tensor, th.Tensor], episode_starts: th.Tensor
    ) -> tuple[th.Tensor, tuple[th.Tensor, th.Tensor]]:
        """x (G, L, S, in) -> outputs (G, L, S, out) and the final LSTM state."""
        xw = self.lstm_inputs(x)
        y, state = lstm_recurrence(xw, self.lstm.weight_hh, state, episode_starts)
        return self.output(y), state


class GroupedRecurrentActorCriticPolicy(GroupedPolicyBase):
    """G separate recurrent Gaussian actors and recurrent critics (own LSTMs).

    Acting is one step at a time with explicit states (:meth:`forward`);
    training evaluates padded sequences (:meth:`evaluate_group_major`).
    """

    def _build(self) -> None:
        s, g = self.settings, self.n_groups
        self.actor = GroupedRecurrentNet(g, self.obs_dim, s.hidden, s.lstm_size, self.actor_out)
        self.critic = GroupedRecurrentNet(g, self.obs_dim, s.hidden, s.lstm_size, 1)

    def reset_parameters(self) -> None:
        """Heads and Dense layers as ``settings.glorot_init`` says; LSTMs Keras; log-std 0."""
        actor_gain, critic_gain = head_gains(self.settings)
        self.actor.reset_parameters(self.settings.glorot_init, actor_gain)
        self.critic.reset_parameters(self.settings.glorot_init, critic_gain)
        self._reset_log_std()

    def initial_state(self, batch: int) -> GroupedLSTMStates:
        """Zero states for ``batch`` environments, each (G, batch, lstm_size)."""
        shape = (self.n_groups, batch, self.settings.lstm_size)
        return GroupedLSTMStates(*(th.zeros(shape, device=self.device) for _ in range(N_STATES)))

    def _unroll(
        self, x: th.Tensor, states: GroupedLSTMStates, episode_starts: th.Tensor
    ) -> tuple[th.Tensor, th.Tensor, GroupedLSTMStates]:
        """Actor head outputs (G, L, S, out), values (G, L, S), final states; x (G, L, S, in).

        Actor and critic LSTMs have the same shapes, so they are stepped
        together as 2G groups (one time loop); their parameters stay separate.
        """
        g = self.n_groups
        xw = th.cat([self.actor.lstm_inputs(x), self.critic.lstm_inputs(x)])  # (2G, L, S, 4H)
        weight_hh = th.cat([self.actor.lstm.weight_hh, self.critic.lstm.weight_hh])
        h0 = th.cat([states.actor_h, states.critic_h])
        c0 = th.cat([states.actor_c, states.critic_c])
        y, (h, c) = lstm_recurrence(xw, weight_hh, (h0, c0), episode_starts)
        y_actor, y_critic = th.split(y, g)
        (actor_h, critic_h), (actor_c, critic_c) = th.split(h, g), th.split(c, g)
        values = self.critic.output(y_critic).squeeze(-1)
        return (
            self.actor.output(y_actor),
            values,
            GroupedLSTMStates(actor_h, actor_c, critic_h, critic_c),
        )

    def evaluate_group_major(
        self, obs: th.Tensor, sequences: SequenceInfo | None = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Mean, log-std (G, L*S, A) and values (G, L*S) for sequences (G, L*S, obs_dim)."""
        if sequences is None:
            raise ValueError("the recurrent policy needs the sequence layout")
        steps, s = sequences.episode_starts.shape
        g = self.n_groups
        x = obs.reshape(g, steps, s, -1)
        states = GroupedLSTMStates(*sequences.initial_states)
        out, values, _ = self._unroll(x, states, sequences.episode_starts)
        mean, log_std = self._split_head(out.reshape(g, steps * s, -1))
        return mean, log_std, values.reshape(g, steps * s)

    def act_group_major(
        self, obs: th.Tensor, states: Any = None
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, Any]:
        assert isinstance(states, GroupedLSTMStates), "the recurrent policy needs states"
        no_starts = th.zeros(1, obs.shape[1], device=obs.device)
        out, values, next_states = self._unroll(obs.unsqueeze(1), states, no_starts)
        mean, log_std = self._split_head(out[:, 0])
        return mean, log_std, values[:, 0], next_states

    def _step(
        self, obs: th.Tensor, states: GroupedLSTMStates, episode_starts: th.Tensor
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, GroupedLSTMStates]:
        """One time step: mean, log-std (G, B, A), values (G, B) and the next states."""
        x = obs.transpose(0, 1).unsqueeze(1)  # (G, 1, B, obs_dim)
        starts = episode_starts.to(x.dtype).view(1, -1)
        out, values, next_states = self._unroll(x, states, starts)
        mean, log_std = self._split_head(out[:, 0])
        return mean, log_std, values[:, 0], next_states

    def forward(
        self,
        obs: th.Tensor,
        lstm_states: GroupedLSTMStates,
        episode_starts: th.Tensor,
        deterministic: bool = False,
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor, GroupedLSTMStates]:
        """Actions (B, G, A) unclipped, values (B, G), log-prob (B, G) and the next states.

        obs (B, G, obs_dim); episode_starts (B,): states are zeroed where 1.
        """
        mean, log_std, values, states = self._step(obs, lstm_states, episode_starts)
        actions = mean if deterministic else mean + th.exp(log_std) * th.randn_like(mean)
        log_prob = gaussian_log_prob(actions, mean, log_std)
        return actions.transpose(0, 1), values.T, log_prob.T, states

    def evaluate_actions(
        self,
        obs: th.Tensor,
        actions: th.Tensor,
        lstm_states: GroupedLSTMStates,
        episode_starts: th.Tensor,
    ) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """Values, log-prob and entropy (B, G) of one step's ``actions`` (B, G, A)."""
        mean, log_std, values, _ = self._step(obs, lstm_states, episode_starts)
        log_prob = gaussian_log_prob(actions.transpose(0, 1), mean, log_std)
        return values.T, log_prob.T, gaussian_entropy(log_std).T

    def predict_values(
        self, obs: th.Tensor, lstm_states: GroupedLSTMStates, episode_starts: th.Tensor
    ) -> th.Tensor:
        """Values (B, G) of one step."""
        return self._step(obs, lstm_states, episode_starts)[2].T

    def _predict(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:  # type: ignore[override]
        raise NotImplementedError("the recurrent policy acts through forward() or predict()")

    def predict(  # type: ignore[override]
        self,
        observation: npt.NDArray[Any],
        state: tuple[npt.NDArray[Any], ...] | None = None,
        episode_start: npt.NDArray[Any] | None = None,
        deterministic: bool = False,
    ) -> tuple[npt.NDArray[Any], tuple[npt.NDArray[Any], ...]]:
        """SB3-style numpy acting: actions clipped to [-1, 1] and the next states.

        observation (B, G, obs_dim); state: 4 arrays (G, B, H) or None (zeros).
        """
        self.set_training_mode(False)
        obs = th.as_tensor(observation, dtype=th.float32, device=self.device)
        b = obs.shape[0]
        states = (
            self.initial_state(b)
            if state is None
            else GroupedLSTMStates(*(th.as_tensor(x, device=self.device) for x in state))
        )
        starts = th.zeros(b) if episode_start is None else th.as_tensor(episode_start)
        with th.no_grad():
            actions, _, _, new_states = self(obs, states, starts.to(self.device), deterministic)
        clipped = np.clip(actions.cpu().numpy(), -1.0, 1.0)
        return clipped, tuple(x.cpu().numpy() for x in new_states)


class _SequenceTable(NamedTuple):
    """The buffer's closed transitions cut into sequences (flat indices are env-major)."""

    first: IntArray  # (n_seq,) flat index of each sequence's first transition
    lengths: IntArray  # (n_seq,)
    states: th.Tensor  # (n_seq, 4, G, H): stored input states of the first transitions
    episode_starts: th.Tensor  # (N,) float, per flat transition


class GroupedRecurrentRolloutBuffer(GroupedRolloutBuffer):
    """:class:`GroupedRolloutBuffer` that also stores each transition's input LSTM states.

    The learner's minibatches are whole sequences: at most ``seq_len``
    consecutive closed transitions of one env, cut at episode starts,
    shuffled and grouped until a minibatch holds >= ``batch_size`` steps
    (RLlib's ``sgd_minibatch_size`` counts time steps).
    """

    def __init__(
        self,
        buffer_size: int,
        observation_space: spaces.Box,
        action_space: spaces.Box,
        device: th.device | str = "cpu",
        gamma: float = 0.99,
        gae_lambda: float = 0.95,
        n_envs: int = 1,
        lstm_size: int = 64,
        seq_len: int = 20,
    ) -> None:
        super().__init__(
            buffer_size, observation_space, action_space, device, gamma, gae_lambda, n_envs
        )
        self.seq_len = seq_len
        self.lstm_states = np.zeros(
            (buffer_size, n_envs, N_STATES, self.n_groups, lstm_size), dtype=np.float32
        )
        self._table: _SequenceTable | None = None

    def add(
        self,
        env_ids: IntArray,
        obs: FloatArray,
        actions: FloatArray,
        values: FloatArray,
        log_probs: FloatArray,
        episode_start: BoolArray,
        lstm_states: GroupedLSTMStates | None = None,
    ) -> None:
        """As the base class, plus the LSTM states the policy received with ``obs``.

        ``lstm_states`` are the states *before* this step, each (G, k, H).
        """
        if lstm_states is None:
            raise ValueError("the recurrent buffer needs the input LSTM states")
        env_ids = np.asarray(env_ids, dtype=np.int64)
        t = self.opened[env_ids].copy()
        super().add(env_ids, obs, actions, values, log_probs, episode_start)
        stacked = th.stack([x.detach() for x in lstm_states]).cpu().numpy()  # (4, G, k, H)
        self.lstm_states[t, env_ids] = stacked.transpose(2, 0, 1, 3)
        self._table = None

    def reset(self, carry_pending: bool = True) -> None:
        super().reset(carry_pending)
        self._table = None

    def _opened_arrays(self) -> list[npt.NDArray[Any]]:
        return [*super()._opened_arrays(), self.lstm_states]

    def set_outcome(self, env_ids: IntArray, rewards: FloatArray, dones: BoolArray) -> None:
        super().set_outcome(env_ids, rewards, dones)
        self._table = None

    def load(self, arrays: dict[str, npt.NDArray[Any]], opened: IntArray,
             pending: BoolArray) -> None:
        """As the base class, plus ``lstm_states`` (capacity, n_envs, 4, G, H)."""
        super().load(arrays, opened, pending)
        self._table = None

    def _loaded_names(self) -> list[str]:
        return [*super()._loaded_names(), "lstm_states"]

    def sequence_table(self) -> _SequenceTable:
        """Cut every env's closed transitions into sequences (cached until the next change)."""
        if self._table is None:
            t, e = self.valid_indices()
            n = t.size
            starts = self.episode_starts[t, e]
            boundary = (t == 0) | starts  # a new env or a new episode
            run_first = np.flatnonzero(boundary)
            position = np.arange(n) - run_first[np.cumsum(boundary) - 1]
            first = np.flatnonzero(position % self.seq_len == 0)
            lengths = np.diff(np.append(first, n))
            states = self.lstm_states[t[first], e[first]]
            self._table = _SequenceTable(
                first=first,
                lengths=lengths,
                states=self.to_torch(states),
                episode_starts=self.to_torch(starts.astype(np.float32)),
            )
        return self._table

    def _minibatch(self, sequences: IntArray) -> Minibatch:
        """Sequences -> time-major padded rows (L * S), initial states and masks."""
        table = self.sequence_table()
        lengths = table.lengths[sequences]
        offsets = np.arange(int(lengths.max()))[:, None]  # (L, 1)
        valid = offsets < lengths[None, :]  # (L, S)
        rows = np.where(valid, table.first[sequences][None, :] + offsets, 0)
        indices = th.from_numpy(rows.reshape(-1))
        on_device = indices.to(self.device)
        mask = self.to_torch(valid.reshape(-1).astype(np.float32))
        chosen = th.from_numpy(sequences).to(self.device)
        initial = table.states[chosen].permute(1, 2, 0, 3)  # (4, G, S, H)
        starts = table.episode_starts[on_device].view(valid.shape) * mask.view(valid.shape)
        return Minibatch(indices, SequenceInfo(tuple(initial.unbind(0)), starts, mask))

    def minibatch_plan(
        self, batch_size: int, generator: np.random.Generator
    ) -> Iterator[Minibatch]:
        """One epoch: shuffled sequences, each minibatch closed once it has >= batch_size steps."""
        table = self.sequence_table()
        order = generator.permutation(table.first.size)
        lengths = table.lengths[order]
        group = (np.cumsum(lengths) - lengths) // batch_size
        for sequences in np.split(order, np.flatnonzero(np.diff(group)) + 1):
            yield self._minibatch(sequences)

    def full_plan(self) -> Minibatch:
        """Every sequence, in order, as one minibatch."""
        return self._minibatch(np.arange(self.sequence_table().first.size))
