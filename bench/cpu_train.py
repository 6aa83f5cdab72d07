"""Training throughput against what the physics alone can do on the same cores (issue 27).

In one invocation: the physics alone (raw ``mj_step`` x FRAME_SKIP for the envs of one run on
the task's terrain, no Python env, in as many threads as training uses; once before and once
after the training runs, and once in one thread), then a run alone and a pack of R runs
(paper hyperparameters: batch 16,000, minibatch 128, 10 epochs, 8 envs per run), each timed
over its iterations only (``metrics.jsonl``: environment construction excluded), with where an
iteration's time goes (physics, the rest of collection, the update).

Goal: a run alone and a pack of 4 both at >= 0.7x the physics-only throughput. Prints a table;
the last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from worker.config.train import TrainConfig
from worker.engine.build import make_env
from worker.engine.pack import train_pack
from worker.sim import constants as C
from worker.sim.vector import available_cpus


def physics_sps(cfg: TrainConfig, steps_per_env: int, threads: int) -> float:
    """Env steps/s of raw physics for ``cfg.n_envs`` envs in ``threads`` threads (contiguous
    blocks, as training's thread pool), random actions, no resets."""
    envs = [make_env(cfg) for _ in range(cfg.n_envs)]
    for i, env in enumerate(envs):
        env.reset(seed=cfg.seed + i)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(steps_per_env, cfg.n_envs, C.NU))
    bounds = np.linspace(0, len(envs), threads + 1).round().astype(int)

    def run(lo: int, hi: int) -> None:
        for t in range(steps_per_env):
            for i in range(lo, hi):
                m, d = envs[i].model, envs[i].data
                d.ctrl[:] = actions[t, i]
                for _ in range(C.FRAME_SKIP):
                    mujoco.mj_step(m, d)

    with ThreadPoolExecutor(threads) as pool:
        t0 = time.perf_counter()
        list(pool.map(run, bounds[:-1], bounds[1:]))
        wall = time.perf_counter() - t0
    return steps_per_env * cfg.n_envs / wall


def train_sps(cfg: TrainConfig, runs: int, root: Path) -> dict[str, float]:
    """Aggregate steps/s of a pack of ``runs`` (1: a run alone) over its iterations, and the
    seconds per iteration of physics, the rest of collection and the update."""
    cfgs = [TrainConfig.from_dict({**cfg.to_dict(), "seed": s}) for s in range(runs)]
    dirs = [root / f"pack{runs}" / f"seed-{s}" for s in range(runs)]
    train_pack(cfgs, dirs)
    recs = [json.loads(x) for x in (dirs[0] / "metrics.jsonl").read_text().splitlines()]
    n = len(recs)
    part = {k: sum(r["metrics"][k] for r in recs) / n
            for k in ("time/collect_s", "time/physics_s", "time/train_s")}
    steps = runs * int(cfg.total_steps or 0)
    return {
        "sps": steps / float(recs[-1]["wall_time"]),
        "physics_s": part["time/physics_s"],
        "collect_rest_s": part["time/collect_s"] - part["time/physics_s"],
        "update_s": part["time/train_s"],
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--arch", default="dec")
    p.add_argument("--task", type=int, default=1)
    p.add_argument("--batch-size", type=int, default=16_000)
    p.add_argument("--minibatch-size", type=int, default=128)
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--n-envs", type=int, default=8)
    p.add_argument("--iterations", type=int, default=1, help="iterations per run")
    p.add_argument("--pack", type=int, default=4, help="runs in the pack (0: no pack)")
    p.add_argument("--physics-steps", type=int, default=1000,
                   help="physics-only steps per env in each physics measurement")
    a = p.parse_args()
    cfg = TrainConfig.from_dict({
        "task": a.task, "arch": a.arch, "seed": 0, "total_steps": a.batch_size * a.iterations,
        "batch_size": a.batch_size, "minibatch_size": a.minibatch_size, "epochs": a.epochs,
        "n_envs": a.n_envs})
    threads = min(available_cpus(), a.n_envs)
    load0 = os.getloadavg()[0]
    res: dict[str, Any] = {}
    res["physics_before_sps"] = physics_sps(cfg, a.physics_steps, threads)
    res["physics_1thread_sps"] = physics_sps(cfg, a.physics_steps, 1)
    sizes = [1] + ([a.pack] if a.pack > 1 else [])
    with tempfile.TemporaryDirectory() as tmp:
        for r in sizes:
            for k, v in train_sps(cfg, r, Path(tmp)).items():
                res[f"r{r}_{k}"] = v
    res["physics_after_sps"] = physics_sps(cfg, a.physics_steps, threads)
    phys = (res["physics_before_sps"] + res["physics_after_sps"]) / 2
    res["physics_sps"] = phys
    res["thread_scaling"] = phys / res["physics_1thread_sps"]
    for r in sizes:
        res[f"r{r}_ratio"] = res[f"r{r}_sps"] / phys
    load1 = os.getloadavg()[0]
    print(f"{a.arch}, task {a.task}, batch {a.batch_size}, minibatch {a.minibatch_size}, "
          f"{a.epochs} epochs, {a.n_envs} envs per run, {a.iterations} iteration(s), "
          f"{threads} physics threads; load average {load0:.1f} -> {load1:.1f}")
    print(f"physics alone: {res['physics_before_sps']:.0f} (before), "
          f"{res['physics_after_sps']:.0f} (after) steps/s in {threads} threads; "
          f"{res['physics_1thread_sps']:.0f} in one ({res['thread_scaling']:.2f}x)")
    print(f"{'runs':>5}{'steps/s':>10}{'x physics':>11}{'physics s':>11}"
          f"{'collect rest s':>16}{'update s':>10}   (seconds per iteration)")
    for r in sizes:
        print(f"{r:>5}{res[f'r{r}_sps']:>10.0f}{res[f'r{r}_ratio']:>11.2f}"
              f"{res[f'r{r}_physics_s']:>11.2f}{res[f'r{r}_collect_rest_s']:>16.2f}"
              f"{res[f'r{r}_update_s']:>10.2f}")
    out = {k: round(v, 3) for k, v in res.items()}
    out.update(arch=a.arch, task=a.task, batch_size=a.batch_size, iterations=a.iterations,
               n_envs=a.n_envs, threads=threads, load_before=round(load0, 2),
               load_after=round(load1, 2),
               goal_ratio_ge_0_7=bool(all(res[f"r{r}_ratio"] >= 0.7 for r in sizes)))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
