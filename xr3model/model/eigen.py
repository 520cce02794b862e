"""Trim and modes over parameters: the thesis's "parametric eigenvalue" idea (third listing).

:func:`sweep` re-trims and re-linearises at every point of a grid over any ``CraftParams`` fields;
:func:`track` follows the eigenvalues along one swept parameter by continuity and names the
branches; :func:`operating_point` gives the trim and modes of one point (the trim chapter sets it beside the thesis's table).
"""

from __future__ import annotations

import itertools

import numpy as np
import xarray as xr
from scipy.optimize import linear_sum_assignment

from xr3model.model.linear import linearize, name_modes
from xr3model.model.trim import TrimError, trim
from xr3model.params import CraftParams

MODES = ("heave-pressure", "pitch", "real")
PER_MODE = ("omega_n_rad_s", "zeta", "mode_eigenvalue_real", "mode_eigenvalue_imag")


def operating_point(p: CraftParams, method: str = "root") -> dict:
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
            values = operating_point(p)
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


def follow(ev: np.ndarray) -> np.ndarray:
    """Reorder each row of ``ev`` (steps of a sweep × eigenvalues) so that every column is a continuous
    branch: each step is matched to the previous one, linearly extrapolated, by the assignment of least
    total distance (scipy's Hungarian solver).  Sort order would swap branches where they cross."""
    out = np.array(ev, dtype=complex)
    for i in range(1, len(out)):
        if not np.all(np.isfinite(out[i])):
            continue
        prev = [j for j in range(i) if np.all(np.isfinite(out[j]))][-2:]
        if not prev:
            continue
        guess = out[prev[-1]] if len(prev) == 1 else 2 * out[prev[-1]] - out[prev[-2]]
        _, cols = linear_sum_assignment(np.abs(guess[:, None] - out[i][None, :]))
        out[i] = out[i][cols]
    return out


def _second_order(la, lb):
    """ω_n = √(λa λb) and ζ = −(λa + λb)/(2 ω_n) of a pair of roots (conjugate or both real);
    NaN for a saddle (λa λb < 0: a static divergence)."""
    prod, total = (la * lb).real, (la + lb).real
    with np.errstate(invalid="ignore", divide="ignore"):
        wn = np.where(prod > 0, np.sqrt(np.abs(prod)), np.nan)
        return wn, -total / (2 * wn)


def track(ds: xr.Dataset, dim: str) -> xr.Dataset:
    """Follow the eigenvalues of a :func:`sweep` along ``dim`` by continuity and name the branches
    from the first point of ``dim`` (:func:`~xr3model.model.linear.name_modes`).  Replaces the per-point
    ``omega_n_rad_s``, ``zeta`` and ``mode_eigenvalue_*`` by the tracked ones, adds ``branch_real``,
    ``branch_imag`` (branch order = continuity), ``branch_mode`` and each mode's ``growth_rate_s``
    (its largest real part: > 0 is unstable)."""
    ev = (ds.eigenvalue_real + 1j * ds.eigenvalue_imag).transpose(..., dim, "eig")
    other = [d for d in ev.dims if d not in (dim, "eig")]
    values = ev.values
    tracked = np.empty_like(values)
    names = np.empty(values.shape[:-2] + (5,), dtype=object)
    wn = np.full(values.shape[:-2] + (values.shape[-2], len(MODES)), np.nan)
    zeta, growth = wn.copy(), wn.copy()
    lam_re, lam_im = wn.copy(), wn.copy()
    for index in np.ndindex(*values.shape[:-2]):
        branches = follow(values[index])
        tracked[index] = branches
        ok = [i for i in range(len(branches)) if np.all(np.isfinite(branches[i]))]
        if not ok:
            continue
        first = branches[ok[0]]
        for mode in name_modes(first):
            members = [int(np.argmin(np.abs(first - l))) for l in mode.eigenvalues]
            if mode.eigenvalue.imag > 0:                      # a conjugate pair: the partner branch
                members.append(int(np.argmin(np.abs(first - np.conj(mode.eigenvalue)))))
            for b in members:
                names[index + (b,)] = mode.name
            if mode.name not in MODES:
                continue
            m = MODES.index(mode.name)
            lam = branches[:, members]
            growth[index + (slice(None), m)] = lam.real.max(axis=1)
            upper = lam[np.arange(len(lam)), np.argmax(lam.imag, axis=1)]
            lam_re[index + (slice(None), m)], lam_im[index + (slice(None), m)] = upper.real, upper.imag
            if len(members) == 2:
                wn[index + (slice(None), m)], zeta[index + (slice(None), m)] = _second_order(lam[:, 0], lam[:, 1])
            else:
                wn[index + (slice(None), m)] = np.abs(lam[:, 0])
                zeta[index + (slice(None), m)] = -np.sign(lam[:, 0].real)
    dims = tuple(other) + (dim,)
    out = ds.drop_vars([v for v in ("omega_n_rad_s", "zeta", "mode_eigenvalue_real", "mode_eigenvalue_imag") if v in ds])
    out["branch_real"] = (dims + ("branch",), tracked.real)
    out["branch_imag"] = (dims + ("branch",), tracked.imag)
    out["branch_mode"] = (tuple(other) + ("branch",), np.where(names == None, "", names).astype(str))  # noqa: E711
    for name, arr in (("omega_n_rad_s", wn), ("zeta", zeta), ("mode_eigenvalue_real", lam_re),
                      ("mode_eigenvalue_imag", lam_im), ("growth_rate_s", growth)):
        out[name] = (dims + ("mode",), arr)
    return out.assign_coords(branch=np.arange(5))
