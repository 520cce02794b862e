"""The non-linear model of ch. II in irregular seas, beside the linear prediction (our extension).

The same random-phase realisation as ``irregular_seas`` (the reference sea and heading, the same seed),
scaled to each of ``nl_hs_ft`` at the same T_p, runs the non-linear model (``irregular_runs.nonlinear_run``,
``forces.derivative`` with the wave inside the cushion and every load on the relative immersion, the
"relative" forcing) for the chapter's craft (the listing-3 fin by default) and the thesis's craft (no
fin).  Each run is reduced to its RMS pitch and the fraction of time its bow seal is clear of the local
surface, beside the linear model's spectral prediction (RMS, and the Gaussian fraction Φ(−r0/σ_r)) with
the sampling error of a record of that length, and — where the linear model is stable — the linear
model integrated in time in the same sea (the paired comparison: what is left is the non-linearity).
A run whose plenum meets the water is frozen there and marked (``nl_ok`` = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.frequency import irregular
from xr3model.model.linear import linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.ridecontrol.plant import TRIAL_SEA
from xr3model.sea import seaway, spectra, waves
from xr3model.study.chapters.irregular_seas import CRAFT, _component_responses, contact_r0  # noqa: F401  (CRAFT: this study's craft)
from xr3model.study.chapters.seas import SeaSettings
from xr3model.study.registry import finish
from xr3model.study.settings import Part, estimate, setting
from xr3model.timedomain import irregular_runs


@dataclass(frozen=True)
class Settings(SeaSettings):
    heading_deg: float = setting(180.0, "degree", "heading: 0 following, 90 cross, 180 ahead", lo=0.0, hi=180.0)
    hull_wavenumber: str = setting("projected", "", "along-hull wave number: projected -k cos(heading), or the "
                                   "thesis's k at every heading", choices=waves.HULL_WAVENUMBERS)
    #: half, once and twice the trial's H_s
    nl_hs_ft: list = setting([TRIAL_SEA.hs_ft / 2, TRIAL_SEA.hs_ft, 2 * TRIAL_SEA.hs_ft], "ft",
                             "sea states H_s (at the chapter's T_p)", lo=0.0, hi=30.0, lo_open=True, increasing=True)
    sim_components: int = setting(150, "1", "regular waves in a simulated sea", lo=10, hi=5000, integer=True)
    sim_settle_s: float = setting(16.0, "s", "start of each run discarded (the sea is ramped in over its first half)",
                                  lo=0.0, hi=3600.0)
    nl_duration_s: float = setting(30.0, "s", "analysed record of each run (after sim_settle_s)", lo=1.0, hi=36000.0)
    nl_dt_s: float = setting(0.02, "s", "RK4 step (0.04 s goes unstable when the bow seal gaps: the gap leak is fast)",
                             lo=0.001, hi=0.045)
    omega_i_min: float = setting(0.3, "rad s-1", "lowest incident frequency of the linear prediction", lo=0.0, hi=100.0,
                                 lo_open=True)
    omega_i_max: float = setting(12.0, "rad s-1", "highest incident frequency of the linear prediction", lo=0.0,
                                 hi=100.0, lo_open=True)
    n_frequencies: int = setting(1200, "1", "exponentially spaced incident frequencies", lo=50, hi=100_000,
                                 integer=True)

    def check(self):
        super().check()
        for hs in self.nl_hs_ft:
            try:
                spectra.check_sea(self.spectrum, hs, self.tp_s, self.jonswap_gamma)
            except ValueError as err:
                raise ValueError(f"nl_hs_ft={hs!r}: {err}") from None
        if not self.omega_i_min < self.omega_i_max:
            raise ValueError(f"omega_i_min={self.omega_i_min!r} must be below omega_i_max={self.omega_i_max!r}")

    def frequencies(self):
        return np.geomspace(self.omega_i_min, self.omega_i_max, self.n_frequencies)

    def cost(self):
        """Per craft (two: the chapter's fin and none), the non-linear and linear runs by RK4 over
        ``sim_settle_s + nl_duration_s`` at ``nl_dt_s`` for every sea state of ``nl_hs_ft`` at once: measured here by
        ``benchmarks/study_cost.py`` at 1.3 ms per step and craft (three seas) and 1.65 µs more per step, craft and
        wave, held at twice that; the records (10 kB per step and sea state) and the tabulated sea (a block of 1001
        times × waves × seas, complex, four times); the spectral prediction over ``n_frequencies``; 3 s for the trims
        and the realised seas."""
        steps = round((self.sim_settle_s + self.nl_duration_s) / self.nl_dt_s)
        seas, waves_ = len(self.nl_hs_ft), self.sim_components
        per_step = 2 * (2.6e-3 * (1 + seas / 3) / 2 + 3.3e-6 * waves_ * seas / 3)
        return estimate(
            Part(3.0, 0.0, "its trims and seas"),
            Part(per_step * steps, 1e4 * steps * seas + 64 * 1001 * waves_ * seas,
                 self.named("sim_settle_s", "nl_duration_s", "nl_dt_s", "sim_components", "nl_hs_ft")),
            Part(2 * 2e-4 * self.n_frequencies, 3000.0 * self.n_frequencies, self.named("n_frequencies")))


KEYS = ("nl_pitch_rms_deg", "nl_gap_fraction", "nl_linear_pitch_rms_deg", "nl_linear_gap_fraction",
        "nl_spectral_pitch_rms_deg", "nl_spectral_gap_fraction", "nl_gap_fraction_std", "nl_pitch_rms_std_deg",
        "nl_ok", "nl_pitch_mode_real_s")


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    wi = s.frequencies()
    scales = np.asarray(s.nl_hs_ft) / s.hs_ft
    fins = sorted({p.fin_area_ft2, 0.0}, reverse=True)
    shape = (len(fins), len(s.nl_hs_ft))
    out = {k: np.full(shape, np.nan) for k in KEYS}
    n_t = int(round((s.sim_settle_s + s.nl_duration_s) / s.nl_dt_s)) + 1
    theta = np.full(shape + (n_t,), np.nan)
    bow = np.full(shape + (n_t,), np.nan)
    for i, fin in enumerate(fins):
        pc = p.replace(fin_area_ft2=fin)
        op = trim(pc)
        lm = linearize(op)
        r0 = contact_r0(pc, op)
        pitch_real = {m.name: m for m in lm.modes()}["pitch"].eigenvalue.real
        stable = bool(np.all(lm.eigenvalues().real < 0))
        sea = seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.jonswap_gamma, s.heading_deg, seed=s.seed,
                             n_components=s.sim_components, hull_wavenumber=s.hull_wavenumber, wave_forcing="relative",
                             ramp_s=s.sim_settle_s / 2, scales=scales, band=(0.5, 3.0))
        sim = irregular_runs.nonlinear_run(pc, op, sea, s.sim_settle_s + s.nl_duration_s, dt_s=s.nl_dt_s)
        keep = sim["time_s"] >= s.sim_settle_s
        theta[i], bow[i] = np.degrees(sim["theta_rad"].T), sim["bow_immersion_ft"].T
        if stable:
            single = [seaway.IrregularSea(sea.omega_i, sea.amplitude_ft[:, n], sea.phase_rad[:, n], sea.heading_deg,
                                          sea.hull_wavenumber, "relative", sea.ramp_s) for n in range(len(scales))]
            lin = irregular_runs.linear_run(lm, [(sv, "relative") for sv in single], s.sim_settle_s + s.nl_duration_s,
                                    dt_s=s.nl_dt_s)
        tf = irregular.transfer_functions(pc, wi, pc.speed_kts, s.heading_deg, hull_wavenumber=s.hull_wavenumber,
                                          wave_forcings=("relative",)).isel(forcing=0, heading_deg=0, speed_kts=0)
        resp, we = _component_responses(pc, sea, "relative", ("pitch",))
        for n, hs in enumerate(s.nl_hs_ft):
            spec = s.wave_spectrum(wi, hs)
            out["nl_ok"][i, n] = float(sim["ok"][n])
            out["nl_pitch_mode_real_s"][i, n] = pitch_real
            if sim["ok"][n]:
                out["nl_pitch_rms_deg"][i, n] = np.degrees(np.sqrt(np.mean(sim["theta_rad"][keep, n] ** 2)))
                out["nl_gap_fraction"][i, n] = float(np.mean(sim["bow_immersion_ft"][keep, n] < 0))
            if stable:
                out["nl_linear_pitch_rms_deg"][i, n] = np.degrees(np.sqrt(np.mean(lin["theta_rad"][keep, n] ** 2)))
                out["nl_linear_gap_fraction"][i, n] = float(np.mean(lin["bow_immersion_ft"][keep, n] + r0 < 0))
            m0_th = float(np.trapezoid(np.abs(tf.tf_pitch.values) ** 2 * spec, wi))
            m0_r = float(np.trapezoid(np.abs(tf.tf_bow_immersion.values) ** 2 * spec, wi))
            out["nl_spectral_pitch_rms_deg"][i, n] = np.degrees(np.sqrt(m0_th))
            out["nl_spectral_gap_fraction"][i, n] = float(spectra.exceedance_fraction(m0_r, r0))
            c = sea.amplitude_ft[:, n] * np.abs(resp["pitch"])
            out["nl_pitch_rms_std_deg"][i, n] = np.degrees(spectra.sampling_std_of_mean_square(c, we, s.nl_duration_s)
                                                           / (2 * np.sqrt(np.sum(c**2) / 2)))
            out["nl_gap_fraction_std"][i, n] = irregular.gap_fraction_sampling_std(
                tf.tf_bow_immersion.values, spec, tf.omega_e.values, wi, r0, s.nl_duration_s)
    dims = ("craft_fin_area_ft2", "nl_hs_ft")
    ds = xr.Dataset({k: (dims, v) for k, v in out.items()},
                    coords={"craft_fin_area_ft2": fins, "nl_hs_ft": list(s.nl_hs_ft),
                            "nl_time_s": s.nl_dt_s * np.arange(n_t)})
    ds["nl_theta_deg"] = (dims + ("nl_time_s",), theta)
    ds["nl_bow_immersion_ft"] = (dims + ("nl_time_s",), bow)
    ds["trim_bow_immersion_ft"] = contact_r0(p, trim(p))
    return finish(ds, "irregular_nonlinear", p, s)
