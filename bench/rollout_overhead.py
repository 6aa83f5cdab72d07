"""The training rollout's own cost: host loop against the device-resident loop (issue 14).

For packs of 1, 4 and 16 runs (8 envs each; more with ``--packs``) it collects one batch
with each loop, ``PackRollout`` (numpy, run by run: ``rollout: host``) and
``DevicePackRollout`` (batched over the runs as torch tensors on the policy's device:
``rollout: device``), on the same backend in the same invocation, and prints the non-physics
time per env step (the collect's wall time minus the time spent stepping the envs,
end-of-batch work included), per run, and the ratio host / device. The physics is the C
MuJoCo backend by default (``--backend warp --device cuda`` on a GPU machine). On a CPU the
device loop's tensors are CPU tensors: the figures show the loop's structure (per-run cost
gone), not GPU figures. The last line is one JSON object naming the device.
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from functools import partial
from pathlib import Path
from typing import Any

import torch as th

from worker.config.train import TrainConfig
from worker.engine.build import make_env
from worker.engine.device_rollout import DevicePackRollout
from worker.engine.rollout import PackRollout
from worker.engine.trainer import Trainer
from worker.sim.backends import make_env_batch

ENVS_PER_RUN = 8


def measure(loop: str, runs: int, arch: str, steps: int, backend: str, device: str,
            tmp: Path) -> dict[str, float]:
    """Non-physics seconds per env step of one collect (after a warm-up collect)."""
    cfgs = [TrainConfig.from_dict({"task": 1, "arch": arch, "seed": s, "total_steps": 10**6,
                                   "batch_size": ENVS_PER_RUN * steps, "n_envs": ENVS_PER_RUN,
                                   "bootstrap_timeouts": True, "backend": backend,
                                   "device": device, "rollout": loop}).resolve()
            for s in range(runs)]
    trainers = [Trainer(c, tmp / f"{loop}{runs}-{c.seed}") for c in cfgs]
    vec = make_env_batch([partial(make_env, c) for c in cfgs for _ in range(ENVS_PER_RUN)],
                         backend, device)
    try:
        rr = [t.rollout for t in trainers]
        rollout: PackRollout
        if loop == "device":
            rollout = DevicePackRollout(rr, vec, ENVS_PER_RUN, steps, bootstrap=True)
            rollout.sync_timing = True  # queued policy work is not counted as physics
        else:
            rollout = PackRollout(rr, vec, ENVS_PER_RUN, steps)
        rollout.reset([t.seed_base for t in trainers])
        rollout.collect()  # warm-up (allocation, first kernels)
        t0 = time.perf_counter()
        rollout.collect()
        wall = time.perf_counter() - t0
        physics = rollout.physics_s
    finally:
        vec.close()
    other = (wall - physics) / steps
    return {"wall_s": wall, "physics_s": physics, "other_ms_per_step": 1e3 * other,
            "other_ms_per_run_step": 1e3 * other / runs}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--packs", type=int, nargs="*", default=[1, 4, 16])
    parser.add_argument("--arch", default="dec", help="a Task-1 architecture (dec, cd, ...)")
    parser.add_argument("--steps", type=int, default=64, help="env steps per collect")
    parser.add_argument("--backend", default="mujoco")
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--torch-threads", type=int, default=1)
    parser.add_argument("--budget-s", type=float, default=float("inf"),
                        help="start no further pack after this many seconds")
    args = parser.parse_args()
    th.set_num_threads(args.torch_threads)
    name = (th.cuda.get_device_name(th.device(args.device)) if args.device.startswith("cuda")
            else f"cpu ({platform.processor() or platform.machine()})")
    if not args.device.startswith("cuda"):
        print("CPU: the device loop runs on CPU tensors. These are NOT GPU figures.")
    print(f"device: {name}; backend {args.backend}; Task 1 {args.arch}; {ENVS_PER_RUN} envs "
          f"per run; one timed collect of {args.steps} env steps per loop and pack")
    print(f"{'runs':>5}{'host ms/step':>14}{'per run':>9}{'device ms/step':>16}"
          f"{'per run':>9}{'host/device':>13}")
    rows: list[dict[str, Any]] = []
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        for runs in args.packs:
            if time.perf_counter() - started > args.budget_s:
                print(f"(time budget of {args.budget_s:.0f} s spent: packs from {runs} runs "
                      "on are not measured)")
                break
            h = measure("host", runs, args.arch, args.steps, args.backend, args.device,
                        Path(tmp))
            d = measure("device", runs, args.arch, args.steps, args.backend, args.device,
                        Path(tmp))
            ratio = h["other_ms_per_step"] / max(d["other_ms_per_step"], 1e-9)
            rows.append({"runs": runs, "host": h, "device": d, "host_over_device": ratio})
            print(f"{runs:>5}{h['other_ms_per_step']:>14.2f}{h['other_ms_per_run_step']:>9.2f}"
                  f"{d['other_ms_per_step']:>16.2f}{d['other_ms_per_run_step']:>9.2f}"
                  f"{ratio:>13.2f}", flush=True)
    print(json.dumps({"device": name, "backend": args.backend, "arch": args.arch,
                      "steps": args.steps, "gpu": args.device.startswith("cuda"),
                      "packs": rows}))


if __name__ == "__main__":
    main()
