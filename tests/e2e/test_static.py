"""backend/static.py: the built dashboard at /, the SPA fallback, and the page without a build."""

from __future__ import annotations

from pathlib import Path

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from backend.api.errors import install_error_handlers
from backend.static import _file_in, login_url, mount_dashboard


def make_app(dist: Path) -> TestClient:
    app = FastAPI()
    install_error_handlers(app)

    @app.get("/api/ping")
    def ping() -> dict[str, bool]:
        return {"pong": True}

    mount_dashboard(app, dist)
    return TestClient(app)


@pytest.fixture
def dist(tmp_path: Path) -> Path:
    d = tmp_path / "dist"
    (d / "assets").mkdir(parents=True)
    (d / "index.html").write_text("<!doctype html><title>app</title>", encoding="utf-8")
    (d / "assets" / "index-abc123.js").write_text("console.log(1)", encoding="utf-8")
    (tmp_path / "secret.txt").write_text("no", encoding="utf-8")
    return d


@pytest.mark.parametrize("path", ["/", "/runs", "/runs/12", "/compare?task=2", "/launch"])
def test_pages_of_the_app_get_index_html(dist: Path, path: str) -> None:
    r = make_app(dist).get(path)
    assert r.status_code == 200
    assert "<title>app</title>" in r.text
    assert r.headers["cache-control"] == "no-cache"


def test_assets_are_cached_for_good(dist: Path) -> None:
    r = make_app(dist).get("/assets/index-abc123.js")
    assert r.status_code == 200
    assert r.text == "console.log(1)"
    assert "immutable" in r.headers["cache-control"]


def test_missing_files_and_api_paths_are_404_not_the_app(dist: Path) -> None:
    client = make_app(dist)
    assert client.get("/assets/gone.js").status_code == 404
    assert client.get("/favicon.ico").status_code == 404
    r = client.get("/api/nope")
    assert r.status_code == 404
    assert r.json()["error"] == "NotFoundError"
    assert client.get("/api/ping").json() == {"pong": True}


def test_no_escape_from_the_build_directory(dist: Path) -> None:
    for path in ("/..%2Fsecret.txt", "/assets/..%2F..%2Fsecret.txt"):
        assert make_app(dist).get(path).text != "no"
    assert _file_in(dist.resolve(), "../secret.txt") is None
    assert _file_in(dist.resolve(), "assets/index-abc123.js") is not None


def test_without_a_build_every_page_says_how_to_build(tmp_path: Path) -> None:
    r = make_app(tmp_path / "missing").get("/runs")
    assert r.status_code == 503
    assert "npm run build" in r.text
    assert make_app(tmp_path / "missing").get("/api/ping").status_code == 200


def test_head_requests_work(dist: Path) -> None:
    assert make_app(dist).head("/runs").status_code == 200


def test_login_url_keeps_the_token_in_the_fragment() -> None:
    assert login_url("http://127.0.0.1:8000/", "a/b+c") == "http://127.0.0.1:8000/#token=a%2Fb%2Bc"
