"""Serve MathJax from the book itself, so that equations typeset offline.

MathJax 3 comes from the npm package pinned in book/package-lock.json (``npm ci`` in scripts/setup-env,
into book/node_modules). It is copied into the built site at the end of the build, as
``_static/mathjax``: Jupyter Book 1 would inject every ``.js`` it finds under the source ``_static/``
into every page, so the package is kept out of the source tree's ``_static``.
"""

import shutil
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[1] / "node_modules" / "mathjax" / "es5"


def _config(app, config):
    if not (SOURCE / "tex-chtml.js").exists():
        raise RuntimeError(f"MathJax is not installed at {SOURCE}: run scripts/setup-env (npm ci --prefix book)")
    config.mathjax_path = "mathjax/tex-chtml.js"              # resolved against _static/ by Sphinx


def _copy(app, exception):
    if exception is None and app.builder.format == "html":
        shutil.copytree(SOURCE, Path(app.outdir) / "_static" / "mathjax", dirs_exist_ok=True)


def setup(app):
    app.connect("config-inited", _config)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
