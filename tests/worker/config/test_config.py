"""TrainConfig / PPOSettings / EvalConfig: nested and flat forms, field docs, pack keys."""

from __future__ import annotations

import dataclasses
import json

import pytest

from worker.agents.ppo.settings import PPOSettings
from worker.config.catalog import field_docs
from worker.config.eval import EvalConfig, evaluation_seed
from worker.config.train import CONFIG_KEYS, TrainConfig, TransferSource, check_transfer, pack_key
from worker.errors import ConfigError

# A config.json as runs stored it before the PPO settings were nested.
OLD_FLAT = {
    "task": 2, "arch": "cd", "seed": 3, "total_steps": 1000, "batch_size": 200,
    "minibatch_size": 64, "epochs": 3, "n_envs": 2, "lr": 1e-4, "llc_from": None,
    "init_from": None, "gamma": 0.98, "gae_lambda": 0.9, "clip_range": 0.3, "vf_coef": 0.4,
    "ent_coef": 0.01, "max_grad_norm": 0.7, "kl_coeff": 0.3, "kl_target": 0.02,
    "adaptive_kl": False, "vf_clip": None, "normalize_advantage": False,
    "state_dependent_std": False, "glorot_init": False, "hl_period": 4,
    "bootstrap_timeouts": True, "smoothness": 0.9, "freeze_llc_normalizer": False,
    "legacy_capsule_mass": False, "stale_invweight": False, "torch_threads": 1,
    "env_workers": 1, "steps_rule": "given",
}


def test_old_flat_config_loads_to_the_same_config() -> None:
    cfg = TrainConfig.from_dict(OLD_FLAT).resolve()
    ppo = cfg.ppo
    assert (ppo.lr, ppo.n_epochs, ppo.minibatch_size, ppo.gamma, ppo.gae_lambda) == (
        1e-4, 3, 64, 0.98, 0.9)
    assert (ppo.clip_range, ppo.vf_coef, ppo.ent_coef, ppo.max_grad_norm) == (0.3, 0.4, 0.01, 0.7)
    assert (ppo.kl_coeff, ppo.kl_target, ppo.adaptive_kl, ppo.vf_clip) == (0.3, 0.02, False, None)
    assert not (ppo.normalize_advantage or ppo.state_dependent_std or ppo.glorot_init)
    assert (cfg.task, cfg.arch, cfg.seed, cfg.hl_period, cfg.smoothness) == (2, "cd", 3, 4, 0.9)
    nested = cfg.to_dict()
    assert "lr" not in nested and nested["ppo"]["lr"] == 1e-4 and nested["ppo"]["n_epochs"] == 3
    again = TrainConfig.from_dict(json.loads(json.dumps(nested))).resolve()
    assert again == cfg


def test_defaults_have_one_source() -> None:
    cfg = TrainConfig(task=1).resolve()
    assert dataclasses.replace(cfg.ppo, lr=None) == PPOSettings()
    assert cfg.lr == 3e-4 and TrainConfig(task=3).resolve().ppo.lr == 3e-5
    assert TrainConfig.from_dict({"task": 1}).resolve() == cfg


@pytest.mark.parametrize(("data", "match"), [
    ({"lr": 1e-3, "ppo": {"lr": 1e-3}}, "lr is given twice"),
    ({"nope": 1}, "unknown config field.*nope.*known:.*epochs"),
    ({"ppo": {"nope": 1}}, "unknown ppo field.*nope"),
    ({"ppo": 3}, "ppo must be a mapping"),
    ({"epochs": 0}, "epochs must be in"),
    ({"lr": "fast"}, "lr must be a finite number"),
    ({"ppo": {"recurrent": True}}, "recurrent is chosen per level"),
    ({"ppo": {"hidden": []}}, "hidden must list"),
])
def test_bad_configs_name_the_field(data: dict[str, object], match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        TrainConfig.from_dict(data).resolve()


def test_every_field_is_documented() -> None:
    for cls in (TrainConfig, PPOSettings, EvalConfig):
        docs = field_docs(cls)
        missing = [f.name for f in dataclasses.fields(cls) if not docs.get(f.name)]
        assert not missing, f"{cls.__name__}: {missing}"
    assert "epochs" in CONFIG_KEYS and "lr" in CONFIG_KEYS and "ppo" in CONFIG_KEYS


def test_pack_key_ignores_seed_and_runtime_knobs_only() -> None:
    base = TrainConfig.from_dict({"task": 1, "arch": "dec", "total_steps": 1000})
    same = [dataclasses.replace(base, seed=7), dataclasses.replace(base, torch_threads=2),
            dataclasses.replace(base, env_workers=None), TrainConfig.from_dict(
                {"task": 1, "arch": "dec", "total_steps": 1000, "lr": 3e-4})]
    assert all(pack_key(c) == pack_key(base) for c in same)
    other = [dataclasses.replace(base, arch="cen"), dataclasses.replace(base, total_steps=2000),
             TrainConfig.from_dict({"task": 1, "arch": "dec", "total_steps": 1000, "lr": 1e-3}),
             dataclasses.replace(base, n_envs=4)]
    assert len({pack_key(c) for c in other} | {pack_key(base)}) == len(other) + 1
    assert "seed" not in json.loads(pack_key(base))


@pytest.mark.parametrize(("what", "task", "arch", "source", "match"), [
    ("llc_from", 2, "cen", None, "cen is a flat architecture"),
    ("llc_from", 1, "cd", None, "Task 1 trains its low level"),
    ("init_from", 3, "cd", None, "only flat architectures"),
    ("init_from", 2, "cen", None, "only flat architectures"),
    ("llc_from", 3, "cd", TransferSource("run 4", 2, "cd", True), "run 4 is a Task-2 run"),
    ("llc_from", 2, "cd", TransferSource("run 4", 1, "dd", True),
     "run 4 is a dd run; a cd run needs a cd source"),
    ("init_from", 3, "dec", TransferSource("/r", 1, "dec", False, "queued"),
     "init_from: /r is queued; only a succeeded run"),
])
def test_transfer_rules_name_what_does_not_fit(what: str, task: int, arch: str,
                                               source: TransferSource | None,
                                               match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        check_transfer(what, task, arch, source)


def test_transfer_rules_accept_the_paper_transfers() -> None:
    for task in (2, 3):
        check_transfer("llc_from", task, "dc", TransferSource("run 1", 1, "dc", True))
    check_transfer("init_from", 3, "cen", TransferSource("run 1", 1, "cen", True))
    # The engine's resolve() applies the target's side.
    with pytest.raises(ConfigError, match="flat architecture"):
        TrainConfig(task=2, arch="dec", llc_from="/r").resolve()
    assert TrainConfig(task=2, arch="dd", llc_from="/r").resolve().llc_from == "/r"


def test_evaluation_seeds_are_derived_stably_and_apart() -> None:
    seeds = {evaluation_seed(run_id, 0) for run_id in range(1, 201)}
    assert len(seeds) == 200 and all(0 <= s < 2**31 for s in seeds)
    assert evaluation_seed(7, 3) == evaluation_seed(7, 3) != evaluation_seed(3, 7)
    assert evaluation_seed(5, 0) == 2129625119  # fixed forever: stored derivations replay
    for bad in ((), (-1,), (True,), (1.5,)):
        with pytest.raises(ConfigError, match="evaluation_seed"):
            evaluation_seed(*bad)  # type: ignore[arg-type]
    assert EvalConfig().resolve().seed is None
    with pytest.raises(ConfigError, match="seed must be in"):
        EvalConfig(seed=-1).resolve()


def test_evaluation_records_load_old_and_new() -> None:
    """What the service recorded, before seeds were derived and conditions existed, and now."""
    old = EvalConfig.from_record({"episodes": 3, "smoothness": [1.0, 0.6]}).resolve()
    assert (old.seed, old.condition, old.smoothness) == (12345, "nominal", (1.0, 0.6))
    new = EvalConfig.from_record({"episodes": 3, "smoothness": [0.8], "seed": 7, "draws": "run",
                                  "condition": {"name": "leg_weak", "leg": "HR",
                                                "weak_factor": 0.25}}).resolve()
    assert (new.seed, new.condition, new.leg, new.weak_factor) == (7, "leg_weak", "HR", 0.25)
    assert new.condition_params() == {"name": "leg_weak", "leg": "HR", "weak_factor": 0.25}
    with pytest.raises(ConfigError, match="unknown parameter 'wind'"):
        EvalConfig.from_record({"episodes": 1, "smoothness": [1.0],
                                "condition": {"name": "payload", "wind": 3}})
