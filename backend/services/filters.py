"""Filters of the runs list on config fields: ``lr < 1e-4``, ``n_envs = 8``, ``arch != cen``.

A filter names a config field by the key a run request sets it with (``lr``, ``epochs``,
``hidden``; ``worker.catalog.walk_fields``) and compares the run's resolved value with a
JSON value (a bare word is a string). Parsed once per request; matched in Python, since
the stored configs are JSON documents whose layout the engine owns.
"""

from __future__ import annotations

import json
import operator
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Any, Final

from pydantic import Field, StringConstraints

from backend.errors import InvalidInputError

MAX_FILTERS: Final = 20
_FILTER: Final = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_.]{0,99})\s*(<=|>=|!=|==|=|<|>)\s*(.*?)\s*$")
_OPS: Final[dict[str, Callable[[Any, Any], bool]]] = {
    "=": operator.eq, "==": operator.eq, "!=": operator.ne, "<": operator.lt,
    "<=": operator.le, ">": operator.gt, ">=": operator.ge,
}
TOP_LEVEL: Final = ("task", "arch", "seed", "total_steps")


@cache
def _paths() -> dict[str, str]:
    from worker.config.catalog import walk_fields
    from worker.config.train import TrainConfig

    return {f.key: f.path for f in walk_fields(TrainConfig)}


NUMBER: Final = r"-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?"
"""A JSON number: what an ordering (``<``, ``<=``, ...) compares with."""


def filter_pattern() -> str:
    """What :func:`parse` accepts, as a regular expression the API schema states: a known
    key, then ``=``/``==``/``!=`` and any value, or an ordering and a number."""
    keys = sorted({*_paths(), *_paths().values()}, key=lambda k: (-len(k), k))
    key = "|".join(re.escape(k) for k in keys)
    return (rf"^\s*({key})\s*((==|!=|=)\s*\S(.*\S)?|(<=|>=|<|>)\s*{NUMBER})\s*$")


FilterText = Annotated[str, StringConstraints(max_length=1000),
                       Field(json_schema_extra={"pattern": filter_pattern()})]
"""One config filter of the runs list (``lr < 1e-4``): the schema states what :func:`parse`
accepts; parse checks it, saying what is wrong in words (a pattern's mismatch would not)."""


@dataclass(frozen=True)
class ConfigFilter:
    key: str
    op: str
    value: Any

    def matches(self, config: Mapping[str, Any]) -> bool:
        found, actual = lookup(config, self.key)
        if not found:
            return self.op == "!="
        if isinstance(actual, list):
            actual = list(actual)
        if self.op in ("=", "==", "!="):
            equal = _equal(actual, self.value)
            return equal if self.op != "!=" else not equal
        if isinstance(actual, bool) or not isinstance(actual, int | float) or isinstance(
                self.value, bool) or not isinstance(self.value, int | float):
            return False
        return _OPS[self.op](actual, self.value)

    def __str__(self) -> str:
        return f"{self.key} {self.op} {json.dumps(self.value)}"


def _equal(actual: Any, wanted: Any) -> bool:
    if isinstance(actual, int | float) and isinstance(wanted, int | float) and not (
            isinstance(actual, bool) or isinstance(wanted, bool)):
        return float(actual) == float(wanted)
    return bool(actual == wanted)


def lookup(config: Mapping[str, Any], key: str) -> tuple[bool, Any]:
    """The value of ``key`` (a request key such as ``lr``, or a dotted path such as
    ``ppo.lr``) in a stored config."""
    path = _paths().get(key, key)
    node: Any = config
    for part in path.split("."):
        if not isinstance(node, Mapping) or part not in node:
            return False, None
        node = node[part]
    return True, node


def _no_constant(name: str) -> Any:
    # NaN and Infinity are no JSON (Python's json reads them): the bare word, a string.
    raise ValueError(name)


def parse(raw: list[str]) -> list[ConfigFilter]:
    """``key op value`` filters; 422 naming ``config`` for one that is not one."""
    if len(raw) > MAX_FILTERS:
        raise InvalidInputError(f"config: at most {MAX_FILTERS} filters", field="config")
    out = []
    for text in raw:
        m = _FILTER.match(text)
        if m is None or not m.group(3):
            raise InvalidInputError(
                f"config: {text[:100]!r} is not a filter such as 'lr < 1e-4' or 'n_envs = 8' "
                "(key, one of = != < <= > >=, value)", field="config")
        key, op, value_text = m.groups()
        known = _paths()
        if key not in known and key not in known.values():
            raise InvalidInputError(f"config: unknown config field {key!r} (the keys of a "
                                    "run request's overrides, e.g. lr, n_envs)", field="config")
        try:
            value = json.loads(value_text, parse_constant=_no_constant)
        except ValueError:
            value = value_text
        if op in ("<", "<=", ">", ">=") and (isinstance(value, bool)
                                             or not isinstance(value, int | float)):
            raise InvalidInputError(f"config: {key} {op} needs a number, got {value_text!r}",
                                    field="config")
        out.append(ConfigFilter(key, op, value))
    return out
