"""Sensitivity of the claims to the readings of the source: each documented alternative of
:data:`xr3model.thesis.readings.READINGS`, one at a time, re-run through the studies and re-evaluated
(stored as ``xr3model/data/claims_sensitivity.csv``, written by ``xr3 claims sensitivity``).

The stored table is computed for the run the book reports: the thesis defaults (``xr3 all``; parameters
``{}``), so that the claims page's sensitivity column and its headline's "under every documented reading"
are of the verdicts it prints.  It is package data regenerated on purpose (``xr3 claims sensitivity``, a few
minutes at the defaults), not by the main job; ``--params FILE`` computes it for other parameters (the golden
ones, say) to a file of one's choice."""

from __future__ import annotations

from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np
import pandas as pd

from xr3model.study import registry
from xr3model.thesis import checks
from xr3model.thesis.evaluate import evaluate_check
from xr3model.thesis.readings import CHOSEN, alternatives


def sensitivity(params: dict[str, dict] | None = None, studies: tuple[str, ...] | None = None) -> pd.DataFrame:
    """Re-run the studies at every alternative reading (one at a time, everything else as chosen) with
    ``registry.run`` at ``params`` (per study: its parameters, e.g. tests/golden/params.json) and re-evaluate
    every claim.  Returns one row per (reading, alternative, claim): the status and our value there.  The
    studies of :data:`~xr3model.thesis.checks.SENSITIVITY_SKIP` are left out (minutes per run)."""
    params = params or {}
    studies = studies or tuple(s for s in checks.studies() if s not in checks.SENSITIVITY_SKIP)
    rows = []
    for name, label, alt in [("chosen", "as chosen", {})] + alternatives():
        craft = {k: v for k, v in alt.items() if not isinstance(v, dict)}
        per_study = {k: v for k, v in alt.items() if isinstance(v, dict) and k != "claims"}
        reading = replace(CHOSEN, **alt.get("claims", {}))
        tables = []
        for s in studies:
            values = {**params.get(s, {}), **craft, **per_study.get(s, {})}
            chosen = [c for c in checks.CHECKS if c.study == s]
            try:
                ds = registry.run(s, values)
            except Exception:                     # an alternative without an equilibrium, say
                tables.append(pd.DataFrame({"status": "not found", "ours": np.nan}, index=[c.key for c in chosen]))
                continue
            tables.append(pd.DataFrame([evaluate_check(c, ds, reading, checks.grid_reading) for c in chosen]).set_index("key"))
        for key, row in pd.concat(tables).iterrows():
            rows.append(dict(reading=name, alternative=label, key=key, status=row.status, ours=row.ours))
    return pd.DataFrame(rows)


def write_sensitivity(params: dict[str, dict] | None = None, path: Path | None = None, **kw) -> Path:
    """Compute :func:`sensitivity` (default: at the thesis defaults, the book's run) and store it in the package
    (``xr3 claims sensitivity``), or at ``path``."""
    path = Path(resources.files("xr3model").joinpath(checks.SENSITIVITY_FILE)) if path is None else Path(path)
    sensitivity(params, **kw).to_csv(path, index=False, float_format="%.6g")
    checks.sensitivity_text.cache_clear()
    checks.stored_sensitivity.cache_clear()
    return path
