"""The figure and table index: each thesis figure, the chapter and dataset variables that reproduce it,
the label of the book figure that draws it, and the command that made that dataset."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import xarray as xr

from xr3model.study import io
from xr3model.study.settings import Part, StudySettings, estimate
from xr3model.thesis.figures import FIGURES, book_anchor


@dataclass(frozen=True)
class Settings(StudySettings):
    def cost(self):
        """Nothing to choose: the index over the studies' datasets, measured here by ``benchmarks/study_cost.py`` at 4-6 s and under 50 MB beside
        the imports, held at 15 s and 200 MB."""
        return estimate(Part(15.0, 2e8, "its defaults"))


def run(results_dir: str) -> xr.Dataset:
    """One row per figure: its chapter ('' if not reproducible), the variables, whether the dataset is
    built, the command that made it, the label of its figure in the chapter ('' where the chapter as a whole
    is the reproduction), and why not where it cannot be reproduced.  A dataset that lacks
    a variable the index names raises KeyError."""
    rows = []
    for f in FIGURES:
        path = Path(results_dir) / f"{f.study}.nc"
        built, command = False, ""
        if f.study is not None and path.exists():
            with xr.open_dataset(path) as ds:
                names = set(ds.variables) | {n.rsplit("_", 1)[0] for n in ds.variables if n.endswith(("_real", "_imag"))}
                absent = [v for v in f.variables if v not in names]
                if absent:
                    raise KeyError(f"{f.key}: {f.study}.nc has no {', '.join(absent)}")
                built, command = True, ds.attrs.get("command", "")
        rows.append(dict(figure_key=f.key, title=f.title, study_name=f.study or "", variables=", ".join(f.variables),
                         selection=f.selection, built=int(built), command=command, why=f.reason,
                         book_label=book_anchor(f.key) if built else ""))
    ds = xr.Dataset({k: ("figure", [r[k] for r in rows]) for k in rows[0] if k != "figure_key"},
                    coords={"figure": [r["figure_key"] for r in rows]})
    return io.provenance(io.annotate(ds), None, "figure_index")
