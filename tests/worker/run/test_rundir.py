"""Checkpoints load without running code; older run directories keep working."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch as th

from worker.cli import main
from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.evaluate import evaluate
from worker.engine.inspect import describe
from worker.engine.pack import train
from worker.errors import CheckpointError
from worker.run.rundir import CHECKPOINT, load_checkpoint

TINY = {"batch_size": 120, "minibatch_size": 32, "epochs": 1, "n_envs": 2}


def _cfg(arch: str = "cd", steps: int = 120, **kw: object) -> TrainConfig:
    return TrainConfig.from_dict({"task": 1, "arch": arch, "seed": 1, "total_steps": steps,
                                  **TINY, **kw})


class _Exploit:
    """Pickles to a call of os.mkdir: unpickling it runs code."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self) -> tuple[Any, ...]:
        return (os.mkdir, (str(self.marker),))


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("src") / "run"
    train(_cfg(), out)
    return out


def _copy(src: Path, dst: Path) -> Path:
    dst.mkdir(parents=True)
    for name in ("config.json", "run.json", "metrics.jsonl"):
        (dst / name).write_bytes((src / name).read_bytes())
    (dst / "checkpoints").mkdir()
    return dst


def test_code_in_a_checkpoint_is_never_run(run: Path, tmp_path: Path,
                                           capsys: pytest.CaptureFixture[str]) -> None:
    bad = _copy(run, tmp_path / "bad")
    marker = tmp_path / "pwned"
    ckpt = load_checkpoint(run)
    ckpt["levels"]["low"]["obs_rms"] = {"mean": _Exploit(marker), "var": 1, "count": 1}
    th.save(ckpt, bad / CHECKPOINT)
    commands = [
        ["inspect", str(bad)],
        ["evaluate", str(bad), "--episodes", "1", "--out", str(tmp_path / "e.json"),
         "--no-replays", "--no-progress"],
        ["train", "--task", "1", "--arch", "cd", "--seed", "1", "--steps", "240",
         "--batch-size", "120", "--minibatch-size", "32", "--epochs", "1", "--n-envs", "2",
         "--out", str(bad), "--no-progress"],
    ]
    for argv in commands:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "refused" in err and "Traceback" not in err, err
        assert not marker.exists()
    t2 = TrainConfig.from_dict({**_cfg("cd").to_dict(), "task": 2, "llc_from": str(bad)})
    with pytest.raises(CheckpointError, match="refused"):
        train(t2, tmp_path / "t2")
    assert not marker.exists()
    assert json.loads((bad / "run.json").read_text())["steps"] == 120  # nothing overwritten


@pytest.mark.parametrize("content", [b"", b"not a checkpoint", b"PK\x03\x04 torn zip"])
def test_foreign_files_are_one_line_errors(run: Path, tmp_path: Path, content: bytes) -> None:
    bad = _copy(run, tmp_path / "bad")
    (bad / CHECKPOINT).write_bytes(content)
    with pytest.raises(CheckpointError, match=r"unreadable|refused") as info:
        describe(bad)
    assert "\n" not in str(info.value)


def test_a_checkpoint_of_another_shape_is_refused(run: Path, tmp_path: Path) -> None:
    other = tmp_path / "cen"
    train(_cfg("cen"), other)
    bad = _copy(run, tmp_path / "bad")
    (bad / CHECKPOINT).write_bytes((other / CHECKPOINT).read_bytes())
    with pytest.raises(CheckpointError, match="does not fit"):
        describe(bad)
    th.save({"version": 99, "levels": {}}, bad / CHECKPOINT)
    with pytest.raises(CheckpointError, match="not an hddrl checkpoint"):
        describe(bad)


def _as_version_1(ckpt: dict[str, Any]) -> dict[str, Any]:
    """The layout written before version 2: numpy arrays, flat config."""
    out = {**ckpt, "version": 1, "levels": {}}
    for name, state in ckpt["levels"].items():
        rms = state["obs_rms"]
        out["levels"][name] = {
            **state,
            "obs_rms": {"mean": rms["mean"].numpy(), "var": rms["var"].numpy(),
                        "count": float(rms["count"])},
            "kl_coeff": state["kl_coeff"].numpy(), "trainable": state["trainable"].numpy(),
        }
    return out


def test_version_1_run_directories_still_work(run: Path, tmp_path: Path) -> None:
    old = _copy(run, tmp_path / "old")
    ckpt = _as_version_1(load_checkpoint(run))
    assert isinstance(ckpt["levels"]["low"]["obs_rms"]["mean"], np.ndarray)
    th.save(ckpt, old / CHECKPOINT)
    flat = json.loads((run / "config.json").read_text())
    flat.update(flat.pop("ppo"))
    flat["epochs"] = flat.pop("n_epochs")
    for k in ("adam_eps", "hidden", "recurrent", "lstm_size", "seq_len"):
        flat.pop(k)
    (old / "config.json").write_text(json.dumps(flat))
    assert describe(old)["controllers"] == describe(run)["controllers"]
    res = evaluate(old, EvalConfig(episodes=1, smoothness=(1.0,), n_envs=1, record=False))
    assert res["terrains"]
    result = train(_cfg(steps=240), old)  # resumes from the version-1 checkpoint
    assert result.steps == 240 and load_checkpoint(old)["version"] == 2
