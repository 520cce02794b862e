"""The operating point (ch. II.E, IV.A–B): the TABLE OF OPERATING PARAMETERS, the ch. III influence
coefficients against a numerical Jacobian, and trim and modes over speed and weight.

Two speeds: the craft's ``speed_kts`` (20 kts, 33.6 ft/s with the listings' 1.68 ft/s per kt) for the
sweeps and the ``table_*`` rows, and the time-domain listing's own card ``V=33.`` (ft/s) for the
``listing_table_*`` rows — the run that printed the thesis's table."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.model import eigen
from xr3model.model.forces import STATE
from xr3model.model.linear import linearize, numerical_jacobian
from xr3model.model.trim import trim
from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.study.registry import finish
from xr3model.study.settings import (
    StudySettings,
    eigen_part,
    estimate,
    setting,
    span_count,
)
from xr3model.thesis import statements

#: The time-domain listing's speed card, PARAMETER ... V=33. (ft/s; that listing has no V=1.68*V line).
LISTING_SPEED_KTS = 33.0 / FPS_PER_KNOT
TABLE = ("pbbar_lbf_ft2", "omega_p_rad_s", "draft_in", "theta_deg", "residual_force_lbf", "residual_moment_ft_lbf")


@dataclass(frozen=True)
class Settings(StudySettings):
    speed_min_kts: float = setting(0.0, "kt", "speed sweep, first value", lo=0.0, hi=60.0)
    speed_max_kts: float = setting(40.0, "kt", "speed sweep, last value", lo=0.0, hi=60.0)
    speed_step_kts: float = setting(1.0, "kt", "speed sweep step", lo=0.0, hi=60.0, lo_open=True)
    sweep_weights_lbf: list = setting([5500.0, 6000.0, 6500.0, 7000.0, 7500.0], "lbf", "weights of the sweep",
                                      lo=0.0, hi=20000.0, lo_open=True)
    listing_speed_kts: float = setting(LISTING_SPEED_KTS, "kt", "speed of the listing_table rows (the time-domain "
                                       "listing's card V 33. ft/s, 19.64 kts)", lo=0.0, hi=60.0)

    def check(self):
        if self.speed_max_kts < self.speed_min_kts:
            raise ValueError(f"speed_max_kts={self.speed_max_kts!r} must be >= speed_min_kts={self.speed_min_kts!r}")

    def speeds(self) -> np.ndarray:
        return np.arange(self.speed_min_kts, self.speed_max_kts + self.speed_step_kts / 2, self.speed_step_kts)

    def cost(self):
        """The trim and modes over speed and weight (the craft's weight added), at ``EIGEN_POINT_S`` a point; the
        tables and Jacobians are in ``BASE_SECONDS``."""
        points = span_count(self.speed_min_kts, self.speed_max_kts, self.speed_step_kts) * (len(self.sweep_weights_lbf) + 1)
        return estimate(eigen_part(self, points, "speed_min_kts", "speed_max_kts", "speed_step_kts", "sweep_weights_lbf"))


def jacobians(p: CraftParams) -> xr.Dataset:
    """The minimal state matrix from the ch. III coefficients and by central differences of the
    non-linear model, their relative difference and their eigenvalues."""
    op = trim(p)
    a, n = linearize(op).a, numerical_jacobian(p, op.state)
    rel = (n - a) / np.where(a != 0, np.abs(a), 1.0)
    eig = np.array([np.sort_complex(np.linalg.eigvals(m)) for m in (a, n)])
    return xr.Dataset({"a_analytic": (("row", "col"), a), "a_numerical": (("row", "col"), n),
                       "a_relative_difference": (("row", "col"), rel),
                       "a_eigenvalue": (("matrix", "eig"), eig)},
                      coords={"row": list(STATE), "col": list(STATE), "matrix": ["analytic", "numerical"]})


def listing_table(p: CraftParams, speed_kts: float = LISTING_SPEED_KTS) -> xr.Dataset:
    """The table's rows at the listing's speed: our true root and the listing's own iteration."""
    t = operating_table(p.replace(speed_kts=float(speed_kts))).sel(source=["ours_root", "ours_thesis_iteration"])
    t = t.rename({k: f"listing_table_{k}" for k in TABLE}).rename(source="listing_source")
    return t.assign(listing_speed_ft_s=FPS_PER_KNOT * float(speed_kts))


def operating_table(p: CraftParams) -> xr.Dataset:
    """TABLE OF OPERATING PARAMETERS: the thesis's linear system and Loads and Motions columns, ours
    at the true root and ours by the thesis's own iteration (``trim(method="thesis")``)."""
    rows = {"thesis_linear": statements.TRIM_TABLE_LINEAR, "thesis_loads_and_motions": statements.TRIM_TABLE_LOADS_AND_MOTIONS}
    table = {src: {k: c.value for k, c in claims.items()} for src, claims in rows.items()}
    for src, method in (("ours_root", "root"), ("ours_thesis_iteration", "thesis")):
        v = eigen.operating_point(p, method)
        table[src] = dict(pbbar_lbf_ft2=v["pbbar_lbf_ft2"], omega_p_rad_s=v["omega_n_rad_s"][eigen.MODES.index("pitch")],
                          draft_in=v["draft_in"], theta_deg=v["theta_deg"],
                          residual_force_lbf=v["residual_force_lbf"], residual_moment_ft_lbf=v["residual_moment_ft_lbf"])
    sources = list(table)
    keys = ("pbbar_lbf_ft2", "omega_p_rad_s", "draft_in", "theta_deg", "residual_force_lbf", "residual_moment_ft_lbf")
    return xr.Dataset({k: ("source", [table[s].get(k, np.nan) for s in sources]) for k in keys},
                      coords={"source": sources})


def fig4_eigenvalues(p: CraftParams) -> xr.Dataset:
    """The eigenvalues of the thesis's 9-state matrix (Fig 4) at the operating point."""
    ev = np.sort_complex(np.linalg.eigvals(linearize(trim(p)).a_thesis))
    return xr.Dataset({"fig4_eigenvalue_real": ("fig4_eig", ev.real), "fig4_eigenvalue_imag": ("fig4_eig", ev.imag)})


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    table = operating_table(p).rename({k: f"table_{k}" for k in TABLE})
    weights = np.unique(np.append(np.asarray(s.sweep_weights_lbf, dtype=float), p.weight_lbf))
    grid = eigen.sweep(p, speed_kts=s.speeds(), weight_lbf=weights)
    return finish(xr.merge([table, listing_table(p, s.listing_speed_kts), fig4_eigenvalues(p), jacobians(p), grid]),
                  "trim_table", p, s)
