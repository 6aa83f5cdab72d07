"""Runs travel as bundles: ``hddrl import`` of run directories, packs and bundles into a
real service, ``hddrl export`` of runs and studies, and refusals that leave the database
as it was."""

from __future__ import annotations

import io
import json
import sqlite3
import tarfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import pytest

from hddrl.cli import main
from tests.backend.server import TINY, ServerProcess, wait_for
from worker.run.bundle import MANIFEST
from worker.service.loop import Worker
from worker.service.options import WorkerOptions

TRAIN = ["--batch-size", "200", "--minibatch-size", "64", "--epochs", "1", "--n-envs", "2",
         "--no-progress"]


def hddrl(capsys: pytest.CaptureFixture[str], *argv: object) -> tuple[int, str, str]:
    """The real command line, in this process; (status, stdout, stderr)."""
    capsys.readouterr()
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def made(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A CLI run evaluated with ``hddrl evaluate``, and a pack of two seeds."""
    root = tmp_path_factory.mktemp("made")
    run, pack = root / "run", root / "pack"
    assert main(["train", "--task", "1", "--arch", "cen", "--seed", "0", "--steps", "400",
                 "--out", str(run), *TRAIN]) == 0
    assert main(["evaluate", str(run), "--episodes", "2", "--smoothness", "1.0", "--n-envs",
                 "2", "--out", str(root / "ev.json"), "--no-progress"]) == 0
    assert main(["train", "--task", "1", "--arch", "dec", "--seeds", "3", "4", "--steps",
                 "200", "--out", str(pack), *TRAIN]) == 0
    return {"run": run, "ev": root / "ev.json", "pack": pack, "root": root}


@contextmanager
def _server(data_dir: Path) -> Iterator[ServerProcess]:
    # Two services start side by side with the engine loading: give them time.
    svc = ServerProcess(data_dir).start(timeout=240)
    try:
        yield svc
    finally:
        if svc.proc is not None:
            svc.proc.kill()
            svc.proc.wait()


@pytest.fixture(scope="module")
def a(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    with _server(tmp_path_factory.mktemp("a") / "data") as s:
        yield s


@pytest.fixture(scope="module")
def b(tmp_path_factory: pytest.TempPathFactory) -> Iterator[ServerProcess]:
    with _server(tmp_path_factory.mktemp("b") / "data") as s:
        yield s


def flags(svc: ServerProcess) -> list[str]:
    return ["--server", svc.url, "--token-file", str(svc.token_file)]


def work(svc: ServerProcess, tmp_path: Path, jobs: int) -> None:
    opts = WorkerOptions(server=svc.url, token=svc.token, name="w", work_dir=tmp_path / "w",
                         checkpoint_interval_s=0.0, poll_s=0.2, live_every=0)
    assert Worker(opts).run(max_jobs=jobs) == 0


def counts(svc: ServerProcess) -> dict[str, int]:
    with sqlite3.connect(svc.data_dir / "hddrl.db") as db:
        return {t: db.execute(f"SELECT count(*) FROM {t}").fetchone()[0]
                for t in ("runs", "studies", "jobs", "artifacts", "metric_points",
                          "evaluations", "evaluation_episodes")}


def test_a_cli_run_is_imported_evaluated_and_imported_once(
        made: dict[str, Path], a: ServerProcess, tmp_path: Path,
        capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = hddrl(capsys, "import", made["run"], made["ev"], *flags(a))
    assert code == 0, err
    assert out.strip().endswith("imported as run 1") and "already" not in out
    c = a.client()
    run = c.get("/api/runs/1").json()
    assert run["status"] == "succeeded" and run["steps_done"] == 400 and run["arch"] == "cen"
    assert run["origin"]["kind"] == "directories"
    assert run["origin"]["path"] == str(made["run"].resolve())
    assert run["provenance"]["versions"]["mujoco"]  # recorded by hddrl train
    arts = {x["name"]: x for x in c.get("/api/runs/1/artifacts").json()}
    assert arts["checkpoints/step-400.pt"]["step"] == 400
    assert arts["checkpoints/latest.pt"]["step"] == 400
    # Metrics with their wall times, as the directory logged them.
    lines = [json.loads(x) for x in (made["run"] / "metrics.jsonl").read_text().splitlines()]
    got = c.get("/api/runs/1/metrics", params={"keys": ["physics_steps"]}).json()
    assert got["physics_steps"]["steps"] == [x["step"] for x in lines]
    assert got["physics_steps"]["wall_times"] == pytest.approx([x["wall_time"] for x in lines])
    # The evaluation of hddrl evaluate, with its episodes and replays.
    ev_file = json.loads(made["ev"].read_text())
    (ev,) = c.get("/api/runs/1/evaluations").json()
    assert ev["status"] == "succeeded"
    assert ev["terrains"]["1.0"]["return_mean"] == pytest.approx(
        ev_file["terrains"]["1.0"]["return_mean"])
    eps = c.get(f"/api/evaluations/{ev['id']}/episodes").json()
    assert [e["return"] for e in eps] == pytest.approx([e["return"] for e in ev_file["episodes"]])
    replays = c.get("/api/runs/1/replays", params={"source": "evaluation"}).json()
    assert len(replays) == 2
    # Evaluated through the service like any run.
    queued = c.post("/api/runs/1/evaluations", json={"episodes": 2, "smoothness": [0.8]})
    assert queued.status_code == 201, queued.text
    work(a, tmp_path, 1)
    assert c.get(f"/api/evaluations/{queued.json()['id']}").json()["status"] == "succeeded"
    # The same directory again: one run.
    before = counts(a)
    code, out, _ = hddrl(capsys, "import", made["run"], *flags(a))
    assert code == 0 and out.strip().endswith("already imported as run 1")
    assert counts(a) == before


def test_a_pack_is_imported_as_its_runs(made: dict[str, Path], a: ServerProcess,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = hddrl(capsys, "import", made["pack"], *flags(a))
    assert code == 0, err
    ids = [int(line.rsplit(" ", 1)[1]) for line in out.strip().splitlines()]
    c = a.client()
    runs = [c.get(f"/api/runs/{i}").json() for i in ids]
    assert [(r["arch"], r["seed"], r["status"]) for r in runs] == [
        ("dec", 3, "succeeded"), ("dec", 4, "succeeded")]
    assert all(r["origin"]["path"].endswith(f"seed-{r['seed']}") for r in runs)


def _study(svc: ServerProcess, tmp_path: Path) -> int:
    """A study trained and evaluated through the service."""
    c = svc.client()
    study = c.post("/api/studies", json={"tasks": [1], "archs": ["cen"], "seeds": [0, 1],
                                         "total_steps": 200, "overrides": TINY}).json()
    work(svc, tmp_path, 2)
    first = study["run_ids"][0]
    r = c.post(f"/api/runs/{first}/evaluations", json={"episodes": 2, "smoothness": [1.0]})
    assert r.status_code == 201, r.text
    work(svc, tmp_path, 1)
    wait_for(lambda: c.get(f"/api/runs/{first}/evaluations").json()[0]["status"]
             == "succeeded", 30, "the evaluation")
    return int(study["id"])


@pytest.fixture(scope="module")
def study_bundle(a: ServerProcess, tmp_path_factory: pytest.TempPathFactory) -> tuple[int, Path]:
    tmp = tmp_path_factory.mktemp("study")
    sid = _study(a, tmp)
    out = tmp / "study.tar"
    assert main(["export", "--study", str(sid), "--out", str(out), *flags(a)]) == 0
    return sid, out


def test_a_study_exported_from_one_service_imports_into_another(
        study_bundle: tuple[int, Path], a: ServerProcess, b: ServerProcess,
        capsys: pytest.CaptureFixture[str]) -> None:
    sid, bundle = study_bundle
    ca, cb = a.client(), b.client()
    code, out, err = hddrl(capsys, "import", bundle, *flags(b))
    assert code == 0, err
    ids = [int(line.rsplit(" ", 1)[1]) for line in out.strip().splitlines()]
    src_ids = ca.get(f"/api/studies/{sid}").json()["run_ids"]
    runs = [cb.get(f"/api/runs/{i}").json() for i in ids]
    (new_study,) = {r["study_id"] for r in runs}
    assert cb.get(f"/api/studies/{new_study}").json()["name"] == ca.get(
        f"/api/studies/{sid}").json()["name"]
    for src, run in zip(src_ids, runs, strict=True):
        assert run["origin"]["service"] == a.url and run["origin"]["run_id"] == src
        theirs_run = ca.get(f"/api/runs/{src}").json()
        assert run["config"] == theirs_run["config"]
        # What made it: recorded by the worker's config.json, carried along.
        assert theirs_run["provenance"]["backend"] == "mujoco"
        assert theirs_run["provenance"]["cpu"]["cores"] and run["provenance"] == theirs_run[
            "provenance"]
        mine = {x["name"]: x["sha256"] for x in cb.get(f"/api/runs/{run['id']}/artifacts").json()}
        theirs = {x["name"]: x["sha256"]
                  for x in ca.get(f"/api/runs/{src}/artifacts").json()
                  if not x["name"].startswith("evaluations/")}
        # metrics.jsonl is written from the service's points (the worker's file plus the
        # system/ metrics its job loop adds): compared as metrics below, not as bytes.
        assert {k: v for k, v in mine.items()
                if not k.startswith("evaluations/") and k != "metrics.jsonl"} == {
            k: v for k, v in theirs.items() if k != "metrics.jsonl"}
        keys = ca.get(f"/api/runs/{src}/metric-keys").json()
        assert cb.get(f"/api/runs/{run['id']}/metric-keys").json() == keys
        assert cb.get(f"/api/runs/{run['id']}/metrics", params={"keys": keys[:5]}).json() == \
            ca.get(f"/api/runs/{src}/metrics", params={"keys": keys[:5]}).json()
    (ev_a,) = ca.get(f"/api/runs/{src_ids[0]}/evaluations").json()
    (ev_b,) = cb.get(f"/api/runs/{ids[0]}/evaluations").json()
    assert ev_b["terrains"] == ev_a["terrains"] and ev_b["config"] == ev_a["config"]
    eps_a = ca.get(f"/api/evaluations/{ev_a['id']}/episodes").json()
    assert cb.get(f"/api/evaluations/{ev_b['id']}/episodes").json() == eps_a
    replays = cb.get(f"/api/runs/{ids[0]}/replays", params={"source": "evaluation"}).json()
    assert len(replays) == 2 and all(r["evaluation_id"] == ev_b["id"] for r in replays)
    # Once per service: again into b, and back into a (its own runs).
    before = counts(b)
    code, out, _ = hddrl(capsys, "import", bundle, *flags(b))
    assert code == 0 and out.count("already imported as run") == 2
    assert counts(b) == before
    code, out, _ = hddrl(capsys, "import", bundle, *flags(a))
    assert code == 0 and [int(x.rsplit(" ", 1)[1]) for x in out.strip().splitlines()] == src_ids


def _rewrite(src: Path, dest: Path, change: Any) -> None:
    """``src`` with each member's bytes passed through ``change(name, data)``."""
    with tarfile.open(src) as tin, tarfile.open(dest, "w") as tout:
        for m in tin:
            f = tin.extractfile(m)
            data = change(m.name, f.read() if f else b"")
            m.size = len(data)
            tout.addfile(m, io.BytesIO(data))


def test_a_truncated_changed_or_unknown_bundle_is_refused_whole(
        study_bundle: tuple[int, Path], made: dict[str, Path], b: ServerProcess,
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    _, bundle = study_bundle
    data = bundle.read_bytes()
    truncated = tmp_path / "truncated.tar"
    truncated.write_bytes(data[: len(data) * 2 // 3])
    changed = tmp_path / "changed.tar"

    def flip(name: str, body: bytes) -> bytes:
        return body[:-1] + bytes([body[-1] ^ 1]) if name.endswith("step-200.pt") else body

    _rewrite(bundle, changed, flip)
    newer = tmp_path / "newer.tar"

    def bump(name: str, body: bytes) -> bytes:
        return json.dumps({**json.loads(body), "version": 99}).encode() if name == MANIFEST \
            else body

    _rewrite(bundle, newer, bump)
    incomplete = tmp_path / "incomplete"
    incomplete.mkdir()
    for name in ("config.json", "run.json"):
        (incomplete / name).write_bytes((made["run"] / name).read_bytes())
    before = counts(b)
    for path, why in ((truncated, "truncated"), (changed, "checksum mismatch"),
                      (newer, "version 99"), (incomplete, "no checkpoints/latest.pt")):
        code, out, err = hddrl(capsys, "import", path, *flags(b))
        assert code == 2 and out == "", (path, out)
        assert len(err.strip().splitlines()) == 1 and why in err, (path, err)
        assert counts(b) == before, path
    # What the dashboard's "Download bundle" links fetch.
    assert httpx.get(f"{b.url}/api/runs/999/bundle", timeout=10).status_code == 404
    got = httpx.get(f"{b.url}/api/runs/1/bundle", headers=b.auth, timeout=60)
    assert got.status_code == 200 and got.headers["content-type"] == "application/x-tar"
    with tarfile.open(fileobj=io.BytesIO(got.content)) as tar:
        assert tar.getnames()[0] == MANIFEST
