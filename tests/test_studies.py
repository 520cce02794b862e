"""Every study executed by papermill with small parameters, and the book built from the executed chapters."""

import shutil
import subprocess
import sys
from pathlib import Path

import papermill
import pytest
import xarray as xr

from xr3model import runner, thesis

ROOT = Path(__file__).resolve().parents[1]


def run_study(name, tmp_path, **params):
    out = tmp_path / "chapters" / f"{name}.ipynb"
    runner.run(name, params, output=out, results_dir=tmp_path / "results")
    return out, xr.open_dataset(tmp_path / "results" / f"{name}.nc")


def assert_annotated(ds):
    for name in list(ds.data_vars) + list(ds.coords):
        assert "units" in ds[name].attrs and ds[name].attrs["long_name"], name
    assert ds.attrs["param_weight_lbf"] > 0 and ds.attrs["git_commit"]


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("studies")
    trim_nb, trim_ds = run_study("trim_table", tmp, speed_min_kts=0.0, speed_max_kts=30.0, speed_step_kts=10.0,
                                 sweep_weights_lbf=[6500.0])
    time_nb, time_ds = run_study("time_validation", tmp, t_end_s=1.0)
    datasets = {"trim_table": trim_ds, "time_validation": time_ds}
    for name in ("bode_ahead", "wavelength_nulls", "bode_cross", "bode_following", "pitch_spectra"):
        datasets[name] = run_study(name, tmp, n_frequencies=400)[1]
    assert set(datasets) == set(runner.available())              # every study is exercised
    return tmp, datasets


def test_trim_table_dataset(executed):
    ds = executed[1]["trim_table"]
    assert_annotated(ds)
    ours = ds.table_pbbar_lbf_ft2.sel(source="ours_root")
    assert float(ours) == pytest.approx(thesis.TRIM_TABLE_LINEAR["pbbar_lbf_ft2"].value, abs=0.01)
    assert float(ds.table_draft_in.sel(source="thesis_linear")) == 8.497
    assert list(ds.speed_kts.values) == [0.0, 10.0, 20.0, 30.0]
    assert int(ds.trim_ok.sum()) == 4
    assert ds.attrs["study_speed_step_kts"] == 10.0


def test_time_validation_dataset(executed):
    ds = executed[1]["time_validation"]
    assert_annotated(ds)
    assert float(ds.time_s[-1]) == 1.0 and list(ds.model.values) == ["linear", "nonlinear"]
    assert float(ds.lm_draft_in.isel(time_s=0)) == 8.55


def test_frequency_datasets(executed):
    from xr3model import io
    ds = executed[1]
    for name in ("bode_ahead", "wavelength_nulls", "bode_cross", "bode_following", "pitch_spectra"):
        assert_annotated(ds[name])
    back = io.open_dataset(executed[0] / "results" / "bode_ahead.nc")
    assert back.heave.dtype == complex and back.sizes["omega_e"] == 400
    assert list(back.speed_kts.values) == [10.0, 20.0, 30.0]
    assert set(ds["bode_following"].encounter_branch.values.ravel()) == {0, 1, 2}
    assert list(ds["bode_cross"].hull_wavenumber.values) == ["thesis", "projected"]
    assert float(ds["pitch_spectra"].speed_kts[0]) == 15.0


def test_chapters_end_with_their_claims(executed):
    import nbformat
    for name in ("trim_table", "bode_ahead", "pitch_spectra"):
        nb = nbformat.read(executed[0] / "chapters" / f"{name}.ipynb", 4)
        text = "".join(o.get("data", {}).get("text/html", "") for c in nb.cells if c.cell_type == "code"
                       for o in c.outputs)
        assert "reproduced" in text, name


def test_bad_value_fails_naming_it_and_leaves_no_results(tmp_path):
    with pytest.raises(papermill.PapermillExecutionError, match="weight_lbf=-5 is out of range"):
        papermill.execute_notebook(str(ROOT / "studies" / "trim_table.ipynb"), str(tmp_path / "out.ipynb"),
                                   parameters=dict(weight_lbf=-5, results_dir=str(tmp_path / "results")),
                                   cwd=str(ROOT / "studies"), kernel_name="python3", progress_bar=False)
    assert not (tmp_path / "results").exists() or not any((tmp_path / "results").iterdir())


def test_unknown_parameter_is_refused_before_running(tmp_path):
    with pytest.raises(runner.StudyError, match="has no parameter 'weight'"):
        runner.run("time_validation", {"weight": 6000}, output=tmp_path / "x.ipynb", results_dir=tmp_path)


def test_the_book_builds_offline_with_warnings_as_errors(executed, tmp_path):
    tmp, _ = executed
    book = tmp_path / "book"
    shutil.copytree(ROOT / "book", book, ignore=shutil.ignore_patterns("_build", "chapters"))
    shutil.copytree(tmp / "chapters", book / "chapters")
    shutil.copytree(ROOT / "xr3model" / "data", tmp_path / "xr3model" / "data")    # reading_the_source's csv
    jb = Path(sys.executable).with_name("jupyter-book")
    out = subprocess.run([str(jb), "build", str(book), "-W", "--keep-going"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    html = book / "_build" / "html"
    for page in ["intro.html", "reading_the_source.html"] + [f"chapters/{s}.html" for s in runner.available()]:
        assert (html / page).exists(), page
    assert "<img" in (html / "chapters" / "time_validation.html").read_text()
