"""Many runs of the non-linear model (ch. II, with the hull–wave contact of ``contact.py``) at once, each
integrated until it has settled by a criterion rather than for a fixed number of periods.

A batch is the runs of one craft (one :class:`CraftParams` but for the speed), in regular ahead seas
of their own amplitude, encounter frequency and speed, or in calm water from their own start.  Their
states stack as x of shape (5, N) and ``forces.derivative`` evaluates all N at once: ``contact.wave_terms``
and a batch ``contact.RegularWave`` (array amplitude, frequency, ramp and speed) broadcast over that
trailing batch axis, and the speed of each run enters the planing and fin loads (``forces.loads``).
A batched call costs about the same for 12 runs as for 36 (273 and 290 µs, against 101 µs for one run
alone), so the describing-function chapter's 36 runs at three speeds go in one batch rather than one
batch per speed: on its default grid held to 110 periods that took 0.44 of the CPU time of the three
batches (``benchmarks/nonlinear_waves.py``).

Each run in a wave is integrated in its own encounter phase τ = ω_e t, dx/dτ = f(x, τ/ω_e)/ω_e, so all
runs' whole encounter periods end at the same τ and the samples the harmonic fit needs fall at the
same phases, on step points (no interpolation).  In calm water τ = t.

Integrator: an embedded Runge–Kutta pair, Dormand–Prince 5(4) (the tableau of scipy's ``RK45``),
written out here because no scipy integrator does what a batch needs: each run its own step size, set
by its own error (``solve_ivp`` on the stacked 5N system would take one step for all and an RMS error
over all runs, letting one run's error dilute among N), one call evaluating every run's stage at that
run's own phase; steps clipped to land on every sample phase (the samples are step points, not
interpolated), a run through its window's samples waiting for the others; and a run frozen the moment
its plenum meets the water while the others go on (``solve_ivp`` has one terminal event for the whole
system).  Only the runs still stepping are evaluated: a run through its window's samples, or frozen, waits
at no cost (before, every run was evaluated at every batch step, a waiting one with a zero step: on the
locking atlas's batches, where one stiff gapping run takes 150–250 steps a period and most take 30–60, that
was most of the right-hand-side work).  A run thus takes the steps it would take alone, whatever batch it is in: its lines do not
depend on the other runs (to rounding, 1e-8 or better; one run alone is the scalar path to the last bit),
and a batch takes as many steps as its most demanding run, not the union of every run's (on the default
grid at 110 periods, 14 473 steps against 13 777 for the 10-kt runs alone, where one step for the
batch, set by its worst run, took 18 081).  "To rounding" is all a batch promises: where a run's motion is
sensitive to its start (an irregular run, or a transient that wanders near the plenum limit), rounding
differences of 1e-12 between batch compositions grow (to 1e-9 in a period and a half on a 20-kt run at 0.3 ω_c
in the locking atlas) and such a run's outcome can depend on the batch it ran in; the same batch gives the same
bits.  The error is scaled by ``tol`` × (|x| + 1 ft, 1 ft/s,
0.1 rad, 1 rad/s, 1 slug).
Measured on the default grid's runs:

* the right-hand side is only piecewise smooth — sidewall and seal contact and the gap leak switch on
  through max(0, ·) at 81 hull stations — and stiff while a gap is open (the leak through 12 ft² of
  gap at 30 kts puts the plenum's own time constant near 3 ms).  A fixed-step RK4 at 96 steps a period
  was 0.36 % off the reference on the forced pitch of such a run (0.07 % at 192: second order, from the
  kinks) and at 48 steps a period fell onto another response branch; the adaptive pair spends its
  steps where the gaps are (from one a sample, 24 a period, to 200) and at ``tol`` 1e-5 is within 3e-5 of the forced and
  0.001° of the self-excited amplitudes after 70 periods, 0.22 % on a 15-period transient with a
  1.99° self-excited part (``tol`` 1e-6: 0.01 %, for 1.5 × the steps);
* DOP853 one run at a time (``simulate.wave_run``, rtol 1e-8) spends 670–2100 evaluations a period
  where the pair at ``tol`` 1e-5 spends 140–430 on the same single runs, and scipy's LSODA on the
  stacked 12-run system (banded Jacobian) needed 4 × the pair's right-hand-side calls over 40 periods
  at 30 kts; and one batched call serves all the runs of a speed for about twice the Python overhead
  of one scalar call (``benchmarks/nonlinear_waves.py``).

Convergence: after the ramp the run is cut into windows of ``analysis_periods`` encounter periods, each
reduced as ``simulate.wave_point`` reduces its window (``analysis.wave_lines``); a run has settled when
its forced and its self-excited pitch amplitudes each changed between the last two windows by at most
``rel_change`` (2 %) of the larger of the two or ``floor_deg`` (0.01°), whichever is larger — the
floor lets a vanishing self-excited part settle — and neither grew by more than ``rel_change`` while
above floor_deg/10, so that a self-excited oscillation just setting in is not taken for a settled
small one.  A settled run stops; one that has not settled by ``max_periods`` (ramp included) is
returned with its last window and ``converged = False``.  Calm-water runs (:func:`limit_cycles`) settle
the same way on the pitch amplitude (max − min)/2 of windows of ``window_s``.

Where a strong self-excited part runs beside a weak forced line (20 and 30 kts off resonance), a fit of
the harmonics of ω_e alone leaks the self-excited line into the forced one (by tens of percent, with a
phase that changes from window to window), so ``analysis.wave_lines`` fits the self-excited line at its
own frequency together with them (``analysis.self_excited_line``): the forced estimate then holds to
about 1 % from window to window.  A run starts at trim unless given ``x0`` (``nonlinear_waves.experiment``
starts runs whose self-excited part is predicted to survive on the calm-water cycle).

The model holds while the plenum keeps a volume: a run whose V_b falls below 5 % of V_n (the wave
reaches the plenum roof, outside ch. II) is frozen at the step where that happens — the crossing time
interpolated linearly within the step — and leaves the batch; the others go on.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.integrate import RK23, RK45

from xr3model.model import contact, forces, plenum
from xr3model.model.trim import trim
from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.sea import waves
from xr3model.series import dominant_frequency, wave_lines

#: Embedded Runge–Kutta pairs (FSAL), their tableaux taken from scipy: Bogacki–Shampine 3(2) and
#: Dormand–Prince 5(4).
METHODS = {"RK23": RK23, "RK45": RK45}
#: Magnitudes added to |x| in the error scale: ft, ft/s, rad, rad/s, slug (M_b ≈ 0.58 slug at trim).
_SCALE = np.array([1.0, 1.0, 0.1, 1.0, 1.0])[:, None]
_SAFETY, _SHRINK, _GROW, _H_MIN = 0.9, 0.2, 5.0, 1e-6
#: Default local error tolerance of the integrator (relative, on |x| + the magnitudes above).
TOL = 1e-5

#: The amplitudes (deg) whose change decides that a run in waves has settled.
SETTLE_KEYS = ("forced_deg", "free_deg")
#: Keys of a run in waves, as ``simulate.wave_point`` returns them, and the two this module adds.
WAVE_KEYS = ("status", "omega_i", "forced_deg", "half_deg", "second_deg", "free_deg", "free_rad_s", "heave_ft",
             "gap_max_ft2", "gap_fraction", "converged", "periods")


class Batch:
    """Runs of one craft ``p``: states ``x`` (5, n), each run's clock rate dτ/dt (ω_e in a wave, 1 in
    calm water) and its wave (a batch ``RegularWave``, or None; its ``speed_kts``, if set, the speed of
    each run in place of ``p``'s), stepped together in τ.

    ``ids`` numbers the runs as the caller gave them; ``evaluations`` counts run-states evaluated
    (a batched call of n states counts n), ``calls`` the calls of ``forces.derivative`` and ``steps`` the
    batch's steps (each a step, accepted or not, of every run still stepping)."""

    def __init__(self, p: CraftParams, x0: np.ndarray, rate: np.ndarray, sea: contact.RegularWave | None,
                 method: str = "RK45"):
        if method not in METHODS:
            raise ValueError(f"method={method!r}: valid are {', '.join(METHODS)}")
        self.method = method
        self.p, self.x, self.rate, self.sea = p, np.array(x0, dtype=float), np.asarray(rate, dtype=float), sea
        if self.x.ndim != 2 or self.x.shape[0] != 5 or self.rate.shape != (self.x.shape[1],):
            raise ValueError(f"states of shape {self.x.shape} and rates of shape {self.rate.shape}: need (5, n) and (n,)")
        self.ids = np.arange(self.x.shape[1])
        self.samples = 0                   # sample intervals integrated: τ = samples × h_sample
        self.h = np.full(self.x.shape[1], np.inf)   # each run's next proposed step (first: one sample)
        self.steps = 0                     # batch steps (see the class docstring)
        self.evaluations = 0
        self.calls = 0
        self._subset = None                # the rates, wave and speeds of the runs stepping (_columns)

    @property
    def size(self) -> int:
        return self.x.shape[1]

    def rate_of_change(self, tau: np.ndarray, x: np.ndarray, cols: np.ndarray | None = None) -> np.ndarray:
        """dx/dτ = f(x, t = τ/rate)/rate for the runs ``cols`` (default every run; ``x`` and ``tau`` are theirs)
        at their own phases τ (``forces.derivative`` on the stacked states; one run alone — a calm-water cycle,
        the last run stepping — as a plain state: 85 µs a call where a batch of one took 212 µs)."""
        self.evaluations += x.shape[1]
        self.calls += 1
        rate, sea, speed = self._columns(cols)
        if x.shape[1] == 1:
            return forces.derivative(self.p, x[:, 0], sea=self._scalar(sea), t_s=float(tau[0]) / float(rate[0]),
                                     speed_ft_s=None if speed is None else float(speed[0]))[:, None] / rate
        return forces.derivative(self.p, x, sea=sea, t_s=tau / rate, speed_ft_s=speed) / rate

    def _columns(self, cols):
        """(rates, wave, speeds) of the runs ``cols`` (None: all), the wave of a subset kept until the subset
        changes (within :meth:`advance` the stepping runs only ever shrink, so it is made once per change)."""
        if cols is None:
            return self.rate, self.sea, self.speed_ft_s
        key = len(cols)
        if self._subset is None or self._subset[0] != key:
            sea = None if self.sea is None else _take(self.sea, cols)
            speed = self.speed_ft_s
            self._subset = (key, (self.rate[cols], sea, None if speed is None else speed[cols]))
        return self._subset[1]

    @staticmethod
    def _scalar(sea):
        """A batch wave of one run as a scalar wave."""
        if sea is None:
            return None
        return dataclasses.replace(sea, amplitude_ft=float(sea.amplitude_ft[0]), omega_i=float(sea.omega_i[0]),
                                   ramp_s=float(sea.ramp_s[0]),
                                   speed_kts=None if sea.speed_kts is None else float(sea.speed_kts[0]))

    @property
    def speed_ft_s(self) -> np.ndarray | None:
        """Each run's speed (ft/s) from its wave's ``speed_kts``; None where the runs go at ``p``'s."""
        if self.sea is None or self.sea.speed_kts is None:
            return None
        return FPS_PER_KNOT * np.asarray(self.sea.speed_kts, dtype=float)

    def clearance(self, tau: np.ndarray, x: np.ndarray, cols: np.ndarray | None = None) -> np.ndarray:
        """``plenum.clearance`` (ft³) of the runs ``cols`` (default all) at their phases ``tau``: the model holds
        while it is positive."""
        rate, sea, _ = self._columns(cols)
        cushion = contact.hull_terms(self.p, sea, tau / rate)[0]
        return plenum.clearance(self.p, x[0] + self.p.zs_ft, x[2], cushion)

    def report(self, stats: dict | None) -> None:
        """Add this batch's ``evaluations``, ``calls`` and ``steps`` to ``stats`` (if not None)."""
        for key in ("evaluations", "calls", "steps") if stats is not None else ():
            stats[key] = stats.get(key, 0) + getattr(self, key)

    def keep(self, mask: np.ndarray) -> None:
        """Drop the runs where ``mask`` is False."""
        self.x, self.rate, self.ids, self.h, self._subset = self.x[:, mask], self.rate[mask], self.ids[mask], self.h[mask], None
        if self.sea is not None:
            self.sea = _take(self.sea, mask)

    def advance(self, n_samples: int, h_sample: float, tol: float):
        """Integrate over n_samples sample intervals of h_sample in τ, each run with its own adaptive steps
        (module docstring).

        Returns (samples, tau, stopped): the states (n_samples + 1, 5, n) at the sample phases ``tau``
        (the first the state on entry), and per run the τ at which it was frozen (NaN: it was not) with
        why — ``"plenum"`` (V_b fell below 5 % of V_n; τ interpolated linearly in the step) or
        ``"non-finite"``.  A frozen run keeps its last valid state to the end of the call."""
        n = self.size
        samples = np.empty((n_samples + 1, 5, n))
        samples[0] = self.x
        tau_stop, why = np.full(n, np.nan), np.full(n, "", dtype=object)
        frozen = np.zeros(n, bool)
        reached = np.zeros(n, int)                          # sample phases each run has landed on
        rk = METHODS[self.method]
        a, b, c, e, last = rk.A, rk.B, rk.C, rk.E, rk.n_stages
        exponent = -1.0 / (rk.error_estimator_order + 1)
        k = np.empty((last + 1, 5, n))
        first = self.samples * h_sample
        tau = np.full(n, first)
        self._subset = None
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            k[last] = self.rate_of_change(tau, self.x)
            g0 = self.clearance(tau, self.x)
            count = n
            while (stepping := ~frozen & (reached < n_samples)).any():
                # only the runs still stepping are evaluated: a run through its window's samples, or frozen,
                # waits without costing a state evaluation (the set only shrinks within a call)
                act = np.flatnonzero(stepping)
                cols = None if len(act) == n else act
                if len(act) != count:
                    count, self._subset = len(act), None
                x, tau_a, h_prev = self.x[:, act], tau[act], self.h[act]
                target = first + (reached[act] + 1) * h_sample
                h = np.minimum(h_prev, target - tau_a)
                ka = np.empty((last + 1, 5, len(act)))
                ka[0] = k[last][:, act]
                for s in range(1, last):
                    dx = (a[s, :s] @ ka[:s].reshape(s, -1)).reshape(x.shape)
                    ka[s] = self.rate_of_change(tau_a + c[s] * h, x + h * dx, cols)
                x1 = x + h * (b @ ka[:last].reshape(last, -1)).reshape(x.shape)
                ka[last] = self.rate_of_change(tau_a + h, x1, cols)
                scale = tol * (_SCALE + np.maximum(np.abs(x), np.abs(x1)))
                err = np.sqrt(np.mean((h * (e @ ka.reshape(last + 1, -1)).reshape(x.shape) / scale) ** 2, axis=0))
                g1 = self.clearance(tau_a + h, x1, cols)
                g0a = g0[act]
                bad = ~(np.all(np.isfinite(x1), axis=0) & np.isfinite(err))
                shorter = bad & (h > _H_MIN * h_sample)     # a stage left the model (V_b ≤ 0): a shorter step
                hit = ~bad & (g1 <= 0)
                factor = np.where(err > 0, _SAFETY * err ** exponent, _GROW)
                rejected = ~bad & ~hit & (err > 1)
                stop_bad = bad & ~shorter
                tau_stop[act[stop_bad]], why[act[stop_bad]] = tau_a[stop_bad], "non-finite"
                tau_stop[act[hit]] = (tau_a + h * g0a / (g0a - g1))[hit]
                why[act[hit]] = "plenum"
                frozen[act] |= stop_bad | hit
                accepted = ~bad & ~hit & ~rejected
                grown = h * np.minimum(_GROW, factor)
                self.h[act] = np.select([shorter, rejected, accepted & (h < h_prev), accepted],
                                        [h / 4, h * np.maximum(_SHRINK, factor), np.maximum(h_prev, grown), grown], h_prev)
                self.x[:, act] = np.where(accepted, x1, x)
                g0[act] = np.where(accepted, g1, g0a)
                k[last][:, act] = np.where(accepted, ka[last], ka[0])  # FSAL: a run not moved keeps its derivative
                landed = accepted & (h == target - tau_a)
                tau[act] = np.where(landed, target, np.where(accepted, tau_a + h, tau_a))
                done = act[landed]
                samples[reached[done] + 1, :, done] = self.x[:, done].T
                reached[done] += 1
                self.steps += 1
        self._subset = None
        for j in np.flatnonzero(frozen):                    # a frozen run holds its last valid state
            samples[reached[j] + 1:, :, j] = self.x[:, j]
        self.samples += n_samples
        return samples, first + h_sample * np.arange(n_samples + 1), (tau_stop, why)


def _take(sea: contact.RegularWave, which) -> contact.RegularWave:
    """The batch wave of the runs ``which`` (a mask or indices)."""
    speed = None if sea.speed_kts is None else sea.speed_kts[which]
    return dataclasses.replace(sea, amplitude_ft=sea.amplitude_ft[which], omega_i=sea.omega_i[which],
                               ramp_s=sea.ramp_s[which], speed_kts=speed)


def _stop_status(why: str, t_s: float) -> str:
    if why == "plenum":
        return f"plenum contact at t = {t_s:.2f} s"
    return f"integration failed (non-finite state) at t = {t_s:.2f} s"


def _settled(prev: dict, cur: dict, keys, rel_change: float, floor: float) -> bool:
    """Every ``keys`` value changed by at most max(rel_change × the larger, floor) from ``prev`` to ``cur``,
    and none grew by more than rel_change unless it is still below floor/10: a line growing from a small
    start (a self-excited oscillation setting in) has not settled, however small it still is."""
    for k in keys:
        a, b = abs(prev[k]), abs(cur[k])
        if abs(b - a) > max(rel_change * max(a, b), floor) or (b > (1 + rel_change) * a and b > floor / 10):
            return False
    return True


def _check_criterion(rel_change: float, floor_deg: float, tol: float):
    if not (rel_change > 0 and floor_deg >= 0 and 0 < tol < 1):
        raise ValueError(f"rel_change={rel_change!r} must be > 0, floor_deg={floor_deg!r} >= 0 and tol={tol!r} in (0, 1)")


def _check_whole(**values):
    for name, v in values.items():
        if int(v) != v or v < 1:
            raise ValueError(f"{name}={v!r} must be a whole number >= 1")


def wave_runs(p: CraftParams, amplitudes_ft, omegas_e, *, speeds_kts=None, analysis_periods: int = 20,
              samples_per_period: int = 24, ramp_periods: int = 10, max_periods: int = 300, rel_change: float = 0.02,
              floor_deg: float = 0.01, tol: float = TOL, method: str = "RK45", stats: dict | None = None,
              history: list | None = None, x0=None) -> list[dict]:
    """Runs of the craft ``p`` at speeds ``speeds_kts[i]`` (default ``p.speed_kts`` for all) in regular ahead
    seas (amplitude ``amplitudes_ft[i]``, encounter frequency ``omegas_e[i]``) from ``x0`` (a state (5,)
    for every run, or (5, n); default each speed's trim), each ramped in over ``ramp_periods`` and then
    integrated window by window of ``analysis_periods`` encounter periods until it settles (module
    docstring).

    Returns, per run, the keys of ``simulate.wave_point`` (``status``, ``omega_i`` and the lines of
    ``analysis.wave_lines`` over the last window; only the first two when the run stopped early) and
    ``converged`` (bool) and ``periods``: the settle periods before the last window (for a stopped run,
    the whole periods it ran).  ``tol``: the integrator's local error tolerance, ``method`` its pair
    (``METHODS``); ``stats``, if given, accumulates ``evaluations`` (run-states evaluated), ``calls``
    and ``steps``; ``history``, if given, gets one list per run of its windows' (end period,
    forced_deg, free_deg).
    """
    _check_whole(analysis_periods=analysis_periods, samples_per_period=samples_per_period,
                 ramp_periods=ramp_periods, max_periods=max_periods)
    if max_periods < ramp_periods + 2 * analysis_periods:
        raise ValueError(f"max_periods={max_periods} leaves less than two analysis windows after the ramp "
                         f"({ramp_periods} + 2 × {analysis_periods} periods)")
    _check_criterion(rel_change, floor_deg, tol)
    amps, we, speeds = (v.ravel().copy() for v in np.broadcast_arrays(
        np.asarray(amplitudes_ft, dtype=float), np.asarray(omegas_e, dtype=float),
        np.asarray(p.speed_kts if speeds_kts is None else speeds_kts, dtype=float)))
    if not np.all(we > 0):
        raise ValueError(f"omegas_e={omegas_e!r}: every encounter frequency must be > 0")
    wi = waves.incident_frequencies(p, we, speeds, 180.0)[..., 0]
    sea = contact.RegularWave(amps, wi, 180.0, ramp_s=ramp_periods * 2 * np.pi / we,
                              speed_kts=None if speeds_kts is None else speeds)
    n = len(amps)
    if x0 is None:
        at = {s: trim(p.replace(speed_kts=float(s))).state for s in np.unique(speeds)}
        initial = np.stack([at[s] for s in speeds], axis=1)
    else:
        initial = np.asarray(x0, dtype=float)
    batch = Batch(p, np.broadcast_to(initial.reshape(5, -1), (5, n)), we, sea, method)
    if history is not None:
        history[:] = [[] for _ in range(n)]
    h = 2 * np.pi / samples_per_period
    out: list[dict | None] = [None] * n
    prev: list[dict | None] = [None] * n
    periods = 0                                         # whole periods integrated
    n_window = analysis_periods * samples_per_period
    n_samples, reduce = ramp_periods * samples_per_period, False       # first the ramp, not analysed
    while batch.size:
        samples, tau, (tau_stop, why) = batch.advance(n_samples, h, tol)
        start = periods
        periods += n_samples // samples_per_period
        keep = np.ones(batch.size, bool)
        stopped = np.isfinite(tau_stop)
        lines = _window_lines(batch, samples, tau) if reduce and not stopped.all() else None
        for j, run in enumerate(batch.ids):
            if stopped[j]:
                out[run] = dict(status=_stop_status(why[j], tau_stop[j] / batch.rate[j]), omega_i=float(wi[run]),
                                converged=False, periods=int(tau_stop[j] // (2 * np.pi)))
                keep[j] = False
            elif lines is not None:
                if history is not None:
                    history[run].append((periods, lines[j]["forced_deg"], lines[j]["free_deg"]))
                settled = prev[run] is not None and _settled(prev[run], lines[j], SETTLE_KEYS, rel_change, floor_deg)
                if settled or periods + analysis_periods > max_periods:
                    out[run] = dict(status="ok", omega_i=float(wi[run]), **lines[j], converged=settled, periods=start)
                    keep[j] = False
                prev[run] = lines[j]
        batch.keep(keep)
        n_samples, reduce = n_window, True
    batch.report(stats)
    return out


def _window_lines(batch: Batch, samples: np.ndarray, tau: np.ndarray) -> list[dict]:
    """``analysis.wave_lines`` of every run over the window ``samples`` (each run on its own clock)."""
    p = batch.p
    t = tau[:, None] / batch.rate                                        # (samples, n) seconds
    gap = contact.wave_terms(p, samples[:, 0] + p.zs_ft, samples[:, 2], batch.sea, t)[2]
    return [wave_lines(t[:, j], np.degrees(samples[:, 2, j]), samples[:, 0, j], gap[:, j], float(batch.rate[j]))
            for j in range(batch.size)]


def limit_cycles(p: CraftParams, x0, *, window_s: float = 30.0, sample_s: float = 0.02, max_s: float = 600.0,
                 rel_change: float = 0.02, floor_deg: float = 0.01, tol: float = TOL,
                 stats: dict | None = None) -> list[dict]:
    """Calm-water runs of the non-linear model from the states ``x0`` (5, n) (or one state (5,)), window
    by window of ``window_s`` until the pitch amplitude (max − min)/2 of the last two windows agrees
    within max(rel_change × the larger, floor_deg) — the self-excited pitch cycle where the linear pitch mode
    is unstable.  Each window is reduced as ``simulate.free_oscillation`` reduces its last ``analysis_s``.

    Returns per run ``status``, ``amplitude_deg``, ``omega_rad_s`` (dominant frequency), ``min_bow_ft``
    (least bow immersion), ``converged`` and ``duration_s`` (the end of the last window).
    """
    _check_criterion(rel_change, floor_deg, tol)
    n_window = int(round(window_s / sample_s))
    if not (sample_s > 0 and window_s > 0 and abs(n_window * sample_s - window_s) < 1e-9 * window_s):
        raise ValueError(f"window_s={window_s!r} must be a positive whole number of sample_s={sample_s!r}")
    if max_s < 2 * window_s:
        raise ValueError(f"max_s={max_s!r} leaves less than two windows of {window_s!r} s")
    x0 = np.asarray(x0, dtype=float)
    x0 = x0[:, None] if x0.ndim == 1 else x0
    batch = Batch(p, x0, np.ones(x0.shape[1]), None)
    out: list[dict | None] = [None] * batch.size
    prev: list[float | None] = [None] * batch.size
    windows = 0
    while batch.size:
        samples, t, (t_stop, why) = batch.advance(n_window, sample_s, tol)
        windows += 1
        end = windows * window_s
        keep = np.ones(batch.size, bool)
        for j, run in enumerate(batch.ids):
            if np.isfinite(t_stop[j]):
                out[run] = dict(status=_stop_status(why[j], t_stop[j]), converged=False, duration_s=float(t_stop[j]))
                keep[j] = False
                continue
            theta = np.degrees(samples[:, 2, j])
            amp = float((theta.max() - theta.min()) / 2)
            settled = prev[run] is not None and _settled(dict(a=prev[run]), dict(a=amp), ("a",), rel_change, floor_deg)
            if settled or end + window_s > max_s + 1e-9:
                bow, _ = forces.end_drafts(p, samples[:, 0, j] + p.zs_ft, samples[:, 2, j])
                out[run] = dict(status="ok", amplitude_deg=amp, omega_rad_s=dominant_frequency(t, theta),
                                min_bow_ft=float(bow.min()), converged=settled, duration_s=end)
                keep[j] = False
            prev[run] = amp
        batch.keep(keep)
    batch.report(stats)
    return out
