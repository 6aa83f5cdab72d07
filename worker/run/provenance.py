"""What made a run: library versions, the code's git commit, Python, CPU, OS, backend and
device. Recorded in ``config.json`` (key ``provenance``) when training starts, and by the
service on the run's record; physics and learning differ between MuJoCo versions, backends
and (in the last bits) CPUs, so a result is read together with these."""

from __future__ import annotations

import os
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path
from typing import Any, Final

from worker.sim.rewards import REWARD_SCHEME

PACKAGES: Final = ("hddrl", "mujoco", "mujoco-warp", "warp-lang", "torch", "numpy",
                   "gymnasium", "stable-baselines3")
"""The distributions whose versions a run records (None: not installed)."""
_ROOT: Final = Path(__file__).resolve().parents[2]


def package_version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


def git_state(root: Path = _ROOT) -> dict[str, Any]:
    """The commit of the code that runs and whether tracked files differ from it (None
    outside a git checkout, e.g. an installed wheel)."""
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], check=True,
                                capture_output=True, text=True, timeout=10).stdout.strip()
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                 "--untracked-files=no"], check=True, capture_output=True,
                                text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit or None, "dirty": bool(status.strip())}


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def gpu_name(device: str) -> str | None:
    """The GPU a CUDA device names (only asked when torch is loaded and CUDA is up)."""
    if not device.startswith("cuda"):
        return None
    th = sys.modules.get("torch")
    try:
        if th is not None and th.cuda.is_available():
            return str(th.cuda.get_device_name(th.device(device)))
    except Exception:  # a broken driver must not stop training from recording the rest
        return None
    return None


def collect(backend: str, device: str) -> dict[str, Any]:
    """Everything :mod:`worker.run.provenance` records for a run on ``backend``/``device``."""
    return {
        "versions": {name: package_version(name) for name in PACKAGES},
        "git": git_state(),
        "python": platform.python_version(),
        "cpu": {"model": cpu_model(), "cores": os.cpu_count()},
        "os": f"{platform.system()} {platform.release()}",
        "platform": platform.platform(),
        "backend": backend,
        "device": device,
        "gpu": gpu_name(device),
        "reward_scheme": REWARD_SCHEME,
    }


NOT_RECORDED: Final = "not recorded"



def physics_key(prov: dict[str, Any] | None) -> str | None:
    """What must agree for two runs' physics to be the same: the MuJoCo version and the
    backend (with mujoco-warp's version on the warp backend). None: not recorded."""
    if not prov:
        return None
    versions = prov.get("versions") or {}
    backend = str(prov.get("backend") or "mujoco")
    key = f"mujoco {versions.get('mujoco')}, {backend}"
    if backend == "warp":
        key += f" {versions.get('mujoco-warp')}"
    return key
