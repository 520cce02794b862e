"""A check and its verdict: a thesis :class:`~xr3model.thesis.statements.Claim` tied to the study whose
dataset holds our value and to the named reduction that extracts it, judged by the tolerance class of the
claim's resolution (:data:`~xr3model.thesis.tolerance.TOLERANCE_CLASSES`).  :func:`evaluate_check` makes one
row of the claims table; :func:`counts` and :func:`headline` sum a table up."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.thesis import statements
from xr3model.thesis.grids import Axis
from xr3model.thesis.readings import CHOSEN, ChecksReading
from xr3model.thesis.tolerance import TOLERANCE_CLASSES, Band

STATUSES = ("reproduced", "differs", "beside", "not reproducible", "not found")
COLUMNS = ["key", "source", "location", "quote", "thesis", "ours", "unit", "difference", "tolerance", "status",
           "why", "kind", "feature", "number", "on_grid", "sensitivity", "study"]

#: A reduction: (dataset, the checks' reading) → our value (a number, a boolean or a :class:`Result`).
Reduction = Callable[[xr.Dataset, ChecksReading], Any]


@dataclass(frozen=True)
class Result:
    """What a check found: our value, whether the statement holds when the check decides it itself (a
    boolean or an inequality; None: by the tolerance band), and what it saw."""

    value: float
    holds: bool | None = None
    detail: str = ""


def as_result(out) -> Result:
    if isinstance(out, Result):
        return out
    if isinstance(out, (bool, np.bool_)):
        return Result(float(out), bool(out))
    return Result(float(out) if out is not None else float("nan"))


@dataclass(frozen=True)
class Check:
    """One row of a chapter's checks: key, the thesis statement, the study, the reduction, and how it is judged."""

    key: str
    claim: statements.Claim
    study: str
    ours: Reduction | None                        # None: it needs data the thesis only plots
    axis: Axis | None = None                      # a grid class: the grid, speed and coordinate
    scale: float | None = None                    # approximately: of the magnitude of a complex pair
    require: Callable[[xr.Dataset, ChecksReading], tuple[bool, str]] | None = None   # a sign or character also stated
    note: str = ""
    feature: str = ""                             # checks of one computed feature (two thesis numbers)
    criterion: str = ""                           # the test, where the check decides it itself (an inequality)
    calibrated_by: tuple[str, ...] = ()           # the readings chosen on it (set when the checks are gathered)

    def band(self) -> Band | None:
        cls = TOLERANCE_CLASSES[self.claim.resolution]
        return None if cls.band is None else cls.band(self.claim, axis=self.axis, scale=self.scale)

    @property
    def kind(self) -> str:
        if self.claim.kind == "other model":
            return "other model"
        if self.claim.kind == "arithmetic":
            return "consistency"
        return "calibrated" if self.calibrated_by else "independent"


def evaluate_check(c: Check, ds: xr.Dataset, reading: ChecksReading = CHOSEN, grid: Callable | None = None) -> dict:
    """One row of the table: our value, the band, the status and why.  ``grid(c, ds, reading)``: the judgement
    on the thesis's own grid points where it applies (item 4; ``xr3model.thesis.checks.grid_reading``), which
    then decides the status in place of the band; None where it does not apply."""
    band = c.band()
    if c.ours is None:
        r, status = Result(float("nan")), "not reproducible"
    else:
        try:
            with np.errstate(all="ignore"):
                r = as_result(c.ours(ds, reading))
        except (KeyError, ValueError, IndexError, AttributeError) as err:   # run with parameters that do not contain it
            r = Result(float("nan"), None, f"not in this dataset ({type(err).__name__}: {err})")
        if c.kind == "other model":
            status = "beside"
        elif r.holds is not None:
            status = "reproduced" if r.holds else "differs"
        elif not np.isfinite(r.value):
            status = "not found"
        else:
            status = "reproduced" if band.holds(r.value) else "differs"
    why = [c.note] if c.note else []
    if r.detail:
        why.append(r.detail)
    on_grid = float("nan")
    g = grid(c, ds, reading) if grid is not None and status in ("reproduced", "differs", "not found") else None
    if g is not None:
        on_grid = g.value
        why.append(g.text + (f"; the continuous curve's {r.value:.5g}" if np.isfinite(r.value) else ""))
        status = "reproduced" if g.holds else "differs"
    if c.require is not None and status == "reproduced":
        ok, text = c.require(ds, reading)
        why.append(text)
        if not ok:
            status = "differs"
    numeric = c.claim.resolution != "words" and r.holds is None
    return dict(key=c.key, source=c.claim.source, location=c.claim.source, quote=c.claim.quote,
                thesis=c.claim.value, ours=r.value, unit=c.claim.unit,
                difference=r.value - c.claim.value if numeric and np.isfinite(r.value) else np.nan,
                tolerance=c.criterion or (band.describe() if band is not None else TOLERANCE_CLASSES[c.claim.resolution].name),
                status=status, why="; ".join(w for w in why if w), kind=c.kind, feature=c.feature or c.key,
                number=bool(numeric and c.ours is not None), on_grid=on_grid, study=c.study)


def name_siblings(rows: list[dict], checks: list[Check]) -> None:
    """Where two thesis numbers name one computed feature, say which one ours matches."""
    by_feature: dict[str, list[int]] = {}
    for i, c in enumerate(checks):
        if c.feature:
            by_feature.setdefault(c.feature, []).append(i)
    for idx in by_feature.values():
        if len(idx) < 2:
            continue
        held = [rows[i]["key"] for i in idx if rows[i]["status"] == "reproduced"]
        for i in idx:
            if rows[i]["status"] == "differs" and held:
                rows[i]["why"] += f"; the same feature matches {', '.join(held)} instead"


def counts(t: pd.DataFrame) -> dict[str, dict[str, int]]:
    """{kind: {status: n}} of a table."""
    out: dict[str, dict[str, int]] = {}
    for kind, part in t.groupby("kind"):
        out[kind] = {s: int((part.status == s).sum()) for s in STATUSES if (part.status == s).any()}
    return out


def feature_status(statuses) -> str:
    """A feature's status from its statements' (the rule of :mod:`xr3model.thesis.features`): reproduced when
    every judged statement is, differs when one differs; else the statements' own (not found, not
    reproducible, beside)."""
    s = list(statuses)
    if "differs" in s:
        return "differs"
    if "reproduced" in s:
        return "reproduced"
    for other in ("not found", "not reproducible", "beside"):
        if other in s:
            return other
    return s[0] if s else "not found"


def feature_table(t: pd.DataFrame) -> pd.DataFrame:
    """The features of a claims table (:mod:`xr3model.thesis.features`): one row each, with its kind, its
    status by the features' rule, whether it is a number, its statements and study (where the table has one)."""
    t = t if "feature" in t.columns else t.assign(feature=t.index)
    number = t.number if "number" in t.columns else pd.Series(False, index=t.index)
    rows = []
    for name, part in t.groupby("feature", sort=False):
        kinds = set(part.kind)
        kind = "calibrated" if "calibrated" in kinds else part.kind.iloc[0]
        judged = part[part.status.isin(("reproduced", "differs"))]
        rows.append(dict(feature=name, kind=kind, status=feature_status(part.status),
                         number=bool(number[judged.index].astype(bool).any()) if len(judged) else False,
                         statements=list(part.index), n_statements=len(part),
                         study=part.study.iloc[0] if "study" in part.columns else ""))
    return pd.DataFrame(rows).set_index("feature")


def robustness(t: pd.DataFrame, sensitivity: pd.DataFrame) -> dict[str, list[str]]:
    """Reproduced independent feature → the documented alternative readings under which it no longer holds
    (item 3), from a sensitivity table (:func:`xr3model.study.sensitivity.sensitivity`: reading, alternative,
    key, status) computed for the same run as ``t``; ["not computed"] where none of its statements was re-run."""
    ft = feature_table(t)
    keep = ft[(ft.kind == "independent") & (ft.status == "reproduced")]
    alts = sensitivity[sensitivity.reading != "chosen"]
    by = {label: part.set_index("key").status for label, part in alts.groupby("alternative", sort=False)}
    out = {}
    for name, row in keep.iterrows():
        broken, seen = [], False
        for label, status in by.items():
            there = [status[k] for k in row.statements if k in status.index]
            if there:
                seen = True
                if feature_status(there) != "reproduced":
                    broken.append(label)
        out[name] = broken if seen else ["not computed"]
    return out


@dataclass(frozen=True)
class Headline:
    """The claims counted (issue 25): statements and features by kind and status, and the headline's numbers.

    ``reproduced`` N of ``judged`` M independent features reproduced, ``robust`` K of the N under every
    documented reading (None without a sensitivity table), ``numbers`` J of the N numbers (the rest yes/no
    statements); ``fragile``: feature → the alternatives that break it; ``per_chapter``: study → the same
    numbers for its features; ``sentence``: the headline as the book prints it."""

    statements: dict
    features: dict
    reproduced: int
    judged: int
    robust: int | None
    numbers: int
    fragile: dict
    per_chapter: dict
    sentence: str


def _by_kind(frame: pd.DataFrame) -> dict[str, dict[str, int]]:
    return {kind: {s: int((part.status == s).sum()) for s in STATUSES if (part.status == s).any()}
            for kind, part in frame.groupby("kind")}


def headline_counts(t: pd.DataFrame, sensitivity: pd.DataFrame | None = None) -> Headline:
    """:class:`Headline` of a claims table; ``sensitivity``: the sensitivity table of the same run
    (``xr3model.thesis.checks.headline_counts`` passes the stored one, computed for the book's run, the thesis
    defaults); None: no robustness (``robust`` None, left out of the sentence)."""
    if sensitivity is None:
        sensitivity = pd.DataFrame(columns=["reading", "alternative", "key", "status", "ours"])
    ft = feature_table(t)
    ind = ft[ft.kind == "independent"]
    held = ind[ind.status == "reproduced"]
    n, m = len(held), int(ind.status.isin(("reproduced", "differs")).sum())
    fragile = robustness(t, sensitivity) if len(sensitivity) else {}
    robust = sum(1 for v in fragile.values() if not v) if len(sensitivity) else None
    j = int(held.number.sum())
    chapters = {}
    for study, part in ft.groupby("study", sort=False):
        i = part[part.kind == "independent"]
        h = i[i.status == "reproduced"]
        chapters[study] = dict(reproduced=len(h), judged=int(i.status.isin(("reproduced", "differs")).sum()),
                               robust=sum(1 for f in h.index if f in fragile and not fragile[f]) if robust is not None else None,
                               numbers=int(h.number.sum()), statements=int(part.n_statements.sum()))
    fk = _by_kind(ft)
    cal, con = fk.get("calibrated", {}), fk.get("consistency", {})
    sentence = (f"{n} of {m} independent features reproduced; "
                + (f"{robust} of them under every documented reading; " if robust is not None else "")
                + f"{j} of the {n} are numbers, the rest yes/no statements "
                f"({len(t)} statements name {len(ft)} features; calibrated apart: {cal.get('reproduced', 0)} of "
                f"{cal.get('reproduced', 0) + cal.get('differs', 0)} reproduced; the thesis's own arithmetic: "
                f"{con.get('reproduced', 0)} of {con.get('reproduced', 0) + con.get('differs', 0)} consistent; "
                f"{int((t.kind == 'other model').sum())} statements about Loads and Motions, Aerojet or "
                f"ref. [9] beside ours; {ind.status.eq('not reproducible').sum()} independent features not "
                f"reproducible, {ind.status.eq('not found').sum()} not found in these runs)")
    return Headline(statements=counts(t), features=fk, reproduced=n, judged=m, robust=robust, numbers=j,
                    fragile=fragile, per_chapter=chapters, sentence=sentence)


def headline(t: pd.DataFrame, sensitivity: pd.DataFrame | None = None) -> str:
    """'N of M independent features reproduced; K of them under every documented reading; J of the N are
    numbers, the rest yes/no statements', with the rest of the count (:func:`headline_counts`)."""
    return headline_counts(t, sensitivity).sentence
