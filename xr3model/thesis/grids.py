"""The source's resolution in frequency: the thesis's 51-point sweeps, its constants, and the coordinates
(ω_e, ω_i, L/λ) its claims are stated in, related by (V-6) and (V-8)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.sea import waves

#: The thesis's craft and constants (listings: G=32.0, L=20.0, V=1.68*V): the arithmetic of its own numbers uses them.
THESIS_CRAFT = CraftParams()
G_THESIS, L_THESIS = THESIS_CRAFT.g_ft_s2, THESIS_CRAFT.length_ft
#: The time-domain listing's speed card ``PARAMETER ... V=33.`` (ft/s; the listing has no V=1.68*V line).
LISTING_SPEED_FT_S = 33.0
LISTING_SPEED_KTS = LISTING_SPEED_FT_S / FPS_PER_KNOT


@dataclass(frozen=True)
class ThesisSweep:
    """One of the thesis's 51-point exponential frequency sweeps, ω_k = lo (hi/lo)^(k/50), k = 0 … 50."""

    name: str
    lo: float
    hi: float
    variable: str               # the swept frequency: "omega_e" or "omega_i"
    source: str
    n_points: int = 51

    def points(self) -> np.ndarray:
        return self.lo * (self.hi / self.lo) ** (np.arange(self.n_points) / (self.n_points - 1))

    @property
    def half_step(self) -> float:
        """Half a grid step in ln ω."""
        return math.log(self.hi / self.lo) / (2 * (self.n_points - 1))


GRID_V = ThesisSweep("grid_v", 1.0, 25.0, "omega_e", "listing 2 PARAMETER WC=1.0, WMAX=25.0, DELW=ALOG(WMAX/WC) "
                     "(V-19): TIME from 0 to 1 in 50 steps")
GRID_VI = ThesisSweep("grid_vi", 0.1, 7.85, "omega_e", "ch. VI.C.2.a: 'plotted ... on a range of .1 to 7.85 "
                      "rad/sec'; the listing's sweep")
GRID_VI_FOLLOWING = ThesisSweep("grid_vi", 0.1, 7.85, "omega_i", "ch. VI.C.2.c and V.E.3: following seas sweep "
                                "the incident frequency, 0.1 to 7.85 rad/s (its top gives the -40 rad/s end)")
#: The ranges of the runs: ch. V's encounter frequencies (listing 2) and ch. VI's plotted spectra.
SPAN_V = (1.0, 25.0)
SPAN_VI = (0.1, 7.85)


def encounter(omega_i, speed_kts: float, heading_deg: float = 180.0):
    """(V-8) with the thesis's constants."""
    return waves.encounter_frequency(THESIS_CRAFT, omega_i, speed_kts, heading_deg)


def incident_ahead(omega_e, speed_kts: float):
    """The positive root of (V-8) in ahead seas (ch. V.D)."""
    return waves.incident_frequencies(THESIS_CRAFT, omega_e, speed_kts, 180.0)[..., 0]


def overrun_frequency(speed_kts: float, heading_deg: float) -> float:
    """The incident frequency G/(V cos β) past which the craft overruns following waves (V-8)."""
    return float(waves.following_extremes(THESIS_CRAFT, speed_kts, heading_deg)[2])


def l_over_lambda(omega_i):
    """L/λ = L ω_i² / (2π G) (V-6)."""
    return L_THESIS / wavelength(omega_i)


def wavelength(omega_i):
    """λ = 2π G / ω_i² (V-6)."""
    return waves.wavelength(THESIS_CRAFT, np.asarray(omega_i, dtype=float))


def l_over_lambda_range(speed_kts: float) -> tuple[float, float]:
    """The L/λ range of the thesis's ch. V run at ``speed_kts`` (ω_e from 1 to 25 rad/s, ahead, (V-8), (V-6))."""
    return tuple(float(l_over_lambda(incident_ahead(w, speed_kts))) for w in SPAN_V)


def omega_i_range(speed_kts: float) -> tuple[float, float]:
    """The incident-frequency range of the thesis's ch. V run at ``speed_kts`` (ω_e from 1 to 25 rad/s, (V-8))."""
    return tuple(incident_ahead(np.array(SPAN_V), speed_kts))


@dataclass(frozen=True)
class Axis:
    """The coordinate a claim is stated in, as a function of the grid the thesis swept.

    ``coord`` is "omega_e", "omega_i" or "l_over_lambda"; ``speed_kts`` and ``heading_deg`` carry (V-8).
    ``forward`` maps the grid's frequency to the claim's coordinate (monotonic on the branch used)."""

    grid: ThesisSweep
    coord: str
    speed_kts: float
    heading_deg: float = 180.0

    def forward(self, x):
        x = np.asarray(x, dtype=float)
        if self.grid.variable == "omega_e":           # ahead or cross: ω_i from ω_e
            wi = x if self.heading_deg == 90.0 else incident_ahead(x, self.speed_kts)
            return {"omega_e": x, "omega_i": wi, "l_over_lambda": l_over_lambda(wi)}[self.coord]
        we = encounter(x, self.speed_kts, self.heading_deg)
        return {"omega_e": we, "omega_i": x, "l_over_lambda": l_over_lambda(x)}[self.coord]

    def inverse(self, y) -> float:
        """The grid frequency whose image is y (bisection on the branch of the grid's range)."""
        from scipy.optimize import brentq
        lo, hi = self.grid.lo / 10, self.grid.hi * 10
        if self.grid.variable == "omega_i" and self.coord == "omega_e" and y < 0:
            lo = overrun_frequency(self.speed_kts, self.heading_deg)   # the overrunning branch, ω_e < 0

        def miss(x):
            return float(self.forward(x)) - y
        return brentq(miss, lo, hi) if miss(lo) * miss(hi) < 0 else float("nan")


def ahead_axis(speed_kts: float, coord: str = "omega_e") -> Axis:
    """Ch. V's ahead-sea sweep (:data:`GRID_V`) at ``speed_kts``, in the claim's coordinate."""
    return Axis(GRID_V, coord, speed_kts, 180.0)
