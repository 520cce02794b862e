"""Ch. IV.C: the step run at the listing's conditions (33 ft/s, its own trim iteration), linear against Loads
and Motions (the listing's LDI, TH1 table) and against our non-linear model (study ``time_validation``)."""

from __future__ import annotations

from functools import partial

import numpy as np

from xr3model.series import crossing_frequency, decay, half_cycles
from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.tolerance import APPROX, SIGNIFICANT

STUDY = "time_validation"
NO_LM_SERIES = "the listing prints no Loads and Motions P̄b or C.G.-acceleration series (only LDI, TH1)"


def listing_series(ds, var, model="linear"):
    """The listing run's ``var`` (of ``model`` where it has one)."""
    v = ds[f"listing_{var}"]
    return v.sel(model=model) if "model" in v.dims else v


def largest(var: str, ds, reading, per: float = 1.0) -> float:
    """The largest |``var``| of the linear run, divided by ``per`` (100: a percentage as a fraction)."""
    return float(np.nanmax(np.abs(listing_series(ds, var).values))) / per


def pitch_rate_frequency(model: str, ds, reading) -> float:
    """2π / the mean full period between zero crossings of the pitch rate about its drift (ch. IV.C); ``model``
    "linear", or "lm" for d TH1/dt of the listing's Loads and Motions table."""
    t = ds["listing_omega_deg_s"].time_s.values
    y = listing_series(ds, "omega_deg_s", model).values if model != "lm" else listing_series(ds, "lm_omega_deg_s").values
    return crossing_frequency(t, y, about_drift=True)


def pitch_less_damped(ds, reading):
    """The linear pitch rate decays significantly less than Loads and Motions'."""
    t = listing_series(ds, "omega_deg_s").time_s.values
    lin = decay(t, listing_series(ds, "omega_deg_s").values)
    lm = decay(t, listing_series(ds, "lm_omega_deg_s").values)
    return Result(lin / lm, lin > (1 + SIGNIFICANT) * lm, f"pitch rate, last over first swing between half cycles: "
                  f"linear {lin:.3g}, Loads and Motions {lm:.3g}")


def pitch_greater(ds, reading):
    """The linear pitch oscillation is significantly greater than Loads and Motions'."""
    t = listing_series(ds, "theta_deg").time_s.values
    a = np.abs(np.diff(half_cycles(t, listing_series(ds, "theta_deg").values))).max() / 2
    b = np.abs(np.diff(half_cycles(t, listing_series(ds, "lm_theta_deg").values))).max() / 2
    return Result(a / b, a > (1 + SIGNIFICANT) * b, f"largest pitch oscillation (half a swing) about the drift: "
                  f"linear {a:.4f}°, Loads and Motions {b:.4f}°")


def _pitch_runs(ds):
    return (("linear", listing_series(ds, "theta_deg").values),
            ("Loads and Motions", listing_series(ds, "lm_theta_deg").values))


def pitch_initial_down(ds, reading):
    """Both runs first pitch down."""
    out = []
    for name, y in _pitch_runs(ds):
        d = y[np.isfinite(y)] - y[0]
        first = d[np.nonzero(np.abs(d) > 1e-9)[0][0]] if np.any(np.abs(d) > 1e-9) else 0.0
        out.append((name, first < 0))
    return Result(float(all(o for _, o in out)), all(o for _, o in out),
                  ", ".join(f"{n}: first move {'down' if o else 'up'}" for n, o in out))


def pitch_decays_lower(ds, reading):
    """Both runs end below their initial pitch."""
    out = []
    for name, y in _pitch_runs(ds):
        y = y[np.isfinite(y)]
        out.append((name, y[-1] < y[0], y[-1] - y[0]))
    return Result(float(all(o for _, o, _ in out)), all(o for _, o, _ in out),
                  ", ".join(f"{n}: {d:+.4f}° at the end" for n, _, d in out))


def draft_linear(ds, reading):
    """The linear draft within parts per thousand of our non-linear model's."""
    e = float(np.nanmax(np.abs(listing_series(ds, "err_nl_draft_pct").values))) / 100
    return Result(e, e < 1e-2, f"linear against our non-linear model: largest draft error {1000 * e:.3g} parts per thousand")


def draft_tends_lower(ds, reading):
    """The linear draft changes less (ends lower) than Loads and Motions'."""
    lin, lm = listing_series(ds, "draft_in").values, listing_series(ds, "lm_draft_in").values
    ok = np.isfinite(lm)
    d_lin, d_lm = lin[ok][-1] - lin[0], lm[ok][-1] - lm[0]
    return Result(d_lin - d_lm, d_lin < d_lm, f"change over the run: linear {d_lin:+.4f} in, Loads and Motions {d_lm:+.4f} in")


def pitch_rate_ratio(ds, reading):
    """'A pitch rate of approximately twice the magnitude' (Fig 11, two curves): the linear run's pitch rate against
    d TH1/dt of Loads and Motions by three measures of magnitude over the times both print: the largest |ω|,
    the peak-to-peak swing and the RMS about the mean.  It holds when each is approximately 2 (±10 %); the
    value is the ratio of the largest values."""
    lin, lm = listing_series(ds, "omega_deg_s").values, listing_series(ds, "lm_omega_deg_s").values
    ok = np.isfinite(lin) & np.isfinite(lm)
    a, b = lin[ok], lm[ok]
    ratios = {"largest |ω|": np.abs(a).max() / np.abs(b).max(), "peak to peak": np.ptp(a) / np.ptp(b),
              "RMS about the mean": np.std(a) / np.std(b)}
    holds = all(abs(r / 2.0 - 1) <= APPROX for r in ratios.values())
    return Result(float(ratios["largest |ω|"]), bool(holds), "linear over Loads and Motions: " + ", ".join(
        f"{k} {v:.2f}" for k, v in ratios.items()) + " (each approximately 2, ±10 %?)")


_RUN = "ours: the linear model run as the listing, at 33 ft/s from its own trim iteration"
PITCH, TIME_CLAIMS = statements.PITCH_FREQUENCY, statements.TIME_DOMAIN

CHECKS = (
    Check("step.pitch_rate_frequency", PITCH["step_linear"], STUDY, partial(pitch_rate_frequency, "linear"),
          note=_RUN + "; 2π / mean full period between zero crossings of ω(t)"),
    Check("step.lm_pitch_rate_frequency", PITCH["step_lm"], STUDY, partial(pitch_rate_frequency, "lm"),
          note="the same reduction on the Loads and Motions pitch rate, d TH1/dt of the listing's table"),
    *(Check(f"step.{key}", TIME_CLAIMS[key], STUDY, None, note=NO_LM_SERIES)
      for key in ("pbbar_error", "pbbar_greater_reduction", "pbbar_more_damped", "pbbar_pitch_coupling",
                  "pbbar_lm_tends_higher", "z2dot_overshoot")),
    Check("step.draft_linear", TIME_CLAIMS["draft_linear"], STUDY, draft_linear,
          note="'very well': within the paragraph's 'parts per thousand' (< 1 %)"),
    Check("step.draft_tends_lower", TIME_CLAIMS["draft_tends_lower"], STUDY, draft_tends_lower, note=_RUN),
    Check("step.draft_error", TIME_CLAIMS["draft_error"], STUDY, partial(largest, "err_lm_draft_pct", per=100), note=_RUN),
    Check("step.pitch_rate_ratio", TIME_CLAIMS["pitch_rate_ratio"], STUDY, pitch_rate_ratio,
          criterion="largest |ω|, peak-to-peak and RMS ratios each approximately 2 (±10 %)",
          note=_RUN + "; linear ω against d TH1/dt"),
    Check("step.pitch_less_damped", TIME_CLAIMS["pitch_less_damped"], STUDY, pitch_less_damped, note=_RUN),
    Check("step.pitch_greater", TIME_CLAIMS["pitch_greater"], STUDY, pitch_greater, note=_RUN),
    Check("step.pitch_initial_down", TIME_CLAIMS["pitch_initial_down"], STUDY, pitch_initial_down, note=_RUN),
    Check("step.pitch_decays_lower", TIME_CLAIMS["pitch_decays_lower"], STUDY, pitch_decays_lower, note=_RUN),
    Check("step.pitch_error", TIME_CLAIMS["pitch_error"], STUDY, partial(largest, "err_lm_theta_pct", per=100), note=_RUN),
)
