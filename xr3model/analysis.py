"""Small reductions of computed series: where a quantity changes sign, how fast it oscillates."""

from __future__ import annotations

import numpy as np


def zero_crossings(x, y) -> np.ndarray:
    """The x at which y changes sign, by linear interpolation between samples (NaNs skipped)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    x, y = x[ok], y[ok]
    i = np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]
    return x[i] - y[i] * (x[i + 1] - x[i]) / (y[i + 1] - y[i])


def crossing_frequency(time_s, y) -> float:
    """Angular frequency π / (mean half period) from the zero crossings of an oscillation y(t);
    NaN with fewer than two crossings."""
    t = zero_crossings(time_s, y)
    return float(np.pi / np.mean(np.diff(t))) if len(t) > 1 else float("nan")
