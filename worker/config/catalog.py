"""The engine's catalogue: tasks, architectures, the launchable config fields and the
evaluation conditions, read from where they are defined (never restated).

Fields come from the config dataclasses: type and default from the field, help text from
its attribute docstring (:func:`field_docs`), limits from the engine's own
validation (the ``check_int`` / ``check_float`` checks in ``resolve`` and ``validate``), nested
dataclasses included. The service serves
this as ``GET /api/meta``; the dashboard's launch form, legends and evaluation dialog are
built from it.
"""

from __future__ import annotations

import ast
import dataclasses
import inspect
import sys
import textwrap
import types
import typing
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from typing import Any, Final

from worker.agents.architectures import ARCHITECTURES, TASK_INFO, architecture
from worker.agents.ppo.settings import PPO_ALIASES
from worker.config.eval import EvalConfig
from worker.config.train import CONFIG_KEYS, TrainConfig, default_lr, default_steps
from worker.sim import rewards as R

PHYSICS_DT: Final = 0.01
"""Seconds per physics step."""
FRAME_SKIP: Final = 5
"""Physics steps per environment step."""
TERRAIN_NAMES: Final = {"1.0": "flat", "0.8": "uneven", "0.6": "bumpy"}
"""The paper's evaluation terrains by smoothness (spec section 9)."""
IDENTITY_FIELDS: Final = frozenset(
    {"task", "arch", "seed", "total_steps", "llc_from", "init_from", "steps_rule"})
"""Fields a run request sets at its top level (or the service derives), not as overrides."""


@dataclass(frozen=True)
class FieldInfo:
    """One config field as a form needs it."""

    key: str
    """The key in a flat config mapping (``epochs``)."""
    path: str
    """Where it lives in the dataclasses (``ppo.n_epochs``)."""
    type: str
    """integer, number, boolean, string or a list of one of them (``integer[]``)."""
    nullable: bool
    default: Any
    help: str
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False


@cache
def field_docs(cls: type) -> dict[str, str]:
    """The attribute docstring of each field of a dataclass, whitespace-normalised."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(cls)))
    body = tree.body[0]
    assert isinstance(body, ast.ClassDef)
    docs: dict[str, str] = {}
    for node, nxt in zip(body.body, body.body[1:], strict=False):
        if (isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name)
                and isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant)
                and isinstance(nxt.value.value, str)):
            docs[node.target.id] = " ".join(nxt.value.value.split())
    return docs


@cache
def checked_limits(cls: type) -> dict[str, tuple[float, float, bool]]:
    """attr -> (low, high, low excluded) from the ``check_int`` / ``check_float`` calls of ``cls``'s
    validation methods, the bounds evaluated in the config module. A call may name its
    field by a loop variable over a tuple of names (``for name in ("a", "b"): check_int(...)``).
    """
    tree = ast.parse(textwrap.dedent(inspect.getsource(cls)))
    names = vars(sys.modules[cls.__module__])
    loops: dict[int, list[str]] = {}  # id of a loop variable's Name node -> the names
    for node in ast.walk(tree):
        if (isinstance(node, ast.For) and isinstance(node.target, ast.Name)
                and isinstance(node.iter, ast.Tuple | ast.List)):
            values = [e.value for e in node.iter.elts if isinstance(e, ast.Constant)]
            for inner in ast.walk(node):
                if isinstance(inner, ast.Name) and inner.id == node.target.id:
                    loops[id(inner)] = [str(v) for v in values]
    out: dict[str, tuple[float, float, bool]] = {}
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in ("check_int", "check_float") and len(node.args) >= 4):
            continue
        target = node.args[1]
        fields = ([str(target.value)] if isinstance(target, ast.Constant)
                  else loops.get(id(target), []))
        # Our own source: the bounds are constant expressions over the module's names.
        lo, hi = (eval(compile(ast.Expression(a), "<limits>", "eval"), dict(names))
                  for a in node.args[2:4])
        open_low = any(k.arg == "open_low" and isinstance(k.value, ast.Constant)
                       and k.value.value is True for k in node.keywords)
        for name in fields:
            out[name] = (lo, hi, open_low)
    return out


def _type_name(tp: Any) -> tuple[str, bool]:
    """(JSON-ish type name, nullable) of an annotation."""
    args = typing.get_args(tp)
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        rest = [a for a in args if a is not type(None)]
        name, _ = _type_name(rest[0]) if len(rest) == 1 else ("string", False)
        return name, len(rest) < len(args)
    if typing.get_origin(tp) is tuple:
        return f"{_type_name(args[0])[0]}[]", False
    return {bool: "boolean", int: "integer", float: "number", str: "string"}.get(
        tp, "string"), False


def _aliases() -> dict[str, str]:
    """dataclass field name -> flat key, where they differ (``n_epochs`` -> ``epochs``)."""
    return {v: k for k, v in PPO_ALIASES.items()}


def walk_fields(cls: type, prefix: str = "") -> Iterator[FieldInfo]:
    """Every leaf field of a dataclass, nested dataclasses flattened in place."""
    hints = typing.get_type_hints(cls)
    docs, limits, flat = field_docs(cls), checked_limits(cls), _aliases()
    for f in dataclasses.fields(cls):
        tp = hints[f.name]
        default = (f.default if f.default is not dataclasses.MISSING
                   else f.default_factory() if f.default_factory is not dataclasses.MISSING
                   else None)
        if dataclasses.is_dataclass(tp):
            yield from walk_fields(tp, f"{prefix}{f.name}.")  # type: ignore[arg-type]
            continue
        key = flat.get(f.name, f.name) if prefix else f.name
        name, nullable = _type_name(tp)
        lo, hi, open_low = limits.get(f.name, limits.get(key, (None, None, False)))
        yield FieldInfo(key=key, path=prefix + f.name, type=name, nullable=nullable,
                        default=list(default) if isinstance(default, tuple) else default,
                        help=docs.get(f.name, ""), minimum=lo, maximum=hi,
                        exclusive_minimum=open_low)


def launch_fields() -> list[FieldInfo]:
    """The fields a run request may set as ``overrides`` (by their flat keys)."""
    return [f for f in walk_fields(TrainConfig)
            if f.key in CONFIG_KEYS and f.key not in IDENTITY_FIELDS]


def run_field(name: str) -> FieldInfo:
    """A top-level run field (``seed``, ``total_steps``), for its help and limits."""
    return next(f for f in walk_fields(TrainConfig) if f.key == name)


def evaluation_fields() -> list[FieldInfo]:
    return list(walk_fields(EvalConfig))


def tasks() -> list[dict[str, Any]]:
    from worker.sim.envs import TASKS as ENV_TASKS  # the time limits live with the envs

    return [{"id": t.id, "name": t.name, "description": t.description,
             "max_steps": ENV_TASKS[t.id].max_steps,
             "time_limit_s": ENV_TASKS[t.id].max_steps * FRAME_SKIP * PHYSICS_DT,
             "default_lr": default_lr(t.id)} for t in TASK_INFO]


def reward_terms(code: str, task: int) -> list[str]:
    """The reward terms some level of architecture ``code`` is trained on in ``task``, in
    :data:`worker.sim.rewards.TERM_NAMES` order (the env reports every term regardless)."""
    used = {t for lv in architecture(code, task).levels for t in R.ROUTES[(task, lv.level)]}
    return [t for t in R.TERM_NAMES if t in used]


def architectures() -> list[dict[str, Any]]:
    out = []
    for a in ARCHITECTURES:
        arch = architecture(a.code, 1)
        out.append({"code": a.code, "label": a.label, "description": a.description,
                    "colour": a.colour, "hierarchical": a.hierarchical,
                    "controllers": {lv.level: lv.n_groups for lv in arch.levels},
                    "default_steps": default_steps(a.code),
                    "reward_terms": {str(t.id): reward_terms(a.code, t.id) for t in TASK_INFO}})
    return out
