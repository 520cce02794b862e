"""Features, not sentences (issue 25, item 1): the computed feature each thesis statement names, so that a
null, a resonance, a node or a slope counts once however many sentences of the thesis name it.

**The rule.**  A statement *locates* an extremum when its reduction is :func:`~xr3model.thesis.reductions.null`
or :func:`~xr3model.thesis.reductions.resonance` (:func:`locus`): a minimum or a maximum of one response
(heave, pitch or pitch rate: the last two are kept apart, since a shallow minimum of jω_e × pitch is not
at the pitch's, e.g. 1.23 against 2.0 rad/s ahead at 15 kts; a true null of both carries a label) at one speed
and heading, near a frequency that the statement's coordinate (ω_e, ω_i or L/λ) fixes through (V-8) and (V-6).
Two located statements name the same feature when they are of the same response, speed, heading and kind
(minimum or maximum) and their encounter frequencies lie within a quarter octave of each other
(:data:`~xr3model.thesis.tolerance.SEARCH`: the window each reduction searches, so both reductions find the
same extremum; chains of such neighbours are one feature).  The 8.36 rad/s heave null at 10 kts
(``ahead.heave_null_10kts``), its ω_i 3.14 (``nulls.heave_null_n1_10kts``) and its L/λ = 1
(``nulls.l_over_lambda_null_1_10kts``) are thus one null.  A statement about the shape of a feature at its
location (a flat top spanning two grid points) or a second number of one computed quantity (the real and
imaginary parts of one eigenvalue) carries the feature's label (``Check.feature``) and joins it.  Every other
statement is a feature of its own.  Statements of the thesis about another program (``other model``) and its
own arithmetic (``consistency``) are grouped among themselves only.

**Its verdict.**  A feature is *reproduced* when every judged statement of it (reproduced or differs) is
reproduced, *differs* when one differs; a feature with no judged statement takes the status of its statements
(``not found``, ``not reproducible``, ``beside``).  It is a *number* when one of its statements is a printed
number judged by its tolerance band, a *yes/no statement* otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import partial

from xr3model.thesis import reductions
from xr3model.thesis.evaluate import feature_status as status  # noqa: F401  (the rule's verdict, written there)
from xr3model.thesis.grids import G_THESIS, L_THESIS, encounter
from xr3model.thesis.tolerance import SEARCH

#: Responses that share their extrema (none: see the module).
SAME_RESPONSE: dict[str, str] = {}


@dataclass(frozen=True)
class Locus:
    """The extremum a statement locates: response, "min" or "max", speed, heading and encounter frequency."""

    var: str
    kind: str
    speed_kts: float
    heading_deg: float
    omega_e: float

    def describe(self) -> str:
        word = "null" if self.kind == "min" else "peak"
        sea = {180.0: "ahead", 90.0: "cross", 0.0: "following"}.get(self.heading_deg, f"{self.heading_deg:g}°")
        return f"{self.var} {word} near ω_e {abs(self.omega_e):.3g} rad/s, {self.speed_kts:g} kts {sea}"


def locus(check) -> Locus | None:
    """The extremum ``check`` locates (a :func:`~reductions.null` or :func:`~reductions.resonance` reduction), or None."""
    f = check.ours
    if not isinstance(f, partial) or f.func not in (reductions.null, reductions.resonance) or len(f.args) < 3:
        return None
    var, target, speed = f.args[:3]
    kw = f.keywords
    kind = "max" if f.func is reductions.resonance else kw.get("kind", "min")
    heading, coord = float(kw.get("heading", 180.0)), kw.get("coord", "omega_e")
    if coord == "omega_e":
        we = float(target)
    else:
        wi = float(target) if coord == "omega_i" else math.sqrt(2 * math.pi * G_THESIS * float(target) / L_THESIS)
        we = float(encounter(wi, float(speed), heading))
    return Locus(SAME_RESPONSE.get(var, var), kind, float(speed), heading, we)


def group(checks, kind_of) -> dict[str, str]:
    """Claim key → the name of its feature, by the rule of this module (``kind_of(check)``: the check's
    kind before calibration, "model", "other model" or "arithmetic", which keeps the groups apart)."""
    parent = {c.key: c.key for c in checks}

    def find(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    def union(a, b):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[rb] = ra

    labels: dict[tuple, str] = {}
    for c in checks:                                         # the declared labels
        if c.feature:
            first = labels.setdefault((kind_of(c), c.feature), c.key)
            union(first, c.key)
    loci = {c.key: locus(c) for c in checks}
    by_curve: dict[tuple, list] = {}
    for c in checks:
        lo = loci[c.key]
        if lo is not None:
            by_curve.setdefault((kind_of(c), lo.var, lo.kind, lo.speed_kts, lo.heading_deg), []).append(c.key)
    for keys in by_curve.values():                          # neighbours within a quarter octave, chained
        keys = sorted(keys, key=lambda k: abs(loci[k].omega_e))
        for a, b in zip(keys, keys[1:]):
            if abs(loci[b].omega_e) / abs(loci[a].omega_e) <= SEARCH:
                union(a, b)
    members: dict[str, list[str]] = {}
    for c in checks:
        members.setdefault(find(c.key), []).append(c.key)
    by_key = {c.key: c for c in checks}
    out = {}
    for root, keys in members.items():
        declared = next((by_key[k].feature for k in keys if by_key[k].feature), "")
        located = next((loci[k] for k in keys if loci[k] is not None), None)
        name = declared or (located.describe() if located is not None and len(keys) > 1 else keys[0])
        for k in keys:
            out[k] = name
    return out
