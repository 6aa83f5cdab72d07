"""bench/train_throughput.py end to end at a tiny budget, run as a user runs it (a script in
a process of its own; its last line is the JSON summary)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]


def test_train_throughput_bench_tiny() -> None:
    done = subprocess.run([
        sys.executable, "bench/train_throughput.py", "--batch-size", "128",
        "--minibatch-size", "64", "--epochs", "1", "--n-envs", "2", "--iterations", "1",
        "--archs", "dec", "cd"],
        cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True, text=True,
        timeout=300)
    assert done.returncode == 0, done.stderr[-4000:]
    out = json.loads(done.stdout.strip().splitlines()[-1])
    # The baseline is the mean of the stock runs before and after ours.
    assert out["stock_sps"] == pytest.approx(
        (out["stock_before_sps"] + out["stock_after_sps"]) / 2, abs=0.2)
    for arch in ("dec", "cd"):
        assert out[f"{arch}_sps"] > 0
        assert out[f"{arch}_ratio"] == pytest.approx(out[f"{arch}_sps"] / out["stock_sps"],
                                                     rel=0.01)
    assert out["min_ratio"] == min(out["dec_ratio"], out["cd_ratio"])
