"""The OpenAPI document says what the API does (issue 24.12): the service's error envelope
and every status code per route, the constraints the service checks, 405 with ``Allow``;
and Schemathesis, with all its checks and phases (stateful included), finds nothing."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import httpx

from tests.backend.server import running_server

SCHEMATHESIS = Path(sys.executable).with_name("schemathesis")


def test_every_error_is_documented_in_the_envelope(anon: httpx.Client) -> None:
    doc = anon.get("/openapi.json").json()
    assert "HTTPValidationError" not in doc["components"]["schemas"]
    assert set(doc["components"]["schemas"]["ErrorBody"]["required"]) >= {"detail", "field",
                                                                         "error"}
    for path, item in doc["paths"].items():
        for method, op in item.items():
            codes = {int(c) for c in op["responses"]}
            assert {400, 503} <= codes, (method, path)
            for code in codes - {200, 201, 202, 204, 307}:
                ref = op["responses"][str(code)]["content"]["application/json"]["schema"]
                assert ref == {"$ref": "#/components/schemas/ErrorBody"}, (method, path, code)
            if method != "get":
                assert {401, 413, 507} <= codes, (method, path)
            if "{" in path:
                assert 404 in codes, (method, path)
    runs = doc["paths"]["/api/runs"]
    assert runs["get"]["security"] == [{"HTTPBearer": []}, {}]  # open locally, by design
    assert "HDDRL_OPEN_LOCAL_READS" in runs["get"]["description"]
    assert runs["post"]["security"] == [{"HTTPBearer": []}]
    assert doc["paths"]["/api/auth"]["get"]["security"] == [{"HTTPBearer": []}]
    assert "security" not in doc["paths"]["/api/health"]["get"]
    run = doc["components"]["schemas"]["RunCreate"]["properties"]
    assert run["seed"]["maximum"] == 2**31 - 1
    steps = {k: v for k, v in run["total_steps"]["anyOf"][0].items() if k != "title"}
    assert steps == {"type": "integer", "exclusiveMinimum": 0, "maximum": 1_000_000_000}


def test_integers_are_json_schemas_and_405_names_the_methods(client: httpx.Client) -> None:
    r = client.post("/api/runs", json={"task": 1.0, "arch": "cen", "seed": 4498.0,
                                       "total_steps": 400.0, "overrides": {
                                           "batch_size": 200, "minibatch_size": 64,
                                           "epochs": 1, "n_envs": 2}})
    assert r.status_code == 201 and r.json()["seed"] == 4498, r.text
    for bad in (True, "7", 1.5):
        r = client.post("/api/runs", json={"task": 1, "arch": "cen", "seed": bad})
        assert r.status_code == 422 and r.json()["field"] == "seed", (bad, r.text)
    for method, path, allow in (("OPTIONS", "/api/runs", "GET, POST"),
                                ("DELETE", "/api/runs/1/evaluations", "GET, POST"),
                                ("GET", "/api/videos", "POST"),
                                ("GET", "/api/worker/claim", "POST"),
                                ("TRACE", "/api/health", "GET")):
        r = client.request(method, path)
        assert r.status_code == 405 and r.headers["allow"] == allow, (method, path, r.text)
        assert r.json()["error"] == "HTTPError"
    r = client.get("/api/no-such-route")
    assert r.status_code == 404 and r.json()["error"] == "NotFoundError"


def test_tracker_routes_say_what_they_do(client: httpx.Client) -> None:
    """The routes added since the first schemathesis run: their statuses, 405 on a literal
    path that a parametrised route also matches, the constraints the schema states."""
    doc = client.get("/openapi.json").json()
    for path in ("/api/runs/{run_id}/bundle", "/api/studies/{study_id}/bundle", "/api/bundle"):
        assert "409" in doc["paths"][path]["get"]["responses"], path
    assert "429" in doc["paths"]["/api/watch"]["post"]["responses"]
    overrides = doc["components"]["schemas"]["RunCreate"]["properties"]["overrides"]
    assert overrides["additionalProperties"] is False
    assert overrides["properties"]["n_envs"]["maximum"] == 64
    assert overrides["properties"]["backend"]["enum"] == ["mujoco", "warp"]
    r = client.patch("/api/runs/tags", json={"run_ids": [1]})
    assert r.status_code == 405 and r.headers["allow"] == "POST", r.text
    r = client.request("OPTIONS", "/api/runs/tags")
    assert r.status_code == 405 and r.headers["allow"] == "POST", r.text
    r = client.get("/api/runs", params={"ids": 0})
    assert r.status_code == 422 and r.json()["field"].startswith("ids"), r.text
    r = client.get("/api/runs", params={"config": "lr < NaN"})
    assert r.status_code == 422 and r.json()["field"].startswith("config"), r.text
    assert client.get("/api/runs", params={"tag": ",".join(f"t{i}" for i in range(32)),
                                           "config": "lr < 1e-4"}).status_code == 200
    r = client.get("/api/compare", params={"protocol": "000"})
    assert r.status_code == 404 and r.json()["field"] == "protocol", r.text
    r = client.post("/api/runs", json={"task": 1, "arch": "cen", "total_steps": 400,
                                       "overrides": {"batch_size": 200.0, "n_envs": 2.0,
                                                     "minibatch_size": 64, "epochs": 1}})
    assert r.status_code == 201 and r.json()["config"]["batch_size"] == 200, r.text


SCHEMATHESIS_CONFIG = """
hooks = "{hooks}"

# The engine checks combinations of the overrides' values that JSON Schema cannot state
# (batch_size at least n_envs, ...; each key's type and bounds are stated): a request of
# these two operations may be schema-valid and still refused with 422 naming the field.
# A bundle is a tar file: any bytes are a binary body, few are a bundle (422 naming it).
[[operations]]
include-name = ["POST /api/runs", "POST /api/studies", "PUT /api/imports"]
checks.positive_data_acceptance.expected-statuses = [
    "2xx", "3xx", 401, 403, 404, 409, 422, 429, "5xx"]
"""


SCHEMATHESIS_HOOKS = """
import schemathesis

# A bundle upload (PUT /api/imports) is sent as the bytes it is.
schemathesis.serializer.alias("application/x-tar", "application/octet-stream")
"""


def test_schemathesis_finds_nothing(tmp_path: Path) -> None:
    """All checks, every phase; a few examples per operation (minutes, not hours)."""
    hooks = tmp_path / "hooks.py"
    hooks.write_text(SCHEMATHESIS_HOOKS)
    config = tmp_path / "schemathesis.toml"
    config.write_text(SCHEMATHESIS_CONFIG.format(hooks=hooks))
    with running_server(tmp_path / "data") as server:
        r = subprocess.run(
            [str(SCHEMATHESIS), "--config-file", str(config), "run",
             f"{server.url}/openapi.json", "--checks", "all",
             "--max-examples", "3", "--workers", "1", "--seed", "24", "--no-shrink",
             "-H", f"Authorization: Bearer {server.token}", "--wait-for-schema", "60",
             # A loaded test machine: time is not what this test is about.
             "--request-timeout", "120", "--max-response-time", "300",
             "--output-sanitize", "true"],
            capture_output=True, text=True, timeout=1200, cwd=tmp_path)
    (tmp_path / "schemathesis.out").write_text(r.stdout + r.stderr)  # all of it, to read
    assert r.returncode == 0, r.stdout[-12000:] + r.stderr[-2000:]
