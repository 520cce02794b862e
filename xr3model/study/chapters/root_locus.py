"""Parametric eigenvalues (the third listing): the modes over speed and X_cp, with and without the
control fin and the planing force, tracked by continuity along speed."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.model import eigen
from xr3model.model.linear import linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.series import zero_crossings
from xr3model.study.registry import finish
from xr3model.study.settings import (
    StudySettings,
    eigen_part,
    estimate,
    setting,
    span_count,
)


@dataclass(frozen=True)
class Settings(StudySettings):
    speed_min_kts: float = setting(0.0, "kt", "first speed (listing: TIME from 0)", lo=0.0, hi=60.0)
    speed_max_kts: float = setting(30.0, "kt", "last speed (listing FINTIM 30.0)", lo=0.0, hi=60.0)
    speed_step_kts: float = setting(0.5, "kt", "speed step (listing DELT 1.0)", lo=0.0, hi=60.0, lo_open=True)
    xcp_values_ft: list = setting([-1.0, -0.6, -0.2, 0.0, 0.25, 0.4, 0.6, 1.0], "ft",
                                  "centres of pressure (listing 3 steps -.20 and .25)", lo=-10.0, hi=10.0)
    fin_areas_ft2: list = setting([0.0, 5.0], "ft2", "control-fin areas (listing 3 S 5.0)", lo=0.0, hi=50.0)
    cla_values: list = setting([1.5, 0.0], "1", "planing lift slopes (0: the model before planing, ch. II.D.2.e)",
                               lo=0.0, hi=10.0)

    def check(self):
        if self.speed_max_kts < self.speed_min_kts:
            raise ValueError(f"speed_max_kts={self.speed_max_kts!r} must be >= speed_min_kts={self.speed_min_kts!r}")

    def speeds(self) -> np.ndarray:
        return np.arange(self.speed_min_kts, self.speed_max_kts + self.speed_step_kts / 2, self.speed_step_kts)

    def cost(self):
        """The modes over speed × X_cp (the craft's added) × fin area × C_la at ``EIGEN_POINT_S`` a point, their
        tracking along speed included (measured with it)."""
        points = (span_count(self.speed_min_kts, self.speed_max_kts, self.speed_step_kts) * (len(self.xcp_values_ft) + 1)
                  * len(self.fin_areas_ft2) * len(self.cla_values))
        return estimate(eigen_part(self, points, "speed_step_kts", "speed_min_kts", "speed_max_kts", "xcp_values_ft",
                                   "fin_areas_ft2", "cla_values"))


def poles_and_zeros(p: CraftParams, fin_areas_ft2) -> xr.Dataset:
    """Poles and transmission zeros of θ per pitch moment at the operating point, for each fin area."""
    poles, zeros = [], []
    for fin in fin_areas_ft2:
        sys = linearize(trim(p.replace(fin_area_ft2=float(fin)))).statespace()[2, 1]
        poles.append(np.sort_complex(sys.poles()))
        zeros.append(np.sort_complex(sys.zeros()))
    width = max(len(z) for z in zeros)
    zeros = [np.concatenate([z, np.full(width - len(z), np.nan + 0j)]) for z in zeros]
    return xr.Dataset({"pz_pole": (("fin_area_ft2", "pole"), np.array(poles)),
                       "pz_zero": (("fin_area_ft2", "zero"), np.array(zeros).reshape(len(zeros), width))},
                      coords={"fin_area_ft2": np.asarray(fin_areas_ft2, dtype=float)})


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    grid = eigen.sweep(p, speed_kts=s.speeds(), xcp_ft=sorted(set(s.xcp_values_ft) | {p.xcp_ft}),
                       fin_area_ft2=s.fin_areas_ft2, cla=s.cla_values)
    ds = xr.merge([eigen.track(grid, "speed_kts"), poles_and_zeros(p, s.fin_areas_ft2)])
    return finish(ds, "root_locus", p, s)


def _craft_pitch(ds: xr.Dataset, p: CraftParams, name: str) -> xr.DataArray:
    """``ds[name]`` of the pitch mode at the craft's X_cp with the grid's smallest fin area."""
    return ds[name].sel(mode="pitch", xcp_ft=p.xcp_ft, fin_area_ft2=float(ds.fin_area_ft2.min()))


def pitch_unstable_speed(ds: xr.Dataset, p: CraftParams) -> float:
    """The lowest speed (kt) at which the pitch mode's growth rate turns positive for the craft ``p`` (its
    X_cp and C_la) with the smallest fin area of the grid; NaN where it never does."""
    crossings = zero_crossings(ds.speed_kts, _craft_pitch(ds, p, "growth_rate_s").sel(cla=p.cla))
    return float(crossings[0]) if len(crossings) else float("nan")


def pitch_frequencies(ds: xr.Dataset, p: CraftParams) -> dict[str, float]:
    """The linear pitch ω_n (rad/s) the chapter's prose quotes, at the craft's X_cp with the smallest fin area:
    at the grid's first and last speeds (``first_kts``, ``last_kts`` say which), at 10 and 20 kts (beside
    Loads and Motions; NaN off the grid) and without planing (C_la = 0, constant over speed: its mean; NaN
    when the grid lacks it)."""
    wn = _craft_pitch(ds, p, "omega_n_rad_s")
    planing = wn.sel(cla=p.cla)
    speeds = ds.speed_kts.values

    def at(v):
        return float(planing.sel(speed_kts=v)) if v in speeds else float("nan")
    return {"first_kts": float(speeds[0]), "first": float(planing[0]), "last_kts": float(speeds[-1]),
            "last": float(planing[-1]), "at_10kts": at(10.0), "at_20kts": at(20.0),
            "no_planing": float(wn.sel(cla=0.0).mean()) if 0.0 in ds.cla.values else float("nan")}


def stability_boundaries(ds: xr.Dataset, cla: float) -> pd.DataFrame:
    """Per X_cp and fin area: the speeds where the pitch mode's growth rate changes sign, its largest
    growth rate and the doubling time there."""
    rows = []
    for x in ds.xcp_ft.values:
        for fin in ds.fin_area_ft2.values:
            g = ds.growth_rate_s.sel(mode="pitch", xcp_ft=x, fin_area_ft2=fin, cla=cla)
            top = float(g.max())
            rows.append({"X_cp [ft]": x, "fin area [ft²]": fin,
                         "pitch unstable above [kt]": ", ".join(f"{c:.2f}" for c in zero_crossings(ds.speed_kts, g)) or "—",
                         "largest growth rate [1/s]": top, "at [kt]": float(g.idxmax()),
                         "doubling time [s]": float(np.log(2) / top) if top > 0 else np.inf})
    return pd.DataFrame(rows)
