"""Packs on one GPU: aggregate physics steps/s of the MuJoCo Warp backend (issue 14).

For packs of 1, 10, 60 and 190 runs of 8 envs each (all worlds of one batched
simulation, Task 1, flat ground as in training), it times env steps with random actions
(5 substeps, observations, rewards, terminations, auto-resets) two ways: ``step`` (the
batch copied to the host once, as the trainer uses it today) and ``step_tensors``
(actions and results stay on the device: the ceiling of a device-resident rollout). It
prints the step latency, the aggregate physics (env) steps/s, the ratio against one C
MuJoCo run of 8 envs measured in the same invocation, and the projected wall time of the
paper's Task-1 table (60 runs: 2 flat architectures x 10 seeds x 40M steps, 4
hierarchical x 10 x 33.3M) and of the whole study (190 runs, ~36M steps each).
Projections count physics only (the policy and PPO updates are not in them). Goals on
one H100: Task-1 table <= 4 h (about 150k steps/s aggregate), whole study <= 12 h.

Without a CUDA device it runs a tiny version on Warp's CPU device (packs of 1 and 2, a
few steps) and says so: those figures are not GPU figures. The last line is one JSON
object naming the device.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from functools import partial
from typing import Any

import numpy as np
import torch as th

from worker.sim import constants as C
from worker.sim.envs import AntTaskEnv
from worker.sim.vector import SerialVectorEnv
from worker.sim.warp_env import CudaGraphError, WarpSettings, WarpVectorEnv, warp_modules

ENVS_PER_RUN = 8
TASK1_STEPS = 2 * 10 * 40_000_000 + 4 * 10 * 40_000_000 * 5 // 6
"""The Task-1 table: cen, dec at 40M; cc, cd, dd, dc at 40M x 5/6; 10 seeds each."""
STUDY_RUNS = 190
STUDY_STEPS = STUDY_RUNS * 36_000_000


def time_steps(vec: Any, n: int, steps: int, warmup: int, seed: int = 0) -> list[float]:
    """Seconds per env step of ``vec`` (n envs) with random actions, after a warm-up."""
    rng = np.random.default_rng(seed)
    vec.reset(list(range(n)))
    for _ in range(warmup):
        vec.step(rng.uniform(-1, 1, size=(n, C.NU)))
    out = []
    for _ in range(steps):
        a = rng.uniform(-1, 1, size=(n, C.NU))
        t0 = time.perf_counter()
        vec.step(a)
        out.append(time.perf_counter() - t0)
    return out


def time_device_steps(vec: WarpVectorEnv, n: int, steps: int, warmup: int,
                      seed: int = 0) -> list[float]:
    """As :func:`time_steps` through ``step_tensors``: actions drawn on the device, the
    results left there (each step ends when the device is idle)."""
    gen = th.Generator(device=vec.task.device).manual_seed(seed)
    dev = vec.task.device

    def one() -> None:
        a = th.rand((n, C.NU), generator=gen, device=dev, dtype=th.float64) * 2 - 1
        vec.step_tensors(a)
        if dev.type == "cuda":
            th.cuda.synchronize(dev)

    for _ in range(warmup):
        one()
    out = []
    for _ in range(steps):
        t0 = time.perf_counter()
        one()
        out.append(time.perf_counter() - t0)
    return out


def hours(steps: float, rate: float) -> float:
    return steps / rate / 3600.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--device", default="auto", help="auto (cuda if present), cpu, cuda")
    parser.add_argument("--packs", type=int, nargs="*", default=None,
                        help="runs per pack (default 1 10 60 190; CPU: 1 2)")
    parser.add_argument("--steps", type=int, default=None, help="timed env steps per pack")
    parser.add_argument("--warmup", type=int, default=None)
    parser.add_argument("--budget-s", type=float, default=float("inf"),
                        help="start no further pack after this many seconds")
    parser.add_argument("--no-cuda-graph", action="store_true",
                        help="launch the substeps' kernels one by one (no CUDA graph)")
    args = parser.parse_args()

    wp, _ = warp_modules(WarpSettings())
    device = args.device
    if device == "auto":
        device = "cuda" if wp.is_cuda_available() else "cpu"
    tiny = device == "cpu"
    packs = args.packs or ([1, 2] if tiny else [1, 10, 60, 190])
    steps = args.steps or (5 if tiny else 200)
    warmup = args.warmup if args.warmup is not None else (2 if tiny else 20)
    name = (wp.get_device(device).name if device.startswith("cuda")
            else f"cpu ({platform.processor() or platform.machine()})")
    if tiny:
        print("No CUDA device: tiny CPU version on Warp's CPU device. These are NOT GPU figures.")
    print(f"device: {name}; Task 1, flat ground, {ENVS_PER_RUN} envs per run, {steps} timed "
          f"env steps per pack after {warmup} warm-up steps")

    c_env = SerialVectorEnv([partial(AntTaskEnv, task=1) for _ in range(ENVS_PER_RUN)])
    c_times = time_steps(c_env, ENVS_PER_RUN, max(steps, 200), 10)
    c_rate = ENVS_PER_RUN / float(np.median(c_times))
    c_env.close()
    print(f"baseline: one C MuJoCo run (8 envs, one process): {c_rate:,.0f} physics steps/s")

    rows = []
    print("step: batch to the host once (as training uses it); device: step_tensors, "
          "everything left on the device")
    print(f"{'runs':>6}{'worlds':>8}{'build s':>9}{'median ms':>11}{'p90 ms':>9}"
          f"{'steps/s':>12}{'x C run':>9}{'device ms':>11}{'device st/s':>13}")
    graph = device != "cpu" and not args.no_cuda_graph
    started = time.perf_counter()
    for runs in packs:
        if time.perf_counter() - started > args.budget_s:
            print(f"(time budget of {args.budget_s:.0f} s spent: packs from {runs} runs on "
                  "are not measured)")
            break
        n = runs * ENVS_PER_RUN
        t0 = time.perf_counter()
        vec = WarpVectorEnv(n, task=1, settings=WarpSettings(device=device, cuda_graph=graph))
        build = time.perf_counter() - t0
        try:
            ts = time_steps(vec, n, steps, warmup)
        except CudaGraphError as exc:  # said, and measured without it from here on
            print(f"CUDA graph failed, measuring without it from now on: {exc}")
            graph = False
            vec.close()
            vec = WarpVectorEnv(n, task=1, settings=WarpSettings(device=device,
                                                                 cuda_graph=False))
            ts = time_steps(vec, n, steps, warmup)
        td = time_device_steps(vec, n, steps, warmup)
        vec.close()
        med, p90, dmed = (float(np.median(ts)), float(np.percentile(ts, 90)),
                          float(np.median(td)))
        rate, drate = n / med, n / dmed
        rows.append({"runs": runs, "worlds": n, "build_s": round(build, 2),
                     "latency_ms_median": round(1e3 * med, 2),
                     "latency_ms_p90": round(1e3 * p90, 2), "steps_per_s": round(rate, 1),
                     "ratio_vs_c_run": round(rate / c_rate, 3),
                     "device_latency_ms_median": round(1e3 * dmed, 2),
                     "device_steps_per_s": round(drate, 1), "cuda_graph": graph})
        print(f"{runs:>6}{n:>8}{build:>9.1f}{1e3 * med:>11.1f}{1e3 * p90:>9.1f}"
              f"{rate:>12,.0f}{rate / c_rate:>9.2f}{1e3 * dmed:>11.1f}{drate:>13,.0f}",
              flush=True)

    by_runs = {r["runs"]: r["steps_per_s"] for r in rows}
    by_runs_dev = {r["runs"]: r["device_steps_per_s"] for r in rows}
    best = max(by_runs, key=by_runs.__getitem__)
    task1_from = 60 if 60 in by_runs else best  # the table runs as one pack of 60
    study_from = STUDY_RUNS if STUDY_RUNS in by_runs else best
    proj = {"task1_table_steps": TASK1_STEPS,
            "task1_table_h": round(hours(TASK1_STEPS, by_runs[task1_from]), 2),
            "task1_rate_from_runs": task1_from, "study_steps": STUDY_STEPS,
            "study_h": round(hours(STUDY_STEPS, by_runs[study_from]), 2),
            "study_rate_from_runs": study_from,
            "task1_table_h_device": round(hours(TASK1_STEPS, by_runs_dev[task1_from]), 2),
            "study_h_device": round(hours(STUDY_STEPS, by_runs_dev[study_from]), 2),
            "c_run_task1_table_h": round(hours(TASK1_STEPS, c_rate), 1)}
    print(f"projected physics-only wall time: Task-1 table {proj['task1_table_h']:.1f} h "
          f"(pack of {proj['task1_rate_from_runs']}; goal <= 4 h on an H100), whole study "
          f"{proj['study_h']:.1f} h (pack of {proj['study_rate_from_runs']}; goal <= 12 h); "
          f"one C run at a time: {proj['c_run_task1_table_h']:.0f} h for the table")
    print(f"device-resident ceiling (step_tensors): Task-1 table "
          f"{proj['task1_table_h_device']:.1f} h, whole study {proj['study_h_device']:.1f} h")
    if tiny:
        print("(tiny CPU version: projections from CPU figures, for the pipeline only)")
    print(json.dumps({"device": name, "backend": "warp", "cpu_tiny_version": tiny,
                      "cuda_graph": graph,
                      "c_run_steps_per_s": round(c_rate, 1), "packs": rows, **proj}))


if __name__ == "__main__":
    main()
