"""The service's commands of the ``hddrl`` command line (``up``, ``serve``, ``gc``), declared here
without importing the web stack: ``backend.cli`` loads when one of them runs."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from typing import Any, Final

from worker.cli import nonneg_int


def add_commands(sub: Any) -> None:
    """Add ``up`` and ``serve`` to ``sub`` (an ``add_subparsers()`` result)."""
    for name, helptext in (("up", "service, dashboard, viewer and local workers"),
                           ("serve", "the API only")):
        s = sub.add_parser(name, help=helptext)
        s.add_argument("--host", default="127.0.0.1")
        s.add_argument("--port", type=nonneg_int, default=8000)
        s.add_argument("--data-dir", default=None)
        if name == "up":
            s.add_argument("--workers", type=nonneg_int, default=1)
    g = sub.add_parser("gc", help="report (--dry-run) or remove artifact files no record "
                                  "refers to")
    g.add_argument("--data-dir", default=None)
    g.add_argument("--dry-run", action="store_true", help="list them and their size only")
    g.add_argument("--min-age-s", type=nonneg_int, default=3600,
                   help="leave files younger than this (an upload may still be committing)")


def _up(args: argparse.Namespace) -> int:
    from backend.cli import up

    return up(args.host, args.port, args.data_dir, args.workers)


def _serve(args: argparse.Namespace) -> int:
    from backend.cli import serve

    return serve(args.host, args.port, args.data_dir)


def _gc(args: argparse.Namespace) -> int:
    from backend.cli import gc

    return gc(args.data_dir, args.dry_run, args.min_age_s)


COMMANDS: Final[dict[str, Callable[[argparse.Namespace], int]]] = {
    "up": _up, "serve": _serve, "gc": _gc}
