"""A synthetic ch. VI sea trial: records of pitch and pitch rate made from the linear model in a random
sea, polluted with ignition and mains noise, and reduced as the thesis did and as one would today.

* Records (:func:`motion_records`): each component of a realised sea (``seaway.realise``) drives the
  craft through the model's transfer function (``irregular.transfer_functions``), so a record is
  Σ_n a_n |H_n| sin(ω_e,n t + φ_n + arg H_n) — what the thesis's frequency-domain model claims the craft
  does; a wave probe at the geometric centre records η(0, t), the input of the transfer function.
* Noise (ch. VI.C.1): the unsuppressed ignition of the gasoline engines (a spark train: a line at the
  firing frequency and its harmonics, falling as 1/k, slowly wandering in frequency) and the unfiltered
  60 Hz supply with its harmonics, each at a level relative to the channel's motion RMS, and a small
  broad-band floor.
* The thesis's reduction (ch. VI.B, VI.C.2): the tape's analog record through a Butterworth low pass at
  the analyser's top frequency (25 Hz), sampled at twice it, 1024 samples (20.48 s), one raw FFT, no
  window, no averaging (:func:`raw_spectrum`); what lies above 25 Hz aliases in, attenuated by the
  filter only.
* Today's reduction (:func:`modern_reduction`): a longer record at 200 Hz, IIR notches at the mains and
  its harmonics (``scipy.signal.iirnotch``, zero phase), a decimating FIR low pass to 20 Hz, Welch
  averages with Hann windows and 50 % overlap (``scipy.signal.welch``, ``csd``, ``coherence``), the H1
  estimate S_ηθ/S_ηη with its normalised random errors and a 95 % band (Bendat and Piersol, *Random
  Data*, 4th ed., Table 9.6: ε[|Ĥ|] = (1 − γ²)^½ / (|γ| (2 n_d)^½), σ[φ̂] ≈ ε[|Ĥ|] rad; n_d the
  equivalent number of independent averages, 2K/(1 + 2 ρ²)/2 for K Hann segments at 50 % overlap,
  ρ = 0.167 (Welch 1967)).
"""

from __future__ import annotations

import numpy as np
from scipy import signal, stats

from xr3model.frequency import irregular
from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.sea import seaway, waves

#: Correlation of overlapping Hann segments at 50 % overlap (Welch 1967).
HANN_OVERLAP_RHO = 0.167


def motion_records(p: CraftParams, sea: seaway.IrregularSea, wave_forcing: str, times) -> dict:
    """Pitch (deg), pitch rate (deg/s) and the wave at the geometric centre (ft) at ``times``."""
    tf = irregular.transfer_functions(p, sea.omega_i, p.speed_kts, sea.heading_deg, hull_wavenumber=sea.hull_wavenumber,
                                      wave_forcings=(wave_forcing,)).isel(forcing=0, heading_deg=0, speed_kts=0)
    theta = tf.tf_pitch.values
    we = tf.omega_e.values
    deg = 180 / np.pi
    coeff = np.stack([deg * theta, deg * 1j * we * theta, np.ones_like(theta)], axis=1)              # (C, 3)
    out = seaway.component_series(sea, p, coeff, times)                                              # (T, 3)
    return {"pitch_deg": out[:, 0], "pitch_rate_deg_s": out[:, 1], "wave_ft": out[:, 2]}


def ignition_noise(t, f_hz: float, rms: float, rng, harmonics: int = 6, wander: float = 0.005):
    """A spark train's lines at k f (k = 1 … harmonics) with amplitudes ∝ 1/k, the firing frequency
    wandering slowly by ±``wander`` (a random walk low-passed to 0.2 Hz), scaled to ``rms``."""
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0]
    walk = np.cumsum(rng.standard_normal(len(t))) * np.sqrt(dt)
    walk = signal.sosfiltfilt(signal.butter(2, 0.2, fs=1 / dt, output="sos"), walk)
    walk = wander * walk / max(np.max(np.abs(walk)), 1e-12)
    phase = 2 * np.pi * f_hz * np.cumsum(1 + walk) * dt
    x = sum(np.sin(k * phase + rng.uniform(0, 2 * np.pi)) / k for k in range(1, harmonics + 1))
    return rms * x / np.sqrt(np.mean(x**2))


def mains_noise(t, f_hz: float, rms: float, rng, harmonics: int = 3):
    """The supply's line at f and its harmonics (amplitudes 1, 0.3, 0.1 …), scaled to ``rms``."""
    t = np.asarray(t, dtype=float)
    x = sum(0.3 ** (k - 1) * np.sin(2 * np.pi * k * f_hz * t + rng.uniform(0, 2 * np.pi)) for k in range(1, harmonics + 1))
    return rms * x / np.sqrt(np.mean(x**2))


def antialias(x, rate_hz: float, cutoff_hz: float, order: int):
    """The analyser's Butterworth low pass (causal, as an analog filter is)."""
    return signal.sosfilt(signal.butter(order, cutoff_hz, fs=rate_hz, output="sos"), x)


def raw_spectrum(samples, sample_rate_hz: float):
    """One raw FFT of the record, no window, no averaging, as a one-sided density per rad/s:
    (2 |X_k|² / (f_s N)) / 2π at ω_k = 2π k f_s / N (k ≥ 1)."""
    x = np.asarray(samples, dtype=float)
    x = x - x.mean()
    n = len(x)
    spec = 2 * np.abs(np.fft.rfft(x)) ** 2 / (sample_rate_hz * n) / (2 * np.pi)
    omega = 2 * np.pi * np.fft.rfftfreq(n, 1 / sample_rate_hz)
    return omega[1:], spec[1:]


def alias_hz(f_hz, sample_rate_hz: float):
    """Where a line at ``f_hz`` appears after sampling at ``sample_rate_hz``: |f − f_s round(f/f_s)|."""
    f = np.asarray(f_hz, dtype=float)
    return np.abs(f - sample_rate_hz * np.round(f / sample_rate_hz))


def butterworth_gain(f_hz, cutoff_hz: float, order: int):
    """|H| of an analog Butterworth low pass, 1/√(1 + (f/f_c)^(2n))."""
    return 1 / np.sqrt(1 + (np.asarray(f_hz) / cutoff_hz) ** (2 * order))


def equivalent_averages(n_segments: int) -> float:
    """n_d of K Hann segments at 50 % overlap: half the equivalent degrees of freedom 2K/(1 + 2ρ²)."""
    return n_segments / (1 + 2 * HANN_OVERLAP_RHO**2)


def modern_reduction(wave, output, rate_hz: float, mains_hz: float, segment_s: float, decimate_to_hz: float = 20.0,
                     confidence: float = 0.95) -> dict:
    """Notch the mains (and two harmonics below Nyquist), decimate to ``decimate_to_hz`` (FIR), and Welch:
    auto-spectra per rad/s, coherence, H1 = S_ηy/S_ηη with its normalised random error and the band
    |H1| (1 ± z ε) at ``confidence`` (module docstring)."""
    x, y = (np.asarray(v, dtype=float) for v in (wave, output))
    for k in (1, 2, 3):
        f0 = k * mains_hz
        if f0 < rate_hz / 2 * 0.98:
            b, a = signal.iirnotch(f0, 30.0, fs=rate_hz)
            x, y = signal.filtfilt(b, a, x), signal.filtfilt(b, a, y)
    q = int(round(rate_hz / decimate_to_hz))
    x, y = signal.decimate(x, q, ftype="fir", zero_phase=True), signal.decimate(y, q, ftype="fir", zero_phase=True)
    fs = rate_hz / q
    nper = int(round(segment_s * fs))
    kw = dict(fs=fs, window="hann", nperseg=nper, noverlap=nper // 2, detrend="constant")
    f, sxx = signal.welch(x, **kw)
    _, syy = signal.welch(y, **kw)
    _, sxy = signal.csd(x, y, **kw)
    _, coh = signal.coherence(x, y, **kw)
    k_segments = (len(x) - nper) // (nper - nper // 2) + 1
    nd = equivalent_averages(k_segments)
    h1 = sxy / np.where(sxx > 0, sxx, np.nan)
    eps = np.sqrt(np.maximum(1 - coh, 0)) / (np.sqrt(np.maximum(coh, 1e-300)) * np.sqrt(2 * nd))
    z = stats.norm.ppf(0.5 + confidence / 2)
    omega = 2 * np.pi * f
    return dict(omega=omega, sxx=sxx / (2 * np.pi), syy=syy / (2 * np.pi), coherence=coh, h1=h1, epsilon=eps,
                h1_lo=np.abs(h1) * np.maximum(1 - z * eps, 0), h1_hi=np.abs(h1) * (1 + z * eps),
                n_segments=k_segments, n_averages=nd)


def true_h1(p: CraftParams, omega_i, tf_pitch, wave_spectrum, speed_kts, heading_deg, omega_e_grid):
    """What H1 estimates from a wave probe at the geometric centre: over every incident frequency with
    encounter frequency ±ω, the spectrum-weighted mean of H (H* where ω_e < 0, the record seeing |ω_e|),
    Σ H_b S_b/|J_b| / Σ S_b/|J_b|; the transfer function itself where the map is one-to-one."""
    w = np.asarray(omega_e_grid, dtype=float)
    num = np.zeros(w.shape, dtype=complex)
    den = np.zeros(w.shape)
    a = waves.cos_heading(heading_deg) * FPS_PER_KNOT * speed_kts / p.g_ft_s2          # ω_e = ω_i − a ω_i²
    logw = np.log(omega_i)
    for sign in (1.0, -1.0):
        branches = waves.incident_frequencies(p, sign * w, speed_kts, heading_deg)
        for b in range(branches.shape[-1]):
            wi = branches[..., b]
            ok = np.isfinite(wi) & (wi >= omega_i[0]) & (wi <= omega_i[-1])
            wi = np.where(ok, wi, omega_i[0])
            jac = np.abs(1 - 2 * a * wi)
            s = np.where(ok, np.interp(np.log(wi), logw, wave_spectrum) / np.where(jac > 0, jac, np.inf), 0.0)
            h = np.interp(np.log(wi), logw, tf_pitch.real) + 1j * np.interp(np.log(wi), logw, tf_pitch.imag)
            num += s * (h if sign > 0 else np.conj(h))
            den += s
    return np.where(den > 0, num / np.where(den > 0, den, 1.0), np.nan), den


def double_peaks(omega, spec, lo: float = 3.5, hi: float = 6.5, min_separation: float = 0.6, dip: float = 0.5):
    """Whether a spectrum has two local maxima in [lo, hi], each at least half the band's highest, at
    least ``min_separation`` apart, with a minimum between them below ``dip`` times the lower one."""
    band = (omega >= lo) & (omega <= hi)
    w, s = omega[band], spec[band]
    if len(s) < 3:
        return False
    peaks = [i for i in range(1, len(s) - 1) if s[i] >= s[i - 1] and s[i] >= s[i + 1] and s[i] >= 0.5 * s.max()]
    for i in range(len(peaks)):
        for j in range(i + 1, len(peaks)):
            a, b = peaks[i], peaks[j]
            if w[b] - w[a] >= min_separation and s[a:b + 1].min() <= dip * min(s[a], s[b]):
                return True
    return False


def record_needed_s(resolution_rad_s: float, n_averages: float) -> float:
    """Record length for ``n_averages`` equivalent averages of Hann segments of the resolution 2π/Δω at
    50 % overlap: K segments span (K + 1)/2 segment lengths."""
    segment = 2 * np.pi / resolution_rad_s
    k = np.ceil(n_averages * (1 + 2 * HANN_OVERLAP_RHO**2))
    return float((k + 1) / 2 * segment)


def averages_for_spectrum(half_width_db: float, confidence: float = 0.95) -> float:
    """Equivalent averages n_d for an auto-spectrum within ±``half_width_db`` (10 log10) at ``confidence``:
    the χ² band of ν = 2 n_d degrees of freedom, ν/χ²(ν; (1 ± c)/2), within 10^(±dB/10)."""
    target = 10 ** (half_width_db / 10)
    for nu in range(2, 200_000, 2):
        lo, hi = stats.chi2.ppf([(1 - confidence) / 2, (1 + confidence) / 2], nu)
        if nu / lo <= target and hi / nu <= target:
            return nu / 2
    return float("nan")


def averages_for_gain(half_width_db: float, coherence: float, confidence: float = 0.95) -> float:
    """n_d for |H1| within ±``half_width_db`` (10 log10 of the gain, the thesis's dB) at ``confidence``
    and coherence γ²: z ε ≤ 10^(dB/10) − 1 with ε = (1 − γ²)^½ / (γ (2 n_d)^½)."""
    z = stats.norm.ppf(0.5 + confidence / 2)
    eps = 10 ** (half_width_db / 10) - 1
    return float((1 - coherence) / (coherence * 2) * (z / eps) ** 2)


def chi2_band(n_averages: float, confidence: float = 0.95):
    """The (lower, upper) factor of a spectral estimate of 2 n_d degrees of freedom at ``confidence``."""
    nu = 2 * n_averages
    lo, hi = stats.chi2.ppf([(1 - confidence) / 2, (1 + confidence) / 2], nu)
    return nu / hi, nu / lo
