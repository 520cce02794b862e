"""Cross seas (ch. V.E.2, Figs 27, 30): heave and pitch at 20 and 30 kts, with the thesis's along-hull
wave number k and with the geometric k_x = −k cos β = 0."""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd
import xarray as xr

from xr3model.frequency.forcing import predicted_nulls
from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.series import db, peak_frequency
from xr3model.study.chapters.grids import EncounterGrid, response_part
from xr3model.study.registry import finish
from xr3model.study.settings import estimate, setting


@dataclass(frozen=True)
class Settings(EncounterGrid):
    speeds_kts: list = setting([20.0, 30.0], "kt", "speeds (Figs 27, 30)", lo=0.0, hi=60.0, increasing=True)

    def cost(self):
        """One response over the speeds per along-hull wave number (:func:`~xr3model.study.chapters.grids.response_part`)."""
        curves = len(self.speeds_kts) * len(waves.HULL_WAVENUMBERS)
        return estimate(response_part(self, curves, self.n_frequencies * curves, "n_frequencies", "speeds_kts"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ds = xr.concat([frequency_response(p, omega_e=s.frequencies(), speed_kts=s.speeds_kts, heading_deg=90.0,
                                       hull_wavenumber=h) for h in waves.HULL_WAVENUMBERS],
                   dim=xr.DataArray(list(waves.HULL_WAVENUMBERS), dims="hull_wavenumber"))
    return finish(xr.merge([ds, predicted_nulls(p, s.speeds_kts, 90.0)]), "bode_cross", p, s)


def summary(ds: xr.Dataset) -> pd.DataFrame:
    """Per speed and along-hull wave number: heave at the lowest frequency, and the pitch peak."""
    rows = []
    for v in ds.speed_kts.values:
        for h in ds.hull_wavenumber.values:
            s = ds.sel(hull_wavenumber=h)
            pitch = s.pitch.sel(speed_kts=v, heading_deg=90.0)
            band = (pitch.omega_e >= 2.0) & (pitch.omega_e <= 12.0)
            rows.append({"speed [kt]": v, "along-hull wave number": h,
                         f"heave at {float(ds.omega_e[0]):g} rad/s [dB]": float(db(s.heave.sel(speed_kts=v, heading_deg=90.0)[0])),
                         "pitch peak [rad/s]": peak_frequency(pitch.omega_e[band], db(pitch[band])),
                         "pitch peak [dB]": float(db(s.pitch.sel(speed_kts=v, heading_deg=90.0)).max())})
    return pd.DataFrame(rows)
