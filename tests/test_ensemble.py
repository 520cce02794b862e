"""The batched integrator (``xr3model.timedomain.ensemble``) against the scalar model and scipy's DOP853.

Agreement with the tight reference (DOP853 at rtol 1e-8, one state at a time) is asked of the forced
and self-excited pitch amplitudes within max(0.5 % of the reference, 0.002°): four times inside the 2 %
(and 0.01° floor) by which a run is judged settled, so integration error cannot decide convergence.
The reference's own error is four decades below that: against DOP853 at rtol 1e-10 its forced,
self-excited, heave and gap lines differ by at most 5.1e-7 of their values in the two gapping runs below
(measured 2026-12-22: 13.7 CPU-s for the two at rtol 1e-8, 28.3 at 1e-10).
"""

import re

import numpy as np
import pytest

from xr3model import CraftParams
from xr3model.model import contact, forces
from xr3model.sea import waves
from xr3model.series import wave_lines
from xr3model.timedomain.ensemble import WAVE_KEYS, limit_cycles, wave_runs
from xr3model.nonlinear.regular_waves import pitch_frequency
from xr3model.timedomain.simulate import free_oscillation, wave_run
from xr3model.model.trim import trim

REL, ABS_DEG = 5e-3, 2e-3


def _agree(value, reference):
    return abs(value - reference) <= max(REL * abs(reference), ABS_DEG)


def _incident(p, omega_e):
    return float(waves.incident_frequencies(p, omega_e, p.speed_kts, 180.0)[0])


def _never_settle(p, amps, omegas, **kw):
    """Runs held to ``max_periods`` (a criterion nothing meets), for comparisons at a fixed length."""
    return wave_runs(p, amps, omegas, rel_change=1e-300, floor_deg=0.0, **kw)


def test_batched_derivative_is_the_scalar_one_per_run():
    p = CraftParams(speed_kts=20.0)
    op = trim(p)
    rng = np.random.default_rng(7)
    n = 9
    x = op.state[:, None] + rng.normal(0.0, 1.0, (5, n)) * np.array([0.3, 1.0, 0.03, 0.3, 0.01])[:, None]
    amps, wi = rng.uniform(0.05, 0.6, n), rng.uniform(1.0, 3.0, n)
    ramp = np.where(np.arange(n) % 3 == 0, 0.0, rng.uniform(2.0, 20.0, n))
    t = rng.uniform(0.0, 30.0, n)
    batch = contact.RegularWave(amps, wi, 180.0, ramp_s=ramp)
    seas = [contact.RegularWave(float(a), float(w), 180.0, ramp_s=float(r)) for a, w, r in zip(amps, wi, ramp)]
    f = forces.derivative(p, x, sea=batch, t_s=t)
    calm = forces.derivative(p, x)
    assert f.shape == calm.shape == (5, n)
    gaps = []
    for j, sea in enumerate(seas):
        np.testing.assert_allclose(f[:, j], forces.derivative(p, x[:, j], sea=sea, t_s=float(t[j])), rtol=1e-12, atol=0)
        np.testing.assert_allclose(calm[:, j], forces.derivative(p, x[:, j]), rtol=1e-12, atol=0)
        gaps.append(contact.wave_terms(p, x[0, j] + p.zs_ft, x[2, j], sea, float(t[j]))[2])
    assert min(gaps) == 0.0 < max(gaps)                       # the sample has runs with and without a gap
    # a two-axis batch (samples × runs), as a window is reduced
    draft = x[0] + p.zs_ft + np.array([[0.0], [0.1], [-0.2]])
    terms = contact.wave_terms(p, draft, x[2], batch, t + np.array([[0.0], [1.0], [2.0]]))
    for i in range(3):
        for j in (0, 4, 8):
            one = contact.wave_terms(p, float(draft[i, j]), float(x[2, j]), seas[j], float(t[j] + i))
            np.testing.assert_allclose([v[i, j] for v in terms], one, rtol=1e-12, atol=1e-12)


def test_a_batch_at_several_speeds_is_each_craft_at_its_own():
    """Each run's speed (the wave's ``speed_kts``, the loads' ``speed_ft_s``) against the craft built at that
    speed, run by run: the planing and fin loads and the encounter frequency all follow it."""
    p = CraftParams(speed_kts=20.0)
    rng = np.random.default_rng(11)
    n = 8
    speeds = np.array([0.0, 5.0, 10.0, 20.0, 25.0, 30.0, 35.0, 40.0])
    x = trim(p).state[:, None] + rng.normal(0.0, 1.0, (5, n)) * np.array([0.3, 1.0, 0.03, 0.3, 0.01])[:, None]
    amps, wi, t = rng.uniform(0.05, 0.6, n), rng.uniform(1.0, 3.0, n), rng.uniform(0.0, 30.0, n)
    batch = contact.RegularWave(amps, wi, 180.0, speed_kts=speeds)
    f = forces.derivative(p, x, sea=batch, t_s=t, speed_ft_s=1.68 * speeds)
    for j, s in enumerate(speeds):
        craft = p.replace(speed_kts=float(s))
        sea = contact.RegularWave(float(amps[j]), float(wi[j]), 180.0)
        assert batch.omega_e(p)[j] == pytest.approx(sea.omega_e(craft), rel=1e-15)
        np.testing.assert_allclose(f[:, j], forces.derivative(craft, x[:, j], sea=sea, t_s=float(t[j])), rtol=1e-12, atol=0)
    with pytest.raises(ValueError, match=r"speed_kts=-1\.0 must be finite and >= 0 kt"):
        contact.RegularWave(0.1, 2.0, 180.0, speed_kts=-1.0)


GAPPING = [(20.0, 0.2, 1.0), (30.0, 0.3, 1.0)]


def _tight_reference(speed, amplitude, factor):
    """DOP853 at rtol 1e-8, one state at a time: 5 ramp + 5 settle + 5 analysed periods."""
    p = CraftParams(speed_kts=speed)
    we = factor * pitch_frequency(p)
    ref_run = wave_run(p, contact.RegularWave(amplitude, _incident(p, we), 180.0), settle_periods=10,
                       analysis_periods=5, samples_per_period=24, ramp_periods=5, rtol=1e-8)
    w = ref_run.window
    return we, wave_lines(ref_run.time_s[w], np.degrees(ref_run.state[2][w]), ref_run.state[0][w],
                          ref_run.gap_area_ft2[w], we)


def test_batch_agrees_with_tight_dop853_alone_and_together():
    """Two runs with the bow seal and keels gapping (the stiff, kinked case), 5 ramp + 5 settle + 5
    analysed periods, while the self-excited part is still large and growing: each in a batch of its own,
    then both in one batch (each run at its own speed), each held to its own speed's reference."""
    refs = [_tight_reference(*case) for case in GAPPING]
    kw = dict(ramp_periods=5, analysis_periods=5, max_periods=15)
    alone = [_never_settle(CraftParams(speed_kts=speed), [amplitude], [we], **kw)[0]
             for (speed, amplitude, _), (we, _) in zip(GAPPING, refs)]
    together = _never_settle(CraftParams(), [a for _, a, _ in GAPPING], [we for we, _ in refs],
                             speeds_kts=[s for s, _, _ in GAPPING], **kw)
    for _, ref in refs:
        assert ref["gap_max_ft2"] > 2.0 and ref["free_deg"] > 1.0
    for how, runs in (("alone", alone), ("together", together)):
        for (speed, _, _), run, (we, ref) in zip(GAPPING, runs, refs):
            assert set(run) == set(WAVE_KEYS) and run["status"] == "ok", (how, speed)
            assert run["periods"] == 10 and run["converged"] is False, (how, speed)
            for key in ("forced_deg", "free_deg"):
                assert _agree(run[key], ref[key]), (how, speed, key, run[key], ref[key])
            assert run["heave_ft"] == pytest.approx(ref["heave_ft"], rel=2e-3), (how, speed)
            assert run["gap_max_ft2"] == pytest.approx(ref["gap_max_ft2"], rel=2e-3), (how, speed)
            assert run["omega_i"] == pytest.approx(_incident(CraftParams(speed_kts=speed), we), rel=1e-12)


def test_a_run_takes_the_same_steps_in_any_batch():
    """Each run steps on its own error, so the 20-kt gapping run is the same alone and beside a stiffer 30-kt
    run and a 10-kt one (rounding apart: 1e-8, where steps shared by the batch, set by its worst run, moved
    the lines by about 1e-4), and in a batch of its own it is the one-run path to the last bit."""
    (speed, amplitude, factor), stiffer = GAPPING
    we = factor * pitch_frequency(CraftParams(speed_kts=speed))
    others = [(stiffer[1], stiffer[2] * pitch_frequency(CraftParams(speed_kts=stiffer[0])), stiffer[0]),
              (0.1, 0.8 * pitch_frequency(CraftParams(speed_kts=10.0)), 10.0)]
    kw = dict(ramp_periods=5, analysis_periods=5, max_periods=15)
    alone = _never_settle(CraftParams(), [amplitude], [we], speeds_kts=[speed], **kw)[0]
    amps, omegas, speeds = zip((amplitude, we, speed), *others)
    together = _never_settle(CraftParams(), amps, omegas, speeds_kts=speeds, **kw)[0]
    for key in ("forced_deg", "free_deg", "heave_ft", "gap_max_ft2"):
        assert together[key] == pytest.approx(alone[key], rel=1e-8), key
    scalar = _never_settle(CraftParams(speed_kts=speed), [amplitude], [we], **kw)[0]
    assert all(scalar[key] == alone[key] for key in ("forced_deg", "free_deg", "heave_ft"))


def test_convergence_criterion_stops_a_settled_run_and_not_an_unsettled_one():
    p = CraftParams(speed_kts=10.0)
    wp = pitch_frequency(p)
    windows = []
    settled, early = wave_runs(p, [0.1, 0.05], [0.8 * wp, 1.0 * wp], max_periods=70, history=windows)
    assert settled["converged"] is True and settled["periods"] == 30        # windows 10-30 and 30-50 agree
    assert early["converged"] is False and early["periods"] == 50           # gave up at max_periods
    assert [end for end, *_ in windows[0]] == [30, 50] and [end for end, *_ in windows[1]] == [30, 50, 70]
    assert (settled["forced_deg"], settled["free_deg"]) == windows[0][-1][1:]
    # the unsettled run's self-excited part (a decaying transient) moved by more than the criterion allows
    # between each pair of windows
    for (_, _, before), (_, _, after) in zip(windows[1], windows[1][1:]):
        assert abs(after - before) > max(0.02 * after, 0.01)
    # one window further on, the settled run's lines are still within the criterion
    later = _never_settle(p, [0.1], [0.8 * wp], max_periods=70)[0]
    assert later["periods"] == 50
    for key in ("forced_deg", "free_deg"):
        assert abs(later[key] - settled[key]) <= max(0.02 * later[key], 0.01)


def test_plenum_contact_stops_only_that_run():
    p = CraftParams(speed_kts=20.0)
    we = pitch_frequency(p)
    big, small = wave_runs(p, [1.5, 0.1], [we, we], ramp_periods=5, analysis_periods=5, max_periods=20)
    ref = wave_run(p, contact.RegularWave(1.5, _incident(p, we), 180.0), settle_periods=10, analysis_periods=10,
                   ramp_periods=5).status
    t_ref = float(re.fullmatch(r"plenum contact at t = ([0-9.]+) s", ref).group(1))
    t_big = float(re.fullmatch(r"plenum contact at t = ([0-9.]+) s", big["status"]).group(1))
    assert abs(t_big - t_ref) <= 0.011                                     # both printed to 0.01 s
    assert big["converged"] is False and big["periods"] == int(t_big * we / (2 * np.pi))
    assert "forced_deg" not in big
    alone = wave_runs(p, [0.1], [we], ramp_periods=5, analysis_periods=5, max_periods=20)[0]
    assert small["status"] == alone["status"] == "ok" and small["periods"] == alone["periods"]
    for key in ("forced_deg", "free_deg", "heave_ft"):
        assert small[key] == pytest.approx(alone[key], rel=1e-3, abs=1e-4)


def test_a_state_that_leaves_the_model_stops_only_that_run(monkeypatch):
    """A run whose right-hand side turns non-finite from t = 5 s (poisoned here; in the model, a stage with
    V_b ≤ 0) has its steps shortened down to the smallest, then is frozen with the time of its last valid
    state; the run beside it is the same run alone."""
    p = CraftParams(speed_kts=20.0)
    we, poisoned, t_bad = pitch_frequency(p), 0.123, 5.0
    derivative = forces.derivative

    def leaving(p, x, sea=None, t_s=0.0, speed_ft_s=None):
        f = derivative(p, x, sea=sea, t_s=t_s, speed_ft_s=speed_ft_s)
        gone = sea is not None and (np.asarray(sea.amplitude_ft) == poisoned) & (np.asarray(t_s) > t_bad)
        return np.where(gone, np.nan, f)
    kw = dict(ramp_periods=5, analysis_periods=5, max_periods=15)
    alone = wave_runs(p, [0.1], [we], **kw)[0]
    monkeypatch.setattr(forces, "derivative", leaving)
    bad, other = wave_runs(p, [poisoned, 0.1], [we, we], **kw)
    t_stop = float(re.fullmatch(r"integration failed \(non-finite state\) at t = ([0-9.]+) s", bad["status"]).group(1))
    assert abs(t_stop - t_bad) <= 0.006                                      # printed to 0.01 s
    assert bad["converged"] is False and bad["periods"] == int(t_stop * we / (2 * np.pi)) and "forced_deg" not in bad
    assert other["status"] == "ok" and other["periods"] == alone["periods"]
    for key in ("forced_deg", "free_deg", "heave_ft"):
        assert other[key] == pytest.approx(alone[key], rel=1e-8), key


def test_limit_cycle_settles_to_the_scalar_run():
    p = CraftParams(speed_kts=30.0)
    x0 = trim(p).state.copy()
    x0[2] += np.radians(4.4)                                    # near the 4.4 deg cycle of the unstable pitch mode
    run = limit_cycles(p, x0, window_s=10.0, max_s=60.0)[0]
    assert run["status"] == "ok" and run["converged"] is True and run["duration_s"] < 60.0
    amplitude, omega, bow = free_oscillation(p, x0, run["duration_s"], 10.0)
    assert _agree(run["amplitude_deg"], amplitude)
    assert run["omega_rad_s"] == pytest.approx(omega, rel=1e-3)
    assert run["min_bow_ft"] == pytest.approx(bow, abs=1e-3)


def test_bad_arguments():
    p = CraftParams()
    with pytest.raises(ValueError, match="max_periods=40"):
        wave_runs(p, [0.1], [4.0], max_periods=40)
    with pytest.raises(ValueError, match="encounter frequency"):
        wave_runs(p, [0.1], [0.0])
    with pytest.raises(ValueError, match="rel_change"):
        wave_runs(p, [0.1], [4.0], rel_change=0.0)
    with pytest.raises(ValueError, match="window_s"):
        limit_cycles(p, trim(p).state, window_s=10.01, sample_s=0.02)
