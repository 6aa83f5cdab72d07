"""Evaluation ("deployment", spec section 9) and replay recording.

Per smoothness value: N episodes, each on a fresh random terrain (drawn by a seeded
reset, so the episode seed alone rebuilds terrain, start pose and target), stochastic
actions by default, frozen normalisers. Statistics are pooled over episodes with the
population std, power of successful episodes only, as the reference computed them.

Episodes are played ``n_envs`` at a time by the training's rollout loop
(:mod:`worker.engine.rollout`, the policy deployed): one batched policy call per step, physics in
threads. Each episode's draw, action noise and observation noise come from its own seed,
so its course and result do not depend on ``n_envs``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path
from typing import Any, Final

import mujoco
import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.agent import LevelRuntime, assemble, build_levels
from worker.agents.architectures import ARCH_CODES, architecture
from worker.config.eval import EvalConfig, evaluation_seed
from worker.config.train import TrainConfig
from worker.engine.build import make_env, make_learners, restore_weights
from worker.engine.rollout import F64, Deployment, Ints, PackRollout, RunRollout, StackedLevel
from worker.errors import ConfigError, EvaluationStopped, TrainingError
from worker.run.replay import REPLAY_VERSION, Recording, episode_file
from worker.run.rundir import (
    RUN_FILE,
    checkpoint_at,
    load_run_config,
    read_checkpoint_file,
    read_json,
)
from worker.sim import constants as C
from worker.sim import rewards as R
from worker.sim.envs import AntTaskEnv
from worker.sim.vector import SerialVectorEnv, StepBatch, make_vector_env, obs_dim


class Policy:
    """A trained architecture, frozen, acting on a batch of environments: the latest
    checkpoint of ``run_dir``, or the checkpoint file ``checkpoint`` of it (a milestone)."""

    def __init__(self, run_dir: Path, n_envs: int, checkpoint: Path | None = None) -> None:
        self.cfg: TrainConfig = load_run_config(run_dir)
        path = checkpoint if checkpoint is not None else checkpoint_at(run_dir, None)[0]
        ckpt = read_checkpoint_file(path)
        self.steps = int(ckpt["physics_steps"])
        self.arch = architecture(self.cfg.arch, self.cfg.task)
        learners = make_learners(self.cfg, self.arch, n_envs, 1)
        restore_weights(learners, ckpt, run_dir)
        for learner in learners.values():
            learner.obs_rms.frozen = True
        probe = make_env(self.cfg)
        self.obs_dim = obs_dim(probe)
        self.levels = build_levels(self.arch, learners, self.obs_dim)
        self.low: LevelRuntime = self.levels.get(R.LOW) or self.levels[R.FLAT]
        self.high: LevelRuntime | None = self.levels.get(R.HIGH)
        self.n_envs = n_envs
        for lv in self.levels.values():
            lv.reset_states(n_envs)

    def act_low(self, obs: npt.NDArray[np.float64], latent: npt.NDArray[np.float64],
                starts: npt.NDArray[np.bool_]) -> np.ndarray:
        """Clipped mean env actions (E, 8) of one low-level call, through the rollout loop's
        acting path (a probe for tests; episodes are played by :func:`_run_cell`)."""
        full = np.concatenate([obs, latent], axis=1) if self.high is not None else obs
        stacked = StackedLevel([self.low])
        xn = stacked.normalize(self.low.inputs(full)[None])
        mean = stacked.forward(xn, starts[None])[0][0]
        out = np.zeros((obs.shape[0], 8))
        assemble(self.low.spec, np.clip(mean.transpose(0, 1).numpy(), -1.0, 1.0)
                 .astype(np.float64), out)
        return out


def episode_seed(seed: int, smoothness: float, index: int) -> int:
    """Seed of one evaluation episode (terrain, start pose, target)."""
    ss = np.random.SeedSequence([seed, round(smoothness * 1000), index])
    return int(ss.generate_state(1, dtype=np.uint32)[0])


def run_evaluation_seed(cfg: TrainConfig) -> int:
    """The evaluation seed of a run directory evaluated without one (the CLI): derived from
    its task, architecture, variant and training seed, so its seeds face different draws."""
    variant = 1 if cfg.llc_from is not None or cfg.init_from is not None else 0
    return evaluation_seed(cfg.task, ARCH_CODES.index(cfg.arch), variant, cfg.seed)


def _cell(eps: list[dict[str, Any]]) -> dict[str, Any]:
    ret = np.array([e["return"] for e in eps])
    length = np.array([e["length"] for e in eps])
    succ = [e for e in eps if e["success"]]
    p = np.array([e["power"] for e in succ])
    return {
        "episodes": len(eps),
        "return_mean": float(ret.mean()),
        "return_std": float(ret.std()),
        "success_ratio": len(succ) / len(eps),
        "successes": len(succ),
        "power_success_mean": float(p.mean()) if succ else None,
        "power_success_std": float(p.std()) if succ else None,
        "length_mean": float(length.mean()),
        "length_std": float(length.std()),
        "length_success_mean": float(np.mean([e["length"] for e in succ])) if succ else None,
    }


class Condition:
    """A robustness condition (``EvalConfig.condition``) applied around the environment:
    on the model (payload), on the controls sent (a disabled or weak leg) or on what the
    policy observes (noise, drawn per episode); the environment itself, its rewards and
    power are unchanged."""

    def __init__(self, cfg: EvalConfig) -> None:
        self.name = cfg.condition
        self.scale = np.ones(C.NU)
        if self.name in ("leg_disabled", "leg_weak"):
            k = C.ACTUATOR_LEG_ORDER.index(cfg.leg)  # ctrl runs FR, FL, HL, HR
            self.scale[2 * k:2 * k + 2] = 0.0 if self.name == "leg_disabled" else cfg.weak_factor
        self.payload = cfg.payload_factor if self.name == "payload" else 1.0
        self.noise = cfg.obs_noise_std if self.name == "obs_noise" else 0.0

    def prepare(self, env: AntTaskEnv) -> None:
        if self.payload != 1.0:
            torso = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
            env.model.body_mass[torso] *= self.payload
            env.model.body_inertia[torso] *= self.payload  # the same body, denser

    def controls(self, actions: F64) -> F64:
        return actions * self.scale if self.name in ("leg_disabled", "leg_weak") else actions

    @staticmethod
    def noise_rng(episode_seed: int) -> np.random.Generator:
        """The observation noise of one episode (its own stream: independent of the
        episodes played beside it)."""
        return np.random.default_rng([episode_seed, 0x4E4F49])


EVAL_ROWS: Final = 8
"""The policy acts on a multiple of this many rows per call: torch's kernels give a row
bits that depend on the batch's size (its tail in SIMD blocks, single-row paths), and
padding to full blocks keeps each episode's actions independent of how many envs run
beside it."""


class _Cell(Deployment):
    """One smoothness value's episodes, played by the shared rollout loop: env ``i`` plays
    episode indices in turn (the next one free when its episode ends), each seeded by
    :func:`episode_seed`, with its own action and observation noise."""

    def __init__(self, policy: Policy, cfg: EvalConfig, seed_base: int, smoothness: float,
                 replay_dir: Path | None, tick: Callable[[], None], vec: SerialVectorEnv,
                 rows: int) -> None:
        self.policy, self.cfg, self.seed_base, self.smoothness = policy, cfg, seed_base, smoothness
        self.replay_dir, self.tick, self.vec = replay_dir, tick, vec
        self.deterministic = cfg.deterministic
        self.cond = Condition(cfg)
        self.episodes: list[dict[str, Any]] = []
        self.next_index = 0
        self.index = [-1] * rows
        self.seeds = [0] * rows
        self.targets = np.zeros((rows, 2))
        self.gens = [th.Generator() for _ in range(rows)]
        self.obs_rng = [np.random.default_rng(0) for _ in range(rows)]
        self.rec = [Recording() for _ in range(rows)]

    def next_seed(self, row: int) -> int | None:
        """Assign the next episode to env ``row``: its seed, or None when all are taken."""
        if self.next_index >= self.cfg.episodes:
            return None
        index = self.next_index
        self.next_index += 1
        seed = episode_seed(self.seed_base, self.smoothness, index)
        self.index[row], self.seeds[row] = index, seed
        self.gens[row].manual_seed(seed)
        self.obs_rng[row] = self.cond.noise_rng(seed)
        return seed

    def started(self, rows: Sequence[int]) -> None:
        for i in rows:
            env = self.vec.envs[i]
            self.targets[i] = env.target_xy
            self.rec[i] = Recording(qpos=[env.data.qpos.copy()])

    def noise(self, row: int) -> th.Generator:
        return self.gens[row]

    def observe(self, rows: Ints, obs: F64) -> F64:
        if self.cond.noise == 0.0:
            return obs
        return np.stack([obs[j] + self.obs_rng[i].normal(0.0, self.cond.noise, obs.shape[1])
                         for j, i in enumerate(rows.tolist())])

    def controls(self, rows: Ints, actions: F64) -> F64:
        return self.cond.controls(actions)

    def decided(self, rows: Ints, latents: F64) -> None:
        for j, i in enumerate(rows.tolist()):
            self.rec[i].latent_t.append(len(self.rec[i].actions))
            self.rec[i].latents.append(latents[j].copy())

    def stepped(self, rows: Ints, batch: StepBatch, controls: F64) -> None:
        if not self.cfg.record:
            return
        for j, i in enumerate(rows.tolist()):
            rec = self.rec[i]
            rec.qpos.append(batch.qpos[j].copy())
            rec.actions.append(controls[j].copy())
            rec.power.append(float(batch.power[j]))

    def ended(self, row: int, episode: dict[str, float], batch: StepBatch, j: int) -> int | None:
        target = self.targets[row]
        x, y = batch.qpos[j, :2].tolist()
        ep: dict[str, Any] = {
            "smoothness": self.smoothness,
            "index": self.index[row],
            "seed": self.seeds[row],
            "return": episode["return"],
            "return_low": episode["return_low"],
            "return_high": episode["return_high"],
            "power": episode["power"],
            "length": int(batch.length[j]),
            "success": bool(batch.success[j]),
            "fell": bool(batch.fell[j]),
            "target_xy": [float(v) for v in target],
            "final_distance": math.hypot(float(target[0]) - x, float(target[1]) - y),
        }
        if self.cfg.record and self.replay_dir is not None:
            name = episode_file(self.smoothness, self.index[row], self.cfg.condition)
            self.rec[row].save(self.replay_dir / name, {
                **ep, "version": REPLAY_VERSION, "task": self.policy.cfg.task,
                "arch": self.policy.cfg.arch, "deterministic": self.cfg.deterministic,
                "hl_period": self.policy.cfg.hl_period,
                "condition": self.cfg.condition_params(),
            })
            ep["replay"] = name
        self.episodes.append(ep)
        self.tick()
        return self.next_seed(row)


def _run_cell(policy: Policy, cfg: EvalConfig, seed_base: int, smoothness: float,
              replay_dir: Path | None, tick: Callable[[], None],
              stop: Callable[[], None]) -> list[dict[str, Any]]:
    """The episodes of one smoothness value, ``cfg.n_envs`` at a time through the shared
    rollout loop (:class:`worker.engine.rollout.PackRollout`), physics in threads;
    ``stop`` raises :class:`EvaluationStopped` when asked to (checked every step)."""
    n = min(cfg.n_envs, cfg.episodes)
    rows = -(-n // EVAL_ROWS) * EVAL_ROWS  # envs n.. are padding, never stepped
    factory = partial(make_env, policy.cfg, smoothness=smoothness)
    vec = make_vector_env([factory] * n, 1, None)
    assert isinstance(vec, SerialVectorEnv)  # in this process (ThreadedVectorEnv is one)
    try:
        cell = _Cell(policy, cfg, seed_base, smoothness, replay_dir, tick, vec, rows)
        for env in vec.envs:
            cell.cond.prepare(env)
        run = RunRollout(policy.levels, rows, seed=0, deployment=cell)
        loop = PackRollout([run], vec, rows, 0)
        run.reset_episodes(np.zeros((rows, policy.obs_dim)))
        run.live[:] = False
        seeds = [cell.next_seed(i) for i in range(n)]
        loop.restart(0, range(n), [s for s in seeds if s is not None])
        while run.live.any():
            stop()
            loop.step()
    finally:
        vec.close()
    return sorted(cell.episodes, key=lambda e: int(e["index"]))


def evaluate(run_dir: Path, config: EvalConfig, progress: bool = False,
             replay_dir: Path | None = None, checkpoint: Path | None = None,
             should_stop: Callable[[], bool] | None = None) -> dict[str, Any]:
    """Evaluate the latest checkpoint of ``run_dir``, or the one nearest ``config.step``,
    or exactly the file ``checkpoint`` of it (a milestone the service named); see the
    module docstring. ``should_stop`` is asked before every step: once it says True the
    evaluation raises :class:`~worker.errors.EvaluationStopped` (a cancelled job's worker
    stops within the episodes it is playing, not at the end)."""
    try:
        cfg = config.resolve()
    except ConfigError as exc:
        raise TrainingError(str(exc)) from None
    run_dir = Path(run_dir)
    path = checkpoint if checkpoint is not None else checkpoint_at(run_dir, cfg.step)[0]
    policy = Policy(run_dir, min(cfg.n_envs, cfg.episodes), path)
    seed = run_evaluation_seed(policy.cfg) if cfg.seed is None else cfg.seed
    # A run still training has no run.json on the service yet (it is not finished).
    run = read_json(run_dir / RUN_FILE) if (run_dir / RUN_FILE).exists() else {}
    done = 0
    total = cfg.episodes * len(cfg.smoothness)
    bar: Any = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, unit="episode")

    def tick() -> None:
        nonlocal done
        done += 1
        if bar is not None:
            bar.update(1)

    def stop() -> None:
        if should_stop is not None and should_stop():
            raise EvaluationStopped(done, total)

    terrains: dict[str, Any] = {}
    episodes: list[dict[str, Any]] = []
    try:
        for s in cfg.smoothness:
            eps = _run_cell(policy, cfg, seed, s, replay_dir, tick, stop)
            terrains[f"{s:.1f}" if math.isclose(s * 10, round(s * 10)) else str(s)] = _cell(eps)
            episodes += eps
    finally:
        if bar is not None:
            bar.close()
    return {
        "run_dir": str(run_dir),
        "task": policy.cfg.task,
        "arch": policy.cfg.arch,
        "steps": policy.steps,
        "step": None if cfg.step is None else policy.steps,
        "checkpoint": path.relative_to(run_dir).as_posix(),
        "finished": bool(run.get("finished")),
        "deterministic": cfg.deterministic,
        "seed": seed,
        "condition": cfg.condition_params(),
        "terrains": terrains,
        "episodes": episodes,
        "replay_dir": str(replay_dir) if replay_dir is not None and cfg.record else None,
    }
