"""The book as a reader gets it: built from the golden runs of every study (conftest.golden_run), offline,
light, and read in headless Chromium at 1280 px and at phone width.

The browser test fails on any table, figure or equation wider than the text column, any console error,
any figure without a numbered caption or shown twice, any absolute path of a machine or Python warning text
in a page, any request that leaves the machine or fails, an equation not typeset, and a chapter page heavier
than 1.5 MB. It reads as a reader does, at 1280 × 900 and 390 × 844: it fails on a chapter whose verdict box is
not on its first screen, a figure whose smallest text is under 11 px (1280) or 9 px (390), a number or a header
word broken over two lines, and a verdict or summary that names fewer differing independent features than the
chapter's table; and it taps through the navigation on a phone. It saves a screenshot of every page at both
widths to a folder it prints, with ``checks.json``, what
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
SCREENS = {"desktop": (1280, 900), "phone": (390, 844)}
#: The smallest figure text a reader can read, in CSS px on the page, at each width.
SMALLEST_TEXT = {"desktop": 11.0, "phone": 9.0}
#: Pages that are chapters with a verdict (the gathering pages have none).
NO_VERDICT = {"chapters/claims.html", "chapters/figure_index.html"}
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
    # the search indexes the prose (no code cell's words), there is no empty general index, the figure index
    # shows each figure's thumbnail
    search = (html / "searchindex.js").read_text()
    terms = json.loads(search[search.index("(") + 1:search.rindex(")")])["terms"]
    assert not {"figsize", "plt", "subplots"} & set(terms), "the search indexes the code cells"
    assert not (html / "genindex.html").exists()
    assert (html / "chapters" / "figure_index.html").read_text().count('class="xr3-thumb"') >= 10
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
    if (!visible(e) || (e.tagName === 'TABLE' && e.parentElement.closest('.xr3-scroll, .pst-scrollable-table-container'))) continue;   // scrolls in its box
    const r = e.getBoundingClientRect();
    if (r.right > right + 1 || r.left < left - 1) wide.push(`${name(e)}: ${Math.round(r.left - left)}..${Math.round(r.right - left)} px in a ${Math.round(right - left)} px column`);
  }
  for (const e of article.querySelectorAll('*')) {          // content pushed past a scroll box is off-screen too
    if (!visible(e) || e.closest('pre, .highlight, .xr3-scroll, .pst-scrollable-table-container')) continue;
    const ox = getComputedStyle(e).overflowX;
    if ((ox === 'auto' || ox === 'scroll') && e.scrollWidth > e.clientWidth + 1)
      wide.push(`${name(e)} scrolls sideways: ${e.scrollWidth} px in ${e.clientWidth} px`);
  }
  const uncaptioned = [];
  for (const img of article.querySelectorAll('img:not(.xr3-thumb)')) {
    const cap = img.closest('figure') && img.closest('figure').querySelector('figcaption');
    if (!cap || !/^Figure \d+(\.\d+)*\./.test(cap.innerText.trim())) uncaptioned.push(img.getAttribute('src'));
  }
  const sources = Array.from(article.querySelectorAll('img:not(.xr3-thumb)')).map(i => i.getAttribute('src'));
  const twice = sources.filter((s, i) => sources.indexOf(s) !== i);
  const math = article.querySelectorAll('.math').length, typeset = article.querySelectorAll('.math mjx-container svg').length;
  const pageWide = document.documentElement.scrollWidth > window.innerWidth + 1;
  // the verdict: the chapter's box and its first line, measured from the top of the page
  const vbox = article.querySelector('.xr3-verdict-box');
  const line = vbox && (vbox.querySelector('p') || vbox);
  const verdict = vbox ? {top: Math.round(vbox.getBoundingClientRect().top + scrollY),
                          lineBottom: Math.round(line.getBoundingClientRect().bottom + scrollY),
                          named: Array.from(vbox.querySelectorAll('.xr3-verdict-differs a[data-feature]')).map(a => a.dataset.feature)} : null;
  // features (what the headline counts): a feature differs when one of its statements does
  const summaries = Array.from(article.querySelectorAll('.xr3-summary')).map(
    d => Array.from(d.querySelectorAll('a[data-feature]')).map(a => a.dataset.feature));
  const differing = Array.from(new Set(Array.from(article.querySelectorAll(
    'tr.xr3-claim[data-status="differs"][data-feature-kind="independent"]')).map(r => r.dataset.feature)));
  // a reader's table: no number and no header word broken across two lines
  const numberLike = /^[(\[]?[−+-]?(\d[\d.,]*|\.\d+)([eE][−+-]?\d+)?[)\],;:%]*$/;
  const broken = [];
  for (const cell of article.querySelectorAll('td, th')) {
    if (!visible(cell)) continue;
    const header = !!cell.closest('thead');
    const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      if (!visible(n.parentElement)) continue;
      for (const m of n.data.matchAll(/[^\s\-‐]+[\-‐]?/g)) {       // a word may break after its hyphen
        if (!header && !numberLike.test(m[0])) continue;
        const r = document.createRange(); r.setStart(n, m.index); r.setEnd(n, m.index + m[0].length);
        const tops = new Set(Array.from(r.getClientRects()).filter(x => x.width > 0).map(x => Math.round(x.top)));
        if (tops.size > 1) broken.push(`${header ? 'header' : 'number'} ${JSON.stringify(m[0])} in ${name(cell)}`);
      }
    }
  }
  const images = Array.from(article.querySelectorAll('figure img')).filter(visible)
    .map(i => ({src: new URL(i.getAttribute('src'), location.href).pathname, shown: i.getBoundingClientRect().width, natural: i.naturalWidth}));
  return {wide, uncaptioned, twice, math, typeset, pageWide, column: Math.round(right - left), verdict, differing, summaries,
          broken, images, screen: innerHeight,
          height: document.documentElement.scrollHeight, text: article.textContent,
          figures: article.querySelectorAll('figure img').length, claims: article.querySelectorAll('tr.xr3-claim').length,
          codeShown: Array.from(article.querySelectorAll('.cell_input')).filter(visible).length,
          errorsInMath: article.querySelectorAll('mjx-merror, .tex-error').length};
}
"""


def smallest_text_px(html: Path, image: dict) -> float | None:
    """The smallest text of a figure as shown, in CSS px: the size ``report.figure`` wrote into the PNG (in
    points at its 150 px per inch), scaled by the width the page shows the image at."""
    from PIL import Image
    path = html / image["src"].lstrip("/")
    if not path.exists() or not image["natural"]:
        return None
    pt = Image.open(path).info.get("xr3-smallest-text-pt")
    if pt is None:
        return 0.0                                   # a figure that does not say its text size is not checked as legible
    return float(pt) / 72 * 150 * image["shown"] / image["natural"]


def figure_text_problems(html: Path, image: dict) -> str:
    """What ``report.figure`` found unreadable in the drawn figure (text cut by its edge, tick labels that
    overlap), as it wrote it into the PNG; "" when nothing."""
    from PIL import Image
    path = html / image["src"].lstrip("/")
    return Image.open(path).info.get("xr3-text-problems", "") if path.exists() else ""


def reader_problems(html: Path, label: str, rel: str, m: dict) -> list[str]:
    """What a reader meets on a page: the verdict not on the first screen of a chapter, a figure's smallest text
    under :data:`SMALLEST_TEXT`, a number or a header word broken over two lines, a verdict that names fewer
    differing independent features than the chapter's table lists."""
    bad = []
    if rel.startswith("chapters/") and rel not in NO_VERDICT:
        v = m["verdict"]
        if v is None:
            bad.append("no verdict box")
        else:
            if v["lineBottom"] > m["screen"]:
                bad.append(f"the verdict is not on the first screen (its first line ends at {v['lineBottom']} px "
                           f"of a {m['screen']} px screen)")
            missing = sorted(set(m["differing"]) - set(v["named"]))
            if missing:
                bad.append(f"the verdict names {len(set(v['named']) & set(m['differing']))} of the "
                           f"{len(m['differing'])} differing independent features of the table: not {missing[:4]}")
        for named in m["summaries"]:                 # a summary names every differing feature of its table
            missing = sorted(set(m["differing"]) - set(named))
            if missing:
                bad.append(f"the summary names {len(m['differing']) - len(missing)} of the {len(m['differing'])} "
                           f"differing independent features of the table: not {missing[:4]}")
    for image in m["images"]:
        px = smallest_text_px(html, image)
        if px is not None and px < SMALLEST_TEXT[label]:
            bad.append(f"figure text {px:.1f} px (under {SMALLEST_TEXT[label]:g} px): {image['src']}")
        if label == "desktop" and (cut := figure_text_problems(html, image)):   # the same PNG at both widths
            bad.append(f"figure text a reader cannot read ({cut}): {image['src']}")
    bad += [f"broken over two lines: {b}" for b in m["broken"][:10]]
    return bad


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
                context = browser.new_context(viewport={"width": width, "height": SCREENS[label][1]},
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
                    bad += reader_problems(built_book, label, rel, m)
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


@pytest.fixture(scope="module")
def site_url(built_book):
    """The built book served from 127.0.0.1 (quietly) for the length of the module."""
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(built_book)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (CI installs Debian's chromium)")
def test_a_phone_reader_can_navigate_by_tapping(site_url, shots):
    """At 390 × 844, touch: the ☰ button a reader sees opens the site navigation, a chapter link in it
    navigates to that chapter, and the contents button opens the page's contents (pydata-sphinx-theme 0.17
    wires both to hidden buttons; book/_static/xr3-nav.js forwards them). At 1280 the ☰ folds the sidebar."""
    from playwright.sync_api import sync_playwright
    visible_button = "button.{}-toggle:visible"
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox", "--disable-gpu"])
        phone = browser.new_context(viewport={"width": 390, "height": 844}, is_mobile=True, has_touch=True)
        page = phone.new_page()
        page.goto(site_url + "chapters/bode_ahead.html", wait_until="load")
        page.locator(visible_button.format("primary")).first.tap()
        dialog = page.locator("#pst-primary-sidebar-modal")
        page.wait_for_timeout(300)
        page.screenshot(path=str(shots / "tap-phone-navigation.jpg"), type="jpeg", quality=80)
        assert dialog.evaluate("d => d.open"), "the ☰ button does not open the site navigation"
        link = dialog.locator("a.reference.internal[href$='root_locus.html']").first
        assert link.is_visible(), "no chapter link to tap in the site navigation"
        link.tap()
        page.wait_for_url("**/chapters/root_locus.html", timeout=5000)
        page.wait_for_load_state("load")
        page.locator(visible_button.format("secondary")).first.tap()
        page.wait_for_timeout(300)
        page.screenshot(path=str(shots / "tap-phone-contents.jpg"), type="jpeg", quality=80)
        contents = page.locator("#pst-secondary-sidebar-modal")
        assert contents.evaluate("d => d.open"), "the contents button does not open the page's contents"
        assert contents.locator("a[href^='#']").first.is_visible(), "the contents panel shows no section"
        phone.close()
        desktop = browser.new_context(viewport={"width": 1280, "height": 900})
        page = desktop.new_page()
        page.goto(site_url + "chapters/bode_ahead.html", wait_until="load")
        sidebar = page.locator("#pst-primary-sidebar")
        before = sidebar.bounding_box()["width"]
        page.locator(visible_button.format("primary")).first.click()
        page.wait_for_timeout(400)
        after = sidebar.bounding_box()
        assert after is None or after["width"] < before or not sidebar.is_visible(), "☰ does not fold the sidebar"
        desktop.close()
        browser.close()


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
