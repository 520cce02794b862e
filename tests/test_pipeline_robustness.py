"""Interrupts, stale results and bad input: a Ctrl-C stops every command within seconds in one line and leaves
nothing half-made; ``xr3 all`` reruns a chapter that was not made with the thesis defaults; a bad value or name
is refused in one line before anything is written, by the ``xr3`` command and by a notebook run with papermill
by hand.

The Ctrl-C tests send SIGINT to the process group of a real ``xr3`` process (as a terminal does) and measure the
time to exit, the line it prints and what it leaves: files, kernel sockets and processes."""

import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest

from xr3model.pipeline import cli, runner, sweeps
from xr3model.study import io, registry

from processes import alive, descendants

ROOT = Path(__file__).resolve().parents[1]
XR3 = str(Path(sys.executable).with_name("xr3"))
#: Seconds a Ctrl-C may take to stop a command (measured: 0.3–1 s).
EXIT_S = 3.0


def _as_from_a_shell():
    """In the child before exec: SIGINT at its default and not blocked, as a shell starts a command.  A test process
    may hold SIGINT ignored or blocked (both survive exec); in one CI-replica run of the whole suite three of these
    tests saw the command run to completion, exit 0, through the Ctrl-C, which they pass alone."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def _ctrl_c(args, ready, env=None, cwd=None, timeout=90.0):
    """Run ``xr3 args`` in a process group of its own, wait for ``ready(pid, family)`` (``family``: pid → start
    of its descendants so far), send SIGINT to the group; returns (seconds to exit, exit status, stderr lines, every
    descendant seen)."""
    proc = subprocess.Popen([XR3, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, env={**os.environ, **(env or {})}, cwd=cwd,
                            preexec_fn=_as_from_a_shell)
    family: dict[int, str] = {}
    try:
        deadline, got_ready = time.monotonic() + timeout, False
        while time.monotonic() < deadline and proc.poll() is None and not got_ready:
            family.update(descendants(proc.pid))
            got_ready = ready(proc.pid, family)
            if not got_ready:
                time.sleep(0.1)
        assert proc.poll() is None, f"finished before the Ctrl-C: {proc.communicate()[1][-2000:]}"
        assert got_ready, "never got ready for the Ctrl-C"
        family.update(descendants(proc.pid))
        sent = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        return time.monotonic() - sent, proc.returncode, err.strip().splitlines(), family
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        for pid, start in family.items():
            if alive(pid, start):
                os.kill(pid, signal.SIGKILL)


def _ignores_sigint(pid: int) -> bool:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    mask = next(line.split()[1] for line in status.splitlines() if line.startswith("SigIgn:"))
    return bool(int(mask, 16) & (1 << (signal.SIGINT - 1)))


def _survivors(family: dict[int, str]) -> list[int]:
    deadline = time.monotonic() + 2.0                  # a killed process is reaped by its parent's exit
    while time.monotonic() < deadline and any(alive(p, s) for p, s in family.items()):
        time.sleep(0.1)
    return [p for p, s in family.items() if alive(p, s)]


def _sockets(pid: int) -> list[Path]:
    return list(Path(tempfile.gettempdir()).glob(f"{runner._SOCKETS}{pid}-*"))


# --- 1. a Ctrl-C stops a sweep at once ------------------------------------------------------------------------
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_ctrl_c_stops_a_sweep_at_once_and_keeps_its_finished_points(tmp_path):
    """64 points of 0.3 s of craft time on two workers: before, the Ctrl-C went on computing every queued point
    (26 of 32 in a probe, 4.9 s) and ended in a traceback."""
    points = tmp_path / "time_validation"

    def ready(pid, family):                              # both workers started, SIGINT ignored (workers.worker_signals)
        return len(family) >= 2 and all(_ignores_sigint(p) for p in family) and time.sleep(0.3) is None
    took, code, err, family = _ctrl_c(
        ["sweep", "time_validation", "-p", "speed_kts", "10,15,20,25", "-p", "weight_lbf", "6000:7000:16",
         "-p", "t_end_s", "0.3", "-p", "dt_s", "0.1", "--workers", "2", "--out", str(tmp_path)], ready=ready)
    assert took < EXIT_S and code == 130, (took, code, err[-5:])
    assert err[-1].startswith("error: sweep time_validation interrupted: ") and "Traceback" not in "\n".join(err)
    kept = sorted(points.glob("*.nc"))
    assert f": {len(kept)} of 64 points done, kept in {points}; the same command resumes" in err[-1]
    assert len(kept) < 64 and not list(points.glob(".*")) and not (tmp_path / "time_validation.nc").exists()
    assert all(io.stored_digest(p) for p in kept)                                   # every kept point whole
    assert not _survivors(family)


# --- 2. xr3 all reruns a chapter that was not made with the thesis defaults -----------------------------------
def test_the_main_job_reruns_a_chapter_made_with_other_parameters(short_chapter, tmp_path, monkeypatch):
    """``xr3 studies run time_validation -p t_end_s 0.3 -p results_dir elsewhere`` made the chapter: ``xr3 all``
    (the thesis defaults, into results/) must not reuse it.  Before, it was "reused (inputs unchanged)", and the
    book published a 0.3-s run as the thesis's."""
    chapters = tmp_path / "chapters"
    chapters.mkdir()
    shutil.copy(short_chapter[0], chapters / "time_validation.ipynb")
    assert runner.is_current("time_validation", chapters / "time_validation.ipynb")     # current for its own inputs
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "RESULTS", tmp_path / "results")
    monkeypatch.setattr(runner, "available", lambda: ["time_validation"])
    ran = []
    monkeypatch.setattr(runner, "_timed", lambda study: (ran.append(study), (study, 0.0))[1])
    done = runner.run_all(log=lambda line: None, jobs=1)
    assert ran == ["time_validation"] and done == [("time_validation", "ran", 0.0)]
    assert not runner.is_current("time_validation", chapters / "time_validation.ipynb", params={})


# --- 3. a Ctrl-C stops a study run in one line, its kernel killed ---------------------------------------------
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_ctrl_c_stops_a_study_in_one_line_and_keeps_the_chapter(tmp_path):
    """Before: a 41-line traceback and exit status -2 (the kernel, in a session of its own, went on until it
    noticed its parent was gone)."""
    chapters, results = tmp_path / "chapters", tmp_path / "results"
    chapters.mkdir()
    previous = chapters / "time_validation.ipynb"
    previous.write_text("the previous run\n")
    env = {"XR3_CHAPTERS": str(chapters), "XR3_RESULTS": str(results)}
    sockets = []

    def ready(pid, family):                              # the kernel has started and is computing
        sockets[:] = _sockets(pid)
        return bool(family) and any((s / "kernel.log").exists() for s in sockets) and time.sleep(1.0) is None
    took, code, err, family = _ctrl_c(["studies", "run", "time_validation", "-p", "t_end_s", "60", "-p", "dt_s", "0.05"],
                                      ready=ready, env=env, cwd=tmp_path)
    assert took < EXIT_S and code == 130, (took, code, err[-5:])
    assert len(err) == 1, err
    assert err[0] == ("error: study 'time_validation' interrupted: chapters/time_validation.ipynb is as it was before "
                      "the run (the previous run), marked as not finished; rerun it to finish")
    assert previous.read_text() == "the previous run\n"
    # no scratch notebook; the state of a failure (issue 27, item 6): marked, so the book refuses the previous run
    assert sorted(p.name for p in chapters.iterdir()) == [".time_validation.failed", "time_validation.ipynb"]
    assert not results.exists() or not list(results.iterdir())                             # no dataset, no scratch
    assert not _survivors(family)                                                          # the kernel killed
    assert sockets and not any(s.exists() for s in sockets)                                # its sockets removed


# --- 4. a Ctrl-C stops the main job's workers and their kernels -----------------------------------------------
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
def test_ctrl_c_stops_the_main_job_and_its_workers(tmp_path):
    """Two studies at a time in worker processes, each with its kernel: all stop, in one line.  Before: a
    22-line traceback and exit status -2."""
    root, chapters, results = tmp_path / "root", tmp_path / "chapters", tmp_path / "results"
    (root / "studies").mkdir(parents=True)
    for name in ("time_validation", "trim_table"):
        shutil.copy(ROOT / "studies" / f"{name}.ipynb", root / "studies")
    env = {"XR3_ROOT": str(root), "XR3_CHAPTERS": str(chapters), "XR3_RESULTS": str(results)}

    def ready(pid, family):                              # both workers' runs begun, and their kernels
        kernels = [s for s in Path(tempfile.gettempdir()).glob(f"{runner._SOCKETS}*") if (s / "kernel.log").exists()
                   and int(s.name[len(runner._SOCKETS):].split("-")[0]) in family]
        return len(kernels) == 2 and len(family) >= 4 and time.sleep(0.5) is None
    took, code, err, family = _ctrl_c(["all"], ready=ready, env=env, cwd=tmp_path)
    assert took < EXIT_S and code == 130, (took, code, err[-5:])
    assert len(err) == 1, err
    assert err[0].startswith("error: xr3 all interrupted: 0 studies ran and are kept; the other chapters are as they "
                             "were; `xr3 all` again runs only what is left")
    # nothing published; both interrupted studies marked as after a failure (issue 27, item 6)
    assert not chapters.exists() or sorted(p.name for p in chapters.iterdir()) == [".time_validation.failed",
                                                                                   ".trim_table.failed"]
    assert not results.exists() or not list(results.iterdir())
    assert not _survivors(family)


# --- 5. bad input: exit status 2, one line, nothing written ---------------------------------------------------
def main(capsys, *args):
    try:
        code = cli.main(list(args))
    except SystemExit as exit_:
        code = exit_.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize("args, words", [
    (["studies", "run", "bode_ahead", "-p", "n_frequencies", "0"],
     "error: study 'bode_ahead': n_frequencies=0 is out of range: valid is [2, 1e+06] 1"),
    (["studies", "run", "no_such_study"], "error: unknown study 'no_such_study': available are trim_table, "),
    (["studies", "run", "trim_table", "-p", "weight", "6000"], "error: study 'trim_table' has no parameter 'weight': "),
    (["studies", "run", "trim_table", "-p", "results_dir", "/proc/no/such"], "error: results_dir='/proc/no/such' cannot "
                                                                             "be written"),
    (["sweep", "time_validation", "-p", "speed", "10,20"], "error: study 'time_validation' has no parameter 'speed': "),
    (["sweep", "no_such_study", "-p", "speed_kts", "10,20"], "error: unknown study 'no_such_study': "),
    (["sweep", "time_validation", "-p", "speed_kts", "10"], "error: sweep time_validation: a sweep needs at least one "
                                                            "parameter with several values"),
    (["sweep", "claims", "-p", "results_dir", "a,b"], "error: study 'claims' gathers the other studies' datasets"),
    (["studies", "run", "trim_table", "-p", "weight_lbf", "6000", "-p", "weight_lbf", "7000"],
     "error: -p weight_lbf is given twice ('6000' and '7000'): give each parameter once"),
    (["sweep", "time_validation", "-p", "speed_kts", "10,20", "-p", "speed_kts", "30"], "error: -p speed_kts is given "
                                                                                         "twice"),
])
def test_bad_input_is_one_line_and_exit_status_2(capsys, args, words):
    """Before: exit status 1 for each, a doubled "study 'trim_table': study 'trim_table'", and a parameter given twice
    ran with the last value (a sweep of 10,20 then 30 ran 30 alone and failed on "needs several values")."""
    code, out, err = main(capsys, *args)
    assert code == 2, (code, err)
    assert len(err.strip().splitlines()) == 1 and err.startswith(words), err
    assert "Traceback" not in err and err.count("study 'trim_table'") <= 1


def test_every_study_named_is_checked_before_the_first_runs(capsys, monkeypatch):
    """``xr3 studies run time_validation trim_table -p wstep_lbf 100``: trim_table has no wstep_lbf.  Before,
    time_validation ran (and was written) first."""
    ran = []
    monkeypatch.setattr(runner, "run", lambda name, params: ran.append(name))
    code, _, err = main(capsys, "studies", "run", "time_validation", "trim_table", "-p", "wstep_lbf", "100")
    assert code == 2 and "study 'trim_table' has no parameter 'wstep_lbf'" in err and ran == []


def test_a_bad_sweep_value_writes_nothing(tmp_path):
    """Before: the sweep made ``<out>/time_validation/`` before it checked the values."""
    with pytest.raises(ValueError, match=r"speed_kts='abc' must be a real number"):
        sweeps.sweep("time_validation", {"speed_kts": "10,abc"}, out_dir=tmp_path / "out", progress=False)
    assert not (tmp_path / "out").exists()
    (tmp_path / "a-file").write_text("")
    with pytest.raises(runner.ParameterError, match=r"^--out=.* cannot be written: Not a directory$"):
        sweeps.sweep("time_validation", {"speed_kts": "10,20"}, out_dir=tmp_path / "a-file" / "out", progress=False)


def test_a_failed_point_names_itself_and_keeps_the_points_done(tmp_path, capsys):
    """19 000 lbf is within CraftParams' range, but the cushion cannot lift it.  Before: the one line did not
    say which point failed nor what was kept."""
    code, _, err = main(capsys, "sweep", "time_validation", "-p", "weight_lbf", "6000,19000", "-p", "t_end_s", "0.3",
                        "-p", "dt_s", "0.1", "--workers", "1", "--out", str(tmp_path))
    line = err.strip().splitlines()[-1]
    assert code == 1 and line.startswith("error: sweep time_validation: the point weight_lbf=19000 failed: TrimError: ")
    assert line.endswith(f"; 1 of 2 points done, kept in {tmp_path / 'time_validation'}")
    assert len(list((tmp_path / "time_validation").glob("weight_lbf=6000__*.nc"))) == 1


def test_the_scratch_files_of_killed_writers_are_removed(tmp_path):
    """A worker or kernel SIGKILLed while writing leaves ``.<name>.<pid>.tmp``; the next run removes it, not one
    of a process still running."""
    dead = subprocess.Popen([sys.executable, "-c", ""])
    dead.wait()
    stale, live = tmp_path / f".x.nc.{dead.pid}.tmp", tmp_path / f".y.nc.{os.getpid()}.tmp"
    stale.write_bytes(b"half")
    live.write_bytes(b"being written")
    assert io.remove_stale_partials(tmp_path) == [stale]
    assert not stale.exists() and live.exists()


# --- 9. the first cell after the parameters checks them -------------------------------------------------------
@pytest.mark.parametrize("name", registry.ORDER)
def test_the_cell_after_the_parameters_checks_them(name):
    cells = nbformat.read(ROOT / "studies" / f"{name}.ipynb", as_version=4).cells
    at = next(i for i, c in enumerate(cells) if "parameters" in c.metadata.get("tags", []))
    assert cells[at + 1].source == registry.check_cell(name)
    assert "remove-cell" in cells[at + 1].metadata["tags"]                       # not in the book


def test_papermill_by_hand_refuses_a_misspelt_parameter_before_anything_runs(tmp_path):
    """``papermill studies/trim_table.ipynb out.ipynb -p wieght_lbf 7000``: before, papermill warned and the
    notebook ran with the thesis's 6500 lbf, writing its dataset."""
    import papermill
    with pytest.raises(papermill.PapermillExecutionError) as err:
        papermill.execute_notebook(str(ROOT / "studies" / "trim_table.ipynb"), str(tmp_path / "out.ipynb"),
                                   parameters={"wieght_lbf": 7000.0, "results_dir": str(tmp_path / "results")},
                                   kernel_name="python3", progress_bar=False, cwd=str(ROOT))
    assert err.value.ename == "ParameterError" and err.value.traceback == [
        f"ParameterError: {err.value.evalue}"]                                   # one line, no traceback
    assert err.value.evalue.startswith("study 'trim_table' has no parameter 'wieght_lbf': valid are speed_kts, ")
    assert not (tmp_path / "results").exists()


def test_the_check_refuses_a_bad_value_and_passes_the_kernel_names():
    namespace = {"In": [], "Out": {}, "get_ipython": print, "_i1": "", "os": os, "t_end_s": 0.3, "dt_s": 0.1}
    registry.check_notebook("time_validation", namespace)
    with pytest.raises(registry.ParameterError, match=r"^t_end_s=-1.0 is out of range: valid is \(0, 600\] s$"):
        registry.check_notebook("time_validation", {**namespace, "t_end_s": -1.0})


def test_all_studies_at_other_parameters_give_the_gathering_pages_only_results_dir(capsys, monkeypatch):
    """``xr3 studies run -p speed_kts 25`` (every study): checked up front, the gathering pages, which take no craft,
    run on the results folder alone."""
    ran = []
    monkeypatch.setattr(runner, "run", lambda name, params: ran.append((name, params)) or Path(f"{name}.ipynb"))
    code, _, err = main(capsys, "studies", "run", "-p", "speed_kts", "25", "-p", "results_dir", "elsewhere")
    assert code == 0, err
    assert dict(ran)["claims"] == {"results_dir": "elsewhere"}
    assert dict(ran)["trim_table"] == {"speed_kts": 25, "results_dir": "elsewhere"}
    code, _, err = main(capsys, "studies", "run", "-p", "speed_kts", "abc")
    assert code == 2 and len(ran) == len(runner.available())                  # nothing more ran


def test_a_root_without_studies_is_one_line(tmp_path, capsys, monkeypatch):
    """``XR3_ROOT`` naming a folder without ``studies/``: before, ``xr3 all`` ran nothing ("0 ran, 0 reused") and
    ended in jupyter-book's usage text with "the book build failed" (exit status 1)."""
    nowhere = tmp_path / "nowhere"
    monkeypatch.setenv("XR3_ROOT", str(nowhere))
    for name, path in (("ROOT", nowhere), ("STUDIES", nowhere / "studies"), ("BOOK", nowhere / "book"),
                       ("CHAPTERS", nowhere / "book" / "chapters"), ("RESULTS", nowhere / "results")):
        monkeypatch.setattr(runner, name, path)
    code, out, err = main(capsys, "all")
    assert code == 2 and out == "" and not nowhere.exists()
    assert err == f"error: XR3_ROOT={str(nowhere)!r} holds no studies/ folder: valid is a checkout of this project\n"


def test_an_interrupted_book_build_makes_the_next_one_rebuild_every_page(tmp_path, monkeypatch):
    """Sphinx rebuilds a page only when its source is newer than its HTML: before, a build stopped half-way left
    its half-written pages for the next build to keep, and the Ctrl-C ended in a traceback."""
    monkeypatch.setattr(runner, "BOOK", tmp_path / "book")
    monkeypatch.setattr(runner, "available", lambda: [])
    calls = []

    def interrupted(cmd, **kw):
        calls.append(cmd)
        raise KeyboardInterrupt
    monkeypatch.setattr(runner.subprocess, "run", interrupted)
    with pytest.raises(runner.Interrupted, match=r"book build was interrupted: .*html is as it was; the next "
                                                 r"`xr3 book` rebuilds every page$"):
        runner.build_book()
    monkeypatch.setattr(runner.subprocess, "run", _fake_book_build(calls))
    runner.build_book()
    runner.build_book()
    assert ["--all" in cmd for cmd in calls] == [False, True, False]      # every page once after the interrupt


# --- issue 27, item 1: a chapter run into another folder is not laid into the book ----------------------------
def _fake_book_build(calls, code=0, page="new"):
    """A stand-in for ``jupyter-book build``: it writes its HTML where jupyter-book would (``<--path-output or the
    book>/_build/html``) and exits with ``code``."""
    def build(cmd, **kw):
        calls.append(cmd)
        out = Path(cmd[cmd.index("--path-output") + 1]) if "--path-output" in cmd else Path(cmd[2])
        (out / "_build" / "html").mkdir(parents=True, exist_ok=True)
        (out / "_build" / "html" / "index.html").write_text(page)
        return subprocess.CompletedProcess(cmd, code, "", "a broken {ref}" if code else "")
    return build


def test_a_chapter_run_into_another_folder_is_not_laid_into_the_book(short_chapter, tmp_path, monkeypatch):
    """``xr3 studies run time_validation -p results_dir elsewhere && xr3 book``: the chapter is current for its own
    inputs, but its download link is ``results/time_validation.nc``, another run's.  Before, the book was built."""
    chapters = tmp_path / "chapters"
    chapters.mkdir()
    shutil.copy(short_chapter[0], chapters / "time_validation.ipynb")
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "RESULTS", tmp_path / "results")
    monkeypatch.setattr(runner, "BOOK", tmp_path / "book")
    monkeypatch.setattr(runner, "available", lambda: ["time_validation"])
    calls = []
    monkeypatch.setattr(runner.subprocess, "run", _fake_book_build(calls))
    with pytest.raises(runner.StudyError, match=r"^chapters not run into .*results: time_validation \(run into "
                                                r".*elsewhere, but its download is .*results/time_validation.nc\); "
                                                r"rerun them with the thesis defaults \(`xr3 all`\)$"):
        runner.build_book()
    assert calls == [] and not (tmp_path / "book").exists()


# --- item 3: a sweep point is reused only when its own recorded digest proves it ------------------------------
def test_a_sweep_point_is_reused_only_when_the_digest_inside_it_proves_it(tmp_path, monkeypatch):
    """A file of the right name holding another point (as a worker running other code would leave): before, it
    was reused because the name existed."""
    small = {"speed_kts": "10,20", "t_end_s": 0.3, "dt_s": 0.1}
    sweeps.sweep("time_validation", small, out_dir=tmp_path, workers=1, progress=False)
    a, b = sorted((tmp_path / "time_validation").glob("*.nc"))
    shutil.copy(b, a)                                                  # a's name, b's contents and digest
    ran = []
    real = sweeps._run_point
    monkeypatch.setattr(sweeps, "_run_point", lambda *args: ran.append(Path(args[2]).name) or real(*args))
    combined = io.open_dataset(sweeps.sweep("time_validation", small, out_dir=tmp_path, workers=1, progress=False))
    assert ran == [a.name]                                             # recomputed; b reused
    assert io.stored_digest(a) == a.stem.rsplit("__", 1)[1] + io.stored_digest(a)[32:]
    assert list(combined.speed_kts.values) == [10, 20]


# --- item 4: a failed book build leaves the published book as it was ------------------------------------------
def test_a_failed_book_build_leaves_the_published_book(tmp_path, monkeypatch):
    """A broken ``{ref}`` in a study's markdown: before, the failed build had already overwritten
    ``book/_build/html``."""
    html = tmp_path / "book" / "_build" / "html"
    html.mkdir(parents=True)
    (html / "index.html").write_text("the published book")
    monkeypatch.setattr(runner, "BOOK", tmp_path / "book")
    monkeypatch.setattr(runner, "available", lambda: [])
    calls = []
    monkeypatch.setattr(runner.subprocess, "run", _fake_book_build(calls, code=1, page="half a book"))
    with pytest.raises(runner.StudyError, match=r"the book build failed .*html is as it was\); its log ends above$"):
        runner.build_book()
    assert (html / "index.html").read_text() == "the published book"
    monkeypatch.setattr(runner.subprocess, "run", _fake_book_build(calls, page="the new book"))
    runner.build_book()
    assert (html / "index.html").read_text() == "the new book"
    assert "--all" in calls[1]                                          # the failed build's pages are not trusted
    assert sorted(p.name for p in html.parent.iterdir()) == [runner.STAGING, "html"]   # no .new or .old left


# --- item 5: a swept results_dir is refused in one line ---------------------------------------------------------
def test_a_swept_results_dir_is_refused_in_one_line(tmp_path, capsys):
    """Before, ``xr3 sweep claims -p results_dir results,results2`` computed "results2" from results/, and a study's
    swept results_dir was ignored."""
    for study in ("time_validation", "claims"):
        code, out, err = main(capsys, "sweep", study, "-p", "results_dir", "results,results2", "--out", str(tmp_path))
        assert code == 2 and out == "" and len(err.splitlines()) == 1, err
    assert "results_dir='results,results2' cannot be swept" in err or "gathers the other studies" in err
    assert not list(tmp_path.iterdir())


# --- items 6 and 7: an interrupted or killed run leaves the state of a failure and nothing in the chapters ------
def test_a_run_in_progress_puts_nothing_in_the_chapters_folder(tmp_path, monkeypatch):
    """The executed notebook is written in the run's own temporary folder, beside its kernel's sockets, connection
    file and log, and renamed into the chapters folder whole.  Before, ``.<study>.<pid>.partial.ipynb`` sat in the
    chapters folder for the whole run, where a book build (or a kill) found it; the connection file went to
    Jupyter's runtime folder."""
    import papermill
    chapters = tmp_path / "chapters"
    seen = {}

    def execute(source, output, **kw):
        seen["output"] = Path(output)
        seen["chapters"] = sorted(p.name for p in chapters.iterdir())
        km = kw["kernel_manager_class"](kernel_name="python3")
        seen["connection_file"] = Path(km.connection_file)
        nbformat.write(nbformat.v4.new_notebook(), output)
    monkeypatch.setattr(papermill, "execute_notebook", execute)
    monkeypatch.setattr(runner, "_stamp", lambda *a, **k: None)
    out = runner.run("trim_table", output=chapters / "trim_table.ipynb", results_dir=tmp_path / "results")
    assert seen["chapters"] == [] and chapters not in seen["output"].parents
    assert seen["connection_file"].parent == seen["output"].parent                 # removed with the run
    assert not seen["output"].parent.exists()
    assert sorted(p.name for p in chapters.iterdir()) == [out.name]


def test_an_interrupted_run_is_marked_like_a_failed_one(short_chapter, tmp_path, monkeypatch):
    """Before, a Ctrl-C left no ``.failed`` marker: ``xr3 all`` reused the previous chapter as current and
    ``xr3 book`` published it."""
    import papermill
    chapters = tmp_path / "chapters"
    chapters.mkdir()
    chapter = Path(shutil.copy(short_chapter[0], chapters / "time_validation.ipynb"))

    def interrupted(*a, **kw):
        raise KeyboardInterrupt
    monkeypatch.setattr(papermill, "execute_notebook", interrupted)
    with pytest.raises(runner.Interrupted, match="marked as not finished"):
        runner.run("time_validation", {"t_end_s": 0.3, "dt_s": 0.1}, output=chapter, results_dir=short_chapter[1])
    assert runner._failure_marker(chapter).read_text() == "study 'time_validation' was interrupted; rerun it\n"
    assert not runner.is_current("time_validation", chapter)
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "available", lambda: ["time_validation"])
    with pytest.raises(runner.StudyError, match="the last run of time_validation failed or was interrupted"):
        runner.build_book()


def test_the_book_sweeps_away_a_killed_runs_scratch_notebook(tmp_path, monkeypatch):
    """A run SIGKILLed while renaming its chapter into place leaves ``.<study>.<pid>.partial.ipynb``: the next
    book build removes it (its process is gone) before it starts.  Before, only the next study run did."""
    dead = subprocess.Popen([sys.executable, "-c", ""])
    dead.wait()
    chapters = tmp_path / "chapters"
    chapters.mkdir()
    debris = chapters / f".trim_table.{dead.pid}.x.partial.ipynb"
    debris.write_text("{")
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "BOOK", tmp_path / "book")
    monkeypatch.setattr(runner, "available", lambda: [])
    monkeypatch.setattr(runner.subprocess, "run", _fake_book_build([]))
    runner.build_book()
    assert not debris.exists()



def test_the_book_build_never_reads_a_scratch_notebook(tmp_path, monkeypatch):
    """A build starting while another run copies its executed notebook beside the chapter (under the name the runner
    gives it, renamed into place at once) must not read it half-written: ``book/_config.yml`` excludes that name and
    every hidden file, and no chapter or page of the table of contents.  Before, only jupyter-book's default
    exclusions applied, and the half-copied ``.<study>.<pid>.<random>.partial.ipynb`` failed the build."""
    import yaml
    from jupyter_book.config import get_final_config
    from sphinx.util.matching import Matcher
    names = []

    class Copied(Exception):
        pass

    def copy(src, dst):
        names.append(Path(dst))
        raise Copied
    monkeypatch.setattr(runner.shutil, "copyfile", copy)
    (tmp_path / "chapters").mkdir()
    with pytest.raises(Copied):
        runner._publish(str(tmp_path / "scratch.ipynb"), tmp_path / "chapters" / "trim_table.ipynb")
    assert names and names[0].parent == tmp_path / "chapters" and not names[0].exists()     # the runner's own name
    config, _ = get_final_config(user_yaml=yaml.safe_load((ROOT / "book" / "_config.yml").read_text()),
                                 cli_config={"latex_individualpages": False}, sourcedir=ROOT / "book")
    excluded = Matcher(config["exclude_patterns"])
    assert excluded(f"chapters/{names[0].name}"), (names[0].name, config["exclude_patterns"])
    assert excluded("chapters/.trim_table.failed")
    pages = [str(p.relative_to(ROOT / "book")) for p in (ROOT / "book").glob("*.md")]
    pages += [f"chapters/{s}.ipynb" for s in registry.ORDER]
    assert not [p for p in pages if excluded(p)]


# --- item 8: what cannot fit is refused before it starts; workers capped at the cores ---------------------------
def test_a_sweep_grid_too_big_is_refused_at_once(tmp_path, capsys):
    """``xr3 sweep time_validation -p speed_kts 1:2:100000000``: before, it grew to 4 GB of Python floats, with no
    output.  A grid of several parameters is refused by its product."""
    start = time.perf_counter()
    code, out, err = main(capsys, "sweep", "time_validation", "-p", "speed_kts", "1:2:100000000", "--out", str(tmp_path))
    assert code == 2 and err == ("error: speed_kts='1:2:100000000': 100000000 values is more than a sweep may have "
                                 f"({sweeps.MAX_POINTS} points)\n")
    code, out, err = main(capsys, "sweep", "time_validation", "-p", "speed_kts", "1:2:1000", "-p", "weight_lbf",
                          "6000:7000:1000", "--out", str(tmp_path))
    assert code == 2 and err.startswith("error: sweep time_validation: 1000 x 1000 = 1000000 points is more than")
    assert time.perf_counter() - start < 2.0 and not list(tmp_path.iterdir())


def test_workers_are_capped_at_the_cores(tmp_path, capsys, monkeypatch):
    """``--workers 200`` for 2 points: before, 200 processes were forked."""
    started = []
    real = sweeps.local_workers
    monkeypatch.setattr(sweeps, "local_workers", lambda n: started.append(n) or real(n))
    monkeypatch.setattr(sweeps, "cores", lambda: 2)
    code, _, err = main(capsys, "sweep", "time_validation", "-p", "speed_kts", "10,20", "-p", "t_end_s", "0.3",
                        "-p", "dt_s", "0.1", "--workers", "200", "--out", str(tmp_path))
    assert code == 0 and started == [2]
    assert "sweep time_validation: --workers 200 capped at 2, the cores of this machine" in err.splitlines()
    lines = []
    monkeypatch.setattr(runner, "_cores", lambda: 1)
    monkeypatch.setattr(runner, "available", lambda: [])
    runner.run_all(log=lines.append, jobs=8)
    assert lines[0].split() == ["--jobs", "8", "capped", "at", "1,", "the", "cores", "of", "this", "machine"]


def test_running_out_of_memory_names_the_study_and_its_settings(monkeypatch):
    """numpy's "Unable to allocate 3.07 EiB for an array …" named neither the study nor the value that asked for
    it."""
    module = registry.chapter("time_validation")

    def greedy(craft, settings):
        raise MemoryError("Unable to allocate 3.07 EiB for an array with shape (10, 4e17)")
    monkeypatch.setattr(module, "run", greedy)
    with pytest.raises(registry.ParameterError, match=r"^study 'time_validation' needs more memory than this machine "
                                                      r"has at t_end_s=600.0 \(Unable to allocate 3.07 EiB"):
        registry.run("time_validation", {"t_end_s": 600.0})


#: Chapters whose ``Settings.cost`` is still to come, each with why (strict: the test fails once it is there, so the
#: entry is removed with it).
AWAITING_COST: dict[str, str] = {}


def _costed(studies):
    return [pytest.param(s, marks=pytest.mark.xfail(strict=True, reason=AWAITING_COST[s])) if s in AWAITING_COST else s
            for s in studies]


@pytest.mark.parametrize("study", _costed(registry.ORDER))
def test_every_chapter_declares_its_own_cost_estimate(study):
    """Every chapter's ``Settings`` defines ``cost()`` itself (not inherited: a new chapter deriving from a shared
    grid must state its own), and its thesis defaults are within the budget (``xr3 all`` runs them)."""
    from xr3model.study import settings as st
    cls = registry.chapter(study).Settings
    assert "cost" in vars(cls), f"{study}: Settings declares no cost() estimate (xr3model.study.settings.Cost)"
    cost = cls().cost()
    assert isinstance(cost, st.Cost) and cost.parts and all(p.seconds >= 0 and p.bytes >= 0 for p in cost.parts)
    assert cost.seconds <= st.BUDGET_SECONDS and cost.bytes <= st.BUDGET_BYTES, (study, cost.seconds, cost.bytes)


@pytest.mark.parametrize("route", ["studies run", "sweep", "papermill"])
def test_a_run_over_the_budget_is_refused_in_one_line_before_anything_runs(route, tmp_path, capsys, monkeypatch):
    """Values inside the declared ranges that no run here could afford (10⁶ frequencies at 30 speeds: about 28 GiB of
    response; a 1 µs output step over 3 s): before, they started and ran out of memory or on for hours.  Now each
    route refuses them in one line naming the study, the settings that drive the estimate, the estimate and the
    budget, with exit status 2 (papermill by hand: the check cell's one-line ParameterError) and nothing written
    (the chapter's computation is not reached; about 4 s, the papermill run's kernel)."""
    import papermill
    execute = papermill.execute_notebook

    def ran(*a, **k):
        raise RuntimeError("the run started")
    monkeypatch.setattr(papermill, "execute_notebook", ran)
    monkeypatch.setattr(sweeps, "_run_point", ran)
    speeds = repr([float(v) for v in range(30)])
    if route == "studies run":
        code, _, err = main(capsys, "studies", "run", "bode_ahead", "-p", "n_frequencies", "1000000", "-p",
                              "speeds_kts", speeds, "-p", "results_dir", str(tmp_path / "results"))
    elif route == "sweep":
        code, _, err = main(capsys, "sweep", "time_validation", "-p", "dt_s", "0.05,0.000001", "--workers", "1",
                            "--out", str(tmp_path / "sweeps"))
    else:                                 # papermill by hand: the generated check cell stops the notebook
        with pytest.raises(papermill.PapermillExecutionError) as failed:
            execute(str(ROOT / "studies" / "bode_ahead.ipynb"), str(tmp_path / "out.ipynb"), kernel_name="python3",
                    parameters={"n_frequencies": 1000000, "speeds_kts": [float(v) for v in range(30)],
                                "results_dir": str(tmp_path / "results")}, progress_bar=False, cwd=str(ROOT))
        assert failed.value.ename == "ParameterError" and failed.value.traceback == [
            f"ParameterError: {failed.value.evalue}"]                            # one line, no traceback
        (tmp_path / "out.ipynb").unlink()                                       # papermill's own record of the run
        code, err = 2, f"error: {failed.value.evalue}\n"
    study, driver = ("time_validation", "dt_s=1e-06") if route == "sweep" else ("bode_ahead", "n_frequencies=1000000")
    assert code == 2 and len(err.splitlines()) == 1, (code, err)
    assert err.startswith(f"error: study {study!r} at ") and driver in err, err
    assert "(estimated for this machine), over the budget of 10 min and 4 GiB per study" in err, err
    assert not tmp_path.exists() or not list(tmp_path.iterdir())


def test_the_memory_estimate_is_conservative_on_a_quick_case():
    """The peak of the arrays a run allocates (``tracemalloc``, which numpy reports to) is below the estimate's bytes
    beyond ``BASE_BYTES``.  Time is not asserted here (a timed test measures the machine's load as much as the code):
    benchmarks/study_cost.py prints every study's estimated against measured seconds, in fresh processes."""
    import tracemalloc

    from xr3model.study import settings as st
    study, values = "pitch_spectra", {"n_frequencies": 20000}
    cost = registry.resolve(study, values)[1].cost()
    tracemalloc.start()
    try:
        registry.run(study, values)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < cost.bytes - st.BASE_BYTES, (study, values, peak, cost.bytes - st.BASE_BYTES)


# --- item 9: one line for a set, for 20,30, for an unwritable or relative --out, for a full disk ----------------
@pytest.mark.parametrize("args, words", [
    (["studies", "run", "bode_ahead", "-p", "speeds_kts", "{20, 30}"],
     "error: -p speeds_kts {20, 30}: a set has no order; give a list, e.g. '[20, 30]'"),
    (["studies", "run", "bode_ahead", "-p", "speeds_kts", "{20: 1}"], "error: -p speeds_kts {20: 1}: a dict is no list"),
    (["claims", "--results", "no/such/folder"], "error: --results no/such/folder: no such folder; give the folder of "),
    (["claims", "sensitivity", "--params", "no/such.json", "--out", "x.csv"],
     "error: --params no/such.json cannot be read: No such file or directory"),
    (["claims", "sensitivity", "--params", "pyproject.toml", "--out", "x.csv"], "error: --params pyproject.toml is not "
                                                                                 "JSON: "),
    (["claims", "sensitivity", "--params", "tests/golden/params.json"],
     "error: xr3 claims sensitivity --params FILE: give --out FILE too"),
])
def test_more_bad_input_is_one_line_and_exit_status_2(capsys, monkeypatch, args, words):
    """Before: a set was taken in its hash order; ``claims`` gave a FileNotFoundError or JSONDecodeError traceback,
    or printed counts of nothing for a missing folder, and ``--params`` without ``--out`` exited 1."""
    monkeypatch.chdir(ROOT)
    import xr3model.study.sensitivity as sensitivity
    monkeypatch.setattr(sensitivity, "write_sensitivity", lambda *a, **k: pytest.fail("ran the sensitivity"))
    code, out, err = main(capsys, *args)
    assert code == 2 and out == "" and len(err.splitlines()) == 1 and err.startswith(words), (code, err)


def test_a_bad_params_file_for_the_sensitivity_is_refused_before_it_runs(tmp_path, capsys, monkeypatch):
    import xr3model.study.sensitivity as sensitivity
    monkeypatch.setattr(sensitivity, "write_sensitivity", lambda *a, **k: pytest.fail("ran the sensitivity"))
    bad = tmp_path / "params.json"
    for text, words in (('{"trim_table": {"weight_lbf": -1}}', "error: study 'trim_table': weight_lbf=-1"),
                        ('{"no_such": {}}', "error: unknown study 'no_such'"),
                        ('[1, 2]', "must be a JSON object of studies")):
        bad.write_text(text)
        code, out, err = main(capsys, "claims", "sensitivity", "--params", str(bad), "--out", str(tmp_path / "o.csv"))
        assert code == 2 and len(err.splitlines()) == 1 and words in err, err
    bad.chmod(0)
    if not os.access(bad, os.R_OK):                                          # not as root
        code, _, err = main(capsys, "claims", "sensitivity", "--params", str(bad), "--out", str(tmp_path / "o.csv"))
        assert code == 2 and "cannot be read: Permission denied" in err
    assert not (tmp_path / "o.csv").exists()


def test_a_comma_list_reaches_the_kernel_as_a_list(monkeypatch, capsys):
    """``-p speeds_kts 20,30`` is the tuple (20, 30) to Python, which papermill injects as the text "(20, 30)": before,
    it passed the check and failed inside the kernel, leaving a failed chapter that blocked the book."""
    ran = []
    monkeypatch.setattr(runner, "run", lambda name, params: ran.append(params) or Path(f"{name}.ipynb"))
    code, _, err = main(capsys, "studies", "run", "bode_ahead", "-p", "speeds_kts", "20,30")
    assert code == 0 and ran == [{"speeds_kts": [20, 30]}], err
    assert runner.check("bode_ahead", {"speeds_kts": (20, 30)}, folders=False)["speeds_kts"] == [20, 30]


def test_a_relative_out_is_made_absolute_before_it_reaches_the_workers(tmp_path, monkeypatch):
    """``xr3 sweep … --out rel --scheduler ADDRESS``: a dask worker runs in a folder of its own, where the relative
    path put the points.  Before, the point files were sent relative."""
    monkeypatch.chdir(tmp_path)
    sent = []

    class Sent(Exception):
        pass

    def send(study, params, point_file):
        sent.append(point_file)
        raise Sent
    monkeypatch.setattr(sweeps, "_run_point", send)
    with pytest.raises(runner.StudyError, match="Sent"):
        sweeps.sweep("time_validation", {"speed_kts": "10,20"}, out_dir=Path("rel"), workers=1, progress=False)
    assert Path(sent[0]).is_absolute() and Path(sent[0]).parent == tmp_path / "rel" / "time_validation"


def test_a_full_disk_is_one_line_naming_it(tmp_path, monkeypatch):
    """netCDF4 on a full disk says "NetCDF: HDF error"; a chapter's run on one ended in a double OSError traceback
    (its failure marker could not be written either)."""
    import xarray as xr
    monkeypatch.setattr(io, "FULL_DISK_BYTES", 2**62)                   # every disk is full
    with pytest.raises(OSError, match=r"^\[Errno 28\] cannot write .*x.nc: no space left on the device \(\d+ bytes "
                                      r"free in .*\)$"):
        monkeypatch.setattr(xr.Dataset, "to_netcdf", lambda self, *a, **k: (_ for _ in ()).throw(
            RuntimeError("NetCDF: HDF error")))
        io.write_netcdf(xr.Dataset({"a": ("x", [1.0])}), tmp_path / "x.nc")
    import papermill

    def full(*a, **kw):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(papermill, "execute_notebook", full)
    with pytest.raises(runner.StudyError, match=r"^study 'trim_table' did not complete: OSError: no space left on "
                                                r"the device"):
        runner.run("trim_table", output=tmp_path / "chapters" / "trim_table.ipynb", results_dir=tmp_path / "results")
    assert (tmp_path / "chapters" / ".trim_table.failed").exists()          # the state of a failure
    marker = tmp_path / "chapters" / ".trim_table.failed"
    marker.unlink()
    marker.mkdir()                                     # the marker cannot be written either: still the one line
    with pytest.raises(runner.StudyError, match=r"^study 'trim_table' did not complete: OSError: no space left"):
        runner.run("trim_table", output=tmp_path / "chapters" / "trim_table.ipynb", results_dir=tmp_path / "results")


# --- item 10: a missing dataset is said to be missing, not "inputs changed" ---------------------------------------
def test_a_missing_dataset_is_named_as_missing(short_chapter, tmp_path, monkeypatch):
    chapters, results = tmp_path / "chapters", tmp_path / "results"
    chapters.mkdir()
    shutil.copytree(short_chapter[1], results)
    chapter = Path(shutil.copy(short_chapter[0], chapters / "time_validation.ipynb"))
    nb = nbformat.read(chapter, as_version=4)
    nb.metadata["xr3"]["parameters"]["results_dir"] = str(results)
    nbformat.write(nb, chapter)
    (results / "time_validation.nc").unlink()
    monkeypatch.setattr(runner, "CHAPTERS", chapters)
    monkeypatch.setattr(runner, "RESULTS", results)
    monkeypatch.setattr(runner, "available", lambda: ["time_validation"])
    with pytest.raises(runner.StudyError, match=r"^the datasets of time_validation are missing from .*results; rerun "
                                                r"them \(`xr3 all` reruns exactly those\)$"):
        runner.build_book()


# --- the property test: every declared range of every study setting -----------------------------------------------
def _outside(meta):
    """Values just outside a setting's declared range, and values of the wrong kind."""
    bad = ["abc", None, float("nan")] if meta["kind"] != "str" else [1.0] + (["no such choice"] if meta["choices"] else [])
    if meta["kind"] in ("float", "int", "list"):
        if meta["lo"] is not None:
            bad.append(meta["lo"] if meta["lo_open"] else meta["lo"] - 1)
        if meta["hi"] is not None:
            bad.append(meta["hi"] * 2 + 1)
        if meta["integer"]:
            bad.append(0.5 + (meta["lo"] or 0))
    if meta["kind"] == "list":
        bad += [[], {1.0, 2.0}]
    return bad


@pytest.mark.parametrize("study", [s for s in registry.ORDER if s not in registry.GATHERING])
def test_every_value_outside_a_declared_range_is_one_line_and_nothing_is_written(study, tmp_path):
    """Every setting of every study and every craft parameter, just outside its declared range or of the wrong
    kind: refused by the check the command runs first (``runner.check``) with one line naming the parameter, which
    ``xr3`` turns into exit status 2, and nothing written.  (A value inside the ranges is taken: its run's time and
    memory are the study's; see book/developing.md.)"""
    from xr3model.params import describe, field_names
    from xr3model.study.settings import describe as settings
    rows = [(r["name"], r) for r in settings(registry.chapter(study).Settings)]
    rows += [(n, {**describe(n), "kind": "int" if describe(n)["integer"] else "float"}) for n in field_names()]
    tried = 0
    for name, meta in rows:
        for value in _outside(meta):
            try:
                runner.check(study, {name: value}, results_dir=tmp_path / "results", folders=False)
            except runner.ParameterError as err:
                assert len(str(err).splitlines()) == 1 and name in str(err), (name, value, err)
                tried += 1
                continue
            except Exception as err:                                    # anything else is a bug
                pytest.fail(f"{study}: {name}={value!r} raised {type(err).__name__}: {err}")
            pytest.fail(f"{study}: {name}={value!r} was accepted")
    assert tried > 0 and not (tmp_path / "results").exists()


def _inside(meta, rng):
    """A value inside a setting's declared range: often an end of it (the open end approached to 1e-9 of the span),
    else log-uniform over a span of decades or uniform; a list of 1 to 2000 such values (strictly rising where the
    setting asks)."""
    if meta["kind"] == "str":
        return str(rng.choice(meta["choices"]))
    lo, hi = float(meta["lo"]), float(meta["hi"])

    def number():
        r = rng.random()
        if r < 0.2:
            v = lo + (hi - lo) * 1e-9 if meta["lo_open"] else lo
        elif r < 0.4:
            v = hi
        elif lo > 0 and hi / lo > 100:
            v = float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
        else:
            v = float(rng.uniform(lo, hi))
        if meta["integer"]:
            v = int(min(max(round(v), math.ceil(lo)), math.floor(hi)))
            if meta["lo_open"] and v == lo:
                v += 1
        return v
    if meta["kind"] != "list":
        return number()
    n = int(rng.choice([1, 2, 3, 8, 40, 300, 2000]))
    values = sorted({number() for _ in range(n)})
    return values if meta["increasing"] else list(rng.permutation(values).tolist())


@pytest.mark.parametrize("study", _costed(registry.ORDER))
def test_every_value_inside_the_declared_ranges_is_refused_in_one_line_or_within_the_budget(study, tmp_path, capsys):
    """The other half of the property test: random values inside the declared ranges of every setting of the study
    (each setting changed in half the draws; the ends of the ranges, many decades and lists of up to 2000 values
    among them) are either refused by the check the command runs first in one line (a combination the settings'
    own checks refuse, or a run estimated beyond the budget) with nothing written and, through ``xr3 studies run``,
    exit status 2, or taken with an estimate within the budget.  In two quick frequency-response studies the
    taken draw of the largest estimate under 4 s is run to a result.  About 1-2 s of CPU a study (the
    estimates are arithmetic: nothing is allocated for a refused run)."""
    from xr3model.study import settings as st
    rng = np.random.default_rng(27)
    rows = st.describe(registry.chapter(study).Settings)
    refused, taken = [], []
    for _ in range(60 if rows else 1):
        values = {d["name"]: _inside(d, rng) for d in rows if rng.random() < min(0.5, 3 / len(rows))}
        try:
            runner.check(study, values, results_dir=tmp_path / "results", folders=False)
        except runner.ParameterError as err:
            assert len(str(err).splitlines()) == 1 and str(err).startswith(f"study {study!r}"), (values, err)
            refused.append((values, str(err)))
            continue
        cost = registry.resolve(study, values)[1].cost()
        assert cost.seconds <= st.BUDGET_SECONDS and cost.bytes <= st.BUDGET_BYTES, (values, cost)
        taken.append((cost.seconds, values))
    assert taken, f"{study}: no draw inside the ranges was taken"
    for values, message in refused[:10]:                             # through the command: exit 2, the same line
        args = [w for k, v in values.items() for w in ("-p", k, v if isinstance(v, str) else repr(v))]
        code, _, err = main(capsys, "studies", "run", study, *args, "-p", "results_dir", str(tmp_path / "results"))
        assert code == 2 and err == f"error: {message}\n", (values, err)
    assert not (tmp_path / "results").exists()
    if study in ("bode_following", "pitch_spectra"):
        for seconds, values in sorted((t for t in taken if t[0] < 4.0), key=lambda t: t[0])[-1:]:     # the largest
            try:
                ds = registry.run(study, values)                       # a result (its time: benchmarks/study_cost.py)
            except ValueError as err:                                  # a one-line refusal of the physics is an answer
                assert len(str(err).splitlines()) == 1, (values, err)
            else:                                                      # ... computed at the values drawn
                for k, v in values.items():
                    recorded = ds.attrs[f"study_{k}"]
                    assert (recorded == repr(v) or recorded == str(v)) if isinstance(v, list) else recorded == v, \
                        (k, v, recorded)
