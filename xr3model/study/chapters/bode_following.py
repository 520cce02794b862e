"""Following seas (ch. V.B, V.E.3, Fig 32): the folded encounter frequency (V-8, V-21 … V-23) and the
response against encounter and incident frequency."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.study.chapters.grids import IncidentGrid, response_part
from xr3model.study.io import craft_params
from xr3model.study.registry import finish
from xr3model.study.settings import estimate, setting


@dataclass(frozen=True)
class Settings(IncidentGrid):
    n_frequencies: int = setting(2000, "1", "exponentially spaced incident frequencies (the thesis used 50)",
                                 lo=2, hi=1_000_000, integer=True)

    def cost(self):
        """One response at the craft's speed (:func:`~xr3model.study.chapters.grids.response_part`)."""
        return estimate(response_part(self, 1, self.n_frequencies, "n_frequencies"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ds = frequency_response(p, omega_i=s.frequencies(), speed_kts=p.speed_kts, heading_deg=0.0)
    return finish(ds, "bode_following", p, s)


def turning_points(ds: xr.Dataset) -> pd.DataFrame:
    """The encounter map's turning points (V-22, V-23) and zero, closed form against the dataset's grid."""
    p = craft_params(ds)
    s = ds.sel(heading_deg=0.0, speed_kts=p.speed_kts)
    peak_wi, peak_we, zero_wi = waves.following_extremes(p, p.speed_kts)
    wi, we = s.omega_i.values, s.omega_e.values
    past = wi > peak_wi
    return pd.DataFrame({"closed form": [peak_wi, peak_we, zero_wi],
                         "dataset": [float(wi[int(np.argmax(we))]), float(we.max()), float(wi[past][np.argmin(np.abs(we[past]))])]},
                        index=["ω_i at ω_e,max = G/(2V) [rad/s]", "ω_e,max = G/(4V) [rad/s]", "ω_i at ω_e = 0: G/V [rad/s]"])
