"""The paper's Tables 1-3 (spec section 10), served beside our own numbers."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any, Final

from backend.errors import InvalidInputError

REFERENCE_FILE: Final = Path(__file__).resolve().parent.parent / "reference_results.json"


@cache
def reference() -> dict[str, Any]:
    """The table data; read once, it never changes while the service runs."""
    data: dict[str, Any] = json.loads(REFERENCE_FILE.read_text(encoding="utf-8"))
    return data


def for_task(task: int) -> list[dict[str, Any]]:
    rows = reference()["tasks"].get(str(task))
    if rows is None:
        raise InvalidInputError(f"task must be 1, 2 or 3; got {task}", field="task")
    return list(rows)


def row(task: int, arch: str, variant: str) -> dict[str, Any] | None:
    for r in for_task(task):
        if r["arch"] == arch and r["variant"] == variant:
            return r
    return None
