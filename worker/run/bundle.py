"""Run bundles: the portable, checksummed form of runs that ``hddrl export`` writes and
``hddrl import`` reads (from a service, or from run directories trained anywhere).

A bundle is an uncompressed tar whose first member is ``hddrl-bundle.json`` (the
manifest); the other members are the runs' files, each run a normal run directory under
``runs/<k>/`` (the layout of :mod:`worker.run.rundir`)::

    hddrl-bundle.json
    runs/0/config.json  run.json  metrics.jsonl  checkpoints/latest.pt  checkpoints/step-<N>.pt
    runs/0/evaluations/0.json          # what ``hddrl evaluate`` wrote (its result JSON)
    runs/0/evaluations/0/<episode>.npz # that evaluation's replays
    runs/0/live/<slot>.npz             # live replays (from a service)

The manifest holds ``format`` ("hddrl-bundle"), ``version`` (:data:`BUNDLE_VERSION`),
``created_at``, ``origin`` (where the bundle came from: service URL or host and paths,
run ids, study id, the hddrl version), ``study`` (name, spec, origin id) or null,
``runs`` (one entry per run, see :func:`run_entry`) and ``files`` (every other member's
size and sha256). A reader refuses a bundle whose members differ from ``files`` in any
way (missing, extra, other size or checksum), an unknown format or version, and unsafe
member names, before anything is stored.

A run's ``key`` identifies what was trained (the checksums of its config, run.json and
checkpoints): importing the same run twice finds the first import. numpy-free, torch-free:
the service and the CLI both use it.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import socket
import tarfile
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Final

from worker.errors import TrainingError

MANIFEST: Final = "hddrl-bundle.json"
BUNDLE_FORMAT: Final = "hddrl-bundle"
BUNDLE_VERSION: Final = 1
READABLE_VERSIONS: Final = frozenset({BUNDLE_VERSION})
MAX_MANIFEST_BYTES: Final = 64 << 20
_PART: Final = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}$")
KEY_FILES: Final = ("config.json", "run.json")
"""With the checkpoints: the files whose content says which training a run is."""
EVALUATIONS_DIR: Final = "evaluations"


class BundleError(TrainingError):
    """A bundle or run directory cannot be read or written; the message says why."""


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def run_key(files: Mapping[str, str]) -> str:
    """The identity of a run's training from its files' checksums (name -> sha256)."""
    used = sorted(n for n in files if n in KEY_FILES or n.startswith("checkpoints/"))
    return hashlib.sha256("\n".join(f"{n} {files[n]}" for n in used).encode()).hexdigest()


def now_iso() -> str:
    return datetime.now(UTC).isoformat()


def check_member(name: str) -> str:
    """A relative path of safe parts (no ``..``, no absolute path, no hidden files)."""
    parts = name.split("/")
    if not name or len(name) > 600 or not all(_PART.match(p) for p in parts):
        raise BundleError(f"unsafe file name in the bundle: {name[:100]!r}")
    return name


# ---------------------------------------------------------------------------- writing


def write_bundle(out: Path, manifest: Mapping[str, Any],
                 files: Mapping[str, Path]) -> dict[str, Any]:
    """Write ``files`` (member name -> local file) under ``manifest`` (its ``files`` is
    filled in here) to ``out``, atomically. Returns the manifest written."""
    for name in files:
        check_member(name)
    sizes = {name: path.stat().st_size for name, path in files.items()}
    listed = {name: {"size": sizes[name], "sha256": sha256_file(path)}
              for name, path in sorted(files.items())}
    full = {**manifest, "format": BUNDLE_FORMAT, "version": BUNDLE_VERSION, "files": listed}
    data = json.dumps(full, indent=1, sort_keys=True, allow_nan=False).encode()
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=out.parent, prefix=f".{out.name}.", suffix=".tmp")
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "wb") as fh, tarfile.open(fileobj=fh, mode="w",
                                                     format=tarfile.PAX_FORMAT) as tar:
            info = tarfile.TarInfo(MANIFEST)
            info.size, info.mtime, info.mode = len(data), int(datetime.now(UTC).timestamp()), 0o644
            tar.addfile(info, io.BytesIO(data))
            for name, path in sorted(files.items()):
                member = tarfile.TarInfo(name)
                member.size, member.mtime, member.mode = sizes[name], int(
                    path.stat().st_mtime), 0o644
                with path.open("rb") as src:
                    tar.addfile(member, src)
        os.replace(tmp, out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return full


# ---------------------------------------------------------------------------- reading


def read_bundle(path: Path, dest: Path) -> dict[str, Any]:
    """Check ``path`` and extract its files into ``dest`` (empty); returns the manifest.

    Raises :class:`BundleError` with one line naming the problem: not a bundle, an
    unknown version, a truncated file, a member missing, extra or changed."""
    try:
        tar = tarfile.open(path, mode="r:")  # noqa: SIM115  (closed by the with below)
    except (tarfile.TarError, OSError) as exc:
        raise BundleError(f"{path.name} is not an hddrl bundle (not a tar file: {exc})"
                          ) from None
    with tar:
        try:
            first, manifest = _first(tar, path)
            files: dict[str, Any] = manifest["files"]
            seen: set[str] = set()
            for member in tar:  # iterates from the start: the manifest again, first
                if member.offset == first.offset:
                    continue
                _extract(tar, member, files, dest)
                seen.add(member.name)
        except tarfile.TarError as exc:
            raise BundleError(f"{path.name} is truncated or damaged ({exc})") from None
        except OSError as exc:
            raise BundleError(f"{path.name} could not be read ({exc})") from None
    missing = sorted(set(files) - seen)
    if missing:
        raise BundleError(f"{path.name} is incomplete or truncated: {missing[0]} is missing"
                          + (f" (and {len(missing) - 1} more files)" if len(missing) > 1 else ""))
    return manifest


def read_manifest(path: Path) -> dict[str, Any]:
    """The manifest of the bundle at ``path``, checked, without reading the other members
    (listing a bundle: what it holds, its runs' keys). :class:`BundleError` as
    :func:`read_bundle`; the members themselves are checked only by :func:`read_bundle`."""
    try:
        with tarfile.open(path, mode="r:") as tar:
            return _first(tar, path)[1]
    except tarfile.TarError as exc:
        raise BundleError(f"{path.name} is not an hddrl bundle (not a tar file: {exc})"
                          ) from None
    except OSError as exc:
        raise BundleError(f"{path.name} could not be read ({exc})") from None


def _first(tar: tarfile.TarFile, path: Path) -> tuple[tarfile.TarInfo, dict[str, Any]]:
    """The manifest member (it must come first) and the manifest, checked."""
    first = tar.next()
    if first is None or first.name != MANIFEST or not first.isfile():
        raise BundleError(f"{path.name} is not an hddrl bundle (no {MANIFEST} first)")
    if first.size > MAX_MANIFEST_BYTES:
        raise BundleError(f"{MANIFEST} is larger than {MAX_MANIFEST_BYTES} bytes")
    fh = tar.extractfile(first)
    raw = fh.read() if fh is not None else b""
    if len(raw) != first.size:
        raise BundleError(f"{path.name} is truncated (in {MANIFEST})")
    return first, _manifest(raw)


def _manifest(raw: bytes) -> dict[str, Any]:
    try:
        manifest = json.loads(raw)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise BundleError(f"{MANIFEST} is not JSON ({exc})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != BUNDLE_FORMAT:
        raise BundleError(f"{MANIFEST}: not an hddrl bundle (format "
                          f"{manifest.get('format') if isinstance(manifest, dict) else None!r})")
    version = manifest.get("version")
    if version not in READABLE_VERSIONS:
        raise BundleError(f"{MANIFEST}: bundle version {version!r} is unknown to this hddrl "
                          f"(reads {', '.join(map(str, sorted(READABLE_VERSIONS)))}); "
                          "upgrade hddrl to import it")
    files, runs = manifest.get("files"), manifest.get("runs")
    if not isinstance(files, dict) or not isinstance(runs, list) or not runs:
        raise BundleError(f"{MANIFEST}: 'files' and a non-empty 'runs' list are required")
    for name, meta in files.items():
        check_member(name)
        if not (isinstance(meta, dict) and isinstance(meta.get("size"), int)
                and isinstance(meta.get("sha256"), str)):
            raise BundleError(f"{MANIFEST}: files[{name!r}] needs size and sha256")
    for k, run in enumerate(runs):
        if not isinstance(run, dict) or not isinstance(run.get("dir"), str) or not isinstance(
                run.get("key"), str):
            raise BundleError(f"{MANIFEST}: runs[{k}] needs 'dir' and 'key'")
        if f"{run['dir']}/config.json" not in files:
            raise BundleError(f"{MANIFEST}: runs[{k}] ({run['dir']}) has no config.json")
    return manifest


def _extract(tar: tarfile.TarFile, member: tarfile.TarInfo, files: Mapping[str, Any],
             dest: Path) -> None:
    name = member.name
    if name == MANIFEST or name not in files:
        raise BundleError(f"the bundle holds {name[:100]!r}, which its manifest does not list")
    if not member.isfile():
        raise BundleError(f"{name}: not a regular file (links and devices are refused)")
    want = files[name]
    if member.size != want["size"]:
        raise BundleError(f"{name}: {member.size} bytes, the manifest says {want['size']}: "
                          "changed after export")
    src = tar.extractfile(member)
    if src is None:
        raise BundleError(f"{name}: unreadable")
    out = dest / check_member(name)
    out.parent.mkdir(parents=True, exist_ok=True)
    h, size = hashlib.sha256(), 0
    with out.open("wb") as fh:
        for chunk in iter(lambda: src.read(1 << 20), b""):
            h.update(chunk)
            size += len(chunk)
            fh.write(chunk)
    if size != want["size"]:
        raise BundleError(f"the bundle is truncated (in {name})")
    if h.hexdigest() != want["sha256"]:
        raise BundleError(f"{name}: checksum mismatch: the file changed after export (or "
                          "the bundle is damaged)")


# ---------------------------------------------------------------------------- run directories


def origin_here(**extra: Any) -> dict[str, Any]:
    """Where a bundle is made: this host and the hddrl version, plus ``extra``."""
    from worker.run.provenance import package_version

    return {"host": socket.gethostname(), "hddrl": package_version("hddrl"), **extra}


def run_dirs(paths: Iterable[Path]) -> list[Path]:
    """Run directories named by ``paths``: a run directory itself, or each ``seed-<k>/`` of
    a pack directory (``pack.json``)."""
    out: list[Path] = []
    for p in paths:
        if (p / "config.json").is_file():
            out.append(p)
        elif (p / "pack.json").is_file():
            seeds = sorted((d for d in p.glob("seed-*") if d.is_dir()),
                           key=lambda d: int(d.name.split("-", 1)[1])
                           if d.name.split("-", 1)[1].isdigit() else -1)
            if not seeds:
                raise BundleError(f"{p}: a pack directory without seed-<k>/ run directories")
            out += seeds
        elif p.is_dir():
            raise BundleError(f"{p}: not a run directory (no config.json) nor a pack "
                              "(no pack.json)")
        else:
            raise BundleError(f"{p}: no such directory")
    return out


def bundle_dirs(paths: Sequence[Path], evaluations: Sequence[Path], out: Path) -> dict[str, Any]:
    """A bundle of run directories (single runs and packs' ``seed-<k>/``) and the result
    JSONs of ``hddrl evaluate`` (each attached to the run its ``run_dir`` names, with the
    replays its ``replay_dir`` holds). Refuses an incomplete directory, naming what is
    missing."""
    dirs = run_dirs(paths)
    by_path = {d.resolve(): k for k, d in enumerate(dirs)}
    if len(by_path) != len(dirs):
        raise BundleError("a run directory is named twice")
    files: dict[str, Path] = {}
    runs: list[dict[str, Any]] = []
    for k, d in enumerate(dirs):
        runs.append(_dir_entry(d, f"runs/{k}", files))
    for entry, d in zip(runs, dirs, strict=True):  # a transfer source imported alongside
        src = _read_json(d / "config.json").get("llc_from")
        if isinstance(src, str) and Path(src).resolve() in by_path:
            entry["llc_from"] = by_path[Path(src).resolve()]
    for ev_path in evaluations:
        result = _read_json(ev_path)
        if "terrains" not in result or "episodes" not in result:
            raise BundleError(f"{ev_path}: not a result of hddrl evaluate (no terrains/episodes)")
        target = Path(str(result.get("run_dir", ""))).resolve()
        if target not in by_path:
            raise BundleError(f"{ev_path}: evaluates {result.get('run_dir')!r}, which is not "
                              "among the run directories to import")
        k = by_path[target]
        entry = runs[k]
        j = len(entry["evaluations"])
        base = f"{entry['dir']}/{EVALUATIONS_DIR}/{j}"
        tmp_json = out.parent / f".{out.name}.ev{k}-{j}.json"
        body = {key: v for key, v in result.items() if key not in {"run_dir", "replay_dir"}}
        tmp_json.write_text(json.dumps(body, allow_nan=True), encoding="utf-8")
        files[f"{base}.json"] = tmp_json
        replay_dir = result.get("replay_dir")
        for ep in result["episodes"]:
            name = ep.get("replay") if isinstance(ep, dict) else None
            if replay_dir and isinstance(name, str):
                src = Path(replay_dir) / name
                if not src.is_file():
                    raise BundleError(f"{ev_path}: replay {src} is missing")
                files[f"{base}/{check_member(name)}"] = src
        entry["evaluations"].append({"file": f"{base}.json", "replays": base,
                                     "config": evaluation_config(body)})
    manifest = {"created_at": now_iso(), "study": None, "runs": runs,
                "origin": origin_here(kind="directories",
                                      paths=[str(p.resolve()) for p in paths])}
    try:
        return write_bundle(out, manifest, files)
    finally:
        for name, path in files.items():
            if name.endswith(".json") and path.name.startswith(f".{out.name}.ev"):
                path.unlink(missing_ok=True)


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise BundleError(f"{path}: unreadable ({exc})") from None
    if not isinstance(data, dict):
        raise BundleError(f"{path}: not a JSON object")
    return data


def _dir_entry(d: Path, base: str, files: dict[str, Path]) -> dict[str, Any]:
    """The manifest entry of one run directory; adds its files to ``files``."""
    for need in ("config.json", "run.json", "checkpoints/latest.pt"):
        if not (d / need).is_file():
            raise BundleError(f"{d}: incomplete run directory: no {need}")
    run = _read_json(d / "run.json")
    own: dict[str, Path] = {"config.json": d / "config.json", "run.json": d / "run.json"}
    if (d / "metrics.jsonl").is_file():
        own["metrics.jsonl"] = d / "metrics.jsonl"
    for ckpt in sorted((d / "checkpoints").glob("*.pt")):
        own[f"checkpoints/{ckpt.name}"] = ckpt
    for name, path in own.items():
        files[f"{base}/{name}"] = path
    sums = {name: sha256_file(path) for name, path in own.items()}
    config = _read_json(d / "config.json")
    return {
        "dir": base, "key": run_key(sums), "origin_id": None, "path": str(d.resolve()),
        "status": "succeeded" if run.get("finished") else "cancelled",
        "steps_done": int(run.get("steps") or 0),
        "llc_from": None, "llc_from_key": None,
        "variant": "transfer" if config.get("llc_from") else "scratch",
        "provenance": config.get("provenance"), "evaluations": [],
    }


def evaluation_config(result: Mapping[str, Any]) -> dict[str, Any]:
    """The service's record of an evaluation (``Evaluation.config``) from its result."""
    terrains = list(result.get("terrains") or {})
    n = max((int(c.get("episodes", 0)) for c in (result.get("terrains") or {}).values()
             if isinstance(c, dict)), default=0)
    config: dict[str, Any] = {
        "episodes": n, "smoothness": [float(s) for s in terrains],
        "deterministic": bool(result.get("deterministic", False)),
        "seed": result.get("seed"), "draws": "run",
        "condition": result.get("condition") or {"name": "nominal"},
    }
    if result.get("step") is not None:
        config["step"] = config["requested_step"] = int(result["step"])
    return config

