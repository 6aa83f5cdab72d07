"""The shipped example study (examples/task1-cen-dec.tar): a fresh service holds nothing
until asked, loading it gives Compare's two rows of 5 seeds at 1M steps and the
reproduction view's F1, and loading it again (route or CLI) stores nothing new."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.backend.server import running_server

ROOT = Path(__file__).resolve().parents[2]
BUNDLE = ROOT / "examples" / "task1-cen-dec.tar"


@pytest.mark.skipif(not BUNDLE.is_file(), reason="examples/task1-cen-dec.tar is not here")
def test_the_example_study_loads_once_and_compares(tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as svc, svc.client() as c:
        # Never loaded without being asked.
        assert c.get("/api/runs").json()["total"] == 0
        listed = c.get("/api/examples").json()
        example = next(e for e in listed if e["name"] == "task1-cen-dec")
        assert example["runs"] == 10 and example["loaded_runs"] == 0
        assert example["study_id"] is None

        r = c.post("/api/examples/task1-cen-dec/load")
        assert r.status_code == 201, r.text
        first = r.json()
        assert len(first["runs"]) == 10 and all(x["created"] for x in first["runs"])
        study = first["study_id"]
        assert study is not None

        runs = c.get("/api/runs", params={"limit": 50}).json()["items"]
        assert len(runs) == 10
        by_arch: dict[str, set[int]] = {}
        for run in runs:
            assert run["task"] == 1 and run["status"] == "succeeded"
            assert run["steps_done"] >= 1_000_000 and run["study_id"] == study
            by_arch.setdefault(run["arch"], set()).add(run["seed"])
        assert by_arch == {"cen": {0, 1, 2, 3, 4}, "dec": {0, 1, 2, 3, 4}}

        compare = c.get("/api/compare", params={"task": 1}).json()
        rows = {row["arch"]: row for row in compare["rows"] if row["runs"]}
        assert set(rows) == {"cen", "dec"}
        for row in rows.values():
            assert sorted(row["seeds"]) == [0, 1, 2, 3, 4]
            assert min(row["steps"]) >= 1_000_000

        findings = {f["id"]: f for f in c.get("/api/reproduction").json()["findings"]}
        assert "F1" in findings
        f1_runs = {run for group in findings["F1"]["groups"] for run in group["runs"]}
        assert f1_runs == {run["id"] for run in runs}

        # Twice: nothing new, through the route and through the command line.
        again = c.post("/api/examples/task1-cen-dec/load")
        assert again.status_code == 200, again.text
        assert not any(x["created"] for x in again.json()["runs"])
        cli = subprocess.run(
            [sys.executable, "-m", "hddrl", "example", "load", "--server", svc.url,
             "--token-file", str(svc.token_file)],
            capture_output=True, text=True, timeout=300, cwd=ROOT)
        assert cli.returncode == 0, cli.stderr
        assert cli.stdout.count("already imported") == 10
        assert c.get("/api/runs").json()["total"] == 10
        listed = c.get("/api/examples").json()
        assert listed[0]["loaded_runs"] == 10 and listed[0]["study_id"] == study


def test_unknown_or_bad_example_names_are_refused(tmp_path: Path) -> None:
    with running_server(tmp_path / "data") as svc, svc.client() as c:
        r = c.post("/api/examples/no-such-example/load")
        assert r.status_code == 404 and "no-such-example" in r.json()["detail"]
        r = c.post("/api/examples/Bad_Name/load")
        assert r.status_code == 422
        anon = svc.client(auth=False)
        assert anon.post("/api/examples/task1-cen-dec/load").status_code == 401
        assert c.get("/api/runs").json()["total"] == 0
    cli = subprocess.run(
        [sys.executable, "-m", "hddrl", "example", "load", "nope", "--server",
         "http://127.0.0.1:9", "--token-file", str(tmp_path / "data" / "token")],
        capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert cli.returncode != 0
    assert "no example named 'nope'" in cli.stderr
