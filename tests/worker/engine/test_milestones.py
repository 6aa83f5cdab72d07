"""Milestone checkpoints (``checkpoints/step-<N>.pt``) and evaluation at a chosen step."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from worker.cli import main
from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.build import params_sha256
from worker.engine.evaluate import Policy, evaluate
from worker.engine.inspect import describe
from worker.engine.pack import train
from worker.errors import ConfigError
from worker.run.rundir import (
    CHECKPOINT,
    checkpoint_at,
    milestone_name,
    milestone_step,
    milestones,
    nearest,
    read_checkpoint_file,
)

pytestmark = pytest.mark.slow

TINY = {"batch_size": 120, "minibatch_size": 32, "epochs": 1, "n_envs": 2}
EVAL = EvalConfig(episodes=2, smoothness=(1.0,), n_envs=2, record=False, seed=3)


def _cfg(steps: int, every: int = 240, **kw: object) -> TrainConfig:
    return TrainConfig.from_dict({"task": 1, "arch": "cd", "seed": 1, "total_steps": steps,
                                  "checkpoint_every": every, **TINY, **kw})


@pytest.fixture(scope="module")
def run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("milestones") / "run"
    train(_cfg(600), out)  # iterations end at 120, 240, ..., 600
    return out


def test_milestones_at_each_multiple_and_the_end(run: Path) -> None:
    assert milestones(run) == [240, 480, 600]
    assert describe(run)["milestones"] == [240, 480, 600]
    ms = read_checkpoint_file(run / milestone_name(240))
    assert ms["milestone"] is True and ms["physics_steps"] == 240
    assert "optimizer" not in ms["levels"]["low"] and "torch_rng" not in ms
    # Weights only: well under half of the resume checkpoint.
    size = (run / milestone_name(240)).stat().st_size
    assert size < 0.5 * (run / CHECKPOINT).stat().st_size, size


def test_names_and_nearest() -> None:
    assert milestone_name(1_000_448) == "checkpoints/step-1000448.pt"
    assert milestone_step("checkpoints/step-1000448.pt") == 1_000_448
    assert milestone_step("checkpoints/latest.pt") is None
    assert milestone_step("other/step-5.pt") is None
    assert nearest([240, 480, 600], 360) == 240  # a tie: the lower one
    assert nearest([240, 480, 600], 590) == 600
    assert nearest([], 5) is None


def test_a_milestone_holds_the_policy_of_its_step(run: Path, tmp_path: Path) -> None:
    short = tmp_path / "short"
    train(_cfg(240), short)  # the same run, stopped at 240
    at = Policy(run, 1, run / milestone_name(240))
    ref = Policy(short, 1)
    final = Policy(run, 1)
    for level in ref.levels:
        a, b = at.levels[level].learner, ref.levels[level].learner
        assert params_sha256(a, 0) == params_sha256(b, 0)
        assert params_sha256(final.levels[level].learner, 0) != params_sha256(b, 0)


def test_evaluate_at_a_step_records_it(run: Path) -> None:
    res = evaluate(run, EvalConfig(**{**EVAL.__dict__, "step": 300}))
    assert (res["step"], res["steps"], res["checkpoint"]) == (240, 240,
                                                             "checkpoints/step-240.pt")
    latest = evaluate(run, EVAL)
    assert (latest["step"], latest["steps"], latest["checkpoint"]) == (
        None, 600, "checkpoints/latest.pt")


def test_resume_drops_milestones_of_a_lost_attempt(run: Path, tmp_path: Path) -> None:
    out = tmp_path / "resumed"
    shutil.copytree(run, out)
    shutil.copy(out / milestone_name(600), out / milestone_name(900))  # a dead attempt's
    train(_cfg(720), out)
    assert milestones(out) == [240, 480, 600, 720]


def test_cli_step_says_which_checkpoint(run: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "e.json"
    argv = ["evaluate", str(run), "--episodes", "1", "--smoothness", "1.0", "--n-envs", "1",
            "--no-replays", "--no-progress", "--out", str(out)]
    assert main([*argv, "--step", "500"]) == 0
    err = capsys.readouterr().err
    assert "checkpoints/step-480.pt" in err and "480 physics steps" in err, err
    assert json.loads(out.read_text())["step"] == 480
    # A run directory from before milestones: its latest checkpoint is what it has.
    old = tmp_path / "old"
    shutil.copytree(run, old)
    for step in milestones(old):
        (old / milestone_name(step)).unlink()
    assert checkpoint_at(old, 10) == (old / CHECKPOINT, 600)
    assert main([*argv[:1], str(old), *argv[2:], "--step", "10"]) == 0
    err = capsys.readouterr().err
    assert "checkpoints/latest.pt" in err and "none (an older run directory)" in err, err
    assert json.loads(out.read_text())["steps"] == 600
    assert main(["inspect", str(run)]) == 0
    assert "milestones: 240 480 600" in capsys.readouterr().out
    assert main([*argv[:1], str(tmp_path / "missing"), *argv[2:], "--step", "10"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err


def test_checkpoint_every_is_validated_and_optional() -> None:
    with pytest.raises(ConfigError, match="checkpoint_every"):
        _cfg(240, every=-1).resolve()
    data = _cfg(240).resolve().to_dict()
    del data["checkpoint_every"]  # config.json of a run from before milestones
    assert TrainConfig.from_dict(data).resolve().checkpoint_every == 1_000_000
    with pytest.raises(ConfigError, match="step"):
        EvalConfig(step=-3).resolve()
