"""``hddrl stats compare CSV --a ROW --b ROW``: the verdicts of ``hddrl.stats.verdict`` for
anyone's numbers, without the service.

The CSV has columns ``comparison,row,run,stratum,score``: one run-level score per run and
stratum (a run's score on a terrain, a task, ...), ``comparison`` naming independent
comparisons in one file. Per comparison one JSON line on stdout; Holm's correction runs
across the comparisons of the file (``--separate``: each at the full level). ``p_value`` is
the exact one-sided p for "A better"; ``p_adjusted`` is two-sided (2 x the smaller one-sided
p, each direction at level / 2) times Holm's factor, so in a file of two comparisons the
smaller one's ``p_adjusted`` is 4 x its one-sided p; it is compared with the level.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, Final

from hddrl.stats.verdict import LEVEL, StatsInputError, Test, judge, unpaired

COLUMNS: Final = ("comparison", "row", "run", "stratum", "score")
EXIT_USAGE: Final = 2


def add_commands(sub: Any) -> None:
    """Add ``stats`` (with ``compare``) to ``sub`` (an ``add_subparsers()`` result)."""
    stats = sub.add_parser("stats", help="statistics over run scores (no service needed)")
    inner = stats.add_subparsers(dest="stats_command", required=True,
                                 parser_class=type(stats))
    c = inner.add_parser("compare", help="does row A beat row B? one JSON line per comparison",
                         description=__doc__,
                         formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("csv", type=Path, help="columns comparison,row,run,stratum,score")
    c.add_argument("--a", required=True, help="the row claimed better")
    c.add_argument("--b", required=True, help="the row it is compared against")
    c.add_argument("--lower-is-better", action="store_true",
                   help="lower scores are better (costs, power, errors)")
    c.add_argument("--level", type=float, default=LEVEL,
                   help="chance of any verdict across the file when nothing differs "
                        f"(default {LEVEL})")
    c.add_argument("--separate", action="store_true",
                   help="judge each comparison at the full level (no Holm across the file)")


def read_scores(path: Path) -> dict[str, dict[str, dict[str, dict[str, float]]]]:
    """comparison -> row -> run -> stratum -> score, checked line by line."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise StatsInputError(f"csv: cannot read {path}: {exc.strerror or exc}") from exc
    reader = csv.DictReader(text.splitlines())
    missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
    if missing:
        raise StatsInputError(f"csv: missing column(s) {', '.join(missing)} "
                              f"(needs {','.join(COLUMNS)})")
    out: dict[str, dict[str, dict[str, dict[str, float]]]] = {}
    for line, rec in enumerate(reader, start=2):
        try:
            score = float(rec["score"])
        except (TypeError, ValueError):
            raise StatsInputError(f"csv line {line}: score {rec['score']!r} is not a number"
                                  ) from None
        if not math.isfinite(score):
            raise StatsInputError(f"csv line {line}: score must be finite; got {score}")
        key = [(rec[c] or "").strip() for c in COLUMNS[:4]]
        if not key[1] or not key[2] or not key[3]:
            raise StatsInputError(f"csv line {line}: row, run and stratum must not be empty")
        cells = out.setdefault(key[0], {}).setdefault(key[1], {}).setdefault(key[2], {})
        if key[3] in cells:
            raise StatsInputError(f"csv line {line}: run {key[2]} of row {key[1]} has a "
                                  f"second score on stratum {key[3]}")
        cells[key[3]] = score
    if not out:
        raise StatsInputError("csv: no scores")
    return out


def compare_file(path: Path, a: str, b: str, lower_is_better: bool = False,
                 level: float = LEVEL, separate: bool = False) -> list[dict[str, Any]]:
    """One result per comparison of the file, in the file's order."""
    if a == b:
        raise StatsInputError("--a and --b name the same row")
    tests: list[Test] = []
    for name, rows in read_scores(path).items():
        absent = [r for r in (a, b) if r not in rows]
        if absent:
            raise StatsInputError(f"comparison {name!r}: no row {', '.join(map(repr, absent))}"
                                  f" (rows: {', '.join(sorted(rows))})")
        try:
            tests.append(unpaired(name, rows[a], rows[b], lower_is_better))
        except StatsInputError as exc:
            raise StatsInputError(f"comparison {name!r}: {exc}") from None
    if separate:
        return [judge([t], level)[0].as_dict() for t in tests]
    return [j.as_dict() for j in judge(tests, level)]


def _compare(args: argparse.Namespace) -> int:
    try:
        results = compare_file(args.csv, args.a, args.b, args.lower_is_better, args.level,
                               args.separate)
    except StatsInputError as exc:
        sys.stderr.write(f"error: {exc}\n")
        return EXIT_USAGE
    for r in results:
        sys.stdout.write(json.dumps(r) + "\n")
    return 0


def _stats(args: argparse.Namespace) -> int:
    return {"compare": _compare}[args.stats_command](args)


COMMANDS: Final[dict[str, Callable[[argparse.Namespace], int]]] = {"stats": _stats}
