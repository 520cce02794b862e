"""The study layer: each chapter's settings and ``run(params, settings)`` (``chapters/``), the registry that
orders and runs them (:mod:`.registry`), the dataset conventions (:mod:`.io`) and the digest of a run's inputs
(:mod:`.digest`).  ``from xr3model import study; study.run("trim_table", {...})`` is the registry's front."""

from xr3model.study.registry import ORDER, from_notebook, run

__all__ = ["ORDER", "from_notebook", "run"]
