"""Transfer check (issue 13): Task 2 with a frozen, transferred Task-1 low level against the
same architecture trained from scratch, at one budget.

Trains the two Task-2 runs (``--arch``, default C_D) for ``--steps`` physics steps each
(``hddrl train`` semantics: a run directory that exists is resumed), evaluates both on the
same draws (``--eval-seed``, paired) on each terrain, and prints

* the training success ratio and return per window of ``--window`` steps (means over the
  iterations ending in the window),
* the evaluation table (success ratio, return, power of successful episodes),
* how the robots move in the evaluation episodes (from the replays): mean displacement and
  path length, progress towards the target, and the fall ratio. These tell a low level that
  walks but is not steered yet from one that does not walk.

The reference's C_D_TL success rises only from about 5M steps (spec 10.4), so 2M steps
shows whether the pipeline works, not the final number. The Task-1 source is ``--source``
(a finished Task-1 run of the same architecture) or, without it, trained here for
``--source-steps``. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.evaluate import evaluate
from worker.engine.pack import train


def _train(cfg: TrainConfig, run_dir: Path) -> str:
    train(cfg, run_dir)
    return str(run_dir)


def curve(run_dir: Path, window: int) -> list[dict[str, float]]:
    """Training success ratio and return, mean per window of ``window`` physics steps."""
    rows = []
    for line in (run_dir / "metrics.jsonl").read_text().splitlines():
        rec = json.loads(line)
        m = rec["metrics"]
        if "episode/success_ratio" in m:
            rows.append((int(rec["step"]), m["episode/success_ratio"], m.get("episode/return",
                                                                           0.0)))
    out = []
    for lo in range(0, rows[-1][0] + 1 if rows else 0, window):
        w = [r for r in rows if lo < r[0] <= lo + window]
        if w:
            out.append({"to_step": lo + window, "success": float(np.mean([r[1] for r in w])),
                        "return": float(np.mean([r[2] for r in w]))})
    return out


def movement(result: dict[str, Any], replay_dir: Path) -> dict[str, dict[str, float]]:
    """Per terrain: mean displacement, path length, progress to the target (m), falls."""
    by: dict[str, list[tuple[float, float, float, float]]] = {}
    for ep in result["episodes"]:
        with np.load(replay_dir / ep["replay"]) as z:
            xy = np.asarray(z["qpos"][:, :2], dtype=np.float64)
        target = np.asarray(ep["target_xy"])
        progress = float(np.linalg.norm(target - xy[0]) - np.linalg.norm(target - xy[-1]))
        path = float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum())
        by.setdefault(f"{float(ep['smoothness']):.1f}", []).append(
            (float(np.linalg.norm(xy[-1] - xy[0])), path, progress, float(ep["fell"])))
    return {s: {"displacement_m": float(np.mean([r[0] for r in rows])),
                "path_m": float(np.mean([r[1] for r in rows])),
                "progress_m": float(np.mean([r[2] for r in rows])),
                "fell_ratio": float(np.mean([r[3] for r in rows]))}
            for s, rows in by.items()}


def main(argv: list[str] | None = None) -> dict[str, Any]:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--arch", default="cd", help="a hierarchical architecture")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--steps", type=int, default=2_000_000, help="per Task-2 run")
    p.add_argument("--source", type=Path, default=None,
                   help="a finished Task-1 run of --arch (default: trained here)")
    p.add_argument("--source-steps", type=int, default=3_000_000)
    p.add_argument("--batch-size", type=int, default=None,
                   help="physics steps per iteration (default: the spec's 16,000)")
    p.add_argument("--minibatch-size", type=int, default=None, help="default: the spec's")
    p.add_argument("--epochs", type=int, default=None, help="default: the spec's")
    p.add_argument("--n-envs", type=int, default=None, help="default: 8")
    p.add_argument("--episodes", type=int, default=100)
    p.add_argument("--smoothness", type=float, nargs="+", default=[1.0, 0.8, 0.6])
    p.add_argument("--eval-seed", type=int, default=12345,
                   help="the draws both runs are evaluated on (paired)")
    p.add_argument("--window", type=int, default=250_000)
    p.add_argument("--jobs", type=int, default=2, help="train the two runs side by side")
    p.add_argument("--out", type=Path, default=Path("runs/bench_transfer"))
    a = p.parse_args(argv)

    small = {k: v for k, v in (("batch_size", a.batch_size), ("minibatch_size",
             a.minibatch_size), ("epochs", a.epochs), ("n_envs", a.n_envs)) if v is not None}
    base = TrainConfig.from_dict({"task": 2, "arch": a.arch, "seed": a.seed,
                                  "total_steps": a.steps, **small})
    source = a.source
    if source is None:
        source = a.out / "source"
        t1 = replace(base, task=1, total_steps=a.source_steps)
        _train(t1, source)
    runs = {"transfer": replace(base, llc_from=str(source)), "scratch": base}
    dirs = {name: a.out / name for name in runs}
    with ProcessPoolExecutor(max(1, a.jobs)) as pool:
        list(pool.map(_train, runs.values(), dirs.values()))

    summary: dict[str, Any] = {"arch": a.arch, "seed": a.seed, "steps": a.steps,
                               "source": str(source), "eval_seed": a.eval_seed}
    for name, run_dir in dirs.items():
        replays = a.out / f"{name}_replays"
        ev = evaluate(run_dir, EvalConfig(episodes=a.episodes, smoothness=tuple(a.smoothness),
                                          seed=a.eval_seed, n_envs=min(10, a.episodes)),
                      replay_dir=replays)
        (a.out / f"{name}_eval.json").write_text(json.dumps(ev, indent=1))
        moves = movement(ev, replays)
        summary[name] = {"curve": curve(run_dir, a.window), "eval": {
            s: {"success_ratio": t["success_ratio"], "return_mean": t["return_mean"],
                "power_success_mean": t["power_success_mean"], **moves[f"{float(s):.1f}"]}
            for s, t in ev["terrains"].items()}}
        print(f"== {name} ({run_dir}): training success / return per {a.window:,} steps")
        for c in summary[name]["curve"]:
            print(f"   to {c['to_step']:>10,d}: {c['success']:.3f}  {c['return']:.4f}")
        for s, e in summary[name]["eval"].items():
            power = e["power_success_mean"]
            print(f"   eval s={s}: success {e['success_ratio']:.2f}, return "
                  f"{e['return_mean']:.4f}, power/success "
                  f"{'-' if power is None else f'{power:.0f}'}, displacement "
                  f"{e['displacement_m']:.2f} m, path {e['path_m']:.1f} m, progress "
                  f"{e['progress_m']:+.2f} m, fell {e['fell_ratio']:.2f}")
    print(json.dumps(summary))
    sys.stdout.flush()
    return summary


if __name__ == "__main__":
    main()
