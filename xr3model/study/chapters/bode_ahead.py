"""Ahead seas (ch. V.A–E.1, Figs 17, 19, 21): heave and pitch frequency response at 10, 20 and 30 kts,
with the nulls the hull integrals predict (V-15, V-16) carried to each speed's encounter frequency."""

from __future__ import annotations

from dataclasses import dataclass

import xarray as xr

from xr3model.frequency.forcing import predicted_nulls
from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.study.chapters.grids import EncounterGrid, response_part
from xr3model.study.registry import finish
from xr3model.study.settings import estimate, setting


@dataclass(frozen=True)
class Settings(EncounterGrid):
    speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds (Figs 17, 19, 21)", lo=0.0, hi=60.0, increasing=True)

    def cost(self):
        """One response over the speeds (:func:`~xr3model.study.chapters.grids.response_part`)."""
        v = len(self.speeds_kts)
        return estimate(response_part(self, v, self.n_frequencies * v, "n_frequencies", "speeds_kts"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ds = frequency_response(p, omega_e=s.frequencies(), speed_kts=s.speeds_kts, heading_deg=180.0)
    return finish(xr.merge([ds, predicted_nulls(p, s.speeds_kts, 180.0)]), "bode_ahead", p, s)
