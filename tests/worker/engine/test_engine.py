"""The training engine end to end with tiny budgets: every architecture on every task,
transfer, resume, routing, evaluation statistics and the CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch as th

from worker.agents.agent import reward_matrix
from worker.agents.architectures import ARCH_CODES, HIERARCHICAL, architecture
from worker.config.eval import EvalConfig
from worker.config.train import TrainConfig
from worker.engine.evaluate import Policy, episode_seed, evaluate, run_evaluation_seed
from worker.engine.inspect import describe
from worker.engine.pack import train
from worker.errors import ConfigError, TrainingError
from worker.run.replay import load_replay
from worker.run.rundir import load_run_config
from worker.sim import constants as C
from worker.sim import rewards as R

pytestmark = pytest.mark.slow

TINY = {"batch_size": 120, "minibatch_size": 32, "epochs": 1, "n_envs": 2}


def _cfg(task: int, arch: str, steps: int = 240, **kw: object) -> TrainConfig:
    return TrainConfig.from_dict(
        {"task": task, "arch": arch, "seed": 1, "total_steps": steps, **TINY, **kw})


@pytest.fixture(scope="module")
def task1_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A finished tiny Task-1 run of every architecture."""
    root = tmp_path_factory.mktemp("task1")
    runs = {}
    for arch in ARCH_CODES:
        out = root / arch
        result = train(_cfg(1, arch), out)
        assert result.status == "finished" and result.steps == 240
        runs[arch] = out
    return runs


@pytest.mark.parametrize("arch", ARCH_CODES)
def test_task1_trains_and_logs(task1_runs: dict[str, Path], arch: str) -> None:
    out = task1_runs[arch]
    lines = [json.loads(x) for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert [x["step"] for x in lines] == [120, 240]
    m = lines[-1]["metrics"]
    assert m["physics_steps"] == 240 and m["steps_per_second"] > 0
    spec = architecture(arch, 1)
    for lv in spec.levels:
        for ctrl in lv.controllers:
            for stat in ("policy_loss", "value_loss", "kl", "entropy"):
                assert np.isfinite(m[f"{ctrl.name}/{stat}"])
    run = json.loads((out / "run.json").read_text())
    assert run["finished"] and run["steps"] == 240
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["ppo"]["lr"] == 3e-4 and cfg["task"] == 1


@pytest.mark.parametrize("task", [2, 3])
@pytest.mark.parametrize("arch", ARCH_CODES)
def test_tasks_2_3_train(task1_runs: dict[str, Path], tmp_path: Path, task: int,
                         arch: str) -> None:
    llc = str(task1_runs[arch]) if arch in HIERARCHICAL else None
    result = train(_cfg(task, arch, llc_from=llc), tmp_path / "run")
    assert result.status == "finished"
    info = describe(tmp_path / "run")
    levels = {c["level"] for c in info["controllers"]}
    assert levels == ({"high", "low"} if arch in HIERARCHICAL else {"flat"})
    for c in info["controllers"]:
        assert c["trainable"] == (c["level"] != "low")


@pytest.mark.parametrize("arch", ["cd", "dd", "cc"])
def test_frozen_low_level_is_bit_identical(task1_runs: dict[str, Path], tmp_path: Path,
                                           arch: str) -> None:
    src = describe(task1_runs[arch])
    train(_cfg(2, arch, steps=360, llc_from=str(task1_runs[arch])), tmp_path / "t2")
    dst = describe(tmp_path / "t2")
    src_low = {c["name"]: c["params_sha256"] for c in src["controllers"] if c["level"] == "low"}
    dst_low = {c["name"]: c["params_sha256"] for c in dst["controllers"] if c["level"] == "low"}
    assert src_low == dst_low
    src_high = {c["name"]: c["params_sha256"] for c in src["controllers"] if c["level"] == "high"}
    dst_high = {c["name"]: c["params_sha256"] for c in dst["controllers"] if c["level"] == "high"}
    assert src_high.keys() == dst_high.keys() and src_high != dst_high


def test_transfer_sources_that_do_not_fit_are_refused(task1_runs: dict[str, Path],
                                                      tmp_path: Path) -> None:
    with pytest.raises(TrainingError, match="cc run; a cd run needs a cd source"):
        train(_cfg(2, "cd", llc_from=str(task1_runs["cc"])), tmp_path / "a")
    with pytest.raises(TrainingError, match="flat architecture"):
        train(_cfg(2, "dec", llc_from=str(task1_runs["dec"])), tmp_path / "b")
    with pytest.raises(TrainingError, match="does not exist"):
        train(_cfg(2, "cd", llc_from=str(tmp_path / "nope")), tmp_path / "c")
    unfinished = tmp_path / "unfinished"
    train(_cfg(1, "cd", steps=120), unfinished)
    run = json.loads((unfinished / "run.json").read_text())
    run["finished"] = False
    (unfinished / "run.json").write_text(json.dumps(run))
    with pytest.raises(TrainingError, match="unfinished"):
        train(_cfg(2, "cd", llc_from=str(unfinished)), tmp_path / "d")
    t2 = tmp_path / "t2src"
    train(_cfg(2, "cd", llc_from=str(task1_runs["cd"])), t2)
    with pytest.raises(TrainingError, match="Task-2 run; use a Task-1 run"):
        train(_cfg(3, "cd", llc_from=str(t2)), tmp_path / "e")


def test_resume_continues_steps_and_metrics(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train(_cfg(1, "dd", steps=240), out)
    before = describe(out)
    result = train(_cfg(1, "dd", steps=480), out)
    assert result.steps == 480
    steps = [json.loads(x)["step"] for x in (out / "metrics.jsonl").read_text().splitlines()]
    assert steps == [120, 240, 360, 480]
    after = describe(out)
    assert after["steps"] == 480 and after["iteration"] == 4
    assert before["controllers"][0]["params_sha256"] != after["controllers"][0]["params_sha256"]
    with pytest.raises(TrainingError, match="holds a different run: arch"):
        train(_cfg(1, "cd", steps=480), out)


def test_stop_request_checkpoints(tmp_path: Path) -> None:
    calls = []

    def stop() -> bool:
        calls.append(1)
        return len(calls) > 1

    result = train(_cfg(1, "cen", steps=1200), tmp_path / "r", should_stop=stop)
    assert result.status == "stopped" and result.steps == 120
    assert describe(tmp_path / "r")["steps"] == 120
    assert not json.loads((tmp_path / "r" / "run.json").read_text())["finished"]


def test_leg_controller_ignores_other_legs(task1_runs: dict[str, Path]) -> None:
    for arch, task in (("dec", 1), ("cd", 1), ("dd", 1)):
        policy = Policy(task1_runs[arch], 1)
        rng = np.random.default_rng(0)
        obs = rng.normal(size=(1, C.OBS_DIM))
        latent = rng.uniform(-1, 1, size=(1, 8))
        base = policy.act_low(obs, latent, np.zeros(1, bool))
        fl = C.LEG_ACTION_SLICE["FL"]
        for other in ("HL", "HR", "FR"):
            changed = obs.copy()
            changed[0, list(C.LEG_OBS[other])] += 5.0
            out = policy.act_low(changed, latent, np.zeros(1, bool))
            np.testing.assert_array_equal(out[0, fl], base[0, fl])
            assert not np.array_equal(out[0, C.LEG_ACTION_SLICE[other]],
                                      base[0, C.LEG_ACTION_SLICE[other]])
        if arch != "dec":  # other legs' latent slices do not matter either
            lat2 = latent.copy()
            lat2[0, 2:8] += 0.5
            out = policy.act_low(obs, lat2, np.zeros(1, bool))
            np.testing.assert_array_equal(out[0, fl], base[0, fl])
        del task


def test_reward_routing_matches_spec() -> None:
    terms = np.zeros(len(R.TERM_NAMES))
    for name, value in (("velocity", 2.0), ("success_bonus", 40.0), ("window_progress", 0.3),
                        ("hl_success_bonus", 4.0), ("ctrl_cost_FL_hip", -0.04),
                        ("ctrl_cost_FL_ankle", -0.06), ("ctrl_cost_FR_ankle", -0.2)):
        terms[R.TERM_NAMES.index(name)] = value
    dec = reward_matrix(architecture("dec", 1).level("flat"), 1) @ terms
    assert dec.tolist() == pytest.approx([(42) / 4 - 0.1, 42 / 4, 42 / 4, 42 / 4 - 0.2])
    cen = reward_matrix(architecture("cen", 1).level("flat"), 1) @ terms
    assert cen.tolist() == pytest.approx([42 - 0.3])
    dd_high = reward_matrix(architecture("dd", 1).level("high"), 1) @ terms
    assert dd_high.tolist() == pytest.approx([4.3 / 4] * 4)
    cd_high = reward_matrix(architecture("cd", 2).level("high"), 2) @ terms
    assert cd_high.tolist() == pytest.approx([4.0])
    assert not reward_matrix(architecture("cd", 2).level("low"), 2).any()
    # Joint and C_J: each joint pays its own motor's cost only, so the team pays every cost
    # once, as Dec and Cen do (issue 20.8).
    own = {"FL_hip": -0.04, "FL_ankle": -0.06, "FR_ankle": -0.2}
    for code, level in (("joint", "flat"), ("cj", "low")):
        spec = architecture(code, 1).level(level)
        got = dict(zip((c.name for c in spec.controllers),
                       (reward_matrix(spec, 1) @ terms).tolist(), strict=True))
        for leg in C.LEGS:
            for kind in C.JOINT_KINDS:
                name = (f"policy_{leg}_{kind}" if code == "joint"
                        else f"low_level_{leg}_{kind}_policy")
                assert got[name] == pytest.approx(42 / 8 + own.get(f"{leg}_{kind}", 0.0))
        assert sum(got.values()) == pytest.approx(42 - 0.3)


def test_evaluation_statistics_by_hand(task1_runs: dict[str, Path], tmp_path: Path) -> None:
    cfg = EvalConfig(episodes=5, smoothness=(1.0, 0.6), n_envs=3, seed=3)
    result = evaluate(task1_runs["cd"], cfg, replay_dir=tmp_path / "replays")
    for s in ("1.0", "0.6"):
        eps = [e for e in result["episodes"] if f"{e['smoothness']:.1f}" == s]
        assert [e["index"] for e in eps] == list(range(5))
        cell = result["terrains"][s]
        rets = np.array([e["return"] for e in eps])
        assert cell["episodes"] == 5
        assert cell["return_mean"] == pytest.approx(rets.mean())
        assert cell["return_std"] == pytest.approx(rets.std(ddof=0))
        succ = [e for e in eps if e["success"]]
        assert cell["success_ratio"] == len(succ) / 5
        if succ:
            assert cell["power_success_mean"] == pytest.approx(np.mean([e["power"] for e in succ]))
        else:
            assert cell["power_success_mean"] is None
        assert cell["length_mean"] == pytest.approx(np.mean([e["length"] for e in eps]))
    ep = result["episodes"][0]
    rep = load_replay(tmp_path / "replays" / ep["replay"])
    assert rep["qpos"].shape == (ep["length"] + 1, 15)
    assert rep["actions"].shape == (ep["length"], 8)
    assert rep["power"].sum() == pytest.approx(ep["power"], rel=1e-4)
    assert rep["latents"].shape[1] == 8 and rep["latent_t"][0] == 0
    assert rep["meta"]["seed"] == ep["seed"]
    # Same seed, same numbers.
    again = evaluate(task1_runs["cd"], cfg)
    assert again["terrains"] == result["terrains"]


@pytest.mark.parametrize(("arch", "task"), [("dec", 1), ("cd", 1), ("cen", 3)])
def test_evaluation_does_not_depend_on_parallel_envs(task1_runs: dict[str, Path],
                                                      tmp_path: Path, arch: str,
                                                      task: int) -> None:
    """Evaluation steps its episodes side by side; each episode's draw (seed, target) and
    its outcome are the same with one env and with several (recurrent Task-3 policy too)."""
    run = task1_runs[arch]
    if task != 1:
        run = tmp_path / "t3"
        assert train(_cfg(task, arch, init_from=str(task1_runs[arch])), run).status == "finished"
    out = {}
    for det, cond in ((True, "nominal"), (False, "obs_noise")):
        for n in (1, 3):
            cfg = EvalConfig(episodes=4, smoothness=(0.8,), n_envs=n, seed=9, record=False,
                             deterministic=det, condition=cond)
            out[det, n] = evaluate(run, cfg)
        one, several = out[det, 1], out[det, 3]
        assert [e["index"] for e in one["episodes"]] == [0, 1, 2, 3]
        assert [(e["seed"], e["target_xy"]) for e in several["episodes"]] == [
            (e["seed"], e["target_xy"]) for e in one["episodes"]]
        assert several["episodes"] == one["episodes"]  # lengths, returns, power, outcomes
        assert several["terrains"] == one["terrains"]
    assert out[True, 1]["episodes"] != out[False, 1]["episodes"]


def test_evaluation_replays_power_by_hand(task1_runs: dict[str, Path], tmp_path: Path) -> None:
    """Replaying recorded actions on the recorded seed reproduces the trajectory and power."""
    import gymnasium

    import worker.sim  # noqa: F401

    result = evaluate(task1_runs["dec"], EvalConfig(episodes=1, smoothness=(0.8,), n_envs=1),
                      replay_dir=tmp_path)
    ep = result["episodes"][0]
    rep = load_replay(tmp_path / ep["replay"])
    env = gymnasium.make("hddrl/Navigate-v0", smoothness=0.8).unwrapped
    env.reset(seed=ep["seed"])
    power = 0.0
    for t, a in enumerate(rep["actions"]):
        _, _, term, trunc, info = env.step(a.astype(np.float64))
        power += info["power"]
        np.testing.assert_allclose(env.data.qpos, rep["qpos"][t + 1], atol=1e-4)
    assert term or trunc
    assert power == pytest.approx(ep["power"], rel=1e-4)


def test_cli_errors_are_one_line(tmp_path: Path) -> None:
    def run(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "worker.cli", *args],
                              capture_output=True, text=True, timeout=120)

    for args in (["train", "--task", "4", "--arch", "cd", "--out", str(tmp_path)],
                 ["train", "--task", "1", "--arch", "xx", "--out", str(tmp_path)],
                 ["train", "--task", "1", "--arch", "cd", "--steps", "-5", "--out", str(tmp_path)],
                 ["train", "--task", "1", "--arch", "cd", "--lr", "0", "--out", str(tmp_path)],
                 ["inspect", str(tmp_path / "missing")],
                 ["evaluate", str(tmp_path / "missing"), "--out", str(tmp_path / "e.json")]):
        p = run(*args)
        assert p.returncode == 2, (args, p.stderr)
        assert len(p.stderr.strip().splitlines()) == 1 and "Traceback" not in p.stderr


def test_cli_train_evaluate_inspect(tmp_path: Path) -> None:
    out = tmp_path / "run"
    p = subprocess.run([sys.executable, "-m", "worker.cli", "train", "--task", "1", "--arch",
                        "dec", "--seed", "2", "--steps", "240", "--out", str(out),
                        "--batch-size", "120", "--minibatch-size", "32", "--epochs", "1",
                        "--n-envs", "2", "--no-progress"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    p = subprocess.run([sys.executable, "-m", "worker.cli", "inspect", str(out), "--json"],
                       capture_output=True, text=True, timeout=120)
    info = json.loads(p.stdout)
    assert info["task"] == 1 and info["arch"] == "dec" and info["steps"] == 240
    assert [c["name"] for c in info["controllers"]] == [f"policy_{leg}" for leg in C.LEGS]
    assert all(c["level"] == "flat" and c["trainable"] for c in info["controllers"])
    res = tmp_path / "eval.json"
    p = subprocess.run([sys.executable, "-m", "worker.cli", "evaluate", str(out), "--episodes",
                        "2", "--smoothness", "1.0", "0.8", "--out", str(res), "--no-progress"],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    data = json.loads(res.read_text())
    assert set(data["terrains"]) == {"1.0", "0.8"}
    for cell in data["terrains"].values():
        for key in ("episodes", "return_mean", "return_std", "success_ratio",
                    "power_success_mean", "power_success_std", "length_mean"):
            assert key in cell
    assert th.__version__.startswith("2.13")


@pytest.mark.parametrize("arch", ["cen", "dec", "joint"])
def test_flat_task3_init_from_task1(task1_runs: dict[str, Path], tmp_path: Path,
                                    arch: str) -> None:
    from worker.engine.trainer import Trainer
    from worker.run.rundir import load_checkpoint

    cfg = _cfg(3, arch, init_from=str(task1_runs[arch])).resolve()
    trainer = Trainer(cfg, tmp_path / "tl")
    try:
        src = load_checkpoint(task1_runs[arch])["levels"]["flat"]
        own = trainer.learners["flat"].policy.state_dict()
        spec1, spec3 = architecture(arch, 1).level("flat"), architecture(arch, 3).level("flat")
        for g, (c1, c3) in enumerate(zip(spec1.controllers, spec3.controllers, strict=True)):
            cols = [c3.obs.index(o) for o in c1.obs]
            extra = [k for k in range(len(c3.obs)) if k not in cols]
            w = own["actor.body.0.weight"][g]
            assert th.equal(w[cols], src["policy"]["actor.body.0.weight"][g])
            assert not w[extra].any()
            rms = trainer.learners["flat"].obs_rms
            np.testing.assert_array_equal(rms.mean[g, cols], src["obs_rms"]["mean"][g])
        for name in ("actor.body.1.weight", "actor.head.weight", "critic.head.bias"):
            assert th.equal(own[name], src["policy"][name])
    finally:
        trainer.close()
    assert train(cfg, tmp_path / "tl2").status == "finished"
    other = "cen" if arch == "dec" else "dec"
    with pytest.raises(TrainingError, match=f"init_from: .* is a {other} run; a {arch} run"):
        train(_cfg(3, arch, init_from=str(task1_runs[other])), tmp_path / "bad")


def test_evaluation_without_a_seed_draws_per_run(task1_runs: dict[str, Path]) -> None:
    """Runs evaluated without a seed face their own draws, recorded as ``seed``."""
    cfg = EvalConfig(episodes=1, smoothness=(1.0,), n_envs=1, record=False)
    seeds = {}
    for name in ("cd", "dec"):
        result = evaluate(task1_runs[name], cfg)
        assert result["seed"] == run_evaluation_seed(load_run_config(task1_runs[name]))
        assert result["episodes"][0]["seed"] == episode_seed(result["seed"], 1.0, 0)
        seeds[name] = result["seed"]
    assert seeds["cd"] != seeds["dec"]


def test_robustness_conditions_act_where_they_say(task1_runs: dict[str, Path],
                                                  tmp_path: Path) -> None:
    """A disabled leg sends no control, a weak one half; payload and noise change the
    episodes on the same draws; the condition is recorded in the result and the replays."""
    base = dict(episodes=2, smoothness=(1.0,), n_envs=2, seed=11, deterministic=True)
    nominal = evaluate(task1_runs["dec"], EvalConfig(**base), replay_dir=tmp_path / "nominal")
    assert nominal["condition"] == {"name": "nominal"}
    k = C.ACTUATOR_LEG_ORDER.index("HR")
    out = {}
    for cond in ("leg_disabled", "leg_weak", "payload", "obs_noise"):
        cfg = EvalConfig(**base, condition=cond, leg="HR")
        out[cond] = evaluate(task1_runs["dec"], cfg, replay_dir=tmp_path / cond)
        assert out[cond]["condition"]["name"] == cond
        assert [e["seed"] for e in out[cond]["episodes"]] == [
            e["seed"] for e in nominal["episodes"]]  # the same draws
        ep = out[cond]["episodes"][0]
        rep = load_replay(tmp_path / cond / ep["replay"])
        assert ep["replay"].startswith(f"{cond}_") and rep["meta"]["condition"]["name"] == cond
        acts = rep["actions"]
        if cond == "leg_disabled":
            assert not acts[:, 2 * k:2 * k + 2].any() and acts[:, :2 * k].any()
        if cond == "leg_weak":
            assert np.abs(acts[:, 2 * k:2 * k + 2]).max() <= 0.5 + 1e-9
        assert out[cond]["episodes"][0]["return"] != nominal["episodes"][0]["return"]
    assert out["leg_weak"]["condition"] == {"name": "leg_weak", "leg": "HR", "weak_factor": 0.5}
    assert out["payload"]["condition"] == {"name": "payload", "payload_factor": 1.5}
    with pytest.raises(ConfigError, match="condition must be one of"):
        EvalConfig(condition="windy").resolve()
    with pytest.raises(ConfigError, match="leg must be one of"):
        EvalConfig(condition="leg_weak", leg="XX").resolve()
    with pytest.raises(ConfigError, match="weak_factor"):
        EvalConfig(weak_factor=2.0).resolve()


@pytest.mark.parametrize("arch", ["joint", "cj"])
def test_per_joint_controllers_see_their_neighbours(arch: str) -> None:
    """One controller per joint: each writes its own actuator, reads its own block, its
    leg partner's and the same joint of both neighbouring legs (and its leg's latent)."""
    spec = architecture(arch, 1)
    level = spec.levels[-1]
    assert level.n_groups == 8 and level.act_dim == 1
    outs = sorted(c.out.start for c in level.controllers)
    assert outs == list(range(8))  # every actuator driven exactly once
    ctrl = {c.name: c for c in level.controllers}
    prefix = "policy_" if arch == "joint" else "low_level_"
    suffix = "" if arch == "joint" else "_policy"
    fl_hip = ctrl[f"{prefix}FL_hip{suffix}"]
    own = fl_hip.obs[-16:]
    j, a = C.LEGS.index("FL"), C.ACTUATOR_LEG_ORDER.index("FL")
    assert own[:4] == (C.OBS_JOINT_POS.start + 2 * j, C.OBS_JOINT_VEL.start + 2 * j,
                       C.OBS_JOINT_FORCE.start + 2 * j, C.OBS_LAST_CTRL.start + 2 * a)
    assert own[4] == C.OBS_JOINT_POS.start + 2 * j + 1  # the FL ankle
    neighbours = {own[8], own[12]}  # the hips of HL and FR, FL's neighbours in the ring
    assert neighbours == {C.OBS_JOINT_POS.start + 2 * C.LEGS.index(x) for x in ("HL", "FR")}
    assert fl_hip.out == slice(2 * a, 2 * a + 1)
    if arch == "cj":
        assert spec.hierarchical and spec.level("high").n_groups == 1
        assert fl_hip.latent == (0, 1) and len(fl_hip.obs) == 16
    else:
        assert not spec.hierarchical and len(fl_hip.obs) == 1 + 16  # angle to target in Task 1
