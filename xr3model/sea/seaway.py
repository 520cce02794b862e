"""An irregular sea as a sum of regular waves, and the linear and non-linear models run in it.

:class:`IrregularSea` has the interface of ``contact.RegularWave`` — ``omega_e(p)``, ``kx(p)``,
``elevation(p, x, t)``, ``hull_means(p, t)`` and a ``forcing`` — so ``forces.derivative`` runs the
non-linear model of ch. II in it unchanged: η(x, t) = Σ_n a_n sin(ω_e,n t + k_x,n x + φ_n), the thesis's
(V-9) for each component.  :func:`realise` draws a random-phase realisation of a spectrum
(``spectra.py``): incident frequencies one per band of width Δω at a uniformly random place in the
band (so the record does not repeat), a_n = (2 S(ω_n) Δω)^½, phases uniform; a ``seed`` gives the same
sea every time.  Amplitudes and phases may carry a trailing batch axis: one sea per run of a batch.

Both models are integrated at a fixed step by the classical fourth-order Runge–Kutta scheme, all runs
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

from xr3model.model import contact, forces, plenum
from xr3model.frequency import forcing
from xr3model.sea import spectra, waves
from xr3model.params import CraftParams


@dataclass(frozen=True, eq=False)
class IrregularSea:
    """Components of incident frequency ``omega_i`` (C,), amplitude ``amplitude_ft`` and phase
    ``phase_rad`` ((C,) or (C, N) for a batch of N seas), all from ``heading_deg``."""

    omega_i: np.ndarray
    amplitude_ft: np.ndarray
    phase_rad: np.ndarray
    heading_deg: float = 180.0
    hull_wavenumber: str = "projected"
    forcing: str = "seals"
    ramp_s: float = 0.0

    def __post_init__(self):
        w = np.asarray(self.omega_i, dtype=float)
        a, ph = np.asarray(self.amplitude_ft, dtype=float), np.asarray(self.phase_rad, dtype=float)
        if w.ndim != 1 or not np.all(np.isfinite(w) & (w > 0)):
            raise ValueError("omega_i must be a 1-D array of finite frequencies > 0 rad/s")
        if a.shape[:1] != w.shape or not np.all(np.isfinite(a) & (a >= 0)):
            raise ValueError(f"amplitude_ft must be finite, >= 0 ft and of shape ({len(w)},) or ({len(w)}, N)")
        if ph.shape[:1] != w.shape or not np.all(np.isfinite(ph)):
            raise ValueError(f"phase_rad must be finite and of shape ({len(w)},) or ({len(w)}, N)")
        waves.check_hull_wavenumber(self.hull_wavenumber)
        contact.check_forcing(self.forcing)
        if not (np.isfinite(self.ramp_s) and self.ramp_s >= 0):
            raise ValueError(f"ramp_s={self.ramp_s!r} must be finite and >= 0 s")
        for name, v in (("omega_i", w), ("amplitude_ft", a), ("phase_rad", ph)):
            object.__setattr__(self, name, v)

    def omega_e(self, p: CraftParams) -> np.ndarray:
        return waves.encounter_frequency(p, self.omega_i, p.speed_kts, self.heading_deg)

    def kx(self, p: CraftParams) -> np.ndarray:
        return waves.hull_wavenumber_of(p, self.omega_i, self.heading_deg, self.hull_wavenumber)

    def ramp(self, t_s):
        """The smoothstep 0 → 1 over ``ramp_s`` that starts the sea gently."""
        if self.ramp_s <= 0:
            return 1.0
        s = np.minimum(1.0, np.asarray(t_s, dtype=float) / self.ramp_s)
        return s * s * (3 - 2 * s)

    def _phasors(self, p, t_s):
        """a_n e^{j(ω_e,n t + φ_n)}, shape (C,) + batch."""
        we = self.omega_e(p).reshape((-1,) + (1,) * (self.amplitude_ft.ndim - 1))
        return self.amplitude_ft * np.exp(1j * (we * t_s + self.phase_rad))

    def elevation(self, p: CraftParams, x_ft, t_s):
        """η(x, t) = ramp(t) Σ a_n sin(ω_e,n t + k_x,n x + φ_n); ``x_ft`` of any shape (stations ahead of
        the batch axis, as ``contact.wave_terms`` passes them), ``t_s`` a scalar."""
        x = np.asarray(x_ft, dtype=float)
        batch = self.amplitude_ft.shape[1:]
        x = x.reshape(x.shape[: x.ndim - len(batch)] if batch and x.shape[-len(batch):] == (1,) * len(batch) else x.shape)
        kx = self.kx(p)
        phasors = self._phasors(p, t_s)                                # (C,) + batch
        spatial = np.exp(1j * np.multiply.outer(x, kx))                # x.shape + (C,)
        eta = np.tensordot(spatial, phasors, axes=([-1], [0])).imag    # x.shape + batch
        return self.ramp(t_s) * eta

    def hull_means(self, p: CraftParams, t_s):
        """(cushion, fwd, aft, slope) at ``t_s``, in closed form per component (``waves.hull_unit_means``)."""
        phasors = self._phasors(p, t_s)
        return tuple(self.ramp(t_s) * np.tensordot(m, phasors, axes=([0], [0])).imag
                     for m in waves.hull_unit_means(p, self.kx(p)))


def realise(spectrum: str, hs_ft: float, tp_s: float, gamma: float, heading_deg: float, *, seed: int,
            n_components: int = 200, band=(0.5, 4.0), hull_wavenumber: str = "projected",
            forcing: str = "seals", ramp_s: float = 0.0, scales=None) -> IrregularSea:
    """A random-phase realisation of a spectrum (module docstring) over ω_p·band.  ``scales`` (N,): a
    batch of N seas of the same phases with amplitudes scaled (H_s × scale at the same T_p)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise ValueError(f"seed={seed!r} must be an integer")
    rng = np.random.default_rng(int(seed))
    wp = 2 * np.pi / tp_s
    lo, hi = band[0] * wp, band[1] * wp
    dw = (hi - lo) / n_components
    w = lo + (np.arange(n_components) + rng.uniform(size=n_components)) * dw
    a = np.sqrt(2 * spectra.spectrum(spectrum, w, hs_ft, tp_s, gamma) * dw)
    phase = rng.uniform(0.0, 2 * np.pi, size=n_components)
    if scales is not None:
        s = np.asarray(scales, dtype=float)
        a, phase = a[:, None] * s[None, :], np.broadcast_to(phase[:, None], (n_components, len(s))).copy()
    return IrregularSea(w, a, phase, heading_deg, hull_wavenumber, forcing, ramp_s)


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
        for name in ("forcing", "heading_deg", "hull_wavenumber"):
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

    def hull_means(self, p, t_s):
        j = self._index(t_s)
        if j is None or p is not self.p:
            return self.sea.hull_means(p, t_s)
        return tuple(m[j] for m in self.means)


def _rk4(rhs, x0, t0, dt, n_steps, record):
    """Classical RK4 from x0 at t0, n_steps of dt; ``record(k, t, x)`` after each step (and at k = 0)."""
    x = np.array(x0, dtype=float)
    t = t0
    record(0, t, x)
    for k in range(1, n_steps + 1):
        k1 = rhs(t, x)
        k2 = rhs(t + dt / 2, x + dt / 2 * k1)
        k3 = rhs(t + dt / 2, x + dt / 2 * k2)
        k4 = rhs(t + dt, x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t = t0 + k * dt
        record(k, t, x)
    return x


def component_series(sea: IrregularSea, p: CraftParams, coefficients, times):
    """Σ_n Im(c_n a_n e^{j(ω_e,n t + φ_n)}) at ``times`` for complex per-component coefficients
    ``coefficients`` (C,) or (C, K): shape (T,) + (K,) + batch, ramp included."""
    c = np.asarray(coefficients)
    c = c.reshape(c.shape + (1,) * (2 - c.ndim)) if c.ndim < 2 else c                   # (C, K)
    batch = sea.amplitude_ft.shape[1:]
    amp = (sea.amplitude_ft * np.exp(1j * sea.phase_rad)).reshape((len(sea.omega_i), -1))   # (C, B)
    g = (c[:, :, None] * amp[:, None, :]).reshape(len(sea.omega_i), -1)                 # (C, K B)
    t = np.asarray(times, dtype=float)
    out = (np.exp(1j * np.multiply.outer(t, sea.omega_e(p))) @ g).imag                  # (T, K B)
    ramp = np.reshape(sea.ramp(t), (-1, 1)) if sea.ramp_s > 0 else 1.0
    out = (ramp * out).reshape((len(t), c.shape[1]) + batch)
    return out if np.ndim(coefficients) > 1 else out[:, 0]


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
    f_t = np.stack([component_series(sea, p, forcing.state_forcing(lm, sea.kx(p), wf), t_half) for sea, wf in cases],
                   axis=-1)                                                            # (T2, 5, K)
    states = np.empty((n + 1, 5, len(cases)))
    a = lm.a

    def rhs(t, x):
        return a @ x + f_t[int(round(t / half))]

    def record(k, t, x):
        states[k] = x
    _rk4(rhs, np.zeros((5, len(cases))), 0.0, dt_s, n, record)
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
        x = _rk4(rhs, x, k0 * dt_s, dt_s, steps, lambda k, t, xx: record(k, t, xx) if k > 0 or k0 == 0 else None)
        k0 += steps
    return dict(time_s=dt_s * np.arange(n + 1), ok=ok, **out)
