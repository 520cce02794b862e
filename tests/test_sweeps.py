"""xr3 sweep: every combination in parallel, a progress bar, resuming, and the dask path."""

import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from xr3model.pipeline import cli, runner, sweeps
from xr3model.study import io

from processes import alive, descendants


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




def _describing_function_in(queue):
    from xr3model.study import registry
    ds = registry.run("describing_function", dict(speeds_kts=[20.0], amplitudes_ft=[0.2], omega_factors=[1.0],
                                               analysis_periods=2, max_periods=50, curve_points=2, lc_window_s=1.0,
                                               lc_max_s=2.0, workers=1))
    queue.put(int(ds.sim_converged.sum()))


def test_one_worker_runs_the_describing_function_chapter_in_a_daemonic_process():
    """A dask worker is a daemonic process, which may start no process of its own: with one worker the chapter
    runs its stages in place (``workers.InProcess``) instead of forking a pool."""
    import multiprocessing
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    worker = ctx.Process(target=_describing_function_in, args=(queue,), daemon=True)
    worker.start()
    worker.join(120)
    assert worker.exitcode == 0 and queue.get(timeout=5) == 1


def test_cli_sweep(tmp_path):
    out = subprocess.run([sys.executable, "-m", "xr3model.pipeline.cli", "sweep", "trim_table", "-p", "weight_lbf", "6000,7000",
                          "-p", "speed_step_kts", "10.0", "-p", "sweep_weights_lbf", "[6500.0]", "--out", str(tmp_path),
                          "--workers", "1"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    ds = io.open_dataset(tmp_path / "trim_table.nc")
    assert list(ds.sweep_weight_lbf.values) == [6000, 7000]                    # weight_lbf is already a dimension


# --- issue 14: stale points, edge cases of the grid, workers that outlive the sweep, an unreachable scheduler ---

BIN = Path(sys.executable).parent
SMALL = {"speed_kts": "10,20", "wstep_lbf": 100, "t_end_s": 0.3, "dt_s": 0.1}


@pytest.fixture(scope="module")
def small_sweep(tmp_path_factory):
    """A real 2-point sweep; (out dir, combined dataset loaded, point files)."""
    out_dir = tmp_path_factory.mktemp("small-sweep")
    ds = io.open_dataset(sweeps.sweep("time_validation", SMALL, out_dir=out_dir, workers=2, progress=False)).load()
    return out_dir, ds, sorted((out_dir / "time_validation").glob("*.nc"))


def test_a_changed_fixed_parameter_is_computed_anew(small_sweep):
    out_dir, ds100, _ = small_sweep
    ds400 = io.open_dataset(sweeps.sweep("time_validation", {**SMALL, "wstep_lbf": 400}, out_dir=out_dir, workers=2,
                                         progress=False))
    points = sorted((out_dir / "time_validation").glob("*.nc"))
    assert len(points) == 4                                                  # the 100 lb points are kept beside
    for p in points:                                                         # named by the digest the study records
        assert p.stem.rsplit("__", 1)[1] == io.open_dataset(p).attrs["inputs_sha256"][:32]
    assert ds400.attrs["study_wstep_lbf"] == 400 and ds100.attrs["study_wstep_lbf"] == 100
    rise = [float(d.draft_in.sel(model="linear").isel(time_s=-1, speed_kts=0)
                  - d.draft_in.sel(model="linear").isel(time_s=0, speed_kts=0)) for d in (ds100, ds400)]
    assert rise[1] == pytest.approx(4 * rise[0], rel=0.01)                 # the draft's step scales with the load


def test_a_string_parameter_sweeps(tmp_path):
    out = sweeps.sweep("time_validation", {**SMALL, "speed_kts": 20, "trim_method": "root,thesis"}, out_dir=tmp_path,
                       workers=2, progress=False)
    ds = io.open_dataset(out)
    assert list(ds.sweep_trim_method.values) == ["root", "thesis"]           # io has no long_name for it
    assert ds.sweep_trim_method.attrs["long_name"] == "swept parameter: trim_method"
    assert ds.draft_in.dims[0] == "sweep_trim_method"


def test_the_command_attribute_reruns_the_sweep_from_its_points(small_sweep):
    out_dir, ds, _ = small_sweep
    command = ds.attrs["command"]
    assert shlex.split(command)[:3] == ["xr3", "sweep", "time_validation"] and str(out_dir) in command
    stamps = {p: p.stat().st_mtime_ns for p in (out_dir / "time_validation").glob("*.nc")}
    out = subprocess.run(command, shell=True, capture_output=True, text=True, timeout=120,
                         env={**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"})
    assert out.returncode == 0, out.stderr
    now = {p: p.stat().st_mtime_ns for p in (out_dir / "time_validation").glob("*.nc")}
    assert now == stamps                                                      # same inputs: every point reused,
    assert "0/2" not in out.stderr and "2/2" in out.stderr                     # none computed anew
    assert io.open_dataset(out_dir / "time_validation.nc").attrs["command"] == command


def test_the_command_quotes_every_value():
    settings = {"weight_lbf": "6000,7000", "sweep_weights_lbf": [6500.0, 7000.0], "speed_step_kts": 0.1 + 0.2,
                "trim_method": "it's root"}
    words = shlex.split(sweeps.command_line("trim_table", settings, Path("out dir")))
    assert words == ["xr3", "sweep", "trim_table", "-p", "weight_lbf", "6000,7000", "-p", "sweep_weights_lbf",
                     "[6500.0, 7000.0]", "-p", "speed_step_kts", "0.30000000000000004", "-p", "trim_method",
                     "it's root", "--out", "out dir"]
    args = cli.parser().parse_args(words[1:])
    assert args.p[1] == ["sweep_weights_lbf", "[6500.0, 7000.0]"] and args.out == Path("out dir")


def test_integer_ranges_give_ints():
    assert sweeps.parse_values("n_fans", "4:6:3") == [4, 5, 6]
    assert all(type(v) is int for v in sweeps.parse_values("n_fans", "4:6:3"))
    assert sweeps.parse_values("t_end_s", "0:1:3") == [0.0, 0.5, 1.0]
    swept, points, _ = sweeps.plan("time_validation", {"n_fans": "4:6:3"})
    assert [type(p["n_fans"]) for p in points] == [int, int, int]
    with pytest.raises(ValueError, match=r"n_fans='4:6:4' gives 4\.66.*integer parameter"):
        sweeps.plan("time_validation", {"n_fans": "4:6:4"})


@pytest.mark.parametrize("workers", [0, -1, 1.5])
def test_a_worker_count_below_one_is_refused(tmp_path, workers, capsys):
    with pytest.raises(ValueError, match=rf"workers={workers!r} must be a whole number >= 1"):
        sweeps.sweep("time_validation", {"speed_kts": "10,30"}, out_dir=tmp_path, workers=workers, progress=False)
    assert list(tmp_path.iterdir()) == []                                       # nothing written
    with pytest.raises(SystemExit):
        cli.main(["sweep", "time_validation", "-p", "speed_kts", "10,30", "--workers", str(workers)])
    assert "argument --workers: " in capsys.readouterr().err


def test_repeated_values_are_refused_up_front():
    with pytest.raises(ValueError, match="speed_kts='10,10.0' repeats the value 10"):
        sweeps.plan("time_validation", {"speed_kts": "10,10.0"})
    out = subprocess.run([str(BIN / "xr3"), "sweep", "time_validation", "-p", "speed_kts", "10:10:3", "--out",
                          os.devnull], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "speed_kts='10:10:3' repeats the value 10" in out.stderr


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_a_killed_sweep_takes_its_workers_with_it(tmp_path):
    proc = subprocess.Popen([str(BIN / "xr3"), "sweep", "time_validation", "-p", "speed_kts", "10,20", "-p", "t_end_s",
                             "300", "--workers", "2", "--out", str(tmp_path)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    family: dict[int, str] = {}
    try:
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline and proc.poll() is None:             # both points' workers running
            family.update(descendants(proc.pid))
            if len(family) >= 2:
                break
            time.sleep(0.2)
        assert len(family) >= 2, "the sweep never started two workers"
        assert proc.poll() is None, "the sweep finished before it could be killed"
        proc.kill()
        proc.wait()
        deadline = time.monotonic() + 8
        while time.monotonic() < deadline and any(alive(p, s) for p, s in family.items()):
            time.sleep(0.2)
        survivors = {p: _cmdline(p)[:80] for p, s in family.items() if alive(p, s)}
        assert not survivors, f"outlived the killed sweep: {survivors}"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for pid, start in family.items():
            if alive(pid, start):
                os.kill(pid, signal.SIGKILL)


def test_an_unreachable_scheduler_is_one_line_within_seconds(tmp_path):
    started = time.monotonic()
    out = subprocess.run([str(BIN / "xr3"), "sweep", "time_validation", "-p", "speed_kts", "10,20", "--scheduler",
                          "tcp://127.0.0.1:1", "--out", str(tmp_path)], capture_output=True, text=True, timeout=40)
    assert time.monotonic() - started < 25
    assert out.returncode == 1 and out.stderr.count("\n") == 1, out.stderr
    assert out.stderr.startswith("error: cannot reach the dask scheduler at tcp://127.0.0.1:1")
    assert list(tmp_path.iterdir()) == []                                      # nothing written
