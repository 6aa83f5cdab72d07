"""Time of one GroupedPPO.train() against stock SB3 PPO.train() on the same data.

16,000 transitions, minibatch 128, 10 epochs, [64, 64] tanh actor and critic.
G = 1 (a central policy: 33 inputs, 8 actions) is compared with one SB3 PPO
on the same sizes; G = 4 (leg controllers: 9 inputs, 2 actions each) with one
and with four SB3 PPOs (four separate learners is the work it replaces).
The recurrent variant (no SB3 counterpart) is timed for information on a
Task-3 high-level batch: G = 1, 3,200 decisions (16,000 physics steps / 5).
Prints a table; the last line is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

import gymnasium
import numpy as np
import torch as th
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv

from worker.agents.ppo.learner import GroupedPPO
from worker.agents.ppo.recurrent import (
    GroupedRecurrentActorCriticPolicy,
    GroupedRecurrentRolloutBuffer,
)
from worker.agents.ppo.settings import PPOSettings

N_ENVS = 8
STEPS_PER_ENV = 2000  # 16,000 transitions
MINIBATCH = 128
EPOCHS = 10


class _BoxEnv(gymnasium.Env[np.ndarray, np.ndarray]):
    """Spaces only; SB3 needs an env to build PPO, the buffer is filled directly."""

    def __init__(self, obs_dim: int, act_dim: int) -> None:
        self.obs_dim = obs_dim
        self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, (obs_dim,), np.float32)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (act_dim,), np.float32)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        return np.zeros(self.obs_dim, np.float32), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        return np.zeros(self.obs_dim, np.float32), 0.0, False, False, {}


def sb3_time(obs_dim: int, act_dim: int, rng: np.random.Generator) -> float:
    """Seconds of one stock PPO.train() on 16,000 random transitions."""
    env = DummyVecEnv([lambda: _BoxEnv(obs_dim, act_dim) for _ in range(N_ENVS)])
    model = PPO(
        "MlpPolicy",
        env,
        n_steps=STEPS_PER_ENV,
        batch_size=MINIBATCH,
        n_epochs=EPOCHS,
        device="cpu",
        seed=0,
    )
    model.set_logger(Logger(folder=None, output_formats=[]))
    buf = model.rollout_buffer
    shape = (STEPS_PER_ENV, N_ENVS)
    buf.observations[:] = rng.normal(size=(*shape, obs_dim))
    buf.actions[:] = rng.normal(size=(*shape, act_dim))
    buf.rewards[:] = rng.normal(size=shape)
    buf.values[:] = rng.normal(size=shape)
    buf.log_probs[:] = rng.normal(size=shape) - act_dim
    buf.episode_starts[:] = rng.random(shape) < 0.01
    buf.pos, buf.full = STEPS_PER_ENV, True
    buf.compute_returns_and_advantage(th.zeros(N_ENVS), np.zeros(N_ENVS, dtype=bool))
    t0 = time.perf_counter()
    model.train()
    return time.perf_counter() - t0


def grouped_time(
    g: int,
    obs_dim: int,
    act_dim: int,
    rng: np.random.Generator,
    steps: int = STEPS_PER_ENV,
    recurrent: bool = False,
) -> float:
    """Seconds of one GroupedPPO.train() on ``steps`` x 8 random transitions per group."""
    settings = PPOSettings(minibatch_size=MINIBATCH, n_epochs=EPOCHS, recurrent=recurrent)
    learner = GroupedPPO(g, obs_dim, act_dim, N_ENVS, steps, settings, seed=0)
    buf = learner.rollout_buffer
    policy = learner.policy
    states = (
        policy.initial_state(N_ENVS)
        if isinstance(policy, GroupedRecurrentActorCriticPolicy)
        else None
    )
    envs = np.arange(N_ENVS)
    for _ in range(steps):
        args = (
            envs,
            rng.normal(size=(N_ENVS, g, obs_dim)),
            rng.normal(size=(N_ENVS, g, act_dim)),
            rng.normal(size=(N_ENVS, g)),
            rng.normal(size=(N_ENVS, g)) - act_dim,
            rng.random(N_ENVS) < 0.01,
        )
        if isinstance(buf, GroupedRecurrentRolloutBuffer):
            buf.add(*args, lstm_states=states)
        else:
            buf.add(*args)
        buf.set_outcome(envs, rng.normal(size=(N_ENVS, g)), rng.random(N_ENVS) < 0.01)
    buf.compute_returns_and_advantage(np.zeros((N_ENVS, g)), np.zeros(N_ENVS, dtype=bool))
    t0 = time.perf_counter()
    learner.train()
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0: default)")
    args = parser.parse_args()
    if args.threads:
        th.set_num_threads(args.threads)
    rng = np.random.default_rng(0)
    times: dict[str, list[float]] = {k: [] for k in ("sb3_33x8", "sb3_9x2", "g1", "g4")}
    # Interleave repeats so drift in machine load hits all cases alike; keep the best.
    for _ in range(args.repeats):
        times["sb3_33x8"].append(sb3_time(33, 8, rng))
        times["g1"].append(grouped_time(1, 33, 8, rng))
        times["sb3_9x2"].append(sb3_time(9, 2, rng))
        times["g4"].append(grouped_time(4, 9, 2, rng))
    best = {k: min(v) for k, v in times.items()}
    best["recurrent_hlc"] = grouped_time(1, 15, 8, rng, steps=400, recurrent=True)
    results = {f"{k}_s": round(v, 3) for k, v in best.items()}
    results["g1_over_sb3"] = round(best["g1"] / best["sb3_33x8"], 3)
    results["g4_over_sb3"] = round(best["g4"] / best["sb3_9x2"], 3)
    results["g4_over_4x_sb3"] = round(best["g4"] / (4 * best["sb3_9x2"]), 3)
    results["torch_threads"] = th.get_num_threads()
    print(f"{'case':<34}{'seconds':>10}")
    print(f"{'SB3 PPO.train, 33 in / 8 out':<34}{best['sb3_33x8']:>10.3f}")
    print(f"{'GroupedPPO G=1, 33 in / 8 out':<34}{best['g1']:>10.3f}")
    print(f"{'SB3 PPO.train, 9 in / 2 out':<34}{best['sb3_9x2']:>10.3f}")
    print(f"{'GroupedPPO G=4, 9 in / 2 out':<34}{best['g4']:>10.3f}")
    print(f"{'recurrent G=1, 3,200 decisions':<34}{best['recurrent_hlc']:>10.3f}")
    print(
        f"ratios: G=1/SB3 {results['g1_over_sb3']}, G=4/SB3 {results['g4_over_sb3']}, "
        f"G=4/(4 x SB3) {results['g4_over_4x_sb3']}"
    )
    print(json.dumps(results))


if __name__ == "__main__":
    main()
