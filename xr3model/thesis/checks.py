"""Every checkable statement of the thesis, held against the study datasets.

A :class:`Check` ties a thesis :class:`~xr3model.thesis.statements.Claim` to the study whose dataset holds our value
and to the reduction that extracts it (a resonance, a null, a roll-off, a boolean about a curve's shape).
Its tolerance is not its own: it is the **tolerance class** of the claim's resolution (how the thesis got
the number), written once below with its derivation (:data:`TOLERANCE_CLASSES`).  :func:`table`
evaluates one study's checks (each chapter ends with it), :func:`evaluate` all of them.

Every check is also either **calibrated** — a reading of the source (:data:`READINGS`) was chosen because
it reproduces that thesis number — or **independent**; numbers the thesis derives from its own numbers are
**consistency** checks of the thesis, and Loads and Motions or Aerojet numbers are set **beside** ours.
:func:`sensitivity` re-runs the studies at each documented alternative reading and stores which claims
each one would make hold or break (``xr3model/data/claims_sensitivity.csv``, written by
``xr3 claims sensitivity``); the table's ``sensitivity`` column reads it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.thesis import statements
from xr3model.sea import waves
from xr3model.series import slope_per_octave as _slope
from xr3model.params import FPS_PER_KNOT, CraftParams

# ======================================================================================================
# The source's resolution: the thesis's frequency grids and constants
# ======================================================================================================
#: The thesis's craft and constants (listings: G=32.0, L=20.0, V=1.68*V): the arithmetic of its own numbers uses them.
THESIS_CRAFT = CraftParams()
G_THESIS, L_THESIS = THESIS_CRAFT.g_ft_s2, THESIS_CRAFT.length_ft
#: The time-domain listing's speed card ``PARAMETER ... V=33.`` (ft/s; the listing has no V=1.68*V line).
LISTING_SPEED_FT_S = 33.0
LISTING_SPEED_KTS = LISTING_SPEED_FT_S / FPS_PER_KNOT
#: The dB margin the thesis itself counts as agreement ("agrees fairly well, within 3 dB", ch. V.E.1.a):
#: a curve is *flat* over a band when it varies by at most this much, a change is *slight* when no larger,
#: a null or node is *sharp*, *distinct*, *pronounced* or *significant* when it is deeper than this.
DB_MARGIN = 3.0
#: "approximately", "about", "near", "in the vicinity of", "roughly", "nearly": ±10 %.  A number quoted as
#: approximate is good to its first significant figure; at mid-range (a leading 5) half a unit is 10 %.
APPROX = 0.10
#: "significantly greater / less": by more than the approximate margin (10 %).
SIGNIFICANT = APPROX
#: "lightly damped": a stable mode (ζ > 0) with ζ < 0.1 (the amplitude falls by less than half per cycle).
LIGHT_DAMPING = 0.1
#: Where a feature is looked for: within a quarter octave of the thesis's number (wider than every
#: tolerance band; nearer features of the same kind cannot be confused with it).
SEARCH = 2 ** 0.25
#: The window of a null's or node's depth: the highest (lowest) point within half an octave on each side.
PROMINENCE_WINDOW = 2 ** 0.5


@dataclass(frozen=True)
class FrequencyGrid:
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


GRID_V = FrequencyGrid("grid_v", 1.0, 25.0, "omega_e", "listing 2 PARAMETER WC=1.0, WMAX=25.0, DELW=ALOG(WMAX/WC) "
                       "(V-19): TIME from 0 to 1 in 50 steps")
GRID_VI = FrequencyGrid("grid_vi", 0.1, 7.85, "omega_e", "ch. VI.C.2.a: 'plotted ... on a range of .1 to 7.85 "
                        "rad/sec'; the listing's sweep")
GRID_VI_FOLLOWING = FrequencyGrid("grid_vi", 0.1, 7.85, "omega_i", "ch. VI.C.2.c and V.E.3: following seas sweep "
                                  "the incident frequency, 0.1 to 7.85 rad/s (its top gives the -40 rad/s end)")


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


@dataclass(frozen=True)
class Axis:
    """The coordinate a claim is stated in, as a function of the grid the thesis swept.

    ``coord`` is "omega_e", "omega_i" or "l_over_lambda"; ``speed_kts`` and ``heading_deg`` carry (V-8).
    ``forward`` maps the grid's frequency to the claim's coordinate (monotonic on the branch used)."""

    grid: FrequencyGrid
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
        f = lambda x: float(self.forward(x)) - y
        return brentq(f, lo, hi) if f(lo) * f(hi) < 0 else float("nan")


# ======================================================================================================
# Tolerance classes (written once; see the claims page for their derivation)
# ======================================================================================================
@dataclass(frozen=True)
class Band:
    """The interval of values that reproduce a thesis number, and the class that set it."""

    lo: float
    hi: float
    cls: str

    def holds(self, x: float) -> bool:
        return bool(self.lo <= x <= self.hi)

    def describe(self) -> str:
        return f"[{self.lo:.5g}, {self.hi:.5g}] ({self.cls})"


def digit_unit(printed: str) -> float:
    """The unit of the last printed digit: "8.497" → 0.001, "14" → 1, "-.5" → 0.1; 0 for a fraction
    ("1/4" is exact as a label) or a qualitative claim."""
    text = printed.replace("−", "-").strip().lstrip("-+")
    if not text or "/" in text:
        return 0.0
    if "e" in text.lower():
        return 0.0
    return 10.0 ** -len(text.split(".")[1]) if "." in text else 1.0


def digits_interval(value: float, printed: str) -> tuple[float, float]:
    """The values a printed number can stand for: rounded (± half a unit of its last digit) or truncated
    (up to one unit beyond it, away from zero), since the thesis's printout truncates (its grid frequency
    25^(19/50) = 3.3979 prints as 3.39) and its prose rounds (2.987 as 3.0)."""
    u = digit_unit(printed)
    mag = abs(value)
    lo, hi = max(mag - u / 2, 0.0), mag + u
    return (lo, hi) if value >= 0 else (-hi, -lo)


def _hull(*bands: tuple[float, float]) -> tuple[float, float]:
    return min(b[0] for b in bands), max(b[1] for b in bands)


def band_digits(claim: statements.Claim, **_) -> Band:
    return Band(*digits_interval(claim.value, claim.printed), "digits")


def band_grid(claim: statements.Claim, axis: Axis | None = None, **_) -> Band:
    """A feature located on one of the thesis's 51-point sweeps: the true feature lies within half a grid
    step (in ln ω of the swept frequency) of the grid point the thesis printed.  The grid points whose
    image in the claim's coordinate is consistent with the printed digits are the candidates; with none
    (the number was read between grid points, e.g. 20.0 on the 19.36 … 20.62 interval), the digits'
    interval itself is widened by half a step at each end."""
    if axis is None:
        raise ValueError(f"a grid claim needs an axis ({claim.source})")
    d_lo, d_hi = digits_interval(claim.value, claim.printed)
    h = axis.grid.half_step
    images = axis.forward(axis.grid.points())
    inside = np.nonzero((images >= d_lo) & (images <= d_hi))[0] if claim.printed and digit_unit(claim.printed) else []
    if len(inside):
        g_lo, g_hi = axis.grid.points()[inside].min(), axis.grid.points()[inside].max()
    else:
        g = sorted([axis.inverse(d_lo), axis.inverse(d_hi)])
        g_lo, g_hi = g
    ends = axis.forward(np.array([g_lo * math.exp(-h), g_hi * math.exp(h)]))
    return Band(float(ends.min()), float(ends.max()), f"{axis.grid.name}, ±½ step = ±{100 * (math.exp(h) - 1):.2f} % "
                f"in {axis.grid.variable}")


def band_approximately(claim: statements.Claim, scale: float | None = None, **_) -> Band:
    s = abs(claim.value) if scale is None else scale
    return Band(claim.value - APPROX * s, claim.value + APPROX * s,
                f"approximately, ±{100 * APPROX:g} %" + (f" of |{scale:g}|" if scale is not None else ""))


def band_order(claim: statements.Claim, **_) -> Band:
    return Band(claim.value / math.sqrt(10), claim.value * math.sqrt(10), "order of magnitude, ×/÷ √10")


def band_parts(claim: statements.Claim, **_) -> Band:
    return Band(claim.value, 10 * claim.value * (1 - 1e-12), f"parts per {1 / claim.value:g}: 1 to 9.99")


#: The time-domain run: FINTIM 3.0 s, printed every OUTDEL 0.05 s (listing 1).
RECORD_S, OUTDEL_S = 3.0, 0.05


def band_record(claim: statements.Claim, **_) -> Band:
    period = 2 * math.pi / abs(claim.value)
    span = period * max(1, math.floor(RECORD_S / period))          # the whole periods the record holds
    rel = OUTDEL_S / span
    lo, hi = _hull(digits_interval(claim.value, claim.printed), (claim.value * (1 - rel), claim.value * (1 + rel)))
    return Band(lo, hi, f"3 s record printed every 0.05 s, {span:.2f} s of whole periods: ±{100 * rel:.2f} %")


#: Booth's Loads and Motions frequencies: 1, 2, 3, 4, 5, 6, 8, 10 rad/s (ch. V.E.1.a), 1 rad/s apart.
LM_INTERVAL = 1.0


def band_lm_grid(claim: statements.Claim, **_) -> Band:
    return Band(claim.value - LM_INTERVAL / 2, claim.value + LM_INTERVAL / 2, "Booth's 1 rad/s grid, ±0.5")


@dataclass(frozen=True)
class ToleranceClass:
    name: str
    band: Callable[..., Band] | None
    derivation: str


TOLERANCE_CLASSES = {c.name: c for c in (
    ToleranceClass("grid_v", band_grid,
                   "Ch. V's responses were computed at 51 encounter frequencies ω_k = 25^(k/50), k = 0 … 50 (listing 2: "
                   "WC = 1.0, WMAX = 25.0, DELW = ALOG(WMAX/WC), ω_e = WC·exp(DELW·TIME), TIME from 0 to 1 in 50 "
                   "steps; the text's '50 discrete frequencies' counts the steps). Its quoted frequencies are grid "
                   "points printed truncated: 3.39 = 25^(19/50) = 3.3979, 4.68 = 25^(24/50) = 4.6884, 5.0 = 25^(25/50), "
                   "6.46 = 25^(29/50) = 6.4685, 8.36 = 25^(33/50) = 8.3685, 11.54 = 25^(38/50) = 11.546, 14 = "
                   "25^(41/50) = 14.005. A feature of the continuous response lies within half a step of the grid "
                   "point that shows it: ±ln(25)/100 = ±0.0322 in ln ω_e (+3.27 %, −3.17 %). A claim in ω_i or L/λ carries the same "
                   "half step through (V-8) and (V-6) at its speed. The grid points consistent with the printed "
                   "digits are the candidates; a number no grid point prints (20.0) was read between two of "
                   "them, and its digits' interval is widened by half a step."),
    ToleranceClass("grid_vi", band_grid,
                   "Ch. VI's linear spectra at 15 kts use the same 51-point sweep from 0.1 to 7.85 rad/s (ch. "
                   "VI.C.2.a), in ω_e for ahead and cross seas and in ω_i for following seas (the top, 7.85, "
                   "gives the quoted −40 rad/s end). The quoted 4.26 = 0.1·78.5^(43/50) = 4.2617, 3.9 = "
                   "0.1·78.5^(42/50) = 3.905 and −4.11 = (V-8) at ω_i = 0.1·78.5^(39/50) = 3.006 are grid points. "
                   "Half a step: ±ln(78.5)/100 = ±0.0436 in ln ω (+4.46 %, −4.27 %)."),
    ToleranceClass("digits", band_digits,
                   "A table value or a number of the text stands for every value that prints as it: rounded (± half "
                   "a unit of its last digit) or truncated (up to one unit beyond it), since the thesis's printout "
                   "truncates and its prose rounds. 8.497 in: [8.4965, 8.498); 1.21°: [1.205, 1.22)."),
    ToleranceClass("approximately", band_approximately,
                   "Only where the text says 'approximately', 'about', 'near', 'in the vicinity of', 'roughly' or "
                   "'nearly': ±10 %, the half unit of a number good to its first significant figure at mid-range "
                   "(5 ± 0.5). For a complex pair 'a ± bj' the 10 % is of |a + bj| for both parts, so 'near 0 ± "
                   "4j' allows |Re| ≤ 0.4."),
    ToleranceClass("order", band_order,
                   "'On the order of X': within a factor √10 of X (X rounds to it in log10)."),
    ToleranceClass("parts", band_parts,
                   "'Parts per thousand' (per hundred): a one-digit count of thousandths (hundredths), 1 to 9.99; "
                   "ten or more would be parts per hundred (per ten). The error is its largest magnitude over the "
                   "run, as the thesis's error plots show it."),
    ToleranceClass("record", band_record,
                   "A frequency measured on the 3.0 s step run printed every 0.05 s (listing 1 FINTIM, OUTDEL): each "
                   "crossing time is good to half a sample, so a frequency from crossings spanning the whole periods "
                   "the record holds, k·T with k = floor(3.0/T), is good to 0.05/(k·T): ±2.01 % at 5.04 rad/s "
                   "(2 periods, 2.49 s), never better than 0.05/3.0 = ±1.67 % (or its printed digits, if coarser)."),
    ToleranceClass("lm_grid", band_lm_grid,
                   "A Loads and Motions frequency read off Booth's runs at 1, 2, 3, 4, 5, 6, 8 and 10 rad/s (ch. "
                   "V.E.1.a: 'the frequency interval ... 1 rad/sec'): ± half the interval, 0.5 rad/s."),
    ToleranceClass("words", None,
                   "A qualitative statement becomes a boolean with the criteria above: a null (node) is a local "
                   "minimum (maximum) of the response in dB; it is sharp, distinct, pronounced or significant when "
                   "deeper than 3 dB against the highest (lowest) point within half an octave on either side; "
                   "'flat' is a variation of at most 3 dB; 'slightly' at most 3 dB; 'lightly damped' is "
                   "0 < ζ < 0.1; 'significantly' more than 10 %. Shape statements are judged on our response "
                   "sampled at the thesis's own grid points (what the thesis could see); locations on the "
                   "continuous response with the grid's half step."),
)}


# ======================================================================================================
# Calibration: the readings of the source and the thesis numbers each was chosen on
# ======================================================================================================
@dataclass(frozen=True)
class Reading:
    """A reading of an unclear or conflicting source (book page *Reading the source*).

    ``calibrated_on``: the claims whose thesis numbers were used to choose it (they are *calibrated*, not
    independent confirmation); ``alternatives``: the other documented readings, as study parameters
    (``{label: {parameter: value}}``), which :func:`sensitivity` re-runs."""

    name: str
    chosen: str
    evidence: str
    calibrated_on: tuple[str, ...] = ()
    alternatives: dict = field(default_factory=dict)
    parameter: str | None = None            # the CraftParams field that holds it (None: a formula in the code)


_PITCH_FREQUENCY_CLAIMS = ("trim.omega_p_rad_s", "ahead.heave_peak_10kts", "ahead.heave_peak_30kts",
                           "ahead.heave_peak_30kts_alt", "ahead.pitch_peak_10kts", "ahead.pitch_flattening_20kts",
                           "ahead.pitch_resonance_20kts", "ahead.pitch_peak_30kts", "step.pitch_rate_frequency",
                           "modes.pitch_imag",
                           *(f"nulls.l_over_lambda_pitch_node_{v}kts" for v in (10, 20, 30)),
                           *(f"nulls.pitch_node_omega_i_{v}kts" for v in (10, 20, 30)))
READINGS = (
    Reading("leakage area A_l", "0.390 ft² (the table)", "(IV-2) gives P̄b 24.851 with .390, 25.73 with the "
            "listings' .350, 23.84 with the parameter list's .438 (table 24.85)", ("trim.pbbar_lbf_ft2",),
            {"A_l = .350 (listings 1-2)": {"al_ft2": 0.350}, "A_l = .438 (parameter list)": {"al_ft2": 0.438}}, parameter="al_ft2"),
    Reading("pitch inertia I_yy", "9620 slug ft² (parameter list)", "the linear pitch frequency at 10, 20 and 30 kts: "
            "3.45/4.87/6.58 rad/s with 9620, 4.51/6.36/8.59 with the listings' 5620; the thesis quotes "
            "3.39/5.02 (4.68, 5.0 in Fig 19)/6.46. Every claim measuring the linear pitch frequency at those "
            "speeds is calibrated by it", _PITCH_FREQUENCY_CLAIMS,
            {"I_yy = 5620 (listings 1-2)": {"iyy_slug_ft2": 5620.0}, "I_yy = 5020 (listing 3)": {"iyy_slug_ft2": 5020.0}}, parameter="iyy_slug_ft2"),
    Reading("C.G. position X_cg", "-0.125 ft (listings 1-2)", "at the true root (33.6 ft/s) draft 8.485 in, θ 1.186° with "
            "-.125; 8.364 in, 1.253° with the text's -.175 (table 8.497, 1.21)", ("trim.draft_in", "trim.theta_deg"),
            {"X_cg = -0.175 (ch. IV.B)": {"xcg_ft": -0.175}}, parameter="xcg_ft"),
    Reading("seal contact length", "2.0 × seal draft (listings XSEAL1=2.0*(...))", "at the true root (33.6 ft/s) draft "
            "8.485 in with 2.0, 8.895 in with the text's 1.65 (table 8.497)", ("trim.draft_in",), {"X_seal = 1.65 L_d (text, II-20)": {"seal_contact_factor": 1.65}}, parameter="seal_contact_factor"),
    Reading("planing force (II-30)", "the listings' -(C_la/2) ρ V² (W_s1+W_s2) L θ", "the text's (II-30, 31) is half "
            "of it; with it (true root, 33.6 ft/s) draft 9.60 in, θ 1.88° (table 8.497 in, 1.21°)", ("trim.draft_in", "trim.theta_deg"),
            {"planing force as (II-30, 31), i.e. C_la/2": {"cla": 0.75}}),
    Reading("planing moment arm (II-40)", "5.0 ft = L/4 (listings PPLAN=5.0*HPLAN)", "at the true root (33.6 ft/s) θ 1.186° "
            "with 5.0, 1.202° with the text's L/4 + X_cg = 4.875 (table 1.21); draft 8.485 against 8.454 in", ("trim.theta_deg", "trim.draft_in"),
            {"arm L/4 + X_cg = 4.875 (text, II-40)": {"planing_arm_ft": 4.875}}, parameter="planing_arm_ft"),
    Reading("cross-sea wave number", "k along the hull, as the listing (hull_wavenumber='thesis')", "the thesis's "
            "cross-sea pitch null at 3.5 rad/s exists only with k along the hull",
            ("spectra.cross_pitch_null", "spectra.cross_pitch_rate_null")),
    Reading("sidewall width W_s", "0.9375 ft", "parameter list and listings 1, 3 against one OCR digit in listing 2 (.9275)",
            (), {"W_s = .9275 (listing 2)": {"ws_ft": 0.9275}}, parameter="ws_ft"),
    Reading("trim iteration", "gain 1.85, 250 passes (listings)", "the listings' cards; the text says 1.9 and 200",
            ()),
    Reading("speed of the time-domain listing", "V = 33 ft/s (listing 1 card PARAMETER ... V=33., no V=1.68*V line)",
            "the card; the text's '20 kts' is 19.64 kts to its printed digits. The listing's iteration at 33 ft/s "
            "gives the table's draft and θ to four digits (8.4973 in, 1.2119°); at 20 × 1.68 = 33.6 ft/s it gives "
            "8.4463 in, 1.1803°", (), {"V = 20 × 1.68 = 33.6 ft/s for the listing's runs": {"trim_table": {"listing_speed_kts": 20.0},
                                                                   "time_validation": {"listing_speed_kts": 20.0}},
         "the true root instead of the listing's iteration": {"claims": {"listing_source": "ours_root"},
                                                               "time_validation": {"listing_trim_method": "root"}}}),
    Reading("decibels (V-3)", "10 log10 |H|", "printed in (V-3); the roll-offs of 12 dB per octave follow (in 20 log10 "
            "they would be 26)", (), {"20 log10 |H|": {"claims": {"db_factor": 20.0}}}),
    Reading("earlier model's sidewall (ch. II.C)", "the deadrise sections of ch. II.C", "the text names Gerba and Thaler's "
            "constant sidewall area as the earlier model (A_s = W_s L = 18.75 ft²)", (),
            {"constant sidewall W_s (Gerba and Thaler)": {"ws0_ft": 0.9375}}),
)


def calibrated_by() -> dict[str, list[str]]:
    """Claim key → the readings chosen on it."""
    out: dict[str, list[str]] = {}
    for r in READINGS:
        for key in r.calibrated_on:
            out.setdefault(key, []).append(r.name)
    return out


# ======================================================================================================
# Reductions of the response datasets
# ======================================================================================================
#: Readings that live in the checks, not in a study: the decibel convention of (V-3) and which trim of
#: the listing's run holds the table (its own iteration, or the true root).  :func:`sensitivity` changes them.
OPTIONS = {"db_factor": 10.0, "listing_source": "ours_thesis_iteration"}
_DEFAULT_OPTIONS = dict(OPTIONS)


def to_db(x) -> np.ndarray:
    return OPTIONS["db_factor"] * np.log10(np.abs(np.asarray(x)))


def curve(ds: xr.Dataset, var: str, lo: float, hi: float, coord: str = "omega_e", branch: int | None = None, **sel):
    """(x, dB) of ``var`` against ``coord`` at ``sel`` for lo ≤ x ≤ hi, sorted by |x|; ``branch`` picks an
    encounter branch of a following-sea sweep (2: the craft overruns, ω_e < 0)."""
    s = ds.sel(**sel)
    x, y = np.ravel(s[coord].values), np.ravel(to_db(s[var].values))
    keep = (x >= lo) & (x <= hi) & np.isfinite(y)
    if branch is not None:
        keep &= np.ravel(s.encounter_branch.values) == branch
    order = np.argsort(np.abs(x[keep]))
    return x[keep][order], y[keep][order]


def peak(ds, var, lo, hi, **sel) -> float:
    """Frequency of the highest point of ``var`` (dB) in [lo, hi], refined by a parabola in ln ω (for a
    band of negative ω_e, by |ω_e|)."""
    from xr3model.series import peak_frequency
    x, y = curve(ds, var, lo, hi, **sel)
    sign = -1.0 if hi < 0 else 1.0
    return sign * peak_frequency(np.abs(x), y)


@dataclass(frozen=True)
class Extremum:
    x: float
    y: float
    prominence: float


def extrema(x, y, kind: str) -> list[Extremum]:
    """Interior local minima (``"min"``) or maxima (``"max"``) of y(x) (x sorted by |x|), each refined by
    a parabola in ln|x| through its three samples, with its depth against the highest (lowest) point
    within half an octave on either side (the smaller of the two)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if len(x) < 3:
        return []
    s = 1.0 if kind == "max" else -1.0
    sign = -1.0 if np.all(x < 0) else 1.0
    ax = np.abs(x)
    out = []
    for i in np.nonzero((s * y[1:-1] > s * y[:-2]) & (s * y[1:-1] >= s * y[2:]))[0] + 1:
        lx = np.log(ax[i - 1:i + 2])
        a, b, c = np.polyfit(lx, y[i - 1:i + 2], 2)
        xv = float(np.exp(-b / (2 * a))) if a != 0 else float(ax[i])
        yv = float(c - b * b / (4 * a)) if a != 0 else float(y[i])
        left = (ax >= ax[i] / PROMINENCE_WINDOW) & (ax <= ax[i])
        right = (ax >= ax[i]) & (ax <= ax[i] * PROMINENCE_WINDOW)
        if kind == "min":
            prom = min(y[left].max(), y[right].max()) - yv
        else:
            prom = yv - max(y[left].min(), y[right].min())
        out.append(Extremum(sign * xv, yv, float(prom)))
    return out


def feature(ds, var, target: float, kind: str, coord: str = "omega_e", span=None, branch=None, **sel) -> Extremum | None:
    """The deepest null (``kind="min"``) or highest peak (``"max"``) of ``var`` within a quarter octave of
    ``target`` in ``coord``, on the run's range ``span`` (lo, hi); None if there is none."""
    lo, hi = sorted([target / SEARCH, target * SEARCH])
    x, y = curve(ds, var, *(span if span is not None else (-1e9, 1e9)), coord, branch, **sel)
    found = [e for e in extrema(x, y, kind) if lo <= e.x <= hi]
    if not found:
        return None
    return max(found, key=lambda e: e.prominence) if kind == "min" else max(found, key=lambda e: e.y)


def on_grid(ds, var, axis: Axis, span=None, branch=None, **sel):
    """Our response sampled at the thesis's own grid points (dB interpolated in ln|x|), as (x, dB) in the
    claim's coordinate, restricted to ``span``."""
    x, y = curve(ds, var, -1e9, 1e9, axis.coord, branch, **sel)
    g = axis.forward(axis.grid.points())
    if branch == 2:
        g = g[axis.grid.points() > overrun_frequency(axis.speed_kts, axis.heading_deg)]
    if span is not None:
        g = g[(g >= span[0]) & (g <= span[1])]
    g = g[(np.abs(g) >= np.abs(x).min()) & (np.abs(g) <= np.abs(x).max())]
    order = np.argsort(np.abs(g))
    g = g[order]
    return g, np.interp(np.log(np.abs(g)), np.log(np.abs(x)), y)


def width_3db(ds, var, peak: float, coord="omega_e", **sel) -> float:
    """Relative width of a resonance at 3 dB below its peak, (ω_hi − ω_lo)/ω_peak."""
    x, y = curve(ds, var, -1e9, 1e9, coord, **sel)
    i = int(np.argmin(np.abs(np.abs(x) - abs(peak))))
    top = y[i - 1:i + 2].max()
    lo = i
    while lo > 0 and y[lo] > top - DB_MARGIN:
        lo -= 1
    hi = i
    while hi < len(y) - 1 and y[hi] > top - DB_MARGIN:
        hi += 1
    return float((abs(x[hi]) - abs(x[lo])) / abs(peak))


def slope_per_octave(x, y, lo, hi) -> float:
    """dB per octave of |x| over lo ≤ |x| ≤ hi (``analysis.slope_per_octave``; negative ω_e by magnitude)."""
    return _slope(np.abs(x), y, lo, hi)


def significant_extrema(x, y, exclude: float | None = None) -> list[tuple[str, Extremum]]:
    """The nulls and nodes of a sampled curve deeper than the dB margin (a resonance at ``exclude`` apart)."""
    out = []
    for kind in ("min", "max"):
        for e in extrema(x, y, kind):
            if e.prominence > DB_MARGIN and not (kind == "max" and exclude is not None
                                                 and abs(math.log(abs(e.x) / abs(exclude))) < math.log(SEARCH)):
                out.append(("null" if kind == "min" else "node", e))
    return out


# ======================================================================================================
# Checks
# ======================================================================================================
@dataclass(frozen=True)
class Result:
    """What a check found: our value, whether the statement holds when the check decides it itself (a
    boolean or an inequality; None: by the tolerance band), and what it saw."""

    value: float
    holds: bool | None = None
    detail: str = ""


def _result(out) -> Result:
    if isinstance(out, Result):
        return out
    if isinstance(out, (bool, np.bool_)):
        return Result(float(out), bool(out))
    return Result(float(out) if out is not None else float("nan"))


@dataclass(frozen=True)
class Check:
    key: str
    claim: statements.Claim
    study: str
    ours: Callable[[xr.Dataset], Any] | None     # None: it needs data the thesis only plots
    axis: Axis | None = None                      # a grid class: the grid, speed and coordinate
    scale: float | None = None                    # approximately: of the magnitude of a complex pair
    require: Callable[[xr.Dataset], tuple[bool, str]] | None = None   # a sign or character also stated
    note: str = ""
    feature: str = ""                             # checks of one computed feature (two thesis numbers)
    criterion: str = ""                           # the test, where the check decides it itself (an inequality)

    def band(self) -> Band | None:
        cls = TOLERANCE_CLASSES[self.claim.resolution]
        return None if cls.band is None else cls.band(self.claim, axis=self.axis, scale=self.scale)

    @property
    def kind(self) -> str:
        if self.claim.kind == "other model":
            return "other model"
        if self.claim.kind == "arithmetic":
            return "consistency"
        return "calibrated" if self.key in calibrated_by() else "independent"


_cache: dict = {}


def _derived(ds: xr.Dataset, var: str, compute: Callable[[xr.Dataset], xr.Dataset]):
    """``ds[var]``; for a dataset written before its chapter stored ``var`` (a golden dataset), the same
    variables from the chapter function that stores them, on the dataset's own parameters."""
    if var in ds:
        return ds[var]
    key = (id(ds), compute.__qualname__)
    if key not in _cache or _cache[key][0] is not ds:   # the entry holds ds, so its id is not reused meanwhile
        if len(_cache) > 32:
            _cache.clear()
        _cache[key] = (ds, compute(ds))
    return _cache[key][1][var]


def _listing_trim(ds):
    from xr3model.study.chapters.trim_table import listing_table
    from xr3model.study.io import craft_params
    return listing_table(craft_params(ds))


def _listing_step(ds):
    from xr3model.study.chapters.time_validation import Settings, listing_run
    from xr3model.study.io import craft_params
    s = Settings(**{k: ds.attrs[f"study_{k}"] for k in ("wstep_lbf", "t_end_s", "dt_s") if f"study_{k}" in ds.attrs})
    return listing_run(craft_params(ds), s)


def _fig4(ds):
    from xr3model.study.chapters.trim_table import fig4_eigenvalues
    from xr3model.study.io import craft_params
    return fig4_eigenvalues(craft_params(ds))


AHEAD = dict(heading_deg=180.0)
SPAN_V = (1.0, 25.0)
NO_LM = "needs Booth's Loads and Motions frequency-response data, which the thesis only plots"
NO_LM_SERIES = "the listing prints no Loads and Motions P̄b or C.G.-acceleration series (only LDI, TH1)"


def _speeds(ds) -> list[float]:
    return [float(v) for v in np.atleast_1d(ds.speed_kts.values)] if "speed_kts" in ds.coords else []


def _axis(grid: FrequencyGrid, coord: str, speed: float, heading: float = 180.0) -> Axis:
    return Axis(grid, coord, speed, heading)


# --- ch. IV: the trim and the modes -----------------------------------------------------------------
def _mode(ds, part, mode, speed=20.0):
    return float(ds[f"mode_eigenvalue_{part}"].sel(mode=mode, speed_kts=speed, weight_lbf=float(ds.attrs.get(
        "param_weight_lbf", 6500.0))))


def _zeta(ds, mode="pitch", speed=20.0):
    return float(ds.zeta.sel(mode=mode, speed_kts=speed, weight_lbf=float(ds.attrs.get("param_weight_lbf", 6500.0))))


def _four_at_origin(ds):
    ev = _derived(ds, "fig4_eigenvalue_real", _fig4).values + 1j * _derived(ds, "fig4_eigenvalue_imag", _fig4).values
    zero = np.abs(ev) < 1e-8 * np.abs(ev).max()
    return Result(float(zero.sum()), bool(zero.sum() == 4), f"{int(zero.sum())} of {len(ev)} at the origin")


def _structure(ds):
    ev = _derived(ds, "fig4_eigenvalue_real", _fig4).values + 1j * _derived(ds, "fig4_eigenvalue_imag", _fig4).values
    ev = ev[np.abs(ev) >= 1e-8 * np.abs(ev).max()]
    pairs, real = int(np.sum(ev.imag > 1e-9)), int(np.sum(np.abs(ev.imag) <= 1e-9))
    return Result(float(pairs), pairs == 2 and real == 1, f"{pairs} complex pairs and {real} real root besides the origin")


def _listing(var):
    return lambda ds: float(_derived(ds, f"listing_table_{var}", _listing_trim).sel(listing_source=OPTIONS["listing_source"]))


def _reverse_flow(ds):
    """The larger root of (IV-2) with the table's A_l = .390: above Q_I0, i.e. inflow N (Q_I0 − P̄b) < 0."""
    qi0, cn, al, n, rho = 35.0, 0.9, 0.390, 5.0, 0.002378
    b = -2 * (qi0 + (cn * al / n) ** 2 / rho)
    big = (-b + math.sqrt(b * b - 4 * qi0**2)) / 2
    return Result(big, big > qi0, f"larger root {big:.4g} lbf/ft² > Q_I0 = 35: the fans would run backwards")


# --- ch. IV.C: the step run at the listing's conditions ---------------------------------------------------
def _lv(ds, var, model="linear"):
    v = _derived(ds, f"listing_{var}", _listing_step)
    return v.sel(model=model) if "model" in v.dims else v


def _max_abs(ds, var, model="linear"):
    return float(np.nanmax(np.abs(_lv(ds, var, model).values)))


def detrended(t, y):
    """(t, y − its least-squares straight line), the NaNs dropped: the oscillation about a slow drift."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    return t, y - np.polyval(np.polyfit(t, y, 1), t)


def _crossings(t, y):
    s = np.sign(y)
    i = np.nonzero(s[:-1] * s[1:] < 0)[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i]), s[i + 1] > 0, i


def period_frequency(t, y) -> float:
    """2π over the mean full period between successive zero crossings in the same direction of the
    series about its straight-line drift (:func:`detrended`); NaN with fewer than two such crossings."""
    t, y = detrended(t, y)
    tc, up, _ = _crossings(t, y)
    periods = np.concatenate([np.diff(tc[up]), np.diff(tc[~up])])
    return float(2 * np.pi / periods.mean()) if len(periods) else float("nan")


def half_cycles(t, y) -> np.ndarray:
    """The signed peak of each complete half cycle of the series about its drift (the largest |y| between
    two successive zero crossings of :func:`detrended`)."""
    t, y = detrended(t, y)
    _, _, i = _crossings(t, y)
    peaks = []
    for a, b in zip(i[:-1], i[1:]):
        seg = y[a + 1:b + 1]
        peaks.append(seg[np.argmax(np.abs(seg))])
    return np.array(peaks)


def decay(t, y) -> float:
    """The last over the first swing between successive half-cycle peaks (an offset cancels in a swing):
    below 1 a decaying oscillation, above 1 a growing one."""
    swings = np.abs(np.diff(half_cycles(t, y)))
    return float(swings[-1] / swings[0]) if len(swings) >= 2 else float("nan")


def _step_frequency(model):
    def f(ds):
        t = _derived(ds, "listing_omega_deg_s", _listing_step).time_s.values
        y = _lv(ds, "omega_deg_s", model).values if model != "lm" else _lv(ds, "lm_omega_deg_s").values
        return period_frequency(t, y)
    return f


def _less_damped(ds):
    t = _lv(ds, "omega_deg_s").time_s.values
    lin, lm = decay(t, _lv(ds, "omega_deg_s").values), decay(t, _lv(ds, "lm_omega_deg_s").values)
    return Result(lin / lm, lin > (1 + SIGNIFICANT) * lm, f"pitch rate, last over first swing between half cycles: "
                  f"linear {lin:.3g}, Loads and Motions {lm:.3g}")


def _pitch_greater(ds):
    t = _lv(ds, "theta_deg").time_s.values
    a = np.abs(np.diff(half_cycles(t, _lv(ds, "theta_deg").values))).max() / 2
    b = np.abs(np.diff(half_cycles(t, _lv(ds, "lm_theta_deg").values))).max() / 2
    return Result(a / b, a > (1 + SIGNIFICANT) * b, f"largest pitch oscillation (half a swing) about the drift: "
                  f"linear {a:.4f}°, Loads and Motions {b:.4f}°")


def _initial_down(ds):
    out = []
    for name, y in (("linear", _lv(ds, "theta_deg").values), ("Loads and Motions", _lv(ds, "lm_theta_deg").values)):
        d = y[np.isfinite(y)] - y[0]
        first = d[np.nonzero(np.abs(d) > 1e-9)[0][0]] if np.any(np.abs(d) > 1e-9) else 0.0
        out.append((name, first < 0))
    return Result(float(all(o for _, o in out)), all(o for _, o in out),
                  ", ".join(f"{n}: first move {'down' if o else 'up'}" for n, o in out))


def _decays_lower(ds):
    out = []
    for name, y in (("linear", _lv(ds, "theta_deg").values), ("Loads and Motions", _lv(ds, "lm_theta_deg").values)):
        y = y[np.isfinite(y)]
        out.append((name, y[-1] < y[0], y[-1] - y[0]))
    return Result(float(all(o for _, o, _ in out)), all(o for _, o, _ in out),
                  ", ".join(f"{n}: {d:+.4f}° at the end" for n, _, d in out))


def _draft_linear(ds):
    e = float(np.nanmax(np.abs(_lv(ds, "err_nl_draft_pct").values))) / 100
    return Result(e, e < 1e-2, f"linear against our non-linear model: largest draft error {1000 * e:.3g} parts per thousand")


def _draft_lower(ds):
    lin, lm = _lv(ds, "draft_in").values, _lv(ds, "lm_draft_in").values
    ok = np.isfinite(lm)
    d_lin, d_lm = lin[ok][-1] - lin[0], lm[ok][-1] - lm[0]
    return Result(d_lin - d_lm, d_lin < d_lm, f"change over the run: linear {d_lin:+.4f} in, Loads and Motions {d_lm:+.4f} in")


def _pitch_rate_ratio(ds):
    return _max_abs(ds, "omega_deg_s") / float(np.nanmax(np.abs(_lv(ds, "lm_omega_deg_s").values)))


# --- ch. V: the responses ------------------------------------------------------------------------------
def _peak(var, target, speed, heading=180.0, coord="omega_e", span=SPAN_V, **extra):
    def f(ds):
        e = feature(ds, var, target, "max", coord, span, speed_kts=speed, heading_deg=heading, **extra)
        return Result(float("nan")) if e is None else Result(e.x, None, f"peak {e.y:.2f} dB")
    return f


def _null(var, target, speed, heading=180.0, coord="omega_e", span=SPAN_V, kind="min", branch=None, **extra):
    def f(ds):
        e = feature(ds, var, target, kind, coord, span, branch, speed_kts=speed, heading_deg=heading, **extra)
        word = "null" if kind == "min" else "node"
        where = "" if span is None else f" inside the run's range {span[0]:.3g} … {span[1]:.3g}"
        return Result(float("nan"), None, f"no {word} within a quarter octave of {target:g}{where}") if e is None else \
            Result(e.x, None, f"{word} {e.prominence:.1f} dB deep")
    return f


def _sharp(var, target, speed, heading=180.0, coord="omega_e", span=SPAN_V, kind="min", **extra):
    def f(ds):
        e = feature(ds, var, target, kind, coord, span, speed_kts=speed, heading_deg=heading, **extra)
        if e is None:
            return False, "none"
        return e.prominence > DB_MARGIN, f"{e.prominence:.1f} dB deep ({'>' if e.prominence > DB_MARGIN else '≤'} 3 dB)"
    return f


def _resonance(ds, var, target, speed, heading=180.0):
    e = feature(ds, var, target, "max", "omega_e", SPAN_V, speed_kts=speed, heading_deg=heading)
    return e


def _rolloff(var, target, speed):
    def f(ds):
        e = _resonance(ds, var, target, speed)
        if e is None:
            return Result(float("nan"))
        x, y = curve(ds, var, 1.5 * e.x, 3.0 * e.x, speed_kts=speed, **AHEAD)
        detail = f"least squares over {1.5 * e.x:.3g} … {3 * e.x:.3g} rad/s (1.5 to 3 × our resonance)"
        xw, yw = curve(ds, var, *SPAN_V, speed_kts=speed, **AHEAD)
        nulls = [n for n in extrema(xw, yw, "min") if n.prominence > DB_MARGIN and 1.5 * e.x <= n.x <= 3.0 * e.x]
        if nulls:
            below = x < nulls[0].x / PROMINENCE_WINDOW
            if below.sum() > 3:
                detail += (f"; it holds the null at {nulls[0].x:.3g}: below it, to {nulls[0].x / PROMINENCE_WINDOW:.3g}, "
                           f"the slope is {slope_per_octave(x[below], y[below], 0, np.inf):.1f}")
        return Result(slope_per_octave(x, y, 1.5 * e.x, 3.0 * e.x), None, detail)
    return f


def _steeper_first(ds):
    e = _resonance(ds, "pitch", 5.0, 20.0)
    x, y = curve(ds, "pitch", e.x, 3.0 * e.x, speed_kts=20.0, **AHEAD)
    first, then = slope_per_octave(x, y, e.x, 1.5 * e.x), slope_per_octave(x, y, 1.5 * e.x, 3.0 * e.x)
    return Result(first - then, first < then, f"{first:.1f} dB/octave from the peak to 1.5×, then {then:.1f}")


def _shallower(ds):
    h, p = _rolloff("heave", 6.45, 30.0)(ds).value, _rolloff("pitch", 6.46, 30.0)(ds).value
    return Result(h - p, abs(h) < abs(p), f"heave {h:.1f}, pitch {p:.1f} dB/octave")


_PITCH_TARGET = {10.0: 3.39, 20.0: 5.0, 30.0: 6.46}


def _decreases_below(ds):
    notes, ok = [], True
    for v in (10.0, 20.0, 30.0):
        if v not in _speeds(ds):
            continue
        e = _resonance(ds, "pitch", _PITCH_TARGET[v], v)
        x, y = on_grid(ds, "pitch", _axis(GRID_V, "omega_e", v), (1.0, e.x), speed_kts=v, **AHEAD)
        i = int(np.argmin(y))
        drop = y[0] - y[i]
        good = 0 < drop <= DB_MARGIN and x[i] >= e.x / 2
        ok &= bool(good)
        notes.append(f"{v:g} kts: falls {drop:.2f} dB to {x[i]:.3g} rad/s (resonance {e.x:.3g})")
    return Result(float(ok), ok, "; ".join(notes))


def _smaller(v_hi, v_lo):
    def f(ds):
        a = _resonance(ds, "pitch", _PITCH_TARGET[v_hi], v_hi).y
        b = _resonance(ds, "pitch", _PITCH_TARGET[v_lo], v_lo).y
        return Result(a - b, a < b, f"pitch peak {a:.2f} dB at {v_hi:g} kts, {b:.2f} dB at {v_lo:g} kts")
    return f


def _flat_top(ds, var, axis, points, span, **sel):
    """The thesis's grid points nearest ``points`` are its two highest, within 3 dB of each other."""
    x, y = on_grid(ds, var, axis, span, **sel)
    idx = [int(np.argmin(np.abs(x - p))) for p in points]
    near = np.nonzero((x >= min(points) / SEARCH) & (x <= max(points) * SEARCH))[0]      # the resonance's grid points
    top2 = set(near[np.argsort(y[near])[-2:]])
    diff = abs(y[idx[0]] - y[idx[1]])
    ok = set(idx) == top2 and diff <= DB_MARGIN
    return Result(diff, bool(ok), f"on the thesis's grid: {x[idx[0]]:.3g} and {x[idx[1]]:.3g} rad/s differ by "
                  f"{diff:.2f} dB; the resonance's two highest grid points are {', '.join(f'{x[i]:.3g}' for i in sorted(top2))}")


def _flattening(ds):
    return _flat_top(ds, "pitch", _axis(GRID_V, "omega_e", 20.0), (4.68, 5.0), SPAN_V, speed_kts=20.0, **AHEAD)


# --- ch. V.E.1.d: against L/lambda, every speed shown ---------------------------------------------------
def _range(speed) -> tuple[float, float]:
    """The L/λ range of the thesis's run at ``speed`` (ω_e from 1 to 25 rad/s)."""
    return tuple(float(l_over_lambda(incident_ahead(w, speed))) for w in SPAN_V)


def _in_range(value, speed) -> bool:
    lo, hi = _range(speed)
    return lo <= value <= hi


def _pitch_nodes(ds):
    nodes = {}
    for v in _speeds(ds):
        e = feature(ds, "heave", 0.3, "max", "l_over_lambda", _range(v), speed_kts=v, **AHEAD)
        nodes[v] = float("nan") if e is None else e.x
    return nodes


def _nearly_constant(ds):
    nodes = _pitch_nodes(ds)
    vals = np.array([n for n in nodes.values() if np.isfinite(n)])
    if len(vals) < 2:
        return Result(float("nan"))
    ratio = vals.max() / vals.min()
    return Result(ratio, ratio <= 1 + APPROX, ", ".join(f"{v:g} kts: L/λ {n:.3f}" for v, n in nodes.items()))


def _pitch_node_in_pitch(ds):
    notes, ok = [], True
    for v in _speeds(ds):
        e = feature(ds, "pitch", 0.3, "max", "l_over_lambda", _range(v), speed_kts=v, **AHEAD)
        ok &= e is not None
        notes.append(f"{v:g} kts: " + ("none" if e is None else f"pitch node at L/λ {e.x:.3f}"))
    return Result(float(ok), bool(ok), "; ".join(notes))


def _alternate(ds):
    notes, ok = [], True
    pairs = [(n, "min", "max") for n in (1.0, 2.0, 3.0)] + [(n, "max", "min") for n in (1.5, 2.5, 3.5)]
    for v in _speeds(ds):
        for target, heave_kind, pitch_kind in pairs:
            if not _in_range(target * SEARCH, v):
                continue
            x, y = curve(ds, "pitch", *_range(v), "l_over_lambda", speed_kts=v, **AHEAD)
            near = [e for e in extrema(x, y, pitch_kind) if abs(e.x / target - 1) <= APPROX]
            ok &= bool(near)
            notes.append(f"{v:g} kts L/λ {target:g}: pitch {'node' if pitch_kind == 'max' else 'null'} "
                         + (f"at {near[0].x:.3f}" if near else "none within 10 %"))
    return Result(float(ok), bool(ok), "; ".join(notes))


# --- ch. VI: the 15 kt spectra ---------------------------------------------------------------------------
V15 = 15.0
SPAN_VI = (0.1, 7.85)
_AX_AHEAD = Axis(GRID_VI, "omega_e", V15, 180.0)
_AX_CROSS = Axis(GRID_VI, "omega_e", V15, 90.0)
_AX_FOLLOWING = Axis(GRID_VI_FOLLOWING, "omega_e", V15, 0.0)


def _falls_to(ds, var, heading, target, axis):
    x, y = on_grid(ds, var, axis, SPAN_VI, speed_kts=V15, heading_deg=heading)
    i = int(np.argmin(np.abs(x - target)))
    before = [e for e in extrema(x[:i + 1], y[:i + 1], "max") if e.prominence > DB_MARGIN]
    ok = y[0] > y[i] and not before
    return Result(y[0] - y[i], bool(ok), f"on the thesis's grid: {y[0] - y[i]:.1f} dB from {x[0]:.2g} to {x[i]:.3g} rad/s"
                  + (f"; a node deeper than 3 dB at {before[0].x:.3g}" if before else ""))


def _no_nodes_nulls(ds, var, heading, axis, span, resonance: float):
    x, y = on_grid(ds, var, axis, span, speed_kts=V15, heading_deg=heading)
    e = feature(ds, var, resonance, "max", "omega_e", span, speed_kts=V15, heading_deg=heading)
    found = significant_extrema(x, y, exclude=resonance if e is None else e.x)
    return Result(float(len(found)), not found, "on the thesis's grid: " + (", ".join(
        f"{k} at {e.x:.3g} ({e.prominence:.1f} dB)" for k, e in found) or "none deeper than 3 dB"))


def _sharper(ds, var_a, head_a, target_a, var_b, head_b, target_b):
    ea = feature(ds, var_a, target_a, "max", "omega_e", SPAN_VI, speed_kts=V15, heading_deg=head_a)
    eb = feature(ds, var_b, target_b, "max", "omega_e", SPAN_VI, speed_kts=V15, heading_deg=head_b)
    wa = width_3db(ds, var_a, ea.x, speed_kts=V15, heading_deg=head_a)
    wb = width_3db(ds, var_b, eb.x, speed_kts=V15, heading_deg=head_b)
    return Result(wa / wb, wa < wb, f"3 dB width {100 * wa:.1f} % against {100 * wb:.1f} % of the peak frequency")


def _no_peak_near(ds):
    e = feature(ds, "pitch_rate", 5.25, "max", "omega_e", SPAN_VI, speed_kts=V15, heading_deg=180.0)
    res = feature(ds, "pitch_rate", 4.26, "max", "omega_e", SPAN_VI, speed_kts=V15, heading_deg=180.0)
    real = e is not None and (res is None or abs(e.x - res.x) > 1e-9)
    return Result(float(real), not real, "no peak within a quarter octave of 5.25 rad/s" if not real else f"peak at {e.x:.3g}")


def _following_grid(ds, var):
    return on_grid(ds, var, _AX_FOLLOWING, (-40.0, 0.0), 2, speed_kts=V15, heading_deg=0.0)


def _following_rolloff(ds):
    x, y = _following_grid(ds, "pitch")
    i = int(np.argmin(np.abs(x + 0.25)))
    drop = y[0] - y[i]
    return Result(drop, drop > DB_MARGIN, f"on the thesis's grid: {drop:.1f} dB from {x[0]:.3g} to {x[i]:.3g} rad/s")


def _following_flat(ds):
    x, y = _following_grid(ds, "pitch")
    sel = (x >= -2.0 * (1 - APPROX)) & (x <= -0.25 * (1 + APPROX))
    spread = y[sel].max() - y[sel].min()
    return Result(spread, spread <= DB_MARGIN, f"on the thesis's grid: {spread:.1f} dB over {x[sel].max():.3g} … "
                  f"{x[sel].min():.3g} rad/s ({int(sel.sum())} points)")


def _following_quiet(ds):
    x, y = _following_grid(ds, "pitch")
    sel = x >= -SPAN_VI[1]
    e = feature(ds, "pitch", -4.11, "max", "omega_e", (-40.0, 0.0), 2, speed_kts=V15, heading_deg=0.0)
    found = significant_extrema(x[sel], y[sel], exclude=-4.11 if e is None else e.x)
    return Result(float(len(found)), not found, "on the thesis's grid, 0 to -7.85 rad/s: " + (", ".join(
        f"{k} at {e.x:.3g} ({e.prominence:.1f} dB)" for k, e in found) or "none deeper than 3 dB"))


def _following_rate_rises(ds):
    x, y = _following_grid(ds, "pitch_rate")
    e = feature(ds, "pitch_rate", -4.11, "max", "omega_e", (-40.0, 0.0), 2, speed_kts=V15, heading_deg=0.0)
    top = int(np.argmin(np.abs(x - (-4.11 if e is None else e.x))))
    found = significant_extrema(x[:top + 1], y[:top + 1], exclude=x[top])
    ok = y[top] > y[0] and not found
    return Result(y[top] - y[0], bool(ok), f"on the thesis's grid: {y[top] - y[0]:+.1f} dB from {x[0]:.3g} to the resonance "
                  f"at {x[top]:.3g}" + ("; " + ", ".join(f"{k} at {e.x:.3g}" for k, e in found) if found else ""))


def _encounter_of_observed(quoted: float, heading: float):
    """The thesis's encounter frequency of its observed wave: it holds if some ω_i that is 'approximately
    2.2' gives, by (V-8) at 15 kts, a value printing as the quoted one."""
    def f(ds):
        wi = np.linspace(2.2 * (1 - APPROX), 2.2 * (1 + APPROX), 4001)
        we = encounter(wi, V15, heading)
        lo, hi = digits_interval(quoted, f"{quoted:g}")
        ok = (we >= lo) & (we <= hi)
        detail = (f"(V-8) gives it for ω_i {wi[ok].min():.3f} … {wi[ok].max():.3f} rad/s" if ok.any()
                  else "no ω_i within approximately 2.2 gives it")
        return Result(float(encounter(2.2, V15, heading)), bool(ok.any()), detail + f"; at exactly 2.2: "
                      f"{float(encounter(2.2, V15, heading)):.3f}")
    return f


def _bulk(ds):
    fracs = {v: float(np.mean(incident_ahead(GRID_V.points(), v) >= 3.15)) for v in (10.0, 20.0, 30.0)}
    ok = all(f > 0.5 for f in fracs.values())
    return Result(min(fracs.values()), ok, "grid points with ω_i ≥ 3.15: " + ", ".join(
        f"{100 * f:.0f} % at {v:g} kts" for v, f in fracs.items()))


def _heave_vs_lm_spread(ds):
    quoted = (11.0, 15.0, 12.0, 12.0, 15.0)
    return Result(max(quoted) - min(quoted), False, "11 (V.E.1), 15 (V.E.1.a), 12 'as at 10 kts' (V.E.1.b), 12 "
                  "(V.E.1.c), 15 (VII.B) dB")


def _lock(v):
    def f(ds):
        if v not in _speeds(ds) or not np.any(ds.amplitude_ft > 0.1):
            return Result(float("nan"), None, f"no run at {v:g} kts with amplitude > 0.1 ft in this dataset")
        s = ds.sel(speed_kts=v).where(ds.amplitude_ft > 0.1, drop=True)
        forced, free = s.forced_deg.values.ravel(), s.free_deg.values.ravel()
        freq = np.where(forced >= free, s.omega_e.values.ravel(), s.free_rad_s.values.ravel())
        strongest = np.fmax(forced, free)
        if not np.any(np.isfinite(strongest)):
            return Result(float("nan"))
        return Result(float(freq[np.nanargmax(strongest)]), None, "the largest simulated pitch line (forced or "
                      "self-excited) over the runs with wave amplitude > 0.1 ft")
    return f


def _pitch_n(v, cla=1.5):
    return lambda ds: float(ds.omega_n_rad_s.sel(mode="pitch", speed_kts=v, xcp_ft=float(ds.attrs.get("param_xcp_ft", 0.4)),
                                                 fin_area_ft2=0.0, cla=cla))


def _constant_without_planing(ds):
    w = ds.omega_n_rad_s.sel(mode="pitch", xcp_ft=float(ds.attrs.get("param_xcp_ft", 0.4)), fin_area_ft2=0.0, cla=0.0)
    w = w.sel(speed_kts=w.speed_kts > 0).dropna("speed_kts")
    spread = float(w.max() - w.min())
    return Result(spread, spread <= digit_unit("3.3"), f"{float(w.min()):.4f} … {float(w.max()):.4f} rad/s over "
                  f"{float(w.speed_kts.min()):g} … {float(w.speed_kts.max()):g} kts")


def _damped(ds):
    re = _mode(ds, "real", "pitch")
    return re < 0, f"Re λ = {re:+.4f}: {'damped' if re < 0 else 'unstable'}"


def _lightly_damped(ds):
    z = _zeta(ds)
    return Result(z, 0 < z < LIGHT_DAMPING, f"pitch ζ = {z:+.4f} at 20 kts" + ("" if z > 0 else ": unstable, not damped"))


# --- ride control (ch. VII.B) ----------------------------------------------------------------------------
def _ride_ratio(ds, sea=None, speeds=None):
    """(closed/open RMS pitch acceleration: the largest over the design speeds at sea ``sea``, or the smallest
    over every speed and sea when ``sea`` is None)."""
    r = ds.ratio_pitch_acceleration
    if sea is None:
        v = float(r.min())
        at = r.where(r == r.min(), drop=True)
        return Result(v, v < 0.10, f"smallest closed/open ratio {v:.3f} at {float(at.speed_kts[0]):g} kt, "
                                   f"H_s {float(ds.sea_state_hs_ft.sel(sea_state=at.sea_state[0])):g} ft")
    lo, hi = float(ds.design_speed_kts.min()), float(ds.design_speed_kts.max())
    x = r.sel(sea_state=sea).sel(speed_kts=slice(lo, hi))
    v = float(x.max())
    return Result(v, v < 0.10, f"closed/open from {float(x.min()):.3f} to {v:.3f} over {lo:g} to {hi:g} kts at the "
                               f"design sea (H_s {float(ds.sea_state_hs_ft.sel(sea_state=sea)):g} ft)")


def _ride_not_severe(ds):
    """A stable, robust schedule at every frozen speed, the sampled loop stable, and over the design speeds a fin
    that seldom reaches its deflection or rate limit in any of the chapter's seas."""
    stable = float(ds.cl_max_real.max()) < 0 and float(ds.digital_pole_radius.max()) < 1
    sm = float(ds.stability_margin.min())
    span = slice(float(ds.design_speed_kts.min()), float(ds.design_speed_kts.max()))
    limits = lambda x: float(x.sel(speed_kts=span).max())
    sat = max(limits(ds.saturation_fraction), limits(ds.rate_saturation_fraction))
    low = max(float(ds.saturation_fraction.max()), float(ds.rate_saturation_fraction.max()))
    ok = stable and sm > 0.4 and sat < 0.01
    return Result(float(ok), ok, f"closed loop {'stable' if stable else 'UNSTABLE'} at every frozen speed "
                                 f"{float(ds.speed_kts.min()):g}-{float(ds.speed_kts.max()):g} kts (sampled loop too); "
                                 f"min |1 + L| {sm:.2f}; fin at a limit at most {100 * sat:.2g} % of the time over "
                                 f"{span.start:g}-{span.stop:g} kts ({100 * low:.2g} % below them, where the fin has "
                                 f"little lift)")

def _c(key, claim, study, ours, **kw) -> Check:
    return Check(key, claim, study, ours, **kw)


_A, _N, _S, _T, _E = statements.AHEAD, statements.NULLS, statements.SPECTRA_15KTS, statements.TIME_DOMAIN, statements.EIGENVALUES
_P = statements.PITCH_FREQUENCY
_AXV = lambda v, coord="omega_e": Axis(GRID_V, coord, v, 180.0)


def _checks() -> list[Check]:
    c: list[Check] = []
    add = c.append
    # ---- ch. IV.B, the table: the listing's own iteration at the listing's speed, 33 ft/s -------------
    for k in ("pbbar_lbf_ft2", "draft_in", "theta_deg", "omega_p_rad_s"):
        add(_c(f"trim.{k}", statements.TRIM_TABLE_LINEAR[k], "trim_table", _listing(k),
               note="ours: the listing's iteration (1.85, 250 passes) at the listing's V = 33 ft/s" +
               ("; |λ| of the pitch pair there" if k == "omega_p_rad_s" else "")))
        add(_c(f"trim.lm_{k}", statements.TRIM_TABLE_LOADS_AND_MOTIONS[k], "trim_table", _listing(k),
               note="Loads and Motions, a six-degree-of-freedom model; ours as in the linear column"))
    for k in ("residual_force_lbf", "residual_moment_ft_lbf"):
        add(_c(f"trim.{k}", statements.TRIM_ITERATION[k], "trim_table", lambda ds, k=k: abs(_listing(k)(ds)),
               note="the listing's loop (1.85, 250 passes; the text says 1.9 and 200) at 33 ft/s"))
    add(_c("trim.larger_root_reverse_flow", statements.TRIM_ITERATION["larger_root_reverse_flow"], "trim_table", _reverse_flow))
    add(_c("trim.lm_speed_kts", statements.TRIM_ITERATION["lm_speed_kts"], "trim_table",
           lambda ds: LISTING_SPEED_KTS, note="the listing's 33 ft/s in knots (1.68 ft/s per kt, as the listings)"))
    add(_c("trim.lm_xcg_ft", statements.TRIM_ITERATION["lm_xcg_ft"], "trim_table",
           lambda ds: float(ds.attrs.get("param_xcg_ft", np.nan)), note="ours: the X_cg of the listings, -0.125"))
    # ---- ch. III.F and II.E: the modes at 20 kts ---------------------------------------------------------
    hp = abs(complex(-30, 30))
    at20 = "at 20 kts (33.6 ft/s) from the true root"
    add(_c("modes.four_at_origin", _E["four_at_origin"], "trim_table", _four_at_origin, note="the 9-state matrix of Fig 4"))
    add(_c("modes.structure", _E["structure"], "trim_table", _structure))
    add(_c("modes.heave_pressure_real", _E["heave_pressure_real"], "trim_table",
           lambda ds: _mode(ds, "real", "heave-pressure"), scale=hp, feature="heave-pressure pair", note=at20))
    add(_c("modes.heave_pressure_imag", _E["heave_pressure_imag"], "trim_table",
           lambda ds: _mode(ds, "imag", "heave-pressure"), scale=hp, feature="heave-pressure pair", note=at20))
    add(_c("modes.real", _E["real"], "trim_table", lambda ds: _mode(ds, "real", "real"),
           note=at20 + "; -0.33 s-1 with the exact Jacobian instead of the ch. III coefficients"))
    add(_c("modes.pitch_real", _E["pitch_real"], "trim_table", lambda ds: _mode(ds, "real", "pitch"), scale=4.0,
           require=_damped, note=at20 + "; 'very lightly-damped': the sign must be negative"))
    add(_c("modes.pitch_imag", _E["pitch_imag"], "trim_table", lambda ds: _mode(ds, "imag", "pitch"), scale=4.0, note=at20))
    add(_c("modes.pitch_lightly_damped", _E["pitch_lightly_damped"], "trim_table", _lightly_damped))
    # ---- ch. II.D.2.e and the parametric eigenvalues ---------------------------------------------------
    for key, v in (("lm_10kts", 10.0), ("lm_20kts", 20.0), ("lm_step_10kts", 10.0)):
        add(_c(f"locus.{key}", _P[key], "root_locus", _pitch_n(v),
               note="Loads and Motions, with its own damping; ours: the linear pitch ω_n at that speed"))
    for v in (10.0, 20.0):
        add(_c(f"locus.no_planing_{int(v)}kts", _P["linear_without_planing"], "root_locus", _pitch_n(v, 0.0),
               note="ours without planing (C_la = 0), I_yy 9620"))
    add(_c("locus.no_planing_constant", _P["without_planing_constant"], "root_locus", _constant_without_planing))
    add(_c("locus.lm_period_10kts", _P["lm_period_10kts"], "root_locus", lambda ds: 2 * math.pi / 1.64,
           note="2π / 1.64 s"))
    # ---- ch. V.E.1: the non-linear mode, against our non-linear model in waves ----------------------------
    for v in (10.0, 20.0, 30.0):
        add(_c(f"nonlinear.lock_{int(v)}kts", statements.NONLINEAR_MODE["lock_frequency"], "describing_function", _lock(v),
               note="the thesis saw it in Loads and Motions; ours: our non-linear model with gapping"))
    add(_c("nonlinear.relaxation_time", statements.NONLINEAR_MODE["relaxation_time"], "describing_function",
           lambda ds: 2 * math.pi / 4.0, note="the period of 4 rad/s is 2π/4 = 1.57 s"))
    # ---- ch. IV.C: the step run at the listing's conditions -----------------------------------------------
    tv = "time_validation"
    why_run = "ours: the linear model run as the listing, at 33 ft/s from its own trim iteration"
    add(_c("step.pitch_rate_frequency", _P["step_linear"], tv, _step_frequency("linear"),
           note=why_run + "; 2π / mean full period between zero crossings of ω(t)"))
    add(_c("step.lm_pitch_rate_frequency", _P["step_lm"], tv, _step_frequency("lm"),
           note="the same reduction on the Loads and Motions pitch rate, d TH1/dt of the listing's table"))
    for key in ("pbbar_error", "pbbar_greater_reduction", "pbbar_more_damped", "pbbar_pitch_coupling",
                "pbbar_lm_tends_higher", "z2dot_overshoot"):
        add(_c(f"step.{key}", _T[key], tv, None, note=NO_LM_SERIES))
    add(_c("step.draft_linear", _T["draft_linear"], tv, _draft_linear,
           note="'very well': within the paragraph's 'parts per thousand' (< 1 %)"))
    add(_c("step.draft_tends_lower", _T["draft_tends_lower"], tv, _draft_lower, note=why_run))
    add(_c("step.draft_error", _T["draft_error"], tv, lambda ds: _max_abs(ds, "err_lm_draft_pct") / 100, note=why_run))
    add(_c("step.pitch_rate_ratio", _T["pitch_rate_ratio"], tv, _pitch_rate_ratio,
           note=why_run + "; largest |ω| linear over largest |d TH1/dt|"))
    add(_c("step.pitch_less_damped", _T["pitch_less_damped"], tv, _less_damped, note=why_run))
    add(_c("step.pitch_greater", _T["pitch_greater"], tv, _pitch_greater, note=why_run))
    add(_c("step.pitch_initial_down", _T["pitch_initial_down"], tv, _initial_down, note=why_run))
    add(_c("step.pitch_decays_lower", _T["pitch_decays_lower"], tv, _decays_lower, note=why_run))
    add(_c("step.pitch_error", _T["pitch_error"], tv, lambda ds: _max_abs(ds, "err_lm_theta_pct") / 100, note=why_run))
    # ---- ch. V.E.1, ahead seas (Figs 17, 19, 21) -----------------------------------------------------------
    ba = "bode_ahead"
    for key, var, target, v in (("heave_peak_10kts", "heave", 3.39, 10.0), ("heave_peak_30kts", "heave", 6.45, 30.0),
                                ("heave_peak_30kts_alt", "heave", 6.46, 30.0), ("pitch_peak_10kts", "pitch", 3.39, 10.0),
                                ("pitch_resonance_20kts", "pitch", 5.0, 20.0), ("pitch_peak_30kts", "pitch", 6.46, 30.0)):
        add(_c(f"ahead.{key}", _A[key], ba, _peak(var, target, v), axis=_AXV(v), feature=f"{var} resonance {v:g} kts"))
    add(_c("ahead.pitch_flattening_20kts", _A["pitch_flattening_20kts"], ba, _flattening,
           feature="pitch resonance 20 kts", note="a flat top spanning the thesis's grid points 4.68 and 5.0"))
    add(_c("ahead.pitch_decreases_below_resonance", _A["pitch_decreases_below_resonance"], ba, _decreases_below,
           note="at each speed: on the thesis's grid, a fall of at most 3 dB from 1 rad/s to a minimum in the octave below the resonance"))
    add(_c("ahead.pitch_smaller_20_than_10kts", _A["pitch_smaller_20_than_10kts"], ba, _smaller(20.0, 10.0)))
    add(_c("ahead.pitch_smaller_30_than_20kts", _A["pitch_smaller_30_than_20kts"], ba, _smaller(30.0, 20.0)))
    for key, var, target, v, sharp in (("heave_shallow_null_10kts", "heave", 3.0, 10.0, False),
                                       ("heave_null_10kts", "heave", 8.36, 10.0, True),
                                       ("heave_null_20kts", "heave", 14.0, 20.0, True),
                                       ("heave_null_30kts", "heave", 20.0, 30.0, False),
                                       ("pitch_null_10kts", "pitch", 11.54, 10.0, True),
                                       ("pitch_null_20kts", "pitch", 20.0, 20.0, False)):
        add(_c(f"ahead.{key}", _A[key], ba, _null(var, target, v), axis=_AXV(v),
               require=_sharp(var, target, v) if sharp else None,
               note="'very sharp' / 'characteristic' / 'distinctly visible': deeper than 3 dB" if sharp else
               ("'shallow' is taken against the very sharp null at 8.36 (no depth bound): ch. V.E.1.d calls the "
                "same null, L/λ = 1/4, distinct" if "shallow" in key else "")))
    add(_c("ahead.pitch_rolloff_20kts", _A["pitch_rolloff_20kts"], ba, _rolloff("pitch", 5.0, 20.0)))
    add(_c("ahead.pitch_steeper_from_peak_20kts", _A["pitch_steeper_from_peak_20kts"], ba, _steeper_first))
    add(_c("ahead.pitch_rolloff_30kts", _A["pitch_rolloff_30kts"], ba, _rolloff("pitch", 6.46, 30.0)))
    add(_c("ahead.heave_rolloff_30kts", _A["heave_rolloff_30kts"], ba, _rolloff("heave", 6.45, 30.0)))
    add(_c("ahead.heave_shallower_30kts", _A["heave_shallower_30kts"], ba, _shallower))
    for key in ("heave_vs_lm_db", "pitch_vs_lm_db", "pitch_vs_lm_10kts_db", "heave_vs_lm_10kts_db", "pitch_vs_lm_20kts_db",
                "heave_vs_lm_20kts_db", "pitch_vs_lm_30kts_db", "heave_vs_lm_30kts_db", "sharper_than_lm"):
        add(_c(f"ahead.{key}", _A[key], ba, None, note=NO_LM))
    for key, var, target, v, kind in (("lm_heave_peak_10kts", "heave", 3.39, 10.0, "max"),
                                      ("lm_heave_peak_30kts", "heave", 6.45, 30.0, "max"),
                                      ("lm_pitch_peak_10kts", "pitch", 3.39, 10.0, "max"),
                                      ("lm_pitch_flattening_20kts", "pitch", 5.0, 20.0, "max"),
                                      ("lm_pitch_null_10kts", "pitch", 11.54, 10.0, "min"),
                                      ("aerojet_pitch_null_10kts", "pitch", 11.54, 10.0, "min")):
        add(_c(f"ahead.{key}", _A[key], ba, _null(var, target, v, kind=kind),
               note="ours: the same feature of the linear model"))
    add(_c("ahead.grid_interval", _A["grid_interval"], ba,
           lambda ds: Result(float(np.diff(GRID_V.points()).max()), bool(np.diff(GRID_V.points()).max() < 0.1),
                             f"the 51-point grid's intervals run from {np.diff(GRID_V.points()).min():.3f} to "
                             f"{np.diff(GRID_V.points()).max():.3f} rad/s"), criterion="largest interval < 0.1 rad/s (words)"))
    add(_c("ahead.heave_null_omega_i_10kts", _A["heave_null_omega_i_10kts"], ba,
           lambda ds: float(incident_ahead(8.36, 10.0)), note="(V-8) inverted at 8.36 rad/s, 10 kts"))
    add(_c("ahead.heave_null_wavelength_10kts", _A["heave_null_wavelength_10kts"], ba,
           lambda ds: float(wavelength(3.15)), note="(V-6) at 3.15 rad/s"))
    add(_c("ahead.heave_null_omega_i_20kts", _A["heave_null_omega_i_20kts"], ba,
           lambda ds: float(incident_ahead(14.0, 20.0)), note="(V-8) inverted at 14 rad/s, 20 kts"))
    add(_c("ahead.heave_null_wavelength_20kts", _A["heave_null_wavelength_20kts"], ba,
           lambda ds: float(wavelength(incident_ahead(14.0, 20.0))), note="(V-6) at the ω_i of 14 rad/s, 20 kts"))
    add(_c("ahead.heave_null_encounter_30kts", _A["heave_null_encounter_30kts"], ba,
           lambda ds: float(encounter(math.sqrt(2 * math.pi * G_THESIS / 20.0), 30.0)),
           note="(V-8) at 30 kts of the 20 ft wave, ω_i = (2πG/20)^½"))
    add(_c("ahead.null_wavelength_n2", _A["null_wavelength_n2"], ba, lambda ds: float(wavelength(4.46)), note="(V-6) at 4.46"))
    add(_c("ahead.null_wavelength_n3", _A["null_wavelength_n3"], ba, lambda ds: float(wavelength(5.58)), note="(V-6) at 5.58"))
    add(_c("ahead.lm_null_three_halves", _A["lm_null_three_halves"], ba, lambda ds: 6.0 / 4.0, note="6.0 / 4.0"))
    add(_c("ahead.heave_vs_lm_consistent", _A["heave_vs_lm_consistent"], ba, _heave_vs_lm_spread,
           note="one heave difference, quoted five times"))
    # ---- ch. V.E.1: the heave nulls against incident frequency, in every run that reaches them ---------------
    for key, target, speeds in (("heave_null_n1", 3.14, (10.0, 20.0, 30.0)), ("heave_null_n2", 4.4, (10.0, 20.0)),
                                ("heave_null_n3", 5.38, (10.0,)), ("heave_null_n2_alt", 4.46, (10.0,)),
                                ("heave_null_n3_alt", 5.58, (10.0,))):
        n = key[len("heave_null_n")]
        for v in speeds:
            add(_c(f"nulls.{key}_{int(v)}kts", _N[key], ba, _null("heave", target, v, coord="omega_i",
                                                                  span=tuple(incident_ahead(np.array(SPAN_V), v))),
                   axis=_AXV(v, "omega_i"), require=_sharp("heave", target, v, coord="omega_i"),
                   feature=f"heave null n={n} {v:g} kts", note="'quite sharp': deeper than 3 dB"))
    for key, n in (("v15_n1", 1), ("v15_n2", 2), ("v15_n3", 3)):
        add(_c(f"nulls.{key}", _N[key], "wavelength_nulls", lambda ds, n=n: math.sqrt(2 * n * math.pi * G_THESIS / L_THESIS),
               note=f"(V-15) with n = {n}, G = 32, L = 20"))
    # ---- ch. V.E.1.d: Figs 23 and 25 show all three speeds: every speed within its run's range -------------
    wn = "wavelength_nulls"
    for key, target, kind, sharp in (("l_over_lambda_null_quarter", 0.25, "min", True),
                                     ("l_over_lambda_null_1", 1.0, "min", True), ("l_over_lambda_null_2", 2.0, "min", True),
                                     ("l_over_lambda_null_3", 3.0, "min", True), ("l_over_lambda_node_1_5", 1.5, "max", False),
                                     ("l_over_lambda_node_2_5", 2.5, "max", False), ("l_over_lambda_node_3_5", 3.5, "max", False),
                                     ("l_over_lambda_pitch_node", 0.3, "max", True)):
        for v in (10.0, 20.0, 30.0):
            if not _in_range(target, v):
                continue
            word = {"min": "null", "max": "node"}[kind]
            add(_c(f"nulls.{key}_{int(v)}kts", _N[key], wn,
                   _null("heave", target, v, coord="l_over_lambda", span=_range(v), kind=kind), axis=_AXV(v, "l_over_lambda"),
                   require=_sharp("heave", target, v, coord="l_over_lambda", span=_range(v), kind=kind) if sharp else None,
                   note=f"heave {word} at {v:g} kts, within that run's L/λ {_range(v)[0]:.2f} … {_range(v)[1]:.2f}"
                   + ("; 'distinct' / 'sharp': deeper than 3 dB" if sharp else "; 'less distinct': any depth")))
    for v in (10.0, 20.0, 30.0):
        add(_c(f"nulls.pitch_node_omega_i_{int(v)}kts", _N["pitch_node_omega_i"], wn,
               _null("heave", 1.75, v, coord="omega_i", span=tuple(incident_ahead(np.array(SPAN_V), v)), kind="max"),
               axis=_AXV(v, "omega_i"), note=f"the heave node of the pitch resonance, in ω_i, at {v:g} kts"))
    add(_c("nulls.pitch_node_in_pitch", _N["pitch_node_in_pitch"], wn, _pitch_node_in_pitch))
    add(_c("nulls.pitch_node_nearly_constant", _N["pitch_node_nearly_constant"], wn, _nearly_constant,
           note="'nearly cancel': the node's L/λ at 10, 20, 30 kts within 10 %"))
    add(_c("nulls.pitch_heave_alternate", _N["pitch_heave_alternate"], wn, _alternate,
           note="at every speed, each heave null (node) of the text has a pitch node (null) within 10 % ('roughly')"))
    add(_c("nulls.pitch_node_l_over_lambda", _N["pitch_node_l_over_lambda"], wn, lambda ds: float(l_over_lambda(1.75)),
           note="(V-6) at 1.75 rad/s"))
    add(_c("nulls.pitch_node_encounter_low", _N["pitch_node_encounter_low"], wn, lambda ds: float(encounter(1.75, 10.0)),
           note="(V-8) at 1.75 rad/s, 10 kts"))
    add(_c("nulls.pitch_node_encounter_high", _N["pitch_node_encounter_high"], wn, lambda ds: float(encounter(1.75, 30.0)),
           note="(V-8) at 1.75 rad/s, 30 kts"))
    add(_c("nulls.bulk_shorter_than_hull", _N["bulk_shorter_than_hull"], wn, _bulk, criterion="> 50 % at each speed",
           note="'the bulk': more than half of the thesis's grid points at each speed"))
    # ---- ch. VI.C.2: the 15 kt spectra -------------------------------------------------------------------
    ps = "pitch_spectra"
    ah, fo = dict(speed_kts=V15, heading_deg=180.0), dict(speed_kts=V15, heading_deg=0.0)
    add(_c("spectra.ahead_pitch_minimum", _S["ahead_pitch_minimum"], ps, _null("pitch", 2.0, V15, 180.0, span=SPAN_VI),
           axis=_AX_AHEAD, note="'the linear model replicates the observed data in pitch almost precisely'"))
    add(_c("spectra.ahead_pitch_falls_to_minimum", _S["ahead_pitch_falls_to_minimum"], ps,
           lambda ds: _falls_to(ds, "pitch", 180.0, 2.0, _AX_AHEAD)))
    add(_c("spectra.ahead_pitch_flat_top", _S["ahead_pitch_flat_top"], ps,
           lambda ds: _flat_top(ds, "pitch", _AX_AHEAD, (3.9, 4.26), SPAN_VI, **ah), feature="ahead pitch resonance"))
    add(_c("spectra.ahead_pitch_rate_peak", _S["ahead_pitch_rate_peak"], ps, _peak("pitch_rate", 4.26, V15, 180.0, span=SPAN_VI),
           axis=_AX_AHEAD))
    add(_c("spectra.ahead_pitch_rate_sharper", _S["ahead_pitch_rate_sharper"], ps,
           lambda ds: _sharper(ds, "pitch_rate", 180.0, 4.26, "pitch", 180.0, 4.26)))
    add(_c("spectra.ahead_pitch_rate_rise", _S["ahead_pitch_rate_rise"], ps, _null("pitch_rate", 2.0, V15, 180.0, span=SPAN_VI),
           note="the onset of the resonant rise: the pitch rate's minimum below resonance"))
    add(_c("spectra.ahead_pitch_rate_no_peak_5_25", _S["ahead_pitch_rate_no_peak_5_25"], ps, _no_peak_near))
    add(_c("spectra.ahead_no_nodes_or_nulls", _S["ahead_no_nodes_or_nulls"], ps,
           lambda ds: _no_nodes_nulls(ds, "pitch", 180.0, _AX_AHEAD, SPAN_VI, 4.26),
           note="pitch over the plotted 0.1 … 7.85 rad/s, the resonance apart"))
    add(_c("spectra.ahead_pitch_node_encounter", _S["ahead_pitch_node_encounter"], ps, lambda ds: float(encounter(3.15, V15)),
           note="(V-8) at 3.15 rad/s, 15 kts"))
    add(_c("spectra.cross_pitch_null", _S["cross_pitch_null"], ps, _null("pitch", 3.5, V15, 90.0, span=SPAN_VI), axis=_AX_CROSS,
           require=_sharp("pitch", 3.5, V15, 90.0, span=SPAN_VI), note="'pronounced': deeper than 3 dB; k along the hull",
           feature="cross pitch null"))
    add(_c("spectra.cross_pitch_decreases", _S["cross_pitch_decreases"], ps, lambda ds: _falls_to(ds, "pitch", 90.0, 3.5, _AX_CROSS)))
    add(_c("spectra.cross_pitch_resonance", _S["cross_pitch_resonance"], ps, _peak("pitch", 4.26, V15, 90.0, span=SPAN_VI),
           axis=_AX_CROSS))
    add(_c("spectra.cross_sharper_than_ahead", _S["cross_sharper_than_ahead"], ps,
           lambda ds: _sharper(ds, "pitch", 90.0, 4.26, "pitch", 180.0, 4.26)))
    for key, target, kind in (("cross_pitch_null_high_1", 5.25, "min"), ("cross_pitch_node_high", 6.0, "max"),
                              ("cross_pitch_null_high_2", 7.0, "min")):
        add(_c(f"spectra.{key}", _S[key], ps, _null("pitch", target, V15, 90.0, span=SPAN_VI, kind=kind), axis=_AX_CROSS,
               note="read as features of the linear curve, 'visible in the observed data, although less prominently'"))
    add(_c("spectra.cross_pitch_rate_null", _S["cross_pitch_rate_null"], ps, _null("pitch_rate", 3.5, V15, 90.0, span=SPAN_VI),
           axis=_AX_CROSS, feature="cross pitch null"))
    add(_c("spectra.following_pitch_resonance", _S["following_pitch_resonance"], ps,
           lambda ds: (lambda e: Result(float("nan")) if e is None else Result(e.x))(
               feature(ds, "pitch", -4.11, "max", "omega_e", (-40.0, 0.0), 2, **fo)), axis=_AX_FOLLOWING))
    add(_c("spectra.following_sharp_rolloff", _S["following_sharp_rolloff"], ps, _following_rolloff,
           note="the overrunning branch, from its low-frequency end to -0.25 rad/s: a fall of more than 3 dB"))
    add(_c("spectra.following_flat", _S["following_flat"], ps, _following_flat,
           note="within 3 dB from about -0.25 to about -2.0 (each end moved inward by 10 %)"))
    add(_c("spectra.following_no_nodes_or_nulls", _S["following_no_nodes_or_nulls"], ps, _following_quiet,
           note="'this frequency range': the observed spectra's 0 … 7.85 rad/s"))
    add(_c("spectra.following_pitch_rate_increasing", _S["following_pitch_rate_increasing"], ps, _following_rate_rises))
    add(_c("spectra.following_max_encounter", _S["following_max_encounter"], ps, lambda ds: G_THESIS / (4 * FPS_PER_KNOT * V15),
           note="G/(4V) (V-23)"))
    add(_c("spectra.following_min_encounter", _S["following_min_encounter"], ps, lambda ds: float(encounter(7.85, V15, 0.0)),
           note="(V-8) at the sweep's top, ω_i = 7.85"))
    add(_c("spectra.observed_wavelength", _S["observed_wavelength_ft"], ps, lambda ds: float(wavelength(2.2)),
           note="(V-6) at 2.2 rad/s; a 6 ft wave is 5.8 rad/s"))
    for key, quoted, heading in (("observed_wave_ahead", 6.2, 180.0), ("observed_wave_cross", 2.2, 90.0),
                                 ("observed_wave_following", -1.8, 0.0)):
        add(_c(f"spectra.{key}", _S[key], ps, _encounter_of_observed(quoted, heading),
               criterion=f"(V-8) of some ω_i in approximately 2.2 (±10 %) prints as {quoted:g} (digits)"))
    # ---- ch. VII.B, ride control: our LQG on the listing-3 fin, tested in irregular seas -------------------
    _R = statements.RIDE_CONTROL
    add(_c("ride.pitch_acceleration_ratio_trial", _R["pitch_acceleration_ratio"], "ride_control", lambda ds: _ride_ratio(ds, 0),
           criterion="closed/open RMS pitch acceleration < 0.10 at every design speed in the design (trial) sea",
           note="our design (weights, sensors, servo of the chapter's settings); ref [9] is not available"))
    add(_c("ride.pitch_acceleration_ratio_best", _R["pitch_acceleration_ratio"], "ride_control", lambda ds: _ride_ratio(ds),
           criterion="closed/open RMS pitch acceleration < 0.10 at some speed and sea"))
    add(_c("ride.not_severe", _R["not_severe"], "ride_control", _ride_not_severe,
           criterion="stable at every frozen speed (continuous and sampled), min |1 + L| > 0.4, at a limit < 1 % of the "
                     "time over the design speeds"))
    return c


CHECKS: list[Check] = _checks()


class ClassTolerance:
    """A claim's tolerance class as an object with ``holds(ours, theirs)`` and ``describe()``."""

    def __init__(self, claim: statements.Claim):
        self.claim = claim

    def holds(self, ours: float, theirs: float | None = None) -> bool:
        return Check("", self.claim, "", None).band().holds(ours)

    def describe(self) -> str:
        return Check("", self.claim, "", None).band().describe()


#: The trim table's classes (the printed digits), for other tests.
TRIM_TOLERANCE = {k: ClassTolerance(c) for k, c in statements.TRIM_TABLE_LINEAR.items()}


# ======================================================================================================
# Evaluation
# ======================================================================================================
STATUSES = ("reproduced", "differs", "beside", "not reproducible", "not found")
COLUMNS = ["key", "source", "location", "quote", "thesis", "ours", "unit", "difference", "tolerance", "status",
           "why", "kind", "sensitivity", "study"]


def evaluate_check(c: Check, ds: xr.Dataset) -> dict:
    """One row of the table: our value, the band, the status and why."""
    band = c.band()
    if c.ours is None:
        r, status = Result(float("nan")), "not reproducible"
    else:
        try:
            with np.errstate(all="ignore"):
                r = _result(c.ours(ds))
        except (KeyError, ValueError, IndexError, AttributeError) as err:   # run with parameters that do not contain it
            r = Result(float("nan"), None, f"not in this dataset ({type(err).__name__}: {err})")
        if c.kind == "other model":
            status = "beside"
        elif r.holds is not None:
            status = "reproduced" if r.holds else "differs"
        elif not np.isfinite(r.value):
            status = "not found"
        else:
            status = "reproduced" if band.holds(r.value) else "differs"
    why = [c.note] if c.note else []
    if r.detail:
        why.append(r.detail)
    if c.require is not None and status == "reproduced":
        ok, text = c.require(ds)
        why.append(text)
        if not ok:
            status = "differs"
    numeric = c.claim.resolution != "words" and r.holds is None
    return dict(key=c.key, source=c.claim.source, location=c.claim.source, quote=c.claim.quote,
                thesis=c.claim.value, ours=r.value, unit=c.claim.unit,
                difference=r.value - c.claim.value if numeric and np.isfinite(r.value) else np.nan,
                tolerance=c.criterion or (band.describe() if band is not None else TOLERANCE_CLASSES[c.claim.resolution].name),
                status=status, why="; ".join(w for w in why if w), kind=c.kind, study=c.study)


def _siblings(rows: list[dict], checks: list[Check]) -> None:
    """Where two thesis numbers name one computed feature, say which one ours matches."""
    by_feature: dict[str, list[int]] = {}
    for i, c in enumerate(checks):
        if c.feature:
            by_feature.setdefault(c.feature, []).append(i)
    for idx in by_feature.values():
        if len(idx) < 2:
            continue
        held = [rows[i]["key"] for i in idx if rows[i]["status"] == "reproduced"]
        for i in idx:
            if rows[i]["status"] == "differs" and held:
                rows[i]["why"] += f"; the same feature matches {', '.join(held)} instead"


def table(ds: xr.Dataset, study: str) -> pd.DataFrame:
    """The checks of one study against its dataset, indexed by claim key: source (location), quote,
    thesis, ours, unit, difference, tolerance, status, why, kind (independent, calibrated, consistency,
    other model) and sensitivity (for a claim that differs: the alternative readings that would make it
    hold and what they would break, from the stored :func:`sensitivity` table)."""
    checks = [c for c in CHECKS if c.study == study]
    rows = [evaluate_check(c, ds) for c in checks]
    _siblings(rows, checks)
    sens = sensitivity_text()
    for r in rows:
        r["sensitivity"] = sens.get(r["key"], "not computed") if r["status"] == "differs" else ""
    return pd.DataFrame(rows, columns=COLUMNS).set_index("key").drop(columns="study")


def evaluate(results_dir: str | Path) -> pd.DataFrame:
    """Every check, from the datasets in ``results_dir`` (a study without a dataset is skipped)."""
    from xr3model.study.io import open_dataset
    frames = []
    for study in dict.fromkeys(c.study for c in CHECKS):
        path = Path(results_dir) / f"{study}.nc"
        if path.exists():
            frames.append(table(open_dataset(path), study).assign(study=study))
    return pd.concat(frames) if frames else pd.DataFrame(columns=COLUMNS[1:])


def counts(t: pd.DataFrame) -> dict[str, dict[str, int]]:
    """{kind: {status: n}} of a table."""
    out: dict[str, dict[str, int]] = {}
    for kind, part in t.groupby("kind"):
        out[kind] = {s: int((part.status == s).sum()) for s in STATUSES if (part.status == s).any()}
    return out


def headline(t: pd.DataFrame) -> str:
    """'N of M independent claims reproduced', with the rest of the count."""
    c = counts(t)
    ind = c.get("independent", {})
    m = ind.get("reproduced", 0) + ind.get("differs", 0)
    cal = c.get("calibrated", {})
    con = c.get("consistency", {})
    return (f"{ind.get('reproduced', 0)} of {m} independent claims reproduced ({ind.get('differs', 0)} differ; "
            f"{ind.get('not reproducible', 0)} not reproducible, {ind.get('not found', 0)} not found in these runs); "
            f"calibrated apart: {cal.get('reproduced', 0)} of {cal.get('reproduced', 0) + cal.get('differs', 0)} "
            f"reproduced; the thesis's own arithmetic: {con.get('reproduced', 0)} of "
            f"{con.get('reproduced', 0) + con.get('differs', 0)} consistent; "
            f"{c.get('other model', {}).get('beside', 0)} Loads and Motions or Aerojet numbers beside ours")


# ======================================================================================================
# Golden verdicts
# ======================================================================================================
GOLDEN_DIR = Path(__file__).resolve().parent.parent / "tests" / "golden"


def golden_table() -> pd.DataFrame:
    """Every check on the golden datasets of ``tests/golden`` (the claims test's table)."""
    return evaluate(GOLDEN_DIR)


def write_golden(t: pd.DataFrame | None = None, folder: Path = GOLDEN_DIR) -> list[Path]:
    """Write the golden verdicts on purpose: ``claims_status.csv`` (key, kind, status of every claim) and
    ``claims_reproduced.txt`` (the reproduced keys), from the golden datasets unless a table is given."""
    t = golden_table() if t is None else t
    status = folder / "claims_status.csv"
    t[["kind", "status"]].sort_index().to_csv(status, index_label="key")
    listed = folder / "claims_reproduced.txt"
    listed.write_text("\n".join(sorted(t.index[t.status == "reproduced"])) + "\n")
    return [status, listed]


# ======================================================================================================
# Sensitivity: each alternative reading, re-run and re-evaluated
# ======================================================================================================
SENSITIVITY_FILE = "data/claims_sensitivity.csv"
#: Studies :func:`sensitivity` leaves out: minutes per run (their claims' sensitivity reads "not computed").
SENSITIVITY_SKIP = ("describing_function",)


def _alternatives() -> list[tuple[str, str, dict]]:
    return [(r.name, label, params) for r in READINGS for label, params in r.alternatives.items()]


def sensitivity(params: dict[str, dict] | None = None, studies: tuple[str, ...] | None = None) -> pd.DataFrame:
    """Re-run the studies at every alternative reading of :data:`READINGS` (one at a time, everything else
    as chosen) with ``study.run`` at ``params`` (default: the golden parameters) and re-evaluate every
    claim.  Returns one row per (reading, alternative, claim): the status and our value there.  The
    describing-function study is left out (minutes per run); the others take seconds."""
    from xr3model.study import registry as study_mod
    params = study_mod.golden_parameters() if params is None else params
    studies = studies or tuple(s for s in dict.fromkeys(c.study for c in CHECKS) if s not in SENSITIVITY_SKIP)
    rows = []
    for name, label, alt in [("chosen", "as chosen", {})] + _alternatives():
        tables = []
        craft = {k: v for k, v in alt.items() if not isinstance(v, dict)}
        per_study = {k: v for k, v in alt.items() if isinstance(v, dict) and k != "claims"}
        OPTIONS.update(alt.get("claims", {}))
        try:
            for s in studies:
                values = {**params.get(s, {}), **craft, **per_study.get(s, {})}
                checks = [c for c in CHECKS if c.study == s]
                try:
                    ds = study_mod.run(s, values)
                except Exception:                     # an alternative without an equilibrium, say
                    tables.append(pd.DataFrame({"status": "not found", "ours": np.nan}, index=[c.key for c in checks]))
                    continue
                tables.append(pd.DataFrame([evaluate_check(c, ds) for c in checks]).set_index("key"))
        finally:
            OPTIONS.update(_DEFAULT_OPTIONS)
            _cache.clear()
        t = pd.concat(tables)
        for key, row in t.iterrows():
            rows.append(dict(reading=name, alternative=label, key=key, status=row.status, ours=row.ours))
    return pd.DataFrame(rows)


def write_sensitivity(path: Path | None = None, **kw) -> Path:
    """Compute :func:`sensitivity` and store it in the package (``xr3 claims sensitivity``)."""
    path = Path(resources.files("xr3model").joinpath(SENSITIVITY_FILE)) if path is None else Path(path)
    sensitivity(**kw).to_csv(path, index=False, float_format="%.6g")
    sensitivity_text.cache_clear()
    return path


@lru_cache(maxsize=1)
def sensitivity_text() -> dict[str, str]:
    """Claim key → which single alternative reading would make it hold and what that would break."""
    try:
        text = resources.files("xr3model").joinpath(SENSITIVITY_FILE).read_text()
    except FileNotFoundError:
        return {}
    from io import StringIO
    s = pd.read_csv(StringIO(text))
    base = s[s.reading == "chosen"].set_index("key")
    kinds = {c.key: c.kind for c in CHECKS}
    out = {}
    alts = s[s.reading != "chosen"]
    for c in CHECKS:
        if c.kind == "consistency":
            out[c.key] = "the thesis's own arithmetic: no reading of ours enters"
        elif c.key not in base.index:
            out[c.key] = f"not computed ({c.study} takes minutes per run; see its chapter)"
    for key in base.index:
        if base.status.get(key) != "differs" or kinds.get(key) == "consistency":
            continue
        makes = alts[(alts.key == key) & (alts.status == "reproduced")]
        parts = []
        for _, m in makes.iterrows():
            other = alts[(alts.alternative == m.alternative)].set_index("key")
            broken = [k for k in base.index if base.status[k] == "reproduced" and other.status.get(k) != "reproduced"]
            by_kind = {kd: [k for k in broken if kinds.get(k) == kd] for kd in ("independent", "calibrated", "consistency")}
            ours = f" (ours {m.ours:.4g})" if np.isfinite(m.ours) else ""
            text = ", ".join(f"{len(v)} {kd}" for kd, v in by_kind.items() if v)
            first = (by_kind["independent"] + by_kind["calibrated"])[:4]
            parts.append(f"holds with {m.alternative}{ours}, which breaks " +
                         (f"{len(broken)} reproduced claims ({text}: {', '.join(first)}{' …' if len(broken) > 4 else ''})"
                          if broken else "no reproduced claim"))
        out[key] = "; ".join(parts) if parts else "no single documented alternative reading makes it hold"
    return out
