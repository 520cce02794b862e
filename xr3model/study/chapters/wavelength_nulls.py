"""Nulls against wavelength (ch. V.C, V.E.1.d, Figs 23, 25): heave and pitch against L/λ in ahead seas,
and the hull integrals alone (V-12, V-14) whose zeros are the predicted nulls (V-15, V-16)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.frequency.forcing import predicted_nulls, wave_integrals
from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.study.chapters.grids import response_part
from xr3model.study.registry import finish
from xr3model.study.settings import StudySettings, estimate, setting


@dataclass(frozen=True)
class Settings(StudySettings):
    speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds (Figs 23, 25)", lo=0.0, hi=60.0, increasing=True)
    l_over_lambda_min: float = setting(0.05, "1", "shortest ratio of craft length to wavelength", lo=0.0, hi=100.0,
                                       lo_open=True)
    l_over_lambda_max: float = setting(4.0, "1", "longest ratio", lo=0.0, hi=100.0, lo_open=True)
    n_frequencies: int = setting(2000, "1", "incident frequencies, evenly spaced in L/lambda", lo=2, hi=1_000_000,
                                 integer=True)

    def check(self):
        if not self.l_over_lambda_min < self.l_over_lambda_max:
            raise ValueError(f"l_over_lambda_min={self.l_over_lambda_min!r} must be below "
                             f"l_over_lambda_max={self.l_over_lambda_max!r}")

    def cost(self):
        """One response over the speeds, and the hull integrals (:func:`~xr3model.study.chapters.grids.response_part`)."""
        v = len(self.speeds_kts)
        return estimate(response_part(self, v, self.n_frequencies * (v + 1), "n_frequencies", "speeds_kts"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ratio = np.linspace(s.l_over_lambda_min, s.l_over_lambda_max, s.n_frequencies)
    omega_i = waves.frequency_of_wavelength_ratio(p, ratio)
    ds = frequency_response(p, omega_i=omega_i, speed_kts=s.speeds_kts, heading_deg=180.0)
    hb, pb = wave_integrals(p, waves.wavenumber(p, omega_i))
    hull = xr.Dataset({"hull_heave_integral": ("omega_i", hb), "hull_pitch_integral": ("omega_i", pb)})
    return finish(xr.merge([ds, hull, predicted_nulls(p, s.speeds_kts, 180.0)]), "wavelength_nulls", p, s)
