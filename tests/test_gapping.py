"""The gap's describing function with bias, harmonic balance, and the non-linear model in waves."""

import math

import control
import numpy as np
import pytest

from xr3model import CraftParams, linearize
from xr3model.frequency import forcing
from xr3model.model.trim import trim
from xr3model.series import harmonics
from xr3model.model.contact import RegularWave, wave_terms
from xr3model.nonlinear.gapping import elements, first_harmonic, forced, gap_describing_function, limit_cycles, quadratic_damping_df, wave_forcing
from xr3model.model.linear import numerical_jacobian
from xr3model.nonlinear.regular_waves import exact_model, experiment
from xr3model.timedomain.simulate import forced_state, free_oscillation, wave_run

gap = lambda r: np.maximum(0.0, -r)


@pytest.mark.parametrize("a", [0.3, 1.0, 2.5])
def test_centred_gap_against_python_control(a):
    theirs = complex(np.ravel(control.describing_function(gap, a))[0])
    mean, ours = first_harmonic(gap, a)
    assert ours == pytest.approx(theirs, abs=1e-9)
    assert ours == pytest.approx(-0.5, abs=1e-12)                     # the half-wave element: slope -1 half the time
    assert mean == pytest.approx(a / np.pi, rel=1e-6)                 # rectangle rule at a kink: O(n^-2)


@pytest.mark.parametrize("bias", [-1.5, -0.4, 0.0, 0.3, 0.9, 1.2])
@pytest.mark.parametrize("shape", ["scalar", "array"])
def test_biased_gap_closed_form_against_quadrature(bias, shape):
    n1, mean = gap_describing_function(1.0, bias) if shape == "scalar" else \
        (float(v[0]) for v in gap_describing_function(np.array([1.0]), np.array([bias])))
    qmean, qn1 = first_harmonic(gap, 1.0, bias)
    assert float(n1) == pytest.approx(qn1.real, abs=1e-7) and abs(qn1.imag) < 1e-12
    assert float(mean) == pytest.approx(qmean, abs=1e-7)
    if bias >= 1.0:
        assert float(n1) == 0.0 and float(mean) == 0.0               # no gap while the bias exceeds the swing
    if bias <= -1.0:
        assert float(n1) == pytest.approx(-1.0) and float(mean) == pytest.approx(-bias)


@pytest.mark.parametrize("bias, slope", [(0.4, 0.0), (0.0, 0.0), (-0.4, -1.0)])
def test_gap_at_zero_swing_is_the_local_slope(bias, slope):
    """At a = 0 the element is g = max(0, −r) about r_0: its slope (0 on the seal, −1 in the gap) and g(r_0)."""
    for n1, mean in (gap_describing_function(0.0, bias), gap_describing_function(np.zeros(1), np.full(1, bias))):
        assert float(np.ravel(n1)[0]) == slope and float(np.ravel(mean)[0]) == max(0.0, -bias)


@pytest.mark.parametrize("shape", ["scalar", "array"])
@pytest.mark.parametrize("amplitude, bias, words", [(math.nan, 0.2, r"amplitude=nan"), (-0.1, 0.2, r"amplitude=-0\.1"),
                                                    (math.inf, 0.2, r"amplitude=inf"), (0.3, math.nan, r"bias=nan")])
def test_a_gap_input_that_is_not_a_finite_swing_is_refused(amplitude, bias, words, shape):
    args = (amplitude, bias) if shape == "scalar" else (np.array([0.3, amplitude]), np.array([0.1, bias]))
    with pytest.raises(ValueError, match=words):
        gap_describing_function(*args)


def test_quadratic_damping_df_against_quadrature():
    b = 0.7
    _, n = first_harmonic(lambda v: v * np.abs(v), b)
    assert quadratic_damping_df(b) == pytest.approx(n.real, rel=1e-9)


@pytest.mark.parametrize("kts", [10.0, 30.0])
def test_self_consistent_bias_against_a_bracketed_root(kts, monkeypatch):
    """r_0 = r_trim + G(0) ḡ(a, r_0): Newton's iteration (G(0) ≥ 0, with the package's bracketing fallback
    disabled so it must converge by itself) from any start, and the bracketing branch (G(0) < 0, which the
    XR-3 never has), against scipy's brentq to 1e-15 with the quadrature ḡ of ``first_harmonic`` (2¹⁶ phases:
    O(n⁻²) ≈ 1e-10 at the kink) standing in for the closed form."""
    import dataclasses

    from scipy.optimize import brentq

    from xr3model.nonlinear.gapping import _self_consistent_bias
    el = elements(exact_model(CraftParams(speed_kts=kts)))
    assert el.static_gain > 0
    import xr3model.nonlinear.gapping as gapping
    fallback = gapping.brentq
    for g0 in (el.static_gain, -0.5):
        e = dataclasses.replace(el, static_gain=g0)
        monkeypatch.setattr(gapping, "brentq", fallback if g0 < 0 else None)
        for a in (1e-3, 0.2, 0.6, 2.0):
            mean = lambda r0: first_harmonic(gap, a, r0, n=1 << 16)[0]
            span = (abs(e.r0_ft) + a) * (2 + abs(g0))
            ref = brentq(lambda r0: r0 - e.r0_ft - g0 * mean(r0), e.r0_ft - span, e.r0_ft + span, xtol=1e-15)
            for start in (None, -5.0, 0.0, 5.0):
                r0, n1, g = _self_consistent_bias(e, a, start)
                assert abs(r0 - ref) <= 1e-8 * (abs(ref) + a)
                assert r0 == pytest.approx(e.r0_ft + g0 * g, rel=0, abs=1e-13 * (abs(r0) + a))
                assert (n1, g) == pytest.approx(gap_describing_function(a, r0), rel=1e-15, abs=1e-15)


def test_calm_water_has_no_gap_at_trim(params, op):
    force, moment, area, eta_b, eta_s = wave_terms(params, op.draft_ft, op.theta_rad, None, 0.0)
    assert force == moment == area == eta_b == eta_s == 0.0
    assert elements(linearize(op)).r0_ft == pytest.approx(0.497, abs=1e-3)


def test_small_waves_reproduce_the_exact_linear_response():
    """Vanishing amplitude, where a forced steady state exists (the fin makes pitch stable at 20 kts):
    the non-linear model in waves against the periodic solution of its exact linearisation."""
    p = CraftParams(fin_area_ft2=5.0)
    op = trim(p)
    lm = linearize(op)
    jac = numerical_jacobian(p, op.state)
    sea = RegularWave(0.001, 2.0, 180.0)
    run = wave_run(p, sea, settle_periods=16, analysis_periods=8, samples_per_period=32, ramp_periods=4)
    exact, thesis_linear = forced_state(lm, sea, jac), forced_state(lm, sea)
    t = run.time_s[run.window]
    for row in (0, 2):
        _, lines, _ = harmonics(t, run.state[row][run.window], run.omega_e)
        assert lines[1.0] == pytest.approx(exact[row], rel=2e-3), row
        assert abs(lines[1.0] / thesis_linear[row] - 1) < 0.05       # the thesis's coefficients: within a few %


def test_seal_forcing_is_the_jacobian_of_the_contact_model(params, op):
    """forcing.seal_forcing against finite differences of the non-linear loads in the wave amplitude."""
    from xr3model.model import forces
    kx = 0.0                                                        # eta = A at both seals, at t = pi/(2 w)
    sea = lambda amp: RegularWave(amp, 1e-6, 180.0, "projected")
    x = op.state
    h = 1e-6
    d = (forces.derivative(params, x, sea=sea(h), t_s=np.pi / 2 / sea(h).omega_e(params))
         - forces.derivative(params, x)) / h
    fh, fm = forcing.direct_forcing(params, kx)
    sh, sm = forcing.seal_forcing(params, op, kx)
    assert d[1] * params.mass_slug == pytest.approx((fh + sh).real, rel=1e-4)
    assert d[3] * params.iyy_slug_ft2 == pytest.approx((fm + sm).real, rel=1e-4)


def test_limit_cycle_prediction_against_simulation():
    """20 kts, no fin: the linear pitch mode is unstable; harmonic balance with the damping and gap
    describing functions predicts the self-excited cycle the non-linear model settles on."""
    p = CraftParams()
    ex = exact_model(p)
    cycles = [c for c in limit_cycles(ex) if c.stable]
    assert len(cycles) == 1
    c = cycles[0]
    assert c.state.gap_input_amplitude_ft > c.state.bias_ft > 0      # the bow seal gaps on this cycle
    amp, freq, bow = free_oscillation(p, ex.op.state + c.state.mode.imag, duration_s=40.0, analysis_s=15.0)
    assert np.degrees(c.theta_amplitude_rad) == pytest.approx(amp, rel=0.06)
    assert c.omega_rad_s == pytest.approx(freq, rel=0.01)
    assert bow < 0


def test_forced_harmonic_balance_off_resonance_matches_the_linear_response():
    # far below resonance and at small amplitude nothing gaps: harmonic balance is the linear response
    p = CraftParams(fin_area_ft2=5.0)
    ex = exact_model(p)
    sea = RegularWave(0.01, 1.2, 180.0)
    f, eta = wave_forcing(ex, sea)
    sol = forced(ex, f, eta, sea.omega_e(p))
    lin = np.linalg.solve(1j * sea.omega_e(p) * np.eye(5) - ex.a, f)
    assert sol.converged and sol.stable and sol.n1 == 0.0
    assert sol.state[2] == pytest.approx(lin[2], rel=1e-3)


def test_wave_runs_start_on_the_cycle_where_the_balance_says_it_survives():
    """start="predicted": on the calm-water cycle exactly where the balanced forced solution leaves the pitch
    mode unstable (df_stable = 0: off resonance at 20 kts), at trim where it is stable (at resonance);
    "trim" starts every run at trim; an unknown start is refused naming the valid ones."""
    kw = dict(analysis_periods=2, max_periods=14)
    runs = experiment(CraftParams(), [20.0], [0.2], [0.8, 1.0], start="predicted", **kw)
    assert runs.df_stable.values.ravel().tolist() == [0, 1]
    assert runs.sim_start_cycle.values.ravel().tolist() == [1, 0]
    assert experiment(CraftParams(), [20.0], [0.2], [0.8], start="trim", **kw).sim_start_cycle.values.ravel().tolist() == [0]
    with pytest.raises(ValueError, match="start='sideways': valid are predicted, cycle, trim"):
        experiment(CraftParams(), [20.0], [0.2], [0.8], start="sideways", **kw)
