"""Figures of the locking atlas (``locking_atlas``), drawn from its dataset only, at the text column's width."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch, Rectangle

from xr3model.book.plots import COLUMN
from xr3model.nonlinear.locking import LOCKED, PLENUM, QUASI, QUENCHED, IRREGULAR

#: Colour classes of the atlas, in legend order.
CLASSES = (("locked 1:1", "#1f77b4"), ("locked p:1, p ≥ 2", "#17becf"), ("locked 1:q, q ≥ 2", "#9467bd"),
           ("locked, other p:q", "#2ca02c"), ("quasi-periodic", "#dddddd"), ("irregular", "#d62728"),
           ("plenum contact", "#000000"), ("quenched", "#ff7f0e"))


def classes(ds: xr.Dataset) -> np.ndarray:
    """The colour class (index into :data:`CLASSES`; -1 not computed) of every cell."""
    r, p, q = ds.la_regime.values, ds.la_p.values, ds.la_q.values
    out = np.full(r.shape, -1)
    locked = r == LOCKED
    out[locked] = 3
    out[locked & (q == 1) & (p >= 2)] = 1
    out[locked & (p == 1) & (q >= 2)] = 2
    out[locked & (p == 1) & (q == 1)] = 0
    for code, k in ((QUASI, 4), (IRREGULAR, 5), (PLENUM, 6), (QUENCHED, 7)):
        out[r == code] = k
    return out


def _ratio_axis(ax, lo: float, hi: float) -> None:
    """A log axis of ω_e/ω_c with plain ticks (no 10ⁿ labels)."""
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator
    ax.set_xscale("log")
    ticks = [t for t in (0.25, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0) if lo <= t <= hi]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(lambda v, _: f"{v:g}")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())


def _edges(v: np.ndarray, log: bool) -> np.ndarray:
    v = np.log(v) if log else np.asarray(v, float)
    if len(v) == 1:
        e = np.array([v[0] - 0.5, v[0] + 0.5])
    else:
        mid = (v[1:] + v[:-1]) / 2
        e = np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])
    return np.exp(e) if log else e


def atlas(ds: xr.Dataset, lock_rad_s: float = 4.0):
    """One panel per speed: the regime of every cell over (ω_e/ω_c, wave amplitude), locked cells labelled p:q, cells
    not settled dotted; the harmonic-balance prediction of a motion at ω_e (the cycle entrained or quenched) hatched;
    the thesis's 4 rad/s dashed."""
    n = ds.sizes["speed_kts"]
    fig, axes = plt.subplots(n, 1, figsize=(COLUMN, 2.3 * n + 0.9), squeeze=False)
    cmap = ListedColormap([c for _, c in CLASSES])
    cls = classes(ds)
    fx, ya = _edges(ds.la_factor.values, True), _edges(ds.amplitude_ft.values, False)
    small = ds.sizes["la_factor"] * ds.sizes["amplitude_ft"] <= 120
    for i, (ax, v) in enumerate(zip(axes[:, 0], ds.speed_kts.values)):
        s = ds.sel(speed_kts=v)
        c = np.ma.masked_less(cls[i], 0)
        ax.pcolormesh(fx, ya, c, cmap=cmap, vmin=-0.5, vmax=len(CLASSES) - 0.5, shading="flat")
        hb = s.la_hb_stable.values == 1
        X, Y = np.meshgrid(s.la_factor.values, s.amplitude_ft.values)
        for j, k in zip(*np.nonzero(hb)):           # each predicted cell hatched over its own extent
            ax.add_patch(Rectangle((fx[k], ya[j]), fx[k + 1] - fx[k], ya[j + 1] - ya[j], fill=False, hatch="///",
                                   lw=0, color="k", alpha=0.6))
        unsettled = (s.la_converged.values == 0) & (s.la_regime.values != PLENUM)
        ax.plot(X[unsettled], Y[unsettled] + 0.3 * np.diff(ya).min(), "k.", ms=4)
        if small:
            for (j, k), code in np.ndenumerate(s.la_regime.values):
                if code == LOCKED:
                    ax.text(X[j, k], Y[j, k], f"{int(s.la_p[j, k])}:{int(s.la_q[j, k])}", ha="center", va="center",
                            fontsize=9, color="w")
        wc = float(s.la_cycle_rad_s)
        if fx[0] < lock_rad_s / wc < fx[-1]:
            ax.axvline(lock_rad_s / wc, color="k", ls="--", lw=1)
        _ratio_axis(ax, fx[0], fx[-1])
        ax.set_xlim(fx[0], fx[-1])
        ax.set_ylim(ya[0], ya[-1])
        ax.set_ylabel("A [ft]")
        ax.set_title(f"{v:g} kts (ω_c = {wc:.2f} rad/s, cycle {float(s.la_cycle_deg):.2f}°)")
        ax.grid(False)
    axes[-1, 0].set_xlabel("ω_e / ω_c")
    handles = [Patch(color=c, label=l) for l, c in CLASSES] + [Patch(facecolor="w", hatch="///", label="balance: at ω_e")]
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=9)
    return fig


def staircase(ds: xr.Dataset, lock_rad_s: float = 4.0):
    """The rotation number against ω_e/ω_c, one line per wave amplitude and a panel per speed: flat steps are
    the tongues (locked p:q), the calm-water line ρ = ω_c/ω_e beside them."""
    n = ds.sizes["speed_kts"]
    fig, axes = plt.subplots(n, 1, figsize=(COLUMN, 2.2 * n), squeeze=False)
    for ax, v in zip(axes[:, 0], ds.speed_kts.values):
        s = ds.sel(speed_kts=v)
        f = s.la_factor.values
        fine = np.geomspace(f.min(), f.max(), 200)
        ax.plot(fine, 1 / fine, "k:", lw=1, label="ω_c/ω_e")
        for j, a in enumerate(s.amplitude_ft.values):
            r = s.la_rho.sel(amplitude_ft=a)
            ax.plot(f, r, "o-", ms=3, lw=0.8, color=f"C{j}", label=f"A = {a:g} ft")
        wc = float(s.la_cycle_rad_s)
        ax.axvline(lock_rad_s / wc, color="k", ls="--", lw=0.8)
        _ratio_axis(ax, f.min() * 0.95, f.max() * 1.05)
        ax.set_yscale("log")
        ax.set_ylabel("ρ = ω/ω_e")
        ax.set_title(f"{v:g} kts")
    axes[0, 0].legend(ncol=2, fontsize=9)
    axes[-1, 0].set_xlabel("ω_e / ω_c")
    return fig


def lines(ds: xr.Dataset):
    """The forced and self-excited pitch lines (fitted together) and the fraction of time gapped against ω_e/ω_c,
    per speed, one colour per wave amplitude."""
    n = ds.sizes["speed_kts"]
    fig, axes = plt.subplots(n, 2, figsize=(COLUMN, 2.1 * n), squeeze=False)
    for i, v in enumerate(ds.speed_kts.values):
        s = ds.sel(speed_kts=v)
        f = s.la_factor.values
        for j, a in enumerate(s.amplitude_ft.values):
            c = f"C{j}"
            axes[i, 0].plot(f, s.la_forced_deg.sel(amplitude_ft=a), "o-", ms=3, lw=0.8, color=c, label=f"{a:g} ft")
            axes[i, 0].plot(f, s.la_free_deg.sel(amplitude_ft=a), "x--", ms=4, lw=0.8, color=c)
            axes[i, 1].plot(f, s.la_gap_fraction.sel(amplitude_ft=a), "o-", ms=3, lw=0.8, color=c)
        for ax in axes[i]:
            _ratio_axis(ax, f.min() * 0.95, f.max() * 1.05)
        axes[i, 0].set_yscale("log")
        axes[i, 0].set_ylabel("pitch [°]")
        axes[i, 1].set_ylabel("gapped")
        axes[i, 0].set_title(f"{v:g} kts")
    axes[0, 0].legend(fontsize=9, title="o forced, x self-excited", title_fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("ω_e / ω_c")
    return fig


def sections(ds: xr.Dataset):
    """One stroboscopic section of each regime found (the first cell of it with a wave): pitch against pitch rate
    once an encounter period over the last window."""
    picks = []
    for code in (LOCKED, QUASI, IRREGULAR, QUENCHED):
        where = np.argwhere((ds.la_regime.values == code) & (ds.amplitude_ft.values[None, :, None] > 0))
        if len(where):
            picks.append((code, tuple(where[len(where) // 2])))
    fig, axes = plt.subplots(1, max(1, len(picks)), figsize=(COLUMN, 2.2), squeeze=False)
    from xr3model.nonlinear.locking import REGIMES
    for ax, (code, idx) in zip(axes[0], picks):
        cell = ds.isel(speed_kts=idx[0], amplitude_ft=idx[1], la_factor=idx[2])
        ax.plot(cell.la_section_theta_deg, cell.la_section_rate_deg_s, "o", ms=3)
        name = REGIMES[code] if code != LOCKED else f"{int(cell.la_p)}:{int(cell.la_q)}"
        ax.set_title(f"{name}\n{float(cell.speed_kts):g} kt, {float(cell.amplitude_ft):g} ft", fontsize=9)
        ax.set_xlabel("θ [°]")
        ax.tick_params(labelsize=9)
    axes[0, 0].set_ylabel("θ̇ [°/s]")
    return fig
