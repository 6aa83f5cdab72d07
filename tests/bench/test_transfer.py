"""bench/transfer.py end to end at a tiny budget: a Task-1 source, its Task-2 transfer and
scratch runs, paired evaluation, curves and movement statistics. Run as a user runs it (a
script in a process of its own; its last line is the JSON summary): tests import no bench."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]


def test_transfer_bench_tiny(tmp_path: Path) -> None:
    out = tmp_path / "t"
    done = subprocess.run([
        sys.executable, "bench/transfer.py",
        "--steps", "2400", "--source-steps", "400", "--batch-size", "400",
        "--minibatch-size", "64", "--epochs", "1", "--n-envs", "2", "--episodes", "2",
        "--smoothness", "1.0", "--window", "1200", "--jobs", "1", "--out", str(out)],
        cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)}, capture_output=True, text=True,
        timeout=540)
    assert done.returncode == 0, done.stderr[-4000:]
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    # The transfer run loaded the source's low level; the scratch run did not.
    cfg = json.loads((out / "transfer" / "config.json").read_text())
    assert cfg["llc_from"] == str(out / "source")
    assert json.loads((out / "scratch" / "config.json").read_text())["llc_from"] is None
    for name in ("transfer", "scratch"):
        part = summary[name]
        # Where random-policy episodes end (falls) depends on the CPU's floating-point path;
        # what holds everywhere: the time limit (1000 steps per env, 2 envs) ends an episode
        # by 2000 physics steps, and the curve has a point exactly for the windows whose
        # iterations finished episodes.
        ended = [json.loads(line)["step"] for line in
                 (out / name / "metrics.jsonl").read_text().splitlines()
                 if "episode/success_ratio" in json.loads(line)["metrics"]]
        assert ended and min(ended) <= 2000
        assert [c["to_step"] for c in part["curve"]] == sorted(
            {-(-s // 1200) * 1200 for s in ended})
        assert all(0.0 <= c["success"] <= 1.0 for c in part["curve"])
        ev = part["eval"]["1.0"]
        assert 0.0 <= ev["success_ratio"] <= 1.0 and 0.0 <= ev["fell_ratio"] <= 1.0
        # Movement comes from the replays: a robot that took 1000 random-ish steps moved.
        assert ev["path_m"] > 0.0 and ev["displacement_m"] <= ev["path_m"] + 1e-9
        assert np.isfinite(ev["progress_m"])
    # Paired: both runs faced the same draws.
    draws = [[(e["seed"], e["target_xy"]) for e in
              json.loads((out / f"{n}_eval.json").read_text())["episodes"]]
             for n in ("transfer", "scratch")]
    assert draws[0] == draws[1]
    assert summary["steps"] == 2400
