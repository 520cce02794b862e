"""The golden datasets of ``tests/golden``: their parameters and the comparison a fresh run must pass.

Each study's dataset at the small parameters of ``golden/params.json`` is committed; a test runs the study
again and :func:`compare` holds the run against it, every variable and coordinate of both sides.  They are
regenerated on purpose, after a deliberate change of the physics, by ``tests/regenerate_golden.py``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

FOLDER = Path(__file__).resolve().parent / "golden"
#: Relative tolerance of the golden comparison, of each value and of its variable's RMS magnitude (so that a
#: value passing through zero, or a residual that is zero but for rounding, is held to the rounding of the
#: quantities it comes from, not to its own leading digits; a norm-wise floor, as rounding bounds a matrix
#: computation such as a Kalman gain): 1e-7 where the computation is algebra, Riccati equations and root
#: finding; 1e-5 for the step response, whose non-linear run is integrated by DOP853 to rtol 1e-10 and whose
#: error series 2(a − b)/(a + b) between two nearly equal runs amplify the integrator's error by |a|/|a − b|
#: (10³ for P̄b, more where z̈ passes zero); 1e-4 for the describing-function study, whose simulations
#: integrate chaotic-looking transients to rtol 1e-8.
RTOL = {"time_validation": 1e-5, "describing_function": 1e-4, "locking_atlas": 1e-4}
#: Relative tolerance of the golden coordinates: grids and the frequencies computed from eigenvalues.
COORD_RTOL = 1e-9
#: Attributes that change with the checkout, not with the physics (not stored in the golden datasets).
VOLATILE_ATTRS = ("git_commit", "environment_lock_sha256", "xr3model_version", "command", "inputs_sha256")


def parameters() -> dict[str, dict]:
    """Study → the small parameters of the golden datasets and the notebook tests (golden/params.json)."""
    data = json.loads((FOLDER / "params.json").read_text())
    return {k: v for k, v in data.items() if not k.startswith("_")}


def compare(ds, golden, study: str) -> None:
    """Raise AssertionError unless ``ds`` and ``golden`` hold the same data variables and coordinates, with
    the same dimensions and values within the study's tolerance (:data:`RTOL`, :data:`COORD_RTOL`).  A
    variable on one side only fails, either way: a chapter that writes a new variable regenerates its
    golden dataset on purpose."""
    rtol = RTOL.get(study, 1e-7)
    for side, extra in (("golden dataset", set(golden.variables) - set(ds.variables)),
                        ("run", set(ds.variables) - set(golden.variables))):
        if extra:
            raise AssertionError(f"{study}: variables only in the {side}: {', '.join(sorted(extra))}")
    for v in golden.variables:
        ours, theirs = ds[v].variable, golden[v].variable
        coordinate = v in golden.coords
        tol = COORD_RTOL if coordinate else rtol
        what = f"{study}: {'coordinate' if coordinate else 'variable'} {v}"
        if ours.dims != theirs.dims or ours.shape != theirs.shape:
            raise AssertionError(f"{what} has dimensions {dict(ours.sizes)}, the golden dataset {dict(theirs.sizes)}")
        if theirs.dtype.kind in "fciu" and ours.dtype.kind in "fciu":
            size = np.abs(theirs.values[np.isfinite(theirs.values)])
            floor = tol * float(np.sqrt(np.mean(size ** 2))) if size.size else 0.0
            np.testing.assert_allclose(ours.values, theirs.values, rtol=tol, atol=max(floor, 1e-12), equal_nan=True,
                                       err_msg=f"{what} differs from the golden dataset (rtol {tol:g} of each value "
                                               f"and of the variable's RMS, {floor:.3g})")
        else:
            np.testing.assert_array_equal(ours.values, theirs.values, err_msg=f"{what} differs from the golden dataset")


# --- the claims' golden verdicts (write_verdicts: added with the thesis-checks split) -------------------------
def write_verdicts(table=None, folder: Path = FOLDER) -> list[Path]:
    """Write the golden verdicts on purpose: ``claims_status.csv`` (key, kind, status and feature of every claim) and
    ``claims_reproduced.txt`` (the reproduced keys), from the golden datasets of ``folder`` unless a claims
    table (``xr3model.study.claims_table.evaluate``) is given."""
    from xr3model.study import claims_table
    t = claims_table.evaluate(folder) if table is None else table
    status = folder / "claims_status.csv"
    t[["kind", "status", "feature"]].sort_index().to_csv(status, index_label="key")
    listed = folder / "claims_reproduced.txt"
    listed.write_text("\n".join(sorted(t.index[t.status == "reproduced"])) + "\n")
    return [status, listed]
