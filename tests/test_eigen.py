"""Parametric eigenvalues: continuity of the tracked branches, the fin against the Jacobian."""

import numpy as np
import pytest

from xr3model import CraftParams, linearize
from xr3model.model import forces
from xr3model.model.trim import trim
from xr3model.model.eigen import follow, sweep, track
from xr3model.model.linear import numerical_jacobian


def test_follow_keeps_crossing_branches_apart():
    # two real roots that cross (sort order would swap them at t = 0.5) and a pair that splits
    t = np.linspace(0, 1, 41)
    a, b = -1 + 2 * t, 1 - 2 * t
    pair = -0.2 + 1j * (1 - t)
    ev = np.column_stack([a, b, pair, np.conj(pair), -3 + 0 * t])
    shuffled = np.array([row[np.argsort(np.abs(row))] for row in ev])      # |lambda| order, which swaps
    got = follow(shuffled)
    first = got[0]
    for col in range(5):
        i = int(np.argmin(np.abs(ev[0] - first[col])))
        assert np.allclose(got[:, col], ev[:, i]), col


def test_tracked_pitch_branch_is_continuous_over_speed():
    ds = track(sweep(CraftParams(), speed_kts=np.arange(0.0, 30.5, 0.5)), "speed_kts")
    names = list(ds.branch_mode.values)
    assert names.count("pitch") == 2 and names.count("heave-pressure") == 2 and names.count("real") == 1
    pitch = ds.branch_real + 1j * ds.branch_imag
    for b in np.nonzero(np.array(names) == "pitch")[0]:
        steps = np.abs(np.diff(pitch.isel(branch=b).values))
        assert steps.max() < 0.2                                  # no jump to another branch
    wn = ds.omega_n_rad_s.sel(mode="pitch").values
    assert np.all(np.diff(wn) > 0)                                # planing stiffens pitch with speed
    # the tracked mode agrees with the pattern naming wherever both apply
    assert np.allclose(wn, sweep(CraftParams(), speed_kts=ds.speed_kts.values).omega_n_rad_s.sel(mode="pitch"))


def test_stability_boundary_over_speed():
    ds = track(sweep(CraftParams(), speed_kts=np.arange(0.0, 20.5, 0.5)), "speed_kts")
    g = ds.growth_rate_s.sel(mode="pitch")
    assert float(g.sel(speed_kts=0.0)) < 0 < float(g.sel(speed_kts=20.0))
    crossing = float(ds.speed_kts[np.argmax(g.values > 0)])
    assert 8.0 < crossing < 10.0


def test_fin_coefficients_against_the_jacobian():
    p = CraftParams(fin_area_ft2=5.0)
    op = trim(p)
    lm, jac = linearize(op), numerical_jacobian(p, op.state)
    for i, j in [(1, 1), (1, 3), (3, 1), (3, 3)]:                 # the fin's rate terms: zdot and omega columns
        assert jac[i, j] == pytest.approx(lm.a[i, j], rel=1e-6), (i, j)
    assert lm.a[1, 1] < 0 and lm.a[3, 3] < 0                       # damping in heave and in pitch
    # closed form of listing 3: dH/dtheta = -CLF rho V^2 S / 2
    q = 6.28 * p.rho_slug_ft3 * p.speed_ft_s**2 * 5.0 / 2
    assert lm.coeff.dhfth == pytest.approx(-q)
    assert lm.coeff.dpfom == pytest.approx(-q / p.speed_ft_s * forces.fin_arm(p) ** 2)


def test_no_fin_is_the_thesis_model():
    a = linearize(trim(CraftParams())).a
    assert a[1, 1] == a[1, 3] == a[3, 1] == a[3, 3] == 0.0


def test_pitch_unstable_speed_against_a_root_of_the_growth_rate():
    """The chapter's instability speed, interpolated on its 0.5-kt grid, against brentq on the pitch mode's
    real part of the linearised model at each speed (no grid): within a tenth of the grid step."""
    from scipy.optimize import brentq
    from xr3model.study import registry
    from xr3model.study.chapters.root_locus import pitch_unstable_speed
    grid = {"speed_max_kts": 12.0, "xcp_values_ft": [0.4], "fin_areas_ft2": [0.0], "cla_values": [1.5]}
    p, ds = registry.resolve("root_locus", grid)[0], registry.run("root_locus", grid)

    def growth(v):
        return {m.name: m for m in linearize(trim(p.replace(speed_kts=v))).modes()}["pitch"].eigenvalue.real

    assert pitch_unstable_speed(ds, p) == pytest.approx(brentq(growth, 5.0, 12.0, xtol=1e-6), abs=0.05)


def test_pitch_frequencies_quoted_by_the_chapter_against_the_modes_at_each_speed():
    """The prose's ω_n, read off the tracked sweep, against the pitch mode of the model linearised at each
    speed on its own (planing, and C_la = 0 at a speed of its own); NaN where the grid lacks a speed."""
    from xr3model.study import registry
    from xr3model.study.chapters.root_locus import pitch_frequencies
    grid = {"speed_max_kts": 20.0, "speed_step_kts": 2.0, "xcp_values_ft": [0.4], "fin_areas_ft2": [0.0],
            "cla_values": [1.5, 0.0]}
    p = registry.resolve("root_locus", grid)[0]
    got = pitch_frequencies(registry.run("root_locus", grid), p)

    def wn(v, cla):
        return {m.name: m for m in linearize(trim(p.replace(speed_kts=v, cla=cla))).modes()}["pitch"].omega_n_rad_s

    assert (got["first_kts"], got["last_kts"]) == (0.0, 20.0)
    for key, v in (("first", 0.0), ("at_10kts", 10.0), ("at_20kts", 20.0), ("last", 20.0)):
        assert got[key] == pytest.approx(wn(v, p.cla), rel=1e-9), key
    assert got["no_planing"] == pytest.approx(wn(7.0, 0.0), rel=1e-6)
    odd = pitch_frequencies(registry.run("root_locus", {**grid, "speed_step_kts": 3.0, "cla_values": [1.5]}), p)
    assert np.isnan(odd["at_10kts"]) and np.isnan(odd["at_20kts"]) and np.isnan(odd["no_planing"])
