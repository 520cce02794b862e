"""The cushion: the P̄b quadratic (IV-2) and the adiabatic mass (IV-3) against their defining equations."""

import numpy as np
import pytest

from xr3model import CraftParams
from xr3model.thesis import statements
from xr3model.model.plenum import clearance, equilibrium_pressure, gauge_pressure, mass_flow, plenum_mass


def test_pbbar_matches_the_table(params):
    claim = statements.TRIM_TABLE_LINEAR["pbbar_lbf_ft2"]
    assert equilibrium_pressure(params) == pytest.approx(claim.value, abs=0.01)


@pytest.mark.parametrize("al", [0.2, 0.35, 0.39, 0.438, 1.0])
def test_pbbar_zeroes_the_mass_flow_and_is_the_smaller_root(al):
    p = CraftParams(al_ft2=al)
    pb = equilibrium_pressure(p)
    assert 0 < pb < p.qi0_ft3_s                       # the other root would reverse the fans
    scale = p.rhoa_slug_ft3 * p.n_fans * p.qi0_ft3_s
    assert abs(mass_flow(p, pb)) < 1e-12 * scale       # (IV-1): Q_in = Q_out
    k = p.cn * p.al_ft2 / p.n_fans                    # (IV-2) by numpy's polynomial roots
    roots = np.roots([1.0, -2 * (p.qi0_ft3_s + k**2 / p.rhoa_slug_ft3), p.qi0_ft3_s**2])
    assert pb == pytest.approx(roots.min(), rel=1e-12)


def test_pbbar_limits():
    # no leak: the fans stall at Q_I0; a huge leak: no pressure is held
    assert equilibrium_pressure(CraftParams(al_ft2=1e-6)) == pytest.approx(35.0, rel=1e-6)
    # large leak: Q_I0 - P -> Q_I0, so P -> rho_a (N Q_I0)^2 / (2 (C_n A_l)^2)
    p = CraftParams(al_ft2=5.0)
    limit = p.rhoa_slug_ft3 * (p.n_fans * p.qi0_ft3_s) ** 2 / (2 * (p.cn * p.al_ft2) ** 2)
    assert equilibrium_pressure(p) == pytest.approx(limit, rel=0.1)


def test_adiabatic_mass_inverts_the_pressure_law(params):
    for pb, vb in [(24.85, 241.0), (5.0, 380.0), (60.0, 100.0)]:
        mb = plenum_mass(params, pb, vb)                          # (IV-3)
        assert gauge_pressure(params, mb, vb) == pytest.approx(pb, rel=1e-12)   # (II-8, II-9)
    # at zero gauge pressure the plenum holds ambient air: M = rho_a V
    assert plenum_mass(params, 0.0, 300.0) == pytest.approx(params.rhoa_slug_ft3 * 300.0)


def test_clearance_is_the_plenum_volume_left_above_five_percent_of_nominal(params):
    """(II-6, II-7) by hand: V_n − A_b (L_d + X_cg tan θ), less A_b η̄_c for a wave inside the cushion,
    less 0.05 V_n; zero exactly where the draft leaves 5 % of V_n."""
    p = params
    draft, theta, wave = 0.7, np.radians(1.2), np.array([0.0, 0.1, -0.2])
    by_hand = p.vn_ft3 - p.ab_ft2 * (draft + p.xcg_ft * np.tan(theta)) - p.ab_ft2 * wave - 0.05 * p.vn_ft3
    np.testing.assert_allclose(clearance(p, draft, theta, wave), by_hand, rtol=1e-14)
    flooded = (0.95 * p.vn_ft3 / p.ab_ft2)                                        # level keel: V_b = 0.05 V_n
    assert clearance(p, flooded, 0.0) == pytest.approx(0.0, abs=1e-9 * p.vn_ft3)
