"""Every checkable statement of the thesis, one module per chapter, held against the study datasets.

Each chapter module lists its checks as rows (:class:`~xr3model.thesis.evaluate.Check`: key, the thesis
statement with its source, the study, the named reduction, how it is judged) beside the reductions they
name.  :func:`table` evaluates one study's checks on its dataset (each chapter ends with it), at the
checks' reading (:class:`~xr3model.thesis.readings.ChecksReading`: the decibels of (V-3), the listing's
trim).  Gathering every study's table from a results folder, and re-running the studies at each
alternative reading, belong to the study layer (``xr3model.study.claims_table``, ``xr3model.study.sensitivity``);
the table's ``sensitivity`` column reads what the latter stored (:func:`sensitivity_text`).
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache
from importlib import resources
from io import StringIO

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.thesis import calibration as _calibration
from xr3model.thesis import evaluate as _evaluate
from xr3model.thesis import features as _features
from xr3model.thesis import reductions as _reductions
from xr3model.thesis.checks import (
    bode_ahead,
    describing_function,
    locking_atlas,
    pitch_spectra,
    ride_control,
    root_locus,
    time_validation,
    trim_table,
    wavelength_nulls,
)
from xr3model.thesis.evaluate import COLUMNS, STATUSES, Check, Result, counts, evaluate_check, name_siblings
from xr3model.thesis.readings import CHOSEN, ChecksReading

__all__ = ["CHECKS", "COLUMNS", "STATUSES", "Check", "Result", "counts", "evaluate_check", "headline", "studies", "table",
           "sensitivity_text", "SENSITIVITY_FILE", "SENSITIVITY_SKIP", "features", "stored_sensitivity", "grid_reading",
           "headline_counts", "calibrated_by"]

def _calibrated(rows: list[Check]) -> list[Check]:
    """The rows with the readings that calibrate each (:func:`xr3model.thesis.calibration.calibrated` over all of
    them: rules (b) and (c) need every check and its feature)."""
    by = _calibration.calibrated(rows, _features.group(rows, lambda c: c.claim.kind))
    return [replace(c, calibrated_by=tuple(by.get(c.key, ()))) for c in rows]


#: Every check, chapter by chapter (the order of the claims table), each with the readings that calibrate it.
CHECKS: list[Check] = _calibrated([*trim_table.CHECKS, *root_locus.CHECKS, *describing_function.CHECKS,
                                   *locking_atlas.CHECKS, *time_validation.CHECKS, *bode_ahead.CHECKS, *wavelength_nulls.CHECKS,
                                   *pitch_spectra.CHECKS, *ride_control.CHECKS])


def calibrated_by() -> dict[str, list[str]]:
    """Claim key → the readings that calibrate it."""
    return {c.key: list(c.calibrated_by) for c in CHECKS if c.calibrated_by}

#: The stored sensitivity table (package data, written by ``xr3 claims sensitivity``).
SENSITIVITY_FILE = "data/claims_sensitivity.csv"
#: Studies the sensitivity run leaves out: minutes per run (their claims' sensitivity reads "not computed").
SENSITIVITY_SKIP = ("describing_function", "locking_atlas")


def features() -> dict[str, str]:
    """Claim key → the feature it names (:mod:`xr3model.thesis.features`: counted once however many
    sentences name it)."""
    return dict(_feature_map())


@lru_cache(maxsize=1)
def _feature_map() -> tuple:
    return tuple(_features.group(CHECKS, lambda c: c.claim.kind).items())


def grid_reading(c: Check, ds: xr.Dataset, reading: ChecksReading = CHOSEN):
    """Item 4: a claim located on one of the thesis's sweeps (a ``grid_v``/``grid_vi`` claim of the model whose
    reduction locates a null or a peak, :func:`xr3model.thesis.features.locus`) is judged on our response
    sampled at the thesis's own grid points (:func:`xr3model.thesis.reductions.judge_on_grid`); None for any
    other claim."""
    import inspect
    if c.axis is None or not c.claim.resolution.startswith("grid") or _features.locus(c) is None or c.claim.kind != "model":
        return None
    f = c.ours
    defaults = {k: v.default for k, v in inspect.signature(f.func).parameters.items() if v.default is not inspect.Parameter.empty}
    kw = {**defaults, **f.keywords}
    var, target, speed = f.args[:3]
    kind = "max" if f.func is _reductions.resonance else kw.get("kind", "min")
    try:
        with np.errstate(all="ignore"):
            return _reductions.judge_on_grid(ds, reading, c.claim, c.axis, var, target, kind, kw.get("span"),
                                             kw.get("branch"), speed_kts=speed, heading_deg=kw.get("heading", 180.0))
    except (KeyError, ValueError, IndexError, AttributeError):
        return None


def headline_counts(t: pd.DataFrame, sensitivity: pd.DataFrame | None = None) -> _evaluate.Headline:
    """:func:`xr3model.thesis.evaluate.headline_counts` with the stored sensitivity table (the book's run) unless
    another is given."""
    return _evaluate.headline_counts(t, stored_sensitivity() if sensitivity is None else sensitivity)


def headline(t: pd.DataFrame, sensitivity: pd.DataFrame | None = None) -> str:
    """The headline sentence (:func:`headline_counts`)."""
    return headline_counts(t, sensitivity).sentence


def studies(checks: list[Check] = CHECKS) -> list[str]:
    """The studies the checks read, in the table's order."""
    return list(dict.fromkeys(c.study for c in checks))


def table(ds: xr.Dataset, study: str, reading: ChecksReading = CHOSEN, checks: list[Check] | None = None) -> pd.DataFrame:
    """The checks of one study against its dataset, indexed by claim key: source (location), quote,
    thesis, ours, unit, difference, tolerance, status, why, kind (independent, calibrated, consistency,
    other model) and sensitivity (for a claim that differs: the alternative readings that would make it
    hold and what they would break, from the stored sensitivity table)."""
    chosen = [c for c in (CHECKS if checks is None else checks) if c.study == study]
    rows = [evaluate_check(c, ds, reading, grid_reading) for c in chosen]
    name_siblings(rows, chosen)
    sens = sensitivity_text()
    feature = features() if checks is None else _features.group(chosen, lambda c: c.claim.kind)
    for r in rows:
        r["feature"] = feature.get(r["key"], r["key"])
        r["sensitivity"] = sensitivity_for(r["key"], sens) if r["status"] == "differs" else ""
    return pd.DataFrame(rows, columns=COLUMNS).set_index("key").drop(columns="study")


def sensitivity_for(key: str, sens: dict[str, str]) -> str:
    """The sensitivity text of a claim that differs: the stored one, or what says why there is none (a claim
    of a study the sensitivity run leaves out; a claim that holds in the run the table was computed for)."""
    if key in sens:
        return sens[key]
    if key in _SKIPPED_KEYS():
        return f"not computed (its study takes minutes per run: {', '.join(SENSITIVITY_SKIP)})"
    return ("holds in the run the sensitivity was computed for (the thesis defaults, the book's run): "
            "no alternative stored for this run")


@lru_cache(maxsize=1)
def _SKIPPED_KEYS() -> frozenset:
    return frozenset(c.key for c in CHECKS if c.study in SENSITIVITY_SKIP)


@lru_cache(maxsize=1)
def stored_sensitivity() -> pd.DataFrame:
    """The stored sensitivity table (empty without one): reading, alternative, key, status, ours."""
    try:
        text = resources.files("xr3model").joinpath(SENSITIVITY_FILE).read_text()
    except FileNotFoundError:
        return pd.DataFrame(columns=["reading", "alternative", "key", "status", "ours"])
    return pd.read_csv(StringIO(text))


@lru_cache(maxsize=1)
def sensitivity_text() -> dict[str, str]:
    """Claim key → which single alternative reading would make it hold and what that would break (only the
    claims that differ in the stored run, and the consistency checks)."""
    s = stored_sensitivity()
    if s.empty:
        return {}
    base = s[s.reading == "chosen"].set_index("key")
    kinds = {c.key: c.kind for c in CHECKS}
    out = {}
    alts = s[s.reading != "chosen"]
    for c in CHECKS:
        if c.kind == "consistency":
            out[c.key] = "the thesis's own arithmetic: no reading of ours enters"
    for key in base.index:
        if base.status.get(key) != "differs" or kinds.get(key) == "consistency":
            continue
        makes = alts[(alts.key == key) & (alts.status == "reproduced")]
        parts = []
        for _, m in makes.iterrows():
            other = alts[(alts.alternative == m.alternative)].set_index("key")
            broken = [k for k in base.index if base.status[k] == "reproduced" and other.status.get(k) != "reproduced"]
            by_kind = {kd: [k for k in broken if kinds.get(k) == kd] for kd in ("independent", "calibrated", "consistency")}
            ours = f" (ours {m.ours:.4g})" if np.isfinite(m.ours) else ""
            text = ", ".join(f"{len(v)} {kd}" for kd, v in by_kind.items() if v)
            first = (by_kind["independent"] + by_kind["calibrated"])[:4]
            parts.append(f"holds with {m.alternative}{ours}, which breaks " +
                         (f"{len(broken)} reproduced claims ({text}: {', '.join(first)}{' …' if len(broken) > 4 else ''})"
                          if broken else "no reproduced claim"))
        out[key] = "; ".join(parts) if parts else "no single documented alternative reading makes it hold"
    return out
