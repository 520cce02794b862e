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

from functools import lru_cache
from importlib import resources
from io import StringIO

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.thesis.checks import (bode_ahead, describing_function, pitch_spectra, ride_control, root_locus, time_validation,
                                    trim_table, wavelength_nulls)
from xr3model.thesis.evaluate import COLUMNS, STATUSES, Check, Result, counts, evaluate_check, headline, name_siblings
from xr3model.thesis.readings import CHOSEN, ChecksReading

__all__ = ["CHECKS", "COLUMNS", "STATUSES", "Check", "Result", "counts", "evaluate_check", "headline", "studies", "table",
           "sensitivity_text", "SENSITIVITY_FILE", "SENSITIVITY_SKIP"]

#: Every check, chapter by chapter (the order of the claims table).
CHECKS: list[Check] = [*trim_table.CHECKS, *root_locus.CHECKS, *describing_function.CHECKS, *time_validation.CHECKS,
                       *bode_ahead.CHECKS, *wavelength_nulls.CHECKS, *pitch_spectra.CHECKS, *ride_control.CHECKS]

#: The stored sensitivity table (package data, written by ``xr3 claims sensitivity``).
SENSITIVITY_FILE = "data/claims_sensitivity.csv"
#: Studies the sensitivity run leaves out: minutes per run (their claims' sensitivity reads "not computed").
SENSITIVITY_SKIP = ("describing_function",)


def studies(checks: list[Check] = CHECKS) -> list[str]:
    """The studies the checks read, in the table's order."""
    return list(dict.fromkeys(c.study for c in checks))


def table(ds: xr.Dataset, study: str, reading: ChecksReading = CHOSEN, checks: list[Check] | None = None) -> pd.DataFrame:
    """The checks of one study against its dataset, indexed by claim key: source (location), quote,
    thesis, ours, unit, difference, tolerance, status, why, kind (independent, calibrated, consistency,
    other model) and sensitivity (for a claim that differs: the alternative readings that would make it
    hold and what they would break, from the stored sensitivity table)."""
    chosen = [c for c in (CHECKS if checks is None else checks) if c.study == study]
    rows = [evaluate_check(c, ds, reading) for c in chosen]
    name_siblings(rows, chosen)
    sens = sensitivity_text()
    for r in rows:
        r["sensitivity"] = sens.get(r["key"], "not computed") if r["status"] == "differs" else ""
    return pd.DataFrame(rows, columns=COLUMNS).set_index("key").drop(columns="study")


@lru_cache(maxsize=1)
def sensitivity_text() -> dict[str, str]:
    """Claim key → which single alternative reading would make it hold and what that would break."""
    try:
        text = resources.files("xr3model").joinpath(SENSITIVITY_FILE).read_text()
    except FileNotFoundError:
        return {}
    s = pd.read_csv(StringIO(text))
    base = s[s.reading == "chosen"].set_index("key")
    kinds = {c.key: c.kind for c in CHECKS}
    out = {}
    alts = s[s.reading != "chosen"]
    for c in CHECKS:
        if c.kind == "consistency":
            out[c.key] = "the thesis's own arithmetic: no reading of ours enters"
        elif c.key not in base.index:
            out[c.key] = f"not computed ({c.study} takes minutes per run; see its chapter)"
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
