"""How a ride controller performs on the plant, in the frequency domain: the closed loop, the loop transfer
at the fin command and its margins and sensitivities, the responses per unit wave and the statistics in a sea.

The loop is broken at the fin command, negative-feedback convention: L(s) = −C(s) P(s), S = 1/(1 + L),
T = L/(1 + L).  Frequency-domain statistics over the incident frequency use ``forcing.state_forcing`` for the
wave and ``spectra`` for the sea; the sensor noise adds its closed-loop variance (a Lyapunov equation).
A controller ``m`` is a :class:`ControllerMatrices` (the LQG's of ``design.design``, or interpolated by
``schedule``); ``None`` is the open loop (the passive fin, δ_c = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
import scipy.optimize
from scipy import special

from xr3model.ridecontrol.plant import (OUTPUTS, WAVE_INPUTS, Plant, Sea, design_frequencies, measurement_names,
                                        wave_inputs)
from xr3model.sea import spectra


@dataclass(frozen=True)
class ControllerMatrices:
    """An LQG controller in observer form, on the design model's states:
    x̂' = aa x̂ + ba δ + l (y − cy x̂), δ_c = −k x̂."""

    aa: np.ndarray
    ba: np.ndarray
    cy: np.ndarray
    k: np.ndarray
    l: np.ndarray

    @property
    def measurements(self) -> tuple:
        """The measurements the controller reads: the gyro and the accelerometer, and the probe if a third."""
        return measurement_names(len(self.cy))

    def statespace(self) -> control.StateSpace:
        """y = (ω_gyro, z̈_accel[, probe]) in, δ_c out: A_c = aa − ba k − l cy, B_c = l, C_c = −k."""
        return control.ss(self.aa - self.ba @ self.k - self.l @ self.cy, self.l, -self.k, np.zeros((1, len(self.cy))),
                          inputs=list(self.measurements), outputs=["delta_cmd"], name="lqg")


# --- closed loop, loop transfer and margins ----------------------------------------------------------------
def closed_loop_matrices(plant: Plant, m: ControllerMatrices | None):
    """(A, B_wave, B_noise, C, D_wave) of the loop (``OUTPUTS``); ``m`` None: the open loop (δ_c = 0)."""
    if m is None:
        return plant.a, plant.e, np.zeros((6, len(plant.c_y))), plant.c_out, plant.g_out
    ac, bc, cc = m.aa - m.ba @ m.k - m.l @ m.cy, m.l, -m.k
    a = np.block([[plant.a, plant.b @ cc], [bc @ plant.c_y, ac]])
    bw = np.vstack([plant.e, bc @ plant.f_y])
    bv = np.vstack([np.zeros((6, bc.shape[1])), bc])
    c = np.hstack([plant.c_out, plant.d_out @ cc])
    return a, bw, bv, c, plant.g_out


def closed_loop(plant: Plant, m: ControllerMatrices) -> control.StateSpace:
    """The closed loop: inputs the wave inputs and the sensor noises, outputs ``OUTPUTS``."""
    a, bw, bv, c, dw = closed_loop_matrices(plant, m)
    return control.ss(a, np.hstack([bw, bv]), c, np.hstack([dw, np.zeros((len(OUTPUTS), bv.shape[1]))]),
                      inputs=[*WAVE_INPUTS, *(f"{y}_noise" for y in plant.measurements)], outputs=list(OUTPUTS),
                      name="ride_control")


def loop_transfer(plant: Plant, m: ControllerMatrices) -> control.StateSpace:
    """L(s) = −C(s) P(s), the loop broken at the fin command (negative-feedback convention: the closed loop
    is stable when 1 + L has no zeros in the right half-plane)."""
    return -(m.statespace() * plant.sensors())


def sensitivities(plant: Plant, m: ControllerMatrices):
    """(S, T) at the actuator: S = 1/(1 + L), T = L/(1 + L)."""
    lt = loop_transfer(plant, m)
    return control.feedback(control.ss([], [], [], 1.0), lt), control.feedback(lt, 1)


#: Frequencies of the margin search, rad/s (a log grid; every crossing found on it is refined by root finding).
MARGIN_GRID = (1e-2, 1e4, 4000)


def margins_of(evaluate, omega_max: float = MARGIN_GRID[1]) -> dict:
    """Gain, phase and delay margins and min |1 + L| of a loop whose frequency response is ``evaluate(ω)``
    (L(jω), or L(e^{jωT}) with ``omega_max`` the Nyquist frequency), found on a log grid and refined by
    ``scipy.optimize.brentq`` at every crossing: the gain margin is the smallest |20 log10 |L|| over the phase
    crossovers (∠L = ±180°, Im L = 0 with Re L < 0), the phase margin the smallest |∠L + 180°| (wrapped to
    ±180°) over the gain crossovers (|L| = 1), the delay margin the smallest lag (∠L + 180°) mod 360° over ω
    there, and the stability margin min |1 + L| (refined by ``minimize_scalar``).

    Found from the frequency response, not from ``control.stability_margins``, which forms the loop's
    transfer-function polynomials: at the design model's order (40 states and more) they overflow, and on the
    discrete loops they gave spurious crossovers."""
    lo, hi, n = MARGIN_GRID
    w = np.geomspace(lo, min(hi, omega_max * (1 - 1e-9)), n)
    l = evaluate(w)
    one = lambda x: float(np.abs(evaluate(np.array([x]))[0])) - 1.0
    imag = lambda x: float(evaluate(np.array([x]))[0].imag)
    gm, pm, delay, wgc = [], [], [], []
    mag = np.abs(l) - 1.0
    for i in np.flatnonzero(np.sign(mag[:-1]) * np.sign(mag[1:]) < 0):
        wc = scipy.optimize.brentq(one, w[i], w[i + 1], xtol=1e-12, rtol=1e-12)
        lag = np.mod(np.degrees(np.angle(evaluate(np.array([wc]))[0])) + 180.0, 360.0)   # ∠L + 180° in [0, 360)
        pm.append(min(lag, 360.0 - lag))
        delay.append(np.radians(lag) / wc)
        wgc.append(wc)
    im = l.imag
    for i in np.flatnonzero((np.sign(im[:-1]) * np.sign(im[1:]) < 0) & (l.real[:-1] < 0) & (l.real[1:] < 0)):
        wp = scipy.optimize.brentq(imag, w[i], w[i + 1], xtol=1e-12, rtol=1e-12)
        gm.append(abs(20 * np.log10(abs(evaluate(np.array([wp]))[0]))))
    ret = np.abs(1 + l)
    j = int(np.argmin(ret))
    best = scipy.optimize.minimize_scalar(lambda x: float(np.abs(1 + evaluate(np.array([x]))[0])),
                                          bounds=(w[max(j - 1, 0)], w[min(j + 1, n - 1)]), method="bounded")
    return dict(gain_margin_db=min(gm) if gm else np.inf, phase_margin_deg=min(pm) if pm else np.inf,
                delay_margin_s=min(delay) if delay else np.inf, stability_margin=float(min(best.fun, ret[j])),
                crossover_rad_s=max(wgc) if wgc else 0.0)


def margins(plant: Plant, m: ControllerMatrices) -> dict:
    """:func:`margins_of` the continuous loop at the fin command (:func:`loop_response`), and its balanced
    disk margin (``control.disk_margins``, skew 0: the gain and phase change, together, that the loop bears)."""
    out = margins_of(loop_response(plant, m))
    _, dgm, dpm = control.disk_margins(loop_transfer(plant, m), np.geomspace(*MARGIN_GRID[:2], 600), skew=0.0)
    return dict(out, disk_gain_margin_db=float(20 * np.log10(dgm)), disk_phase_margin_deg=float(dpm))


#: Largest condition number of an eigenvector basis :func:`resolvent` uses (beyond it, batched solves).
MODAL_CONDITION = 1e6


def resolvent(a, b, c):
    """s ↦ c (s I − a)⁻¹ b at each complex s, (F,) + c.shape[:1] + b.shape[1:]: by the eigenvectors of ``a``, computed
    once, Σ (c v_i)(w_iᵀ b)/(s − λ_i) — the margin searches evaluate a loop a thousand times, one frequency at a
    time — or by batched solves where the eigenvector basis is ill-conditioned (above ``MODAL_CONDITION``)."""
    lam, v = np.linalg.eig(a)
    if np.linalg.cond(v) < MODAL_CONDITION:
        cv, wb = c @ v, np.linalg.solve(v, b)

        def modal(s):
            return (cv[None] * (1.0 / (np.asarray(s)[:, None] - lam[None]))[:, None, :]) @ wb
        return modal

    def solved(s):
        x = np.linalg.solve(np.asarray(s)[:, None, None] * np.eye(len(a)) - a, np.broadcast_to(b, (len(s),) + b.shape))
        return c @ x
    return solved


def loop_response(plant: Plant, m: ControllerMatrices):
    """ω ↦ L(jω) = −C(jω) P(jω) of :func:`loop_transfer`, evaluated directly (F,)."""
    p_of, c_of = resolvent(plant.a, plant.b, plant.c_y), resolvent(m.aa - m.ba @ m.k - m.l @ m.cy, m.l, -m.k)

    def at(omega):
        s = 1j * np.asarray(omega, dtype=float)
        return -(c_of(s) @ p_of(s))[:, 0, 0]
    return at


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
    q = bv @ rn @ bv.T
    x = control.lyap(a, (q + q.T) / 2)                                           # A X + X Aᵀ + Q = 0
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
