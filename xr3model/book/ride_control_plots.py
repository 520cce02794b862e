"""Figures of the ride-control chapter, drawn from its dataset (``chapters/ride_control.py``), at the width of
the book's text column (``plots.COLUMN``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from xr3model.book.plots import COLUMN, use_style

use_style()
_STYLE = {"open": dict(ls="--", lw=1.0), "closed": dict(ls="-", lw=1.3)}


def _speed_colours(speeds):
    cmap = plt.get_cmap("viridis")
    n = max(len(speeds) - 1, 1)
    return {float(v): cmap(0.9 * i / n) for i, v in enumerate(speeds)}


def bode(ds: xr.Dataset):
    """Open (dashed) and closed (solid) loop per unit wave at the verdict's speeds: pitch acceleration per unit
    wave amplitude, pitch per unit wave slope, against the encounter frequency; and |S|, |T| at the fin."""
    fig, axes = plt.subplots(2, 2, figsize=(COLUMN, 5.0))
    colours = _speed_colours([v for v in ds.design_speed_kts.values if v in ds.verdict_speed_kts.values])
    for v, c in colours.items():
        x = ds.sel(design_speed_kts=v)
        we = x.bode_omega_e.values
        for loop in ("open", "closed"):
            lab = f"{v:g} kt" if loop == "closed" else None
            axes[0, 0].loglog(we, np.abs(x.bode_pitch_acceleration.sel(loop=loop)), color=c, label=lab, **_STYLE[loop])
            axes[0, 1].loglog(we, np.abs(x.bode_pitch.sel(loop=loop)), color=c, **_STYLE[loop])
        w = ds.loop_omega.values
        axes[1, 0].semilogx(w, 20 * np.log10(np.abs(x.loop_sensitivity)), color=c, label=f"{v:g} kt")
        axes[1, 1].semilogx(w, 20 * np.log10(np.abs(x.comp_sensitivity)), color=c)
    axes[0, 0].set(xlabel="encounter frequency ω_e [rad/s]", ylabel="|α| [rad/s²]\nper ft of wave",
                   title="pitch acceleration (dashed: passive fin)")
    axes[0, 1].set(xlabel="encounter frequency ω_e [rad/s]", ylabel="|θ| per unit wave slope", title="pitch")
    axes[1, 0].set(xlabel="ω [rad/s]", ylabel="|S| [dB, 20 log₁₀]", title="sensitivity at the fin command")
    axes[1, 1].set(xlabel="ω [rad/s]", ylabel="|T| [dB, 20 log₁₀]", title="complementary sensitivity")
    for ax in axes[0]:
        ax.set_xlim(1.0, 30.0)
    for ax in axes[1]:
        ax.axhline(0.0, color="grey", lw=0.8)
        ax.set_ylim(-40, 10)
    axes[0, 0].legend(ncol=2)
    return fig


def margins(ds: xr.Dataset):
    """The scheduled controller at frozen speed: margins, the closed-loop stability and the sampled loop."""
    fig, axes = plt.subplots(2, 3, figsize=(COLUMN, 4.0), sharex=True)
    v = ds.speed_kts.values
    panels = [("gain_margin_db", "gain margin [dB]", 6.0), ("phase_margin_deg", "phase margin [deg]", 45.0),
              ("delay_margin_s", "delay margin [ms]", None), ("stability_margin", "min |1 + L| (continuous)", 0.5),
              ("cl_max_real", "largest closed-loop Re λ [1/s]", 0.0), ("digital_pole_radius", "sampled-data max |z|", 1.0)]
    for ax, (var, label, bound) in zip(axes.flat, panels):
        y = ds[var].values * (1000.0 if var == "delay_margin_s" else 1.0)
        y = np.where(np.isfinite(y), y, np.nan)
        ax.plot(v, y, "-", color="C0")
        for d in ds.design_speed_kts.values:
            ax.axvline(d, color="grey", lw=0.5, ls=":")
        if bound is not None:
            ax.axhline(bound, color="C3", lw=0.8, ls="--")
        if var == "delay_margin_s":
            ax.axhline(1000 * float(ds.attrs.get("study_nl_dt_s", 0.02)), color="C3", lw=0.8, ls="--")
        ax.set_title(label)
    if "digital_stability_margin" in ds:
        axes[1, 0].plot(v, ds.digital_stability_margin, "-", color="C1", label="sampled loop")
        axes[1, 0].legend(fontsize=6.5)
    for ax in axes[1]:
        ax.set_xlabel("speed [kt]")
    return fig


def rms(ds: xr.Dataset):
    """RMS pitch acceleration open and closed loop, their ratio, and the fin's deflection and rate against their
    limits, over speed for each sea."""
    fig, axes = plt.subplots(2, 2, figsize=(COLUMN, 4.6), sharex=True)
    v = ds.speed_kts.values
    for i, sea in enumerate(ds.sea_state.values):
        c = f"C{i}"
        x = ds.sel(sea_state=sea)
        lab = f"H_s {float(x.sea_state_hs_ft):g} ft"
        for loop in ("open", "closed"):
            axes[0, 0].semilogy(v, x.rms_pitch_acceleration.sel(loop=loop), color=c, label=lab if loop == "closed" else None,
                                **_STYLE[loop])
        axes[0, 1].plot(v, x.ratio_pitch_acceleration, color=c, label=lab)
        axes[1, 0].semilogy(v, x.rms_deflection_deg.sel(loop="closed"), color=c, label=lab)
        axes[1, 1].semilogy(v, x.rms_deflection_rate_deg_s.sel(loop="closed"), color=c, label=lab)
    axes[0, 1].axhline(0.1, color="k", lw=0.9, ls=":", label="ten percent (ch. VII.B)")
    for name, marker in (("quieter", "o"), ("probe", "s")):
        axes[0, 1].plot(ds.verdict_speed_kts, ds.sensor_ratio_amplitude.sel(sensor_set=name), marker, ms=3.5,
                        mfc="none", color="k", ls="none", label=f"design sea, {name} sensors")
    lim, rate = float(ds.deflection_limit_deg), float(ds.rate_limit_deg_s)
    axes[1, 0].axhline(lim / 3, color="C3", lw=0.8, ls="--", label=f"limit/3 ({lim:g}°/3)")
    axes[1, 1].axhline(rate / 3, color="C3", lw=0.8, ls="--", label=f"limit/3 ({rate:g}°/s / 3)")
    axes[0, 0].set(ylabel="RMS α [rad/s²]", title="pitch acceleration (dashed: passive fin)")
    axes[0, 1].set(ylabel="closed / open", title="RMS pitch acceleration, closed over open", ylim=(0, None))
    axes[1, 0].set(ylabel="RMS δ [deg]", title="fin deflection", xlabel="speed [kt]")
    axes[1, 1].set(ylabel="RMS δ̇ [deg/s]", title="fin deflection rate", xlabel="speed [kt]")
    for ax in axes.flat:
        ax.legend(fontsize=6)
    return fig


def sea_map(ds: xr.Dataset):
    """Closed over open RMS pitch acceleration of the scheduled controller (designed for the trial sea) over the
    sea's peak frequency and speed, one panel per significant height; contours at 0.1, 0.2, 0.5 and 1."""
    hs = ds.map_hs_ft.values
    fig, axes = plt.subplots(len(hs), 1, figsize=(COLUMN, 0.6 + 1.7 * len(hs)), sharex=True, sharey=True, squeeze=False)
    axes = axes[:, 0]
    r = ds.map_ratio_pitch_acceleration
    for ax, h in zip(axes, hs):
        z = r.sel(map_hs_ft=h).values
        im = ax.pcolormesh(ds.map_peak_rad_s, ds.map_speed_kts, z, vmin=0.0, vmax=1.0, cmap="viridis", shading="nearest")
        cs = ax.contour(ds.map_peak_rad_s, ds.map_speed_kts, z, levels=[0.1, 0.2, 0.5, 1.0], colors="w", linewidths=0.8)
        ax.clabel(cs, fmt="%g", fontsize=6.5)
        ax.plot([2 * np.pi / float(ds.attrs.get("study_tp_s", 2 * np.pi / 2.2))] * 2, [r.map_speed_kts.min(),
                r.map_speed_kts.max()], color="C3", lw=0.8, ls="--")
        ax.set_title(f"H_s {h:g} ft (worst {np.nanmax(z):.2f})")
    axes[-1].set_xlabel("sea's peak ω_p [rad/s]")
    for ax in axes:
        ax.set_ylabel("speed [kt]")
    fig.colorbar(im, ax=axes, shrink=0.8, label="closed / open")
    return fig


def histories(ds: xr.Dataset):
    """The last seconds of the roughest simulated sea, non-linear model: pitch acceleration open and closed,
    the fin deflection and its command with the limits (saturated samples shaded), the bow seal's immersion."""
    fig, axes = plt.subplots(3, 1, figsize=(COLUMN, 5.0), sharex=True)
    t = ds.ride_time_s.values
    for loop in ("open", "closed"):
        axes[0].plot(t, ds.ride_hist_pitch_acceleration.sel(loop=loop), label=loop, **_STYLE[loop])
        axes[2].plot(t, ds.ride_hist_bow_immersion_ft.sel(loop=loop), label=loop, **_STYLE[loop])
    axes[1].plot(t, ds.ride_hist_command_deg.sel(loop="closed"), color="C1", lw=0.8, label="command")
    axes[1].plot(t, ds.ride_hist_deflection_deg.sel(loop="closed"), color="C0", label="deflection")
    lim = float(ds.deflection_limit_deg)
    for ax in axes[1:2]:
        ax.axhline(lim, color="C3", lw=0.8, ls="--")
        ax.axhline(-lim, color="C3", lw=0.8, ls="--", label=f"limit ±{lim:g}°")
    sat = ds.ride_hist_saturated.sel(loop="closed").values.astype(bool)
    for ax in axes:
        _shade(ax, t, sat)
    gap = ds.ride_hist_bow_immersion_ft.sel(loop="closed").values < 0
    axes[2].axhline(0.0, color="k", lw=0.8)
    axes[2].fill_between(t, 0, 1, where=gap, transform=axes[2].get_xaxis_transform(), color="C3", alpha=0.12,
                         label="bow seal clear (closed loop)")
    axes[0].set(ylabel="α [rad/s²]", title="pitch acceleration (shaded: fin at a deflection or rate limit)")
    axes[1].set(ylabel="δ [deg]", title="fin, closed loop")
    axes[2].set(ylabel="immersion [ft]", xlabel="time [s]", title="bow seal below the local surface")
    for ax in axes:
        ax.legend(fontsize=6, loc="upper right", ncol=3)
    return fig


def _shade(ax, t, mask):
    if np.any(mask):
        ax.fill_between(t, 0, 1, where=mask, transform=ax.get_xaxis_transform(), color="C1", alpha=0.25, lw=0)
