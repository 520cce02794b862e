"""The LQG design of the ride control at one speed (ch. VII.B: "a rudimentary pitch control system, based upon
this model and utilizing optimal Ricatti solutions, promises to reduce sea-state pitch accelerations to less
than ten percent of the open loop response"), handed out as python-control objects.

* **LQR** (:func:`design`): J = ∫ q_α α² + q_ω ω² + q_θ θ² + q_δ δ² + q_δ̇ δ̇² dt, with α the pitch
  acceleration including the wave's moment (so the regulator learns to cancel it) and δ̇ = (δ_c − δ)/τ_a
  (so R = q_δ̇/τ_a² > 0 and the cross term N come from the rate).  The weight on θ is ours beyond the
  brief's α, ω, δ: α and ω both vanish for a steady pitch, and without it the regulator cancels the
  hull's own pitch stiffness (the platforming limit of ride control) and leaves a loop with |L| = 1 at
  low frequency.
* **Kalman filter**: ``control.lqe`` on the design model (the plant of ``plant.py`` driven by the one coherent
  wave of ``wave_model.py``) with the sensors of ``estimator.py`` (gyro, accelerometer and the optional bow
  probe), plus a small white noise of intensity ``input_noise`` on the fin
  command (the fin's lift is uncertain: ventilation, the flow at the stern); that term is also the
  loop-transfer-recovery knob of Doyle and Stein (1981) that buys back the input margins LQG does not
  guarantee.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from xr3model.params import CraftParams
from xr3model.ridecontrol.estimator import Sensors
from xr3model.ridecontrol.performance import ControllerMatrices, closed_loop, loop_transfer
from xr3model.ridecontrol.plant import STATE, TRIAL_SEA, Actuator, Plant, Sea, actuated_plant
from xr3model.ridecontrol.wave_model import POLE_PAIRS, WaveModel, fit_wave_model

#: Intensity of the white noise on the fin command in the Kalman filter (rad² s; module docstring), the loop-transfer-
#: recovery knob, taken as the smallest value of 1, 2 and 5 × 10^k that gives the sampled-data (50 Hz) loop
#: min |1 + L| ≥ 0.5 at the worst speed, 35 kts.  It buys margin with performance: measured with the coherent wave
#: model, 1e-5 / 2e-5 / 5e-5 / 1e-4 give a sampled min |1 + L| at 35 kts of 0.499 / 0.511 / 0.519 / 0.522, and at
#: 20 kts the 50 Hz loop's closed/open ratio 0.40 / 0.47 / 0.56 / 0.60 and the fin's RMS rate 8.5 / 9.4 / 10.8 /
#: 12.3 °/s; the continuous loop's ratio stays 0.161–0.163.
INPUT_NOISE_RAD2_S = 2e-5


@dataclass(frozen=True)
class Weights:
    """LQR weights of J = ∫ q_α α² + q_ω ω² + q_θ θ² + q_δ δ² + q_δ̇ δ̇² dt (rad, s)."""

    pitch_acceleration: float = 1.0     # s4 rad-2
    pitch_rate: float = 10.0            # s2 rad-2
    pitch_angle: float = 1000.0         # rad-2
    deflection: float = 10.0            # rad-2
    deflection_rate: float = 0.1        # s2 rad-2

    def check(self) -> None:
        """ValueError naming the weight unless Q ⪰ 0 and R > 0 (the LQR's conditions)."""
        for name in ("pitch_acceleration", "pitch_rate", "pitch_angle", "deflection", "deflection_rate"):
            v = getattr(self, name)
            if not np.isfinite(v) or v < 0:
                raise ValueError(f"weight_{name}={v!r} must be >= 0: the LQR state weight Q must be positive "
                                 f"semidefinite")
        if not self.deflection_rate > 0:
            raise ValueError(f"weight_deflection_rate={self.deflection_rate!r} must be > 0: the LQR input weight "
                             f"R = weight_deflection_rate / tau^2 must be positive definite")
        if self.pitch_acceleration == self.pitch_rate == self.pitch_angle == 0:
            raise ValueError("weight_pitch_acceleration, weight_pitch_rate and weight_pitch_angle are all 0: "
                             "the design would not look at the pitch motion")


@dataclass(frozen=True)
class Design:
    """One LQG design at one speed: the plant, the design model and its gains, and the Riccati solutions."""

    plant: Plant
    wave_model: WaveModel
    weights: Weights
    sensors: Sensors
    input_noise: float
    matrices: ControllerMatrices
    q: np.ndarray
    r: np.ndarray
    n: np.ndarray
    x_lqr: np.ndarray            # the LQR's Riccati solution
    p_kf: np.ndarray             # the Kalman filter's error covariance
    g: np.ndarray                # process-noise input of the design model
    qn: np.ndarray               # its intensity
    rn: np.ndarray               # measurement-noise intensity
    lqr_poles: np.ndarray
    kf_poles: np.ndarray

    @property
    def speed_kts(self) -> float:
        return self.plant.params.speed_kts

    @property
    def controller(self) -> control.StateSpace:
        return self.matrices.statespace()

    def design_model(self) -> control.StateSpace:
        """The plant driven by the wave model: inputs δ_c and the wave's white noise, outputs the measurements."""
        m = self.matrices
        return control.ss(m.aa, np.hstack([m.ba, self.g[:, :1]]), m.cy, 0, inputs=["delta_cmd", "wave_noise"],
                          outputs=list(self.plant.measurements), states=design_states(self.wave_model))

    def closed_loop(self) -> control.StateSpace:
        return closed_loop(self.plant, self.matrices)

    def loop(self) -> control.StateSpace:
        return loop_transfer(self.plant, self.matrices)


def design_states(wave_model: WaveModel) -> list[str]:
    """Names of the design model's states: the plant's, then the wave model's (w_0, w_1, ...)."""
    return list(STATE) + [f"wave_{i}" for i in range(wave_model.order)]


def _stabilisable(a, b, tol=1e-9) -> list[complex]:
    """Eigenvalues with Re ≥ 0 that ``b`` cannot move (PBH test)."""
    bad = []
    for lam in np.linalg.eigvals(a):
        if lam.real >= -1e-9:
            m = np.hstack([lam * np.eye(len(a)) - a, b])
            s = np.linalg.svd(m, compute_uv=False)
            if s[-1] <= tol * max(1.0, s[0]):
                bad.append(lam)
    return bad


def design(p: CraftParams, weights: Weights = Weights(), sensors: Sensors = Sensors(), actuator: Actuator = Actuator(),
           sea: Sea | None = None, *, wave_forcing: str = "seals", input_noise: float = INPUT_NOISE_RAD2_S,
           hull_wavenumber: str = "projected", wave_model_pairs: int = POLE_PAIRS) -> Design:
    """The LQG design of the module docstring at ``p`` (its speed); ``sea`` the design sea (default
    :data:`~xr3model.ridecontrol.plant.TRIAL_SEA`, the ch. VI trial's).

    Bad weights (Q not positive semidefinite, R not positive definite) and an unstabilisable design
    (no fin, or a speed where it has no lift) raise a one-line ValueError naming the parameter."""
    weights.check()
    rn = sensors.intensities()
    if not (np.isfinite(input_noise) and input_noise >= 0):
        raise ValueError(f"input_noise={input_noise!r} must be >= 0 rad2 s")
    sea = sea or TRIAL_SEA
    plant = actuated_plant(p, actuator, probe_ahead_ft=sensors.probe_ahead_ft)
    if p.fin_area_ft2 == 0 or p.speed_ft_s == 0:
        name = "fin_area_ft2" if p.fin_area_ft2 == 0 else "speed_kts"
        unstable = [l for l in np.linalg.eigvals(plant.model.a) if l.real >= 0]
        what = f"the modes {', '.join(f'{l:.3g}' for l in unstable)} are unstable and " if unstable else ""
        raise ValueError(f"{name}={getattr(p, name)!r}: the design is not stabilisable: the fin has no lift there, "
                         f"so {what}no mode can be moved by the fin")
    wave = fit_wave_model(plant, sea, wave_forcing, hull_wavenumber, pairs=wave_model_pairs)
    nw = wave.order
    n = 6 + nw
    aa = np.zeros((n, n))
    aa[:6, :6], aa[6:, 6:] = plant.a, wave.a
    aa[:6, 6:] = plant.e @ wave.c
    ba = np.vstack([plant.b, np.zeros((nw, 1))])
    cy = np.hstack([plant.c_y, plant.f_y @ wave.c])
    bad = _stabilisable(aa, ba)
    if bad:
        raise ValueError(f"speed_kts={p.speed_kts!r}: the design is not stabilisable: the fin cannot move the "
                         f"mode(s) {', '.join(f'{l:.3g}' for l in bad)}")
    # the cost: z = (α, ω, θ, δ, δ̇) with δ̇ = (δ_c − δ)/τ
    i = np.eye(n)
    tau = plant.tau_s
    cz = np.vstack([aa[3], i[3], i[2], i[5], -i[5] / tau])
    dz = np.array([[0.0], [0.0], [0.0], [0.0], [1 / tau]])
    w = np.diag([weights.pitch_acceleration, weights.pitch_rate, weights.pitch_angle, weights.deflection,
                 weights.deflection_rate])
    q, r, ncross = cz.T @ w @ cz, dz.T @ w @ dz, cz.T @ w @ dz
    q = (q + q.T) / 2
    k, x_lqr, lqr_poles = control.lqr(aa, ba, q, r, ncross)
    g = np.hstack([np.concatenate([np.zeros(6), wave.b])[:, None], ba])
    qn = np.diag([1.0, input_noise])
    detect = _stabilisable(aa.T, cy.T)
    if detect:
        raise ValueError(f"gyro_noise_deg_s_rthz: the Kalman filter is not detectable with the gyro and the "
                         f"accelerometer: the mode(s) {', '.join(f'{l:.3g}' for l in detect)} are not seen")
    l, p_kf, kf_poles = control.lqe(aa, g, cy, qn, rn)
    mats = ControllerMatrices(aa, ba, cy, np.asarray(k), np.asarray(l))
    return Design(plant, wave, weights, sensors, input_noise, mats, q, r, ncross, np.asarray(x_lqr), np.asarray(p_kf),
                  g, qn, rn, np.asarray(lqr_poles), np.asarray(kf_poles))
