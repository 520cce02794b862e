"""Ch. VI.C.2: the linear pitch and pitch-rate spectra at 15 kts in ahead, cross and following seas, on the
thesis's 0.1 … 7.85 rad/s sweep, and the encounter frequencies of the observed wave (study ``pitch_spectra``)."""

from __future__ import annotations

from functools import partial

import numpy as np

from xr3model.params import FPS_PER_KNOT
from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.grids import G_THESIS, GRID_VI, GRID_VI_FOLLOWING, SPAN_VI, Axis, encounter
from xr3model.thesis.reductions import (
    curve,
    encounter_at,
    extrema,
    feature,
    flat_top,
    null,
    on_grid,
    quoted,
    resonance,
    sharp,
    significant_extrema,
    wavelength_at,
    width_3db,
)
from xr3model.thesis.tolerance import APPROX, DB_MARGIN, digits_interval, width_margin

STUDY = "pitch_spectra"
V15 = 15.0
AX_AHEAD = Axis(GRID_VI, "omega_e", V15, 180.0)
AX_CROSS = Axis(GRID_VI, "omega_e", V15, 90.0)
AX_FOLLOWING = Axis(GRID_VI_FOLLOWING, "omega_e", V15, 0.0)
#: The following sea's overrunning branch (ω_e < 0), down to the sweep's -40 rad/s end.
SPAN_OVERRUN = (-40.0, 0.0)
OVERRUN = 2


def falls_to(var, heading, target, axis, ds, reading):
    """On the thesis's grid, ``var`` falls from the sweep's bottom to ``target`` without a node deeper than 3 dB."""
    x, y = on_grid(ds, var, axis, SPAN_VI, db_factor=reading.db_factor, speed_kts=V15, heading_deg=heading)
    i = int(np.argmin(np.abs(x - target)))
    before = [e for e in extrema(x[:i + 1], y[:i + 1], "max") if e.prominence > DB_MARGIN]
    ok = y[0] > y[i] and not before
    return Result(y[0] - y[i], bool(ok), f"on the thesis's grid: {y[0] - y[i]:.1f} dB from {x[0]:.2g} to {x[i]:.3g} rad/s"
                  + (f"; a node deeper than 3 dB at {before[0].x:.3g}" if before else ""))


def no_nodes_or_nulls(var, heading, axis, span, at_resonance: float, ds, reading):
    """On the thesis's grid, no null or node deeper than 3 dB over ``span``, the resonance apart."""
    x, y = on_grid(ds, var, axis, span, db_factor=reading.db_factor, speed_kts=V15, heading_deg=heading)
    e = feature(ds, var, at_resonance, "max", "omega_e", span, db_factor=reading.db_factor, speed_kts=V15, heading_deg=heading)
    found = significant_extrema(x, y, exclude=at_resonance if e is None else e.x)
    return Result(float(len(found)), not found, "on the thesis's grid: " + (", ".join(
        f"{k} at {e.x:.3g} ({e.prominence:.1f} dB)" for k, e in found) or "none deeper than 3 dB"))


def sharper(var_a, head_a, target_a, var_b, head_b, target_b, ds, reading):
    """The resonance of ``var_a`` is narrower at 3 dB (relative to its frequency) than that of ``var_b``, by more
    than one step of the thesis's sweep (:func:`~xr3model.thesis.tolerance.width_margin`)."""
    db = reading.db_factor
    ea = feature(ds, var_a, target_a, "max", "omega_e", SPAN_VI, db_factor=db, speed_kts=V15, heading_deg=head_a)
    eb = feature(ds, var_b, target_b, "max", "omega_e", SPAN_VI, db_factor=db, speed_kts=V15, heading_deg=head_b)
    wa = width_3db(ds, var_a, ea.x, db_factor=db, speed_kts=V15, heading_deg=head_a)
    wb = width_3db(ds, var_b, eb.x, db_factor=db, speed_kts=V15, heading_deg=head_b)
    margin = width_margin(GRID_VI)
    return Result(wa / wb, wb - wa > margin, f"3 dB width {100 * wa:.2f} % against {100 * wb:.2f} % of the peak frequency; "
                  f"sharper only if narrower by more than one step of the thesis's sweep, {100 * margin:.2f} %")


def rise_onset(var, ds, reading):
    """Ahead, where the resonant rise of ``var`` starts: its lowest point from the sweep's bottom to the resonance
    near 4.26 rad/s (on the continuous curve)."""
    res = feature(ds, var, 4.26, "max", "omega_e", SPAN_VI, db_factor=reading.db_factor, speed_kts=V15, heading_deg=180.0)
    top = 4.26 if res is None else res.x
    x, y = curve(ds, var, SPAN_VI[0], top, db_factor=reading.db_factor, speed_kts=V15, heading_deg=180.0)
    i = int(np.argmin(y))
    return Result(float(x[i]), None, f"our {var.replace('_', ' ')} is lowest at {x[i]:.3g} rad/s below the resonance at "
                  f"{top:.3g} and rises from there ({y[0] - y[i]:+.1f} dB from {x[0]:.2g} to it)")


def no_peak_near_5_25(ds, reading):
    """Ahead, no pitch-rate peak near 5.25 rad/s other than the resonance at 4.26."""
    e = feature(ds, "pitch_rate", 5.25, "max", "omega_e", SPAN_VI, db_factor=reading.db_factor, speed_kts=V15, heading_deg=180.0)
    res = feature(ds, "pitch_rate", 4.26, "max", "omega_e", SPAN_VI, db_factor=reading.db_factor, speed_kts=V15, heading_deg=180.0)
    real = e is not None and (res is None or abs(e.x - res.x) > 1e-9)
    return Result(float(real), not real, "no peak within a quarter octave of 5.25 rad/s" if not real else f"peak at {e.x:.3g}")


def ahead_flat_top(ds, reading):
    """Ahead, a flat top spanning the thesis's grid points 3.9 and 4.26."""
    return flat_top(ds, reading, "pitch", AX_AHEAD, (3.9, 4.26), SPAN_VI, speed_kts=V15, heading_deg=180.0)


# --- following seas: the overrunning branch ---------------------------------------------------------------------
def _following_grid(ds, reading, var):
    return on_grid(ds, var, AX_FOLLOWING, SPAN_OVERRUN, OVERRUN, reading.db_factor, speed_kts=V15, heading_deg=0.0)


def _following_resonance(ds, reading, var):
    return feature(ds, var, -4.11, "max", "omega_e", SPAN_OVERRUN, OVERRUN, reading.db_factor, speed_kts=V15, heading_deg=0.0)


def following_rolloff(ds, reading):
    """From the branch's low-frequency end to -0.25 rad/s the pitch falls by more than 3 dB."""
    x, y = _following_grid(ds, reading, "pitch")
    i = int(np.argmin(np.abs(x + 0.25)))
    drop = y[0] - y[i]
    return Result(drop, drop > DB_MARGIN, f"on the thesis's grid: {drop:.1f} dB from {x[0]:.3g} to {x[i]:.3g} rad/s")


def following_flat(ds, reading):
    """Within 3 dB from about -0.25 to about -2.0 rad/s (each end moved inward by 10 %)."""
    x, y = _following_grid(ds, reading, "pitch")
    sel = (x >= -2.0 * (1 - APPROX)) & (x <= -0.25 * (1 + APPROX))
    spread = y[sel].max() - y[sel].min()
    return Result(spread, spread <= DB_MARGIN, f"on the thesis's grid: {spread:.1f} dB over {x[sel].max():.3g} … "
                  f"{x[sel].min():.3g} rad/s ({int(sel.sum())} points)")


def following_quiet(ds, reading):
    """No null or node deeper than 3 dB over the observed spectra's 0 … -7.85 rad/s, the resonance apart."""
    x, y = _following_grid(ds, reading, "pitch")
    sel = x >= -SPAN_VI[1]
    e = _following_resonance(ds, reading, "pitch")
    found = significant_extrema(x[sel], y[sel], exclude=-4.11 if e is None else e.x)
    return Result(float(len(found)), not found, "on the thesis's grid, 0 to -7.85 rad/s: " + (", ".join(
        f"{k} at {e.x:.3g} ({e.prominence:.1f} dB)" for k, e in found) or "none deeper than 3 dB"))


def following_rate_rises(ds, reading):
    """The pitch rate rises to its resonance without a null or node deeper than 3 dB."""
    x, y = _following_grid(ds, reading, "pitch_rate")
    e = _following_resonance(ds, reading, "pitch_rate")
    top = int(np.argmin(np.abs(x - (-4.11 if e is None else e.x))))
    found = significant_extrema(x[:top + 1], y[:top + 1], exclude=x[top])
    ok = y[top] > y[0] and not found
    return Result(y[top] - y[0], bool(ok), f"on the thesis's grid: {y[top] - y[0]:+.1f} dB from {x[0]:.3g} to the resonance "
                  f"at {x[top]:.3g}" + ("; " + ", ".join(f"{k} at {e.x:.3g}" for k, e in found) if found else ""))


def encounter_of_observed(quoted_rad_s: float, heading: float, ds, reading):
    """The thesis's encounter frequency of its observed wave: it holds if some ω_i that is 'approximately
    2.2' gives, by (V-8) at 15 kts, a value printing as the quoted one."""
    wi = np.linspace(2.2 * (1 - APPROX), 2.2 * (1 + APPROX), 4001)
    we = encounter(wi, V15, heading)
    lo, hi = digits_interval(quoted_rad_s, f"{quoted_rad_s:g}")
    ok = (we >= lo) & (we <= hi)
    detail = (f"(V-8) gives it for ω_i {wi[ok].min():.3f} … {wi[ok].max():.3f} rad/s" if ok.any()
              else "no ω_i within approximately 2.2 gives it")
    return Result(float(encounter(2.2, V15, heading)), bool(ok.any()), detail + f"; at exactly 2.2: "
                  f"{float(encounter(2.2, V15, heading)):.3f}")


SPECTRA = statements.SPECTRA_15KTS
_LESS_PROMINENT = "read as features of the linear curve, 'visible in the observed data, although less prominently'"

CHECKS = (
    # ---- ahead seas ------------------------------------------------------------------------------------
    Check("spectra.ahead_pitch_minimum", SPECTRA["ahead_pitch_minimum"], STUDY, partial(null, "pitch", 2.0, V15, span=SPAN_VI),
          axis=AX_AHEAD, note="'the linear model replicates the observed data in pitch almost precisely'"),
    Check("spectra.ahead_pitch_falls_to_minimum", SPECTRA["ahead_pitch_falls_to_minimum"], STUDY,
          partial(falls_to, "pitch", 180.0, 2.0, AX_AHEAD)),
    Check("spectra.ahead_pitch_flat_top", SPECTRA["ahead_pitch_flat_top"], STUDY, ahead_flat_top, feature="ahead pitch resonance"),
    Check("spectra.ahead_pitch_rate_peak", SPECTRA["ahead_pitch_rate_peak"], STUDY,
          partial(resonance, "pitch_rate", 4.26, V15, span=SPAN_VI), axis=AX_AHEAD),
    Check("spectra.ahead_pitch_rate_sharper", SPECTRA["ahead_pitch_rate_sharper"], STUDY,
          partial(sharper, "pitch_rate", 180.0, 4.26, "pitch", 180.0, 4.26)),
    Check("spectra.ahead_pitch_rate_rise", SPECTRA["ahead_pitch_rate_rise"], STUDY,
          partial(rise_onset, "pitch_rate"),
          note="the onset of the resonant rise: the pitch rate's lowest point below resonance (where our curve "
               "turns from falling to rising; a curve rising from lower down differs, it does not go unfound)"),
    Check("spectra.ahead_pitch_rate_no_peak_5_25", SPECTRA["ahead_pitch_rate_no_peak_5_25"], STUDY, no_peak_near_5_25),
    Check("spectra.ahead_no_nodes_or_nulls", SPECTRA["ahead_no_nodes_or_nulls"], STUDY,
          partial(no_nodes_or_nulls, "pitch", 180.0, AX_AHEAD, SPAN_VI, 4.26),
          note="pitch over the plotted 0.1 … 7.85 rad/s, the resonance apart"),
    Check("spectra.ahead_pitch_node_encounter", SPECTRA["ahead_pitch_node_encounter"], STUDY, partial(encounter_at, 3.15, V15),
          note="(V-8) at 3.15 rad/s, 15 kts"),
    # ---- cross seas ------------------------------------------------------------------------------------
    Check("spectra.cross_pitch_null", SPECTRA["cross_pitch_null"], STUDY, partial(null, "pitch", 3.5, V15, heading=90.0, span=SPAN_VI),
          axis=AX_CROSS, require=partial(sharp, "pitch", 3.5, V15, heading=90.0, span=SPAN_VI),
          note="'pronounced': deeper than 3 dB; k along the hull", feature="cross pitch null"),
    Check("spectra.cross_pitch_decreases", SPECTRA["cross_pitch_decreases"], STUDY, partial(falls_to, "pitch", 90.0, 3.5, AX_CROSS)),
    Check("spectra.cross_pitch_resonance", SPECTRA["cross_pitch_resonance"], STUDY,
          partial(resonance, "pitch", 4.26, V15, heading=90.0, span=SPAN_VI), axis=AX_CROSS),
    Check("spectra.cross_sharper_than_ahead", SPECTRA["cross_sharper_than_ahead"], STUDY,
          partial(sharper, "pitch", 90.0, 4.26, "pitch", 180.0, 4.26)),
    Check("spectra.cross_pitch_null_high_1", SPECTRA["cross_pitch_null_high_1"], STUDY,
          partial(null, "pitch", 5.25, V15, heading=90.0, span=SPAN_VI, kind="min"), axis=AX_CROSS, note=_LESS_PROMINENT),
    Check("spectra.cross_pitch_node_high", SPECTRA["cross_pitch_node_high"], STUDY,
          partial(null, "pitch", 6.0, V15, heading=90.0, span=SPAN_VI, kind="max"), axis=AX_CROSS, note=_LESS_PROMINENT),
    Check("spectra.cross_pitch_null_high_2", SPECTRA["cross_pitch_null_high_2"], STUDY,
          partial(null, "pitch", 7.0, V15, heading=90.0, span=SPAN_VI, kind="min"), axis=AX_CROSS, note=_LESS_PROMINENT),
    Check("spectra.cross_pitch_rate_null", SPECTRA["cross_pitch_rate_null"], STUDY,
          partial(null, "pitch_rate", 3.5, V15, heading=90.0, span=SPAN_VI), axis=AX_CROSS, feature="cross pitch null"),
    # ---- following seas --------------------------------------------------------------------------------
    Check("spectra.following_pitch_resonance", SPECTRA["following_pitch_resonance"], STUDY,
          partial(null, "pitch", -4.11, V15, heading=0.0, span=SPAN_OVERRUN, kind="max", branch=OVERRUN), axis=AX_FOLLOWING,
          note="the pitch resonance on the overrunning branch (ω_e < 0)"),
    Check("spectra.following_sharp_rolloff", SPECTRA["following_sharp_rolloff"], STUDY, following_rolloff,
          note="the overrunning branch, from its low-frequency end to -0.25 rad/s: a fall of more than 3 dB"),
    Check("spectra.following_flat", SPECTRA["following_flat"], STUDY, following_flat,
          note="within 3 dB from about -0.25 to about -2.0 (each end moved inward by 10 %)"),
    Check("spectra.following_no_nodes_or_nulls", SPECTRA["following_no_nodes_or_nulls"], STUDY, following_quiet,
          note="'this frequency range': the observed spectra's 0 … 7.85 rad/s"),
    Check("spectra.following_pitch_rate_increasing", SPECTRA["following_pitch_rate_increasing"], STUDY, following_rate_rises),
    Check("spectra.following_max_encounter", SPECTRA["following_max_encounter"], STUDY,
          partial(quoted, G_THESIS / (4 * FPS_PER_KNOT * V15)), note="G/(4V) (V-23)"),
    Check("spectra.following_min_encounter", SPECTRA["following_min_encounter"], STUDY,
          partial(encounter_at, 7.85, V15, heading_deg=0.0), note="(V-8) at the sweep's top, ω_i = 7.85"),
    Check("spectra.observed_wavelength", SPECTRA["observed_wavelength_ft"], STUDY, partial(wavelength_at, 2.2),
          note="(V-6) at 2.2 rad/s; a 6 ft wave is 5.8 rad/s"),
    *(Check(f"spectra.{key}", SPECTRA[key], STUDY, partial(encounter_of_observed, quoted_rad_s, heading),
            criterion=f"(V-8) of some ω_i in approximately 2.2 (±10 %) prints as {quoted_rad_s:g} (digits)")
      for key, quoted_rad_s, heading in (("observed_wave_ahead", 6.2, 180.0), ("observed_wave_cross", 2.2, 90.0),
                                         ("observed_wave_following", -1.8, 0.0))),
)
