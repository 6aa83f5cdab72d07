"""Evaluation speed (issue 10): episodes and environment steps per second of ``evaluate``.

Trains a tiny run (or takes ``--run-dir``), then evaluates ``--episodes`` episodes on one
terrain with each ``--n-envs`` value in the same invocation, and checks that every setting
drew the same episodes (seeds). Wall and process CPU seconds (on a loaded machine the CPU
time is the steadier figure). Prints a table and a last-line JSON.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path
from typing import Any

from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.evaluate import evaluate
from worker.engine.pack import train


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--run-dir", type=Path, default=None)
    ap.add_argument("--arch", default="dec")
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--smoothness", type=float, default=0.8)
    ap.add_argument("--n-envs", type=int, nargs="+", default=[1, 10])
    ap.add_argument("--deterministic", action="store_true")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = args.run_dir
        if run_dir is None:
            run_dir = Path(tmp) / "run"
            train(TrainConfig.from_dict({"task": 1, "arch": args.arch, "seed": 0,
                                         "total_steps": 2000, "batch_size": 1000,
                                         "minibatch_size": 250, "epochs": 1, "n_envs": 4}),
                  run_dir)
        rows: list[dict[str, Any]] = []
        seeds: list[list[int]] = []
        for n in args.n_envs:
            cfg = EvalConfig(episodes=args.episodes, smoothness=(args.smoothness,), n_envs=n,
                             seed=7, record=False, deterministic=args.deterministic)
            t0, c0 = time.perf_counter(), time.process_time()
            res = evaluate(run_dir, cfg)
            dt, cpu = time.perf_counter() - t0, time.process_time() - c0
            steps = sum(int(e["length"]) for e in res["episodes"])
            seeds.append([int(e["seed"]) for e in res["episodes"]])
            rows.append({"n_envs": n, "seconds": round(dt, 2), "cpu_seconds": round(cpu, 2),
                         "episodes_per_s": round(args.episodes / dt, 2),
                         "env_steps_per_s": round(steps / dt, 1), "env_steps": steps})
    print(f"{'n_envs':>7} {'seconds':>8} {'CPU s':>7} {'episodes/s':>11} {'env steps/s':>12}")
    for r in rows:
        print(f"{r['n_envs']:>7} {r['seconds']:>8} {r['cpu_seconds']:>7} "
              f"{r['episodes_per_s']:>11} {r['env_steps_per_s']:>12}")
    print(json.dumps({"rows": rows, "same_draws": all(s == seeds[0] for s in seeds),
                      "load": os.getloadavg()[0]}))


if __name__ == "__main__":
    main()
