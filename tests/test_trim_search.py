"""The root search over the whole physical box of draft and pitch, its failure messages, and parameter
ranges the model can compute (issue 14, items 7 and 8).

The residuals here are evaluated a second way, written out from ch. II on their own (every rate zero) with
P_bbar from the fan/leak flow balance (II-10 ... II-12) by bisection, rather than from the package's
``forces.loads`` and (IV-2) quadratic."""

import importlib
import math
import re

import numpy as np
import pytest
from scipy import optimize

from xr3model import CraftParams, TrimError, linearize
from xr3model.pipeline import cli
from xr3model.model.trim import trim
from xr3model.params import FPS_PER_KNOT, describe, field_names

T = importlib.import_module("xr3model.model.trim")
THETA_LIMIT = 0.5                        # rad: the search's stated pitch limit


def fan_pressure(p):
    """P_bbar where the fans' N (Q_I0 - P) equals the leak C_n A_l (2 P / rho_a)^1/2 (II-10, II-11)."""
    net = lambda pb: p.n_fans * (p.qi0_ft3_s - pb) - p.cn * p.al_ft2 * math.sqrt(2 * pb / p.rhoa_slug_ft3)
    return optimize.brentq(net, 0.0, p.qi0_ft3_s, xtol=1e-300, rtol=4 * np.finfo(float).eps)


def balance(p, draft, theta):
    """Net force (lbf, down) and moment (ft lbf, bow up) at rest, from (II-14 ... II-40), W and M_f0."""
    pb = fan_pressure(p)
    draft, theta = np.asarray(draft, float), np.asarray(theta, float)
    fwd, aft, t = p.length_ft / 2 - p.xcg_ft, p.length_ft / 2 + p.xcg_ft, np.tan(theta)
    bow, stern = np.maximum(draft - fwd * t, 0), np.maximum(draft + aft * t, 0)
    mean_fwd, mean_aft = draft - fwd * t / 2, draft + aft * t / 2
    ws1 = np.clip(mean_fwd / (2 * np.tan(np.radians(p.deadrise_bow_deg))) + p.ws0_ft, 0, p.ws_ft)
    ws2 = np.clip(mean_aft / (2 * np.tan(np.radians(p.deadrise_stern_deg))) + p.ws0_ft, 0, p.ws_ft)
    lift1 = 2 * p.rho_slug_ft3 * p.g_ft_s2 * fwd * np.maximum(mean_fwd, 0) * ws1       # buoyancy, up
    lift2 = 2 * p.rho_slug_ft3 * p.g_ft_s2 * aft * np.maximum(mean_aft, 0) * ws2
    x1, x2 = p.seal_contact_factor * bow, p.seal_contact_factor * stern                # seal contacts
    seal1, seal2 = pb * p.width_ft * x1, p.sealp_lbf_ft2 * p.width_ft * x2             # up
    v2 = (FPS_PER_KNOT * p.speed_kts) ** 2
    plan = p.cla / 2 * p.rho_slug_ft3 * v2 * (ws1 + ws2) * p.length_ft * theta         # up
    fin = p.fin_lift_slope / 2 * p.rho_slug_ft3 * p.fin_area_ft2 * v2 * theta          # up
    fin_arm = p.length_ft / 2 - p.fin_from_stern_ft + p.xcg_ft
    force = p.weight_lbf - p.ab_ft2 * pb - lift1 - lift2 - seal1 - seal2 - plan - fin
    moment = (p.mf0_ft_lbf + p.ab_ft2 * pb * (p.xcp_ft - p.xcg_ft) + fwd / 2 * lift1 - aft / 2 * lift2
              + seal1 * (fwd - x1 / 2) - seal2 * (aft + x2 / 2) - p.planing_arm_ft * plan - fin_arm * fin)
    return force, moment


def ends_and_volume(p, draft, theta):
    t = math.tan(theta)
    bow, stern = draft - (p.length_ft / 2 - p.xcg_ft) * t, draft + (p.length_ft / 2 + p.xcg_ft) * t
    return bow, stern, p.vn_ft3 - p.ab_ft2 * (draft + p.xcg_ft * t)


def size(p, force, moment):
    return np.hypot(force, np.asarray(moment) / p.length_ft)


def physical_grid(p, n=60):
    """Draft x pitch nodes with both ends in the water and a plenum left, |theta| < 0.5, plain in (L_d, theta)."""
    theta = np.linspace(-THETA_LIMIT, THETA_LIMIT, n)
    depth = min(p.vn_ft3 / p.ab_ft2, 1e6)
    draft = np.concatenate([np.linspace(0, min(depth, 0.05), n // 3, endpoint=False),
                            np.geomspace(min(depth, 0.05), depth + abs(p.xcg_ft) * math.tan(THETA_LIMIT), n)])
    d, th = np.meshgrid(draft, theta, indexing="ij")
    t = np.tan(th)
    ok = ((d - (p.length_ft / 2 - p.xcg_ft) * t > 0) & (d + (p.length_ft / 2 + p.xcg_ft) * t > 0)
          & (p.vn_ft3 - p.ab_ft2 * (d + p.xcg_ft * t) > 0))
    return d[ok], th[ok]


def starting_guesses(p):
    d0 = (p.weight_lbf - p.ab_ft2 * fan_pressure(p)) / (2 * p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft * p.length_ft)
    return [(d, t) for d in (max(d0, 0.3), 0.7, 1.2, 0.3) for t in (0.0, 0.03, -0.03)]


def quoted(message):
    """The point and residuals a TrimError message quotes: draft ft, pitch deg, force lbf, moment ft lbf."""
    point = re.search(r"has draft (\S+) ft, pitch (\S+) deg,", message)
    res = re.search(r"\(residual force (\S+) lbf, residual moment (\S+) ft lbf\)$", message)
    assert point and res, message
    return [float(v) for v in point.groups() + res.groups()]


def check_failure(p, err):
    """A TrimError from the root search: its point is in the closed box, is no starting guess, is what the
    message quotes, carries the residuals quoted, and no plain grid over the box has a smaller residual."""
    draft, theta = err.draft_ft, err.theta_rad
    for d, t in starting_guesses(p):
        assert not (math.isclose(draft, d, rel_tol=1e-9) and math.isclose(theta, t, abs_tol=1e-12)), str(err)
    bow, stern, vb = ends_and_volume(p, draft, theta)
    scale = 1e-9 * max(1.0, abs(draft))
    assert min(bow, stern) >= -scale and vb >= -1e-9 * p.vn_ft3 and abs(theta) <= THETA_LIMIT + 1e-12, str(err)
    q_draft, q_pitch, q_force, q_moment = quoted(str(err))
    assert q_draft == pytest.approx(draft, rel=1e-5, abs=1e-300)
    assert q_pitch == pytest.approx(math.degrees(theta), rel=1e-5, abs=1e-12)
    assert (q_force, q_moment) == pytest.approx((err.residual_force_lbf, err.residual_moment_ft_lbf), rel=1e-3)
    pbbar = float(T.plenum.equilibrium_pressure(p))
    ours = T.residuals(p, pbbar, draft, theta)
    assert (err.residual_force_lbf, err.residual_moment_ft_lbf) == pytest.approx(tuple(ours), rel=1e-12, abs=1e-9)
    force, moment = balance(p, draft, theta)
    scale = 1e-9 * (p.weight_lbf + p.ab_ft2 * pbbar)
    assert abs(force - ours[0]) < scale and abs(moment - ours[1]) < scale * p.length_ft
    d, th = physical_grid(p)
    if d.size:
        assert size(p, *ours) <= size(p, *balance(p, d, th)).min() * (1 + 1e-9) + 1e-9, str(err)


def draw(rng):
    """A parameter set with 3 to 7 fields drawn uniformly across their declared ranges."""
    changes = {}
    for name in rng.choice(field_names(), size=int(rng.integers(3, 8)), replace=False):
        d = describe(name)
        if d["integer"]:
            changes[name] = int(rng.integers(d["lo"], d["hi"] + 1))
        else:
            value = float(rng.uniform(d["lo"], d["hi"]))
            changes[name] = value if value > d["lo"] or not d["lo_open"] else d["hi"]
    length = changes.get("length_ft", CraftParams().length_ft)
    for name in ("xcg_ft", "xcp_ft"):             # the C.G. and centre of pressure stay on the hull
        if name in changes or abs(getattr(CraftParams(), name)) >= length / 2:
            changes[name] = float(rng.uniform(-0.49, 0.49) * length)
    ws = changes.get("ws_ft", CraftParams().ws_ft)
    if changes.get("ws0_ft", CraftParams().ws0_ft) > ws:
        changes["ws0_ft"] = float(rng.uniform(0, ws))
    return CraftParams(**changes)


def test_random_parameter_sets_trim_or_report_the_closest_point():
    rng = np.random.default_rng(14_8)
    outcomes = {"trimmed": 0, "no equilibrium": 0}
    for _ in range(150):
        p = draw(rng)
        try:
            op = trim(p)
        except TrimError as err:
            outcomes["no equilibrium"] += 1
            check_failure(p, err)
            continue
        outcomes["trimmed"] += 1
        force, moment = balance(p, op.draft_ft, op.theta_rad)
        assert abs(force) < 1e-6 and abs(moment) < 1e-6, p
        bow, stern, vb = ends_and_volume(p, op.draft_ft, op.theta_rad)
        assert min(bow, stern) > 0 and vb > 0 and op.vb_ft3 == pytest.approx(vb), p
    assert min(outcomes.values()) >= 20, outcomes            # the draws exercise both outcomes


@pytest.mark.parametrize("changes, draft_ft, theta_deg", [
    # HEAD's multi-start: "no equilibrium found ...; the closest point has draft 0.3 ft, pitch 0 deg"
    (dict(vn_ft3=5000.0, cla=10.0, planing_arm_ft=-1.7), 5.18101, -1.91091),
    (dict(vn_ft3=5100.0, cla=3.4, n_fans=24, seal_contact_factor=3.5, deadrise_bow_deg=52.0), 10.7537, -16.8005),
])
def test_an_equilibrium_at_large_draft_is_found(changes, draft_ft, theta_deg):
    """A deep plenum (V_n / A_b about 25 ft) lets the craft float at a draft the fixed starts never reach."""
    p = CraftParams(**changes)
    op = trim(p)
    force, moment = balance(p, op.draft_ft, op.theta_rad)
    assert abs(force) < 1e-6 and abs(moment) < 1e-6
    bow, stern, vb = ends_and_volume(p, op.draft_ft, op.theta_rad)
    assert min(bow, stern) > 0 and vb > 0
    assert op.draft_ft == pytest.approx(draft_ft, rel=1e-5) and op.theta_deg == pytest.approx(theta_deg, rel=1e-5)
    # and the balance really turns there: the force falls through zero with draft, the moment with pitch
    fd = [balance(p, op.draft_ft * (1 + s), op.theta_rad)[0] for s in (-1e-3, 1e-3)]
    mt = [balance(p, op.draft_ft, op.theta_rad + s)[1] for s in (-1e-3, 1e-3)]
    assert fd[0] > 0 > fd[1] and mt[0] * mt[1] < 0


def test_no_equilibrium_reports_the_closest_point_and_why():
    """At 5000 lb the cushion carries almost all the weight: HEAD quoted its first start (0.3 ft, 0 deg)."""
    p = CraftParams(weight_lbf=5000.0)
    with pytest.raises(TrimError, match="the pitch moment cannot be balanced.*bow up") as err:
        trim(p)
    check_failure(p, err.value)
    bow, stern, _ = ends_and_volume(p, err.value.draft_ft, err.value.theta_rad)
    assert bow < 1e-9 < stern                      # closest with the bow at the waterline
    # the reason, independently: wherever the force changes sign with draft, the moment is bow up
    d, th = np.meshgrid(np.linspace(0, 1.9, 400), np.linspace(-0.18, 0.18, 73), indexing="ij")
    t = np.tan(th)
    ok = (d - 10.125 * t > 0) & (d + 9.875 * t > 0) & (p.vn_ft3 - p.ab_ft2 * (d - 0.125 * t) > 0)
    force, moment = balance(p, d, th)
    change = ok[:-1] & ok[1:] & (np.sign(force[:-1]) != np.sign(force[1:]))
    assert change.sum() > 10 and np.all(moment[:-1][change] > 0)


def test_a_weight_the_plenum_cannot_carry_says_so_with_the_closest_point():
    p = CraftParams(weight_lbf=19000.0)
    with pytest.raises(TrimError, match="the cushion cannot lift the craft") as err:
        trim(p)
    check_failure(p, err.value)
    assert ends_and_volume(p, err.value.draft_ft, err.value.theta_rad)[2] == pytest.approx(0, abs=1e-6)


def test_air_density_too_small_to_compute_is_refused_naming_it(capsys):
    with pytest.raises(ValueError, match=r"^rhoa_slug_ft3=1e-200 is out of range"):
        CraftParams(rhoa_slug_ft3=1e-200)
    assert cli.main(["trim", "--rhoa-slug-ft3", "1e-200"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "rhoa_slug_ft3=1e-200 is out of range" in err[0]


@pytest.mark.parametrize("name", field_names())
def test_every_range_end_trims_or_says_why(name):
    """Each field alone at the ends of its declared range (the smallest float above an open end, and
    1e-300, 1e-200, 1e-100 above a lower end at 0): a finite equilibrium and linear model, or a TrimError;
    never an overflow."""
    d = describe(name)
    lo = d["lo"] if not d["lo_open"] else math.nextafter(d["lo"], math.inf)
    tiny = [d["lo"] + e for e in (1e-300, 1e-200, 1e-100)] if d["lo"] == 0 and not d["integer"] else []
    for value in (lo, *tiny, d["hi"]):
        value = int(value) if d["integer"] else float(value)
        try:
            p = CraftParams(**{name: value})
        except ValueError as err:                        # only the cross-field rules refuse a value in range
            assert "off the hull" in str(err) or "exceeds the maximum sidewall width" in str(err), err
            continue
        try:
            with np.errstate(all="ignore"):
                op = trim(p)
                ev = linearize(op).eigenvalues()
        except TrimError:
            continue
        assert np.all(np.isfinite([op.pbbar_lbf_ft2, op.draft_ft, op.theta_rad, op.mb_slug, op.vb_ft3])), (name, value)
        assert np.all(np.isfinite(ev)), (name, value)
