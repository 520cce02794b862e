"""The thesis-specific reductions of the response datasets: a curve in the thesis's decibels (V-3), its
features (a resonance, a null, a node, each with its depth), our response sampled at the thesis's own grid
points, and a resonance's 3 dB width.  The generic reductions (parabola vertex, extrema, zero crossings,
slopes) are those of :mod:`xr3model.series`."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.series import db, local_extremum_indices, parabola_vertex
from xr3model.thesis.evaluate import Result
from xr3model.thesis.grids import (
    SPAN_V,
    Axis,
    encounter,
    incident_ahead,
    l_over_lambda,
    overrun_frequency,
    wavelength,
)
from xr3model.thesis.statements import NONLINEAR_MODE
from xr3model.thesis.tolerance import DB_MARGIN, PROMINENCE_WINDOW, SEARCH

#: Everywhere: the whole run (no range restriction).
WHOLE = (-1e9, 1e9)


def curve(ds: xr.Dataset, var: str, lo: float, hi: float, coord: str = "omega_e", branch: int | None = None,
          db_factor: float = 10.0, **sel):
    """(x, dB) of ``var`` against ``coord`` at ``sel`` for lo ≤ x ≤ hi, sorted by |x|; ``branch`` picks an
    encounter branch of a following-sea sweep (2: the craft overruns, ω_e < 0)."""
    s = ds.sel(**sel)
    x, y = np.ravel(s[coord].values), np.ravel(db(np.asarray(s[var].values), db_factor))
    keep = (x >= lo) & (x <= hi) & np.isfinite(y)
    if branch is not None:
        keep &= np.ravel(s.encounter_branch.values) == branch
    order = np.argsort(np.abs(x[keep]))
    return x[keep][order], y[keep][order]


@dataclass(frozen=True)
class Extremum:
    x: float
    y: float
    prominence: float


def extrema(x, y, kind: str) -> list[Extremum]:
    """Interior local minima (``"min"``) or maxima (``"max"``) of y(x) (x sorted by |x|), each refined by
    a parabola in ln|x| through its three samples (:func:`xr3model.series.parabola_vertex`), with its depth
    against the highest (lowest) point within half an octave on either side (the smaller of the two)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if len(x) < 3:
        return []
    sign = -1.0 if np.all(x < 0) else 1.0
    ax = np.abs(x)
    out = []
    for i in local_extremum_indices(y, kind):
        xv, yv = parabola_vertex(ax, y, i)
        left = (ax >= ax[i] / PROMINENCE_WINDOW) & (ax <= ax[i])
        right = (ax >= ax[i]) & (ax <= ax[i] * PROMINENCE_WINDOW)
        if kind == "min":
            prom = min(y[left].max(), y[right].max()) - yv
        else:
            prom = yv - max(y[left].min(), y[right].min())
        out.append(Extremum(sign * xv, yv, float(prom)))
    return out


def feature(ds, var, target: float, kind: str, coord: str = "omega_e", span=None, branch=None, db_factor: float = 10.0,
            **sel) -> Extremum | None:
    """The deepest null (``kind="min"``) or highest peak (``"max"``) of ``var`` within a quarter octave of
    ``target`` in ``coord``, on the run's range ``span`` (lo, hi); None if there is none."""
    lo, hi = sorted([target / SEARCH, target * SEARCH])
    x, y = curve(ds, var, *(span if span is not None else WHOLE), coord, branch, db_factor, **sel)
    found = [e for e in extrema(x, y, kind) if lo <= e.x <= hi]
    if not found:
        return None
    return max(found, key=lambda e: e.prominence) if kind == "min" else max(found, key=lambda e: e.y)


def on_grid(ds, var, axis: Axis, span=None, branch=None, db_factor: float = 10.0, **sel):
    """Our response sampled at the thesis's own grid points (dB interpolated in ln|x|), as (x, dB) in the
    claim's coordinate, restricted to ``span``."""
    x, y = curve(ds, var, *WHOLE, axis.coord, branch, db_factor, **sel)
    g = axis.forward(axis.grid.points())
    if branch == 2:
        g = g[axis.grid.points() > overrun_frequency(axis.speed_kts, axis.heading_deg)]
    if span is not None:
        g = g[(g >= span[0]) & (g <= span[1])]
    g = g[(np.abs(g) >= np.abs(x).min()) & (np.abs(g) <= np.abs(x).max())]
    order = np.argsort(np.abs(g))
    g = g[order]
    return g, np.interp(np.log(np.abs(g)), np.log(np.abs(x)), y)


def width_3db(ds, var, peak: float, coord="omega_e", db_factor: float = 10.0, **sel) -> float:
    """Relative width of a resonance at 3 dB below its peak, (ω_hi − ω_lo)/ω_peak."""
    x, y = curve(ds, var, *WHOLE, coord, None, db_factor, **sel)
    i = int(np.argmin(np.abs(np.abs(x) - abs(peak))))
    top = y[i - 1:i + 2].max()
    lo = i
    while lo > 0 and y[lo] > top - DB_MARGIN:
        lo -= 1
    hi = i
    while hi < len(y) - 1 and y[hi] > top - DB_MARGIN:
        hi += 1
    return float((abs(x[hi]) - abs(x[lo])) / abs(peak))


def significant_extrema(x, y, exclude: float | None = None) -> list[tuple[str, Extremum]]:
    """The nulls and nodes of a sampled curve deeper than the dB margin (a resonance at ``exclude`` apart)."""
    out = []
    for kind in ("min", "max"):
        for e in extrema(x, y, kind):
            if e.prominence > DB_MARGIN and not (kind == "max" and exclude is not None
                                                 and abs(math.log(abs(e.x) / abs(exclude))) < math.log(SEARCH)):
                out.append(("null" if kind == "min" else "node", e))
    return out


# ======================================================================================================
# The ch. V and VI features, as reductions of a check: (dataset, reading) → Result
# ======================================================================================================
def resonance(var, target, speed, ds, reading, heading=180.0, coord="omega_e", span=SPAN_V):
    """The frequency of the highest peak of ``var`` within a quarter octave of ``target`` at ``speed``, heading."""
    e = feature(ds, var, target, "max", coord, span, db_factor=reading.db_factor, speed_kts=speed, heading_deg=heading)
    return Result(float("nan")) if e is None else Result(e.x, None, f"peak {e.y:.2f} dB")


def null(var, target, speed, ds, reading, heading=180.0, coord="omega_e", span=SPAN_V, kind="min", branch=None):
    """The frequency (or L/λ) of the deepest null (``kind="min"``) or highest node (``"max"``) near ``target``."""
    e = feature(ds, var, target, kind, coord, span, branch, reading.db_factor, speed_kts=speed, heading_deg=heading)
    word = "null" if kind == "min" else "node"
    where = "" if span is None else f" inside the run's range {span[0]:.3g} … {span[1]:.3g}"
    return Result(float("nan"), None, f"no {word} within a quarter octave of {target:g}{where}") if e is None else \
        Result(e.x, None, f"{word} {e.prominence:.1f} dB deep")


def sharp(var, target, speed, ds, reading, heading=180.0, coord="omega_e", span=SPAN_V, kind="min"):
    """'Very sharp', 'distinct', 'pronounced': the null (node) near ``target`` is deeper than the 3 dB margin."""
    e = feature(ds, var, target, kind, coord, span, db_factor=reading.db_factor, speed_kts=speed, heading_deg=heading)
    if e is None:
        return False, "none"
    return e.prominence > DB_MARGIN, f"{e.prominence:.1f} dB deep ({'>' if e.prominence > DB_MARGIN else '≤'} 3 dB)"


def flat_top(ds, reading, var, axis, points, span, **sel):
    """The thesis's grid points nearest ``points`` are its two highest, within 3 dB of each other."""
    x, y = on_grid(ds, var, axis, span, db_factor=reading.db_factor, **sel)
    idx = [int(np.argmin(np.abs(x - p))) for p in points]
    near = np.nonzero((x >= min(points) / SEARCH) & (x <= max(points) * SEARCH))[0]      # the resonance's grid points
    top2 = set(near[np.argsort(y[near])[-2:]])
    diff = abs(y[idx[0]] - y[idx[1]])
    ok = set(idx) == top2 and diff <= DB_MARGIN
    return Result(diff, bool(ok), f"on the thesis's grid: {x[idx[0]]:.3g} and {x[idx[1]]:.3g} rad/s differ by "
                  f"{diff:.2f} dB; the resonance's two highest grid points are {', '.join(f'{x[i]:.3g}' for i in sorted(top2))}")


# ======================================================================================================
# The thesis's own arithmetic (consistency checks): no dataset enters
# ======================================================================================================
def quoted(value: float, ds, reading) -> float:
    """A number the thesis derives from its other numbers, computed here (e.g. 2π / 1.64 s)."""
    return value


def wavelength_at(omega_i: float, ds, reading) -> float:
    """λ = 2π G / ω_i² (V-6) at the thesis's ω_i."""
    return float(wavelength(omega_i))


def l_over_lambda_at(omega_i: float, ds, reading) -> float:
    """L/λ (V-6) at the thesis's ω_i."""
    return float(l_over_lambda(omega_i))


def encounter_at(omega_i: float, speed_kts: float, ds, reading, heading_deg: float = 180.0) -> float:
    """ω_e (V-8) of the thesis's ω_i at ``speed_kts``, ``heading_deg``."""
    return float(encounter(omega_i, speed_kts, heading_deg))


def incident_at(omega_e: float, speed_kts: float, ds, reading) -> float:
    """ω_i: (V-8) inverted, ahead seas, at the thesis's ω_e."""
    return float(incident_ahead(omega_e, speed_kts))


# ======================================================================================================
# Judged as the thesis's grid printed it (issue 25, item 4)
# ======================================================================================================
@dataclass(frozen=True)
class GridReading:
    """Our extremum as the thesis's grid shows it: the grid point (in the claim's coordinate), whether it
    prints as the thesis's number, and what was seen."""

    value: float
    holds: bool
    text: str


def grid_extremum(ds, var, target, kind, axis: Axis, span=None, branch=None, db_factor: float = 10.0, **sel):
    """The thesis's grid point that shows our extremum near ``target``: our response sampled at the grid
    points (:func:`on_grid`), its interior local minima (``kind="min"``) or maxima within a quarter octave of
    ``target`` in the claim's coordinate, the deepest (against the highest sample within half an octave on
    either side) or the highest; (x, depth in dB) or None when the grid shows none."""
    x, y = on_grid(ds, var, axis, span, branch, db_factor, **sel)
    lo, hi = sorted([target / SEARCH, target * SEARCH])
    idx = [i for i in local_extremum_indices(y, kind) if lo <= x[i] <= hi]
    if not idx:
        return None
    ax = np.abs(x)

    def depth(i):
        left = (ax >= ax[i] / PROMINENCE_WINDOW) & (ax <= ax[i])
        right = (ax >= ax[i]) & (ax <= ax[i] * PROMINENCE_WINDOW)
        if kind == "min":
            return min(y[left].max(), y[right].max()) - y[i]
        return y[i] - max(y[left].min(), y[right].min())
    best = max(idx, key=depth) if kind == "min" else max(idx, key=lambda i: y[i])
    return float(x[best]), float(depth(best))


def printed_like(x: float, printed: str) -> str:
    """``x`` truncated to the printed number's digits, as the thesis's printout prints (3.3979 → "3.39")."""
    from xr3model.thesis.tolerance import digit_unit
    u = digit_unit(printed)
    if not u:
        return f"{x:.4g}"
    decimals = max(0, -int(round(math.log10(u))))
    t = math.trunc(x / u) * u
    return f"{t:.{decimals}f}"


def judge_on_grid(ds, reading, claim, axis: Axis, var, target, kind, span=None, branch=None, **sel) -> GridReading:
    """Item 4's rule: our extremum on the thesis's grid (:func:`grid_extremum`) reproduces the printed number
    when its grid point prints as it (truncated as the printout, or rounded as the prose: the digits'
    interval, :func:`~xr3model.thesis.tolerance.digits_interval`); where no grid point prints as it (the
    thesis read it between two, 20.0 on 19.33 … 20.62), when our grid point is one of the two either side.
    The grid must *show* the extremum: deeper (higher) than the 3 dB margin against its samples within half an
    octave, since a curve that varies by no more is flat by the same rule (:data:`DB_MARGIN`); a 0.4 dB bump of
    the samples is no node the thesis could have printed."""
    from xr3model.thesis.tolerance import digit_unit, digits_interval
    found = grid_extremum(ds, var, target, kind, axis, span, branch, reading.db_factor, **sel)
    word = "null" if kind == "min" else "peak"
    if found is None:
        return GridReading(float("nan"), False, f"the thesis's grid shows no {word} within a quarter octave of {target:g}")
    g, deep = found
    d_lo, d_hi = digits_interval(claim.value, claim.printed)
    images = np.sort(axis.forward(axis.grid.points()))
    printing = images[(images >= d_lo) & (images <= d_hi)] if digit_unit(claim.printed) else images[:0]
    if len(printing):
        ok = bool(d_lo <= g <= d_hi) and deep > DB_MARGIN
        text = (f"on the thesis's grid our {word} is at the grid point {g:.5g}, printed {printed_like(g, claim.printed)} "
                f"(thesis {claim.printed}; {deep:.1f} dB on the grid)")
    else:
        below, above = images[images <= claim.value], images[images >= claim.value]
        either = [v for v in (below[-1] if len(below) else None, above[0] if len(above) else None) if v is not None]
        ok = any(abs(g - v) <= 1e-9 * max(1.0, abs(v)) for v in either) and deep > DB_MARGIN
        text = (f"on the thesis's grid our {word} is at the grid point {g:.5g}; no grid point prints {claim.printed}, "
                f"read between {' and '.join(f'{v:.4g}' for v in either)} ({deep:.1f} dB on the grid)")
    if deep <= DB_MARGIN:
        text += ": not shown (no deeper than the 3 dB margin on the grid)"
    return GridReading(g, ok, text)


def wave_runs_above_threshold(ds: xr.Dataset, speed: float, what: str):
    """(the runs of ``ds`` at ``speed`` whose wave amplitude exceeds ch. V.E.1's threshold — "for wave amplitudes
    greater than .1 ft", ``statements.NONLINEAR_MODE['amplitude_threshold']`` — , None), or (None, the NaN Result
    saying there are none in ``what``)."""
    threshold = NONLINEAR_MODE["amplitude_threshold"].value
    speeds = [float(v) for v in np.atleast_1d(ds.speed_kts.values)] if "speed_kts" in ds.coords else []
    if speed not in speeds or not np.any(ds.amplitude_ft > threshold):
        return None, Result(float("nan"), None, f"no run at {speed:g} kts with amplitude > {threshold:g} ft in {what}")
    return ds.sel(speed_kts=speed).where(ds.amplitude_ft > threshold, drop=True), None
