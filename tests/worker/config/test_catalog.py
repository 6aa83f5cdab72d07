"""The catalogue reads fields, docs and bounds from the config dataclasses themselves."""

from __future__ import annotations

import dataclasses

import pytest

from worker.agents.ppo.settings import PPOSettings
from worker.config import catalog
from worker.config.train import TrainConfig
from worker.errors import ConfigError


def test_every_config_field_is_described_once() -> None:
    fields = list(catalog.walk_fields(TrainConfig))
    paths = [f.path for f in fields]
    want = [f.name for f in dataclasses.fields(TrainConfig) if f.name != "ppo"] + [
        f"ppo.{f.name}" for f in dataclasses.fields(PPOSettings)]
    assert sorted(paths) == sorted(want)
    assert all(f.help for f in fields)
    # Every number has the bounds its validation checks (a list of widths has none).
    assert all(f.maximum is not None for f in fields
               if f.type in ("integer", "number") and f.key != "task"), [
        f.key for f in fields if f.type in ("integer", "number") and f.maximum is None]
    launch = {f.key for f in catalog.launch_fields()}
    assert {"epochs", "lr", "batch_size"} <= launch
    assert not launch & (catalog.IDENTITY_FIELDS | {"recurrent", "n_epochs"})


@pytest.mark.parametrize("f", [f for f in catalog.launch_fields() if f.maximum is not None],
                         ids=lambda f: f.key)
def test_the_bounds_are_the_validators(f: catalog.FieldInfo) -> None:
    """At each bound the engine accepts; past it, it refuses naming the field."""
    base = {"batch_size": 4096, "n_envs": 2}
    step = 1 if f.type == "integer" else abs(f.maximum or 1) * 1e-3 or 1e-3
    assert f.minimum is not None and f.maximum is not None
    if f.key not in base:  # batch_size >= n_envs couples those two
        for ok in ([f.maximum] if f.exclusive_minimum else [f.minimum, f.maximum]):
            TrainConfig.from_dict({**base, f.key: ok}).resolve()
    for bad in (f.maximum + step, f.minimum if f.exclusive_minimum else f.minimum - step):
        with pytest.raises(ConfigError, match=f.key):
            TrainConfig.from_dict({**base, f.key: bad}).resolve()


def test_reward_terms_follow_the_routes() -> None:
    """What a run page shows by default: only the terms an architecture is trained on."""
    from worker.sim import rewards as R

    dec = catalog.reward_terms("dec", 1)
    assert not {R.HL_SUCCESS_BONUS, R.WINDOW_PROGRESS, R.SUBGOAL} & set(dec)
    assert {R.VELOCITY, R.SUCCESS_BONUS, *R.CTRL_COST.values()} <= set(dec)
    assert set(catalog.reward_terms("cd", 1)) == set(R.TERM_NAMES) - {R.SUBGOAL}
    assert catalog.reward_terms("cc", 2) == [R.HL_SUCCESS_BONUS]  # frozen low levels
    assert catalog.reward_terms("cen", 3) == [R.SUBGOAL, *R.CTRL_COST.values()]
    by_code = {a["code"]: a for a in catalog.architectures()}
    assert by_code["dec"]["reward_terms"]["1"] == dec
