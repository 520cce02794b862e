"""Trim and modes over parameters: the thesis's "parametric eigenvalue" idea (third listing).

:func:`sweep` re-trims and re-linearises at every point of a grid over any ``CraftParams`` fields;
:func:`operating_table` sets our trim beside the TABLE OF OPERATING PARAMETERS.
"""

from __future__ import annotations

import itertools

import numpy as np
import xarray as xr

from . import thesis
from .linear import linearize
from .params import CraftParams
from .trim import TrimError, trim

MODES = ("heave-pressure", "pitch", "real")
PER_MODE = ("omega_n_rad_s", "zeta", "mode_eigenvalue_real", "mode_eigenvalue_imag")


def _point(p: CraftParams, method: str = "root") -> dict:
    op = trim(p, method)
    lm = linearize(op)
    modes = {m.name: m for m in lm.modes()}
    ev = lm.eigenvalues()
    return dict(pbbar_lbf_ft2=op.pbbar_lbf_ft2, draft_in=op.draft_in, theta_deg=op.theta_deg,
                mb_slug=op.mb_slug, residual_force_lbf=op.residual_force_lbf,
                residual_moment_ft_lbf=op.residual_moment_ft_lbf,
                omega_n_rad_s=[modes[n].omega_n_rad_s if n in modes else np.nan for n in MODES],
                zeta=[modes[n].zeta if n in modes else np.nan for n in MODES],
                mode_eigenvalue_real=[modes[n].eigenvalue.real if n in modes else np.nan for n in MODES],
                mode_eigenvalue_imag=[modes[n].eigenvalue.imag if n in modes else np.nan for n in MODES],
                eigenvalue_real=ev.real, eigenvalue_imag=ev.imag)


def sweep(base: CraftParams, **grid) -> xr.Dataset:
    """Trim, eigenvalues and named modes at every combination of ``grid`` (``speed_kts=[...]``, …).

    Points without an equilibrium (``TrimError``) are NaN with ``trim_ok = 0``; a bad parameter value
    raises ``ValueError`` before anything is computed.
    """
    names = list(grid)
    axes = [np.atleast_1d(np.asarray(v, dtype=float)) for v in grid.values()]
    shape = tuple(len(a) for a in axes)
    points = [base.replace(**{n: (int(v) if n == "n_fans" else float(v)) for n, v in zip(names, combo)})
              for combo in itertools.product(*axes)]          # validates every value first
    scalar = ("pbbar_lbf_ft2", "draft_in", "theta_deg", "mb_slug", "residual_force_lbf", "residual_moment_ft_lbf")
    out = {k: np.full(shape, np.nan) for k in scalar}
    out.update({k: np.full(shape + (len(MODES),), np.nan) for k in PER_MODE})
    out.update(eigenvalue_real=np.full(shape + (5,), np.nan), eigenvalue_imag=np.full(shape + (5,), np.nan))
    ok = np.zeros(shape, dtype=np.int8)
    for index, p in zip(np.ndindex(*shape), points):
        try:
            values = _point(p)
        except TrimError:
            continue
        ok[index] = 1
        for k, v in values.items():
            out[k][index] = v
    dims = tuple(names)
    data = {k: (dims + (("mode",) if k in PER_MODE else ("eig",) if k.startswith("eigenvalue") else ()), v)
            for k, v in out.items()}
    data["trim_ok"] = (dims, ok)
    return xr.Dataset(data, coords={**dict(zip(names, axes)), "mode": list(MODES), "eig": np.arange(5)})


def operating_table(p: CraftParams) -> xr.Dataset:
    """TABLE OF OPERATING PARAMETERS: the thesis's linear system and Loads and Motions columns, ours
    at the true root and ours by the thesis's own iteration (``trim(method="thesis")``)."""
    rows = {"thesis_linear": thesis.TRIM_TABLE_LINEAR, "thesis_loads_and_motions": thesis.TRIM_TABLE_LOADS_AND_MOTIONS}
    table = {src: {k: c.value for k, c in claims.items()} for src, claims in rows.items()}
    for src, method in (("ours_root", "root"), ("ours_thesis_iteration", "thesis")):
        v = _point(p, method)
        table[src] = dict(pbbar_lbf_ft2=v["pbbar_lbf_ft2"], omega_p_rad_s=v["omega_n_rad_s"][MODES.index("pitch")],
                          draft_in=v["draft_in"], theta_deg=v["theta_deg"],
                          residual_force_lbf=v["residual_force_lbf"], residual_moment_ft_lbf=v["residual_moment_ft_lbf"])
    sources = list(table)
    keys = ("pbbar_lbf_ft2", "omega_p_rad_s", "draft_in", "theta_deg", "residual_force_lbf", "residual_moment_ft_lbf")
    return xr.Dataset({k: ("source", [table[s].get(k, np.nan) for s in sources]) for k in keys},
                      coords={"source": sources})
