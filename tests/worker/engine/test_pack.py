"""Packs: R runs trained together in one process, each independent of its pack-mates."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch as th

from worker.cli import main
from worker.config.train import TrainConfig
from worker.engine.inspect import describe
from worker.engine.pack import train, train_pack
from worker.errors import TrainingError
from worker.run.rundir import CHECKPOINT, load_checkpoint

pytestmark = pytest.mark.slow

TINY = {"batch_size": 120, "minibatch_size": 32, "epochs": 2, "n_envs": 3,
        "bootstrap_timeouts": True}


def _cfg(arch: str, seed: int, task: int = 1, steps: int = 120, **kw: object) -> TrainConfig:
    return TrainConfig.from_dict({"task": task, "arch": arch, "seed": seed,
                                  "total_steps": steps, **TINY, **kw})


def _metrics(run_dir: Path) -> list[dict[str, float]]:
    lines = (run_dir / "metrics.jsonl").read_text().splitlines()
    return [json.loads(x)["metrics"] for x in lines]


EPISODE_KEYS = ("episodes", "episode/return", "episode/length", "episode/success_ratio")


@pytest.mark.parametrize(("arch", "task"), [("dec", 1), ("cen", 1), ("cd", 1), ("dd", 3)])
def test_a_run_collects_the_same_alone_and_in_a_pack(tmp_path: Path, arch: str,
                                                     task: int) -> None:
    # Task 1: 320 steps per env, past the time limit of 300 (episodes end in the batch).
    kw = {"batch_size": 960} if task == 1 else {}
    steps = 960 if task == 1 else 120
    alone = tmp_path / "alone"
    train(_cfg(arch, 1, task, steps, **kw), alone)
    dirs = [tmp_path / f"p{s}" for s in (0, 1, 2)]
    results = train_pack([_cfg(arch, s, task, steps, **kw) for s in (0, 1, 2)], dirs)
    assert [r.status for r in results] == ["finished"] * 3
    a, b = _metrics(alone)[0], _metrics(dirs[1])[0]
    for key in EPISODE_KEYS:
        assert a.get(key) == b.get(key), key
    if task == 1:
        assert a["episodes"] >= 3
        assert a["episode/return"] != _metrics(dirs[0])[0]["episode/return"]  # seeds differ
    # The update: bit-identical for groups of several controllers, else to float rounding.
    for key, value in a.items():
        if "/" in key and not key.startswith(("time/", "episode", "reward", "pack/")):
            assert b[key] == pytest.approx(value, rel=1e-4, abs=1e-6), key
    ours, theirs = describe(dirs[1]), describe(alone)
    assert ours["steps"] == theirs["steps"] == steps


def test_stop_and_failure_leave_the_pack_alone(tmp_path: Path) -> None:
    dirs = [tmp_path / f"s{k}" for k in range(3)]
    cfgs = [_cfg("dec", s, steps=120) for s in range(3)]
    train_pack(cfgs, dirs)
    # Seed 1's optimiser state is corrupt: its next update turns the parameters into NaN.
    ckpt = load_checkpoint(dirs[1])
    for st in ckpt["levels"]["flat"]["optimizer"]["state"].values():
        st["exp_avg_sq"].fill_(-1.0)
    th.save(ckpt, dirs[1] / CHECKPOINT)
    calls = {"n": 0}

    def stop_after_one() -> bool:
        calls["n"] += 1
        return calls["n"] > 1

    longer = [_cfg("dec", s, steps=480) for s in range(3)]
    results = train_pack(longer, dirs, should_stop=[None, None, stop_after_one])
    assert [r.status for r in results] == ["finished", "failed", "stopped"]
    assert results[1].error is not None and "non-finite" in results[1].error
    assert [r.steps for r in results] == [480, 120, 240]
    assert describe(dirs[1])["steps"] == 120  # its last good checkpoint
    assert describe(dirs[2])["steps"] == 240 and describe(dirs[0])["steps"] == 480
    with pytest.raises(TrainingError, match="non-finite"):
        train(longer[1], dirs[1])  # alone, the failure is raised as before


def test_incompatible_packs_are_refused(tmp_path: Path) -> None:
    with pytest.raises(TrainingError, match="seed 1 is given twice"):
        train_pack([_cfg("dec", 1), _cfg("dec", 1)], [tmp_path / "a", tmp_path / "b"])
    with pytest.raises(TrainingError, match=r"differ only in the seed.*ppo\.lr"):
        train_pack([_cfg("dec", 1), _cfg("dec", 2, lr=1e-3)], [tmp_path / "a", tmp_path / "b"])
    with pytest.raises(TrainingError, match="share a run directory"):
        train_pack([_cfg("dec", 1), _cfg("dec", 2)], [tmp_path / "a", tmp_path / "a"])
    assert not (tmp_path / "a").exists()


def _train(*args: str) -> list[str]:
    return ["train", "--task", "1", "--arch", "dec", "--batch-size", "120",
            "--minibatch-size", "32", "--epochs", "1", "--n-envs", "2", "--no-progress", *args]


def _snapshot(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file()}


def test_cli_pack_directories(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "pack"
    assert main(_train("--seeds", "0", "1", "--steps", "120", "--out", str(out))) == 0
    lines = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [(x["seed"], x["status"], x["steps"]) for x in lines] == [(0, "finished", 120),
                                                                     (1, "finished", 120)]
    assert json.loads((out / "pack.json").read_text())["seeds"] == [0, 1]
    for k in (0, 1):  # each a normal run directory
        assert json.loads((out / f"seed-{k}" / "config.json").read_text())["seed"] == k
        assert main(["inspect", str(out / f"seed-{k}")]) == 0
    capsys.readouterr()
    before = _snapshot(out)
    refusals = [
        (_train("--seeds", "0", "0", "--steps", "120", "--out", str(tmp_path / "x")),
         "given twice"),
        (_train("--seeds", "0", "1", "--steps", "240", "--lr", "1e-3", "--out", str(out)),
         "holds a different pack (differs in ppo.lr)"),
        (_train("--seeds", "0", "1", "2", "--steps", "240", "--out", str(out)),
         "holds the pack of seeds 0 1"),
        (_train("--seeds", "0", "1", "--steps", "240", "--out", str(out / "seed-0")),
         "holds a single run"),
        (_train("--seed", "0", "--steps", "240", "--out", str(out)), "holds a pack"),
    ]
    for argv, message in refusals:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
    (out / "seed-1" / CHECKPOINT).write_bytes(b"torn")  # incompatible resume state
    before = _snapshot(out)
    assert main(_train("--seeds", "0", "1", "--steps", "240", "--out", str(out))) == 2
    err = capsys.readouterr().err
    assert "seed-1" in err and err.count("\n") == 1, err
    assert _snapshot(out) == before  # nothing overwritten, seed 0 included
    (out / "seed-1" / CHECKPOINT).write_bytes(
        (tmp_path / "pack" / "seed-0" / CHECKPOINT).read_bytes())
    # seed 0's checkpoint under seed 1 fits (same shapes): a resume of both runs
    assert main(_train("--seeds", "1", "0", "--steps", "240", "--out", str(out))) == 0
    assert {json.loads(x)["steps"] for x in capsys.readouterr().out.splitlines()} == {240}
    assert describe(out / "seed-0")["steps"] == 240 and describe(out / "seed-1")["steps"] == 240
