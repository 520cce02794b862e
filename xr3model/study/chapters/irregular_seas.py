"""Irregular seas (our extension of ch. I, V–VII): motions, bow-seal gapping and habitability over speed,
heading and sea state, with every wave forcing (``waves.WAVE_FORCINGS``), and the checks by simulation.

Sections of the dataset:

* the reference sea (the chapter's speed, heading and spectrum; by default the sea of the ch. VI trial):
  response spectra over ω_i and over |ω_e|, and the statistics of ``irregular.statistics``; the headline
  statistics again at each JONSWAP γ of ``GAMMAS`` (``gamma_*``: the trial sea's γ is DNV-RP-C205's, 1, and
  the JONSWAP mean 3.3 moves the numbers) and from abeam in each along-hull wave-number convention
  (``cross_*``: at 90° the projected k_x = −k cos β is 0, the thesis's k_x = k);
* operability: every criterion of ``habitability.CRITERIA`` over (forcing, H_s, heading, speed), the sea
  state growing at a fixed steepness with DNV-RP-C205's γ for that steepness (``spectra.dnv_gamma``), and
  the H_s at which the first criterion fails;
* the linear check: the linear model integrated in time in a random-phase realisation of the reference
  sea (ahead and following), beside the spectral RMS and the exact sampling error of a finite record.

The craft carries the control fin of listing 3 (5 ft²) by default: the thesis's craft has an unstable
linear pitch mode above 8 kts (``root_locus``; the pitch-mode growth rate of both crafts is in the
dataset), so its linear model has no stationary response — its spectral statistics would be those of a
periodic solution through a negatively damped resonance, as large as the frequency grid lets them be.
Set ``fin_area_ft2 = 0`` for the thesis's craft: the statistics are then computed all the same and the
time-domain check is skipped (NaN).  The non-linear model in these seas is the next chapter,
``irregular_nonlinear``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from xr3model.frequency import habitability, irregular
from xr3model.model.forces import end_drafts
from xr3model.model.linear import linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.sea import seaway, spectra, waves
from xr3model.study.chapters.seas import SeaSettings
from xr3model.study.registry import finish
from xr3model.study.settings import Part, estimate, setting
from xr3model.timedomain import irregular_runs

#: JONSWAP γ of the reference-sea table: DNV-RP-C205 §3.5.5.5's for the trial sea, and the JONSWAP mean.
GAMMAS = (1.0, 3.3)
#: The statistics that table, and the cross-sea one, repeat.
HEADLINE = ("heave_rms_ft", "pitch_rms_deg", "accel_rms_g", "wk_rms_m_s2", "bow_immersion_rms_ft", "gap_time_fraction",
            "gap_rate_per_s", "gap_cycle_probability")

#: ch. VI: the trial was run at 15 kts; the listing-3 fin makes the linear pitch mode stable (module docstring).
CRAFT = {"speed_kts": 15.0, "fin_area_ft2": 5.0}
#: The forcings whose irregular-sea statistics the figures compare.
SHOWN = ("thesis", "relative")


@dataclass(frozen=True)
class Settings(SeaSettings):
    heading_deg: float = setting(180.0, "degree", "heading of the reference sea: 0 following, 90 cross, 180 ahead",
                                 lo=0.0, hi=180.0)
    exposure_h: float = setting(2.0, "h", "exposure for the motion-sickness dose (ISO 2631-1 Annex D)", lo=0.0, hi=24.0,
                                lo_open=True)
    hull_wavenumber: str = setting("projected", "", "along-hull wave number: projected -k cos(heading), or the "
                                   "thesis's k at every heading", choices=waves.HULL_WAVENUMBERS)
    omega_i_min: float = setting(0.3, "rad s-1", "lowest incident frequency of the moments", lo=0.0, hi=100.0,
                                 lo_open=True)
    omega_i_max: float = setting(12.0, "rad s-1", "highest incident frequency of the moments", lo=0.0, hi=100.0,
                                 lo_open=True)
    n_frequencies: int = setting(1200, "1", "exponentially spaced incident frequencies", lo=50, hi=100_000,
                                 integer=True)
    speeds_kts: list = setting([5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0, 32.5, 35.0], "kt",
                               "speeds of the operability picture", lo=0.0, hi=60.0, increasing=True)
    headings_deg: list = setting([0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0, 150.0, 165.0, 180.0],
                                 "degree", "headings of the operability picture", lo=0.0, hi=180.0, increasing=True)
    operability_hs_ft: list = setting([0.25, 0.5, 1.0, 2.0], "ft", "sea states drawn in the polar operability plot",
                                      lo=0.0, hi=30.0, lo_open=True, increasing=True)
    operability_steepness: float = setting(0.04, "1", "steepness 2 pi Hs/(g Tp^2) of the operability seas (1/25: "
                                           "T_p/sqrt(H_s) of 4.01 s/m^0.5 with the listings' G, where DNV-RP-C205 gives them gamma 3.11)",
                                           lo=0.0, hi=1 / 15, lo_open=True)
    sim_components: int = setting(200, "1", "regular waves in a simulated sea", lo=10, hi=5000, integer=True)
    sim_duration_s: float = setting(240.0, "s", "analysed record of the linear check (after sim_settle_s)", lo=1.0,
                                    hi=36000.0)
    sim_settle_s: float = setting(30.0, "s", "start of the record discarded in the checks (the sea is ramped in "
                                  "over its first half)", lo=0.0, hi=3600.0)

    def check(self):
        super().check()
        if not self.omega_i_min < self.omega_i_max:
            raise ValueError(f"omega_i_min={self.omega_i_min!r} must be below omega_i_max={self.omega_i_max!r}")
        wp = 2 * np.pi / self.tp_s
        if not self.omega_i_min <= 0.5 * wp and 4 * wp <= self.omega_i_max:
            raise ValueError(f"tp_s={self.tp_s!r}: the frequency grid [{self.omega_i_min:g}, {self.omega_i_max:g}] rad/s "
                             f"must cover 0.5 to 4 times the peak frequency {wp:.3g} rad/s")

    def frequencies(self):
        return np.geomspace(self.omega_i_min, self.omega_i_max, self.n_frequencies)

    def cost(self):
        """The stages of :func:`run`, each with seconds per unit measured here by ``benchmarks/study_cost.py`` and
        held with a margin of about 2: the reference sea and its alternatives (five transfer functions of every
        forcing over ``n_frequencies``: 0.1 ms a frequency), the operability picture (0.016 s per speed and heading
        at 45 sea states of up to 600 frequencies), the linear check (RK4 at 0.04 s over four seas of
        ``sim_components`` waves: 0.09 µs per step and wave; its phasor blocks, 1024 times × waves, complex) and the
        pitch mode (two trims a speed)."""
        pairs, seas = len(self.speeds_kts) * len(self.headings_deg), 41 + len(self.operability_hs_ft)
        steps = round((self.sim_settle_s + self.sim_duration_s) / 0.04)
        return estimate(
            Part(2e-4 * self.n_frequencies, 3000.0 * self.n_frequencies, self.named("n_frequencies")),
            Part(0.03 * pairs * seas / 45 * min(self.n_frequencies, 600) / 600,
                 1e7 * len(self.headings_deg) * seas / 45 + 5e4 * pairs * seas / 45,
                 self.named("speeds_kts", "headings_deg", "operability_hs_ft")),
            Part(2e-7 * steps * self.sim_components * 4, 1000.0 * steps + 2 * 16 * 1024 * self.sim_components,
                 self.named("sim_settle_s", "sim_duration_s", "sim_components")),
            Part(0.01 * len(self.speeds_kts), 0.0, self.named("speeds_kts")))


def operability_seas(s: Settings, g_ft_s2: float):
    """The sea states of the operability picture: H_s on a log grid (with the plotted ones), T_p at the
    chosen steepness."""
    hs = np.unique(np.concatenate([np.geomspace(0.05, 8.0, 41), s.operability_hs_ft]))
    tp = np.sqrt(2 * np.pi * hs / (g_ft_s2 * s.operability_steepness))
    return hs, tp


def _spectrum(s: Settings, omega, hs, tp, gamma=None):
    return spectra.spectrum(s.spectrum, omega, hs, tp, s.jonswap_gamma if gamma is None else gamma)


def headline(p: CraftParams, s: Settings, r0: float, heading_deg: float, hull_wavenumber: str, gamma: float):
    """The ``HEADLINE`` statistics of the reference speed and sea (at ``gamma``) from ``heading_deg``."""
    wi = s.frequencies()
    tf = irregular.transfer_functions(p, wi, p.speed_kts, heading_deg, hull_wavenumber=hull_wavenumber)
    spec = xr.DataArray(_spectrum(s, wi, s.hs_ft, s.tp_s, gamma), dims="omega_i", coords={"omega_i": wi})
    stats = irregular.statistics(tf.isel(heading_deg=0, speed_kts=0, drop=True), spec, r0, p.g_ft_s2, 3600 * s.exposure_h)
    return stats[list(HEADLINE)]


def alternatives(p: CraftParams, s: Settings, r0: float) -> xr.Dataset:
    """The headline statistics at each γ of ``GAMMAS`` (``gamma_*``), and from abeam in both along-hull
    wave-number conventions (``cross_*``)."""
    gam = xr.concat([headline(p, s, r0, s.heading_deg, s.hull_wavenumber, g) for g in GAMMAS],
                    dim=xr.DataArray(list(GAMMAS), dims="sea_gamma", name="sea_gamma"))
    conventions = [s.hull_wavenumber] + [c for c in waves.HULL_WAVENUMBERS if c != s.hull_wavenumber]
    cross = xr.concat([headline(p, s, r0, 90.0, c, s.jonswap_gamma) for c in conventions],
                      dim=xr.DataArray(conventions, dims="hull_wavenumber", name="hull_wavenumber"))
    return xr.merge([gam.rename({k: f"gamma_{k}" for k in HEADLINE}), cross.rename({k: f"cross_{k}" for k in HEADLINE})])


def reference(p: CraftParams, s: Settings, r0: float) -> xr.Dataset:
    wi = s.frequencies()
    tf = irregular.transfer_functions(p, wi, p.speed_kts, s.heading_deg, hull_wavenumber=s.hull_wavenumber)
    tf = tf.isel(heading_deg=0, speed_kts=0, drop=True)
    spec = xr.DataArray(_spectrum(s, wi, s.hs_ft, s.tp_s), dims="omega_i", coords={"omega_i": wi})
    stats = irregular.statistics(tf, spec, r0, p.g_ft_s2, 3600 * s.exposure_h)
    ds = stats.assign(wave_spectrum=spec)
    we = np.geomspace(0.05, 15.0, 700)
    for name, h in (("heave", tf.tf_heave), ("pitch", tf.tf_pitch), ("bow_immersion", tf.tf_bow_immersion),
                    ("accel_cg", tf.tf_accel.sel(location="cg", drop=True))):
        rs = np.abs(h) ** 2 * spec
        ds[f"rs_{name}"] = rs
        ds[f"es_{name}"] = (("forcing", "omega_e_plot"),
                            np.stack([spectra.encounter_spectrum(p, wi, rs.sel(forcing=f).values, p.speed_kts,
                                                                 s.heading_deg, we) for f in tf.forcing.values]))
    ds["ref_omega_e"] = tf.omega_e
    return ds.assign_coords(omega_e_plot=we)


def operability(p: CraftParams, s: Settings, r0_of_speed) -> xr.Dataset:
    wi = np.geomspace(s.omega_i_min, s.omega_i_max, min(s.n_frequencies, 600))
    hs, tp = operability_seas(s, p.g_ft_s2)
    gamma = spectra.dnv_gamma(hs, tp)
    spec = xr.DataArray(np.stack([_spectrum(s, wi, h, t, g) for h, t, g in zip(hs, tp, gamma)]),
                        dims=("sea_hs_ft", "omega_i"), coords={"sea_hs_ft": hs, "omega_i": wi})
    ratios = []
    for v in s.speeds_kts:
        pv = p.replace(speed_kts=float(v))
        tf = irregular.transfer_functions(pv, wi, v, s.headings_deg, hull_wavenumber=s.hull_wavenumber)
        stats = irregular.statistics(tf, spec, r0_of_speed(pv), p.g_ft_s2, 3600 * s.exposure_h)
        ratios.append(irregular.criterion_ratios(stats))
    ratio = xr.concat(ratios, dim="speed_kts").transpose("forcing", "criterion", "sea_hs_ft", "heading_deg", "speed_kts")
    limit, which = irregular.limiting_sea(ratio)
    return xr.Dataset({"criterion_ratio": ratio, "limiting_hs_ft": limit, "limiting_criterion": which,
                       "sea_tp_s": ("sea_hs_ft", tp), "operability_gamma": ("sea_hs_ft", gamma),
                       "criterion_limit": ("criterion", [c.limit for c in habitability.CRITERIA]),
                       "criterion_unit": ("criterion", [c.unit for c in habitability.CRITERIA]),
                       "criterion_source": ("criterion", [c.source for c in habitability.CRITERIA])})


def _component_responses(p, sea, wave_forcing, quantities):
    """Complex response per unit amplitude of each component of ``sea`` (the same transfer functions as
    the spectral statistics, at the component frequencies)."""
    tf = irregular.transfer_functions(p, sea.omega_i, p.speed_kts, sea.heading_deg, hull_wavenumber=sea.hull_wavenumber,
                                      wave_forcings=(wave_forcing,)).isel(forcing=0, heading_deg=0, speed_kts=0)
    return {q: tf[f"tf_{q}"].values for q in quantities}, tf.omega_e.values


CHECK_QUANTITIES = ("heave", "pitch", "bow_immersion")
CHECK_FORCINGS = ("thesis", "relative")
CHECK_HEADINGS = (180.0, 0.0)


def linear_check(p: CraftParams, s: Settings) -> xr.Dataset:
    """RMS of heave, pitch and bow-seal immersion from the linear model integrated in time, against the
    spectral RMS, in ahead and following seas, with the exact random-phase sampling error."""
    pf = p
    lm = linearize(trim(pf))
    stable = bool(np.all(lm.eigenvalues().real < 0))
    seas = {h: seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.jonswap_gamma, h, seed=s.seed, n_components=s.sim_components,
                              hull_wavenumber=s.hull_wavenumber, ramp_s=s.sim_settle_s / 2) for h in CHECK_HEADINGS}
    cases = [(seas[h], f) for f in CHECK_FORCINGS for h in CHECK_HEADINGS]
    run = irregular_runs.linear_run(lm, cases, s.sim_settle_s + s.sim_duration_s, dt_s=0.04) if stable else None
    keep = run["time_s"] >= s.sim_settle_s if stable else None
    wi = s.frequencies()
    spec = xr.DataArray(_spectrum(s, wi, s.hs_ft, s.tp_s), dims="omega_i", coords={"omega_i": wi})
    shape = (len(CHECK_FORCINGS), len(CHECK_HEADINGS), len(CHECK_QUANTITIES))
    out = {k: np.empty(shape) for k in ("check_rms_simulated", "check_rms_components", "check_rms_spectral",
                                        "check_rms_sampling_std")}
    series = {"heave": run["z_ft"], "pitch": run["theta_rad"], "bow_immersion": run["bow_immersion_ft"]} if stable \
        else None
    for i, f in enumerate(CHECK_FORCINGS):
        tf = irregular.transfer_functions(pf, wi, pf.speed_kts, list(CHECK_HEADINGS), hull_wavenumber=s.hull_wavenumber,
                                          wave_forcings=(f,)).isel(forcing=0, speed_kts=0)
        for j, h in enumerate(CHECK_HEADINGS):
            resp, we = _component_responses(pf, seas[h], f, CHECK_QUANTITIES)
            k = cases.index((seas[h], f))
            for q_i, q in enumerate(CHECK_QUANTITIES):
                c = seas[h].amplitude_ft * np.abs(resp[q])
                scale = np.degrees(1.0) if q == "pitch" else 1.0
                out["check_rms_simulated"][i, j, q_i] = scale * np.sqrt(np.mean(series[q][keep, k] ** 2)) if stable \
                    else np.nan
                out["check_rms_components"][i, j, q_i] = scale * np.sqrt(np.sum(c**2) / 2)
                m0 = float((np.abs(tf[f"tf_{q}"].sel(heading_deg=h)) ** 2 * spec).integrate("omega_i"))
                out["check_rms_spectral"][i, j, q_i] = scale * np.sqrt(m0)
                std_ms = spectra.sampling_std_of_mean_square(c, we, s.sim_duration_s)
                out["check_rms_sampling_std"][i, j, q_i] = scale * std_ms / (2 * np.sqrt(np.sum(c**2) / 2))
    dims = ("check_forcing", "check_heading_deg", "check_quantity")
    return xr.Dataset({k: (dims, v) for k, v in out.items()},
                      coords={"check_forcing": list(CHECK_FORCINGS), "check_heading_deg": list(CHECK_HEADINGS),
                              "check_quantity": list(CHECK_QUANTITIES)})


def pitch_mode(p: CraftParams, s: Settings) -> xr.Dataset:
    """Real part and frequency of the linear pitch mode over the operability speeds, for the chapter's
    craft and for the thesis's (no fin)."""
    fins = sorted({0.0, p.fin_area_ft2})
    real = np.empty((len(fins), len(s.speeds_kts)))
    imag = np.empty_like(real)
    for i, fin in enumerate(fins):
        for j, v in enumerate(s.speeds_kts):
            mode = {m.name: m for m in linearize(trim(p.replace(fin_area_ft2=fin, speed_kts=float(v)))).modes()}["pitch"]
            real[i, j], imag[i, j] = mode.eigenvalue.real, abs(mode.eigenvalue.imag)
    dims = ("craft_fin_area_ft2", "speed_kts")
    return xr.Dataset({"pitch_mode_real_s": (dims, real), "pitch_mode_imag_s": (dims, imag)},
                      coords={"craft_fin_area_ft2": fins})


def contact_r0(p: CraftParams, op) -> float:
    """The trim's bow-seal immersion (ft), the bias the seal must lose to gap."""
    return float(end_drafts(p, op.draft_ft, op.theta_rad)[0])


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    op = trim(p)
    r0 = contact_r0(p, op)
    ds = xr.merge([reference(p, s, r0), alternatives(p, s, r0), operability(p, s, lambda pv: contact_r0(pv, trim(pv))),
                   linear_check(p, s), pitch_mode(p, s)])
    ds["trim_bow_immersion_ft"] = r0
    return finish(ds, "irregular_seas", p, s)
