"""The hierarchical rollout loop of a pack of runs (a pack of one is a single run).

Per physics step, for every run of the pack at once: high-level decisions where an env needs
one (episode start, end of a tau-window, a maze subgoal), then the low level on the new latent
in the same physics step (spec 6.3, recommendation 7), one step of every env, reward routing to
each level, and resets. Each level acts with one batched forward for the whole pack
(:class:`StackedLevel`: the runs' controllers side by side as one grouped policy).

A run never depends on its pack-mates: its normalisers, buffers, episode bookkeeping and
action noise (its own ``torch.Generator``) are its own, the forward pass of a group does not
depend on the other groups of the batch, and its environments are seeded from its seed.

The same loop deploys a frozen policy (evaluation and the live viewer feed): a run given a
:class:`Deployment` acts without learning, the deployment chooses each env's episodes
(seeded resets), sees what is decided and stepped, and may act on what the policy observes
and the controls it sends (robustness conditions).

Why one module: the loop and the per-run state it advances (episode tracker, deployment,
stacked levels) change together; split, every step would cross modules.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt
import torch as th
from gymnasium import spaces

from worker.agents.agent import LATENT_WIDTH, LevelRuntime, assemble
from worker.agents.ppo.core import gaussian_log_prob
from worker.agents.ppo.policies import GroupedPolicyBase
from worker.agents.ppo.recurrent import GroupedLSTMStates
from worker.sim import rewards as R
from worker.sim.backends import EnvBatch
from worker.sim.vector import StepBatch

F64 = npt.NDArray[np.float64]
F32 = npt.NDArray[np.float32]
Bools = npt.NDArray[np.bool_]
Ints = npt.NDArray[np.int64]


@dataclass
class EpisodeTracker:
    """Per-env accumulators of the running episodes and the list of finished ones."""

    n_envs: int
    hierarchical: bool

    def __post_init__(self) -> None:
        e = self.n_envs
        self.ret_low = np.zeros(e)
        self.ret_high = np.zeros(e)
        self.length = np.zeros(e, dtype=np.int64)
        self.power = np.zeros(e)
        self.terms = np.zeros((e, len(R.TERM_NAMES)))
        self.finished: list[dict[str, float]] = []

    def step(self, low: F64, high: F64 | None, terms: F64, power: F64,
             rows: Ints | None = None) -> None:
        """Add one step of every env (or of envs ``rows``, the arrays' rows)."""
        if rows is not None:
            self.ret_low[rows] += low.sum(axis=1)
            if high is not None:
                self.ret_high[rows] += high.sum(axis=1)
            self.length[rows] += 1
            self.power[rows] += power
            self.terms[rows] += terms
            return
        self.ret_low += low.sum(axis=1)
        if high is not None:
            self.ret_high += high.sum(axis=1)
        self.length += 1
        self.power += power
        self.terms += terms

    def end(self, i: int, success: bool) -> dict[str, float]:
        rec = {
            "return": float(self.ret_low[i] + self.ret_high[i]),
            "return_low": float(self.ret_low[i]),
            "return_high": float(self.ret_high[i]),
            "length": float(self.length[i]),
            "power": float(self.power[i]),
            "success": float(success),
        }
        for k, name in enumerate(R.TERM_NAMES):
            rec[f"reward/{name}"] = float(self.terms[i, k])
        self.finished.append(rec)
        self.ret_low[i] = self.ret_high[i] = self.power[i] = 0.0
        self.length[i] = 0
        self.terms[i] = 0.0
        return rec

    def summary(self) -> dict[str, float]:
        eps, self.finished = self.finished, []
        if not eps:
            return {"episodes": 0.0}
        out = {"episodes": float(len(eps))}
        keys = ["return", "length", *[f"reward/{n}" for n in R.TERM_NAMES]]
        if self.hierarchical:
            keys += ["return_low", "return_high"]
        for k in keys:
            name = k if k.startswith("reward/") else f"episode/{k}"
            out[name] = float(np.mean([e[k] for e in eps]))
        succ = [e for e in eps if e["success"]]
        out["episode/success_ratio"] = len(succ) / len(eps)
        if succ:
            out["episode/power_success"] = float(np.mean([e["power"] for e in succ]))
        return out


class Deployment:
    """Acting without learning (evaluation, the live feed): what the caller adds to the loop.

    Rows are the run's env indices. The base class acts on the policy's view and controls
    unchanged; subclasses override the hooks. Every env's episode is the deployment's: it
    says which seed starts the next one (:meth:`ended`), and action noise comes from
    :meth:`noise` per env, so an episode's course never depends on the envs beside it.
    """

    deterministic: bool = False
    """Mean actions instead of samples."""

    def noise(self, row: int) -> th.Generator:
        """The generator of env ``row``'s action noise (its current episode's)."""
        raise NotImplementedError

    def observe(self, rows: Ints, obs: F64) -> F64:
        """What the policy sees of envs ``rows``' observations (k, D)."""
        return obs

    def controls(self, rows: Ints, actions: F64) -> F64:
        """The controls sent to envs ``rows`` for the policy's actions (k, 8)."""
        return actions

    def started(self, rows: Sequence[int]) -> None:
        """Envs ``rows`` were reset onto the seeds this deployment gave them."""

    def decided(self, rows: Ints, latents: F64) -> None:
        """The high level issued ``latents`` (k, 8) to envs ``rows``."""

    def stepped(self, rows: Ints, batch: StepBatch, controls: F64) -> None:
        """Envs ``rows`` (the batch's rows) were stepped with ``controls``."""

    def ended(self, row: int, episode: dict[str, float], batch: StepBatch, j: int) -> int | None:
        """Env ``row``'s episode ended (its tracker record; batch row ``j``): the seed of
        its next episode, or None to stop the env."""
        return None


@dataclass
class RunRollout:
    """One run's side of the rollout: its levels, episodes in flight and action noise."""

    levels: dict[str, LevelRuntime]
    n_envs: int
    seed: int
    deployment: Deployment | None = None
    """None: training (buffers filled, normalisers updated). Else the policy is deployed:
    acting only, every env's episodes chosen by the deployment."""
    noise: th.Generator = field(init=False)
    """Draws this run's action noise (never the global generator, so pack-mates cannot
    shift it)."""

    def __post_init__(self) -> None:
        self.low = self.levels.get(R.LOW) or self.levels[R.FLAT]
        self.high = self.levels.get(R.HIGH)
        self.tracker = EpisodeTracker(self.n_envs, self.high is not None)
        self.noise = th.Generator().manual_seed(self.seed)
        self.physics_steps = 0
        e = self.n_envs
        self.obs = np.zeros((e, 0))
        self.latent = np.zeros((e, LATENT_WIDTH))
        self.need_hl = np.ones(e, dtype=bool)
        self.starts = np.ones(e, dtype=bool)  # the next decision starts an episode
        self.hl_starts = np.ones(e, dtype=bool)
        self.hl_open = np.zeros(e, dtype=bool)
        self.hl_reward = np.zeros((e, self.high.spec.n_groups if self.high else 0))
        self.live = np.ones(e, dtype=bool)
        """Envs stepped; a deployment stops envs (training steps all of them)."""

    @property
    def learn(self) -> bool:
        return self.deployment is None

    def view(self, rows: Ints) -> F64:
        """Observations as the policy sees them, rows ``rows`` through the deployment."""
        if self.deployment is None:
            return self.obs
        out = self.obs.copy()
        if rows.size:
            out[rows] = self.deployment.observe(rows, self.obs[rows])
        return out

    def reset_episodes(self, obs: F64) -> None:
        """Fresh episodes everywhere, starting at ``obs`` (E, D)."""
        self.obs = obs
        self.latent[:] = 0.0
        self.need_hl[:] = True
        self.starts[:] = True
        self.hl_starts[:] = True
        self.hl_open[:] = False
        self.hl_reward[:] = 0.0
        for lv in self.levels.values():
            lv.reset_states(self.n_envs)

    def full_obs(self, obs: F64 | None = None) -> F64:
        """[obs, latent] for a low level under a high level, else obs."""
        o = self.obs if obs is None else obs
        return np.concatenate([o, self.latent], axis=1) if self.high is not None else o


class StackedLevel:
    """One level of R runs as one policy of R x G groups, for acting (parameters copied in
    by :meth:`sync` after every update; training stays with each run's own learner)."""

    def __init__(self, levels: Sequence[LevelRuntime]) -> None:
        self.levels = list(levels)
        ref = self.levels[0].learner.policy
        self.g = ref.n_groups
        self.recurrent = self.levels[0].recurrent
        n = len(self.levels) * self.g
        # One group would take torch's single-matrix kernels, whose last bits differ from
        # the batched ones: pad to two so a run acts bit-identically alone and in a pack.
        self.pad = 1 if n == 1 else 0
        n += self.pad
        self.device = ref.device
        """The runs' torch device: acting runs there, its results come to the host once."""
        with th.random.fork_rng(devices=[]):  # its initialisation is overwritten: keep the
            # global generator where run construction left it
            self.policy: GroupedPolicyBase = type(ref)(
                spaces.Box(-np.inf, np.inf, (n, ref.obs_dim), np.float32),
                spaces.Box(-1.0, 1.0, (n, ref.act_dim), np.float32),
                lambda _: 0.0, settings=ref.settings,
            ).to(self.device)
        self.policy.set_training_mode(False)
        self.sync()

    def sync(self) -> None:
        """Copy every run's current parameters into the stacked policy."""
        own = [dict(lv.learner.policy.named_parameters()) for lv in self.levels]
        with th.no_grad():
            for name, p in self.policy.named_parameters():
                p.copy_(th.cat([params[name] for params in own + own[-1:] * self.pad]))

    def normalize(self, x: F64) -> F32:
        """Each run's inputs (R, k, G, in) through its own normaliser."""
        out = np.empty(x.shape, dtype=np.float32)
        for r, lv in enumerate(self.levels):
            out[r] = lv.learner.obs_rms.normalize(x[r])
        return out

    def _states(self, starts: Bools | None) -> GroupedLSTMStates | None:
        """All runs' recurrent states (R G, E, H), zeroed where ``starts`` (R, E)."""
        if not self.recurrent:
            return None
        parts = [lv.states for lv in self.levels]
        assert all(p is not None for p in parts), "reset_states() first"
        states = [th.cat([p[k] for p in parts + parts[-1:] * self.pad if p is not None])
                  for k in range(4)]
        if starts is not None and starts.any():
            keep = th.from_numpy(~starts).to(states[0].device, states[0].dtype
                                              ).repeat_interleave(self.g, 0)
            keep = th.cat([keep, keep[-1:]]) if self.pad else keep
            states = [s * keep[:, :, None] for s in states]
        return GroupedLSTMStates(*states)

    def forward(self, xn: F32, starts: Bools | None
                ) -> tuple[th.Tensor, th.Tensor, th.Tensor, GroupedLSTMStates | None,
                           GroupedLSTMStates | None]:
        """Mean, log-std (R, G, E, A), values (R, G, E) on the host, the input states and
        the next ones (on the policy's device).

        ``xn`` (R, E, G, in) normalised; ``starts`` (R, E): recurrent states reset there.
        """
        mean, log_std, values, states, nxt = self.forward_tensors(
            th.from_numpy(xn).to(self.device), starts)
        # Sampling uses each run's own CPU generator (the same noise on every device).
        return mean.cpu(), log_std.cpu(), values.cpu(), states, nxt

    def forward_tensors(self, xn: th.Tensor, starts: Bools | None,
                        states: GroupedLSTMStates | None = None
                        ) -> tuple[th.Tensor, th.Tensor, th.Tensor, GroupedLSTMStates | None,
                                   GroupedLSTMStates | None]:
        """As :meth:`forward` for ``xn`` (R, E, G, in) a float32 tensor on the policy's
        device; everything stays there. ``states`` (R G, E, H), if given, are the recurrent
        input states (else the runs' own, zeroed where ``starts``)."""
        r, e, g, _ = xn.shape
        obs = xn.permute(0, 2, 1, 3).reshape(r * g, e, -1)
        if self.pad:
            obs = th.cat([obs, obs])
        if states is None:
            states = self._states(starts)
        elif self.pad:
            states = GroupedLSTMStates(*(th.cat([x, x]) for x in states))
        with th.no_grad():
            mean, log_std, values, nxt = self.policy.act_group_major(obs, states)
        if self.pad:
            mean, log_std, values = mean[:1], log_std[:1], values[:1]
            states = None if states is None else GroupedLSTMStates(*(x[:1] for x in states))
            nxt = None if nxt is None else GroupedLSTMStates(*(x[:1] for x in nxt))
        a = mean.shape[-1]
        return (mean.reshape(r, g, e, a), log_std.reshape(r, g, e, a), values.reshape(r, g, e),
                states, nxt)

    def values(self, xn: F32, starts: Bools | None) -> F64:
        """V (R, E, G) of normalised inputs, without advancing recurrent states."""
        v = self.forward(xn, starts)[2]
        return np.asarray(v.permute(0, 2, 1).numpy(), dtype=np.float64)

    def sample(self, r: int, mean: th.Tensor, log_std: th.Tensor, values: th.Tensor,
               ids: Ints, noise: th.Generator) -> tuple[F32, F32, F32]:
        """Run ``r``'s actions (k, G, A) unclipped, values and log-probs (k, G) for envs
        ``ids``, with noise from the run's own generator."""
        every = ids.size == mean.shape[2]  # all envs (ids ascending): no gather
        m, s = (mean[r], log_std[r]) if every else (mean[r][:, ids], log_std[r][:, ids])
        eps = th.randn(m.shape, generator=noise)
        actions = m + th.exp(s) * eps
        logp = gaussian_log_prob(actions, m, s)
        v = values[r] if every else values[r][:, ids]
        return actions.transpose(0, 1).numpy(), v.T.numpy(), logp.T.numpy()

    @staticmethod
    def deploy(r: int, mean: th.Tensor, log_std: th.Tensor, ids: Ints,
               dep: Deployment) -> F32:
        """Run ``r``'s actions (k, G, A) unclipped for envs ``ids`` of a deployed policy: the
        mean, or a sample with each env's own noise, drawn and computed env by env so that
        an env's action does not depend on how many act beside it."""
        m, s = mean[r], log_std[r]
        if dep.deterministic or not ids.size:
            return np.ascontiguousarray(m[:, ids].transpose(0, 1).numpy())
        rows = [m[:, i] + th.exp(s[:, i]) * th.randn(m[:, i].shape, generator=dep.noise(i))
                for i in ids.tolist()]
        return th.stack(rows).numpy()

    def store_states(self, r: int, ids: Ints, nxt: GroupedLSTMStates | None) -> None:
        """Keep run ``r``'s next recurrent states of envs ``ids``."""
        if nxt is None:
            return
        lv = self.levels[r]
        assert lv.states is not None
        rows = slice(r * self.g, (r + 1) * self.g)
        t = th.from_numpy(ids).to(self.device)
        for store, new in zip(lv.states, nxt, strict=True):
            store[:, t] = new[rows][:, t]


def _slice(states: GroupedLSTMStates | None, r: int, g: int, ids: Ints
           ) -> GroupedLSTMStates | None:
    if states is None:
        return None
    t = th.from_numpy(ids).to(states[0].device)
    return GroupedLSTMStates(*(s[r * g:(r + 1) * g][:, t] for s in states))


def _rows(batch: StepBatch, sl: slice) -> StepBatch:
    return StepBatch(**{k: v[sl] for k, v in vars(batch).items()})


class PackRollout:
    """Collects one batch for every run of a pack, stepping all their envs together.

    Env ``i`` of run slot ``r`` is env ``r * n_envs + i`` of ``vec``.
    """

    def __init__(self, runs: Sequence[RunRollout], vec: EnvBatch, n_envs: int,
                 steps_per_env: int) -> None:
        self.all = list(runs)
        self.vec = vec
        self.n_envs = n_envs
        self.T = steps_per_env
        self.names = list(self.all[0].levels)
        self.physics_s = 0.0
        """Seconds spent stepping the environments in the last :meth:`collect`."""
        self.set_active(range(len(self.all)))

    def set_active(self, slots: Sequence[int] | range) -> None:
        """Collect for these run slots only (others left the pack)."""
        self.slots = list(slots)
        self.runs = [self.all[s] for s in self.slots]
        self.stacked = {n: StackedLevel([run.levels[n] for run in self.runs])
                        for n in self.names} if self.runs else {}
        e = self.n_envs
        self.env_ids = np.concatenate([np.arange(s * e, (s + 1) * e) for s in self.slots]
                                      ) if self.slots else np.zeros(0, dtype=np.int64)

    def sync(self) -> None:
        for st in self.stacked.values():
            st.sync()

    def reset(self, seed_bases: Sequence[int]) -> None:
        """Fresh seeded episodes for the active runs (env i of a run: seed base + i)."""
        seeds = [b + i for b in seed_bases for i in range(self.n_envs)]
        obs = self.vec.reset(seeds, self.env_ids.tolist())
        for k, run in enumerate(self.runs):
            run.reset_episodes(obs[k * self.n_envs:(k + 1) * self.n_envs])

    # ------------------------------------------------------------------ one batch
    def collect(self) -> None:
        """Fill every trainable level's buffer of every active run with T steps per env."""
        self.physics_s = 0.0
        for run in self.runs:
            for lv in run.levels.values():
                # A high-level decision still open at the cut stays pending into this batch.
                lv.learner.rollout_buffer.reset(carry_pending=True)
            if run.high is not None:
                run.hl_open &= run.high.learner.rollout_buffer.pending
        for _ in range(self.T):
            self.step()
        self._finish_buffers()

    def step(self) -> None:
        """One physics step of every live env of the active runs: high-level decisions where
        needed, the low level, the envs, reward routing, episode ends and restarts."""
        runs, e = self.runs, self.n_envs
        low_name = R.LOW if R.LOW in self.stacked else R.FLAT
        low = self.stacked[low_name]
        high = self.stacked.get(R.HIGH)
        low_train = [run.learn and bool(run.low.learner.trainable.any()) for run in runs]
        every = np.arange(e)
        live = [every if run.live.all() else np.flatnonzero(run.live) for run in runs]
        env_actions = np.zeros((len(runs), e, 8))
        if high is not None:
            self._high_decisions(high)
        x = np.stack([run.low.inputs(run.full_obs(run.view(live[k])))
                      for k, run in enumerate(runs)])
        for k, run in enumerate(runs):
            rms = run.low.learner.obs_rms
            if low_train[k] or (run.learn and not rms.frozen):
                rms.update(x[k])
        xn = low.normalize(x)
        starts = np.stack([run.starts for run in runs])
        mean, log_std, values, before, nxt = low.forward(xn, starts)
        for k, run in enumerate(runs):
            low.store_states(k, every, nxt)
            dep = run.deployment
            if dep is not None:
                a = low.deploy(k, mean, log_std, live[k], dep)
                sent = np.zeros((live[k].size, 8))
                assemble(run.low.spec, np.clip(a, -1.0, 1.0).astype(np.float64), sent)
                env_actions[k][live[k]] = dep.controls(live[k], sent)
                run.starts[:] = False
                continue
            a, v, lp = low.sample(k, mean, log_std, values, every, run.noise)
            assemble(run.low.spec, np.clip(a, -1.0, 1.0).astype(np.float64), env_actions[k])
            if low_train[k]:
                _add(run.low, every, xn[k], a, v, lp, run.starts,
                     _slice(before, k, low.g, every))
            run.starts[:] = False
        if all(ids is every for ids in live):
            gids, acts = self.env_ids.tolist(), env_actions.reshape(-1, 8)
        else:
            gids = [int(self.env_ids[k * e + i]) for k, ids in enumerate(live) for i in ids]
            acts = np.concatenate([env_actions[k][ids] for k, ids in enumerate(live)])
        t0 = time.perf_counter()
        batch = self.vec.step(acts, gids) if gids else None
        self.physics_s += time.perf_counter() - t0
        at = 0
        for k, run in enumerate(runs):
            n = live[k].size
            if batch is not None and n:
                rows = None if live[k] is every else live[k]
                part = _rows(batch, slice(at, at + n))
                if run.deployment is not None:
                    run.deployment.stepped(live[k], part, env_actions[k][live[k]])
                self._after_step(run, part, low_train[k], k, rows)
            at += n

    def _high_decisions(self, high: StackedLevel) -> None:
        runs = self.runs
        ids = [np.flatnonzero(run.need_hl & run.live) for run in runs]
        if not any(i.size for i in ids):
            return
        x = np.stack([run.high.inputs(run.view(ids[k])) for k, run in enumerate(runs)
                      if run.high is not None])
        for k, run in enumerate(runs):
            assert run.high is not None
            if ids[k].size and run.learn and run.high.learner.trainable.any():
                run.high.learner.obs_rms.update(x[k][ids[k]])
        xn = high.normalize(x)
        starts = np.stack([run.hl_starts for run in runs])
        mean, log_std, values, before, nxt = high.forward(xn, starts)
        for k, run in enumerate(runs):
            sel = ids[k]
            if not sel.size:
                continue
            assert run.high is not None
            dep = run.deployment
            if dep is None:
                a, v, lp = high.sample(k, mean, log_std, values, sel, run.noise)
            else:
                a = high.deploy(k, mean, log_std, sel, dep)
            high.store_states(k, sel, nxt)
            learner = run.high.learner
            if dep is None and learner.trainable.any():
                _add(run.high, sel, xn[k][sel], a, v, lp, run.hl_starts[sel],
                     _slice(before, k, high.g, sel))
                run.hl_open[sel] = True
            lat = np.zeros((sel.size, LATENT_WIDTH))
            assemble(run.high.spec, np.clip(a, -1.0, 1.0).astype(np.float64), lat)
            run.latent[sel] = lat
            run.hl_reward[sel] = 0.0
            run.need_hl[sel] = False
            run.hl_starts[sel] = False
            if dep is not None:
                dep.decided(sel, lat)

    def _after_step(self, run: RunRollout, batch: StepBatch, low_train: bool, k: int,
                    rows: Ints | None = None) -> None:
        """Reward routing, outcomes, episode ends and resets of one run's envs (of its envs
        ``rows``, the batch's rows, where not all were stepped)."""
        terms, power, truncated = batch.terms, batch.power, batch.truncated
        dones = batch.terminated | batch.truncated
        low, high = run.low, run.high
        ids = np.arange(self.n_envs) if rows is None else rows
        if high is not None:
            run.need_hl[ids] |= batch.hl_decision | dones
        if rows is None:
            run.obs = batch.obs
        else:
            run.obs[rows] = batch.obs
        r_low = terms @ low.rewards.T
        r_high = terms @ high.rewards.T if high is not None else None
        run.tracker.step(r_low, r_high, terms, power, rows)
        dep = run.deployment
        if run.learn and truncated.any():
            self._bootstrap(run, k, truncated, batch.final_obs, r_low, r_high)
        if low_train:
            low.learner.rollout_buffer.set_outcome(np.arange(self.n_envs), r_low, dones)
        if high is not None and r_high is not None and run.learn:
            run.hl_reward += r_high
            closing = np.flatnonzero(run.need_hl & run.hl_open)
            if closing.size:
                high.learner.rollout_buffer.set_outcome(
                    closing, run.hl_reward[closing], dones[closing])
                run.hl_open[closing] = False
        restart: list[tuple[int, int]] = []
        for j in np.flatnonzero(dones).tolist():
            i = int(ids[j])
            rec = run.tracker.end(i, bool(batch.success[j]))
            run.starts[i] = True
            run.hl_starts[i] = True
            run.latent[i] = 0.0
            if high is not None:
                run.need_hl[i] = True
            if dep is not None:
                seed = dep.ended(i, rec, batch, j)
                if seed is None:
                    run.live[i] = False
                else:
                    restart.append((i, seed))
        if restart:
            self.restart(k, [i for i, _ in restart], [s for _, s in restart])
        run.physics_steps += ids.size

    def restart(self, k: int, rows: Sequence[int], seeds: Sequence[int]) -> None:
        """Seeded fresh episodes in envs ``rows`` of active run ``k`` (a deployment's)."""
        run = self.runs[k]
        gids = [int(self.env_ids[k * self.n_envs + i]) for i in rows]
        run.obs[list(rows)] = self.vec.reset(list(seeds), gids)
        run.live[list(rows)] = True
        if run.deployment is not None:
            run.deployment.started(rows)

    def _values(self, name: str, runs_x: list[F64], starts: Bools | None) -> F64:
        """V (R, E, G) of the active runs' raw inputs at level ``name``."""
        st = self.stacked[name]
        return st.values(st.normalize(np.stack(runs_x)), starts)

    def _bootstrap(self, run: RunRollout, k: int, truncated: Bools, final_obs: F64,
                   r_low: F64, r_high: F64 | None) -> None:
        """Timeouts as truncation (option): add gamma V(final obs) to each level's reward."""
        ids = np.flatnonzero(truncated)
        low_name = R.LOW if run.high is not None else R.FLAT
        # The stacked pass covers every run; only this run's truncated rows are used.
        xs = [r.low.inputs(r.full_obs(final_obs if r is run else r.obs)) for r in self.runs]
        v = self._values(low_name, xs, None)[k]
        r_low[ids] += run.low.learner.gamma * v[ids]
        if run.high is not None and r_high is not None:
            xh = [r.high.inputs(final_obs if r is run else r.obs) for r in self.runs
                  if r.high is not None]
            vh = self._values(R.HIGH, xh, None)[k]
            r_high[ids] += run.high.learner.gamma * vh[ids]

    def _finish_buffers(self) -> None:
        runs = self.runs
        for name in self.names:
            if not any(run.levels[name].learner.trainable.any() for run in runs):
                continue
            if name == R.HIGH:
                xs = [run.levels[name].inputs(run.obs) for run in runs]
                starts = np.stack([run.hl_starts for run in runs])
            else:
                xs = [run.levels[name].inputs(run.full_obs()) for run in runs]
                starts = np.stack([run.starts for run in runs])
            last = self._values(name, xs, starts)
            for k, run in enumerate(runs):
                learner = run.levels[name].learner
                if not learner.trainable.any():
                    continue
                buf = learner.rollout_buffer
                last_v = last[k]
                if name == R.HIGH:
                    # Bootstrap with V at the pending decision (if any) or at the current obs.
                    pend = np.flatnonzero(buf.pending)
                    if pend.size:
                        last_v[pend] = buf.values[buf.opened[pend] - 1, pend]
                    last_d = run.hl_starts & ~buf.pending
                else:
                    last_d = run.starts.copy()
                buf.compute_returns_and_advantage(last_v, last_d)


def _add(level: LevelRuntime, ids: Ints, obs: F32, actions: F32, values: F32, logp: F32,
         starts: Bools, states: GroupedLSTMStates | None) -> None:
    buf: Any = level.learner.rollout_buffer
    if states is None:
        buf.add(ids, obs, actions, values, logp, starts)
    else:
        buf.add(ids, obs, actions, values, logp, starts, lstm_states=states)
