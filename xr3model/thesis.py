"""The thesis's published numbers, each with its source, for the chapters and tests to compare against.

Page numbers are not printed in the OCR text; a source names the section, table, figure or equation
and quotes the words the number stands in.  Values are as printed.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from importlib import resources

import numpy as np


@dataclass(frozen=True)
class Claim:
    value: float
    unit: str
    source: str
    quote: str = ""


# --- ch. IV.B, TABLE OF OPERATING PARAMETERS ------------------------------------------------------
_TABLE = "ch. IV.B, TABLE OF OPERATING PARAMETERS"
TRIM_TABLE_LINEAR = {
    "pbbar_lbf_ft2": Claim(24.85, "lbf ft-2", _TABLE, "A1=.390  P1bar  24.85 lbf/ft2"),
    "omega_p_rad_s": Claim(5.02, "rad s-1", _TABLE, "C=1.5 la  w p  5.02 rad/sec"),
    "draft_in": Claim(8.497, "in", _TABLE, "Ws0=.27  ld  8.497 in."),
    "theta_deg": Claim(1.21, "degree", _TABLE, "Mf0=-1875  Theta  1.21 deg"),
}
TRIM_TABLE_LOADS_AND_MOTIONS = {
    "pbbar_lbf_ft2": Claim(24.84, "lbf ft-2", _TABLE, "24.84 lbf/ft2"),
    "omega_p_rad_s": Claim(5.46, "rad s-1", _TABLE, "5.46 rad/sec"),
    "draft_in": Claim(8.55, "in", _TABLE, "8.55 in."),
    "theta_deg": Claim(1.199, "degree", _TABLE, "1.199 deg"),
}

# --- eigenvalues and pitch frequencies, ch. II.D.2.e, III.F, IV.C.4 ------------------------------
EIGENVALUES = {
    "heave_pressure_real": Claim(-30.0, "s-1", "ch. III.F", "a complex pair, located in the vicinity of -30 +- 30j"),
    "heave_pressure_imag": Claim(30.0, "s-1", "ch. III.F", "-30 +- 30j"),
    "real": Claim(-0.5, "s-1", "ch. III.F", "a real eigenvalue in the vicinity of -.5"),
    "pitch_real": Claim(0.0, "s-1", "ch. III.F",
                        "an additional complex pair near 0 +- 4j, representing the very lightly-damped pitch response"),
    "pitch_imag": Claim(4.0, "s-1", "ch. III.F", "near 0 +- 4j"),
}
PITCH_FREQUENCY = {
    "lm_10kts": Claim(3.2, "rad s-1", "ch. II.D.2.e",
                      "the Loads and Motions program predicted a natural pitch frequency of 3.2 rad/sec at 10 kts"),
    "lm_20kts": Claim(5.4, "rad s-1", "ch. II.D.2.e", "and 5.4 rad/sec at 20 kts"),
    "linear_without_planing": Claim(3.3, "rad s-1", "ch. II.D.2.e",
                                    "compared with a constant pitch frequency of 3.3 rad/sec for the linear model"),
    "step_linear": Claim(5.04, "rad s-1", "ch. IV.C.4 (Fig 11)",
                         "The frequencies compare favorably, 5.04 rad/sec for the linear model"),
    "step_lm": Claim(5.28, "rad s-1", "ch. IV.C.4 (Fig 11)", "and 5.28 for the Loads and Motion program"),
    "lm_step_10kts": Claim(3.7, "rad s-1", "ch. V.E.1.a",
                           "a natural pitch period of 1.64 secs, or 3.7 rad/sec"),
}
LINEAR_PITCH_RESONANCE = {        # ahead seas, ch. V.E.1 (encounter frequency of the linear resonance)
    10.0: Claim(3.39, "rad s-1", "ch. V.E.1 and V.E.1.a (Fig 17)", "3.39 rad/sec at 10 knots"),
    20.0: Claim(4.68, "rad s-1", "ch. V.E.1.b (Fig 19)", "in the linear data (4.68 rad/sec)"),
    30.0: Claim(6.46, "rad s-1", "ch. V.E.1.c (Fig 21)", "Pitch resonates at 6.46 rad/sec in the linear system"),
}

# --- ch. IV.C, the step-weight run ---------------------------------------------------------------
STEP_RUN = {
    "weight_lbf": Claim(6500.0, "lbf", "ch. IV.B", "run at 6500 lb weight"),
    "speed_kts": Claim(20.0, "kt", "ch. IV.B", "at 20 kts"),
    "wstep_lbf": Claim(100.0, "lbf", "ch. IV.C; listing PARAMETER WSTEP=100.", "a 100 lb step weight reduction"),
    "t_end_s": Claim(3.0, "s", "ch. IV.C; listing FINTIM=3.0", "run 3.0 secs"),
    "dt_s": Claim(0.05, "s", "listing OUTDEL=.05", ""),
    "lm_xcg_from_transom_ft": Claim(9.825, "ft", "ch. IV.B", "C.G. 9.825 ft. ahead of the aft transom"),
}


# --- ch. V.E, the linear system in ahead seas (Figs 17, 19, 21, 23, 25) -----------------------------
_V1 = "ch. V.E.1"
AHEAD = {
    "heave_peak_10kts": Claim(3.39, "rad s-1", _V1, "the speed-dependent resonant peak of heave in the linear "
                              "model varying from an encounter frequency of 3.39 rad/sec at 10 knots"),
    "heave_peak_30kts": Claim(6.45, "rad s-1", _V1, "to 6.45 rad/sec at 30 kts"),
    "pitch_peak_10kts": Claim(3.39, "rad s-1", "ch. V.E.1.a (Fig 17)", "compared with 3.39 rad/sec for the linear model"),
    "pitch_flattening_20kts": Claim(4.68, "rad s-1", "ch. V.E.1.b (Fig 19)",
                                    "a distinct flattening at the peak of resonance ... in the linear data (4.68 rad/sec)"),
    "pitch_resonance_20kts": Claim(5.0, "rad s-1", "ch. V.E.1.b (Fig 19)", "Both models resonate at 5.0 rad/sec"),
    "pitch_peak_30kts": Claim(6.46, "rad s-1", "ch. V.E.1.c (Fig 21)", "Pitch resonates at 6.46 rad/sec in the linear system"),
    "heave_shallow_null_10kts": Claim(3.0, "rad s-1", "ch. V.E.1.a (Fig 17)",
                                      "A shallow null, of undetermined origin, appears in both heave curves at 3.0 rad/sec"),
    "heave_null_10kts": Claim(8.36, "rad s-1", "ch. V.E.1.a (Fig 17)", "A very sharp null occurs at 8.36 rad/sec in both models"),
    "heave_null_omega_i_10kts": Claim(3.15, "rad s-1", "ch. V.E.1.a",
                                      "this is at an incident wave frequency of 3.15 rad/sec, or a wavelength of 20 ft"),
    "heave_null_20kts": Claim(14.0, "rad s-1", "ch. V.E.1.b (Fig 19)",
                              "Heave shows the characteristic null in both models at an encounter frequency of 14 rad/sec"),
    "heave_null_30kts": Claim(20.0, "rad s-1", "ch. V.E.1.c (Fig 21)",
                              "The heave null due to the 20 ft wavelength ... representing an encounter frequency of 20.0 rad/sec"),
    "pitch_null_10kts": Claim(11.54, "rad s-1", "ch. V.E.1.a (Fig 17)",
                              "distinctly visible in the linear model at 11.54 rad/sec"),
    "pitch_null_20kts": Claim(20.0, "rad s-1", "ch. V.E.1.b (Fig 19)", "The linear system predicts a pitch null at 20.0 rad/sec"),
    "pitch_rolloff_20kts": Claim(-12.0, "dB/octave", "ch. V.E.1.b (Fig 19)",
                                 "fall off above resonance with identical roll-offs of 12 dB per octave"),
    "pitch_rolloff_30kts": Claim(-12.0, "dB/octave", "ch. V.E.1.c (Fig 21)",
                                 "Roll-off in pitch remains the same above resonance, approximately 12 dB per octave"),
    "heave_rolloff_30kts": Claim(-10.0, "dB/octave", "ch. V.E.1.c (Fig 21)",
                                 "heave response in both models falls off more shallowly, approximately 10 dB per octave"),
    "heave_vs_lm_db": Claim(-11.0, "dB", _V1, "less responsive than the Loads and Motions program, by 11 dB in heave"),
    "pitch_vs_lm_db": Claim(-6.0, "dB", _V1, "and 6 dB in pitch"),
}
NULLS = {   # V-15 incident frequencies of the heave nulls, as the text quotes them twice
    "heave_null_n1": Claim(3.14, "rad s-1", _V1, "a sharp null occurring at incident wave frequencies, w_i of 3.14, 4.4, and 5.38"),
    "heave_null_n2": Claim(4.4, "rad s-1", _V1, "4.4"),
    "heave_null_n3": Claim(5.38, "rad s-1", _V1, "5.38 rad/sec ... a value of n, in eqn (V-15), of 1, 2 and 3"),
    "heave_null_n2_alt": Claim(4.46, "rad s-1", "ch. V.E.1.a", "further nulls occur at a wave incident frequency of 4.46"),
    "heave_null_n3_alt": Claim(5.58, "rad s-1", "ch. V.E.1.a", "and 5.58 rad/sec, corresponding to wavelengths of 10 and 6.6 feet"),
    "l_over_lambda_null_1": Claim(1.0, "1", "ch. V.E.1.d (Fig 23)", "nulls ... may be observed at L/lambda = 1/4, 1.0, 2.0, and 3.0"),
    "l_over_lambda_null_2": Claim(2.0, "1", "ch. V.E.1.d (Fig 23)", "2.0"),
    "l_over_lambda_null_3": Claim(3.0, "1", "ch. V.E.1.d (Fig 23)", "3.0"),
    "l_over_lambda_null_quarter": Claim(0.25, "1", "ch. V.E.1.d (Fig 23)", "L/lambda = 1/4"),
    "l_over_lambda_node_1_5": Claim(1.5, "1", "ch. V.E.1.d (Fig 23)", "less distinct nodes may be observed at L/lambda = 3/2, 5/2, and 7/2"),
    "l_over_lambda_node_2_5": Claim(2.5, "1", "ch. V.E.1.d (Fig 23)", "5/2"),
    "l_over_lambda_node_3_5": Claim(3.5, "1", "ch. V.E.1.d (Fig 23)", "7/2"),
    "l_over_lambda_pitch_node": Claim(0.3, "1", "ch. V.E.1.d (Fig 23)",
                                      "The sharp node at L/lambda = .3 corresponding to a wave frequency of 1.75 rad/sec"),
    "pitch_node_omega_i": Claim(1.75, "rad s-1", "ch. V.E.1.d", "a wave frequency of 1.75 rad/sec ... the craft's natural pitch frequency"),
}

# --- ch. V.E.1, the non-linear mode the thesis saw in Loads and Motions ----------------------------------
NONLINEAR_MODE = {
    "lock_frequency": Claim(4.0, "rad s-1", "ch. V.E.1", "For wave amplitudes greater than .1 ft, the resonant peak "
                            "occurs at a frequency of 4 rad/sec, regardless of craft speed"),
    "amplitude_threshold": Claim(0.1, "ft", "ch. V.E.1", "For small wave amplitudes, less than .1 ft, the Loads and "
                                 "Motions resonant pitch frequency varies with craft speed in nearly an identical manner "
                                 "with the linear system"),
    "relaxation_time": Claim(0.66, "s", "ch. V.E.1", "the 4 rad/sec period observed for larger wave amplitudes "
                             "represents the fastest time (.66 sec) over which gapping can occur and the fans "
                             "sufficiently replenish the air mass"),
}

# --- ch. VI.C, the linear-system spectra at 15 kts (Figs 38, 39, 42, 43, 46, 47) ----------------------
_VI = "ch. VI.C.2"
SPECTRA_15KTS = {
    "ahead_pitch_rate_peak": Claim(4.26, "rad s-1", _VI + ".a (Fig 39)",
                                   "The linear system pitch rate data ... markedly peaked at 4.26 rad/sec"),
    "ahead_pitch_minimum": Claim(2.0, "rad s-1", _VI + ".a (Figs 36, 38)",
                                 "a local minima at 2.0 rad/sec ... The linear model replicates the observed data in pitch"),
    "ahead_pitch_node_encounter": Claim(9.75, "rad s-1", _VI + ".a",
                                        "the pitch node at n=1 (w=3.15 rad/sec) does not occur until an encounter frequency of 9.75 rad/sec"),
    "cross_pitch_null": Claim(3.5, "rad s-1", _VI + ".b (Fig 42)", "linear pitch response ... with a pronounced null at 3.5 rad/sec"),
    "cross_pitch_resonance": Claim(4.26, "rad s-1", _VI + ".b (Fig 42)", "Linear system resonance ... occurs at 4.26 rad/sec"),
    "following_pitch_resonance": Claim(-4.11, "rad s-1", _VI + ".c (Fig 46)", "Resonance occurs quite sharply at -4.11 rad/sec"),
    "following_max_encounter": Claim(0.3, "rad s-1", _VI + ".c",
                                     "the range of frequencies plotted in the linear model ... (.3 rad/sec to -40 rad/sec)"),
    "observed_wave_omega_i": Claim(2.2, "rad s-1", _VI, "a wavelength of approximately 6 feet; this wavelength represents an "
                                   "incident wave frequency of approximately 2.2 rad/sec"),
    "observed_wave_ahead": Claim(6.2, "rad s-1", _VI, "corresponding to encounter frequencies of 6.2"),
    "observed_wave_cross": Claim(2.2, "rad s-1", _VI, "2.2"),
    "observed_wave_following": Claim(-1.8, "rad s-1", _VI, "and -1.8 rad/sec, for ahead, cross, and following seas at 15 kts"),
    "observed_wavelength_ft": Claim(6.0, "ft", _VI, "a wavelength of approximately 6 feet"),
}


def loads_and_motions_step():
    """The Loads and Motions draft and pitch series of the step run, as repaired from the listing.

    Returns ``(time_s, draft_in, pitch_deg)``; entries the OCR lost are NaN.  Every repair is listed
    in ``data/loads_and_motions_repairs.csv`` and described in ``data/README.md``.
    """
    text = resources.files("xr3model").joinpath("data/loads_and_motions_step.csv").read_text()
    table = np.genfromtxt(text.splitlines(), delimiter=",", names=True)
    return table["time_s"], table["draft_in"], table["pitch_deg"]


def loads_and_motions_repairs() -> list[dict[str, str]]:
    """The repair log of :func:`loads_and_motions_step`, one dict per repair."""
    text = resources.files("xr3model").joinpath("data/loads_and_motions_repairs.csv").read_text()
    return list(csv.DictReader(text.splitlines()))
