"""Ride control (ch. VII.B recommended it; built here): the LQG pitch controller on the listing-3 fin made
movable, scheduled over speed, its margins, the claim "less than ten percent of the open loop" tested in
irregular seas, and the controller closed around the non-linear model of ch. II.

The physics and the control design are in ``xr3model.ridecontrol`` (its modules: ``plant``, ``estimator``,
``design``, ``performance``, ``digital``, ``schedule``, ``runs``); this module chooses the settings,
runs the schedule and gathers the dataset.  :func:`design` and :func:`schedule` hand out the
python-control objects for a control engineer to take further.

Sections of the dataset:

* the designs (``design_speed_kts``): LQR and Kalman gains and poles, the coherent wave model's fit, closed- and
  open-loop responses per unit wave (the Bode figure), S and T at the actuator, and for each sensor set
  (``sensor_set``: the project's gyro and accelerometer, the same ten times quieter, the project's with a bow
  wave probe) its own design's ratios of RMS and of mean-square pitch acceleration in the design sea, fin
  activity and continuous and sampled-data margins;
* the schedule on a fine speed grid (``speed_kts``): the frozen-speed closed-loop poles, gain, phase and
  delay margins, stability margin, peaks of S and T, the sampled-data pole radius at the simulation's
  rate, the interpolated gains;
* the statistics over (``speed_kts``, ``sea_state``, ``loop``): RMS pitch acceleration, pitch, pitch rate,
  C.G. acceleration, fin deflection and rate, bow-seal gapping and the Gaussian fractions of time beyond
  the deflection and rate limits;
* the sea map (``map_speed_kts``, ``map_peak_rad_s``, ``map_hs_ft``): the scheduled controller, designed for the
  trial sea, in seas of other peaks and heights, closed over open (the passive fin);
* the non-linear check at the craft's speed (``ride_sea``, ``model``, ``loop``): the digital controller
  with its limits around ``forces.derivative`` and around the linear model in the same sea, beside the
  spectral prediction, with the last seconds of the roughest sea as time histories.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.model.forces import end_drafts
from xr3model.model.linear import linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.ridecontrol.design import INPUT_NOISE_RAD2_S, Design, Weights, design_states
from xr3model.ridecontrol.design import design as lqg_design
from xr3model.ridecontrol.digital import (
    digital_from,
    digital_margins,
    discretize,
    sampled_pole_radius,
    sampled_variances,
    zoh,
)
from xr3model.ridecontrol.estimator import Sensors
from xr3model.ridecontrol.performance import (
    closed_loop_matrices,
    gaussian_exceedance,
    loop_response,
    margins,
    noise_variance,
    responses,
    statistics,
)
from xr3model.ridecontrol.plant import (
    MEASUREMENTS,
    OUTPUTS,
    TRIAL_SEA,
    WAVE_INPUTS,
    Actuator,
    Sea,
    actuated_plant,
    design_frequencies,
    wave_inputs,
)
from xr3model.ridecontrol.runs import closed_loop_runs
from xr3model.ridecontrol.schedule import Schedule
from xr3model.ridecontrol.schedule import schedule as lqg_schedule
from xr3model.ridecontrol.wave_model import POLE_PAIRS
from xr3model.sea import spectra, waves
from xr3model.study.registry import finish
from xr3model.study.settings import Part, StudySettings, estimate, setting, span_count

#: The listing-3 fin is the actuator, so it is fitted (S = 5 ft²); the passive fin is the open loop.
CRAFT = {"fin_area_ft2": 5.0}
LOOPS = ("open", "closed")
#: The sensor sets of the verdict: the project's gyro and accelerometer, the same ten times quieter, and the
#: project's with the bow wave probe.
SENSOR_SETS = ("project", "quieter", "probe")
_BIG = 1e12
#: The package's defaults, the one place each of the settings below takes its value from.
_WEIGHTS, _SENSORS, _ACTUATOR = Weights(), Sensors(), Actuator()


@dataclass(frozen=True)
class Settings(StudySettings):
    design_speeds_kts: list = setting([5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0, 32.5, 35.0],
                                      "kt", "speeds of the stored designs (the microprocessor's table, ch. VII.B; "
                                      "the nearest is used)", lo=0.0, hi=60.0, lo_open=True, increasing=True)
    verdict_speeds_kts: list = setting([10.0, 20.0, 30.0], "kt", "speeds of the verdict's table: each sensor set's "
                                       "own design there", lo=0.0, hi=60.0, lo_open=True, increasing=True)
    check_speed_min_kts: float = setting(5.0, "kt", "first speed of the frozen-speed check and the statistics",
                                         lo=0.0, hi=60.0, lo_open=True)
    check_speed_max_kts: float = setting(35.0, "kt", "last speed of the frozen-speed check", lo=0.0, hi=60.0,
                                         lo_open=True)
    check_speed_step_kts: float = setting(1.0, "kt", "speed step of the frozen-speed check", lo=0.0, hi=60.0,
                                          lo_open=True)
    weight_pitch_acceleration: float = setting(_WEIGHTS.pitch_acceleration, "s4 rad-2", "LQR weight on the pitch "
                                               "acceleration (with the wave moment in it)", lo=0.0, hi=_BIG)
    weight_pitch_rate: float = setting(_WEIGHTS.pitch_rate, "s2 rad-2", "LQR weight on the pitch rate", lo=0.0,
                                       hi=_BIG)
    weight_pitch_angle: float = setting(_WEIGHTS.pitch_angle, "rad-2", "LQR weight on the pitch angle (keeps the "
                                        "hull's own stiffness: no platforming)", lo=0.0, hi=_BIG)
    weight_deflection: float = setting(_WEIGHTS.deflection, "rad-2", "LQR weight on the fin deflection", lo=0.0,
                                       hi=_BIG)
    weight_deflection_rate: float = setting(_WEIGHTS.deflection_rate, "s2 rad-2", "LQR weight on the fin deflection "
                                            "rate (R, must be positive)", lo=0.0, hi=_BIG, lo_open=True)
    input_noise_rad2_s: float = setting(INPUT_NOISE_RAD2_S, "rad2 s", "white noise on the fin command in the Kalman "
                                        "filter (fin lift uncertainty; loop-transfer recovery)", lo=0.0, hi=1.0)
    gyro_noise_deg_s_rthz: float = setting(_SENSORS.gyro_noise_deg_s_rthz, "degree s-1 Hz-0.5", "pitch-rate gyro "
                                           "noise density (MPU-6050 data sheet)", lo=0.0, hi=10.0, lo_open=True)
    accel_noise_g_rthz: float = setting(_SENSORS.accel_noise_g_rthz, "Hz-0.5", "C.G. accelerometer noise density in "
                                        "g (MPU-6050 data sheet 400 micro-g)", lo=0.0, hi=1.0, lo_open=True)
    quieter_factor: float = setting(0.1, "1", "noise densities of the quieter sensor set over the project's",
                                    lo=0.0, hi=1000.0, lo_open=True)
    probe_ahead_ft: float = setting(2.0, "ft", "the bow wave probe's distance ahead of the bow (sensor set probe)",
                                    lo=0.0, hi=100.0)
    probe_noise_ft_rthz: float = setting(_SENSORS.probe_noise_ft_rthz, "ft Hz-0.5", "the bow wave probe's noise "
                                         "density", lo=0.0, hi=1.0, lo_open=True)
    wave_model_pairs: int = setting(POLE_PAIRS, "1", "complex pole pairs of the coherent wave model of the Kalman "
                                    "filter (its order is twice this)", lo=2, hi=60, integer=True)
    map_speeds_kts: list = setting([5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0], "kt", "speeds of the sea map",
                                   lo=0.0, hi=60.0, lo_open=True, increasing=True)
    map_peaks_rad_s: list = setting([1.5, 2.0, 2.2, 2.5, 3.0, 3.5, 4.0], "rad s-1", "spectral peak frequencies of the "
                                    "sea map", lo=0.0, hi=20.0, lo_open=True, increasing=True)
    map_hs_ft: list = setting([0.2, 0.375, 0.75, 1.5], "ft", "significant heights of the sea map", lo=0.0, hi=30.0,
                              lo_open=True, increasing=True)
    actuator_time_constant_s: float = setting(_ACTUATOR.time_constant_s, "s", "fin servo time constant (20 rad/s: "
                                              "a hydraulic fin servo)", lo=0.001, hi=10.0)
    deflection_limit_deg: float = setting(_ACTUATOR.deflection_limit_deg, "degree", "fin deflection limit (a 2 pi "
                                          "lift slope holds to about stall near 15 degrees)", lo=0.0, hi=90.0,
                                          lo_open=True)
    rate_limit_deg_s: float = setting(_ACTUATOR.rate_limit_deg_s, "degree s-1", "fin rate limit (typical of "
                                      "hydraulic fin actuators)", lo=0.0, hi=1000.0, lo_open=True)
    spectrum: str = setting(TRIAL_SEA.spectrum, "", "wave spectrum of every sea (the trial's lake: fetch-limited)",
                            choices=spectra.SPECTRA)
    sea_hs_ft: list = setting([TRIAL_SEA.hs_ft, 0.75, 1.07], "ft", "significant heights of the seas: the first is "
                              "the design sea (the ch. VI trial, waves of 3 to 6 in); 1.07 ft is the fully developed "
                              "sea of the trial's peak", lo=0.0, hi=30.0, lo_open=True, increasing=True)
    tp_s: float = setting(TRIAL_SEA.tp_s, "s", "spectral peak period of every sea (2 pi / 2.2 rad/s, ch. VI.C.2)",
                          lo=0.0, hi=30.0, lo_open=True)
    peak_enhancement: float = setting(TRIAL_SEA.gamma, "1", "JONSWAP peak enhancement gamma (ignored by ittc; named "
                                      "apart from the craft's gamma, the air's ratio of specific heats)", lo=1.0,
                                      hi=7.0)
    heading_deg: float = setting(TRIAL_SEA.heading_deg, "degree", "heading of the seas: 0 following, 180 ahead",
                                 lo=0.0, hi=180.0)
    wave_forcing: str = setting("seals", "", "wave forcing of the linear model (the non-linear model's contact "
                                "model)", choices=waves.NONLINEAR_WAVE_FORCINGS)
    hull_wavenumber: str = setting("projected", "", "along-hull wave number", choices=waves.HULL_WAVENUMBERS)
    n_frequencies: int = setting(400, "1", "incident frequencies of the statistics", lo=50, hi=100_000, integer=True)
    loop_frequencies: int = setting(300, "1", "frequencies of S and T at the actuator", lo=20, hi=100_000, integer=True)
    nl_seas: list = setting([0, 2], "1", "seas (indices into sea_hs_ft) of the non-linear check", lo=0, hi=100,
                            integer=True, increasing=True)
    nl_duration_s: float = setting(30.0, "s", "analysed record of the non-linear check", lo=1.0, hi=36000.0)
    nl_settle_s: float = setting(6.0, "s", "record discarded first (the sea ramps in over its first half)",
                                 lo=0.0, hi=3600.0)
    nl_dt_s: float = setting(0.02, "s", "sample period of the digital controller (the discrete LQG of the same "
                             "weights; 50 Hz) and the RK4 step of the check", lo=0.001, hi=0.04)
    nl_components: int = setting(100, "1", "regular waves per simulated sea", lo=10, hi=5000, integer=True)
    history_s: float = setting(15.0, "s", "last seconds kept as time histories", lo=0.0, hi=36000.0)
    rate_dt_s: list = setting([0.005, 0.01, 0.02], "s", "sample periods of the verdict's digital loops (the discrete "
                              "LQG of each, a one-sample computation delay)", lo=0.001, hi=0.04, increasing=True)
    seed: int = setting(1977, "1", "seed of the random phases and the sensor noise", lo=0, hi=2**63 - 1, integer=True)

    def check(self):
        if not self.check_speed_min_kts <= self.check_speed_max_kts:
            raise ValueError(f"check_speed_max_kts={self.check_speed_max_kts!r} must be >= "
                             f"check_speed_min_kts={self.check_speed_min_kts!r}")
        n = len(self.sea_hs_ft)
        spectra.check_sea(self.spectrum, max(self.sea_hs_ft), self.tp_s, self.peak_enhancement)
        bad = [i for i in self.nl_seas if i >= n]
        if bad:
            raise ValueError(f"nl_seas={self.nl_seas!r}: index {bad[0]} is not a sea (there are {n})")
        if self.history_s > self.nl_duration_s:
            raise ValueError(f"history_s={self.history_s!r} must not exceed nl_duration_s={self.nl_duration_s!r}")
        self.weights().check()

    def cost(self):
        """Measured here (two cores, the machine shared): a design 0.3–0.5 s (its wave-model fit most of it), a verdict
        cell's margins 0.6 s, a knot of the frozen-speed grid 0.5 s, a sea of the map 0.03 s, all at 400
        frequencies, and the non-linear check 3.3 ms a step for four runs; held at about twice that.  Bytes: the
        non-linear records (seven series per run, both models) and the tabulated sea of a block of 400 steps."""
        scale = max(1.0, self.n_frequencies / 400)
        designs = len(self.design_speeds_kts) + len(SENSOR_SETS) * len(self.verdict_speeds_kts)
        cells = len(SENSOR_SETS) * len(self.verdict_speeds_kts)
        knots = span_count(self.check_speed_min_kts, self.check_speed_max_kts, self.check_speed_step_kts)
        steps = round((self.nl_settle_s + self.nl_duration_s) / self.nl_dt_s)
        runs = 2 * len(self.nl_seas)
        return estimate(
            Part(1.0 * designs + cells * (1.2 + 0.1 * len(self.rate_dt_s)), 3e6 * designs,
                 self.named("design_speeds_kts", "verdict_speeds_kts", "rate_dt_s")),
            Part(1.0 * knots * scale + 1e-4 * knots * self.loop_frequencies, 2e4 * knots * scale,
                 self.named("check_speed_min_kts", "check_speed_max_kts", "check_speed_step_kts", "n_frequencies")),
            Part(0.06 * len(self.map_speeds_kts) * len(self.map_peaks_rad_s) * scale, 1e5 * scale,
                 self.named("map_speeds_kts", "map_peaks_rad_s", "n_frequencies")),
            Part(2 * 3.3e-3 * steps * max(1.0, runs / 4) * (1 + self.nl_components / 200),
                 2 * 7 * 8 * steps * runs + 16 * 801 * self.nl_components * runs * 4,
                 self.named("nl_settle_s", "nl_duration_s", "nl_dt_s", "nl_components", "nl_seas")))

    # --- the objects the settings stand for ---------------------------------------------------------------
    def weights(self) -> Weights:
        return Weights(self.weight_pitch_acceleration, self.weight_pitch_rate, self.weight_pitch_angle,
                          self.weight_deflection, self.weight_deflection_rate)

    def sensors(self, sensor_set: str = "project") -> Sensors:
        """The sensors of one of ``SENSOR_SETS``."""
        base = Sensors(self.gyro_noise_deg_s_rthz, self.accel_noise_g_rthz, None, self.probe_noise_ft_rthz)
        if sensor_set == "quieter":
            return base.scaled(self.quieter_factor)
        if sensor_set == "probe":
            return Sensors(self.gyro_noise_deg_s_rthz, self.accel_noise_g_rthz, self.probe_ahead_ft,
                           self.probe_noise_ft_rthz)
        return base

    def actuator(self) -> Actuator:
        return Actuator(self.actuator_time_constant_s, self.deflection_limit_deg, self.rate_limit_deg_s)

    def seas(self) -> list[Sea]:
        return [Sea(h, self.tp_s, self.peak_enhancement, self.spectrum, self.heading_deg) for h in self.sea_hs_ft]

    def check_speeds(self) -> np.ndarray:
        return np.arange(self.check_speed_min_kts, self.check_speed_max_kts + self.check_speed_step_kts / 2,
                         self.check_speed_step_kts)

    def frequencies(self) -> np.ndarray:
        return design_frequencies(self.seas()[0], self.n_frequencies)

    def design_kw(self, sensor_set: str = "project") -> dict:
        return dict(weights=self.weights(), sensors=self.sensors(sensor_set), actuator=self.actuator(),
                    sea=self.seas()[0], wave_forcing=self.wave_forcing, input_noise=self.input_noise_rad2_s,
                    hull_wavenumber=self.hull_wavenumber, wave_model_pairs=self.wave_model_pairs)


# --- the python-control objects, for a control engineer -----------------------------------------------------
def design(p: CraftParams | None = None, settings: Settings | None = None) -> Design:
    """The LQG design at ``p.speed_kts`` (default: the chapter's craft at 20 kts): ``.controller``
    (``control.StateSpace``, gyro and accelerometer in, fin command out), ``.plant.statespace()``,
    ``.closed_loop()``, ``.loop()`` (L at the actuator), the gains ``.matrices.k``, ``.matrices.l``."""
    p = p or CraftParams(**CRAFT)
    s = settings or Settings()
    return lqg_design(p, **s.design_kw())


def schedule(p: CraftParams | None = None, settings: Settings | None = None) -> Schedule:
    """The designs at ``settings.design_speeds_kts``; ``.controller(v)`` is the scheduled controller at any
    speed (``control.StateSpace``)."""
    p = p or CraftParams(**CRAFT)
    s = settings or Settings()
    return lqg_schedule(p, s.design_speeds_kts, **s.design_kw())


# --- the computation -------------------------------------------------------------------------------------------
def _designs(p: CraftParams, s: Settings, sched: Schedule) -> xr.Dataset:
    names = design_states(sched.designs[0].wave_model)
    ds = sched.designs
    poles = lambda attr: np.array([np.sort_complex(np.asarray(getattr(d, attr), dtype=complex)) for d in ds])
    out = xr.Dataset(
        {"lqr_gain": (("design_speed_kts", "design_state"), np.array([d.matrices.k[0] for d in ds])),
         "kalman_gain": (("design_speed_kts", "design_state", "measurement"), np.array([d.matrices.l for d in ds])),
         "lqr_pole": (("design_speed_kts", "design_pole"), poles("lqr_poles")),
         "kalman_pole": (("design_speed_kts", "design_pole"), poles("kf_poles")),
         "wave_model_residual": (("design_speed_kts", "wave_input"), np.array([d.wave_model.residual for d in ds]))},
        coords={"design_speed_kts": sched.speeds_kts, "design_state": names, "measurement": list(MEASUREMENTS),
                "design_pole": np.arange(len(names)), "wave_input": list(WAVE_INPUTS)})
    # responses per unit wave (Bode), at the design sea's grid
    wi = s.frequencies()
    sea0 = s.seas()[0]
    bode_a, bode_t, bode_we = [], [], []
    w_loop = np.geomspace(0.1, 1000.0, s.loop_frequencies)
    sens, comp, loop = [], [], []
    for d in ds:
        we, f, eta = wave_inputs(d.plant, wi, sea0, s.wave_forcing, s.hull_wavenumber)
        k = waves.wavenumber(d.plant.params, wi)
        ys = [responses(d.plant, m, we, f, eta) for m in (None, d.matrices)]
        bode_a.append([y[:, OUTPUTS.index("pitch_acceleration")] for y in ys])
        bode_t.append([y[:, OUTPUTS.index("pitch")] / k for y in ys])
        bode_we.append(we)
        lt = loop_response(d.plant, d.matrices)(w_loop)
        loop.append(lt); sens.append(1 / (1 + lt)); comp.append(lt / (1 + lt))
    out["bode_pitch_acceleration"] = (("design_speed_kts", "loop", "omega_i"), np.array(bode_a))
    out["bode_pitch"] = (("design_speed_kts", "loop", "omega_i"), np.array(bode_t))
    out["loop_gain"] = (("design_speed_kts", "loop_omega"), np.array(loop))
    out["loop_sensitivity"] = (("design_speed_kts", "loop_omega"), np.array(sens))
    out["comp_sensitivity"] = (("design_speed_kts", "loop_omega"), np.array(comp))
    out = out.assign_coords(loop=list(LOOPS), omega_i=wi, loop_omega=w_loop,
                            bode_omega_e=(("design_speed_kts", "omega_i"), np.array(bode_we)))
    return xr.merge([out, _sensor_sets(p, s, sched)])


#: Per sensor set and design speed: the variables of :func:`_sensor_sets`.
SENSOR_VARIABLES = ("ratio_amplitude", "ratio_mean_square", "rms_deflection_deg", "rms_deflection_rate_deg_s",
                    "noise_share", "gain_margin_db", "phase_margin_deg", "stability_margin", "digital_gain_margin_db",
                    "digital_phase_margin_deg", "digital_stability_margin")


def _sensor_sets(p: CraftParams, s: Settings, sched: Schedule) -> xr.Dataset:
    """The verdict's table: each sensor set's own design at each verdict speed in the design sea — the ratios of
    RMS (amplitude) and of mean-square pitch acceleration, closed over open; the fin's RMS deflection and rate;
    the share of the closed loop's mean-square pitch acceleration that is sensor noise; the margins of the
    continuous loop and of the sampled-data loop at ``nl_dt_s``; and the amplitude ratio of the digital loop at
    each of ``rate_dt_s`` (``digital.sampled_variances``, at the sample instants)."""
    wi = s.frequencies()
    sea0 = s.seas()[0]
    speeds = s.verdict_speeds_kts
    out = {k: np.empty((len(SENSOR_SETS), len(speeds))) for k in SENSOR_VARIABLES}
    digital_ratio = np.empty((len(SENSOR_SETS), len(speeds), len(s.rate_dt_s)))
    for i, name in enumerate(SENSOR_SETS):
        for j, v in enumerate(speeds):
            d = lqg_design(p.replace(speed_kts=float(v)), **s.design_kw(name))
            kw = dict(wave_forcing=s.wave_forcing, hull_wavenumber=s.hull_wavenumber, omega_i=wi)
            so = statistics(d.plant, None, sea0, **kw)
            sc = statistics(d.plant, d.matrices, sea0, d.rn, **kw)
            noise = noise_variance(d.plant, d.matrices, d.rn)[OUTPUTS.index("pitch_acceleration")]
            ms = sc["pitch_acceleration"] / so["pitch_acceleration"]
            cont = margins(d.plant, d.matrices)
            dig = digital_margins(d.plant, digital_from(*discretize(d, s.nl_dt_s), s.nl_dt_s))
            row = dict(ratio_amplitude=np.sqrt(ms), ratio_mean_square=ms,
                       rms_deflection_deg=np.degrees(np.sqrt(sc["deflection"])),
                       rms_deflection_rate_deg_s=np.degrees(np.sqrt(sc["deflection_rate"])),
                       noise_share=noise / sc["pitch_acceleration"],
                       gain_margin_db=cont["gain_margin_db"], phase_margin_deg=cont["phase_margin_deg"],
                       stability_margin=cont["stability_margin"], digital_gain_margin_db=dig["gain_margin_db"],
                       digital_phase_margin_deg=dig["phase_margin_deg"], digital_stability_margin=dig["stability_margin"])
            for k in SENSOR_VARIABLES:
                out[k][i, j] = row[k]
            ia = OUTPUTS.index("pitch_acceleration")
            v_open = sampled_variances(d.plant, d.wave_model, None, d.rn)[ia]
            for q, dt in enumerate(s.rate_dt_s):
                c = digital_from(*discretize(d, dt), dt)
                digital_ratio[i, j, q] = np.sqrt(sampled_variances(d.plant, d.wave_model, c, d.rn)[ia] / v_open)
    ds = xr.Dataset({f"sensor_{k}": (("sensor_set", "verdict_speed_kts"), v) for k, v in out.items()},
                    coords={"sensor_set": list(SENSOR_SETS), "verdict_speed_kts": speeds, "rate_dt_s": s.rate_dt_s})
    ds["sensor_digital_ratio_amplitude"] = (("sensor_set", "verdict_speed_kts", "rate_dt_s"), digital_ratio)
    return ds


def _sea_map(p: CraftParams, s: Settings, sched: Schedule) -> xr.Dataset:
    """The scheduled controller (designed for the trial sea, the project's sensors) in JONSWAP seas of every
    ``map_peaks_rad_s`` and ``map_hs_ft`` at every ``map_speeds_kts``: closed over open RMS pitch acceleration.
    A ratio above one is a sea where the controller does worse than the passive fin."""
    rn = s.sensors().intensities()
    ratio = np.empty((len(s.map_speeds_kts), len(s.map_peaks_rad_s), len(s.map_hs_ft)))
    for i, v in enumerate(s.map_speeds_kts):
        pv = p.replace(speed_kts=float(v))
        plant = actuated_plant(pv, s.actuator(), linearize(trim(pv)))
        m = sched.at(v)
        noise = noise_variance(plant, m, rn)[OUTPUTS.index("pitch_acceleration")]
        for j, wp in enumerate(s.map_peaks_rad_s):
            sea = Sea(1.0, 2 * np.pi / wp, s.peak_enhancement, s.spectrum, s.heading_deg)
            kw = dict(wave_forcing=s.wave_forcing, hull_wavenumber=s.hull_wavenumber,
                      omega_i=design_frequencies(sea, s.n_frequencies))
            wave_open = statistics(plant, None, sea, **kw)["pitch_acceleration"]
            wave_closed = statistics(plant, m, sea, **kw)["pitch_acceleration"]
            hs2 = np.asarray(s.map_hs_ft) ** 2              # the wave's variances scale as H_s², the noise's does not
            ratio[i, j] = np.sqrt((wave_closed * hs2 + noise) / (wave_open * hs2))
    return xr.Dataset({"map_ratio_pitch_acceleration": (("map_speed_kts", "map_peak_rad_s", "map_hs_ft"), ratio)},
                      coords={"map_speed_kts": s.map_speeds_kts, "map_peak_rad_s": s.map_peaks_rad_s,
                              "map_hs_ft": s.map_hs_ft})


def _frozen(p: CraftParams, s: Settings, sched: Schedule) -> xr.Dataset:
    """The scheduled controller on the fine speed grid: stability, margins and the statistics in every sea."""
    speeds = s.check_speeds()
    seas = s.seas()
    wi = s.frequencies()
    rn = s.sensors().intensities()
    names = ["ol_max_real", "cl_max_real", "gain_margin_db", "phase_margin_deg", "delay_margin_s", "stability_margin",
             "crossover_rad_s", "disk_gain_margin_db", "disk_phase_margin_deg", "sensitivity_peak_db",
             "comp_sensitivity_peak_db", "digital_pole_radius",
             "digital_stability_margin", "digital_gain_margin_db", "trim_bow_immersion_ft"]
    rows = {n: np.empty(len(speeds)) for n in names}
    var = np.empty((len(speeds), len(seas), 2, len(OUTPUTS)))
    gains = np.empty((len(speeds), sched.designs[0].matrices.k.shape[1]))
    w_loop = np.geomspace(0.1, 1000.0, s.loop_frequencies)
    for i, v in enumerate(speeds):
        pv = p.replace(speed_kts=float(v))
        op = trim(pv)
        plant = actuated_plant(pv, s.actuator(), linearize(op))
        m = sched.at(v)
        gains[i] = m.k[0]
        a_cl = closed_loop_matrices(plant, m)[0]
        rows["ol_max_real"][i] = np.linalg.eigvals(plant.a).real.max()
        rows["cl_max_real"][i] = np.linalg.eigvals(a_cl).real.max()
        for key, val in margins(plant, m).items():
            rows[key][i] = val
        l_w = loop_response(plant, m)(w_loop)
        rows["sensitivity_peak_db"][i] = 20 * np.log10(np.abs(1 / (1 + l_w)).max())
        rows["comp_sensitivity_peak_db"][i] = 20 * np.log10(np.abs(l_w / (1 + l_w)).max())
        c = sched.digital_at(v, s.nl_dt_s)
        held = zoh(plant.a, plant.b, s.nl_dt_s)
        rows["digital_pole_radius"][i] = sampled_pole_radius(plant, c, held)
        dig = digital_margins(plant, c, held)
        rows["digital_stability_margin"][i] = dig["stability_margin"]
        rows["digital_gain_margin_db"][i] = dig["gain_margin_db"]
        rows["trim_bow_immersion_ft"][i] = end_drafts(pv, op.draft_ft, op.theta_rad)[0]
        we, f, eta = wave_inputs(plant, wi, seas[0], s.wave_forcing, s.hull_wavenumber)
        noise = noise_variance(plant, m, rn)
        for il, mm in enumerate((None, m)):
            y2 = np.abs(responses(plant, mm, we, f, eta)) ** 2
            for j, sea in enumerate(seas):
                var[i, j, il] = spectra.moment(wi, y2 * sea.values(wi)[:, None], axis=0) + (noise if mm is not None else 0)
    dims = ("speed_kts", "sea_state", "loop")
    sd = {name: np.sqrt(var[..., OUTPUTS.index(name)]) for name in OUTPUTS}
    act = s.actuator()
    r0 = rows["trim_bow_immersion_ft"][:, None, None]
    out = xr.Dataset(
        {**{k: ("speed_kts", v) for k, v in rows.items()},
         "scheduled_lqr_gain": (("speed_kts", "design_state"), gains),
         "rms_pitch_acceleration": (dims, sd["pitch_acceleration"]),
         "rms_pitch_rate_deg_s": (dims, np.degrees(sd["pitch_rate"])),
         "rms_pitch_deg": (dims, np.degrees(sd["pitch"])),
         "rms_heave_acceleration_g": (dims, sd["heave_acceleration"] / p.g_ft_s2),
         "rms_deflection_deg": (dims, np.degrees(sd["deflection"])),
         "rms_deflection_rate_deg_s": (dims, np.degrees(sd["deflection_rate"])),
         "rms_bow_immersion_ft": (dims, sd["bow_immersion"]),
         "bow_gap_fraction": (dims, spectra.exceedance_fraction(sd["bow_immersion"] ** 2, r0)),
         "saturation_fraction": (dims, gaussian_exceedance(sd["deflection"], act.limit_rad)),
         "rate_saturation_fraction": (dims, gaussian_exceedance(sd["deflection_rate"], act.rate_rad_s))},
        coords={"speed_kts": speeds, "sea_state": np.arange(len(seas)), "loop": list(LOOPS),
                "sea_state_hs_ft": ("sea_state", s.sea_hs_ft)})
    out["saturation_fraction"] = out.saturation_fraction.where(out.loop == "closed", 0.0)
    out["rate_saturation_fraction"] = out.rate_saturation_fraction.where(out.loop == "closed", 0.0)
    out["ratio_pitch_acceleration"] = (out.rms_pitch_acceleration.sel(loop="closed", drop=True)
                                       / out.rms_pitch_acceleration.sel(loop="open", drop=True))
    return out


def _nonlinear(p: CraftParams, s: Settings, sched: Schedule) -> xr.Dataset:
    """The digital controller with its limits around the non-linear and the linear model at p.speed_kts."""
    seas = [s.seas()[i] for i in s.nl_seas]
    m = sched.at(p.speed_kts)
    runs = closed_loop_runs(p, sched.digital_at(p.speed_kts, s.nl_dt_s), seas, actuator=s.actuator(),
                               sensors=s.sensors(), duration_s=s.nl_duration_s, settle_s=s.nl_settle_s,
                               seed=s.seed, n_components=s.nl_components,
                               wave_forcing=s.wave_forcing, hull_wavenumber=s.hull_wavenumber, keep_s=s.history_s)
    shape = (len(seas), 2)
    dims = ("ride_sea", "model", "loop")
    take = lambda key, conv=1.0: np.stack([np.reshape(runs[mod][key], shape) * conv for mod in ("nonlinear", "linear")],
                                          axis=1)
    out = xr.Dataset(
        {"ride_rms_pitch_acceleration": (dims, take("rms_pitch_acceleration")),
         "ride_rms_pitch_deg": (dims, take("rms_pitch", np.degrees(1.0))),
         "ride_rms_heave_acceleration_g": (dims, take("rms_heave_acceleration", 1 / p.g_ft_s2)),
         "ride_rms_deflection_deg": (dims, take("rms_deflection", np.degrees(1.0))),
         "ride_rms_deflection_rate_deg_s": (dims, take("rms_deflection_rate", np.degrees(1.0))),
         "ride_gap_fraction": (dims, take("gap_fraction")),
         "ride_growth": (dims, take("growth")),
         "ride_saturation_fraction": (("ride_sea", "loop"), np.reshape(runs["nonlinear"]["saturation_fraction"], shape)),
         "ride_rate_saturation_fraction": (("ride_sea", "loop"),
                                         np.reshape(runs["nonlinear"]["rate_saturation_fraction"], shape)),
         "ride_ok": (("ride_sea", "loop"), np.reshape(runs["ok"], shape).astype(np.int8))},
        coords={"ride_sea": list(s.nl_seas), "model": ["nonlinear", "linear"], "loop": list(LOOPS)})
    # the spectral prediction at this speed (the continuous controller) and the sampling error of a record
    op = trim(p)
    plant = actuated_plant(p, s.actuator(), linearize(op))
    wi = s.frequencies()
    we, f, eta = wave_inputs(plant, wi, seas[0], s.wave_forcing, s.hull_wavenumber)
    rn = s.sensors().intensities()
    pred = np.empty(shape + (len(OUTPUTS),))
    rel = np.empty(shape)
    for il, mm in enumerate((None, m)):
        y = responses(plant, mm, we, f, eta)
        noise = noise_variance(plant, mm, rn) if mm is not None else 0.0
        for j, sea in enumerate(seas):
            rs = np.abs(y) ** 2 * sea.values(wi)[:, None]
            pred[j, il] = spectra.moment(wi, rs, axis=0) + noise
            ia = OUTPUTS.index("pitch_acceleration")
            grid = np.geomspace(np.abs(we).min(), np.abs(we).max(), 2000)
            es = spectra.encounter_spectrum(p, wi, rs[:, ia], p.speed_kts, s.heading_deg, grid)
            sd_ms = spectra.gaussian_sampling_std_of_mean_square(grid, es, s.nl_duration_s)
            rel[j, il] = sd_ms / (2 * pred[j, il, ia])          # of the RMS: half that of the mean square
    out["ride_pred_rms_pitch_acceleration"] = (("ride_sea", "loop"), np.sqrt(pred[..., OUTPUTS.index("pitch_acceleration")]))
    out["ride_pred_rms_deflection_deg"] = (("ride_sea", "loop"), np.degrees(np.sqrt(pred[..., OUTPUTS.index("deflection")])))
    r0 = float(end_drafts(p, op.draft_ft, op.theta_rad)[0])
    out["ride_pred_gap_fraction"] = (("ride_sea", "loop"),
                                spectra.exceedance_fraction(pred[..., OUTPUTS.index("bow_immersion")], r0))
    out["ride_sampling_rel"] = (("ride_sea", "loop"), rel)
    h = runs.get("history")
    if h is not None and len(h["time_s"]):
        last = slice(2 * (len(seas) - 1), 2 * len(seas))            # the roughest sea's open and closed runs
        out["ride_hist_pitch_acceleration"] = (("ride_time_s", "loop"), h["alpha"][:, last])
        out["ride_hist_deflection_deg"] = (("ride_time_s", "loop"), np.degrees(h["delta"][:, last]))
        out["ride_hist_command_deg"] = (("ride_time_s", "loop"), np.degrees(h["cmd"][:, last]))
        out["ride_hist_saturated"] = (("ride_time_s", "loop"), h["saturated"][:, last].astype(np.int8))
        out["ride_hist_bow_immersion_ft"] = (("ride_time_s", "loop"), h["bow"][:, last])
        out = out.assign_coords(ride_time_s=h["time_s"])
    out["ride_speed_kts"] = p.speed_kts
    out["ride_trim_bow_immersion_ft"] = r0
    return out


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    sched = lqg_schedule(p, s.design_speeds_kts, **s.design_kw())
    ds = xr.merge([_designs(p, s, sched), _frozen(p, s, sched), _sea_map(p, s, sched), _nonlinear(p, s, sched)])
    ds["deflection_limit_deg"] = s.deflection_limit_deg
    ds["rate_limit_deg_s"] = s.rate_limit_deg_s
    return finish(ds, "ride_control", p, s)


# --- tables for the notebook -----------------------------------------------------------------------------------
def margin_table(ds: xr.Dataset) -> pd.DataFrame:
    """The smallest margins over the frozen-speed grid, with the speed where each occurs."""
    rows = []
    for var, label, worst in (("gain_margin_db", "gain margin [dB]", "min"), ("phase_margin_deg", "phase margin [deg]", "min"),
                              ("delay_margin_s", "delay margin [s]", "min"), ("stability_margin", "min |1 + L|", "min"),
                              ("disk_gain_margin_db", "disk gain margin (balanced) [dB]", "min"),
                              ("disk_phase_margin_deg", "disk phase margin (balanced) [deg]", "min"),
                              ("sensitivity_peak_db", "peak |S| [dB]", "max"), ("comp_sensitivity_peak_db", "peak |T| [dB]", "max"),
                              ("cl_max_real", "largest closed-loop Re(pole) [1/s]", "max"),
                              ("digital_pole_radius", "largest sampled-data |z|", "max"),
                              ("digital_stability_margin", "sampled-data min |1 + L|", "min"),
                              ("digital_gain_margin_db", "sampled-data gain margin [dB]", "min")):
        x = ds[var]
        at = x.idxmin() if worst == "min" else x.idxmax()
        rows.append({"quantity": label, "worst": float(x.min() if worst == "min" else x.max()), "at [kt]": float(at)})
    return pd.DataFrame(rows).set_index("quantity")


def verdict_table(ds: xr.Dataset) -> pd.DataFrame:
    """The verdict on "less than ten percent": per sensor set and verdict speed, its own design's closed over open
    pitch acceleration as amplitude (RMS) and mean-square ratios, the digital loop's amplitude ratio at each
    sample rate, the fin's activity and the margins while it does so."""
    rows = []
    for name in ds.sensor_set.values:
        for v in ds.verdict_speed_kts.values:
            x = ds.sel(sensor_set=name, verdict_speed_kts=v)
            row = {"sensors": str(name), "speed [kt]": float(v),
                   "RMS ratio": float(x.sensor_ratio_amplitude), "mean-square ratio": float(x.sensor_ratio_mean_square)}
            for dt in ds.rate_dt_s.values:
                row[f"RMS ratio, {1 / dt:.0f} Hz digital"] = float(x.sensor_digital_ratio_amplitude.sel(rate_dt_s=dt))
            row.update({"noise share of mean square": float(x.sensor_noise_share),
                        "deflection RMS [deg]": float(x.sensor_rms_deflection_deg),
                        "rate RMS [deg/s]": float(x.sensor_rms_deflection_rate_deg_s),
                        "phase margin [deg]": float(x.sensor_phase_margin_deg),
                        "min |1 + L|": float(x.sensor_stability_margin),
                        "sampled gain margin [dB]": float(x.sensor_digital_gain_margin_db),
                        "sampled min |1 + L|": float(x.sensor_digital_stability_margin)})
            rows.append(row)
    return pd.DataFrame(rows)


def ratio_table(ds: xr.Dataset, speeds=(10.0, 20.0, 30.0)) -> pd.DataFrame:
    """Closed over open RMS pitch acceleration, deflection RMS and saturation at chosen speeds and every sea."""
    rows = []
    for v in speeds:
        x = ds.sel(speed_kts=v, method="nearest")
        for sea in ds.sea_state.values:
            y = x.sel(sea_state=sea)
            rows.append({"speed [kt]": float(x.speed_kts), "H_s [ft]": float(y.sea_state_hs_ft),
                         "alpha RMS open [rad/s2]": float(y.rms_pitch_acceleration.sel(loop="open")),
                         "alpha RMS closed [rad/s2]": float(y.rms_pitch_acceleration.sel(loop="closed")),
                         "closed / open": float(y.ratio_pitch_acceleration),
                         "C.G. acceleration closed / open": float(y.rms_heave_acceleration_g.sel(loop="closed")
                                                                  / y.rms_heave_acceleration_g.sel(loop="open")),
                         "deflection RMS [deg]": float(y.rms_deflection_deg.sel(loop="closed")),
                         "rate RMS [deg/s]": float(y.rms_deflection_rate_deg_s.sel(loop="closed")),
                         "P(|delta| > limit)": float(y.saturation_fraction.sel(loop="closed")),
                         "P(|rate| > limit)": float(y.rate_saturation_fraction.sel(loop="closed")),
                         "gap fraction open": float(y.bow_gap_fraction.sel(loop="open")),
                         "gap fraction closed": float(y.bow_gap_fraction.sel(loop="closed"))})
    return pd.DataFrame(rows)


def nonlinear_table(ds: xr.Dataset) -> pd.DataFrame:
    """The non-linear check: simulated (non-linear and linear twin) against the spectral prediction."""
    rows = []
    for sea in ds.ride_sea.values:
        for loop in LOOPS:
            x = ds.sel(ride_sea=sea, loop=loop)
            rows.append({"H_s [ft]": float(ds.sea_state_hs_ft.sel(sea_state=sea)), "loop": loop,
                         "alpha RMS predicted": float(x.ride_pred_rms_pitch_acceleration),
                         "alpha RMS linear sim": float(x.ride_rms_pitch_acceleration.sel(model="linear")),
                         "alpha RMS non-linear sim": float(x.ride_rms_pitch_acceleration.sel(model="nonlinear")),
                         "sampling error of a record [%]": 100 * float(x.ride_sampling_rel),
                         "gap fraction predicted": float(x.ride_pred_gap_fraction),
                         "gap fraction non-linear": float(x.ride_gap_fraction.sel(model="nonlinear")),
                         "deflection RMS non-linear [deg]": float(x.ride_rms_deflection_deg.sel(model="nonlinear")),
                         "time at a limit": float(x.ride_saturation_fraction + x.ride_rate_saturation_fraction),
                         "RMS growth (2nd half / 1st)": float(x.ride_growth.sel(model="nonlinear")),
                         "kept the plenum clear": bool(x.ride_ok)})
    return pd.DataFrame(rows)
