"""Light pages: the built site ships only what its pages use.

* Icons. The theme loads Font Awesome's whole SVG-with-JS bundle (1.5 MB of script on every page) to draw
  about fifteen icons. After the build, each ``<i class="fa-… fa-NAME">`` of every page is replaced by the
  inline SVG of that icon, taken from the theme's own bundle, and the bundle is replaced by a small script
  that knows only those icons (for the few the theme's script adds at run time).
* No Thebe: nothing here runs code in the browser, and sphinx-thebe's inline script, added twice, made every
  page log ``Identifier 'THEBE_JS_URL' has already been declared``.
* No source maps, no TrueType copies of the icon fonts (every browser that reads this site reads woff2),
  no copies of the notebooks under ``_sources`` (``html_copy_source: false`` in _config.yml; each chapter's
  notebook is offered once, as a download). The theme's "download source file" button, which would point at
  the missing ``_sources``, points at that download instead, or is removed where a page has none.
* The book's own tables (markdown and CSV tables of the prose pages) get each cell's column name as a
  ``data-label``, so that on a phone ``xr3.css`` can show each row as a small card instead of a table five
  columns wide in a 360 px column.
* The shipped notebooks name no folder of the machine that ran them: papermill's and the study layer's
  metadata (``input_path``, ``output_path``, ``results_dir``) become paths relative to the project.
"""

from __future__ import annotations

import bisect
import html
import json
import re
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)

# an icon element of the theme's templates: <i class="fa-solid fa-bars"></i> or <span class="fa-solid fa-list"></span>
_ELEMENT = re.compile(r'<(i|span)\s+([^>]*\bclass="[^"]*\bfa-[^"]*"[^>]*)>\s*</\1>')
_ATTR = re.compile(r'([\w:-]+)="([^"]*)"')
# an icon of the bundle: name:[width,height,[aliases],"unicode","path"] (the name quoted when it has a '-')
_ICON = re.compile(r'(?:"([a-z0-9-]+)"|\b([a-z][a-z0-9]*)):\[(\d+),(\d+),\[[^\]]*\],"[0-9a-f]+","(M[^"]*)"\]')
_PACK = re.compile(r'"fa[srb]"')
_STYLE_CLASSES = {"fa-solid", "fas", "fa-regular", "far", "fa-brands", "fab", "fa-classic"}
_RUNTIME = {"xmark"}          # icons that pydata-sphinx-theme.js creates at run time


def _solid_icons(bundle: str) -> dict[str, tuple[int, int, str]]:
    """name -> (width, height, path) of the solid pack of the theme's Font Awesome bundle."""
    marks = [m.start() for m in _PACK.finditer(bundle)]
    icons = [(m.start(), m.group(1) or m.group(2), int(m.group(3)), int(m.group(4)), m.group(5))
             for m in _ICON.finditer(bundle)]
    solid = {bisect.bisect(marks, pos) for pos, name, *_ in icons if name == "magnifying-glass"}
    return {name: (w, h, d) for pos, name, w, h, d in icons if bisect.bisect(marks, pos) in solid}


def _svg(icons, tag_attrs: str) -> str | None:
    attrs = dict(_ATTR.findall(tag_attrs))
    classes = attrs.pop("class", "").split()
    names = [c[3:] for c in classes if c.startswith("fa-") and c not in _STYLE_CLASSES and c[3:] in icons]
    if not names:
        return None
    w, h, d = icons[names[0]]
    keep = " ".join(c for c in classes if c not in _STYLE_CLASSES)
    title = attrs.get("title")
    extra = "".join(f' {k}="{v}"' for k, v in attrs.items())
    return (f'<svg class="svg-inline--fa {keep}"{extra} aria-hidden="true" focusable="false" role="img" '
            f'xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w} {h}">'
            + (f"<title>{html.escape(title)}</title>" if title else "")
            + f'<path fill="currentColor" d="{d}"></path></svg>')


_STUB = """/* Font Awesome, reduced by book/_ext/light_pages.py to the icons this book uses; the pages carry them
   inline, this draws the few that the theme's script adds at run time. Font Awesome Free, icons CC BY 4.0,
   code MIT (see fontawesome.js.LICENSE.txt). */
(function () {
  var I = %s;
  function swap(root) {
    (root.querySelectorAll ? root.querySelectorAll('i[class*="fa-"]') : []).forEach(function (el) {
      var name = Array.prototype.find.call(el.classList, function (c) { return I[c.slice(3)] && c.indexOf("fa-") === 0; });
      if (!name) return;
      var d = I[name.slice(3)], ns = "http://www.w3.org/2000/svg", svg = document.createElementNS(ns, "svg"),
          p = document.createElementNS(ns, "path");
      svg.setAttribute("class", "svg-inline--fa " + el.className);
      svg.setAttribute("viewBox", "0 0 " + d[0] + " " + d[1]); svg.setAttribute("aria-hidden", "true");
      p.setAttribute("fill", "currentColor"); p.setAttribute("d", d[2]); svg.appendChild(p);
      el.replaceWith(svg);
    });
  }
  function start() {
    swap(document);
    new MutationObserver(function (ms) { ms.forEach(function (m) { m.addedNodes.forEach(function (n) {
      if (n.nodeType === 1) swap(n.parentNode || n); }); }); }).observe(document.body, {childList: true, subtree: true});
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start); else start();
})();
"""


def _inline_icons(outdir: Path) -> None:
    bundle_path = outdir / "_static" / "scripts" / "fontawesome.js"
    if not bundle_path.exists():
        return
    bundle = bundle_path.read_text(encoding="utf-8")
    if bundle.startswith("/* Font Awesome, reduced"):
        # an incremental build: the bundle is the one reduced last time (Sphinx does not copy it again), and
        # the pages not written this time carry its icons already, so every icon it kept stays
        icons = json.loads(re.search(r"var I = (\{.*?\});", bundle, re.S).group(1))
        icons = {k: tuple(v) for k, v in icons.items()}
        used = set(icons)
    else:
        icons = _solid_icons(bundle)
        if "magnifying-glass" not in icons:
            logger.warning("light_pages: the theme's Font Awesome bundle has an unknown layout; it is left as it is")
            return
        used = set(_RUNTIME)
    for page in outdir.rglob("*.html"):
        text = page.read_text(encoding="utf-8")

        def replace(m):
            svg = _svg(icons, m.group(2))
            if svg is None:
                return m.group(0)
            used.update(c[3:] for c in re.findall(r"\bfa-[a-z0-9-]+", m.group(2)))
            return svg
        new = _ELEMENT.sub(replace, text)
        if new != text:
            page.write_text(new, encoding="utf-8")
    kept = {k: list(icons[k]) for k in sorted(used) if k in icons}
    bundle_path.write_text(_STUB % json.dumps(kept, separators=(",", ":")), encoding="utf-8")


_SOURCE_BUTTON = re.compile(r'<li><a href="[^"]*_sources/[^"]*"[^>]*btn-download-source-button[\s\S]*?</li>')
_DOWNLOAD = re.compile(r'class="reference download internal" download="" href="([^"]+)"')


def _source_buttons(outdir: Path) -> None:
    """The header's source download: the page's own notebook download, or no button."""
    for page in outdir.rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        m = _SOURCE_BUTTON.search(text)
        if not m:
            continue
        own = [h for h in _DOWNLOAD.findall(text) if Path(h).name == page.stem + ".ipynb"]
        button = re.sub(r'href="[^"]*"', f'href="{own[0]}" download=""', m.group(0), count=1) if own else ""
        page.write_text(text[:m.start()] + button + text[m.end():], encoding="utf-8")


_TABLE = re.compile(r'<table class="table[^"]*"[^>]*>.*?</table>', re.S)
_HEAD_CELL = re.compile(r'<th class="head[^"]*"[^>]*>(.*?)</th>', re.S)
_ROW = re.compile(r'(<tr[^>]*>)(.*?)(</tr>)', re.S)


def _label_cells(table: str) -> str:
    head = table.split("</thead>", 1)
    if len(head) != 2:
        return table
    labels = [html.escape(re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", c)).strip(), quote=True)
              for c in _HEAD_CELL.findall(head[0])]
    if not labels:
        return table

    def row(m):
        cells = iter(labels)
        return m.group(1) + re.sub(r"<td(?=[\s>])", lambda _: f'<td data-label="{next(cells, "")}"', m.group(2)) + m.group(3)
    return head[0] + "</thead>" + _ROW.sub(row, head[1])


def _table_labels(outdir: Path) -> None:
    for page in outdir.rglob("*.html"):
        text = page.read_text(encoding="utf-8")
        new = _TABLE.sub(lambda m: _label_cells(m.group(0)), text)
        if new != text:
            page.write_text(new, encoding="utf-8")


def _relative(value, project: Path):
    """An absolute path as the project sees it (relative to it, or the bare name); anything else unchanged."""
    if isinstance(value, dict):
        return {k: _relative(v, project) for k, v in value.items()}
    if isinstance(value, list):
        return [_relative(v, project) for v in value]
    if isinstance(value, str) and Path(value).is_absolute() and "\n" not in value:
        try:
            return str(Path(value).resolve().relative_to(project.resolve()))
        except ValueError:
            return Path(value).name
    return value


def _shipped_notebooks(outdir: Path, project: Path) -> None:
    for path in (outdir / "_downloads").rglob("*.ipynb"):
        nb = json.loads(path.read_text(encoding="utf-8"))
        meta = nb.get("metadata", {})
        for key in ("papermill", "xr3"):
            if key in meta:
                meta[key] = _relative(meta[key], project)
        path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def _prune(outdir: Path) -> None:
    static = outdir / "_static"
    for path in list(static.rglob("*.map")) + list(static.rglob("*.ttf")):
        path.unlink()
    for path in static.rglob("*"):                  # the comments that point at the removed maps
        if path.suffix in (".js", ".css") and path.is_file():
            text = path.read_text(encoding="utf-8", errors="surrogateescape")
            new = re.sub(r"\n?/[/*][#@] sourceMappingURL=[^\n]*", "", text)
            if new != text:
                path.write_text(new, encoding="utf-8", errors="surrogateescape")
    for name in ("webpack-macros.html", "sbt-webpack-macros.html", "sphinx-thebe.js", "sphinx-thebe.css"):
        (static / name).unlink(missing_ok=True)


def _page(app, pagename, templatename, context, doctree):
    """Drop sphinx-thebe's scripts and stylesheet from every page, and give the theme's colour mode a default
    (without one, its script logs "Got invalid theme mode" on a reader's first visit)."""
    if not context.get("default_mode"):
        context["default_mode"] = "auto"
    def thebe(asset):
        name = str(getattr(asset, "filename", asset) or "")
        return "thebe" in name or "THEBE" in str(getattr(asset, "attributes", {}).get("body", ""))
    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not thebe(a)]


def _finished(app, exception):
    if exception is None and app.builder.format == "html":
        outdir = Path(app.outdir)
        _inline_icons(outdir)
        _source_buttons(outdir)
        _table_labels(outdir)
        _shipped_notebooks(outdir, Path(app.srcdir).parent)
        _prune(outdir)


def setup(app):
    app.connect("html-page-context", _page, priority=900)
    app.connect("build-finished", _finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
