"""The series reductions of ``analysis.py`` on synthetic signals whose answer is known in closed form.

Each tolerance is argued from the discretisation (sample spacing, grid step, FFT bin) before it is used.
"""

import numpy as np
import pytest

from xr3model.series import crossing_frequency, dominant_frequency, harmonics, local_extrema, peak_frequency, self_excited_line, wave_lines, slope_per_octave, zero_crossings


# --- zero crossings ---------------------------------------------------------------------------------
def _damped(t, wd=5.0, sigma=0.3, phi=0.4):
    """e^(-sigma t) sin(wd t + phi): its zeros are (k pi - phi)/wd exactly, whatever the damping."""
    return np.exp(-sigma * t) * np.sin(wd * t + phi)


def _root_bound(h, wd=5.0, sigma=0.3):
    """Linear interpolation misplaces a root by at most h^2 max|y''| / (8 |y'|).  For the damped sinusoid,
    |y''|/|y'| <= 2 sigma + wd^2 h over a sample interval holding a zero (|sin| <= wd h there), times
    e^(sigma h) for the decay across the interval."""
    return h**2 * (2 * sigma + wd**2 * h) / 8 * np.exp(sigma * h)


@pytest.mark.parametrize("h", [0.05, 0.02])
def test_zero_crossings_of_a_damped_sinusoid(h):
    t = np.arange(0.0, 3.0 + 1e-9, h)                              # the listing's OUTDEL = .05 s, and finer
    found = zero_crossings(t, _damped(t))
    exact = (np.arange(1, 10) * np.pi - 0.4) / 5.0
    exact = exact[exact < t[-1]]
    assert len(found) == len(exact) == 4
    assert np.max(np.abs(found - exact)) < _root_bound(h)         # 5.8e-4 s at h = 0.05


def test_crossing_frequency_is_the_damped_frequency():
    """pi over the mean half period: (n - 1) pi / (t_last - t_first), so the relative error is at most
    2 x (root bound) / (t_last - t_first) = 2 x 5.8e-4 / 1.88 = 6e-4 at h = 0.05 s."""
    h = 0.05
    t = np.arange(0.0, 3.0 + 1e-9, h)
    crossings = (np.array([1, 4]) * np.pi - 0.4) / 5.0            # first and last of the four
    tol = 2 * _root_bound(h) / (crossings[1] - crossings[0])
    assert crossing_frequency(t, _damped(t)) == pytest.approx(5.0, rel=tol)
    # the undamped frequency sqrt(wd^2 + sigma^2) = 5.009 is 0.18 % away: the tolerance tells them apart
    assert abs(np.hypot(5.0, 0.3) / 5.0 - 1) > 2 * tol


def test_zero_crossings_skip_nans():
    t = np.arange(0.0, 3.0 + 1e-9, 0.05)
    y = _damped(t)
    y_nan = y.copy()
    y_nan[[3, 20, 21, 40]] = np.nan
    ok = np.isfinite(y_nan)
    assert np.array_equal(zero_crossings(t, y_nan), zero_crossings(t[ok], y[ok]))
    # a crossing with a NaN on one side is interpolated across the gap: (1, nan, -1) crosses at the middle
    assert zero_crossings([0.0, 1.0, 2.0], [1.0, np.nan, -1.0]) == pytest.approx([1.0])


def test_fewer_than_two_crossings_give_nan():
    t = np.linspace(0.0, 1.0, 101)
    assert len(zero_crossings(t, np.sin(2.0 * t + 2.0))) == 1       # one crossing, at (pi - 2)/2
    assert np.isnan(crossing_frequency(t, np.sin(2.0 * t + 2.0)))
    assert np.isnan(crossing_frequency(t, np.ones_like(t)))
    assert np.isnan(crossing_frequency(t, np.full_like(t, np.nan)))


def test_a_sign_change_through_an_exact_zero_sample_is_a_crossing():
    y = np.array([0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0, 0.0])   # sin(pi t / 2) at t = 0 … 8, exactly
    t = np.arange(9.0)
    assert zero_crossings(t, y) == pytest.approx([2.0, 4.0, 6.0])   # the end samples start/stop, not cross
    assert crossing_frequency(t, y) == pytest.approx(np.pi / 2)


# --- extrema on logarithmic grids ---------------------------------------------------------------------
THESIS_GRID = np.geomspace(1.0, 25.0, 50)          # ch. V: 50 exponentially spaced frequencies, 6.8 % apart
STEP = np.log(THESIS_GRID[1] / THESIS_GRID[0])      # one grid step in ln x


def test_parabola_in_log_x_is_refined_exactly():
    """A parabola in ln x is fitted exactly by the three-point parabola: the vertex to rounding (1e-9),
    where the best grid point is 0.4 of a step (2.7 %) away."""
    x0 = THESIS_GRID[20] * np.exp(0.4 * STEP)
    for sign, kind in ((-1.0, "max"), (1.0, "min")):
        y = 3.0 + sign * 2.0 * (np.log(THESIS_GRID) - np.log(x0)) ** 2
        found = local_extrema(THESIS_GRID, y, kind)
        assert found == pytest.approx([x0], rel=1e-9)
        grid_best = THESIS_GRID[np.argmax(-sign * y)]
        assert abs(np.log(grid_best / x0)) == pytest.approx(0.4 * STEP)
    assert peak_frequency(THESIS_GRID, 3.0 - (np.log(THESIS_GRID) - np.log(x0)) ** 2) == pytest.approx(x0, rel=1e-9)


def test_extrema_of_a_cosine_in_log2_x():
    """cos(2 pi log2 x) on 1 ≤ x ≤ 64: maxima at 2, 4, 8, 16, 32, minima at 2^(k + 1/2) (the ends are not
    interior).  Not a parabola, but symmetric about each vertex (y''' = 0 there), so the cubic term that
    moves a three-point vertex (see the resonance test) vanishes: well within a tenth of a step."""
    x = np.geomspace(1.0, 64.0, 500)
    step = np.log(x[1] / x[0])
    y = np.cos(2 * np.pi * np.log2(x))
    assert np.max(np.abs(np.log(local_extrema(x, y, "max") / 2.0 ** np.arange(1, 6)))) < 0.1 * step
    assert np.max(np.abs(np.log(local_extrema(x, y, "min") / 2.0 ** (np.arange(0, 6) + 0.5)))) < 0.1 * step


def test_resonance_peak_beats_the_grid_step():
    """10 log10 |1/(w_n^2 - w^2 + 2 j zeta w_n w)| peaks at w_n (1 - 2 zeta^2)^(1/2).  On the thesis's grid the
    nearest point is up to half a step (3.4 %) off.  The three-point parabola through samples at offsets
    e - h, e, e + h (|e| <= h/2) of y = y'' v^2/2 + y''' v^3/6 maps the cubic term onto a slope
    y''' (h^2 + 3 e^2)/6, moving the vertex by at most (7/24) |y'''/y''| h^2 in ln w; y''' and y'' come from
    the closed form by central differences.  Here |y'''/y''| = 6, so the bound is 0.11 of a step."""
    w = THESIS_GRID
    for wn, zeta in ((4.7, 0.1), (3.39, 0.2), (6.46, 0.15), (5.0, 0.05)):
        gain = lambda u: 10 * np.log10(np.abs(1 / (wn**2 - np.exp(2 * u) + 2j * zeta * wn * np.exp(u))))
        u0, d = np.log(wn * np.sqrt(1 - 2 * zeta**2)), 1e-3
        y2 = (gain(u0 + d) - 2 * gain(u0) + gain(u0 - d)) / d**2
        y3 = (gain(u0 + 2 * d) - 2 * gain(u0 + d) + 2 * gain(u0 - d) - gain(u0 - 2 * d)) / (2 * d**3)
        tol = 7 / 24 * abs(y3 / y2) * STEP**2
        assert tol < 0.2 * STEP                                   # well inside the half step of the grid
        y = gain(np.log(w))
        assert abs(np.log(peak_frequency(w, y)) - u0) < tol, (wn, zeta)
        (found,) = local_extrema(w, y, "max")
        assert found == pytest.approx(peak_frequency(w, y), rel=1e-12)


def test_no_interior_extremum_is_empty_and_an_end_peak_is_not_refined():
    x = np.geomspace(1.0, 10.0, 30)
    assert local_extrema(x, -np.log(x), "max").size == 0 and local_extrema(x, -np.log(x), "min").size == 0
    assert local_extrema(x, np.log(x), "min").size == 0
    assert peak_frequency(x, np.log(x)) == x[-1] and peak_frequency(x, -np.log(x)) == x[0]
    y = -(np.log(x) - np.log(3.0)) ** 2
    y[[2, 25]] = np.nan                                           # NaNs away from the peak are passed over
    assert peak_frequency(x, y) == pytest.approx(3.0, rel=1e-9)
    with pytest.raises(ValueError, match="kind='maximum'"):
        local_extrema(x, y, "maximum")


# --- roll-off ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("n", [1, 2, 4])
def test_slope_of_a_power_law_in_thesis_decibels(n):
    """10 log10 w^-n falls 10 n log10 2 = 3.0103 n dB per octave (the thesis's 10 log10 gain, V-3): a
    straight line in log2 w, so least squares gives it to rounding.  Outside [x0, x1] the curve bends
    (flat below 2, -20 dB/decade steeper above 16) and must not count; NaNs inside are skipped."""
    w = np.geomspace(0.5, 50.0, 300)
    y = -10 * n * np.log10(np.clip(w, 2.0, None)) - np.where(w > 16.0, 20 * np.log10(w / 16.0), 0.0)
    y[150] = np.nan
    assert slope_per_octave(w, y, 2.0, 16.0) == pytest.approx(-3.0103 * n, abs=1e-4 * n)
    assert slope_per_octave(w, y, 2.0, 16.0) == pytest.approx(-10 * n * np.log10(2.0), rel=1e-9)


def test_second_order_roll_off_tends_to_6_db_per_octave():
    """|1/(w_n^2 - w^2 + 2 j zeta w_n w)| ~ w^-2: -6.0206 dB/octave in 10 log10; over 8 to 16 w_n the
    neglected (w_n/w)^2 = 1.6 % of the gain's log slope gives at most 0.2 dB/octave."""
    w = np.geomspace(1.0, 100.0, 400)
    y = 10 * np.log10(np.abs(1 / (4.0**2 - w**2 + 2j * 0.1 * 4.0 * w)))
    assert slope_per_octave(w, y, 32.0, 64.0) == pytest.approx(-6.0206, abs=0.2)


# --- harmonics --------------------------------------------------------------------------------------
def test_harmonics_recover_sub_and_super_harmonics():
    """y = c + sum A_n sin(n w t + phi_n), n = 1/2, 1, 2, 3, is Im(Y_n e^(j n w t)) with Y_n = A_n e^(j phi_n).
    Sampled uniformly over whole periods of the sub-harmonic (endpoint excluded) the columns are
    orthogonal: the fit is exact to rounding, and a 5th harmonic left out of the fit leaves its own
    rms, 0.07/sqrt 2, without moving the others."""
    w = 4.0
    t = np.arange(3 * 96) * (3 * 2 * np.pi / (0.5 * w)) / (3 * 96)     # three sub-harmonic periods
    lines = {0.5: (0.3, -1.1), 1.0: (1.7, 0.6), 2.0: (0.25, 2.5), 3.0: (0.05, -2.9)}
    y = 0.8 + sum(a * np.sin(n * w * t + ph) for n, (a, ph) in lines.items())
    for extra in (0.0, 0.07):
        mean, amps, rms = harmonics(t, y + extra * np.sin(5 * w * t + 0.2), w)
        assert mean == pytest.approx(0.8, abs=1e-10)
        assert set(amps) == set(lines)
        for n, (a, ph) in lines.items():
            assert abs(amps[n] - a * np.exp(1j * ph)) < 1e-10, n
            assert abs(amps[n]) == pytest.approx(a, abs=1e-10) and np.angle(amps[n]) == pytest.approx(ph, abs=1e-9)
        assert rms == pytest.approx(extra / np.sqrt(2), abs=1e-10)
    mean, amps, rms = harmonics(t, 2.0 * np.sin(w * t) + 0.5, w, orders=(1.0,))
    assert list(amps) == [1.0] and amps[1.0] == pytest.approx(2.0) and mean == pytest.approx(0.5) and rms < 1e-12


def test_a_strong_self_excited_line_does_not_leak_into_the_forced_one():
    """The case of the 20-kt wave runs: a 0.2° forced line at ω_e = 3.894 rad/s and its 2ω_e harmonic, beside a
    4.4° self-excited line at ω_f = 4.901 rad/s and its 2ω_f harmonic, over 20 encounter periods sampled 24
    times a period.  ω_f − ω_e is 5.2 resolution steps 2π/T, not a whole number: fitted alone (harmonics) the
    self-excited line leaks into the forced one by more than half of it (0.14° here; with the self-excited
    phase, the magnitude it reports wanders from window to window).  Fitted together, with ω_f found
    from the data, the lines are those of the signal to 1e-6 and ω_f to 1e-7 of itself: the signal is
    exactly the model fitted, so only the frequency search's tolerance (1e-6 step) limits it."""
    we, wf = 3.894287, 4.901
    t = np.arange(20 * 24) * (2 * np.pi / we) / 24
    forced = 0.2 * np.sin(we * t + 0.4) + 0.03 * np.sin(2 * we * t - 1.0)
    y = 0.1 + forced + 4.4 * np.sin(wf * t + 2.0) + 0.5 * np.sin(2 * wf * t + 0.7)
    step = 2 * np.pi / (t[-1] - t[0])
    assert 5 < (wf - we) / step < 5.5
    _, plain, _ = harmonics(t, y, we)
    assert abs(plain[1.0] - 0.2 * np.exp(0.4j)) > 0.1
    mean, lines, omega_f, rest = self_excited_line(t, y, we)
    assert omega_f == pytest.approx(wf, rel=1e-7)
    assert abs(lines[1.0] - 0.2 * np.exp(0.4j)) < 1e-6 and abs(lines[2.0] - 0.03 * np.exp(-1.0j)) < 1e-6
    assert abs(lines[0.5]) < 1e-6 and abs(lines[3.0]) < 1e-6 and mean == pytest.approx(0.1, abs=1e-6)
    assert np.max(np.abs(rest - (y - 0.1 - forced))) < 1e-5
    # ω_f within one step of ω_e cannot be told apart: the plain fit stands
    near = 0.1 + forced + 4.4 * np.sin((we + 0.5 * step) * t)
    _, alone, _ = harmonics(t, near, we)
    assert self_excited_line(t, near, we)[1] == alone


def test_wave_lines_of_a_known_window():
    """wave_lines on a synthetic window: the forced and self-excited pitch lines of the leak case, a 0.3 ft heave
    line at ω_e, and a gap open over a known part of the window."""
    we, wf = 3.894287, 4.901
    t = np.arange(20 * 24) * (2 * np.pi / we) / 24
    theta = 0.2 * np.sin(we * t + 0.4) + 4.4 * np.sin(wf * t + 2.0)
    heave = 0.05 + 0.3 * np.sin(we * t - 1.0)
    gap = np.maximum(0.0, 2.0 * np.sin(wf * t))                          # open half the time, 2 ft² at most
    lines = wave_lines(t, theta, heave, gap, we)
    assert lines["forced_deg"] == pytest.approx(0.2, abs=1e-6) and lines["heave_ft"] == pytest.approx(0.3, abs=1e-9)
    assert lines["free_rad_s"] == pytest.approx(wf, rel=1e-7)
    # √2 × rms of a sinusoid over a window that is not a whole number of its periods: within 1 % of 4.4
    assert lines["free_deg"] == pytest.approx(4.4, rel=0.01)
    assert lines["half_deg"] < 1e-6 and lines["second_deg"] < 1e-6
    assert lines["gap_max_ft2"] == pytest.approx(2.0, rel=1e-3) and lines["gap_fraction"] == pytest.approx(0.5, abs=0.01)


# --- dominant frequency -------------------------------------------------------------------------------
@pytest.mark.parametrize("fraction", [0.0, 0.0625, 0.3125, 0.4375, 0.5])     # 1/16 bin: midway between padded bins
def test_dominant_frequency_of_a_tone_between_bins(fraction):
    """A tone at (40 + fraction) bins of the unpadded FFT, bin = 2 pi/(N dt).  The 8x padding samples the
    spectrum every 1/8 bin, so the highest sample is within 1/16 bin; the Hann main lobe's log-magnitude is
    nearly a parabola (≈ Gaussian) over ±1/8 bin, so the refined peak is within 1 % of a bin; at 1/16,
    5/16, 7/16 bin the padded grid alone would be 6 % of a bin off.  A large mean (3.0) is removed before
    the transform and must not win."""
    dt, n = 0.02, 1500
    t = np.arange(n) * dt
    bin_ = 2 * np.pi / (n * dt)
    w0 = (40 + fraction) * bin_
    assert abs(dominant_frequency(t, 3.0 + np.sin(w0 * t + 0.3)) - w0) < 0.01 * bin_
    # with a weaker second tone, the stronger line is the one returned
    y = np.sin(w0 * t) + 0.4 * np.sin(2.7 * w0 * t + 1.0)
    assert abs(dominant_frequency(t, y) - w0) < 0.01 * bin_
    assert abs(dominant_frequency(t, 0.4 * np.sin(w0 * t) + np.sin(2.7 * w0 * t + 1.0)) - 2.7 * w0) < 0.01 * bin_


# --- the variants the thesis checks use ---------------------------------------------------------------------
def test_crossing_frequency_about_a_drift_uses_full_periods():
    """A drift of -0.02 t under a decaying 5.3 rad/s oscillation: the full periods between same-direction
    crossings of the detrended series give 5.3 to the 0.05 s sampling of a 3 s record (2 %)."""
    t = np.arange(0, 3.0001, 0.05)
    y = -0.02 * t + 0.05 * np.exp(-0.3 * t) * np.sin(5.3 * t)
    assert crossing_frequency(t, y, about_drift=True) == pytest.approx(5.3, rel=0.02)


def test_parabola_vertex_value_and_negative_frequencies_by_magnitude():
    from xr3model.series import parabola_vertex
    x0 = 3.3
    y = 3.0 - (np.log(THESIS_GRID) - np.log(x0)) ** 2
    i = int(np.argmax(y))
    assert parabola_vertex(THESIS_GRID, y, i) == pytest.approx((x0, 3.0), rel=1e-9)
    assert peak_frequency(-THESIS_GRID, y) == pytest.approx(-x0, rel=1e-9)             # ω_e < 0: by |ω_e|
    assert slope_per_octave(-THESIS_GRID, -10 * np.log10(THESIS_GRID), 2.0, 16.0) == pytest.approx(-10 * np.log10(2), rel=1e-9)
