"""Ride control (ch. VII.B): the actuated fin against the non-linear model, the LQR and Kalman gains against
their Riccati equations (solved by scipy, not python-control), the coherent wave model against the forcing it
stands for, the margins against a second method (a dense grid by hand, python-control's disk margins, the closed
loop's eigenvalues), the 20-kt design rebuilt with python-control alone, the sampled-data variance against the
time-domain runs, the schedule at its design speeds, and the refusals."""

import numpy as np
import pytest
import control
import scipy.linalg

from xr3model import CraftParams, linearize
from xr3model.model import forces
from xr3model.ridecontrol.plant import MEASUREMENTS, OUTPUTS, TRIAL_SEA, WAVE_INPUTS, wave_inputs
from xr3model.ridecontrol.design import Weights, design
from xr3model.ridecontrol.estimator import Sensors
from xr3model.ridecontrol.performance import (closed_loop_matrices, loop_response, margins, sensitivities,
                                              statistics)
from xr3model.ridecontrol.digital import (digital_from, digital_loop, digital_margins, discretize, sampled_pole_radius,
                                          sampled_variances)
from xr3model.ridecontrol.runs import closed_loop_runs
from xr3model.ridecontrol.schedule import schedule
from xr3model.ridecontrol.wave_model import minimum_phase
from xr3model.sea import spectra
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
    """The filter's covariance solves its Riccati equation (residual below 1e-8 of its terms: slycot's solution, by
    python-control, reaches 6e-10 to 5e-9 with the 38-state design model, scipy's 2e-12 to 2e-11) and its gain is
    scipy's, normwise to 1e-6 of the largest gain (measured 6e-9 to 2e-8)."""
    d = designs[speed]
    m = d.matrices
    w = d.g @ d.qn @ d.g.T
    residual = m.aa @ d.p_kf + d.p_kf @ m.aa.T - d.p_kf @ m.cy.T @ np.linalg.solve(d.rn, m.cy @ d.p_kf) + w
    assert np.abs(residual).max() < 1e-8 * (np.abs(m.aa @ d.p_kf).max() + np.abs(w).max())
    p = scipy.linalg.solve_continuous_are(m.aa.T, m.cy.T, w, d.rn)
    gain = p @ m.cy.T @ np.linalg.inv(d.rn)
    assert np.abs(m.l - gain).max() < 1e-6 * np.abs(gain).max()
    assert np.linalg.eigvals(m.aa - m.l @ m.cy).real.max() < 0


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_closed_loop_poles_are_the_regulator_and_the_estimator(designs, speed):
    """On the design model the LQG closed loop has exactly the LQR and Kalman poles (the separation principle);
    on the craft (no wave model, the true plant) it is stable."""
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


# --- the coherent wave model -------------------------------------------------------------------------------------
def test_minimum_phase_of_a_known_minimum_phase_system():
    """The cepstral phase of |H| on a grid from 0 to its Nyquist frequency is the phase of the minimum-phase sampled
    system of that magnitude: for H(z) = (1 − 0.5 z⁻¹)/((1 − 0.9 z⁻¹)(1 + 0.3 z⁻¹)), all poles and zeros inside the
    unit circle, H's own phase."""
    w = np.linspace(0.0, np.pi, 2**12)
    zi = np.exp(-1j * w)
    h = (1 - 0.5 * zi) / ((1 - 0.9 * zi) * (1 + 0.3 * zi))
    assert np.allclose(minimum_phase(np.abs(h)), np.angle(h), atol=1e-6)
    # ... and not that of a non-minimum-phase system of the same magnitude
    h_nmp = (0.5 - zi) / ((1 - 0.9 * zi) * (1 + 0.3 * zi))
    assert np.allclose(np.abs(h_nmp), np.abs(h))
    assert not np.allclose(minimum_phase(np.abs(h_nmp)), np.angle(h_nmp), atol=0.1)


def test_the_wave_model_is_the_one_wave_of_the_forcing():
    """Covariances of the wave inputs from the wave model (a Lyapunov equation) against the spectral integrals of the
    exact forcing, ∫ Re(F_r F_s*) S dω_i: the variances and the heave–pitch cross-covariance, which a model of
    one filter per row sets to zero.  Tolerance: twice the fit's residual of the rows concerned (the model's
    error is that residual of each row's amplitude)."""
    d = design(FIN.replace(speed_kts=20.0), sensors=Sensors(probe_ahead_ft=2.0))
    wi = np.geomspace(0.1, 60.0, 40001)
    _, f, _ = wave_inputs(d.plant, wi, TRIAL_SEA)
    s = TRIAL_SEA.values(wi)
    exact = np.array([[spectra.moment(wi, (f[:, r] * np.conj(f[:, q])).real * s) for q in range(len(WAVE_INPUTS))]
                      for r in range(len(WAVE_INPUTS))])
    model = d.wave_model.covariance()
    res = d.wave_model.residual
    rows = [WAVE_INPUTS.index(n) for n in ("wave_zdot", "wave_omega", "wave_elevation_probe")]
    for r in rows:
        assert model[r, r] == pytest.approx(exact[r, r], rel=2 * (2 * res[r] + res[r] ** 2))
    z, w_ = rows[:2]
    corr_exact = exact[z, w_] / np.sqrt(exact[z, z] * exact[w_, w_])
    corr_model = model[z, w_] / np.sqrt(model[z, z] * model[w_, w_])
    assert abs(corr_exact) > 0.2                                  # the rows are correlated: one wave drives them
    assert corr_model == pytest.approx(corr_exact, abs=2 * (res[z] + res[w_]))


def test_the_design_has_converged_in_the_wave_models_order():
    """The ratio the chapter reports does not depend on the wave model's order: 16 and 20 pole pairs agree to 1e-3."""
    ratios = []
    for pairs in (16, 20):
        d = design(FIN.replace(speed_kts=20.0), wave_model_pairs=pairs)
        so, sc = statistics(d.plant, None, TRIAL_SEA), statistics(d.plant, d.matrices, TRIAL_SEA, d.rn)
        ratios.append(np.sqrt(sc["pitch_acceleration"] / so["pitch_acceleration"]))
    assert ratios[0] == pytest.approx(ratios[1], abs=1e-3)


def test_a_following_sea_is_refused_for_the_one_wave_model():
    from xr3model.ridecontrol.plant import Sea
    with pytest.raises(ValueError, match=r"heading_deg=0.0: .*valid are headings from 90") as err:
        design(FIN.replace(speed_kts=20.0), sea=Sea(heading_deg=0.0))
    assert "\n" not in str(err.value)


def test_the_20kt_design_rebuilt_with_python_control_alone():
    """The issue's rebuild: from the plant and the wave model (the package's fit), python-control alone — ``lqr`` and
    ``lqe`` on the design model, ``interconnect`` for the closed loop, ``frequency_response`` for the wave's part
    over the sea and ``lyap`` for the sensor noise's — gives the chapter's closed/open ratio to 1e-3."""
    d = ride_control.design()                                  # the chapter's design at 20 kts
    plant, wave = d.plant, d.wave_model
    nw = wave.order
    aa = np.block([[plant.a, plant.e @ wave.c], [np.zeros((nw, 6)), wave.a]])
    ba = np.vstack([plant.b, np.zeros((nw, 1))])
    cy = np.hstack([plant.c_y, plant.f_y @ wave.c])
    g = np.hstack([np.concatenate([np.zeros(6), wave.b])[:, None], ba])
    k, _, _ = control.lqr(aa, ba, d.q, d.r, d.n)
    l, _, _ = control.lqe(aa, g, cy, np.diag([1.0, d.input_noise]), d.rn)
    p_sys = plant.statespace()
    est = control.ss(aa - ba @ k - l @ cy, l, -k, 0, inputs=list(plant.measurements), outputs=["delta_cmd"],
                     name="ctrl")
    noise_names = [f"n_{m}" for m in plant.measurements]
    sums = [control.summing_junction([f"{m}_true", f"n_{m}"], m, name=f"sum_{m}") for m in plant.measurements]
    p_sys = control.ss(p_sys.A, p_sys.B, p_sys.C, p_sys.D, inputs=list(p_sys.input_labels),
                       outputs=[f"{m}_true" for m in plant.measurements] + list(OUTPUTS), name="plant")
    loop = control.interconnect([p_sys, est, *sums], inputs=list(WAVE_INPUTS) + noise_names, outputs=list(OUTPUTS))
    ny = len(plant.measurements)
    loop_open = control.ss(p_sys.A, p_sys.B[:, 1:], p_sys.C[ny:], p_sys.D[ny:, 1:])          # the passive fin
    wi = ride_control.Settings().frequencies()
    we, f, _ = wave_inputs(plant, wi, TRIAL_SEA)
    ia = OUTPUTS.index("pitch_acceleration")

    def wave_variance(sys):
        h = control.frequency_response(sys, np.abs(we)).complex          # (outputs, inputs, F); ahead seas: we > 0
        alpha = np.einsum("jf,fj->f", h[ia, :len(WAVE_INPUTS), :], f)
        return spectra.moment(wi, np.abs(alpha) ** 2 * TRIAL_SEA.values(wi))

    bn = loop.B[:, len(WAVE_INPUTS):]
    q = bn @ d.rn @ bn.T
    x = control.lyap(loop.A, (q + q.T) / 2)                  # A X + X Aᵀ + Q = 0
    closed = wave_variance(loop) + float(loop.C[ia] @ x @ loop.C[ia])
    ratio = np.sqrt(closed / wave_variance(loop_open))
    ds = _chapter_ratio()
    assert ratio == pytest.approx(ds, abs=1e-3)


def _chapter_ratio():
    s = ride_control.Settings()
    d = ride_control.design()
    kw = dict(omega_i=s.frequencies())
    so, sc = statistics(d.plant, None, TRIAL_SEA, **kw), statistics(d.plant, d.matrices, TRIAL_SEA, d.rn, **kw)
    return float(np.sqrt(sc["pitch_acceleration"] / so["pitch_acceleration"]))


def test_the_issues_targets_at_20kts():
    """Issue 24's targets in the trial sea at 20 kts: the project's two sensors ≤ 0.21; the bow probe (2 ft, 5e-3
    ft/√Hz) ≤ 0.10 — which this design does not reach: it is held here as the number it is, 0.105 ± 0.002."""
    assert _chapter_ratio() <= 0.21
    s = ride_control.Settings()
    d = ride_control.lqg_design(FIN.replace(speed_kts=20.0), **s.design_kw("probe"))
    so, sc = statistics(d.plant, None, TRIAL_SEA), statistics(d.plant, d.matrices, TRIAL_SEA, d.rn)
    assert np.sqrt(sc["pitch_acceleration"] / so["pitch_acceleration"]) == pytest.approx(0.105, abs=2e-3)


def test_sampled_variances_against_the_time_domain_runs():
    """The sampled-data loop's ratio at 50 Hz from ``sampled_variances`` (the wave model as the sea, a discrete
    Lyapunov equation) against the linear twin of ``closed_loop_runs`` (the exact forcing, RK4, noise samples):
    within three standard errors of a record of this length (the chapter's ``gaussian_sampling_std_of_mean_square``
    gives 6 % for the open loop's 60 s, 2 % for the closed loop's)."""
    d = design(FIN.replace(speed_kts=20.0))
    c = digital_from(*discretize(d, 0.02), 0.02)
    ia = OUTPUTS.index("pitch_acceleration")
    predicted = np.sqrt(sampled_variances(d.plant, d.wave_model, c, d.rn)[ia]
                        / sampled_variances(d.plant, d.wave_model, None, d.rn)[ia])
    runs = closed_loop_runs(FIN.replace(speed_kts=20.0), c, [TRIAL_SEA], duration_s=60.0, settle_s=6.0,
                            n_components=100)
    rms = runs["linear"]["rms_pitch_acceleration"]
    assert rms[1] / rms[0] == pytest.approx(predicted, rel=3 * np.hypot(0.06, 0.02) / 2)
    assert predicted > 2 * _chapter_ratio()           # the 50 Hz loop with its computation delay loses most of it


# --- margins -------------------------------------------------------------------------------------------------
def _crossings(w, y):
    """Interpolated abscissae where y changes sign (log w)."""
    i = np.nonzero(np.sign(y[:-1]) != np.sign(y[1:]))[0]
    lw = np.log(w)
    return np.exp(lw[i] - y[i] * (lw[i + 1] - lw[i]) / (y[i + 1] - y[i]))


@pytest.mark.parametrize("speed", [10.0, 30.0])
def test_margins_against_the_loop_transfer_function_by_hand(designs, speed):
    d = designs[speed]
    mg = margins(d.plant, d.matrices)
    w = np.geomspace(0.01, 5000.0, 30001)
    # L(jw) = -C(jw) P(jw), each factor from its own resolvent (not python-control)
    p_ = np.linalg.solve(1j * w[:, None, None] * np.eye(6) - d.plant.a, np.broadcast_to(d.plant.b, (len(w), 6, 1)))
    pj = d.plant.c_y @ p_
    m = d.matrices
    ac = m.aa - m.ba @ m.k - m.l @ m.cy
    c_ = np.linalg.solve(1j * w[:, None, None] * np.eye(len(ac)) - ac, np.broadcast_to(m.l, (len(w),) + m.l.shape))
    lw = -((-m.k) @ c_ @ pj)[:, 0, 0]
    assert np.allclose(lw[::1000], loop_response(d.plant, m)(w[::1000]), rtol=1e-9)
    mag, phase = np.abs(lw), np.degrees(np.unwrap(np.angle(lw)))
    wgc = _crossings(w, np.log(mag))
    pm = [abs(((np.interp(np.log(x), np.log(w), phase) + 180.0) % 360.0 + 180.0) % 360.0 - 180.0) for x in wgc]
    assert (min(pm) if pm else np.inf) == pytest.approx(mg["phase_margin_deg"], abs=0.05)
    assert np.abs(1 + lw).min() == pytest.approx(mg["stability_margin"], rel=1e-3)
    wpc = _crossings(w, np.sin(np.radians(phase)))                                     # phase through 0 or 180
    at_180 = [x for x in wpc if np.cos(np.radians(np.interp(np.log(x), np.log(w), phase))) < 0]
    if at_180:
        gm = min(abs(20 * np.log10(np.interp(np.log(x), np.log(w), mag))) for x in at_180)
        assert gm == pytest.approx(mg["gain_margin_db"], abs=0.05)
    else:
        assert mg["gain_margin_db"] == np.inf
    # python-control's disk margin with skew 1 (the sensitivity's) is min |1 + L| again, by its own evaluation
    dm, _, _ = control.disk_margins(-(m.statespace() * d.plant.sensors()), w[::8], skew=1.0)
    assert float(dm) == pytest.approx(mg["stability_margin"], rel=2e-3)
    # the issue's targets
    assert mg["stability_margin"] > 0.5 and mg["phase_margin_deg"] > 45 and mg["gain_margin_db"] > 6


def _gain_margin_by_eigenvalues(d, dt=None):
    """The gain margins (dB, both ways) as the smallest factors on the fin command that put a closed-loop pole on the
    stability boundary (bisection on the closed-loop eigenvalues): a second method, no frequency response."""
    m, plant = d.matrices, d.plant
    if dt is None:
        def unstable(gain):                     # the gain between the controller's command and the fin's servo
            a = closed_loop_matrices(plant, m)[0].copy()
            a[:6, 6:] *= gain
            return np.linalg.eigvals(a).real.max() >= 0
    else:
        c = digital_from(*discretize(d, dt), dt)
        phi = scipy.linalg.expm(np.block([[plant.a * dt, plant.b * dt], [np.zeros((1, 7))]]))
        ad, bd = phi[:6, :6], phi[:6, 6:]

        def unstable(gain):                     # the sampled-data loop as closed_loop_runs runs it
            a = np.block([[ad, -gain * bd @ c.k], [c.gy @ plant.c_y, c.f - c.gu @ c.k]])
            return np.abs(np.linalg.eigvals(a)).max() >= 1
    out = []
    for lo, hi in ((1.0, 1e4), (1.0, 1e-4)):
        if not unstable(hi):
            out.append(np.inf)
            continue
        for _ in range(80):
            mid = np.sqrt(lo * hi)
            lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
        out.append(abs(20 * np.log10(np.sqrt(lo * hi))))
    return min(out)


@pytest.mark.parametrize("speed", [10.0, 30.0])
def test_gain_margins_against_the_closed_loop_eigenvalues(designs, speed):
    d = designs[speed]
    assert _gain_margin_by_eigenvalues(d) == pytest.approx(margins(d.plant, d.matrices)["gain_margin_db"], abs=0.05)
    c = digital_from(*discretize(d, 0.02), 0.02)
    dig = digital_margins(d.plant, c)
    assert _gain_margin_by_eigenvalues(d, 0.02) == pytest.approx(dig["gain_margin_db"], abs=0.05)
    # the sampled loop's min |1 + L| against python-control's disk margin (skew 1) of the discrete loop up to Nyquist
    dm, _, _ = control.disk_margins(digital_loop(d.plant, c), np.geomspace(0.01, np.pi / 0.02 * 0.999, 4000), skew=1.0)
    assert float(dm) == pytest.approx(dig["stability_margin"], rel=2e-3)


def test_sensitivities_are_those_of_the_loop(designs):
    d = designs[20.0]
    s, t = sensitivities(d.plant, d.matrices)
    w = np.geomspace(0.1, 500.0, 50)
    sj = np.array([complex(np.ravel(s(1j * x))[0]) for x in w])
    tj = np.array([complex(np.ravel(t(1j * x))[0]) for x in w])
    lj = loop_response(d.plant, d.matrices)(w)
    assert np.allclose(sj, 1 / (1 + lj), rtol=1e-8)
    assert np.allclose(tj, lj / (1 + lj), rtol=1e-8)


# --- the schedule and the digital controller -----------------------------------------------------------------
def test_the_schedule_looks_up_the_nearest_design():
    sched = schedule(FIN, [10.0, 20.0, 30.0])
    for v, d in zip(sched.speeds_kts, sched.designs):
        assert sched.at(v) is d.matrices
        assert np.allclose(sched.controller(v).A, d.controller.A)
    assert sched.at(14.9) is sched.designs[0].matrices and sched.at(15.1) is sched.designs[1].matrices
    assert sched.at(5.0) is sched.designs[0].matrices and sched.at(35.0) is sched.designs[-1].matrices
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
    assert plant.ninputs == 1 + len(WAVE_INPUTS) and set(OUTPUTS) <= set(plant.output_labels)
    assert d.loop().ninputs == d.loop().noutputs == 1
