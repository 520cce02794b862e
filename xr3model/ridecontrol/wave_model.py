"""The wave model of the ride control's estimator: one wave, driving every forced row coherently (issue 24).

The sea is one random process, the wave elevation; the heave force, the pitch moment, the fin's incidence
and a bow probe's reading are each that one process through its own transfer function (``forcing.state_forcing``
per unit wave amplitude, the elevation at the probe e^{j k_x x_p}).  Their joint spectral density in
encounter frequency is therefore of rank one,

    Φ(ω_e) = G(jω_e) G(jω_e)ᴴ,   G_r(jω_e) = √(π S_e(ω_e)) F_r(ω_e) e^{jφ(ω_e)},

with S_e(ω_e) = S(ω_i) / |dω_e/dω_i| the one-sided encounter spectrum (V-8) and φ any common phase (white noise
shifted in time is white noise: a phase common to every row changes no statistic).  A model that gives each
row its own shaping filter (this chapter's first design) discards that the rows are one wave, and the
estimator cannot use the accelerometer's sight of the heave force to know the pitch moment.

**Realisation** (:func:`fit_wave_model`): ẇ = A w + b ν, f = C w, ν unit white noise, with C's rows the
wave inputs of ``plant.WAVE_INPUTS``.  The common phase is chosen to make G nearly causal: the minimum phase
of √(π S_e) read as a sampled system's up to the grid's top frequency (the real cepstrum) less the phase of the wave
at the most forward station (the probe's, ahead of the bow), so every row is that minimum-phase wave
delayed by its station.  G is then fitted on a uniform encounter-frequency grid, every forced row at once
with common poles, by vector fitting (Gustavsen & Semlyen, IEEE Trans. Power Delivery 14(3), 1999, with
Sanathanan–Koerner relaxation): scipy and python-control have no frequency-domain rational fit of a
vector of transfer functions, and a rational fit that follows the hull's phase delays is what a coherent
wave model needs (a low-order a + b s of the elevation left 40–63 % of the forcing unexplained).  The fit
is judged as a process: the residual of each row is ‖G_r − Ĝ_r‖ / ‖G_r‖ over the grid, the RMS error of
that row's forcing relative to its RMS; a fit that does not reach the tolerance raises.

The encounter map must be one-to-one over the design band (ahead and beam seas): in a following sea three
incident frequencies meet at one encounter frequency, Φ has rank up to three and one wave cannot carry it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from xr3model.ridecontrol.plant import WAVE_INPUTS, Plant, Sea, wave_inputs
from xr3model.sea import waves

#: Residual of every forced row (RMS error of its forcing over its RMS) the fit must reach: the forcing the model
#: leaves unexplained is a floor under the closed-loop ratio if nothing cancels it, and a verdict on "ten percent"
#: needs that floor below the claim.  (The fits reach 2–5 % at 5–35 kts; the design's ratio at 20 kts moves by
#: less than 1e-3 from 16 to 20 pairs, ``tests/test_ride_control.py``.)
FIT_TOLERANCE = 0.10
#: Complex pole pairs of the wave model (its order is twice this); the same at every speed of a schedule.
POLE_PAIRS = 16
#: Band of the fit: where √(π S_e) exceeds this fraction of its peak.
BAND_FLOOR = 1e-3
#: Smallest damping ratio of a wave-model pole.  The relaxation otherwise places a few poles at ζ 0.001–0.015
#: against the hull integrals' nulls; a controller carrying such a mode rings at it whenever the sea differs.
MIN_DAMPING = 0.05


@dataclass(frozen=True)
class WaveModel:
    """ẇ = a w + b ν, the wave inputs f = c w (rows ``plant.WAVE_INPUTS``), ν unit-intensity white noise;
    ``residual`` the fit's relative RMS error of each forced row (NaN for an unforced one)."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    residual: np.ndarray
    omega_e: np.ndarray          # the fit grid (rad/s)

    @property
    def order(self) -> int:
        return len(self.a)

    def frequency_response(self, omega_e) -> np.ndarray:
        """Ĝ(jω_e), (F, len(WAVE_INPUTS))."""
        s = 1j * np.asarray(omega_e, dtype=float)
        x = np.linalg.solve(s[:, None, None] * np.eye(self.order) - self.a,
                            np.broadcast_to(self.b[:, None], (len(s), self.order, 1)))[..., 0]
        return x @ self.c.T

    def covariance(self) -> np.ndarray:
        """Stationary covariance of the wave inputs, C X Cᵀ with A X + X Aᵀ + b bᵀ = 0."""
        x = scipy.linalg.solve_continuous_lyapunov(self.a, -np.outer(self.b, self.b))
        return self.c @ x @ self.c.T


def minimum_phase(magnitude: np.ndarray, floor: float = 1e-8) -> np.ndarray:
    """The phase of the minimum-phase sampled system whose magnitude is ``magnitude``, given on a uniform grid from
    ω = 0 to the Nyquist frequency (the real cepstrum, folded; Oppenheim & Schafer §12).  Any common phase would do
    for the wave model (module docstring); this one makes its rows nearly causal for the fit."""
    logm = np.log(np.maximum(magnitude, floor * magnitude.max()))
    even = np.concatenate([logm, logm[-2:0:-1]])
    c = np.fft.ifft(even).real
    m = len(even)
    fold = np.zeros(m)
    fold[0], fold[1:m // 2], fold[m // 2] = c[0], 2 * c[1:m // 2], c[m // 2]
    return np.fft.fft(fold).imag[:len(magnitude)]


def spectral_factor(plant: Plant, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected",
                    n: int = 2**12):
    """(ω_e, G): the rows of the module docstring's G on a uniform encounter grid from 0 to the encounter
    frequency of 12 × the sea's peak."""
    p = plant.params
    wp = 2 * np.pi / sea.tp_s
    wi_d = np.geomspace(0.05 * wp, 12 * wp, 20_000)
    we_d = waves.encounter_frequency(p, wi_d, p.speed_kts, sea.heading_deg)
    if not np.all(np.diff(we_d) > 0):
        raise ValueError(f"heading_deg={sea.heading_deg!r}: at {p.speed_kts!r} kts the encounter frequency does not "
                         f"rise with the wave frequency over the design band (a following sea), and one wave cannot "
                         f"carry its forcing: valid are headings from 90 (beam) to 180 (ahead)")
    we = np.linspace(0.0, we_d[-1], n)
    inside = we >= we_d[0]
    wi = np.interp(we, we_d, wi_d)
    _, f, _ = wave_inputs(plant, wi, sea, wave_forcing, hull_wavenumber)
    slope = np.interp(we, we_d, np.gradient(we_d, wi_d))
    amplitude = np.where(inside, np.sqrt(np.pi * np.maximum(sea.values(wi), 0.0) / slope), 0.0)
    kx = waves.hull_wavenumber_of(p, wi, sea.heading_deg, hull_wavenumber)
    common = amplitude * np.exp(1j * (minimum_phase(amplitude) - kx * plant.probe_station_ft))
    return we, f * common[:, None]


def _pair_blocks(poles):
    """Real realisation of complex pole pairs: blocks [[σ, ω], [−ω, σ]] driven by (2, 0)."""
    a, b = np.zeros((2 * len(poles), 2 * len(poles))), np.zeros(2 * len(poles))
    for i, q in enumerate(poles):
        a[2 * i:2 * i + 2, 2 * i:2 * i + 2] = [[q.real, q.imag], [-q.imag, q.real]]
        b[2 * i] = 2.0
    return a, b


def _basis(s, poles):
    """Real-coefficient basis of each pair: 1/(s − q) + 1/(s − q̄) and j/(s − q) − j/(s − q̄)."""
    cols = []
    for q in poles:
        u, v = 1 / (s - q), 1 / (s - np.conj(q))
        cols += [u + v, 1j * (u - v)]
    return np.column_stack(cols)


def _stacked_lstsq(m, y):
    sol, *_ = np.linalg.lstsq(np.vstack([m.real, m.imag]), np.concatenate([y.real, y.imag]), rcond=None)
    return sol


def vector_fit(s, h, pairs: int, iterations: int = 8):
    """Strictly proper rational fit with common complex-pair poles of the columns of ``h`` (K, R) at ``s`` = jω
    (module docstring): (a, b, c) of ẋ = a x + b u, y = c x.  Columns are fitted relative to their RMS; the
    starting poles lie at equal steps of the cumulative magnitude of the columns over ω."""
    k, r = h.shape
    scale = np.sqrt(np.mean(np.abs(h) ** 2, axis=0))
    hn = h / scale
    cumulative = np.cumsum(np.sqrt(np.sum(np.abs(hn) ** 2, axis=1)))
    beta = np.interp((np.arange(pairs) + 0.5) / pairs * cumulative[-1], cumulative, s.imag)
    poles = -0.1 * beta + 1j * beta
    for _ in range(iterations):
        phi = _basis(s, poles)
        n = phi.shape[1]
        # the relaxed pole identification, row by row (Gustavsen 2006's fast VF): the QR of each row's block
        # [Φ, −h_j Φ | h_j] leaves n equations in σ's n coefficients alone; they are stacked and solved together
        parts, rhs = [], []
        for j in range(r):
            m = np.hstack([phi, -hn[:, j:j + 1] * phi, hn[:, j:j + 1]])
            rr = np.linalg.qr(np.vstack([m.real, m.imag]), mode="r")
            parts.append(rr[n:2 * n, n:2 * n]); rhs.append(rr[n:2 * n, 2 * n])
        sigma, *_ = np.linalg.lstsq(np.vstack(parts), np.concatenate(rhs), rcond=None)
        a, b = _pair_blocks(poles)
        zeros = np.linalg.eigvals(a - np.outer(b, sigma))
        zeros = np.where(zeros.real > 0, -zeros.real + 1j * zeros.imag, zeros)      # flip unstable poles
        upper = zeros[zeros.imag > 0]
        upper = np.minimum(upper.real, -MIN_DAMPING * np.abs(upper)) + 1j * upper.imag
        if len(upper) != pairs:       # a pair went real: keep the previous poles (the relaxation has converged)
            break
        poles = np.sort_complex(upper)
    phi = _basis(s, poles)
    c = np.array([_stacked_lstsq(phi, hn[:, j]) for j in range(r)]) * scale[:, None]
    a, b = _pair_blocks(poles)
    return a, b, c


def fit_wave_model(plant: Plant, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected", *,
                   pairs: int = POLE_PAIRS, tolerance: float = FIT_TOLERANCE) -> WaveModel:
    """The coherent wave model of the module docstring at the plant's speed in ``sea``; ValueError naming
    ``wave_model_pairs`` when the fit leaves a forced row's residual above ``tolerance``."""
    we, g = spectral_factor(plant, sea, wave_forcing, hull_wavenumber)
    amp = np.sqrt(np.sum(np.abs(g) ** 2, axis=1))
    band = amp > BAND_FLOOR * amp.max()
    forced = [j for j in range(g.shape[1]) if np.abs(g[band, j]).max() > 0]
    if not forced:
        raise ValueError("the design sea does not force the craft: no wave model for the estimator")
    a, b, c_forced = vector_fit(1j * we[band], g[band][:, forced], pairs)
    c = np.zeros((len(WAVE_INPUTS), len(a)))
    c[forced] = c_forced
    model = WaveModel(a, b, c, np.full(len(WAVE_INPUTS), np.nan), we[band])
    fit = model.frequency_response(we[band])
    residual = np.full(len(WAVE_INPUTS), np.nan)
    for j in forced:
        residual[j] = np.linalg.norm(fit[:, j] - g[band, j]) / np.linalg.norm(g[band, j])
    worst = int(np.nanargmax(residual))
    if not residual[worst] <= tolerance or np.linalg.eigvals(a).real.max() >= 0:
        raise ValueError(f"wave_model_pairs={pairs!r}: the coherent wave model at {plant.params.speed_kts!r} kts "
                         f"fits {WAVE_INPUTS[worst]} to a residual of {residual[worst]:.3f}, above the tolerance "
                         f"{tolerance}: more pole pairs are needed")
    return WaveModel(a, b, c, residual, we[band])
