"""Parameter sweeps of a study: every combination, in parallel, resumable, combined into one file.

``xr3 sweep STUDY -p speed_kts 10,20,30 -p weight_lbf 6000:7000:5`` runs the study once per point of
the grid (``a,b,c`` lists values, ``start:stop:n`` is n values from start to stop inclusive; a single
value is held fixed), each in its own papermill run, and combines the points' datasets along the swept
dimensions into ``results/sweeps/<study>.nc`` (a swept parameter that is already one of the study's dimensions,
such as trim_table's ``speed_kts``, is named ``sweep_<name>``).  Every finished point is kept as
``results/sweeps/<study>/<point>.nc`` (written atomically), so a sweep that is interrupted resumes
without redoing finished points.  Points run in local worker processes, or on a ``dask.distributed``
cluster given its scheduler address.
"""

from __future__ import annotations

import itertools
import os
import shutil
import tempfile
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import xarray as xr

from . import io, runner


def parse_values(name: str, text) -> list:
    """``"10,20,30"`` → [10, 20, 30]; ``"6000:7000:5"`` → 5 values from 6000 to 7000; else one value."""
    if not isinstance(text, str):
        return [text]
    if ":" in text:
        parts = text.split(":")
        try:
            start, stop, n = float(parts[0]), float(parts[1]), int(parts[2])
        except (ValueError, IndexError):
            raise ValueError(f"{name}={text!r}: a range is start:stop:count, e.g. 6000:7000:5") from None
        if len(parts) != 3 or n < 1:
            raise ValueError(f"{name}={text!r}: a range is start:stop:count with count >= 1")
        return [float(v) for v in np.linspace(start, stop, n)]
    values = []
    for item in text.split(","):
        try:
            values.append(int(item) if item.strip().lstrip("-").isdigit() else float(item))
        except ValueError:
            values.append(item.strip())
    return values


def _key(point: dict) -> str:
    return "__".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{k}={v}" for k, v in point.items())


def _run_point(study: str, params: dict, point_file: str) -> str:
    """Run one point in a scratch folder and move its dataset into place (atomic rename)."""
    target = Path(point_file)
    with tempfile.TemporaryDirectory(prefix="xr3-sweep-") as tmp:
        runner.run(study, params, output=Path(tmp) / f"{study}.ipynb", results_dir=Path(tmp))
        staged = target.with_name(f".{target.name}.{os.getpid()}.tmp")
        shutil.copyfile(Path(tmp) / f"{study}.nc", staged)
        os.replace(staged, target)
    return str(target)


def plan(study: str, settings: dict) -> tuple[list[str], list[dict], dict]:
    """(swept names, every grid point as a dict, fixed parameters); names are checked against the
    study's parameters cell before anything runs."""
    known = runner.parameters(study)
    unknown = sorted(set(settings) - set(known))
    if unknown:
        raise runner.StudyError(f"study {study!r} has no parameter {unknown[0]!r}: valid are {', '.join(known)}")
    values = {k: parse_values(k, v) for k, v in settings.items()}
    swept = [k for k, v in values.items() if len(v) > 1]
    fixed = {k: v[0] for k, v in values.items() if len(v) == 1}
    points = [dict(zip(swept, combo)) for combo in itertools.product(*(values[k] for k in swept))]
    return swept, points, fixed


def sweep(study: str, settings: dict, *, out_dir: Path | None = None, workers: int = 2, scheduler: str | None = None,
          progress: bool = True) -> Path:
    """Run ``study`` at every point of ``settings`` and combine; returns the combined file's path."""
    swept, points, fixed = plan(study, settings)
    if not swept:
        raise runner.StudyError("a sweep needs at least one parameter with several values (a,b,c or start:stop:n)")
    out_dir = Path(out_dir or runner.RESULTS / "sweeps")
    point_dir = out_dir / study
    point_dir.mkdir(parents=True, exist_ok=True)
    files = {_key(pt): point_dir / f"{_key(pt)}.nc" for pt in points}
    todo = [(pt, files[_key(pt)]) for pt in points if not files[_key(pt)].exists()]
    bar = _bar(len(points), len(points) - len(todo), study, progress)
    args = [(study, {**fixed, **pt}, str(f)) for pt, f in todo]
    if scheduler:
        from distributed import Client, as_completed as dask_completed
        with Client(scheduler) as client:
            for fut in dask_completed([client.submit(_run_point, *a, pure=False) for a in args]):
                fut.result()
                bar.update(1)
    elif workers > 1 and len(args) > 1:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            for fut in as_completed([pool.submit(_run_point, *a) for a in args]):
                fut.result()
                bar.update(1)
    else:
        for a in args:
            _run_point(*a)
            bar.update(1)
    bar.close()
    return combine(study, swept, points, files, out_dir / f"{study}.nc")


def _bar(total: int, done: int, study: str, progress: bool):
    from tqdm import tqdm
    return tqdm(total=total, initial=done, desc=f"sweep {study}", unit="point", disable=not progress)


def combine(study: str, swept: list[str], points: list[dict], files: dict, target: Path) -> Path:
    """Stack the point datasets along the swept parameters (each becomes a dimension)."""
    parts = []
    for pt in points:
        ds = io.open_dataset(files[_key(pt)])
        # a swept parameter that is already a dimension of the study (trim_table's speed_kts) becomes sweep_<name>
        parts.append(ds.expand_dims({(f"sweep_{k}" if k in ds.variables else k): [v] for k, v in pt.items()}))
    combined = xr.combine_by_coords(parts, combine_attrs="drop_conflicts")
    combined.attrs.update(sweep_study=study, sweep_dims=",".join(swept), sweep_points=len(points))
    return io.write_netcdf(io.annotate(combined), target)
