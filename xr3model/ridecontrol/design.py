"""The LQG design of the ride control at one speed (ch. VII.B: "a rudimentary pitch control system, based upon
this model and utilizing optimal Ricatti solutions, promises to reduce sea-state pitch accelerations to less
than ten percent of the open loop response"), handed out as python-control objects.

* **LQR** (:func:`design`): J = ∫ q_α α² + q_ω ω² + q_θ θ² + q_δ δ² + q_δ̇ δ̇² dt, with α the pitch
  acceleration including the wave's moment (so the regulator learns to cancel it) and δ̇ = (δ_c − δ)/τ_a
  (so R = q_δ̇/τ_a² > 0 and the cross term N come from the rate).  The weight on θ is ours beyond the
  brief's α, ω, δ: α and ω both vanish for a steady pitch, and without it the regulator cancels the
  hull's own pitch stiffness (the platforming limit of ride control) and leaves a loop with |L| = 1 at
  low frequency.
* **Kalman filter**: ``control.lqe`` on the design model (the plant of ``plant.py`` with the wave filters of
  ``estimator.py``) with the two sensors, plus a small white noise of intensity ``input_noise`` on the fin
  command (the fin's lift is uncertain: ventilation, the flow at the stern); that term is also the
  loop-transfer-recovery knob of Doyle and Stein (1981) that buys back the input margins LQG does not
  guarantee.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from xr3model.model import forces
from xr3model.params import CraftParams
from xr3model.ridecontrol.estimator import Sensors, WaveFilter, fit_wave_filter
from xr3model.ridecontrol.performance import ControllerMatrices, closed_loop, loop_transfer
from xr3model.ridecontrol.plant import MEASUREMENTS, STATE, TRIAL_SEA, Actuator, Plant, Sea, actuated_plant

#: Intensity of the white noise on the fin command in the Kalman filter (rad² s; module docstring), the loop-transfer-
#: recovery knob.  With the fin's wave forcing in the wave model the estimator is wider-band, and 1e-7 left the
#: 50 Hz loop's min |1 + L| at 0.14 at 35 kts and 44° of phase margin at 30 kts.  Measured at 10 / 20 / 35 kts:
#: 2e-7 gives sampled-loop min |1 + L| 0.38 / 0.29 / 0.18; 1e-6 gives 0.59 / 0.52 / 0.32, phase margin 83° or more,
#: gain margin 15 dB or more, delay margin 84 / 35 / 16 ms; 1e-5 gives 0.79 / 0.71 / 0.47 but a crossover of
#: 218 rad/s at 35 kts, above the 157 rad/s Nyquist frequency.  1e-6 is the compromise; the loop's bandwidth at
#: high speed (the fin's lift grows as V²) is what limits the sampled-data margin.
INPUT_NOISE_RAD2_S = 1e-6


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
    wave_filter: WaveFilter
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
        """The plant with the wave filters: inputs δ_c and the filters' white noises, outputs the measurements."""
        m = self.matrices
        return control.ss(m.aa, np.hstack([m.ba, self.g[:, :len(self.wave_filter.rows)]]), m.cy, 0,
                          inputs=["delta_cmd"] + [f"wave_noise_{r}" for r in self.wave_filter.rows],
                          outputs=list(MEASUREMENTS))

    def closed_loop(self) -> control.StateSpace:
        return closed_loop(self.plant, self.matrices)

    def loop(self) -> control.StateSpace:
        return loop_transfer(self.plant, self.matrices)


def design_states(wave_filter: WaveFilter) -> list[str]:
    """Names of the design model's states."""
    return list(STATE) + [f"wave_{forces.STATE[r]}_{part}" for r in wave_filter.rows for part in ("int", "force")]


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
           hull_wavenumber: str = "projected") -> Design:
    """The LQG design of the module docstring at ``p`` (its speed); ``sea`` the design sea (default
    :data:`~xr3model.ridecontrol.plant.TRIAL_SEA`, the ch. VI trial's).

    Bad weights (Q not positive semidefinite, R not positive definite) and an unstabilisable design
    (no fin, or a speed where it has no lift) raise a one-line ValueError naming the parameter."""
    weights.check()
    rn = sensors.intensities()
    if not (np.isfinite(input_noise) and input_noise >= 0):
        raise ValueError(f"input_noise={input_noise!r} must be >= 0 rad2 s")
    sea = sea or TRIAL_SEA
    plant = actuated_plant(p, actuator)
    if p.fin_area_ft2 == 0 or p.speed_ft_s == 0:
        name = "fin_area_ft2" if p.fin_area_ft2 == 0 else "speed_kts"
        unstable = [l for l in np.linalg.eigvals(plant.model.a) if l.real >= 0]
        what = f"the modes {', '.join(f'{l:.3g}' for l in unstable)} are unstable and " if unstable else ""
        raise ValueError(f"{name}={getattr(p, name)!r}: the design is not stabilisable: the fin has no lift there, "
                         f"so {what}no mode can be moved by the fin")
    filt = fit_wave_filter(plant, sea, wave_forcing, hull_wavenumber)
    aw, gw, ew = filt.matrices()
    nw = aw.shape[0]
    n = 6 + nw
    aa = np.zeros((n, n))
    aa[:6, :6], aa[6:, 6:] = plant.a, aw
    aa[:5, 6:] = ew
    ba = np.vstack([plant.b, np.zeros((nw, 1))])
    cy = np.hstack([plant.c_y, plant.f_y @ ew])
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
    k, x_lqr, lqr_poles = control.lqr(aa, ba, q, r, ncross)
    g = np.hstack([np.vstack([np.zeros((6, len(filt.rows))), gw]), ba])
    qn = np.diag([1.0] * len(filt.rows) + [input_noise])
    detect = _stabilisable(aa.T, cy.T)
    if detect:
        raise ValueError(f"gyro_noise_deg_s_rthz: the Kalman filter is not detectable with the gyro and the "
                         f"accelerometer: the mode(s) {', '.join(f'{l:.3g}' for l in detect)} are not seen")
    l, p_kf, kf_poles = control.lqe(aa, g, cy, qn, rn)
    mats = ControllerMatrices(aa, ba, cy, np.asarray(k), np.asarray(l))
    return Design(plant, filt, weights, sensors, input_noise, mats, q, r, ncross, np.asarray(x_lqr), np.asarray(p_kf),
                  g, qn, rn, np.asarray(lqr_poles), np.asarray(kf_poles))
