"""The non-linear model in regular waves beside the linear and describing-function predictions.

:func:`experiment` runs the non-linear model (``ensemble.wave_runs``: all runs integrated together as one
batch, each until it settles) over speed × wave amplitude × encounter frequency, and sets beside each
run the linear response of
the thesis's model (with the seal contact forcing the non-linear model has) and the harmonic-balance
solution of :func:`gapping.forced` about the exact linearisation; :func:`calm_water` compares
the predicted self-excited pitch cycle in calm water with simulation.  Frequencies are given as
multiples of each speed's linear pitch frequency, so every speed is sampled across its resonance.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import xarray as xr

from xr3model.model import contact
from xr3model.model.linear import linearize, numerical_jacobian
from xr3model.model.trim import trim
from xr3model.nonlinear import gapping
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.timedomain import ensemble
from xr3model.timedomain.simulate import forced_state

#: Where the wave runs start (:func:`experiment`).
START = ("predicted", "cycle", "trim")
SIM_KEYS = ("forced_deg", "half_deg", "second_deg", "free_deg", "free_rad_s", "heave_ft", "gap_max_ft2", "gap_fraction")


def exact_model(p: CraftParams):
    """The linear model with its A replaced by the numerical Jacobian of the non-linear model, the base
    of the describing-function predictions for that model."""
    lm = linearize(trim(p))
    return dataclasses.replace(lm, a=numerical_jacobian(p, lm.op.state))


def pitch_frequency(p: CraftParams) -> float:
    return float({m.name: m for m in linearize(trim(p)).modes()}["pitch"].omega_n_rad_s)


def predictions(p: CraftParams, amplitude_ft: float, omega_e: float, models=None) -> dict:
    """Linear (thesis model) and describing-function pitch amplitudes (deg) of the forced line;
    ``models``: (the linear model, :func:`exact_model`) of ``p`` when the caller has them."""
    wi = float(waves.incident_frequencies(p, omega_e, p.speed_kts, 180.0)[0])
    sea = contact.RegularWave(amplitude_ft, wi, 180.0)
    lm, ex = models or (linearize(trim(p)), exact_model(p))
    linear = forced_state(lm, sea)
    f, eta_bow = gapping.wave_forcing(ex, sea)
    df = gapping.forced(ex, f, eta_bow, omega_e)
    # a second solution, if any, from a start 20 times larger: two different answers would mean a jump
    high = gapping.forced(ex, f, eta_bow, omega_e, start=20 * df.state)
    return dict(linear_deg=float(np.degrees(abs(linear[2]))), df_deg=float(np.degrees(df.theta_amplitude_rad)),
                df_high_deg=float(np.degrees(high.theta_amplitude_rad)) if high.converged else float("nan"),
                df_stable=int(df.stable), df_converged=int(df.converged), df_gap_input_ft=df.gap_input_amplitude_ft)


def experiment(base: CraftParams, speeds_kts, amplitudes_ft, omega_factors, *, analysis_periods: int = 20,
               samples_per_period: int = 24, max_periods: int = 300, rel_change: float = 0.02,
               start: str = "predicted") -> xr.Dataset:
    """Simulations (``ensemble.wave_runs``: every run integrated together in one batch, each until its
    forced and self-excited pitch lines change by less than ``rel_change`` between two analysis windows,
    or ``max_periods``) and predictions over (speed_kts, amplitude_ft, omega_factor).

    ``start`` (:data:`START`): where each run starts.  ``"predicted"`` starts it where the harmonic balance
    says it ends: on the predicted calm-water cycle (:func:`on_cycle`) where the forced solution leaves
    the pitch mode unstable (``df_stable`` = 0: the self-excited part survives the wave), at trim where
    it is stable (the wave quenches the cycle); ``"cycle"`` starts every run on the cycle wherever the
    calm-water pitch mode is unstable; ``"trim"`` starts every run at trim, from where a surviving
    self-excited part grows at the mode's own small rate (at 20 kts from 0.01° to 3° in about 90
    encounter periods) and a quenched cycle started on decays at its own (at 10 kts by about 17 % every
    20 periods).  The start is meant to decide only how long a run takes to settle; on the default grid
    the forced lines of the two starts agree to well under the criterion, and a self-excited part that
    drifts slowly can pass the criterion from both sides a few percent apart (``benchmarks/nonlinear_waves.py``
    prints both, run by run)."""
    if start not in START:
        raise ValueError(f"start={start!r}: valid are {', '.join(START)}")
    speeds, amps, factors = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (speeds_kts, amplitudes_ft, omega_factors))
    if np.any(amps <= 0) or np.any(factors <= 0):
        raise ValueError("amplitudes_ft and omega_factors must be > 0")
    params = {s: base.replace(speed_kts=float(s)) for s in speeds}
    wp = {s: pitch_frequency(params[s]) for s in speeds}
    a, f = (g.ravel() for g in np.meshgrid(amps, factors, indexing="ij"))
    shape = (len(speeds), len(amps), len(factors))
    data = {k: np.full(shape, np.nan) for k in SIM_KEYS + ("linear_deg", "df_deg", "df_high_deg", "df_gap_input_ft")}
    data.update(df_stable=np.zeros(shape, np.int8), df_converged=np.zeros(shape, np.int8),
                sim_ok=np.zeros(shape, np.int8), sim_converged=np.zeros(shape, np.int8),
                sim_periods=np.zeros(shape, np.int32), sim_start_cycle=np.zeros(shape, np.int8))
    omega_e = np.stack([np.reshape(f * wp[s], shape[1:]) for s in speeds])
    x0 = []
    for i, s in enumerate(speeds):
        lm, ex = models = linearize(trim(params[s])), exact_model(params[s])
        for j in range(len(a)):
            idx = (i,) + np.unravel_index(j, shape[1:])
            for k, v in predictions(params[s], float(a[j]), float(omega_e[idx]), models).items():
                data[k][idx] = v
        c = stable_cycle(ex) if start != "trim" else None
        on = np.zeros(len(a), bool) if c is None else \
            np.ones(len(a), bool) if start == "cycle" else data["df_stable"][i].ravel() == 0
        data["sim_start_cycle"][i] = on.reshape(shape[1:])
        at_trim = lm.op.state[:, None]
        x0.append(np.where(on, on_cycle(ex, c)[:, None], at_trim) if on.any() else np.repeat(at_trim, len(a), axis=1))
    runs = ensemble.wave_runs(base, np.tile(a, len(speeds)), omega_e.ravel(), speeds_kts=np.repeat(speeds, len(a)),
                              x0=np.concatenate(x0, axis=1), analysis_periods=analysis_periods,
                              samples_per_period=samples_per_period, max_periods=max_periods, rel_change=rel_change)
    for n, sim in enumerate(runs):
        idx = np.unravel_index(n, shape)
        data["sim_ok"][idx] = int(sim["status"] == "ok")
        data["sim_converged"][idx] = int(sim["converged"])
        data["sim_periods"][idx] = sim["periods"]
        for k in SIM_KEYS:
            data[k][idx] = sim.get(k, np.nan)
    dims = ("speed_kts", "amplitude_ft", "omega_factor")
    return xr.Dataset({k: (dims, v) for k, v in data.items()},
                      coords={"speed_kts": speeds, "amplitude_ft": amps, "omega_factor": factors,
                              "omega_e": (dims, omega_e), "omega_p_rad_s": ("speed_kts", [wp[s] for s in speeds])})


def on_cycle(ex, c: gapping.LimitCycle) -> np.ndarray:
    """A state on the predicted cycle ``c`` of the exact linearisation ``ex``: trim plus the imaginary
    part of the cycle's mode shape (one phase of it)."""
    return ex.op.state + c.state.mode.imag


def df_curves(base: CraftParams, speeds_kts, amplitudes_ft, omega_factors) -> xr.Dataset:
    """Describing-function and linear forced pitch amplitude on a fine frequency grid (no simulation)."""
    speeds, amps, factors = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (speeds_kts, amplitudes_ft, omega_factors))
    out = {k: np.full((len(speeds), len(amps), len(factors)), np.nan)
           for k in ("curve_linear_deg", "curve_df_deg", "curve_df_high_deg")}
    stable = np.zeros(out["curve_df_deg"].shape, np.int8)
    for i, s in enumerate(speeds):
        p = base.replace(speed_kts=float(s))
        wp, models = pitch_frequency(p), (linearize(trim(p)), exact_model(p))
        for j, a in enumerate(amps):
            for k, f in enumerate(factors):
                pr = predictions(p, float(a), float(f * wp), models)
                out["curve_linear_deg"][i, j, k], out["curve_df_deg"][i, j, k] = pr["linear_deg"], pr["df_deg"]
                out["curve_df_high_deg"][i, j, k] = pr["df_high_deg"]
                stable[i, j, k] = pr["df_stable"]
    dims = ("speed_kts", "amplitude_ft", "curve_factor")
    return xr.Dataset({**{k: (dims, v) for k, v in out.items()}, "curve_df_stable": (dims, stable)},
                      coords={"speed_kts": speeds, "amplitude_ft": amps, "curve_factor": factors})


def stable_cycle(ex) -> gapping.LimitCycle | None:
    """The first stable limit cycle of the exact linearisation ``ex``, or None (pitch mode stable)."""
    return next((c for c in gapping.limit_cycles(ex) if c.stable), None)


def loop_frequencies(cycles) -> np.ndarray:
    """Frequencies of the Nyquist picture: 600 from 1 to 20 rad/s, and 801 within ±5 % of each cycle's
    frequency, where the loop has a sharp pole."""
    dense = [c.omega_rad_s * (1 + np.linspace(-0.05, 0.05, 801)) for c in cycles if c is not None]
    return np.unique(np.concatenate([np.geomspace(1.0, 20.0, 600)] + dense))


def calm_water(base: CraftParams, speeds_kts, window_s: float = 30.0, max_s: float = 600.0,
               rel_change: float = 0.02) -> xr.Dataset:
    """The self-excited pitch cycle in calm water at each speed: predicted (harmonic balance about the
    exact linearisation) against simulated (``ensemble.limit_cycles``: window by window of ``window_s``
    until the amplitude changes by less than ``rel_change``, or ``max_s``), and the loop broken at the gap (``gapping.gap_loop``) with
    its value at the predicted cycle, the cycle's gap gain N_1 and the harmonic-balance residual
    |1 − N_1 G(jω*)|.  NaN where the linear pitch mode is stable (no cycle)."""
    speeds = np.atleast_1d(np.asarray(speeds_kts, dtype=float))
    params = [base.replace(speed_kts=float(s)) for s in speeds]
    models = [exact_model(p) for p in params]
    cycles = [stable_cycle(ex) for ex in models]
    omega = loop_frequencies(cycles)
    keys = ("lc_pred_deg", "lc_pred_rad_s", "lc_pred_gap_input_ft", "lc_pred_bias_ft", "lc_sim_deg", "lc_sim_rad_s",
            "lc_sim_min_bow_ft", "lc_n1", "lc_mismatch", "lc_sim_converged", "lc_sim_duration_s")
    out = {k: np.full(len(speeds), np.nan) for k in keys}
    at_cycle = np.full(len(speeds), np.nan + 0j)
    loops = np.empty((len(speeds), len(omega)), dtype=complex)
    for i, (p, ex, c) in enumerate(zip(params, models, cycles)):
        loops[i] = gapping.gap_loop(ex, omega, damping_at=c.state if c else None)
        if c is None:
            continue
        out["lc_pred_deg"][i], out["lc_pred_rad_s"][i] = np.degrees(c.theta_amplitude_rad), c.omega_rad_s
        out["lc_pred_gap_input_ft"][i], out["lc_pred_bias_ft"][i] = c.state.gap_input_amplitude_ft, c.state.bias_ft
        sim = ensemble.limit_cycles(p, on_cycle(ex, c), window_s=window_s, max_s=max_s,
                                    rel_change=rel_change)[0]
        if sim["status"] == "ok":
            out["lc_sim_deg"][i], out["lc_sim_rad_s"][i] = sim["amplitude_deg"], sim["omega_rad_s"]
            out["lc_sim_min_bow_ft"][i] = sim["min_bow_ft"]
        out["lc_sim_converged"][i], out["lc_sim_duration_s"][i] = float(sim["converged"]), sim["duration_s"]
        at_cycle[i] = gapping.gap_loop(ex, [c.omega_rad_s], damping_at=c.state)[0]
        n1 = float(gapping.gap_describing_function(c.state.gap_input_amplitude_ft, c.state.bias_ft)[0])
        out["lc_n1"][i] = n1
        out["lc_mismatch"][i] = abs(1 - n1 * at_cycle[i]) if n1 < 0 else np.nan
    data = {k: ("speed_kts", v) for k, v in out.items()}
    data.update(lc_gap_loop=("speed_kts", at_cycle), gap_loop=(("speed_kts", "nyquist_omega"), loops))
    return xr.Dataset(data, coords={"speed_kts": speeds, "nyquist_omega": omega})
