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
from worker.run.replay import REPLAY_VERSION, Recording, live_name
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
                   index: int = 0, actions_seed: int | None = None) -> Recorded:
    """Random actions (seeded by ``actions_seed``, default ``seed``) for ``steps``
    environment steps; a decision every 5 steps."""
    env = AntTaskEnv(task=task, smoothness=smoothness)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed if actions_seed is None else actions_seed)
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
    path = out / f"task{task}_s{smoothness:.2f}_seed{seed}_{actions_seed}.npz"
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


def trained_with_replay(client: httpx.Client, replay: Path, seed: int
                        ) -> tuple[dict[str, Any], int]:
    """A run trained through the worker protocol with ``replay`` as its one live replay: the
    run and the replay's id."""
    run = create_run(client, seed=seed)
    job = claim_own(client, run)
    w = ProtocolWorker(client)
    r = w.upload(job, live_name(0), replay.read_bytes(), kind="replay", step=1)
    assert r.status_code == 201, r.text
    w.complete_training(job)
    return run, int(client.get(f"/api/runs/{run['id']}/replays").json()[0]["id"])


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


def watch_of(client: httpx.Client, out: Path, archs: tuple[str, ...] = ("dec", "cd"),
             steps: tuple[int, ...] = (60, 40), task: int = 1, smoothness: float = 0.8,
             seed: int = 7, fulfil: bool = True) -> dict[str, Any]:
    """A watch of finished runs (one per architecture) whose rollouts a protocol worker
    plays: random actions on the watch's draw, ``steps`` long each. ``fulfil=False``: the
    watch as queued; :func:`fulfil_watch` plays it later."""
    w = ProtocolWorker(client, "watch")
    runs = []
    for k, arch in enumerate(archs):
        run = create_run(client, task=task, arch=arch, seed=7000 + k)
        w.complete_training(claim_own(client, run))
        runs.append(run)
    r = client.post("/api/watch", json={"runs": [x["id"] for x in runs],
                                        "smoothness": smoothness, "seed": seed})
    assert r.status_code == 201, r.text
    watch: dict[str, Any] = r.json()
    return fulfil_watch(client, out, watch, steps) if fulfil else watch


def fulfil_watch(client: httpx.Client, out: Path, watch: dict[str, Any],
                 steps: tuple[int, ...]) -> dict[str, Any]:
    """Play a queued watch's rollouts as its evaluation jobs, through the worker protocol."""
    from worker.engine.evaluate import episode_seed

    w = ProtocolWorker(client, "watch")
    s = watch["smoothness"]
    seed = episode_seed(watch["seed"], s, watch["episode"])
    for k, entry in enumerate(watch["runs"]):
        job = claim_own(client, {"id": entry["run_id"]}, kind="evaluate")
        rec = record_episode(out, watch["task"], s, seed=seed, steps=steps[k],
                             actions_seed=100 + k)
        name = f"evaluations/{job['evaluation_id']}/s{s:.2f}_ep0000.npz"
        assert w.upload(job, name, rec.path.read_bytes(), kind="replay").status_code == 201
        episode = {key: rec.meta[key] for key in ("smoothness", "index", "return", "success",
                                                  "length", "fell")}
        r = w.finish(job, "succeeded", result={"terrains": {str(s): {"episodes": 1}},
                                               "episodes": [{**episode, "power": 2.0 + k}]})
        assert r.status_code == 200, r.text
    ready: dict[str, Any] = client.get(f"/api/watch/{watch['id']}").json()
    assert ready["state"] == "ready", ready
    return ready
