"""The locking atlas's reductions (xr3model.nonlinear.locking): the rotation number and the regime tests on signals
whose answer is known in closed form, on a forced van der Pol oscillator (Adler's locking law), and on the craft
(the calm-water cycle's frequency; harmonic balance against the runs)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from xr3model.nonlinear import locking as L
from xr3model.params import CraftParams

S, W = 24, 12


def _window(fn, omega_e, periods=W):
    t = np.arange(periods * S + 1) * 2 * np.pi / (S * omega_e)
    theta, rate = fn(t)
    return theta, rate


def _two_lines(ratio, a=0.02, b=0.05, omega_e=4.0):
    wf = ratio * omega_e
    return lambda t: (a * np.sin(omega_e * t + 0.3) + b * np.sin(wf * t + 1.0),
                      a * omega_e * np.cos(omega_e * t + 0.3) + b * wf * np.cos(wf * t + 1.0))


@pytest.mark.parametrize("ratio", [(math.sqrt(5) - 1) / 2, 1.3247, 2.3819, 0.4142])
def test_rotation_number_of_a_known_quasi_periodic_signal(ratio):
    """A forced line beside a free line at an irrational ratio: quasi-periodic, ρ = the ratio (to 1/W²-ish), and
    both lines recovered when fitted together."""
    theta, rate = _window(_two_lines(ratio), 4.0)
    r = L.section_analysis(theta, rate, S, 4.0, ratio * 4.0, 0.05)
    assert r["regime"] == L.QUASI
    assert r["rho"] == pytest.approx(ratio, abs=3e-3)
    assert r["forced_deg"] == pytest.approx(np.degrees(0.02), rel=0.02)
    assert r["free_deg"] == pytest.approx(np.degrees(0.05), rel=0.02)


@pytest.mark.parametrize("ratio, p, q", [(1.5, 3, 2), (1 / 3, 1, 3), (0.5, 1, 2), (2.0, 2, 1), (2 / 5, 2, 5), (1.0, 1, 1)])
def test_a_rational_ratio_is_locked_with_its_p_q(ratio, p, q):
    theta, rate = _window(_two_lines(ratio), 4.0)
    r = L.section_analysis(theta, rate, S, 4.0, ratio * 4.0, 0.05)
    assert (r["regime"], r["p"], r["q"], r["rho"]) == (L.LOCKED, p, q, pytest.approx(p / q))


def test_a_periodic_motion_without_the_cycle_is_quenched():
    """T_e-periodic with no line near the cycle (ω_c = 2 ω_e: the line at 2 ω_e is under a quarter of the cycle),
    and T_e-periodic far above the cycle (ω_e = 3 ω_c: no harmonic near it)."""
    theta, rate = _window(lambda t: (0.02 * np.sin(4.0 * t) + 0.001 * np.sin(8.0 * t),
                                     0.08 * np.cos(4.0 * t) + 0.008 * np.cos(8.0 * t)), 4.0)
    assert L.section_analysis(theta, rate, S, 4.0, 8.0, 0.05)["regime"] == L.QUENCHED
    assert L.section_analysis(theta, rate, S, 4.0, 8.0, 0.003)["regime"] == L.LOCKED      # a small cycle: 2:1
    theta, rate = _window(lambda t: (0.5 * np.sin(3.0 * t), 1.5 * np.cos(3.0 * t)), 3.0)
    assert L.section_analysis(theta, rate, S, 3.0, 1.0, 0.1)["regime"] == L.QUENCHED


def test_a_cloud_is_irregular_and_a_closed_curve_is_not():
    rng = np.random.default_rng(1)
    theta, rate = _window(_two_lines(0.7236), 4.0)
    noisy = theta + 0.05 * rng.standard_normal(theta.shape)
    assert L.section_analysis(noisy, rate, S, 4.0, 0.7236 * 4, 0.05)["regime"] == L.IRREGULAR
    assert L.section_analysis(theta, rate, S, 4.0, 0.7236 * 4, 0.05)["curve_scatter"] < 0.01


def _van_der_pol(mu, force, omega, periods=200, keep=W):
    """x'' − μ(1 − x²)x' + x = F cos Ωt from its cycle (amplitude 2), sampled S times a forcing period; the last
    ``keep`` periods."""
    t = np.arange(periods * S + 1) * 2 * np.pi / (S * omega)
    sol = solve_ivp(lambda t, y: [y[1], mu * (1 - y[0] ** 2) * y[1] - y[0] + force * np.cos(omega * t)],
                    (0, t[-1]), [2.0, 0.0], t_eval=t, rtol=1e-7, atol=1e-9)
    return sol.y[0][-(keep * S + 1):], sol.y[1][-(keep * S + 1):]


def test_a_forced_van_der_pol_oscillator_follows_adlers_law():
    """Weakly non-linear (μ = 0.1, F = 0.1): locked 1:1 inside the tongue |Ω − 1| < F/(2a) = 0.025, and outside it
    drifting at the mean frequency Ω − √(σ² − (F/4)²) (σ = Ω − 1): ρ = that over Ω."""
    x, v = _van_der_pol(0.1, 0.1, 1.01)
    r = L.section_analysis(x, v, S, 1.01, 1.0, 2.0)
    assert (r["regime"], r["p"], r["q"]) == (L.LOCKED, 1, 1)
    omega, sigma = 1.08, 0.08
    x, v = _van_der_pol(0.1, 0.1, omega, periods=130, keep=96)
    r = L.section_analysis(x, v, S, omega, 1.0, 2.0, L.Criterion(window_periods=96, max_periods=300))
    assert r["regime"] == L.QUASI
    assert r["rho"] == pytest.approx((omega - math.sqrt(sigma ** 2 - 0.025 ** 2)) / omega, abs=3e-3)


def test_a_strong_wave_far_from_the_cycle_quenches_a_van_der_pol_oscillator():
    """Forced response F/|1 − Ω²| = 2 > √2 at Ω = 3: the cycle's net damping μ(b²/2 − 1) > 0, so it dies."""
    x, v = _van_der_pol(0.1, 16.0, 3.0, periods=150)
    assert L.section_analysis(x, v, S, 3.0, 1.0, 2.0)["regime"] == L.QUENCHED


def test_the_criterion_refuses_what_cannot_be_reduced():
    with pytest.raises(ValueError, match="window_periods=10 must be at least 2 q_max"):
        L.Criterion(window_periods=10, q_max=6, max_periods=100)
    with pytest.raises(ValueError, match="leaves less than two windows"):
        L.Criterion(max_periods=20)


@pytest.fixture(scope="module")
def craft_runs():
    """Three runs at 20 kts in one batch: calm water seen at ω_e = ω_c/1.3247, a wave at resonance and one far
    above it (harmonic balance: a motion at ω_e in the second only)."""
    p = CraftParams()
    short = L.Criterion(window_periods=8, q_max=4, ramp_periods=4, max_periods=20)
    out = L.map_runs(p, [20.0], [0.0, 0.3], [1 / 1.3247, 1.05, 2.4], short, cells=[0, 4, 5])
    pred = L.predictions(p, [20.0], [0.0, 0.3], [1 / 1.3247, 1.05, 2.4], cells=[0, 4, 5])
    return out, pred, L.cycles(p, [20.0])[20.0]


def test_the_calm_water_rotation_number_is_the_cycles_frequency(craft_runs):
    """In calm water the rotation number at the section of ω_e is ω_c/ω_e: the simulated cycle's frequency, which
    harmonic balance predicts within 1 %."""
    out, _, (wc, _, _) = craft_runs
    assert out["regime"][0] == L.QUASI and out["converged"][0] == 1
    assert out["rho"][0] * wc / 1.3247 == pytest.approx(wc, rel=0.01)
    assert out["free_deg"][0] == pytest.approx(3.0, rel=0.05)         # the 20-kt cycle's pitch amplitude


def test_harmonic_balance_against_the_runs(craft_runs):
    """Where the balanced forced solution is stable (at resonance, 0.3 ft) the run locks 1:1; where it is unstable
    (2.4 ω_c) the cycle survives beside the wave, quasi-periodic or locked at another ratio."""
    out, pred, _ = craft_runs
    stable = pred["hb_stable"].ravel()[[4, 5]]
    assert list(stable) == [1, 0]
    assert (out["regime"][1], out["p"][1], out["q"][1]) == (L.LOCKED, 1, 1)
    assert out["regime"][2] in (L.QUASI, L.LOCKED) and not (out["p"][2] == 1 and out["q"][2] == 1)
    assert out["free_deg"][2] > 1.0 and 0 < out["gap_fraction"][2] < 1


# --- the sweep on a real dask.distributed cluster: a scheduler and two workers, each its own process ---------
SMALL = {"speeds_kts": [20.0], "n_frequencies": 2, "factor_min": 0.5, "factor_max": 2.0, "n_amplitudes": 2,
         "amplitude_max_ft": 0.1, "q_max": 3, "window_periods": 6, "ramp_periods": 2, "max_periods": 14,
         "workers": 1, "block": "0,1", "blocks": 2}


def test_the_sweep_on_a_dask_cluster_of_separate_processes_is_the_local_sweep(tmp_path):
    """``dask scheduler`` and two ``dask worker`` processes started from the venv as a user would; the sweep of two
    blocks through ``--scheduler`` gives the same map, every variable equal, as the same sweep run locally."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import xarray as xr

    from xr3model.pipeline import sweeps
    from xr3model.study import io
    from xr3model.study.chapters.locking_atlas import collapse

    bin_dir = os.path.dirname(sys.executable)
    sched_file = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    procs = [subprocess.Popen([os.path.join(bin_dir, "dask"), "scheduler", "--scheduler-file", str(sched_file),
                               "--port", "0", "--no-dashboard", "--host", "127.0.0.1"], cwd=tmp_path, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)]
    try:
        deadline = time.monotonic() + 30
        while not sched_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert sched_file.exists(), "the dask scheduler did not start within 30 s"
        for k in range(2):
            procs.append(subprocess.Popen([os.path.join(bin_dir, "dask"), "worker", "--scheduler-file", str(sched_file),
                                           "--nthreads", "1", "--no-dashboard", "--no-nanny",
                                           "--local-directory", str(tmp_path / f"w{k}")], cwd=tmp_path, env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True))
        import json
        address = json.loads(sched_file.read_text())["address"]
        from distributed import Client
        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
            workers = client.scheduler_info()["workers"]
            assert len(workers) == 2 and len({w["host"] + str(w.get("pid", k)) for k, w in enumerate(workers.values())}) == 2
        remote = sweeps.sweep("locking_atlas", SMALL, out_dir=tmp_path / "dask", scheduler=address, progress=False)
    finally:
        for proc in reversed(procs):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
        for proc in reversed(procs):
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(5)
    assert all(proc.poll() is not None for proc in procs)
    local = sweeps.sweep("locking_atlas", SMALL, out_dir=tmp_path / "local", workers=1, progress=False)
    a, b = io.open_dataset(remote), io.open_dataset(local)
    xr.testing.assert_equal(a, b)                           # every variable and coordinate, value for value
    xr.testing.assert_equal(collapse(a), collapse(b))
    m = collapse(a)
    assert m.sizes["sweep_block"] if "sweep_block" in m.dims else True
    assert (m.la_regime >= 0).all()                       # every cell computed by one of the blocks


def test_the_stored_full_map_is_the_thesis_crafts_and_whole(tmp_path):
    """The stored full map (package data the chapter draws) is at the thesis defaults with every cell computed, and a
    map with a cell missing is refused in one line, nothing written."""
    from xr3model import CraftParams
    from xr3model.study.chapters import locking_atlas as la
    from xr3model.study.io import craft_params, write_netcdf
    full = la.full_map()
    assert craft_params(full) == CraftParams() and int((full.la_regime < 0).sum()) == 0
    assert full.sizes["speed_kts"] * full.sizes["amplitude_ft"] * full.sizes["la_factor"] == 2400
    broken = full.copy(deep=True)
    broken["la_regime"][0, 0, 0] = la.NOT_HERE
    path = write_netcdf(broken, tmp_path / "partial.nc")
    with pytest.raises(ValueError, match=r"1 cells of the map were not computed") as e:
        la.store_full_map(path, tmp_path / "out.nc")
    assert "\n" not in str(e.value) and not (tmp_path / "out.nc").exists()
