"""A synthetic ch. VI sea trial (ch. VI.B–D): 15 kts ahead, across and with a sea peaked at 2.2 rad/s,
3–6 in waves, pitch and pitch rate recorded with ignition and mains noise, reduced as the thesis did (one
raw FFT of 1024 samples to 25 Hz) and as one would today (notches, Welch, coherence, H1 with confidence
bands), beside the model's transfer function and output spectrum (``trial.py``).

Questions answered in the dataset: that an output spectrum is |H|² S and not |H|; how long a record the
trial needed for a stated confidence; and whether the double peak the thesis saw in pitch rate at 4.35
and 5.25 rad/s in all three runs can come from encounter-frequency folding, from aliased noise, or from
the scatter of one raw FFT.  The craft is the thesis's (no fin); the records are the model's periodic
response to each wave component superposed (its linear pitch mode is unstable at 15 kts, so the linear
model integrated in time has no stationary response; the records are what its frequency-domain
transfer function claims), and the self-excited pitch cycle the non-linear model has in calm water at
this speed is given beside them (``gapping``).

The sea of the records is dense (``sim_components``): ahead at 15 kt the encounter map stretches the
spacing of the components by 1 + 2Vω_i/g (4.5 at the peak), and with 200 components it was wider than the
Welch bin, so bins held no wave and the H1 band held the true |H| at 73 % of the frequencies; the
segment is 102.4 s, since at 51.2 s the window's smearing of the steep |H| across (a bias the random-error
band does not count) left it at 80 % there.  The chance of a double peak in one raw FFT is drawn on a
sea of its own, ``mc_components`` of Rayleigh amplitudes, enough at the raw FFT's 0.31 rad/s (:func:`run`).
The model's pitch from abeam is given in both along-hull wave-number conventions (``cross_pitch_rms_deg``):
the runs use ``hull_wavenumber`` (projected: at 90° k_x = 0, the wave uniform along the hull).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr
from scipy.signal import resample_poly

from xr3model.frequency import irregular, trial
from xr3model.nonlinear.regular_waves import exact_model, stable_cycle
from xr3model.params import CraftParams
from xr3model.sea import seaway, spectra, waves
from xr3model.study.chapters.seas import SeaSettings
from xr3model.study.registry import finish
from xr3model.study.settings import Part, estimate, setting

CRAFT = {"speed_kts": 15.0}
DEG = 180 / np.pi
#: ch. VI.C.2: the double peak of the observed pitch rate.
THESIS_DOUBLE_PEAK = (4.35, 5.25)


@dataclass(frozen=True)
class Settings(SeaSettings):
    headings_deg: list = setting([180.0, 90.0, 0.0], "degree", "runs: into (180), across (90) and with (0) the sea",
                                 lo=0.0, hi=180.0)
    wave_forcing: str = setting("relative", "", "wave forcing of the records' transfer function",
                                choices=waves.WAVE_FORCINGS)
    hull_wavenumber: str = setting("projected", "", "along-hull wave number", choices=waves.HULL_WAVENUMBERS)
    sim_components: int = setting(2400, "1", "regular waves in the simulated sea: ahead at 15 kt their encounter spacing "
                                  "at the peak is a quarter of the Welch bin (200, wider than the bin, put the true |H| "
                                  "inside the H1 band at 73 % of the frequencies)", lo=10, hi=20000, integer=True)
    mc_components: int = setting(200, "1", "regular waves, of Rayleigh amplitudes, in each raw-FFT record of the "
                                 "double-peak chance (a 20.48 s record resolves 0.31 rad/s)", lo=10, hi=5000,
                                 integer=True)
    sample_rate_hz: float = setting(50.0, "Hz", "the analyser's sampling rate (twice its 25 Hz top frequency)",
                                    lo=1.0, hi=10000.0)
    n_samples: int = setting(1024, "1", "samples of the thesis's one raw FFT (ch. VI.C.2)", lo=64, hi=2**22,
                             integer=True)
    analog_rate_hz: float = setting(1000.0, "Hz", "rate of the simulated analog tape record", lo=10.0, hi=100000.0)
    antialias_hz: float = setting(25.0, "Hz", "Butterworth low pass before sampling (the FFT's top frequency)",
                                  lo=0.1, hi=50000.0)
    antialias_order: int = setting(4, "1", "order of that Butterworth", lo=1, hi=12, integer=True)
    ignition_hz: float = setting(43.0, "Hz", "engine firing frequency (ch. VI.C.1: 20 to 100 Hz with power)",
                                 lo=1.0, hi=1000.0)
    ignition_level: float = setting(3.0, "1", "ignition noise RMS over the channel's motion RMS", lo=0.0, hi=1000.0)
    mains_hz: float = setting(60.0, "Hz", "supply frequency (ch. VI.C.1: 55 to 60 Hz and harmonics)", lo=1.0,
                              hi=1000.0)
    mains_level: float = setting(2.0, "1", "mains noise RMS over the channel's motion RMS", lo=0.0, hi=1000.0)
    floor_level: float = setting(0.05, "1", "broad-band noise RMS over the channel's motion RMS", lo=0.0, hi=1000.0)
    probe_noise_level: float = setting(0.1, "1", "wave-probe noise RMS over the wave's RMS (biases H1 low)", lo=0.0,
                                       hi=1000.0)
    modern_rate_hz: float = setting(200.0, "Hz", "sampling rate of today's record", lo=20.0, hi=100000.0)
    modern_duration_s: float = setting(600.0, "s", "length of today's record", lo=10.0, hi=36000.0)
    segment_s: float = setting(102.4, "s", "Welch segment (Hann, 50 % overlap; 51.2 s smeared the steep |H| across, a "
                               "bias the random-error band leaves out)", lo=1.0, hi=36000.0)
    mc_trials: int = setting(300, "1", "raw-FFT records drawn for the chance of a double peak", lo=1, hi=1_000_000,
                             integer=True)

    def check(self):
        super().check()
        if self.antialias_hz >= self.analog_rate_hz / 2:
            raise ValueError(f"antialias_hz={self.antialias_hz!r} must be below analog_rate_hz/2={self.analog_rate_hz / 2:g}")
        if self.sample_rate_hz > self.analog_rate_hz:
            raise ValueError(f"sample_rate_hz={self.sample_rate_hz!r} must not exceed analog_rate_hz={self.analog_rate_hz!r}")
        if abs(self.analog_rate_hz / self.sample_rate_hz - round(self.analog_rate_hz / self.sample_rate_hz)) > 1e-9:
            raise ValueError(f"analog_rate_hz={self.analog_rate_hz!r} must be a whole multiple of sample_rate_hz")
        if self.segment_s > self.modern_duration_s / 2:
            raise ValueError(f"segment_s={self.segment_s!r} must be at most half of modern_duration_s={self.modern_duration_s!r}")

    def cost(self):
        """Per heading of ``headings_deg``: the analog record (``n_samples`` at ``analog_rate_hz``), today's record
        (made at ``GEN_RATE_HZ`` from the ``sim_components`` waves, resampled to ``modern_rate_hz``, reduced), the
        sea's own per-wave work, and the double-peak chance (``mc_trials`` records of ``n_samples`` from
        ``mc_components`` waves).  Seconds per unit measured here by ``benchmarks/study_cost.py`` and held at about
        twice: 1 ns per record sample and wave, 2.6 µs per sample of today's record, 0.3 ms per wave, 0.35 µs per
        sample of a drawn record; bytes: the records (200 B an analog, 150 B a modern sample), the phasor block
        (1024 times × waves, complex, twice) and the drawn records (complex); the calm-water cycle (2-3 s) at 4 s."""
        heads = len(self.headings_deg)
        t_raw = self.n_samples * round(self.analog_rate_hz / self.sample_rate_hz)
        t_gen = round(self.modern_duration_s * GEN_RATE_HZ)
        t_mod = t_gen * round(self.modern_rate_hz / GEN_RATE_HZ)
        waves_, mc = self.sim_components, self.mc_components
        drawn = self.mc_trials * self.n_samples
        return estimate(
            Part(4.0, 0.0, "its calm-water cycle and the transfer functions"),
            Part(heads * (2e-9 * waves_ * t_raw + 5e-6 * t_raw), 200.0 * t_raw,
                 self.named("n_samples", "analog_rate_hz", "sample_rate_hz", "sim_components")),
            Part(heads * (2e-9 * waves_ * t_gen + 5e-6 * t_mod), 150.0 * t_mod + 40.0 * t_gen,
                 self.named("modern_duration_s", "modern_rate_hz", "sim_components")),
            Part(heads * 6e-4 * waves_, 2 * 16 * 1024 * waves_, self.named("sim_components", "headings_deg")),
            Part(heads * (7e-7 * drawn + 2e-9 * drawn * mc), 16.0 * self.n_samples * mc + 24.0 * drawn + 16.0 * mc * self.mc_trials,
                 self.named("mc_trials", "n_samples", "mc_components")))


PLOT_OMEGA = np.linspace(0.05, 7.85, 400)          # the thesis's plotted range, 0 to 7.85 rad/s


def _noisy(t, clean, s: Settings, rng):
    rms = np.sqrt(np.mean(clean**2))
    return (clean + trial.ignition_noise(t, s.ignition_hz, s.ignition_level * rms, rng)
            + trial.mains_noise(t, s.mains_hz, s.mains_level * rms, rng)
            + s.floor_level * rms * rng.standard_normal(len(t)))


#: Rate (Hz) at which today's record is made from the components before it is resampled to ``modern_rate_hz``.
GEN_RATE_HZ = 25.0


def modern_trial(p: CraftParams, s: Settings, sea: seaway.IrregularSea, rng, omega_i, tf_pitch_deg, wave_spectrum):
    """Today's chain in ``sea``: pitch (with the noise of ``_noisy``) and a wave probe (with its own noise)
    recorded for ``modern_duration_s`` at ``modern_rate_hz``, reduced by ``trial.modern_reduction``; with
    the H1 the record estimates (``trial.true_h1`` of ``tf_pitch_deg`` over ``omega_i``) and its input
    spectrum at the Welch frequencies.  Returns ``(reduction, true H1, input spectrum)``."""
    t_gen = np.arange(int(round(s.modern_duration_s * GEN_RATE_HZ))) / GEN_RATE_HZ
    up = int(round(s.modern_rate_hz / GEN_RATE_HZ))
    t_mod = np.arange(len(t_gen) * up) / s.modern_rate_hz
    gen = trial.motion_records(p, sea, s.wave_forcing, t_gen)
    pitch = _noisy(t_mod, resample_poly(gen["pitch_deg"], up, 1), s, rng)
    wave = resample_poly(gen["wave_ft"], up, 1)
    wave = wave + s.probe_noise_level * np.sqrt(np.mean(wave**2)) * rng.standard_normal(len(wave))
    red = trial.modern_reduction(wave, pitch, s.modern_rate_hz, s.mains_hz, s.segment_s)
    h_true, s_in = trial.true_h1(p, omega_i, tf_pitch_deg, wave_spectrum, p.speed_kts, sea.heading_deg,
                                 np.maximum(red["omega"], 1e-6))
    return red, h_true, s_in


def analysed(input_spectrum):
    """The Welch frequencies the H1 summary is taken over: the wave's spectrum above a tenth of its peak."""
    return input_spectrum > 0.1 * np.nanmax(input_spectrum)


def in_band(reduction, h_true):
    """Where the true |H1| lies inside the estimate's 95 % band."""
    return (np.abs(h_true) >= reduction["h1_lo"]) & (np.abs(h_true) <= reduction["h1_hi"])


def h1_coverage(p: CraftParams, s: Settings, heading_deg: float, seed: int) -> tuple[int, int]:
    """(frequencies inside the band, frequencies analysed) of today's chain in one realisation of the
    chapter's sea at ``heading_deg`` (the chain of :func:`run`, its sea and noise drawn from ``seed``)."""
    rng = np.random.default_rng(seed)
    wi = np.geomspace(0.3, 12.0, 1500)
    tf = irregular.transfer_functions(p, wi, p.speed_kts, heading_deg, hull_wavenumber=s.hull_wavenumber,
                                      wave_forcings=(s.wave_forcing,)).isel(forcing=0, speed_kts=0, heading_deg=0)
    sea = seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.jonswap_gamma, heading_deg, seed=int(rng.integers(2**62)),
                         n_components=s.sim_components, hull_wavenumber=s.hull_wavenumber)
    red, h_true, s_in = modern_trial(p, s, sea, rng, wi, DEG * tf.tf_pitch.values, s.wave_spectrum(wi))
    band = analysed(s_in)
    return int(np.sum(in_band(red, h_true)[band])), int(np.sum(band))


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    rng = np.random.default_rng(s.seed)
    heads = list(s.headings_deg)
    wi = np.geomspace(0.3, 12.0, 1500)
    tf = irregular.transfer_functions(p, wi, p.speed_kts, heads, hull_wavenumber=s.hull_wavenumber,
                                      wave_forcings=(s.wave_forcing,)).isel(forcing=0, speed_kts=0)
    spec = s.wave_spectrum(wi)
    out = {}
    raw_len = len(trial.raw_spectrum(np.zeros(s.n_samples), s.sample_rate_hz)[0])
    for k in ("raw_pitch", "raw_pitch_rate"):
        out[k] = np.empty((len(heads), raw_len))
    model = {k: np.empty((len(heads), len(PLOT_OMEGA))) for k in ("model_pitch_spectrum", "model_pitch_rate_spectrum",
                                                                  "model_wave_spectrum", "model_pitch_tf_abs")}
    welch_keys = ("welch_pitch", "welch_wave", "coherence", "h1_abs", "h1_phase_deg", "h1_lo", "h1_hi", "h1_true_abs",
                  "h1_true_phase_deg", "h1_input_spectrum")
    welch = None
    summary = {k: np.empty(len(heads)) for k in ("h1_median_error", "h1_in_band_fraction", "n_averages",
                                                 "folded_rate_peaks", "double_peak_probability")}
    t_raw = np.arange(int(round(s.n_samples * s.analog_rate_hz / s.sample_rate_hz))) / s.analog_rate_hz
    step = int(round(s.analog_rate_hz / s.sample_rate_hz))
    for i, h in enumerate(heads):
        sea_seed = int(rng.integers(2**62))
        sea = seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.jonswap_gamma, h, seed=sea_seed,
                             n_components=s.sim_components, hull_wavenumber=s.hull_wavenumber)
        # the thesis's chain: analog record with noise, Butterworth at 25 Hz, sampled, one raw FFT
        rec = trial.motion_records(p, sea, s.wave_forcing, t_raw)
        for key, chan in (("raw_pitch", "pitch_deg"), ("raw_pitch_rate", "pitch_rate_deg_s")):
            analog = _noisy(t_raw, rec[chan], s, rng)
            sampled = trial.antialias(analog, s.analog_rate_hz, s.antialias_hz, s.antialias_order)[::step]
            raw_omega, out[key][i] = trial.raw_spectrum(sampled, s.sample_rate_hz)
        # the model: output spectra over |omega_e| (folded) and the transfer function
        th = tf.tf_pitch.sel(heading_deg=h).values
        we = tf.omega_e.sel(heading_deg=h).values
        for key, x in (("model_pitch_spectrum", DEG * th), ("model_pitch_rate_spectrum", DEG * 1j * we * th),
                       ("model_wave_spectrum", np.ones_like(th))):
            model[key][i] = spectra.encounter_spectrum(p, wi, np.abs(x) ** 2 * spec, p.speed_kts, h, PLOT_OMEGA)
        hm, _ = trial.true_h1(p, wi, DEG * th, spec, p.speed_kts, h, PLOT_OMEGA)
        model["model_pitch_tf_abs"][i] = np.abs(hm)
        summary["folded_rate_peaks"][i] = len([j for j in range(1, len(PLOT_OMEGA) - 1)
                                               if 3.5 <= PLOT_OMEGA[j] <= 6.5
                                               and model["model_pitch_rate_spectrum"][i, j] >= model["model_pitch_rate_spectrum"][i, j - 1]
                                               and model["model_pitch_rate_spectrum"][i, j] > model["model_pitch_rate_spectrum"][i, j + 1]])
        # today's chain: a long record at 200 Hz with a wave probe, notched, decimated, Welch and H1
        red, h_true, s_in = modern_trial(p, s, sea, rng, wi, DEG * th, spec)
        w_om = red["omega"]
        if welch is None:
            welch = {k: np.empty((len(heads), len(w_om))) for k in welch_keys}
        for key, v in (("welch_pitch", red["syy"]), ("welch_wave", red["sxx"]), ("coherence", red["coherence"]),
                       ("h1_abs", np.abs(red["h1"])), ("h1_phase_deg", np.degrees(np.angle(red["h1"]))),
                       ("h1_lo", red["h1_lo"]), ("h1_hi", red["h1_hi"]), ("h1_true_abs", np.abs(h_true)),
                       ("h1_true_phase_deg", np.degrees(np.angle(h_true))), ("h1_input_spectrum", s_in)):
            welch[key][i] = v
        band = analysed(s_in)
        err = np.abs(np.abs(red["h1"][band]) / np.abs(h_true[band]) - 1)
        summary["h1_median_error"][i] = float(np.nanmedian(err))
        summary["h1_in_band_fraction"][i] = float(np.mean(in_band(red, h_true)[band]))
        summary["n_averages"][i] = red["n_averages"]
        # the chance that one raw FFT of a Gaussian sea shows a double peak in pitch rate (no noise, no non-linearity)
        mc = seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.jonswap_gamma, h, seed=sea_seed, n_components=s.mc_components,
                            hull_wavenumber=s.hull_wavenumber)
        tfc = irregular.transfer_functions(p, mc.omega_i, p.speed_kts, h, hull_wavenumber=s.hull_wavenumber,
                                           wave_forcings=(s.wave_forcing,)).isel(forcing=0, heading_deg=0, speed_kts=0)
        comp_rate = DEG * 1j * tfc.omega_e.values * tfc.tf_pitch.values
        t_s = np.arange(s.n_samples) / s.sample_rate_hz
        e = np.exp(1j * np.multiply.outer(t_s, mc.omega_e(p)))
        g = (rng.standard_normal((s.mc_components, s.mc_trials)) + 1j * rng.standard_normal((s.mc_components, s.mc_trials)))
        g *= (mc.amplitude_ft * comp_rate / np.sqrt(2))[:, None]
        recs = (e @ g).imag
        hits = 0
        for n in range(s.mc_trials):
            om, sp = trial.raw_spectrum(recs[:, n], s.sample_rate_hz)
            hits += trial.double_peaks(om, sp)
        summary["double_peak_probability"][i] = hits / s.mc_trials
    ds = xr.Dataset(coords={"heading_deg": heads, "raw_omega": raw_omega, "omega_e_plot": PLOT_OMEGA, "welch_omega": w_om})
    for k, v in out.items():
        ds[k] = (("heading_deg", "raw_omega"), v)
    for k, v in model.items():
        ds[k] = (("heading_deg", "omega_e_plot"), v)
    for k, v in welch.items():
        ds[k] = (("heading_deg", "welch_omega"), v)
    for k, v in summary.items():
        ds[k] = ("heading_deg", v)
    # the model's pitch from abeam in both along-hull wave-number conventions (the runs use hull_wavenumber)
    conventions = [s.hull_wavenumber] + [c for c in waves.HULL_WAVENUMBERS if c != s.hull_wavenumber]
    ds = ds.assign_coords(hull_wavenumber=conventions)
    ds["cross_pitch_rms_deg"] = ("hull_wavenumber", [DEG * np.sqrt(np.trapezoid(np.abs(irregular.transfer_functions(
        p, wi, p.speed_kts, 90.0, hull_wavenumber=c, wave_forcings=(s.wave_forcing,)).tf_pitch.values.ravel()) ** 2
        * spec, wi)) for c in conventions])
    # aliasing of an ignition line into the plotted band, over the firing frequency
    ign = np.linspace(20.0, 100.0, 1601)
    harm = np.arange(1, 7)
    f_alias = trial.alias_hz(np.multiply.outer(ign, harm), s.sample_rate_hz)
    gain = trial.butterworth_gain(np.multiply.outer(ign, harm), s.antialias_hz, s.antialias_order) / harm
    target = THESIS_DOUBLE_PEAK[1] / (2 * np.pi)
    resolution = s.sample_rate_hz / s.n_samples
    hit = np.abs(f_alias - target) <= resolution / 2
    ds = ds.assign_coords(ignition_scan_hz=ign)
    ds["alias_gain_at_second_peak"] = ("ignition_scan_hz", np.where(hit, gain, 0.0).max(axis=1))
    ds["ignition_alias_rad_s"] = ("ignition_scan_hz", 2 * np.pi * f_alias[:, 0])
    # record lengths for a stated confidence
    db = np.array([3.0, 1.0, 0.5])
    coh = np.array([0.5, 0.8, 0.9, 0.95])
    ds = ds.assign_coords(half_width_db=db, target_coherence=coh)
    ds["averages_spectrum"] = ("half_width_db", [trial.averages_for_spectrum(d) for d in db])
    ds["averages_gain"] = (("half_width_db", "target_coherence"), [[trial.averages_for_gain(d, c) for c in coh] for d in db])
    res = 2 * np.pi * s.sample_rate_hz / s.n_samples
    ds["record_spectrum_s"] = ("half_width_db", [trial.record_needed_s(res, n) for n in ds.averages_spectrum.values])
    ds["record_gain_s"] = (("half_width_db", "target_coherence"),
                           [[trial.record_needed_s(res, n) for n in row] for row in ds.averages_gain.values])
    lo, hi = trial.chi2_band(1.0)
    ds["raw_fft_band_lo"], ds["raw_fft_band_hi"] = lo, hi
    ds["raw_resolution_rad_s"] = res
    cycle = stable_cycle(exact_model(p))
    ds["lc_pred_rad_s"] = cycle.omega_rad_s if cycle else np.nan
    ds["lc_pred_deg"] = float(np.degrees(cycle.theta_amplitude_rad)) if cycle else np.nan
    ds["thesis_double_peak_rad_s"] = ("peak", list(THESIS_DOUBLE_PEAK))
    return finish(ds, "sea_trial", p, s)
