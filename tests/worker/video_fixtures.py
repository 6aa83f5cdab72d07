"""Real episodes for the video tests: random actions in the real env, saved with the
engine's replay writer."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from worker.replay import REPLAY_VERSION, Recording
from worker.sim.envs import AntTaskEnv


def record(path: Path, steps: int, *, task: int = 1, smoothness: float = 0.6, seed: int = 3,
           action_seed: int = 0) -> dict[str, Any]:
    """An episode of exactly ``steps`` environment steps of the draw (task, smoothness,
    seed); ``action_seed`` varies the robot's random actions. Returns its meta."""
    env = AntTaskEnv(task=task, smoothness=smoothness)
    env.reset(seed=seed)
    rng = np.random.default_rng(action_seed)
    rec = Recording(qpos=[env.data.qpos.copy()])
    for _ in range(steps):
        action = rng.uniform(-1, 1, 8)
        *_, info = env.step(action)
        rec.qpos.append(env.data.qpos.copy())
        rec.actions.append(action)
        rec.power.append(info["power"])
    meta = {"version": REPLAY_VERSION, "task": task, "arch": "cen", "smoothness": smoothness,
            "seed": seed, "index": 0, "length": steps, "return": 0.0, "success": False,
            "fell": False, "target_xy": [float(v) for v in env.target_xy]}
    rec.save(path, meta)
    return meta
