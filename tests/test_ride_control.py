"""Ride control (ch. VII.B): the actuated fin against the non-linear model, the LQR and Kalman gains against
their Riccati equations (solved by scipy, not python-control), the margins against the loop transfer function
evaluated by hand, the schedule at its design speeds, and the refusals."""

import numpy as np
import pytest
import control
import scipy.linalg

from xr3model import CraftParams, linearize
from xr3model.model import forces
from xr3model.ridecontrol.plant import MEASUREMENTS, OUTPUTS, TRIAL_SEA, actuated_plant, wave_inputs
from xr3model.ridecontrol.design import Weights, design
from xr3model.ridecontrol.performance import (ZERO_LOOP, closed_loop_matrices, loop_frequency_response, loop_transfer,
                                              margins, sensitivities)
from xr3model.ridecontrol.digital import digital_from, discretize, sampled_pole_radius
from xr3model.ridecontrol.schedule import Schedule, schedule
from xr3model.study import registry
from xr3model.model.trim import trim
from xr3model.study.chapters import ride_control
from xr3model.model.linear import numerical_fin_column, numerical_jacobian

FIN = CraftParams(fin_area_ft2=5.0)


@pytest.fixture(scope="module")
def designs():
    return {v: design(FIN.replace(speed_kts=v)) for v in (10.0, 20.0, 30.0)}


# --- the actuated fin -------------------------------------------------------------------------------------
@pytest.mark.parametrize("speed", [10.0, 30.0])
def test_fin_column_matches_the_jacobian_of_the_non_linear_model(speed):
    p = FIN.replace(speed_kts=speed)
    op = trim(p)
    lm = linearize(op)
    col = lm.b_actuated[:, 2]
    num = numerical_fin_column(p, op.state)
    assert np.allclose(num, col, rtol=1e-7, atol=1e-9), (num, col)
    # off trim (moving, pitched) the fin is still linear in delta: the same column
    x = op.state + np.array([0.01, 0.3, 0.02, -0.1, 0.0])
    assert np.allclose(numerical_fin_column(p, x), col, rtol=1e-6)
    # and the deflection adds to the angle of attack exactly as theta does (forces.loads)
    f = forces.loads(p, op.draft_ft, op.theta_rad, op.pbbar_lbf_ft2, fin_deflection_rad=0.01)
    g = forces.loads(p, op.draft_ft, op.theta_rad + 0.01, op.pbbar_lbf_ft2)
    assert f.h_fin == pytest.approx(g.h_fin, rel=1e-12) and f.p_fin == pytest.approx(g.p_fin, rel=1e-12)
    # its size: dH/d delta = -(C_LF/2) rho S V^2, the moment at the arm L/2 - 1 + X_cg
    q = -(p.fin_lift_slope / 2) * p.rho_slug_ft3 * p.fin_area_ft2 * p.speed_ft_s**2
    assert col[1] == pytest.approx(q / p.mass_slug) and col[3] == pytest.approx(q * forces.fin_arm(p) / p.iyy_slug_ft2)


def test_zero_deflection_and_no_fin_change_nothing(params, op, model):
    x = op.state + np.array([0.01, 0.2, 0.01, 0.1, 0.0])
    assert np.array_equal(forces.derivative(params, x), forces.derivative(params, x, fin_deflection_rad=0.0))
    assert np.all(model.b_actuated[:, 2] == 0)                                # the thesis's craft has no fin
    assert np.array_equal(model.b_actuated[:, :2], model.b)
    assert np.allclose(numerical_jacobian(params, op.state)[:, 1], model.a[:, 1], atol=1e-6)


def test_actuated_statespace_carries_the_direct_terms():
    lm = linearize(trim(FIN))
    sys = lm.statespace(actuated=True)
    assert sys.ninputs == 3 and np.allclose(sys.B[:, 2], lm.b_fin)
    out = list(sys.output_labels)
    assert np.allclose(sys.D[out.index("alfa")], lm.b_actuated[3]) and np.allclose(sys.D[out.index("z2dot")], lm.b_actuated[1])


# --- LQR and Kalman filter ------------------------------------------------------------------------------------
@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_lqr_gain_solves_its_riccati_equation(designs, speed):
    d = designs[speed]
    m = d.matrices
    a, b, q, r, n = m.aa, m.ba, d.q, d.r, d.n
    x = d.x_lqr
    residual = a.T @ x + x @ a - (x @ b + n) @ np.linalg.solve(r, b.T @ x + n.T) + q
    assert np.abs(residual).max() < 1e-8 * np.abs(q).max()
    assert np.allclose(m.k, np.linalg.solve(r, b.T @ x + n.T), rtol=1e-8, atol=1e-12)
    # scipy's solver of the same equation, with the cross term
    xs = scipy.linalg.solve_continuous_are(a, b, q, r, s=n)
    assert np.allclose(x, xs, rtol=1e-6, atol=1e-9 * np.abs(xs).max())
    assert np.linalg.eigvals(a - b @ m.k).real.max() < 0


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_kalman_gain_against_scipy(designs, speed):
    d = designs[speed]
    m = d.matrices
    p = scipy.linalg.solve_continuous_are(m.aa.T, m.cy.T, d.g @ d.qn @ d.g.T, d.rn)
    gain = p @ m.cy.T @ np.linalg.inv(d.rn)
    assert np.allclose(m.l, gain, rtol=1e-6, atol=1e-9 * np.abs(gain).max())
    assert np.linalg.eigvals(m.aa - m.l @ m.cy).real.max() < 0


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_closed_loop_poles_are_the_regulator_and_the_estimator(designs, speed):
    """On the design model the LQG closed loop has exactly the LQR and Kalman poles (the separation principle);
    on the craft (no wave filters, the true plant) it is stable."""
    d = designs[speed]
    m = d.matrices
    n = m.aa.shape[0]
    cl = np.block([[m.aa, -m.ba @ m.k], [m.l @ m.cy, m.aa - m.ba @ m.k - m.l @ m.cy]])
    ev = np.sort_complex(np.linalg.eigvals(cl))
    expected = np.sort_complex(np.concatenate([np.linalg.eigvals(m.aa - m.ba @ m.k), np.linalg.eigvals(m.aa - m.l @ m.cy)]))
    assert np.allclose(ev, expected, rtol=1e-6, atol=1e-6)
    assert len(ev) == 2 * n
    assert np.linalg.eigvals(closed_loop_matrices(d.plant, m)[0]).real.max() < 0
    assert np.all(d.closed_loop().poles().real < 0)


def test_the_shaping_filter_has_the_spectrum_variance_and_peak():
    d = design(FIN)
    f = d.wave_filter
    w = np.geomspace(0.01, 1e6, 800001)
    s = f.spectrum(w)
    # variance K^2/(4 zeta omega0) of unit white noise through K s/(s^2 + 2 zeta omega0 s + omega0^2)
    assert np.allclose(np.trapezoid(s, w, axis=1), f.gain**2 / (4 * f.zeta * f.omega0), rtol=1e-4)
    assert np.allclose(s.max(axis=1), f.gain**2 / (4 * np.pi * f.zeta**2 * f.omega0**2), rtol=1e-4)
    # ... and they are the forcing spectra's: the variance over the incident frequency, the peak over the encounter one
    sea = TRIAL_SEA                                                          # the design sea of design()
    wi = np.geomspace(0.3, 30.0, 20001)
    we, forcing, _ = wave_inputs(d.plant, wi, sea)
    for i, row in enumerate(f.rows):
        rs = np.abs(forcing[:, row]) ** 2 * sea.values(wi)
        assert np.trapezoid(rs, wi) == pytest.approx(f.gain[i] ** 2 / (4 * f.zeta[i] * f.omega0[i]), rel=2e-3)
        se = rs / np.abs(np.gradient(we, wi))                                  # ahead seas: one branch
        assert se.max() == pytest.approx(np.interp(f.omega0[i], we, f.spectrum(we)[i]), rel=2e-2)


# --- margins -------------------------------------------------------------------------------------------------
def _crossings(w, y):
    """Interpolated abscissae where y changes sign (log w)."""
    i = np.nonzero(np.sign(y[:-1]) != np.sign(y[1:]))[0]
    lw = np.log(w)
    return np.exp(lw[i] - y[i] * (lw[i + 1] - lw[i]) / (y[i + 1] - y[i]))


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_margins_against_the_loop_transfer_function_by_hand(designs, speed):
    d = designs[speed]
    mg = margins(d.loop())
    w = np.geomspace(0.01, 5000.0, 200001)
    # L(jw) = -C(jw) P(jw), each factor from its own resolvent (not python-control)
    p_ = np.linalg.solve(1j * w[:, None, None] * np.eye(6) - d.plant.a, np.broadcast_to(d.plant.b, (len(w), 6, 1)))
    pj = d.plant.c_y @ p_
    m = d.matrices
    ac = m.aa - m.ba @ m.k - m.l @ m.cy
    c_ = np.linalg.solve(1j * w[:, None, None] * np.eye(len(ac)) - ac, np.broadcast_to(m.l, (len(w),) + m.l.shape))
    lw = -((-m.k) @ c_ @ pj)[:, 0, 0]
    assert np.allclose(lw[::5000], loop_frequency_response(d.plant, m, w[::5000]), rtol=1e-9)
    mag, phase = np.abs(lw), np.degrees(np.unwrap(np.angle(lw)))
    wgc = _crossings(w, np.log(mag))
    pm = [abs(((np.interp(np.log(x), np.log(w), phase) + 180.0) % 360.0 + 180.0) % 360.0 - 180.0) for x in wgc]
    assert min(pm) == pytest.approx(mg["phase_margin_deg"], abs=0.05)
    lag = [((np.interp(np.log(x), np.log(w), phase) + 180.0) % 360.0) for x in wgc]
    assert min(np.radians(l) / x for l, x in zip(lag, wgc)) == pytest.approx(mg["delay_margin_s"], rel=2e-3)
    assert np.abs(1 + lw).min() == pytest.approx(mg["stability_margin"], rel=1e-3)
    wpc = _crossings(w, np.sin(np.radians(phase)))                                     # phase through 0 or 180
    at_180 = [x for x in wpc if np.cos(np.radians(np.interp(np.log(x), np.log(w), phase))) < 0]
    if at_180:
        gm = min(abs(20 * np.log10(np.interp(np.log(x), np.log(w), mag))) for x in at_180)
        assert gm == pytest.approx(mg["gain_margin_db"], abs=0.05)
    else:
        assert mg["gain_margin_db"] == np.inf
    # the design meets the usual bounds
    assert mg["stability_margin"] > 0.4 and mg["phase_margin_deg"] > 45


def test_the_loops_zero_at_steady_state_is_no_phase_crossover(designs):
    """The gyro and the accelerometer read a rate and an acceleration, so P(0) = 0 and L(0) = 0. python-control
    reports ω = 0 as a phase crossover where L's rounding error comes out negative (on this machine at 35 kts,
    the schedule held beyond its last design, the only one); the gain margin is over the crossovers at ω > 0
    (infinite when there is none), not 1/|rounding error|."""
    plant = actuated_plant(FIN.replace(speed_kts=35.0))
    p0 = plant.c_y @ np.linalg.solve(-plant.a, plant.b)                                 # P(0) = C (0 I − A)⁻¹ B
    assert np.abs(p0).max() < 1e-12 * np.abs(plant.c_y).max() * np.abs(np.linalg.inv(plant.a)).max()
    sched = Schedule((10.0, 20.0, 30.0), tuple(designs[v] for v in (10.0, 20.0, 30.0)))
    lt = loop_transfer(plant, sched.at(35.0))
    gm, _, _, wpc, _, _ = (np.atleast_1d(v) for v in control.stability_margins(lt, returnall=True))
    assert all(1 / g < ZERO_LOOP for g, w in zip(gm, wpc) if w == 0.0)
    finite = [abs(20 * np.log10(g)) for g, w in zip(gm, wpc) if w > 0]
    assert margins(lt)["gain_margin_db"] == (min(finite) if finite else np.inf)


def test_sensitivities_are_those_of_the_loop(designs):
    d = designs[20.0]
    s, t = sensitivities(d.plant, d.matrices)
    w = np.geomspace(0.1, 500.0, 50)
    sj = np.array([complex(np.ravel(s(1j * x))[0]) for x in w])
    tj = np.array([complex(np.ravel(t(1j * x))[0]) for x in w])
    lj = loop_frequency_response(d.plant, d.matrices, w)
    assert np.allclose(sj, 1 / (1 + lj), rtol=1e-8)
    assert np.allclose(tj, lj / (1 + lj), rtol=1e-8)


# --- the schedule and the digital controller -----------------------------------------------------------------
def test_scheduled_gains_are_the_design_gains_at_the_design_speeds():
    sched = schedule(FIN, [10.0, 20.0, 30.0])
    for v, d in zip(sched.speeds_kts, sched.designs):
        m = sched.at(v)
        for name in ("k", "l", "aa", "ba", "cy"):
            assert np.array_equal(getattr(m, name), getattr(d.matrices, name)), (v, name)
        assert np.allclose(sched.controller(v).A, d.controller.A)
    mid = sched.at(15.0)
    assert np.allclose(mid.k, (sched.designs[0].matrices.k + sched.designs[1].matrices.k) / 2)
    assert np.array_equal(sched.at(5.0).k, sched.designs[0].matrices.k)          # held outside the table
    assert np.array_equal(sched.at(35.0).k, sched.designs[-1].matrices.k)
    c = sched.digital_at(20.0, 0.02)
    ad, bd, cy, kd, ld = discretize(sched.designs[1], 0.02)
    assert np.allclose(c.k, kd) and np.allclose(c.gy, ld)


def test_discrete_design_tends_to_the_continuous_one():
    d = design(FIN)
    kd = discretize(d, 1e-4)[3]
    assert np.allclose(kd, d.matrices.k, rtol=2e-2, atol=1e-3 * np.abs(d.matrices.k).max())
    for dt in (0.02, 0.01):
        c = digital_from(*discretize(d, dt), dt)
        assert sampled_pole_radius(d.plant, c) < 1


# --- refusals --------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name, value, words", [
    ("weight_pitch_rate", -1.0, "weight_pitch_rate"),
    ("weight_deflection_rate", 0.0, "weight_deflection_rate"),
    ("weight_pitch_acceleration", float("nan"), "weight_pitch_acceleration"),
])
def test_bad_weights_are_refused_naming_the_parameter(name, value, words):
    with pytest.raises(ValueError, match=words) as err:
        registry.run("ride_control", {name: value})
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("field, value, words", [
    ("pitch_rate", -1.0, "positive semidefinite"), ("deflection_rate", 0.0, "positive definite"),
])
def test_weights_check_says_why(field, value, words):
    w = Weights(**{field: value})
    with pytest.raises(ValueError, match=f"weight_{field}.*{words}"):
        design(FIN, weights=w)
    all_zero = Weights(pitch_acceleration=0.0, pitch_rate=0.0, pitch_angle=0.0)
    with pytest.raises(ValueError, match="all 0"):
        ride_control.Settings(weight_pitch_acceleration=0.0, weight_pitch_rate=0.0, weight_pitch_angle=0.0)
    with pytest.raises(ValueError):
        all_zero.check()


def test_unstabilisable_design_is_refused():
    # without a fin the pitch mode is unstable above about 9 kts and nothing can move it
    with pytest.raises(ValueError, match=r"fin_area_ft2=0\.0: the design is not stabilisable") as err:
        design(CraftParams(speed_kts=20.0))
    assert "unstable" in str(err.value) and "\n" not in str(err.value)
    with pytest.raises(ValueError, match="fin_area_ft2=0.0.*not stabilisable"):
        registry.run("ride_control", {"fin_area_ft2": 0.0})


# --- the chapter ------------------------------------------------------------------------------------------------
def test_python_control_objects_are_handed_out():
    d = ride_control.design()
    assert d.controller.ninputs == 2 and d.controller.noutputs == 1
    assert list(d.controller.input_labels) == list(MEASUREMENTS)
    plant = d.plant.statespace()
    assert plant.ninputs == 1 + 5 and set(OUTPUTS) <= set(plant.output_labels)
    assert d.loop().ninputs == d.loop().noutputs == 1
