"""The claims table of a results folder: every chapter's checks (:mod:`xr3model.thesis.checks`) on the
datasets the studies wrote."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from xr3model.study.io import open_dataset
from xr3model.thesis import checks
from xr3model.thesis.readings import CHOSEN, ChecksReading


def evaluate(results_dir: str | Path, reading: ChecksReading = CHOSEN) -> pd.DataFrame:
    """Every check, from the datasets ``<study>.nc`` in ``results_dir`` (a study without a dataset is skipped)."""
    frames = []
    for study in checks.studies():
        path = Path(results_dir) / f"{study}.nc"
        if path.exists():
            frames.append(checks.table(open_dataset(path), study, reading).assign(study=study))
    return pd.concat(frames) if frames else pd.DataFrame(columns=checks.COLUMNS[1:])
