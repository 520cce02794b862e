"""The synthetic sea trial's reductions on signals whose answer is known: the raw FFT's scaling, aliasing,
the notch, H1 against a known filter with its confidence band, the record-length formulas, folding and
the double-peak detector."""

import numpy as np
import pytest
from scipy import signal, stats

import golden as golden_data
from xr3model import CraftParams
from xr3model.sea import seaway
from xr3model.frequency import trial
from xr3model.study.chapters import sea_trial


def test_raw_spectrum_integrates_to_the_variance():
    rng = np.random.default_rng(1)
    x = rng.standard_normal(4096)
    om, s = trial.raw_spectrum(x, 50.0)
    assert np.sum(s) * (om[1] - om[0]) == pytest.approx(np.var(x), rel=0.01)


def test_alias_of_a_line():
    assert trial.alias_hz(60.0, 50.0) == pytest.approx(10.0)
    assert trial.alias_hz(50.84, 50.0) == pytest.approx(0.84)
    # a sampled sine at 49.16 Hz is a line at 0.84 Hz
    t = np.arange(1024) / 50.0
    om, s = trial.raw_spectrum(np.sin(2 * np.pi * 49.16 * t), 50.0)
    assert om[np.argmax(s)] / (2 * np.pi) == pytest.approx(0.84, abs=50.0 / 1024)


def test_modern_reduction_recovers_a_known_filter_with_its_band():
    """Input white noise through a known second-order filter, output with noise and a mains line: H1 inside
    its 95 % band at about 95 % of the frequencies, the mains notched away."""
    rng = np.random.default_rng(3)
    fs, n = 200.0, 200 * 600
    x = rng.standard_normal(n)
    b, a = signal.butter(2, 1.0, fs=fs)
    y = signal.lfilter(b, a, x) + 0.3 * rng.standard_normal(n) + 5 * np.sin(2 * np.pi * 60.0 * np.arange(n) / fs)
    red = trial.modern_reduction(x, y, fs, 60.0, 25.6)
    _, h = signal.freqz(b, a, worN=red["omega"] / (2 * np.pi), fs=fs)
    band = (red["omega"] > 0.5) & (red["omega"] < 2 * np.pi * 1.5)
    inside = (np.abs(h[band]) >= red["h1_lo"][band]) & (np.abs(h[band]) <= red["h1_hi"][band])
    assert 0.85 <= inside.mean() <= 1.0
    assert np.median(np.abs(np.abs(red["h1"][band]) / np.abs(h[band]) - 1)) < 0.05


def test_chi2_band_of_one_raw_fft():
    lo, hi = trial.chi2_band(1.0)
    assert lo == pytest.approx(2 / stats.chi2.ppf(0.975, 2)) and hi == pytest.approx(2 / stats.chi2.ppf(0.025, 2))
    assert 10 * np.log10(lo) == pytest.approx(-5.67, abs=0.01) and 10 * np.log10(hi) == pytest.approx(15.97, abs=0.01)


def test_averages_for_a_stated_confidence():
    nd = trial.averages_for_spectrum(1.0)
    lo, hi = stats.chi2.ppf([0.025, 0.975], 2 * nd)
    assert 2 * nd / lo <= 10**0.1 and hi / (2 * nd) <= 10**0.1
    lo2, hi2 = stats.chi2.ppf([0.025, 0.975], 2 * nd - 2)
    assert (2 * nd - 2) / lo2 > 10**0.1 or hi2 / (2 * nd - 2) > 10**0.1         # the smallest that does
    # the gain: z eps = 10^(dB/10) - 1 with eps = sqrt(1 - g2)/(g sqrt(2 nd))
    n = trial.averages_for_gain(1.0, 0.9)
    eps = np.sqrt(0.1) / (np.sqrt(0.9) * np.sqrt(2 * n))
    assert 1.959964 * eps == pytest.approx(10**0.1 - 1)


def test_double_peak_detector():
    w = np.linspace(0, 8, 400)
    one = np.exp(-((w - 4.3) / 0.3) ** 2)
    two = one + np.exp(-((w - 5.25) / 0.2) ** 2)
    assert not trial.double_peaks(w, one) and trial.double_peaks(w, two)


def test_true_h1_is_the_transfer_function_where_the_map_is_one_to_one():
    p = CraftParams(speed_kts=15.0)
    wi = np.geomspace(0.3, 12.0, 3000)
    h = (1 + 1j) * wi
    spec = np.ones_like(wi)
    w = np.array([3.0, 5.0])
    ht, _ = trial.true_h1(p, wi, h, spec, 15.0, 180.0, w)
    from xr3model.sea import waves
    wi_of = waves.incident_frequencies(p, w, 15.0, 180.0)[..., 0]
    assert np.allclose(ht, (1 + 1j) * wi_of, rtol=1e-5)
    # following seas above omega_e,max: one overrun branch, seen conjugated
    ht0, _ = trial.true_h1(p, wi, h, spec, 15.0, 0.0, w)
    wi_over = waves.incident_frequencies(p, -w, 15.0, 0.0)[..., 1]
    assert np.allclose(ht0, (1 - 1j) * wi_over, rtol=1e-5)


def test_motion_records_are_the_transfer_function():
    """A one-component sea gives a record of the transfer function's amplitude and phase."""
    p = CraftParams(speed_kts=15.0)
    sea = seaway.IrregularSea(np.array([2.2]), np.array([0.1]), np.array([0.3]), 180.0)
    t = np.linspace(0, 10, 501)
    rec = trial.motion_records(p, sea, "relative", t)
    from xr3model.frequency import irregular
    tf = irregular.transfer_functions(p, [2.2], 15.0, 180.0, wave_forcings=("relative",)).isel(forcing=0)
    h, we = complex(tf.tf_pitch.values.ravel()[0]), float(tf.omega_e.values.ravel()[0])
    expected = np.degrees(0.1 * np.abs(h)) * np.sin(we * t + 0.3 + np.angle(h))
    assert np.allclose(rec["pitch_deg"], expected, atol=1e-9)
    assert np.allclose(rec["wave_ft"], 0.1 * np.sin(we * t + 0.3), atol=1e-12)


def test_settings_checks():
    with pytest.raises(ValueError, match="seed"):
        sea_trial.Settings(seed=1.5)
    with pytest.raises(ValueError, match="antialias_hz"):
        sea_trial.Settings(antialias_hz=600.0)
    with pytest.raises(ValueError, match="hs_ft"):
        sea_trial.Settings(hs_ft=0.0)


def test_same_seed_same_dataset():
    """Bit-identical on re-run with the same seed (the golden parameters); another seed, another sea."""
    import xarray as xr
    from xr3model.study import registry
    params = golden_data.parameters()["sea_trial"]
    a, b = registry.run("sea_trial", params), registry.run("sea_trial", params)
    xr.testing.assert_identical(a, b)
    c = registry.run("sea_trial", {**params, "seed": 7})
    assert not np.array_equal(a.raw_pitch.values, c.raw_pitch.values)


def test_h1_band_covers_the_true_transfer_function_at_the_defaults():
    """Today's chain at the chapter's defaults (its sea, noise, record and Welch segment), in three seas of
    three seeds, ahead, across and following: the 95 % band of H1 holds the true |H| at 90 to 98 % of the
    analysed frequencies (a sea of 200 components, sparser ahead than the Welch bin, gave 67 to 80 %)."""
    p = CraftParams(speed_kts=15.0)
    s = sea_trial.Settings()
    counts = np.array([sea_trial.h1_coverage(p, s, h, seed) for h in (180.0, 90.0, 0.0) for seed in (1, 2, 3)])
    coverage = counts[:, 0].sum() / counts[:, 1].sum()
    assert 0.90 <= coverage <= 0.98, coverage
