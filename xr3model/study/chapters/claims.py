"""The claims page: every checkable statement of the thesis held against the datasets of the other chapters,
listed under the computed feature it names (:mod:`xr3model.thesis.features`) and counted by features, the
independent ones apart from the calibrated ones, with the tolerance classes that judge them and each reproduced
independent feature's robustness to the documented alternative readings (the stored sensitivity table, computed
for the book's run, the thesis defaults)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import xarray as xr

from xr3model.study import claims_table, io
from xr3model.study.settings import Part, StudySettings, estimate
from xr3model.thesis.checks import headline_counts
from xr3model.thesis.evaluate import STATUSES, feature_table
from xr3model.thesis.readings import READINGS
from xr3model.thesis.tolerance import TOLERANCE_CLASSES


@dataclass(frozen=True)
class Settings(StudySettings):
    def cost(self):
        """Nothing to choose: every claim on the studies' datasets, measured here by ``benchmarks/study_cost.py`` at 4-6 s and under 50 MB beside
        the imports, held at 15 s and 200 MB."""
        return estimate(Part(15.0, 2e8, "its defaults"))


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
    h = headline_counts(table)
    ds.attrs["headline"] = h.sentence
    ds.attrs["headline_features_reproduced"] = h.reproduced
    ds.attrs["headline_features_judged"] = h.judged
    ds.attrs["headline_features_robust"] = -1 if h.robust is None else h.robust
    ds.attrs["headline_features_numbers"] = h.numbers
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


def statements(ds: xr.Dataset) -> pd.DataFrame:
    """The claims of the page's dataset as a table (key, feature, kind, status, study, number); the feature of
    each claim is a property of the checks (``xr3model.thesis.checks.features``), not of the run."""
    from xr3model.thesis import checks
    feature = checks.features()
    return pd.DataFrame({"feature": [feature.get(k, k) for k in ds.claim_key.values], "kind": ds.kind.values, "status": ds.status.values,
                         "study": ds.study_name.values, "number": ~pd.isna(ds.difference_value.values)},
                        index=pd.Index(ds.claim_key.values, name="key"))


def features(ds: xr.Dataset) -> pd.DataFrame:
    """The features (one row each: kind, status, number, statements), from the page's dataset."""
    return feature_table(statements(ds))


def counts(ds: xr.Dataset, by: str = "statements") -> pd.DataFrame:
    """Claims (``by="statements"``) or features (``by="features"``) by kind (rows) and status (columns)."""
    t = statements(ds) if by == "statements" else features(ds)
    out = pd.crosstab(t.kind, t.status).reindex(columns=[s for s in STATUSES if s in set(t.status)], fill_value=0)
    order = [k for k in ("independent", "calibrated", "consistency", "other model") if k in out.index]
    return out.loc[order]


def robustness(ds: xr.Dataset) -> pd.DataFrame:
    """Each reproduced independent feature and the documented alternative readings under which it no longer
    holds (the stored sensitivity table, computed for the book's run)."""
    h = headline_counts(statements(ds))
    return pd.DataFrame({"feature": list(h.fragile),
                         "no longer holds with": ["; ".join(v) if v else "— (holds under every documented reading)"
                                                  for v in h.fragile.values()]}).set_index("feature")
