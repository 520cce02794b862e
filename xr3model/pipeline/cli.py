"""The ``xr3`` command: trim the craft, run the studies, build the book.

    xr3 trim [--speed-kts 20 --weight-lbf 6500 …] [--method root|thesis] [--json]
    xr3 studies list
    xr3 studies sync [--check]  regenerate the notebooks' parameters cells
    xr3 studies run [NAME …] [-p NAME VALUE …]
    xr3 sweep STUDY -p NAME 10,20,30 -p NAME 6000:7000:5 [--workers 2 | --scheduler ADDRESS]
    xr3 claims [table --results DIR | sensitivity [--params FILE --out FILE]]   the claims on a folder of datasets; the alternatives
    xr3 book
    xr3 all [--force]          every study whose inputs changed (thesis defaults), then the book

Bad arguments give a one-line error and exit status 2, before anything is written; a failed computation exits
1; a Ctrl-C (or SIGTERM) stops the command within seconds with one line saying what is finished and what is as it
was, and exits 130.
"""

from __future__ import annotations

import argparse
import ast
import json
import sys
from pathlib import Path

from xr3model.pipeline import runner
from xr3model.study import registry
from xr3model.model.linear import linearize
from xr3model.params import CraftParams, describe, field_names
from xr3model.model.trim import TrimError, trim


class _Parser(argparse.ArgumentParser):
    def error(self, message):                     # one line, no usage dump
        raise SystemExit(_fail(f"{self.prog}: {message}", 2))


def _fail(message: str, code: int) -> int:
    print(f"error: {message}", file=sys.stderr)
    return code


def _value(text: str, name: str = "the value"):
    """A -p value: a Python literal (number, list, quoted string), else the text itself.  ``20,30`` (a tuple to
    Python) is the list [20, 30]; a set, which has no order, is refused in one line."""
    try:
        value = ast.literal_eval(text)
    except (ValueError, SyntaxError, MemoryError, RecursionError):
        return text
    if isinstance(value, tuple):
        return list(value)
    if isinstance(value, (set, frozenset, dict)):
        kind = "a set has no order" if not isinstance(value, dict) else "a dict is no list"
        raise runner.ParameterError(f"-p {name} {text}: {kind}; give a list, e.g. "
                                    f"'[{', '.join(map(repr, sorted(value, key=repr)))}]'")
    return value


def _trim(args) -> int:
    values = {name: getattr(args, name) for name in field_names() if getattr(args, name) is not None}
    p = CraftParams(**values)
    op = trim(p, args.method)
    lm = linearize(op)
    ev = lm.eigenvalues()
    out = dict(pbbar_lbf_ft2=op.pbbar_lbf_ft2, draft_in=op.draft_in, theta_deg=op.theta_deg, mb_slug=op.mb_slug,
               residual_force_lbf=op.residual_force_lbf, residual_moment_ft_lbf=op.residual_moment_ft_lbf,
               method=op.method, eigenvalues=[[float(l.real), float(l.imag)] for l in ev],
               modes=[dict(name=m.name, omega_n_rad_s=float(m.omega_n_rad_s), zeta=float(m.zeta)) for m in lm.modes()])
    if args.json:
        print(json.dumps(out))
        return 0
    print(f"XR-3 trim at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts ({op.method})")
    print(f"  P̄b   {op.pbbar_lbf_ft2:10.4f} lbf/ft²")
    print(f"  draft {op.draft_in:10.4f} in")
    print(f"  θ     {op.theta_deg:10.4f} deg")
    print(f"  Mb    {op.mb_slug:10.5f} slug")
    print(f"  residuals {op.residual_force_lbf:.2e} lbf, {op.residual_moment_ft_lbf:.2e} ft lbf")
    print("  modes:")
    for m in lm.modes():
        print(f"    {m.name:15s} λ = {m.eigenvalue.real:9.4f} {m.eigenvalue.imag:+9.4f}j   "
              f"ωn = {m.omega_n_rad_s:8.4f} rad/s   ζ = {m.zeta:+.4f}")
    return 0


def _shown(path: Path) -> str:
    """A path as the user should see it: relative to the working folder when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _once(pairs) -> list:
    """The ``-p NAME VALUE`` pairs, or a ParameterError for a name given twice (the last would silently win)."""
    seen = {}
    for name, value in pairs:
        if name in seen:
            raise runner.ParameterError(f"-p {name} is given twice ({seen[name]!r} and {value!r}): give each "
                                        "parameter once")
        seen[name] = value
    return list(pairs)


def _studies_run(args) -> int:
    names = args.names or runner.available()
    params = {name: _value(value, name) for name, value in _once(args.p)}
    # every study named gets every -p; with none named (all of them), a gathering page gets only results_dir
    given = {name: params if args.names or name not in runner.GATHERING else
             {k: v for k, v in params.items() if k == "results_dir"} for name in names}
    for name in names:                            # every study's parameters checked before the first one runs
        runner.check(name, given[name], folders=False)
    for i, name in enumerate(names):
        try:
            out = runner.run(name, given[name])
        except runner.Interrupted as err:
            finished = f"; finished before it: {', '.join(names[:i])}" if i else ""
            raise runner.Interrupted(f"{err}{finished}") from None
        print(f"{name}: {_shown(out)}")
    return 0


def _studies_list(args) -> int:
    for name in runner.available():
        print(f"{name}:")
        for row in runner.parameters(name):
            unit = f" [{row['unit']}]" if row["unit"] else ""
            print(f"  {row['name']} = {row['default']!r}{unit}  {row['doc']}")
    return 0


def _studies_sync(args) -> int:
    changed = registry.sync_parameters(runner.STUDIES, write=not args.check)
    if args.check and changed:
        return _fail(f"parameters cells differ from the package's declarations: {', '.join(changed)} "
                     "(run `xr3 studies sync`)", 1)
    print(f"parameters cells {'to regenerate' if args.check else 'regenerated'}: {', '.join(changed) or 'none'}")
    return 0


def _sweep(args) -> int:
    from xr3model.pipeline import sweeps
    settings = {}
    for name, value in _once(args.p):
        literal = value.strip().startswith(("[", "'", '"'))
        settings[name] = value if ("," in value or ":" in value) and not literal else _value(value, name)
    out = sweeps.sweep(args.study, settings, out_dir=args.out, workers=args.workers, scheduler=args.scheduler)
    print(f"sweep {args.study}: {out}")
    return 0


def _claims(args) -> int:
    if args.action == "sensitivity":
        params = {} if args.params is None else _params_file(args.params)
        if args.params is not None and args.out is None:
            raise runner.ParameterError("xr3 claims sensitivity --params FILE: give --out FILE too (the package's table "
                                        "is the one for the book's run, the thesis defaults)")
        if args.out is not None:
            runner.writable(Path(args.out).resolve().parent, "--out")
        from xr3model.study.sensitivity import write_sensitivity
        print(f"sensitivity: {_shown(write_sensitivity(params, args.out))}")
    else:
        if not Path(args.results).is_dir():
            raise runner.ParameterError(f"--results {_shown(args.results)}: "
                                        f"{'not a folder' if Path(args.results).exists() else 'no such folder'}; "
                                        "give the folder of the studies' datasets (results, or tests/golden)")
        from xr3model.study.claims_table import evaluate
        from xr3model.thesis.checks import headline
        print(headline(evaluate(args.results)))
    return 0


def _params_file(path: Path) -> dict:
    """The ``--params`` JSON of ``xr3 claims sensitivity``: {study: {name: value}}, every name and value checked
    (:func:`runner.check`), or a one-line ParameterError, before anything runs."""
    try:
        params = json.loads(Path(path).read_text())
    except OSError as err:
        raise runner.ParameterError(f"--params {_shown(path)} cannot be read: {err.strerror or err}") from None
    except (UnicodeDecodeError, ValueError) as err:
        raise runner.ParameterError(f"--params {_shown(path)} is not JSON: {err}") from None
    if isinstance(params, dict):                  # "_comment" and the like: notes, not studies
        params = {k: v for k, v in params.items() if not str(k).startswith("_")}
    if not isinstance(params, dict) or not all(isinstance(v, dict) for v in params.values()):
        raise runner.ParameterError(f"--params {_shown(path)} must be a JSON object of studies, each an object of "
                                    'parameters, e.g. {"trim_table": {"weight_lbf": 7000}}')
    for study, values in params.items():
        runner.check(study, values, folders=False)
    return params


def _book(args, current=()) -> int:
    import time
    start = time.perf_counter()
    runner.build_book(current)
    print(f"{'book':22s} built in {time.perf_counter() - start:6.1f} s: {_shown(runner.BOOK / '_build' / 'html' / 'index.html')}")
    return 0


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number >= 1")
    return value


def _all(args) -> int:
    done = runner.run_all(force=args.force, jobs=args.jobs)
    return _book(args, current={study for study, _, _ in done})


def parser() -> argparse.ArgumentParser:
    top = _Parser(prog="xr3", description="XR-3 heave-pitch model (McIntyre 1977)")
    sub = top.add_subparsers(dest="command", required=True, parser_class=_Parser)
    t = sub.add_parser("trim", help="trim the craft and print its modes")
    for name in field_names():
        d = describe(name)
        t.add_argument("--" + name.replace("_", "-"), dest=name, type=int if d["integer"] else float,
                       metavar="X", help=f"{d['doc']} [{d['unit']}] (default {d['default']})")
    t.add_argument("--method", choices=("root", "thesis"), default="root",
                   help="root finder to 1e-6, or the thesis's own 250-iteration loop")
    t.add_argument("--json", action="store_true", help="print one JSON object")
    t.set_defaults(func=_trim)
    s = sub.add_parser("studies", help="run the studies through papermill").add_subparsers(
        dest="action", required=True, parser_class=_Parser)
    r = s.add_parser("run", help="execute studies (all when none is named)")
    r.add_argument("names", nargs="*", metavar="NAME")
    r.add_argument("-p", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                   help="set a study parameter")
    r.set_defaults(func=_studies_run)
    s.add_parser("list", help="studies and their parameters").set_defaults(func=_studies_list)
    y = s.add_parser("sync", help="regenerate the notebooks' parameters cells from the package")
    y.add_argument("--check", action="store_true", help="only report cells that differ (exit 1 if any)")
    y.set_defaults(func=_studies_sync)
    w = sub.add_parser("sweep", help="run a study over a grid of parameters and combine the datasets")
    w.add_argument("study")
    w.add_argument("-p", nargs=2, action="append", default=[], metavar=("NAME", "VALUES"),
                   help="a,b,c lists values; start:stop:n gives n values; a single value is held fixed")
    w.add_argument("--workers", type=_positive_int, default=2, help="local worker processes (default 2)")
    w.add_argument("--scheduler", default=None, metavar="ADDRESS", help="run on a dask.distributed scheduler instead")
    w.add_argument("--out", type=Path, default=None, metavar="DIR", help="folder of the sweep (default results/sweeps)")
    w.set_defaults(func=_sweep)
    c = sub.add_parser("claims", help="the thesis's claims on a folder of study datasets; the alternative readings")
    c.add_argument("action", nargs="?", default="table", choices=("table", "sensitivity"),
                   help="table: print the counts of the claims on the datasets of --results; sensitivity: re-run the "
                   "studies at every alternative reading at the thesis defaults (the book's run) and store "
                   "xr3model/data/claims_sensitivity.csv")
    c.add_argument("--results", type=Path, default=Path("results"), metavar="DIR",
                   help="folder of the studies' datasets <study>.nc (default results; tests/golden for the golden ones)")
    c.add_argument("--params", type=Path, default=None, metavar="FILE",
                   help="sensitivity: a JSON of per-study parameters (default: the thesis defaults, the book's run, "
                   "stored in the package; with --params, also --out)")
    c.add_argument("--out", type=Path, default=None, metavar="FILE",
                   help="sensitivity: where to write the table (default: the package's, for the defaults)")
    c.set_defaults(func=_claims)
    sub.add_parser("book", help="build the book from the executed studies").set_defaults(func=_book)
    a = sub.add_parser("all", help="every study with the thesis defaults (those whose inputs changed), then the book")
    a.add_argument("--force", action="store_true", help="rerun every study, changed or not")
    a.add_argument("--jobs", type=_positive_int, default=2, metavar="N",
                   help="studies run at the same time (default 2, one per core of the machine it was timed on)")
    a.set_defaults(func=_all)
    return top


def _terminate(signum, frame):
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    import signal
    import threading
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _terminate)       # a SIGTERM stops as a Ctrl-C does
    try:
        if args.command in ("studies", "sweep", "book", "all") and not runner.STUDIES.is_dir():
            import os
            where = f"XR3_ROOT={os.environ['XR3_ROOT']!r}" if os.environ.get("XR3_ROOT") else f"{str(runner.ROOT)!r}"
            raise runner.ParameterError(f"{where} holds no studies/ folder: valid is a checkout of this project")
        return args.func(args)
    except runner.Interrupted as err:
        return _fail(str(err), 130)
    except KeyboardInterrupt:
        return _fail(f"xr3 {args.command} interrupted", 130)
    except ValueError as err:                     # ParameterError included: bad input
        return _fail(str(err), 2)
    except (TrimError, runner.StudyError) as err:
        return _fail(str(err), 1)
    finally:
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, previous)


if __name__ == "__main__":
    sys.exit(main())
