"""The book as a reader gets it: built from the golden runs of every study (conftest.golden_run), offline,
light, and read in headless Chromium at 1280 px and at phone width.

The browser test fails on any table, figure or equation wider than the text column, any console error,
any figure without a numbered caption or shown twice, any absolute path of a machine or Python warning text
in a page, any request that leaves the machine or fails, an equation not typeset, and a chapter page heavier
than 1.5 MB; it saves a screenshot of every page at both widths to a folder it prints, with ``checks.json``, what
it measured on each page: the first screen, or the whole page when ``XR3_BOOK_SHOTS`` names the folder.
"""

import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from xr3model.pipeline import runner

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
WIDTHS = {"desktop": 1280, "phone": 390}
#: Whole-page screenshots, for a reader who keeps them (``XR3_BOOK_SHOTS=<folder>``); CI keeps the first screen.
WHOLE_PAGES = bool(os.environ.get("XR3_BOOK_SHOTS"))
#: Bytes a chapter page may load (HTML, scripts, styles, fonts, images), uncompressed.
PAGE_BUDGET = 1_500_000
#: Absolute paths of a machine (POSIX and Windows), as text or in a URL.
MACHINE_PATH = re.compile(r"(?<![\w.:/])(?:/(?:tmp|work|home|root|Users|private|var|opt|mnt|srv|usr)/[\w.-]|"
                          r"[A-Z]:\\\\|file://)")
WARNING_TEXT = re.compile(r"\b[A-Z]\w*Warning\b|Traceback \(most recent call last\)|<\w[\w.]* (?:object )?at 0x[0-9a-f]+>")


@pytest.fixture(scope="module")
def built_book(golden_run, tmp_path_factory):
    """The book, copied into a scratch folder with the golden chapters and built as `xr3 book` builds it."""
    site = tmp_path_factory.mktemp("site")
    book = site / "book"
    shutil.copytree(ROOT / "book", book, ignore=shutil.ignore_patterns("_build", "chapters", "node_modules"))
    (book / "node_modules").symlink_to(ROOT / "book" / "node_modules")
    shutil.copytree(golden_run / "chapters", book / "chapters", ignore=shutil.ignore_patterns(".*"))
    shutil.copytree(golden_run / "results", site / "results")                   # the chapters' downloads
    shutil.copytree(ROOT / "xr3model" / "data", site / "xr3model" / "data")     # reading_the_source's csv
    jb = Path(sys.executable).with_name("jupyter-book")
    out = subprocess.run([str(jb), "build", str(book), "-W", "--keep-going"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    return book / "_build" / "html"


def pages(html: Path) -> list[str]:
    """Every page of the book (not the search and index pages, not the theme's templates under _static)."""
    return sorted(str(p.relative_to(html)) for p in html.rglob("*.html")
                  if p.name not in ("genindex.html", "search.html", "index.html") and "_static" not in p.parts)


def test_the_book_builds_offline_light_and_without_machine_paths(built_book):
    html = built_book
    listed = pages(html)
    for page in ["intro.html", "reading_the_source.html"] + [f"chapters/{s}.html" for s in runner.available()]:
        assert page in listed, page
    assert "<img" in (html / "chapters" / "time_validation.html").read_text()
    assert list((html / "_downloads").rglob("trim_table.nc"))
    # light: no MathJax shipped (equations are SVG), no source maps, each notebook once, the icon bundle reduced
    assert not (html / "_static" / "mathjax").exists() and not (html / "_sources").exists()
    assert not list(html.rglob("*.map")) and not list(html.rglob("*.ttf"))
    notebooks = [p.name for p in html.rglob("*.ipynb")]
    assert sorted(notebooks) == sorted(set(notebooks)), "a notebook is shipped twice"
    assert (html / "_static" / "scripts" / "fontawesome.js").stat().st_size < 50_000
    assert "<mjx-container" in (html / "chapters" / "trim_table.html").read_text()
    problems = []
    for path in html.rglob("*"):
        if path.is_file() and path.suffix in (".html", ".ipynb", ".js", ".css", ".json", ".txt", ".nc"):
            text = path.read_bytes().decode("utf-8", errors="replace")
            if path.suffix == ".html" and ("cdn.jsdelivr.net" in text or "fonts.googleapis" in text):
                problems.append(f"{path.relative_to(html)}: a CDN")
            if path.suffix in (".html", ".ipynb", ".nc") and (m := MACHINE_PATH.search(text)):
                problems.append(f"{path.relative_to(html)}: machine path {text[m.start():m.start() + 60]!r}")
    assert not problems, "\n".join(problems)


def test_links_into_the_book_land_on_their_anchor(built_book):
    """Every link from one page of the book to an anchor of another (claims → chapter rows, figure index →
    figures) finds its target."""
    html = built_book
    ids = {p: set(re.findall(r'\bid="([^"]+)"', p.read_text())) for p in html.rglob("*.html")}
    broken = []
    for page, _ in ids.items():
        for href in re.findall(r'\bhref="([^"#:]*\.html)#([^"]+)"', page.read_text()):
            target = (page.parent / href[0]).resolve()
            if target.suffix == ".html" and href[1] not in ids.get(target, set()):
                broken.append(f"{page.relative_to(html)} → {href[0]}#{href[1]}")
    assert not broken, "\n".join(broken[:20])


# what the browser measures on a page (the article column, and everything that must fit it)
CHECKS_JS = r"""
() => {
  const article = document.querySelector('article.bd-article') || document.querySelector('main');
  const style = getComputedStyle(article);
  const box = article.getBoundingClientRect();
  const left = box.left + parseFloat(style.paddingLeft), right = box.right - parseFloat(style.paddingRight);
  const folded = e => {                                     // inside a closed <details>, out of its summary
    for (let d = e.closest('details'); d; d = d.parentElement && d.parentElement.closest('details')) {
      const summary = d.querySelector(':scope > summary');
      if (!d.open && !(summary && summary.contains(e))) return true;
    }
    return false;
  };
  const visible = e => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden' && !folded(e);
  const name = e => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') +
    (typeof e.className === 'string' && e.className ? '.' + e.className.trim().split(/\s+/).slice(0, 2).join('.') : '');
  const wide = [];
  for (const e of article.querySelectorAll('table, img, figure, mjx-container > svg, .cell_output > *, .xr3-claims, .xr3-dashboard')) {
    if (!visible(e)) continue;
    const r = e.getBoundingClientRect();
    if (r.right > right + 1 || r.left < left - 1) wide.push(`${name(e)}: ${Math.round(r.left - left)}..${Math.round(r.right - left)} px in a ${Math.round(right - left)} px column`);
  }
  for (const e of article.querySelectorAll('*')) {          // content pushed past a scroll box is off-screen too
    if (!visible(e) || e.closest('pre, .highlight')) continue;
    const ox = getComputedStyle(e).overflowX;
    if ((ox === 'auto' || ox === 'scroll') && e.scrollWidth > e.clientWidth + 1)
      wide.push(`${name(e)} scrolls sideways: ${e.scrollWidth} px in ${e.clientWidth} px`);
  }
  const uncaptioned = [];
  for (const img of article.querySelectorAll('img')) {
    const cap = img.closest('figure') && img.closest('figure').querySelector('figcaption');
    if (!cap || !/^Figure \d+(\.\d+)*\./.test(cap.innerText.trim())) uncaptioned.push(img.getAttribute('src'));
  }
  const sources = Array.from(article.querySelectorAll('img')).map(i => i.getAttribute('src'));
  const twice = sources.filter((s, i) => sources.indexOf(s) !== i);
  const math = article.querySelectorAll('.math').length, typeset = article.querySelectorAll('.math mjx-container svg').length;
  const pageWide = document.documentElement.scrollWidth > window.innerWidth + 1;
  return {wide, uncaptioned, twice, math, typeset, pageWide, column: Math.round(right - left),
          height: document.documentElement.scrollHeight, text: article.textContent,
          figures: article.querySelectorAll('figure img').length, claims: article.querySelectorAll('tr.xr3-claim').length,
          codeShown: Array.from(article.querySelectorAll('.cell_input')).filter(visible).length,
          errorsInMath: article.querySelectorAll('mjx-merror, .tex-error').length};
}
"""


@pytest.fixture(scope="module")
def shots(tmp_path_factory):
    folder = Path(os.environ.get("XR3_BOOK_SHOTS") or tmp_path_factory.mktemp("book-screenshots"))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (CI installs Debian's chromium)")
def test_every_page_reads_well_in_chromium(built_book, shots):
    """Each page served from 127.0.0.1 and read at 1280 px and at 390 px."""
    from playwright.sync_api import sync_playwright

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(built_book)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    problems, measured = [], {}
    print(f"\nscreenshots of every page: {shots}")
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=[
                "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync"])
            for label, width in WIDTHS.items():
                context = browser.new_context(viewport={"width": width, "height": 900},
                                              is_mobile=label == "phone", has_touch=label == "phone")
                # one tab per width, each page loaded in turn; the listeners report to the page being read
                page, now = context.new_page(), {}

                def response(r):
                    if r.status >= 400:
                        now["bad"].append(f"{r.status} {r.url}")
                    try:
                        now["loaded"][r.url] = len(r.body())
                    except Exception:                  # a redirect or an aborted body: nothing loaded
                        pass
                page.on("console", lambda m: m.type == "error" and now["bad"].append(f"console: {m.text}"))
                page.on("pageerror", lambda e: now["bad"].append(f"script error: {e}"))
                page.on("requestfailed", lambda r: now["bad"].append(f"failed {r.url}"))
                page.on("request", lambda r: not r.url.startswith((base, "data:", "blob:"))
                        and now["bad"].append(f"outside {r.url}"))
                page.on("response", response)
                for rel in pages(built_book):
                    now.update(bad=[], loaded={})
                    bad, loaded = now["bad"], now["loaded"]
                    page.goto(base + rel, wait_until="load")
                    page.evaluate("document.fonts.ready.then(() => true)")
                    m = page.evaluate(CHECKS_JS)
                    broken = page.evaluate("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
                                           ".map(i => i.getAttribute('src'))")
                    bad += [f"image not loaded: {src}" for src in broken]
                    bad += [f"wider than the column: {w}" for w in m["wide"]]
                    bad += [f"figure without a numbered caption: {src}" for src in m["uncaptioned"]]
                    bad += [f"the same figure twice: {src}" for src in m["twice"]]
                    if m["pageWide"]:
                        bad.append("the page scrolls sideways")
                    if m["math"] != m["typeset"] or m["errorsInMath"]:
                        bad.append(f"equations: {m['typeset']} of {m['math']} typeset, {m['errorsInMath']} errors")
                    for pattern, what in ((MACHINE_PATH, "a machine path"), (WARNING_TEXT, "Python warning text")):
                        found = pattern.search(m["text"])
                        if found:
                            bad.append(f"{what}: {m['text'][max(0, found.start() - 30):found.end() + 30]!r}")
                    weight = sum(loaded.values())
                    if rel.startswith("chapters/") and weight > PAGE_BUDGET:
                        bad.append(f"{weight / 1e6:.2f} MB loaded (budget {PAGE_BUDGET / 1e6:.1f} MB)")
                    # JPEG: a third quicker to encode than PNG, and as legible; the whole page when a reader asked
                    # for the screenshots (XR3_BOOK_SHOTS), else the first screen (the page is checked whole)
                    page.screenshot(path=str(shots / f"{label}-{rel.replace('/', '_').replace('.html', '')}.jpg"),
                                    full_page=WHOLE_PAGES, type="jpeg", quality=80)
                    measured[f"{label} {rel}"] = {k: v for k, v in m.items() if k != "text"} | {
                        "bytes": weight, "problems": bad}
                    problems += [f"{label} {rel}: {b}" for b in bad]
                context.close()
            browser.close()
    finally:
        server.shutdown()
        (shots / "checks.json").write_text(json.dumps(measured, indent=1))
    assert not problems, f"(screenshots in {shots})\n" + "\n".join(problems)
    assert len(list(shots.glob("*.jpg"))) >= len(WIDTHS) * len(pages(built_book))


def test_icons_stay_inlined_over_repeated_incremental_builds(tmp_path, caplog):
    """book/_ext/light_pages reduces the theme's Font Awesome bundle to the icons the pages use.  A later build
    that writes no page (nothing changed) finds the reduced bundle in place and must keep every icon in it: it
    once kept only the run-time ones, and the build after that warned of an unknown layout (fatal under -W)."""
    import importlib.util
    import pydata_sphinx_theme
    spec = importlib.util.spec_from_file_location("light_pages", ROOT / "book" / "_ext" / "light_pages.py")
    light_pages = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(light_pages)
    theme = Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / "static" / "scripts"
    scripts = tmp_path / "_static" / "scripts"
    scripts.mkdir(parents=True)
    shutil.copy(theme / "fontawesome.js", scripts / "fontawesome.js")
    page = tmp_path / "index.html"
    page.write_text('<p><i class="fa-solid fa-magnifying-glass"></i> and <i class="fa-solid fa-download"></i></p>')
    for _ in range(3):                       # the first build writes the page; the next two write none
        light_pages._inline_icons(tmp_path)
        kept = json.loads(re.search(r"var I = (\{.*?\});", (scripts / "fontawesome.js").read_text(), re.S).group(1))
        assert {"magnifying-glass", "download", "xmark"} <= set(kept)
    assert page.read_text().count("<svg") == 2 and "<i " not in page.read_text()      # both inlined, once
    assert not [r for r in caplog.records if "unknown layout" in r.getMessage()]
