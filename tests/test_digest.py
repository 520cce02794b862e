"""xr3model.study.digest: a content hash of every input of a study run (parameters, notebook, package source, lock)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from xr3model.study import digest
from xr3model.pipeline import runner

from xr3model.paths import LOCK, PACKAGE_DIR


@pytest.fixture(scope="module")
def tv():
    """time_validation's source digest and notebook defaults, computed once."""
    return digest.source_digest("time_validation"), digest.notebook_defaults("time_validation")


def _nudge(value):
    """The value changed as little as the parameter's type allows: floats in the 12th significant digit."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return value + 1
    if isinstance(value, float):
        return value * (1 + 1e-11) if value else 1e-300
    if isinstance(value, str):
        return value + "x"
    if isinstance(value, list):
        return [_nudge(value[0])] + value[1:]
    raise AssertionError(f"no nudge for {value!r}")


def test_every_parameter_counts_to_full_precision(tv):
    source, defaults = tv
    base = digest.study_digest("time_validation", {}, defaults=defaults, source=source)
    assert base == digest.study_digest("time_validation", dict(defaults), source=source)   # defaults merged
    for name, value in defaults.items():
        changed = digest.study_digest("time_validation", {name: _nudge(value)}, defaults=defaults, source=source)
        if name in digest.LOCATION_PARAMS:
            assert changed == base, name                     # where the run writes is not an input
        else:
            assert changed != base, name
    assert digest.study_digest("time_validation", {"weight_lbf": 6500.00000001}, defaults=defaults,
                               source=source) != base        # 12 significant digits
    # a value equal to its default, given explicitly, in another type of number, or not at all: one digest
    assert digest.study_digest("time_validation", {"wstep_lbf": 100}, defaults=defaults, source=source) == base
    assert digest.study_digest("time_validation", {"speed_kts": 20.0}, defaults=defaults, source=source) == base
    with pytest.raises(TypeError, match="weight_lbf"):
        digest.study_digest("time_validation", {"weight_lbf": object()}, source=source)


def test_canonical_form():
    assert digest.canonical(0.1) == ["num", "0.1"] and digest.canonical(1e-300) == ["num", "1e-300"]
    assert digest.canonical(100.0) == digest.canonical(100) == ["num", "100"]
    assert digest.canonical(True) != digest.canonical(1)
    assert digest.canonical([1.5, "a"]) == digest.canonical((1.5, "a")) == ["list", [["num", "1.5"], ["str", "a"]]]
    assert digest.canonical({"b": 1, "a": 2}) == ["dict", [["a", ["num", "2"]], ["b", ["num", "1"]]]]


def test_same_inputs_same_digest_in_another_process():
    params = {"speed_kts": 12.345678901234, "speeds_kts": [10.0, 20.0], "n_frequencies": 50}
    code = "import json, sys; from xr3model.study import digest; print(digest.study_digest('bode_ahead', json.loads(sys.argv[1])))"
    seed = "1" if os.environ.get("PYTHONHASHSEED") != "1" else "2"           # another process, another hash seed
    out = subprocess.run([sys.executable, "-c", code, json.dumps(params)], capture_output=True, text=True,
                         timeout=120, env={**os.environ, "PYTHONHASHSEED": seed})
    here = digest.study_digest("bode_ahead", params)
    assert out.stdout.strip() == here, out.stderr
    assert len(here) == 64 and int(here, 16) >= 0


@pytest.fixture
def tree(tmp_path):
    """A copy of the project tree (package, studies, lock) to change without touching the real files."""
    shutil.copytree(PACKAGE_DIR, tmp_path / "xr3model", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(runner.STUDIES, tmp_path / "studies")
    shutil.copyfile(LOCK, tmp_path / "environment-lock.txt")
    return tmp_path


def test_a_module_in_the_closure_counts_and_one_outside_does_not(tree):
    closure = digest.module_closure("bode_ahead", root=tree)
    assert "xr3model.frequency.response" in closure and "xr3model.pipeline.cli" not in closure
    params = {"speed_kts": 20.0}
    base = digest.study_digest("bode_ahead", params, root=tree)

    def changed(path: Path, text: str) -> bool:
        before = path.read_bytes()
        path.write_bytes(before + text.encode())
        try:
            return digest.study_digest("bode_ahead", params, root=tree) != base
        finally:
            path.write_bytes(before)

    assert changed(tree / "xr3model" / "frequency" / "response.py", "\n# touched\n")
    assert changed(tree / "xr3model" / "__init__.py", "\n# touched\n")          # runs on any import
    assert not changed(tree / "xr3model" / "pipeline" / "cli.py", "\n# touched\n")
    assert not changed(tree / "xr3model" / "pipeline" / "sweeps.py", "\n# touched\n")
    assert changed(tree / "environment-lock.txt", "\n# touched\n")
    assert changed(tree / "xr3model" / "data" / "loads_and_motions_step.csv", "\n")   # thesis.py reads it
    assert digest.study_digest("bode_ahead", params, root=tree) == base

    # outputs and execution counts of the notebook do not count; a cell's source does
    nb_path = tree / "studies" / "bode_ahead.ipynb"
    nb = json.loads(nb_path.read_text())
    code = next(c for c in nb["cells"] if c["cell_type"] == "code")
    code["outputs"], code["execution_count"] = [{"output_type": "stream", "name": "stdout", "text": "x"}], 7
    nb_path.write_text(json.dumps(nb))
    assert digest.study_digest("bode_ahead", params, root=tree) == base
    code["source"] = ["x = 1\n"] + list(code["source"])
    nb_path.write_text(json.dumps(nb))
    assert digest.study_digest("bode_ahead", params, root=tree) != base


def test_a_chapter_module_joins_the_closure(tree):
    chapters = tree / "xr3model" / "study" / "chapters"
    (chapters / "wavelength_nulls.py").write_text("from ...nonlinear.gapping import GapState\n")
    closure = digest.module_closure("wavelength_nulls", root=tree)
    assert {"xr3model.study.chapters", "xr3model.study.chapters.wavelength_nulls", "xr3model.nonlinear.gapping"} <= set(closure)


@pytest.mark.parametrize("study", ["bode_ahead", "bode_cross", "bode_following", "wavelength_nulls"])
def test_frequency_response_studies_need_the_response_and_not_the_gapping(study):
    closure = digest.module_closure(study)
    # the linear frequency response (response.py); the nonlinear gapping model is describing_function's
    assert "xr3model.frequency.response" in closure and "xr3model.model.linear" in closure
    assert "xr3model.nonlinear.gapping" not in closure and "xr3model.nonlinear.regular_waves" not in closure
    assert not {"xr3model.pipeline.cli", "xr3model.pipeline.sweeps"} & set(closure)
    assert "xr3model.nonlinear.gapping" in digest.module_closure("describing_function")
