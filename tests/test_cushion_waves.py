"""The wave inside the cushion and the relative-motion forcing: the long-wave limit, the identities a uniform
rise and a tilt of the water must satisfy, and the linear forcing against the non-linear model."""

import numpy as np
import pytest

from xr3model import CraftParams, linearize
from xr3model.model import contact, forces
from xr3model.frequency import forcing
from xr3model.model.trim import trim
from xr3model.sea import waves
from xr3model.model.contact import RegularWave
from xr3model.frequency.response import frequency_response
from xr3model.model.linear import numerical_jacobian

Z, ZDOT, THETA, OMEGA, MB = range(5)
ROWS = [ZDOT, OMEGA, MB]


@pytest.fixture(scope="module")
def lm():
    return linearize(trim(CraftParams()))


def test_thesis_forcing_fails_the_long_wave_limit():
    """The numbers of the issue: at 20 kts, omega_i = 0.05 rad/s, heave 0.59, pitch per unit slope 166,
    growing like 1/omega^2."""
    ds = frequency_response(CraftParams(), omega_i=[0.025, 0.05], speed_kts=20.0, heading_deg=180.0)
    heave, pitch = np.abs(ds.heave.values[0, 0]), np.abs(ds.pitch.values[0, 0])
    assert heave[1] == pytest.approx(0.59, abs=0.01)
    assert pitch[1] == pytest.approx(166, rel=0.01)
    assert pitch[0] / pitch[1] == pytest.approx(4.0, rel=0.05)


@pytest.mark.parametrize("speed", [10.0, 20.0, 30.0])
def test_relative_forcing_has_the_long_wave_limit(speed):
    """Heave per unit amplitude -> 1 and pitch per unit slope -> 1 in phase with the slope.  What is left in
    pitch is in phase with the wave height: the craft's own vertical acceleration, omega_e^2 a, is of the
    order of the slope's G k a and tilts it, by G times its static tilt under a unit downward acceleration
    (the centre of its heave stiffness is not at the C.G.; no Froude-Krylov pressure carries it here)."""
    p = CraftParams(speed_kts=speed)
    tilt = np.linalg.solve(linearize(trim(p)).a, -np.array([0.0, 1.0, 0.0, 0.0, 0.0]))[THETA] * p.g_ft_s2
    ds = frequency_response(CraftParams(), omega_i=[0.0005, 0.002], speed_kts=speed, heading_deg=180.0,
                            wave_forcing="relative")
    heave, pitch = ds.heave.values[0, 0], ds.pitch.values[0, 0]
    assert np.abs(heave) == pytest.approx(1.0, abs=1e-4)
    assert pitch.imag == pytest.approx(1.0, abs=1e-3)                  # per unit slope, in phase with it
    assert pitch.real == pytest.approx(-tilt, abs=1e-3)
    assert 0.03 < abs(tilt) < 0.2                                      # 0.16 at 10 kts, 0.04 at 30


def test_the_cushion_alone_does_not_fix_the_limit():
    """As omega -> 0 the fans restore the plenum pressure and the cushion's wave drops out: pitch per unit
    slope still diverges with the thesis's buoyancy forcing."""
    ds = frequency_response(CraftParams(), omega_i=[0.005, 0.01], speed_kts=20.0, heading_deg=180.0,
                            wave_forcing="cushion")
    pitch = np.abs(ds.pitch.values[0, 0])
    assert pitch[0] > 1000 and pitch[0] / pitch[1] == pytest.approx(4.0, rel=0.05)


def test_uniform_rise_is_the_craft_sinking(lm):
    """Relative forcing of a uniform rise of the water (k_x = 0) is exactly the z column of A, and of a tilt
    eta = x (the k_x derivative) exactly X_cg times the z column less the theta column."""
    p = lm.op.params
    assert np.allclose(forcing.state_forcing(lm, 0.0, "relative", omega_i=0.0).real, lm.a[:, Z], rtol=1e-12, atol=1e-9)
    e = 1e-6
    tilt = (forcing.state_forcing(lm, e, "relative", omega_i=0.0) - forcing.state_forcing(lm, -e, "relative", omega_i=0.0)) / (2j * e)
    assert np.allclose(tilt.real, p.xcg_ft * lm.a[:, Z] - lm.a[:, THETA], rtol=1e-7, atol=1e-6)


def test_cushion_forcing_is_the_pressure_part_of_the_z_column(lm):
    """A uniform wave inside the cushion acts on the state exactly as the pressure change of a sinkage."""
    # a foot of water inside the cushion takes A_b ft³ from V_b: at fixed M_b the isentropic pressure rises
    # as if M_b rose by M_b A_b / V_b, so the forcing is that much of the non-linear model's M_b column
    op, p = lm.op, lm.op.params
    jac = numerical_jacobian(p, op.state)
    assert np.allclose(forcing.cushion_forcing(lm, 0.0).real, jac[:, MB] * op.mb_slug * p.ab_ft2 / op.vb_ft3,
                       rtol=1e-7, atol=1e-6)
    assert lm.coeff.dpbz == pytest.approx(p.gamma * (op.pbbar_lbf_ft2 + p.pa_lbf_ft2) * p.ab_ft2 / op.vb_ft3, rel=1e-10)


@pytest.mark.parametrize("fin_ft2", [0.0, 5.0])
@pytest.mark.parametrize("model", ["seals", "cushion", "relative"])
@pytest.mark.parametrize("omega_i", [0.6, 1.5, 2.5])
def test_linear_forcing_is_the_derivative_of_the_non_linear_model(model, omega_i, fin_ft2):
    """forcing.state_forcing against finite differences of forces.derivative in the wave amplitude, at t = 0
    (sine part) and a quarter period (cosine part).  Vertical sidewalls remove ch. III's neglected
    dW_s/dL_d, so what is left is quadrature (81 stations for the thesis's buoyancy) and the step."""
    p = CraftParams(deadrise_bow_deg=89.99999, deadrise_stern_deg=89.99999, fin_area_ft2=fin_ft2)
    op = trim(p)
    lm = linearize(op)
    sea = lambda a: RegularWave(a, omega_i, 180.0, "projected", wave_forcing=model)
    h = 1e-6
    quarter = np.pi / 2 / sea(1.0).omega_e(p)
    fd_sin = (forces.derivative(p, op.state, sea=sea(h), t_s=0.0) - forces.derivative(p, op.state)) / h
    fd_cos = (forces.derivative(p, op.state, sea=sea(h), t_s=quarter) - forces.derivative(p, op.state)) / h
    f = forcing.state_forcing(lm, sea(1.0).kx(p), model, omega_i=omega_i)
    tol = 5e-4 if model != "relative" else 2e-5
    for fd, exact in ((fd_sin, f.imag), (fd_cos, f.real)):
        scale = np.maximum(np.abs(f)[ROWS], 1e-3)
        assert np.all(np.abs(fd[ROWS] - exact[ROWS]) / scale < tol), (fd[ROWS], exact[ROWS])


def test_non_linear_uniform_rise_is_the_craft_sinking():
    """In the non-linear model with the relative forcing, water risen by a is the craft sunk by a: the same
    derivative (the wave of k_x = 0 at its crest, amplitude a)."""
    p = CraftParams()
    x = trim(p).state
    a = 0.05
    sea = RegularWave(a, 1e-9, 90.0, "projected", wave_forcing="relative")
    t = np.pi / 2 / sea.omega_e(p)
    risen = forces.derivative(p, x, sea=sea, t_s=t)
    sunk = forces.derivative(p, x + np.array([a, 0, 0, 0, 0]))
    assert np.allclose(risen, sunk, rtol=1e-9, atol=1e-9)


def test_wave_pumping_rate():
    """At fixed state the plenum pressure changes with the wave under the cushion at the isentropic rate
    (Gamma P_b / V_b) Q_w, Q_w = A_b d(eta_c)/dt the volume flux the surface sweeps."""
    p = CraftParams()
    op = trim(p)
    sea = RegularWave(0.2, 2.0, 180.0, "projected", wave_forcing="cushion")
    we, kx = sea.omega_e(p), sea.kx(p)
    t, h = 0.3, 1e-6
    dp = (forces.pressure(p, op.state, sea, t + h) - forces.pressure(p, op.state, sea, t - h)) / (2 * h)
    cushion = waves.section_mean(kx, -p.length_ft / 2, p.length_ft / 2)
    q_w = p.ab_ft2 * 0.2 * (1j * we * cushion * np.exp(1j * we * t)).imag
    vb = op.vb_ft3 - p.ab_ft2 * contact.hull_terms(p, sea, t)[0]
    pb = forces.pressure(p, op.state, sea, t) + p.pa_lbf_ft2
    assert dp == pytest.approx(p.gamma * pb / vb * q_w, rel=1e-6)


def test_seals_default_keeps_the_contact_model():
    """A RegularWave without a forcing is the contact model of before (no cushion, no relative terms)."""
    p = CraftParams()
    sea = RegularWave(0.1, 2.0, 180.0)
    assert sea.wave_forcing == "seals" and contact.hull_terms(p, sea, 0.4) == (0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="forcing"):
        RegularWave(0.1, 2.0, 180.0, wave_forcing="plenum")


def test_cushion_waves_close_most_of_the_heave_gap():
    """The wave inside the cushion raises the ahead-sea heave response over 1 to 10 rad/s by about the
    11-15 dB the thesis found between its model and Loads and Motions (ch. V.E.1)."""
    p = CraftParams()
    w = np.geomspace(1.0, 10.0, 200)
    base = frequency_response(p, omega_e=w, speed_kts=[10.0, 20.0], heading_deg=180.0)
    wet = frequency_response(p, omega_e=w, speed_kts=[10.0, 20.0], heading_deg=180.0, wave_forcing="cushion")
    gain = np.median((wet.heave_db - base.heave_db).values[0], axis=-1)
    assert np.all((gain > 10.0) & (gain < 15.0))


# --- the long-wave limit and the plenum pressure (irregular-seas corrections) ------------------------------
@pytest.mark.parametrize("fin_ft2", [0.0, 5.0])
@pytest.mark.parametrize("heading", [180.0, 0.0])
def test_relative_forcing_rides_a_long_wave_with_or_without_the_fin(fin_ft2, heading):
    """At ω_i 0.005 rad/s (a 2.5 km wave) the craft under relative forcing rides the surface: heave per unit
    amplitude and pitch per unit slope within 1 % of 1, at 15 kts ahead and following (the fin's incidence must
    see the water's orbital velocity, or pitch per unit slope grows like 1/ω: 145 at this frequency)."""
    ds = frequency_response(CraftParams(fin_area_ft2=fin_ft2, speed_kts=15.0), omega_i=[0.005], speed_kts=15.0,
                            heading_deg=heading, wave_forcing="relative", hull_wavenumber="projected")
    assert abs(ds.heave.values.item()) == pytest.approx(1.0, abs=0.01)
    assert abs(ds.pitch.values.item()) == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("model", ["cushion", "relative"])
@pytest.mark.parametrize("omega_i", [1.2, 2.2, 3.0])
def test_linear_plenum_pressure_is_the_non_linear_models(model, omega_i):
    """The frequency-domain P̄_b of a 0.01 ft wave (C x plus the wave's own volume term, D_pbz η̄_c) against the
    first harmonic of the non-linear model's pressure in that wave, 15 kts ahead with the 5 ft² fin (pitch
    stable): within 2 %.  Vertical sidewalls remove what ch. III's linearisation neglects (dW_s/dL_d), so the
    difference left is the pressure algebra's.  Without the volume term the transfer function is tens of times
    too large."""
    from xr3model.series import harmonics
    from xr3model.timedomain.simulate import wave_run
    p = CraftParams(fin_area_ft2=5.0, speed_kts=15.0, deadrise_bow_deg=89.99999, deadrise_stern_deg=89.99999)
    assert np.all(np.linalg.eigvals(linearize(trim(p)).a).real < 0)
    a = 0.01
    run = wave_run(p, RegularWave(a, omega_i, 180.0, "projected", wave_forcing=model), settle_periods=8,
                   analysis_periods=4, samples_per_period=24, ramp_periods=3, rtol=1e-7)     # 0.1 % here, as at 24 periods
    _, lines, _ = harmonics(run.time_s[run.window], run.pbbar_lbf_ft2[run.window], run.omega_e)
    ds = frequency_response(p, omega_i=[omega_i], speed_kts=15.0, heading_deg=180.0, wave_forcing=model,
                            hull_wavenumber="projected")
    linear = a * complex(ds.pbbar.values.item())
    assert abs(lines[1.0] - linear) < 0.02 * abs(linear), (lines[1.0], linear)


def test_frequency_domain_pressure_is_the_linear_time_domain_runs():
    """The same P̄_b transfer function against the linear model integrated in time in a one-component sea
    (``irregular_runs.linear_run``, RK4 at 0.01 s), relative forcing with the fin: within 1 %."""
    from xr3model.series import harmonics
    from xr3model.sea.seaway import IrregularSea
    from xr3model.timedomain.irregular_runs import linear_run
    p = CraftParams(fin_area_ft2=5.0, speed_kts=15.0)
    lm = linearize(trim(p))
    sea = IrregularSea(np.array([2.2]), np.array([0.01]), np.array([0.0]), 180.0, "projected", "relative", ramp_s=10.0)
    run = linear_run(lm, [(sea, "relative")], 120.0, dt_s=0.01)
    keep = run["time_s"] > 60.0
    we = float(sea.omega_e(p)[0])
    _, lines, _ = harmonics(run["time_s"][keep], run["pbbar_lbf_ft2"][keep, 0], we)
    ds = frequency_response(p, omega_i=[2.2], speed_kts=15.0, heading_deg=180.0, wave_forcing="relative",
                            hull_wavenumber="projected")
    linear = 0.01 * complex(ds.pbbar.values.item())
    assert abs(lines[1.0] - linear) < 0.01 * abs(linear), (lines[1.0], linear)
