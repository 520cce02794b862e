"""Ch. V.E.1's non-linear mode, against our non-linear model with gapping in regular waves (study
``describing_function``)."""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.reductions import quoted, wave_runs_above_threshold

STUDY = "describing_function"


def lock_frequency(speed: float, ds, reading):
    """The frequency of the largest simulated pitch line (forced or self-excited) at ``speed`` over the runs
    with wave amplitude above 0.1 ft."""
    s, none = wave_runs_above_threshold(ds, speed, "this dataset")
    if s is None:
        return none
    forced, free = s.forced_deg.values.ravel(), s.free_deg.values.ravel()
    freq = np.where(forced >= free, s.omega_e.values.ravel(), s.free_rad_s.values.ravel())
    strongest = np.fmax(forced, free)
    if not np.any(np.isfinite(strongest)):
        return Result(float("nan"))
    return Result(float(freq[np.nanargmax(strongest)]), None, "the largest simulated pitch line (forced or "
                  "self-excited) over the runs with wave amplitude > 0.1 ft")


_OURS = "the thesis saw it in Loads and Motions; ours: our non-linear model with gapping"
_NL = statements.NONLINEAR_MODE

CHECKS = (
    Check("nonlinear.lock_10kts", _NL["lock_frequency"], STUDY, partial(lock_frequency, 10.0), note=_OURS),
    Check("nonlinear.lock_20kts", _NL["lock_frequency"], STUDY, partial(lock_frequency, 20.0), note=_OURS),
    Check("nonlinear.lock_30kts", _NL["lock_frequency"], STUDY, partial(lock_frequency, 30.0), note=_OURS),
    Check("nonlinear.relaxation_time", _NL["relaxation_time"], STUDY, partial(quoted, 2 * math.pi / 4.0),
          note="the period of 4 rad/s is 2π/4 = 1.57 s"),
)
