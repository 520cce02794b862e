"""The verdict first: each chapter's verdict box (``xr3model.book.report.verdict``, shown by the chapter's
claims cell, which sits after the data it judges) is moved to just under the chapter's title, so that a reader
sees it on the first screen at every width. A page keeps at most one box (the first)."""

from __future__ import annotations

import re

from docutils import nodes

_BOX = re.compile(r'<div class="xr3-verdict-box[^"]*"[^>]*>.*?</div>', re.S)


def _move(app, doctree, docname) -> None:
    found = None
    for raw in doctree.findall(nodes.raw):
        if "html" not in raw.get("format", "") or "xr3-verdict-box" not in raw.astext():
            continue
        text = raw.astext()
        m = _BOX.search(text)
        if not m:
            continue
        rest = text[:m.start()] + text[m.end():]
        raw.clear()
        raw += nodes.Text(rest)
        if found is None:
            found = m.group(0)
    if found is None:
        return
    section = next(iter(doctree.findall(nodes.section)), None)
    if section is None:
        return
    title = next((c for c in section.children if isinstance(c, nodes.title)), None)
    box = nodes.raw("", found, format="html")
    section.insert(section.index(title) + 1 if title is not None else 0, box)


def setup(app):
    app.connect("doctree-resolved", _move)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
