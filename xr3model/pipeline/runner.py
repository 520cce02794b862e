"""Run the studies (``studies/*.ipynb``) through papermill and build the book.

A study is a notebook with a generated parameters cell that calls its chapter module
(``xr3model.study.registry``); it writes ``<results_dir>/<study>.nc``.  Executed notebooks go to
``book/chapters/`` where the Jupyter Book (execution off) picks them up.  Parameters are checked
against the package's declarations before papermill starts, and the executed notebook is written
to a scratch file and renamed into place only when the run succeeded, so a failed or killed run
never leaves a half-executed chapter.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from xr3model.study import registry as _study
from xr3model.study.registry import GATHERING, ORDER

from xr3model.paths import BOOK, CHAPTERS, RESULTS, ROOT, STUDIES

__all__ = ["ORDER", "GATHERING", "BOOK", "CHAPTERS", "RESULTS", "ROOT", "STUDIES", "StudyError", "ParameterError",
           "Interrupted", "available", "parameters", "check", "run", "run_all", "build_book"]


class StudyError(RuntimeError):
    """A study could not be run; the message is one line for the user."""


class ParameterError(StudyError, ValueError):
    """Bad input, refused before anything runs or is written: one line naming the parameter, its value and what
    would be valid (``xr3`` exits with status 2)."""


class Interrupted(StudyError):
    """A run stopped by Ctrl-C (or SIGTERM); the message says what was finished and what is left as it was
    (``xr3`` exits with status 130)."""


def available() -> list[str]:
    found = {p.stem for p in STUDIES.glob("*.ipynb")}
    return [s for s in ORDER if s in found]


def parameters(study: str) -> list[dict]:
    """Every parameter of a study: name, default, unit, meaning (from the package's declarations)."""
    _path(study)
    return _study.settings_table(study)


def _kernel_manager(socket_dir: str, started: list):
    """The notebook kernel over local IPC sockets in ``socket_dir`` (its own folder, so that kernels
    running at the same time never share a socket) instead of TCP: nothing listens on a port, and the
    kernel has no reason to warn that it runs over TCP without encryption.  Each started manager is
    appended to ``started`` (so that an interrupted run can kill its kernel: :func:`_kill_kernels`)."""
    from jupyter_client.manager import AsyncKernelManager
    from traitlets import default

    class IPCKernelManager(AsyncKernelManager):
        @default("transport")
        def _default_transport(self):
            return "ipc"

        @default("ip")
        def _default_ip(self):
            return os.path.join(socket_dir, "kernel")

        @default("connection_file")
        def _default_connection_file(self):          # not in Jupyter's runtime folder: removed with the run's
            return os.path.join(socket_dir, "kernel.json")

        async def start_kernel(self, **kw):
            # the kernel's own log (its shutdown chatter) goes to a file, shown when a run fails
            kw.setdefault("stderr", open(os.path.join(socket_dir, "kernel.log"), "ab"))
            started.append(self)
            return await super().start_kernel(**kw)
    return IPCKernelManager


def _quiet() -> None:
    """After an interrupt: no word from papermill's client or from asyncio about the kernel this run kills, or
    about the cell it was waiting for ("Kernel died while waiting for execute reply", "Task exception was never
    retrieved"): the run's one line says what happened."""
    import logging
    for name in ("papermill", "asyncio", "traitlets"):
        logging.getLogger(name).setLevel(logging.CRITICAL + 1)


def _kill_kernels(managers: list) -> None:
    """SIGKILL the process group of every kernel started for a run (jupyter_client starts each in a session of its
    own, which a Ctrl-C at the terminal does not reach): no kernel goes on computing, or writes its dataset,
    after the run it belongs to has stopped; its own workers die with it."""
    import signal
    for km in managers:
        pid = getattr(getattr(km, "provisioner", None), "pid", None)
        if pid is None:
            continue
        try:
            os.killpg(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            try:
                os.kill(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        try:
            os.waitpid(pid, 0)
        except (ChildProcessError, OSError):
            pass


def _path(study: str) -> Path:
    path = STUDIES / f"{study}.ipynb"
    if study not in ORDER or not path.exists():
        raise ParameterError(f"unknown study {study!r}: available are {', '.join(available())}")
    return path


def check(study: str, params: dict | None = None, *, results_dir: Path | None = None, folders: bool = True) -> dict:
    """The parameters of a run of ``study`` with ``results_dir`` made absolute, every name and value checked (as
    ``CraftParams`` and the study's ``Settings`` check them) and (``folders``) the results folder made writable,
    or a one-line :class:`ParameterError`; nothing else is written."""
    _path(study)
    # a tuple (``-p speeds_kts 20,30`` to Python) is a list: papermill would inject it as the text "(20, 30)"
    params = {k: list(v) if isinstance(v, tuple) else v for k, v in dict(params or {}).items()}
    try:
        _study.resolve(study, params)
    except ValueError as err:
        message = str(err)
        raise ParameterError(message if message.startswith(f"study {study!r}") else f"study {study!r}: {message}") from None
    params["results_dir"] = str(Path(results_dir or params.get("results_dir") or RESULTS).resolve())
    if folders:
        writable(Path(params["results_dir"]), "results_dir")
    return params


def run(study: str, params: dict | None = None, *, output: Path | None = None,
        results_dir: Path | None = None, log_output: bool = False) -> Path:
    """Execute one study with papermill; returns the executed notebook's path.

    Every parameter is checked (:func:`check`) before anything runs.  ``results_dir`` (or a ``results_dir``
    parameter; default ``results/``) receives the dataset.  The executed notebook replaces ``output`` only on
    success.  A Ctrl-C (or a SIGTERM turned into ``SystemExit`` in a worker) kills the kernel at once, leaves the
    chapter in place as it was and raises :class:`Interrupted`.
    """
    import papermill
    params = check(study, params, results_dir=results_dir)
    output = Path(output or CHAPTERS / f"{study}.ipynb")
    writable(output.parent, "the chapters folder")
    failed = _failure_marker(output)
    _sweep_partials(output.parent)
    from xr3model.study.io import remove_stale_partials
    remove_stale_partials(params["results_dir"])
    # the kernel's sockets, connection file and log, and the executed notebook until the run has succeeded, sit in
    # a folder of the run's own in the temporary directory (removed at the end; a killed run's by the next run):
    # nothing half-made is ever in the chapters folder, where a book build would find it
    sockets = tempfile.mkdtemp(prefix=f"{_SOCKETS}{os.getpid()}-")
    scratch = os.path.join(sockets, f"{study}.ipynb")
    kernels: list = []
    try:
        papermill.execute_notebook(str(_path(study)), scratch, parameters=params, cwd=str(ROOT),
                                   kernel_name="python3", progress_bar=False, log_output=log_output,
                                   kernel_manager_class=_kernel_manager(sockets, kernels),
                                   # the scratch copy is written once, at the end (or with the error), not
                                   # after every cell: 49 writes and 0.55 s of the runner's CPU for trim_table
                                   request_save_on_cell_execute=False,
                                   # every output is in and the dataset closed when the last cell returns: a
                                   # graceful shutdown would only wait 0.6 s more for the kernel to exit
                                   shutdown_kernel="immediate")
        _stamp(scratch, study, params, output=output)
        _publish(scratch, output)
        failed.unlink(missing_ok=True)
    except papermill.PapermillExecutionError as err:
        message = f"study {study!r} failed: {err.ename}: {err.evalue}"
        _mark(failed, message)
        raise StudyError(message) from None
    except (KeyboardInterrupt, SystemExit) as err:
        _quiet()
        _kill_kernels(kernels)
        # the state a failure leaves: the chapter as it was, marked, so that neither the book nor `xr3 all` takes
        # the previous run for this one
        _mark(failed, f"study {study!r} was interrupted; rerun it")
        if isinstance(err, SystemExit):                 # a stopped worker (workers.stop): it is leaving anyway
            raise
        raise Interrupted(f"study {study!r} interrupted: {_shown(output)} is as it was before the run "
                          f"({'the previous run' if output.exists() else 'none yet'}), marked as not finished; "
                          f"rerun it to finish") from None
    except OSError as err:                 # a full disk, a folder gone: one line naming the cause
        _mark(failed, f"study {study!r} did not complete")
        cause = _os_cause(err)
        log = Path(sockets, "kernel.log")
        if not cause.startswith("no space left") and log.exists() and log.stat().st_size:
            sys.stderr.write(log.read_text(errors="replace")[-4000:])
        raise StudyError(f"study {study!r} did not complete: {type(err).__name__}: {cause}") from None
    except Exception:                      # the kernel died or could not start: its log says why
        log = Path(sockets, "kernel.log")
        _mark(failed, f"study {study!r} did not complete")
        if log.exists():
            sys.stderr.write(log.read_text(errors="replace")[-4000:])
        raise
    finally:
        shutil.rmtree(sockets, ignore_errors=True)
    return output


def _publish(scratch: str, output: Path) -> None:
    """Copy the executed notebook beside ``output`` under a hidden scratch name and rename it into place (the
    temporary directory may be another file system): the chapter is replaced whole or not at all."""
    fd, near = tempfile.mkstemp(prefix=f".{output.stem}.{os.getpid()}.", suffix=".partial.ipynb", dir=output.parent)
    os.close(fd)
    try:
        shutil.copyfile(scratch, near)
        os.replace(near, output)
    finally:
        Path(near).unlink(missing_ok=True)


def _mark(marker: Path, message: str) -> None:
    """Write a failure marker; a disk too full even for it does not hide the error being reported."""
    try:
        marker.write_text(message + "\n")
    except OSError:
        pass


def _os_cause(err: OSError) -> str:
    """An OSError in one line naming its cause (a full disk says so: :func:`xr3model.study.io.write_cause`)."""
    from xr3model.study.io import write_cause
    return write_cause(err, Path(getattr(err, "filename", None) or CHAPTERS))


def _shown(path: Path) -> str:
    """A path as the user should see it: relative to the working folder when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


#: Prefix of a run's kernel-socket folder in the temporary directory, followed by the runner's pid.
_SOCKETS = "xr3-kernel-"


def _sweep_partials(folder: Path) -> None:
    """Remove the scratch notebooks and kernel-socket folders of runs whose process is gone (killed before
    it could clean up)."""
    debris = [(p, p.name.split(".")[2]) for p in folder.glob(".*.partial.ipynb")]
    debris += [(p, p.name[len(_SOCKETS):].split("-")[0]) for p in Path(tempfile.gettempdir()).glob(f"{_SOCKETS}*")]
    for path, pid in debris:
        try:
            os.kill(int(pid), 0)             # still running: leave it
        except ProcessLookupError:
            if path.is_dir():
                shutil.rmtree(path, ignore_errors=True)
            else:
                path.unlink(missing_ok=True)
        except (ValueError, IndexError, PermissionError):
            pass


def writable(folder: Path, name: str) -> None:
    """Make ``folder`` (and its parents) or fail in one line saying why (:class:`ParameterError`), before anything
    runs."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=folder, prefix=".xr3-write-check-")
        probe.close()
    except OSError as err:
        raise ParameterError(f"{name}={str(folder)!r} cannot be written: {err.strerror or err}") from None


def _failure_marker(chapter: Path) -> Path:
    """The file that says the last run of a chapter failed (the book refuses to publish it)."""
    return chapter.with_name(f".{chapter.stem}.failed")


def _stamp(notebook: str | Path, study: str, params: dict, output: Path | None = None) -> None:
    """Record in the executed notebook the digest of its inputs, for the book's staleness check, and
    lay it out for the book (:func:`_for_the_book`).  The digest is the one the run wrote into its dataset
    (``study.from_notebook``: the same parameters, read by the kernel), not computed again here."""
    import nbformat
    from xr3model.study.io import stored_digest
    digest = stored_digest(Path(params["results_dir"]) / f"{study}.nc")
    if not digest:
        raise StudyError(f"study {study!r} wrote no dataset with an inputs digest to {params['results_dir']}")
    nb = nbformat.read(notebook, as_version=4)
    nb.metadata["xr3"] = dict(study=study, parameters=params, inputs_sha256=digest)
    if output is not None and "papermill" in nb.metadata:     # where the chapter is, not the scratch copy
        nb.metadata["papermill"]["output_path"] = str(output)
    _for_the_book(nb, study, params)
    nbformat.write(nb, notebook)


#: Tags a notebook author sets on a cell to choose its layout; a cell without one gets ``hide-input``.
#: ``show-input`` marks a cell whose code is the point (it is shown).
LAYOUT_TAGS = {"show-input", "hide-input", "remove-input", "hide-cell", "remove-cell", "hide-output", "remove-output"}


def _for_the_book(nb, study: str, params: dict) -> None:
    """The executed notebook as the book shows it (every chapter alike, nothing done by hand):

    * papermill's injected-parameters cell (which holds the absolute ``results_dir`` of the machine that ran
      it) becomes one line saying which parameters differ from the thesis defaults and the command that
      reruns the chapter;
    * every code cell's source is hidden behind a toggle (``hide-input``) unless the notebook tagged it
      otherwise (``show-input`` where reading the code is the point);
    * each figure drawn by :func:`xr3model.book.report.figure` gets a cell of its own whose metadata carries its
      caption and label, so that myst-nb renders it as a numbered, captioned figure.
    """
    import nbformat
    from xr3model.study.io import command_value
    cells = []
    for cell in nb.cells:
        tags = list(cell.metadata.get("tags", []))
        if "injected-parameters" in tags:
            if study not in GATHERING:
                changed = {k: v for k, v in params.items() if k != "results_dir"}
                command = " ".join([f"xr3 studies run {study}"] + [f"-p {k} {command_value(v)}" for k, v in changed.items()])
                what = ("the thesis defaults, except " + ", ".join(f"`{k} = {v!r}`" for k, v in changed.items())
                        if changed else "every parameter at its thesis default")
                cells.append(nbformat.v4.new_markdown_cell(
                    f"**This run:** {what}. Rerun it with `{command}`; the parameters cell above (hidden) lists "
                    f"every parameter with its unit.", metadata={"tags": ["xr3-this-run"]}))
            continue
        if cell.cell_type != "code":
            cells.append(cell)
            continue
        if not LAYOUT_TAGS & set(tags):
            cell.metadata["tags"] = tags + ["hide-input"]
        cells += _split_figures(cell)
    nb.cells = cells


def _split_figures(cell) -> list:
    """``cell``, and after it one cell (source hidden) per captioned figure among its outputs, with the
    outputs between figures kept in order: myst-nb gives a figure caption to a whole cell."""
    import copy
    figure = [o.get("metadata", {}).get("xr3", {}).get("figure") for o in cell.get("outputs", [])]
    if not any(figure):
        return [cell]
    groups, current = [], []
    for output, fig in zip(cell.outputs, figure):
        if fig:
            if current:
                groups.append((current, None))
            groups.append(([output], fig))
            current = []
        else:
            current.append(output)
    if current:
        groups.append((current, None))
    cells = []
    for i, (outputs, fig) in enumerate(groups):
        part = copy.deepcopy(cell)
        part.outputs = outputs
        if i > 0:                                     # myst-nb skips a cell without source: a comment holds it
            part.source = f"# output {i + 1} of the cell above (its source is hidden with it)"
            part.metadata["tags"] = [t for t in part.metadata.get("tags", []) if t not in LAYOUT_TAGS] + ["remove-input"]
            if "id" in part:
                part["id"] = f"{cell['id'][:56]}-{i}"
        if fig:
            part.metadata["mystnb"] = {"figure": {"caption": fig["caption"], "name": fig["name"]},
                                       "image": {"alt": fig.get("alt", fig["caption"])}}
        cells.append(part)
    return cells


def recorded(chapter: Path) -> dict:
    """The ``xr3`` metadata of an executed chapter ({} when there is none)."""
    import nbformat
    try:
        return dict(nbformat.read(chapter, as_version=4).metadata.get("xr3", {}))
    except Exception:                     # missing, not JSON, not a notebook (nbformat's ValidationError)
        return {}


def is_current(study: str, chapter: Path, params: dict | None = None) -> bool:
    """Whether an executed chapter was made from today's inputs (parameters, notebook, package
    source, lock and, for a gathering page, the datasets it gathers) and its dataset is still there
    with the same digest.  ``params`` given (``{}``: the thesis defaults, as ``xr3 all`` runs them), the
    chapter must also have been made with those parameters, its dataset in ``results_dir`` (default
    ``results/``): a chapter made by ``xr3 studies run -p …`` with other values, or into another folder, is
    not current for it."""
    meta = recorded(chapter)
    if meta.get("study") != study or _failure_marker(chapter).exists():
        return False
    made_with = dict(meta.get("parameters", {}))
    if params is not None:
        params = {**params, "results_dir": str(Path(params.get("results_dir") or RESULTS).resolve())}
        if Path(made_with.get("results_dir", RESULTS)).resolve() != Path(params["results_dir"]):
            return False
    else:
        params = made_with
    try:
        now = _study.inputs_digest(study, params)
    except (ValueError, TypeError):
        return False
    dataset = Path(params.get("results_dir", RESULTS)) / f"{study}.nc"
    from xr3model.study.io import stored_digest
    return meta.get("inputs_sha256") == now and stored_digest(dataset) == now


#: Studies started first by :func:`run_all`, in this order, when no earlier run of theirs says how long they take
#: (a fresh clone): the describing-function chapter's non-linear runs take nearly as long as all the others
#: together (75–88 s against 4–20 s each in the main job here), and of the others the longest go first, so
#: the slot beside it does not end on a 20-s study (ride_control started last once ended a fresh main job 6 s
#: after the describing-function chapter).
LONGEST = ("describing_function", "ride_control", "irregular_nonlinear", "root_locus", "sea_trial", "irregular_seas")


def _cores() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _last_duration(study: str) -> float | None:
    """Seconds the last run of ``study`` took (papermill's record in its chapter), or None."""
    import nbformat
    try:
        return float(nbformat.read(CHAPTERS / f"{study}.ipynb", as_version=4).metadata["papermill"]["duration"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _timed(study: str) -> tuple[str, float]:
    import time
    t0 = time.perf_counter()
    run(study)
    return study, time.perf_counter() - t0


def run_all(force: bool = False, log=print, jobs: int = 2) -> list[tuple[str, str, float]]:
    """Every study with the thesis defaults, skipping those whose chapter and dataset are current
    (unless ``force``): the chapters ``jobs`` at a time in worker processes (the longest first, by their
    last run's time), then the gathering pages the same way; one line per study (its time, run or
    reused) and a total.  Returns (study, "ran" | "reused", seconds) per study, in book order."""
    import time
    from concurrent.futures import as_completed
    from xr3model.study.workers import pool
    start = time.perf_counter()
    done = {}
    most = _cores()
    if jobs > most:
        log(f"{'--jobs':22s} {jobs} capped at {most}, the cores of this machine")
        jobs = most

    def record(name, seconds):
        done[name] = ("ran", seconds)
        log(f"{name:22s} ran in {seconds:6.1f} s")

    def stale(name):                              # made from other inputs, or not with the thesis defaults
        if force or not is_current(name, CHAPTERS / f"{name}.ipynb", params={}):
            return True
        done[name] = ("reused", 0.0)
        log(f"{name:22s} reused (inputs unchanged)")
        return False

    def run_many(names):
        names = sorted(names, key=lambda s: -(_last_duration(s) or (1e9 - LONGEST.index(s) if s in LONGEST else 0.0)))
        if jobs == 1 or len(names) < 2:
            for name in names:
                record(*_timed(name))
            return
        # left on a failure, the pool cancels the queued studies and lets the running ones finish; on a Ctrl-C
        # it stops them at once (workers.Pool)
        with pool(min(jobs, len(names))) as workers:
            for fut in as_completed([workers.submit(_timed, s) for s in names]):
                record(*fut.result())

    try:
        run_many([s for s in available() if s not in GATHERING and stale(s)])
        run_many([s for s in available() if s in GATHERING and stale(s)])
    except (KeyboardInterrupt, Interrupted):
        ran = [s for s, (how, _) in done.items() if how == "ran"]
        raise Interrupted(f"xr3 all interrupted: {len(ran)} studies ran and are kept"
                          f"{' (' + ', '.join(ran) + ')' if ran else ''}; the other chapters are as they were; "
                          f"`xr3 all` again runs only what is left") from None
    ran = sum(1 for how, _ in done.values() if how == "ran")
    log(f"{'all studies':22s} {ran} ran, {len(done) - ran} reused, {time.perf_counter() - start:.1f} s "
        f"({jobs} at a time)")
    return [(s, *done[s]) for s in available() if s in done]


def _not_here(study: str) -> str | None:
    """Why the chapter of ``study`` cannot be laid into the book although it may be current for its own inputs:
    its dataset went to another folder than ``results/``, where the chapter's download link points (a chapter run
    with ``-p results_dir elsewhere`` would offer another run's dataset), or that dataset is missing."""
    made = recorded(CHAPTERS / f"{study}.ipynb").get("parameters", {})
    if study in GATHERING:
        return None
    there = Path(made.get("results_dir") or RESULTS).resolve()
    if there != Path(RESULTS).resolve():
        return f"{study} (run into {_shown(there)}, but its download is {_shown(Path(RESULTS) / f'{study}.nc')})"
    return None


def _missing_dataset(study: str) -> bool:
    """Whether the dataset an executed chapter records having written is gone (a chapter without a record is
    merely stale)."""
    made = recorded(CHAPTERS / f"{study}.ipynb").get("parameters")
    return made is not None and not (Path(made.get("results_dir") or RESULTS) / f"{study}.nc").exists()


#: The folder a book build writes into (beside ``_build/html``, which it replaces only on success).
STAGING = "_staging"


def build_book(current=()) -> None:
    """``jupyter-book build book -W --keep-going`` with the executed chapters (execution off).

    Refuses, before building, a chapter that is missing, whose last run failed or was interrupted, that is stale
    (made from other inputs than today's: see :func:`is_current`), whose dataset is missing, or whose dataset went
    to another folder than ``results/`` (its download link would offer another run's); ``current`` names studies
    the caller has just run or found current (:func:`run_all`), which are not checked again (the check imports
    every chapter and digests its sources: 4 s for the book's 16).

    The book is built in ``book/_build/_staging`` (kept between builds, so that Sphinx rebuilds only what changed)
    and its HTML replaces ``book/_build/html`` only when the build succeeded: a failed or interrupted build leaves
    the published book as it was."""
    missing = [s for s in available() if not (CHAPTERS / f"{s}.ipynb").exists()]
    if missing:
        raise StudyError(f"chapters not yet executed: {', '.join(missing)}; run `xr3 all` or `xr3 studies run` first")
    failed = [s for s in available() if _failure_marker(CHAPTERS / f"{s}.ipynb").exists()]
    if failed:
        raise StudyError(f"the last run of {', '.join(failed)} failed or was interrupted; rerun "
                         f"{'it' if len(failed) == 1 else 'them'} (`xr3 all` reruns exactly those) before building "
                         f"the book")
    unchecked = [s for s in available() if s not in current]
    elsewhere = [why for why in map(_not_here, unchecked) if why]
    if elsewhere:
        raise StudyError(f"chapters not run into {_shown(RESULTS)}: {'; '.join(elsewhere)}; rerun them with the "
                         f"thesis defaults (`xr3 all`)")
    stale = [s for s in unchecked if not is_current(s, CHAPTERS / f"{s}.ipynb")]
    gone = [s for s in stale if s not in GATHERING and _missing_dataset(s)]
    stale = [s for s in stale if s not in gone]
    if gone or stale:
        raise StudyError("; ".join(
            ([f"the datasets of {', '.join(gone)} are missing from {_shown(RESULTS)}"] if gone else []) +
            ([f"stale chapters (their inputs changed since they ran): {', '.join(stale)}"] if stale else [])) +
            "; rerun them (`xr3 all` reruns exactly those)")
    _sweep_partials(CHAPTERS)                       # a killed run's scratch notebook (none is in progress there)
    build = BOOK / "_build"
    staging = build / STAGING
    cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(BOOK), "-W", "--keep-going",
           "--path-output", str(staging)]
    # Sphinx rebuilds a page only when its source is newer than its HTML, so a build stopped half-way (a Ctrl-C, a
    # kill) or failed could leave a half-written page that the next build keeps: the marker, there until a build
    # succeeds, makes the next one rebuild every page
    incomplete = build / ".xr3-build-incomplete"
    if incomplete.exists():
        cmd.append("--all")
    incomplete.parent.mkdir(parents=True, exist_ok=True)
    incomplete.touch()
    try:
        out = subprocess.run(cmd, capture_output=True, text=True)
    except KeyboardInterrupt:
        raise Interrupted(f"the book build was interrupted: {_shown(build / 'html')} is as it was; "
                          "the next `xr3 book` rebuilds every page") from None
    if out.returncode != 0:
        sys.stderr.write((out.stdout + out.stderr)[-6000:])
        raise StudyError(f"the book build failed (warnings count as errors; {_shown(build / 'html')} is as it was); "
                         "its log ends above")
    _replace_html(staging / "_build" / "html", build / "html")
    incomplete.unlink(missing_ok=True)


def _replace_html(built: Path, published: Path) -> None:
    """Copy the staged HTML beside ``published`` and swap it in with two renames."""
    if not built.is_dir():
        raise StudyError(f"the book build wrote no HTML to {_shown(built)}")
    fresh = published.with_name(f".html.{os.getpid()}.new")
    old = published.with_name(f".html.{os.getpid()}.old")
    shutil.rmtree(fresh, ignore_errors=True)
    try:
        shutil.copytree(built, fresh)
        if published.exists():
            os.replace(published, old)
        os.replace(fresh, published)
    except OSError as err:
        if old.exists() and not published.exists():
            os.replace(old, published)
        raise StudyError(f"the built book could not be published to {_shown(published)}: "
                         f"{_os_cause(err)}; it is as it was") from None
    finally:
        shutil.rmtree(fresh, ignore_errors=True)
        shutil.rmtree(old, ignore_errors=True)
