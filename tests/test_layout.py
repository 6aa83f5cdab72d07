"""The shape of the code: a module longer than about 500 lines says at its top why it is
one module (issue 25: one job per module)."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MAX_LINES = 500


def test_long_modules_say_why() -> None:
    long = []
    for pkg in ("worker", "backend", "hddrl"):
        for path in (ROOT / pkg).rglob("*.py"):
            text = path.read_text(encoding="utf-8")
            if text.count("\n") <= MAX_LINES:
                continue
            doc = ast.get_docstring(ast.parse(text)) or ""
            if "Why one module" not in doc:
                long.append(f"{path.relative_to(ROOT)} ({text.count(chr(10))} lines)")
    assert long == [], "modules over 500 lines without 'Why one module: ...' at the top"
