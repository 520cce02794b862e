"""Time-domain runs of the linear and the non-linear model (ch. IV.B–C).

The thesis's validation case: the craft trimmed at W, then a step weight reduction W_step at t = 0,
so the craft of weight W − W_step starts from the W trim.  The linear model is run as the listing
does, as the 9-state system of Fig 4 with the initial C.G. and pitch accelerations carrying the step
and any trim residual (Z2DOT0 = RES1/M − G W_step/(W − W_step), ALFO = RES2/I_yy); the non-linear
model (ch. II) is integrated by scipy's ``solve_ivp`` from the same trim.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import xarray as xr
from scipy.integrate import solve_ivp

from xr3model.frequency import forcing
from xr3model.model import contact, forces, plenum
from xr3model.model.linear import LinearModel, linearize
from xr3model.model.trim import OperatingPoint, trim
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.series import dominant_frequency, wave_lines

#: The quantities the thesis plots in Figs 5–14.
SERIES = ("pbbar_lbf_ft2", "z2dot_ft_s2", "draft_in", "omega_deg_s", "theta_deg")


@dataclass(frozen=True)
class StepRun:
    """One step-weight run: the trim it starts from, the models' series on a common time grid."""

    op: OperatingPoint
    model: LinearModel
    time_s: np.ndarray
    linear: dict[str, np.ndarray]
    linear_minimal: dict[str, np.ndarray]
    nonlinear: dict[str, np.ndarray]


def _series(p: CraftParams, z, theta, omega, pbbar, z2dot) -> dict[str, np.ndarray]:
    return dict(pbbar_lbf_ft2=pbbar, z2dot_ft_s2=z2dot, draft_in=12.0 * (z + p.zs_ft),
                omega_deg_s=np.degrees(omega), theta_deg=np.degrees(theta))


def weight_step(p: CraftParams, wstep_lbf: float = 100.0, t_end_s: float = 3.0, dt_s: float = 0.05,
                trim_method: str = "root") -> StepRun:
    """The ch. IV.C run: trim ``p``, remove ``wstep_lbf`` at t = 0, follow both models to ``t_end_s``."""
    if not 0 < dt_s <= t_end_s:
        raise ValueError(f"dt_s={dt_s!r} must satisfy 0 < dt_s <= t_end_s={t_end_s!r}")
    if not -p.weight_lbf < wstep_lbf < p.weight_lbf:
        raise ValueError(f"wstep_lbf={wstep_lbf!r} must lie in (-weight_lbf, weight_lbf) = "
                         f"(-{p.weight_lbf:g}, {p.weight_lbf:g}) lbf")
    import control  # 0.9 s to import: only where it is used
    op = trim(p, trim_method)
    after = p.replace(weight_lbf=p.weight_lbf - wstep_lbf)       # M = (W − W_step)/G, as the listing
    lm = linearize(op, after)
    time = np.linspace(0.0, t_end_s, int(round(t_end_s / dt_s)) + 1)
    x0 = op.state
    f0 = forces.derivative(after, x0)                            # (0, z̈0, 0, α0, Ṁ_b0 = 0)

    # the thesis's way: Fig 4, unforced, the step carried by the initial accelerations
    x9 = np.array([x0[0], 0.0, f0[1], x0[2], 0.0, f0[3], op.pbbar_lbf_ft2, x0[4], f0[4]])
    y9 = control.initial_response(lm.thesis_statespace(), time, x9).outputs
    z, _, z2dot, theta, omega, _, pbbar, _, _ = y9
    linear = _series(p, z, theta, omega, pbbar, z2dot)

    # the same linear physics in the minimal state, forced by the constant f(x0)
    sys = control.ss(lm.a, f0.reshape(5, 1), lm.c, np.zeros((lm.c.shape[0], 1)))
    dy = control.forced_response(sys, time, np.ones_like(time)).outputs   # deviations from trim
    minimal = _series(p, x0[0] + dy[0], x0[2] + dy[2], dy[3], op.pbbar_lbf_ft2 + dy[5], f0[1] + dy[6])

    sol = solve_ivp(lambda t, x: forces.derivative(after, x), (0.0, t_end_s), x0, t_eval=time,
                    method="DOP853", rtol=1e-10, atol=1e-12)
    if not sol.success:
        raise RuntimeError(f"non-linear integration failed: {sol.message}")
    zn, _, thn, omn, _ = sol.y
    rates = np.array([forces.derivative(after, xi) for xi in sol.y.T])
    nonlinear = _series(p, zn, thn, omn, forces.pressure(after, sol.y), rates[:, 1])
    return StepRun(op=op, model=lm, time_s=time, linear=linear, linear_minimal=minimal, nonlinear=nonlinear)


def relative_error_pct(a, b):
    """The thesis's error, 2 (a − b)/(a + b), in percent (ch. IV.C)."""
    return 200.0 * (a - b) / (a + b)


def step_dataset(run: StepRun) -> xr.Dataset:
    """The run as a dataset on (model, time_s), with the error of ch. IV.C between the two models (linear
    against non-linear); the Loads and Motions series beside them are the thesis's (the time-validation
    chapter adds them)."""
    models = {"linear": run.linear, "nonlinear": run.nonlinear}
    ds = xr.Dataset({k: (("model", "time_s"), np.array([m[k] for m in models.values()])) for k in SERIES},
                    coords={"model": list(models), "time_s": run.time_s})
    lin, non = ds.sel(model="linear", drop=True), ds.sel(model="nonlinear", drop=True)
    for short, name in zip(("pbbar", "z2dot", "draft", "omega", "theta"), SERIES):
        ds[f"err_nl_{short}_pct"] = relative_error_pct(lin[name], non[name])
    return ds


@dataclass(frozen=True)
class WaveRun:
    """A run of the non-linear model in a regular sea, and the window of whole periods to analyse."""

    op: OperatingPoint
    omega_e: float
    time_s: np.ndarray
    state: np.ndarray            # (5, time) on forces.STATE
    pbbar_lbf_ft2: np.ndarray
    gap_area_ft2: np.ndarray
    window: np.ndarray           # bool over time: the last analysis_periods whole encounter periods
    status: str                  # "ok", or why the run stopped early (the plenum met the water)


def forced_state(lm: LinearModel, sea, a: np.ndarray | None = None) -> np.ndarray:
    """Complex state amplitudes (z, ż, θ, ω, M_b) of the periodic response to ``sea`` of the linear
    model (or of state matrix ``a``, e.g. the exact Jacobian), forced as the non-linear model is in that sea
    (``forcing.sea_forcing``)."""
    b = forcing.sea_forcing(lm, sea)
    return np.linalg.solve(1j * sea.omega_e(lm.op.params) * np.eye(5) - (lm.a if a is None else a), b)


def wave_run(p: CraftParams, sea, *, settle_periods: int = 30, analysis_periods: int = 20,
             samples_per_period: int = 48, ramp_periods: int = 10, rtol: float = 1e-8) -> WaveRun:
    """Integrate the non-linear model from trim in ``sea`` (``contact.RegularWave``), its amplitude
    ramped in over ``ramp_periods``, for settle + analysis whole encounter periods (solve_ivp, DOP853).

    The model holds while the plenum keeps a volume; a run in which the waves would fill it (V_b below
    5 % of V_n, wave–plenum contact, outside ch. II) stops there and says so in ``status``.
    """
    for name, v in (("settle_periods", settle_periods), ("analysis_periods", analysis_periods),
                    ("samples_per_period", samples_per_period), ("ramp_periods", ramp_periods)):
        if int(v) != v or v < 1:
            raise ValueError(f"{name}={v!r} must be a whole number >= 1")
    if ramp_periods > settle_periods:
        raise ValueError(f"ramp_periods={ramp_periods} must not exceed settle_periods={settle_periods}")
    op = trim(p)
    we = sea.omega_e(p)
    if not we > 0:
        raise ValueError(f"the wave's encounter frequency is {we:.3g} rad/s: wave_run needs omega_e > 0")
    period = 2 * np.pi / we
    sea = dataclasses.replace(sea, ramp_s=ramp_periods * period)
    n_per = settle_periods + analysis_periods
    time = np.linspace(0.0, n_per * period, n_per * samples_per_period + 1)

    def plenum_contact(t, x):
        return plenum.clearance(p, x[0] + p.zs_ft, x[2], contact.hull_terms(p, sea, t)[0])
    plenum_contact.terminal = True

    sol = solve_ivp(lambda t, x: forces.derivative(p, x, sea=sea, t_s=t), (0.0, time[-1]), op.state, t_eval=time,
                    method="DOP853", rtol=rtol, atol=1e-10, events=plenum_contact)
    if sol.status == 1:
        status = f"plenum contact at t = {sol.t_events[0][0]:.2f} s"
    elif not sol.success:
        raise RuntimeError(f"non-linear integration in waves failed: {sol.message}")
    else:
        status = "ok"
    gap = np.array([contact.wave_terms(p, xi[0] + p.zs_ft, xi[2], sea, ti)[2] for ti, xi in zip(sol.t, sol.y.T)])
    return WaveRun(op=op, omega_e=we, time_s=sol.t, state=sol.y, pbbar_lbf_ft2=forces.pressure(p, sol.y, sea, sol.t),
                   gap_area_ft2=gap, window=sol.t >= settle_periods * period - 1e-9, status=status)


def free_oscillation(p: CraftParams, x0: np.ndarray, duration_s: float = 80.0, analysis_s: float = 30.0):
    """Calm-water run from ``x0``; returns (pitch amplitude deg, dominant frequency rad/s, min bow
    immersion ft) over the last ``analysis_s`` — the self-excited pitch cycle where the linear pitch
    mode is unstable."""
    if not 0 < analysis_s < duration_s:
        raise ValueError(f"analysis_s={analysis_s!r} must lie in (0, duration_s={duration_s!r})")
    time = np.arange(0.0, duration_s + 1e-9, 0.02)
    sol = solve_ivp(lambda t, x: forces.derivative(p, x), (0.0, duration_s), x0, t_eval=time, method="DOP853",
                    rtol=1e-8, atol=1e-10)
    if not sol.success:
        raise RuntimeError(f"calm-water integration failed: {sol.message}")
    m = sol.t >= duration_s - analysis_s
    theta = np.degrees(sol.y[2][m])
    bow, _ = forces.end_drafts(p, sol.y[0][m] + p.zs_ft, sol.y[2][m])
    return float((theta.max() - theta.min()) / 2), dominant_frequency(sol.t[m], theta), float(bow.min())


def wave_point(p: CraftParams, amplitude_ft: float, omega_e: float, settle_periods: int, analysis_periods: int,
               samples_per_period: int) -> dict:
    """One run of the non-linear model in regular ahead seas, reduced to its spectral lines: the forced
    pitch amplitude at ω_e and its sub- and super-harmonics (harmonic fit), and what is left — the
    self-excited part — by its dominant frequency and amplitude (√2 × rms)."""
    wi = float(waves.incident_frequencies(p, omega_e, p.speed_kts, 180.0)[0])
    run = wave_run(p, contact.RegularWave(amplitude_ft, wi, 180.0), settle_periods=settle_periods,
                   analysis_periods=analysis_periods, samples_per_period=samples_per_period)
    out = dict(status=run.status, omega_i=wi)
    if run.status != "ok":
        return out
    w = run.window
    out.update(wave_lines(run.time_s[w], np.degrees(run.state[2][w]), run.state[0][w], run.gap_area_ft2[w], omega_e))
    return out
