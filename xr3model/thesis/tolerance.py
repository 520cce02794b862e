"""The tolerance classes: how exactly a thesis number is known, from how the thesis got it (its printed digits,
its frequency grid, its words), each written once with its derivation (:data:`TOLERANCE_CLASSES`), and the
margins its words carry (ch. V.E.1.a: "agrees fairly well, within 3 dB")."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.grids import Axis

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
#: Yes/no comparisons carry a margin from the source (issue 25, item 5), written once:
#: a level is *smaller* (*lower*) than another by more than DB_MARGIN (within 3 dB the thesis calls two curves in
#: agreement); a slope is *steeper* (*more shallow*) by more than DB_MARGIN per octave (3 dB over the octave a
#: slope is fitted on); a resonance is *sharper* (*markedly peaked* against *relatively flat*) when its 3 dB width
#: is narrower by more than one step of the sweep the thesis saw it on (:func:`width_margin`: its 3 dB points are
#: grid points, so a width is known to one step), e.g. a width ratio of 0.99995 is not "sharper".
SLOPE_MARGIN_DB_PER_OCTAVE = DB_MARGIN


def width_margin(grid) -> float:
    """One step of a 51-point sweep in ln ω: the resolution of a relative 3 dB width seen on it."""
    return 2 * grid.half_step


#: Where a feature is looked for: within a quarter octave of the thesis's number (wider than every
#: tolerance band; nearer features of the same kind cannot be confused with it).
SEARCH = 2 ** 0.25
#: The window of a null's or node's depth: the highest (lowest) point within half an octave on each side.
PROMINENCE_WINDOW = 2 ** 0.5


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
                   "them, and its digits' interval is widened by half a step. A null or peak of our model located on the sweep "
                   "is judged as the thesis's grid printed it (issue 25): our response sampled at the same grid points, "
                   "the extremum the samples show (deeper than the 3 dB margin, else the grid shows none), its grid "
                   "point printed truncated as the printout did and compared digit for digit (a number no grid point "
                   "prints: our grid point must be one of the two either side); the continuous curve's value is "
                   "shown beside it and the band above describes it."),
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
                   "0 < ζ < 0.1; 'significantly' more than 10 %; 'smaller' (a level) by more than 3 dB; 'steeper' or "
                   "'more shallowly' (a slope) by more than 3 dB per octave; 'sharper' or 'markedly peaked' (a 3 dB width) "
                   "narrower by more than one step of the sweep, whose grid points bound what the thesis saw of it. Shape statements are judged on our response "
                   "sampled at the thesis's own grid points (what the thesis could see); locations on the "
                   "continuous response with the grid's half step."),
)}
