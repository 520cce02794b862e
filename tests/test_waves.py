"""Waves and wave forcing (ch. V.B-C): the encounter map both ways, the hull integrals, the null conditions."""

import numpy as np
import pytest
from scipy.integrate import quad

from xr3model.frequency import forcing
from xr3model.sea import waves


def test_deep_water_relations(params):
    w = np.array([0.5, 1.0, 3.0])
    assert np.allclose(waves.wavelength(params, w), 2 * np.pi * waves.celerity(params, w) / w)      # (V-6)
    assert np.allclose(waves.wavenumber(params, w) * waves.wavelength(params, w), 2 * np.pi)
    # ch. V.E.1.a: "an incident wave frequency of 3.15 rad/sec, or a wavelength of 20 ft" (printed to 2 digits)
    assert waves.wavelength(params, 3.15) == pytest.approx(20.0, abs=0.5)


def test_following_sea_turning_points(params):
    v = params.speed_ft_s
    wi = np.linspace(0.01, 3.0, 30001)
    we = waves.encounter_frequency(params, wi, params.speed_kts, 0.0)
    i = np.argmax(we)
    assert wi[i] == pytest.approx(params.g_ft_s2 / (2 * v), abs=1e-4)        # (V-22)
    assert we[i] == pytest.approx(params.g_ft_s2 / (4 * v), rel=1e-7)        # (V-23)
    sign_change = wi[np.nonzero(np.diff(np.sign(we)))[0]]
    assert sign_change == pytest.approx([params.g_ft_s2 / v], abs=1e-4)      # overrun past G/V
    # the closed forms against the same turning points found on the 1e-4 rad/s grid
    peak_wi, peak_we, zero_wi = waves.following_extremes(params, params.speed_kts)
    assert peak_wi == pytest.approx(wi[i], abs=1e-4) and peak_we == pytest.approx(we[i], rel=1e-7)
    assert zero_wi == pytest.approx(sign_change[0], abs=1e-4)


@pytest.mark.parametrize("heading", [0.0, 30.0, 90.0, 135.0, 180.0])
def test_inverse_returns_every_branch_and_each_maps_back(params, heading):
    wi = np.geomspace(0.05, 20.0, 400)
    we = waves.encounter_frequency(params, wi, params.speed_kts, heading)
    branches = waves.incident_frequencies(params, we, params.speed_kts, heading)
    # every computed branch maps back to the same encounter frequency, and the true omega_i is one of them
    ok = np.isfinite(branches)
    back = waves.encounter_frequency(params, np.where(ok, branches, 1.0), params.speed_kts, heading)
    assert np.allclose(back[ok], np.broadcast_to(we[:, None], branches.shape)[ok], rtol=1e-9, atol=1e-12)
    hit = np.nanmin(np.abs(branches - wi[:, None]) / wi[:, None], axis=1)
    assert np.all(hit < 1e-9)
    if np.cos(np.radians(heading)) <= 1e-12:
        assert np.all(np.isnan(branches[:, 1]))                              # one-to-one
    else:
        two = np.sum(np.all(ok, axis=1))
        assert two > 0 and np.all(np.isnan(branches[we <= 0, 0]))           # both branches below the peak, one past G/V


def test_ahead_encounter_of_the_thesis(params):
    # ch. V.E.1.a: at 10 kts "a very sharp null occurs at 8.36 rad/sec ... an incident wave frequency of 3.15"
    assert waves.incident_frequencies(params, 8.36, 10.0, 180.0)[0] == pytest.approx(3.15, abs=0.005)
    assert waves.encounter_frequency(params, 3.0, 20.0, 90.0) == 3.0                             # cross seas


@pytest.mark.parametrize("kx", [0.05, 0.3, 0.9, np.pi / 10, 1.7, -0.6])
def test_hull_integrals_against_quadrature(params, kx):
    """(V-12) and (V-14) in closed form against numerical integration of (V-10, V-11, V-13)."""
    p = params
    half, rgw = p.length_ft / 2, p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft
    hb, pb = forcing.wave_integrals(p, kx)
    assert hb == pytest.approx(quad(lambda x: -rgw * np.cos(kx * x), -half, half)[0], rel=1e-10)
    assert pb == pytest.approx(quad(lambda x: rgw * x * np.sin(kx * x), -half, half)[0], rel=1e-9, abs=1e-9)
    fh, fm = forcing.direct_forcing(p, kx)
    re = quad(lambda x: rgw * (x - p.xcg_ft) * np.cos(kx * x), -half, half)[0]
    im = quad(lambda x: rgw * (x - p.xcg_ft) * np.sin(kx * x), -half, half)[0]
    assert fm == pytest.approx(complex(re, im), rel=1e-9)
    assert fh == pytest.approx(complex(quad(lambda x: -rgw * np.cos(kx * x), -half, half)[0],
                                       quad(lambda x: -rgw * np.sin(kx * x), -half, half)[0]), rel=1e-9, abs=1e-9)


def test_no_along_hull_wave_is_whole_hull_buoyancy(params):
    # k_x = 0 (a beam sea, projected): the sidewalls rise together; pitch only through X_cg
    fh, fm = forcing.direct_forcing(params, 0.0)
    assert fh == pytest.approx(-params.rho_slug_ft3 * params.g_ft_s2 * params.ws_ft * params.length_ft)
    assert fm == pytest.approx(params.xcg_ft * fh)
    assert waves.hull_wavenumber_of(params, 2.0, 90.0, "projected") == pytest.approx(0.0, abs=1e-15)
    assert waves.hull_wavenumber_of(params, 2.0, 180.0, "projected") == pytest.approx(waves.wavenumber(params, 2.0))


def test_null_conditions(params):
    hn = forcing.heave_nulls(20.0, 32.0)
    # a heave null is a whole number n of wavelengths on the hull, lambda = L/n; ch. V.E.1.a: "a wavelength of
    # 20 ft" at the first null, and "wavelengths of 10 and 6.6 feet" at the next two (printed to 2 digits)
    assert np.allclose(waves.wavelength(params, hn), 20.0 / np.arange(1, 4), rtol=1e-12)
    assert waves.wavelength(params, hn)[2] == pytest.approx(6.6, abs=0.1)
    hb, _ = forcing.wave_integrals(params, hn**2 / params.g_ft_s2)
    assert np.allclose(hb, 0.0, atol=1e-9)                                      # (V-15) zeroes (V-12)
    pn = forcing.pitch_nulls(20.0, 32.0)
    _, pb = forcing.wave_integrals(params, pn**2 / params.g_ft_s2)
    assert np.allclose(pb, 0.0, atol=1e-8)                                      # (V-16) zeroes PBUOYW
    u = pn**2 / 32.0 * 10.0
    assert np.allclose(np.tan(u), u)


def test_bad_convention_name(params):
    with pytest.raises(ValueError, match="hull_wavenumber='geometric'"):
        waves.hull_wavenumber_of(params, 1.0, 0.0, "geometric")
