"""Run the studies (``studies/*.ipynb``) through papermill and build the book.

A study is a notebook with a cell tagged ``parameters``; it writes ``<results_dir>/<study>.nc``.
Executed notebooks go to ``book/chapters/`` where the Jupyter Book (execution off) picks them up.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(os.environ.get("XR3_ROOT", Path(__file__).resolve().parents[1]))
STUDIES = ROOT / "studies"
BOOK = ROOT / "book"
CHAPTERS = BOOK / "chapters"
RESULTS = ROOT / "results"

#: Studies in book order.
ORDER = ("trim_table", "time_validation", "bode_ahead", "wavelength_nulls", "bode_cross", "bode_following",
         "pitch_spectra", "root_locus", "describing_function", "claims", "figure_index")
#: Pages that gather the others' datasets (run after them).
GATHERING = ("claims", "figure_index")


class StudyError(RuntimeError):
    """A study could not be run; the message is one line for the user."""


def available() -> list[str]:
    found = {p.stem for p in STUDIES.glob("*.ipynb")}
    return [s for s in ORDER if s in found] + sorted(found - set(ORDER))


def parameters(study: str) -> dict[str, dict]:
    """The parameters cell of a study: name → {default, inferred_type_name, help}."""
    import papermill
    return papermill.inspect_notebook(str(_path(study)))


def _path(study: str) -> Path:
    path = STUDIES / f"{study}.ipynb"
    if not path.exists():
        raise StudyError(f"unknown study {study!r}: available are {', '.join(available())}")
    return path


def run(study: str, params: dict | None = None, *, output: Path | None = None,
        results_dir: Path | None = None, log_output: bool = False) -> Path:
    """Execute one study with papermill; returns the executed notebook's path.

    Parameter names are checked against the study's parameters cell; values are checked by the
    study itself (through ``CraftParams``), whose error papermill reports.
    """
    import papermill
    params = dict(params or {})
    known = parameters(study)
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise StudyError(f"study {study!r} has no parameter {unknown[0]!r}: valid are {', '.join(known)}")
    params["results_dir"] = str(Path(results_dir or RESULTS).resolve())
    output = Path(output or CHAPTERS / f"{study}.ipynb")
    output.parent.mkdir(parents=True, exist_ok=True)
    try:
        papermill.execute_notebook(str(_path(study)), str(output), parameters=params, cwd=str(ROOT),
                                   kernel_name="python3", progress_bar=False, log_output=log_output)
    except papermill.PapermillExecutionError as err:
        raise StudyError(f"study {study!r} failed: {err.ename}: {err.evalue}") from None
    return output


GOLDEN = ROOT / "tests" / "golden"
#: Relative tolerance of the golden comparison: 1e-7 where the computation is algebra and root finding,
#: 1e-4 for the describing-function study, whose simulations integrate chaotic-looking transients to rtol 1e-8.
GOLDEN_RTOL = {"describing_function": 1e-4}
#: Attributes that change with the checkout, not with the physics.
VOLATILE_ATTRS = ("git_commit", "environment_lock_sha256", "xr3model_version", "command")


def golden_parameters() -> dict[str, dict]:
    import json
    data = json.loads((GOLDEN / "params.json").read_text())
    return {k: v for k, v in data.items() if not k.startswith("_")}


def compare_golden(ds, golden, study: str) -> None:
    """Raise AssertionError (xarray.testing) unless ``ds`` matches ``golden`` to the study's tolerance."""
    import xarray as xr
    rtol = GOLDEN_RTOL.get(study, 1e-7)
    numeric = [v for v in golden.data_vars if golden[v].dtype.kind in "fciu"]
    xr.testing.assert_allclose(ds[numeric], golden[numeric], rtol=rtol, atol=1e-12)
    for v in golden.data_vars:
        if v not in numeric:
            xr.testing.assert_equal(ds[v], golden[v])


def regenerate_golden(work: Path) -> list[Path]:
    """Run every study with the golden parameters in ``work`` and copy their datasets into tests/golden,
    with the claims reproduced at those parameters (claims_reproduced.txt)."""
    from . import claims
    from .io import write_netcdf, open_dataset
    results = work / "results"
    written = []
    for study, params in golden_parameters().items():
        run(study, params, output=work / "chapters" / f"{study}.ipynb", results_dir=results)
    for study in [s for s in golden_parameters() if s not in GATHERING]:
        ds = open_dataset(results / f"{study}.nc")
        for key in VOLATILE_ATTRS:
            ds.attrs.pop(key, None)
        written.append(write_netcdf(ds, GOLDEN / f"{study}.nc"))
    table = claims.evaluate(results)
    keys = sorted(table.index[table.status == "reproduced"])
    (GOLDEN / "claims_reproduced.txt").write_text("\n".join(keys) + "\n")
    written.append(GOLDEN / "claims_reproduced.txt")
    return written


def build_book() -> None:
    """``jupyter-book build book -W --keep-going`` with the executed chapters (execution off)."""
    missing = [s for s in available() if not (CHAPTERS / f"{s}.ipynb").exists()]
    if missing:
        raise StudyError(f"chapters not yet executed: {', '.join(missing)}; run `xr3 studies run` first")
    cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(BOOK), "-W", "--keep-going"]
    if subprocess.run(cmd).returncode != 0:
        raise StudyError("the book build failed (warnings count as errors); see the log above")
