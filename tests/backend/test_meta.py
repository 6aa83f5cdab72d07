"""The catalogue (GET /api/meta) and the checks of a run request it describes: strict
integers, the engine's bounds and the operator's limits, each a 422 naming the field."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import httpx
import pytest

from tests.backend.server import TINY, running_server
from worker.agents.architectures import ARCH_CODES, ARCHITECTURES


def _post(client: httpx.Client, **body: Any) -> httpx.Response:
    payload = {"task": 1, "arch": "cen", "seed": 0, "total_steps": 400, "overrides": TINY,
               **body}
    return client.post("/api/runs", json=payload)


def test_meta_describes_tasks_architectures_and_fields(anon: httpx.Client) -> None:
    meta = anon.get("/api/meta").json()
    assert [a["code"] for a in meta["architectures"]] == list(ARCH_CODES)
    cd = next(a for a in meta["architectures"] if a["code"] == "cd")
    assert "window_progress" in cd.pop("reward_terms")["1"]
    assert cd == {"code": "cd", "label": "C_D", "hierarchical": True, "colour": "#CC79A7",
                  "controllers": {"high": 1, "low": 4}, "default_steps": 33_333_333,
                  "description": next(a.description for a in ARCHITECTURES if a.code == "cd")}
    assert [(t["id"], t["name"], t["time_limit_s"]) for t in meta["tasks"]] == [
        (1, "Navigate", 15.0), (2, "Seek", 50.0), (3, "Maze", 80.0)]
    fields = {f["key"]: f for f in meta["fields"]}
    assert {"batch_size", "epochs", "minibatch_size", "n_envs", "lr", "gamma"} <= set(fields)
    assert not {"task", "arch", "seed", "llc_from", "steps_rule"} & set(fields)
    bs = fields["batch_size"]
    assert (bs["type"], bs["default"], bs["minimum"]) == ("integer", 16_000, 1)
    assert bs["maximum"] == 1_000_000  # the service's limit, below the engine's
    assert fields["lr"]["defaults_by_task"] == {"1": 3e-4, "2": 3e-5, "3": 3e-5}
    assert fields["lr"]["nullable"] and fields["lr"]["exclusive_minimum"]
    assert fields["adaptive_kl"]["type"] == "boolean"
    assert fields["epochs"]["path"] == "ppo.n_epochs"  # flat key, nested field
    assert all(f["help"] for f in meta["fields"] + meta["evaluation"])  # the field docs
    steps = next(f for f in meta["run_fields"] if f["key"] == "total_steps")
    assert steps["maximum"] == 1_000_000_000
    ev = {f["key"]: f["default"] for f in meta["evaluation"]}
    assert ev["episodes"] == 100 and ev["smoothness"] == [1.0, 0.8, 0.6]
    assert [t["name"] for t in meta["terrains"]] == ["flat", "uneven", "bumpy"]
    assert 250 in meta["grid_points"] and meta["latest_keys"]
    assert {c["key"] for c in meta["compare_curves"]} >= {"episode/return",
                                                         "episode/success_ratio"}


def test_the_bounds_in_meta_are_the_ones_enforced(anon: httpx.Client,
                                                  client: httpx.Client) -> None:
    """Every integer field is refused one past either bound, naming the field."""
    for f in anon.get("/api/meta").json()["fields"]:
        if f["type"] != "integer" or f["maximum"] is None:
            continue
        for bad in (f["maximum"] + 1, f["minimum"] - 1):
            r = _post(client, overrides={**TINY, f["key"]: bad})
            assert r.status_code == 422, (f["key"], bad, r.text)
            assert r.json()["field"] == f"overrides.{f['key']}", r.text


@pytest.mark.parametrize(("body", "field"), [
    ({"total_steps": True}, "total_steps"),
    ({"total_steps": 400.5}, "total_steps"),
    ({"seed": True}, "seed"),
    ({"task": True}, "task"),
    ({"overrides": {**TINY, "epochs": True}}, "overrides.epochs"),
    ({"overrides": {**TINY, "n_envs": 2.5}}, "overrides.n_envs"),  # 2.0 is 2 (JSON Schema)
    ({"overrides": {**TINY, "n_envs": 65}}, "overrides.n_envs"),
    ({"overrides": {**TINY, "batch_size": 10**7}}, "overrides.batch_size"),
    ({"overrides": {**TINY, "epochs": 1000}}, "overrides.epochs"),
    ({"total_steps": 2 * 10**9}, "total_steps"),
    # What no worker can run (issue 24.1): each bounded by an operator's limit.
    ({"total_steps": 1e10}, "total_steps"),  # an integer (JSON Schema), past the cap
    ({"overrides": {**TINY, "hidden": [4096] * 2000}}, "overrides.hidden"),
    ({"overrides": {**TINY, "hidden": [64] * 9}}, "overrides.hidden"),
    ({"overrides": {**TINY, "hidden": [64, 1025]}}, "overrides.hidden"),
    ({"overrides": {**TINY, "checkpoint_every": 1}, "total_steps": 10**9},
     "overrides.checkpoint_every"),
    ({"overrides": {**TINY, "env_workers": 256}}, "overrides.env_workers"),
    ({"overrides": {**TINY, "env_threads": 17}}, "overrides.env_threads"),
    ({"overrides": {**TINY, "torch_threads": 256}}, "overrides.torch_threads"),
    ({"overrides": {**TINY, "lstm_size": 1025}}, "overrides.lstm_size"),
    ({"overrides": {**TINY, "seq_len": 1001}}, "overrides.seq_len"),
    ({"overrides": {**TINY, "minibatch_size": 100_001}}, "overrides.minibatch_size"),
])
def test_strict_integers_and_service_limits(client: httpx.Client, body: dict[str, Any],
                                            field: str) -> None:
    r = _post(client, **body)
    assert r.status_code == 422, r.text
    assert r.json()["field"] == field, r.text
    ours = set(body.get("overrides", {})) - set(TINY)
    if ours and ours != {"epochs", "n_envs", "batch_size"}:
        assert "HDDRL_MAX_" in r.json()["detail"], r.text


def test_the_issues_config_is_refused_field_by_field(client: httpx.Client) -> None:
    """The config of issue 24.1 (~33 G parameters, a checkpoint every iteration)."""
    overrides = {"hidden": [4096] * 2000, "checkpoint_every": 1, "env_workers": 256,
                 "torch_threads": 256}
    seen = []
    while overrides:
        r = client.post("/api/runs", json={"task": 1, "arch": "cen", "total_steps": 10**9,
                                           "overrides": overrides})
        assert r.status_code == 422, r.text
        field = r.json()["field"].removeprefix("overrides.")
        assert "HDDRL_MAX_" in r.json()["detail"], r.text
        seen.append(field)
        del overrides[field]
    assert sorted(seen) == ["checkpoint_every", "env_workers", "hidden", "torch_threads"]


def test_configs_at_the_limits_are_accepted(client: httpx.Client) -> None:
    ok = {**TINY, "hidden": [1024] * 8, "torch_threads": 16, "env_workers": 1,
          "checkpoint_every": 1_000_000, "lstm_size": 1024, "seq_len": 1000}
    r = _post(client, total_steps=10**9, overrides=ok)
    assert r.status_code == 201, r.text
    assert client.post(f"/api/runs/{r.json()['id']}/cancel").status_code == 200


def test_the_operator_sets_the_limits(tmp_path: Path) -> None:
    """... and the page embeds the catalogue (the dashboard starts without a request)."""
    dist = tmp_path / "dist"
    dist.mkdir()
    (dist / "index.html").write_text("<html><head><title>t</title></head><body></body></html>")
    with running_server(tmp_path / "data", HDDRL_MAX_N_ENVS=4, HDDRL_MAX_TOTAL_STEPS=1000,
                        HDDRL_MAX_HIDDEN_LAYERS=2, HDDRL_MAX_MILESTONES=4,
                        HDDRL_DASHBOARD_DIR=dist) as server, server.client() as c:
        meta = c.get("/api/meta").json()
        page = c.get("/compare?task=1").text
        embedded = re.search(r'<script id="hddrl-meta" type="application/json">(.*?)</script>'
                             r"</head>", page)
        assert embedded is not None and "<" not in embedded.group(1)
        assert json.loads(embedded.group(1)) == meta
        fields = {f["key"]: f for f in meta["fields"]}
        assert fields["n_envs"]["maximum"] == 4
        assert (fields["hidden"]["max_items"], fields["hidden"]["maximum"]) == (2, 1024)
        r = _post(c, overrides={**TINY, "hidden": [8, 8, 8]})
        assert r.status_code == 422 and "HDDRL_MAX_HIDDEN_LAYERS" in r.json()["detail"]
        r = _post(c, overrides={**TINY, "checkpoint_every": 99})  # 400 / 99: 5 milestones
        assert r.status_code == 422 and r.json()["field"] == "overrides.checkpoint_every"
        assert "at least 100" in r.json()["detail"], r.text
        assert _post(c, overrides={**TINY, "checkpoint_every": 100}).status_code == 201
        r = _post(c, overrides={**TINY, "n_envs": 8})
        assert r.status_code == 422 and r.json()["field"] == "overrides.n_envs"
        assert "at most 4" in r.json()["detail"] and "HDDRL_MAX_N_ENVS" in r.json()["detail"]
        r = _post(c, total_steps=None)  # the default budget (40M) is beyond this service's
        assert r.status_code == 422 and r.json()["field"] == "total_steps", r.text
        assert _post(c).status_code == 201
        study = c.post("/api/studies", json={"tasks": [1], "archs": ["cen"], "seeds": [0],
                                              "total_steps": 400,
                                              "overrides": {**TINY, "n_envs": 5}})
        assert study.status_code == 422 and study.json()["field"] == "overrides.n_envs"
