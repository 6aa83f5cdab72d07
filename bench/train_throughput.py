"""Training throughput of every architecture against stock SB3 PPO("MlpPolicy").

Same task (hddrl/Navigate-v0), hyperparameters (batch, minibatch, epochs, lr) and number of
environments, in the same run (the baseline before and after ours). Goals: every
architecture >= 1.0x the stock baseline (issue 3), >= 1.3x (issue 27). Prints a table; the
last line is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import torch as th
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env

import worker.sim  # noqa: F401
from worker.agents.architectures import ARCH_CODES
from worker.config.train import TrainConfig
from worker.engine.pack import train


def stock_sps(steps: int, batch: int, minibatch: int, epochs: int, n_envs: int,
              threads: int) -> float:
    th.set_num_threads(threads)
    env = make_vec_env("hddrl/Navigate-v0", n_envs=n_envs, seed=0)
    model = PPO("MlpPolicy", env, n_steps=batch // n_envs, batch_size=minibatch,
                n_epochs=epochs, learning_rate=3e-4, gamma=0.99, gae_lambda=0.95,
                clip_range=0.2, ent_coef=0.0, vf_coef=0.5, max_grad_norm=0.5,
                policy_kwargs={"net_arch": {"pi": [64, 64], "vf": [64, 64]},
                               "activation_fn": th.nn.Tanh},
                seed=0, device="cpu", verbose=0)
    t0 = time.perf_counter()
    model.learn(total_timesteps=steps)
    return steps / (time.perf_counter() - t0)


def ours_sps(arch: str, steps: int, batch: int, minibatch: int, epochs: int, n_envs: int,
             threads: int) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        cfg = TrainConfig.from_dict({
            "task": 1, "arch": arch, "seed": 0, "total_steps": steps, "batch_size": batch,
            "minibatch_size": minibatch, "epochs": epochs, "n_envs": n_envs,
            "torch_threads": threads})
        train(cfg, Path(tmp) / "run")
        # Collection + update time of the iterations, as the stock timing covers learn()
        # only (environment construction excluded on both sides).
        last = (Path(tmp) / "run" / "metrics.jsonl").read_text().splitlines()[-1]
        return steps / float(json.loads(last)["wall_time"])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--batch-size", type=int, default=16_000)
    p.add_argument("--minibatch-size", type=int, default=128)
    p.add_argument("--epochs", type=int, default=10)
    p.add_argument("--n-envs", type=int, default=8)
    p.add_argument("--iterations", type=int, default=2)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--archs", nargs="+", default=list(ARCH_CODES))
    a = p.parse_args()
    steps = a.batch_size * a.iterations
    args = (steps, a.batch_size, a.minibatch_size, a.epochs, a.n_envs, a.threads)
    load0 = os.getloadavg()[0]
    # The baseline before and after ours (the machine's load drifts): ratios use the mean.
    before = stock_sps(*args)
    ours = {arch: ours_sps(arch, *args) for arch in a.archs}
    after = stock_sps(*args)
    base = (before + after) / 2
    print(f"load average {load0:.1f} -> {os.getloadavg()[0]:.1f}")
    print(f"{'architecture':<14}{'steps/s':>10}{'x stock':>10}")
    print(f"{'stock SB3':<14}{base:>10.0f}{1.0:>10.2f}   ({before:.0f} before, {after:.0f} after)")
    results: dict[str, float] = {"stock_sps": round(base, 1),
                                 "stock_before_sps": round(before, 1),
                                 "stock_after_sps": round(after, 1)}
    for arch, sps in ours.items():
        results[f"{arch}_sps"] = round(sps, 1)
        results[f"{arch}_ratio"] = round(sps / base, 3)
        print(f"{arch:<14}{sps:>10.0f}{sps / base:>10.2f}")
    results["min_ratio"] = min(v for k, v in results.items() if k.endswith("_ratio"))
    results.update(batch_size=a.batch_size, iterations=a.iterations, n_envs=a.n_envs,
                   threads=a.threads, load_before=round(load0, 2),
                   load_after=round(os.getloadavg()[0], 2))
    print(json.dumps(results))


if __name__ == "__main__":
    main()
