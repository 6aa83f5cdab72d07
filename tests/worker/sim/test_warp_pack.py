"""A short pack trains end to end on the MuJoCo Warp backend (Warp's CPU device)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from worker.cli import main
from worker.config.train import TrainConfig, pack_key
from worker.engine.inspect import describe
from worker.engine.pack import train_pack
from worker.errors import ConfigError, TrainingError
from worker.sim import warp_env as W

pytestmark = pytest.mark.slow

TINY = {"task": 1, "arch": "dec", "batch_size": 12, "minibatch_size": 6, "epochs": 1,
        "n_envs": 2, "bootstrap_timeouts": True}


def test_backend_is_part_of_the_config() -> None:
    old = TrainConfig.from_dict({"task": 1, "arch": "dec"}).resolve()  # an old config.json
    assert (old.backend, old.device) == ("mujoco", "cpu")
    warp = TrainConfig.from_dict({"task": 1, "arch": "dec", "backend": "warp"}).resolve()
    assert pack_key(warp) != pack_key(old)  # other physics: never one pack
    on_gpu = TrainConfig.from_dict({"task": 1, "arch": "dec", "backend": "warp",
                                    "device": "cuda"}).resolve()
    assert pack_key(on_gpu) == pack_key(warp)  # the device only changes the speed
    with pytest.raises(ConfigError, match="cpu only"):
        TrainConfig.from_dict({"task": 1, "arch": "dec", "device": "cuda"}).resolve()
    with pytest.raises(ConfigError, match="backend must be one of"):
        TrainConfig.from_dict({"task": 1, "arch": "dec", "backend": "mjx"}).resolve()


@pytest.mark.skipif(W.available() is not None, reason=str(W.available()))
def test_a_short_pack_trains_on_warp_cpu(tmp_path: Path) -> None:
    cfgs = [TrainConfig.from_dict({**TINY, "seed": s, "total_steps": 24, "backend": "warp"})
            for s in (0, 1)]
    dirs = [tmp_path / f"s{s}" for s in (0, 1)]
    results = train_pack(cfgs, dirs)
    assert [(r.status, r.steps) for r in results] == [("finished", 24)] * 2
    for d in dirs:
        stored = json.loads((d / "config.json").read_text())
        assert (stored["backend"], stored["device"]) == ("warp", "cpu")
        lines = [json.loads(x) for x in (d / "metrics.jsonl").read_text().splitlines()]
        assert [x["step"] for x in lines] == [12, 24]
        assert describe(d)["steps"] == 24
    first = [json.loads((d / "metrics.jsonl").read_text().splitlines()[0]) for d in dirs]
    assert first[0]["metrics"] != first[1]["metrics"]  # the seeds differ
    # Resume on Warp; a C MuJoCo resume of a Warp run is refused.
    longer = [TrainConfig.from_dict({**TINY, "seed": s, "total_steps": 36, "backend": "warp"})
              for s in (0, 1)]
    assert [r.steps for r in train_pack(longer, dirs)] == [36, 36]
    with pytest.raises(TrainingError, match="backend"):
        train_pack([TrainConfig.from_dict({**TINY, "seed": 0, "total_steps": 48})], dirs[:1])


@pytest.mark.skipif(W.available() is not None, reason=str(W.available()))
def test_cli_trains_a_pack_on_warp(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "pack"
    code = main(["train", "--task", "1", "--arch", "cen", "--seeds", "3", "4", "--steps", "12",
                 "--batch-size", "12", "--minibatch-size", "6", "--epochs", "1", "--n-envs", "2",
                 "--backend", "warp", "--device", "cpu", "--out", str(out), "--no-progress"])
    assert code == 0
    for seed in (3, 4):
        stored = json.loads((out / f"seed-{seed}" / "config.json").read_text())
        assert (stored["backend"], stored["device"], stored["seed"]) == ("warp", "cpu", seed)
    assert main(["train", "--task", "1", "--arch", "cen", "--device", "cuda", "--out",
                 str(tmp_path / "x")]) != 0
    assert "cpu only" in capsys.readouterr().err
