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

__all__ = ["ORDER", "GATHERING", "BOOK", "CHAPTERS", "RESULTS", "ROOT", "STUDIES", "StudyError", "available",
           "parameters", "run", "run_all", "build_book"]


class StudyError(RuntimeError):
    """A study could not be run; the message is one line for the user."""


def available() -> list[str]:
    found = {p.stem for p in STUDIES.glob("*.ipynb")}
    return [s for s in ORDER if s in found]


def parameters(study: str) -> list[dict]:
    """Every parameter of a study: name, default, unit, meaning (from the package's declarations)."""
    _path(study)
    return _study.settings_table(study)


def _kernel_manager(socket_dir: str):
    """The notebook kernel over local IPC sockets in ``socket_dir`` (its own folder, so that kernels
    running at the same time never share a socket) instead of TCP: nothing listens on a port, and the
    kernel has no reason to warn that it runs over TCP without encryption."""
    from jupyter_client.manager import AsyncKernelManager
    from traitlets import default

    class IPCKernelManager(AsyncKernelManager):
        @default("transport")
        def _default_transport(self):
            return "ipc"

        @default("ip")
        def _default_ip(self):
            return os.path.join(socket_dir, "kernel")

        async def start_kernel(self, **kw):
            # the kernel's own log (its shutdown chatter) goes to a file, shown when a run fails
            kw.setdefault("stderr", open(os.path.join(socket_dir, "kernel.log"), "ab"))
            return await super().start_kernel(**kw)
    return IPCKernelManager


def _path(study: str) -> Path:
    path = STUDIES / f"{study}.ipynb"
    if study not in ORDER or not path.exists():
        raise StudyError(f"unknown study {study!r}: available are {', '.join(available())}")
    return path


def run(study: str, params: dict | None = None, *, output: Path | None = None,
        results_dir: Path | None = None, log_output: bool = False) -> Path:
    """Execute one study with papermill; returns the executed notebook's path.

    Every parameter is checked (names and values, as ``CraftParams`` and the study's ``Settings``
    check them) before anything runs.  ``results_dir`` (or a ``results_dir`` parameter; default
    ``results/``) receives the dataset.  The executed notebook replaces ``output`` only on success.
    """
    import papermill
    params = dict(params or {})
    try:
        _study.resolve(study, params)
    except ValueError as err:
        raise StudyError(f"study {study!r}: {err}") from None
    params["results_dir"] = str(Path(results_dir or params.get("results_dir") or RESULTS).resolve())
    _writable(Path(params["results_dir"]), "results_dir")
    output = Path(output or CHAPTERS / f"{study}.ipynb")
    _writable(output.parent, "the chapters folder")
    failed = _failure_marker(output)
    _sweep_partials(output.parent)
    fd, scratch = tempfile.mkstemp(prefix=f".{study}.{os.getpid()}.", suffix=".partial.ipynb", dir=output.parent)
    os.close(fd)
    sockets = tempfile.mkdtemp(prefix=f"{_SOCKETS}{os.getpid()}-")
    try:
        papermill.execute_notebook(str(_path(study)), scratch, parameters=params, cwd=str(ROOT),
                                   kernel_name="python3", progress_bar=False, log_output=log_output,
                                   kernel_manager_class=_kernel_manager(sockets),
                                   # the scratch copy is written once, at the end (or with the error), not
                                   # after every cell: 49 writes and 0.55 s of the runner's CPU for trim_table
                                   request_save_on_cell_execute=False,
                                   # every output is in and the dataset closed when the last cell returns: a
                                   # graceful shutdown would only wait 0.6 s more for the kernel to exit
                                   shutdown_kernel="immediate")
        _stamp(scratch, study, params)
        os.replace(scratch, output)
        failed.unlink(missing_ok=True)
    except papermill.PapermillExecutionError as err:
        message = f"study {study!r} failed: {err.ename}: {err.evalue}"
        failed.write_text(message + "\n")
        raise StudyError(message) from None
    except Exception:                      # the kernel died or could not start: its log says why
        log = Path(sockets, "kernel.log")
        failed.write_text(f"study {study!r} did not complete\n")
        if log.exists():
            sys.stderr.write(log.read_text(errors="replace")[-4000:])
        raise
    finally:
        Path(scratch).unlink(missing_ok=True)
        shutil.rmtree(sockets, ignore_errors=True)
    return output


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


def _writable(folder: Path, name: str) -> None:
    """Make ``folder`` (and its parents) or fail in one line saying why, before anything runs."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=folder, prefix=".xr3-write-check-")
        probe.close()
    except OSError as err:
        raise StudyError(f"{name}={str(folder)!r} cannot be written: {err.strerror or err}") from None


def _failure_marker(chapter: Path) -> Path:
    """The file that says the last run of a chapter failed (the book refuses to publish it)."""
    return chapter.with_name(f".{chapter.stem}.failed")


def _stamp(notebook: str | Path, study: str, params: dict) -> None:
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
    except (OSError, ValueError):
        return {}


def is_current(study: str, chapter: Path) -> bool:
    """Whether an executed chapter was made from today's inputs (parameters, notebook, package
    source, lock and, for a gathering page, the datasets it gathers) and its dataset is still there
    with the same digest."""
    meta = recorded(chapter)
    if meta.get("study") != study or _failure_marker(chapter).exists():
        return False
    params = dict(meta.get("parameters", {}))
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

    def record(name, seconds):
        done[name] = ("ran", seconds)
        log(f"{name:22s} ran in {seconds:6.1f} s")

    def stale(name):
        if force or not is_current(name, CHAPTERS / f"{name}.ipynb"):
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
        with pool(min(jobs, len(names))) as workers:
            futures = [workers.submit(_timed, s) for s in names]
            try:
                for fut in as_completed(futures):
                    record(*fut.result())
            except BaseException:
                for f in futures:
                    f.cancel()
                raise

    run_many([s for s in available() if s not in GATHERING and stale(s)])
    run_many([s for s in available() if s in GATHERING and stale(s)])
    ran = sum(1 for how, _ in done.values() if how == "ran")
    log(f"{'all studies':22s} {ran} ran, {len(done) - ran} reused, {time.perf_counter() - start:.1f} s "
        f"({jobs} at a time)")
    return [(s, *done[s]) for s in available() if s in done]


def build_book(current=()) -> None:
    """``jupyter-book build book -W --keep-going`` with the executed chapters (execution off).

    Refuses, before building, a chapter that is missing, whose last run failed, or that is stale
    (made from other inputs than today's: see :func:`is_current`); ``current`` names studies the caller
    has just run or found current (:func:`run_all`), which are not checked again (the check imports every
    chapter and digests its sources: 4 s for the book's 16)."""
    missing = [s for s in available() if not (CHAPTERS / f"{s}.ipynb").exists()]
    if missing:
        raise StudyError(f"chapters not yet executed: {', '.join(missing)}; run `xr3 all` or `xr3 studies run` first")
    failed = [s for s in available() if _failure_marker(CHAPTERS / f"{s}.ipynb").exists()]
    if failed:
        raise StudyError(f"the last run of {', '.join(failed)} failed; fix it and rerun it before building the book")
    stale = [s for s in available() if s not in current and not is_current(s, CHAPTERS / f"{s}.ipynb")]
    if stale:
        raise StudyError(f"stale chapters (their inputs changed since they ran): {', '.join(stale)}; "
                         f"rerun them (`xr3 all` reruns exactly those)")
    cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(BOOK), "-W", "--keep-going"]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.stderr.write((out.stdout + out.stderr)[-6000:])
        raise StudyError("the book build failed (warnings count as errors); its log ends above")
