"""What every part of the grouped learner shares: array types, constants, the normaliser,
the Gaussian and advantage math, the grouped networks and the minibatch layout."""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from typing import Any, NamedTuple

import numpy as np
import numpy.typing as npt
import torch as th
from torch import nn

from worker.agents.ppo.settings import PPOSettings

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


def clip_grad_per_group(params: list[nn.Parameter], groups: int, max_norm: float) -> th.Tensor:
    """Scale each group's gradients to a global norm <= ``max_norm``; the pre-clip norms (G,).

    Every parameter's leading axis is the group axis, so a group's norm is over its slices.
    """
    grads = [p.grad for p in params if p.grad is not None]
    norms: th.Tensor = th.linalg.vector_norm(
        th.cat([x.reshape(groups, -1) for x in grads], 1), dim=1
    )
    coef = (max_norm / (norms + CLIP_EPS)).clamp(max=1.0)
    th._foreach_mul_(grads, [coef.view(groups, *([1] * (x.dim() - 1))) for x in grads])
    return norms


def adam_step(optimizer: th.optim.Optimizer) -> None:
    """``optimizer.step()`` of a fused single-group Adam, without its per-call Python.

    The same two kernels its step runs (step counters + 1, then ``_fused_adam_``), called
    on the state it keeps, so the result is bit-identical; about 0.25 ms less per minibatch,
    8 % of a Dec update. Falls back to ``step()`` until every parameter has a gradient and
    a state (the first step creates it), and for any setting the fast path does not cover.
    """
    group = optimizer.param_groups[0]
    params = group["params"]
    state = optimizer.state
    if (len(optimizer.param_groups) != 1 or not group["fused"] or group["amsgrad"]
            or group["maximize"] or group["decoupled_weight_decay"]
            or any(p.grad is None or p not in state for p in params)):
        optimizer.step()
        return
    states = [state[p] for p in params]
    steps = [s["step"] for s in states]
    beta1, beta2 = group["betas"]
    th._foreach_add_(steps, 1)
    th._fused_adam_(
        params, [p.grad for p in params], [s["exp_avg"] for s in states],
        [s["exp_avg_sq"] for s in states], [], steps, amsgrad=False, lr=group["lr"],
        beta1=beta1, beta2=beta2, weight_decay=group["weight_decay"], eps=group["eps"],
        maximize=False, grad_scale=None, found_inf=None)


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
            assert isinstance(layer, GroupedLinear)
            x = th.tanh(grouped_affine(x, layer.weight, layer.bias))
        return x

    def forward(self, x: th.Tensor) -> th.Tensor:
        """(G, B, in) -> (G, B, out)."""
        # The layers' tensors straight into the kernels: nn.Module calls would cost more
        # than the arithmetic at these sizes (~10 us each).
        head = self.head
        return grouped_affine(self.features(x), head.weight, head.bias)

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
