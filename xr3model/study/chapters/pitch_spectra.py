"""Pitch spectra at 15 kts (ch. VI.C.2, Figs 38, 39, 42, 43, 46, 47): the linear system's pitch and pitch
rate in ahead, cross and following seas, at the speed of the sea trial."""

from __future__ import annotations

from dataclasses import dataclass

import xarray as xr

from xr3model.frequency.response import frequency_response
from xr3model.params import CraftParams
from xr3model.study.chapters.grids import IncidentGrid, response_part
from xr3model.study.registry import finish
from xr3model.study.settings import estimate, setting

#: ch. VI: the trial runs were made at 15 kts.
CRAFT = {"speed_kts": 15.0}


@dataclass(frozen=True)
class Settings(IncidentGrid):
    n_frequencies: int = setting(3000, "1", "exponentially spaced incident frequencies", lo=2, hi=1_000_000,
                                 integer=True)
    omega_i_min: float = setting(0.05, "rad s-1", "lowest incident frequency", lo=0.0, hi=1000.0, lo_open=True)
    omega_i_max: float = setting(8.0, "rad s-1", "highest incident frequency (following seas reach omega_e of -40 "
                                 "at 7.8)", lo=0.0, hi=1000.0, lo_open=True)
    omega_e_plot_max: float = setting(7.85, "rad s-1", "the thesis's plotted range for ahead and cross seas",
                                      lo=0.0, hi=1000.0, lo_open=True)

    def cost(self):
        """One response at the craft's speed from three headings (:func:`~xr3model.study.chapters.grids.response_part`)."""
        return estimate(response_part(self, 1, 3 * self.n_frequencies, "n_frequencies"))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ds = frequency_response(p, omega_i=s.frequencies(), speed_kts=p.speed_kts, heading_deg=[180.0, 90.0, 0.0])
    return finish(ds, "pitch_spectra", p, s)
