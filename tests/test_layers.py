"""The package's folders are layers: a module imports only modules of its own layer or of the layers below,
and no module imports itself back through others (no import cycle).

Every ``import`` statement is read from the AST, at module level and inside functions alike (an import
hidden in a function runs the wrong way just as much), and resolved to the module it loads.  The test
shows first, on a synthetic package written to a scratch folder, that it catches such a hidden import.
"""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "xr3model"

#: Lowest first.  A module may import its own layer and every layer above it in this list, never one below.
LAYERS = (
    ("ground", ("params", "series", "paths")),
    ("sea", ("sea",)),
    ("model", ("model",)),
    ("frequency", ("frequency",)),
    ("timedomain", ("timedomain",)),
    ("nonlinear", ("nonlinear",)),
    ("ridecontrol", ("ridecontrol",)),
    ("thesis", ("thesis",)),
    ("study", ("study",)),
    ("book", ("book",)),
    ("pipeline", ("pipeline",)),
)
PHYSICS = ("ground", "sea", "model", "frequency", "timedomain", "nonlinear", "ridecontrol")


def modules(root: Path, package: str) -> dict[str, Path]:
    out = {}
    for path in root.rglob("*.py"):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join([package, *parts])] = path
    return out


def imports(root: Path, package: str) -> list[tuple[str, str, int]]:
    """(importer, imported module, line) for every import of ``package`` inside ``package``."""
    mods = modules(root, package)
    found = []
    for name, path in mods.items():
        is_pkg = path.name == "__init__.py"
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = name.split(".") if is_pkg else name.split(".")[:-1]
                    base = ".".join(base[: len(base) - node.level + 1] + ([node.module] if node.module else []))
                else:
                    base = node.module or ""
                for alias in node.names:
                    target = f"{base}.{alias.name}"
                    found.append((name, target if target in mods else base, node.lineno))
            elif isinstance(node, ast.Import):
                found += [(name, a.name, node.lineno) for a in node.names]
    return [(a, b, line) for a, b, line in found if b == package or b.startswith(package + ".")]


def layer_of(module: str, package: str) -> str | None:
    """The layer of ``package.<top>...``; None for the package's front door itself."""
    parts = module.split(".")
    if len(parts) == 1:
        return None
    for layer, tops in LAYERS:
        if parts[1] in tops:
            return layer
    raise AssertionError(f"{module} is in no layer of tests/test_layers.py LAYERS")


RANK = {layer: i for i, (layer, _) in enumerate(LAYERS)}


def violations(root: Path, package: str) -> list[str]:
    bad = []
    for importer, imported, line in imports(root, package):
        a, b = layer_of(importer, package), layer_of(imported, package)
        if a is None:
            continue                               # the front door exports from every layer
        if b is None:
            bad.append(f"{importer}:{line} imports the front door {imported}")
        elif RANK[b] > RANK[a]:
            bad.append(f"{importer}:{line} ({a}) imports {imported} ({b})")
    return bad


def graph(root: Path, package: str) -> dict[str, set[str]]:
    """Module → the other modules of the package it imports (not the packages it sits in)."""
    out = {m: set() for m in modules(root, package)}
    for a, b, _ in imports(root, package):
        if b != a and not a.startswith(b + "."):
            out[a].add(b)
    return out


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """Every elementary cycle found by depth-first search (each reported once per entry point)."""
    found, state = [], {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in sorted(g[node]):
            if state.get(nxt) == "open":
                found.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = "done"
    for node in sorted(g):
        if node not in state:
            visit(node, [node])
    return found


def test_the_check_catches_an_upward_import_hidden_in_a_function(tmp_path):
    pkg = tmp_path / "toy"
    (pkg / "model").mkdir(parents=True)
    (pkg / "study").mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "params.py").write_text("X = 1\n")
    (pkg / "model" / "__init__.py").write_text("")
    (pkg / "model" / "forces.py").write_text("from ..params import X\n\ndef f():\n    from ..study import io\n    return io\n")
    (pkg / "study" / "__init__.py").write_text("")
    (pkg / "study" / "io.py").write_text("from toy.model import forces\n")
    found = violations(pkg, "toy")
    assert found == ["toy.model.forces:4 (model) imports toy.study.io (study)"]


def test_every_import_runs_down_the_layers():
    assert violations(PACKAGE, "xr3model") == []


def test_every_module_has_a_layer():
    for name in modules(PACKAGE, "xr3model"):
        layer_of(name, "xr3model")


@pytest.mark.parametrize("module", sorted(m for m in modules(PACKAGE, "xr3model")
                                           if layer_of(m, "xr3model") in PHYSICS))
def test_physics_imports_no_thesis_number(module):
    assert not [b for a, b, _ in imports(PACKAGE, "xr3model") if a == module and b.startswith("xr3model.thesis")]


def test_nothing_in_the_package_points_into_the_tests():
    """No string of the package is a path into ``tests/`` (the golden data and its tools live with the tests)."""
    found = [f"{p.relative_to(PACKAGE)}:{node.lineno}" for p in PACKAGE.rglob("*.py")
             for node in ast.walk(ast.parse(p.read_text())) if isinstance(node, ast.Constant)
             and isinstance(node.value, str) and (node.value == "tests" or node.value.startswith("tests/"))]
    assert found == []


def test_the_cycle_finder_finds_a_cycle_hidden_in_a_function(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("def f():\n    from .c import g\n")
    (pkg / "c.py").write_text("from pkg import a\n")
    assert cycles(graph(pkg, "pkg")) == [["pkg.a", "pkg.b", "pkg.c", "pkg.a"]]


def test_no_import_cycle_inside_the_package():
    g = graph(PACKAGE, "xr3model")
    assert "xr3model.frequency.forcing" in g["xr3model.frequency.response"]        # the graph sees the imports
    assert not cycles(g), cycles(g)


@pytest.mark.parametrize("module", sorted(m for m in modules(PACKAGE, "xr3model")))
def test_every_module_imports(module):
    """A module no test reaches still loads (a name it imports from another module exists there)."""
    importlib.import_module(module)
