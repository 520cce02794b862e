"""The thesis's claims: their verdicts on the golden datasets, the tolerance classes at their boundaries and
against their derivation, the statuses of the table, calibration apart from prediction, the reductions on
closed-form curves, and the stored sensitivity table.

The golden datasets (``tests/golden/<study>.nc``) were made at the reduced parameters of
``tests/golden/params.json``.  ``tests/golden/claims_status.csv`` holds every claim's kind and status there;
a claim whose status changes fails here until the verdicts are regenerated on purpose with
``golden.write_verdicts()`` of ``tests/golden.py`` (which also rewrites ``claims_reproduced.txt``).
"""

import math
import re
from functools import lru_cache
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

import golden as golden_data
from xr3model import series
from xr3model.thesis import calibration, checks, evaluate, features, grids, readings, reductions, statements, tolerance
from xr3model.study import claims_table, io
from xr3model import params
from xr3model.study.chapters import trim_table


GOLDEN = Path(__file__).resolve().parent / "golden"
BOOK = Path(__file__).resolve().parent.parent / "book"
VERDICTS = pd.read_csv(GOLDEN / "claims_status.csv", index_col="key")
REPRODUCED = set((GOLDEN / "claims_reproduced.txt").read_text().split())
KEYS = [c.key for c in checks.CHECKS]


@lru_cache(maxsize=None)
def _table(study):
    return checks.table(io.open_dataset(GOLDEN / f"{study}.nc"), study)


# --- the verdicts on the golden datasets --------------------------------------------------------------
def test_every_claim_has_a_golden_verdict_and_no_verdict_is_stale():
    assert len(KEYS) == len(set(KEYS))
    assert set(VERDICTS.index) == set(KEYS), ("claims without a verdict or verdicts without a claim: regenerate with "
                                               f"`golden.write_verdicts()`: {sorted(set(VERDICTS.index) ^ set(KEYS))}")
    assert REPRODUCED == set(VERDICTS.index[VERDICTS.status == "reproduced"])
    assert set(VERDICTS.status) <= set(checks.STATUSES)
    assert len(KEYS) > 120          # every checkable statement, the "beside" and "not reproducible" ones too


@pytest.mark.parametrize("check", checks.CHECKS, ids=KEYS)
def test_claim_on_the_golden_dataset(check):
    row = _table(check.study).loc[check.key]
    assert row.thesis == check.claim.value and row.source == check.claim.source and row.quote == check.claim.quote
    expected = VERDICTS.loc[check.key]
    assert row.feature == expected.feature, f"{check.key}: now of feature {row.feature!r}, golden {expected.feature!r}"
    assert (row.status, row.kind) == (expected.status, expected.kind), (
        f"{check.key}: now {row.status} ({row.kind}), golden {expected.status} ({expected.kind}); ours {row.ours:.5g}, "
        f"{row.tolerance}; {row.why}.  If the change is meant, regenerate: golden.write_verdicts()")
    band = check.band()
    numeric = band is not None and np.isfinite(row.ours) and not check.criterion and check.claim.resolution != "words"
    if np.isfinite(row.on_grid):                  # judged on the thesis's grid (item 4): the grid point prints as it
        numeric = False
        lo, hi = tolerance.digits_interval(check.claim.value, check.claim.printed)
        if row.status == "reproduced" and "no grid point prints" not in row.why:
            assert lo <= row.on_grid <= hi
    if row.status == "reproduced" and numeric:
        assert band.lo <= row.ours <= band.hi
    if row.status == "differs" and numeric and check.require is None:
        assert not band.lo <= row.ours <= band.hi
    if check.ours is None:
        assert row.status == "not reproducible" and np.isnan(row.ours)


def test_the_table_has_the_columns_the_book_renders():
    t = _table("bode_ahead")
    assert t.index.name == "key"
    assert {"source", "quote", "thesis", "ours", "unit", "difference", "tolerance", "status", "why", "kind",
            "sensitivity", "location"} <= set(t.columns)
    assert set(t.kind) <= {"independent", "calibrated", "consistency", "other model"}


def test_headline_counts_independent_features_apart(tmp_path):
    t = claims_table.evaluate(GOLDEN)
    written = golden_data.write_verdicts(t, tmp_path)            # the verdicts as regenerated: today's stored ones
    assert [p.read_text() for p in written] == [(GOLDEN / p.name).read_text() for p in written]
    c = checks.counts(t)
    assert sum(sum(v.values()) for v in c.values()) == len(t) == len(KEYS)
    assert set(t.status[t.kind == "other model"]) == {"beside"}
    h = checks.headline_counts(t)
    ft = evaluate.feature_table(t)
    ind = ft[ft.kind == "independent"]
    n = int((ind.status == "reproduced").sum())
    assert (h.reproduced, h.judged) == (n, n + int((ind.status == "differs").sum()))
    assert h.numbers == int(ind.number[ind.status == "reproduced"].sum()) and 0 < h.numbers < n
    assert h.robust is not None and 0 < h.robust <= n and set(h.fragile) == set(ind.index[ind.status == "reproduced"])
    assert h.sentence.startswith(f"{n} of {h.judged} independent features reproduced; {h.robust} of them under every "
                                 f"documented reading; {h.numbers} of the {n} are numbers, the rest yes/no statements")
    assert checks.headline(t) == h.sentence
    assert len(ft) < len(t)                                      # features, not sentences
    assert sum(v["reproduced"] for v in h.per_chapter.values()) == n
    assert sum(v["statements"] for v in h.per_chapter.values()) == len(t)


# --- the tolerance classes: their derivation from the source and their boundaries ---------------------
def test_the_thesis_grid_has_51_points_and_its_quoted_frequencies_are_grid_points():
    """25^(k/50): the ch. V frequencies the thesis prints are its grid points, truncated to the printed digits
    (3.3979 -> 3.39); with 50 points (49 steps) none of them would be."""
    g = grids.GRID_V.points()
    assert len(g) == 51 and g[0] == 1.0 and g[-1] == pytest.approx(25.0)
    for printed in ("3.39", "4.68", "5.0", "6.46", "8.36", "11.54", "14"):
        lo, hi = tolerance.digits_interval(float(printed), printed)
        assert np.any((g >= lo) & (g <= hi)), printed
    fifty = 25.0 ** (np.arange(50) / 49)
    assert sum(np.any((fifty >= float(p)) & (fifty < float(p) + tolerance.digit_unit(p)))
               for p in ("3.39", "4.68", "6.46", "8.36", "11.54")) <= 1
    for printed in ("4.26", "3.9"):                                    # ch. VI: 0.1 to 7.85
        lo, hi = tolerance.digits_interval(float(printed), printed)
        assert np.any((grids.GRID_VI.points() >= lo) & (grids.GRID_VI.points() <= hi)), printed
    wi = grids.GRID_VI_FOLLOWING.points()
    assert np.any(np.abs(grids.encounter(wi, 15.0, 0.0) + 4.11) < 0.005)   # -4.11 is (V-8) of a grid point
    assert grids.GRID_V.half_step == pytest.approx(math.log(25) / 100)


@pytest.mark.parametrize("printed, lo, hi", [("8.497", 8.4965, 8.498), ("14", 13.5, 15.0), ("-.5", -0.6, -0.45),
                                             ("1.21", 1.205, 1.22), ("1/4", 0.25, 0.25), ("-40", -41.0, -39.5)])
def test_printed_digits_round_or_truncate(printed, lo, hi):
    claim = statements._n(printed, "1", "synthetic", "")
    band = tolerance.band_digits(claim)
    assert (band.lo, band.hi) == pytest.approx((lo, hi))
    assert band.holds(lo) and band.holds(hi)
    assert not band.holds(np.nextafter(lo, -np.inf)) and not band.holds(np.nextafter(hi, np.inf))


def test_a_grid_band_is_the_grid_point_half_a_step_either_side():
    axis = grids.Axis(grids.GRID_V, "omega_e", 20.0)
    h = grids.GRID_V.half_step
    band = tolerance.band_grid(statements._n("5.0", "rad s-1", "s", "", "grid_v"), axis=axis)
    assert (band.lo, band.hi) == pytest.approx((5.0 * math.exp(-h), 5.0 * math.exp(h)))
    # 4.68 and 5.0 are neighbouring grid points: their bands meet only at the geometric mean between them
    other = tolerance.band_grid(statements._n("4.68", "rad s-1", "s", "", "grid_v"), axis=axis)
    assert other.hi == pytest.approx(band.lo) and other.hi == pytest.approx(math.sqrt(4.6884 * 5.0), rel=1e-4)
    # 20.0 is no grid point (19.33, 20.62): its digits' interval, widened by half a step
    off = tolerance.band_grid(statements._n("20.0", "rad s-1", "s", "", "grid_v"), axis=axis)
    assert (off.lo, off.hi) == pytest.approx((19.95 * math.exp(-h), 20.1 * math.exp(h)))


def test_a_grid_band_in_incident_frequency_is_the_encounter_band_carried_by_v8():
    axis = grids.Axis(grids.GRID_V, "omega_i", 10.0)
    band = tolerance.band_grid(statements._n("3.15", "rad s-1", "s", "", "grid_v"), axis=axis)
    h = grids.GRID_V.half_step
    g = grids.GRID_V.points()[33]                                    # 8.3685: the null at 10 kts
    expect = grids.incident_ahead(np.array([g * math.exp(-h), g * math.exp(h)]), 10.0)
    assert (band.lo, band.hi) == pytest.approx(tuple(expect))
    # and back: the encounter frequencies of the band's ends, ω_i + ω_i² V/G, are half a step from the grid point
    we = grids.encounter(np.array([band.lo, band.hi]), 10.0)
    assert np.log(we / g) == pytest.approx([-h, h])


def test_the_other_classes_at_their_boundaries():
    approx = tolerance.band_approximately(statements._n("12", "1", "s", "", "approximately"))
    assert (approx.lo, approx.hi) == pytest.approx((10.8, 13.2))
    pair = tolerance.band_approximately(statements._n("0", "1", "s", "", "approximately"), scale=4.0)
    assert (pair.lo, pair.hi) == pytest.approx((-0.4, 0.4))
    parts = tolerance.band_parts(statements._n("1e-3", "1", "s", "", "parts"))
    assert parts.holds(1e-3) and parts.holds(0.00999) and not parts.holds(0.01) and not parts.holds(0.00099)
    order = tolerance.band_order(statements._n("10", "1", "s", "", "order"))
    assert order.holds(3.17) and order.holds(31.6) and not order.holds(3.15) and not order.holds(31.7)
    record = tolerance.band_record(statements._n("5.04", "1", "s", "", "record"))
    # a period of 2π/5.04 = 1.2467 s: the 3 s record holds two, 2.4933 s, and 0.05 s of it is 2.005 %
    assert (record.lo, record.hi) == pytest.approx((5.04 * (1 - 0.05 / 2.4933), 5.04 * (1 + 0.05 / 2.4933)), rel=1e-4)
    lm = tolerance.band_lm_grid(statements._n("4", "1", "s", "", "lm_grid"))
    assert (lm.lo, lm.hi) == (3.5, 4.5)


def test_no_claim_carries_a_tolerance_of_its_own():
    for c in checks.CHECKS:
        assert c.claim.resolution in tolerance.TOLERANCE_CLASSES, c.key           # every band comes from a class
        if c.claim.resolution.startswith("grid"):
            assert c.axis is not None and c.axis.grid.name == c.claim.resolution, c.key
        if c.scale is not None:               # only the complex pairs of ch. III.F: 10 % of |a + bj|
            assert c.key.startswith("modes.") and "±" in c.claim.quote, c.key


def test_approximately_only_where_the_text_says_it():
    words = ("approximately", "about", "near", "vicinity", "roughly", "nearly")
    for c in checks.CHECKS:
        if c.claim.resolution == "approximately":
            assert any(w in c.claim.quote for w in words), c.key


def test_a_printed_number_is_in_its_quote():
    for c in checks.CHECKS:
        p = c.claim.printed.lstrip("-")
        if p and c.claim.resolution not in ("parts", "order", "words") and c.claim.kind != "arithmetic":
            assert p in c.claim.quote or {"2": "twice"}.get(p, "?") in c.claim.quote, (c.key, p)


def test_statements_about_figures_with_several_speeds_are_held_at_every_speed():
    keys = set(KEYS)
    for stem in ("l_over_lambda_null_1", "l_over_lambda_null_quarter", "l_over_lambda_pitch_node", "pitch_node_omega_i",
                 "heave_null_n1"):
        assert {f"nulls.{stem}_{v}kts" for v in (10, 20, 30)} <= keys, stem
    assert {"nulls.l_over_lambda_node_1_5_10kts", "nulls.l_over_lambda_node_1_5_20kts"} <= keys
    assert {f"nonlinear.lock_{v}kts" for v in (10, 20, 30)} <= keys


# --- the statuses, on synthetic checks -----------------------------------------------------------------
def test_table_gives_every_status_and_says_which_sibling_matches():
    grid = statements._n("5.0", "rad s-1", "synthetic", "q", "grid_v")
    flat = statements._n("4.68", "rad s-1", "synthetic", "q", "grid_v")
    axis = grids.Axis(grids.GRID_V, "omega_e", 20.0)
    words = statements._w("synthetic", "q")
    lm = statements._n("5.46", "rad s-1", "synthetic", "q", kind="other model")
    synthetic = [
        checks.Check("in", grid, "synthetic", lambda ds, reading: 4.9, axis=axis, feature="f"),
        checks.Check("sibling", flat, "synthetic", lambda ds, reading: 4.9, axis=axis, feature="f"),
        checks.Check("out", grid, "synthetic", lambda ds, reading: 5.5, axis=axis),
        checks.Check("unstable", grid, "synthetic", lambda ds, reading: 5.0, axis=axis, require=lambda ds, reading: (False, "unstable")),
        checks.Check("holds", words, "synthetic", lambda ds, reading: checks.Result(1.0, True, "seen")),
        checks.Check("fails", words, "synthetic", lambda ds, reading: False),
        checks.Check("beside", lm, "synthetic", lambda ds, reading: 4.9),
        checks.Check("nan", grid, "synthetic", lambda ds, reading: float("nan"), axis=axis),
        checks.Check("no_data", grid, "synthetic", None, axis=axis, note="needs data we do not have"),
        checks.Check("elsewhere", grid, "another_study", lambda ds, reading: 5.0, axis=axis),
    ]
    t = checks.table(xr.Dataset(), "synthetic", checks=synthetic)
    assert list(t.index) == [c.key for c in synthetic[:-1]]                      # only this study's
    assert dict(t.status) == {"in": "reproduced", "sibling": "differs", "out": "differs", "unstable": "differs",
                              "holds": "reproduced", "fails": "differs", "beside": "beside", "nan": "not found",
                              "no_data": "not reproducible"}
    assert "matches in instead" in t.why["sibling"] and "unstable" in t.why["unstable"] and t.why["holds"] == "seen"
    assert t.difference["out"] == pytest.approx(0.5) and np.isnan(t.difference["holds"])
    assert t.kind["beside"] == "other model" and t.kind["in"] == "independent"


def test_calibrated_claims_are_the_ones_the_readings_were_chosen_on():
    by = checks.calibrated_by()
    assert set(by) <= set(KEYS), sorted(set(by) - set(KEYS))
    for c in checks.CHECKS:
        assert (c.kind == "calibrated") == (c.key in by and c.claim.kind == "model"), c.key
    assert {"trim.pbbar_lbf_ft2", "trim.draft_in", "trim.theta_deg", "trim.omega_p_rad_s",
            "ahead.pitch_resonance_20kts"} <= set(by)


def test_every_reading_is_on_the_reading_page_and_at_its_parameter():
    page = (BOOK / "reading_the_source.md").read_text()
    for r in readings.READINGS:
        assert r.name in page, r.name
        for key in r.calibrated_on:                  # "nulls.x_10kts, _20kts" names nulls.x_20kts too
            stem = re.sub(r"_\d+kts$", "", key)
            assert key in page or (stem in page and key[len(stem):] in page), (r.name, key)
        if r.parameter is not None:
            assert r.parameter in params.field_names(), r.parameter
            source = params.describe(r.parameter)["source"]
            if r.calibrated_on:                      # the parameter's own source names the claims it was chosen on
                assert "calibrated on" in source and all(k in source for k in r.calibrated_on[:3]), r.parameter


# --- item 1: features, not sentences ------------------------------------------------------------------------
def test_one_null_named_by_three_sentences_is_one_feature():
    f = checks.features()
    for v in (10, 20, 30):
        assert f[f"ahead.heave_null_{v}kts"] == f[f"nulls.heave_null_n1_{v}kts"] == f[f"nulls.l_over_lambda_null_1_{v}kts"]
    assert f["nulls.heave_null_n2_10kts"] == f["nulls.heave_null_n2_alt_10kts"] == f["nulls.l_over_lambda_null_2_10kts"]
    assert f["nulls.heave_null_n3_10kts"] == f["nulls.heave_null_n3_alt_10kts"] == f["nulls.l_over_lambda_null_3_10kts"]
    assert f["nulls.heave_null_n2_10kts"] != f["nulls.heave_null_n3_10kts"] != f["nulls.heave_null_n1_10kts"]
    assert f["ahead.heave_peak_10kts"] == f["nulls.l_over_lambda_pitch_node_10kts"] == f["nulls.pitch_node_omega_i_10kts"]
    assert f["ahead.pitch_peak_10kts"] != f["ahead.heave_peak_10kts"]                # two responses, two features
    assert f["spectra.ahead_pitch_minimum"] != f["spectra.ahead_pitch_rate_rise"]     # 2.0 against our 1.23


def test_the_feature_rule_groups_every_pair_of_located_statements_within_a_quarter_octave():
    """Recomputed pairwise from the loci: same response, kind, speed, heading and claim kind, encounter
    frequencies within a quarter octave, must share a feature; a feature without a declared label or such a
    pair is a single statement."""
    f = checks.features()
    loci = [(c, features.locus(c)) for c in checks.CHECKS]
    loci = [(c, lo) for c, lo in loci if lo is not None]
    assert len(loci) > 40
    for a, la in loci:
        for b, lb in loci:
            same_curve = (la.var, la.kind, la.speed_kts, la.heading_deg, a.claim.kind) == \
                         (lb.var, lb.kind, lb.speed_kts, lb.heading_deg, b.claim.kind)
            if same_curve and abs(math.log(abs(la.omega_e) / abs(lb.omega_e))) <= math.log(tolerance.SEARCH):
                assert f[a.key] == f[b.key], (a.key, b.key)
    # the L/λ and ω_i coordinates carried to ω_e by (V-6) and (V-8): L/λ = 1 at 10 kts is ω_i 3.17, ω_e 8.43
    lo = features.locus(next(c for c in checks.CHECKS if c.key == "nulls.l_over_lambda_null_1_10kts"))
    assert lo.omega_e == pytest.approx(float(grids.encounter(math.sqrt(2 * math.pi * 32.0 / 20.0), 10.0)))
    assert features.status(["reproduced", "differs"]) == "differs"
    assert features.status(["reproduced", "not found"]) == "reproduced"
    assert features.status(["not reproducible"]) == "not reproducible"


def test_the_headline_counts_a_feature_once():
    rows = [dict(key=k, kind="independent", status=s, feature=feat, number=True, study="x")
            for k, s, feat in (("a", "reproduced", "null"), ("b", "reproduced", "null"), ("c", "reproduced", "null"),
                               ("d", "differs", "peak"), ("e", "reproduced", "peak"), ("f", "reproduced", "slope"))]
    t = pd.DataFrame(rows).set_index("key")
    h = evaluate.headline_counts(t, pd.DataFrame(columns=["reading", "alternative", "key", "status", "ours"]))
    assert (h.reproduced, h.judged, h.robust) == (2, 3, None)


# --- item 2: calibration complete -------------------------------------------------------------------------------
def test_calibration_follows_the_readings_rules():
    by = checks.calibrated_by()
    f = checks.features()
    explicit = {k for r in readings.READINGS for k in r.calibrated_on}
    at_mode = {c.key for c in checks.CHECKS for r in readings.READINGS if r.mode and calibration.at_mode(c, r.mode)}
    for c in checks.CHECKS:                          # (c): a feature is calibrated whole
        if c.key in by:
            assert all(k in by for k, v in f.items() if v == f[c.key] and next(
                x for x in checks.CHECKS if x.key == k).claim.kind == "model"), c.key
    seeds = explicit | at_mode
    assert set(by) == {k for k in f if any(f[k] == f[s] for s in seeds) and
                       next(x for x in checks.CHECKS if x.key == k).claim.kind == "model"}
    # the issue's examples: the 15-kt resonance on the 4.10 rad/s mode, the pitch-node claims built on the nodes
    for key in ("spectra.ahead_pitch_rate_peak", "spectra.cross_pitch_resonance", "spectra.following_pitch_resonance",
                "spectra.ahead_pitch_flat_top", "nulls.pitch_node_in_pitch", "nulls.pitch_node_nearly_constant",
                "ahead.pitch_resonance_20kts", "modes.pitch_real"):
        assert key in by and "pitch inertia I_yy" in by[key], key
    # (b) on the model: a located peak within a quarter octave of our 15-kt pitch frequency, and not a null there
    assert calibration.mode_frequencies()[15.0] == pytest.approx(4.10, abs=0.01)
    peak = checks.Check("p", statements._n("4.26", "rad s-1", "s", "q", "grid_vi"), "x",
                        reductions_partial("resonance", "pitch", 4.26, 15.0))
    null = checks.Check("n", statements._n("4.26", "rad s-1", "s", "q", "grid_vi"), "x",
                        reductions_partial("null", "pitch", 4.26, 15.0))
    far = checks.Check("f", statements._n("6.0", "rad s-1", "s", "q", "grid_vi"), "x",
                       reductions_partial("null", "pitch", 6.0, 15.0, kind="max"))
    assert calibration.at_mode(peak, "pitch") and not calibration.at_mode(null, "pitch") and not calibration.at_mode(far, "pitch")
    for key in ("ahead.heave_null_10kts", "spectra.cross_pitch_node_high", "step.pitch_less_damped"):
        assert key not in by, key


def reductions_partial(name, *args, **kw):
    from functools import partial
    return partial(getattr(reductions, name), *args, **kw)


# --- item 4: judged as the thesis's grid printed it --------------------------------------------------------------
def _null_between_grid_points(w0, depth_eps, speed=20.0):
    w = np.geomspace(1.0, 25.0, 4000)
    h = (w - w0 + 1j * depth_eps) / (w + 10.0)
    return xr.Dataset({"heave": (("speed_kts", "heading_deg", "omega_e"), h[None, None])},
                      coords={"speed_kts": [speed], "heading_deg": [180.0], "omega_e": w})


def test_a_null_is_judged_by_the_grid_point_that_shows_it():
    """A null at 13.75 rad/s, between the grid points 13.13 and 14.005, is seen at the latter, which prints '14' as
    the thesis's printout did; a null at 12.9 is seen at 13.13 and does not print '14'."""
    claim = statements._n("14", "rad s-1", "s", "q", "grid_v")
    axis = grids.Axis(grids.GRID_V, "omega_e", 20.0)
    g = grids.GRID_V.points()
    near = _null_between_grid_points(13.75, 0.05)                     # between 13.33 and 14.005, nearer the latter
    r = reductions.judge_on_grid(near, readings.CHOSEN, claim, axis, "heave", 14.0, "min", speed_kts=20.0,
                                 heading_deg=180.0)
    assert r.holds and r.value == pytest.approx(g[41]) and "printed 14" in r.text
    off = _null_between_grid_points(12.9, 0.05)
    r = reductions.judge_on_grid(off, readings.CHOSEN, claim, axis, "heave", 14.0, "min", speed_kts=20.0,
                                 heading_deg=180.0)
    assert not r.holds
    assert reductions.printed_like(3.3979, "3.39") == "3.39" and reductions.printed_like(14.005, "14") == "14"


def test_a_bump_the_grid_does_not_show_is_not_reproduced():
    w = np.geomspace(1.0, 25.0, 4000)
    bump = 1 + 0.07 * np.exp(-((np.log(w / 14.0)) / 0.01) ** 2)     # 0.3 dB, narrower than a grid step
    ds = xr.Dataset({"heave": (("speed_kts", "heading_deg", "omega_e"), bump[None, None] / w)},
                    coords={"speed_kts": [20.0], "heading_deg": [180.0], "omega_e": w})
    claim = statements._n("14", "rad s-1", "s", "q", "grid_v")
    r = reductions.judge_on_grid(ds, readings.CHOSEN, claim, grids.Axis(grids.GRID_V, "omega_e", 20.0), "heave", 14.0,
                                 "max", speed_kts=20.0, heading_deg=180.0)
    assert not r.holds


def test_the_issues_grid_examples():
    t = claims_table.evaluate(GOLDEN)
    for key in ("ahead.heave_null_20kts", "spectra.cross_pitch_null"):       # print as the thesis's numbers on its grid
        assert t.status[key] == "reproduced" and np.isfinite(t.on_grid[key]), key
        assert not checks.Check("", next(c for c in checks.CHECKS if c.key == key).claim, "", None,
                                axis=next(c for c in checks.CHECKS if c.key == key).axis).band().holds(t.ours[key])
    assert t.status["nulls.l_over_lambda_node_3_5_10kts"] == "differs"     # a 0.6 dB bump the grid does not show


# --- item 5: yes/no statements carry a margin ---------------------------------------------------------------------
def test_sharper_needs_more_than_one_grid_step():
    assert tolerance.width_margin(grids.GRID_VI) == pytest.approx(math.log(78.5) / 50)
    w = np.geomspace(0.1, 7.85, 8001)
    one, wider = _second_order(w, 4.2, 0.02), _second_order(w, 4.2, 0.0202)     # width ratio 0.99
    ds = xr.Dataset({"pitch": (("speed_kts", "heading_deg", "omega_e"), np.stack([one, wider])[None]),
                     "pitch_rate": (("speed_kts", "heading_deg", "omega_e"), np.stack([one * w, one])[None])},
                    coords={"speed_kts": [15.0], "heading_deg": [90.0, 180.0], "omega_e": w})
    from xr3model.thesis.checks import pitch_spectra
    r = pitch_spectra.sharper("pitch", 90.0, 4.26, "pitch", 180.0, 4.26, ds, readings.CHOSEN)
    assert r.value == pytest.approx(0.99, abs=3e-3) and not r.holds        # narrower, but by far less than a step


# --- item 7: the categories say what is compared ---------------------------------------------------------------------
def test_other_programs_results_are_other_model_and_a_curve_doing_the_opposite_differs():
    t = claims_table.evaluate(GOLDEN)
    for key in ("nonlinear.lock_10kts", "nonlinear.lock_20kts", "ride.pitch_acceleration_ratio_trial", "ride.not_severe"):
        assert t.kind[key] == "other model" and t.status[key] == "beside", key
    assert t.status["spectra.ahead_pitch_rate_rise"] == "differs" and t.ours["spectra.ahead_pitch_rate_rise"] < 1.5
    why = t.why["step.pitch_rate_ratio"]
    assert "peak to peak" in why and "RMS" in why and "largest" in why


# --- the reductions on closed-form curves ---------------------------------------------------------------
W = np.geomspace(1.0, 25.0, 400)
STEP = np.log(W[1] / W[0])


def _second_order(w, wn, zeta):
    return 1 / (wn**2 - w**2 + 2j * zeta * wn * np.abs(w))


def _bode(values_by_speed, omega_e=W):
    speeds = list(values_by_speed)
    return xr.Dataset({"pitch": (("speed_kts", "omega_e"), np.array([values_by_speed[s] for s in speeds]))},
                      coords={"speed_kts": speeds, "omega_e": omega_e})


def test_curve_selects_sorts_and_takes_thesis_decibels():
    order = np.random.default_rng(3).permutation(len(W))
    ds = _bode({10.0: W[order] ** -2.0, 20.0: W[order] ** -1.0}, omega_e=W[order])
    we, y = reductions.curve(ds, "pitch", 2.0, 10.0, speed_kts=20.0)
    assert np.all(np.diff(we) > 0) and we[0] >= 2.0 and we[-1] <= 10.0
    assert np.allclose(y, -10 * np.log10(we), rtol=1e-12)            # 10 log10 |H| (V-3)


def test_a_resonance_is_found_within_a_quarter_octave_and_refined():
    """|1/(w_n² − w² + 2jζ w_n w)| peaks at w_n (1 − 2ζ²)^½; a higher peak outside the window must not be taken."""
    two = np.where(W < 11.0, _second_order(W, 4.7, 0.05), 10 * _second_order(W, 15.0, 0.02))
    ds = _bode({20.0: two})
    e = reductions.feature(ds, "pitch", 5.0, "max", speed_kts=20.0)
    assert abs(np.log(e.x / (4.7 * np.sqrt(1 - 2 * 0.05**2)))) < 0.1 * STEP
    assert reductions.feature(ds, "pitch", 8.0, "max", speed_kts=20.0) is None      # no peak within 8/2^¼ … 8·2^¼


def test_a_null_and_its_depth():
    """|(w − w0 + jε)/(w + 10)|² is least at w0 + ε²/(w0 + 10); its depth in 10 log10 against the highest point
    half an octave away is known in closed form."""
    w0, eps = 8.36, 0.2
    h = (W - w0 + 1j * eps) / (W + 10.0)
    ds = _bode({10.0: h})
    e = reductions.feature(ds, "pitch", 8.36, "min", speed_kts=10.0)
    assert abs(np.log(e.x / (w0 + eps**2 / (w0 + 10.0)))) < 0.1 * STEP
    mag = lambda w: 10 * np.log10(abs((w - w0 + 1j * eps) / (w + 10.0)))
    side = min(max(mag(w) for w in W[(W >= w0 / 2**0.5) & (W <= w0)]), max(mag(w) for w in W[(W >= w0) & (W <= w0 * 2**0.5)]))
    assert e.prominence == pytest.approx(side - mag(w0 + eps**2 / (w0 + 10.0)), abs=0.05)
    assert e.prominence > tolerance.DB_MARGIN
    assert reductions.feature(_bode({10.0: W ** -2.0}), "pitch", 8.36, "min", speed_kts=10.0) is None


@pytest.mark.parametrize("n", [2, 4])
def test_slope_per_octave_of_a_power_law(n):
    x, y = W, -10 * n * np.log10(W)
    assert series.slope_per_octave(x, y, 7.3, 14.6) == pytest.approx(-10 * n * np.log10(2), rel=1e-9)


def test_period_frequency_ignores_a_drift_and_half_cycles_measure_decay():
    t = np.arange(0, 3.0001, 0.05)
    y = -0.02 * t + 0.05 * np.exp(-0.3 * t) * np.sin(5.3 * t)
    assert series.crossing_frequency(t, y, about_drift=True) == pytest.approx(5.3, rel=0.02)
    n = len(series.half_cycles(t, y)) - 1                 # swings between half-cycle peaks, π/5.3 s apart
    assert series.decay(t, y) == pytest.approx(np.exp(-0.3 * (n - 1) * np.pi / 5.3), rel=0.1)
    assert series.decay(t, -0.02 * t + 0.05 * np.exp(0.2 * t) * np.sin(5.3 * t)) > 1      # growing


def test_on_grid_samples_the_thesis_grid_points():
    ds = _bode({20.0: W ** -1.0})
    x, y = reductions.on_grid(ds, "pitch", grids.Axis(grids.GRID_V, "omega_e", 20.0), speed_kts=20.0)
    assert np.allclose(x, grids.GRID_V.points()) and np.allclose(y, -10 * np.log10(x), atol=1e-9)


def test_width_3db_of_a_second_order_resonance():
    """In 10 log10 |H| (V-3), 3 dB down is |H| halved: |H|²=¼|H_max|², at w² = w_n²(1 − 2ζ²) ± 2 ζ w_n² √(3 + ζ²) …
    for small ζ the width is about 2√3 ζ."""
    zeta = 0.02
    w = np.geomspace(3.0, 7.0, 20001)
    ds = xr.Dataset({"pitch": (("speed_kts", "omega_e"), _second_order(w, 5.0, zeta)[None])},
                    coords={"speed_kts": [20.0], "omega_e": w})
    assert reductions.width_3db(ds, "pitch", 5.0, speed_kts=20.0) == pytest.approx(2 * np.sqrt(3) * zeta, rel=0.03)


# --- the listing's conditions: the V = 33 ft/s reading ------------------------------------------------------
def test_the_listing_iteration_at_33_ft_s_prints_the_table_and_at_33_6_does_not():
    at33 = trim_table.listing_table(params.CraftParams())
    at336 = trim_table.listing_table(params.CraftParams(), speed_kts=20.0)
    for key in ("draft_in", "theta_deg"):
        band = checks.Check("", statements.TRIM_TABLE_LINEAR[key], "", None).band()
        assert band.holds(float(at33[f"listing_table_{key}"].sel(listing_source="ours_thesis_iteration")))
        assert not band.holds(float(at336[f"listing_table_{key}"].sel(listing_source="ours_thesis_iteration")))
    assert float(at33.listing_speed_ft_s) == pytest.approx(33.0)


# --- the stored sensitivity table: computed for the book's run, the thesis defaults -----------------------
@lru_cache(maxsize=None)
def _fresh_at_defaults(study):
    from xr3model.study import registry
    return checks.table(registry.run(study, {}), study)


def test_the_stored_sensitivity_table_is_current():
    """``xr3 claims sensitivity`` re-ran every study (but the describing function) at the thesis defaults; its
    'as chosen' statuses must be those of fresh runs at the defaults today, or the table is stale."""
    s = checks.stored_sensitivity()
    chosen = s[s.reading == "chosen"].set_index("key").status
    studies = [st for st in checks.studies() if st not in checks.SENSITIVITY_SKIP]
    fresh = pd.concat([_fresh_at_defaults(st).status for st in studies])
    stale = {k: (chosen.get(k), v) for k, v in fresh.items() if chosen.get(k) != v}
    assert not stale, f"regenerate with `xr3 claims sensitivity`: {stale}"
    labels = {label for _, label, _ in readings.alternatives()}
    assert set(s.alternative) - {"as chosen"} == labels


def test_every_claim_that_differs_has_a_sensitivity():
    """Every claim that differs in the stored run has its own sensitivity text (the lookup, not a fallback)."""
    s = checks.stored_sensitivity()
    chosen = s[s.reading == "chosen"]
    texts = checks.sensitivity_text()
    differing = list(chosen.key[chosen.status == "differs"])
    missing = [k for k in differing if not texts.get(k)]
    assert len(differing) > 10 and not missing, f"no sensitivity for {missing}"
    for study in dict.fromkeys(c.study for c in checks.CHECKS):
        t = _table(study)
        assert (t.sensitivity[t.status == "differs"] != "").all()
        assert (t.sensitivity[t.status != "differs"] == "").all()


def test_the_sensitivity_guard_fails_when_the_lookup_returns_nothing(monkeypatch):
    monkeypatch.setattr(checks, "sensitivity_text", lambda: {})
    with pytest.raises(AssertionError, match="no sensitivity for"):
        test_every_claim_that_differs_has_a_sensitivity()


def test_the_sensitivity_rerun_reproduces_the_stored_table_for_the_trim_chapter():
    """study.sensitivity re-run for one chapter at the defaults gives the statuses the stored table holds."""
    from xr3model.study import sensitivity
    fresh = sensitivity.sensitivity({}, studies=("trim_table",))
    stored = checks.stored_sensitivity()
    stored = stored[stored.key.isin(set(fresh.key))]
    on = ["reading", "alternative", "key"]
    both = fresh.merge(stored, on=on, suffixes=("", "_stored"))
    assert len(both) == len(fresh) == len(stored) > 20
    assert (both.status == both.status_stored).all()


# --- item 8: the verdicts on fresh runs of the studies (the golden runs CI makes) ------------------------------
def stale_verdicts(t: pd.DataFrame) -> dict:
    """Claim → ((kind, status) now, golden) where a claims table differs from the golden verdicts."""
    return {k: ((t.kind[k], t.status[k]), (VERDICTS.kind[k], VERDICTS.status[k])) for k in t.index
            if (t.kind[k], t.status[k]) != (VERDICTS.kind[k], VERDICTS.status[k])}


@pytest.mark.parametrize("study", checks.studies())
def test_the_verdicts_on_a_fresh_run_of_the_study(study, golden):
    """The study's notebook run afresh at the golden parameters (``golden``: once per session, shared with
    tests/test_studies.py) gives every claim its golden verdict: a change of the physics that moves a verdict
    (the heave wave forcing x3, say) fails here, not only against the stored datasets."""
    folder = golden(study)
    t = checks.table(io.open_dataset(folder / "results" / f"{study}.nc"), study)
    stale = stale_verdicts(t)
    assert not stale, f"{study}: verdicts moved on a fresh run: {stale}.  If meant, regenerate: golden.write_verdicts()"


# --- item 6: the step run's start, read from the listing --------------------------------------------------------
def test_the_listing_starts_the_step_from_the_residuals_its_loop_last_computed():
    from xr3model.params import FPS_PER_KNOT
    from xr3model.model.trim import trim
    from xr3model.study.chapters import time_validation
    p = params.CraftParams(speed_kts=33.0 / FPS_PER_KNOT)
    last = time_validation.last_loop_residuals(p)
    assert last == pytest.approx([-10.29, -7.65], abs=0.01)           # the perturbed point of the last pass
    op = trim(p, "thesis")
    assert (op.residual_force_lbf, op.residual_moment_ft_lbf) == pytest.approx((8.74, 6.51), abs=0.01)
    assert time_validation.Settings().listing_start == "listing"
    alt = {label: a for name, label, a in readings.alternatives() if name == "start of the step run"}
    assert alt == {"the residuals at the final trim point": {"time_validation": {"listing_start": "trim point"}}}
    s = checks.stored_sensitivity()
    chosen = s[s.reading == "chosen"].set_index("key").status
    other = s[s.alternative == "the residuals at the final trim point"].set_index("key").status
    flipped = {k for k in other.index if k.startswith("step.") and other[k] != chosen[k]}
    assert {"step.draft_tends_lower", "step.draft_error"} <= flipped
