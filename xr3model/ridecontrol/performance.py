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
import scipy.linalg
from scipy import special

from xr3model.ridecontrol.plant import MEASUREMENTS, OUTPUTS, WAVE_INPUTS, Plant, Sea, design_frequencies, wave_inputs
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

    def statespace(self) -> control.StateSpace:
        """y = (ω_gyro, z̈_accel) in, δ_c out: A_c = aa − ba k − l cy, B_c = l, C_c = −k."""
        return control.ss(self.aa - self.ba @ self.k - self.l @ self.cy, self.l, -self.k, np.zeros((1, 2)),
                          inputs=list(MEASUREMENTS), outputs=["delta_cmd"], name="lqg")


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


def resolvent_product(a, b, c, s):
    """c (s I − a)⁻¹ b at each complex s, (F,) + c.shape[:1] + b.shape[1:], by batched solves."""
    x = np.linalg.solve(np.asarray(s)[:, None, None] * np.eye(len(a)) - a, np.broadcast_to(b, (len(s),) + b.shape))
    return c @ x


def loop_frequency_response(plant: Plant, m: ControllerMatrices, omega) -> np.ndarray:
    """L(jω) = −C(jω) P(jω) of :func:`loop_transfer`, evaluated directly (F,)."""
    s = 1j * np.asarray(omega, dtype=float)
    pj = resolvent_product(plant.a, plant.b, plant.c_y, s)                      # (F, 2, 1)
    ac = m.aa - m.ba @ m.k - m.l @ m.cy
    cj = resolvent_product(ac, m.l, -m.k, s)                                     # (F, 1, 2)
    return -(cj @ pj)[:, 0, 0]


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
