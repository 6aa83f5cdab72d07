"""Real episodes for the replay and viewer tests: recorded in the real env with the
engine's replay writer, stored through the worker protocol."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx
import mujoco
import numpy as np

from tests.backend.server import ProtocolWorker, create_run
from worker.replay import REPLAY_VERSION, Recording, live_name
from worker.sim.envs import AntTaskEnv


@dataclass
class Recorded:
    path: Path
    env: AntTaskEnv
    """The env that played the episode (its model holds the episode's terrain)."""
    xpos: np.ndarray
    """(frames, bodies, 3): the simulator's body positions at every recorded frame."""
    xquat: np.ndarray
    meta: dict[str, Any]


def record_episode(out: Path, task: int, smoothness: float, seed: int, steps: int,
                   index: int = 0) -> Recorded:
    """Random actions for ``steps`` environment steps; a decision every 5 steps."""
    env = AntTaskEnv(task=task, smoothness=smoothness)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    probe = mujoco.MjData(env.model)

    def bodies() -> tuple[np.ndarray, np.ndarray]:
        # After mj_step, data.xpos lags qpos by one integration: pose the exact state.
        probe.qpos[:] = env.data.qpos
        mujoco.mj_kinematics(env.model, probe)
        return probe.xpos[1:].copy(), probe.xquat[1:].copy()

    rec = Recording(qpos=[env.data.qpos.copy()])
    poses = [bodies()]
    info: dict[str, Any] = {}
    for t in range(steps):
        if t % 5 == 0:
            rec.latent_t.append(t)
            rec.latents.append(rng.uniform(-1, 1, 8))
        action = rng.uniform(-1, 1, 8)
        _, _, term, trunc, info = env.step(action)
        rec.qpos.append(env.data.qpos.copy())
        rec.actions.append(action)
        rec.power.append(info["power"])
        poses.append(bodies())
        if term or trunc:
            break
    meta = {"smoothness": smoothness, "index": index, "seed": seed, "return": 1.5,
            "success": bool(info["success"]), "fell": bool(info["fell"]),
            "length": int(info["t"]), "target_xy": [float(v) for v in env.target_xy],
            "version": REPLAY_VERSION, "task": task, "arch": "cen", "deterministic": False,
            "hl_period": 5}
    path = out / f"task{task}_s{smoothness:.2f}_seed{seed}.npz"
    rec.save(path, meta)
    return Recorded(path, env, np.stack([p[0] for p in poses]),
                    np.stack([p[1] for p in poses]), meta)


def claim_own(client: httpx.Client, run: dict[str, Any], kind: str = "train") -> dict[str, Any]:
    """Claim jobs until the one of ``run`` (other modules' runs may be queued first)."""
    w = ProtocolWorker(client, "replays")
    while (job := w.claim()) is not None:
        if job["run"]["id"] == run["id"] and job["kind"] == kind:
            return job
    raise AssertionError(f"no {kind} job of run {run['id']} to claim")


def upload_live(client: httpx.Client, job: dict[str, Any], slot: int, rec: Recorded) -> None:
    r = ProtocolWorker(client).upload(job, live_name(slot), rec.path.read_bytes(),
                                      kind="replay", step=400 * (slot + 1))
    assert r.status_code == 201, r.text


def live_run(client: httpx.Client, task: int,
             recordings: list[Recorded]) -> tuple[dict[str, Any], dict[str, Any]]:
    """A training run (and its claimed job) that uploaded ``recordings`` as live replays."""
    run = create_run(client, task=task, seed=9000 + task)
    job = claim_own(client, run)
    for k, rec in enumerate(recordings):
        upload_live(client, job, k, rec)
    return run, job
