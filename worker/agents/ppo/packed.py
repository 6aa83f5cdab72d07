"""One PPO update for the same level of R runs at once (a pack), equal to R separate updates.

The R learners' parameters and Adam moments are stacked along the group axis into one
policy of R x G groups, trained with batched matmuls, and copied back. Everything that makes
a run a run stays per run: each run's minibatch permutation comes from its own generator,
advantages are standardised per group (so per run), gradient clipping is per group, the KL
coefficient is per group and Adam is elementwise. The loss is a sum over groups, so each
group's gradient is exactly its own.

Used where the R updates are shape-identical: feed-forward levels, every group trainable,
the same number of closed transitions and Adam steps in every run. Otherwise the pack falls
back to R sequential updates (:func:`can_stack`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces

from worker.agents.ppo.core import adam_step, clip_grad_per_group
from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.loss import LossInputs, ppo_terms
from worker.agents.ppo.policies import GroupedActorCriticPolicy

Stats = dict[str, npt.NDArray[np.float64]]


def _adam_step(learner: GroupedPPO) -> float | None:
    state = learner.policy.optimizer.state
    steps = {float(s["step"]) for s in state.values() if "step" in s}
    if len(steps) > 1:
        return None
    return steps.pop() if steps else 0.0


def can_stack(learners: Sequence[GroupedPPO]) -> bool:
    """Whether :func:`train_stacked` applies (else train them one by one)."""
    if len(learners) < 2:
        return False
    first = learners[0]
    if first.settings.recurrent or not all(lr.settings == first.settings for lr in learners):
        return False
    if not all(lr.trainable.all() for lr in learners):
        return False
    sizes = {lr.rollout_buffer.size() for lr in learners}
    steps = {_adam_step(lr) for lr in learners}
    return len(sizes) == 1 and sizes != {0} and len(steps) == 1 and None not in steps


class StackedTrainer:
    """Trains the same level of R runs together; keeps one stacked policy between updates."""

    def __init__(self, learners: Sequence[GroupedPPO]) -> None:
        self.learners = list(learners)
        ref = self.learners[0].policy
        self.g = ref.n_groups
        n = len(self.learners) * self.g
        self.device = ref.device
        with th.random.fork_rng(devices=[]):  # initialisation is overwritten by load
            self.policy = GroupedActorCriticPolicy(
                spaces.Box(-np.inf, np.inf, (n, ref.obs_dim), np.float32),
                spaces.Box(-1.0, 1.0, (n, ref.act_dim), np.float32),
                lambda _: float(self.learners[0].learning_rate),  # type: ignore[arg-type]
                settings=ref.settings,
            ).to(self.device)

    def _load(self) -> None:
        """Parameters and Adam moments of every run into the stacked policy."""
        own = [dict(lr.policy.named_parameters()) for lr in self.learners]
        opt = self.policy.optimizer
        with th.no_grad():
            for name, p in self.policy.named_parameters():
                p.copy_(th.cat([params[name] for params in own]))
                states = [lr.policy.optimizer.state.get(params[name], {})
                          for lr, params in zip(self.learners, own, strict=True)]
                if all(states):
                    opt.state[p] = {
                        "step": states[0]["step"].clone(),
                        "exp_avg": th.cat([s["exp_avg"] for s in states]),
                        "exp_avg_sq": th.cat([s["exp_avg_sq"] for s in states]),
                    }
                else:
                    opt.state.pop(p, None)
        lr0 = self.learners[0].policy.optimizer.param_groups[0]["lr"]
        for group in opt.param_groups:
            group["lr"] = lr0

    def _store(self) -> None:
        """Parameters and Adam moments back into every run's own policy and optimiser."""
        g = self.g
        stacked = dict(self.policy.named_parameters())
        opt = self.policy.optimizer
        with th.no_grad():
            for r, lr in enumerate(self.learners):
                rows = slice(r * g, (r + 1) * g)
                for name, p in lr.policy.named_parameters():
                    src = stacked[name]
                    p.copy_(src[rows])
                    s = opt.state[src]
                    lr.policy.optimizer.state[p] = {
                        "step": s["step"].clone(),
                        "exp_avg": s["exp_avg"][rows].clone(),
                        "exp_avg_sq": s["exp_avg_sq"][rows].clone(),
                    }

    def train(self) -> list[Stats]:
        """One PPO update of every run (as :meth:`GroupedPPO.train`, each run's statistics)."""
        runs, g = self.learners, self.g
        first = runs[0]
        for lr in runs:
            lr.policy.set_training_mode(True)
            lr._update_learning_rate(lr.policy.optimizer)
        clip_range = float(first.clip_range(first._current_progress_remaining))  # type: ignore[operator]
        batches = [lr.rollout_buffer.training_batch() for lr in runs]
        packed = [lr._training_data(b) for lr, b in zip(runs, batches, strict=True)]
        data = th.cat([p.data for p in packed])  # (R G, N, F)
        template = packed[0]
        kl_used = [lr.kl_coeff.copy() for lr in runs]
        s = first.settings
        weights = th.tensor([[1.0], [0.0], [s.vf_coef], [-s.ent_coef]]).repeat(1, g * len(runs))
        weights[1] = th.as_tensor(np.concatenate(kl_used), dtype=th.float32)
        weights = weights.to(self.device)
        self._load()
        params = list(self.policy.parameters())
        per_epoch: list[list[th.Tensor]] = []
        for _ in range(first.n_epochs):
            plans = [list(lr.rollout_buffer.minibatch_plan(lr.batch_size, lr.minibatch_rng))
                     for lr in runs]
            epoch_stats = []
            for mbs in zip(*plans, strict=True):
                idx = th.stack([mb.indices for mb in mbs]).to(self.device
                                                              ).repeat_interleave(g, 0)  # (R G, B)
                rows = data.gather(1, idx[:, :, None].expand(-1, -1, data.shape[-1]))
                x = _split(template, rows)
                mean, log_std, values = self.policy.evaluate_group_major(x.observations)
                terms, clip_fraction = ppo_terms(x, mean, log_std, values, clip_range)
                for p in params:
                    p.grad = None
                th.autograd.backward((terms * weights).sum())
                norms = clip_grad_per_group(params, g * len(runs), first.max_grad_norm)
                adam_step(self.policy.optimizer)
                epoch_stats.append(th.cat([terms.detach(), clip_fraction[None], norms[None]]))
            per_epoch.append(epoch_stats)
        self._store()
        out = []
        for r, (lr, b) in enumerate(zip(runs, batches, strict=True)):
            cols = slice(r * g, (r + 1) * g)
            mine = [[st[:, cols] for st in epoch] for epoch in per_epoch]
            lr._n_updates += first.n_epochs
            out.append(lr._finish_train(mine, kl_used[r], b.old_values, b.returns))
        return out


def _split(template: object, rows: th.Tensor) -> LossInputs:
    """Rows (G', B, F) of packed samples as :class:`LossInputs` (the layout of ``template``)."""
    shapes, widths = template._shapes, template._widths  # type: ignore[attr-defined]
    gg, b = rows.shape[:2]
    parts = th.split(rows, widths, dim=-1)
    return LossInputs(*(p.reshape(gg, b, *shape) for p, shape in zip(parts, shapes, strict=True)))
