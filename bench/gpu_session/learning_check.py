"""Dec learning check on the MuJoCo Warp backend (issue 14), as long as a time budget allows.

Trains one pack of 4 Dec runs (Task 1, the paper's hyperparameters, seeds 0-3) on
``--backend warp --device DEVICE`` until ``--seconds`` of wall time have passed or
``--steps`` physics steps per run are done, then prints the training success ratio
(mean and per seed) against physics steps per run, the end-to-end training throughput
(policy, PPO and physics together) and the C backend's curve for comparison. Goal
(issue 14): training success >= 0.9 by 1M physics steps per run (C: 0.99-1.00; its
curve: ~0.05 until 300k, 0.23 at 400k, 0.70 at 500k, 0.98 at 690k). The last line is one
JSON object naming the device.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from worker.config.train import TrainConfig
from worker.engine.pack import train_pack
from worker.sim.warp_env import CudaGraphError, WarpSettings, WarpVectorEnv

C_CURVE = {300_000: 0.05, 400_000: 0.23, 500_000: 0.70, 690_000: 0.98, 1_000_000: 0.99}
"""The C backend's Dec training success ratio (docs/benchmarks.md, separate runs)."""


def curves(dirs: list[Path]) -> tuple[list[dict[str, Any]], float]:
    """Per logged iteration: physics steps per run and each seed's success ratio; and the
    aggregate training physics steps/s (all runs, from the logged wall times)."""
    per_run = []
    for d in dirs:
        rows = [json.loads(x) for x in (d / "metrics.jsonl").read_text().splitlines()]
        per_run.append(rows)
    n = min(len(r) for r in per_run)
    out = []
    for k in range(n):
        ratios = [r[k]["metrics"].get("episode/success_ratio") for r in per_run]
        out.append({"steps": int(per_run[0][k]["step"]), "success": ratios})
    rates = [r[-1]["metrics"].get("steps_per_second", 0.0) for r in per_run if r]
    return out, float(sum(rates))


def graph_works(device: str) -> bool:
    """Whether the substeps' CUDA graph captures and replays here (said if not: the check
    then trains without it rather than not at all)."""
    if not device.startswith("cuda"):
        return True
    vec = WarpVectorEnv(8, task=1, settings=WarpSettings(device=device))
    try:
        vec.reset(list(range(8)))
        vec.step(np.zeros((8, 8)))
    except CudaGraphError as exc:
        print(f"CUDA graph failed; this check trains without it (--no-cuda-graph): {exc}")
        return False
    finally:
        vec.close()
    return True


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--device", default="cuda")
    p.add_argument("--seconds", type=float, default=240.0, help="wall-time budget")
    p.add_argument("--steps", type=int, default=1_000_000, help="physics steps per run")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2, 3])
    p.add_argument("--out", type=Path, default=Path("/tmp/hddrl-dec-warp"))
    p.add_argument("--no-cuda-graph", action="store_true")
    p.add_argument("--rollout", choices=["host", "device"], default="device",
                   help="the training rollout loop (default: device, batched over the runs)")
    p.add_argument("--batch-size", type=int, default=None,
                   help="override the paper's batch (for a quick pipeline check only)")
    p.add_argument("--summary-only", action="store_true",
                   help="only report the runs already in --out (after an interrupted check)")
    a = p.parse_args()
    if a.summary_only:
        found = sorted(a.out.glob("seed-*/metrics.jsonl"))
        report([f.parent for f in found], a.device, None, ["interrupted"] * len(found))
        return
    extra: dict[str, Any] = {} if a.batch_size is None else {
        "batch_size": a.batch_size, "minibatch_size": max(1, a.batch_size // 4)}
    if a.no_cuda_graph or not graph_works(a.device):
        extra["cuda_graph"] = False
    cfgs = [TrainConfig.from_dict({"task": 1, "arch": "dec", "seed": s, "total_steps": a.steps,
                                   "backend": "warp", "device": a.device,
                                   "rollout": a.rollout, **extra})
            for s in a.seeds]
    dirs = [a.out / f"seed-{s}" for s in a.seeds]
    t0 = time.perf_counter()

    def out_of_time() -> bool:
        return bool(time.perf_counter() - t0 > a.seconds)

    results = train_pack(cfgs, dirs, should_stop=[out_of_time] * len(cfgs))
    report(dirs, a.device, time.perf_counter() - t0, [r.status for r in results])


def report(dirs: list[Path], device: str, wall: float | None, statuses: list[str]) -> None:
    """The success table, the C curve and the last-line JSON of the runs in ``dirs``."""
    rows, rate = curves(dirs)
    took = "" if wall is None else f"{wall:.0f} s, "
    print(f"Dec pack of {len(dirs)} on warp/{device}: {took}statuses {statuses}, training "
          f"throughput {rate:,.0f} physics steps/s (all runs; policy, PPO and physics)")
    print(f"{'steps/run':>10}{'mean success':>14}  per seed")
    for row in rows:
        vals = [v for v in row["success"] if v is not None]
        row["mean"] = sum(vals) / len(vals) if vals else None
        cells = " ".join("  -  " if v is None else f"{v:.2f}" for v in row["success"])
        mean = "-" if row["mean"] is None else f"{row['mean']:.2f}"
        print(f"{row['steps']:>10}{mean:>14}  {cells}")
    print("C backend (separate Dec runs):",
          ", ".join(f"{k // 1000}k: {v:.2f}" for k, v in C_CURVE.items()))
    last_steps = int(rows[-1]["steps"]) if rows else 0
    last_mean: float | None = rows[-1]["mean"] if rows else None
    name = device
    try:
        import torch as th

        if device.startswith("cuda") and th.cuda.is_available():
            name = th.cuda.get_device_name(th.device(device))
    except Exception:  # the name is a label only
        pass
    graph = loop = None
    configs = sorted(Path(d) / "config.json" for d in dirs)
    if configs and configs[0].exists():
        stored = json.loads(configs[0].read_text())
        graph, loop = stored.get("cuda_graph"), stored.get("rollout", "host")
    print(json.dumps({"device": name, "backend": "warp", "arch": "dec", "runs": len(dirs),
                      "cuda_graph": graph, "rollout": loop,
                      "wall_s": None if wall is None else round(wall, 1),
                      "steps_per_run": last_steps, "final_mean_success": last_mean,
                      "goal_success_0_9_by_1M": (None if last_steps < 1_000_000
                                                 else bool((last_mean or 0.0) >= 0.9)),
                      "training_steps_per_s": round(rate, 1),
                      "curve": [{"steps": r["steps"], "mean": r["mean"]} for r in rows]}))

if __name__ == "__main__":
    main()
