"""Figures the chapters share, drawn from a dataset (never from the model directly), at the width of the
book's text column, with the thesis's quoted values marked on our curves.

The book shows a figure at 100 px per inch of its Matplotlib size (``report.figure``). Figures are drawn for a
phone first (``report.readable``): :data:`COLUMN` inches wide, panels stacked, no text under 9 pt, so that
their smallest text is ≥ 11 px at 1280 px and ≥ 9 px in a phone's column.
"""

from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from xr3model.frequency.response import phase_deg
from xr3model.series import db

#: Width of the book's text column, in inches at the book's 100 px per inch.
COLUMN = 4.6
STYLE = {"font.size": 9.5, "axes.titlesize": 9.5, "axes.labelsize": 9.5, "xtick.labelsize": 9.0,
         "ytick.labelsize": 9.0, "legend.fontsize": 9.0, "legend.framealpha": 0.85, "lines.linewidth": 1.2,
         "axes.grid": True, "grid.alpha": 0.3, "figure.dpi": 100, "figure.figsize": (COLUMN, 3.2),
         "figure.constrained_layout.use": True, "savefig.dpi": 150, "axes.titlelocation": "left"}


def use_style() -> None:
    """The book's Matplotlib style (sizes for the text column)."""
    matplotlib.rcParams.update(STYLE)


use_style()

_LABELS = {"heave": "heave per unit wave amplitude", "pitch": "pitch per unit wave slope",
           "heave_rate": "heave rate per unit amplitude", "pitch_rate": "pitch rate per unit slope",
           "heave_acceleration": "heave acceleration per unit amplitude",
           "pitch_acceleration": "pitch acceleration per unit slope", "pbbar": "P̄b per unit amplitude"}
DB_LABEL = "dB (10 log₁₀|H|, V-3)"
_SYMBOL = {"peak": "^", "null": "v", "minimum": "v", "node": "D"}


def label(var: str) -> str:
    return _LABELS.get(var, var.replace("_", " "))


def phase_for_reading(phase: np.ndarray) -> np.ndarray:
    """The unwrapped phase where it stays within two turns, else wrapped to (−180°, 180°] (a following sea
    winds it through tens of turns, which an axis cannot show)."""
    phase = np.asarray(phase, dtype=float)
    finite = phase[np.isfinite(phase)]
    if finite.size and np.ptp(finite) > 720:
        wrapped = (phase + 180.0) % 360.0 - 180.0
        jump = np.abs(np.diff(wrapped)) > 180.0          # no vertical line where it wraps
        wrapped[1:][jump] = np.nan
        return wrapped
    return phase


def signed_log_axis(ax, lo: float, hi: float, *, axis: str = "x", linthresh: float = 0.3) -> None:
    """A symmetric-log axis from ``lo`` to ``hi`` (ω_e of a following sea, negative when overrun) with ticks
    a reader can read: 0, ±0.3, ±1, ±3, ±10 … written out."""
    scale, limits = (ax.set_xscale, ax.set_xlim) if axis == "x" else (ax.set_yscale, ax.set_ylim)
    scale("symlog", linthresh=linthresh, linscale=0.6)
    limits(lo, hi)
    def candidates(steps):
        return sorted({0.0} | {s * sign for s in steps for sign in (-1, 1) if s >= linthresh and lo <= s * sign <= hi})
    ticks = candidates([0.1, 0.3, 1, 3, 10, 30, 100, 300, 1000, 3000])
    if len(ticks) > 8:                                   # a wide axis: decades only
        ticks = candidates([0.1, 1, 10, 100, 1000])
    if hi > 0 and not any(v > 0 for v in ticks):         # the positive branch keeps a tick
        ticks.append(float(f"{hi:.1g}"))
    labels = [f"{v:g}".replace("-", "−") for v in ticks]
    (ax.set_xticks if axis == "x" else ax.set_yticks)(ticks, labels)
    (ax.xaxis if axis == "x" else ax.yaxis).set_minor_locator(matplotlib.ticker.NullLocator())


def mark_quoted(ax, x, y, quoted, *, variable=None, at=None, coord="omega_e", legend=True) -> None:
    """Mark on the curve (x, y) of ``variable`` each of ``quoted`` (``figures.Quoted``) of that variable, on
    the axis ``coord`` and, when ``at`` is given, at that speed: a gold marker (peak ▲, null ▼, node ◆) on our
    curve at the thesis's value, labelled with the number as the thesis prints it."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    order = np.argsort(x)
    x, y = x[order], y[order]
    done = set()
    for q in quoted:
        claim = q.value()
        if claim is None or getattr(claim, "resolution", "") == "words" or q.coord != coord or (variable is not None and q.variable != variable) or \
                (at is not None and q.speed_kts is not None and q.speed_kts != at):
            continue
        v = claim.value
        if not (np.nanmin(x) <= v <= np.nanmax(x)):
            continue
        yv = float(np.interp(v, x, y))
        kind = "peak" if q.kind == "peak" else "node" if q.kind == "node" else "null"
        name = {"peak": "thesis's quoted peak", "null": "thesis's quoted null / minimum",
                "node": "thesis's quoted node"}[kind]
        ax.plot([v], [yv], _SYMBOL[q.kind], color="black", ms=6.5, mfc="gold", mec="black", mew=0.9, zorder=5,
                label=name if legend and kind not in done else None)
        done.add(kind)
        up = kind != "null"
        text = getattr(claim, "printed", "") or f"{v:g}"
        ax.annotate(text, (v, yv), xytext=(0, 7 if up else -8), textcoords="offset points", ha="center",
                    va="bottom" if up else "top", fontsize=7, color="black",
                    bbox=dict(boxstyle="round,pad=0.12", fc="white", ec="none", alpha=0.8), zorder=6)


def _lines(s: xr.Dataset, var: str, freq: str):
    """(label, x, y-dB, phase) of each line of ``var`` (one per value of every dimension but ``freq``)."""
    others = [d for d in s[var].dims if d != freq]
    stacked = s[var].stack(line=others) if others else s[var].expand_dims(line=[0])
    phase = phase_deg(stacked, freq)
    out = []
    for i in range(stacked.sizes["line"]):
        line = stacked.isel(line=i)
        parts = []
        for d in others:
            v = line[d].item()
            parts.append(f"{v:g} kts" if d == "speed_kts" else f"{d.replace('_', ' ')} {v:g}" if not isinstance(v, str)
                         else str(v))
        x = line[freq].values if freq in line.coords else line.omega_e.values
        out.append((", ".join(parts), np.asarray(x), np.asarray(db(line)), phase_for_reading(phase.isel(line=i).values),
                    line["speed_kts"].item() if "speed_kts" in line.coords else None))
    return out


def bode(ds: xr.Dataset, variables=("heave", "pitch"), *, freq: str = "omega_e", title: str = "",
         marks: dict[str, list[float]] | None = None, logx: bool = True, quoted=(), height: float = 4.4, **sel):
    """Magnitude (dB, 10 log10 |H| as V-3) over phase of ``variables`` against ω_e (or ``freq``), one line
    per speed (and per any other remaining dimension), at the width of the text column; ``marks``:
    vertical lines {label: [ω, …]} (predicted nulls); ``quoted``: the thesis's quoted values
    (``figures.quoted(...)``), marked on our curves."""
    s = ds.sel(**sel)
    fig, axes = plt.subplots(2, len(variables), figsize=(COLUMN, height), sharex=True, squeeze=False,
                             height_ratios=(1.6, 1))
    for col, var in enumerate(variables):
        lines = _lines(s, var, freq)
        for name, x, y, ph, speed in lines:
            axes[0, col].plot(x, y, label=name or None)
            axes[1, col].plot(x, ph)
            if quoted:
                mark_quoted(axes[0, col], x, y, quoted, variable=var, at=speed, coord=freq, legend=col == 0)
        axes[0, col].set_title(label(var))
        axes[1, col].set_xlabel("encounter frequency ω_e [rad/s]" if freq == "omega_e" else
                                "incident frequency ω_i [rad/s]" if freq == "omega_i" else freq)
        span = np.nanmax([np.ptp(ph[np.isfinite(ph)]) for *_, ph, _ in lines if np.isfinite(ph).any()] or [0])
        if span <= 720:
            axes[1, col].yaxis.set_major_locator(matplotlib.ticker.MultipleLocator(90 if span <= 360 else 180))
        for row in axes[:, col]:
            if logx:
                row.set_xscale("log")
            row.grid(alpha=0.3, which="both")
            for (mlabel, xs), style in zip((marks or {}).items(), ("k:", "r--", "g-.", "b:")):
                for j, xv in enumerate(xs):
                    if np.isfinite(xv):
                        row.axvline(xv, color=style[0], ls=style[1:], lw=0.8,
                                    label=mlabel if j == 0 and row is axes[0, col] and col == 0 else None)
    axes[0, 0].set_ylabel(DB_LABEL)
    axes[1, 0].set_ylabel("phase [°]")
    handles, names = axes[0, 0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, names, loc="outside lower center", ncol=min(len(handles), 3), frameon=False)
    if title:
        fig.suptitle(title)
    return fig


def against(ds: xr.Dataset, coord: str, var: str = "heave", *, title: str = "", xlabel: str = "",
            marks: dict[str, list[float]] | None = None, quoted=(), height: float = 3.0, **sel):
    """Magnitude in dB of ``var`` against a coordinate that is not the frequency (L/λ …), one line per
    speed, with vertical ``marks`` and the thesis's ``quoted`` values on the curve of their speed."""
    s = ds.sel(**sel)
    fig, ax = plt.subplots(figsize=(COLUMN, height))
    for i, speed in enumerate(np.atleast_1d(s.speed_kts.values)):
        line = s[var].sel(speed_kts=speed) if "speed_kts" in s[var].dims else s[var]
        x, y = line[coord].values, db(line).values
        ax.plot(x, y, color=f"C{i}", label=f"{speed:g} kts")     # one colour per speed, whatever is marked
        if quoted:
            mark_quoted(ax, x, y, quoted, variable=var, at=float(speed), coord=coord,
                        legend=speed == np.atleast_1d(s.speed_kts.values)[0])
    for (mlabel, xs), style in zip((marks or {}).items(), ("k:", "r--", "g-.")):
        for j, xv in enumerate(xs):
            ax.axvline(xv, color=style[0], ls=style[1:], lw=0.8, label=mlabel if j == 0 else None)
    ax.set_title(label(var))
    ax.set_xlabel(xlabel or coord)
    ax.set_ylabel(DB_LABEL)
    ax.legend(ncol=2)
    if title:
        fig.suptitle(title)
    return fig


def robust_limits(ax, *series, quantile: float = 0.98, pad: float = 1.25, symmetric: bool = True) -> bool:
    """Set y-limits that hold ``quantile`` of the points (of all ``series``); True if some were cut (an
    error 2(a−b)/(a+b) spikes where a + b crosses zero)."""
    values = np.concatenate([np.ravel(np.asarray(v, dtype=float)) for v in series])
    values = values[np.isfinite(values)]
    if not values.size:
        return False
    if symmetric:
        top = pad * float(np.quantile(np.abs(values), quantile)) or 1.0
        lo, hi = -top, top
    else:
        lo, hi = np.quantile(values, [1 - quantile, quantile])
        span = (hi - lo) or 1.0
        lo, hi = lo - (pad - 1) * span, hi + (pad - 1) * span
    ax.set_ylim(lo, hi)
    return bool(np.any(values < lo) or np.any(values > hi))


# --- the chapters' own figures (the notebooks hold the captions) ---------------------------------------------
def splane(ds: xr.Dataset, xcp_ft: float, cla: float):
    """Root locus over speed (listing 3's sweep): every tracked eigenvalue branch in the upper half-plane,
    coloured by speed, one panel per fin area (real axis linear within ±1/s); and under them the real part of the
    pitch pair against speed on a linear axis near zero, where a reader sees it cross into the right half-plane."""
    n = ds.sizes["fin_area_ft2"]
    fig, axes = plt.subplots(n + 1, 1, figsize=(COLUMN, 2.3 * (n + 1)), squeeze=False)
    axes = axes[:, 0]
    for ax, fin in zip(axes[:n], ds.fin_area_ft2.values):
        s = ds.sel(fin_area_ft2=fin, xcp_ft=xcp_ft, cla=cla)
        for b in s.branch.values:
            re_, im = s.branch_real.sel(branch=b), s.branch_imag.sel(branch=b)
            keep = im >= -1e-9
            sc = ax.scatter(re_[keep], im[keep], c=s.speed_kts[keep], cmap="viridis", s=5)
        ax.axvline(0, color="grey", lw=0.8)
        ax.set_xscale("symlog", linthresh=1.0)
        ax.set_xlabel("Re λ [1/s]")
        ax.set_ylabel("Im λ [rad/s]")
        ax.set_title(f"fin area {fin:g} ft²")
    fig.colorbar(sc, ax=list(axes[:n]), label="speed [kt]")
    zoom = axes[n]
    top = 0.0
    for fin, style in zip(ds.fin_area_ft2.values, ["-", "--", ":", "-."]):
        s = ds.sel(fin_area_ft2=fin, xcp_ft=xcp_ft, cla=cla)
        re_ = s.mode_eigenvalue_real.sel(mode="pitch")
        zoom.plot(s.speed_kts, re_, style, color="C3" if fin == 0 else "C0", label=f"fin {fin:g} ft²")
        if fin == 0:                                   # the axis is the unfinned pair's: the fin's leaves it
            top = float(np.nanmax(np.abs(re_.where(s.speed_kts >= 3))))
        r, v_ = np.asarray(re_, dtype=float), np.asarray(s.speed_kts, dtype=float)
        cross = np.flatnonzero((r[:-1] <= 0) & (r[1:] > 0))
        if fin == 0 and cross.size:
            i = cross[0]
            v = float(v_[i] - r[i] * (v_[i + 1] - v_[i]) / (r[i + 1] - r[i]))     # where Re λ = 0, interpolated
            zoom.axvline(v, color="C3", lw=0.8, ls=":")
            zoom.annotate(f"unstable above {v:.1f} kt", (v, 0), xytext=(4, 6), textcoords="offset points", color="C3")
    zoom.axhline(0, color="black", lw=0.8)
    zoom.axhspan(0, 2 * top or 1, color="C3", alpha=0.07)
    zoom.set_ylim(-1.2 * (top or 1), 1.2 * (top or 1))
    zoom.set_xlabel("speed [kt]")
    zoom.set_ylabel("pitch Re λ [1/s]")
    zoom.set_title("the pitch pair's real part (shaded: unstable)")
    zoom.legend(loc="lower left")
    return fig


def listing3(ds: xr.Dataset, xcp_ft: float, marks: dict | None = None):
    """The outputs of the parametric-eigenvalue listing against speed (pitch and heave–pressure ω_n and ζ,
    the real root, the trim), one line per fin area (style) and planing slope (colour); ``marks``:
    {label: [(speed, ω_n), …]} drawn on the pitch-frequency panel, and {label: ω_n} as a level."""
    fig, axes = plt.subplots(3, 2, figsize=(COLUMN, 5.6), sharex=True)
    for fin, style in zip(ds.fin_area_ft2.values, ["-", "--", ":", "-."]):
        for cla, color in zip(ds.cla.values, ["C0", "C3", "C2", "C1"]):
            s = ds.sel(fin_area_ft2=fin, xcp_ft=xcp_ft, cla=cla)
            for ax, var in zip(axes.flat, [s.omega_n_rad_s.sel(mode="pitch"), s.zeta.sel(mode="pitch"),
                                           s.omega_n_rad_s.sel(mode="heave-pressure"), s.zeta.sel(mode="heave-pressure"),
                                           -s.mode_eigenvalue_real.sel(mode="real"), s.theta_deg]):
                ax.plot(s.speed_kts, var, style, color=color, label=f"fin {fin:g} ft², C_la {cla:g}")
    for label_, points in (marks or {}).items():
        if isinstance(points, (int, float)):
            axes[0, 0].axhline(points, color="grey", ls=":", label=label_)
        else:
            axes[0, 0].plot(*zip(*points), "r^", label=label_)
    for ax, t in zip(axes.flat, ["pitch ω_n [rad/s]", "pitch ζ", "heave-pressure ω_n [rad/s]", "heave-pressure ζ",
                                 "craft exponential −λ [1/s]", "trim θ [°]"]):
        ax.set_title(t)
    axes[0, 1].axhline(0, color="k", lw=0.8)
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncol=3, frameon=False)
    for ax in axes[2]:
        ax.set_xlabel("speed [kt]")
    return fig


def locus_over_xcp(ds: xr.Dataset, speed_kts: float, cla: float):
    """The pitch pair over X_cp at one speed (left), its damping ratio and the trim against X_cp (right),
    one line per fin area."""
    fig = plt.figure(figsize=(COLUMN, 3.4))
    grid = fig.add_gridspec(2, 2)
    axes = [fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1])]
    axes.append(fig.add_subplot(grid[1, 1], sharex=axes[1]))
    for fin, style in zip(ds.fin_area_ft2.values, ["o-", "s--", "^:", "v-."]):
        s = ds.sel(speed_kts=speed_kts, fin_area_ft2=fin, cla=cla)
        axes[0].plot(s.mode_eigenvalue_real.sel(mode="pitch"), s.mode_eigenvalue_imag.sel(mode="pitch"), style, ms=3,
                     label=f"fin {fin:g} ft²")
        axes[1].plot(s.xcp_ft, s.zeta.sel(mode="pitch"), style, ms=3)
        axes[2].plot(s.xcp_ft, s.theta_deg, style, ms=3)
    axes[0].axvline(0, color="grey", lw=0.8)
    axes[0].set_xlabel("Re λ [1/s]")
    axes[0].set_ylabel("Im λ [rad/s]")
    axes[0].legend()
    axes[1].set_ylabel("pitch ζ")
    axes[2].set_ylabel("trim θ [°]")
    axes[2].set_xlabel("X_cp [ft]")
    return fig


def pole_zero(ds: xr.Dataset):
    """Poles (×) and transmission zeros (○) of θ per pitch moment, one panel per fin area, the upper poles
    labelled with their value; real axis linear within ±1/s."""
    fig, axes = plt.subplots(1, ds.sizes["fin_area_ft2"], figsize=(COLUMN, 2.9), sharey=True, squeeze=False)
    for ax, fin in zip(axes[0], ds.fin_area_ft2.values):
        poles, zeros = ds.pz_pole.sel(fin_area_ft2=fin).values, ds.pz_zero.sel(fin_area_ft2=fin).values
        ax.plot(poles.real, poles.imag, "x", ms=7, label="poles")
        ax.plot(zeros.real, zeros.imag, "o", mfc="none", label="zeros")
        for z in poles[poles.imag > 0]:
            ax.annotate(f"{z.real:.2g} ± {z.imag:.2g}j".replace("-", "−"), (z.real, z.imag), xytext=(4, 4),
                        textcoords="offset points", fontsize=6.5, ha="left" if z.real < -10 else "right" if z.real > 0 else "left")
        ax.axvline(0, color="grey", lw=0.8)
        ax.set_xscale("symlog", linthresh=1.0)
        ax.margins(x=0.15, y=0.12)
        ax.set_xlabel("Re s [1/s]")
        ax.set_title(f"θ per pitch moment, fin {fin:g} ft²")
    axes[0, 0].set_ylabel("Im s [rad/s]")
    axes[0, 0].legend()
    return fig


def _squash(z):
    """A complex number with its radius compressed, r → log10(1 + r)."""
    z = np.asarray(z, dtype=complex)
    r = np.abs(z)
    return z * np.log10(1 + r) / np.where(r > 0, r, 1)


def nyquist_gap(ds: xr.Dataset, radius: float = 3.0):
    """The loop broken at the gap in the Nyquist plane (radius log10(1 + |G|)), one panel per speed, with the
    half-line 1/N₁(a) where a cycle can sit, G at the predicted cycle (dot) and 1/N₁ of its gap (cross).
    The window holds |G| ≤ 10^radius: where the loop has a pole on the axis (a cycle that does not gap) G
    leaves it and is not drawn, instead of a straight chord between samples far outside."""
    n = ds.sizes["speed_kts"]
    cols = min(n, 2)
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(COLUMN, 3.2 * rows), squeeze=False)
    line = _squash(-np.geomspace(1, 1e6, 200))
    for ax, v in zip(axes.flat, ds.speed_kts.values):
        s = ds.sel(speed_kts=v)
        g = _squash(s.gap_loop.values)
        g = np.where(np.abs(g) <= radius * 1.05, g, np.nan)
        ax.plot(g.real, g.imag, lw=1, label="G(jω), ω > 0")
        ax.plot(g.real, -g.imag, ":", color="C0", lw=0.7, label="ω < 0")
        ax.plot(line.real, line.imag, "r-", lw=3, alpha=0.4, label="1/N₁(a), a > r₀")
        if float(s.lc_n1) < 0:
            gc = _squash(complex(s.lc_gap_loop))
            ax.plot(gc.real, gc.imag, "ko", ms=4, label=f"G(jω*), ω* = {float(s.lc_pred_rad_s):.2f} rad/s")
            ax.plot(_squash(1 / float(s.lc_n1)).real, 0, "kx", ms=8, label="1/N₁ of the cycle")
        ax.axhline(0, color="grey", lw=0.6)
        ax.axvline(0, color="grey", lw=0.6)
        ax.set_xlim(-radius, 0.5 * radius)
        ax.set_ylim(-0.75 * radius, 0.75 * radius)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(f"{v:g} kts" + (f": ω* = {float(s.lc_pred_rad_s):.2f} rad/s" if float(s.lc_n1) < 0 else ""))
        ax.set_xlabel("Re, compressed")
    axes[0, 0].set_ylabel("Im, compressed")
    handles = {}
    for ax in axes.flat[:n]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab.split(", ω*")[0], h)
    fig.legend(list(handles.values()), list(handles), loc="outside lower center", ncol=3, frameon=False)
    for ax in axes.flat[n:]:
        ax.remove()
    return fig


def wave_runs(ds: xr.Dataset, lock_rad_s: float | None = None):
    """Pitch in regular waves, one panel per speed: harmonic balance (solid) and the linear model (dotted)
    per wave amplitude, the simulated forced line (dots) and self-excited remainder (crosses), and the
    thesis's conjectured lock frequency (dashed), in the frequency and amplitude window of the predictions
    (a self-excited remainder far below or outside it is not drawn)."""
    n = ds.sizes["speed_kts"]
    fig, axes = plt.subplots(n, 1, figsize=(COLUMN, 2.4 * n), squeeze=False)
    for ax, v in zip(axes[:, 0], ds.speed_kts.values):
        s = ds.sel(speed_kts=v)
        wp = float(s.omega_p_rad_s)
        for j, a in enumerate(s.amplitude_ft.values):
            c = f"C{j}"
            ax.plot(s.curve_factor * wp, s.curve_df_deg.sel(amplitude_ft=a), "-", color=c, lw=1)
            ax.plot(s.curve_factor * wp, s.curve_linear_deg.sel(amplitude_ft=a), ":", color=c, lw=1)
            ax.plot(s.omega_e.sel(amplitude_ft=a), s.forced_deg.sel(amplitude_ft=a), "o", ms=4, color=c, label=f"A = {a:g} ft")
            ax.plot(s.free_rad_s.sel(amplitude_ft=a), s.free_deg.sel(amplitude_ft=a), "x", color=c)
        if lock_rad_s is not None:
            ax.axvline(lock_rad_s, color="k", ls="--", lw=0.8, label=f"thesis: {lock_rad_s:g} rad/s")
        curves = np.concatenate([np.ravel(s.curve_df_deg.values), np.ravel(s.curve_linear_deg.values),
                                 np.ravel(s.forced_deg.values)])
        curves = curves[np.isfinite(curves) & (curves > 0)]
        lo_f, hi_f = float(s.curve_factor.min()), float(s.curve_factor.max())
        ax.set_xlim(min(lo_f * wp, lock_rad_s or np.inf) * 0.92, hi_f * wp * 1.08)   # the window of the predictions
        if curves.size:
            ax.set_ylim(0.5 * curves.min(), 2 * curves.max())
        ax.set_yscale("log")
        ax.set_ylabel("pitch amplitude [°]")
        ax.set_title(f"{v:g} kts")
        ax.grid(alpha=0.3, which="both")
    axes[0, 0].legend(ncol=3)
    axes[-1, 0].set_xlabel("ω_e [rad/s]")
    return fig
