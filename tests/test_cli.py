"""The xr3 command: JSON trim, one-line errors with a non-zero exit and no traceback.

One test runs the installed entry point in its own process; the others call ``cli.main`` in this one (the same
code, without 2 s of interpreter start and imports each): an exception it does not turn into a one-line error
would fail them as a traceback would."""

import json
import subprocess
import sys

import pytest

from xr3model.pipeline import cli
from xr3model.thesis import statements


def xr3(*args):
    return subprocess.run([sys.executable, "-m", "xr3model.pipeline.cli", *args], capture_output=True, text=True, timeout=120)


def main(capsys, *args):
    """(exit code, stdout, stderr) of ``xr3 args`` run in this process."""
    try:
        code = cli.main(list(args))
    except SystemExit as exit_:                          # argparse's own errors
        code = exit_.code
    out = capsys.readouterr()
    return code, out.out, out.err


def test_trim_json_is_one_object_with_the_thesis_pressure():
    out = xr3("trim", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)                                     # exactly one JSON document
    assert {"pbbar_lbf_ft2", "draft_in", "theta_deg", "mb_slug", "residual_force_lbf",
            "residual_moment_ft_lbf", "eigenvalues", "modes"} <= set(data)
    assert data["pbbar_lbf_ft2"] == pytest.approx(statements.TRIM_TABLE_LINEAR["pbbar_lbf_ft2"].value, abs=0.01)
    assert abs(data["residual_force_lbf"]) < 1e-6 and abs(data["residual_moment_ft_lbf"]) < 1e-6
    assert len(data["eigenvalues"]) == 5 and all(len(e) == 2 for e in data["eigenvalues"])
    assert {m["name"] for m in data["modes"]} == {"heave-pressure", "pitch", "real"}
    assert all({"name", "omega_n_rad_s", "zeta"} <= set(m) for m in data["modes"])


def test_trim_options_reach_the_model(capsys):
    slow, fast = (json.loads(main(capsys, "trim", "--json", "--speed-kts", v)[1]) for v in ("10", "30"))
    pitch = lambda d: next(m["omega_n_rad_s"] for m in d["modes"] if m["name"] == "pitch")
    assert pitch(slow) < pitch(fast)                                   # planing stiffens pitch with speed
    assert json.loads(main(capsys, "trim", "--json", "--method", "thesis")[1])["method"] == "thesis"


@pytest.mark.parametrize("args, words, code", [
    (["trim", "--weight-lbf", "-5"], "weight_lbf=-5.0 is out of range", 2),
    (["trim", "--weight-lbf", "abc"], "invalid float value: 'abc'", 2),
    (["trim", "--speed-kts", "nan"], "speed_kts=nan is not finite", 2),
    (["trim", "--xcg-ft", "11"], "xcg_ft=11.0 is off the hull", 2),
    (["trim", "--wieght-lbf", "6000"], "unrecognized arguments", 2),
    (["trim", "--weight-lbf", "19000"], "cushion cannot lift", 1),
    (["studies", "run", "no_such_study"], "unknown study 'no_such_study'", 2),
    (["studies", "run", "trim_table", "-p", "weight", "6000"], "has no parameter 'weight'", 2),
    (["frobnicate"], "invalid choice", 2),
])
def test_bad_arguments_give_one_line_and_an_exit_code(capsys, args, words, code):
    got, _, err = main(capsys, *args)
    assert got == code
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and "Traceback" not in err
