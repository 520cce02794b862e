"""The digital ride controller: the discrete LQG of the same problem at a sample period (what the
microprocessor of ch. VII.B would run), the sampled-data loop with the plant held over the period, and its
frequency response and pole radius.

The discretisation holds the design model over the period (zero-order hold), integrates the continuous
cost with the command held and the process noise over the period (both by Van Loan's method, 1978) and
samples the measurement noise as R/dt; the estimator is the predictor x̂[k+1] = A x̂ + B δ + L (y − C x̂),
fed the command as applied.  ``runs.closed_loop_runs`` closes it around the non-linear model.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import scipy.linalg

from xr3model.ridecontrol.design import Design
from xr3model.ridecontrol.performance import margins_of, resolvent
from xr3model.ridecontrol.plant import Plant, measurement_names
from xr3model.ridecontrol.wave_model import WaveModel


def zoh(a, b, dt):
    """Zero-order-hold discretisation (Φ, Γ) of ẋ = a x + b u over ``dt`` (``control.sample_system``)."""
    held = control.sample_system(control.ss(a, b, np.eye(len(a)), 0), dt, method="zoh")
    return held.A, held.B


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
        ny = self.gy.shape[1]
        return control.ss(self.f - self.gu @ self.k, self.gy, -self.k, np.zeros((1, ny)), self.dt_s,
                          inputs=list(measurement_names(ny)), outputs=["delta_cmd"],
                          name="lqg_digital")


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
    R/dt; ``control.dlqr`` and ``control.dlqe`` (the predictor x̂[k+1] = A x̂ + B δ + L (y − C x̂)), with
    scipy's Riccati solver: slycot's SG02AD raises on the quieter sensors' filter at 10 kts (its scaling warning),
    where scipy's solution gives a stable filter (largest |z| 0.99987, the wave model's slowest pole).
    Returns the matrices (ad, bd, cy, kd, ld) of the estimator and regulator."""
    m = d.matrices
    n = m.aa.shape[0]
    ad, bd = zoh(m.aa, m.ba, dt_s)
    abar = np.zeros((n + 1, n + 1))
    abar[:n, :n], abar[:n, n:] = m.aa, m.ba
    wd = _van_loan(abar, np.block([[d.q, d.n], [d.n.T, d.r]]), dt_s)
    wd = (wd + wd.T) / 2
    kd, _, _ = control.dlqr(ad, bd, wd[:n, :n], wd[n:, n:], wd[:n, n:], method="scipy")
    qd = _van_loan(m.aa.T, d.g @ d.qn @ d.g.T, dt_s)
    qd = (qd + qd.T) / 2
    ld, _, _ = control.dlqe(ad, np.eye(n), m.cy, qd, d.rn / dt_s, method="scipy")
    return ad, bd, m.cy, np.asarray(kd), np.asarray(ld)


def digital_from(ad, bd, cy, kd, ld, dt_s) -> DigitalController:
    return DigitalController(ad - ld @ cy, ld, bd, kd, dt_s)


def digital_loop(plant: Plant, c: DigitalController, held=None) -> control.StateSpace:
    """L(z) = −C(z) P(z) at the fin command, the plant held over the sample period (``held``: its
    (Φ, Γ) if already computed)."""
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    p_d = control.ss(ad, bd, plant.c_y, np.zeros((len(plant.c_y), 1)), c.dt_s)
    return -(c.statespace() * p_d)


def digital_loop_response(plant: Plant, c: DigitalController, held=None):
    """ω ↦ L(e^{jωT}) of :func:`digital_loop`, evaluated directly (F,)."""
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    p_of, c_of = resolvent(ad, bd, plant.c_y), resolvent(c.f - c.gu @ c.k, c.gy, -c.k)

    def at(omega):
        z = np.exp(1j * np.asarray(omega, dtype=float) * c.dt_s)
        return -(c_of(z) @ p_of(z))[:, 0, 0]
    return at


def sampled_pole_radius(plant: Plant, c: DigitalController, held=None) -> float:
    """Largest |z| of the sampled-data loop as :func:`closed_loop_runs` runs it."""
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    top = np.hstack([ad, -bd @ c.k])
    bottom = np.hstack([c.gy @ plant.c_y, c.f - c.gu @ c.k])
    return float(np.abs(np.linalg.eigvals(np.vstack([top, bottom]))).max())


def digital_margins(plant: Plant, c: DigitalController, held=None) -> dict:
    """``performance.margins_of`` the sampled-data loop :func:`digital_loop` up to the Nyquist frequency."""
    return margins_of(digital_loop_response(plant, c, held), omega_max=np.pi / c.dt_s)


def sampled_variances(plant: Plant, wave: WaveModel, c: DigitalController | None, rn: np.ndarray) -> np.ndarray:
    """Variances of ``OUTPUTS`` at the sample instants of the sampled-data loop (``c`` None: the passive fin), with
    the coherent wave model as the sea: the plant and the wave model held over the period (ZOH on δ_c, the wave's
    white noise integrated over it by Van Loan's method), the sensors sampled with noise R/dt, the controller as
    :class:`DigitalController` runs it; the stationary covariance from ``control.dlyap``.  The sea is the wave
    model's fit (its residual is the error of this route), so it is a second route to the digital loop beside the
    time-domain runs of ``runs.closed_loop_runs``, without their records' sampling error."""
    dt = c.dt_s if c is not None else None
    nw = wave.order
    f_c = np.block([[plant.a, plant.e @ wave.c], [np.zeros((nw, 6)), wave.a]])
    g_c = np.concatenate([np.zeros(6), wave.b])[:, None]
    y_c = np.hstack([plant.c_y, plant.f_y @ wave.c])
    out_c = np.hstack([plant.c_out, plant.g_out @ wave.c])
    if c is None:
        x = scipy.linalg.solve_continuous_lyapunov(f_c, -g_c @ g_c.T)
        return np.einsum("ij,jk,ik->i", out_c, x, out_c)
    phi, gam = zoh(f_c, np.vstack([plant.b, np.zeros((nw, 1))]), dt)
    qd = _van_loan(f_c.T, g_c @ g_c.T, dt)
    qd = (qd + qd.T) / 2
    n = len(f_c)
    a_cl = np.block([[phi, -gam @ c.k], [c.gy @ y_c, c.f - c.gu @ c.k]])
    noise_in = np.vstack([np.zeros((n, rn.shape[0])), c.gy])
    q_cl = scipy.linalg.block_diag(qd, np.zeros_like(c.f)) + noise_in @ (rn / dt) @ noise_in.T
    x = control.dlyap(a_cl, q_cl)
    c_cl = np.hstack([out_c, plant.d_out @ -c.k])
    return np.einsum("ij,jk,ik->i", c_cl, x, c_cl)
