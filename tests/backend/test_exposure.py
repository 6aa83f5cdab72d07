"""What the service shows about itself (issue 24): no server paths in error texts, headers
that keep other sites from framing or sniffing its pages, API docs that load nothing from a
CDN, and the viewer's read-only token."""

from __future__ import annotations

from pathlib import Path

import httpx
import pytest
import yaml

from backend.errors import without_paths
from tests.backend.server import ProtocolWorker, ServerProcess, create_run, running_server

pytestmark = pytest.mark.slow


@pytest.mark.parametrize(("text", "shown"), [
    ("checkpoint /srv/data/work/worker-0/run-3/checkpoints/latest.pt refused: x",
     "checkpoint .../checkpoints/latest.pt refused: x"),
    ("[Errno 2] No such file: '/data/artifacts/blobs/ab/cd'",
     "[Errno 2] No such file: '.../ab/cd'"),
    ("cannot read /home/alice", "cannot read .../alice"),
    # Not server paths: API routes, URLs, relative names, ratios.
    ("no API route GET /api/runs/3/x", "no API route GET /api/runs/3/x"),
    ("see http://host:8000/a/b/c", "see http://host:8000/a/b/c"),
    ("DATA_DIR/token, checkpoints/step-400.pt, 5/6",
     "DATA_DIR/token, checkpoints/step-400.pt, 5/6"),
])
def test_server_paths_are_cut(text: str, shown: str) -> None:
    assert without_paths(text) == shown


def test_error_texts_name_no_server_paths(tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as server, server.client() as c:
        run = create_run(c)
        w = ProtocolWorker(c)
        job = w.claim()
        assert job is not None and job["run"]["id"] == run["id"]
        where = server.data_dir.resolve() / "work" / "worker-0" / f"run-{run['id']}"
        why = f"checkpoint {where}/checkpoints/latest.pt refused: not a plain hddrl checkpoint"
        assert w.finish(job, "failed", error=why).status_code == 200
        shown = c.get(f"/api/runs/{run['id']}").json()["error"]
        assert str(server.data_dir.resolve()) not in shown and "/work/" not in shown, shown
        assert shown.startswith("checkpoint .../checkpoints/latest.pt refused"), shown
        for item in c.get(f"/api/runs/{run['id']}/jobs").json():
            assert str(tmp_path) not in (item["error"] or "")


def _page_headers_ok(r: httpx.Response) -> None:
    csp = r.headers.get("content-security-policy", "")
    assert "frame-ancestors 'self'" in csp, (r.url, dict(r.headers))
    assert r.headers.get("x-frame-options") == "SAMEORIGIN"
    assert r.headers.get("x-content-type-options") == "nosniff"
    assert r.headers.get("referrer-policy") == "no-referrer"


def test_no_other_site_may_frame_or_sniff_the_dashboard(tmp_path: Path,
                                                        anon: httpx.Client) -> None:
    """Pages (built or not), API answers, errors and the docs all carry the headers."""
    dist = tmp_path / "dist"
    (dist / "assets").mkdir(parents=True)
    (dist / "index.html").write_text("<html><head></head><body></body></html>")
    (dist / "assets" / "app.js").write_text("console.log(1)")
    with running_server(tmp_path / "data", HDDRL_DASHBOARD_DIR=dist) as server, \
            server.client(auth=False) as c:
        for path in ("/", "/runs/12", "/assets/app.js", "/api/runs", "/api/runs/999999",
                     "/docs", "/openapi.json"):
            _page_headers_ok(c.get(path))
        _page_headers_ok(c.post("/api/runs", json={}))  # 401 from the gate
        _page_headers_ok(c.get("/api/runs", headers={"Host": "attacker.example"}))  # 400
    _page_headers_ok(anon.get("/"))  # no build: the explanation page


def test_api_docs_load_nothing_from_another_origin(anon: httpx.Client) -> None:
    page = anon.get("/docs")
    assert page.status_code == 200 and "swagger" in page.text.lower()
    assert "cdn" not in page.text.lower() and "https://" not in page.text.replace(
        "https://fastapi.tiangolo.com/img/favicon.png", ""), page.text
    assert "/docs/assets/swagger-ui-bundle.js" in page.text
    js = anon.get("/docs/assets/swagger-ui-bundle.js")
    assert js.status_code == 200 and "SwaggerUIBundle" in js.text[:5000]
    assert js.headers["content-type"].startswith("text/javascript")
    assert anon.get("/docs/assets/swagger-ui.css").status_code == 200
    assert anon.get("/docs/assets/token").status_code == 404  # only Swagger UI's own files
    assert "cdn" not in anon.get("/redoc").text  # FastAPI's CDN-loaded ReDoc is off too


def test_the_viewer_is_handed_the_read_only_token(server: ServerProcess,
                                                   anon: httpx.Client) -> None:
    viewer = anon.get("/api/auth", headers=server.auth)
    assert viewer.headers["cache-control"] == "no-store"
    assert viewer.json()["viewer_token"] == (server.data_dir / "token.read").read_text().strip()


def test_open_local_reads_can_be_turned_off_and_are_off_in_compose(tmp_path: Path) -> None:
    """Behind a proxy on the same machine every client looks local (issue 24.11)."""
    with running_server(tmp_path / "data", HDDRL_OPEN_LOCAL_READS="false") as server, \
            server.client(auth=False) as anon_local:
        r = anon_local.get("/api/runs")
        assert r.status_code == 401 and r.json()["error"] == "UnauthorizedError"
        assert anon_local.get("/api/meta").status_code == 401
        assert anon_local.get("/api/health").status_code == 200  # the compose health check
        assert anon_local.get("/api/runs", headers=server.auth).status_code == 200
    spec = yaml.safe_load((Path(__file__).parents[2] / "docker-compose.yml").read_text())
    assert spec["services"]["api"]["environment"]["HDDRL_OPEN_LOCAL_READS"] == "false"
