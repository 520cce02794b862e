"""An irregular sea as a sum of regular waves (the craft's runs in it: ``timedomain/irregular_runs.py``).

:class:`IrregularSea` has the interface of ``contact.RegularWave`` — ``omega_e(p)``, ``kx(p)``,
``elevation(p, x, t)``, ``hull_means(p, t)`` and a ``wave_forcing`` — so ``forces.derivative`` runs the
non-linear model of ch. II in it unchanged: η(x, t) = Σ_n a_n sin(ω_e,n t + k_x,n x + φ_n), the thesis's
(V-9) for each component.  :func:`realise` draws a random-phase realisation of a spectrum
(``spectra.py``): incident frequencies one per band of width Δω at a uniformly random place in the
band (so the record does not repeat), a_n = (2 S(ω_n) Δω)^½, phases uniform; a ``seed`` gives the same
sea every time.  Amplitudes and phases may carry a trailing batch axis: one sea per run of a batch.

"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from xr3model.params import CraftParams
from xr3model.sea import spectra, waves


@dataclass(frozen=True, eq=False)
class IrregularSea:
    """Components of incident frequency ``omega_i`` (C,), amplitude ``amplitude_ft`` and phase
    ``phase_rad`` ((C,) or (C, N) for a batch of N seas), all from ``heading_deg``."""

    omega_i: np.ndarray
    amplitude_ft: np.ndarray
    phase_rad: np.ndarray
    heading_deg: float = 180.0
    hull_wavenumber: str = "projected"
    wave_forcing: str = "seals"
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
        waves.check_wave_forcing(self.wave_forcing, waves.NONLINEAR_WAVE_FORCINGS)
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

    def vertical_velocity(self, p: CraftParams, x_ft, depth_ft, t_s):
        """Upward water velocity (ft/s) at station ``x_ft`` and ``depth_ft`` below the calm surface (scalars, or
        one per run of a batch): Σ_n ω_n a_n e^{−k_n d} cos(ω_e,n t + k_x,n x + φ_n) (``waves.orbital_velocity``)."""
        d = np.asarray(depth_ft, dtype=float)
        batch = self.amplitude_ft.ndim - 1
        w = waves.orbital_velocity(p, self.omega_i.reshape((-1,) + (1,) * d.ndim), d)      # (C,) + d.shape
        w = w.reshape(w.shape + (1,) * (batch - d.ndim))
        spatial = np.exp(1j * self.kx(p) * x_ft).reshape((-1,) + (1,) * batch)
        return self.ramp(t_s) * np.sum(w * (spatial * self._phasors(p, t_s)).real, axis=0)

    def hull_means(self, p: CraftParams, t_s):
        """(cushion, fwd, aft, slope) at ``t_s``, in closed form per component (``waves.hull_unit_means``)."""
        phasors = self._phasors(p, t_s)
        return tuple(self.ramp(t_s) * np.tensordot(m, phasors, axes=([0], [0])).imag
                     for m in waves.hull_unit_means(p, self.kx(p)))


def realise(spectrum: str, hs_ft: float, tp_s: float, gamma: float, heading_deg: float, *, seed: int,
            n_components: int = 200, band=(0.5, 4.0), hull_wavenumber: str = "projected",
            wave_forcing: str = "seals", ramp_s: float = 0.0, scales=None) -> IrregularSea:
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
    return IrregularSea(w, a, phase, heading_deg, hull_wavenumber, wave_forcing, ramp_s)


#: Elements of the (times, components) phasor block ``component_series`` builds at once (about 64 MB).
_CHUNK_ELEMENTS = 4_000_000
#: Times per block of a longer, uniformly sampled series (the block's phasors are built once and shifted).
_SHIFT_ROWS = 1024


def _uniform(t) -> bool:
    """Whether ``t`` is sampled at one step (to rounding)."""
    d = np.diff(t)
    return len(d) > 0 and bool(np.all(np.abs(d - d[0]) <= 1e-9 * max(abs(d[0]), 1e-300)))


def component_series(sea: IrregularSea, p: CraftParams, coefficients, times):
    """Σ_n Im(c_n a_n e^{j(ω_e,n t + φ_n)}) at ``times`` for complex per-component coefficients
    ``coefficients`` (C,) or (C, K): shape (T,) + (K,) + batch, ramp included.  The phasors e^{jω_e,n t} are built a
    block of times at a time, so a long record of a dense sea needs no (T, C) array; on a uniform time grid
    one block's phasors serve every block, each shifted by e^{jω_e,n t_i} (the same sum, to rounding)."""
    c = np.asarray(coefficients)
    c = c.reshape(c.shape + (1,) * (2 - c.ndim)) if c.ndim < 2 else c                   # (C, K)
    batch = sea.amplitude_ft.shape[1:]
    amp = (sea.amplitude_ft * np.exp(1j * sea.phase_rad)).reshape((len(sea.omega_i), -1))   # (C, B)
    g = (c[:, :, None] * amp[:, None, :]).reshape(len(sea.omega_i), -1)                 # (C, K B)
    t = np.asarray(times, dtype=float)
    we = sea.omega_e(p)
    if len(t) * len(we) <= _CHUNK_ELEMENTS or not _uniform(t):
        rows = max(1, _CHUNK_ELEMENTS // max(len(we), 1))
        blocks = [(np.exp(1j * np.multiply.outer(t[i:i + rows], we)) @ g).imag for i in range(0, len(t), rows)]
    else:                                  # e^{jω(t_i + τ)} = e^{jω t_i} e^{jω τ}: one block of phasors, shifted
        rows = _SHIFT_ROWS
        base = np.exp(1j * np.multiply.outer(t[:rows] - t[0], we))                      # (rows, C)
        blocks = [(base[:len(t) - i] @ (np.exp(1j * we * t[i])[:, None] * g)).imag for i in range(0, len(t), rows)]
    out = np.concatenate(blocks) if blocks else np.zeros((0, g.shape[1]))               # (T, K B)
    ramp = np.reshape(sea.ramp(t), (-1, 1)) if sea.ramp_s > 0 else 1.0
    out = (ramp * out).reshape((len(t), c.shape[1]) + batch)
    return out if np.ndim(coefficients) > 1 else out[:, 0]
