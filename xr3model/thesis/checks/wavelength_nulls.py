"""Ch. V.E.1.d, Figs 23 and 25: the heave nulls and nodes against L/λ and the pitch node, at every speed
whose run reaches them, and (V-15) (study ``wavelength_nulls``)."""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.grids import (
    G_THESIS,
    GRID_V,
    L_THESIS,
    ahead_axis,
    incident_ahead,
    l_over_lambda_range,
    omega_i_range,
)
from xr3model.thesis.reductions import curve, encounter_at, extrema, feature, l_over_lambda_at, null, quoted, sharp
from xr3model.thesis.tolerance import APPROX, SEARCH

STUDY = "wavelength_nulls"
AHEAD = dict(heading_deg=180.0)
SPEEDS = (10.0, 20.0, 30.0)


def _speeds(ds) -> list[float]:
    return [float(v) for v in np.atleast_1d(ds.speed_kts.values)] if "speed_kts" in ds.coords else []


def _in_range(value, speed) -> bool:
    lo, hi = l_over_lambda_range(speed)
    return lo <= value <= hi


def _pitch_node(ds, reading, var, v):
    return feature(ds, var, 0.3, "max", "l_over_lambda", l_over_lambda_range(v), db_factor=reading.db_factor,
                   speed_kts=v, **AHEAD)


def pitch_node_nearly_constant(ds, reading):
    """'Nearly cancel': the heave node of the pitch resonance at L/λ within 10 % at 10, 20, 30 kts."""
    nodes = {}
    for v in _speeds(ds):
        e = _pitch_node(ds, reading, "heave", v)
        nodes[v] = float("nan") if e is None else e.x
    vals = np.array([n for n in nodes.values() if np.isfinite(n)])
    if len(vals) < 2:
        return Result(float("nan"))
    ratio = vals.max() / vals.min()
    return Result(ratio, ratio <= 1 + APPROX, ", ".join(f"{v:g} kts: L/λ {n:.3f}" for v, n in nodes.items()))


def pitch_node_in_pitch(ds, reading):
    """The pitch response too has a node near L/λ 0.3 at every speed."""
    notes, ok = [], True
    for v in _speeds(ds):
        e = _pitch_node(ds, reading, "pitch", v)
        ok &= e is not None
        notes.append(f"{v:g} kts: " + ("none" if e is None else f"pitch node at L/λ {e.x:.3f}"))
    return Result(float(ok), bool(ok), "; ".join(notes))


def pitch_heave_alternate(ds, reading):
    """At every speed, each heave null (node) of the text has a pitch node (null) within 10 % ('roughly')."""
    notes, ok = [], True
    pairs = [(n, "min", "max") for n in (1.0, 2.0, 3.0)] + [(n, "max", "min") for n in (1.5, 2.5, 3.5)]
    for v in _speeds(ds):
        for target, heave_kind, pitch_kind in pairs:
            if not _in_range(target * SEARCH, v):
                continue
            x, y = curve(ds, "pitch", *l_over_lambda_range(v), "l_over_lambda", db_factor=reading.db_factor,
                         speed_kts=v, **AHEAD)
            near = [e for e in extrema(x, y, pitch_kind) if abs(e.x / target - 1) <= APPROX]
            ok &= bool(near)
            notes.append(f"{v:g} kts L/λ {target:g}: pitch {'node' if pitch_kind == 'max' else 'null'} "
                         + (f"at {near[0].x:.3f}" if near else "none within 10 %"))
    return Result(float(ok), bool(ok), "; ".join(notes))


def bulk_shorter_than_hull(ds, reading):
    """'The bulk': more than half of the thesis's grid points at each speed have ω_i ≥ 3.15 (λ shorter than the hull)."""
    fracs = {v: float(np.mean(incident_ahead(GRID_V.points(), v) >= 3.15)) for v in SPEEDS}
    ok = all(f > 0.5 for f in fracs.values())
    return Result(min(fracs.values()), ok, "grid points with ω_i ≥ 3.15: " + ", ".join(
        f"{100 * f:.0f} % at {v:g} kts" for v, f in fracs.items()))


def _l_over_lambda_row(key, target, kind, sharp_too, v):
    span = l_over_lambda_range(v)
    word = {"min": "null", "max": "node"}[kind]
    return Check(f"nulls.{key}_{int(v)}kts", NULL_CLAIMS[key], STUDY,
                 partial(null, "heave", target, v, coord="l_over_lambda", span=span, kind=kind),
                 axis=ahead_axis(v, "l_over_lambda"),
                 require=partial(sharp, "heave", target, v, coord="l_over_lambda", span=span, kind=kind) if sharp_too else None,
                 note=f"heave {word} at {v:g} kts, within that run's L/λ {span[0]:.2f} … {span[1]:.2f}"
                 + ("; 'distinct' / 'sharp': deeper than 3 dB" if sharp_too else "; 'less distinct': any depth"))


NULL_CLAIMS = statements.NULLS
#: Figs 23 and 25 (key, L/λ, null "min" or node "max", 'distinct'/'sharp'), held at every speed whose run reaches it.
_L_OVER_LAMBDA = (("l_over_lambda_null_quarter", 0.25, "min", True), ("l_over_lambda_null_1", 1.0, "min", True),
                  ("l_over_lambda_null_2", 2.0, "min", True), ("l_over_lambda_null_3", 3.0, "min", True),
                  ("l_over_lambda_node_1_5", 1.5, "max", False), ("l_over_lambda_node_2_5", 2.5, "max", False),
                  ("l_over_lambda_node_3_5", 3.5, "max", False), ("l_over_lambda_pitch_node", 0.3, "max", True))

CHECKS = (
    *(Check(f"nulls.{key}", NULL_CLAIMS[key], STUDY, partial(quoted, math.sqrt(2 * n * math.pi * G_THESIS / L_THESIS)),
            note=f"(V-15) with n = {n}, G = 32, L = 20")
      for key, n in (("v15_n1", 1), ("v15_n2", 2), ("v15_n3", 3))),
    *(_l_over_lambda_row(key, target, kind, sharp_too, v)
      for key, target, kind, sharp_too in _L_OVER_LAMBDA for v in SPEEDS if _in_range(target, v)),
    *(Check(f"nulls.pitch_node_omega_i_{int(v)}kts", NULL_CLAIMS["pitch_node_omega_i"], STUDY,
            partial(null, "heave", 1.75, v, coord="omega_i", span=omega_i_range(v), kind="max"),
            axis=ahead_axis(v, "omega_i"), note=f"the heave node of the pitch resonance, in ω_i, at {v:g} kts")
      for v in SPEEDS),
    Check("nulls.pitch_node_in_pitch", NULL_CLAIMS["pitch_node_in_pitch"], STUDY, pitch_node_in_pitch),
    Check("nulls.pitch_node_nearly_constant", NULL_CLAIMS["pitch_node_nearly_constant"], STUDY, pitch_node_nearly_constant,
          note="'nearly cancel': the node's L/λ at 10, 20, 30 kts within 10 %"),
    Check("nulls.pitch_heave_alternate", NULL_CLAIMS["pitch_heave_alternate"], STUDY, pitch_heave_alternate,
          note="at every speed, each heave null (node) of the text has a pitch node (null) within 10 % ('roughly')"),
    Check("nulls.pitch_node_l_over_lambda", NULL_CLAIMS["pitch_node_l_over_lambda"], STUDY, partial(l_over_lambda_at, 1.75),
          note="(V-6) at 1.75 rad/s"),
    Check("nulls.pitch_node_encounter_low", NULL_CLAIMS["pitch_node_encounter_low"], STUDY, partial(encounter_at, 1.75, 10.0),
          note="(V-8) at 1.75 rad/s, 10 kts"),
    Check("nulls.pitch_node_encounter_high", NULL_CLAIMS["pitch_node_encounter_high"], STUDY, partial(encounter_at, 1.75, 30.0),
          note="(V-8) at 1.75 rad/s, 30 kts"),
    Check("nulls.bulk_shorter_than_hull", NULL_CLAIMS["bulk_shorter_than_hull"], STUDY, bulk_shorter_than_hull,
          criterion="> 50 % at each speed", note="'the bulk': more than half of the thesis's grid points at each speed"),
)
