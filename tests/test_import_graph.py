"""The library's import graph has no cycles and no module imports another's private names.

Cycles count at the type level too: grimp's graph includes `if TYPE_CHECKING:` imports and
imports inside functions, so a cycle hidden by a lazy import is still a cycle. A private name
is one that starts with a single underscore; importing it from another module (`from m import
_x`, or `m._x` on an imported module) couples the two to an internal detail, so a name shared
across modules is public. Both detectors are tested on a small package built in `tmp_path`, so
that they cannot pass by finding nothing.
"""

from __future__ import annotations

import ast
import sys
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("s3o_compile", "s3o_ground", "s3o_exec")


def import_cycles(packages: Sequence[str]) -> list[list[str]]:
    """Every cycle of module imports among `packages` (type-checking and lazy imports included),
    each closed (first module repeated): per strongly connected component, the shortest cycle
    through its first module, then through each member no listed cycle passes through yet."""
    graph = grimp.build_graph(*packages, cache_dir=None)
    edges = {}
    for m in sorted(graph.modules):
        own = _ancestors(m)
        direct = graph.find_modules_directly_imported_by(m) & graph.modules
        # Importing a.b.c runs a/b/__init__.py first: an edge to each package above the target
        # that does not contain the importer (those are already being imported).
        implied = {p for n in direct for p in _ancestors(n) if p not in own and p != m} & graph.modules
        edges[m] = sorted(direct | implied)
    cycles: list[list[str]] = []
    for comp in _components(edges):
        if len(comp) == 1 and comp[0] not in edges[comp[0]]:
            continue
        covered: set[str] = set()
        for m in comp:
            if m not in covered:
                cycles.append(_shortest_cycle(m, edges, set(comp)))
                covered.update(cycles[-1])
    return cycles


def _ancestors(module: str) -> set[str]:
    parts = module.split(".")
    return {".".join(parts[:i]) for i in range(1, len(parts))}


def _components(edges: dict[str, list[str]]) -> list[list[str]]:
    """Strongly connected components (Tarjan, iterative), each sorted, in sorted order."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []
    for root in edges:
        if root in index:
            continue
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on.add(root)
        while work:
            node, it = work[-1]
            nxt = next(it, None)
            if nxt is None:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    comp = []
                    while True:
                        m = stack.pop()
                        on.discard(m)
                        comp.append(m)
                        if m == node:
                            break
                    out.append(sorted(comp))
            elif nxt not in index:
                index[nxt] = low[nxt] = len(index)
                stack.append(nxt)
                on.add(nxt)
                work.append((nxt, iter(edges[nxt])))
            elif nxt in on:
                low[node] = min(low[node], index[nxt])
    return sorted(out)


def _shortest_cycle(first: str, edges: dict[str, list[str]], comp: set[str]) -> list[str]:
    """The shortest path first -> ... -> first inside one component (breadth-first)."""
    parent: dict[str, str] = {}
    frontier = [first]
    while frontier:
        nxt = []
        for m in frontier:
            for n in edges[m]:
                if n == first:
                    chain = [m]
                    while chain[-1] != first:
                        chain.append(parent[chain[-1]])
                    return [*chain[::-1], first]
                if n in comp and n not in parent:
                    parent[n] = m
                    nxt.append(n)
        frontier = nxt
    raise AssertionError(f"{first} is on no cycle")  # unreachable for a component


def _module_name(path: Path, base: Path) -> str:
    parts = list(path.relative_to(base).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def private_imports(files: Iterable[Path], base: Path) -> list[str]:
    """`file:line: name` for every private name one module takes from another: `from m import
    _x` (absolute or relative, m not the file itself) and `alias._x` where `alias` is a module
    the file imported (`import m as alias`, `from pkg import m`)."""
    found = []
    for path in sorted(files):
        name = _module_name(path, base)
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        tree = ast.parse(path.read_text(), str(path))
        modules: dict[str, str] = {}  # local names bound to imported modules -> module
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for a in node.names:
                    if a.asname:
                        modules[a.asname] = a.name
                    else:
                        modules[a.name.partition(".")[0]] = a.name.partition(".")[0]
                    if _private(a.name.rpartition(".")[2]):
                        found.append(f"{path.relative_to(base)}:{node.lineno}: {a.name}")
            elif isinstance(node, ast.ImportFrom):
                source = _resolve(node, package)
                for a in node.names:
                    if _private(a.name) and source != name:
                        found.append(f"{path.relative_to(base)}:{node.lineno}: {source}.{a.name}")
                    elif _is_module(f"{source}.{a.name}", base):
                        modules[a.asname or a.name] = f"{source}.{a.name}"
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and _private(node.attr):
                dotted = _dotted(node.value)
                if dotted is None or dotted.partition(".")[0] not in modules:
                    continue
                head, _, rest = dotted.partition(".")
                target = ".".join(filter(None, [modules[head], rest]))
                if target != name and _is_module(target, base):
                    found.append(f"{path.relative_to(base)}:{node.lineno}: {dotted}.{node.attr}")
    return sorted(set(found), key=lambda f: (f.split(":")[0], int(f.split(":")[1]), f))


def _dotted(node: ast.expr) -> str | None:
    """`a.b.c` for a chain of names, else None."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        head = _dotted(node.value)
        return None if head is None else f"{head}.{node.attr}"
    return None


def _resolve(node: ast.ImportFrom, package: str) -> str:
    if not node.level:
        return node.module or ""
    parts = package.split(".")
    head = parts[: len(parts) - node.level + 1]
    return ".".join([*head, node.module] if node.module else head)


def _is_module(dotted: str, base: Path) -> bool:
    path = base.joinpath(*dotted.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _library_files(base: Path, roots: Iterable[str]) -> list[Path]:
    return [p for root in roots for p in (base / root).rglob("*.py")]


def _format_cycles(cycles: list[list[str]]) -> str:
    return "\n".join(" -> ".join(c) for c in cycles)


def test_no_import_cycles() -> None:
    cycles = import_cycles(PACKAGES)
    assert not cycles, f"{len(cycles)} import cycle(s):\n{_format_cycles(cycles)}"


def test_no_private_names_across_modules() -> None:
    found = private_imports(_library_files(ROOT, (*PACKAGES, "tests")), ROOT)
    assert not found, f"{len(found)} private name(s) imported across modules:\n" + "\n".join(found)


@pytest.fixture
def toy(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A package `toy_cycle`: a -> b -> c -> a (b's import lazy, c's only under TYPE_CHECKING);
    f -> p.other, which runs p/__init__.py -> p.inner -> f (hidden as `task -> tidy -> emit`
    was: no module imports `toy_cycle.p` by name); d and e import private names."""
    pkg = tmp_path / "toy_cycle"
    (pkg / "p").mkdir(parents=True)
    files = {
        "__init__.py": "",
        "a.py": "from toy_cycle import b\n",
        "b.py": "def f():\n    from toy_cycle.c import g\n    return g\n",
        "c.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from toy_cycle import a\ndef g(): ...\n",
        "d.py": "import toy_cycle.a\nfrom toy_cycle.b import _hidden\nfrom . import c\nx = c._inner + toy_cycle.a._y\n",
        "e.py": "from .d import x\nfrom .b import _f\nfrom toy_cycle import d\ny = d.x + d._z\n",
        "f.py": "from toy_cycle.p.other import z\nh = z\n",
        "p/__init__.py": "from toy_cycle.p.inner import k\n",
        "p/inner.py": "def k():\n    from toy_cycle.f import h\n    return h\n",
        "p/other.py": "z = 1\n",
    }
    for name, text in files.items():
        (pkg / name).write_text(text)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    for mod in [m for m in sys.modules if m == "toy_cycle" or m.startswith("toy_cycle.")]:
        del sys.modules[mod]


def test_cycle_detector_finds_lazy_type_level_and_package_cycles(toy: Path) -> None:
    assert import_cycles(["toy_cycle"]) == [
        ["toy_cycle.a", "toy_cycle.b", "toy_cycle.c", "toy_cycle.a"],
        ["toy_cycle.f", "toy_cycle.p", "toy_cycle.p.inner", "toy_cycle.f"],
    ]


def test_private_detector_finds_both_forms(toy: Path) -> None:
    found = private_imports(_library_files(toy, ["toy_cycle"]), toy)
    assert found == [
        "toy_cycle/d.py:2: toy_cycle.b._hidden",
        "toy_cycle/d.py:4: c._inner",
        "toy_cycle/d.py:4: toy_cycle.a._y",
        "toy_cycle/e.py:2: toy_cycle.b._f",
        "toy_cycle/e.py:4: d._z",
    ]
