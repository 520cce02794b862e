"""The ``xr3`` command: trim the craft, run the studies, build the book.

    xr3 trim [--speed-kts 20 --weight-lbf 6500 …] [--method root|thesis] [--json]
    xr3 studies list
    xr3 studies sync [--check]  regenerate the notebooks' parameters cells
    xr3 studies run [NAME …] [-p NAME VALUE …]
    xr3 sweep STUDY -p NAME 10,20,30 -p NAME 6000:7000:5 [--workers 2 | --scheduler ADDRESS]
    xr3 claims [table --results DIR | sensitivity --params FILE]   the claims on a folder of datasets; the alternatives
    xr3 book
    xr3 all [--force]          every study whose inputs changed (thesis defaults), then the book

Bad arguments give a one-line error and exit status 2; a failed computation exits 1.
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


def _value(text: str):
    """A -p value: a Python literal (number, list, quoted string), else the text itself."""
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return text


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


def _studies_run(args) -> int:
    names = args.names or runner.available()
    params = {name: _value(value) for name, value in args.p}
    for name in names:
        out = runner.run(name, params)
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
    for name, value in args.p:
        literal = value.strip().startswith(("[", "'", '"'))
        settings[name] = value if ("," in value or ":" in value) and not literal else _value(value)
    out = sweeps.sweep(args.study, settings, out_dir=args.out, workers=args.workers, scheduler=args.scheduler)
    print(f"sweep {args.study}: {out}")
    return 0


def _claims(args) -> int:
    if args.action == "sensitivity":
        from xr3model.study.sensitivity import write_sensitivity
        if args.params is None:
            raise SystemExit("xr3 claims sensitivity: --params FILE is required (a JSON of per-study parameters, "
                             "e.g. tests/golden/params.json)")
        print(f"sensitivity: {_shown(write_sensitivity(json.loads(args.params.read_text())))}")
    else:
        from xr3model.study.claims_table import evaluate
        from xr3model.thesis.evaluate import headline
        print(headline(evaluate(args.results)))
    return 0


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
                   "studies at every alternative reading with the parameters of --params and store "
                   "xr3model/data/claims_sensitivity.csv")
    c.add_argument("--results", type=Path, default=Path("results"), metavar="DIR",
                   help="folder of the studies' datasets <study>.nc (default results; tests/golden for the golden ones)")
    c.add_argument("--params", type=Path, default=None, metavar="FILE",
                   help="sensitivity: a JSON of per-study parameters (pass tests/golden/params.json)")
    c.set_defaults(func=_claims)
    sub.add_parser("book", help="build the book from the executed studies").set_defaults(func=_book)
    a = sub.add_parser("all", help="every study with the thesis defaults (those whose inputs changed), then the book")
    a.add_argument("--force", action="store_true", help="rerun every study, changed or not")
    a.add_argument("--jobs", type=_positive_int, default=2, metavar="N",
                   help="studies run at the same time (default 2, one per core of the machine it was timed on)")
    a.set_defaults(func=_all)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except ValueError as err:
        return _fail(str(err), 2)
    except (TrimError, runner.StudyError) as err:
        return _fail(str(err), 1)


if __name__ == "__main__":
    sys.exit(main())
