"""The equilibrium (ch. IV.A): residuals, the thesis's table, the thesis's own iteration, failures."""

import importlib

import numpy as np
import pytest

from xr3model import CraftParams, TrimError
from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check
from xr3model.thesis.grids import LISTING_SPEED_KTS
from xr3model.model import forces, plenum
from xr3model.model.trim import trim
from xr3model.model.trim import residuals


def test_root_is_an_equilibrium_of_the_nonlinear_model(params, op):
    # every component of the state derivative of ch. II vanishes at the trim state
    xdot = forces.derivative(params, op.state)
    assert abs(xdot[1]) * params.mass_slug < 1e-6                  # lbf
    assert abs(xdot[3]) * params.iyy_slug_ft2 < 1e-6               # ft lbf
    assert abs(xdot[4]) < 1e-12                                    # slug/s: fans balance the leak
    assert xdot[0] == xdot[2] == 0.0
    assert abs(op.residual_force_lbf) < 1e-6 and abs(op.residual_moment_ft_lbf) < 1e-6


@pytest.mark.parametrize("key", ["pbbar_lbf_ft2", "draft_in", "theta_deg"])
def test_trim_against_the_table(params, key):
    # the table was printed by the time-domain listing's own iteration at its card V=33. ft/s (claims page)
    op = trim(params.replace(speed_kts=LISTING_SPEED_KTS), method="thesis")
    claim = statements.TRIM_TABLE_LINEAR[key]
    band = Check("", claim, "", None).band()          # the claim's tolerance class: its printed digits
    ours = {"pbbar_lbf_ft2": op.pbbar_lbf_ft2, "draft_in": op.draft_in, "theta_deg": op.theta_deg}[key]
    assert band.holds(ours), f"{key}: ours {ours:.4f}, thesis {claim.value} ({claim.source}), {band.describe()}"


def test_thesis_iteration_stops_where_the_thesis_says(params, op):
    # ch. IV.A.2: "after two hundred iterations residuals on the order of ten lbf and ten ft-lbf may still be observed"
    it = trim(params, method="thesis")
    assert 1.0 < abs(it.residual_force_lbf) < 30.0 and 1.0 < abs(it.residual_moment_ft_lbf) < 30.0
    # the residual is where the loop stalls, not a slow approach: its partials are taken at the perturbed
    # point, so it settles off the root, and the thesis's two hundred passes leave what the listing's 250 do
    x200, _ = importlib.import_module("xr3model.model.trim")._solve_thesis(params, op.pbbar_lbf_ft2, iterations=200)
    assert residuals(params, op.pbbar_lbf_ft2, *x200) == pytest.approx(
        [it.residual_force_lbf, it.residual_moment_ft_lbf], rel=1e-6)
    # and it sits close to, but not on, the true root
    assert 1e-4 < abs(it.draft_in / op.draft_in - 1) < 0.01
    assert abs(it.theta_deg / op.theta_deg - 1) < 0.01


def test_thesis_iteration_residuals_are_its_offset_through_the_jacobian(params, op):
    """Second method on where the thesis's loop stops: the residuals it leaves must be J (x_it - x_root),
    J the central-difference Jacobian of the force/moment balance at the root.  The remainder is second
    order, of relative size ~ |dx|/x = 0.46 % of draft here, so 1 % is the tolerance."""
    it = trim(params, method="thesis")
    root = np.array([op.draft_ft, op.theta_rad])
    fun = lambda x: residuals(params, op.pbbar_lbf_ft2, *x)
    h = 1e-5 * np.abs(root)
    jac = np.column_stack([(fun(root + h[i] * np.eye(2)[i]) - fun(root - h[i] * np.eye(2)[i])) / (2 * h[i])
                           for i in range(2)])
    predicted = jac @ (np.array([it.draft_ft, it.theta_rad]) - root)
    assert it.residual_force_lbf == pytest.approx(predicted[0], rel=0.01)
    assert it.residual_moment_ft_lbf == pytest.approx(predicted[1], rel=0.01)
    # the loop iterates draft and pitch only; its P_bbar must still balance fans and leak, (II-10 ... II-12)
    # rather than the (IV-2) quadratic it was solved from: the net flow is nil against the fan flow N Q_I0
    fan_flow = params.rhoa_slug_ft3 * params.n_fans * params.qi0_ft3_s
    assert abs(plenum.mass_flow(params, it.pbbar_lbf_ft2)) < 1e-12 * fan_flow


@pytest.mark.parametrize("speed", [0.0, 10.0, 30.0, 40.0])
@pytest.mark.parametrize("weight", [5500.0, 6500.0, 8000.0])
def test_trim_converges_over_the_envelope(speed, weight):
    op = trim(CraftParams(speed_kts=speed, weight_lbf=weight))
    assert abs(op.residual_force_lbf) < 1e-6 and abs(op.residual_moment_ft_lbf) < 1e-6
    assert op.vb_ft3 > 0 and op.draft_ft > 0


def test_heavier_craft_sits_deeper():
    drafts = [trim(CraftParams(weight_lbf=w)).draft_ft for w in (5500.0, 6500.0, 7500.0)]
    assert drafts[0] < drafts[1] < drafts[2]


def test_a_craft_too_light_for_its_hull_says_so():
    # at 5000 lb the cushion carries all but 30 lbf: no balance keeps both ends of the hull in the water
    with pytest.raises(TrimError, match="(no equilibrium at 5000 lbf.*hull in the water|did not converge at 5000 lbf)"):
        trim(CraftParams(weight_lbf=5000.0))


def test_a_weight_the_cushion_cannot_lift_says_so():
    with pytest.raises(TrimError, match="cushion cannot lift") as err:
        trim(CraftParams(weight_lbf=19000.0))
    assert np.isfinite(err.value.residual_force_lbf)


def test_non_convergence_raises_with_residuals(monkeypatch, params):
    monkeypatch.setattr(importlib.import_module("xr3model.model.trim"), "_solve_root", lambda p, pb: (np.array([0.7, 0.02]), 1))
    with pytest.raises(TrimError, match="did not converge") as err:
        trim(params)
    assert abs(err.value.residual_force_lbf) > 1e-6


def test_unknown_method(params):
    with pytest.raises(ValueError, match="method='newton'.*'root', 'thesis'"):
        trim(params, method="newton")
