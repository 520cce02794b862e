"""The step-weight run (ch. IV.C): the linear model two ways, against the non-linear model and Loads and Motions."""

import control
import numpy as np
import pytest

from xr3model.model import forces
from xr3model.thesis import statements
from xr3model.model.trim import trim
from xr3model.model.linear import numerical_jacobian
from xr3model.timedomain.simulate import SERIES, relative_error_pct, step_dataset, weight_step
from xr3model.study.chapters.time_validation import with_loads_and_motions


@pytest.fixture(scope="module")
def run(params):
    return weight_step(params)


def test_thesis_9_state_and_minimal_form_agree(run):
    for key in SERIES:
        assert np.allclose(run.linear[key], run.linear_minimal[key], rtol=1e-9, atol=1e-12), key


def test_initial_acceleration_is_the_step(run, params):
    # listing: Z2DOT0 = -G*WSTEP/(W-WSTEP) (the root trim has no residual to add)
    assert run.linear["z2dot_ft_s2"][0] == pytest.approx(-params.g_ft_s2 * 100 / 6400, rel=1e-9)
    assert run.nonlinear["z2dot_ft_s2"][0] == pytest.approx(-params.g_ft_s2 * 100 / 6400, rel=1e-9)


def _exact_linear_deviation(p, op, wstep, time):
    after = p.replace(weight_lbf=p.weight_lbf - wstep)
    a = numerical_jacobian(after, op.state)
    f0 = forces.derivative(after, op.state)
    sys = control.ss(a, f0.reshape(5, 1), np.eye(5), np.zeros((5, 1)))
    return control.forced_response(sys, time, np.ones_like(time)).outputs


def test_nonlinear_model_converges_to_its_exact_linearisation_quadratically(params, op):
    """Second method: the difference between the non-linear run and the run of its exact Jacobian
    is of second order in the step, so halving the step quarters it."""
    gaps = []
    for wstep in (40.0, 20.0, 10.0):
        r = weight_step(params, wstep_lbf=wstep)
        dz_lin = _exact_linear_deviation(params, op, wstep, r.time_s)[0]
        dz_non = r.nonlinear["draft_in"] / 12 - op.draft_ft
        gaps.append(np.max(np.abs(dz_non - dz_lin)) / np.max(np.abs(dz_non)))
    assert gaps[0] / gaps[1] == pytest.approx(2.0, rel=0.15)      # relative gap ~ wstep: absolute ~ wstep^2
    assert gaps[1] / gaps[2] == pytest.approx(2.0, rel=0.15)


def test_static_gain_against_a_retrim(params, op, run):
    """Second method on the steady state: -A^-1 f(x0) against trimming the 6400 lb craft.

    With the exact Jacobian the two agree to first order in the step. With the ch. III coefficients the
    craft is too soft in static heave, because ch. III holds the deadrise sidewall width fixed
    (buoyancy and planing lose ~550 of ~2100 lbf/ft at constant P_bbar): the thesis's linear draft
    settles 15-30 % further, as ch. IV.C.3 saw ("tending toward a lower steady-state value")."""
    after = params.replace(weight_lbf=6400.0)
    f0 = forces.derivative(after, op.state)
    new = trim(after)
    exact = -np.linalg.solve(numerical_jacobian(after, op.state), f0)
    assert exact[0] == pytest.approx(new.draft_ft - op.draft_ft, rel=0.03)
    assert exact[2] == pytest.approx(new.theta_rad - op.theta_rad, rel=0.05)
    thesis_model = -np.linalg.solve(run.model.a, f0)
    assert 1.15 < thesis_model[0] / (new.draft_ft - op.draft_ft) < 1.30


def test_loads_and_motions_series_are_whole_and_smooth():
    t, draft, pitch = statements.loads_and_motions_step()
    assert len(t) == 61 and np.allclose(np.diff(t), 0.05)
    assert np.isnan(draft).sum() == 2 and np.isnan(pitch).sum() == 1        # left empty, not invented
    assert draft[0] == statements.TRIM_TABLE_LOADS_AND_MOTIONS["draft_in"].value
    assert pitch[0] == statements.TRIM_TABLE_LOADS_AND_MOTIONS["theta_deg"].value
    ok = np.isfinite(draft)
    assert np.all(np.diff(draft[ok]) < 0)                                  # the craft rises throughout
    assert np.nanmax(np.abs(np.diff(pitch, 2))) < 2e-3                      # no digit left misread
    assert len(statements.loads_and_motions_repairs()) >= 30


def test_draft_change_against_loads_and_motions(run):
    _, draft, _ = statements.loads_and_motions_step()
    lm_drop = draft[0] - draft[-1]
    for series in (run.linear, run.nonlinear):
        assert series["draft_in"][0] - series["draft_in"][-1] == pytest.approx(lm_drop, rel=0.15)


def test_dataset_errors_are_the_thesis_definition(run, op):
    """ch. IV.C: the error is "the difference between the data from the two programs, divided by the average
    value of the two".  Recomputed sample by sample from the runs and the listing's Loads and Motions table
    (thesis.loads_and_motions_step), matched by time rather than through the dataset's merge, so a shift
    of the series by a sample or a swapped model fails."""
    ds = with_loads_and_motions(step_dataset(run))
    t_lm, draft_lm, theta_lm = statements.loads_and_motions_step()
    for model, series in (("linear", run.linear), ("nonlinear", run.nonlinear)):
        for short, name, lm in (("draft", "draft_in", draft_lm), ("theta", "theta_deg", theta_lm)):
            ours = series[name][np.searchsorted(run.time_s, t_lm - 1e-9)]
            expected = 100 * (ours - lm) / ((ours + lm) / 2)
            got = ds[f"err_lm_{short}_pct"].sel(model=model).sel(time_s=t_lm, method="nearest").values
            assert np.array_equal(np.isnan(got), np.isnan(lm)), (model, short)        # a lost entry stays lost
            assert np.allclose(got, expected, rtol=1e-12, atol=1e-12, equal_nan=True), (model, short)
    lin, non = run.linear["theta_deg"], run.nonlinear["theta_deg"]
    assert np.allclose(ds.err_nl_theta_pct.values, 100 * (lin - non) / ((lin + non) / 2), rtol=1e-12, atol=1e-12)
    # at t = 0 both programs sit at their own trim: the error is the TABLE OF OPERATING PARAMETERS' Loads and
    # Motions draft (8.55 in) against ours, -0.76 %: "parts per thousand" for draft, as ch. IV.C says
    lm0 = statements.TRIM_TABLE_LOADS_AND_MOTIONS["draft_in"].value
    e0 = float(ds.err_lm_draft_pct.sel(model="linear").isel(time_s=0))
    assert e0 == pytest.approx(100 * (op.draft_in - lm0) / ((op.draft_in + lm0) / 2), rel=1e-12)
    assert 0.1 < abs(e0) < 1.0


def test_relative_error_is_twice_the_tanh_of_half_the_log_ratio():
    """Closed form: with r = a/b, (r - 1)/(r + 1) = tanh(ln(r)/2), so 2 (a - b)/(a + b) = 2 tanh(ln(a/b)/2);
    it is antisymmetric in a, b and tends to the log ratio for a near b."""
    rng = np.random.default_rng(7)
    a, b = rng.uniform(0.1, 10.0, 50), rng.uniform(0.1, 10.0, 50)
    assert np.allclose(relative_error_pct(a, b), 200 * np.tanh(np.log(a / b) / 2), rtol=1e-12)
    assert np.allclose(relative_error_pct(a, b), -relative_error_pct(b, a), rtol=1e-12)
    assert relative_error_pct(1.001, 1.0) == pytest.approx(100 * np.log(1.001), rel=1e-6)  # O(d^3) apart


def test_bad_step_arguments(params):
    with pytest.raises(ValueError, match="wstep_lbf=7000"):
        weight_step(params, wstep_lbf=7000.0)
    with pytest.raises(ValueError, match="dt_s=0"):
        weight_step(params, dt_s=0.0)
