"""The public API against a real server: runs, studies, validation, auth, transfer sources."""

from __future__ import annotations

import httpx
import pytest

from tests.backend.server import TINY, ProtocolWorker, ServerProcess, create_run
from worker.config.eval import evaluation_seed


def test_health_and_openapi(anon: httpx.Client) -> None:
    h = anon.get("/api/health").json()
    assert h["status"] == "ok" and h["database"] == "sqlite" and h["schema_revision"]
    paths = anon.get("/openapi.json").json()["paths"]
    for p in ("/api/runs", "/api/runs/{run_id}", "/api/runs/{run_id}/cancel",
              "/api/runs/{run_id}/metrics", "/api/runs/{run_id}/evaluations", "/api/studies",
              "/api/compare", "/api/reference", "/api/worker/claim"):
        assert p in paths


def test_create_read_and_list_runs(client: httpx.Client) -> None:
    run = create_run(client, arch="dec", seed=3)
    assert run["status"] == "queued" and run["attempts"] == 0 and run["worker"] is None
    assert run["config"]["batch_size"] == 200 and run["config"]["ppo"]["lr"] == 3e-4  # resolved
    assert run["label"] == "Dec" and run["variant"] == "scratch" and run["progress"] == 0.0
    got = client.get(f"/api/runs/{run['id']}").json()
    assert got["id"] == run["id"] and got["seed"] == 3
    listed = client.get("/api/runs", params={"arch": "dec", "status": "queued"}).json()
    assert run["id"] in [r["id"] for r in listed["items"]]
    assert all(r["arch"] == "dec" for r in listed["items"])
    assert client.get("/api/runs", params={"task": 3}).json()["total"] == 0


def test_runs_are_paginated(client: httpx.Client) -> None:
    ids = {create_run(client, seed=100 + i)["id"] for i in range(5)}
    first = client.get("/api/runs", params={"limit": 2}).json()
    second = client.get("/api/runs", params={"limit": 2, "offset": 2}).json()
    assert len(first["items"]) == 2 and len(second["items"]) == 2
    assert first["total"] >= 5 and first["limit"] == 2 and second["offset"] == 2
    assert not {r["id"] for r in first["items"]} & {r["id"] for r in second["items"]}
    assert {r["id"] for r in first["items"]} <= ids  # newest first


@pytest.mark.parametrize(("body", "field", "words"), [
    ({"arch": "xyz"}, "arch", "cen"),
    ({"task": 4}, "task", "1, 2 or 3"),
    ({"total_steps": -5}, "total_steps", "greater than 0"),
    ({"total_steps": 10**13}, "total_steps", "less than"),
    ({"seed": -1}, "seed", "greater than"),
    ({"overrides": {"batch_sise": 10}}, "overrides.batch_sise", "unknown config field"),
    ({"overrides": {"lr": -1.0}}, "overrides.lr", "lr must be"),
    ({"overrides": {"n_envs": "four"}}, "overrides.n_envs", "integer"),
    ({"overrides": {"lr": 10**400}}, "overrides", ""),
    ({"overrides": {"task": 2}}, "overrides.task", "top level"),
    ({"overrides": {**TINY, "batch_size": 1}}, "overrides.batch_size", "n_envs"),
    ({"colour": "red"}, "colour", "Extra inputs"),
    ({"llc_from": 1}, "llc_from", "flat architecture"),
    ({"arch": "cd", "llc_from": 1}, "llc_from", "Task 1 trains its low level"),
])
def test_bad_runs_are_4xx_naming_the_field(client: httpx.Client, body: dict[str, object],
                                           field: str, words: str) -> None:
    payload = {"task": 1, "arch": "cen", "seed": 0, "total_steps": 400, "overrides": TINY,
               **body}
    r = client.post("/api/runs", json=payload)
    assert r.status_code == 422, r.text
    err = r.json()
    assert err["field"] == field and field.split(".")[-1] in err["detail"]
    assert words in err["detail"]


def test_malformed_and_huge_bodies_are_4xx(client: httpx.Client) -> None:
    r = client.post("/api/runs", content=b"{not json", headers={"Content-Type":
                                                                 "application/json"})
    assert r.status_code == 422
    huge = b'{"task": 1, "arch": "cen", "pad": "' + b"x" * (17 * 2**20) + b'"}'
    r = client.post("/api/runs", content=huge, headers={"Content-Type": "application/json"})
    assert r.status_code == 413 and "larger than" in r.json()["detail"]
    r = client.post("/api/studies", json={"tasks": [1], "archs": ["cen"],
                                          "seeds": list(range(100)), "overrides": TINY,
                                          "total_steps": 400})
    assert r.status_code == 201  # 100 runs is allowed ...
    r = client.post("/api/studies", json={"tasks": [1, 2, 3], "archs": ["cen", "dec"],
                                          "seeds": list(range(100))})
    assert r.status_code == 422 and r.json()["field"] == "seeds"  # ... 600 is not
    assert client.get("/api/runs", params={"limit": 10**6}).status_code == 422
    assert client.get("/api/runs/99999999999999999999").status_code == 422


def test_mutations_need_the_token_reads_are_open_locally(server: ServerProcess,
                                                         anon: httpx.Client) -> None:
    body = {"task": 1, "arch": "cen", "total_steps": 400}
    assert anon.post("/api/runs", json=body).status_code == 401
    bad = {"Authorization": "Bearer not-the-token"}
    assert anon.post("/api/runs", json=body, headers=bad).status_code == 401
    assert anon.post("/api/worker/claim", json={"worker": "w"}).status_code == 401
    assert anon.post("/api/runs/1/cancel").status_code == 401
    assert anon.post("/api/studies", json={}).status_code == 401
    assert anon.get("/api/runs").status_code == 200  # loopback reads are open
    r = anon.post("/api/runs", json=body, headers=server.auth)
    assert r.status_code == 201


def test_study_creates_the_cross_product(client: httpx.Client) -> None:
    r = client.post("/api/studies", json={
        "name": "sweep", "tasks": [1], "archs": ["cen", "dd"], "seeds": [0, 1, 2],
        "total_steps": 400, "overrides": TINY})
    assert r.status_code == 201, r.text
    study = r.json()
    assert len(study["run_ids"]) == 6 and study["status_counts"] == {"queued": 6}
    runs = client.get("/api/runs", params={"study": study["id"], "limit": 100}).json()["items"]
    assert sorted((x["arch"], x["seed"]) for x in runs) == [
        ("cen", 0), ("cen", 1), ("cen", 2), ("dd", 0), ("dd", 1), ("dd", 2)]
    assert client.get(f"/api/studies/{study['id']}").json()["name"] == "sweep"
    bad = client.post("/api/studies", json={"tasks": [1], "archs": ["cen"], "seeds": [0],
                                            "overrides": {"epochs": 0}})
    assert bad.status_code == 422 and "epochs" in bad.json()["detail"]


def test_transfer_sources_are_checked(client: httpx.Client) -> None:
    worker = ProtocolWorker(client, "transfer-test")
    src = create_run(client, arch="cd", seed=7)
    other = create_run(client, arch="dd", seed=7)
    flat = create_run(client, arch="cen", seed=7)

    def post(**body: object) -> httpx.Response:
        return client.post("/api/runs", json={"task": 2, "arch": "cd", "total_steps": 400,
                                              "overrides": TINY, **body})

    r = post(llc_from=999_999)  # no such run: 404; a run that is no source (yet): 409
    assert r.status_code == 404 and r.json()["field"] == "llc_from", r.text
    r = post(llc_from=src["id"])
    assert r.status_code == 409 and "only a succeeded run" in r.json()["detail"]
    # Finish the three Task-1 runs (in whatever order the queue hands them out).
    done: set[int] = set()
    while not {src["id"], other["id"], flat["id"]} <= done:
        job = worker.claim()
        assert job is not None
        worker.complete_training(job)
        done.add(job["run"]["id"])
    r = post(llc_from=src["id"])
    assert r.status_code == 201, r.text
    t2 = r.json()
    assert t2["variant"] == "transfer" and t2["llc_from"] == src["id"]
    assert t2["config"]["llc_from"] == f"run:{src['id']}" and t2["config"]["ppo"]["lr"] == 3e-5
    r = post(llc_from=other["id"])
    assert r.status_code == 409 and "dd run; a cd run needs a cd source" in r.json()["detail"]
    r = post(llc_from=flat["id"])
    assert r.status_code == 409 and "cen run" in r.json()["detail"]
    r = post(llc_from=t2["id"])
    assert r.status_code == 409 and "Task-2 run" in r.json()["detail"]
    r = post(arch="dec", llc_from=src["id"])
    assert r.status_code == 422 and "flat architecture" in r.json()["detail"]
    # A sweep over Task 2 takes its source per architecture.
    r = client.post("/api/studies", json={"tasks": [2], "archs": ["cd"], "seeds": [0, 1],
                                          "llc_from": {"cd": src["id"]}, "total_steps": 400,
                                          "overrides": TINY})
    assert r.status_code == 201
    runs = [client.get(f"/api/runs/{i}").json() for i in r.json()["run_ids"]]
    assert {x["llc_from"] for x in runs} == {src["id"]}
    r = client.post("/api/studies", json={"tasks": [2], "archs": ["cd"], "seeds": [0],
                                          "llc_from": {"cd": other["id"]}})
    assert r.status_code == 409 and r.json()["field"] == "llc_from.cd"


def test_cancel_a_queued_run(client: httpx.Client) -> None:
    run = create_run(client, seed=55)
    r = client.post(f"/api/runs/{run['id']}/cancel")
    assert r.status_code == 200 and r.json()["status"] == "cancelled"
    assert client.post(f"/api/runs/{run['id']}/cancel").json()["status"] == "cancelled"
    assert client.get(f"/api/runs/{run['id']}/jobs").json()[0]["state"] == "cancelled"
    assert client.post("/api/runs/987654/cancel").status_code == 404
    r = client.post(f"/api/runs/{run['id']}/evaluations", json={"episodes": 2,
                                                                 "smoothness": [1.0]})
    assert r.status_code == 409 and "cancelled" in r.json()["detail"]


def test_reference_values_are_served(anon: httpx.Client) -> None:
    ref = anon.get("/api/reference", params={"task": 2}).json()
    rows = {(r["arch"], r["variant"]): r for r in ref["tasks"]["2"]}
    assert rows[("cd", "transfer")]["terrains"]["1.0"]["success_ratio"] == 0.996
    assert rows[("cd", "transfer")]["label"] == "C_D_TL"
    full = anon.get("/api/reference").json()
    assert set(full["tasks"]) == {"1", "2", "3"}
    t1 = {r["arch"]: r for r in full["tasks"]["1"]}
    assert t1["dd"]["terrains"]["0.6"]["power_success_mean"] == 580.76
    assert t1["dc"]["in_paper"] is False


def test_evaluation_draws_are_derived_per_run_or_paired(client: httpx.Client) -> None:
    """No seed: each run's own draws, recorded; a seed given to several runs: the same draws."""
    a, b = create_run(client, seed=71), create_run(client, arch="dec", seed=71)

    def queue(run: dict[str, object], **extra: object) -> dict[str, object]:
        r = client.post(f"/api/runs/{run['id']}/evaluations",
                        json={"episodes": 2, "smoothness": [1.0], **extra})
        assert r.status_code == 201, r.text
        config: dict[str, object] = r.json()["config"]
        return config

    own_a, own_b = queue(a), queue(b)
    assert own_a["seed"] == evaluation_seed(int(str(a["id"])), 71)
    assert own_b["seed"] == evaluation_seed(int(str(b["id"])), 71)
    assert own_a["seed"] != own_b["seed"] and own_a["draws"] == own_b["draws"] == "run"
    assert queue(a) == own_a  # derived again: the same draws for the same run
    paired = [queue(r, seed=12345) for r in (a, b)]
    assert all(c["seed"] == 12345 and c["draws"] == "paired" for c in paired)
    stored = client.get(f"/api/runs/{a['id']}/evaluations").json()
    assert [e["config"]["seed"] for e in stored] == [own_a["seed"], own_a["seed"], 12345]
    r = client.post(f"/api/runs/{a['id']}/evaluations",
                    json={"episodes": 2, "smoothness": [1.0], "seed": -3})
    assert r.status_code == 422 and r.json()["field"] == "seed"


def test_tokens_say_what_they_allow(server: ServerProcess, anon: httpx.Client) -> None:
    viewer = (server.data_dir / 'token.read').read_text().strip()
    read = {"Authorization": f"Bearer {viewer}"}
    assert anon.get("/api/auth").status_code == 401  # never open, not even locally
    # The dashboard hands the viewer the read-only token, never its own (issue 24.9).
    assert anon.get("/api/auth", headers=server.auth).json() == {"scope": "full",
                                                                 "viewer_token": viewer}
    assert anon.get("/api/auth", headers=read).json() == {"scope": "read",
                                                          "viewer_token": viewer}
    assert viewer != server.token
    body = {"task": 1, "arch": "cen", "total_steps": 400}
    assert anon.post("/api/runs", json=body, headers=read).status_code == 401
    assert anon.post("/api/worker/claim", json={"worker": "w"}, headers=read).status_code == 401
