"""The gapping non-linearity and its describing function (ch. V.E, VII.B proposed it; built here).

The element: the gap height under the bow seal, g = max(0, −r), as a function of the seal's relative
immersion r (its draft measured from the local water surface).  A gap costs the seal its force and
lets plenum air out, so g drives the craft through B_g = (0, ΔH/M, 0, ΔP/I_yy, −K_leak) per foot.

The operating point is not centred: at trim the seal is immersed by r_0 ≈ 0.49 ft, so gapping begins
only when the oscillation of r exceeds its bias, and the mean gap (a loss of air) moves the bias.  The
first harmonic with bias is (r = r_0 + a sin ψ, β = arcsin(r_0/a) clipped to [−π/2, π/2]):

    N_1(a, r_0) = (β − π/2 + sin β cos β)/π        (gain of the fundamental; −½ at r_0 = 0)
    ḡ(a, r_0)  = (a cos β − r_0 (π/2 − β))/π       (the mean gap)

python-control's ``describing_function`` computes the fundamental of a centred input only, so it is
used to check :func:`first_harmonic` on a centred case; the bias and the mean are ours.

More than one non-linearity matters.  The linear pitch mode is unstable above about 9 kts (see the
root-locus chapter): there no forced steady state exists at vanishing amplitude, and the motion is a
self-excited oscillation whose amplitude is set by terms that vanish in the linear model — the
quadratic viscous damping of (II-24 … II-29), DF 8b/(3π) for velocity amplitude b, and the gap.
:func:`quasi_linear` assembles the linear model with both describing functions at a given pitch
amplitude, the amplitudes of every element taken from the mode shape; :func:`limit_cycle` finds the
amplitude at which the pitch mode's real part vanishes (harmonic balance), and :func:`gap_loop`
gives the Nyquist picture of the loop broken at the gap.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from xr3model.frequency import forcing
from xr3model.model import forces
from xr3model.model.linear import LinearModel

#: z, ż, θ, ω, M_b rows of the minimal state
_Z, _ZD, _TH, _OM, _MB = range(5)


def first_harmonic(f, amplitude: float, bias: float = 0.0, n: int = 4096):
    """Mean and complex fundamental gain of y = f(bias + a sin ψ) over one period, by the rectangle
    rule on n phases (exact for trigonometric polynomials of degree < n; O(n⁻²) at a kink): returns
    (ȳ, N_1) with the fundamental ≈ Im(N_1 a e^{jψ}), i.e. N_1 = (b_1 + j a_1)/a."""
    if not amplitude > 0:
        raise ValueError(f"amplitude={amplitude!r} must be > 0")
    psi = 2 * np.pi * np.arange(n) / n
    y = np.asarray(f(bias + amplitude * np.sin(psi)), dtype=float)
    return float(y.mean()), complex(2 * np.mean(y * np.sin(psi)), 2 * np.mean(y * np.cos(psi))) / amplitude


def gap_describing_function(amplitude, bias):
    """(N_1, ḡ) of g = max(0, −r) for r = bias + a sin ψ, in closed form (module docstring): floats for
    float or int inputs (the bias iteration calls it some 10⁵ times in a chapter, where NumPy's per-call
    cost was 60 % of the prediction time), arrays otherwise (0-d for 0-d arrays)."""
    if isinstance(amplitude, (float, int)) and isinstance(bias, (float, int)):
        a, r0 = float(amplitude), float(bias)
        if not (0.0 <= a < math.inf and -math.inf < r0 < math.inf):       # NaN fails every comparison
            _refuse(a, r0)
        s = min(max(r0 / a, -1.0), 1.0) if a > 0 else (-1.0 if r0 < 0 else 1.0)
        return _gap_lines(a, r0, s, math.asin, math.sqrt)
    a = np.asarray(amplitude, dtype=float)
    r0 = np.asarray(bias, dtype=float)
    if not (np.all(np.isfinite(a) & (a >= 0)) and np.all(np.isfinite(r0))):
        _refuse(a, r0)
    # sin β; at a = 0 the bias alone decides: never a gap (r_0 ≥ 0) or always one (r_0 < 0)
    s = np.where(a > 0, np.minimum(np.maximum(r0 / np.where(a > 0, a, 1.0), -1.0), 1.0), np.where(r0 < 0, -1.0, 1.0))
    return _gap_lines(a, r0, s, np.arcsin, np.sqrt)


def _refuse(amplitude, bias):
    """The error for a gap input (floats or arrays) that is not a finite swing ≥ 0 about a finite mean, naming
    its first such value (a silent N_1 otherwise: NaN > 0 is False, which reads as no swing)."""
    a, r0 = np.ravel(amplitude), np.ravel(bias)
    bad = a[~(np.isfinite(a) & (a >= 0))]
    if bad.size:
        raise ValueError(f"amplitude={float(bad[0])!r}: the swing of the gap input must be finite and >= 0 (ft)")
    raise ValueError(f"bias={float(r0[~np.isfinite(r0)][0])!r}: the mean of the gap input must be finite (ft)")


def _gap_lines(a, r0, s, arcsin, sqrt):
    """N_1 and ḡ from s = sin β (with the ``arcsin`` and ``sqrt`` of floats or of arrays)."""
    beta, c = arcsin(s), sqrt(1.0 - s * s)
    # at s = ±1 these are exactly 0 (the bias exceeds the swing: never a gap) and −1, −r_0 (always a gap)
    n1 = (beta - np.pi / 2 + s * c) / np.pi
    mean = (a * c - r0 * (np.pi / 2 - beta)) / np.pi
    return n1, mean


def quadratic_damping_df(velocity_amplitude):
    """Fundamental gain of v|v| for v = b sin ψ: 8b/(3π)."""
    b = velocity_amplitude if isinstance(velocity_amplitude, float) else np.asarray(velocity_amplitude)
    return 8 * b / (3 * np.pi)


@dataclass(frozen=True)
class Elements:
    """The non-linear elements about one operating point, as linear maps of the minimal state."""

    r0_ft: float                 # seal immersion at trim
    c_r: np.ndarray              # δr = c_r · δx
    b_g: np.ndarray              # ẋ gains per foot of gap
    c_v: np.ndarray              # (2, 5): V̄1, V̄2 = c_v · δx (II-26, II-27)
    d_force: np.ndarray          # (2, 5): ẋ per unit of the damping DF × V̄ at each end
    static_gain: float           # G(0) = −c_r A⁻¹ b_g: the static change of immersion per foot of mean gap

    def equivalent(self, a: np.ndarray, n1: float, velocity_amplitudes) -> np.ndarray:
        """A_eq = A + N_1 b_g c_r + Σ_j N_v(b_j) d_j c_v,j: the state matrix ``a`` with the gap's describing
        function ``n1`` and the damping's at the velocity amplitudes b_1, b_2 of (II-26, II-27)."""
        a_eq = a + n1 * self._outer[0]
        for j in range(2):
            a_eq = a_eq + quadratic_damping_df(velocity_amplitudes[j]) * self._outer[1 + j]
        return a_eq

    @functools.cached_property
    def _outer(self):
        """b_g c_r and d_j c_v,j, formed once (the harmonic balance forms A_eq at every iteration)."""
        return (np.outer(self.b_g, self.c_r), np.outer(self.d_force[0], self.c_v[0]),
                np.outer(self.d_force[1], self.c_v[1]))


def elements(lm: LinearModel) -> Elements:
    """Gap and damping elements at the operating point of ``lm``."""
    op = lm.op
    p = op.params
    fwd, aft = forces.arms(p)
    bow, _ = forces.end_drafts(p, op.draft_ft, op.theta_rad)
    seal = forces.seal_sensitivity(p, op.draft_ft, op.theta_rad, op.pbbar_lbf_ft2)
    dh, dp = seal.bow_force_per_ft, seal.bow_moment_per_ft          # the seal load a gap removes, per ft
    leak = p.rhoa_slug_ft3 * p.cn * p.width_ft * np.sqrt(2 * op.pbbar_lbf_ft2 / p.rhoa_slug_ft3)
    b_g = np.array([0.0, dh / p.mass_slug, 0.0, dp / p.iyy_slug_ft2, -leak])
    sec2 = 1 / np.cos(op.theta_rad) ** 2
    c_r = np.array([1.0, 0.0, -fwd * sec2, 0.0, 0.0])
    l1, l2 = np.maximum(forces.mean_drafts(p, op.draft_ft, op.theta_rad), 0.0)
    w1, w2 = forces.sidewall_widths(p, op.draft_ft, op.theta_rad)
    c1 = 2 * p.cf * p.rho_slug_ft3 * l1 * fwd * w1                 # H_damp1 = −c1 V̄1|V̄1| (II-28)
    c2 = 2 * p.cf * p.rho_slug_ft3 * l2 * aft * w2
    c_v = np.array([[0.0, 1.0, 0.0, -fwd / 2, 0.0], [0.0, 1.0, 0.0, aft / 2, 0.0]])
    d_force = np.zeros((2, 5))
    d_force[0, _ZD], d_force[0, _OM] = -c1 / p.mass_slug, (2 / 3) * fwd * c1 / p.iyy_slug_ft2     # (II-38)
    d_force[1, _ZD], d_force[1, _OM] = -c2 / p.mass_slug, -(2 / 3) * aft * c2 / p.iyy_slug_ft2    # (II-39)
    return Elements(r0_ft=float(bow), c_r=c_r, b_g=b_g, c_v=c_v, d_force=d_force,
                    static_gain=float(-c_r @ np.linalg.solve(lm.a, b_g)))


@dataclass(frozen=True)
class QuasiLinear:
    """The linear model with the describing functions at one pitch amplitude."""

    theta_amplitude_rad: float
    a_eq: np.ndarray
    eigenvalue: complex          # the pitch mode of a_eq
    mode: np.ndarray             # its eigenvector, scaled to the pitch amplitude
    gap_input_amplitude_ft: float
    bias_ft: float               # r_0 including the mean-gap shift
    n1: float
    mean_gap_ft: float
    velocity_amplitudes_ft_s: np.ndarray


def _self_consistent_bias(el: Elements, a: float, start: float | None = None) -> tuple[float, float, float]:
    """r_0 = r_trim + G(0) ḡ(a, r_0) (G(0): ``el.static_gain``); returns (r_0, N_1, ḡ).

    F(r_0) = r_0 − r_trim − G(0) ḡ has F' = 1 + G(0)(π/2 − β)/π (dḡ/dr_0 = −(π/2 − β)/π, sin β = r_0/a), and ḡ is
    convex in r_0; for G(0) ≥ 0 (13–18 ft/ft on the XR-3) F is increasing and concave, so Newton's method
    from any ``start`` (the last iterate of the caller's harmonic balance) reaches its one root, from below
    after the first step.  Else, or if it has not within 100 steps, the root is bracketed (brentq)."""
    g0, r_trim = el.static_gain, el.r0_ft
    if g0 >= 0:
        r0 = r_trim if start is None else start
        for _ in range(100):
            s = min(max(r0 / a, -1.0), 1.0)
            _, mean = gap_describing_function(a, r0)
            step = (r0 - r_trim - g0 * mean) / (1.0 + g0 * (math.pi / 2 - math.asin(s)) / math.pi)
            r0 -= step
            if abs(step) <= 1e-14 * (abs(r0) + a):
                n1, mean = gap_describing_function(a, r0)
                return r0, n1, mean
    fun = lambda r0: r0 - r_trim - g0 * float(gap_describing_function(a, r0)[1])
    span = (abs(r_trim) + a) * (2 + abs(g0))
    r0 = brentq(fun, r_trim - span, r_trim + span)
    n1, mean = gap_describing_function(a, r0)
    return r0, float(n1), float(mean)


def quasi_linear(lm: LinearModel, theta_amplitude_rad: float, iterations: int = 60, tol: float = 1e-10) -> QuasiLinear:
    """Equivalent linear model at a pitch oscillation of amplitude ``theta_amplitude_rad``: the gap and
    damping describing functions with their input amplitudes from the pitch mode shape, iterated until
    the mode shape and its eigenvalue agree (harmonic balance)."""
    el = elements(lm)
    target = {m.name: m for m in lm.modes()}["pitch"].eigenvalue
    ev, vec = np.linalg.eig(lm.a)
    lam = ev[np.argmin(np.abs(ev - target))]
    v = vec[:, np.argmin(np.abs(ev - target))]
    r0 = el.r0_ft
    for _ in range(iterations):
        v = v * theta_amplitude_rad / abs(v[_TH])
        a = float(abs(el.c_r @ v))
        b = np.abs(el.c_v @ v)
        r0, n1, mean = _self_consistent_bias(el, a, r0) if a > 0 else (el.r0_ft, 0.0, 0.0)
        a_eq = el.equivalent(lm.a, n1, b)
        ev, vec = np.linalg.eig(a_eq)
        i = int(np.argmin(np.abs(ev - lam)))
        done = abs(ev[i] - lam) < tol * max(1.0, abs(lam))
        lam, v = ev[i], vec[:, i]
        if done:
            break
    else:
        raise RuntimeError(f"harmonic balance did not converge at theta amplitude {theta_amplitude_rad:.3g} rad "
                           f"(last eigenvalue step {abs(ev[i] - lam):.2e})")
    v = v * theta_amplitude_rad / abs(v[_TH])
    return QuasiLinear(theta_amplitude_rad, a_eq, complex(lam), v, a, r0, n1, mean, b)


@dataclass(frozen=True)
class LimitCycle:
    theta_amplitude_rad: float
    omega_rad_s: float
    stable: bool                 # d Re λ / d amplitude < 0: neighbouring amplitudes return to it
    state: QuasiLinear


def limit_cycles(lm: LinearModel, amplitudes_rad=None) -> list[LimitCycle]:
    """Every pitch amplitude at which the quasi-linear pitch eigenvalue crosses the imaginary axis."""
    grid = np.geomspace(1e-4, 0.3, 60) if amplitudes_rad is None else np.asarray(amplitudes_rad)
    growth = np.array([quasi_linear(lm, a).eigenvalue.real for a in grid])
    out = []
    for i in np.nonzero(np.sign(growth[:-1]) * np.sign(growth[1:]) < 0)[0]:
        amp = brentq(lambda a: quasi_linear(lm, a).eigenvalue.real, grid[i], grid[i + 1], xtol=1e-10)
        q = quasi_linear(lm, amp)
        out.append(LimitCycle(amp, abs(q.eigenvalue.imag), bool(growth[i + 1] < growth[i]), q))
    return out


def gap_loop(lm: LinearModel, omega, damping_at: QuasiLinear | None = None):
    """The loop broken at the gap: G(jω) = c_r (jωI − A_d)⁻¹ b_g, from gap height to the seal's
    immersion, with A_d the linear model plus (optionally) the damping describing functions of
    ``damping_at``.  A limit cycle needs 1 − N_1 G(jω) = 0, i.e. G(jω) = 1/N_1 on the negative real
    axis (N_1 ∈ [−1, 0]): the Nyquist plot of G against the locus 1/N_1(a)."""
    el = elements(lm)
    a_d = lm.a if damping_at is None else el.equivalent(lm.a, 0.0, damping_at.velocity_amplitudes_ft_s)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    m = 1j * omega[:, None, None] * np.eye(5) - a_d
    return np.linalg.solve(m, np.broadcast_to(el.b_g, (len(omega), 5))[..., None])[..., 0] @ el.c_r


@dataclass(frozen=True)
class ForcedSolution:
    """A harmonic-balance solution of the forced oscillation in a regular sea."""

    state: np.ndarray            # complex (z, ż, θ, ω, M_b) amplitudes, Im(X̂ e^{jω_e t})
    theta_amplitude_rad: float
    gap_input_amplitude_ft: float
    bias_ft: float
    n1: float
    stable: bool                 # the quasi-linear model at this solution has no unstable mode
    converged: bool


def forced(lm: LinearModel, forcing: np.ndarray, eta_bow: complex, omega_e: float, *, start: np.ndarray | None = None,
           iterations: int = 400, relax: float = 0.3, tol: float = 1e-9) -> ForcedSolution:
    """Harmonic balance of the forced oscillation: X̂ = (jω_e I − A_eq(X̂))⁻¹ (f̂ + N_1 b_g η̂_bow), with
    the gap's input r̂ = c_r X̂ + η̂_bow (the seal immersion from the local surface), the damping
    inputs c_v X̂, and the bias made self-consistent; solved by relaxed fixed-point iteration from
    ``start`` (default: the linear response).  ``forcing`` is the complex ẋ amplitude of the wave
    (buoyancy and seal contact), ``eta_bow`` the complex wave amplitude at the bow seal."""
    el = elements(lm)
    x = np.linalg.solve(1j * omega_e * np.eye(5) - lm.a, forcing) if start is None else np.asarray(start, dtype=complex)
    converged, r0, jw = False, el.r0_ft, 1j * omega_e * np.eye(5)
    for _ in range(iterations):
        a = float(abs(el.c_r @ x + eta_bow))
        b = np.abs(el.c_v @ x)
        r0, n1, _ = _self_consistent_bias(el, a, r0) if a > 0 else (el.r0_ft, 0.0, 0.0)
        a_eq = el.equivalent(lm.a, n1, b)
        new = np.linalg.solve(jw - a_eq, forcing + n1 * el.b_g * eta_bow)
        step = np.max(np.abs(new - x)) / max(np.max(np.abs(new)), 1e-300)
        x = (1 - relax) * x + relax * new
        if step < tol:
            converged = True
            break
    stable = bool(np.all(np.linalg.eigvals(a_eq).real < 0))
    return ForcedSolution(x, float(abs(x[_TH])), a, r0, n1, stable, converged)


def wave_forcing(lm: LinearModel, sea):
    """(ẋ forcing amplitude, η̂ at the bow) of a regular wave for :func:`forced`, as the non-linear model in
    that sea has them (``forcing.sea_forcing``)."""
    p = lm.op.params
    return forcing.sea_forcing(lm, sea), sea.amplitude_ft * forcing.bow_elevation(p, sea.kx(p))
