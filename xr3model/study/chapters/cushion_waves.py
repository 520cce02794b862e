"""The wave inside the cushion (our extension of ch. V.C; ch. V.E.1 and VII.B name its absence as the
likely cause of the 11–15 dB heave gap to Loads and Motions).

For every wave forcing of ``waves.WAVE_FORCINGS`` — the thesis's sidewall buoyancy, and the seal
contact, the wave inside the cushion and the relative-motion model added in turn — the ahead-sea
response of Figs 17, 19, 21, the long-wave limit (heave per unit amplitude and pitch per unit slope as
ω_i → 0, which must tend to 1), and the median heave and pitch gain over the thesis's forcing in the
band where Booth's Loads and Motions points lie, beside the deficit the thesis reports.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.study.chapters.grids import EncounterGrid, response_part
from xr3model.study.registry import finish
from xr3model.study.settings import estimate, setting
from xr3model.thesis import statements

#: ch. V.E.1: the linear model's deficit to Loads and Motions in heave and pitch (dB, 10 log10), by speed.
THESIS_HEAVE_GAP_DB = {10.0: 15.0, 20.0: 12.0, 30.0: 12.0}
THESIS_PITCH_GAP_DB = {10.0: 3.0, 20.0: 6.0, 30.0: 7.0}
KEEP = ("heave", "pitch", "pbbar", "heave_db", "pitch_db", "pbbar_db", "heave_phase_deg", "pitch_phase_deg")


@dataclass(frozen=True)
class Settings(EncounterGrid):
    n_frequencies: int = setting(600, "1", "exponentially spaced encounter frequencies", lo=2, hi=1_000_000,
                                 integer=True)
    speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds (Figs 17, 19, 21)", lo=0.0, hi=60.0, increasing=True)
    lw_omega_i_min: float = setting(0.002, "rad s-1", "lowest incident frequency of the long-wave limit", lo=0.0,
                                    hi=10.0, lo_open=True)
    lw_omega_i_max: float = setting(2.0, "rad s-1", "highest incident frequency of the long-wave limit", lo=0.0,
                                    hi=10.0, lo_open=True)
    lw_n: int = setting(80, "1", "incident frequencies of the long-wave limit", lo=2, hi=100_000, integer=True)
    band_lo: float = setting(1.0, "rad s-1", "lowest encounter frequency of the gain band (Loads and Motions' points)",
                             lo=0.0, hi=1000.0, lo_open=True)
    band_hi: float = setting(10.0, "rad s-1", "highest encounter frequency of the gain band", lo=0.0, hi=1000.0,
                             lo_open=True)

    def check(self):
        super().check()
        if not self.lw_omega_i_min < self.lw_omega_i_max:
            raise ValueError(f"lw_omega_i_min={self.lw_omega_i_min!r} must be below lw_omega_i_max={self.lw_omega_i_max!r}")
        if not self.band_lo < self.band_hi:
            raise ValueError(f"band_lo={self.band_lo!r} must be below band_hi={self.band_hi!r}")

    def cost(self):
        """The ahead-sea response and the long-wave limit over the speeds, for every wave forcing
        (:func:`~xr3model.study.chapters.grids.response_part`)."""
        curves = len(self.speeds_kts) * len(waves.WAVE_FORCINGS)
        return estimate(response_part(self, curves, self.n_frequencies * curves, "n_frequencies", "speeds_kts"),
                        response_part(self, curves, self.lw_n * curves, "lw_n", "speeds_kts"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    names = list(waves.WAVE_FORCINGS)
    bode = xr.concat([frequency_response(p, omega_e=s.frequencies(), speed_kts=s.speeds_kts, heading_deg=180.0,
                                         wave_forcing=f)[list(KEEP)] for f in names],
                     dim=xr.DataArray(names, dims="forcing", name="forcing"))
    lw_wi = np.geomspace(s.lw_omega_i_min, s.lw_omega_i_max, s.lw_n)
    lw = xr.concat([frequency_response(p, omega_i=lw_wi, speed_kts=s.speeds_kts, heading_deg=180.0, wave_forcing=f)
                    for f in names], dim=xr.DataArray(names, dims="forcing", name="forcing"))
    ds = bode.copy()
    ds["lw_heave_abs"] = np.abs(lw.heave).rename(omega_i="lw_omega_i").drop_vars(["omega_e", "wavelength_ft",
                                                                                   "l_over_lambda", "encounter_branch"])
    ds["lw_pitch_abs"] = np.abs(lw.pitch).rename(omega_i="lw_omega_i").drop_vars(["omega_e", "wavelength_ft",
                                                                                   "l_over_lambda", "encounter_branch"])
    ds["lw_omega_e"] = lw.omega_e.rename(omega_i="lw_omega_i").reset_coords(drop=True)
    band = (ds.omega_e >= s.band_lo) & (ds.omega_e <= s.band_hi)
    for name in ("heave", "pitch"):
        gain = (ds[f"{name}_db"] - ds[f"{name}_db"].sel(forcing="thesis")).where(band)
        ds[f"{name}_gain_db"] = gain.median("omega_e")
    ds["thesis_heave_gap_db"] = ("speed_kts", [THESIS_HEAVE_GAP_DB.get(v, np.nan) for v in s.speeds_kts])
    ds["thesis_pitch_gap_db"] = ("speed_kts", [THESIS_PITCH_GAP_DB.get(v, np.nan) for v in s.speeds_kts])
    ds.attrs["thesis_heave_gap_source"] = statements.AHEAD["heave_vs_lm_db"].source
    return finish(ds, "cushion_waves", p, s)
