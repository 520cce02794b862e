"""Ch. V.E.1's non-linear mode (Loads and Motions' pitch locked near 4 rad/s), against the locking atlas of our
non-linear model (study ``locking_atlas``): another model's observation beside our model's finding."""

from __future__ import annotations

from functools import partial

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.reductions import wave_runs_above_threshold

STUDY = "locking_atlas"
_NL = statements.NONLINEAR_MODE


def locked_frequency(speed: float, ds, reading):
    """The frequency (p/q) ω_e at which the cycle runs in the locked run nearest the thesis's 4 rad/s, over the runs
    at ``speed`` above ch. V.E.1's amplitude threshold; NaN where no such run is locked."""
    s, none = wave_runs_above_threshold(ds, speed, "this atlas")
    if s is None:
        return none
    target = _NL["lock_frequency"].value
    # the regime's code from the dataset's own flags (importing xr3model.nonlinear here would make every study's
    # digest depend on the non-linear model: the checks are imported by every chapter's report)
    locked = (s.la_regime == ds.la_regime.attrs["flag_meanings"].split().index("locked")).values
    freq = (s.la_rho * s.omega_e).values[locked]
    if not freq.size:
        return Result(float("nan"), None, f"no locked run at {speed:g} kts above the amplitude threshold in this atlas")
    best = freq[np.argmin(np.abs(freq - target))]
    return Result(float(best), None, f"of {locked.sum()} locked runs above the amplitude threshold, the cycle frequency "
                  f"(p/q) ω_e nearest {target:g} rad/s")


_OURS = "the thesis saw it in Loads and Motions; ours: the locking atlas of our non-linear model with gapping"

CHECKS = (
    Check("locking.lock_10kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 10.0), note=_OURS),
    Check("locking.lock_20kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 20.0), note=_OURS),
    Check("locking.lock_30kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 30.0), note=_OURS),
)
