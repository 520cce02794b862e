"""Parameter sweeps of a study: every combination, in parallel, resumable, combined into one file.

``xr3 sweep STUDY -p speed_kts 10,20,30 -p weight_lbf 6000:7000:5`` runs the study once per point of
the grid (``a,b,c`` lists values, ``start:stop:n`` is n values from start to stop inclusive; a single
value is held fixed), each point computed by the study's chapter function (``study.run``: what its notebook
computes, without drawing the figures a sweep would not keep), and combines the points' datasets along the swept
dimensions into ``results/sweeps/<study>.nc`` (a swept parameter that is already one of the study's dimensions,
such as trim_table's ``speed_kts``, or that has no long_name in :mod:`xr3model.study.io`, such as a string-valued
``trim_method``, is named ``sweep_<name>``), whose ``command`` attribute reruns the sweep in a shell.
Every finished point is kept as ``results/sweeps/<study>/<values>__<digest>.nc`` (written atomically),
the digest (:mod:`xr3model.study.digest`) covering every input of the point: all its parameters, fixed ones and
defaults included, the notebook, the package source the study imports and the environment lock.  So a
sweep that is interrupted resumes without redoing finished points, and a point whose inputs changed is
computed anew.  A range of integers gives ints; an integer parameter refuses a fractional value, and a
swept parameter refuses a repeated value, before anything runs.  Points run in local worker processes,
which die with the sweep (even a SIGKILLed one), or on a ``dask.distributed`` cluster given its
scheduler address (an unreachable one is a one-line error after ``connect_timeout`` seconds).
"""

from __future__ import annotations

import ast
import itertools
import re
import shlex
from concurrent.futures import as_completed
from pathlib import Path

import numpy as np
import xarray as xr

from xr3model.study import digest, io, registry
from xr3model.pipeline import runner
from xr3model.study.workers import pool as local_workers


#: Most points a sweep may have: a bigger grid is refused before any value is made (``1:2:100000000`` grew to 4 GB
#: of Python floats, with no output, before).
MAX_POINTS = 10_000


def cores() -> int:
    """Cores this process may run on."""
    import os
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _is_int(text: str) -> bool:
    return text.strip().lstrip("+-").isdigit()


def parse_values(name: str, text) -> list:
    """``"10,20,30"`` → [10, 20, 30]; ``"6000:7000:5"`` → 5 values from 6000 to 7000; else one value.

    A range whose start and stop are integers gives ints when every value is whole (``4:6:3`` → 4, 5, 6).
    """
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
        if n > MAX_POINTS:
            raise ValueError(f"{name}={text!r}: {n} values is more than a sweep may have ({MAX_POINTS} points)")
        values = [float(v) for v in np.linspace(start, stop, n)]
        if _is_int(parts[0]) and _is_int(parts[1]) and all(v.is_integer() for v in values):
            return [int(v) for v in values]
        return values
    values = []
    for item in text.split(","):
        try:
            values.append(int(item) if item.strip().lstrip("-").isdigit() else float(item))
        except ValueError:
            values.append(item.strip())
    return values


def _key(point: dict) -> str:
    return "__".join(f"{k}={v:g}" if isinstance(v, (int, float)) else f"{k}={v}" for k, v in point.items())


def _run_point(name: str, params: dict, point_file: str) -> str:
    """Compute one point with its chapter function (``study.run``: what the study's notebook computes,
    without drawing its figures, which a sweep does not keep) and write its dataset atomically, with
    the digest of its inputs as the notebook records it."""
    values = {k: v for k, v in params.items() if k != "results_dir"}
    ds = registry.run(name, values)
    ds.attrs["inputs_sha256"] = registry.inputs_digest(name, values)
    return str(io.write_netcdf(ds, Path(point_file)))


def plan(study: str, settings: dict) -> tuple[list[str], list[dict], dict]:
    """(swept names, every grid point as a dict, fixed parameters); names are checked against the
    study's parameters cell before anything runs."""
    known = _defaults(study)
    if study in registry.GATHERING:
        raise runner.ParameterError(f"study {study!r} gathers the other studies' datasets and has nothing to sweep: "
                                    f"valid are {', '.join(s for s in runner.available() if s not in registry.GATHERING)}")
    unknown = sorted(set(settings) - set(known))
    if unknown:
        raise runner.ParameterError(f"study {study!r} has no parameter {unknown[0]!r}: valid are "
                                    f"{', '.join(k for k in known if k != 'results_dir')}")
    if "results_dir" in settings:
        raise runner.ParameterError(f"results_dir={settings['results_dir']!r} cannot be swept or set in a sweep: "
                                    "its points and combined file go to --out")
    values = {k: _check(k, settings[k], parse_values(k, settings[k]), known[k]) for k in settings}
    swept = [k for k, v in values.items() if len(v) > 1]
    fixed = {k: v[0] for k, v in values.items() if len(v) == 1}
    size = int(np.prod([len(values[k]) for k in swept], dtype=object)) if swept else 1
    if size > MAX_POINTS:
        raise runner.ParameterError(f"sweep {study}: {' x '.join(str(len(values[k])) for k in swept)} = {size} points is "
                                    f"more than a sweep may have ({MAX_POINTS}); sweep fewer values")
    points = [dict(zip(swept, combo)) for combo in itertools.product(*(values[k] for k in swept))]
    return swept, points, fixed


def _defaults(study: str) -> dict:
    """name → default of every parameter of ``study``, from ``runner.parameters`` (papermill's view of the
    parameters cell, name → {default: source text}, or rows of {name, default})."""
    table = runner.parameters(study)
    if isinstance(table, dict):
        out = {}
        for name, info in table.items():
            try:
                out[name] = ast.literal_eval(info["default"])
            except (ValueError, SyntaxError, TypeError, KeyError):
                out[name] = None
        return out
    return {row["name"]: row.get("default") for row in table}


def _check(name: str, text, values: list, default) -> list:
    """Refuse repeated values; give an integer parameter (one whose default is an int) ints."""
    if isinstance(default, int) and not isinstance(default, bool):
        bad = [v for v in values if isinstance(v, float) and not v.is_integer()]
        if bad:
            raise ValueError(f"{name}={text!r} gives {bad[0]!r}, but {name} is an integer parameter")
        values = [int(v) if isinstance(v, float) else v for v in values]
    seen = []
    for v in values:
        if any(_same(v, u) for u in seen):
            raise ValueError(f"{name}={text!r} repeats the value {v!r}: each value of a swept parameter must differ")
        seen.append(v)
    return values


def _same(a, b) -> bool:
    try:
        return bool(a == b)
    except Exception:                   # arrays and the like: compare their text
        return repr(a) == repr(b)


def sweep(study: str, settings: dict, *, out_dir: Path | None = None, workers: int = 2, scheduler: str | None = None,
          progress: bool = True, connect_timeout: float = 5.0) -> Path:
    """Run ``study`` at every point of ``settings`` and combine; returns the combined file's path.

    A point is reused only when its file's digest (:func:`xr3model.study.digest.study_digest` of the point's
    effective parameters, fixed ones and defaults included, the notebook, the package source the study
    imports and the environment lock: the ``inputs_sha256`` the study records) is the one of this run, both in
    its name and inside it (a file that cannot be read is computed anew).

    Every name and value is checked, and the output folder tried, before anything is written.  A Ctrl-C
    (:class:`~xr3model.pipeline.runner.Interrupted`) or a failed point (:class:`~xr3model.pipeline.runner.StudyError`)
    stops the sweep at once, the workers with it, in one line that says how many points are done: those are kept,
    and the same command resumes from them.
    """
    if isinstance(workers, bool) or int(workers) != workers or workers < 1:
        raise ValueError(f"workers={workers!r} must be a whole number >= 1 (1: one point after another)")
    swept, points, fixed = plan(study, settings)
    if not swept:
        raise runner.ParameterError(f"sweep {study}: a sweep needs at least one parameter with several values "
                                    "(a,b,c or start:stop:n)")
    command = command_line(study, settings, out_dir)
    # absolute before anything is sent anywhere: a dask worker runs in a folder of its own, where a relative
    # --out would put the points
    out_dir = Path(out_dir or runner.RESULTS / "sweeps").resolve()
    point_dir = out_dir / study
    source = digest.source_digest(study)
    # every value checked and every default filled in (study.effective_parameters) before anything runs,
    # so that a point given a default explicitly is the same point as one that leaves it out
    digests = [digest.study_digest(study, _effective(study, {**fixed, **pt}), source=source) for pt in points]
    files = [point_dir / point_name(pt, d) for pt, d in zip(points, digests)]
    todo = [(pt, f) for pt, f, d in zip(points, files, digests) if not _reusable(f, d)]
    args = [(study, {**fixed, **pt}, str(f)) for pt, f in todo]
    client = _connect(scheduler, connect_timeout) if scheduler and args else None      # before the bar: one line
    try:
        runner.writable(point_dir, "--out")                 # one line; the first thing written
    except runner.ParameterError:
        if client is not None:
            client.close()
        raise
    io.remove_stale_partials(point_dir)
    if client is None and workers > cores():
        import sys
        print(f"sweep {study}: --workers {workers} capped at {cores()}, the cores of this machine", file=sys.stderr)
        workers = cores()
    bar = _bar(len(points), len(points) - len(todo), study, progress)
    done = len(points) - len(todo)
    current = None                                  # the point whose result is being taken
    try:
        if client is not None:
            from distributed import as_completed as dask_completed
            with client:
                running = {client.submit(_run_point, *a, pure=False): a[1] for a in args}
                try:
                    for fut in dask_completed(list(running)):
                        current = running[fut]
                        fut.result()
                        done += 1
                        bar.update(1)
                except BaseException:
                    client.cancel(list(running))
                    raise
        elif workers > 1 and len(args) > 1:
            with local_workers(min(workers, len(args))) as pool:               # left on an exception: the workers stop at once
                running = {pool.submit(_run_point, *a): a[1] for a in args}
                for fut in as_completed(running):
                    current = running[fut]
                    fut.result()
                    done += 1
                    bar.update(1)
        else:
            for a in args:
                current = a[1]
                _run_point(*a)
                done += 1
                bar.update(1)
    except KeyboardInterrupt:
        bar.close()
        done = sum(f.exists() for f in files)           # workers stopped: what is on disk is what is done
        raise runner.Interrupted(f"sweep {study} interrupted: {done} of {len(points)} points done, kept in "
                                 f"{point_dir}; the same command resumes from them") from None
    except Exception as err:
        bar.close()
        where = f"the point {_key({k: current[k] for k in swept})}" if current else "a point"
        why = (str(err).strip().splitlines() or [""])[0]
        done = sum(f.exists() for f in files)
        raise runner.StudyError(f"sweep {study}: {where} failed: {type(err).__name__}: {why}; {done} of {len(points)} "
                                f"points done, kept in {point_dir}") from None
    bar.close()
    return combine(study, swept, points, files, out_dir / f"{study}.nc", command=command)


def _reusable(path: Path, digest_hex: str) -> bool:
    """Whether a point's file holds that point: it exists and records the full digest it is named by."""
    return path.exists() and io.stored_digest(path) == digest_hex


def _effective(study: str, params: dict) -> dict:
    from xr3model.study import registry as study_layer
    return study_layer.effective_parameters(study, params)


def point_name(point: dict, digest_hex: str) -> str:
    """``<swept values>__<digest>.nc``: the values for the reader, the digest of every input for the cache."""
    readable = re.sub(r"[^A-Za-z0-9._=+-]", "_", _key(point))[:120]
    return f"{readable}__{digest_hex[:32]}.nc"


def _cli_text(value) -> str:
    """A setting as ``xr3 sweep -p NAME TEXT`` reads it back: text as it is, anything else as a Python literal."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    elif isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        return repr([v.item() if isinstance(v, np.generic) else v for v in value])
    return repr(value)


def command_line(study: str, settings: dict, out_dir: Path | None = None) -> str:
    """The shell command that reruns this sweep (every word quoted with :func:`shlex.quote`)."""
    words = ["xr3", "sweep", study]
    for name, value in settings.items():
        words += ["-p", name, _cli_text(value)]
    if out_dir is not None:
        words += ["--out", str(out_dir)]
    return " ".join(shlex.quote(w) for w in words)


def _connect(scheduler: str, timeout: float):
    """A ``distributed.Client`` of ``scheduler``, or a one-line StudyError within ``timeout`` seconds."""
    try:
        from distributed import Client
    except ImportError:
        lock = runner.ROOT / "environment-lock.txt"
        locked = lock.exists() and re.search(r"^distributed==", lock.read_text(), re.M)
        raise runner.StudyError(f"--scheduler {scheduler}: the dask 'distributed' package is not installed"
                                + (" (it is in environment-lock.txt: run scripts/setup-env)" if locked
                                   else " and not in environment-lock.txt")) from None
    import logging
    quiet = [logging.getLogger(n) for n in ("distributed", "distributed.client", "distributed.comm")]
    levels = [lg.level for lg in quiet]
    for lg in quiet:
        lg.setLevel(logging.CRITICAL)
    try:
        return Client(scheduler, timeout=timeout)
    except Exception as err:                     # OSError/TimeoutError for no scheduler, ValueError/TypeError for a bad address
        why = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        raise runner.StudyError(f"cannot reach the dask scheduler at {scheduler}: {why}") from None
    finally:
        for lg, level in zip(quiet, levels):
            lg.setLevel(level)


def _bar(total: int, done: int, study: str, progress: bool):
    from tqdm import tqdm
    return tqdm(total=total, initial=done, desc=f"sweep {study}", unit="point", disable=not progress)


def combine(study: str, swept: list[str], points: list[dict], files: list, target: Path,
            command: str | None = None) -> Path:
    """Stack the point datasets (``files[i]`` holds ``points[i]``) along the swept parameters (each becomes a
    dimension); ``command`` is the shell command that reruns the sweep."""
    parts = []
    for pt, path in zip(points, files):
        ds = io.open_dataset(path)
        # a swept parameter that is already a dimension of the study (trim_table's speed_kts), or that io has
        # no long_name/units for (time_validation's trim_method), becomes sweep_<name>
        parts.append(ds.expand_dims({(f"sweep_{k}" if k in ds.variables or io._attrs(k) is None else k): [v]
                                     for k, v in pt.items()}))
    combined = xr.combine_by_coords(parts, combine_attrs="drop_conflicts")
    combined.attrs.update(sweep_study=study, sweep_dims=",".join(swept), sweep_points=len(points))
    if command:
        combined.attrs["command"] = command
    return io.write_netcdf(io.annotate(combined), target)
