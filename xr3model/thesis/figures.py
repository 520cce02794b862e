"""Every figure and table of the thesis, where the book reproduces it (or why it cannot), and the values
the thesis quotes from it.

The figure-index page reads this table and fills each row from the study's dataset: whether it exists,
the variables named here, and the command (parameters) that made it; it links each reproduced figure to the
book figure that draws it, whose label is :func:`anchor` of the figure's key (``report.figure`` gives a
figure that label from the ``thesis`` keys it reproduces). :data:`QUOTED` lists, per thesis figure, the
peaks, nulls and nodes the text quotes from it, which ``plots`` marks on our curves with the thesis's value.
"""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class Figure:
    key: str
    title: str
    study: str | None            # None: not reproducible here
    variables: tuple[str, ...] = ()
    selection: str = ""          # which slice of the dataset is the thesis's figure
    reason: str = ""             # why not, for the rest
    shown_with: str = ""         # drawn in the same book figure as this other thesis figure
    anchored: bool = True        # the chapter has a figure (or table) labelled anchor(key); False: the chapter


def anchor(key: str) -> str:
    """The label of the book figure (or table) that reproduces thesis figure ``key``: "Fig 19" → thesis-fig-19."""
    return "thesis-" + re.sub(r"[^a-z0-9]+", "-", key.lower()).strip("-")


@dataclass(frozen=True)
class Quoted:
    """A value the thesis text quotes from one of its figures: a peak, null or node of ``variable`` (at
    ``speed_kts``, on the axis ``coord``), the number being ``thesis.<table>[<claim>]``."""

    variable: str
    table: str
    claim: str
    kind: str                    # "peak", "null", "node" or "minimum"
    speed_kts: float | None = None
    coord: str = "omega_e"

    def value(self):
        """The thesis's Claim, or None if ``xr3model.thesis.statements`` no longer has it."""
        from xr3model.thesis import statements
        return getattr(statements, self.table, {}).get(self.claim)


_DRAWING = "a drawing of the craft or of its forces, explained in the text of ch. II"
_LM = "Booth's Loads and Motions results, which survive only as plots in the thesis"
_OBSERVED = "XR-3 testcraft data (Lake San Antonio, 20 January 1977), which survive only as plots in the thesis"

FIGURES = (
    Figure("Table", "TABLE OF OPERATING PARAMETERS", "trim_table",
           ("table_pbbar_lbf_ft2", "table_omega_p_rad_s", "table_draft_in", "table_theta_deg"), "source"),
    Figure("Fig 1", "Assumed geometry of simplified XR-3", None, reason=_DRAWING),
    Figure("Fig 2", "Forces and moments on XR-3", None, reason=_DRAWING),
    Figure("Fig 3", "Detail of bow and sternseal", None, reason=_DRAWING),
    Figure("Fig 4", "State space representation of the linear system", "trim_table", ("a_analytic", "a_numerical"),
           "the minimal form; the 9-state matrix is LinearModel.a_thesis"),
    Figure("Fig 5", "Plenum pressure vs time", "time_validation", ("pbbar_lbf_ft2",)),
    Figure("Fig 6", "Plenum pressure error vs time", "time_validation", ("err_nl_pbbar_pct",),
           "linear against non-linear (the listing prints no Loads and Motions pressure)", shown_with="Fig 5"),
    Figure("Fig 7", "C.G. acceleration vs time", "time_validation", ("z2dot_ft_s2",)),
    Figure("Fig 8", "C.G. acceleration error vs time", "time_validation", ("err_nl_z2dot_pct",),
           "linear against non-linear", shown_with="Fig 7"),
    Figure("Fig 9", "Draft vs time", "time_validation", ("draft_in", "lm_draft_in")),
    Figure("Fig 10", "Draft error vs time", "time_validation", ("err_lm_draft_pct", "err_nl_draft_pct"), shown_with="Fig 9"),
    Figure("Fig 11", "Pitch rate vs time", "time_validation", ("omega_deg_s", "lm_omega_deg_s")),
    Figure("Fig 12", "Pitch rate error vs time", "time_validation", ("err_lm_omega_pct", "err_nl_omega_pct"), shown_with="Fig 11"),
    Figure("Fig 13", "Pitch angle vs time", "time_validation", ("theta_deg", "lm_theta_deg")),
    Figure("Fig 14", "Pitch error vs time", "time_validation", ("err_lm_theta_pct", "err_nl_theta_pct"), shown_with="Fig 13"),
    Figure("Fig 15", "Wave differential forces and moments", None, reason=_DRAWING),
    Figure("Fig 16", "State variable representation of the wave forcing function", "bode_ahead", ("heave", "pitch"),
           "response.fig16_system builds it; tests/test_response.py holds it equal to the direct form", anchored=False),
    Figure("Fig 17", "Linear frequency response, 10 kts, ahead seas", "bode_ahead", ("heave", "pitch"), "speed_kts=10"),
    Figure("Fig 18", "Loads and Motions frequency response, 10 kts, ahead seas", None, reason=_LM),
    Figure("Fig 19", "Linear frequency response, 20 kts, ahead seas", "bode_ahead", ("heave", "pitch"), "speed_kts=20"),
    Figure("Fig 20", "Loads and Motions frequency response, 20 kts, ahead seas", None, reason=_LM),
    Figure("Fig 21", "Linear frequency response, 30 kts, ahead seas", "bode_ahead", ("heave", "pitch"), "speed_kts=30"),
    Figure("Fig 22", "Loads and Motions frequency response, 30 kts, ahead seas", None, reason=_LM),
    Figure("Fig 23", "Linear heave frequency response vs L/lambda", "wavelength_nulls", ("heave", "l_over_lambda")),
    Figure("Fig 24", "Loads and Motions heave response vs lambda/L", None, reason=_LM),
    Figure("Fig 25", "Linear pitch frequency response vs L/lambda", "wavelength_nulls", ("pitch", "l_over_lambda")),
    Figure("Fig 26", "Loads and Motions pitch response vs lambda/L", None, reason=_LM),
    Figure("Fig 27", "Linear system frequency response, 20 kts, cross seas", "bode_cross", ("heave", "pitch"),
           "speed_kts=20, hull_wavenumber='thesis'"),
    Figure("Fig 28", "Loads and Motions heave response, 20 and 30 kts, cross seas", None, reason=_LM),
    Figure("Fig 29", "Loads and Motions pitch response, 20 kts, cross seas", None, reason=_LM),
    Figure("Fig 30", "Linear system frequency response, 30 kts, cross seas", "bode_cross", ("heave", "pitch"),
           "speed_kts=30, hull_wavenumber='thesis'"),
    Figure("Fig 31", "Loads and Motions pitch response, 30 kts, cross seas", None, reason=_LM),
    Figure("Fig 32", "Linear system frequency response, 20 kts, following seas", "bode_following",
           ("heave", "pitch", "omega_e", "encounter_branch")),
    Figure("Fig 33", "Loads and Motions frequency response, 20 kts, following seas", None, reason=_LM),
    Figure("Fig 34", "Setup for frequency domain data reduction", None, reason="a diagram of the laboratory equipment"),
    Figure("Fig 35", "Representative wide-band noise spectrum of the XR-3", None, reason=_OBSERVED),
    Figure("Fig 36", "Observed pitch spectrum, 15 kts, ahead seas", None, reason=_OBSERVED),
    Figure("Fig 37", "Observed pitch-rate spectrum, 15 kts, ahead seas", None, reason=_OBSERVED),
    Figure("Fig 38", "Linear system pitch spectrum, 15 kts, ahead seas", "pitch_spectra", ("pitch",), "heading_deg=180"),
    Figure("Fig 39", "Linear system pitch-rate spectrum, 15 kts, ahead seas", "pitch_spectra", ("pitch_rate",),
           "heading_deg=180", shown_with="Fig 38"),
    Figure("Fig 40", "Observed pitch spectrum, 15 kts, cross seas", None, reason=_OBSERVED),
    Figure("Fig 41", "Observed pitch-rate spectrum, 15 kts, cross seas", None, reason=_OBSERVED),
    Figure("Fig 42", "Linear system pitch spectrum, 15 kts, cross seas", "pitch_spectra", ("pitch",), "heading_deg=90"),
    Figure("Fig 43", "Linear system pitch-rate spectrum, 15 kts, cross seas", "pitch_spectra", ("pitch_rate",),
           "heading_deg=90", shown_with="Fig 42"),
    Figure("Fig 44", "Observed pitch spectrum, 15 kts, following seas", None, reason=_OBSERVED),
    Figure("Fig 45", "Observed pitch-rate spectrum, 15 kts, following seas", None, reason=_OBSERVED),
    Figure("Fig 46", "Linear system pitch spectrum, 15 kts, following seas", "pitch_spectra", ("pitch",), "heading_deg=0"),
    Figure("Fig 47", "Linear system pitch-rate spectrum, 15 kts, following seas", "pitch_spectra", ("pitch_rate",),
           "heading_deg=0", shown_with="Fig 46"),
    Figure("Figs A1-A12", "Wide-band noise spectra (Appendix A)", None, reason=_OBSERVED),
    Figure("Listing 3", "Parametric eigenvalue solution (its printed outputs)", "root_locus",
           ("omega_n_rad_s", "zeta", "mode_eigenvalue_real", "draft_in", "theta_deg")),
    Figure("ch. V.E, VII.B", "The describing-function study proposed by the thesis", "describing_function",
           ("n1_closed", "gap_loop", "lc_pred_deg", "forced_deg", "df_deg"), anchored=False),
)
BY_KEY = {f.key: f for f in FIGURES}


def book_anchor(key: str) -> str:
    """The label a link to thesis figure ``key`` goes to ('' where the chapter has none: link the chapter)."""
    f = BY_KEY[key]
    return anchor(f.shown_with or f.key) if f.study and f.anchored else ""


def _q(variable, table, claim, kind, speed, coord="omega_e"):
    return Quoted(variable, table, claim, kind, speed, coord)


#: The peaks, nulls and nodes the thesis's text quotes from each of its figures (ch. V.E and VI.C).
QUOTED: dict[str, tuple[Quoted, ...]] = {
    "Fig 17": (_q("heave", "AHEAD", "heave_peak_10kts", "peak", 10.0), _q("pitch", "AHEAD", "pitch_peak_10kts", "peak", 10.0),
               _q("heave", "AHEAD", "heave_shallow_null_10kts", "null", 10.0),
               _q("heave", "AHEAD", "heave_null_10kts", "null", 10.0), _q("pitch", "AHEAD", "pitch_null_10kts", "null", 10.0)),
    "Fig 19": (_q("pitch", "AHEAD", "pitch_flattening_20kts", "peak", 20.0),
               _q("pitch", "AHEAD", "pitch_resonance_20kts", "peak", 20.0),
               _q("heave", "AHEAD", "heave_null_20kts", "null", 20.0), _q("pitch", "AHEAD", "pitch_null_20kts", "null", 20.0)),
    "Fig 21": (_q("heave", "AHEAD", "heave_peak_30kts", "peak", 30.0), _q("pitch", "AHEAD", "pitch_peak_30kts", "peak", 30.0),
               _q("heave", "AHEAD", "heave_null_30kts", "null", 30.0)),
    "Fig 23": (_q("heave", "NULLS", "l_over_lambda_null_quarter", "null", 10.0, "l_over_lambda"),
               _q("heave", "NULLS", "l_over_lambda_pitch_node", "node", 10.0, "l_over_lambda"),
               *[_q("heave", "NULLS", f"l_over_lambda_null_{n}", "null", 20.0, "l_over_lambda") for n in (1, 2, 3)],
               *[_q("heave", "NULLS", f"l_over_lambda_node_{n}_5", "node", 20.0, "l_over_lambda") for n in (1, 2, 3)]),
    "Fig 38": (_q("pitch", "SPECTRA_15KTS", "ahead_pitch_minimum", "minimum", 15.0),),
    "Fig 39": (_q("pitch_rate", "SPECTRA_15KTS", "ahead_pitch_rate_peak", "peak", 15.0),),
    "Fig 42": (_q("pitch", "SPECTRA_15KTS", "cross_pitch_null", "null", 15.0),
               _q("pitch", "SPECTRA_15KTS", "cross_pitch_resonance", "peak", 15.0)),
    "Fig 46": (_q("pitch", "SPECTRA_15KTS", "following_pitch_resonance", "peak", 15.0),),
}


def quoted(*keys: str) -> tuple[Quoted, ...]:
    """The quoted values of thesis figures ``keys`` (for ``plots``' markers)."""
    return tuple(q for k in keys for q in QUOTED.get(k, ()))
