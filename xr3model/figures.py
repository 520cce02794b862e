"""Every figure and table of the thesis, and where the book reproduces it (or why it cannot).

The figure-index page reads this table and fills each row from the study's dataset: whether it exists,
the variables named here, and the command (parameters) that made it.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Figure:
    key: str
    title: str
    study: str | None            # None: not reproducible here
    variables: tuple[str, ...] = ()
    selection: str = ""          # which slice of the dataset is the thesis's figure
    reason: str = ""             # why not, for the rest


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
           "linear against non-linear (the listing prints no Loads and Motions pressure)"),
    Figure("Fig 7", "C.G. acceleration vs time", "time_validation", ("z2dot_ft_s2",)),
    Figure("Fig 8", "C.G. acceleration error vs time", "time_validation", ("err_nl_z2dot_pct",),
           "linear against non-linear"),
    Figure("Fig 9", "Draft vs time", "time_validation", ("draft_in", "lm_draft_in")),
    Figure("Fig 10", "Draft error vs time", "time_validation", ("err_lm_draft_pct", "err_nl_draft_pct")),
    Figure("Fig 11", "Pitch rate vs time", "time_validation", ("omega_deg_s", "lm_omega_deg_s")),
    Figure("Fig 12", "Pitch rate error vs time", "time_validation", ("err_lm_omega_pct", "err_nl_omega_pct")),
    Figure("Fig 13", "Pitch angle vs time", "time_validation", ("theta_deg", "lm_theta_deg")),
    Figure("Fig 14", "Pitch error vs time", "time_validation", ("err_lm_theta_pct", "err_nl_theta_pct")),
    Figure("Fig 15", "Wave differential forces and moments", None, reason=_DRAWING),
    Figure("Fig 16", "State variable representation of the wave forcing function", "bode_ahead", ("heave", "pitch"),
           "response.fig16_system builds it; tests/test_response.py holds it equal to the direct form"),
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
           "heading_deg=180"),
    Figure("Fig 40", "Observed pitch spectrum, 15 kts, cross seas", None, reason=_OBSERVED),
    Figure("Fig 41", "Observed pitch-rate spectrum, 15 kts, cross seas", None, reason=_OBSERVED),
    Figure("Fig 42", "Linear system pitch spectrum, 15 kts, cross seas", "pitch_spectra", ("pitch",), "heading_deg=90"),
    Figure("Fig 43", "Linear system pitch-rate spectrum, 15 kts, cross seas", "pitch_spectra", ("pitch_rate",),
           "heading_deg=90"),
    Figure("Fig 44", "Observed pitch spectrum, 15 kts, following seas", None, reason=_OBSERVED),
    Figure("Fig 45", "Observed pitch-rate spectrum, 15 kts, following seas", None, reason=_OBSERVED),
    Figure("Fig 46", "Linear system pitch spectrum, 15 kts, following seas", "pitch_spectra", ("pitch",), "heading_deg=0"),
    Figure("Fig 47", "Linear system pitch-rate spectrum, 15 kts, following seas", "pitch_spectra", ("pitch_rate",),
           "heading_deg=0"),
    Figure("Figs A1-A12", "Wide-band noise spectra (Appendix A)", None, reason=_OBSERVED),
    Figure("Listing 3", "Parametric eigenvalue solution (its printed outputs)", "root_locus",
           ("omega_n_rad_s", "zeta", "mode_eigenvalue_real", "draft_in", "theta_deg")),
    Figure("ch. V.E, VII.B", "The describing-function study proposed by the thesis", "describing_function",
           ("n1_closed", "loop_real", "lc_pred_deg", "forced_deg", "df_deg")),
)
