"""Learning check: Task 1, Dec and C_D, 1M physics steps, 2 seeds (issue 3).

Trains each (architecture, seed) with the spec's hyperparameters, prints the success-ratio
curve every ~100k steps and a final evaluation (100 episodes on flat ground, stochastic).
The reference reached ~1.0 success within ~1M steps for Dec (spec 10.4). The last line
is one JSON object. Runs in parallel processes (``--jobs``), or with ``--pack`` the seeds
of each architecture as one pack (``train_pack``: one process, batched learners).
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.evaluate import evaluate
from worker.engine.pack import train, train_pack


def run_one(arch: str, seed: int, steps: int, out: Path, episodes: int) -> dict[str, Any]:
    run_dir = out / f"{arch}_seed{seed}"
    train(TrainConfig(task=1, arch=arch, seed=seed, total_steps=steps), run_dir)
    return _result(arch, seed, run_dir, episodes)


def run_pack(arch: str, seeds: list[int], steps: int, out: Path,
             episodes: int) -> list[dict[str, Any]]:
    dirs = [out / f"{arch}_pack" / f"seed-{s}" for s in seeds]
    train_pack([TrainConfig(task=1, arch=arch, seed=s, total_steps=steps) for s in seeds], dirs)
    return [_result(arch, s, d, episodes) for s, d in zip(seeds, dirs, strict=True)]


def _result(arch: str, seed: int, run_dir: Path, episodes: int) -> dict[str, Any]:
    curve = []
    for line in (run_dir / "metrics.jsonl").read_text().splitlines():
        rec = json.loads(line)
        m = rec["metrics"]
        if "episode/success_ratio" in m:
            curve.append((rec["step"], m["episode/success_ratio"], m.get("episode/return")))
    ev = evaluate(run_dir, EvalConfig(episodes=episodes, smoothness=(1.0,), record=False))
    return {"arch": arch, "seed": seed, "curve": curve, "eval": ev["terrains"]["1.0"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--steps", type=int, default=1_000_000)
    p.add_argument("--archs", nargs="+", default=["dec", "cd"])
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--out", type=Path, default=Path("runs/bench_learning"))
    p.add_argument("--pack", action="store_true",
                   help="train the seeds of each architecture as one pack")
    a = p.parse_args()
    if a.pack:
        results = [r for arch in a.archs
                   for r in run_pack(arch, a.seeds, a.steps, a.out, a.episodes)]
    else:
        jobs = [(arch, seed) for arch in a.archs for seed in a.seeds]
        with ProcessPoolExecutor(a.jobs) as pool:
            results = list(pool.map(run_one, *zip(*jobs, strict=True),
                                    [a.steps] * len(jobs), [a.out] * len(jobs),
                                    [a.episodes] * len(jobs)))
    summary: dict[str, Any] = {}
    for r in results:
        name = f"{r['arch']}_seed{r['seed']}"
        print(f"== {name}: success ratio during training (step: ratio, return)")
        stride = max(1, len(r["curve"]) // 10)
        for step, ratio, ret in r["curve"][::stride] + r["curve"][-1:]:
            print(f"   {step:>9d}: {ratio:.3f}  {ret if ret is None else round(ret, 1)}")
        ev = r["eval"]
        print(f"   final eval (flat, {ev['episodes']} episodes): "
              f"success {ev['success_ratio']:.3f}, "
              f"return {ev['return_mean']:.1f} ({ev['return_std']:.1f})")
        summary[name] = {"final_train_success": r["curve"][-1][1] if r["curve"] else None,
                         "eval_success": ev["success_ratio"], "eval_return": ev["return_mean"]}
    summary["steps"] = a.steps
    summary["pack"] = a.pack
    print(json.dumps(summary))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
