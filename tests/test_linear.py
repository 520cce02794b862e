"""The linear model (ch. III) against a numerical Jacobian of the non-linear model and the thesis's claims."""

import numpy as np
import pytest

from xr3model import CraftParams, linearize
from xr3model.thesis import checks, statements
from xr3model.thesis.tolerance import LIGHT_DAMPING
from xr3model.model import forces
from xr3model.model.trim import trim
from xr3model.model.linear import numerical_jacobian

Z, ZDOT, THETA, OMEGA, MB = range(5)


def test_entries_derived_exactly_match_the_jacobian(params, op, model):
    jac = numerical_jacobian(params, op.state)
    for i, j in [(ZDOT, MB), (OMEGA, MB), (MB, Z), (MB, MB), (Z, ZDOT), (THETA, OMEGA)]:
        assert jac[i, j] == pytest.approx(model.a[i, j], rel=1e-7), (i, j)
    # the kinematic rows are exact and there is no velocity dependence at rest
    assert np.all(jac[:, [ZDOT, OMEGA]][[ZDOT, OMEGA, MB]] == 0)


def test_z_column_differs_by_the_neglected_sidewall_width_term(params, op, model):
    """ch. III holds W_s1, W_s2 fixed; ∂W_s/∂L_d = 1/(2 tan δ) adds, in buoyancy and planing, exactly this."""
    p = params
    jac = numerical_jacobian(p, op.state)
    fwd, aft = forces.arms(p)
    l1, l2 = forces.mean_drafts(p, op.draft_ft, op.theta_rad)
    k1, k2 = (1 / (2 * np.tan(np.radians(d))) for d in (p.deadrise_bow_deg, p.deadrise_stern_deg))
    rho_g = p.rho_slug_ft3 * p.g_ft_s2
    dh_buoy1, dh_buoy2 = -2 * rho_g * fwd * l1 * k1, -2 * rho_g * aft * l2 * k2
    dh_plan = -(p.cla / 2) * p.rho_slug_ft3 * p.speed_ft_s**2 * p.length_ft * op.theta_rad * (k1 + k2)
    expected_force = (dh_buoy1 + dh_buoy2 + dh_plan) / p.mass_slug
    expected_moment = (-0.5 * fwd * dh_buoy1 + 0.5 * aft * dh_buoy2 + p.planing_arm_ft * dh_plan) / p.iyy_slug_ft2
    assert jac[ZDOT, Z] - model.a[ZDOT, Z] == pytest.approx(expected_force, rel=1e-5)
    assert jac[OMEGA, Z] - model.a[OMEGA, Z] == pytest.approx(expected_moment, rel=1e-5)
    # and the neglected term is small against the entry: 0.1 %
    assert abs(expected_force / model.a[ZDOT, Z]) < 0.002


def test_vertical_sidewalls_make_the_linearisation_exact_up_to_tan_theta():
    # deadrise -> 90 degrees: the width no longer changes with draft; what remains is sec^2(theta0) - 1
    p = CraftParams(deadrise_bow_deg=89.99999, deadrise_stern_deg=89.99999)
    op = trim(p)
    a, jac = linearize(op).a, numerical_jacobian(p, op.state)
    sec2 = 1 / np.cos(op.theta_rad) ** 2 - 1
    scale = np.where(a == 0, 1.0, np.abs(a))
    assert np.max(np.abs(jac - a) / scale) < 3 * sec2 + 1e-6


def test_thesis_matrix_has_four_integrators_and_the_minimal_modes(model):
    ev9 = np.linalg.eigvals(model.a_thesis)
    zeros = ev9[np.abs(ev9) < 1e-8]
    assert len(zeros) == 4                                  # ch. III.F: "four eigenvalues at the origin"
    rest = np.sort_complex(ev9[np.abs(ev9) >= 1e-8])
    assert np.allclose(rest, np.sort_complex(model.eigenvalues()), rtol=1e-9)
    assert np.allclose(np.sort_complex(model.statespace().poles()), np.sort_complex(model.eigenvalues()))


def test_mode_pattern_of_chapter_III_F(model):
    modes = {m.name: m for m in model.modes()}
    assert set(modes) == {"heave-pressure", "pitch", "real"}
    hp, pitch, real = modes["heave-pressure"].eigenvalue, modes["pitch"].eigenvalue, modes["real"].eigenvalue
    # "in the vicinity of -30 +- 30j": ours -36.9 +- 34.6j
    assert -45 < hp.real < -25 and 25 < hp.imag < 45
    # "a real eigenvalue in the vicinity of -.5": ours -0.27
    assert -1.0 < real.real < 0.0
    # "an additional complex pair near 0 +- 4j": |Re| within 10 % of |0 + 4j| ("near": the approximately class)
    assert abs(pitch.real) <= 0.1 * 4.0 and 3.0 < pitch.imag < 6.0
    # "... representing the very lightly-damped pitch response": lightly damped is 0 < zeta < 0.1
    # (tolerance.LIGHT_DAMPING); an unstable pair is not damped at all.  Ours, zeta = -0.0106, is not: the claim
    # modes.pitch_lightly_damped differs, and a mode that passes as damped here must pass the thesis's words.
    zeta = modes["pitch"].zeta
    lightly_damped = 0 < zeta < LIGHT_DAMPING
    assert lightly_damped == (pitch.real < 0 and zeta < LIGHT_DAMPING)
    assert not lightly_damped and zeta == pytest.approx(-0.0106, abs=5e-4)


def test_pitch_frequency_against_the_table(model):
    # the table's 5.02 rad/s is not reproduced by any reading (claims: trim.omega_p_rad_s differs, calibrated); the
    # 20 kt resonance of Fig 19, 5.0 rad/s on the thesis's 51-point grid, is held to half a grid step
    check = next(c for c in checks.CHECKS if c.key == "ahead.pitch_resonance_20kts")
    ours = {m.name: m for m in model.modes()}["pitch"].omega_n_rad_s
    assert check.band().holds(ours), f"ours {ours:.3f} rad/s, thesis {check.claim.value}, {check.band().describe()}"


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_pitch_frequency_follows_the_linear_resonances_of_chapter_V(speed):
    # the thesis's 50 frequencies from 1 to 25 rad/s are 6.8 % apart, so its resonances are good to about 3.4 %;
    # with zeta ~ 0.01 the resonance of the response sits at omega_n: 5 % holds both
    claim = statements.LINEAR_PITCH_RESONANCE[speed]
    ours = {m.name: m for m in linearize(trim(CraftParams(speed_kts=speed))).modes()}["pitch"].omega_n_rad_s
    assert ours == pytest.approx(claim.value, rel=0.05), f"{speed} kts: ours {ours:.3f}, thesis {claim.value} ({claim.source})"


def test_overdamped_heave_pressure_mode_is_named_and_described():
    # 7500 lb at rest: the heave-pressure pair splits into two real roots; pitch stays a pair
    lm = linearize(trim(CraftParams(weight_lbf=7500.0, speed_kts=0.0)))
    modes = {m.name: m for m in lm.modes()}
    assert set(modes) == {"heave-pressure", "pitch", "real"}
    l1, l2 = modes["heave-pressure"].eigenvalues
    assert l1.imag == l2.imag == 0 and modes["heave-pressure"].zeta > 1
    # a second-order mode with these roots: s^2 + 2 zeta wn s + wn^2 = (s - l1)(s - l2)
    wn, zeta = modes["heave-pressure"].omega_n_rad_s, modes["heave-pressure"].zeta
    assert np.allclose(np.roots([1, 2 * zeta * wn, wn**2]), sorted([l1.real, l2.real]))
    assert modes["pitch"].eigenvalue.imag > 2
