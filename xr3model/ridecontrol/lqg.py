"""Ride control: the LQG pitch controller ch. VII.B recommends, scheduled over speed (our extension).

Ch. VII.B: "a rudimentary pitch control system, based upon this model and utilizing optimal Ricatti
solutions, promises to reduce sea-state pitch accelerations to less than ten percent of the open loop
response ... an observer, based on a linear model, could be utilized as an optimal observer in a Kalman
filtering scheme ... storing the optimal gains for several operating speeds in a table look-up or
interpolation method."  This module builds that system around the linear model of ch. III with the
control fin of the third listing made movable, and hands out python-control objects.

The pieces, each with the reason for its form:

* **Plant** (:func:`actuated_plant`): the minimal state (z, ż, θ, ω, M_b) of ``linear.linearize`` with
  the passive fin (C_LF 6.28, S = 5 ft² at L/2 − 1 + X_cg, listing 3), and the fin deflection δ as a
  sixth state behind a first-order servo, δ̇ = (δ_c − δ)/τ_a.  δ enters as ``LinearModel.b_actuated``
  (∂H_fin/∂δ = −(C_LF/2) ρ S V², the lift on θ + δ + (ż + arm ω)/V).  The servo is there because a
  fin is moved by one and its bandwidth, not the Riccati solution, is what limits the loop; without it
  the LQR would ask for any bandwidth it liked.  The passive fin at δ = 0 is the open loop.
* **Measurements** (:class:`Sensors`): a pitch-rate gyro and a vertical accelerometer at the C.G. — the
  instruments the XR-3 carried for its trials (ch. VI: "pitch rate ... gyros"; the accelerometer
  of ch. IV's C.G. acceleration), both reading zero at trim, so the controller needs no trim.  The
  accelerometer feels the wave's heave force directly.  Noise as white densities from a commodity MEMS
  part's data sheet (InvenSense MPU-6000/6050 product specification rev. 3.4: gyro rate-noise density
  0.005 °/s/√Hz, accelerometer 400 µg/√Hz).  The thesis's noise (ch. VI, appendix A) was electrical —
  ignition, fans near 40 Hz, mains at 55–60 Hz — far above the 0–2 Hz band of the motions, where an
  anti-alias filter removes it; the white in-band floor is the part that reaches the estimator.
  A one-sided density n (units/√Hz) is a continuous white noise of intensity n²/2.
* **Wave forcing as process noise** (:func:`fit_wave_filter`): each state-derivative row the sea forces
  (ż and ω for the sidewall and seal forcing; ṁ_b too with the cushion wave) gets its own second-order
  shaping filter, ξ̈ + 2ζω₀ξ̇ + ω₀²ξ = K w with the forcing ξ̇ (the linear wave model of ship control),
  fitted to that row's forcing spectrum in encounter frequency: ω₀ at its peak, and ζ and K so that the
  filter has the spectrum's variance and its peak value exactly (variance K²/(4ζω₀), peak
  K²/(4πζ²ω₀²) for unit white w).  A filter rather than white noise on the wave channels because the sea
  is narrow-band: the estimator must know the forcing is a slowly modulated oscillation near ω₀ to
  separate it from the motion; one filter per row rather than one coherent wave because the heave
  force and pitch moment keep no fixed phase over the spectrum (the hull integrals (V-12, V-14) have
  nulls at different frequencies), and a model that ties them makes the estimator confidently wrong.
  Designed for one sea (the trial's by default) and used in every other, as a fixed-gain controller is.
* **LQR** (:func:`design`): J = ∫ q_α α² + q_ω ω² + q_θ θ² + q_δ δ² + q_δ̇ δ̇² dt, with α the pitch
  acceleration including the wave's moment (so the regulator learns to cancel it) and δ̇ = (δ_c − δ)/τ_a
  (so R = q_δ̇/τ_a² > 0 and the cross term N come from the rate).  The weight on θ is ours beyond the
  brief's α, ω, δ: α and ω both vanish for a steady pitch, and without it the regulator cancels the
  hull's own pitch stiffness (the platforming limit of ride control) and leaves a loop with |L| = 1 at
  low frequency.
* **Kalman filter**: ``control.lqe`` on the design model (plant + filters) with the two sensors, plus a
  small white noise of intensity ``input_noise`` on the fin command (the fin's lift is uncertain:
  ventilation, the flow at the stern); that term is also the loop-transfer-recovery knob of Doyle and
  Stein (1981) that buys back the input margins LQG does not guarantee.
* **Schedule** (:class:`Schedule`): designs at a few speeds, and the controller at any speed from the
  element-wise linear interpolation of its stored matrices — the gains K and L and the observer's model
  (A, B, C of the design model, which is in physical coordinates at every speed, so the interpolation
  means something) — held at the end values outside the design range, as a table look-up would.

Frequency-domain statistics over the incident frequency use ``forcing.state_forcing`` for the wave and
``spectra`` for the sea; the sensor noise adds its closed-loop variance (a Lyapunov equation).  The
non-linear check (:func:`closed_loop_runs`) closes a digital version of the controller (zero-order hold
at the integration step, with the deflection and rate limits) around ``forces.derivative`` in a
random-phase sea from ``seaway``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np
import scipy.linalg
from scipy import special

from xr3model.model import contact, forces, plenum
from xr3model.frequency import forcing
from xr3model.sea import seaway, spectra, waves
from xr3model.model.linear import LinearModel, linearize
from xr3model.params import CraftParams
from xr3model.model.trim import trim

#: States of the actuated plant: the minimal state and the fin deflection.
STATE = forces.STATE + ("delta",)
#: The sensors' signals.
MEASUREMENTS = ("omega_gyro", "z2dot_accel")
#: Outputs of the plant and of the closed loop (deviations from trim; z and accelerations positive down).
OUTPUTS = ("pitch_acceleration", "pitch_rate", "pitch", "heave", "heave_acceleration", "deflection",
           "deflection_rate", "bow_immersion")
#: Wave inputs: the forcing of each state derivative (per unit wave amplitude in the statistics).
WAVE_INPUTS = tuple(f"wave_{s}" for s in forces.STATE)
#: Standard gravity for the accelerometer's specification in g (ft s-2; the model's G is the listings' 32.0).
G0_FT_S2 = 32.174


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
class Sensors:
    """White noise densities of the pitch-rate gyro (°/s/√Hz) and the C.G. accelerometer (g/√Hz)."""

    gyro_noise_deg_s_rthz: float = 0.005
    accel_noise_g_rthz: float = 4e-4

    def intensities(self) -> np.ndarray:
        """Continuous white-noise intensities (rad² s-1, ft² s-3): a one-sided density n is n²/2."""
        g, a = np.radians(self.gyro_noise_deg_s_rthz), self.accel_noise_g_rthz * G0_FT_S2
        for name, v in (("gyro_noise_deg_s_rthz", g), ("accel_noise_g_rthz", a)):
            if not v > 0:
                raise ValueError(f"{name}={v!r} must be > 0: the Kalman filter needs measurement noise")
        return np.diag([g**2 / 2, a**2 / 2])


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
    """A sea of ``spectra.SPECTRA`` (H_s ft, T_p s, γ) from ``heading_deg``."""

    hs_ft: float
    tp_s: float
    gamma: float = 3.3
    spectrum: str = "jonswap"
    heading_deg: float = 180.0

    def values(self, omega_i):
        return spectra.spectrum(self.spectrum, omega_i, self.hs_ft, self.tp_s, self.gamma)


# --- the plant ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Plant:
    """The actuated linear plant at one operating point: ẋ = a x + b δ_c + e f_wave on ``STATE``;
    measurements c_y x + f_y f_wave; outputs (``OUTPUTS``) c_out x + d_out δ_c + g_out f_wave."""

    model: LinearModel
    tau_s: float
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

    def statespace(self) -> control.StateSpace:
        """Inputs (δ_c, the wave inputs), outputs (measurements, ``OUTPUTS``)."""
        c = np.vstack([self.c_y, self.c_out])
        d = np.vstack([np.hstack([np.zeros((2, 1)), self.f_y]), np.hstack([self.d_out, self.g_out])])
        return control.ss(self.a, np.hstack([self.b, self.e]), c, d, inputs=["delta_cmd", *WAVE_INPUTS],
                          outputs=[*MEASUREMENTS, *OUTPUTS], states=list(STATE), name="xr3_fin")

    def sensors(self) -> control.StateSpace:
        """δ_c to the measurements (the plant the controller sees)."""
        return control.ss(self.a, self.b, self.c_y, np.zeros((2, 1)), inputs=["delta_cmd"], outputs=list(MEASUREMENTS),
                          states=list(STATE))


def actuated_plant(p: CraftParams, actuator: Actuator = Actuator(), lm: LinearModel | None = None) -> Plant:
    """The plant of the module docstring at ``p`` (trimmed and linearised unless ``lm`` is given)."""
    lm = lm or linearize(trim(p))
    tau = actuator.time_constant_s
    if not tau > 0:
        raise ValueError(f"actuator_time_constant_s={tau!r} must be > 0")
    a = np.zeros((6, 6))
    a[:5, :5], a[:5, 5], a[5, 5] = lm.a, lm.b_actuated[:, 2], -1 / tau
    b = np.zeros((6, 1))
    b[5, 0] = 1 / tau
    e = np.vstack([np.eye(5), np.zeros((1, 5))])
    c_y = np.vstack([np.eye(6)[3], a[1]])
    f_y = np.vstack([np.zeros(5), np.eye(5)[1]])
    fwd, _ = forces.arms(p)
    i = np.eye(6)
    c_out = np.vstack([a[3], i[3], i[2], i[0], a[1], i[5], -i[5] / tau, i[0] - fwd * i[2]])
    d_out = np.zeros((len(OUTPUTS), 1))
    d_out[OUTPUTS.index("deflection_rate"), 0] = 1 / tau
    g_out = np.zeros((len(OUTPUTS), 5))
    g_out[OUTPUTS.index("pitch_acceleration"), 3] = g_out[OUTPUTS.index("heave_acceleration"), 1] = 1.0
    return Plant(lm, tau, a, b, e, c_y, f_y, c_out, d_out, g_out)


def wave_inputs(plant: Plant, omega_i, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected"):
    """(ω_e, state forcing (F, 5), bow-seal wave (F,)) per unit wave amplitude at the incident frequencies."""
    p = plant.params
    wi = np.asarray(omega_i, dtype=float)
    we = waves.encounter_frequency(p, wi, p.speed_kts, sea.heading_deg)
    kx = waves.hull_wavenumber_of(p, wi, sea.heading_deg, hull_wavenumber)
    return we, forcing.state_forcing(plant.model, kx, wave_forcing), forcing.bow_elevation(p, kx)


# --- the wave model of the estimator ----------------------------------------------------------------
@dataclass(frozen=True)
class WaveFilter:
    """One second-order shaping filter per forced state-derivative row (module docstring)."""

    rows: tuple
    omega0: np.ndarray
    zeta: np.ndarray
    gain: np.ndarray

    def matrices(self):
        """(A_w, G_w, E_w): filter dynamics (2m × 2m), white-noise input (2m × m), and the forcing of the
        five plant rows by the filter states (5 × 2m), states ordered (ξ_1, ξ̇_1, ξ_2, ξ̇_2, …)."""
        m = len(self.rows)
        aw, gw, ew = np.zeros((2 * m, 2 * m)), np.zeros((2 * m, m)), np.zeros((5, 2 * m))
        for i, (row, w0, z, k) in enumerate(zip(self.rows, self.omega0, self.zeta, self.gain)):
            aw[2 * i, 2 * i + 1] = 1.0
            aw[2 * i + 1, 2 * i], aw[2 * i + 1, 2 * i + 1] = -w0**2, -2 * z * w0
            gw[2 * i + 1, i] = k
            ew[row, 2 * i + 1] = 1.0
        return aw, gw, ew

    def spectrum(self, omega_e):
        """The filters' one-sided output spectra, (m, F): K² ω²/(π((ω₀² − ω²)² + 4ζ²ω₀²ω²))."""
        w = np.abs(np.asarray(omega_e, dtype=float))[None, :]
        w0, z, k = (np.asarray(v)[:, None] for v in (self.omega0, self.zeta, self.gain))
        return k**2 * w**2 / (np.pi * ((w0**2 - w**2) ** 2 + 4 * z**2 * w0**2 * w**2))


def design_frequencies(sea: Sea) -> np.ndarray:
    """Incident frequencies for the filter fit and the statistics: 0.3 to 6 times the peak."""
    wp = 2 * np.pi / sea.tp_s
    return np.geomspace(0.3 * wp, 6.0 * wp, 1500)


def fit_wave_filter(plant: Plant, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected",
                    omega_i=None) -> WaveFilter:
    """The shaping filters of the module docstring, fitted at the plant's speed."""
    p = plant.params
    wi = design_frequencies(sea) if omega_i is None else np.asarray(omega_i, dtype=float)
    we, f, _ = wave_inputs(plant, wi, sea, wave_forcing, hull_wavenumber)
    s = sea.values(wi)
    grid = np.geomspace(max(np.abs(we).min(), 1e-3), np.abs(we).max(), 3000)
    rows, w0s, zetas, gains = [], [], [], []
    for row in range(5):
        rs = np.abs(f[:, row]) ** 2 * s
        var = spectra.moment(wi, rs)
        if not var > 1e-30:
            continue
        es = spectra.encounter_spectrum(p, wi, rs, p.speed_kts, sea.heading_deg, grid)
        k = int(np.argmax(es))
        w0, peak = grid[k], es[k]
        zeta = var / (np.pi * w0 * peak)
        rows.append(row); w0s.append(w0); zetas.append(zeta); gains.append(np.sqrt(4 * zeta * w0 * var))
    if not rows:
        raise ValueError("the design sea does not force the craft: no wave model for the estimator")
    return WaveFilter(tuple(rows), np.array(w0s), np.array(zetas), np.array(gains))


# --- the LQG design ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class ControllerMatrices:
    """An LQG controller in observer form, on the design model's states:
    x̂' = aa x̂ + ba δ + l (y − cy x̂), δ_c = −k x̂."""

    aa: np.ndarray
    ba: np.ndarray
    cy: np.ndarray
    k: np.ndarray
    l: np.ndarray

    def statespace(self) -> control.StateSpace:
        """y = (ω_gyro, z̈_accel) in, δ_c out: A_c = aa − ba k − l cy, B_c = l, C_c = −k."""
        return control.ss(self.aa - self.ba @ self.k - self.l @ self.cy, self.l, -self.k, np.zeros((1, 2)),
                          inputs=list(MEASUREMENTS), outputs=["delta_cmd"], name="lqg")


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
           sea: Sea | None = None, *, wave_forcing: str = "seals", input_noise: float = 1e-7,
           hull_wavenumber: str = "projected") -> Design:
    """The LQG design of the module docstring at ``p`` (its speed); ``sea`` the design sea (default the
    ch. VI trial's: JONSWAP, H_s 0.375 ft, peak 2.2 rad/s, ahead).

    Bad weights (Q not positive semidefinite, R not positive definite) and an unstabilisable design
    (no fin, or a speed where it has no lift) raise a one-line ValueError naming the parameter."""
    weights.check()
    rn = sensors.intensities()
    if not (np.isfinite(input_noise) and input_noise >= 0):
        raise ValueError(f"input_noise={input_noise!r} must be >= 0 rad2 s")
    sea = sea or Sea(0.375, 2 * np.pi / 2.2)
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


# --- the digital controller ---------------------------------------------------------------------------
@dataclass(frozen=True)
class DigitalController:
    """A controller run at a sample period: x̂[k+1] = f x̂[k] + gy y[k] + gu δ_applied[k], δ_c[k] = −k x̂[k],
    the command held over the period (zero-order hold) and the estimator fed the command as applied."""

    f: np.ndarray
    gy: np.ndarray
    gu: np.ndarray
    k: np.ndarray
    dt_s: float

    def statespace(self) -> control.StateSpace:
        """y in, δ_c out, discrete time (``dt_s``), without the limits."""
        return control.ss(self.f - self.gu @ self.k, self.gy, -self.k, np.zeros((1, 2)), self.dt_s,
                          inputs=list(MEASUREMENTS), outputs=["delta_cmd"], name="lqg_digital")


def _van_loan(a, w, dt):
    """∫₀ᵀ e^{aᵀt} w e^{at} dt (Van Loan 1978): the block [[−aᵀ, w], [0, a]] T exponentiated."""
    n = len(a)
    big = np.zeros((2 * n, 2 * n))
    big[:n, :n], big[:n, n:], big[n:, n:] = -a.T * dt, w * dt, a * dt
    e = scipy.linalg.expm(big)
    return e[n:, n:].T @ e[:n, n:]


def discretize(d: Design, dt_s: float):
    """The discrete LQG of the same problem at the sample period (what a microprocessor would run): the
    design model held over ``dt_s`` (ZOH), the continuous cost integrated over the period with the command
    held and the process noise integrated over it (both by Van Loan's method), the sampled measurement noise
    R/dt; ``control.dlqr`` and ``control.dlqe`` (the predictor x̂[k+1] = A x̂ + B δ + L (y − C x̂)).
    Returns the matrices (ad, bd, cy, kd, ld) of the estimator and regulator."""
    m = d.matrices
    n = m.aa.shape[0]
    ad, bd = _zoh(m.aa, m.ba, dt_s)
    abar = np.zeros((n + 1, n + 1))
    abar[:n, :n], abar[:n, n:] = m.aa, m.ba
    wd = _van_loan(abar, np.block([[d.q, d.n], [d.n.T, d.r]]), dt_s)
    wd = (wd + wd.T) / 2
    kd, _, _ = control.dlqr(ad, bd, wd[:n, :n], wd[n:, n:], wd[:n, n:])
    qd = _van_loan(m.aa.T, d.g @ d.qn @ d.g.T, dt_s)
    qd = (qd + qd.T) / 2
    ld, _, _ = control.dlqe(ad, np.eye(n), m.cy, qd, d.rn / dt_s)
    return ad, bd, m.cy, np.asarray(kd), np.asarray(ld)


def digital_from(ad, bd, cy, kd, ld, dt_s) -> DigitalController:
    return DigitalController(ad - ld @ cy, ld, bd, kd, dt_s)


def digital_loop(plant: Plant, c: DigitalController, held=None) -> control.StateSpace:
    """L(z) = −C(z) P(z) at the fin command, the plant held over the sample period (``held``: its
    (Φ, Γ) if already computed)."""
    ad, bd = held or _zoh(plant.a, plant.b, c.dt_s)
    p_d = control.ss(ad, bd, plant.c_y, np.zeros((2, 1)), c.dt_s)
    return -(c.statespace() * p_d)


def _resolvent_product(a, b, c, s):
    """c (s I − a)⁻¹ b at each complex s, (F,) + c.shape[:1] + b.shape[1:], by batched solves."""
    x = np.linalg.solve(np.asarray(s)[:, None, None] * np.eye(len(a)) - a, np.broadcast_to(b, (len(s),) + b.shape))
    return c @ x


def loop_frequency_response(plant: Plant, m: ControllerMatrices, omega) -> np.ndarray:
    """L(jω) = −C(jω) P(jω) of :func:`loop_transfer`, evaluated directly (F,)."""
    s = 1j * np.asarray(omega, dtype=float)
    pj = _resolvent_product(plant.a, plant.b, plant.c_y, s)                      # (F, 2, 1)
    ac = m.aa - m.ba @ m.k - m.l @ m.cy
    cj = _resolvent_product(ac, m.l, -m.k, s)                                     # (F, 1, 2)
    return -(cj @ pj)[:, 0, 0]


def digital_loop_frequency_response(plant: Plant, c: DigitalController, omega, held=None) -> np.ndarray:
    """L(e^{jωT}) of :func:`digital_loop`, evaluated directly (F,)."""
    ad, bd = held or _zoh(plant.a, plant.b, c.dt_s)
    z = np.exp(1j * np.asarray(omega, dtype=float) * c.dt_s)
    pz = _resolvent_product(ad, bd, plant.c_y, z)
    cz = _resolvent_product(c.f - c.gu @ c.k, c.gy, -c.k, z)
    return -(cz @ pz)[:, 0, 0]


def sampled_pole_radius(plant: Plant, c: DigitalController, held=None) -> float:
    """Largest |z| of the sampled-data loop as :func:`closed_loop_runs` runs it."""
    ad, bd = held or _zoh(plant.a, plant.b, c.dt_s)
    top = np.hstack([ad, -bd @ c.k])
    bottom = np.hstack([c.gy @ plant.c_y, c.f - c.gu @ c.k])
    return float(np.abs(np.linalg.eigvals(np.vstack([top, bottom]))).max())


# --- the schedule ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Schedule:
    """Designs at ``speeds_kts`` and the controller between them (module docstring)."""

    speeds_kts: np.ndarray
    designs: tuple
    _stack: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if len(self.designs) != len(self.speeds_kts) or np.any(np.diff(self.speeds_kts) <= 0):
            raise ValueError("a schedule needs one design per speed, the speeds strictly increasing")
        shapes = {d.matrices.aa.shape for d in self.designs}
        if len(shapes) != 1:
            raise ValueError("the designs of a schedule must share one wave model (the same forced rows)")
        for name in ("aa", "ba", "cy", "k", "l"):
            self._stack[name] = np.stack([getattr(d.matrices, name) for d in self.designs])

    def at(self, speed_kts: float) -> ControllerMatrices:
        """The stored matrices interpolated linearly in speed, held at the end values outside the table."""
        j, u = self._where(speed_kts)
        last = len(self.speeds_kts) - 1
        return ControllerMatrices(*((1 - u) * self._stack[n][j] + u * self._stack[n][min(j + 1, last)]
                                    for n in ("aa", "ba", "cy", "k", "l")))

    def controller(self, speed_kts: float) -> control.StateSpace:
        return self.at(speed_kts).statespace()

    def digital_at(self, speed_kts: float, dt_s: float) -> DigitalController:
        """The discrete LQG (:func:`discretize`) of each design at ``dt_s``, interpolated as :meth:`at`."""
        key = ("digital", float(dt_s))
        if key not in self._stack:
            parts = [discretize(d, dt_s) for d in self.designs]
            self._stack[key] = [np.stack([q[i] for q in parts]) for i in range(5)]
        stack = self._stack[key]
        j, u = self._where(speed_kts)
        mats = [(1 - u) * x[j] + u * x[min(j + 1, len(x) - 1)] for x in stack]
        return digital_from(*mats, dt_s)

    def _where(self, speed_kts: float):
        """(j, u): the table interval and the fraction along it (held at the ends)."""
        if len(self.speeds_kts) == 1:
            return 0, 0.0
        v = float(np.clip(speed_kts, self.speeds_kts[0], self.speeds_kts[-1]))
        j = int(np.clip(np.searchsorted(self.speeds_kts, v) - 1, 0, len(self.speeds_kts) - 2))
        return j, (v - self.speeds_kts[j]) / (self.speeds_kts[j + 1] - self.speeds_kts[j])


def schedule(p: CraftParams, speeds_kts, **kw) -> Schedule:
    """Designs (:func:`design`) at each of ``speeds_kts``."""
    speeds = np.asarray(speeds_kts, dtype=float)
    return Schedule(speeds, tuple(design(p.replace(speed_kts=float(v)), **kw) for v in speeds))


# --- closed loop, loop transfer and margins ----------------------------------------------------------------
def closed_loop_matrices(plant: Plant, m: ControllerMatrices | None):
    """(A, B_wave, B_noise, C, D_wave) of the loop (``OUTPUTS``); ``m`` None: the open loop (δ_c = 0)."""
    if m is None:
        return plant.a, plant.e, np.zeros((6, 2)), plant.c_out, plant.g_out
    ac, bc, cc = m.aa - m.ba @ m.k - m.l @ m.cy, m.l, -m.k
    a = np.block([[plant.a, plant.b @ cc], [bc @ plant.c_y, ac]])
    bw = np.vstack([plant.e, bc @ plant.f_y])
    bv = np.vstack([np.zeros((6, 2)), bc])
    c = np.hstack([plant.c_out, plant.d_out @ cc])
    return a, bw, bv, c, plant.g_out


def closed_loop(plant: Plant, m: ControllerMatrices) -> control.StateSpace:
    """The closed loop: inputs the wave inputs and the sensor noises, outputs ``OUTPUTS``."""
    a, bw, bv, c, dw = closed_loop_matrices(plant, m)
    return control.ss(a, np.hstack([bw, bv]), c, np.hstack([dw, np.zeros((len(OUTPUTS), 2))]),
                      inputs=[*WAVE_INPUTS, "gyro_noise", "accel_noise"], outputs=list(OUTPUTS), name="ride_control")


def loop_transfer(plant: Plant, m: ControllerMatrices) -> control.StateSpace:
    """L(s) = −C(s) P(s), the loop broken at the fin command (negative-feedback convention: the closed loop
    is stable when 1 + L has no zeros in the right half-plane)."""
    return -(m.statespace() * plant.sensors())


def sensitivities(plant: Plant, m: ControllerMatrices):
    """(S, T) at the actuator: S = 1/(1 + L), T = L/(1 + L)."""
    lt = loop_transfer(plant, m)
    return control.feedback(control.ss([], [], [], 1.0), lt), control.feedback(lt, 1)


#: |L(0)| below which the loop's steady state is its zero, not a phase crossover (a gain margin above 160 dB).
#: The gyro and the accelerometer read a rate and an acceleration, so P(0) = 0 and L(0) = 0; python-control
#: evaluates L(0) to its rounding error (1e-14 to 1e-12) and, where that comes out negative, reports ω = 0 as
#: a phase crossover whose "gain margin" of 220–280 dB moves by 20 dB from one CPU to another.
ZERO_LOOP = 1e-8


def margins(lt: control.StateSpace) -> dict:
    """Gain, phase and delay margins of the loop ``lt`` from ``control.stability_margins`` (every crossing):
    the smallest gain change either way (dB) over the phase crossovers (ω = 0 only where |L(0)| > ``ZERO_LOOP``), the
    smallest |phase margin| (wrapped to ±180°), the smallest delay that reaches −1 at some gain crossover
    (the lag Δφ = (∠L + 180°) mod 360° over ω), and the stability margin min |1 + L|."""
    gm, pm, sm, wpc, wgc, wms = (np.atleast_1d(np.asarray(v, dtype=float))
                                 for v in control.stability_margins(lt, returnall=True))
    crossing = np.isfinite(gm) & (gm > 0) & ~((wpc == 0) & (gm >= 1 / ZERO_LOOP))
    gm_db = np.abs(20 * np.log10(gm[crossing]))
    crossings = wgc[np.isfinite(wgc) & (wgc > 0)]
    phases = np.array([np.degrees(np.angle(complex(np.ravel(lt(1j * w))[0]))) for w in crossings])
    lag = np.mod(phases + 180.0, 360.0)
    pm_wrapped = np.abs(np.mod(pm + 180.0, 360.0) - 180.0) if pm.size else np.array([])
    return dict(gain_margin_db=float(gm_db.min()) if gm_db.size else np.inf,
                phase_margin_deg=float(pm_wrapped.min()) if pm_wrapped.size else np.inf,
                delay_margin_s=float(np.min(np.radians(lag) / crossings)) if crossings.size else np.inf,
                stability_margin=float(sm.min()) if sm.size else 1.0,
                crossover_rad_s=float(crossings.max()) if crossings.size else 0.0)


def _zoh(a, b, dt):
    """Zero-order-hold discretisation (Φ, Γ) of ẋ = a x + b u over ``dt``."""
    n, m = b.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n], big[:n, n:] = a * dt, b * dt
    e = scipy.linalg.expm(big)
    return e[:n, :n], e[:n, n:]


# --- frequency responses and statistics ----------------------------------------------------------------------
def responses(plant: Plant, m: ControllerMatrices | None, omega_e, f, eta_bow) -> np.ndarray:
    """Complex ``OUTPUTS`` per unit wave amplitude, (F, len(OUTPUTS)), for the state forcing ``f`` (F, 5)."""
    a, bw, _, c, dw = closed_loop_matrices(plant, m)
    rhs = (f @ bw.T)[..., None]
    x = np.linalg.solve(1j * np.asarray(omega_e)[:, None, None] * np.eye(len(a)) - a, rhs)[..., 0]
    y = x @ c.T + f @ dw.T
    y[:, OUTPUTS.index("bow_immersion")] += eta_bow
    return y


def noise_variance(plant: Plant, m: ControllerMatrices, rn: np.ndarray) -> np.ndarray:
    """Variance of each of ``OUTPUTS`` driven by the sensor noises of intensity ``rn`` (closed loop)."""
    a, _, bv, c, _ = closed_loop_matrices(plant, m)
    x = scipy.linalg.solve_continuous_lyapunov(a, -bv @ rn @ bv.T)
    return np.einsum("ij,jk,ik->i", c, x, c)


def gaussian_exceedance(sigma, level):
    """P(|x| > level) for a zero-mean Gaussian of standard deviation ``sigma``: 2 Φ(−level/σ)."""
    with np.errstate(divide="ignore"):
        return 2 * special.ndtr(-np.asarray(level) / np.asarray(sigma))


def statistics(plant: Plant, m: ControllerMatrices | None, sea: Sea, rn: np.ndarray | None = None, *,
               wave_forcing: str = "seals", hull_wavenumber: str = "projected", omega_i=None) -> dict:
    """Variances of ``OUTPUTS`` in ``sea`` (the wave over the incident frequency, and the sensor noise when a
    controller is closed): a dict of output name → variance, and ``m2_bow_immersion`` (its rate's variance)."""
    wi = design_frequencies(sea) if omega_i is None else np.asarray(omega_i, dtype=float)
    we, f, eta = wave_inputs(plant, wi, sea, wave_forcing, hull_wavenumber)
    y = responses(plant, m, we, f, eta)
    s = sea.values(wi)
    var = spectra.moment(wi, np.abs(y) ** 2 * s[:, None], axis=0)
    if m is not None and rn is not None:
        var = var + noise_variance(plant, m, rn)
    out = dict(zip(OUTPUTS, var))
    out["m2_bow_immersion"] = float(spectra.moment(wi, np.abs(y[:, -1]) ** 2 * s, we, n=2))
    return out


# --- the non-linear check ----------------------------------------------------------------------------------
def batch_sea(seas, seed: int, n_components: int, runs_per_sea: int, *, wave_forcing: str = "seals",
              hull_wavenumber: str = "projected", ramp_s: float = 0.0) -> seaway.IrregularSea:
    """One ``seaway.IrregularSea`` batch for ``runs_per_sea`` runs in each of ``seas``: each sea's
    random-phase realisation (``seaway.realise``, seed ``seed + i``), their components side by side and
    each run given the amplitudes of its own sea (zero for the others')."""
    parts = [seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.gamma, s.heading_deg, seed=int(seed) + i,
                            n_components=n_components, hull_wavenumber=hull_wavenumber, forcing=wave_forcing)
             for i, s in enumerate(seas)]
    heading = {s.heading_deg for s in seas}
    if len(heading) != 1:
        raise ValueError("the seas of one batch must share a heading")
    w = np.concatenate([q.omega_i for q in parts])
    runs = runs_per_sea * len(seas)
    amp, phase = np.zeros((len(w), runs)), np.zeros((len(w), runs))
    at = 0
    for i, q in enumerate(parts):
        sl = slice(at, at + len(q.omega_i))
        for j in range(runs_per_sea):
            amp[sl, i * runs_per_sea + j], phase[sl, i * runs_per_sea + j] = q.amplitude_ft, q.phase_rad
        at += len(q.omega_i)
    return seaway.IrregularSea(w, amp, phase, heading.pop(), hull_wavenumber, wave_forcing, ramp_s)


def closed_loop_runs(p: CraftParams, c: DigitalController, seas, *, actuator: Actuator = Actuator(),
                     sensors: Sensors = Sensors(), duration_s: float = 120.0, settle_s: float = 20.0,
                     seed: int = 1977, n_components: int = 120, wave_forcing: str = "seals",
                     hull_wavenumber: str = "projected", block_steps: int = 400, keep_s: float = 0.0) -> dict:
    """The non-linear model of ch. II (``forces.derivative``) and the linear model, each open loop (the
    passive fin) and closed by the digital controller ``c`` (:class:`DigitalController`), in each of
    ``seas`` (the same realisation for all four runs of a sea), integrated together by RK4 at the
    controller's sample period.

    The controller samples the gyro and the accelerometer (with white noise of the sensors' intensity,
    variance n²/(2 dt) per sample) at each step, updates its estimator (fed the command the fin was
    actually given) and holds δ_c over the step; the servo moves the fin toward the command
    clipped to ±``deflection_limit``, at no more than ``rate_limit``.  The linear runs see the same sea
    through ``forcing.state_forcing`` and the same controller without the limits.  A non-linear run counts
    (``ok``) until ``plenum.clearance``, the wave inside the cushion included, stops being positive or its
    state stops being finite.

    Returns per run (axis ``run``: sea-major, then model (non-linear, linear), then loop (open,
    closed)) the statistics over [settle_s, settle_s + duration_s] and, when ``keep_s`` > 0, the last
    ``keep_s`` seconds of the histories."""
    dt_s = c.dt_s
    op = trim(p)
    lm = linearize(op)
    plant = actuated_plant(p, actuator, lm)
    rn = sensors.intensities()
    nseas = len(seas)
    runs = 2 * nseas                                    # (open, closed) per sea, non-linear
    n_steps = int(round((settle_s + duration_s) / dt_s))
    sea = batch_sea(seas, seed, n_components, 2, wave_forcing=wave_forcing, hull_wavenumber=hull_wavenumber,
                    ramp_s=min(10.0, settle_s / 2))
    closed = np.tile([False, True], nseas)
    phi, gy, gu, gain = c.f, c.gy, c.gu, c.k
    lim, rate, tau = actuator.limit_rad, actuator.rate_rad_s, actuator.time_constant_s
    rng = np.random.default_rng(int(seed) + 7919)
    noise_sd = np.sqrt(np.diag(rn) / dt_s)
    fwd, _ = forces.arms(p)

    # the linear model's forcing, at the RK4 stage times (every half step), from the same components
    half = dt_s / 2
    coeff = forcing.state_forcing(lm, sea.kx(p), wave_forcing)                      # (C, 5)
    f_lin = seaway.component_series(sea, p, coeff, half * np.arange(2 * n_steps + 1))   # (T2, 5, runs)
    eta_bow_lin = seaway.component_series(sea, p, forcing.bow_elevation(p, sea.kx(p)), dt_s * np.arange(n_steps + 1))

    x = np.repeat(op.state[:, None], runs, axis=1)      # non-linear: (z, ż, θ, ω, M_b) absolute
    xl = np.zeros((6, runs))                            # linear: deviations (z, ż, θ, ω, M_b, δ)
    delta = np.zeros(runs)                              # non-linear fin deflection
    xh, xhl = np.zeros((phi.shape[0], runs)), np.zeros((phi.shape[0], runs))   # observers
    ok = np.ones(runs, dtype=bool)
    keys = ("alpha", "z2dot", "theta", "delta", "rate", "bow", "cmd")
    rec = {k: np.full((n_steps + 1, runs), np.nan) for k in keys}
    recl = {k: np.full((n_steps + 1, runs), np.nan) for k in keys}
    sat = np.zeros((n_steps + 1, runs), dtype=bool)
    rate_sat = np.zeros((n_steps + 1, runs), dtype=bool)
    a6 = plant.a

    def servo(cmd, d):
        return np.clip((np.clip(cmd, -lim, lim) - d) / tau, -rate, rate)

    k0 = 0
    while k0 < n_steps:
        steps = min(block_steps, n_steps - k0)
        tab = seaway.Tabulated(sea, p, k0 * dt_s, half, 2 * steps + 1)

        def rhs(t, xx, cmd):
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                d = np.where(ok, forces.derivative(p, xx[:5], sea=tab, t_s=t, fin_deflection_rad=xx[5]), 0.0)
            return np.vstack([d, servo(cmd, xx[5])[None, :]])

        def rhs_lin(t, xx, cmd):
            dx = a6 @ xx + plant.b @ cmd[None, :]
            dx[:5] += f_lin[int(round(t / half))]
            return dx

        for k in range(k0, k0 + steps):
            t = k * dt_s
            state = np.vstack([x, delta[None, :]])
            k1 = rhs(t, state, np.zeros(runs))              # the plant's derivative at the sample (z̈ for the sensor)
            noise = noise_sd[:, None] * rng.standard_normal((2, runs))
            y = np.vstack([x[3] - op.state[3], k1[1]]) + noise
            raw = np.where(closed, -(gain @ xh)[0], 0.0)
            cmd = np.clip(raw, -lim, lim)
            k1[5] = servo(cmd, delta)
            k2 = rhs(t + half, state + half * k1, cmd)
            k3 = rhs(t + half, state + half * k2, cmd)
            k4 = rhs(t + dt_s, state + dt_s * k3, cmd)
            new = state + dt_s / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            # the linear twin: same sea, same noise, no limits
            yl = np.vstack([xl[3], a6[1] @ xl + f_lin[2 * k, 1]]) + noise
            cmdl = np.where(closed, -(gain @ xhl)[0], 0.0)
            l1 = rhs_lin(t, xl, cmdl)
            l2 = rhs_lin(t + half, xl + half * l1, cmdl)
            l3 = rhs_lin(t + half, xl + half * l2, cmdl)
            l4 = rhs_lin(t + dt_s, xl + dt_s * l3, cmdl)
            # record the sample
            draft, theta = x[0] + p.zs_ft, x[2]
            bow, _ = forces.end_drafts(p, draft, theta)
            j = 2 * (k - k0)
            for key, v in (("alpha", k1[3]), ("z2dot", k1[1]), ("theta", x[2] - op.state[2]), ("delta", delta),
                           ("rate", k1[5]), ("bow", bow + tab.eta[-1, j]), ("cmd", raw)):
                rec[key][k] = np.where(ok, v, np.nan)
            sat[k] = closed & (np.abs(raw) >= lim)
            rate_sat[k] = closed & (np.abs((cmd - delta) / tau) >= rate)
            for key, v in (("alpha", l1[3]), ("z2dot", l1[1]), ("theta", xl[2]), ("delta", xl[5]),
                           ("rate", l1[5]), ("bow", xl[0] - fwd * xl[2] + eta_bow_lin[k]), ("cmd", cmdl)):
                recl[key][k] = v
            # advance: plant, servo, observers
            x, delta = new[:5], new[5]
            xl = xl + dt_s / 6 * (l1 + 2 * l2 + 2 * l3 + l4)
            xh = phi @ xh + gy @ y + gu @ cmd[None, :]
            xhl = phi @ xhl + gy @ yl + gu @ cmdl[None, :]
            room = plenum.clearance(p, x[0] + p.zs_ft, x[2], contact.hull_terms(p, tab, t + dt_s)[0])
            ok &= (room > 0) & np.all(np.isfinite(x), axis=0)
        k0 += steps
    window = slice(int(round(settle_s / dt_s)), n_steps)
    r0 = float(forces.end_drafts(p, op.draft_ft, op.theta_rad)[0])
    out = dict(ok=ok, closed=closed, trim_bow_immersion_ft=r0, dt_s=dt_s)
    for model, data in (("nonlinear", rec), ("linear", recl)):
        w = {k: v[window] for k, v in data.items()}
        out[model] = dict(
            rms_pitch_acceleration=np.sqrt(np.nanmean(w["alpha"] ** 2, axis=0)),
            rms_heave_acceleration=np.sqrt(np.nanmean((w["z2dot"] - np.nanmean(w["z2dot"], axis=0)) ** 2, axis=0)),
            rms_pitch=np.nanstd(w["theta"], axis=0),
            rms_deflection=np.sqrt(np.nanmean(w["delta"] ** 2, axis=0)),
            rms_deflection_rate=np.sqrt(np.nanmean(w["rate"] ** 2, axis=0)),
            gap_fraction=np.nanmean(w["bow"] < 0, axis=0) if model == "nonlinear"
            else np.mean(w["bow"] + r0 < 0, axis=0),
            # growth: the RMS pitch of the second half of the record over the first's
            growth=np.sqrt(np.nanmean(w["theta"][len(w["theta"]) // 2:] ** 2, axis=0)
                           / np.nanmean(w["theta"][: len(w["theta"]) // 2] ** 2, axis=0)),
        )
    out["nonlinear"]["saturation_fraction"] = sat[window].mean(axis=0)
    out["nonlinear"]["rate_saturation_fraction"] = rate_sat[window].mean(axis=0)
    if keep_s > 0:
        keep = slice(n_steps - int(round(keep_s / dt_s)), n_steps)
        out["history"] = dict(time_s=dt_s * np.arange(n_steps + 1)[keep], saturated=sat[keep] | rate_sat[keep],
                              **{k: v[keep] for k, v in rec.items()})
    return out
