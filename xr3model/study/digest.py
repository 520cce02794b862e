"""A content hash of every input of a study run, to tell whether a cached result is still valid.

:func:`study_digest` is the hex SHA-256 of one canonical JSON document (sorted keys, no whitespace,
ASCII) holding the ``format`` (:data:`FORMAT`), the ``study`` name and

* ``params``: the run's parameters, **as the caller gives them** — pass the *effective* mapping (the
  notebook's defaults merged in), or pass ``defaults=`` (a mapping, or a callable such as
  :func:`notebook_defaults`) and the given parameters are merged over it, so that a parameter equal to
  its default hashes the same whether given or not.  ``results_dir`` is left out: it says where the
  run writes, not what it computes.  Values are canonical (:func:`canonical`): floats by ``repr`` (full
  precision), a whole-valued float like the int of the same value (``100.0`` and ``100`` run alike in
  the studies), bools apart from numbers, strings as they are, lists and tuples element-wise, mappings
  by sorted key; any other type is refused (TypeError) rather than hashed by its ``str``;
* ``notebook``: the SHA-256 of ``studies/<study>.ipynb`` **with its outputs stripped** — each cell's
  type, source and tags (so the parameters cell and its defaults, and the markdown, count; execution
  counts, outputs and other metadata do not);
* ``modules``: name → SHA-256 of the source file of every ``xr3model`` module the study runs: the
  transitive closure, by the AST of their ``import`` statements (those inside functions too), of the
  modules imported by the notebook's code cells and by ``xr3model.study.chapters.<study>`` when that module
  exists; importing ``xr3model.a.b`` runs ``xr3model/__init__.py`` and ``xr3model/a/__init__.py`` too,
  so they belong to it.  A module the study does not import does not change its digest
  (:func:`module_closure` lists them).  Imports made by name at run time (``importlib``) are not seen,
  but for the chapter module itself (``xr3model.study.registry.chapter`` imports it so); a code cell that does not
  parse, even as IPython syntax, makes every module of the package count;
* ``data``: relative path → SHA-256 of each package data file named by a string constant in one of
  those modules (``thesis.py``'s ``"data/loads_and_motions_step.csv"``);
* ``environment_lock``: the SHA-256 of ``environment-lock.txt`` (``null`` when there is none).

A study that reads other studies' datasets (``claims``, ``figure_index``) depends on those files
too, which this digest does not cover (``xr3model.study.registry.inputs_digest`` adds the gathered datasets'
own digests).
"""

from __future__ import annotations

import ast
import hashlib
import json
import math
import numbers
from pathlib import Path
from typing import Callable, Mapping

PACKAGE = "xr3model"
#: Digest format; bump it when the document below changes meaning.
FORMAT = "xr3model-study-digest/1"
#: Parameters that say where a run writes, not what it computes.
LOCATION_PARAMS = frozenset({"results_dir"})


def _paths(root: Path | None) -> tuple[Path, Path, Path]:
    """(package folder, studies folder, lock file); ``root`` is a project tree laid out like this one."""
    if root is not None:
        root = Path(root)
        return root / PACKAGE, root / "studies", root / "environment-lock.txt"
    from xr3model.paths import LOCK, PACKAGE_DIR, STUDIES
    return PACKAGE_DIR, STUDIES, LOCK


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _dumps(doc) -> str:
    return json.dumps(doc, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)


# --- parameters -------------------------------------------------------------------------------------

def canonical(value, name: str = "value"):
    """A JSON-able, type-tagged form of a parameter value that two equal runs share."""
    import numpy as np
    if isinstance(value, np.ndarray):
        value = value.tolist()
    if value is None:
        return ["none"]
    if isinstance(value, (bool, np.bool_)):
        return ["bool", bool(value)]
    if isinstance(value, numbers.Integral):
        return ["num", str(int(value))]
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isfinite(v) and v == math.floor(v):
            return ["num", str(int(v))]
        return ["num", repr(v)]
    if isinstance(value, numbers.Complex):
        return ["complex", canonical(value.real, name), canonical(value.imag, name)]
    if isinstance(value, str):
        return ["str", value]
    if isinstance(value, (list, tuple)):
        return ["list", [canonical(v, f"{name}[{i}]") for i, v in enumerate(value)]]
    if isinstance(value, Mapping):
        if not all(isinstance(k, str) for k in value):
            raise TypeError(f"{name}: a mapping parameter needs string keys to be hashed")
        return ["dict", [[k, canonical(value[k], f"{name}[{k!r}]")] for k in sorted(value)]]
    raise TypeError(f"{name}: cannot hash a {type(value).__name__} parameter ({value!r})")


def canonical_params(params: Mapping) -> dict:
    return {k: canonical(v, k) for k, v in params.items() if k not in LOCATION_PARAMS}


def notebook_defaults(study: str, *, root: Path | None = None) -> dict:
    """The parameters cell's defaults, as values (a default that is not a literal stays its source text,
    tagged, so it can never equal a given value)."""
    import papermill
    path = _notebook(study, root)
    out = {}
    for name, info in papermill.inspect_notebook(str(path)).items():
        try:
            out[name] = ast.literal_eval(info["default"])
        except (ValueError, SyntaxError, TypeError):
            out[name] = {"__expression__": str(info["default"])}
    return out


# --- the notebook -----------------------------------------------------------------------------------

def _notebook(study: str, root: Path | None) -> Path:
    path = _paths(root)[1] / f"{study}.ipynb"
    if not path.exists():
        raise ValueError(f"unknown study {study!r}: no {path}")
    return path


def _cells(study: str, root: Path | None) -> list[dict]:
    nb = json.loads(_notebook(study, root).read_text(encoding="utf-8"))
    cells = []
    for cell in nb.get("cells", []):
        source = cell.get("source", "")
        cells.append({"cell_type": cell.get("cell_type", ""),
                      "source": "".join(source) if isinstance(source, list) else str(source),
                      "tags": sorted(cell.get("metadata", {}).get("tags", []))})
    return cells


def notebook_sha256(study: str, *, root: Path | None = None) -> str:
    """SHA-256 of the notebook with its outputs stripped: each cell's type, source and tags."""
    return _sha256(_dumps(_cells(study, root)).encode())


# --- the package source -----------------------------------------------------------------------------

def _module_file(name: str, package_dir: Path) -> Path | None:
    """The source file of ``xr3model[.a.b]`` under ``package_dir``, or None when it is no module."""
    parts = name.split(".")
    if parts[0] != PACKAGE:
        return None
    base = package_dir.joinpath(*parts[1:])
    for candidate in (base / "__init__.py", base.with_suffix(".py")) if parts[1:] else (base / "__init__.py",):
        if candidate.is_file():
            return candidate
    return None


def _parse_cell(source: str) -> ast.AST | None:
    try:
        return ast.parse(source)
    except SyntaxError:
        pass
    try:                                               # IPython syntax (magics, !shell): as the kernel reads it
        from IPython.core.inputtransformer2 import TransformerManager
        source = TransformerManager().transform_cell(source)
    except ImportError:
        source = "\n".join(line for line in source.splitlines() if not line.lstrip().startswith(("%", "!")))
    try:
        return ast.parse(source)
    except SyntaxError:
        return None


def _imports(tree: ast.AST, module: str | None, is_package: bool, package_dir: Path) -> set[str]:
    """Every ``xr3model`` module an import statement in ``tree`` names (``module`` is where the tree lives,
    for relative imports; None for notebook code)."""
    return _existing(_imported_names(ast.walk(tree), module, is_package), package_dir)


def _imported_names(nodes, module: str | None, is_package: bool) -> set[str]:
    """Every dotted name an import statement among ``nodes`` (a tree's, ``ast.walk``) may load, relative
    ones made absolute."""
    found = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if module is None:
                    continue
                package = module.split(".") if is_package else module.split(".")[:-1]
                keep = len(package) - (node.level - 1)
                if keep <= 0:
                    continue
                base = ".".join(package[:keep] + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names if alias.name != "*")
    return found


def _existing(names, package_dir: Path) -> set[str]:
    """The ``xr3model`` modules among ``names`` and the packages they sit in (their ``__init__`` runs too)."""
    out = set()
    for name in names:
        parts = name.split(".")
        if parts[0] != PACKAGE:
            continue
        for i in range(1, len(parts) + 1):           # importing a.b.c runs a and a.b first
            if _module_file(".".join(parts[:i]), package_dir):
                out.add(".".join(parts[:i]))
    return out


def _all_modules(package_dir: Path) -> set[str]:
    names = set()
    for path in package_dir.rglob("*.py"):
        rel = path.relative_to(package_dir).with_suffix("")
        parts = [p for p in rel.parts if p != "__init__"] if rel.name == "__init__" else list(rel.parts)
        names.add(".".join([PACKAGE, *parts]))
    return names


def _closure(study: str, root: Path | None) -> tuple[list[str], Path]:
    package_dir = _paths(root)[0]
    roots: set[str] = set()
    for cell in _cells(study, root):
        if cell["cell_type"] != "code":
            continue
        tree = _parse_cell(cell["source"])
        if tree is None:                               # a cell we cannot read: count every module
            return sorted(_all_modules(package_dir)), package_dir
        roots |= _imports(tree, None, False, package_dir)
    chapter = f"{PACKAGE}.study.chapters.{study}"
    if _module_file(chapter, package_dir):
        roots |= {n for n in (PACKAGE, f"{PACKAGE}.study", f"{PACKAGE}.study.chapters", chapter) if _module_file(n, package_dir)}
    seen: set[str] = set()
    todo = sorted(roots)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = _module_file(name, package_dir)
        todo.extend(_existing(_scan(path.read_bytes(), name, path.name == "__init__.py")[0], package_dir) - seen)
    return sorted(seen), package_dir


_SCANS: dict[tuple[str, str, bool], tuple[frozenset, tuple]] = {}


def _scan(source: bytes, module: str, is_package: bool) -> tuple[frozenset, tuple]:
    """(names its imports may load, short string constants) of a module's source; cached by content."""
    key = (_sha256(source), module, is_package)
    if key not in _SCANS:
        try:
            tree = ast.parse(source)
        except SyntaxError:                            # hashed all the same; the run itself will say what is wrong
            return frozenset(), ()
        nodes = list(ast.walk(tree))                   # walked once: the walk is most of a scan's cost
        strings = tuple(sorted({n.value for n in nodes if isinstance(n, ast.Constant)
                                and isinstance(n.value, str) and 0 < len(n.value) < 256 and "\n" not in n.value
                                and not n.value.startswith(("/", "."))}))
        _SCANS[key] = frozenset(_imported_names(nodes, module, is_package)), strings
    return _SCANS[key]


def module_closure(study: str, *, root: Path | None = None) -> list[str]:
    """The ``xr3model`` modules a study runs (dotted names, sorted): see the module docstring."""
    return _closure(study, root)[0]


def _data_files(modules: list[str], package_dir: Path) -> dict[str, str]:
    files = {}
    for name in modules:
        path = _module_file(name, package_dir)
        for text in _scan(path.read_bytes(), name, path.name == "__init__.py")[1]:
            data = package_dir / text
            try:
                if data.is_file() and data.suffix != ".py":
                    files[text] = _sha256(data.read_bytes())
            except (OSError, ValueError):
                pass
    return files


def source_digest(study: str, *, root: Path | None = None) -> dict:
    """Everything of a study's digest but the parameters (compute it once for many runs of one study)."""
    package_dir, _, lock = _paths(root)
    modules, _ = _closure(study, root)
    return {"study": study,
            "notebook": notebook_sha256(study, root=root),
            "modules": {m: _sha256(_module_file(m, package_dir).read_bytes()) for m in modules},
            "data": _data_files(modules, package_dir),
            "environment_lock": _sha256(lock.read_bytes()) if lock.is_file() else None}


def study_digest(study: str, params: Mapping, *, defaults: Mapping | Callable[[str], Mapping] | None = None,
                 root: Path | None = None, source: dict | None = None) -> str:
    """Hex SHA-256 of every input of running ``study`` with ``params`` (see the module docstring).

    ``params`` is taken as the effective parameters unless ``defaults`` is given (a mapping, or a
    callable of the study name such as :func:`notebook_defaults`), over which they are merged.
    ``source`` is a :func:`source_digest` of the same study, to reuse; ``root`` a project tree to
    read instead of this one.
    """
    if callable(defaults):
        defaults = defaults(study)
    effective = {**(defaults or {}), **params}
    source = source if source is not None else source_digest(study, root=root)
    if source["study"] != study:
        raise ValueError(f"source digest of {source['study']!r} given for study {study!r}")
    doc = {"format": FORMAT, **source, "params": canonical_params(effective)}
    return _sha256(_dumps(doc).encode())
