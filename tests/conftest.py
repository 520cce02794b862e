import os

# One BLAS thread per test process and per kernel or worker it starts, as the pipeline does (xr3model/pipeline):
# set before numpy loads.  With -n 2, threaded BLAS on these small matrices only fights for the two cores.
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import pytest

import golden as golden_data
from xr3model import CraftParams, linearize
from xr3model.model.trim import trim


@pytest.fixture(scope="session")
def params():
    return CraftParams()


@pytest.fixture(scope="session")
def op(params):
    return trim(params)


@pytest.fixture(scope="session")
def model(op):
    return linearize(op)


def _shared(tmp_path_factory):
    """The folder every pytest-xdist worker of this session sees (the base of the workers' own temp folders)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if base.name.startswith("popen-gw") else base


def once(tmp_path_factory, key: str, make, wait: bool = True) -> bool:
    """``make()`` done once per session, by whichever xdist worker asks first, under the lock ``key`` in the
    folder the workers share; the others wait for it (``wait=False``: return False at once instead)."""
    import fcntl
    shared = _shared(tmp_path_factory)
    done = shared / "done" / key
    with open(shared / f"{key}.lock", "w") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            return False
        if not done.exists():
            make()
            done.parent.mkdir(exist_ok=True)
            done.touch()
    return True


@pytest.fixture(scope="session")
def golden(tmp_path_factory):
    """``golden(study, wait=True)``: ``study`` run once per session (:func:`once`) with its parameters of
    tests/golden/params.json into the shared folder ``golden-run`` (``chapters/``, executed notebooks, and
    ``results/``, datasets); returns the folder, or None when ``wait`` is False and another worker is
    running the study."""
    from xr3model.pipeline import runner
    folder, params = _shared(tmp_path_factory) / "golden-run", golden_data.parameters()

    def run(study, wait=True):
        made = once(tmp_path_factory, f"golden-{study}", wait=wait, make=lambda: runner.run(
            study, params[study], output=folder / "chapters" / f"{study}.ipynb", results_dir=folder / "results"))
        return folder if made else None
    return run


@pytest.fixture(scope="session")
def short_chapter(tmp_path_factory):
    """A short time_validation run (0.3 s of craft time) through papermill, made once per session
    (:func:`once`), its results_dir given as a parameter: (chapter, results folder). Copy it to change it."""
    from xr3model.pipeline import runner
    folder = _shared(tmp_path_factory) / "short-run"
    chapter, results = folder / "chapters" / "time_validation.ipynb", folder / "elsewhere"
    once(tmp_path_factory, "short-run", lambda: runner.run(
        "time_validation", {"t_end_s": 0.3, "dt_s": 0.1, "results_dir": str(results)}, output=chapter))
    return chapter, results


@pytest.fixture(scope="session")
def golden_run(golden):
    """Every study run with its golden parameters (``golden``): the studies from the last one back,
    passing over those another worker is running (tests/test_studies.py asks for them one at a time from
    the first), then those, then the gathering pages, which read every study's dataset."""
    from xr3model.pipeline import runner
    studies = [s for s in golden_data.parameters() if s not in runner.GATHERING]
    busy = [s for s in reversed(studies) if golden(s, wait=False) is None]
    return [golden(s) for s in busy + list(runner.GATHERING)][-1]


def pytest_collection_modifyitems(items):
    """The golden studies first, one test each (tests/test_studies.py), so that the worker that does not
    build the book runs half of them beside the one that does (``golden_run``)."""
    items.sort(key=lambda item: "golden" not in item.fixturenames or "golden_run" in item.fixturenames)


@pytest.hookimpl(optionalhook=True)                 # a hook of pytest-xdist, absent under -p no:xdist
def pytest_xdist_make_scheduler(config, log):
    """Tests go to the xdist workers one at a time, except tests/test_book.py, whose tests share the book
    built from the golden runs and go to one worker together, first (the largest unit). (``--dist
    loadgroup`` would say this with a mark, but under pytest 9 xdist 3.8 cannot attach its group to a
    test's id, and the group is lost.)"""
    from xdist.scheduler import LoadScopeScheduling

    class BookTogether(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            path = nodeid.split("::", 1)[0]
            return path if path.endswith("test_book.py") else nodeid
    return BookTogether(config, log)
