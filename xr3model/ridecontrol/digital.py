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
from xr3model.ridecontrol.performance import resolvent_product
from xr3model.ridecontrol.plant import MEASUREMENTS, Plant


def zoh(a, b, dt):
    """Zero-order-hold discretisation (Φ, Γ) of ẋ = a x + b u over ``dt``."""
    n, m = b.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n], big[:n, n:] = a * dt, b * dt
    e = scipy.linalg.expm(big)
    return e[:n, :n], e[:n, n:]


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
    ad, bd = zoh(m.aa, m.ba, dt_s)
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
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    p_d = control.ss(ad, bd, plant.c_y, np.zeros((2, 1)), c.dt_s)
    return -(c.statespace() * p_d)


def digital_loop_frequency_response(plant: Plant, c: DigitalController, omega, held=None) -> np.ndarray:
    """L(e^{jωT}) of :func:`digital_loop`, evaluated directly (F,)."""
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    z = np.exp(1j * np.asarray(omega, dtype=float) * c.dt_s)
    pz = resolvent_product(ad, bd, plant.c_y, z)
    cz = resolvent_product(c.f - c.gu @ c.k, c.gy, -c.k, z)
    return -(cz @ pz)[:, 0, 0]


def sampled_pole_radius(plant: Plant, c: DigitalController, held=None) -> float:
    """Largest |z| of the sampled-data loop as :func:`closed_loop_runs` runs it."""
    ad, bd = held or zoh(plant.a, plant.b, c.dt_s)
    top = np.hstack([ad, -bd @ c.k])
    bottom = np.hstack([c.gy @ plant.c_y, c.f - c.gu @ c.k])
    return float(np.abs(np.linalg.eigvals(np.vstack([top, bottom]))).max())
