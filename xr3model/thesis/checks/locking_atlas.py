"""Ch. V.E.1's non-linear mode (Loads and Motions' pitch locked near 4 rad/s), against the locking atlas of our
non-linear model (study ``locking_atlas``): another model's observation beside our model's finding."""

from __future__ import annotations

from functools import partial

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result

STUDY = "locking_atlas"
#: The runs counted: wave amplitude above 0.1 ft (the thesis: "for wave amplitudes greater than .1 ft").
AMPLITUDE_FT = 0.1
#: Regime code of a locked run (``xr3model.nonlinear.locking.LOCKED``).
LOCKED = 0


def locked_frequency(speed: float, ds, reading):
    """The frequency (p/q) ω_e at which the cycle runs in the locked run nearest 4 rad/s, over the runs at
    ``speed`` with wave amplitude above 0.1 ft; NaN where no such run is locked."""
    speeds = [float(v) for v in np.atleast_1d(ds.speed_kts.values)] if "speed_kts" in ds.coords else []
    if speed not in speeds or not np.any(ds.amplitude_ft > AMPLITUDE_FT):
        return Result(float("nan"), None, f"no run at {speed:g} kts with amplitude > 0.1 ft in this atlas")
    s = ds.sel(speed_kts=speed).where(ds.amplitude_ft > AMPLITUDE_FT, drop=True)
    locked = (s.la_regime == LOCKED).values
    freq = (s.la_rho * s.omega_e).values[locked]
    if not freq.size:
        return Result(float("nan"), None, f"no locked run at {speed:g} kts with amplitude > 0.1 ft in this atlas")
    best = freq[np.argmin(np.abs(freq - 4.0))]
    return Result(float(best), None, f"of {locked.sum()} locked runs (amplitude > 0.1 ft), the cycle frequency (p/q) ω_e "
                  "nearest 4 rad/s")


_OURS = "the thesis saw it in Loads and Motions; ours: the locking atlas of our non-linear model with gapping"
_NL = statements.NONLINEAR_MODE

CHECKS = (
    Check("locking.lock_10kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 10.0), note=_OURS),
    Check("locking.lock_20kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 20.0), note=_OURS),
    Check("locking.lock_30kts", _NL["lock_frequency"], STUDY, partial(locked_frequency, 30.0), note=_OURS),
)
