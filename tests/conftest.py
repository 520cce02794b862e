import pytest

from xr3model import CraftParams, linearize, trim


@pytest.fixture(scope="session")
def params():
    return CraftParams()


@pytest.fixture(scope="session")
def op(params):
    return trim(params)


@pytest.fixture(scope="session")
def model(op):
    return linearize(op)


@pytest.fixture(scope="session")
def golden_run(tmp_path_factory):
    """Every study run once with the parameters of tests/golden/params.json, in book order: the folder
    holding ``chapters/`` (executed notebooks) and ``results/`` (datasets). Shared by the pytest-xdist
    workers (the first to ask runs them, under a lock; the others wait and reuse them)."""
    import fcntl

    from xr3model import runner
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if base.name.startswith("popen-gw") else base
    folder = shared / "golden-run"
    with open(shared / "golden-run.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (folder / "done").exists():
            params = runner.golden_parameters()
            for name, p in params.items():
                runner.run(name, p, output=folder / "chapters" / f"{name}.ipynb", results_dir=folder / "results")
            (folder / "done").write_text("\n".join(params) + "\n")
        fcntl.flock(lock, fcntl.LOCK_UN)
    return folder
