"""Regenerate the golden datasets of tests/golden on purpose, after a deliberate change of the physics.

    .venv/bin/python tests/regenerate_golden.py [STUDY ...]

Computes every study (or those named) by its chapter function, as its notebook does, with the parameters of
tests/golden/params.json, and writes each dataset without the attributes that name the checkout
(:data:`golden.VOLATILE_ATTRS`) into tests/golden; then the claims' verdicts on the golden datasets
(claims_status.csv, claims_reproduced.txt).  Commit the difference with the reason.
"""

from __future__ import annotations

import sys
from pathlib import Path

import golden
from xr3model.study import registry
from xr3model.study.io import write_netcdf


def regenerate(studies=()) -> list[Path]:
    params = golden.parameters()
    valid = [s for s in params if s not in registry.GATHERING]
    unknown = [s for s in studies if s not in valid]
    if unknown:
        raise SystemExit(f"regenerate_golden: no golden dataset for {unknown[0]!r}: valid are {', '.join(valid)}")
    chosen = {s: params[s] for s in studies} if studies else {s: params[s] for s in valid}
    written = []
    for study, values in chosen.items():
        ds = registry.run(study, values)
        for key in golden.VOLATILE_ATTRS:
            ds.attrs.pop(key, None)
        written.append(write_netcdf(ds, golden.FOLDER / f"{study}.nc"))
    written += golden.write_verdicts()
    return written


if __name__ == "__main__":
    for path in regenerate(sys.argv[1:]):
        print(f"golden: {path}")
