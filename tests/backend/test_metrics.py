"""Metric appends (idempotent, ordered) and curve queries (downsampled keeping the shape)."""

from __future__ import annotations

from typing import Any

import httpx
import numpy as np
import pytest

from backend.services.metrics import lttb
from tests.backend.server import ProtocolWorker, create_run


@pytest.fixture
def job(client: httpx.Client) -> dict[str, Any]:
    create_run(client, seed=4242)
    w = ProtocolWorker(client, "metrics")
    while (j := w.claim()) is not None:  # other modules' runs may be queued on this server
        if j["run"]["seed"] == 4242:
            return j
    raise AssertionError("the run was not claimable")


def test_appends_are_idempotent_and_ordered(client: httpx.Client, job: dict[str, Any]) -> None:
    w = ProtocolWorker(client)
    batch = [{"step": s, "wall_time": float(s), "values": {"episode/return": s * 1.5,
                                                            "pi/kl": 0.01}}
             for s in (600, 200, 400)]
    assert w.metrics(job, batch).json() == {"received": 6, "inserted": 6}
    assert w.metrics(job, batch).json() == {"received": 6, "inserted": 0}  # a retried batch
    again = [{"step": 400, "values": {"episode/return": -1.0}},
             {"step": 800, "values": {"episode/return": 12.0}}]
    assert w.metrics(job, again).json() == {"received": 2, "inserted": 1}
    run_id = job["run"]["id"]
    m = client.get(f"/api/runs/{run_id}/metrics",
                   params={"keys": ["episode/return", "pi/kl", "missing"]}).json()
    assert m["episode/return"] == {"steps": [200, 400, 600, 800],
                                   "values": [300.0, 600.0, 900.0, 12.0],  # first write wins
                                   "wall_times": [200.0, 400.0, 600.0, 0.0]}
    assert m["pi/kl"]["steps"] == [200, 400, 600]
    assert m["missing"] == {"steps": [], "values": [], "wall_times": []}
    assert client.get(f"/api/runs/{run_id}/metric-keys").json() == ["episode/return", "pi/kl"]
    row = next(r for r in client.get("/api/runs", params={"limit": 500}).json()["items"]
               if r["id"] == run_id)
    assert row["latest"] == {}  # the runs table's metrics were not logged
    assert w.metrics(job, [{"step": 900, "wall_time": 9.5, "values": {
        "episode/success_ratio": 0.25, "steps_per_second": 1e3}},
        {"step": 300, "values": {"episode/success_ratio": 0.5}}]).status_code == 200
    latest = {"episode/success_ratio": 0.25, "steps_per_second": 1e3}  # at the last step
    row = next(r for r in client.get("/api/runs", params={"limit": 500}).json()["items"]
               if r["id"] == run_id)
    assert row["latest"] == latest
    assert client.get(f"/api/runs/{run_id}").json()["latest"] == latest
    assert client.get(f"/api/runs/{run_id}").json()["steps_done"] == 900
    everything = client.get(f"/api/runs/{run_id}/metrics").json()
    assert set(everything) == {"episode/return", "pi/kl", "episode/success_ratio",
                               "steps_per_second"}


@pytest.mark.parametrize(("records", "field"), [
    ('[{"step": 1, "values": {"x": NaN}}]', "records.0.values.x"),
    ('[{"step": 1, "values": {"x": Infinity}}]', "records.0.values.x"),
    ('[{"step": -1, "values": {"x": 1}}]', "records.0.step"),
    ('[{"step": 1, "values": {"bad key": 1}}]', "records.0.values.bad key"),
    ('[{"step": 1, "values": {"x": "1e400"}}]', "records.0.values.x"),
])
def test_bad_points_are_refused(client: httpx.Client, job: dict[str, Any], records: str,
                                field: str) -> None:
    body = f'{{"lease": "{job["lease"]}", "records": {records}}}'
    r = client.post(f"/api/worker/jobs/{job['job_id']}/metrics", content=body,
                    headers={"Content-Type": "application/json"})
    assert r.status_code == 422, r.text
    assert r.json()["field"].startswith(field.rsplit(".", 1)[0])


def test_downsampling_keeps_the_shape(client: httpx.Client, job: dict[str, Any]) -> None:
    steps = np.arange(1, 2001) * 100
    values = np.sin(steps / 20_000.0)
    values[1233] = 50.0  # a spike that plain striding would drop
    values[1700] = -40.0
    records = [{"step": int(s), "values": {"curve": float(v)}}
               for s, v in zip(steps, values, strict=True)]
    w = ProtocolWorker(client)
    assert w.metrics(job, records).json()["inserted"] == 2000
    run_id = job["run"]["id"]
    full = client.get(f"/api/runs/{run_id}/metrics", params={"keys": "curve"}).json()["curve"]
    assert len(full["steps"]) == 2000
    small = client.get(f"/api/runs/{run_id}/metrics",
                       params={"keys": "curve", "max_points": 60}).json()["curve"]
    assert len(small["steps"]) == 60
    assert small["steps"][0] == 100 and small["steps"][-1] == 200_000
    assert small["steps"] == sorted(small["steps"])
    assert 50.0 in small["values"] and -40.0 in small["values"]
    assert client.get(f"/api/runs/{run_id}/metrics",
                      params={"max_points": 2}).status_code == 422


def test_lttb_picks_extremes_and_endpoints() -> None:
    x = np.arange(1000, dtype=np.float64)
    y = np.zeros(1000)
    y[500] = 10.0
    idx = lttb(x, y, 20)
    assert idx[0] == 0 and idx[-1] == 999 and 500 in idx and len(idx) == 20
    assert idx == sorted(set(idx))
    assert lttb(x[:10], y[:10], 20) == list(range(10))
