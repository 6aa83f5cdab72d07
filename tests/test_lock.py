"""The lock (requirements/*.txt, compiled by scripts/lock.sh) agrees with pyproject.toml:
refreshed after every change of a dependency, each requirement satisfied by its pin, the
extras' files consistent with the base, every entry hashed."""

from __future__ import annotations

import importlib.util
import tomllib
from pathlib import Path
from types import ModuleType

import pytest
from packaging.requirements import Requirement
from packaging.version import Version

ROOT = Path(__file__).resolve().parent.parent
LOCK = ROOT / "requirements"
REFRESH = "run 'bash scripts/lock.sh' and commit requirements/"


def _format() -> ModuleType:
    spec = importlib.util.spec_from_file_location("lock_format", ROOT / "scripts/lock_extra.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


FMT = _format()
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
EXTRAS = sorted(PYPROJECT["project"]["optional-dependencies"])


def pins(name: str) -> dict[str, tuple[str, list[str]]]:
    entries: dict[str, tuple[str, list[str]]] = FMT.entries(LOCK / f"{name}.txt")
    return entries


def test_the_lock_was_compiled_from_this_pyproject() -> None:
    recorded = (LOCK / "inputs.sha256").read_text().strip()
    assert recorded == FMT.inputs_digest(ROOT / "pyproject.toml"), (
        f"pyproject.toml's dependencies changed since the lock was compiled: {REFRESH}")


@pytest.mark.parametrize("extra", [None, *EXTRAS])
def test_every_requirement_is_pinned_to_a_version_it_allows(extra: str | None) -> None:
    reqs = PYPROJECT["project"]["dependencies"] if extra is None else \
        PYPROJECT["project"]["optional-dependencies"][extra]
    locked = {**pins("base"), **(pins(extra) if extra else {})}
    for raw in reqs:
        req = Requirement(raw)
        name = FMT.normalize(req.name)
        assert name in locked, f"{raw}: not in the lock ({REFRESH})"
        version = locked[name][0]
        assert req.specifier.contains(Version(version), prereleases=True), (
            f"{raw}: the lock pins {version} ({REFRESH})")


def test_the_extras_add_to_the_base_with_the_same_versions() -> None:
    everything, base = pins("all"), pins("base")
    assert {p.stem for p in LOCK.glob("*.txt")} == {"all", "base", "build", *EXTRAS}
    for name in ("base", "build", *EXTRAS):
        for pkg, (version, lines) in pins(name).items():
            # pip, setuptools and wheel are only in build.txt (nothing at run time needs them)
            assert everything.get(pkg, (version,))[0] == version, (name, pkg)
            assert pkg in everything or name == "build", (name, pkg)
            assert FMT.hashes(lines), f"{name}.txt: {pkg} has no hash"
            assert name in ("base", "build") or pkg not in base, (name, pkg)
    # Together the base and the extras are the whole resolution.
    together = set(base).union(*(pins(e) for e in EXTRAS))
    assert together == set(everything)


def test_torch_is_the_cpu_build_this_project_installs() -> None:
    version, lines = pins("base")["torch"]
    assert Version(version).public == "2.13.0" and Version(version).local == "cpu"
    local = sorted(Path("/opt/wheels").glob("torch-2.13.0+cpu-cp311-*.whl"))
    if local:  # the wheel this project's machines install: its hash is the one locked
        import hashlib

        digest = hashlib.sha256(local[0].read_bytes()).hexdigest()
        assert digest in FMT.hashes(lines)
