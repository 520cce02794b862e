"""The non-linear check of the ride control: the digital controller (zero-order hold at the integration
step, with the deflection and rate limits) closed around ``forces.derivative`` in a random-phase sea from
``seaway``, beside the linear model closed by the same controller in the same sea, each also open loop
(the passive fin).  Both are integrated by the one classical RK4 step of ``timedomain.fixed_step``.
"""

from __future__ import annotations

from functools import partial

import numpy as np

from xr3model.frequency import forcing
from xr3model.model import contact, forces, plenum
from xr3model.model.linear import linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.ridecontrol.digital import DigitalController
from xr3model.ridecontrol.estimator import Sensors
from xr3model.ridecontrol.plant import Actuator, actuated_plant, probe_elevation
from xr3model.sea import seaway
from xr3model.timedomain import irregular_runs
from xr3model.timedomain.fixed_step import rk4_step


def batch_sea(seas, seed: int, n_components: int, runs_per_sea: int, *, wave_forcing: str = "seals",
              hull_wavenumber: str = "projected", ramp_s: float = 0.0) -> seaway.IrregularSea:
    """One ``seaway.IrregularSea`` batch for ``runs_per_sea`` runs in each of ``seas``: each sea's
    random-phase realisation (``seaway.realise``, seed ``seed + i``), their components side by side and
    each run given the amplitudes of its own sea (zero for the others')."""
    parts = [seaway.realise(s.spectrum, s.hs_ft, s.tp_s, s.gamma, s.heading_deg, seed=int(seed) + i,
                            n_components=n_components, hull_wavenumber=hull_wavenumber, wave_forcing=wave_forcing)
             for i, s in enumerate(seas)]
    heading = {s.heading_deg for s in seas}
    if len(heading) != 1:
        raise ValueError("the seas of one batch must share a heading")
    w = np.concatenate([q.omega_i for q in parts])
    runs = runs_per_sea * len(seas)
    amp, phase = np.zeros((len(w), runs)), np.zeros((len(w), runs))
    at = 0
    for i, q in enumerate(parts):
        sl = slice(at, at + len(q.omega_i))
        for j in range(runs_per_sea):
            amp[sl, i * runs_per_sea + j], phase[sl, i * runs_per_sea + j] = q.amplitude_ft, q.phase_rad
        at += len(q.omega_i)
    return seaway.IrregularSea(w, amp, phase, heading.pop(), hull_wavenumber, wave_forcing, ramp_s)


def closed_loop_runs(p: CraftParams, c: DigitalController, seas, *, actuator: Actuator = Actuator(),
                     sensors: Sensors = Sensors(), duration_s: float = 120.0, settle_s: float = 20.0,
                     seed: int = 1977, n_components: int = 120, wave_forcing: str = "seals",
                     hull_wavenumber: str = "projected", block_steps: int = 400, keep_s: float = 0.0) -> dict:
    """The non-linear model of ch. II (``forces.derivative``) and the linear model, each open loop (the
    passive fin) and closed by the digital controller ``c`` (:class:`DigitalController`), in each of
    ``seas`` (the same realisation for all four runs of a sea), integrated together by RK4
    (``fixed_step.rk4_step``) at the controller's sample period.

    The controller samples the gyro and the accelerometer, and the bow probe if ``sensors`` has one (with white
    noise of the sensors' intensity, variance n²/(2 dt) per sample) at each step, updates its estimator (fed the command the fin was
    actually given) and holds δ_c over the step; the servo moves the fin toward the command
    clipped to ±``deflection_limit``, at no more than ``rate_limit``.  The linear runs see the same sea
    through ``forcing.state_forcing`` and the same controller without the limits.  A non-linear run counts
    (``ok``) until ``plenum.clearance``, the wave inside the cushion included, stops being positive or its
    state stops being finite.

    Returns per run (axis ``run``: sea-major, then model (non-linear, linear), then loop (open,
    closed)) the statistics over [settle_s, settle_s + duration_s] and, when ``keep_s`` > 0, the last
    ``keep_s`` seconds of the histories."""
    dt_s = c.dt_s
    op = trim(p)
    lm = linearize(op)
    plant = actuated_plant(p, actuator, lm, sensors.probe_ahead_ft)
    rn = sensors.intensities()
    nseas = len(seas)
    runs = 2 * nseas                                    # (open, closed) per sea, non-linear
    n_steps = int(round((settle_s + duration_s) / dt_s))
    sea = batch_sea(seas, seed, n_components, 2, wave_forcing=wave_forcing, hull_wavenumber=hull_wavenumber,
                    ramp_s=min(10.0, settle_s / 2))
    closed = np.tile([False, True], nseas)
    phi, gy, gu, gain = c.f, c.gy, c.gu, c.k
    lim, rate, tau = actuator.limit_rad, actuator.rate_rad_s, actuator.time_constant_s
    rng = np.random.default_rng(int(seed) + 7919)
    noise_sd = np.sqrt(np.diag(rn) / dt_s)
    fwd, _ = forces.arms(p)

    # the linear model's forcing, at the RK4 stage times (every half step), from the same components
    half = dt_s / 2
    coeff = np.hstack([forcing.state_forcing(lm, sea.kx(p), wave_forcing, omega_i=sea.omega_i),
                       probe_elevation(plant, sea.kx(p))[:, None]])                      # (C, 6): + the probe's wave
    f_lin = seaway.component_series(sea, p, coeff, half * np.arange(2 * n_steps + 1))   # (T2, 6, runs)
    ny = len(plant.c_y)
    eta_bow_lin = seaway.component_series(sea, p, forcing.bow_elevation(p, sea.kx(p)), dt_s * np.arange(n_steps + 1))

    x = np.repeat(op.state[:, None], runs, axis=1)      # non-linear: (z, ż, θ, ω, M_b) absolute
    xl = np.zeros((6, runs))                            # linear: deviations (z, ż, θ, ω, M_b, δ)
    delta = np.zeros(runs)                              # non-linear fin deflection
    xh, xhl = np.zeros((phi.shape[0], runs)), np.zeros((phi.shape[0], runs))   # observers
    ok = np.ones(runs, dtype=bool)
    keys = ("alpha", "z2dot", "theta", "delta", "rate", "bow", "cmd")
    rec = {k: np.full((n_steps + 1, runs), np.nan) for k in keys}
    recl = {k: np.full((n_steps + 1, runs), np.nan) for k in keys}
    sat = np.zeros((n_steps + 1, runs), dtype=bool)
    rate_sat = np.zeros((n_steps + 1, runs), dtype=bool)
    a6 = plant.a

    def servo(cmd, d):
        return np.clip((np.clip(cmd, -lim, lim) - d) / tau, -rate, rate)

    k0 = 0
    while k0 < n_steps:
        steps = min(block_steps, n_steps - k0)
        tab = irregular_runs.Tabulated(sea, p, k0 * dt_s, half, 2 * steps + 1)

        def rhs(t, xx, cmd):
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                d = np.where(ok, forces.derivative(p, xx[:5], sea=tab, t_s=t, fin_deflection_rad=xx[5]), 0.0)
            return np.vstack([d, servo(cmd, xx[5])[None, :]])

        def rhs_lin(t, xx, cmd):
            dx = a6 @ xx + plant.b @ cmd[None, :]
            dx[:5] += f_lin[int(round(t / half)), :5]
            return dx

        for k in range(k0, k0 + steps):
            t = k * dt_s
            state = np.vstack([x, delta[None, :]])
            k1 = rhs(t, state, np.zeros(runs))              # the plant's derivative at the sample (z̈ for the sensor)
            noise = noise_sd[:, None] * rng.standard_normal((ny, runs))
            probe = f_lin[2 * k, 5:6] if ny > 2 else np.zeros((0, runs))    # the wave at the probe, both models
            y = np.vstack([x[3] - op.state[3], k1[1], probe]) + noise
            raw = np.where(closed, -(gain @ xh)[0], 0.0)
            cmd = np.clip(raw, -lim, lim)
            k1[5] = servo(cmd, delta)                       # ... and the servo's rate toward the command
            new = rk4_step(partial(rhs, cmd=cmd), t, state, dt_s, k1)
            # the linear twin: same sea, same noise, no limits
            yl = np.vstack([xl[3], a6[1] @ xl + f_lin[2 * k, 1], probe]) + noise
            cmdl = np.where(closed, -(gain @ xhl)[0], 0.0)
            l1 = rhs_lin(t, xl, cmdl)
            new_l = rk4_step(partial(rhs_lin, cmd=cmdl), t, xl, dt_s, l1)
            # record the sample
            draft, theta = x[0] + p.zs_ft, x[2]
            bow, _ = forces.end_drafts(p, draft, theta)
            j = 2 * (k - k0)
            for key, v in (("alpha", k1[3]), ("z2dot", k1[1]), ("theta", x[2] - op.state[2]), ("delta", delta),
                           ("rate", k1[5]), ("bow", bow + tab.eta[-1, j]), ("cmd", raw)):
                rec[key][k] = np.where(ok, v, np.nan)
            sat[k] = closed & (np.abs(raw) >= lim)
            rate_sat[k] = closed & (np.abs((cmd - delta) / tau) >= rate)
            for key, v in (("alpha", l1[3]), ("z2dot", l1[1]), ("theta", xl[2]), ("delta", xl[5]),
                           ("rate", l1[5]), ("bow", xl[0] - fwd * xl[2] + eta_bow_lin[k]), ("cmd", cmdl)):
                recl[key][k] = v
            # advance: plant, servo, observers
            x, delta = new[:5], new[5]
            xl = new_l
            xh = phi @ xh + gy @ y + gu @ cmd[None, :]
            xhl = phi @ xhl + gy @ yl + gu @ cmdl[None, :]
            room = plenum.clearance(p, x[0] + p.zs_ft, x[2], contact.hull_terms(p, tab, t + dt_s)[0])
            ok &= (room > 0) & np.all(np.isfinite(x), axis=0)
        k0 += steps
    window = slice(int(round(settle_s / dt_s)), n_steps)
    r0 = float(forces.end_drafts(p, op.draft_ft, op.theta_rad)[0])
    out = dict(ok=ok, closed=closed, trim_bow_immersion_ft=r0, dt_s=dt_s)
    for model, data in (("nonlinear", rec), ("linear", recl)):
        w = {k: v[window] for k, v in data.items()}
        out[model] = dict(
            rms_pitch_acceleration=np.sqrt(np.nanmean(w["alpha"] ** 2, axis=0)),
            rms_heave_acceleration=np.sqrt(np.nanmean((w["z2dot"] - np.nanmean(w["z2dot"], axis=0)) ** 2, axis=0)),
            rms_pitch=np.nanstd(w["theta"], axis=0),
            rms_deflection=np.sqrt(np.nanmean(w["delta"] ** 2, axis=0)),
            rms_deflection_rate=np.sqrt(np.nanmean(w["rate"] ** 2, axis=0)),
            gap_fraction=np.nanmean(w["bow"] < 0, axis=0) if model == "nonlinear"
            else np.mean(w["bow"] + r0 < 0, axis=0),
            # growth: the RMS pitch of the second half of the record over the first's
            growth=np.sqrt(np.nanmean(w["theta"][len(w["theta"]) // 2:] ** 2, axis=0)
                           / np.nanmean(w["theta"][: len(w["theta"]) // 2] ** 2, axis=0)),
        )
    out["nonlinear"]["saturation_fraction"] = sat[window].mean(axis=0)
    out["nonlinear"]["rate_saturation_fraction"] = rate_sat[window].mean(axis=0)
    if keep_s > 0:
        keep = slice(n_steps - int(round(keep_s / dt_s)), n_steps)
        out["history"] = dict(time_s=dt_s * np.arange(n_steps + 1)[keep], saturated=sat[keep] | rate_sat[keep],
                              **{k: v[keep] for k, v in rec.items()})
    return out
