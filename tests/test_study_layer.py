"""The study layer: generated parameters cells, checked settings, re-runnable provenance."""

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import papermill
import pytest

from xr3model.study import io, registry
from xr3model.pipeline import runner
from xr3model.params import field_names

ROOT = Path(__file__).resolve().parents[1]


def test_every_parameters_cell_is_what_the_package_generates():
    assert registry.sync_parameters(ROOT / "studies", write=False) == []


@pytest.mark.parametrize("name", registry.ORDER)
def test_papermill_documents_every_parameter_with_type_and_unit(name):
    found = papermill.inspect_notebook(str(ROOT / "studies" / f"{name}.ipynb"))
    assert list(found) == registry.parameter_names(name)
    for pname, info in found.items():
        assert info["inferred_type_name"] in ("float", "int", "str", "list"), (pname, info)
        assert pname == "results_dir" or info["help"].startswith("["), (pname, info["help"])


def test_a_changed_default_reaches_the_generated_cell(monkeypatch):
    from xr3model.study.chapters import bode_ahead
    cell = registry.parameters_cell("bode_ahead")
    assert "n_frequencies: int = 1000  #" in cell and "speed_kts: float = 20.0  # [kt]" in cell
    monkeypatch.setattr(bode_ahead, "CRAFT", {"speed_kts": 25.0}, raising=False)
    assert "speed_kts: float = 25.0  # [kt]" in registry.parameters_cell("bode_ahead")


def test_pitch_spectra_runs_at_the_trial_speed():
    assert registry.craft_defaults("pitch_spectra").speed_kts == 15.0       # ch. VI: 15 kts
    assert "speed_kts: float = 15.0" in registry.parameters_cell("pitch_spectra")


@pytest.mark.parametrize("name, values, words", [
    ("bode_ahead", {"n_frequencies": 0}, "n_frequencies=0 is out of range: valid is [2, 1e+06] 1"),
    ("bode_ahead", {"omega_e_min": 30.0}, "omega_e_min=30.0 must be below omega_e_max=25.0"),
    ("bode_ahead", {"speeds_kts": [10.0, "fast"]}, "speeds_kts[1]='fast' must be a real number in [0, 60] kt"),
    ("bode_ahead", {"speeds_kts": [20.0, 10.0]}, "speeds_kts=[20.0, 10.0] must be strictly increasing"),
    ("trim_table", {"sweep_weights_lbf": "abc"}, "sweep_weights_lbf='abc' must be a list of real numbers"),
    ("time_validation", {"trim_method": "newton"}, "trim_method='newton': valid are 'root', 'thesis'"),
    ("time_validation", {"dt_s": 4.0}, "dt_s=4.0 must not exceed t_end_s=3.0"),
    ("describing_function", {"max_periods": 2.5}, "max_periods=2.5 must be an integer"),
    ("root_locus", {"speed_step_kts": 0.0}, "speed_step_kts=0.0 is out of range"),
    ("time_validation", {"weight": 6000}, "has no parameter 'weight'"),
])
def test_bad_settings_are_refused_naming_the_parameter(name, values, words):
    with pytest.raises(ValueError) as err:
        registry.resolve(name, values)
    assert words in str(err.value)
    assert "\n" not in str(err.value)


def test_a_single_value_stands_for_a_list_of_one():
    _, settings, _ = registry.resolve("bode_ahead", {"speeds_kts": 20})
    assert settings.speeds_kts == [20.0]


def test_bad_settings_stop_the_run_before_anything_is_written(tmp_path):
    with pytest.raises(runner.StudyError, match="n_frequencies=0 is out of range"):
        runner.run("bode_ahead", {"n_frequencies": 0}, output=tmp_path / "out.ipynb", results_dir=tmp_path / "results")
    assert not (tmp_path / "results").exists() and not list(tmp_path.iterdir())


def test_the_command_attribute_reruns_verbatim_to_the_same_bytes(tmp_path):
    """A list-valued parameter included: the dataset written by the notebook's one call, made here in this
    process, names a command; run as written, by a shell, through papermill, it rewrites the identical file."""
    first = tmp_path / "first"
    registry.from_notebook("trim_table", {"speed_max_kts": 20.0, "speed_step_kts": 10.0,
                                       "sweep_weights_lbf": [6000.0, 6500.0], "results_dir": str(first)})
    command = io.open_dataset(first / "trim_table.nc").attrs["command"]
    assert "-p sweep_weights_lbf '[6000.0, 6500.0]'" in command
    second = tmp_path / "second"
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
           "XR3_RESULTS": str(second), "XR3_CHAPTERS": str(second / "chapters")}
    out = subprocess.run(["bash", "-c", command], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert (second / "trim_table.nc").read_bytes() == (first / "trim_table.nc").read_bytes()


def test_craft_parameters_come_back_from_a_dataset(tmp_path):
    ds = registry.run("time_validation", {"t_end_s": 0.3, "dt_s": 0.1, "weight_lbf": 6400.0, "n_fans": 6})
    path = io.write_netcdf(ds, tmp_path / "tv.nc")
    p = io.craft_params(io.open_dataset(path))
    assert p.weight_lbf == 6400.0 and p.n_fans == 6 and isinstance(p.n_fans, int)
    assert set(p.as_dict()) == set(field_names())


def test_the_gathering_pages_need_no_craft():
    assert registry.parameter_names("claims") == ["results_dir"]


# --- nothing half-written, nothing silently ignored (issue 14, items 3 and 7) ----------------------------
def test_a_failed_run_keeps_the_previous_chapter_and_the_book_refuses_it(short_chapter, tmp_path, monkeypatch):
    chapters, results = tmp_path / "chapters", tmp_path / "results"
    chapters.mkdir()
    good = Path(shutil.copy(short_chapter[0], chapters / "time_validation.ipynb"))
    before = good.read_bytes()
    # a value the settings accept but the physics refuses: the run fails inside the notebook
    with pytest.raises(runner.StudyError, match="failed: .*wstep_lbf"):
        runner.run("time_validation", {"t_end_s": 0.3, "dt_s": 0.1, "wstep_lbf": 7000.0},
                   output=chapters / "time_validation.ipynb", results_dir=results)
    assert good.read_bytes() == before                                   # not replaced by the failed run
    assert not [p for p in chapters.iterdir() if p.name.endswith(".partial.ipynb")]
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "available", lambda: ["time_validation"])
    with pytest.raises(runner.StudyError, match="the last run of time_validation failed"):
        runner.build_book()


def test_the_studies_started_first_are_studies_and_not_gathering_pages():
    assert set(runner.LONGEST) <= set(runner.available()) - set(runner.GATHERING)
    assert len(set(runner.LONGEST)) == len(runner.LONGEST)


def test_the_book_checks_every_chapter_it_is_not_told_is_current(tmp_path, monkeypatch):
    """``build_book(current)``: the studies the main job has just run or found current are not checked again;
    every other one is, and a stale one stops the build before it starts."""
    chapters = tmp_path / "chapters"
    chapters.mkdir()
    for name in ("time_validation", "trim_table"):
        (chapters / f"{name}.ipynb").write_text("{}")
    checked = []
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "available", lambda: ["time_validation", "trim_table"])
    monkeypatch.setattr(runner, "is_current", lambda s, chapter: checked.append(s) or False)
    with pytest.raises(runner.StudyError, match=r"stale chapters .*: trim_table;"):
        runner.build_book(current={"time_validation"})
    assert checked == ["trim_table"]
    checked.clear()
    with pytest.raises(runner.StudyError, match=r"stale chapters .*: time_validation, trim_table;"):
        runner.build_book()
    assert checked == ["time_validation", "trim_table"]


def test_a_chapter_made_from_other_inputs_is_stale(short_chapter, tmp_path):
    """The results_dir parameter is honoured (the dataset is there), and a chapter is current only for the
    inputs it was made from."""
    made, results = short_chapter
    assert (results / "time_validation.nc").exists()
    nb = Path(shutil.copy(made, tmp_path / "time_validation.ipynb"))
    assert runner.is_current("time_validation", nb)
    import nbformat
    book = nbformat.read(nb, as_version=4)
    book.metadata["xr3"]["parameters"]["t_end_s"] = 0.4                  # as if run with other inputs
    nbformat.write(book, nb)
    assert not runner.is_current("time_validation", nb)
    assert not runner.is_current("trim_table", nb)                        # another study's chapter


def test_a_killed_run_leaves_no_half_executed_chapter(tmp_path):
    """SIGKILL of the runner in the middle of a study: the chapter in place is the previous one or none, and the
    next run (``runner.run`` calls ``_sweep_partials`` first) clears the scratch notebook and kernel sockets."""
    import signal
    import time
    chapters = tmp_path / "chapters"
    code = ("from pathlib import Path; from xr3model.pipeline import runner; "
            f"runner.run('time_validation', {{'t_end_s': 60.0, 'dt_s': 0.05}}, output=Path({str(chapters / 'tv.ipynb')!r}), "
            f"results_dir=Path({str(tmp_path / 'results')!r}))")
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True)
    sockets = lambda: list(Path(tempfile.gettempdir()).glob(f"xr3-kernel-{proc.pid}-*"))
    try:
        deadline = time.time() + 120                                     # the kernel has started and is computing
        while time.time() < deadline and not any(Path(s, "kernel.log").exists() for s in sockets()):
            time.sleep(0.1)
        time.sleep(1.0)
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert not (chapters / "tv.ipynb").exists()
    assert not (tmp_path / "results" / "time_validation.nc").exists()
    # the killed runner's debris is in its own temporary folder, not in the chapters folder (issue 27, item 7)
    assert sockets() and not list(chapters.iterdir())
    runner._sweep_partials(chapters)                                     # what the next run does first
    assert not sockets()


def test_an_unwritable_results_folder_is_one_line_before_running(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    with pytest.raises(runner.StudyError) as err:
        runner.run("time_validation", {}, output=tmp_path / "tv.ipynb", results_dir=blocker / "results")
    assert "results_dir=" in str(err.value) and "cannot be written" in str(err.value) and "\n" not in str(err.value)


def test_the_claims_page_without_inputs_says_what_to_do(tmp_path):
    with pytest.raises(FileNotFoundError, match="run the studies first"):
        registry.run("claims", {"results_dir": str(tmp_path)})


_MAIN_JOB = """
import json, sys
from xr3model.pipeline import runner
runner.available = lambda: ["wavelength_nulls", "bode_following"]
done = runner.run_all(log=lambda line: None, jobs=int(sys.argv[1]))
print(json.dumps({name: how for name, how, _ in done}))
"""


def test_the_main_job_reruns_exactly_the_studies_whose_inputs_changed(tmp_path):
    """``xr3 all``'s loop on two cheap studies in a scratch checkout (XR3_ROOT): both run (two at a time),
    then both are reused, then a changed notebook reruns that study alone."""
    import nbformat
    root = tmp_path / "root"
    (root / "studies").mkdir(parents=True)
    for name in ("wavelength_nulls", "bode_following"):
        shutil.copy(ROOT / "studies" / f"{name}.ipynb", root / "studies")
    env = {**os.environ, "XR3_ROOT": str(root), "XR3_CHAPTERS": str(tmp_path / "chapters"),
           "XR3_RESULTS": str(tmp_path / "results")}

    def main_job(jobs=2):
        out = subprocess.run([sys.executable, "-c", _MAIN_JOB, str(jobs)], env=env, capture_output=True, text=True,
                             cwd=tmp_path)
        assert out.returncode == 0, out.stderr[-3000:]
        return __import__("json").loads(out.stdout.splitlines()[-1])

    assert main_job() == {"wavelength_nulls": "ran", "bode_following": "ran"}
    assert main_job() == {"wavelength_nulls": "reused", "bode_following": "reused"}
    path = root / "studies" / "bode_following.ipynb"
    nb = nbformat.read(path, as_version=4)
    nb.cells.append(nbformat.v4.new_markdown_cell("A sentence added to the prose."))
    nbformat.write(nb, path)
    assert main_job(jobs=1) == {"wavelength_nulls": "reused", "bode_following": "ran"}
