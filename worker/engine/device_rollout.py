"""The training rollout of a pack batched over its runs, as tensors on the policy's device.

:class:`DevicePackRollout` does what :class:`worker.engine.rollout.PackRollout` does for training
(``rollout: device`` in the run config), with every per-step operation one tensor operation
over all runs and envs of the pack: the runs' observation normalisers stacked (R, G, in),
their rollout buffers (R, T + 1, E, G, ...), per-env episode bookkeeping, high-level decision
masks (tau windows, starts, maze subgoals, a decision pending across the batch cut), reward
routing per level, the timeout bootstrap and the restarts. There is no Python loop over runs
or envs per step; per step the host reads one flag, whether an env timed out (only with
bootstrapped timeouts, right after the Warp backend's ``step_tensors`` has read its own
flags), and nothing else until the end of :meth:`~DevicePackRollout.collect`, which hands each
run's learner its own closed transitions (``GroupedRolloutBuffer.use_batch``), writes its
normaliser statistics back and files its finished episodes in its tracker, so the update,
checkpoints and metrics are the host loop's.

A run never depends on its pack-mates. Its action noise comes from its own generator
(``RunRollout.noise``, a CPU generator as in the host loop, so it is the same on every
device): ``noise="batch"`` (training) draws the whole collect's noise at its start, one
call per level and run, low level first; ``noise="step"`` draws exactly as the host loop
does (per step, the high level's decisions then the low level, each run in turn), which
needs the decision masks on the host every step: it exists to check that the two loops
compute the same thing (tests/worker/engine/test_device_rollout.py).

Recurrent levels (Task 3's flat and high levels) keep every env's LSTM states stacked
(4, R, G, E, H), zeroed where an episode starts, and store each transition's input states;
their learners' buffers cut sequences from numpy arrays, so a recurrent level's batch is
copied to the host once at the end of the collect (``GroupedRolloutBuffer.load``) and its
GAE is computed there. No deployments (evaluation and the live feed act through the host
loop).

Why one module: the batched loop mirrors :mod:`worker.engine.rollout` step by step, and
keeping the mirror in one file keeps the two comparable line by line.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Final, Literal

import numpy as np
import torch as th

from worker.agents.agent import LATENT_WIDTH, LevelRuntime
from worker.agents.ppo.buffers import GroupedRolloutSamples
from worker.agents.ppo.core import STD_EPS, gaussian_log_prob
from worker.agents.ppo.recurrent import GroupedLSTMStates
from worker.engine.rollout import PackRollout, RunRollout, StackedLevel
from worker.sim import rewards as R
from worker.sim.backends import EnvBatch

Noise = Literal["batch", "step"]

ACC: Final = ("return_low", "return_high", "length", "power",
              *[f"reward/{n}" for n in R.TERM_NAMES])
"""What is summed over a running episode, per env (the host tracker's record less success)."""


def _assembly(lv: LevelRuntime, width: int) -> tuple[th.Tensor, th.Tensor]:
    """Where each output column comes from in a level's flattened actions (G * A): the
    index (clamped) and whether a controller writes it (else it stays 0)."""
    src = np.zeros(width, dtype=np.int64)
    used = np.zeros(width, dtype=bool)
    a = lv.spec.act_dim
    for g, ctrl in enumerate(lv.spec.controllers):
        cols = np.arange(width)[ctrl.out]
        src[cols] = g * a + np.arange(cols.size)
        used[cols] = True
    return th.from_numpy(src), th.from_numpy(used)


@dataclass
class _Level:
    """One level of the pack on the device: normalisers, buffers and index plumbing."""

    name: str
    stacked: StackedLevel
    gather: th.Tensor
    """(G, k) indices into [obs, latent]."""
    weights: th.Tensor
    """(G, n_terms) reward routing."""
    src: th.Tensor
    used: th.Tensor
    gamma: float
    gae_lambda: float
    trainable: bool
    """Whether any group of the runs' learners trains (the same in every run of a pack)."""
    cap: int

    def __post_init__(self) -> None:
        self.g = self.stacked.g
        lv = self.stacked.levels[0]
        self.k = int(lv.spec.obs_dim)
        self.a = int(lv.spec.act_dim)
        self.device = self.stacked.device
        self.recurrent = self.stacked.recurrent
        self.h = int(lv.learner.settings.lstm_size) if self.recurrent else 0
        self.upd = th.zeros(0, dtype=th.bool)
        """Per run: whether its normaliser learns in this batch (set by the collect)."""

    # ------------------------------------------------------------ normalisers
    def load_rms(self) -> None:
        """The runs' normaliser statistics onto the device (R, G, k)."""
        rms = [lv.learner.obs_rms for lv in self.stacked.levels]
        dev = self.device
        self.mean = th.from_numpy(np.stack([r.mean for r in rms])).to(dev)
        self.var = th.from_numpy(np.stack([r.var for r in rms])).to(dev)
        self.count = th.tensor([r.count for r in rms], dtype=th.float64, device=dev)

    def save_rms(self) -> None:
        """Write the statistics back into each run's normaliser (one read)."""
        mean, var, count = (x.cpu().numpy() for x in (self.mean, self.var, self.count))
        for r, lv in enumerate(self.stacked.levels):
            lv.learner.obs_rms.mean = mean[r].copy()
            lv.learner.obs_rms.var = var[r].copy()
            lv.learner.obs_rms.count = float(count[r])

    def update_rms(self, x: th.Tensor, runs: th.Tensor, mask: th.Tensor | None) -> None:
        """Chan's merge (as ``GroupedRunningMeanStd.update``) of each run's rows of ``x``
        (R, E, G, k) where ``mask`` (R, E), for runs ``runs`` (R,) only."""
        if mask is None:
            n = th.full_like(self.count, float(x.shape[1]))
            bm = x.sum(1) / n[:, None, None]
            d = x - bm[:, None]
        else:
            m = mask.to(x.dtype)[:, :, None, None]
            n = m.sum((1, 2, 3))
            safe = n.clamp(min=1.0)[:, None, None]
            bm = (x * m).sum(1) / safe
            d = (x - bm[:, None]) * m
        bv = (d * d).sum(1) / n.clamp(min=1.0)[:, None, None]
        total = self.count + n
        c = (self.count * n / total.clamp(min=1e-300))[:, None, None]
        delta = bm - self.mean
        m2 = self.var * self.count[:, None, None] + bv * n[:, None, None] + delta * delta * c
        tot = total[:, None, None]
        go = runs & (n > 0)
        g3 = go[:, None, None]
        self.mean = th.where(g3, self.mean + delta * (n[:, None, None] / tot), self.mean)
        self.var = th.where(g3, m2 / tot, self.var)
        self.count = th.where(go, total, self.count)

    def normalize(self, x: th.Tensor) -> th.Tensor:
        return ((x - self.mean[:, None]) / (th.sqrt(self.var[:, None]) + STD_EPS)).float()

    # ------------------------------------------------------------ buffers
    def alloc(self, r: int, e: int) -> None:
        dev, cap, g = self.device, self.cap, self.g
        self.obs = th.zeros((r, cap, e, g, self.k), dtype=th.float32, device=dev)
        self.actions = th.zeros((r, cap, e, g, self.a), dtype=th.float32, device=dev)
        self.values = th.zeros((r, cap, e, g), dtype=th.float32, device=dev)
        self.log_probs = th.zeros((r, cap, e, g), dtype=th.float32, device=dev)
        self.rewards = th.zeros((r, cap, e, g), dtype=th.float32, device=dev)
        self.advantages = th.zeros((r, cap, e, g), dtype=th.float32, device=dev)
        self.starts = th.zeros((r, cap, e), dtype=th.bool, device=dev)
        self.dones = th.zeros((r, cap, e), dtype=th.bool, device=dev)
        self.opened = th.zeros((r, e), dtype=th.int64, device=dev)
        self.pending = th.zeros((r, e), dtype=th.bool, device=dev)
        self.overflow = th.zeros((), dtype=th.bool, device=dev)
        n_states = 4 if self.recurrent else 0
        self.lstm = th.zeros((r, cap, e, n_states, g, self.h), dtype=th.float32, device=dev)
        """Each transition's input LSTM states (recurrent levels)."""
        self.state = th.zeros((n_states, r, g, e, self.h), dtype=th.float32, device=dev)
        """The LSTM states of every env now (actor h, c, critic h, c)."""
        self._ri = th.arange(r, device=dev)[:, None]
        self._ei = th.arange(e, device=dev)[None, :]

    def keep(self, rows: th.Tensor) -> None:
        """Only the runs ``rows`` (positions) stay."""
        for name in ("obs", "actions", "values", "log_probs", "rewards", "advantages",
                     "starts", "dones", "opened", "pending", "lstm"):
            setattr(self, name, getattr(self, name)[rows])
        self.state = self.state[:, rows]
        self._ri = th.arange(rows.numel(), device=self.device)[:, None]

    def _opened(self) -> list[th.Tensor]:
        arrays = [self.obs, self.actions, self.values, self.log_probs, self.starts]
        return [*arrays, self.lstm] if self.recurrent else arrays

    def states(self, starts: th.Tensor | None) -> th.Tensor:
        """The LSTM states (4, R, G, E, H), zeroed where ``starts`` (R, E)."""
        if starts is None or not self.recurrent:
            return self.state
        return self.state * (~starts).float()[None, :, None, :, None]

    @staticmethod
    def grouped(states: th.Tensor) -> GroupedLSTMStates | None:
        """(4, R, G, E, H) as the stacked policy's (R G, E, H) states (None: feed-forward)."""
        if states.shape[0] == 0:
            return None
        n, r, g, e, h = states.shape
        return GroupedLSTMStates(*states.reshape(n, r * g, e, h).unbind(0))

    def carry_pending(self) -> None:
        """A new batch: each env's pending transition moves to slot 0 (the host buffer's
        ``reset(carry_pending=True)``)."""
        t = (self.opened - 1).clamp(min=0)
        p = self.pending
        for arr in self._opened():
            last = arr[self._ri, t, self._ei]
            arr[:, 0] = th.where(p.view(*p.shape, *([1] * (last.dim() - 2))), last, arr[:, 0])
        self.opened = p.long()

    def add(self, mask: th.Tensor | None, obs: th.Tensor, actions: th.Tensor,
            values: th.Tensor, logp: th.Tensor, starts: th.Tensor, lstm: th.Tensor) -> None:
        """Open a pending transition where ``mask`` (R, E) (None: everywhere); obs (R, E,
        G, k), actions (R, E, G, A), values and logp (R, E, G), starts (R, E), lstm the
        input states (R, E, 4, G, H) (4 is 0 for a feed-forward level)."""
        t = self.opened
        full = t >= self.cap
        tc = t.clamp(max=self.cap - 1)
        idx = (self._ri, tc, self._ei)
        new = [obs, actions, values, logp, starts, lstm][:len(self._opened())]
        if mask is None:
            self.overflow |= (full | self.pending).any()
            for arr, v in zip(self._opened(), new, strict=True):
                arr[idx] = v
            self.opened = t + 1
            self.pending = th.ones_like(self.pending)
            return
        self.overflow |= ((full | self.pending) & mask).any()
        for arr, v in zip(self._opened(), new, strict=True):
            m = mask.view(*mask.shape, *([1] * (v.dim() - 2)))
            arr[idx] = th.where(m, v, arr[idx])
        self.opened = t + mask.long()
        self.pending = self.pending | mask

    def set_outcome(self, mask: th.Tensor | None, rewards: th.Tensor, dones: th.Tensor
                    ) -> None:
        """Close the pending transition where ``mask`` (R, E) (None: everywhere; all must be
        pending); rewards (R, E, G) float64, dones (R, E)."""
        t = (self.opened - 1).clamp(min=0)
        idx = (self._ri, t, self._ei)
        r32 = rewards.float()
        if mask is None:
            self.overflow |= (~self.pending).any()
            self.rewards[idx] = r32
            self.dones[idx] = dones
            self.pending = th.zeros_like(self.pending)
            return
        self.overflow |= (mask & ~self.pending).any()
        self.rewards[idx] = th.where(mask[:, :, None], r32, self.rewards[idx])
        self.dones[idx] = th.where(mask, dones, self.dones[idx])
        self.pending = self.pending & ~mask

    def gae(self, last_v: th.Tensor, last_d: th.Tensor) -> th.Tensor:
        """Advantages (R, cap, E, G) per env over its closed transitions, exactly as
        ``GroupedRolloutBuffer.compute_returns_and_advantage`` for every run at once;
        ``last_v`` (R, E, G) float32, ``last_d`` (R, E)."""
        n = self.opened - self.pending.long()
        gl = self.gamma * self.gae_lambda
        last_gae = th.zeros_like(last_v)
        adv = self.advantages
        adv.zero_()
        for t in range(self.cap - 1, -1, -1):
            is_last = n - 1 == t
            if t + 1 < self.cap:
                next_values = th.where(is_last[..., None], last_v, self.values[:, t + 1])
                cut = self.dones[:, t] | th.where(is_last, last_d, self.starts[:, t + 1])
            else:
                next_values, cut = last_v, self.dones[:, t] | last_d
            non_terminal = (~cut).float()[..., None]
            delta = self.rewards[:, t] + self.gamma * non_terminal * next_values \
                - self.values[:, t]
            last_gae = delta + gl * non_terminal * last_gae
            last_gae = last_gae * (t < n)[..., None]
            adv[:, t] = last_gae
        return n


class DevicePackRollout(PackRollout):
    """:class:`PackRollout` for training, batched over the runs on the policy's device."""

    def __init__(self, runs: Sequence[RunRollout], vec: EnvBatch, n_envs: int,
                 steps_per_env: int, bootstrap: bool, noise: Noise = "batch") -> None:
        if any(run.deployment is not None for run in runs):
            raise ValueError("the device rollout trains; deployments use PackRollout")
        if noise not in ("batch", "step"):
            raise ValueError(f"noise must be batch or step, got {noise!r}")
        self.bootstrap = bool(bootstrap)
        """Timeouts are truncations (the env's ``bootstrap_timeouts``): add gamma V(final
        obs) to the rewards of truncated steps."""
        self.noise_mode: Noise = noise
        self.sync_timing = False
        """Wait for the device before timing each env step, so that :attr:`physics_s` holds
        the physics only (benchmarks; training leaves the queue running)."""
        self._state = False
        super().__init__(runs, vec, n_envs, steps_per_env)

    # ------------------------------------------------------------------ setup
    def set_active(self, slots: Sequence[int] | range) -> None:
        old = list(getattr(self, "slots", []))
        kept: dict[str, _Level] | None = getattr(self, "levels", None)
        super().set_active(slots)
        self.low_name = R.LOW if R.LOW in self.names else R.FLAT
        self.hier = R.HIGH in self.names
        if not self.runs:
            return
        self.device = self.stacked[self.low_name].device
        self._ids = th.from_numpy(self.env_ids).to(self.device)
        if not self._state or kept is None:
            self.levels = {n: self._level(n) for n in self.names}
            return
        # Runs left the pack: the others keep their episodes, buffers and pending decisions.
        rows = th.tensor([old.index(s) for s in self.slots], dtype=th.long,
                         device=self.device)
        for name in ("obs", "latent", "need_hl", "starts", "hl_starts", "hl_open",
                     "hl_reward", "acc", "_one"):
            setattr(self, name, getattr(self, name)[rows])
        for name, lv in kept.items():
            lv.keep(rows)
            lv.stacked = self.stacked[name]
        self.levels = kept

    def _level(self, name: str) -> _Level:
        st = self.stacked[name]
        ref = st.levels[0]
        src, used = _assembly(ref, LATENT_WIDTH if name == R.HIGH else 8)
        dev = st.device
        return _Level(name, st, th.from_numpy(ref.gather).to(dev),
                      th.from_numpy(ref.rewards).to(dev), src.to(dev), used.to(dev),
                      float(ref.learner.gamma), float(ref.learner.gae_lambda),
                      bool(ref.learner.trainable.any()), self.T + 1)

    def reset(self, seed_bases: Sequence[int]) -> None:
        super().reset(seed_bases)
        dev, r, e = self.device, len(self.runs), self.n_envs
        self.obs = th.from_numpy(np.stack([run.obs for run in self.runs])).to(dev)
        self.latent = th.zeros((r, e, LATENT_WIDTH), dtype=th.float64, device=dev)
        ones = th.ones((r, e), dtype=th.bool, device=dev)
        self.need_hl, self.starts, self.hl_starts = ones.clone(), ones.clone(), ones.clone()
        self.hl_open = th.zeros_like(ones)
        gh = self.levels[R.HIGH].g if self.hier else 0
        self.hl_reward = th.zeros((r, e, gh), dtype=th.float64, device=dev)
        self.acc = th.zeros((r, e, len(ACC)), dtype=th.float64, device=dev)
        """The running episodes' sums, columns :data:`ACC`."""
        self._one = th.ones((r, e, 1), dtype=th.float64, device=dev)
        for lv in self.levels.values():
            lv.alloc(r, e)
        self._state = True

    # ------------------------------------------------------------------ one batch
    def collect(self) -> None:
        """Fill every trainable level's buffer of every active run with T steps per env."""
        if not self._state:
            raise RuntimeError("reset() first")
        self.physics_s = 0.0
        for lv in self.levels.values():
            lv.load_rms()
            lv.carry_pending()
            lv.upd = th.tensor([self._updates(lv.name, run) for run in self.runs],
                               device=self.device)
        if self.hier:
            self.hl_open &= self.levels[R.HIGH].pending
        self._draw_batch_noise()
        n_log = len(ACC) + 1
        self.ended = th.zeros((self.T, len(self.runs), self.n_envs), dtype=th.bool,
                              device=self.device)
        self.records = th.zeros((self.T, len(self.runs), self.n_envs, n_log),
                                dtype=th.float64, device=self.device)
        for t in range(self.T):
            self.t = t
            self.step()
        self._finish()

    def _updates(self, name: str, run: RunRollout) -> bool:
        """Whether this run's normaliser of level ``name`` learns (as the host loop)."""
        learner = run.levels[name].learner
        if learner.obs_rms.frozen:
            return False
        return name != R.HIGH or bool(learner.trainable.any())

    def _draw_batch_noise(self) -> None:
        self.pre: dict[str, th.Tensor] = {}
        if self.noise_mode != "batch":
            return
        for name in ([self.low_name] + ([R.HIGH] if self.hier else [])):
            lv = self.levels[name]
            shape = (self.T, lv.g, self.n_envs, lv.a)
            draws = [th.randn(shape, generator=run.noise) for run in self.runs]
            self.pre[name] = th.stack(draws, 1).to(self.device)  # (T, R, G, E, A)

    def _noise(self, name: str, mask: th.Tensor | None) -> th.Tensor:
        """This step's noise (R, G, E, A) of level ``name`` (``mask``: the envs that act)."""
        if self.noise_mode == "batch":
            return self.pre[name][self.t]
        lv = self.levels[name]
        e = self.n_envs
        host = None if mask is None else mask.cpu().numpy()
        out = th.zeros((len(self.runs), lv.g, e, lv.a))
        for k, run in enumerate(self.runs):  # the host loop's calls, in its order
            ids = np.arange(e) if host is None else np.flatnonzero(host[k])
            if ids.size:
                out[k][:, th.from_numpy(ids)] = th.randn((lv.g, ids.size, lv.a),
                                                         generator=run.noise)
        return out.to(self.device)

    def _act(self, lv: _Level, x: th.Tensor, starts: th.Tensor, mask: th.Tensor | None
             ) -> tuple[th.Tensor, th.Tensor]:
        """Normalise (updating the statistics), act and store: the clipped controls
        (R, E, width) and the normalised inputs."""
        lv.update_rms(x, lv.upd, mask)
        xn = lv.normalize(x)
        before = lv.states(starts)
        mean, log_std, values, _, nxt = lv.stacked.forward_tensors(
            xn, None, lv.grouped(before))
        if nxt is not None:  # keep the next states (of the deciding envs)
            new = th.stack(list(nxt)).view(before.shape)
            lv.state = new if mask is None else th.where(
                mask[None, :, None, :, None], new, lv.state)
        eps = self._noise(lv.name, mask)
        act = mean + th.exp(log_std) * eps  # (R, G, E, A)
        logp = gaussian_log_prob(act, mean, log_std)
        if lv.trainable:
            lv.add(mask, xn, act.transpose(1, 2), values.transpose(1, 2),
                   logp.transpose(1, 2), starts, before.permute(1, 3, 0, 2, 4))
        r, _, e, _ = act.shape
        flat = act.clamp(-1.0, 1.0).double().transpose(1, 2).reshape(r, e, -1)
        return th.where(lv.used, flat[:, :, lv.src], 0.0), xn

    def _inputs(self, lv: _Level, obs: th.Tensor) -> th.Tensor:
        full = th.cat([obs, self.latent], 2) if self.hier and lv.name != R.HIGH else obs
        return full[:, :, lv.gather]

    def step(self) -> None:
        """One physics step of every env of the active runs (see :meth:`PackRollout.step`)."""
        if self.hier:
            self._high_decisions_t()
        low = self.levels[self.low_name]
        controls, _ = self._act(low, self._inputs(low, self.obs), self.starts, None)
        self.starts = th.zeros_like(self.starts)
        acts = controls.reshape(-1, 8)
        if self.sync_timing and acts.is_cuda:
            th.cuda.synchronize(acts.device)
        t0 = time.perf_counter()
        step_tensors = getattr(self.vec, "step_tensors", None)
        if step_tensors is not None:
            b = step_tensors(acts, self._ids)
            fields = {k: getattr(b, k) for k in ("obs", "terms", "power", "terminated",
                                                 "truncated", "success", "hl_decision",
                                                 "final_obs")}
            # One small read: the env has just synchronised (it reads its own flags), and
            # it spares the bootstrap's two forwards on the steps without a timeout.
            timeouts = self.bootstrap and bool(b.truncated.any())
        else:  # C MuJoCo: its numpy batch as tensors
            hb = self.vec.step(acts.cpu().numpy(), self.env_ids.tolist())
            fields = {k: th.from_numpy(np.ascontiguousarray(getattr(hb, k))).to(self.device)
                      for k in ("obs", "terms", "power", "terminated", "truncated",
                                "success", "hl_decision", "final_obs")}
            timeouts = self.bootstrap and bool(hb.truncated.any())
        self.physics_s += time.perf_counter() - t0
        r, e = len(self.runs), self.n_envs
        f = {k: v.reshape(r, e, *v.shape[1:]) for k, v in fields.items()}
        self._after_step_t(f["obs"], f["terms"].double(), f["power"].double(),
                           f["terminated"].bool(), f["truncated"].bool(),
                           f["success"].bool(), f["hl_decision"].bool(), f["final_obs"],
                           timeouts)

    def _high_decisions_t(self) -> None:
        hl = self.levels[R.HIGH]
        need = self.need_hl
        lat, _ = self._act(hl, self._inputs(hl, self.obs), self.hl_starts, need)
        if hl.trainable:
            self.hl_open = self.hl_open | need
        n3 = need[:, :, None]
        self.latent = th.where(n3, lat, self.latent)
        self.hl_reward = th.where(n3, 0.0, self.hl_reward)
        self.need_hl = th.zeros_like(need)
        self.hl_starts = self.hl_starts & ~need

    def _values_t(self, lv: _Level, obs: th.Tensor, starts: th.Tensor | None = None
                  ) -> th.Tensor:
        """V (R, E, G) float32 of raw observations ``obs`` (R, E, D) at level ``lv``
        (recurrent: from the current states, zeroed where ``starts``; not advanced)."""
        xn = lv.normalize(self._inputs(lv, obs))
        v = lv.stacked.forward_tensors(xn, None, lv.grouped(lv.states(starts)))[2]
        return v.transpose(1, 2)

    def _after_step_t(self, obs: th.Tensor, terms: th.Tensor, power: th.Tensor,
                      terminated: th.Tensor, truncated: th.Tensor, success: th.Tensor,
                      hl_decision: th.Tensor, final_obs: th.Tensor, timeouts: bool) -> None:
        dones = terminated | truncated
        low = self.levels[self.low_name]
        high = self.levels.get(R.HIGH)
        if high is not None:
            self.need_hl = self.need_hl | hl_decision | dones
        self.obs = obs.double()
        r_low = terms @ low.weights.T
        r_high = terms @ high.weights.T if high is not None else None
        # One add for every sum (float64 counts the length exactly).
        high_sum = r_high.sum(-1, keepdim=True) if r_high is not None else th.zeros_like(
            self._one)
        self.acc += th.cat([r_low.sum(-1, keepdim=True), high_sum, self._one,
                            power[..., None], terms], 2)
        if timeouts:
            tr = truncated[:, :, None]
            v = self._values_t(low, final_obs.double()).double()
            r_low = th.where(tr, r_low + low.gamma * v, r_low)
            if high is not None and r_high is not None:
                vh = self._values_t(high, final_obs.double()).double()
                r_high = th.where(tr, r_high + high.gamma * vh, r_high)
        if low.trainable:
            low.set_outcome(None, r_low, dones)
        if high is not None and r_high is not None:
            self.hl_reward = self.hl_reward + r_high
            closing = self.need_hl & self.hl_open
            high.set_outcome(closing, self.hl_reward, dones)
            self.hl_open = self.hl_open & ~closing
        # Episode ends: this step's records of the envs that ended, then fresh accumulators.
        self.ended[self.t] = dones
        self.records[self.t, :, :, :-1] = self.acc
        self.records[self.t, :, :, -1] = success.double()
        keep = (~dones).double()
        self.acc *= keep[..., None]
        self.starts = self.starts | dones
        self.hl_starts = self.hl_starts | dones
        self.latent = self.latent * keep[..., None]
        if high is not None:
            self.need_hl = self.need_hl | dones

    # ------------------------------------------------------------------ end of a batch
    def _finish(self) -> None:
        """GAE, each run's batch to its learner, normalisers and episodes back to the runs
        (the batch's host reads)."""
        bad = [lv.name for lv in self.levels.values() if lv.trainable and bool(lv.overflow)]
        if bad:
            raise RuntimeError(f"device rollout buffer misuse (full or pending) at level "
                               f"{', '.join(bad)}")
        for lv in self.levels.values():
            if lv.trainable:
                self._hand_over(lv)
            lv.save_rms()
            for k, run in enumerate(self.runs):  # the runs' own recurrent states
                run.levels[lv.name].states = lv.grouped(lv.state[:, k:k + 1])
        ended = self.ended.cpu().numpy()
        records = self.records.cpu().numpy()
        names = [*ACC, "success"]
        for k, run in enumerate(self.runs):
            ts, es = np.nonzero(ended[:, k])  # step order, then env order: the host's
            for t, i in zip(ts.tolist(), es.tolist(), strict=True):
                rec = dict(zip(names, records[t, k, i].tolist(), strict=True))
                # As EpisodeTracker.end (its key order too).
                run.tracker.finished.append({
                    "return": rec["return_low"] + rec["return_high"], **rec})
            run.physics_steps += self.T * self.n_envs

    def _hand_over(self, lv: _Level) -> None:
        if lv.name == R.HIGH:
            last_v = self._values_t(lv, self.obs, self.hl_starts)
            t = (lv.opened - 1).clamp(min=0)
            at_pending = lv.values[lv._ri, t, lv._ei]
            last_v = th.where(lv.pending[..., None], at_pending, last_v)
            last_d = self.hl_starts & ~lv.pending
        else:
            last_v = self._values_t(lv, self.obs, self.starts)
            last_d = self.starts
        if lv.recurrent:
            self._hand_over_arrays(lv, last_v, last_d)
            return
        n = lv.gae(last_v, last_d).cpu().numpy()
        returns = lv.advantages + lv.values
        for k, run in enumerate(self.runs):
            t_idx = np.concatenate([np.arange(c, dtype=np.int64) for c in n[k]])
            e_idx = np.repeat(np.arange(self.n_envs, dtype=np.int64), n[k])
            ti = th.from_numpy(t_idx).to(self.device)
            ei = th.from_numpy(e_idx).to(self.device)
            batch = GroupedRolloutSamples(*(a[k, ti, ei] for a in (
                lv.obs, lv.actions, lv.values, lv.log_probs, lv.advantages, returns)))
            run.levels[lv.name].learner.rollout_buffer.use_batch(batch, n[k])

    def _hand_over_arrays(self, lv: _Level, last_v: th.Tensor, last_d: th.Tensor) -> None:
        """A recurrent level: its learner's buffer needs the arrays (its sequences are cut
        from the episode starts and stored states): one copy to the host per batch, GAE
        there."""
        names = {"observations": lv.obs, "actions": lv.actions, "values": lv.values,
                 "log_probs": lv.log_probs, "rewards": lv.rewards,
                 "episode_starts": lv.starts, "dones": lv.dones, "lstm_states": lv.lstm}
        host = {k: v.cpu().numpy() for k, v in names.items()}
        opened, pending = lv.opened.cpu().numpy(), lv.pending.cpu().numpy()
        lv_np, ld_np = last_v.cpu().numpy(), last_d.cpu().numpy()
        for k, run in enumerate(self.runs):
            buf = run.levels[lv.name].learner.rollout_buffer
            buf.load({n: a[k] for n, a in host.items()}, opened[k], pending[k])
            buf.compute_returns_and_advantage(lv_np[k], ld_np[k])
