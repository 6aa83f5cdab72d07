"""Aggregate training throughput of packs against separate processes (issue 10).

Dec, Task 1, paper hyperparameters (batch 16,000, minibatch 128, 10 epochs, 8 envs per run).
For each pack size R: one ``hddrl train --seeds 0 .. R-1`` process against R separate
``hddrl train --seed k`` processes, as many at a time as this process may use CPUs, in the
same invocation and with the same arguments. Both sides are timed the same way: wall clock
of the processes (start-up included), and the iterations alone (from ``metrics.jsonl``).
Goal: a pack of 4 at >= 1.5x the separate processes on a 2-core machine. Prints a table, where
a pack's time goes (physics, inference and bookkeeping, update) and a last-line JSON.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from worker.sim.vector import available_cpus


def _argv(args: argparse.Namespace, out: Path, seeds: list[int]) -> list[str]:
    seed_args = ["--seeds", *map(str, seeds)] if len(seeds) > 1 or args.force_pack else [
        "--seed", str(seeds[0])]
    return [sys.executable, "-m", "worker.cli", "train", "--task", "1", "--arch", args.arch,
            *seed_args, "--steps", str(args.batch_size * args.iterations),
            "--batch-size", str(args.batch_size), "--minibatch-size", str(args.minibatch_size),
            "--epochs", str(args.epochs), "--n-envs", str(args.n_envs), "--no-progress",
            "--out", str(out)]


def _metrics(run_dir: Path) -> list[dict[str, Any]]:
    lines = (run_dir / "metrics.jsonl").read_text().splitlines()
    return [json.loads(x) for x in lines]


def _run(argvs: list[list[str]], at_once: int) -> float:
    """Run the commands, ``at_once`` at a time; wall seconds."""
    t0 = time.perf_counter()
    pending = list(argvs)
    running: list[subprocess.Popen[bytes]] = []
    while pending or running:
        while pending and len(running) < at_once:
            running.append(subprocess.Popen(pending.pop(0), stdout=subprocess.DEVNULL))
        running[0].wait()
        if running[0].returncode != 0:
            raise SystemExit(f"a training process failed ({running[0].returncode})")
        running = [p for p in running if p.poll() is None]
    return time.perf_counter() - t0


def measure(args: argparse.Namespace, r: int, root: Path, cpus: int) -> dict[str, Any]:
    seeds = list(range(r))
    steps = r * args.batch_size * args.iterations
    pack_dir = root / f"pack{r}"
    pack_wall = _run([_argv(args, pack_dir, seeds)], 1)
    dirs = [pack_dir / f"seed-{s}" for s in seeds] if r > 1 or args.force_pack else [pack_dir]
    recs = _metrics(dirs[0])
    pack_iter = recs[-1]["wall_time"]
    parts = {k: sum(x["metrics"][k] for x in recs)
             for k in ("time/collect_s", "time/physics_s", "time/train_s")}
    sep_dirs = [root / f"sep{r}_{s}" for s in seeds]
    sep_wall = _run([_argv(args, d, [s]) for s, d in zip(seeds, sep_dirs, strict=True)], cpus)
    # The iterations of the separate runs, in waves of `cpus` processes at a time.
    times = [_metrics(d)[-1]["wall_time"] for d in sep_dirs]
    sep_iter = sum(max(times[k:k + cpus]) for k in range(0, r, cpus))
    return {
        "runs": r,
        "pack_sps": steps / pack_wall, "separate_sps": steps / sep_wall,
        "ratio": sep_wall / pack_wall,
        "pack_iter_sps": steps / pack_iter, "separate_iter_sps": steps / sep_iter,
        "iter_ratio": sep_iter / pack_iter,
        "physics_s": parts["time/physics_s"],
        "inference_s": parts["time/collect_s"] - parts["time/physics_s"],
        "update_s": parts["time/train_s"],
    }


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--sizes", type=int, nargs="+", default=[1, 2, 4, 8])
    p.add_argument("--arch", default="dec")
    p.add_argument("--batch-size", type=int, default=16_000)
    p.add_argument("--minibatch-size", type=int, default=128)
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--n-envs", type=int, default=8)
    p.add_argument("--iterations", type=int, default=1, help="iterations per run")
    p.add_argument("--force-pack", action="store_true",
                   help="run a pack of 1 through --seeds as well (default: --seed)")
    a = p.parse_args()
    cpus = available_cpus()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for r in a.sizes:
            rows.append(measure(a, r, Path(tmp), cpus))
    print(f"{a.arch}, batch {a.batch_size}, minibatch {a.minibatch_size}, {a.epochs} epochs, "
          f"{a.n_envs} envs per run, {a.iterations} iteration(s) per run, {cpus} CPUs "
          f"(load average {os.getloadavg()[0]:.1f})")
    print(f"{'runs':>5}{'pack st/s':>11}{'separate':>10}{'x':>7}{'iter x':>8}"
          f"{'physics s':>11}{'inference s':>13}{'update s':>10}")
    for x in rows:
        print(f"{x['runs']:>5}{x['pack_sps']:>11.0f}{x['separate_sps']:>10.0f}"
              f"{x['ratio']:>7.2f}{x['iter_ratio']:>8.2f}{x['physics_s']:>11.1f}"
              f"{x['inference_s']:>13.1f}{x['update_s']:>10.1f}")
    out = {f"r{x['runs']}_{k}": round(v, 3) for x in rows for k, v in x.items() if k != "runs"}
    out.update(cpus=cpus, arch=a.arch, batch_size=a.batch_size, iterations=a.iterations)
    if 4 in a.sizes:
        out["goal_pack4_ratio_ge_1_5"] = bool(out["r4_ratio"] >= 1.5)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
