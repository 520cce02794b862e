"""The batched frequency response (ch. V.A, V.D) against python-control, the thesis's Fig 16 form and the nulls."""

import control
import numpy as np
import pytest
import xarray as xr

from xr3model import CraftParams, linearize
from xr3model.frequency import forcing
from xr3model.model.trim import trim
from xr3model.sea import waves
from xr3model.series import local_extrema
from xr3model.frequency.response import fig16_system, frequency_response, phase_deg
from xr3model.series import db


@pytest.fixture(scope="module")
def ahead():
    return frequency_response(CraftParams(), omega_e=np.geomspace(1.0, 25.0, 1500), speed_kts=[10.0, 20.0, 30.0],
                              heading_deg=180.0)


def test_against_python_control_for_a_fixed_b(ahead):
    p = CraftParams(speed_kts=20.0)
    s = ahead.sel(speed_kts=20.0, heading_deg=180.0)
    fh, fm = forcing.direct_forcing(p, waves.wavenumber(p, s.omega_i.values))
    h = control.frequency_response(linearize(trim(p)).statespace(), s.omega_e.values).complex
    ours = {"heave": s.heave.values, "pitch": s.pitch.values * waves.wavenumber(p, s.omega_i.values)}
    for name, row in (("heave", 0), ("pitch", 2)):
        theirs = h[row, 0] * fh + h[row, 1] * fm
        assert np.max(np.abs(ours[name] - theirs) / np.abs(theirs)) < 1e-9, name


def test_fig16_form_gives_the_direct_response(ahead):
    p = CraftParams(speed_kts=10.0)
    lm = linearize(trim(p))
    s = ahead.sel(speed_kts=10.0, heading_deg=180.0).isel(omega_e=slice(None, None, 37))
    for we, wi in zip(s.omega_e.values, s.omega_i.values):
        hb, pb = forcing.wave_integrals(p, waves.wavenumber(p, wi))
        a10, b10 = fig16_system(lm, we, hb, pb)
        x = np.linalg.solve(1j * we * np.eye(10) - a10, b10)
        k = waves.wavenumber(p, wi)
        assert x[0] == pytest.approx(complex(s.heave.sel(omega_e=we)), rel=1e-9)         # z
        assert x[3] / k == pytest.approx(complex(s.pitch.sel(omega_e=we)), rel=1e-9)     # theta per slope
        assert x[9] == pytest.approx(1j * pb / p.iyy_slug_ft2, rel=1e-12)                  # the dummy state is U2


def test_rates_and_accelerations_are_the_models_own_states_and_equations(ahead):
    """Second method on the rates: not j omega times the position, but the state-space solution's rate
    states z-dot and omega (python-control), and the accelerations from the equations of motion,
    x-dot = A x + B u, evaluated at that solution (M z'' and I_yy theta'' are the net force and moment)."""
    p = CraftParams(speed_kts=20.0)
    lm = linearize(trim(p))
    s = ahead.sel(speed_kts=20.0, heading_deg=180.0)
    k = waves.wavenumber(p, s.omega_i.values)
    fh, fm = forcing.direct_forcing(p, k)
    h = control.frequency_response(lm.statespace(), s.omega_e.values).complex        # (outputs, inputs, F)
    x = h[:5, 0] * fh + h[:5, 1] * fm                                                 # (z, zdot, theta, omega, mb)
    xdot = lm.a @ x + lm.b @ np.array([fh, fm])
    for name, theirs in (("heave_rate", x[1]), ("pitch_rate", x[3] / k),
                         ("heave_acceleration", xdot[1]), ("pitch_acceleration", xdot[3] / k)):
        assert np.max(np.abs(s[name].values - theirs) / np.abs(theirs)) < 1e-9, name


def test_heave_dips_sit_on_the_predicted_nulls(ahead):
    """(V-15): the computed heave has a dip within 3 % of each predicted incident frequency (the pitch
    coupling moves it a little off the integral's zero)."""
    p = CraftParams()
    for v in (10.0, 20.0, 30.0):
        s = ahead.sel(speed_kts=v, heading_deg=180.0)
        dips = np.interp(local_extrema(s.omega_e.values, db(s.heave).values, "min"), s.omega_e.values, s.omega_i.values)
        for wi in forcing.heave_nulls(p.length_ft, p.g_ft_s2):
            if waves.encounter_frequency(p, wi, v, 180.0) < 24.0:
                assert np.min(np.abs(dips - wi) / wi) < 0.03, (v, wi)


def test_pitch_dips_sit_on_the_predicted_nulls(ahead):
    p = CraftParams()
    s = ahead.sel(speed_kts=10.0, heading_deg=180.0)
    dips = np.interp(local_extrema(s.omega_e.values, db(s.pitch).values, "min"), s.omega_e.values, s.omega_i.values)
    for wi in forcing.pitch_nulls(p.length_ft, p.g_ft_s2):
        if waves.encounter_frequency(p, wi, 10.0, 180.0) < 24.0:
            assert np.min(np.abs(dips - wi) / wi) < 0.03, wi


def test_following_seas_need_omega_i_and_keep_branches():
    p = CraftParams()
    with pytest.raises(ValueError, match="heading_deg=0 has following-sea branches: give omega_i"):
        frequency_response(p, omega_e=[1.0, 2.0], speed_kts=20.0, heading_deg=[180.0, 0.0])
    ds = frequency_response(p, omega_i=np.geomspace(0.1, 5.0, 300), speed_kts=20.0, heading_deg=0.0)
    s = ds.isel(speed_kts=0, heading_deg=0)
    branch, we = s.encounter_branch.values, s.omega_e.values
    assert set(branch) == {0, 1, 2}
    assert np.all(we[branch == 2] < 0) and np.all(we[branch < 2] > 0)
    assert np.all(np.diff(we[branch == 0]) > 0) and np.all(np.diff(we[branch == 1]) < 0)
    assert np.all(np.isfinite(s.heave)) and np.all(np.isfinite(s.pitch))


def test_bad_arguments():
    p = CraftParams()
    with pytest.raises(ValueError, match="exactly one of omega_e or omega_i"):
        frequency_response(p, speed_kts=20.0, heading_deg=180.0)
    with pytest.raises(ValueError, match="omega_i must be"):
        frequency_response(p, omega_i=[-1.0, 2.0], speed_kts=20.0, heading_deg=180.0)
    with pytest.raises(ValueError, match="speed_kts=-5"):
        frequency_response(p, omega_i=[1.0], speed_kts=[20.0, -5.0], heading_deg=180.0)


def test_phase_is_unwrapped_against_the_closed_form():
    """Three lightly damped second-order modes in cascade, 1/prod(w_n^2 - w^2 + 2 j zeta w_n w): the phase
    falls continuously from 0 to -540 deg, -sum atan2(2 zeta w_n w, w_n^2 - w^2) (each term in [0, 180]),
    which np.angle alone would fold into (-180, 180].  The frequency is the first of two dims, so the
    unwrapping must follow the named dim, not the last axis."""
    w = np.geomspace(0.1, 100.0, 2000)
    wn, zeta = np.array([1.0, 5.0, 20.0]), np.array([0.05, 0.1, 0.02])
    cols = []
    for scale in (1.0, 1.3):                                        # a second column with shifted modes
        terms = (scale * wn) ** 2 - w[:, None] ** 2 + 2j * zeta * scale * wn * w[:, None]
        cols.append((1 / np.prod(terms, axis=1),
                     -np.degrees(np.sum(np.arctan2(2 * zeta * scale * wn * w[:, None],
                                                   (scale * wn) ** 2 - w[:, None] ** 2), axis=1))))
    h = xr.DataArray(np.column_stack([c[0] for c in cols]), dims=("omega_e", "case"), coords={"omega_e": w})
    ph = phase_deg(h, "omega_e").transpose("omega_e", "case")
    expected = np.column_stack([c[1] for c in cols])
    assert np.allclose(ph.values, expected, atol=1e-9)
    assert expected[-1] == pytest.approx([-540.0, -540.0], abs=2.0)            # 1.2, 1.5 deg short at 100 rad/s
    assert not np.allclose(np.degrees(np.angle(h.values)), expected, atol=1.0)     # folding would be caught


def test_sparse_unwrap_is_numpy_unwrap_value_for_value():
    from xr3model.frequency.response import _phase_deg, _unwrap
    rng = np.random.default_rng(7)
    steps = rng.normal(0.0, 1.2, size=(3, 4, 2000))                 # many steps beyond pi, both signs
    steps[0, 0, 10] = np.pi                                          # the ambiguous boundary, exactly
    steps[0, 0, 11] = -np.pi
    phase = np.angle(np.exp(1j * np.cumsum(steps, axis=-1)))
    assert np.array_equal(_unwrap(phase), np.unwrap(phase, axis=-1))
    x = rng.normal(size=(2, 3, 50)) + 1j * rng.normal(size=(2, 3, 50))
    assert np.array_equal(_phase_deg(x), np.degrees(np.unwrap(np.angle(x), axis=-1)))
    assert np.array_equal(db(x), 10 * np.log10(np.abs(x))) and np.array_equal(db(x, 20.0), 20 * np.log10(np.abs(x)))


def test_rate_and_acceleration_gains_and_phases_are_those_of_their_complex_amplitudes():
    """The dataset derives a rate's gain and phase from the displacement's ((jω_e)^n: n·10 log10|ω_e| and a
    constant turn per row); held against db() and phase_deg() (numpy.unwrap) of the complex amplitudes it
    returns, in head and beam seas, and in following seas where ω_e changes sign along the row (overrun)."""
    p = CraftParams()
    ds = frequency_response(p, omega_i=np.geomspace(0.2, 8.0, 400), speed_kts=[10.0, 30.0],
                            heading_deg=[0.0, 45.0, 90.0, 180.0])
    overrun = (ds.omega_e < 0).any("omega_i") & (ds.omega_e > 0).any("omega_i")
    assert overrun.sel(heading_deg=0.0).all() and not overrun.sel(heading_deg=180.0).any()
    for name in ("heave_rate", "heave_acceleration", "pitch_rate", "pitch_acceleration"):
        assert np.allclose(ds[f"{name}_db"], db(ds[name]), rtol=0, atol=1e-9), name
        assert np.allclose(ds[f"{name}_phase_deg"], phase_deg(ds[name], "omega_i"), rtol=0, atol=1e-9), name
