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
         "pitch_spectra", "root_locus", "describing_function")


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
        papermill.execute_notebook(str(_path(study)), str(output), parameters=params, cwd=str(STUDIES),
                                   kernel_name="python3", progress_bar=False, log_output=log_output)
    except papermill.PapermillExecutionError as err:
        raise StudyError(f"study {study!r} failed: {err.ename}: {err.evalue}") from None
    return output


def build_book() -> None:
    """``jupyter-book build book -W --keep-going`` with the executed chapters (execution off)."""
    missing = [s for s in available() if not (CHAPTERS / f"{s}.ipynb").exists()]
    if missing:
        raise StudyError(f"chapters not yet executed: {', '.join(missing)}; run `xr3 studies run` first")
    cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(BOOK), "-W", "--keep-going"]
    if subprocess.run(cmd).returncode != 0:
        raise StudyError("the book build failed (warnings count as errors); see the log above")
