"""The feed-forward grouped actor-critic policy and the base both policies share."""

from __future__ import annotations

from abc import abstractmethod
from typing import Any

import torch as th
from gymnasium import spaces
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import Schedule
from torch import nn

from worker.agents.ppo.core import (
    GroupedMLP,
    SequenceInfo,
    gaussian_entropy,
    gaussian_log_prob,
    head_gains,
)
from worker.agents.ppo.settings import PPOSettings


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
        # forward() itself: no hooks are used, and Module calls cost ~10 us each
        mean, log_std = self._split_head(self.actor.forward(obs))
        values = self.critic.forward(obs)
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
