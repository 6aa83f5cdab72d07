"""The one ``hddrl`` entry point: every command of both sides, and ``train``'s config flags
derived from the config dataclasses (their field docs the help), today's flags unchanged."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest

from hddrl.cli import build_parser, main
from worker.agents.ppo.settings import PPOSettings
from worker.cli import config_flags, config_overrides
from worker.config.catalog import field_docs
from worker.config.train import TrainConfig

BASE = ["train", "--task", "2", "--arch", "cd", "--out", "/tmp/never-written"]


def test_one_entry_point_has_the_engine_and_the_service_commands() -> None:
    p = build_parser()
    for argv in (["up", "--workers", "2"], ["serve", "--port", "9"], ["worker", "--server", "s",
                 "--token-file", "t"], ["inspect", "r"], ["evaluate", "r", "--out", "o"],
                 ["ray-workers", "--server", "s", "--token-file", "t", "--address", "local",
                  "--num-workers", "1"], BASE):
        assert p.parse_args(argv).command == argv[0]


def test_todays_train_flags_keep_their_meaning() -> None:
    args = build_parser().parse_args([
        *BASE, "--seed", "3", "--steps", "400", "--llc-from", "src", "--batch-size", "120",
        "--minibatch-size", "32", "--epochs", "2", "--n-envs", "4", "--lr", "1e-4",
        "--smoothness", "0.8", "--env-workers", "2", "--env-threads", "3",
        "--bootstrap-timeouts", "--backend", "warp", "--device", "cuda:1", "--no-progress"])
    assert (args.seed, args.steps, str(args.llc_from), args.no_progress) == (3, 400, "src", True)
    over = config_overrides(args)
    assert over == {"batch_size": 120, "minibatch_size": 32, "epochs": 2, "n_envs": 4,
                    "lr": 1e-4, "smoothness": 0.8, "env_workers": 2, "env_threads": 3,
                    "bootstrap_timeouts": True, "backend": "warp", "device": "cuda:1"}
    cfg = TrainConfig.from_dict({"task": 2, "arch": "cd", **over})
    assert (cfg.ppo.n_epochs, cfg.ppo.lr, cfg.bootstrap_timeouts) == (2, 1e-4, True)
    assert config_overrides(build_parser().parse_args(BASE)) == {}


def test_every_settable_field_has_a_flag_with_its_doc_as_help() -> None:
    flags = {key: helptext for _flag, key, _hint, _default, helptext in config_flags()}
    wanted = ({f.name for f in dataclasses.fields(TrainConfig)}
              - {"task", "arch", "seed", "total_steps", "llc_from", "init_from", "steps_rule",
                 "ppo"})
    assert wanted <= set(flags)
    assert {"epochs", "gamma", "hidden", "adaptive_kl"} <= set(flags) and "recurrent" not in flags
    assert flags["gamma"].startswith(field_docs(PPOSettings)["gamma"])
    assert flags["n_envs"].startswith(field_docs(TrainConfig)["n_envs"])
    args = build_parser().parse_args([*BASE, "--hidden", "32", "32", "--no-adaptive-kl",
                                      "--gamma", "0.9"])
    cfg = TrainConfig.from_dict({"task": 2, "arch": "cd", **config_overrides(args)})
    assert (cfg.ppo.hidden, cfg.ppo.adaptive_kl, cfg.ppo.gamma) == ((32, 32), False, 0.9)


@pytest.mark.parametrize("extra", [["--gamma", "x"], ["--n-envs", "0"], ["--epochs", "1.5"],
                                   ["--kl-target", "-1"], ["--nope"],
                                   ["--backend", "bullet"], ["--device", "tpu"]])
def test_bad_train_flags_are_one_line_and_status_2(extra: list[str],
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    assert main([*BASE, "--llc-from", "/none", *extra]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")


def test_python_m_hddrl_is_the_command() -> None:
    p = subprocess.run([sys.executable, "-m", "hddrl", "serve", "--port", "x"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "--port" in p.stderr and len(p.stderr.splitlines()) == 1
