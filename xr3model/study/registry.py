"""The study layer: one chapter module per study, its settings, its dataset and its notebook's parameters.

Every chapter of the book is a module ``xr3model.study.chapters.<study>`` with

* ``Settings`` — a :class:`~xr3model.study.settings.StudySettings` of the study's own parameters;
* ``run(params, settings) -> xarray.Dataset`` — the whole computation, annotated and with its
  provenance; a gathering page (claims, figure index) has ``run(results_dir)`` instead;
* optionally ``CRAFT`` — craft parameters whose default differs for this study (a dict).

The notebook ``studies/<study>.ipynb`` holds the generated parameters cell, one call of
:func:`from_notebook`, the figures and the prose.  The dataflow is one way: CraftParams → trim →
linear model → response → dataset → notebook.
"""

from __future__ import annotations

import json
import os
from importlib import import_module
from pathlib import Path
from types import ModuleType
from typing import Any

import xarray as xr

from xr3model.study import io
from xr3model.params import CraftParams, describe, field_names
from xr3model.study.settings import StudySettings, afford
from xr3model.study.settings import describe as describe_settings

#: Studies in book order.
ORDER = ("trim_table", "time_validation", "bode_ahead", "wavelength_nulls", "bode_cross", "bode_following",
         "pitch_spectra", "root_locus", "describing_function", "locking_atlas", "cushion_waves", "irregular_seas",
         "irregular_nonlinear", "sea_trial", "ride_control", "claims", "figure_index")
#: Pages that gather the others' datasets (run after them, from the results folder).
GATHERING = ("claims", "figure_index")
#: The one parameter every notebook has besides the craft and the study's settings.
RESULTS_DIR_HELP = "where <study>.nc is written (relative to the working folder)"


def chapter(study: str) -> ModuleType:
    """The chapter module of ``study``; ValueError naming the valid ones for an unknown name."""
    if study not in ORDER:
        raise ValueError(f"unknown study {study!r}: valid are {', '.join(ORDER)}")
    return import_module(f"xr3model.study.chapters.{study}")


def takes_craft(study: str) -> bool:
    return study not in GATHERING


def craft_defaults(study: str) -> CraftParams:
    """The thesis defaults with this study's own craft overrides (e.g. 15 kts for the ch. VI spectra)."""
    return CraftParams(**getattr(chapter(study), "CRAFT", {}))


def parameter_names(study: str) -> list[str]:
    names = field_names() if takes_craft(study) else []
    return names + chapter(study).Settings.names() + ["results_dir"]


def resolve(study: str, values: dict[str, Any]) -> tuple[CraftParams | None, StudySettings, str]:
    """(craft, settings, results_dir) of ``study`` from a mapping of parameter values, every value
    checked; an unknown name raises ValueError listing the valid ones, and a run estimated beyond the budget
    (the chapter's ``Settings.cost``, :func:`~xr3model.study.settings.afford`) one line naming what drives it."""
    unknown = sorted(set(values) - set(parameter_names(study)))
    if unknown:
        raise ValueError(f"study {study!r} has no parameter {unknown[0]!r}: valid are {', '.join(parameter_names(study))}")
    craft = craft_defaults(study).replace(**{k: v for k, v in values.items() if k in field_names()}) \
        if takes_craft(study) else None
    settings = chapter(study).Settings.from_mapping(values)
    if hasattr(settings, "cost"):        # every chapter declares one: tests/test_pipeline_robustness.py fails without
        afford(study, settings.cost())
    results_dir = values.get("results_dir", "results")
    if not isinstance(results_dir, (str, os.PathLike)) or not str(results_dir):
        raise ValueError(f"results_dir={results_dir!r} must be a folder name")
    return craft, settings, str(results_dir)


class ParameterError(ValueError):
    """A bad parameter of a notebook run (:func:`check_notebook`): one line, which the kernel shows as the cell's
    whole error instead of a traceback through the package (IPython's ``_render_traceback_``), so that papermill
    run by hand reports it in a line too."""

    def _render_traceback_(self):
        return [f"ParameterError: {self}"]


#: Names a kernel defines in a notebook's globals besides the parameters (IPython's own).
KERNEL_NAMES = frozenset({"In", "Out", "get_ipython", "exit", "quit", "open"})


def check_notebook(study: str, namespace: dict[str, Any]) -> None:
    """The generated cell after the parameters (:func:`check_cell`): refuse, before anything runs, a name
    papermill injected that is no parameter of ``study`` (papermill itself only warns and runs the defaults) and
    any bad value, in one line (:class:`ParameterError`).  ``namespace`` is the notebook's globals() then: the
    parameters cell's names, papermill's injected ones and the kernel's own."""
    from types import ModuleType as _Module
    known = parameter_names(study)
    given = [k for k, v in namespace.items()
             if not k.startswith("_") and k not in KERNEL_NAMES and not isinstance(v, _Module)]
    unknown = [k for k in given if k not in known]
    if unknown:
        raise ParameterError(f"study {study!r} has no parameter {unknown[0]!r}: valid are {', '.join(known)}")
    try:
        resolve(study, {k: namespace[k] for k in known if k in namespace})
    except ValueError as err:
        raise ParameterError(str(err)) from None


def effective_parameters(study: str, values: dict[str, Any]) -> dict[str, Any]:
    """Every parameter of a run of ``study`` (defaults filled in, values normalised), without results_dir."""
    craft, settings, _ = resolve(study, values)
    return {**(craft.as_dict() if craft is not None else {}), **settings.as_dict()}


def run(study: str, values: dict[str, Any] | None = None) -> xr.Dataset:
    """Compute ``study`` from parameter values (defaults for the rest), without writing anything."""
    craft, settings, results_dir = resolve(study, dict(values or {}))
    module = chapter(study)
    try:
        return module.run(craft, settings) if takes_craft(study) else module.run(results_dir)
    except MemoryError as err:               # numpy's "Unable to allocate 3.07 EiB …" names no parameter
        raise ParameterError(f"study {study!r} needs more memory than this machine has at "
                             f"{_changed(study, values) or 'its defaults'} ({err})") from None


def _changed(study: str, values: dict[str, Any] | None) -> str:
    """The parameters of a run that differ from the study's defaults, as ``name=value, …``."""
    try:
        now, default = effective_parameters(study, dict(values or {})), effective_parameters(study, {})
    except ValueError:
        return ""
    return ", ".join(f"{k}={v!r}" for k, v in now.items() if default.get(k) != v)


def finish(ds: xr.Dataset, study: str, params: CraftParams | None, settings: StudySettings) -> xr.Dataset:
    """Units and long names on every variable, and the provenance of the run (``io.provenance``)."""
    return io.provenance(io.annotate(ds), params, study, **settings.as_dict())


def from_notebook(study: str, namespace: dict[str, Any]) -> xr.Dataset:
    """The notebook's one call: take the study's parameters from ``namespace`` (the notebook's
    globals after papermill), compute, write ``<results_dir>/<study>.nc`` atomically and return the
    dataset read back from that file, so that every figure is drawn from what was written."""
    values = {k: namespace[k] for k in parameter_names(study) if k in namespace}
    ds = run(study, values)
    ds.attrs["inputs_sha256"] = inputs_digest(study, values)
    path = io.write_netcdf(ds, Path(values.get("results_dir", "results")) / f"{study}.nc")
    return io.open_dataset(path)


def inputs_digest(study: str, values: dict[str, Any]) -> str:
    """The content hash of every input of a run (``digest.study_digest`` of the effective parameters);
    for a gathering page it also covers the datasets it gathers, by their own digests."""
    from xr3model.study import digest
    source = digest.source_digest(study)
    own = digest.study_digest(study, effective_parameters(study, values), source=source)
    if takes_craft(study):
        return own
    results = Path(values.get("results_dir", "results"))
    gathered = [f"{s}:{io.stored_digest(results / f'{s}.nc')}" for s in ORDER if takes_craft(s)]
    return digest.study_digest(study, {"own": own, "gathered": gathered}, source=source)


# --- the parameters cell, generated ---------------------------------------------------------------
CELL_HEADER = ("# Parameters (papermill). Generated by `xr3 studies sync` from xr3model.params and "
               "xr3model.study.chapters.{study}.Settings: change defaults there, not here.")


def _literal(value: Any) -> str:
    return json.dumps(value) if isinstance(value, str) else repr(value)


def _type(kind: str) -> str:
    return {"float": "float", "int": "int", "str": "str", "list": "list"}[kind]


def parameters_cell(study: str) -> str:
    """The source of ``study``'s parameters cell: every parameter with its type, default, unit and
    meaning.  A '=' in a description would stop papermill parsing the line, so it is refused."""
    lines = [CELL_HEADER.format(study=study)]
    if takes_craft(study):
        craft = craft_defaults(study)
        lines.append("# Craft (CraftParams)")
        for name in field_names():
            d = describe(name)
            kind = "int" if d["integer"] else "float"
            lines.append(f"{name}: {kind} = {_literal(getattr(craft, name))}  # [{d['unit']}] {d['doc']}")
    lines.append(f"# Study ({study}.Settings)")
    for d in describe_settings(chapter(study).Settings):
        choices = f" (one of {', '.join(d['choices'])})" if d["choices"] else ""
        lines.append(f"{d['name']}: {_type(d['kind'])} = {_literal(d['default'])}  # [{d['unit']}] {d['doc']}{choices}")
    lines.append(f'results_dir: str = "results"  # {RESULTS_DIR_HELP}')
    bad = [line for line in lines[1:] if not line.startswith("#") and "=" in line.split("#", 1)[1]]
    if bad:
        raise ValueError(f"{study}: a parameter description holds '=', which papermill cannot parse: {bad[0]!r}")
    return "\n".join(lines)


#: Tags of the generated cell that follows the parameters cell (:func:`check_cell`); the book leaves it out.
CHECK_TAGS = ["xr3-check", "remove-cell"]


def check_cell(study: str) -> str:
    """The source of the cell that follows ``study``'s parameters cell (and papermill's injected one): it checks
    every parameter before anything runs (:func:`check_notebook`)."""
    return ("# Checks every parameter above, and any that papermill injected, before anything runs: a misspelt name or a bad\n"
            "# value stops here in one line. Generated by `xr3 studies sync`.\n"
            "from xr3model.study import registry as _registry\n"
            f"_registry.check_notebook({study!r}, globals())")


def notebook_path(study: str, studies_dir: Path) -> Path:
    return Path(studies_dir) / f"{study}.ipynb"


def sync_parameters(studies_dir: Path, write: bool = True) -> list[str]:
    """Regenerate every notebook's parameters cell and the check cell right after it (:func:`check_cell`);
    returns the studies whose cells differed (written when ``write``).  The parameters cell is the one tagged
    ``parameters``, the check cell the one tagged ``xr3-check``."""
    import nbformat
    changed = []
    for study in ORDER:
        path = notebook_path(study, studies_dir)
        nb = nbformat.read(path, as_version=4)
        at = [i for i, c in enumerate(nb.cells) if "parameters" in c.metadata.get("tags", [])]
        if len(at) != 1:
            raise ValueError(f"{path}: needs exactly one cell tagged 'parameters', found {len(at)}")
        cells = list(nb.cells)
        cells[at[0]].source = parameters_cell(study)
        checks = [c for c in cells if CHECK_TAGS[0] in c.metadata.get("tags", [])]
        check = checks[0] if checks else nbformat.v4.new_code_cell(metadata={"tags": list(CHECK_TAGS)})
        cells = [c for c in cells if CHECK_TAGS[0] not in c.metadata.get("tags", [])]
        check.source, check.metadata["tags"] = check_cell(study), list(CHECK_TAGS)
        cells.insert(at[0] + 1, check)
        if _cell_view(cells) != _cell_view(nbformat.read(path, as_version=4).cells):
            changed.append(study)
            if write:
                nb.cells = cells
                nbformat.write(nb, path)
    return changed


def _cell_view(cells) -> list:
    return [(c.cell_type, c.source, list(c.metadata.get("tags", []))) for c in cells]


def settings_table(study: str) -> list[dict]:
    """Every parameter of ``study`` with default, unit and meaning (for ``xr3 studies list``)."""
    rows = []
    if takes_craft(study):
        craft = craft_defaults(study)
        rows += [dict(name=n, default=getattr(craft, n), unit=describe(n)["unit"], doc=describe(n)["doc"])
                 for n in field_names()]
    rows += [dict(name=d["name"], default=d["default"], unit=d["unit"], doc=d["doc"])
             for d in describe_settings(chapter(study).Settings)]
    return rows + [dict(name="results_dir", default="results", unit="", doc=RESULTS_DIR_HELP)]
