"""Ch. V.E.1, ahead seas (Figs 17, 19, 21): the resonances, nulls and roll-offs of heave and pitch at 10, 20
and 30 kts on the thesis's 51-point sweep, and the heave nulls against incident frequency (study
``bode_ahead``)."""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from xr3model.series import slope_per_octave
from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.grids import G_THESIS, GRID_V, SPAN_V, ahead_axis, omega_i_range
from xr3model.thesis.reductions import (
    curve,
    encounter_at,
    extrema,
    feature,
    flat_top,
    incident_at,
    null,
    on_grid,
    quoted,
    resonance,
    sharp,
    wavelength_at,
)
from xr3model.thesis.tolerance import DB_MARGIN, PROMINENCE_WINDOW, SLOPE_MARGIN_DB_PER_OCTAVE

STUDY = "bode_ahead"
AHEAD = dict(heading_deg=180.0)
NO_LM = "needs Booth's Loads and Motions frequency-response data, which the thesis only plots"
#: The thesis's linear pitch resonance at each speed (ch. V.E.1).
PITCH_RESONANCE = {10.0: 3.39, 20.0: 5.0, 30.0: 6.46}


def _resonance(ds, reading, var, target, speed):
    return feature(ds, var, target, "max", "omega_e", SPAN_V, db_factor=reading.db_factor, speed_kts=speed, **AHEAD)


def rolloff(var, target, speed, ds, reading):
    """dB per octave above the resonance near ``target``: least squares over 1.5 to 3 times our resonance."""
    e = _resonance(ds, reading, var, target, speed)
    if e is None:
        return Result(float("nan"))
    x, y = curve(ds, var, 1.5 * e.x, 3.0 * e.x, db_factor=reading.db_factor, speed_kts=speed, **AHEAD)
    detail = f"least squares over {1.5 * e.x:.3g} … {3 * e.x:.3g} rad/s (1.5 to 3 × our resonance)"
    xw, yw = curve(ds, var, *SPAN_V, db_factor=reading.db_factor, speed_kts=speed, **AHEAD)
    nulls = [n for n in extrema(xw, yw, "min") if n.prominence > DB_MARGIN and 1.5 * e.x <= n.x <= 3.0 * e.x]
    if nulls:
        below = x < nulls[0].x / PROMINENCE_WINDOW
        if below.sum() > 3:
            detail += (f"; it holds the null at {nulls[0].x:.3g}: below it, to {nulls[0].x / PROMINENCE_WINDOW:.3g}, "
                       f"the slope is {slope_per_octave(x[below], y[below], 0, np.inf):.1f}")
    return Result(slope_per_octave(x, y, 1.5 * e.x, 3.0 * e.x), None, detail)


def steeper_from_peak(ds, reading):
    """At 20 kts the pitch falls faster from its peak to 1.5 × than from 1.5 × to 3 ×."""
    e = _resonance(ds, reading, "pitch", 5.0, 20.0)
    x, y = curve(ds, "pitch", e.x, 3.0 * e.x, db_factor=reading.db_factor, speed_kts=20.0, **AHEAD)
    first, then = slope_per_octave(x, y, e.x, 1.5 * e.x), slope_per_octave(x, y, 1.5 * e.x, 3.0 * e.x)
    return Result(first - then, first < then - SLOPE_MARGIN_DB_PER_OCTAVE,
                  f"{first:.1f} dB/octave from the peak to 1.5×, then {then:.1f} (steeper: by more than 3 dB/octave)")


def heave_shallower(ds, reading):
    """At 30 kts heave rolls off less steeply than pitch."""
    h, p = rolloff("heave", 6.45, 30.0, ds, reading).value, rolloff("pitch", 6.46, 30.0, ds, reading).value
    return Result(h - p, abs(h) < abs(p) - SLOPE_MARGIN_DB_PER_OCTAVE,
                  f"heave {h:.1f}, pitch {p:.1f} dB/octave (more shallowly: by more than 3 dB/octave)")


def pitch_decreases_below(ds, reading):
    """At each speed, on the thesis's grid, the pitch falls by at most 3 dB from 1 rad/s to a minimum in the octave
    below the resonance."""
    notes, ok = [], True
    speeds = [float(v) for v in np.atleast_1d(ds.speed_kts.values)] if "speed_kts" in ds.coords else []
    for v in PITCH_RESONANCE:
        if v not in speeds:
            continue
        e = _resonance(ds, reading, "pitch", PITCH_RESONANCE[v], v)
        x, y = on_grid(ds, "pitch", ahead_axis(v), (1.0, e.x), db_factor=reading.db_factor, speed_kts=v, **AHEAD)
        i = int(np.argmin(y))
        drop = y[0] - y[i]
        good = 0 < drop <= DB_MARGIN and x[i] >= e.x / 2
        ok &= bool(good)
        notes.append(f"{v:g} kts: falls {drop:.2f} dB to {x[i]:.3g} rad/s (resonance {e.x:.3g})")
    return Result(float(ok), ok, "; ".join(notes))


def pitch_peak_smaller(v_hi, v_lo, ds, reading):
    """The pitch resonance is lower at ``v_hi`` than at ``v_lo``."""
    a = _resonance(ds, reading, "pitch", PITCH_RESONANCE[v_hi], v_hi).y
    b = _resonance(ds, reading, "pitch", PITCH_RESONANCE[v_lo], v_lo).y
    return Result(a - b, a < b - DB_MARGIN, f"pitch peak {a:.2f} dB at {v_hi:g} kts, {b:.2f} dB at {v_lo:g} kts "
                  "(smaller: by more than 3 dB)")


def pitch_flattening(ds, reading):
    """At 20 kts a flat top spanning the thesis's grid points 4.68 and 5.0."""
    return flat_top(ds, reading, "pitch", ahead_axis(20.0), (4.68, 5.0), SPAN_V, speed_kts=20.0, **AHEAD)


def grid_interval(ds, reading):
    """The 51-point grid's largest interval is below 0.1 rad/s."""
    steps = np.diff(GRID_V.points())
    return Result(float(steps.max()), bool(steps.max() < 0.1),
                  f"the 51-point grid's intervals run from {steps.min():.3f} to {steps.max():.3f} rad/s")


def heave_vs_lm_spread(ds, reading):
    """The one heave difference against Loads and Motions, quoted five times: 11, 15, 12, 12, 15 dB."""
    quoted_db = (11.0, 15.0, 12.0, 12.0, 15.0)
    return Result(max(quoted_db) - min(quoted_db), False, "11 (V.E.1), 15 (V.E.1.a), 12 'as at 10 kts' (V.E.1.b), 12 "
                  "(V.E.1.c), 15 (VII.B) dB")


AHEAD_CLAIMS, NULL_CLAIMS = statements.AHEAD, statements.NULLS
_SHARP = "'very sharp' / 'characteristic' / 'distinctly visible': deeper than 3 dB"
_SHALLOW = ("'shallow' is taken against the very sharp null at 8.36 (no depth bound): ch. V.E.1.d calls the same null, "
            "L/λ = 1/4, distinct")
#: The heave nulls against incident frequency (key, ω_i, the speeds whose run reaches it).
_HEAVE_NULLS_OMEGA_I = (("heave_null_n1", 3.14, (10.0, 20.0, 30.0)), ("heave_null_n2", 4.4, (10.0, 20.0)),
                        ("heave_null_n3", 5.38, (10.0,)), ("heave_null_n2_alt", 4.46, (10.0,)),
                        ("heave_null_n3_alt", 5.58, (10.0,)))

CHECKS = (
    # ---- the resonances ---------------------------------------------------------------------------------
    *(Check(f"ahead.{key}", AHEAD_CLAIMS[key], STUDY, partial(resonance, var, target, v), axis=ahead_axis(v),
            feature=f"{var} resonance {v:g} kts")
      for key, var, target, v in (("heave_peak_10kts", "heave", 3.39, 10.0), ("heave_peak_30kts", "heave", 6.45, 30.0),
                                  ("heave_peak_30kts_alt", "heave", 6.46, 30.0), ("pitch_peak_10kts", "pitch", 3.39, 10.0),
                                  ("pitch_resonance_20kts", "pitch", 5.0, 20.0), ("pitch_peak_30kts", "pitch", 6.46, 30.0))),
    Check("ahead.pitch_flattening_20kts", AHEAD_CLAIMS["pitch_flattening_20kts"], STUDY, pitch_flattening,
          feature="pitch resonance 20 kts", note="a flat top spanning the thesis's grid points 4.68 and 5.0"),
    Check("ahead.pitch_decreases_below_resonance", AHEAD_CLAIMS["pitch_decreases_below_resonance"], STUDY, pitch_decreases_below,
          note="at each speed: on the thesis's grid, a fall of at most 3 dB from 1 rad/s to a minimum in the octave below the resonance"),
    Check("ahead.pitch_smaller_20_than_10kts", AHEAD_CLAIMS["pitch_smaller_20_than_10kts"], STUDY, partial(pitch_peak_smaller, 20.0, 10.0)),
    Check("ahead.pitch_smaller_30_than_20kts", AHEAD_CLAIMS["pitch_smaller_30_than_20kts"], STUDY, partial(pitch_peak_smaller, 30.0, 20.0)),
    # ---- the nulls -------------------------------------------------------------------------------------
    Check("ahead.heave_shallow_null_10kts", AHEAD_CLAIMS["heave_shallow_null_10kts"], STUDY, partial(null, "heave", 3.0, 10.0),
          axis=ahead_axis(10.0), note=_SHALLOW),
    Check("ahead.heave_null_10kts", AHEAD_CLAIMS["heave_null_10kts"], STUDY, partial(null, "heave", 8.36, 10.0), axis=ahead_axis(10.0),
          require=partial(sharp, "heave", 8.36, 10.0), note=_SHARP),
    Check("ahead.heave_null_20kts", AHEAD_CLAIMS["heave_null_20kts"], STUDY, partial(null, "heave", 14.0, 20.0), axis=ahead_axis(20.0),
          require=partial(sharp, "heave", 14.0, 20.0), note=_SHARP),
    Check("ahead.heave_null_30kts", AHEAD_CLAIMS["heave_null_30kts"], STUDY, partial(null, "heave", 20.0, 30.0), axis=ahead_axis(30.0)),
    Check("ahead.pitch_null_10kts", AHEAD_CLAIMS["pitch_null_10kts"], STUDY, partial(null, "pitch", 11.54, 10.0), axis=ahead_axis(10.0),
          require=partial(sharp, "pitch", 11.54, 10.0), note=_SHARP),
    Check("ahead.pitch_null_20kts", AHEAD_CLAIMS["pitch_null_20kts"], STUDY, partial(null, "pitch", 20.0, 20.0), axis=ahead_axis(20.0)),
    # ---- the roll-offs ---------------------------------------------------------------------------------
    Check("ahead.pitch_rolloff_20kts", AHEAD_CLAIMS["pitch_rolloff_20kts"], STUDY, partial(rolloff, "pitch", 5.0, 20.0)),
    Check("ahead.pitch_steeper_from_peak_20kts", AHEAD_CLAIMS["pitch_steeper_from_peak_20kts"], STUDY, steeper_from_peak),
    Check("ahead.pitch_rolloff_30kts", AHEAD_CLAIMS["pitch_rolloff_30kts"], STUDY, partial(rolloff, "pitch", 6.46, 30.0)),
    Check("ahead.heave_rolloff_30kts", AHEAD_CLAIMS["heave_rolloff_30kts"], STUDY, partial(rolloff, "heave", 6.45, 30.0)),
    Check("ahead.heave_shallower_30kts", AHEAD_CLAIMS["heave_shallower_30kts"], STUDY, heave_shallower),
    # ---- against Loads and Motions and Aerojet --------------------------------------------------------------
    *(Check(f"ahead.{key}", AHEAD_CLAIMS[key], STUDY, None, note=NO_LM)
      for key in ("heave_vs_lm_db", "pitch_vs_lm_db", "pitch_vs_lm_10kts_db", "heave_vs_lm_10kts_db", "pitch_vs_lm_20kts_db",
                  "heave_vs_lm_20kts_db", "pitch_vs_lm_30kts_db", "heave_vs_lm_30kts_db", "sharper_than_lm")),
    *(Check(f"ahead.{key}", AHEAD_CLAIMS[key], STUDY, partial(null, var, target, v, kind=kind),
            note="ours: the same feature of the linear model")
      for key, var, target, v, kind in (("lm_heave_peak_10kts", "heave", 3.39, 10.0, "max"),
                                        ("lm_heave_peak_30kts", "heave", 6.45, 30.0, "max"),
                                        ("lm_pitch_peak_10kts", "pitch", 3.39, 10.0, "max"),
                                        ("lm_pitch_flattening_20kts", "pitch", 5.0, 20.0, "max"),
                                        ("lm_pitch_null_10kts", "pitch", 11.54, 10.0, "min"),
                                        ("aerojet_pitch_null_10kts", "pitch", 11.54, 10.0, "min"))),
    # ---- the thesis's own arithmetic ------------------------------------------------------------------------
    Check("ahead.grid_interval", AHEAD_CLAIMS["grid_interval"], STUDY, grid_interval, criterion="largest interval < 0.1 rad/s (words)"),
    Check("ahead.heave_null_omega_i_10kts", AHEAD_CLAIMS["heave_null_omega_i_10kts"], STUDY, partial(incident_at, 8.36, 10.0),
          note="(V-8) inverted at 8.36 rad/s, 10 kts"),
    Check("ahead.heave_null_wavelength_10kts", AHEAD_CLAIMS["heave_null_wavelength_10kts"], STUDY, partial(wavelength_at, 3.15),
          note="(V-6) at 3.15 rad/s"),
    Check("ahead.heave_null_omega_i_20kts", AHEAD_CLAIMS["heave_null_omega_i_20kts"], STUDY, partial(incident_at, 14.0, 20.0),
          note="(V-8) inverted at 14 rad/s, 20 kts"),
    Check("ahead.heave_null_wavelength_20kts", AHEAD_CLAIMS["heave_null_wavelength_20kts"], STUDY,
          partial(wavelength_at, incident_at(14.0, 20.0, None, None)), note="(V-6) at the ω_i of 14 rad/s, 20 kts"),
    Check("ahead.heave_null_encounter_30kts", AHEAD_CLAIMS["heave_null_encounter_30kts"], STUDY,
          partial(encounter_at, math.sqrt(2 * math.pi * G_THESIS / 20.0), 30.0),
          note="(V-8) at 30 kts of the 20 ft wave, ω_i = (2πG/20)^½"),
    Check("ahead.null_wavelength_n2", AHEAD_CLAIMS["null_wavelength_n2"], STUDY, partial(wavelength_at, 4.46), note="(V-6) at 4.46"),
    Check("ahead.null_wavelength_n3", AHEAD_CLAIMS["null_wavelength_n3"], STUDY, partial(wavelength_at, 5.58), note="(V-6) at 5.58"),
    Check("ahead.lm_null_three_halves", AHEAD_CLAIMS["lm_null_three_halves"], STUDY, partial(quoted, 6.0 / 4.0), note="6.0 / 4.0"),
    Check("ahead.heave_vs_lm_consistent", AHEAD_CLAIMS["heave_vs_lm_consistent"], STUDY, heave_vs_lm_spread,
          note="one heave difference, quoted five times"),
    # ---- ch. V.E.1: the heave nulls against incident frequency, in every run that reaches them ---------------
    *(Check(f"nulls.{key}_{int(v)}kts", NULL_CLAIMS[key], STUDY,
            partial(null, "heave", target, v, coord="omega_i", span=omega_i_range(v)), axis=ahead_axis(v, "omega_i"),
            require=partial(sharp, "heave", target, v, coord="omega_i"),
            feature=f"heave null n={key[len('heave_null_n')]} {v:g} kts", note="'quite sharp': deeper than 3 dB")
      for key, target, speeds in _HEAVE_NULLS_OMEGA_I for v in speeds),
)
