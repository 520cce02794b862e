"""What the book shows a reader: claims tables, data tables and captioned figures, as HTML and PNG.

The notebooks call these, never format by hand:

* :func:`claims` — one chapter's thesis numbers against ours (``claims.table`` → HTML): the verdict as a
  coloured badge first, the thesis's value and ours side by side, the tolerance; the full quote, the source
  and the reason one click away; every row with an anchor (``#claim-<key>``) the claims page links to.
* :func:`verdict` — a chapter's verdict box (its independent features reproduced / differing / not
  reproducible, every differing one named and linked to its row, the largest with their numbers), which
  ``book/_ext/verdict_first`` moves under the chapter's title; :func:`claims` shows it, and :func:`summary`
  writes the chapter's summary from the same table. :func:`chapter_claims` is the one place they read it.
* :func:`dashboard` — the claims page: counts per status and per chapter, a filter by status, every claim
  linked to its chapter.
* :func:`table` — any DataFrame for people: plain-language headers with units, four significant digits,
  "—" where there is no value, complex numbers as a ± bj.
* :func:`figure` — a Matplotlib figure laid out for a phone first (:func:`readable`: panels stacked,
  :data:`WIDTH` inches wide, no text under :data:`MIN_TEXT_PT`), shown once, with its caption and label and,
  in the PNG, its smallest text size and any text cut or overlapping (the book test reads them); the build step
  (``runner._stamp``) makes it a numbered figure of the book.
* :func:`glue` — a number for the prose (``{glue:text}`key:.1f``), so it is the same wherever it appears.

Everything is plain HTML with classes styled by ``book/_static/xr3.css``; in Jupyter it stays readable
unstyled.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import re
from numbers import Integral, Number

import numpy as np
import pandas as pd

__all__ = ["claims", "verdict", "summary", "dashboard", "table", "figure", "glue", "fmt", "unit", "header", "figure_index",
           "STATUSES", "chapter_titles"]

#: Status → (colour class, what it means), in the order the dashboard lists them; others are appended.
STATUSES = {
    "reproduced": "within the tolerance",
    "differs": "outside the tolerance; the note says why",
    "beside": "a Loads and Motions number set beside ours, not a property of this model",
    "not reproducible": "needs data the thesis only plots",
    "not found": "the study was run with parameters that do not contain it",
}


# --- numbers and units ---------------------------------------------------------------------------------
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


#: Below this a value prints as "< 1e-9" (a round-off residual, not 10⁻²⁹⁹).
TINY = 1e-9


def fmt(x, digits: int = 4, integer: bool = False) -> str:
    """A number for a reader: ``digits`` significant digits, no exponent between 0.001 and 10⁶ (a ×10ⁿ
    beyond, "< 1e-9" below :data:`TINY`), "—" for a missing value, complex as a ± bj, booleans as yes/no."""
    if x is None:
        return "—"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, str):
        return x if x.strip() and x.lower() not in ("nan", "none") else "—"
    if isinstance(x, (complex, np.complexfloating)):
        if not (np.isfinite(x.real) and np.isfinite(x.imag)):
            return "—"
        sign = "−" if x.imag < 0 else "+"
        return f"{fmt(x.real, digits)} {sign} {fmt(abs(x.imag), digits)}j"
    if isinstance(x, Integral):
        return str(int(x)).replace("-", "−")
    if not isinstance(x, Number):
        return html.escape(str(x))
    x = float(x)
    if math.isnan(x):
        return "—"
    if math.isinf(x):
        return "∞" if x > 0 else "−∞"
    if integer or x == 0:
        return f"{x:.0f}".replace("-", "−")
    a = abs(x)
    if a < TINY:                                 # a residual at round-off: its exponent says nothing
        return f"< 1e{round(math.log10(TINY))}"
    if 1e-3 <= a < 1e6:
        decimals = max(digits - 1 - math.floor(math.log10(a)), 0)
        return f"{x:.{decimals}f}".replace("-", "−")
    mantissa, exponent = f"{x:.{digits - 1}e}".split("e")
    return f"{mantissa} × 10{str(int(exponent)).translate(_SUPERSCRIPT)}".replace("-", "−", 1)


_UNITS = {"1": "", "": "", "rad s-1": "rad/s", "s-1": "1/s", "lbf ft-2": "lbf/ft²", "degree": "°", "deg": "°",
          "ft": "ft", "in": "in", "s": "s", "lbf": "lbf", "kt": "kt", "kts": "kt", "dB": "dB", "dB/octave": "dB/octave",
          "ft s-2": "ft/s²", "degree s-1": "°/s", "deg s-1": "°/s", "ft2": "ft²", "slug ft2": "slug ft²",
          "ft lbf": "ft lbf", "percent": "%", "%": "%"}


def unit(u: str) -> str:
    """A UDUNITS unit string as a reader writes it: ``rad s-1`` → rad/s, ``lbf ft-2`` → lbf/ft², ``1`` → ''."""
    u = str(u or "").strip()
    if u in _UNITS:
        return _UNITS[u]
    out = re.sub(r"([a-zA-Z]+)2\b", r"\1²", u)
    return re.sub(r"\s*([a-zA-Z]+)-1\b", r"/\1", out)


# --- column names -----------------------------------------------------------------------------------------
_SUFFIX = [("_per_s", "1/s"), ("_mode_real_s", "1/s"), ("_lbf_ft2", "lbf/ft²"), ("_ft_lbf", "ft lbf"), ("_ft_s2", "ft/s²"), ("_rad_s", "rad/s"),
           ("_deg_s", "°/s"), ("_slug_ft2", "slug ft²"), ("_ft2", "ft²"), ("_deg", "°"), ("_pct", "%"),
           ("_kts", "kt"), ("_lbf", "lbf"), ("_in", "in"), ("_ft", "ft"), ("_s", "s"), ("_db", "dB")]
_WORDS = {"omega_e": "ω_e", "omega_i": "ω_i", "omega_n": "ω_n", "omega_p": "pitch frequency", "omega": "ω",
          "zeta": "ζ", "theta": "θ", "pbbar": "P̄b", "z2dot": "C.G. acceleration", "lc": "cycle", "pred": "predicted",
          "sim": "simulated", "df": "describing function", "n1": "N₁", "lm": "Loads and Motions", "nl": "non-linear",
          "err": "error", "xcp": "X_cp", "xcg": "X_cg", "cla": "C_la", "l_over_lambda": "L/λ", "ok": "ok",
          "min": "lowest", "max": "highest", "sim_ok": "run valid"}


def header(name) -> str:
    """A column name for people: ``omega_n_rad_s`` → "ω_n [rad/s]", ``lc_sim_deg`` → "cycle simulated [°]";
    names that already read well (with a space or a bracket) are kept; a tuple (a MultiIndex column) is
    joined with commas."""
    if isinstance(name, tuple):
        return ", ".join(header(n) for n in name if str(n).strip())
    name = str(name)
    if " " in name or "[" in name or "(" in name:
        return name
    u = ""
    for suffix, pretty in _SUFFIX:
        if name.endswith(suffix) and len(name) > len(suffix):
            name, u = name[: -len(suffix)] + ("_mode_real" if suffix == "_mode_real_s" else ""), pretty
            break
    for word, pretty in sorted(_WORDS.items(), key=lambda kv: -len(kv[0])):
        name = re.sub(rf"(?<![A-Za-z]){word}(?![A-Za-z])", pretty.replace("_", "\0"), name)
    name = name.replace("_", " ").replace("\0", "_").strip()
    return f"{name} [{u}]" if u else name


def _cell(v, integer: bool, digits: int) -> str:
    if isinstance(v, str):
        return html.escape(fmt(v))
    return fmt(v, digits, integer=integer)


def _integral(values) -> bool:
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        return False
    a = a[np.isfinite(a)]
    return a.size > 0 and bool(np.all(a == np.round(a))) and bool(np.all(np.abs(a) < 1e6))


def _short(values) -> bool:
    """Every value of a column has at most three significant digits (a parameter, not a result)."""
    a = np.asarray(values, dtype=float)
    a = a[np.isfinite(a)]
    return a.size > 0 and all(float(f"{x:.3g}") == x for x in a)


def table(df, *, digits: int = 4, columns: dict | None = None, index: bool = True, caption: str = "",
          collapse: str = "", na: str = "—", classes: str = "", name: str = ""):
    """``df`` (a DataFrame, Series or Dataset) as an HTML table for people: headers through :func:`header`
    (or ``columns``, a renaming), ``digits`` significant digits (whole numbers as such), ``na`` for a missing
    value. ``collapse``: the table folded behind that summary line (for data a reader opens on purpose);
    ``name``: its anchor (``figures.anchor("Table")`` for the thesis table it reproduces)."""
    import xarray as xr
    if isinstance(df, xr.Dataset):
        df = df.to_dataframe()
    if isinstance(df, pd.Series):
        df = df.to_frame()
    df = df.rename(columns=columns or {})
    cols = list(df.columns)
    whole = {c: df[c].dtype.kind in "iu" or (df[c].dtype.kind == "f" and _integral(df[c])) for c in cols}
    short = {c: df[c].dtype.kind == "f" and _short(df[c]) for c in cols}     # parameters: 0.4, not 0.4000
    head = "".join(f"<th>{html.escape(header(c))}</th>" for c in cols)
    names = [n for n in (df.index.names or []) if n is not None]
    if index:
        head = f"<th>{html.escape(' / '.join(header(n) for n in names))}</th>" + head
    rows = []
    index_whole = index and all(isinstance(v, (Integral, float)) for v in np.ravel(df.index.values)) and \
        _integral(np.ravel(df.index.values))
    columns_values = [df.iloc[:, j].tolist() for j in range(len(cols))]      # per column: a row would upcast
    for i, key in enumerate(df.index):
        def cell(v, c):
            text = _cell(v, whole[c], digits)
            text = _trim(text) if short[c] else text
            return f'<td class="xr3-num">{na if text == "—" else text}</td>' if not isinstance(v, str) \
                else f"<td>{na if text == '—' else text}</td>"
        cells = "".join(cell(columns_values[j][i], c) for j, c in enumerate(cols))
        if index:
            keys = key if isinstance(key, tuple) else (key,)
            label = ", ".join(html.escape(header(k)) if isinstance(k, str) else fmt(k, digits, integer=index_whole) for k in keys)
            cells = f"<th>{label}</th>" + cells
        rows.append(f"<tr>{cells}</tr>")
    if len(cols) + bool(index) > 7:            # many columns: a smaller type, so that the table fits the column
        classes = f"{classes} xr3-wide".strip()
    anchor = f' id="{html.escape(name)}"' if name else ""
    body = (f'<table class="xr3-table {classes}"{anchor}>' + (f"<caption>{html.escape(caption)}</caption>" if caption else "")
            + f"<thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table>")
    body = f'<div class="xr3-scroll">{body}</div>'          # a wide table scrolls in its box, not the page
    if collapse:
        body = f'<details class="xr3-data"><summary>{html.escape(collapse)}</summary>{body}</details>'
    return _HTML(body)


class _HTML:
    """HTML for the notebook's display (no Out[] text repr in the book)."""

    def __init__(self, text: str):
        self.text = text

    def _repr_html_(self):
        return self.text

    def __repr__(self):
        return re.sub(r"<[^>]+>", " ", self.text)[:200]

    def __str__(self):
        return self.text


# --- claims -------------------------------------------------------------------------------------------------
def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", str(text).lower()).strip("-")


def claim_anchor(key: str) -> str:
    return "claim-" + _slug(key)


def _label(key: str) -> str:
    """A claim key as words: ``ahead.pitch_peak_10kts`` → "Pitch peak, 10 kts"."""
    what = key.split(".", 1)[-1]
    for suffix, _ in _SUFFIX:
        if what.endswith(suffix) and len(what) > len(suffix) and suffix not in ("_s", "_in"):
            what = what[: -len(suffix)]
            break
    what = what.replace("l_over_lambda", "L/λ").replace("omega_i", "ω\0i").replace("omega_e", "ω\0e")
    what = " " + what.replace("_", " ") + " "
    for pattern, pretty in ((r" (\d+)kts ", r" \1 kts "), (r" n(\d) ", r" n = \1 "), (r" (\d) (\d) ", r" \1.\2 "),
                            (r" lm ", " Loads and Motions "), (r" pbbar ", " P̄b "), (r" db ", " dB "), (r" vs ", " against "),
                            (r" alt ", " (second quote) "), (r" z2dot ", " C.G. acceleration "), (r" omega p ", " pitch frequency "),
                            (r" theta ", " θ "), (r" xcg ", " X_cg ")):
        what = re.sub(pattern, pretty, what)
        what = re.sub(pattern, pretty, what)
    what = what.strip().replace("\0", "_")
    if " than " not in what:
        what = re.sub(r" (\d+ kts)$", r", \1", what)
    return what[:1].upper() + what[1:] if what[:1].isascii() else what


_KNOWN = ("source", "location", "quote", "thesis", "ours", "unit", "difference", "tolerance", "status", "why", "study",
          "label")


def _normalise(frame: pd.DataFrame) -> pd.DataFrame:
    """A claims table or the claims page's dataset frame, with claims.table's column names."""
    frame = frame.rename(columns={"thesis_value": "thesis", "our_value": "ours", "difference_value": "difference",
                                  "unit_text": "unit", "tolerance_text": "tolerance", "study_name": "study"})
    for col in _KNOWN:
        if col not in frame:
            frame[col] = "" if col not in ("thesis", "ours", "difference") else np.nan
    return frame


def _badge(status: str) -> str:
    return f'<span class="xr3-badge xr3-{_slug(status)}" title="{html.escape(STATUSES.get(status, status))}">{html.escape(status)}</span>'


def _extra(row, extras) -> str:
    out = []
    for col in extras:
        v = row[col]
        if isinstance(v, float) and math.isnan(v) or (isinstance(v, str) and not v.strip()):
            continue
        out.append(f"<p><b>{html.escape(header(col).capitalize())}:</b> {html.escape(fmt(v) if not isinstance(v, str) else v)}</p>")
    return "".join(out)


def _statement(r) -> bool:
    """A qualitative claim (the thesis's words, value 1 = "it holds"), not a number."""
    tol = str(r.tolerance).strip()
    return tol == "words" or (not str(r.unit).strip() and r.thesis == 1 and not
                              (isinstance(r.difference, Number) and np.isfinite(r.difference)))


def _band(tol: str) -> tuple[str, str]:
    """(what the tolerance column shows, the rest for the details): "[3.29, 3.51] (grid …)" → "3.290 – 3.509"."""
    tol = str(tol).strip()
    m = re.match(r"^\[\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*\]\s*(.*)$", tol)
    if m:
        return f"{fmt(float(m.group(1)))} – {fmt(float(m.group(2)))}", m.group(3).strip("() ")
    return (tol, "") if len(tol) <= 18 else ("see note", tol)


def _trim(text: str) -> str:
    """A thesis number with the digits it was printed with, not four: 3.390 → 3.39, 14.00 → 14."""
    return re.sub(r"(\.\d*?)0+$", r"\1", text).rstrip(".") if re.fullmatch(r"[−-]?\d+\.\d+", text) else text


def _rows(frame: pd.DataFrame, link: str | None = None) -> str:
    extras = [c for c in frame.columns if c not in _KNOWN and c not in ("kind", "feature_kind", "feature_status")]
    rows = []
    for key, r in frame.iterrows():
        u = unit(r.unit)
        words = _statement(r)
        status = str(r.status)
        if words:
            thesis = "a statement"
            ours = {"reproduced": "holds", "differs": "does not hold"}.get(status, "—")
            band, band_note = "—", ""
        else:
            thesis = f'<span class="xr3-n">{_trim(fmt(r.thesis))}{u if u == "°" else ""}</span>' + \
                (f" {u}" if u and u != "°" and np.isfinite(r.thesis) else "")
            ours = f'<span class="xr3-n">{fmt(r.ours)}</span>'
            band, band_note = _band(r.tolerance) if str(r.tolerance).strip() else ("—", "")
        diff = ""
        if not words and isinstance(r.difference, Number) and np.isfinite(r.difference):
            rel = _relative(r)
            diff = f'<span class="xr3-diff">Δ {("+" if r.difference >= 0 else "")}{fmt(r.difference, 3)}{rel}</span>'
        label = html.escape(str(r.label) if str(r.label).strip() else _label(key))
        if link:
            label = f'<a href="{html.escape(link.format(study=r.study, anchor=claim_anchor(key)))}">{label}</a>'
        kind = str(r.get("kind", "") or "")
        gloss = _KIND_GLOSS.get(kind, "the model was not fitted to it" if kind == HEADLINE_KIND else "")
        kind_badge = f' <span class="xr3-kind xr3-{_slug(kind)}" title="{html.escape(gloss)}">{html.escape(kind)}</span>' \
            if kind.strip() and kind != "nan" else ""
        measure = (f"<p><b>Our measure:</b> {fmt(r.ours)}</p>" if words and isinstance(r.ours, Number)
                   and np.isfinite(r.ours) else "")
        more = (f'<p class="xr3-quote">“{html.escape(str(r.quote))}”</p>' if str(r.quote).strip() else "") \
            + f'<p><b>Source:</b> {html.escape(str(r.source))}</p>' \
            + (f'<p><b>Tolerance:</b> {html.escape(str(r.tolerance))}</p>' if str(r.tolerance).strip() and not words else "") \
            + measure + (f'<p><b>Why:</b> {html.escape(str(r.why))}</p>' if str(r.why).strip() else "") \
            + _extra(r, extras) + f'<p class="xr3-key">claim <code>{html.escape(str(key))}</code></p>'
        rows.append(
            f'<tr id="{claim_anchor(key)}" class="xr3-claim" data-status="{_slug(status)}" data-kind="{_slug(kind)}" '
            f'data-feature="{html.escape(_slug(r.get("feature", key)))}" data-feature-kind="{_slug(r.get("feature_kind", kind))}" '
            f'data-feature-status="{_slug(r.get("feature_status", status))}">'
            f'<td class="xr3-verdict">{_badge(status)}{kind_badge}</td>'
            f'<td class="xr3-what"><details><summary><span class="xr3-label">{label}</span> '
            f'<span class="xr3-source">{html.escape(str(r.source))}</span></summary>{more}</details></td>'
            f'<td class="xr3-num" data-label="thesis">{thesis}</td>'
            f'<td class="xr3-num" data-label="ours">{ours}{diff}</td>'
            f'<td class="xr3-num" data-label="tolerance">{html.escape(band)}</td></tr>')
    return "".join(rows)


def _order_of_magnitude(r) -> bool:
    return "order of magnitude" in str(r.tolerance)


def _relative(r) -> str:
    """The difference relative to the thesis's value: a percentage, or a factor on an order-of-magnitude claim
    (where "+525 %" would read as a failure of a claim that holds)."""
    if not (isinstance(r.thesis, Number) and r.thesis and np.isfinite(r.thesis) and isinstance(r.ours, Number)):
        return ""
    if _order_of_magnitude(r):
        return f" (× {fmt(r.ours / r.thesis, 2)})" if r.ours / r.thesis > 0 else ""
    return f" ({100 * r.difference / r.thesis:+.1f} %)".replace("-", "−")


def _outside(r) -> float:
    """How far ours lies outside the tolerance band, in band widths (to rank the differences); 0 when the
    band is not numeric."""
    m = re.match(r"^\[\s*([-+0-9.eE]+)\s*,\s*([-+0-9.eE]+)\s*\]", str(r.tolerance).strip())
    if not m or not (isinstance(r.ours, Number) and np.isfinite(r.ours)):
        return 0.0
    lo, hi = float(m.group(1)), float(m.group(2))
    if _order_of_magnitude(r) and lo > 0 and hi > 0 and r.ours > 0:
        lo, hi, ours = math.log10(lo), math.log10(hi), math.log10(r.ours)
    else:
        ours = float(r.ours)
    width = max(hi - lo, 1e-12)
    return max(lo - ours, ours - hi, 0.0) / width


# --- the verdict box -------------------------------------------------------------------------------------------
#: The kind of claim the headline counts: a feature the model was not fitted to.
HEADLINE_KIND = "independent"
#: How many of the largest independent differences the verdict box gives with their numbers.
LARGEST = 3


def chapter_claims(ds, study: str) -> pd.DataFrame:
    """The one place the book reads a chapter's claims from (the verdict box, the summary, the table):
    ``checks.table(ds, study)``, normalised, with each statement's feature and the feature's kind and status
    (``feature``, ``feature_kind``, ``feature_status``: :func:`xr3model.thesis.evaluate.feature_table`, the
    rule the headline counts by; each statement its own feature where the table names none)."""
    from xr3model.thesis import checks
    frame = _normalise(checks.table(ds, study).assign(study=study))
    if "feature" not in frame.columns or not frame["feature"].astype(str).str.strip().astype(bool).all():
        frame["feature"] = frame.index
    frame["feature_kind"], frame["feature_status"] = frame.kind.astype(str), frame.status.astype(str)
    try:
        from xr3model.thesis.evaluate import feature_table
    except ImportError:                               # a checkout that counts sentences
        return frame
    if len(frame):
        ft = feature_table(frame)
        frame["feature_kind"] = frame.feature.map(ft.kind).astype(str)
        frame["feature_status"] = frame.feature.map(ft.status).astype(str)
    return frame


def verdict_counts(frame: pd.DataFrame) -> dict:
    """The chapter's independent features counted by status (as the headline counts them), the differing ones
    (each by its first differing statement, largest difference first) and the other kinds' features."""
    if "feature" not in frame.columns:
        frame = frame.assign(feature=frame.index, feature_kind=frame.kind.astype(str), feature_status=frame.status)
    features = frame.groupby("feature", sort=False).first()
    independent = features[features.feature_kind == HEADLINE_KIND]
    names = set(independent[independent.feature_status == "differs"].index)
    rows = frame[frame.feature.isin(names) & (frame.status == "differs")]
    first = rows[~rows.feature.duplicated()]
    order = sorted(first.index, key=lambda k: -_outside(first.loc[k]))
    others = features[features.feature_kind != HEADLINE_KIND]
    return {"counts": dict(_ordered(independent.feature_status.value_counts())), "differs": first.loc[order],
            "others": dict(others.feature_kind.value_counts()) if len(others) else {}, "total": len(frame)}


def _feature(key, r, numbers: bool) -> str:
    label = html.escape(str(r.label) if str(r.label).strip() else _label(key))
    link = f'<a href="#{claim_anchor(key)}" data-feature="{html.escape(_slug(r.get("feature", key)))}">{label}</a>'
    if not numbers:
        return link
    if _statement(r):
        return f"{link} (the thesis's statement does not hold here)"
    u = unit(r.unit)
    return (f'{link}: thesis <span class="xr3-n">{_trim(fmt(r.thesis))}{(" " + u) if u and u != "°" else u}</span>, '
            f'ours <span class="xr3-n">{fmt(r.ours)}{html.escape(_relative(r))}</span>')


#: What each kind of claim is, in a few words, where a reader meets it (the intro defines them in full).
_KIND_GLOSS = {"calibrated": "a reading of the source was fitted to them", "consistency": "the thesis's own arithmetic",
               "other model": "another program's or study's results — Loads and Motions, Aerojet, ref. [9] — set beside ours"}


def verdict(ds, study: str, frame: pd.DataFrame | None = None):
    """The chapter's verdict, for the top of its page (``book/_ext/verdict_first`` moves it under the title):
    the chapter's independent claims reproduced / differing / not reproducible, every independent one that
    differs named and linked to its row, the largest with their numbers; the other kinds in one line."""
    frame = chapter_claims(ds, study) if frame is None else frame
    if frame.empty:
        return _HTML(f'<div class="xr3-verdict-box xr3-verdict-none" id="verdict-{_slug(study)}"><p><b>Verdict:</b> '
                     "the thesis quotes no number for this chapter, so nothing here is held to it: the chapter "
                     "shows what the model does where the thesis only plots.</p></div>")
    v = verdict_counts(frame)
    n = sum(v["counts"].values())
    counts = " · ".join(f"{_badge(s)} <b>{k}</b>" for s, k in v["counts"].items()) or "none"
    lines = [f'<p class="xr3-verdict-line"><b>Verdict</b> on the {n} independent feature{"s" if n != 1 else ""} '
             f"(what the thesis finds, however many sentences say it, that the model was not fitted to): {counts}</p>"]
    differs = v["differs"]
    if len(differs):
        top = [_feature(k, differs.loc[k], True) for k in differs.index[:LARGEST]]
        rest = [_feature(k, differs.loc[k], False) for k in differs.index[LARGEST:]]
        lines.append('<p class="xr3-verdict-differs"><b>Differ</b>' + (", largest first" if len(differs) > 1 else "")
                     + ": " + "; ".join(top) + (("; also " + ", ".join(rest)) if rest else "") + ".</p>")
    elif n:
        lines.append('<p class="xr3-verdict-differs">No independent feature of this chapter differs.</p>')
    if v["others"]:
        lines.append('<p class="xr3-verdict-more">Features of the other kinds: ' + ", ".join(
            f"{k} {html.escape(kind)}" + (f" ({_KIND_GLOSS[kind]})" if kind in _KIND_GLOSS else "")
            for kind, k in v["others"].items())
            + f' (<a href="#claims-{_slug(study)}">all {v["total"]} statements in the table</a>).</p>')
    return _HTML(f'<div class="xr3-verdict-box" id="verdict-{_slug(study)}">{"".join(lines)}</div>')


def summary(ds, study: str, frame: pd.DataFrame | None = None):
    """The chapter's summary of its verdict, generated from the same table (never contradicting it): how many
    independent claims hold, and every one that differs, with the thesis's number, ours and the reason."""
    frame = chapter_claims(ds, study) if frame is None else frame
    if frame.empty:
        return _HTML('<div class="xr3-summary"><p>The thesis quotes no number for this chapter.</p></div>')
    v = verdict_counts(frame)
    n = sum(v["counts"].values())
    held = " · ".join(f"{k} {html.escape(s)}" for s, k in v["counts"].items()) or "none"
    items = []
    for key in v["differs"].index:
        r = v["differs"].loc[key]
        why = f' — {html.escape(str(r.why))}' if str(r.why).strip() else ""
        items.append(f"<li>{_feature(key, r, True)}{why}</li>")
    body = (f'<p><b>From the table:</b> of the {n} independent features, {held}.'
            + (" Each that differs:</p><ul>" + "".join(items) + "</ul>" if items else
               " None of them differs.</p>"))
    return _HTML(f'<div class="xr3-summary">{body}</div>')


_CLAIMS_HEAD = ('<colgroup><col class="xr3-c-verdict"><col class="xr3-c-what"><col class="xr3-c-thesis"><col class="xr3-c-ours">'
                '<col class="xr3-c-tolerance"></colgroup>'
                "<thead><tr><th>verdict</th><th>what the thesis says <span class=\"xr3-hint\">(click for the quote "
                "and the reason)</span></th><th>thesis</th><th>ours</th><th>tolerance</th></tr></thead>")


def claims(ds, study: str):
    """The chapter's claims (``checks.table(ds, study)``) as a table that fits the text column."""
    frame = chapter_claims(ds, study)
    box = verdict(ds, study, frame).text            # shown under the chapter's title (book/_ext/verdict_first)
    if frame.empty:
        return _HTML(box + '<p class="xr3-none">The thesis quotes no number for this chapter.</p>')
    counts = frame.status.value_counts()
    summary = " · ".join(f"{_badge(s)} {n}" for s, n in _ordered(counts))
    return _HTML(box + f'<div class="xr3-claims" id="claims-{_slug(study)}"><p class="xr3-counts">{summary} '
                 f'<span class="xr3-hint">(every kind)</span></p>'
                 f'<table class="xr3-claims-table">{_CLAIMS_HEAD}<tbody>{_rows(frame)}</tbody></table></div>')


def _ordered(counts: pd.Series):
    order = list(STATUSES) + sorted(s for s in counts.index if s not in STATUSES)
    return [(s, int(counts[s])) for s in order if s in counts.index]


def chapter_titles() -> dict[str, str]:
    """study → the first heading of its notebook (studies/<study>.ipynb)."""
    from xr3model.paths import STUDIES
    titles = {}
    for path in sorted(STUDIES.glob("*.ipynb")):
        try:
            cells = json.loads(path.read_text())["cells"]
        except (OSError, ValueError, KeyError):
            continue
        for c in cells:
            text = "".join(c.get("source", "")) if c.get("cell_type") == "markdown" else ""
            m = re.search(r"^# (.+)$", text, re.M)
            if m:
                titles[path.stem] = m.group(1).strip()
                break
    return titles


def _short_title(title: str) -> str:
    """A chapter's title before its colon ("Ahead seas: heave and pitch …" → "Ahead seas")."""
    return title.split(":", 1)[0].strip()


def dashboard(ds):
    """The claims page: counts per status (and per kind, when the claims have one) and per chapter, a filter
    by status, and every claim linked to its row in its chapter."""
    from xr3model.study.registry import ORDER
    frame = ds.to_dataframe() if hasattr(ds, "to_dataframe") else ds
    frame = _normalise(frame.copy())
    titles = chapter_titles()
    statuses = [s for s, _ in _ordered(frame.status.value_counts())]
    held = frame.status.isin(["reproduced", "differs"])
    top = " · ".join(f"{_badge(s)} <b>{n}</b>" for s, n in _ordered(frame.status.value_counts()))
    # the headline (independent features) is the page's first sentence, from the claims study; these counts
    # are of every statement, and say that they are not the headline
    lines = [f'<p class="xr3-counts">Every statement of every kind — not the headline, which counts independent '
             f'features only: {top} — {len(frame)} statements; {int((frame.status == "reproduced").sum())} of '
             f'{int(held.sum())} that this model can be held to are reproduced.</p>']
    if "kind" in frame and frame.kind.astype(str).str.strip().ne("").any():
        kinds = frame[held].groupby(frame.kind.astype(str)).status.apply(lambda s: (int((s == "reproduced").sum()), len(s)))
        order = [k for k in ("independent", "calibrated", "consistency") if k in kinds] + \
            sorted(k for k in kinds.index if k not in ("independent", "calibrated", "consistency"))
        lines.append('<p class="xr3-counts">Statements this model can be held to, by kind: ' + " · ".join(
            f'<span class="xr3-kind xr3-{_slug(k)}">{html.escape(k)}</span> {kinds[k][0]} of {kinds[k][1]} reproduced'
            for k in order) + "</p>")
    order = [s for s in ORDER if s in set(frame.study)] + sorted(set(frame.study) - set(ORDER))
    by = pd.crosstab(frame.study, frame.status).reindex(index=order, columns=statuses, fill_value=0)
    head = "".join(f"<th>{_badge(s)}</th>" for s in statuses)
    body = "".join(
        f'<tr><th><a href="{study}.html#claims-{_slug(study)}">{html.escape(_short_title(titles.get(study, study)))}</a></th>'
        + "".join(f'<td class="xr3-num">{n or ""}</td>' for n in row) + f'<td class="xr3-num">{sum(row)}</td></tr>'
        for study, row in zip(by.index, by.values.tolist()))
    lines.append(f'<div class="xr3-scroll"><table class="xr3-table xr3-by-chapter"><thead><tr><th>chapter</th>{head}'
                 f"<th>all</th></tr></thead><tbody>{body}</tbody></table></div>")
    # the filter: radio buttons before the list, CSS shows the rows of the checked status
    radios = '<input type="radio" name="xr3-filter" id="xr3-f-all" checked>' + "".join(
        f'<input type="radio" name="xr3-filter" id="xr3-f-{_slug(s)}">' for s in statuses)
    labels = f'<label for="xr3-f-all">all {len(frame)}</label>' + "".join(
        f'<label for="xr3-f-{_slug(s)}">{_badge(s)} {int((frame.status == s).sum())}</label>' for s in statuses)
    css = "".join(
        f"#xr3-f-{_slug(s)}:checked ~ .xr3-list tr.xr3-claim:not([data-status='{_slug(s)}']),"
        f"#xr3-f-{_slug(s)}:checked ~ .xr3-list .xr3-group:not([data-statuses~='{_slug(s)}']){{display:none}}"
        f"#xr3-f-{_slug(s)}:checked ~ .xr3-filter label[for='xr3-f-{_slug(s)}']{{border-color:currentColor;font-weight:600}}"
        for s in statuses) + "#xr3-f-all:checked ~ .xr3-filter label[for='xr3-f-all']{border-color:currentColor;font-weight:600}"
    groups = []
    for study in order:
        part = frame[frame.study == study]
        tokens = " ".join(sorted({_slug(s) for s in part.status}))
        groups.append(f'<div class="xr3-group" data-statuses="{tokens}"><p class="xr3-group-title">'
                      f'<a href="{study}.html#claims-{_slug(study)}">{html.escape(titles.get(study, study))}</a></p>'
                      f'<table class="xr3-claims-table">{_CLAIMS_HEAD}<tbody>'
                      f'{_rows(part, link="{study}.html#{anchor}")}</tbody></table></div>')
    lines.append(f'<div class="xr3-dashboard xr3-compact"><style>{css}</style>{radios}<div class="xr3-filter">'
                 f'<span>Show:</span> {labels}</div><div class="xr3-list">{"".join(groups)}</div></div>')
    return _HTML("".join(lines))


# --- figures ------------------------------------------------------------------------------------------------
#: Pixels per inch of the PNG (1.5 × the 100 px per inch at which the book shows it, for sharp text).
DPI = 150
_names: set[str] = set()


def _keys(thesis) -> tuple[str, ...]:
    return (thesis,) if isinstance(thesis, str) else tuple(thesis or ())


def _figures_text(keys) -> str:
    nums = [k.split(" ", 1)[1] if k.startswith("Fig ") else None for k in keys]
    if keys and all(nums):
        return ("Fig " + nums[0]) if len(nums) == 1 else "Figs " + ", ".join(nums[:-1]) + " and " + nums[-1]
    return " and ".join(keys)


def figure(fig, caption: str, *, thesis=(), name: str = "", alt: str = ""):
    """Show ``fig`` once, as a PNG at the width it was drawn (the text column for ``plots.COLUMN`` inches),
    captioned "Thesis Fig 19 — <caption>" (``thesis``: the keys of ``xr3model.thesis.figures.FIGURES`` it
    reproduces) or "Not in the thesis — <caption>", with the label ``name`` (default from the first key),
    which the figure index links to. The book's build step turns it into a numbered figure."""
    import matplotlib.pyplot as plt
    from IPython.display import display
    from PIL import Image

    from xr3model.thesis.figures import BY_KEY, anchor
    keys = _keys(thesis)
    unknown = [k for k in keys if k not in BY_KEY]
    if unknown:
        raise ValueError(f"figure: {unknown[0]!r} is not a figure of the thesis (xr3model.thesis.figures.FIGURES)")
    name = name or (anchor(keys[0]) if keys else "fig-" + _slug(caption)[:48])
    base, n = name, 2
    while name in _names:
        name, n = f"{base}-{n}", n + 1
    _names.add(name)
    text = (f"Thesis {_figures_text(keys)} — " if keys else "Not in the thesis — ") + caption
    readable(fig)
    image = _drawn(fig)
    smallest, problems = smallest_text_pt(fig), text_problems(fig)
    plt.close(fig)
    from PIL.PngImagePlugin import PngInfo
    info = PngInfo()
    info.add_text(SMALLEST_TEXT_KEY, f"{smallest:.2f}")        # the book test reads them: the smallest text,
    info.add_text(TEXT_PROBLEMS_KEY, "; ".join(problems))       # and text cut or overlapping
    full, small = io.BytesIO(), io.BytesIO()
    image.save(full, format="png", pnginfo=info)
    image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        small, format="png", optimize=True, pnginfo=info)
    data = min(full.getvalue(), small.getvalue(), key=len)
    width = round(image.width * 100 / DPI)
    plain = re.sub(r"[`*$]", "", text)
    display({"image/png": base64.b64encode(data).decode("ascii"), "text/plain": f"<Figure: {plain}>"}, raw=True,
            metadata={"image/png": {"width": width},
                      "xr3": {"figure": {"caption": text, "name": name, "alt": alt or plain}}})


#: Figures are drawn for a phone first. A figure's text is legible on a screen when it is big in CSS pixels,
#: and a vector figure scales with the column exactly as a PNG does: a 6.8 in figure with 8 pt text shows that
#: text at 5 px in a phone's 358 px column whatever its format. So every figure is drawn :data:`WIDTH` inches
#: wide with no text under :data:`MIN_TEXT_PT`, its panels stacked one above the other: shown at its drawn width
#: on a desktop (9 pt = 12.5 px) and scaled to a phone's column (≥ 9 px down to a 331 px figure), as a PNG
#: (lighter than an SVG of a dense curve, and at 150 px per inch sharp on a phone's 2× screen).
WIDTH = 4.6
MIN_TEXT_PT = 9.0
SMALLEST_TEXT_KEY = "xr3-smallest-text-pt"
TEXT_PROBLEMS_KEY = "xr3-text-problems"


def readable(fig, width: float = WIDTH, min_pt: float = MIN_TEXT_PT) -> None:
    """``fig`` laid out for every screen: its grid of panels stacked into one column (column by column, so
    that panels sharing an x axis stay together), ``width`` inches wide, and no text under ``min_pt``."""
    from matplotlib.gridspec import GridSpec
    from matplotlib.text import Text
    grid = [ax for ax in fig.axes if ax.get_subplotspec() is not None and ax.get_label() != "<colorbar>"]
    specs = {}
    for ax in grid:
        ss = ax.get_subplotspec()
        gs = ss.get_gridspec()
        if isinstance(gs, GridSpec) and type(gs) is GridSpec:
            specs.setdefault(id(gs), (gs, []))[1].append(ax)
    w, h = fig.get_size_inches()
    if len(specs) == 1:
        gs, axes = next(iter(specs.values()))
        rows, cols = gs.get_geometry()
        if cols > 1:
            cells = {(ax.get_subplotspec().rowspan.start, ax.get_subplotspec().colspan.start): ax for ax in axes}
            # column by column when a column shares its x axis (its panels belong together), else row by row
            by_column = any(ax.get_shared_x_axes().joined(ax, cells[(r + 1, c)])
                            for (r, c), ax in cells.items() if (r + 1, c) in cells)
            order = sorted({(ax.get_subplotspec().colspan.start, ax.get_subplotspec().rowspan.start) if by_column else
                            (ax.get_subplotspec().rowspan.start, ax.get_subplotspec().colspan.start) for ax in axes})
            panel = max(1.9, min(3.6, h / rows * 0.95))
            new = GridSpec(len(order), 1, figure=fig)
            for ax in axes:
                ss = ax.get_subplotspec()
                at = (ss.colspan.start, ss.rowspan.start) if by_column else (ss.rowspan.start, ss.colspan.start)
                ax.set_subplotspec(new[order.index(at)])
                if ax.name != "polar":
                    ax.yaxis.set_tick_params(labelleft=True)
            h = panel * len(order) + (h - h / rows * rows)
    if w > width:
        fig.set_size_inches(width, h)
    elif len(specs) == 1:
        fig.set_size_inches(w, h)
    for ax in fig.axes:
        for which in ("x", "y"):
            axis = getattr(ax, f"{which}axis")
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                for label in (tick.label1, tick.label2):
                    if label.get_fontsize() < min_pt:
                        label.set_fontsize(min_pt)
        ax.tick_params(labelsize=max(min_pt, matplotlib_rc("xtick.labelsize")))
    for t in fig.findobj(Text):
        if t.get_fontsize() < min_pt:
            t.set_fontsize(min_pt)
    crowded = [ax for ax in fig.axes if ax.get_legend() is not None and len(ax.get_legend().get_texts()) > 3]
    from matplotlib.layout_engine import ConstrainedLayoutEngine
    if len(crowded) == 1 and not fig.legends and isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine):            # a long legend covers the curves (and the thesis's marks)
        ax = crowded[0]                                 # on a narrow figure: it goes under the figure instead
        old = ax.get_legend()
        handles, labels = old.legend_handles, [t.get_text() for t in old.get_texts()]
        old.remove()
        fig.legend(handles, labels, loc="outside lower center", ncols=2, frameon=False)
    for legend in list(fig.legends):                  # three columns of 9 pt names are wider than a phone
        where = getattr(legend, "_outside_loc", None)
        if getattr(legend, "_ncols", 1) > 2 and where in ("lower", "upper"):
            handles, labels = legend.legend_handles, [t.get_text() for t in legend.get_texts()]
            frame = legend.get_frame_on()
            legend.remove()
            fig.legend(handles, labels, loc=f"outside {where} center", ncols=2, frameon=frame)
    for ax in fig.axes:
        legend = ax.get_legend()
        if legend is not None and getattr(legend, "_ncols", 1) > 2:
            handles, labels = legend.legend_handles, [t.get_text() for t in legend.get_texts()]
            ax.legend(handles, labels, loc=legend._loc, ncols=2)


def matplotlib_rc(key: str) -> float:
    import matplotlib
    from matplotlib.font_manager import FontProperties
    v = matplotlib.rcParams[key]
    return float(v) if isinstance(v, (int, float)) else FontProperties(size=v).get_size_in_points()


def text_problems(fig) -> list[str]:
    """Text of the drawn ``fig`` a reader cannot read: cut by the figure's edge, or tick labels of one axis that
    overlap each other."""
    from matplotlib.text import Text
    renderer = fig.canvas.get_renderer()
    width, height = fig.bbox.width, fig.bbox.height
    out, shown = [], {}                        # the tick labels drawn: those of ticks inside the axis's view
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            lo, hi = sorted(axis.get_view_interval())
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                inside = lo - 1e-9 * (abs(lo) + abs(hi)) <= tick.get_loc() <= hi + 1e-9 * (abs(lo) + abs(hi))
                for label in (tick.label1, tick.label2):
                    shown[id(label)] = inside and label.get_visible()
    for t in fig.findobj(Text):
        if not (t.get_visible() and t.get_text().strip()) or not shown.get(id(t), True):
            continue
        box = t.get_window_extent(renderer)
        if box.width > 0 and (box.x0 < -1 or box.y0 < -1 or box.x1 > width + 1 or box.y1 > height + 1):
            out.append(f"cut by the figure's edge: {t.get_text()[:40]!r}")
    for ax in fig.axes:
        for axis, lo in ((ax.xaxis, "x0"), (ax.yaxis, "y0")):
            labels = [lab for tick in axis.get_major_ticks() for lab in (tick.label1,)
                      if shown.get(id(lab)) and lab.get_text().strip()]
            boxes = sorted((lab.get_window_extent(renderer) for lab in labels), key=lambda b: getattr(b, lo))
            for a, b in zip(boxes, boxes[1:]):
                if a.overlaps(b) and a.width > 0 and b.width > 0:
                    out.append(f"tick labels overlap on the {axis.axis_name} axis of {ax.get_title()[:30]!r}")
                    break
    return out


def smallest_text_pt(fig) -> float:
    """The smallest font size of any text the drawn ``fig`` shows (tick labels, legends, annotations)."""
    from matplotlib.text import Text
    sizes = [t.get_fontsize() for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()
             and t.get_window_extent().width > 0]
    return min(sizes) if sizes else MIN_TEXT_PT


def _drawn(fig, pad_inches: float = 0.04):
    """``fig`` drawn once at :data:`DPI` on white and cropped to its tight box plus ``pad_inches``, as an RGB
    image: what ``savefig(bbox_inches="tight")`` gives, which draws (and lays out) the figure twice."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    fig.set_dpi(DPI)
    fig.patch.set_facecolor("white")
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    canvas.draw()
    box = fig.get_tightbbox(canvas.get_renderer()).padded(pad_inches)
    pixels = np.asarray(canvas.buffer_rgba())
    height, width = pixels.shape[:2]
    x0, x1 = max(0, math.floor(box.x0 * DPI)), min(width, math.ceil(box.x1 * DPI))
    y0, y1 = max(0, math.floor(height - box.y1 * DPI)), min(height, math.ceil(height - box.y0 * DPI))
    return Image.fromarray(pixels[y0:y1, x0:x1]).convert("RGB")


def glue(name: str, value, *, display: bool = False) -> None:
    """``myst_nb.glue``: the value for the prose of this and other pages (``{glue:text}`name:.2f``), written
    as a plain number (a numpy scalar's repr would not read back)."""
    from myst_nb import glue as _glue
    if isinstance(value, np.generic):
        value = value.item()
    _glue(name, value, display=display)


# --- the figure index -----------------------------------------------------------------------------------------
def figure_index(ds):
    """The figure-index page's table: each thesis figure, the book figure (or chapter) that reproduces it,
    the dataset variables, and why not for the rest."""
    titles = chapter_titles()
    frame = ds.to_dataframe()
    rows = []
    for key, f in frame.iterrows():
        title = html.escape(str(f.title))
        if not f.study_name:
            rows.append(f'<tr class="xr3-not"><th>{html.escape(key)}</th><td>{title}</td>'
                        f'<td colspan="2"><span class="xr3-badge xr3-not-reproducible">not reproducible</span> '
                        f'{html.escape(str(f.why))}</td></tr>')
            continue
        target = f"{f.study_name}.html" + (f"#{f.book_label}" if str(getattr(f, "book_label", "")).strip() else "")
        chapter = html.escape(_short_title(titles.get(f.study_name, f.study_name)))
        where = f'<a href="{target}">{"figure in " if str(getattr(f, "book_label", "")).strip() else ""}{chapter}</a>'
        variables = ", ".join(f"<code>{html.escape(v)}</code>" for v in str(f.variables).split(", ") if v)
        data = (f"<code>{html.escape(f.study_name)}.nc</code>: {variables}"
                + (f' <span class="xr3-source">({html.escape(str(f.selection))})</span>' if str(f.selection).strip() else "")
                if int(f.built) else f"<code>{html.escape(f.study_name)}.nc</code> not built")
        command = f'<details><summary>command</summary><code>{html.escape(str(f.command))}</code></details>' \
            if str(f.command).strip() else ""
        rows.append(f"<tr><th>{html.escape(key)}</th><td>{title}</td><td>{where}</td><td>{data}{command}</td></tr>")
    return _HTML('<div class="xr3-scroll"><table class="xr3-table xr3-figure-index"><thead><tr><th>thesis</th><th>title</th>'
                 f'<th>in this book</th><th>dataset and variables</th></tr></thead><tbody>{"".join(rows)}</tbody></table></div>')
