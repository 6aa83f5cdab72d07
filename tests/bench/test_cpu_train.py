"""bench/cpu_train.py end to end at a tiny budget, run as a user runs it (a script in a
process of its own; its last line is the JSON summary)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]


def test_cpu_train_bench_tiny() -> None:
    done = subprocess.run([
        sys.executable, "bench/cpu_train.py", "--batch-size", "200", "--minibatch-size", "50",
        "--epochs", "1", "--n-envs", "2", "--pack", "2", "--physics-steps", "20"],
        cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True, text=True,
        timeout=300)
    assert done.returncode == 0, done.stderr[-4000:]
    out = json.loads(done.stdout.strip().splitlines()[-1])
    for key in ("physics_sps", "physics_1thread_sps", "r1_sps", "r2_sps"):
        assert out[key] > 0, key
    # A ratio is a run's steps/s over the physics alone, both measured here.
    assert out["r2_ratio"] == pytest.approx(out["r2_sps"] / out["physics_sps"], rel=0.01)
    for r in (1, 2):
        parts = [out[f"r{r}_{k}"] for k in ("physics_s", "collect_rest_s", "update_s")]
        assert all(p >= 0 for p in parts) and parts[0] > 0
    assert isinstance(out["goal_ratio_ge_0_7"], bool)
