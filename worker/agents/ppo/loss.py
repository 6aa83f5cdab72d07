"""The PPO loss of a grouped level: precomputed per-transition constants and fused terms."""

from __future__ import annotations

import math
from typing import NamedTuple

import torch as th

from worker.agents.ppo.core import LOG_2PI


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
