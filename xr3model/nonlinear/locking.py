"""Frequency locking of the calm-water self-excited pitch cycle by a regular ahead wave: the rotation number,
the regime and the lines of a run, from a stroboscopic (Poincaré) section at the encounter period.

Two oscillators meet in a wave run above about 9 kts: the self-excited pitch cycle of calm water (frequency
ω_c, amplitude a_c; ``gapping.limit_cycles``) and the wave at the encounter frequency ω_e.  Sampled once an
encounter period, the motion is a map of the state onto itself; its **rotation number** ρ is the cycle's
frequency over the encounter frequency, ω/ω_e.  A window of W encounter periods, sampled S times a period
(sample 0 of each period at the section's phase), is reduced by :func:`section_analysis`:

* the T_e-periodic part of the pitch and pitch rate is their average over the W periods at each of the S
  phases; what is left, the *aperiodic part*, is the cycle wherever it is not locked 1:1 or p:1.  Its phase
  ψ = atan2(θ_r, θ̇_r/ω_c), unwrapped from sample to sample, turns once per cycle, so ρ = (ψ_end − ψ_0)/(2π W)
  — the whole rotation number, not only its fraction (the section alone gives ρ mod 1);
* **locked p:q**: the section repeats after q periods — every pair of section points q apart within
  ``periodic_tol`` (1 %) of the pitch half-range, q the smallest such up to ``q_max`` — and ρ = p/q with
  p the aperiodic part's turns over whole multiples of q periods (q ≥ 2).  For q = 1 the motion is
  T_e-periodic and its aperiodic part vanishes; the cycle, if it survives, runs at the harmonic p ω_e of the
  wave nearest ω_c (p = max(1, round(ω_c/ω_e))): **locked p:1** when that harmonic is within ½ ω_c of ω_c and
  the periodic pitch has a line there of at least ``quench_fraction`` (¼) of a_c, **quenched** otherwise (the
  cycle is gone and the wave's own forced response is all that is left; above 1.5 ω_c no harmonic of the wave
  is near the cycle, so a T_e-periodic motion there is always quenched).  For p = 1 that line is the forced line
  itself, so a resonant forced response of that size counts as the cycle entrained 1:1: the two are one line
  and cannot be told apart;
* **quenched** too wherever the section does not repeat after one period but the aperiodic part (√2 × its rms)
  is under ``quench_fraction`` of a_c: what is left of the cycle is a decaying remnant, whatever its section;
* **quasi-periodic**: no q ≤ ``q_max`` repeats and the section lies on a smooth closed curve about the
  periodic part: the distance r of each section point from it, fitted as a Fourier series of order 2 in the
  point's angle ψ, leaves an rms of at most ``irregular_scatter`` (10 %) of the mean r (on an invariant circle
  r is a function of ψ; a cloud scatters by a good part of r);
* **irregular**: neither — the section fills an area (the test above fails);
* **plenum contact**: the run left the model (the plenum's volume fell below 5 % of V_n; ``ensemble.Batch``).

The forced and the self-excited lines are fitted together by least squares (``series.harmonics``) at the
harmonics 1, 2, 3 of ω_e and at ρ ω_e and 2ρ ω_e (a self-excited order within one resolution step 1/W of a
forced one is left out): with ρ from the section the self-excited frequency is known to about 1/W² rather
than the 1/W of a spectral peak, so the strong self-excited line of 20–30 kts no longer leaks into the weak
forced one off resonance.  Locked 1:1, the two are one line: ``free_deg`` is NaN there.

**Convergence.** After a ramp of ``ramp_periods`` the run is cut into windows of W periods; it has settled when
the last two windows give the same regime (and the same q) and rotation numbers within ``rho_tol`` (quenched:
no rotation number, the regime alone), and stops; a run not settled by ``max_periods`` is kept with its last
window and ``converged`` False.  :func:`atlas_runs` integrates every run of a map at once
(``ensemble.Batch``, each run with its own steps, the settled ones leaving the batch).

**Resolution.**  A window of W periods cannot tell a rotation number within about ``periodic_tol``/(2π q W) of p/q
from p/q: in calm water (amplitude 0), where ρ = ω_c/ω_e exactly, a map point at such a ratio reads as locked.

**Reproducibility.**  A run does not depend on the others of its batch but to rounding; where its motion is
sensitive (an irregular run, a transient near the plenum limit) that rounding grows, and its regime can differ
between two batch compositions (a 20-kt run at 0.19 ft and 0.3 ω_c met the plenum in a batch of 600 and not in one
of 21).  A map is therefore reproduced bit for bit by the same cells in the same batches: a sweep's blocks
(``locking_atlas``'s ``block``/``blocks``) are the same batches on every machine and scheduler.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from fractions import Fraction

import numpy as np

from xr3model.model import contact
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.series import harmonics
from xr3model.timedomain import ensemble

#: Regimes, by their code in a dataset (``regime``).
REGIMES = ("locked", "quasi-periodic", "irregular", "plenum contact", "quenched")
LOCKED, QUASI, IRREGULAR, PLENUM, QUENCHED = range(len(REGIMES))


@dataclass(frozen=True)
class Criterion:
    """How a run is reduced and when it has settled (module docstring)."""

    window_periods: int = 12
    ramp_periods: int = 6
    max_periods: int = 54
    samples_per_period: int = 24
    rho_tol: float = 0.005
    periodic_tol: float = 0.01
    q_max: int = 6
    irregular_scatter: float = 0.1
    quench_fraction: float = 0.25
    tol: float = 1e-4

    def __post_init__(self):
        for name in ("window_periods", "ramp_periods", "max_periods", "samples_per_period", "q_max"):
            v = getattr(self, name)
            if int(v) != v or v < 1:
                raise ValueError(f"{name}={v!r} must be a whole number >= 1")
        if self.max_periods < self.ramp_periods + 2 * self.window_periods:
            raise ValueError(f"max_periods={self.max_periods} leaves less than two windows after the ramp "
                             f"({self.ramp_periods} + 2 × {self.window_periods})")
        if self.window_periods < 2 * self.q_max:
            raise ValueError(f"window_periods={self.window_periods} must be at least 2 q_max = {2 * self.q_max}")
        if self.samples_per_period < 8:
            raise ValueError(f"samples_per_period={self.samples_per_period} must be >= 8")
        for name in ("rho_tol", "periodic_tol", "quench_fraction", "tol"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name}={getattr(self, name)!r} must be > 0")
        if not self.irregular_scatter > 0:
            raise ValueError(f"irregular_scatter={self.irregular_scatter!r} must be > 0")


def section_analysis(theta_rad, rate_rad_s, samples_per_period: int, omega_e: float, omega_c: float,
                     amplitude_c_rad: float, criterion: Criterion = Criterion()) -> dict:
    """The regime, rotation number and pitch lines of one window (module docstring).

    ``theta_rad`` and ``rate_rad_s``: pitch and pitch rate at W·S + 1 samples, S = ``samples_per_period`` a
    period, sample 0 on the section; ``omega_c`` and ``amplitude_c_rad``: the calm-water cycle's frequency and
    pitch amplitude (the scale of the phase plane and the quench test).

    Returns ``regime`` (code of :data:`REGIMES`), ``p``, ``q`` (0 where not locked), ``rho`` (NaN where
    quenched), ``forced_deg`` and ``free_deg`` (fitted together), ``aperiodic_deg`` (√2 × rms of the aperiodic
    part), ``periodic_mismatch`` (the smallest q's largest section mismatch over the half-range),
    ``curve_scatter`` (the closed-curve test's scatter; NaN unless tested) and the section points
    ``section_theta_deg``, ``section_rate_deg_s``."""
    theta, rate = np.asarray(theta_rad, dtype=float), np.asarray(rate_rad_s, dtype=float)
    s = int(samples_per_period)
    w = (len(theta) - 1) // s
    if w < 2 * criterion.q_max or len(theta) != w * s + 1 or rate.shape != theta.shape:
        raise ValueError(f"a window of {len(theta)} samples is not W·{s} + 1 with W >= {2 * criterion.q_max}")
    phase = np.arange(len(theta)) % s
    periodic_theta = theta[:-1].reshape(w, s).mean(axis=0)
    periodic_rate = rate[:-1].reshape(w, s).mean(axis=0)
    rest_theta, rest_rate = theta - periodic_theta[phase], (rate - periodic_rate[phase]) / omega_c
    half = max(0.5 * float(np.ptp(theta)), 1e-12)
    sec = np.stack([theta[::s], rate[::s] / omega_c])              # W + 1 points
    q, mismatch = 0, math.inf
    for k in range(1, criterion.q_max + 1):
        d = float(np.max(np.hypot(*(sec[:, k:] - sec[:, :-k])))) / half
        mismatch = min(mismatch, d)
        if d <= criterion.periodic_tol:
            q, mismatch = k, d
            break
    psi = np.unwrap(np.arctan2(rest_theta, rest_rate))
    t = np.arange(len(theta)) * (2 * np.pi / (s * omega_e))
    out = dict(p=0, q=0, curve_scatter=math.nan, periodic_mismatch=mismatch,
               aperiodic_deg=float(np.degrees(np.sqrt(2 * np.mean(rest_theta ** 2)))),
               section_theta_deg=np.degrees(sec[0]), section_rate_deg_s=np.degrees(sec[1] * omega_c))
    if q == 1:
        p = max(1, int(round(omega_c / omega_e)))
        near = abs(p * omega_e - omega_c) <= 0.5 * omega_c and p < s // 2
        line = 2 * abs(np.fft.rfft(periodic_theta)[p]) / s if near else 0.0
        if near and line >= criterion.quench_fraction * amplitude_c_rad:
            out.update(regime=LOCKED, p=p, q=1, rho=float(p))
        else:
            out.update(regime=QUENCHED, rho=math.nan)
    elif out["aperiodic_deg"] < np.degrees(criterion.quench_fraction * amplitude_c_rad):
        out.update(regime=QUENCHED, rho=math.nan)              # what is not T_e-periodic is under ¼ of the cycle
    elif q > 1:
        blocks = w // q
        p = int(round((psi[blocks * q * s] - psi[0]) / (2 * np.pi) / blocks))
        frac = Fraction(abs(p), q)
        out.update(regime=LOCKED, p=frac.numerator, q=frac.denominator, rho=float(frac))
    else:
        rho = float((psi[-1] - psi[0]) / (2 * np.pi * w))
        ratio = curve_scatter(np.stack([rest_theta[::s], rest_rate[::s]]), psi[::s])
        out.update(regime=QUASI if ratio <= criterion.irregular_scatter else IRREGULAR, rho=abs(rho), curve_scatter=ratio)
    out.update(_lines(t, np.degrees(theta), out, w, omega_e))
    return out


def curve_scatter(points: np.ndarray, angles: np.ndarray, order: int = 2) -> float:
    """The closed-curve test of a section (module docstring): the distance r of each of the ``points`` (2, n)
    from the periodic part, fitted as a Fourier series of ``order`` in its ``angle`` ψ about it; the rms of
    what the fit leaves over the mean r.  Near 0 on a smooth closed curve (r a function of ψ), of order 1 for a
    cloud."""
    pts = np.asarray(points, dtype=float)
    r = np.hypot(*pts)
    cols = [np.ones_like(r)] + [f(k * angles) for k in range(1, order + 1) for f in (np.cos, np.sin)]
    design = np.column_stack(cols)
    coef = np.linalg.lstsq(design, r, rcond=None)[0]
    mean = float(r.mean())
    return float(np.sqrt(np.mean((r - design @ coef) ** 2)) / mean) if mean > 0 else math.inf


def _lines(t, theta_deg, out: dict, w: int, omega_e: float) -> dict:
    """The forced and self-excited pitch lines, fitted together (module docstring)."""
    forced_orders = (1.0, 2.0, 3.0)
    rho, regime = out["rho"], out["regime"]
    free = []
    if regime in (QUASI, IRREGULAR) or (regime == LOCKED and out["q"] > 1):
        free = [k * rho for k in (1.0, 2.0) if k * rho > 0.5 / w and min(abs(k * rho - f) for f in forced_orders) >= 1.0 / w]
    elif regime == LOCKED and out["p"] > 3:
        free = [float(out["p"])]
    _, lines, _ = harmonics(t, theta_deg, omega_e, orders=forced_orders + tuple(free))
    if regime == LOCKED and out["q"] == 1:
        free_deg = math.nan if out["p"] == 1 else abs(lines[float(out["p"])])
    elif regime == QUENCHED:
        free_deg = 0.0
    else:
        free_deg = abs(lines[free[0]]) if free and free[0] == rho else math.nan
    return dict(forced_deg=abs(lines[1.0]), free_deg=free_deg)


def _settled(prev: dict, cur: dict, rho_tol: float) -> bool:
    if prev is None or prev["regime"] != cur["regime"] or prev["q"] != cur["q"] or cur["regime"] == PLENUM:
        return False
    if cur["regime"] == QUENCHED:
        return True
    return abs(cur["rho"] - prev["rho"]) <= rho_tol


def atlas_runs(p: CraftParams, amplitudes_ft, omegas_e, speeds_kts, x0, omega_c, amplitude_c_rad,
               criterion: Criterion = Criterion(), stats: dict | None = None) -> list[dict]:
    """Runs of the craft ``p`` in regular ahead seas — amplitude ``amplitudes_ft[i]``, encounter frequency
    ``omegas_e[i]``, speed ``speeds_kts[i]``, from the state ``x0[:, i]``, against the calm-water cycle
    ``omega_c[i]``, ``amplitude_c_rad[i]`` of its speed — all integrated at once, each window by window until it
    settles (module docstring).  A wave of amplitude 0 is calm water seen at the section of ``omegas_e[i]``.

    Returns per run the keys of :func:`section_analysis` (a run that met the plenum: ``regime`` ``PLENUM``
    and NaN lines), ``rho_prev`` (the window before), ``gap_fraction`` (of the last window's samples with a gap
    open), ``converged``, ``periods`` (encounter periods integrated, ramp included) and ``status``."""
    c = criterion
    amps, we, speeds, wc, ac = (np.asarray(v, dtype=float).ravel().copy() for v in np.broadcast_arrays(
        amplitudes_ft, omegas_e, speeds_kts, omega_c, amplitude_c_rad))
    if not np.all(we > 0):
        raise ValueError("every encounter frequency must be > 0")
    n = len(amps)
    wi = waves.incident_frequencies(p, we, speeds, 180.0)[..., 0]
    sea = contact.RegularWave(amps, wi, 180.0, ramp_s=c.ramp_periods * 2 * np.pi / we, speed_kts=speeds)
    batch = ensemble.Batch(p, np.broadcast_to(np.asarray(x0, dtype=float).reshape(5, -1), (5, n)), we, sea)
    s, h = c.samples_per_period, 2 * np.pi / c.samples_per_period
    out: list[dict | None] = [None] * n
    prev: list[dict | None] = [None] * n
    periods, n_samples, reduce = 0, c.ramp_periods * s, False
    while batch.size:
        samples, tau, (tau_stop, why) = batch.advance(n_samples, h, c.tol)
        periods += n_samples // s
        keep = np.ones(batch.size, bool)
        gap = None
        if reduce:
            t = tau[:, None] / batch.rate
            gap = contact.wave_terms(p, samples[:, 0] + p.zs_ft, samples[:, 2], batch.sea, t)[2]
        for j, run in enumerate(batch.ids):
            if np.isfinite(tau_stop[j]):
                out[run] = dict(regime=PLENUM, p=0, q=0, rho=math.nan, rho_prev=math.nan, forced_deg=math.nan,
                                free_deg=math.nan, aperiodic_deg=math.nan, periodic_mismatch=math.nan,
                                curve_scatter=math.nan, gap_fraction=math.nan, converged=False,
                                periods=int(tau_stop[j] // (2 * np.pi)),
                                status=ensemble._stop_status(why[j], tau_stop[j] / batch.rate[j]),
                                section_theta_deg=np.full(c.window_periods + 1, np.nan),
                                section_rate_deg_s=np.full(c.window_periods + 1, np.nan))
                keep[j] = False
            elif reduce:
                cur = section_analysis(samples[:, 2, j], samples[:, 3, j], s, we[run], wc[run], ac[run], c)
                cur["gap_fraction"] = float(np.mean(gap[:, j] > 0))
                settled = _settled(prev[run], cur, c.rho_tol)
                if settled or periods + c.window_periods > c.max_periods:
                    out[run] = dict(cur, rho_prev=math.nan if prev[run] is None else prev[run]["rho"],
                                    converged=settled, periods=periods, status="ok")
                    keep[j] = False
                prev[run] = cur
        batch.keep(keep)
        n_samples, reduce = c.window_periods * s, True
    batch.report(stats)
    return out


def criterion_dict(c: Criterion) -> dict:
    return asdict(c)


# --- the map ---------------------------------------------------------------------------------------
#: Per-cell results of :func:`map_runs`, floats and ints, as they go into a dataset.
CELL_FLOATS = ("rho", "rho_prev", "forced_deg", "free_deg", "aperiodic_deg", "gap_fraction", "periodic_mismatch",
               "curve_scatter")
CELL_INTS = ("regime", "p", "q", "converged", "periods")


def cycles(base: CraftParams, speeds_kts) -> dict[float, tuple[float, float, np.ndarray]]:
    """Speed → (ω_c, a_c in rad, a state on the cycle) of the calm-water cycle predicted by harmonic balance about
    the exact linearisation (``regular_waves``); at a speed without one (pitch mode stable), the linear pitch
    frequency, 0 and the trim."""
    from xr3model.nonlinear import regular_waves
    out = {}
    for s in np.atleast_1d(np.asarray(speeds_kts, dtype=float)):
        p = base.replace(speed_kts=float(s))
        ex = regular_waves.exact_model(p)
        c = regular_waves.stable_cycle(ex)
        out[float(s)] = ((c.omega_rad_s, c.theta_amplitude_rad, regular_waves.on_cycle(ex, c)) if c is not None else
                         (regular_waves.pitch_frequency(p), 0.0, ex.op.state))
    return out


def grid(speeds_kts, amplitudes_ft, omega_factors) -> tuple[np.ndarray, ...]:
    """The flat cells (speed, amplitude, factor) of the map, speed slowest and factor fastest."""
    s, a, f = np.meshgrid(np.asarray(speeds_kts, float), np.asarray(amplitudes_ft, float),
                          np.asarray(omega_factors, float), indexing="ij")
    return s.ravel(), a.ravel(), f.ravel()


def map_runs(base: CraftParams, speeds_kts, amplitudes_ft, omega_factors, criterion: Criterion = Criterion(),
             cells=None, stats: dict | None = None) -> dict[str, np.ndarray]:
    """The runs of the map's ``cells`` (flat indices of :func:`grid`; default all) in one batch, each started on
    its speed's calm-water cycle (:func:`cycles`) as the wave ramps in; returns the flat index ``cell`` and
    every key of :data:`CELL_FLOATS`, :data:`CELL_INTS`, and the last window's section points."""
    s, a, f = grid(speeds_kts, amplitudes_ft, omega_factors)
    cells = np.arange(len(s)) if cells is None else np.asarray(cells, dtype=int)
    cyc = cycles(base, np.unique(s[cells])) if len(cells) else {}
    wc = np.array([cyc[v][0] for v in s[cells]])
    ac = np.array([cyc[v][1] for v in s[cells]])
    x0 = np.stack([cyc[v][2] for v in s[cells]], axis=1) if len(cells) else np.zeros((5, 0))
    runs = atlas_runs(base, a[cells], f[cells] * wc, s[cells], x0, wc, ac, criterion, stats) if len(cells) else []
    out = {"cell": cells}
    for k in CELL_FLOATS:
        out[k] = np.array([r[k] for r in runs], dtype=float)
    for k in CELL_INTS:
        out[k] = np.array([int(r[k]) for r in runs], dtype=np.int32)
    for k in ("section_theta_deg", "section_rate_deg_s"):
        out[k] = np.array([r[k] for r in runs], dtype=float).reshape(len(runs), criterion.window_periods + 1)
    return out


def predictions(base: CraftParams, speeds_kts, amplitudes_ft, omega_factors, cells=None) -> dict[str, np.ndarray]:
    """Harmonic balance at the ``cells`` (flat indices of :func:`grid`; default all; the others -1 and NaN) by
    ``regular_waves.predictions``: the forced pitch line and whether the quasi-linear model about it is stable —
    the cycle predicted entrained or quenched (a motion at ω_e) where it is, surviving beside the wave where it
    is not."""
    from xr3model.model.linear import linearize
    from xr3model.model.trim import trim
    from xr3model.nonlinear import regular_waves
    speeds = np.atleast_1d(np.asarray(speeds_kts, dtype=float))
    amps, factors = np.asarray(amplitudes_ft, float), np.asarray(omega_factors, float)
    cyc = cycles(base, speeds)
    shape = (len(speeds), len(amps), len(factors))
    stable, deg = np.full(shape, -1, np.int32), np.full(shape, np.nan)
    wanted = np.zeros(int(np.prod(shape)), bool)
    wanted[np.arange(wanted.size) if cells is None else np.asarray(cells, dtype=int)] = True
    wanted = wanted.reshape(shape)
    for i, v in enumerate(speeds):
        if not wanted[i].any():
            continue
        p = base.replace(speed_kts=float(v))
        models = (linearize(trim(p)), regular_waves.exact_model(p))
        for j, k in zip(*np.nonzero(wanted[i])):
            pr = regular_waves.predictions(p, float(amps[j]), float(factors[k] * cyc[float(v)][0]), models)
            stable[i, j, k], deg[i, j, k] = pr["df_stable"], pr["df_deg"]
    return {"hb_stable": stable, "hb_forced_deg": deg}
