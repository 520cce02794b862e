"""The linear and non-linear models run in an irregular sea (``sea/seaway.py``).

Both models of an :class:`~xr3model.sea.seaway.IrregularSea` are integrated at a fixed step by the classical
fourth-order Runge–Kutta scheme (``fixed_step.rk4``), all runs
of a batch at once (the state (5, N)), with the sea tabulated at every stage time first
(:class:`Tabulated`), since the sum over components dominates the cost of a right-hand side.  96 steps
per period of the fastest line that matters is far inside RK4's accuracy needs; the default step
(0.02 s) keeps |λ h| ≈ 1.1 for the heave–pressure pair (|λ| ≈ 55 s⁻¹), inside the stability limit 2.78.
A non-linear run whose plenum volume falls below 5 % of V_n (the wave reaches the plenum roof, outside
ch. II) is frozen there and marked, as in ``simulate.wave_run``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from xr3model.frequency import forcing
from xr3model.model import contact, forces, plenum
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.sea.seaway import IrregularSea, component_series
from xr3model.timedomain.fixed_step import rk4


@dataclass(frozen=True, eq=False)
class Tabulated:
    """A sea tabulated on a regular time grid t0 + i·dt: η at the hull stations (``contact.stations``)
    and the hull means, looked up at a grid time (any other time or place is computed directly)."""

    sea: IrregularSea
    p: CraftParams
    t0: float
    dt: float
    n: int
    eta: np.ndarray = field(init=False)
    means: tuple = field(init=False)

    def __post_init__(self):
        t = self.t0 + self.dt * np.arange(self.n)
        x = contact.stations(self.p)
        kx, we = self.sea.kx(self.p), self.sea.omega_e(self.p)
        batch = self.sea.amplitude_ft.shape[1:]
        a = self.sea.amplitude_ft.reshape((len(kx), 1) + batch)
        ph = self.sea.phase_rad.reshape((len(kx), 1) + batch)
        phasors = a * np.exp(1j * (we.reshape((-1, 1) + (1,) * len(batch)) * t.reshape((1, -1) + (1,) * len(batch)) + ph))
        ramp = np.reshape(self.sea.ramp(t), (-1,) + (1,) * len(batch)) if self.sea.ramp_s > 0 else 1.0
        spatial = np.exp(1j * np.multiply.outer(x, kx))                                  # (S, C)
        object.__setattr__(self, "eta", ramp * np.tensordot(spatial, phasors, axes=([1], [0])).imag)   # (S, T) + batch
        object.__setattr__(self, "means", tuple(ramp * np.tensordot(m, phasors, axes=([0], [0])).imag
                                                for m in waves.hull_unit_means(self.p, kx)))
        for name in ("wave_forcing", "heading_deg", "hull_wavenumber"):
            object.__setattr__(self, name, getattr(self.sea, name))

    def _index(self, t_s):
        if np.ndim(t_s) != 0:
            return None
        i = (float(t_s) - self.t0) / self.dt
        j = int(round(i))
        return j if abs(i - j) < 1e-6 and 0 <= j < self.n else None

    def omega_e(self, p):
        return self.sea.omega_e(p)

    def kx(self, p):
        return self.sea.kx(p)

    def elevation(self, p, x_ft, t_s):
        j = self._index(t_s)
        x = np.asarray(x_ft)
        if j is None or p is not self.p or x.shape[0] != self.eta.shape[0]:
            return self.sea.elevation(p, x_ft, t_s)
        e = self.eta[:, j]
        return e.reshape(e.shape + (1,) * max(0, x.ndim - e.ndim))

    def vertical_velocity(self, p, x_ft, depth_ft, t_s):
        return self.sea.vertical_velocity(p, x_ft, depth_ft, t_s)

    def hull_means(self, p, t_s):
        j = self._index(t_s)
        if j is None or p is not self.p:
            return self.sea.hull_means(p, t_s)
        return tuple(m[j] for m in self.means)


def linear_run(lm, cases, duration_s: float, dt_s: float = 0.04) -> dict:
    """The linear model ẋ = A x + f(t) from rest at trim in each of ``cases`` — pairs (sea, wave forcing),
    f the sum of the sea's components' forcing (``forcing.state_forcing``) — all integrated together by
    RK4 (not the components' steady responses superposed: the time integration is the check of the
    frequency-domain algebra).  Returns the time and the deviations of z, θ, P̄_b and the bow seal's
    relative immersion from trim, each (T, len(cases))."""
    p = lm.op.params
    n = int(round(duration_s / dt_s))
    half = dt_s / 2
    t_half = half * np.arange(2 * n + 1)
    times = dt_s * np.arange(n + 1)
    f_t = np.stack([component_series(sea, p, forcing.state_forcing(lm, sea.kx(p), wf, omega_i=sea.omega_i), t_half) for sea, wf in cases],
                   axis=-1)                                                            # (T2, 5, K)
    states = np.empty((n + 1, 5, len(cases)))
    a = lm.a

    def rhs(t, x):
        return a @ x + f_t[int(round(t / half))]

    def record(k, t, x):
        states[k] = x
    rk4(rhs, np.zeros((5, len(cases))), 0.0, dt_s, n, record)
    fwd, _ = forces.arms(p)
    z, theta, mb = states[:, 0], states[:, 2], states[:, 4]
    pb = lm.coeff.dpbz * z + lm.coeff.dpbth * theta + lm.coeff.dpbmb * mb
    eta_bow = np.stack([component_series(sea, p, forcing.bow_elevation(p, sea.kx(p)), times) for sea, _ in cases], -1)
    for k, (sea, wf) in enumerate(cases):
        if wf in ("cushion", "relative"):
            pb[:, k] += lm.coeff.dpbz * component_series(sea, p, waves.hull_unit_means(p, sea.kx(p))[0], times)
    return dict(time_s=times, z_ft=z, theta_rad=theta, pbbar_lbf_ft2=pb, bow_immersion_ft=z - fwd * theta + eta_bow)


def nonlinear_run(p: CraftParams, op, sea: IrregularSea, duration_s: float, dt_s: float = 0.04,
                  block_steps: int = 500) -> dict:
    """The non-linear model of ch. II (``forces.derivative``) from the trim ``op`` in ``sea`` (a batch of
    N seas: amplitudes (C, N)), all runs at once by RK4.  Returns the time, z, θ (T, N) in deviations
    from trim, the bow seal's relative immersion from the local surface (T, N), the gap area (T, N) and
    ``ok`` (N,): False for a run frozen where its plenum met the water (its samples after that are NaN)."""
    n = int(round(duration_s / dt_s))
    if sea.amplitude_ft.ndim != 2:
        raise ValueError("nonlinear_run needs a batch sea: amplitudes of shape (C, N)")
    runs = sea.amplitude_ft.shape[1]
    x = np.repeat(op.state[:, None], runs, axis=1)
    ok = np.ones(runs, dtype=bool)
    out = {k: np.full((n + 1, runs), np.nan) for k in ("z_ft", "theta_rad", "bow_immersion_ft", "gap_area_ft2")}
    half = dt_s / 2
    fwd, _ = forces.arms(p)

    def sample(k, tab, t, x):
        draft, theta = x[0] + p.zs_ft, x[2]
        _, _, gap, eta_bow, _ = contact.wave_terms(p, draft, theta, tab, t)
        bow, _ = forces.end_drafts(p, draft, theta)
        for key, v in (("z_ft", x[0] - op.z_ft), ("theta_rad", x[2] - op.theta_rad), ("bow_immersion_ft", bow + eta_bow),
                       ("gap_area_ft2", gap)):
            out[key][k] = np.where(ok, v, np.nan)

    k0 = 0
    while k0 < n:
        steps = min(block_steps, n - k0)
        tab = Tabulated(sea, p, k0 * dt_s, half, 2 * steps + 1)
        def rhs(t, xx, tab=tab):
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                return np.where(ok, forces.derivative(p, xx, sea=tab, t_s=t), 0.0)

        def record(k, t, xx, tab=tab, k0=k0):
            room = plenum.clearance(p, xx[0] + p.zs_ft, xx[2], contact.hull_terms(p, tab, t)[0])
            ok[:] &= (room > 0) & np.all(np.isfinite(xx), axis=0)
            sample(k0 + k, tab, t, xx)
        x = rk4(rhs, x, k0 * dt_s, dt_s, steps, lambda k, t, xx: record(k, t, xx) if k > 0 or k0 == 0 else None)
        k0 += steps
    return dict(time_s=dt_s * np.arange(n + 1), ok=ok, **out)
