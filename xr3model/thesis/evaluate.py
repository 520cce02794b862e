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
from xr3model.thesis.readings import CHOSEN, ChecksReading, calibrated_by
from xr3model.thesis.tolerance import TOLERANCE_CLASSES, Band

STATUSES = ("reproduced", "differs", "beside", "not reproducible", "not found")
COLUMNS = ["key", "source", "location", "quote", "thesis", "ours", "unit", "difference", "tolerance", "status",
           "why", "kind", "sensitivity", "study"]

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

    def band(self) -> Band | None:
        cls = TOLERANCE_CLASSES[self.claim.resolution]
        return None if cls.band is None else cls.band(self.claim, axis=self.axis, scale=self.scale)

    @property
    def kind(self) -> str:
        if self.claim.kind == "other model":
            return "other model"
        if self.claim.kind == "arithmetic":
            return "consistency"
        return "calibrated" if self.key in calibrated_by() else "independent"


def evaluate_check(c: Check, ds: xr.Dataset, reading: ChecksReading = CHOSEN) -> dict:
    """One row of the table: our value, the band, the status and why."""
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
                status=status, why="; ".join(w for w in why if w), kind=c.kind, study=c.study)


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


def headline(t: pd.DataFrame) -> str:
    """'N of M independent claims reproduced', with the rest of the count."""
    c = counts(t)
    ind = c.get("independent", {})
    m = ind.get("reproduced", 0) + ind.get("differs", 0)
    cal = c.get("calibrated", {})
    con = c.get("consistency", {})
    return (f"{ind.get('reproduced', 0)} of {m} independent claims reproduced ({ind.get('differs', 0)} differ; "
            f"{ind.get('not reproducible', 0)} not reproducible, {ind.get('not found', 0)} not found in these runs); "
            f"calibrated apart: {cal.get('reproduced', 0)} of {cal.get('reproduced', 0) + cal.get('differs', 0)} "
            f"reproduced; the thesis's own arithmetic: {con.get('reproduced', 0)} of "
            f"{con.get('reproduced', 0) + con.get('differs', 0)} consistent; "
            f"{c.get('other model', {}).get('beside', 0)} Loads and Motions or Aerojet numbers beside ours")
