"""The GPU session's wheel transport (bench/gpu_session): pins, split, join, --no-index install.

The real wheels come from PyPI (prepare.sh, run by hand); here a wheel built on the spot,
bigger than a part, goes through the same layout, the per-call stash, the join with its
checksums and pip's offline install, and a missing or damaged part is a clear error.
"""

from __future__ import annotations

import base64
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

from worker.sim.warp_env import TESTED_VERSIONS

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
SESSION = ROOT / "bench" / "gpu_session"


def _pins() -> dict[str, str]:
    lines = (SESSION / "wheels.txt").read_text().splitlines()
    pairs = [ln.split("==") for ln in lines if ln.strip() and not ln.startswith("#")]
    return {name.strip(): version.strip() for name, version in pairs}


def test_pins_match_the_warp_extra() -> None:
    pins = _pins()
    extra = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]["warp"]
    exact = dict(re.fullmatch(r"([\w-]+)==([\w.]+)", e).groups() for e in extra  # type: ignore[union-attr]
                 if "==" in e)
    assert {k: pins[k] for k in exact} == exact
    assert pins["mujoco-warp"] == TESTED_VERSIONS["mujoco_warp"]
    assert pins["warp-lang"] == TESTED_VERSIONS["warp"]
    assert pins["mujoco"] == pins["mujoco-core"] and pins["mujoco"].startswith("4.0.")


def _wheel(dest: Path, name: str, version: str, payload: bytes) -> Path:
    """A minimal valid wheel holding package ``name`` with a data file ``payload``."""
    dist = f"{name}-{version}.dist-info"
    files = {
        f"{name}/__init__.py": b"SIZE = %d\n" % len(payload),
        f"{name}/blob.bin": payload,
        f"{dist}/METADATA": f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n".encode(),
        f"{dist}/WHEEL": b"Wheel-Version: 1.0\nGenerator: test\nRoot-Is-Purelib: true\n"
                         b"Tag: py3-none-any\n",
    }
    record = []
    for path, data in files.items():
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        record.append(f"{path},sha256={digest},{len(data)}")
    record.append(f"{dist}/RECORD,,")
    files[f"{dist}/RECORD"] = ("\n".join(record) + "\n").encode()
    out = dest / f"{name}-{version}-py3-none-any.whl"
    with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as z:
        for path, data in files.items():
            z.writestr(path, data)
    return out


def _run(cmd: list[str], cwd: Path, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=300,
                          env={**os.environ, **env})


def test_split_stash_join_and_offline_install(tmp_path: Path) -> None:
    layout = tmp_path / "gpu"
    (layout / "download").mkdir(parents=True)
    big = _wheel(layout / "download", "warp_lang", "1.20.1", os.urandom(2_500_000))
    _wheel(layout / "download", "tinydep", "0.1", b"x")
    whole = big.read_bytes()
    made = _run(["bash", str(SESSION / "prepare.sh")], ROOT, GPU_WHEELS_DIR=str(layout),
                GPU_SKIP_DOWNLOAD="1", GPU_PART_MIB="1")
    assert made.returncode == 0, made.stderr
    assert "ready: 3 calls" in made.stdout
    assert sorted(p.name for p in layout.iterdir() if p.is_dir()) == ["1", "2", "3"]
    assert (layout / "3" / "NPARTS").read_text().strip() == "3"

    # The GPU machine: a copy of the repository that gets one folder per call.
    repo = tmp_path / "repo"
    shutil.copytree(SESSION, repo / "bench" / "gpu_session")
    work = tmp_path / "work"

    def call(k: int, *args: str) -> subprocess.CompletedProcess[str]:
        shutil.rmtree(repo / ".gpu", ignore_errors=True)
        shutil.copytree(layout / str(k), repo / ".gpu" / str(k))
        return _run(["bash", "bench/gpu_session/device.sh", *args], repo, GPU_WORK=str(work))

    assert call(1, "stash").returncode == 0
    early = call(3, "join")  # call 2 never came (say, the machine went back in between)
    assert early.returncode == 2 and "part 1 of warp_lang" in early.stderr, early.stderr
    assert "back to back" in early.stderr
    assert call(2, "stash").returncode == 0
    joined = call(3, "join")
    assert joined.returncode == 0, joined.stderr
    assert "checksums match" in joined.stdout
    assert (work / "wheels" / big.name).read_bytes() == whole

    site = tmp_path / "site"
    pip = _run([sys.executable, "-m", "pip", "install", "-q", "--no-index", "--no-deps",
                "--no-compile", "--target", str(site), *map(str, (work / "wheels").glob("*.whl"))],
               tmp_path)
    assert pip.returncode == 0, pip.stderr
    probe = _run([sys.executable, "-c", "import warp_lang, tinydep; print(warp_lang.SIZE)"],
                 tmp_path, PYTHONPATH=str(site))
    assert probe.stdout.strip() == "2500000", probe.stderr

    part = work / "parts" / f"{big.name}.part1"
    part.write_bytes(b"\0" + part.read_bytes()[1:])  # damaged in transit
    bad = _run(["bash", "bench/gpu_session/device.sh", "join"], repo, GPU_WORK=str(work))
    assert bad.returncode == 2 and "checksum" in bad.stderr, bad.stderr


@pytest.mark.parametrize("args", [["nope"], []])
def test_device_script_usage(args: list[str], tmp_path: Path) -> None:
    res = _run(["bash", str(SESSION / "device.sh"), *args], tmp_path,
               GPU_WORK=str(tmp_path / "w"))
    assert res.returncode == 2 and "usage" in res.stderr
