"""The project's import graph, read from the source with ``ast`` (nothing is imported):
which of our modules each module imports, at the top or inside a function (a lazy import
still ties the two), ``if TYPE_CHECKING:`` blocks left out (they never run)."""

from __future__ import annotations

import ast
import posixpath
import re
from pathlib import Path

PACKAGES = ("worker", "backend", "hddrl")
Graph = dict[str, set[str]]


def modules(root: Path) -> dict[str, Path]:
    """Dotted name -> file of every module of :data:`PACKAGES` (a package: its __init__)."""
    out = {}
    for pkg in PACKAGES:
        for path in (root / pkg).rglob("*.py"):
            parts = list(path.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join(parts)] = path
    return out


def _type_checking(node: ast.If) -> bool:
    t = node.test
    return (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING") or (
        isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING")


def _imported(node: ast.Import | ast.ImportFrom, module: str, is_pkg: bool,
              mods: dict[str, Path]) -> list[str]:
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    base = node.module or ""
    if node.level:
        pkg = module.split(".") if is_pkg else module.split(".")[:-1]
        pkg = pkg[: len(pkg) - (node.level - 1)]
        base = ".".join(pkg + ([base] if base else []))
    subs = [f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in mods]
    # ``from pkg import sub`` imports the submodule; ``from pkg import name``, the package.
    return subs if len(subs) == len(node.names) else [base, *subs]


def edges(root: Path) -> Graph:
    """Module -> the project's modules it imports."""
    mods = modules(root)

    def known(name: str) -> str:
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name

    out: Graph = {}
    for module, path in mods.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        skip = {id(x) for n in ast.walk(tree) if isinstance(n, ast.If) and _type_checking(n)
                for x in ast.walk(n)}
        deps = set()
        for node in ast.walk(tree):
            if id(node) in skip or not isinstance(node, ast.Import | ast.ImportFrom):
                continue
            for name in _imported(node, module, path.name == "__init__.py", mods):
                k = known(name)
                # A module always loads its parent packages first: no circle through them.
                if k and k != module and not module.startswith(k + "."):
                    deps.add(k)
        out[module] = deps
    return out


def packages(graph: Graph, depth: int) -> Graph:
    """The graph between packages of ``depth`` name parts (``worker.engine``: 2)."""
    def pkg(m: str) -> str:
        return ".".join(m.split(".")[:depth])

    out: Graph = {}
    for m, deps in graph.items():
        out.setdefault(pkg(m), set()).update(pkg(d) for d in deps if pkg(d) != pkg(m))
    return out


def cycles(graph: Graph) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan), sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(found)


_TS_IMPORT = re.compile(r'^\s*(?:import|export)\s+(?!type\b)[^;]*?from\s+"(\.[^"]+)"', re.M)
_TS_SIDE = re.compile(r'^\s*import\s+"(\.[^"]+)"', re.M)


def ts_edges(src: Path) -> Graph:
    """The dashboard's graph: module (path under ``src``, no extension) -> the modules its
    relative imports load (``import type`` is erased by the compiler: left out)."""
    files = {p.relative_to(src).with_suffix("").as_posix(): p
             for p in src.rglob("*") if p.suffix in (".ts", ".tsx") and ".d." not in p.name}
    out: Graph = {}
    for name, path in files.items():
        text = path.read_text(encoding="utf-8")
        deps = set()
        for spec in [*_TS_IMPORT.findall(text), *_TS_SIDE.findall(text)]:
            target = posixpath.normpath(posixpath.join(posixpath.dirname(name), spec))
            for cand in (target, posixpath.join(target, "index")):
                if cand in files:
                    deps.add(cand)
                    break
        out[name] = deps
    return out
