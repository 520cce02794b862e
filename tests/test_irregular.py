"""Irregular seas: spectra against closed forms and DNV's published fits, the ISO 2631-1 weightings against
the standard's table, incident- against encounter-frequency moments, Rice's formula, the exact sampling
error of a random-phase record, the time-domain linear model against the spectral moments, and the
chapter's settings."""

import numpy as np
import pytest
import scipy.stats

from xr3model import CraftParams, linearize
from xr3model.frequency import habitability, irregular
from xr3model.sea import seaway, spectra
from xr3model.timedomain import irregular_runs
from xr3model.study import registry
from xr3model.model.trim import trim
from xr3model.study.chapters import irregular_seas, seas

TP = 2 * np.pi / 2.2


# --- spectra -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("n", [-1, 0, 1, 2])
def test_ittc_moments_closed_form(n):
    w = np.geomspace(0.05, 400.0, 200_000)
    s = spectra.pierson_moskowitz(w, 1.3, 6.0)
    assert np.trapezoid(w**n * s, w) == pytest.approx(spectra.ittc_moment(n, 1.3, 6.0), rel=2e-4)


def test_ittc_periods_are_the_published_ratios():
    """Pierson-Moskowitz: T_z = 0.7104 T_p and T_1 = 0.7718 T_p (DNV-RP-C205 §3.5.5)."""
    m0, m1, m2 = (spectra.ittc_moment(n, 1.0, 10.0) for n in (0, 1, 2))
    assert 2 * np.pi * np.sqrt(m0 / m2) / 10.0 == pytest.approx(0.7104, abs=5e-4)
    assert 2 * np.pi * m0 / m1 / 10.0 == pytest.approx(0.7718, abs=5e-4)


@pytest.mark.parametrize("gamma", [1.0, 2.0, 3.3, 5.0, 7.0])
def test_jonswap_normalisation_and_dnv_period_fits(gamma):
    """m0 = H_s^2/16 exactly; DNV's A_gamma within 2 %; T_z/T_p and T_1/T_p within 0.5 % of DNV-RP-C205's
    cubic fits in gamma."""
    w = np.geomspace(0.05, 60.0, 300_000)
    s = spectra.jonswap(w, 2.0, 8.0, gamma)
    m0, m1, m2 = (np.trapezoid(w**n * s, w) for n in (0, 1, 2))
    assert m0 == pytest.approx(2.0**2 / 16, rel=1e-4)
    assert spectra.dnv_normalisation(gamma) == pytest.approx(spectra.jonswap_normalisation(gamma), rel=0.02)
    tz = 0.6673 + 0.05037 * gamma - 0.006230 * gamma**2 + 0.0003341 * gamma**3
    t1 = 0.7303 + 0.04936 * gamma - 0.006556 * gamma**2 + 0.0003610 * gamma**3
    assert 2 * np.pi * np.sqrt(m0 / m2) / 8.0 == pytest.approx(tz, rel=5e-3)
    assert 2 * np.pi * m0 / m1 / 8.0 == pytest.approx(t1, rel=5e-3)


def test_jonswap_with_gamma_one_is_the_ittc_spectrum():
    w = np.linspace(0.3, 5.0, 50)
    assert np.allclose(spectra.jonswap(w, 1.0, 5.0, 1.0), spectra.pierson_moskowitz(w, 1.0, 5.0), rtol=1e-8)


@pytest.mark.parametrize("kwargs, name", [(dict(hs_ft=0.0), "hs_ft"), (dict(hs_ft=-1.0), "hs_ft"),
                                          (dict(tp_s=0.5), "tp_s"), (dict(jonswap_gamma=9.0), "jonswap_gamma"),
                                          (dict(seed=2.5), "seed"), (dict(seed="1"), "seed")])
def test_bad_sea_fails_naming_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        irregular_seas.Settings(**kwargs)


def test_steepness_limit():
    # 2 pi Hs/(g Tp^2) above 1/15 at Tp <= 8 s breaks
    with pytest.raises(ValueError, match="tp_s"):
        spectra.check_sea("ittc", 3.0, 1.5, 1.0)
    spectra.check_sea("ittc", 3.0, 3.0, 1.0)
    assert spectra.steepness_limit(11.5) == pytest.approx((1 / 15 + 1 / 25) / 2)


# --- ISO 2631-1 ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["wk", "wf"])
def test_weightings_against_the_standards_table(name):
    f = np.array(list(habitability.TABLE_3[name]))
    table = np.array(list(habitability.TABLE_3[name].values())) / 1000
    ratio = np.abs(habitability.weighting(name, f)) / table
    assert np.all(np.abs(ratio - 1) < 0.01), ratio


def test_msi_of_a_known_dose():
    # ISO 2631-1 Annex D: MSI = MSDV/3; a W_f-weighted 0.5 m/s2 for 2 h gives MSDV 42.4, MSI 14 %
    msdv = habitability.msdv(0.5, 7200.0)
    assert msdv == pytest.approx(42.43, abs=0.01)
    assert habitability.msi_percent(msdv) == pytest.approx(14.14, abs=0.01)


# --- statistics ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def following():
    p = CraftParams(speed_kts=15.0, fin_area_ft2=5.0)
    wi = np.geomspace(0.3, 12.0, 20_000)
    tf = irregular.transfer_functions(p, wi, 15.0, 0.0).isel(heading_deg=0, speed_kts=0)
    return p, wi, tf


def test_incident_and_encounter_moments_agree_in_following_seas(following):
    """The folded encounter spectrum with the Jacobian integrates to the incident-frequency variance,
    through the singularity at omega_e,max = G/(4 V) (following seas at 15 kts)."""
    p, wi, tf = following
    spec = spectra.jonswap(wi, 0.375, TP, 3.3)
    rs = np.abs(tf.tf_pitch.sel(forcing="relative").values) ** 2 * spec
    total = np.trapezoid(rs, wi)
    emax = p.g_ft_s2 / (4 * p.speed_ft_s)
    # integrate the folded spectrum on a grid clustered at the singular point from both sides
    u = np.linspace(0, 1, 4001)[1:-1]
    below = emax * (1 - (1 - u) ** 2)
    above = emax + (60.0 - emax) * u**2
    parts = [np.trapezoid(spectra.encounter_spectrum(p, wi, rs, 15.0, 0.0, g), g) for g in (below, above)]
    assert sum(parts) == pytest.approx(total, rel=2e-3)


def test_rice_rate_and_exceedance_of_a_known_process():
    # x = a cos(w t) + b cos(2 w t) with Gaussian coefficients: m0 = (a^2 + b^2)/2, m2 = (a^2 w^2 + 4 b^2 w^2)/2
    m0, m2 = 0.5 * (1 + 0.25), 0.5 * (1 + 4 * 0.25)
    assert spectra.rice_rate(m0, m2, 0.0) == pytest.approx(np.sqrt(m2 / m0) / (2 * np.pi))
    assert spectra.exceedance_fraction(1.0, 1.96) == pytest.approx(0.025, abs=1e-4)


def test_sampling_std_against_many_realisations():
    """The exact random-phase standard deviation of a record's mean square against 400 seeds."""
    rng = np.random.default_rng(5)
    w = np.sort(rng.uniform(3.0, 5.0, 40))
    c = rng.uniform(0.5, 1.0, 40)
    t = np.linspace(0, 30.0, 3001)
    ms = [np.trapezoid((c[:, None] * np.cos(np.outer(w, t) + rng.uniform(0, 2 * np.pi, 40)[:, None])).sum(0) ** 2, t) / 30
          for _ in range(400)]
    assert abs(np.mean(ms) - np.sum(c**2) / 2) < 3 * np.std(ms) / np.sqrt(len(ms))
    assert np.std(ms) == pytest.approx(spectra.sampling_std_of_mean_square(c, w, 30.0), rel=0.1)


@pytest.mark.parametrize("heading", [180.0, 0.0])
def test_linear_model_in_time_gives_the_spectral_rms(heading):
    """The linear model integrated in time (RK4) in a random-phase sea: its pitch history is the realised sea's
    components' steady responses superposed (``seaway.component_series`` of the transfer function) to 0.5 %
    RMS — the time integration against the frequency-domain algebra, phase by phase (measured: 0.08 % and
    0.03 %) — and its RMS is the spectral RMS within 3 sampling standard deviations.  (A 200 s record does
    not reach the components' ensemble RMS (Σ c²/2)^½: components of close encounter frequencies beat,
    and leave it 2.3 % and 1.6 % off.)"""
    p = CraftParams(speed_kts=15.0, fin_area_ft2=5.0)
    lm = linearize(trim(p))
    sea = seaway.realise("jonswap", 0.375, TP, 3.3, heading, seed=11, n_components=150, ramp_s=10.0)
    run = irregular_runs.linear_run(lm, [(sea, "relative")], 220.0, dt_s=0.04)
    keep = run["time_s"] >= 20.0
    tfc = irregular.transfer_functions(p, sea.omega_i, 15.0, heading, wave_forcings=("relative",)).isel(
        forcing=0, heading_deg=0, speed_kts=0)
    c = sea.amplitude_ft * np.abs(tfc.tf_pitch.values)
    theta = run["theta_rad"][keep, 0]
    steady = seaway.component_series(sea, p, tfc.tf_pitch.values, run["time_s"][keep])
    assert np.sqrt(np.mean((theta - steady) ** 2)) < 0.005 * np.sqrt(np.mean(steady ** 2))
    sim = np.sqrt(np.mean(theta ** 2))
    wi = np.geomspace(0.3, 12.0, 4000)
    tf = irregular.transfer_functions(p, wi, 15.0, heading, wave_forcings=("relative",)).isel(forcing=0, heading_deg=0,
                                                                                              speed_kts=0)
    spectral = np.sqrt(np.trapezoid(np.abs(tf.tf_pitch.values) ** 2 * spectra.jonswap(wi, 0.375, TP, 3.3), wi))
    std = spectra.sampling_std_of_mean_square(c, tfc.omega_e.values, 200.0) / (2 * sim)
    assert abs(sim - spectral) < 3 * std + 0.01 * spectral


def test_gap_statistics_scale_with_the_sea():
    """Gapped fraction Phi(-r0/sigma) and per-cycle probability exp(-r0^2/2 sigma^2), sigma integrated
    independently from the bow-immersion transfer function; the RMS values scale linearly."""
    p = CraftParams(speed_kts=15.0, fin_area_ft2=5.0)
    wi = np.geomspace(0.3, 12.0, 800)
    tf = irregular.transfer_functions(p, wi, 15.0, 180.0, wave_forcings=("relative",)).isel(heading_deg=0, speed_kts=0)
    import xarray as xr
    spec = xr.DataArray(np.stack([spectra.jonswap(wi, h, TP, 3.3) for h in (0.5, 1.0)]), dims=("sea_hs_ft", "omega_i"),
                        coords={"sea_hs_ft": [0.5, 1.0], "omega_i": wi})
    st = irregular.statistics(tf, spec, 0.5, 32.0, 7200.0).isel(forcing=0)
    assert float(st.pitch_rms_deg[1] / st.pitch_rms_deg[0]) == pytest.approx(2.0, rel=1e-9)
    # the bow immersion's standard deviation integrated here from its transfer function and the sea, then
    # the Gaussian gapped fraction and Rice's per-cycle probability for r0 = 0.5 ft
    sig = np.sqrt([np.trapezoid(np.abs(tf.tf_bow_immersion.isel(forcing=0).values) ** 2 * spectra.jonswap(wi, h, TP, 3.3), wi)
                   for h in (0.5, 1.0)])
    assert st.bow_immersion_rms_ft.values == pytest.approx(sig, rel=1e-9)
    assert st.gap_time_fraction.values == pytest.approx(scipy.stats.norm.sf(0.5 / sig), rel=1e-9)
    assert st.gap_cycle_probability.values == pytest.approx(np.exp(-0.25 / (2 * sig**2)), rel=1e-9)


def test_limiting_sea_interpolates_the_first_crossing():
    import xarray as xr
    hs = np.array([0.5, 1.0, 2.0])
    r = xr.DataArray([[[0.25, 0.5, 1.0 * 4]], [[0.5, 0.8, 1.6]]], dims=("criterion", "x", "sea_hs_ft"),
                     coords={"criterion": ["a", "b"], "sea_hs_ft": hs})
    limit, which = irregular.limiting_sea(r)
    # both cross between 1 and 2 ft, interpolated in log-log: a at 2^(1/3) = 1.260, b first, at 1.25
    assert float(limit[0]) == pytest.approx(1.25, rel=1e-9)
    assert str(which.values[0]) == "b"
    limit, which = irregular.limiting_sea(r.sel(criterion=["a"]))
    assert float(limit[0]) == pytest.approx(2 ** (1 / 3), rel=1e-9) and str(which.values[0]) == "a"


def test_chapter_defaults_are_the_trial_sea():
    s = seas.SeaSettings()
    assert s.hs_ft == 0.375 and 2 * np.pi / s.tp_s == pytest.approx(2.2, rel=1e-4)
    assert registry.craft_defaults("irregular_seas").speed_kts == 15.0


@pytest.mark.parametrize("heading", [180.0, 0.0])
def test_gap_rate_converges_with_the_frequency_cut_off(heading):
    """The reported gapping rate (Rice, of the seal's immersion with the wave averaged over its contact) in the
    chapter's sea, 15 kt, moves by less than 2 % when the upper frequency cut-off doubles from the chapter's
    12 to 24 rad/s; the point immersion's rate, kept beside it, grows (its sigma_rdot has a logarithmic tail)."""
    import xarray as xr
    p = CraftParams(speed_kts=15.0, fin_area_ft2=5.0)
    s = irregular_seas.Settings()
    r0 = irregular_seas.contact_r0(p, trim(p))
    out = []
    for top in (s.omega_i_max, 2 * s.omega_i_max):
        wi = np.geomspace(s.omega_i_min, top, int(s.n_frequencies * np.log(top / s.omega_i_min)
                                                  / np.log(s.omega_i_max / s.omega_i_min)))
        tf = irregular.transfer_functions(p, wi, 15.0, heading, wave_forcings=("relative",))
        spec = xr.DataArray(s.wave_spectrum(wi), dims="omega_i", coords={"omega_i": wi})
        out.append(irregular.statistics(tf, spec, r0, p.g_ft_s2, 7200.0))
    change = float(out[1].gap_rate_per_s.squeeze() / out[0].gap_rate_per_s.squeeze() - 1)
    assert abs(change) < 0.02, change
    point = float(out[1].gap_rate_point_per_s.squeeze() / out[0].gap_rate_point_per_s.squeeze() - 1)
    assert point > 0.05, point


def test_trial_sea_gamma_is_dnvs():
    """The trial sea's γ is DNV-RP-C205 §3.5.5.5's for its T_p/√H_s (8.45 s/√m: γ = 1); the rule's three pieces."""
    from xr3model.ridecontrol.plant import TRIAL_SEA
    psi = TRIAL_SEA.tp_s / np.sqrt(TRIAL_SEA.hs_ft * 0.3048)
    assert psi == pytest.approx(8.45, abs=0.01)
    assert TRIAL_SEA.gamma == float(spectra.dnv_gamma(TRIAL_SEA.hs_ft, TRIAL_SEA.tp_s)) == 1.0
    hs = 1.0 / 0.3048                                                  # 1 m: T_p/√H_s is T_p
    assert spectra.dnv_gamma(hs, [3.0, 4.0, 6.0]) == pytest.approx([5.0, np.exp(5.75 - 4.6), 1.0], rel=1e-12)
    assert seas.SeaSettings().jonswap_gamma == TRIAL_SEA.gamma
