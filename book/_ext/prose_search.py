"""Search indexes the prose only: the words of a chapter's code cells (hidden behind their toggles) and of its
outputs (tables of numbers, the claims table's quotes and keys) are not indexed, so the offline search finds
the pages that say something, not every page that prints a variable's name."""

from __future__ import annotations

from docutils import nodes
from sphinx.search import IndexBuilder

_SKIP = {"cell_input", "cell_output"}


def _prose(doctree):
    """A copy of ``doctree`` without its code cells' sources and outputs and without literal blocks."""
    doctree = doctree.deepcopy()
    for node in list(doctree.findall(nodes.Element)):
        if node.parent is not None and (isinstance(node, nodes.literal_block) or _SKIP & set(node.get("classes", []))):
            node.parent.remove(node)
    return doctree


def setup(app):
    if not getattr(IndexBuilder, "_xr3_prose_only", False):
        feed = IndexBuilder.feed

        def prose_feed(self, docname, filename, title, doctree):
            return feed(self, docname, filename, title, _prose(doctree))
        IndexBuilder.feed = prose_feed
        IndexBuilder._xr3_prose_only = True
    return {"parallel_read_safe": True, "parallel_write_safe": True}
