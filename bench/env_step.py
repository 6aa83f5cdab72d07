"""Env steps per second against a raw mj_step loop on the same compiled model.

Goal (issue 2): env / raw >= 0.9, and a reset with a fresh terrain in <= 20 ms.
Prints a table; the last line is one JSON object with the figures.
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium
import mujoco
import numpy as np

import worker.sim  # noqa: F401
from worker.sim import constants as C
from worker.sim.constants import TASK_IDS
from worker.sim.envs import AntTaskEnv


def raw_rate(env: AntTaskEnv, actions: np.ndarray) -> float:
    """Environment-equivalent steps/s of a bare Python loop of mj_step calls."""
    m, d = env.model, env.data
    env.reset(seed=0)
    t0 = time.perf_counter()
    for a in actions:
        d.ctrl[:] = a
        for _ in range(C.FRAME_SKIP):
            mujoco.mj_step(m, d)
    return len(actions) / (time.perf_counter() - t0)


def env_rate(env: AntTaskEnv, actions: np.ndarray) -> float:
    env.reset(seed=0)
    t0 = time.perf_counter()
    for a in actions:
        _, _, term, trunc, _ = env.step(a)
        if term or trunc:
            env.reset()
    return len(actions) / (time.perf_counter() - t0)


def reset_ms(task: int, smoothness: float, n: int) -> float:
    env = gymnasium.make(TASK_IDS[task], smoothness=smoothness, resample_terrain=True).unwrapped
    env.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(n):
        env.reset()
    return 1000 * (time.perf_counter() - t0) / n


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--resets", type=int, default=50)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(args.steps, C.NU))
    results: dict[str, float] = {}
    print(f"{'case':<28}{'raw steps/s':>14}{'env steps/s':>14}{'ratio':>8}")
    for task in (1, 3):
        for s in (1.0, 0.6):
            env = gymnasium.make(TASK_IDS[task], smoothness=s).unwrapped
            assert isinstance(env, AntTaskEnv)
            # Interleave repeats so drift in machine load hits both sides alike.
            raws, envs = [], []
            for _ in range(args.repeats):
                raws.append(raw_rate(env, actions))
                envs.append(env_rate(env, actions))
            raw, ours = max(raws), max(envs)
            key = f"task{task}_s{s}"
            results[f"{key}_raw_sps"] = round(raw, 1)
            results[f"{key}_env_sps"] = round(ours, 1)
            results[f"{key}_ratio"] = round(ours / raw, 3)
            print(f"{key:<28}{raw:>14.0f}{ours:>14.0f}{ours / raw:>8.3f}")
    for task, s in ((1, 0.6), (2, 0.8), (3, 0.6)):
        ms = reset_ms(task, s, args.resets)
        results[f"reset_fresh_terrain_ms_task{task}_s{s}"] = round(ms, 2)
        print(f"reset with fresh terrain, task {task}, s={s}: {ms:.2f} ms")
    results["min_ratio"] = min(v for k, v in results.items() if k.endswith("_ratio"))
    results["max_reset_ms"] = max(v for k, v in results.items() if k.startswith("reset_"))
    print(json.dumps(results))


if __name__ == "__main__":
    main()
