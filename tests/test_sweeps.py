"""xr3 sweep: every combination in parallel, a progress bar, resuming, and the dask path."""

import subprocess
import sys

import numpy as np
import pytest

from xr3model import io, runner, sweeps


def test_parse_values():
    assert sweeps.parse_values("speed_kts", "10,20,30") == [10, 20, 30]
    assert sweeps.parse_values("weight_lbf", "6000:7000:5") == [6000.0, 6250.0, 6500.0, 6750.0, 7000.0]
    assert sweeps.parse_values("t_end_s", 0.5) == [0.5]
    with pytest.raises(ValueError, match="weight_lbf='6000:7000'.*start:stop:count"):
        sweeps.parse_values("weight_lbf", "6000:7000")


def test_plan_checks_names_first():
    with pytest.raises(runner.StudyError, match="has no parameter 'speed'"):
        sweeps.plan("time_validation", {"speed": "10,20"})
    swept, points, fixed = sweeps.plan("time_validation", {"speed_kts": "10,20", "weight_lbf": "6000:7000:3",
                                                           "t_end_s": 0.3})
    assert swept == ["speed_kts", "weight_lbf"] and len(points) == 6 and fixed == {"t_end_s": 0.3}


SETTINGS = {"speed_kts": "10,20", "weight_lbf": "6000:7000:3", "t_end_s": 0.3, "dt_s": 0.1}


def test_two_by_three_sweep_combines_and_resumes(tmp_path, capsys):
    out = sweeps.sweep("time_validation", SETTINGS, out_dir=tmp_path, workers=2)
    err = capsys.readouterr().err
    assert "sweep time_validation" in err and "6/6" in err                      # the progress bar
    ds = io.open_dataset(out)
    assert dict(ds.sizes)["speed_kts"] == 2 and dict(ds.sizes)["weight_lbf"] == 3
    assert ds.speed_kts.attrs["units"] == "kt"
    draft = ds.draft_in.sel(model="linear").isel(time_s=0)
    assert np.all(np.diff(draft.values, axis=1) > 0)                            # heavier sits deeper, at each speed
    points = sorted((tmp_path / "time_validation").glob("*.nc"))
    assert len(points) == 6
    # interrupt: one point lost, a half-written temporary left behind; the rerun redoes only that point
    stamps = {p: p.stat().st_mtime_ns for p in points}
    points[0].unlink()
    (tmp_path / "time_validation" / ".half.nc.123.tmp").write_bytes(b"partial")
    sweeps.sweep("time_validation", SETTINGS, out_dir=tmp_path, workers=2)
    err = capsys.readouterr().err
    assert "5/6" in err and "6/6" in err                                       # resumed at 5 done
    for p in points[1:]:
        assert p.stat().st_mtime_ns == stamps[p]
    assert points[0].exists()


def test_sweep_on_a_dask_cluster(tmp_path):
    from distributed import LocalCluster
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        out = sweeps.sweep("time_validation", {"speed_kts": "10,30", "t_end_s": 0.3, "dt_s": 0.1}, out_dir=tmp_path,
                           scheduler=cluster.scheduler_address, progress=False)
    ds = io.open_dataset(out)
    assert list(ds.speed_kts.values) == [10, 30]


def test_cli_sweep(tmp_path):
    out = subprocess.run([sys.executable, "-m", "xr3model.cli", "sweep", "trim_table", "-p", "weight_lbf", "6000,7000",
                          "-p", "speed_step_kts", "10.0", "-p", "sweep_weights_lbf", "[6500.0]", "--out", str(tmp_path),
                          "--workers", "1"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    ds = io.open_dataset(tmp_path / "trim_table.nc")
    assert list(ds.sweep_weight_lbf.values) == [6000, 7000]                    # weight_lbf is already a dimension
