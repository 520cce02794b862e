"""The wave surface of (V-9) and the load sums the right-hand side evaluates, against their definitions
written out here."""

from dataclasses import fields

import numpy as np

from xr3model import CraftParams
from xr3model.model import contact, forces
from xr3model.model.trim import trim
from xr3model.sea import waves


def _surface(amplitude, ramp, omega_e, kx, x, t):
    """A s²(3 − 2s) sin(ω_e t + k_x x), s = min(1, t/ramp) (1 without a ramp): (V-9) with its smooth start."""
    s = np.where(ramp > 0, np.minimum(1.0, t / np.where(ramp > 0, ramp, 1.0)), 1.0)
    return amplitude * s * s * (3 - 2 * s) * np.sin(omega_e * t + kx * x)


def test_elevation_is_the_regular_wave_of_v9():
    # the same hull (so the same station array) with other wave numbers k = ω²/G: the kept phases follow the craft
    slow, fast = CraftParams(speed_kts=10.0), CraftParams(speed_kts=30.0, g_ft_s2=31.0)
    amps, wi, ramp = np.array([0.1, 0.3, 0.2]), np.array([1.2, 2.0, 2.9]), np.array([0.0, 15.0, 4.0])
    batch = contact.RegularWave(amps, wi, 180.0, ramp_s=ramp)
    t = np.array([0.5, 7.0, 30.0])
    for p in (slow, fast, slow):
        we = waves.encounter_frequency(p, wi, p.speed_kts, 180.0)
        kx = waves.hull_wavenumber_of(p, wi, 180.0, "thesis")
        draft, theta = trim(p).draft_ft * np.ones(3), np.zeros(3)
        hull = contact.stations(p)[:, None]
        expected = _surface(amps, ramp, we, kx, hull, t)
        # at the hull stations (read-only: their phases are kept) and twice, then at other points
        for _ in range(2):
            eta = batch.elevation(p, contact._station_column(p.length_ft, p.xcg_ft, 1), t)
            np.testing.assert_allclose(eta, expected, rtol=0, atol=1e-14)
        np.testing.assert_allclose(contact.wave_terms(p, draft, theta, batch, t)[3], expected[-1], rtol=0, atol=1e-14)
        other = np.linspace(-3.0, 5.0, 7)[:, None]
        np.testing.assert_allclose(batch.elevation(p, other, t), _surface(amps, ramp, we, kx, other, t),
                                   rtol=0, atol=1e-14)
    one = contact.RegularWave(0.25, 1.7, 180.0, ramp_s=0.0)
    p = fast
    we, kx = one.omega_e(p), one.kx(p)
    np.testing.assert_allclose(one.elevation(p, contact.stations(p), 3.3),
                               0.25 * np.sin(we * 3.3 + kx * contact.stations(p)), rtol=0, atol=1e-14)


def test_loads_sum_every_force_and_every_moment():
    p = CraftParams(speed_kts=25.0, fin_area_ft2=2.0)
    op = trim(p)
    f = forces.loads(p, op.draft_ft + np.array([0.0, 0.2]), op.theta_rad + np.array([0.0, 0.01]), op.pbbar_lbf_ft2,
                     zdot_ft_s=0.5, omega_rad_s=-0.2, wave_bow_ft=0.1, fin_deflection_rad=0.02)
    heave = sum(getattr(f, k.name) for k in fields(f) if k.name.startswith("h_"))
    pitch = sum(getattr(f, k.name) for k in fields(f) if k.name.startswith("p_"))
    assert len(fields(f)) == 18 and np.all(f.h_fin != 0) and np.all(f.h_damp1 != 0)
    np.testing.assert_array_equal(f.heave, heave)
    np.testing.assert_array_equal(f.pitch, pitch)
