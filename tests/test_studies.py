"""Every study executed by papermill with the golden parameters; golden, claims and provenance regressions;
bad input end to end (the book built from the executed chapters is tested in tests/test_book.py)."""

import math
from pathlib import Path

import nbformat
import papermill
import pytest

import golden as golden_data
from xr3model.thesis import statements
from xr3model.study import claims_table
from xr3model.study import io, registry
from xr3model.pipeline import runner
from xr3model.model.trim import TrimError

ROOT = Path(__file__).resolve().parents[1]


def assert_annotated(ds):
    for name in list(ds.data_vars) + list(ds.coords):
        assert ds[name].attrs["long_name"], name
        assert ("units" in ds[name].attrs) == (ds[name].dtype.kind in "fciub"), name


@pytest.fixture(scope="module")
def executed(golden_run):
    """All studies, in book order, with the parameters of tests/golden/params.json (run once per session:
    conftest.golden_run, which tests/test_book.py builds the book from)."""
    params = golden_data.parameters()
    assert list(params) == runner.available()                      # every study is exercised
    return golden_run, {name: io.open_dataset(golden_run / "results" / f"{name}.nc")
                        for name in params if (golden_run / "results" / f"{name}.nc").exists()}


@pytest.mark.parametrize("study", [s for s in golden_data.parameters() if s not in runner.GATHERING])
def test_study_matches_its_golden_dataset(golden, study):
    ds = io.open_dataset(golden(study) / "results" / f"{study}.nc")
    assert_annotated(ds)
    assert ds.attrs["param_weight_lbf"] > 0 and ds.attrs["git_commit"] and len(ds.attrs["environment_lock_sha256"]) == 64
    assert ds.attrs["command"].startswith(f"xr3 studies run {study}")
    golden_data.compare(ds, io.open_dataset(golden_data.FOLDER / f"{study}.nc"), study)


def test_golden_comparison_fails_on_a_deliberate_change(golden):
    stored = io.open_dataset(golden_data.FOLDER / "trim_table.nc")
    changed = io.open_dataset(golden("trim_table") / "results" / "trim_table.nc").copy(deep=True)
    changed["draft_in"] = changed.draft_in * (1 + 1e-5)
    with pytest.raises(AssertionError):
        golden_data.compare(changed, stored, "trim_table")


def test_golden_comparison_holds_each_value_to_its_variables_scale():
    """A value near zero is held to rtol of its variable's RMS, a large one to its own digits; coordinates
    and dimensions are held too."""
    import xarray as xr
    golden = xr.Dataset({"x": ("i", [1.0, 1e-6, -2.0]), "label": ("i", ["a", "b", "c"])},
                        coords={"i": [0.5, 1.0, 2.0]})                    # RMS of x: 1.29

    def changed(i, by):
        ds = golden.copy(deep=True)
        ds["x"][i] = float(golden.x[i]) + by
        return ds

    golden_data.compare(changed(1, 0.5e-7), golden, "trim_table")              # below 1e-7 × 1.29
    for i, by in ((1, 3e-7), (0, 4e-7), (2, -5e-7)):
        with pytest.raises(AssertionError, match="trim_table: variable x differs"):
            golden_data.compare(changed(i, by), golden, "trim_table")
    with pytest.raises(AssertionError, match="only in the golden dataset: x"):
        golden_data.compare(golden.drop_vars("x"), golden, "trim_table")
    with pytest.raises(AssertionError, match="only in the run: y"):
        golden_data.compare(golden.assign(y=("i", [1.0, 2.0, 3.0])), golden, "trim_table")
    with pytest.raises(AssertionError, match="coordinate i differs"):
        golden_data.compare(golden.assign_coords(i=[0.5, 1.0, 2.0 + 1e-8]), golden, "trim_table")
    with pytest.raises(AssertionError, match="variable label differs"):
        golden_data.compare(golden.assign(label=("i", ["a", "b", "d"])), golden, "trim_table")
    with pytest.raises(AssertionError, match="has dimensions"):
        golden_data.compare(golden.isel(i=[0, 1]), golden, "trim_table")


def test_reproduced_claims_stay_reproduced(executed):
    table = claims_table.evaluate(executed[0] / "results")
    expected = (golden_data.FOLDER / "claims_reproduced.txt").read_text().split()
    assert len(expected) > 40
    lost = [k for k in expected if table.status.get(k) != "reproduced"]
    assert not lost, f"claims no longer reproduced: {lost}"
    written = io.open_dataset(executed[0] / "results" / "claims.nc")
    assert (written.status == "reproduced").sum() >= len(expected)


def test_thesis_numbers_in_the_datasets(executed):
    ds = executed[1]
    ours = float(ds["trim_table"].table_pbbar_lbf_ft2.sel(source="ours_root"))
    assert ours == pytest.approx(statements.TRIM_TABLE_LINEAR["pbbar_lbf_ft2"].value, abs=0.01)
    assert float(ds["time_validation"].lm_draft_in.isel(time_s=0)) == 8.55
    assert ds["bode_ahead"].heave.dtype == complex
    assert set(ds["bode_following"].encounter_branch.values.ravel()) == {0, 1, 2}
    assert list(ds["bode_cross"].hull_wavenumber.values) == ["thesis", "projected"]
    rl, df = ds["root_locus"], ds["describing_function"]
    assert float(rl.growth_rate_s.sel(mode="pitch", speed_kts=20.0, fin_area_ft2=0.0, cla=1.5, xcp_ft=0.4)) > 0
    assert float(rl.growth_rate_s.sel(mode="pitch", speed_kts=20.0, fin_area_ft2=5.0, cla=1.5, xcp_ft=0.4)) < 0
    assert float(df.lc_pred_deg.sel(speed_kts=20.0)) == pytest.approx(float(df.lc_sim_deg.sel(speed_kts=20.0)), rel=0.1)


def test_chapters_end_with_their_claims(executed):
    for name in ("trim_table", "bode_ahead", "pitch_spectra"):
        nb = nbformat.read(executed[0] / "chapters" / f"{name}.ipynb", 4)
        text = "".join(o.get("data", {}).get("text/html", "") for c in nb.cells if c.cell_type == "code"
                       for o in c.outputs)
        assert "reproduced" in text, name


BAD_VALUES = [("weight_lbf", -5, "weight_lbf=-5 is out of range"),
              ("speed_kts", math.nan, "speed_kts=nan is not finite"),
              ("xcg_ft", 12.0, "xcg_ft=12.0 is off the hull"),
              ("weight_lbf", "heavy", "weight_lbf='heavy' must be a real number"),
              ("weight_lbf", 19000.0, "the cushion cannot lift the craft")]


@pytest.mark.parametrize("name, value, words", BAD_VALUES)
def test_bad_value_fails_naming_it(name, value, words):
    """What the notebook's one call computes (``study.run``) refuses each bad value in one line."""
    with pytest.raises((ValueError, TrimError), match=words):
        registry.run("trim_table", {name: value})


def test_a_bad_value_fails_the_notebook_and_leaves_no_results(tmp_path):
    """Through papermill, as a user runs it: the value that passes every range check and fails only in the
    trim (the heaviest case for the notebook) stops the run in the notebook and writes nothing."""
    name, value, words = BAD_VALUES[-1]
    with pytest.raises(papermill.PapermillExecutionError, match=words):
        papermill.execute_notebook(str(ROOT / "studies" / "trim_table.ipynb"), str(tmp_path / "out.ipynb"),
                                   parameters={name: value, "results_dir": str(tmp_path / "results")},
                                   cwd=str(ROOT), kernel_name="python3", progress_bar=False)
    assert not (tmp_path / "results").exists() or not any((tmp_path / "results").iterdir())


def test_unknown_parameter_is_refused_before_running(tmp_path):
    with pytest.raises(runner.StudyError, match="has no parameter 'weight'"):
        runner.run("time_validation", {"weight": 6000}, output=tmp_path / "x.ipynb", results_dir=tmp_path)
