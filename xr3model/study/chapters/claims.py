"""The claims page: every checkable statement of the thesis held against the datasets of the other chapters,
independent claims counted apart from the calibrated ones, with the tolerance classes that judge them."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import xarray as xr

from xr3model.study import claims_table, io
from xr3model.thesis.evaluate import STATUSES, headline
from xr3model.thesis.readings import READINGS
from xr3model.thesis.tolerance import TOLERANCE_CLASSES
from xr3model.study.settings import StudySettings


@dataclass(frozen=True)
class Settings(StudySettings):
    pass


TEXT_COLUMNS = (("status", "status"), ("kind", "kind"), ("source", "source"), ("quote", "quote"),
                ("unit_text", "unit"), ("tolerance_text", "tolerance"), ("why", "why"),
                ("sensitivity", "sensitivity"), ("study_name", "study"))


def run(results_dir: str) -> xr.Dataset:
    table = claims_table.evaluate(results_dir)
    if table.empty:
        raise FileNotFoundError(f"the claims page gathers the studies' datasets, and {results_dir}/ holds none: "
                                "run the studies first (xr3 all)")
    ds = xr.Dataset({"thesis_value": ("claim_key", table.thesis.astype(float).values),
                     "our_value": ("claim_key", table.ours.astype(float).values),
                     "difference_value": ("claim_key", table.difference.astype(float).values),
                     **{name: ("claim_key", table[col].astype(str).values) for name, col in TEXT_COLUMNS}},
                    coords={"claim_key": table.index.values})
    ds.attrs["inputs"] = ", ".join(sorted(p.name for p in Path(results_dir).glob("*.nc") if p.stem != "claims"))
    ds.attrs["headline"] = headline(table)
    return io.provenance(io.annotate(ds), None, "claims")


def tolerance_classes() -> pd.DataFrame:
    """The tolerance classes, each with its derivation from the source (for the claims page)."""
    return pd.DataFrame([{"class": c.name, "derivation": c.derivation} for c in TOLERANCE_CLASSES.values()]
                        ).set_index("class")


def readings() -> pd.DataFrame:
    """The readings of the source and the claims each was chosen on."""
    return pd.DataFrame([{"reading": r.name, "chosen": r.chosen, "calibrated on": ", ".join(r.calibrated_on) or "—",
                          "alternatives re-run": "; ".join(r.alternatives) or "—"} for r in READINGS]
                        ).set_index("reading")


def counts(ds: xr.Dataset) -> pd.DataFrame:
    """Claims by kind (rows) and status (columns)."""
    t = pd.DataFrame({"kind": ds.kind.values, "status": ds.status.values})
    out = pd.crosstab(t.kind, t.status).reindex(columns=[s for s in STATUSES if s in set(t.status)], fill_value=0)
    order = [k for k in ("independent", "calibrated", "consistency", "other model") if k in out.index]
    return out.loc[order]
