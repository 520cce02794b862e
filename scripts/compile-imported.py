"""Write the bytecode of what the project imports, by importing it (called by scripts/setup-env).

    .venv/bin/python scripts/compile-imported.py science|jupyter

The lock is installed without ``--compile-bytecode``: compiling all of its 8 000-odd modules took
20–26 s of the set-up, while the project imports some 2 900 of them.  Without bytecode on disk every
kernel would compile those again in memory (about 6 s each where ``PYTHONDONTWRITEBYTECODE`` is set,
as on this machine), so this imports them once with bytecode writing on, in two groups that setup-env runs
side by side:
``science``, the numerical stack and the package; ``jupyter``, the kernel, the runner, the book build and
the tests.  A module left out is compiled in memory where it is imported (slower, never wrong), except in a
kernel, which writes its own (setup-env registers it so).
"""

import importlib
import os
import pkgutil
import sys

sys.dont_write_bytecode = False
os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")    # debugpy's note on frozen modules, not needed here

GROUPS = {
    "science": ["numpy", "pandas", "xarray", "netCDF4", "control", "scipy.integrate", "scipy.optimize",
                "scipy.signal", "scipy.ndimage", "scipy.interpolate", "scipy.stats", "xr3model"],
    "jupyter": ["ipykernel.kernelapp", "ipykernel.ipkernel", "ipykernel.zmqshell", "ipykernel.debugger", "IPython.core.interactiveshell",
                "matplotlib_inline.backend_inline", "matplotlib.pyplot", "matplotlib.backends.backend_agg",
                "matplotlib.backends.backend_svg", "papermill", "papermill.engines", "nbclient", "nbformat",
                "jupyter_client.manager", "jupyter_book.cli.main", "sphinx.application", "sphinx.builders.html",
                "myst_nb", "myst_parser", "sphinx_book_theme", "pydata_sphinx_theme", "sphinx_design",
                "sphinx_copybutton", "sphinx_togglebutton", "sphinx_external_toc", "sphinx_multitoc_numbering",
                "sphinx_jupyterbook_latex", "sphinx_thebe", "sphinx_comments", "sphinxcontrib.bibtex",
                "pygments.lexers.python", "pygments.formatters.html", "myst_nb.sphinx_ext", "jupyter_cache.cache.main",
                "sqlalchemy.orm", "markdown_it.main", "mdit_py_plugins.dollarmath", "linkify_it", "jupyter_book.sphinx",
                "sphinx.cmd.build", "sphinx.builders.singlehtml", "sphinx.ext.mathjax", "sphinx.util.math",
                "sphinx.directives.code", "myst_nb.ext.glue.domain", "myst_parser.sphinx_ext.myst_refs",
                "sphinx_external_toc.events", "sphinx_jupyterbook_latex.events", "sphinxcontrib.applehelp",
                "sphinxcontrib.devhelp", "sphinxcontrib.htmlhelp", "sphinxcontrib.qthelp",
                "sphinxcontrib.serializinghtml", "alabaster", "a11y_pygments", "sphinx_design", "pytest", "xdist.plugin", "execnet",
                "playwright.sync_api", "dask.distributed"],
}


#: Packages imported with every module in them: the project's (chapters included), and what the book's theme and
#: directives load by name (the pygments styles of a11y_pygments, sphinx_design's directives).
WHOLE = ("xr3model", "a11y_pygments", "sphinx_design")


def main(group: str) -> None:
    if group not in GROUPS:
        sys.exit(f"compile-imported: group={group!r}: valid are {', '.join(GROUPS)}")
    for name in GROUPS[group]:
        module = importlib.import_module(name)
        if name in WHOLE:
            for info in pkgutil.walk_packages(module.__path__, name + "."):
                importlib.import_module(info.name)
        if name == "sphinx.application":       # the extensions every Sphinx application loads
            for extension in module.builtin_extensions:
                importlib.import_module(extension)


if __name__ == "__main__":
    main(*sys.argv[1:2] or [""])
