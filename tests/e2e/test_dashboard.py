"""The dashboard's own checks, run from pytest so that CI runs them with the rest.

* the generated API client matches the backend's OpenAPI schema (``npm run gen:api:check``);
* Vitest unit tests of the data shaping (``npm test``);
* the end-to-end test in Debian's Chromium against ``hddrl up`` (``npm run e2e``; screenshots
  in ``test-artifacts/e2e/``);
* the tracker's pages and controls (Queue, tags, filters, columns, config diff, resume,
  archive, delete) against ``hddrl up --workers 0`` (``npm run e2e:tracker``).

Each is skipped, with the reason, when its tools are missing (Node, ``frontend/node_modules``,
a build, ``/usr/bin/chromium``). ``HDDRL_E2E=0`` skips the browser test.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
FRONTEND = ROOT / "frontend"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))


def _npm(*args: str, timeout: float) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["npm", "run", "--silent", *args], cwd=FRONTEND, capture_output=True,
                          text=True, timeout=timeout, check=False)


def _need_node() -> None:
    if shutil.which("npm") is None:
        pytest.skip("npm is not installed")
    if not (FRONTEND / "node_modules").is_dir():
        pytest.skip("frontend/node_modules is missing: run 'npm ci' in frontend/")


def test_generated_client_matches_the_backend_schema() -> None:
    _need_node()
    r = _npm("gen:api:check", timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr


def test_vitest_unit_tests() -> None:
    _need_node()
    r = _npm("test", timeout=300)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-2000:]


def _browser(script: str, timeout: float) -> None:
    """Run ``npm run <script>`` (a Chromium test against ``hddrl up``); skip without its tools."""
    if os.environ.get("HDDRL_E2E") == "0":
        pytest.skip("HDDRL_E2E=0")
    _need_node()
    if not CHROMIUM.exists():
        pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium)")
    if not (FRONTEND / "dist" / "index.html").is_file():
        pytest.skip("frontend/dist is missing: run 'npm run build' in frontend/")
    r = _npm(script, timeout=timeout)
    assert r.returncode == 0, r.stdout[-6000:] + r.stderr[-3000:]


@pytest.mark.browser
@pytest.mark.timeout(900)
def test_end_to_end_in_chromium() -> None:
    _browser("e2e", timeout=840)


@pytest.mark.browser
@pytest.mark.timeout(600)
def test_the_example_study_from_the_empty_runs_page() -> None:
    """The empty Runs page loads the shipped example on a click; Compare then shows it."""
    _browser("e2e:example", timeout=540)


@pytest.mark.browser
@pytest.mark.timeout(600)
def test_tracker_pages_in_chromium() -> None:
    _browser("e2e:tracker", timeout=540)
