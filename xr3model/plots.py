"""Figures the chapters share, drawn from a response dataset (never from the model directly)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

from .response import db, phase_deg

_LABELS = {"heave": "heave per unit wave amplitude", "pitch": "pitch per unit wave slope",
           "heave_rate": "heave rate per unit amplitude", "pitch_rate": "pitch rate per unit slope",
           "heave_acceleration": "heave acceleration per unit amplitude",
           "pitch_acceleration": "pitch acceleration per unit slope", "pbbar": "P̄b per unit amplitude"}


def bode(ds: xr.Dataset, variables=("heave", "pitch"), *, freq: str = "omega_e", title: str = "",
         marks: dict[str, list[float]] | None = None, logx: bool = True, **sel):
    """Magnitude (dB, 10 log10 |H| as V-3) and unwrapped phase of ``variables`` against ω_e, one line per
    speed (and per any other remaining dimension), with optional vertical marks {label: [ω, …]}."""
    s = ds.sel(**sel)
    fig, axes = plt.subplots(2, len(variables), figsize=(6 * len(variables), 6.5), sharex=True, squeeze=False)
    others = [d for d in s[variables[0]].dims if d != freq]
    for col, var in enumerate(variables):
        stacked = s[var].stack(line=others) if others else s[var].expand_dims(line=[()])
        phase = phase_deg(stacked, freq)
        for i in range(stacked.sizes["line"]):
            line = stacked.isel(line=i)
            label = ", ".join(f"{d.replace('_', ' ')} {line[d].item():g}" for d in others)
            x = line[freq].values if freq in line.coords else line.omega_e.values
            axes[0, col].plot(x, db(line), label=label)
            axes[1, col].plot(x, phase.isel(line=i), label=label)
        axes[0, col].set_title(_LABELS.get(var, var), fontsize=10)
        axes[0, col].set_ylabel("dB (10 log10 |H|, V-3)")
        axes[1, col].set_ylabel("phase [deg]")
        axes[1, col].set_xlabel("encounter frequency ω_e [rad/s]" if freq == "omega_e" else freq)
        for row in axes[:, col]:
            if logx:
                row.set_xscale("log")
            row.grid(alpha=0.3, which="both")
            for (label, xs), style in zip((marks or {}).items(), ("k:", "r--", "g-.", "b:")):
                for j, xv in enumerate(xs):
                    row.axvline(xv, color=style[0], ls=style[1:], lw=0.9, label=label if j == 0 and row is axes[0, col] else None)
        axes[0, col].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def against(ds: xr.Dataset, coord: str, variables=("heave", "pitch"), *, title: str = "", xlabel: str = "",
            marks: dict[str, list[float]] | None = None, **sel):
    """Magnitude in dB of ``variables`` against a non-index coordinate (L/λ, ω_e of a following sea …),
    one line per speed."""
    s = ds.sel(**sel)
    fig, axes = plt.subplots(1, len(variables), figsize=(6 * len(variables), 3.8), squeeze=False)
    for ax, var in zip(axes[0], variables):
        for speed in np.atleast_1d(s.speed_kts.values):
            line = s[var].sel(speed_kts=speed) if "speed_kts" in s[var].dims else s[var]
            ax.plot(line[coord].values, db(line).values, label=f"{speed:g} kts")
        for (label, xs), style in zip((marks or {}).items(), ("k:", "r--", "g-.")):
            for j, xv in enumerate(xs):
                ax.axvline(xv, color=style[0], ls=style[1:], lw=0.9, label=label if j == 0 else None)
        ax.set_title(_LABELS.get(var, var), fontsize=10)
        ax.set_xlabel(xlabel or coord)
        ax.set_ylabel("dB (10 log10 |H|, V-3)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    return fig
