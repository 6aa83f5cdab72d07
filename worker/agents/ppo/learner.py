"""GroupedPPO: SB3 PPO for one level of G independent controllers, fed by a collector."""

from __future__ import annotations

from dataclasses import asdict
from typing import Any, ClassVar

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.utils import FloatSchedule, update_learning_rate

from worker.agents.ppo.buffers import GroupedRolloutBuffer, GroupedRolloutSamples
from worker.agents.ppo.core import (
    LOG_2PI,
    STAT_NAMES,
    BoolArray,
    GroupedRunningMeanStd,
    IntArray,
    adam_step,
    adapt_kl_coeff,
    clip_grad_per_group,
    explained_variance_per_group,
    standardize_per_group,
)
from worker.agents.ppo.loss import PackedSamples, loss_inputs, ppo_terms
from worker.agents.ppo.policies import GroupedActorCriticPolicy, GroupedPolicyBase
from worker.agents.ppo.recurrent import (
    GroupedRecurrentActorCriticPolicy,
    GroupedRecurrentRolloutBuffer,
)
from worker.agents.ppo.settings import DEFAULT_LR, PPOSettings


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
        policy_class: type[BasePolicy] = (
            GroupedRecurrentActorCriticPolicy if settings.recurrent else GroupedActorCriticPolicy
        )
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
        self._setup_model()

    def _update_learning_rate(self, optimizers: list[th.optim.Optimizer] | th.optim.Optimizer
                              ) -> None:
        """The schedule's rate into the optimiser (SB3's version also logs; nothing reads it)."""
        lr = self.lr_schedule(self._current_progress_remaining)
        for opt in optimizers if isinstance(optimizers, list) else [optimizers]:
            update_learning_rate(opt, lr)

    def _setup_model(self) -> None:
        self._setup_lr_schedule()
        self.set_random_seed(self.seed)
        common = (self.n_steps, self.observation_space, self.action_space, self.device)
        if self.settings.recurrent:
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
                norms = clip_grad_per_group(params, self.n_groups, self.max_grad_norm)
                adam_step(self.policy.optimizer)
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
        """Reduce minibatch statistics, adapt the KL coefficients and return them."""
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
