"""Thumbnails in the figure index: after the build, each "figure in <chapter>" link of
``chapters/figure_index.html`` gets a small picture of the figure it points at (a 120 px PNG written beside
the book's images, about 5 kB, so that the page stays light)."""

from __future__ import annotations

import hashlib
import html
import re
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)
_LINK = re.compile(r'<a href="([a-z_0-9]+\.html)#([^"]+)">(figure in [^<]*)</a>')
WIDTH = 120


def _image_of(page: Path, label: str) -> str | None:
    text = page.read_text(encoding="utf-8") if page.exists() else ""
    m = re.search(rf'<figure[^>]*\bid="{re.escape(label)}"[^>]*>.*?<img[^>]*\bsrc="([^"]+)"', text, re.S)
    return m.group(1) if m else None


def _thumbs(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    from PIL import Image
    out = Path(app.outdir)
    index = out / "chapters" / "figure_index.html"
    if not index.exists():
        return
    folder = out / "_images" / "thumbs"
    folder.mkdir(parents=True, exist_ok=True)
    chapters = index.parent

    def add(m):
        src = _image_of(chapters / m.group(1), m.group(2))
        if not src:
            return m.group(0)
        image = (chapters / src).resolve()
        name = hashlib.sha1(image.name.encode()).hexdigest()[:16] + ".png"
        thumb = folder / name
        if not thumb.exists():
            with Image.open(image) as im:
                im = im.convert("RGB")
                im.thumbnail((WIDTH, WIDTH * 3))
                im.quantize(colors=64).save(thumb, optimize=True)
        return (f'<a href="{m.group(1)}#{m.group(2)}">{m.group(3)}'
                f'<img class="xr3-thumb" src="../_images/thumbs/{name}" alt="{html.escape(m.group(3))}" '
                f'width="{WIDTH}"></a>')
    text = index.read_text(encoding="utf-8")
    if 'class="xr3-thumb"' in text:
        return
    index.write_text(_LINK.sub(add, text), encoding="utf-8")


def setup(app):
    app.connect("build-finished", _thumbs)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
