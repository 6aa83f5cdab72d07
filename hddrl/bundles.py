"""``hddrl import`` and ``hddrl export``: runs travel between services and machines as
bundles (``worker.run.bundle``). Both talk to a service over HTTP with a token file, like
``hddrl worker``; neither loads the learner or the web stack."""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Final

from worker.cli import nonneg_int
from worker.run.bundle import BundleError, bundle_dirs

TIMEOUT_S: Final = 3600.0
"""A large bundle takes a while to send and to check."""


def add_commands(sub: Any) -> None:
    i = sub.add_parser(
        "import", help="bring run directories, packs or bundles into a service",
        description="Import into a running service: run directories (hddrl train --out), "
                    "packs (each seed-<k>/ becomes a run), bundles (FILE.tar from hddrl "
                    "export) and result JSONs of hddrl evaluate (attached to the run "
                    "directory they name, with their replays). A run imported before is "
                    "named, not stored twice; an incomplete, changed or unknown-version "
                    "input is refused whole.")
    i.add_argument("paths", nargs="+", type=Path, metavar="PATH",
                   help="run or pack directory, FILE.tar, or an evaluation's JSON")
    _server_flags(i)
    e = sub.add_parser("export", help="write runs or a study of a service to a bundle",
                       description="Write ended runs (with the transfer sources they "
                                   "load), or every run of a study, with metrics, "
                                   "checkpoints, evaluations and replays, to a bundle "
                                   "that hddrl import reads into another service.")
    e.add_argument("run_ids", nargs="*", type=nonneg_int, metavar="RUN_ID")
    e.add_argument("--study", type=nonneg_int, default=None, metavar="ID")
    e.add_argument("--out", type=Path, required=True, metavar="FILE.tar")
    _server_flags(e)


def _server_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--server", required=True, help="the service's URL")
    p.add_argument("--token-file", required=True, type=Path,
                   help="a file holding the service's API token")


def _client(args: argparse.Namespace) -> Any:
    import httpx

    from worker.service.protocol import TokenFileError, read_token_file

    try:
        token = read_token_file(args.token_file)
    except TokenFileError as exc:
        raise BundleError(str(exc)) from None
    return httpx.Client(base_url=args.server.rstrip("/"), timeout=TIMEOUT_S,
                        headers={"Authorization": f"Bearer {token}"})


def _refused(resp: Any) -> BundleError:
    try:
        body = resp.json()
        detail = body.get("detail") or body.get("message") or body
    except (ValueError, AttributeError):
        detail = resp.text[:300]
    if isinstance(detail, dict):
        detail = detail.get("message") or json.dumps(detail)
    return BundleError(f"the service refused ({resp.status_code}): {detail}")


@contextmanager
def _built(paths: list[Path]) -> Iterator[Path]:
    """One bundle of the directories and evaluation JSONs among ``paths``."""
    with tempfile.TemporaryDirectory(prefix="hddrl-import-") as tmp:
        dirs = [p for p in paths if p.is_dir()]
        evals = [p for p in paths if p.suffix == ".json" and p.is_file()]
        out = Path(tmp) / "bundle.tar"
        bundle_dirs(dirs, evals, out)
        yield out


def _send(client: Any, path: Path) -> list[dict[str, Any]]:
    with path.open("rb") as fh:
        resp = client.put("/api/imports", content=fh,
                          headers={"Content-Type": "application/x-tar"})
    if resp.status_code != 200:
        raise _refused(resp)
    runs: list[dict[str, Any]] = resp.json()["runs"]
    return runs


def _import(args: argparse.Namespace) -> int:
    import httpx

    try:
        return _import_all(args)
    except httpx.HTTPError as exc:
        raise BundleError(f"cannot reach {args.server}: {exc}") from None


def _import_all(args: argparse.Namespace) -> int:
    paths: list[Path] = args.paths
    tars = [p for p in paths if p.is_file() and p.suffix != ".json"]
    rest = [p for p in paths if p not in tars]
    for p in rest:
        if not p.exists():
            raise BundleError(f"{p}: no such file or directory")
    if rest and not any(p.is_dir() for p in rest):
        raise BundleError("an evaluation JSON is imported with the run directory it "
                          "evaluates: name that directory too")
    with _client(args) as client:
        results: list[dict[str, Any]] = []
        for tar in tars:
            results += _send(client, tar)
        if rest:
            with _built(rest) as bundle:
                results += _send(client, bundle)
    for r in results:
        sys.stdout.write(r["message"] + "\n")
    return 0


def _export(args: argparse.Namespace) -> int:
    import httpx

    try:
        return _export_to(args)
    except httpx.HTTPError as exc:
        raise BundleError(f"cannot reach {args.server}: {exc}") from None


def _export_to(args: argparse.Namespace) -> int:
    if not args.run_ids and args.study is None:
        raise BundleError("name runs (RUN_ID...) or --study ID to export")
    if args.study is not None and args.run_ids:
        raise BundleError("give either RUN_IDs or --study, not both")
    out: Path = args.out
    if not out.parent.is_dir():
        raise BundleError(f"--out: directory {out.parent} does not exist")
    url = (f"/api/studies/{args.study}/bundle" if args.study is not None else "/api/bundle")
    params = {"run": args.run_ids} if args.study is None else None
    tmp = out.with_name(f".{out.name}.part")
    with _client(args) as client, client.stream("GET", url, params=params) as resp:
        if resp.status_code != 200:
            resp.read()
            raise _refused(resp)
        with tmp.open("wb") as fh:
            for chunk in resp.iter_bytes(1 << 20):
                fh.write(chunk)
    tmp.replace(out)
    sys.stdout.write(f"wrote {out} ({out.stat().st_size / 1e6:.1f} MB)\n")
    return 0


COMMANDS: Final[dict[str, Callable[[argparse.Namespace], int]]] = {
    "import": _import, "export": _export}
