"""Evaluation ("deployment", spec section 9) and replay recording.

Per smoothness value: N episodes, each on a fresh random terrain (drawn by a seeded
reset, so the episode seed alone rebuilds terrain, start pose and target), stochastic
actions by default, frozen normalisers. Statistics are pooled over episodes with the
population std, power of successful episodes only, as the reference computed them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco
import numpy as np
import numpy.typing as npt
import torch as th

from worker.agents.agent import LATENT_WIDTH, LevelRuntime, assemble, build_levels
from worker.agents.architectures import ARCH_CODES, architecture
from worker.config import ConfigError, EvalConfig, TrainConfig, evaluation_seed
from worker.errors import TrainingError
from worker.replay import REPLAY_VERSION, Recording, episode_file
from worker.rundir import (
    RUN_FILE,
    checkpoint_at,
    load_run_config,
    read_checkpoint_file,
    read_json,
)
from worker.sim import constants as C
from worker.sim import rewards as R
from worker.sim.envs import AntTaskEnv
from worker.sim.vector import obs_dim
from worker.train import make_env, make_learners, restore_weights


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

    def decide_high(self, obs: npt.NDArray[np.float64], ids: npt.NDArray[np.int64],
                    starts: npt.NDArray[np.bool_], deterministic: bool) -> np.ndarray:
        """Clipped latents (k, 8) for envs ``ids``."""
        assert self.high is not None
        x = self.high.learner.obs_rms.normalize(self.high.inputs(obs[ids]))
        a = self.high.act(x, ids, starts[ids], deterministic)[0].numpy()
        lat = np.zeros((ids.size, LATENT_WIDTH))
        assemble(self.high.spec, np.clip(a, -1.0, 1.0).astype(np.float64), lat)
        return lat

    def act_low(self, obs: npt.NDArray[np.float64], latent: npt.NDArray[np.float64],
                starts: npt.NDArray[np.bool_], deterministic: bool) -> np.ndarray:
        """Clipped env actions (E, 8)."""
        full = np.concatenate([obs, latent], axis=1) if self.high is not None else obs
        x = self.low.learner.obs_rms.normalize(self.low.inputs(full))
        ids = np.arange(obs.shape[0])
        a = self.low.act(x, ids, starts, deterministic)[0].numpy()
        out = np.zeros((obs.shape[0], 8))
        assemble(self.low.spec, np.clip(a, -1.0, 1.0).astype(np.float64), out)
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
    policy observes (noise); the environment itself, its rewards and power are unchanged."""

    def __init__(self, cfg: EvalConfig, seed: int, smoothness: float) -> None:
        self.name = cfg.condition
        self.scale = np.ones(C.NU)
        if self.name in ("leg_disabled", "leg_weak"):
            k = C.ACTUATOR_LEG_ORDER.index(cfg.leg)  # ctrl runs FR, FL, HL, HR
            self.scale[2 * k:2 * k + 2] = 0.0 if self.name == "leg_disabled" else cfg.weak_factor
        self.payload = cfg.payload_factor if self.name == "payload" else 1.0
        self.noise = cfg.obs_noise_std if self.name == "obs_noise" else 0.0
        self.rng = np.random.default_rng([seed, round(smoothness * 1000), 0x4E4F49])

    def prepare(self, env: AntTaskEnv) -> None:
        if self.payload != 1.0:
            torso = mujoco.mj_name2id(env.model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
            env.model.body_mass[torso] *= self.payload
            env.model.body_inertia[torso] *= self.payload  # the same body, denser

    def controls(self, actions: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        return actions * self.scale if self.name in ("leg_disabled", "leg_weak") else actions

    def observe(self, obs: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        if self.noise == 0.0:
            return obs
        return obs + self.rng.normal(0.0, self.noise, size=obs.shape)


def _run_cell(policy: Policy, cfg: EvalConfig, seed_base: int, smoothness: float,
              replay_dir: Path | None, tick: Callable[[], None]) -> list[dict[str, Any]]:
    n = min(cfg.n_envs, cfg.episodes)
    envs = [make_env(policy.cfg, smoothness=smoothness) for _ in range(n)]
    cond = Condition(cfg, seed_base, smoothness)
    for e in envs:
        cond.prepare(e)
    episodes: list[dict[str, Any]] = []
    next_index = 0
    slot_index: list[int] = [-1] * n
    obs = np.zeros((n, policy.obs_dim))
    latent = np.zeros((n, LATENT_WIDTH))
    need_hl = np.zeros(n, dtype=bool)
    starts = np.zeros(n, dtype=bool)
    active = np.zeros(n, dtype=bool)
    rec = [Recording() for _ in range(n)]
    acc = [dict.fromkeys(("return", "return_low", "return_high", "power"), 0.0)
           for _ in range(n)]

    def start(i: int) -> None:
        nonlocal next_index
        if next_index >= cfg.episodes:
            active[i] = False
            return
        slot_index[i] = next_index
        seed = episode_seed(seed_base, smoothness, next_index)
        next_index += 1
        o, _ = envs[i].reset(seed=seed)
        obs[i] = o
        latent[i] = 0.0
        need_hl[i] = policy.high is not None
        starts[i] = True
        active[i] = True
        rec[i] = Recording(qpos=[envs[i].data.qpos.copy()])
        acc[i] = dict.fromkeys(("return", "return_low", "return_high", "power"), 0.0)
        acc[i]["seed"] = seed

    for i in range(n):
        start(i)
    while active.any():
        if policy.high is not None:
            ids = np.flatnonzero(need_hl & active)
            if ids.size:
                latent[ids] = policy.decide_high(cond.observe(obs), ids, starts,
                                                 cfg.deterministic)
                need_hl[ids] = False
                for j in ids.tolist():
                    rec[j].latent_t.append(len(rec[j].actions))
                    rec[j].latents.append(latent[j].copy())
        actions = cond.controls(policy.act_low(cond.observe(obs), latent, starts,
                                               cfg.deterministic))
        starts[:] = False
        for i in np.flatnonzero(active).tolist():
            env: AntTaskEnv = envs[i]
            o, _, term, trunc, info = env.step(actions[i])
            terms = np.array([info["reward_terms"][k] for k in R.TERM_NAMES])
            r_low = float((terms @ policy.low.rewards.T).sum())
            r_high = float((terms @ policy.high.rewards.T).sum()) if policy.high else 0.0
            a = acc[i]
            a["return_low"] += r_low
            a["return_high"] += r_high
            a["return"] += r_low + r_high
            a["power"] += info["power"]
            if cfg.record:
                rec[i].qpos.append(env.data.qpos.copy())
                rec[i].actions.append(actions[i].copy())
                rec[i].power.append(info["power"])
            obs[i] = o
            if policy.high is not None and info["hl_decision"]:
                need_hl[i] = True
            if term or trunc:
                ep = {
                    "smoothness": smoothness,
                    "index": slot_index[i],
                    "seed": int(a["seed"]),
                    "return": a["return"],
                    "return_low": a["return_low"],
                    "return_high": a["return_high"],
                    "power": a["power"],
                    "length": int(info["t"]),
                    "success": bool(info["success"]),
                    "fell": bool(info["fell"]),
                    "target_xy": [float(v) for v in info["target_xy"]],
                    "final_distance": float(info["distance"]),
                }
                if cfg.record and replay_dir is not None:
                    name = episode_file(smoothness, slot_index[i], cfg.condition)
                    rec[i].save(replay_dir / name, {
                        **ep, "version": REPLAY_VERSION, "task": policy.cfg.task,
                        "arch": policy.cfg.arch, "deterministic": cfg.deterministic,
                        "hl_period": policy.cfg.hl_period,
                        "condition": cfg.condition_params(),
                    })
                    ep["replay"] = name
                episodes.append(ep)
                tick()
                start(i)
    episodes.sort(key=lambda e: int(e["index"]))
    return episodes


def evaluate(run_dir: Path, config: EvalConfig, progress: bool = False,
             replay_dir: Path | None = None) -> dict[str, Any]:
    """Evaluate the latest checkpoint of ``run_dir``, or the one nearest ``config.step``;
    see the module docstring."""
    try:
        cfg = config.resolve()
    except ConfigError as exc:
        raise TrainingError(str(exc)) from None
    run_dir = Path(run_dir)
    path, _ = checkpoint_at(run_dir, cfg.step)
    policy = Policy(run_dir, min(cfg.n_envs, cfg.episodes), path)
    seed = run_evaluation_seed(policy.cfg) if cfg.seed is None else cfg.seed
    run = read_json(run_dir / RUN_FILE)
    th.manual_seed(seed)
    bar: Any = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=cfg.episodes * len(cfg.smoothness), unit="episode")

    def tick() -> None:
        if bar is not None:
            bar.update(1)

    terrains: dict[str, Any] = {}
    episodes: list[dict[str, Any]] = []
    try:
        for s in cfg.smoothness:
            eps = _run_cell(policy, cfg, seed, s, replay_dir, tick)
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
