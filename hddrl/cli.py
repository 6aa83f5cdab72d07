"""The ``hddrl`` entry point: the engine's commands (train, evaluate, inspect, worker,
ray-workers), the service's (up, serve), ``stats`` (``hddrl.stats``), the bundles' (import,
export) and the example studies' (example). Each side declares its own; neither imports the
other, and declaring them loads neither the learner nor the web stack."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from backend import commands as service
from hddrl import bundles, examples
from hddrl.stats import command as stats
from worker import cli as engine


def build_parser() -> argparse.ArgumentParser:
    p = engine.new_parser(__doc__)
    sub = p.add_subparsers(dest="command", required=True, parser_class=type(p))
    engine.add_commands(sub)
    service.add_commands(sub)
    stats.add_commands(sub)
    bundles.add_commands(sub)
    examples.add_commands(sub)
    return p


COMMANDS = {**engine.COMMANDS, **service.COMMANDS, **stats.COMMANDS, **bundles.COMMANDS,
            **examples.COMMANDS}


def main(argv: Sequence[str] | None = None) -> int:
    return engine.main(argv, parser=build_parser, commands=COMMANDS)


if __name__ == "__main__":
    sys.exit(main())
