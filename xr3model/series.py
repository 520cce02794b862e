"""Small reductions of computed series: where a quantity changes sign, how fast it oscillates."""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize_scalar


def sign_changes(x, y):
    """Where y changes sign between two neighbouring samples: (the x of each change by linear interpolation,
    whether y rises through zero there, the index of the sample before it).  Samples exactly zero are no
    sign of their own (see :func:`zero_crossings`)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    s = np.sign(y)
    i = np.nonzero(s[:-1] * s[1:] < 0)[0]
    return x[i] - y[i] * (x[i + 1] - x[i]) / (y[i + 1] - y[i]), s[i + 1] > 0, i


def zero_crossings(x, y) -> np.ndarray:
    """The x at which y changes sign, by linear interpolation between samples (NaNs skipped).

    A sign change through samples that are exactly zero counts once, at the middle of the zero run;
    a series that starts or ends at zero (a rate at trim) does not cross there."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    x, y = x[ok], y[ok]
    s = np.sign(y)
    found = list(sign_changes(x, y)[0])
    nonzero = np.nonzero(s)[0]
    for a, b in zip(nonzero[:-1], nonzero[1:]):
        if b > a + 1 and s[a] * s[b] < 0:               # zeros strictly between opposite signs
            found.append((x[a + 1] + x[b - 1]) / 2)
    return np.sort(np.array(found, dtype=float))


def detrended(t, y):
    """(t, y − its least-squares straight line), the NaNs dropped: the oscillation about a slow drift."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    return t, y - np.polyval(np.polyfit(t, y, 1), t)


def crossing_frequency(time_s, y, about_drift: bool = False) -> float:
    """Angular frequency of an oscillation y(t) from its zero crossings: π / (mean half period); NaN with
    fewer than two crossings.

    ``about_drift``: the oscillation about its least-squares straight line (:func:`detrended`), measured as
    2π over the mean full period between successive crossings in the same direction (what is left of an
    offset moves the up and down crossings oppositely, and a full period cancels it); NaN with fewer than
    two crossings in one direction.  Ch. IV.C reads the step run's pitch-rate frequency this way."""
    if not about_drift:
        t = zero_crossings(time_s, y)
        return float(np.pi / np.mean(np.diff(t))) if len(t) > 1 else float("nan")
    t, y = detrended(time_s, y)
    tc, up, _ = sign_changes(t, y)
    periods = np.concatenate([np.diff(tc[up]), np.diff(tc[~up])])
    return float(2 * np.pi / periods.mean()) if len(periods) else float("nan")


def half_cycles(t, y) -> np.ndarray:
    """The signed peak of each complete half cycle of the series about its drift (the largest |y| between
    two successive zero crossings of :func:`detrended`)."""
    t, y = detrended(t, y)
    _, _, i = sign_changes(t, y)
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


def parabola_vertex(x, y, i) -> tuple[float, float]:
    """Vertex (x, y) of the parabola through (x, y)[i−1 : i+2], x on a log scale (exponential grids);
    the sample itself where the three are collinear."""
    lx = np.log(x[i - 1:i + 2])
    a, b, c = np.polyfit(lx, y[i - 1:i + 2], 2)
    return (float(np.exp(-b / (2 * a))), float(c - b * b / (4 * a))) if a != 0 else (float(x[i]), float(y[i]))


def local_extremum_indices(y, kind: str) -> np.ndarray:
    """Indices of the interior local maxima (``kind="max"``) or minima (``"min"``) of the samples y."""
    if kind not in ("max", "min"):
        raise ValueError(f"kind={kind!r}: valid are 'max', 'min'")
    y = np.asarray(y, dtype=float)
    s = 1.0 if kind == "max" else -1.0
    return np.nonzero((s * y[1:-1] > s * y[:-2]) & (s * y[1:-1] >= s * y[2:]))[0] + 1


def local_extrema(x, y, kind: str) -> np.ndarray:
    """Frequencies of the interior local maxima (``kind="max"``) or minima (``"min"``) of y(x), each
    refined by a parabola in log x through its three samples (:func:`parabola_vertex`).  y is taken as
    given (e.g. in dB)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    return np.array([parabola_vertex(x, y, j)[0] for j in local_extremum_indices(y, kind)])


def peak_frequency(x, y) -> float:
    """Frequency of the largest value of y(x), refined as in :func:`local_extrema`; x by magnitude when all
    of it is negative (an overrunning following sea, ω_e < 0), the sign restored."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    sign = -1.0 if np.all(x < 0) else 1.0
    x = np.abs(x) if sign < 0 else x
    i = int(np.nanargmax(y))
    return sign * (parabola_vertex(x, y, i)[0] if 0 < i < len(x) - 1 else float(x[i]))


def slope_per_octave(x, y_db, x0: float, x1: float) -> float:
    """Least-squares slope of y_db against log2 |x| over x0 ≤ |x| ≤ x1 (dB per octave; a negative
    encounter frequency by its magnitude)."""
    x, y = np.abs(np.asarray(x, dtype=float)), np.asarray(y_db, dtype=float)
    sel = (x >= x0) & (x <= x1) & np.isfinite(y)
    return float(np.polyfit(np.log2(x[sel]), y[sel], 1)[0])


def harmonics(time_s, y, omega: float, orders=(0.5, 1.0, 2.0, 3.0)):
    """Least-squares fit y ≈ c + Σ Im(Y_n e^{j n ω t}) over the given orders n (a sub-harmonic is
    n = 1/2); returns (mean c, {n: complex Y_n}, rms of the residual)."""
    t, y = np.asarray(time_s, dtype=float), np.asarray(y, dtype=float)
    cols = [np.ones_like(t)]
    for n in orders:
        cols += [np.sin(n * omega * t), np.cos(n * omega * t)]
    coef, *_ = np.linalg.lstsq(np.column_stack(cols), y, rcond=None)
    amps = {n: complex(coef[1 + 2 * i], coef[2 + 2 * i]) for i, n in enumerate(orders)}
    resid = y - np.column_stack(cols) @ coef
    return float(coef[0]), amps, float(np.sqrt(np.mean(resid**2)))


def dominant_frequency(time_s, y) -> float:
    """Angular frequency of the highest spectral line of y(t) (mean removed, Hann window, 8× zero
    padding, the peak refined by a parabola through the log-magnitudes)."""
    t, y = np.asarray(time_s, dtype=float), np.asarray(y, dtype=float)
    dt = float(np.mean(np.diff(t)))
    w = np.hanning(len(y))
    n = 8 * len(y)
    spec = np.abs(np.fft.rfft((y - y.mean()) * w, n))
    freq = 2 * np.pi * np.fft.rfftfreq(n, dt)
    i = int(np.argmax(spec[1:])) + 1
    if 0 < i < len(spec) - 1:
        a, b, c = np.log(spec[i - 1:i + 2] + 1e-300)
        i = i + 0.5 * (a - c) / (a - 2 * b + c)
    return float(np.interp(i, np.arange(len(freq)), freq))


def _line_fit(t, y, freqs):
    """Least-squares y ≈ c + Σ (s_k sin ω_k t + c_k cos ω_k t): the coefficients and the design matrix."""
    cols = [np.ones_like(t)] + [f(w * t) for w in freqs for f in (np.sin, np.cos)]
    design = np.column_stack(cols)
    return np.linalg.lstsq(design, y, rcond=None)[0], design


def self_excited_line(time_s, y, omega_e: float, orders=(0.5, 1.0, 2.0, 3.0), free_orders=(1.0, 2.0)):
    """The harmonics of ω_e in y(t) fitted together with a self-excited line at its own frequency ω_f (and
    its harmonics ``free_orders``), so that a strong self-excited line does not leak into the forced ones.

    ω_f starts at the :func:`dominant_frequency` of what the plain fit (:func:`harmonics`) leaves and is
    refined (``scipy.optimize.minimize_scalar``, bounded to ± one resolution step 2π/T of the window) to
    the least residual of the joint fit.  A self-excited harmonic within one step of a harmonic of ω_e,
    or of another one already taken, is left out (the two cannot be told apart over the window); when ω_f
    itself is that close to ω_e, or the rest is below 1e-6 of y's range, the plain fit stands.

    Returns (mean, {n: Y_n} as :func:`harmonics`, ω_f, the series with the fitted harmonics of ω_e removed)."""
    t, y = np.asarray(time_s, dtype=float), np.asarray(y, dtype=float)
    mean, lines, _ = harmonics(t, y, omega_e, orders)
    rest = y - mean - sum((a * np.exp(1j * n * omega_e * t)).imag for n, a in lines.items())
    omega_f = dominant_frequency(t, rest)
    step = 2 * np.pi / (t[-1] - t[0])
    forced = [n * omega_e for n in orders]
    if not np.isfinite(omega_f) or abs(omega_f - omega_e) < step or np.ptp(rest) <= 1e-6 * max(np.ptp(y), 1e-300):
        return mean, lines, omega_f, rest

    def frequencies(w):
        taken = list(forced)
        for k in free_orders:
            if min(abs(k * w - f) for f in taken) >= step:
                taken.append(k * w)
        return taken

    def residual(w):
        coef, design = _line_fit(t, y, frequencies(w))
        return float(np.sum((y - design @ coef) ** 2))

    omega_f = float(minimize_scalar(residual, bounds=(omega_f - step, omega_f + step), method="bounded",
                                    options={"xatol": 1e-6 * step}).x)
    coef, design = _line_fit(t, y, frequencies(omega_f))
    n = 1 + 2 * len(orders)
    lines = {o: complex(coef[1 + 2 * i], coef[2 + 2 * i]) for i, o in enumerate(orders)}
    return float(coef[0]), lines, omega_f, y - design[:, :n] @ coef[:n]


def wave_lines(time_s, theta_deg, heave_ft, gap_area_ft2, omega_e: float) -> dict:
    """A run in a regular wave over a window of whole encounter periods, reduced to its spectral lines:
    the forced pitch amplitude at ω_e and its sub- and super-harmonics, fitted beside the self-excited
    line (:func:`self_excited_line`); what is left after the harmonics of ω_e — the self-excited part —
    by its amplitude (√2 × rms) and frequency; the heave line at ω_e, and the largest gap area and the
    fraction of the window with a gap open."""
    t, theta = np.asarray(time_s, dtype=float), np.asarray(theta_deg, dtype=float)
    gap = np.asarray(gap_area_ft2, dtype=float)
    _, lines, omega_f, rest = self_excited_line(t, theta, omega_e)
    _, heave, _ = harmonics(t, heave_ft, omega_e, orders=(1.0,))
    return dict(forced_deg=abs(lines[1.0]), half_deg=abs(lines[0.5]), second_deg=abs(lines[2.0]),
                free_deg=float(np.sqrt(2) * rest.std()), free_rad_s=omega_f,
                heave_ft=abs(heave[1.0]), gap_max_ft2=float(gap.max()), gap_fraction=float(np.mean(gap > 0)))


def db(x, factor: float = 10.0):
    """Gain in decibels as the thesis defines it, G = 10 log10 |H| (V-3); ``factor`` 20 is the amplitude
    convention, a documented alternative reading.  A numpy array gives one new array (no temporaries: the
    batched response takes it of 10⁶ points); an xarray object stays one."""
    if isinstance(x, np.ndarray):
        out = np.abs(x)
        np.log10(out, out=out)
        out *= factor
        return out
    return factor * np.log10(np.abs(x))
