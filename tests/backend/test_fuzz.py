"""Schemathesis over the OpenAPI schema: whatever the request, never a 5xx."""

from __future__ import annotations

import httpx
import pytest
import schemathesis
from hypothesis import HealthCheck, given, settings
from schemathesis.checks import not_a_server_error

from tests.backend.server import ProtocolWorker, ServerProcess, create_run

# Bundle uploads (PUT /api/imports) are raw bytes of a tar; generated bodies go as they are
# (the service must refuse them cleanly, never with a 5xx).
schemathesis.serializer.alias("application/x-tar", "application/octet-stream")

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def api_schema(server: ServerProcess) -> schemathesis.BaseSchema:
    with server.client() as c:
        # Some state for the generated requests to hit: runs, a claimed job, metrics.
        run = create_run(c)
        create_run(c, arch="cd", seed=1)
        job = ProtocolWorker(c, "fuzz").claim()
        assert job is not None
        ProtocolWorker(c).metrics(job, [{"step": 1, "values": {"episode/return": 1.0}}])
        c.post(f"/api/runs/{run['id']}/evaluations", json={"episodes": 1, "smoothness": [1.0]})
        schema_doc = httpx.get(f"{server.url}/openapi.json").json()
    return schemathesis.openapi.from_dict(schema_doc)


def test_no_request_makes_a_server_error(api_schema: schemathesis.BaseSchema,
                                         server: ServerProcess) -> None:
    # Driven by hand rather than through schemathesis' pytest plugin, whose lazy
    # fixture loading does not support this pytest version.
    failures: list[str] = []
    operations = [result.ok() for result in api_schema.get_all_operations()]
    assert len(operations) >= 20

    for op in operations:

        @given(case=op.as_strategy())
        @settings(max_examples=15, deadline=None, derandomize=True, database=None,
                  suppress_health_check=list(HealthCheck))
        def check(case: schemathesis.Case) -> None:
            case.call_and_validate(base_url=server.url, headers=server.auth,
                                   checks=[not_a_server_error])

        try:
            check()
        except Exception as exc:  # collect all operations' failures, then report them
            failures.append(f"{op.label}: {exc}")
    assert not failures, "\n\n".join(failures)


def test_no_anonymous_request_makes_a_server_error(server: ServerProcess) -> None:
    """Garbage in odd places (paths, encodings, auth headers) is a 4xx too."""
    with httpx.Client(base_url=server.url) as c:
        for method, path, kwargs in [
            ("GET", "/api/runs/abc", {}),
            ("GET", "/api/runs/-1/metrics", {}),
            ("GET", "/api/runs", {"params": {"status": "bogus"}}),
            ("POST", "/api/runs", {"content": b"\xff\xfe", "headers": {
                "Authorization": f"Bearer {server.token}", "Content-Type": "application/json"}}),
            ("POST", "/api/runs", {"headers": {"Authorization": "Bearer \u00e9".encode()}}),
            ("POST", "/api/runs", {"headers": {"Authorization": "Basic abc"}}),
            ("PUT", "/api/worker/jobs/1/artifacts/x", {"content": b"x", "headers": {
                "Authorization": f"Bearer {server.token}", "X-Lease": "bad lease!"}}),
            ("GET", "/api/artifacts/999999", {}),
        ]:
            r = c.request(method, path, **kwargs)
            assert 400 <= r.status_code < 500, (method, path, r.status_code, r.text)
