"""``hddrl example list`` and ``hddrl example load``: the example studies shipped in
``examples/`` (bundles), loaded into a running service only when asked. Loading is an
import (``hddrl import FILE.tar``): twice gives one copy."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, Final

from worker.run.bundle import BundleError, read_manifest

ROOT: Final = Path(__file__).resolve().parent.parent
EXAMPLES: Final = ROOT / "examples"
DEFAULT: Final = "task1-cen-dec"


def add_commands(sub: Any) -> None:
    ex = sub.add_parser("example", help="the example studies shipped with hddrl",
                        description="List the example studies shipped in examples/, or load "
                                    "one into a running service (hddrl up).")
    what = ex.add_subparsers(dest="example_command", required=True, parser_class=type(ex))
    what.add_parser("list", help="the examples and what they hold")
    load = what.add_parser("load", help="import an example study into a service",
                           description="Import an example study into a running service "
                                       "(the same as hddrl import examples/NAME.tar). "
                                       "Loading it again stores nothing new.")
    load.add_argument("name", nargs="?", default=DEFAULT,
                      help=f"the example (default {DEFAULT}; see hddrl example list)")
    load.add_argument("--server", default="http://127.0.0.1:8000",
                      help="the service's URL (default: hddrl up's)")
    load.add_argument("--token-file", type=Path, default=Path("data/token"),
                      help="a file holding the service's API token (default: data/token, "
                           "where hddrl up keeps it)")


def _bundle(name: str) -> Path:
    path = EXAMPLES / f"{name}.tar"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in EXAMPLES.glob("*.tar"))) or "none"
        raise BundleError(f"no example named {name!r} (known: {known})")
    return path


def _example(args: argparse.Namespace) -> int:
    if args.example_command == "list":
        for path in sorted(EXAMPLES.glob("*.tar")):
            manifest = read_manifest(path)
            study = manifest.get("study") or {}
            sys.stdout.write(f"{path.stem}: {study.get('name') or 'runs'} "
                             f"({len(manifest['runs'])} runs, "
                             f"{path.stat().st_size / 2**20:.1f} MiB)\n")
        return 0
    from hddrl.bundles import COMMANDS as BUNDLE_COMMANDS

    # Loading is ``hddrl import examples/NAME.tar``: the same checks, the same idempotence.
    return BUNDLE_COMMANDS["import"](argparse.Namespace(
        paths=[_bundle(args.name)], server=args.server, token_file=args.token_file))


COMMANDS: Final = {"example": _example}
