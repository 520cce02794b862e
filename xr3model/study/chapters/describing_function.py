"""The gapping non-linearity (ch. V.E.1, VII.B proposed it; built here): its describing function with
bias, the loop broken at the gap, the self-excited cycle in calm water and the non-linear model in
regular waves beside the linear and harmonic-balance predictions."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.nonlinear import gapping, regular_waves
from xr3model.params import CraftParams
from xr3model.study.registry import finish
from xr3model.study.settings import Part, StudySettings, estimate, setting
from xr3model.study.workers import executor


@dataclass(frozen=True)
class Settings(StudySettings):
    speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds of the wave runs", lo=0.0, hi=60.0, increasing=True)
    amplitudes_ft: list = setting([0.05, 0.1, 0.2, 0.3], "ft", "regular-wave amplitudes (the thesis: above about .1 ft)",
                                  lo=0.0, hi=10.0, lo_open=True, increasing=True)
    omega_factors: list = setting([0.8, 1.0, 1.25], "1", "encounter frequency over each speed's linear pitch frequency",
                                  lo=0.0, hi=10.0, lo_open=True, increasing=True)
    analysis_periods: int = setting(20, "1", "whole encounter periods of each analysis window", lo=1, hi=100000,
                                    integer=True)
    max_periods: int = setting(200, "1", "encounter periods a wave run may take to settle before it is "
                               "reported not converged (the wave is ramped in over 10)", lo=50, hi=100000, integer=True)
    rel_change: float = setting(0.02, "1", "a run has settled when its forced and self-excited pitch lines change "
                                "by less than this fraction between two windows", lo=0.0, hi=0.5, lo_open=True)
    samples_per_period: int = setting(24, "1", "output samples per encounter period", lo=8, hi=10000, integer=True)
    curve_points: int = setting(60, "1", "frequencies of the prediction curves", lo=2, hi=100000, integer=True)
    lc_window_s: float = setting(30.0, "s", "calm-water analysis window of each limit cycle", lo=1.0, hi=10000.0)
    lc_max_s: float = setting(300.0, "s", "longest calm-water run before a cycle is reported not converged",
                              lo=2.0, hi=100000.0)
    start: str = setting("predicted", "", "where the wave runs start: on the calm-water cycle where the harmonic "
                         "balance predicts the self-excited part survives the wave and else at trim (predicted), "
                         "on the cycle wherever there is one (cycle), or at trim", choices=regular_waves.START)
    workers: int = setting(2, "1", "worker processes for the wave runs, the calm-water cycles and the prediction "
                           "curves", lo=1, hi=256, integer=True)

    def check(self):
        if self.max_periods < 10 + 2 * self.analysis_periods:
            raise ValueError(f"max_periods={self.max_periods!r} must leave two analysis windows after the 10-period "
                             f"ramp: at least {10 + 2 * self.analysis_periods}")
        if self.lc_max_s < 2 * self.lc_window_s:
            raise ValueError(f"lc_max_s={self.lc_max_s!r} must be at least two windows, 2 lc_window_s = {2 * self.lc_window_s!r}")
        if abs(self.lc_window_s / 0.02 - round(self.lc_window_s / 0.02)) > 1e-9:
            raise ValueError(f"lc_window_s={self.lc_window_s!r} must be a whole number of 0.02 s samples")

    def cost(self):
        """The three stages of :func:`run` one after another (as if on one worker), each at its longest: the wave runs,
        their predictions and starts (3 s a speed, 0.3 s a run) and their batch until ``max_periods`` (0.1 s a period
        and 5 ms a run and period, in proportion to ``samples_per_period``; an analysis window of samples per run
        held), every speed's calm-water cycle (6 s) and run until ``lc_max_s`` (0.05 s per second of it), and the
        prediction curves (0.04 s a point: ``curve_points`` per speed and amplitude).  Measured here by
        ``benchmarks/study_cost.py`` at about half these: 2.5 s a speed, 0.1 s a period, 2 ms a run and period, 3-10
        s a calm-water speed at 300 s, 17-21 ms a curve point.  Runs that settle early take less: at the defaults
        the chapter takes about a minute of the three its estimate allows."""
        speeds = len(self.speeds_kts)
        runs = speeds * len(self.amplitudes_ft) * len(self.omega_factors)
        per_period = self.samples_per_period / 24 * (0.1 + 0.005 * runs)
        window = max(self.analysis_periods, 10) * self.samples_per_period
        return estimate(
            Part(3.0 * speeds + 0.3 * runs + per_period * self.max_periods, 400.0 * runs * window,
                 self.named("max_periods", "samples_per_period", "analysis_periods", "speeds_kts", "amplitudes_ft",
                            "omega_factors")),
            Part(speeds * (6.0 + 0.05 * self.lc_max_s), 400.0 * self.lc_max_s / 0.02,
                 self.named("lc_max_s", "lc_window_s", "speeds_kts")),
            Part(0.04 * speeds * len(self.amplitudes_ft) * self.curve_points, 0.0,
                 self.named("curve_points", "speeds_kts", "amplitudes_ft")))


def gap_element(ratio) -> xr.Dataset:
    """N_1 and the mean gap of g = max(0, −r) against amplitude over bias, closed form against quadrature,
    and the centred case against python-control's ``describing_function``."""
    n1_c, mean_c = gapping.gap_describing_function(1.0, 1.0 / ratio)
    numeric = [gapping.first_harmonic(lambda r: np.maximum(0.0, -r), 1.0, 1.0 / x) for x in ratio]
    import control  # 1.2 s to import: not for every import of the chapter
    centred = complex(np.ravel(control.describing_function(lambda r: np.maximum(0.0, -r), 1.0))[0])
    return xr.Dataset({"n1_closed": ("a_over_r0", n1_c), "n1_numeric": ("a_over_r0", [n[1].real for n in numeric]),
                       "mean_gap_closed": ("a_over_r0", mean_c), "mean_gap_numeric": ("a_over_r0", [n[0] for n in numeric]),
                       "n1_centred_control": centred.real,
                       "n1_centred_closed": float(gapping.gap_describing_function(1.0, 0.0)[0])},
                      coords={"a_over_r0": ratio})


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    """The wave runs (one batch, with their predictions and starts), the calm-water cycles and the prediction
    curves share one pool of ``s.workers`` processes (this process for one), the longest first; the gap
    element is computed here."""
    element = gap_element(np.linspace(0.05, 3.0, 120))
    with executor(s.workers, 3) as pool:
        runs = pool.submit(regular_waves.experiment, p, s.speeds_kts, s.amplitudes_ft, s.omega_factors,
                           analysis_periods=s.analysis_periods, samples_per_period=s.samples_per_period,
                           max_periods=s.max_periods, rel_change=s.rel_change, start=s.start)
        calm = pool.submit(regular_waves.calm_water, p, s.speeds_kts, window_s=s.lc_window_s, max_s=s.lc_max_s,
                           rel_change=s.rel_change)
        curves = pool.submit(regular_waves.df_curves, p, s.speeds_kts, s.amplitudes_ft,
                             np.geomspace(0.6, 1.6, s.curve_points))
        stages = [element, calm.result(), runs.result(), curves.result()]
    return finish(xr.merge(stages), "describing_function", p, s)


def cycle_table(ds: xr.Dataset) -> pd.DataFrame:
    """Predicted against simulated calm-water cycle, per speed, with the relative errors."""
    t = ds[["lc_pred_deg", "lc_sim_deg", "lc_pred_rad_s", "lc_sim_rad_s", "lc_pred_gap_input_ft", "lc_pred_bias_ft",
            "lc_sim_min_bow_ft", "lc_n1", "lc_mismatch"]].to_dataframe()
    t["amplitude error [%]"] = 100 * (t.lc_pred_deg / t.lc_sim_deg - 1)
    t["frequency error [%]"] = 100 * (t.lc_pred_rad_s / t.lc_sim_rad_s - 1)
    return t


def run_table(ds: xr.Dataset) -> pd.DataFrame:
    """One row per wave run: encounter frequency, simulated lines, predictions, gapping."""
    cols = ["omega_e", "forced_deg", "linear_deg", "df_deg", "df_stable", "free_deg", "free_rad_s", "half_deg",
            "second_deg", "gap_fraction", "sim_ok", "sim_converged", "sim_periods", "sim_start_cycle"]
    return ds[cols].to_dataframe().reset_index()[["speed_kts", "amplitude_ft", "omega_factor"] + cols].drop_duplicates()


def findings(ds: xr.Dataset) -> dict[str, float]:
    """The chapter's summary numbers: agreement of the two harmonic-balance starts, the largest sub- and
    super-harmonic lines relative to the largest forced line, and the runs that met the plenum."""
    both = np.isfinite(ds.curve_df_high_deg)
    return {"largest relative difference of the two harmonic-balance starts":
            float(np.nanmax(np.abs(ds.curve_df_high_deg - ds.curve_df_deg) / ds.curve_df_deg)),
            "prediction points where both starts converged": int(both.sum()),
            "prediction points": int(both.size),
            "sub-harmonic (omega_e/2) over forced line, largest": float(ds.half_deg.max() / ds.forced_deg.max()),
            "super-harmonic (2 omega_e) over forced line, largest": float(ds.second_deg.max() / ds.forced_deg.max()),
            "runs that met the plenum (outside the model)": int((ds.sim_ok == 0).sum()),
            f"runs that settled (lines changed < {ds.attrs.get('study_rel_change', 0.02):g} between windows)":
            int(ds.sim_converged.sum()),
            "runs": int(ds.sim_ok.size)}
