"""Beyond the thesis: the locking atlas of the calm-water self-excited pitch cycle in a regular ahead wave —
regime, rotation number and lines over encounter frequency × wave amplitude at each speed, beside the
harmonic-balance prediction (``xr3model.nonlinear.locking``).

The book's default map is coarse (6 frequencies × 3 amplitudes to 0.4 ft, windows of 8 periods, q up to 4); the
full map (40 × 20 at three speeds, to 1.2 ft, windows of 12 periods, q up to 6) runs as a sweep of ``block`` over
``blocks`` interleaved parts of it, each point one batch (on two cores, 2026-12-22: 1 min 27 s with the machine
to itself, 3 min 7 s beside other jobs)::

    xr3 sweep locking_atlas -p block 0:3:4 -p blocks 4 -p n_frequencies 40 -p n_amplitudes 20 \
        -p amplitude_max_ft 1.2 -p window_periods 12 -p q_max 6 -p ramp_periods 6 -p max_periods 54 -p workers 1

and :func:`collapse` joins the blocks of the combined file into one map; :func:`store_full_map` keeps that map, at
the thesis defaults, as package data (``FULL_MAP``), which the chapter draws beside its own coarse map — like the
claims' sensitivity table, regenerated on purpose, not by the main job::

    .venv/bin/python -c "from xr3model.study.chapters import locking_atlas as la; \
        la.store_full_map('results/sweeps/locking_atlas.nc')"
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.nonlinear import locking
from xr3model.params import CraftParams
from xr3model.paths import PACKAGE_DIR
from xr3model.study.io import craft_params, open_dataset, write_netcdf
from xr3model.thesis import statements
from xr3model.study.registry import finish
from xr3model.study.settings import Part, StudySettings, estimate, setting
from xr3model.study.workers import executor

#: The frequency the thesis (after Loads and Motions) says the pitch locks to (rad/s), and the fraction of it counted as
#: "near" it.
LOCK_RAD_S, NEAR = statements.NONLINEAR_MODE["lock_frequency"].value, 0.1
#: Fill of an integer variable at a cell another block of a sweep computes.
NOT_HERE = -1
#: The full map (the sweep of the module docstring, joined), package data.
FULL_MAP = "data/locking_full_map.nc"
#: What the stored full map keeps of the sweep (the sections and window-to-window values are left out).
FULL_MAP_VARIABLES = ("la_rho", "la_forced_deg", "la_free_deg", "la_gap_fraction", "la_regime", "la_p", "la_q",
                      "la_converged", "la_hb_stable", "la_cycle_rad_s", "la_cycle_deg")


@dataclass(frozen=True)
class Settings(StudySettings):
    speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds of the map", lo=0.0, hi=60.0, lo_open=True,
                               increasing=True)
    factor_min: float = setting(0.3, "1", "lowest encounter frequency over the calm-water cycle's", lo=0.05, hi=10.0)
    factor_max: float = setting(2.5, "1", "highest encounter frequency over the calm-water cycle's", lo=0.05, hi=10.0)
    n_frequencies: int = setting(6, "1", "encounter frequencies of the map (geometric from factor_min to factor_max)",
                                 lo=1, hi=400, integer=True)
    amplitude_max_ft: float = setting(0.4, "ft", "largest wave amplitude of the map", lo=0.0, hi=5.0, lo_open=True)
    n_amplitudes: int = setting(3, "1", "wave amplitudes of the map (0 to amplitude_max_ft, evenly)", lo=2, hi=200,
                                integer=True)
    window_periods: int = setting(8, "1", "encounter periods of each analysis window (at least 2 q_max)", lo=2, hi=1000, integer=True)
    ramp_periods: int = setting(4, "1", "encounter periods over which the wave is ramped in", lo=1, hi=1000,
                                integer=True)
    max_periods: int = setting(36, "1", "encounter periods a run may take to settle before it is reported not "
                               "settled (ramp included)", lo=10, hi=100000, integer=True)
    rho_tol: float = setting(0.005, "1", "a run has settled when its rotation number changes by at most this between "
                             "two windows (and its regime not at all)", lo=0.0, hi=0.5, lo_open=True)
    periodic_tol: float = setting(0.01, "1", "section points q periods apart within this fraction of the pitch "
                                  "half-range: locked with period q", lo=0.0, hi=0.5, lo_open=True)
    q_max: int = setting(4, "1", "longest period (in encounter periods) tested for locking", lo=1, hi=50,
                         integer=True)
    irregular_scatter: float = setting(0.1, "1", "scatter of the section about a smooth closed curve, over its "
                                       "radius, above which a run is irregular", lo=0.0, hi=10.0, lo_open=True)
    quench_fraction: float = setting(0.25, "1", "a periodic run keeps the cycle (locked p:1) when its line at the "
                                     "harmonic nearest the cycle is at least this fraction of the calm-water cycle",
                                     lo=0.0, hi=10.0, lo_open=True)
    tol: float = setting(1e-4, "1", "local error tolerance of the integrator", lo=1e-10, hi=0.1)
    block: int = setting(0, "1", "the part of the map this run computes (cells whose index is block modulo blocks)",
                         lo=0, hi=10000, integer=True)
    blocks: int = setting(1, "1", "parts the map is cut into (a sweep over block runs the full map)", lo=1,
                          hi=10000, integer=True)
    workers: int = setting(2, "1", "worker processes for the runs (each a batch of its share of the cells)", lo=1,
                           hi=256, integer=True)

    def check(self):
        if self.factor_max <= self.factor_min:
            raise ValueError(f"factor_max={self.factor_max!r} must be above factor_min={self.factor_min!r}")
        if self.block >= self.blocks:
            raise ValueError(f"block={self.block!r} must be below blocks={self.blocks!r}")
        try:
            self.criterion()
        except ValueError as err:
            raise ValueError(str(err)) from None

    def criterion(self) -> locking.Criterion:
        return locking.Criterion(window_periods=self.window_periods, ramp_periods=self.ramp_periods,
                                 max_periods=self.max_periods, rho_tol=self.rho_tol, periodic_tol=self.periodic_tol,
                                 q_max=self.q_max, irregular_scatter=self.irregular_scatter,
                                 quench_fraction=self.quench_fraction, tol=self.tol)

    def axes(self):
        """(speeds, amplitudes ft, frequency factors) of the map."""
        return (np.asarray(self.speeds_kts, float), np.linspace(0.0, self.amplitude_max_ft, self.n_amplitudes),
                np.geomspace(self.factor_min, self.factor_max, self.n_frequencies))

    def cells(self) -> np.ndarray:
        n = len(self.speeds_kts) * self.n_amplitudes * self.n_frequencies
        return np.arange(self.block, n, self.blocks)

    def cost(self):
        """Every run of this block to ``max_periods``, the stiffest at 250 steps a period: 1.5 ms a batch step
        and 30 µs a run and step (measured here: 0.3 ms a step and 4 µs a run-state, 7 states a step), on
        ``workers`` batches; memory, the samples of a window per run."""
        runs = len(self.cells())
        batches = max(1, min(self.workers, runs))
        steps = 250 * self.max_periods
        seconds = steps * (1.5e-3 + 30e-6 * runs / batches) + 0.015 * runs
        return estimate(Part(seconds, 400.0 * runs * self.window_periods * 24,
                             self.named("max_periods", "n_frequencies", "n_amplitudes", "speeds_kts", "blocks",
                                        "window_periods")))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    """The map's cells of this block, in ``s.workers`` batches (cells dealt out in turn, so each batch gets its share
    of the stiff ones), and the harmonic-balance prediction at every cell of the block."""
    speeds, amps, factors = s.axes()
    cells = s.cells()
    n = max(1, min(s.workers, len(cells)))
    parts = [cells[k::n] for k in range(n)]
    crit = s.criterion()
    with executor(s.workers, n) as pool:
        futures = [pool.submit(locking.map_runs, p, speeds, amps, factors, crit, cells=part) for part in parts]
        pred = locking.predictions(p, speeds, amps, factors, cells=cells)
        done = [f.result() for f in futures]
    return finish(assemble(speeds, amps, factors, done, pred, locking.cycles(p, speeds), crit), "locking_atlas", p, s)


def assemble(speeds, amps, factors, parts: list[dict], pred: dict, cyc: dict, crit: locking.Criterion) -> xr.Dataset:
    """The dataset of the map from the runs' ``parts`` (:func:`locking.map_runs`) and the predictions."""
    shape = (len(speeds), len(amps), len(factors))
    size = int(np.prod(shape))
    flo = {k: np.full(size, np.nan) for k in locking.CELL_FLOATS}
    ints = {k: np.full(size, NOT_HERE, dtype=np.int32) for k in locking.CELL_INTS}
    sec = {k: np.full((size, crit.window_periods + 1), np.nan) for k in ("section_theta_deg", "section_rate_deg_s")}
    for part in parts:
        c = part["cell"]
        for k in flo:
            flo[k][c] = part[k]
        for k in ints:
            ints[k][c] = part[k]
        for k in sec:
            sec[k][c] = part[k]
    dims = ("speed_kts", "amplitude_ft", "la_factor")
    data = {f"la_{k}": (dims, v.reshape(shape)) for k, v in {**flo, **ints}.items()}
    data.update({f"la_{k}": (dims + ("la_section",), v.reshape(shape + (crit.window_periods + 1,)))
                 for k, v in sec.items()})
    data.update({f"la_{k}": (dims, v) for k, v in pred.items()})
    wc = np.array([cyc[float(v)][0] for v in speeds])
    data["la_cycle_rad_s"] = ("speed_kts", wc)
    data["la_cycle_deg"] = ("speed_kts", np.degrees([cyc[float(v)][1] for v in speeds]))
    omega_e = wc[:, None, None] * np.broadcast_to(np.asarray(factors), shape)
    ds = xr.Dataset(data, coords={"speed_kts": np.asarray(speeds, float), "amplitude_ft": np.asarray(amps, float),
                                  "la_factor": np.asarray(factors, float), "la_section": np.arange(crit.window_periods + 1),
                                  "omega_e": (dims, omega_e)})
    ds["la_regime"].attrs["flag_values"] = np.arange(len(locking.REGIMES), dtype=np.int32)
    ds["la_regime"].attrs["flag_meanings"] = " ".join(r.replace(" ", "_").replace("-", "_") for r in locking.REGIMES)
    return ds


def collapse(ds: xr.Dataset) -> xr.Dataset:
    """A sweep of ``block`` (dimension ``sweep_block``) joined into one map: each cell from the block that computed
    it (every other block holds NaN or -1 there)."""
    if "sweep_block" not in ds.dims:
        return ds
    here = ds.la_regime != NOT_HERE
    out = {}
    for name, v in ds.data_vars.items():
        if "sweep_block" not in v.dims:
            out[name] = v
        elif set(here.dims) <= set(v.dims):
            out[name] = v.where(here).max("sweep_block").astype(v.dtype) if v.dtype.kind == "i" else \
                v.where(here).max("sweep_block")
        else:
            out[name] = v.isel(sweep_block=0)
    return xr.Dataset(out, attrs=ds.attrs)


def store_full_map(sweep_file, out=None) -> Path:
    """The combined file of the full map's sweep, joined (:func:`collapse`), its variables of ``FULL_MAP_VARIABLES``
    with the sweep's provenance, written to ``FULL_MAP`` in the package (or ``out``).  ValueError unless the
    sweep is at the thesis defaults and covers every cell."""
    ds = collapse(open_dataset(sweep_file))
    if craft_params(ds) != CraftParams():
        raise ValueError(f"{sweep_file}: the stored full map must be at the thesis defaults (the chapter's craft)")
    missing = int((ds.la_regime < 0).sum())
    if missing:
        raise ValueError(f"{sweep_file}: {missing} cells of the map were not computed (a block is missing)")
    keep = ds[list(FULL_MAP_VARIABLES)]
    keep.attrs = {k: v for k, v in ds.attrs.items() if k != "command"}
    keep.attrs["stored_from"] = "xr3 sweep locking_atlas (the command of xr3model.study.chapters.locking_atlas)"
    return write_netcdf(keep, Path(out) if out is not None else PACKAGE_DIR / FULL_MAP)


def full_map() -> xr.Dataset:
    """The stored full map (``FULL_MAP``)."""
    return open_dataset(PACKAGE_DIR / FULL_MAP)


# --- what the chapter shows ---------------------------------------------------------------------------
def regime_label(ds: xr.Dataset) -> xr.DataArray:
    """The regime of each cell as text, locked ones with their p:q."""
    names = np.array(list(locking.REGIMES) + ["not computed"], dtype=object)
    code = ds.la_regime.values
    text = names[np.where(code < 0, len(locking.REGIMES), code)]
    locked = code == locking.LOCKED
    text = np.where(locked, np.char.add(np.char.add("locked ", ds.la_p.values.astype(str)),
                                        np.char.add(":", ds.la_q.values.astype(str))).astype(object), text)
    return xr.DataArray(text, dims=ds.la_regime.dims, coords=ds.la_regime.coords)


def regime_counts(ds: xr.Dataset) -> pd.DataFrame:
    """Cells of each regime (locked ones by p:q) per speed, with the cells that settled."""
    labels = regime_label(ds)
    rows = {}
    for v in ds.speed_kts.values:
        lab = pd.Series(labels.sel(speed_kts=v).values.ravel())
        rows[f"{v:g} kts"] = lab.value_counts()
    t = pd.DataFrame(rows).fillna(0).astype(int)
    t.loc["settled"] = [int((ds.la_converged.sel(speed_kts=v) == 1).sum()) for v in ds.speed_kts.values]
    t.loc["cells"] = [int((ds.la_regime.sel(speed_kts=v) >= 0).sum()) for v in ds.speed_kts.values]
    return t


def near_lock(ds: xr.Dataset, target: float = LOCK_RAD_S, near: float = NEAR) -> pd.DataFrame:
    """Every locked cell whose locked cycle frequency (p/q) ω_e is within ``near`` (10 %) of ``target`` rad/s, and
    every cell at an encounter frequency within that band with its regime: the direct answer to the 4 rad/s
    question."""
    labels = regime_label(ds)
    t = xr.Dataset({"regime": labels, "rho": ds.la_rho, "omega_e": ds.omega_e, "amplitude": ds.amplitude_ft,
                    "converged": ds.la_converged}).to_dataframe().reset_index()
    t["cycle frequency [rad/s]"] = t.rho * t.omega_e
    t = t[t.amplitude > 0]
    band = (t["cycle frequency [rad/s]"] - target).abs() <= near * target
    return t[band & t.regime.str.startswith("locked")][["speed_kts", "amplitude_ft", "omega_e", "regime", "rho",
                                                        "cycle frequency [rad/s]", "converged"]].reset_index(drop=True)


def prediction_agreement(ds: xr.Dataset) -> dict[str, float]:
    """Harmonic balance against the runs over the cells with a wave: a stable forced solution predicts a motion at
    ω_e (the cycle entrained 1:1 or quenched), an unstable one a cycle that survives beside the wave."""
    have = (ds.amplitude_ft > 0) & (ds.la_regime >= 0) & (ds.la_regime != locking.PLENUM)
    at_we = (ds.la_regime == locking.QUENCHED) | ((ds.la_regime == locking.LOCKED) & (ds.la_p == 1) & (ds.la_q == 1))
    pred = ds.la_hb_stable == 1
    n = int(have.sum())
    agree = int((have & (at_we == pred)).sum())
    return {"cells with a wave (plenum contact left out)": n, "harmonic balance agrees": agree,
            "fraction": agree / n if n else float("nan"),
            "predicted at ω_e, run not": int((have & pred & ~at_we).sum()),
            "run at ω_e, predicted not": int((have & ~pred & at_we).sum())}


def findings(ds: xr.Dataset) -> dict[str, float]:
    """The chapter's summary numbers."""
    have = ds.la_regime >= 0
    settled = int((ds.la_converged == 1).sum())
    near = near_lock(ds)
    out = {"cells": int(have.sum()), "cells settled": settled,
           "fraction settled": settled / int(have.sum()) if int(have.sum()) else float("nan"),
           "locked cells with the cycle within 10 % of 4 rad/s": len(near)}
    for v in ds.speed_kts.values:
        sub = near[near.speed_kts == v]
        out[f"{v:g} kts: locks near 4 rad/s"] = ", ".join(sorted(set(sub.regime))) or "none"
    return out
