"""The run-directory layout: file names and every read and write of its files.

A run directory holds ``config.json`` (the resolved config, nested form), ``run.json``
(task, arch, steps, finished, ...), ``checkpoints/latest.pt`` (the resume state),
milestone checkpoints ``checkpoints/step-<N>.pt`` (weights and normalisers only, one every
``TrainConfig.checkpoint_every`` physics steps and one at the end; N: the physics steps
trained; directories from before milestones have none) and ``metrics.jsonl``; a pack
directory holds ``pack.json`` and one run directory ``seed-<k>/`` per run. The engine, the
evaluation, the worker and the service go through this module, so the layout lives here once.

Checkpoints never execute code when loaded: they are read with ``torch.load(...,
weights_only=True)``, which admits tensors and plain Python data (dict, list, str, numbers,
None) only. Version 2 (written since packs) holds nothing else; version 1 files (before)
also hold numpy arrays, which load through an allow-list of numpy's array reconstruction.
Anything else (a pickle with a code-running ``__reduce__``, a foreign file) is refused with
a :class:`CheckpointError`.
"""

from __future__ import annotations

import json
import os
import pickle
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final

import numpy as np

from worker.config.train import TrainConfig
from worker.errors import CheckpointError, ConfigError, TrainingError

CONFIG_FILE: Final = "config.json"
PROVENANCE_KEY: Final = "provenance"
"""The key of ``config.json`` that records what made the run (not a config field)."""
RUN_FILE: Final = "run.json"
METRICS_FILE: Final = "metrics.jsonl"
CHECKPOINT_NAME: Final = "checkpoints/latest.pt"
"""The checkpoint's path inside a run directory (also its artifact name in the service)."""
CHECKPOINT: Final = Path(CHECKPOINT_NAME)
RUN_FILES: Final = (CONFIG_FILE, RUN_FILE, CHECKPOINT_NAME)
"""What a run directory needs to be resumed, evaluated or used as a transfer source."""
MILESTONE_DIR: Final = "checkpoints"
_MILESTONE: Final = re.compile(r"step-(\d+)\.pt")
MILESTONE_TOLERANCE: Final = 0.1
"""How far (a fraction of the step asked for) a checkpoint may lie from it and still count
as "at" that budget: the service's evaluation requests and budget comparisons use it."""
PACK_FILE: Final = "pack.json"
CHECKPOINT_VERSION: Final = 2
"""2: tensors and plain data only. 1: also numpy arrays (read, never written)."""
READABLE_VERSIONS: Final = frozenset({1, CHECKPOINT_VERSION})
_SEED_DIR: Final = re.compile(r"seed-(\d+)")

# numpy's own pickling of an ndarray: the only globals a version-1 checkpoint needs.
_NUMPY_ARRAY_GLOBALS: Final = [
    np._core.multiarray._reconstruct,  # type: ignore[attr-defined]
    np.ndarray, np.dtype, np.dtypes.Float64DType, np.dtypes.Float32DType, np.dtypes.BoolDType,
    np.dtypes.Int64DType,
]


def seed_dir(pack_dir: Path, seed: int) -> Path:
    """Run directory of seed ``seed`` inside a pack directory."""
    return pack_dir / f"seed-{seed}"


def seed_of(run_dir: Path) -> int | None:
    """The seed a ``seed-<k>`` directory name gives, None for other names."""
    m = _SEED_DIR.fullmatch(run_dir.name)
    return int(m.group(1)) if m else None


def read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise TrainingError(f"{path} does not exist") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise TrainingError(f"{path} is unreadable: {exc}") from None
    if not isinstance(data, dict):
        raise TrainingError(f"{path} does not hold a JSON object")
    return data


def write_json_atomic(path: Path, data: Mapping[str, Any]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=2, sort_keys=True), encoding="utf-8")
    os.replace(tmp, path)


def load_run_config(run_dir: Path) -> TrainConfig:
    """The resolved config stored in a run directory (nested or the older flat form)."""
    if not run_dir.is_dir():
        raise TrainingError(f"run directory {run_dir} does not exist")
    path = run_dir / CONFIG_FILE
    try:
        data = read_json(path)
        data.pop(PROVENANCE_KEY, None)  # what made the run, not how to train it
        return TrainConfig.from_dict(data).resolve()
    except (ConfigError, TypeError) as exc:
        raise TrainingError(f"{path}: {exc}") from None


def write_config(run_dir: Path, cfg: TrainConfig,
                 provenance: Mapping[str, Any] | None = None) -> None:
    """``config.json``: the config, and under ``provenance`` what made the run
    (``worker.run.provenance.collect``: versions, commit, CPU, backend, device)."""
    data = cfg.to_dict()
    if provenance is not None:
        data[PROVENANCE_KEY] = dict(provenance)
    write_json_atomic(run_dir / CONFIG_FILE, data)


def read_run(run_dir: Path) -> dict[str, Any]:
    """``run.json``: task, arch, steps, total_steps, iteration, finished, llc_source, ..."""
    return read_json(run_dir / RUN_FILE)


def write_run(run_dir: Path, info: Mapping[str, Any]) -> None:
    write_json_atomic(run_dir / RUN_FILE, info)


def run_steps(run_dir: Path) -> int | None:
    """The step of the checkpoint on disk, from ``run.json`` written beside it."""
    try:
        return int(read_run(run_dir)["steps"])
    except (TrainingError, ValueError, KeyError, TypeError):
        return None


# ---------------------------------------------------------------------------- checkpoints


def to_plain(value: Any) -> Any:
    """``value`` with numpy arrays and scalars turned into tensors and Python numbers."""
    # torch is imported where it is used: the service reads this module's layout (names,
    # milestone steps) and must not load the learner (tests/test_imports.py).
    import torch as th

    if isinstance(value, np.ndarray):
        return th.from_numpy(np.ascontiguousarray(value).copy())
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Mapping):
        return {k: to_plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return type(value)(to_plain(v) for v in value)
    return value


def save_checkpoint(run_dir: Path, state: Mapping[str, Any]) -> None:
    """Write ``state`` (tensors and plain data) atomically and durably as the checkpoint."""
    _save_atomic(run_dir / CHECKPOINT, state)


def _save_atomic(path: Path, state: Mapping[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    import torch as th

    th.save({**to_plain(state), "version": CHECKPOINT_VERSION}, tmp)
    with tmp.open("rb") as fh:
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def milestone_name(step: int) -> str:
    """The path of the milestone checkpoint of ``step`` in a run directory (also its
    artifact name in the service)."""
    return f"{MILESTONE_DIR}/step-{int(step)}.pt"


def milestone_step(name: str) -> int | None:
    """The step a milestone's path (``checkpoints/step-<N>.pt``) names; None for others."""
    head, _, tail = name.rpartition("/")
    m = _MILESTONE.fullmatch(tail)
    return int(m.group(1)) if m and head == MILESTONE_DIR else None


def milestones(run_dir: Path) -> list[int]:
    """Steps of the milestone checkpoints in a run directory, ascending (none: [])."""
    folder = run_dir / MILESTONE_DIR
    if not folder.is_dir():
        return []
    steps = (milestone_step(f"{MILESTONE_DIR}/{p.name}") for p in folder.iterdir())
    return sorted(s for s in steps if s is not None)


def save_milestone(run_dir: Path, state: Mapping[str, Any]) -> Path:
    """Write a milestone (``state`` holds ``physics_steps``) atomically; return its path."""
    path = run_dir / milestone_name(int(state["physics_steps"]))
    _save_atomic(path, state)
    return path


def truncate_milestones(run_dir: Path, max_step: int) -> None:
    """Drop milestones past the checkpoint a run resumes from (an attempt that died wrote
    them; the run trains those steps again)."""
    for step in milestones(run_dir):
        if step > max_step:
            (run_dir / milestone_name(step)).unlink(missing_ok=True)


def nearest(steps: Sequence[int], step: int) -> int | None:
    """The step of ``steps`` nearest ``step`` (the lower one of a tie); None if empty."""
    return min(steps, key=lambda s: (abs(s - step), s), default=None)


def near_enough(found: int, wanted: int) -> bool:
    """``found`` counts as at budget ``wanted`` (:data:`MILESTONE_TOLERANCE`)."""
    return abs(found - wanted) <= MILESTONE_TOLERANCE * wanted


def checkpoint_at(run_dir: Path, step: int | None) -> tuple[Path, int | None]:
    """The checkpoint file to evaluate: the latest (``step`` None), or the one nearest
    ``step`` among the milestones and the latest checkpoint (its step from ``run.json``),
    with the step it holds. Directories from before milestones offer their latest one."""
    latest = run_dir / CHECKPOINT
    if step is None:
        return latest, None
    found = {s: run_dir / milestone_name(s) for s in milestones(run_dir)}
    last = run_steps(run_dir) if latest.exists() else None
    if last is not None and last not in found:
        found[last] = latest
    best = nearest(list(found), step)
    if best is None:
        raise CheckpointError(f"{run_dir} has no checkpoint ({CHECKPOINT_NAME}) to evaluate")
    return found[best], best


def read_checkpoint_file(path: Path) -> dict[str, Any]:
    """Load a checkpoint file without running any code from it; refuse anything else."""
    if not path.exists():
        raise CheckpointError(f"{path} does not exist")
    import torch as th

    try:
        with th.serialization.safe_globals(_NUMPY_ARRAY_GLOBALS):
            ckpt = th.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        # weights_only refused a global: a tampered or foreign file. Name what it wanted.
        first = str(exc).strip().splitlines()
        why = next((ln.strip() for ln in first if "GLOBAL" in ln or "Unsupported" in ln),
                   "it holds objects other than tensors and plain data")
        raise CheckpointError(
            f"checkpoint {path} refused: not a plain hddrl checkpoint ({why[:160]})"
        ) from None
    except Exception as exc:
        # Any other failure of a weights-only load: a torn or foreign file (nothing of it ran).
        line = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else type(exc).__name__
        raise CheckpointError(f"checkpoint {path} is unreadable: {line}") from None
    if not isinstance(ckpt, dict) or ckpt.get("version") not in READABLE_VERSIONS:
        version = ckpt.get("version") if isinstance(ckpt, dict) else None
        raise CheckpointError(
            f"checkpoint {path} refused: not an hddrl checkpoint (version {version!r}; "
            f"readable: {', '.join(map(str, sorted(READABLE_VERSIONS)))})"
        )
    missing = [k for k in ("levels", "physics_steps", "iteration") if k not in ckpt]
    if missing or not isinstance(ckpt["levels"], dict):
        raise CheckpointError(
            f"checkpoint {path} refused: missing {', '.join(missing) or 'levels'}"
        )
    return ckpt


def load_checkpoint(run_dir: Path) -> dict[str, Any]:
    """The checkpoint of a run directory (see :func:`read_checkpoint_file`)."""
    path = run_dir / CHECKPOINT
    if not path.exists():
        raise CheckpointError(f"{run_dir} has no checkpoint ({CHECKPOINT_NAME})")
    return read_checkpoint_file(path)


def truncate_metrics(run_dir: Path, max_step: int) -> None:
    """Drop metric lines past the checkpoint (written after it by a run that died)."""
    path = run_dir / METRICS_FILE
    if not path.exists():
        return
    keep = []
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            if json.loads(line)["step"] <= max_step:
                keep.append(line)
        except (json.JSONDecodeError, KeyError, TypeError):
            continue  # a torn last line
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text("".join(f"{x}\n" for x in keep), encoding="utf-8")
    os.replace(tmp, path)


@dataclass(frozen=True)
class PackInfo:
    """``pack.json`` of a pack directory: which runs it holds."""

    key: str
    """:func:`worker.config.train.pack_key` of its runs."""
    seeds: tuple[int, ...]

    def to_dict(self) -> dict[str, Any]:
        return {"pack_key": json.loads(self.key), "seeds": list(self.seeds)}


def read_pack(pack_dir: Path) -> PackInfo | None:
    """The pack a directory holds, None if it holds none."""
    path = pack_dir / PACK_FILE
    if not path.exists():
        return None
    data = read_json(path)
    try:
        key = json.dumps(data["pack_key"], sort_keys=True, separators=(",", ":"))
        return PackInfo(key, tuple(int(s) for s in data["seeds"]))
    except (KeyError, TypeError, ValueError):
        raise TrainingError(f"{path} is not a pack description") from None


def write_pack(pack_dir: Path, info: PackInfo) -> None:
    pack_dir.mkdir(parents=True, exist_ok=True)
    write_json_atomic(pack_dir / PACK_FILE, info.to_dict())
