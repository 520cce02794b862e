"""The actuated plant of the ride-control system (ch. VII.B, our extension): the listing-3 fin made movable
behind a servo, its measurements and outputs, and the sea it is designed for.

**Plant** (:func:`actuated_plant`): the minimal state (z, ż, θ, ω, M_b) of ``linear.linearize`` with
the passive fin (C_LF 6.28, S = 5 ft² at L/2 − 1 + X_cg, listing 3), and the fin deflection δ as a
sixth state behind a first-order servo, δ̇ = (δ_c − δ)/τ_a.  δ enters as ``LinearModel.b_actuated``
(∂H_fin/∂δ = −(C_LF/2) ρ S V², the lift on θ + δ + (ż + arm ω)/V).  The servo is there because a
fin is moved by one and its bandwidth, not the Riccati solution, is what limits the loop; without it
the LQR would ask for any bandwidth it liked.  The passive fin at δ = 0 is the open loop.

The measurements (``MEASUREMENTS``) are a pitch-rate gyro and a vertical accelerometer at the C.G. (their
noise is :class:`~xr3model.ridecontrol.estimator.Sensors`), both reading zero at trim, so the controller
needs no trim; the accelerometer feels the wave's heave force directly.  Optionally a wave-height probe
``probe_ahead_ft`` ahead of the bow reads the wave's elevation there (``PROBE``; a motion-compensated probe:
its own heave and pitch taken out, as the probe systems of ship trials do).

The wave enters as the forcing of each state derivative and the elevation at the probe's station
(``WAVE_INPUTS``, ``forcing.state_forcing`` per unit wave amplitude, :func:`wave_inputs`) in a :class:`Sea`; the
design sea is the ch. VI.C.2 trial's (:data:`TRIAL_SEA`: JONSWAP, H_s 0.375 ft — waves of 3 to 6 in —, peak near 2.2 rad/s, ahead), the one
declaration of that sea the chapters take theirs from.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from xr3model.frequency import forcing
from xr3model.model import forces
from xr3model.model.linear import LinearModel, linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.sea import spectra, waves

#: States of the actuated plant: the minimal state and the fin deflection.
STATE = forces.STATE + ("delta",)
#: The sensors' signals.
MEASUREMENTS = ("omega_gyro", "z2dot_accel")
#: Outputs of the plant and of the closed loop (deviations from trim; z and accelerations positive down).
OUTPUTS = ("pitch_acceleration", "pitch_rate", "pitch", "heave", "heave_acceleration", "deflection",
           "deflection_rate", "bow_immersion")
#: The bow probe's signal, a measurement after ``MEASUREMENTS`` when a probe is fitted.
PROBE = "probe_elevation"
#: Wave inputs: the forcing of each state derivative and the elevation at the probe's station (per unit wave
#: amplitude in the statistics).
WAVE_INPUTS = tuple(f"wave_{s}" for s in forces.STATE) + ("wave_elevation_probe",)


def measurement_names(n: int) -> tuple:
    """The names of ``n`` measurements: the gyro and the accelerometer, and the probe as a third."""
    return MEASUREMENTS + (PROBE,) * (n - len(MEASUREMENTS))


@dataclass(frozen=True)
class Actuator:
    """The fin servo δ̇ = (δ_c − δ)/τ and its limits."""

    time_constant_s: float = 0.05
    deflection_limit_deg: float = 15.0
    rate_limit_deg_s: float = 30.0

    @property
    def limit_rad(self) -> float:
        return float(np.radians(self.deflection_limit_deg))

    @property
    def rate_rad_s(self) -> float:
        return float(np.radians(self.rate_limit_deg_s))


@dataclass(frozen=True)
class Sea:
    """A sea of ``spectra.SPECTRA`` (H_s ft, T_p s, γ) from ``heading_deg``; the defaults are the ch. VI.C.2
    trial's sea (:data:`TRIAL_SEA`): JONSWAP, waves of 3 to 6 in, "peaked near 2.2 rad/sec" (T_p to 4
    decimals), ahead."""

    hs_ft: float = 0.375
    tp_s: float = float(round(2 * np.pi / 2.2, 4))
    gamma: float = 1.0     # DNV-RP-C205 §3.5.5.5: γ = 1 where T_p/√H_s ≥ 5 s/√m; the trial sea's is 8.45 (was 3.3)
    spectrum: str = "jonswap"
    heading_deg: float = 180.0

    def values(self, omega_i):
        return spectra.spectrum(self.spectrum, omega_i, self.hs_ft, self.tp_s, self.gamma)


#: The synthetic sea of the ch. VI.C.2 trial: the design sea of the ride control and the reference sea of the
#: irregular-sea chapters (``study/chapters/seas.py``).  Its γ is DNV-RP-C205's for a sea this long for its
#: height (T_p/√H_s = 8.45 s/√m, a gentle sea, S_p 0.009, not a young fetch-limited one); ``irregular_seas``
#: shows its statistics at γ 3.3 beside (Reading the source, "The irregular-sea chapters' choices").
TRIAL_SEA = Sea()


def design_frequencies(sea: Sea, n: int = 1500) -> np.ndarray:
    """Incident frequencies for the filter fit and the statistics: 0.3 to 6 times the peak, ``n`` of them."""
    wp = 2 * np.pi / sea.tp_s
    return np.geomspace(0.3 * wp, 6.0 * wp, n)


@dataclass(frozen=True)
class Plant:
    """The actuated linear plant at one operating point: ẋ = a x + b δ_c + e f_wave on ``STATE``;
    measurements (:attr:`measurements`) c_y x + f_y f_wave; outputs (``OUTPUTS``) c_out x + d_out δ_c + g_out f_wave;
    f_wave on ``WAVE_INPUTS``.  ``probe_ahead_ft`` None: no probe (its wave input is then the bow's elevation)."""

    model: LinearModel
    tau_s: float
    probe_ahead_ft: float | None
    a: np.ndarray
    b: np.ndarray
    e: np.ndarray
    c_y: np.ndarray
    f_y: np.ndarray
    c_out: np.ndarray
    d_out: np.ndarray
    g_out: np.ndarray

    @property
    def params(self) -> CraftParams:
        return self.model.op.params

    @property
    def measurements(self) -> tuple:
        return measurement_names(len(self.c_y))

    @property
    def probe_station_ft(self) -> float:
        """The probe's station ahead of the C.G. reference: L/2 + its distance ahead of the bow."""
        return self.params.length_ft / 2 + (self.probe_ahead_ft or 0.0)

    def statespace(self) -> control.StateSpace:
        """Inputs (δ_c, the wave inputs), outputs (measurements, ``OUTPUTS``)."""
        c = np.vstack([self.c_y, self.c_out])
        ny = len(self.c_y)
        d = np.vstack([np.hstack([np.zeros((ny, 1)), self.f_y]), np.hstack([self.d_out, self.g_out])])
        return control.ss(self.a, np.hstack([self.b, self.e]), c, d, inputs=["delta_cmd", *WAVE_INPUTS],
                          outputs=[*self.measurements, *OUTPUTS], states=list(STATE), name="xr3_fin")

    def sensors(self) -> control.StateSpace:
        """δ_c to the measurements (the plant the controller sees)."""
        return control.ss(self.a, self.b, self.c_y, np.zeros((len(self.c_y), 1)), inputs=["delta_cmd"],
                          outputs=list(self.measurements), states=list(STATE))


def actuated_plant(p: CraftParams, actuator: Actuator = Actuator(), lm: LinearModel | None = None,
                   probe_ahead_ft: float | None = None) -> Plant:
    """The plant of the module docstring at ``p`` (trimmed and linearised unless ``lm`` is given), with a wave
    probe ``probe_ahead_ft`` ahead of the bow unless None."""
    if probe_ahead_ft is not None and not (np.isfinite(probe_ahead_ft) and probe_ahead_ft >= 0):
        raise ValueError(f"probe_ahead_ft={probe_ahead_ft!r} must be >= 0 ft (ahead of the bow)")
    lm = lm or linearize(trim(p))
    tau = actuator.time_constant_s
    if not tau > 0:
        raise ValueError(f"actuator_time_constant_s={tau!r} must be > 0")
    a = np.zeros((6, 6))
    a[:5, :5], a[:5, 5], a[5, 5] = lm.a, lm.b_actuated[:, 2], -1 / tau
    b = np.zeros((6, 1))
    b[5, 0] = 1 / tau
    nw = len(WAVE_INPUTS)
    e = np.vstack([np.eye(5, nw), np.zeros((1, nw))])
    c_y = np.vstack([np.eye(6)[3], a[1]])
    f_y = np.vstack([np.zeros(nw), np.eye(nw)[1]])
    if probe_ahead_ft is not None:
        c_y, f_y = np.vstack([c_y, np.zeros(6)]), np.vstack([f_y, np.eye(nw)[5]])
    fwd, _ = forces.arms(p)
    i = np.eye(6)
    c_out = np.vstack([a[3], i[3], i[2], i[0], a[1], i[5], -i[5] / tau, i[0] - fwd * i[2]])
    d_out = np.zeros((len(OUTPUTS), 1))
    d_out[OUTPUTS.index("deflection_rate"), 0] = 1 / tau
    g_out = np.zeros((len(OUTPUTS), nw))
    g_out[OUTPUTS.index("pitch_acceleration"), 3] = g_out[OUTPUTS.index("heave_acceleration"), 1] = 1.0
    return Plant(lm, tau, probe_ahead_ft, a, b, e, c_y, f_y, c_out, d_out, g_out)


def wave_inputs(plant: Plant, omega_i, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected"):
    """(ω_e, wave inputs (F, ``WAVE_INPUTS``): the state forcing and the elevation at the probe's station, bow-seal
    wave (F,)) per unit wave amplitude at the incident frequencies."""
    p = plant.params
    wi = np.asarray(omega_i, dtype=float)
    we = waves.encounter_frequency(p, wi, p.speed_kts, sea.heading_deg)
    kx = waves.hull_wavenumber_of(p, wi, sea.heading_deg, hull_wavenumber)
    f = forcing.state_forcing(plant.model, kx, wave_forcing, omega_i=wi)
    return we, np.hstack([f, probe_elevation(plant, kx)[:, None]]), forcing.bow_elevation(p, kx)


def probe_elevation(plant: Plant, kx):
    """The wave's elevation at the probe's station per unit wave amplitude, e^{j k_x x_p} (V-9)."""
    return np.exp(1j * np.asarray(kx) * plant.probe_station_ft)
