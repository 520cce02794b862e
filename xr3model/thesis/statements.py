"""The thesis's checkable statements, each with its location, its full sentence and how the thesis got it.

Page numbers are not printed in the OCR text; a location names the section, table, figure or equation.
Every :class:`Claim` carries the number *as printed* (``printed``, which fixes its digits), the sentence
it stands in (``quote``) and its ``resolution``: how the thesis obtained it — read off its 51-point
frequency grid (``grid_v``, ``grid_vi``), printed in a table or the text (``digits``), worded as an
approximation (``approximately``), as an order of magnitude (``order``, ``parts``), measured on a 3 s
time series (``record``), read off Booth's 1 rad/s grid (``lm_grid``) or a qualitative statement
(``words``, value 1 = "it holds").  :mod:`xr3model.thesis.checks` turns each resolution into one tolerance class,
written once; no claim carries a tolerance of its own.

``kind`` says whose statement it is: ``model`` (about the linear or non-linear model, which this project
can hold), ``other model`` (a Loads and Motions or Aerojet number, set beside ours), ``arithmetic`` (a
number the thesis derives from its own numbers and formulas: its consistency, not a model result).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from importlib import resources

import numpy as np

#: The resolutions a claim can have (the tolerance classes of :mod:`xr3model.thesis.checks`).
RESOLUTIONS = ("grid_v", "grid_vi", "digits", "approximately", "order", "parts", "record", "lm_grid", "words")
KINDS = ("model", "other model", "arithmetic")


@dataclass(frozen=True)
class Claim:
    value: float
    unit: str
    source: str
    quote: str = ""
    printed: str = ""              # the number as printed ("8.497", "14", "1/4"); "" for a qualitative claim
    resolution: str = "digits"
    kind: str = "model"

    def __post_init__(self):
        if self.resolution not in RESOLUTIONS:
            raise ValueError(f"resolution {self.resolution!r}: valid are {', '.join(RESOLUTIONS)}")
        if self.kind not in KINDS:
            raise ValueError(f"kind {self.kind!r}: valid are {', '.join(KINDS)}")


def _n(printed: str, unit: str, source: str, quote: str, resolution: str = "digits", kind: str = "model") -> Claim:
    """A numeric claim from its printed text ("1/4" is a fraction, "-.5" a decimal)."""
    text = printed.replace("−", "-")
    if "/" in text:
        a, b = text.split("/")
        value = float(a) / float(b)
    else:
        value = float(text)
    return Claim(value, unit, source, quote, printed, resolution, kind)


def _w(source: str, quote: str, kind: str = "model") -> Claim:
    """A qualitative claim: value 1, "the statement holds"."""
    return Claim(1.0, "", source, quote, "", "words", kind)


# --- the sentences, once (several claims quote the same sentence) ------------------------------------
_IIC = ("The constant sidewall area as used by Gerba and Thaler yields a good approximation to craft motion in "
        "the heave and pressure modes. However, it is a source of strong coupling between draft and pitch, and a "
        "more detailed modeling is necessary to achieve good agreement with the Loads and Motion Program, as well "
        "as known craft behavior in pitch.")
_IIDE = ("Specifically, the Loads and Motions program predicted a natural pitch frequency of 3.2 rad/sec at 10 kts, "
         "and 5.4 rad/sec at 20 kts, compared with a constant pitch frequency of 3.3 rad/sec for the linear model.")
_IIE = ("However, the craft in this model is particularly sensitive to pitch, and once excited in this mode, is "
        "very lightly damped.")
_IIIF = ("Examination of the eigenvalues of the 9-by-9 matrix shows four eigenvalues at the origin (0 ± 0j) which "
         "represent the integrated output equations for z, Theta, M_b, and P_bbar; the remaining eigenvalues "
         "consist of a complex pair, located in the vicinity of -30 ± 30j, and a real eigenvalue in the vicinity "
         "of -.5, as in ref [5], and an additional complex pair near 0 ± 4j, representing the very lightly-damped "
         "pitch response.")
_IVA1 = ("The larger solution of this quadratic, corresponding to the physically unrealizable condition of reverse "
         "flow through the fans, is rejected.")
_IVA2 = ("This particular problem is somewhat slow to converge; convergence is enhanced by amplifying the computed "
         "changes in draft and pitch by 1.9, but after two hundred iterations residuals on the order of ten lbf "
         "and ten ft-lbf may still be observed.")
_IVB = ("The XR-3 Loads and Motion program was run at 6500 lb weight, C.G. 9.825 ft. ahead of the aft transom at "
        "20 kts.")
_TABLE = "ch. IV.B, TABLE OF OPERATING PARAMETERS"
_TQ = ("TABLE OF OPERATING PARAMETERS (linear system: parameter, affected variable, steady-state value; Loads and "
       "Motions: steady-state value): A1=.390 P1bar 24.85 lbf/ft2 24.84 lbf/ft2; C_la=1.5 w_p 5.02 rad/sec "
       "5.46 rad/sec; Ws0=.27 ld 8.497 in. 8.55 in.; Mf0=-1875 Theta 1.21 deg 1.199 deg")
_IVC1 = ("The two curves are in quite good general agreement, with the magnitude of error being on the order of "
         "several parts per thousand. The linear model exhibits a greater pressure reduction in the initial "
         "pressure transient, than does the Loads and Motion results, and this transient is more heavily damped in "
         "the linear model.")
_IVC1b = ("Pitch appears to couple more strongly into pressure in the linear model; however, the magnitude of pitch "
          "is significantly greater in the linear model due to the absence of significant damping terms. Finally, "
          "the pressure in the Loads and Motion program is tending toward a slightly higher value, further "
          "supporting the supposition that leakage area has decreased in the Loads and motion program.")
_IVC2 = ("They generally exhibit similar characteristics, but due to the larger initial pressure reduction of the "
         "linear model, there is a more pronounced overshoot in C.G. acceleration in the linear model.")
_IVC3 = ("As has been previously verified by the Gerba/Thaler model, draft is very well approximated by a linear "
         "model. For this particular disturbance, it appears to be slightly less damped and tending toward a lower "
         "steady-state value in the linear model. Little evidence of pitch coupling is apparent, and errors are on "
         "the order of parts per thousand.")
_IVC4a = ("The linear model exhibits a pitch rate of approximately twice the magnitude of the Loads and Motion "
          "program; this may ostensibly be attributed to the sharper pressure transient previously observed")
_IVC4b = ("In addition, the linear model is significantly less damped in pitch; therefore this larger magnitude "
          "angular acceleration would build to a larger angular velocity, and persist for a longer period of time "
          "in the linear model.")
_IVC4c = "The frequencies compare favorably, 5.04 rad/sec for the linear model and 5.28 for the Loads and Motion program."
_IVC5 = ("Both show basically identical characteristics; i.e., an initial pitch down induced by the pressure drop, "
         "and an exponential decay to a lower pitch angle induced by the draft change. The magnitude of pitch angle "
         "change reflects the larger angular velocity of the linear model, and the difference between the damping "
         "of the Loads and Motion program and the linear model is quite dramatic. The magnitude of error, however, "
         "is on the order of parts per hundred.")
_V1 = ("One may observe the general similarity of the two simulations, with the speed-dependent resonant peak of "
       "heave in the linear model varying from an encounter frequency of 3.39 rad/sec at 10 knots, to 6.45 rad/sec "
       "at 30 kts, while the non-linear system varies from 4.0 to approximately 5.0 rad/sec.")
_V1b = ("The frequency interval of the non-linear study was considerably coarser than that utilized in the linear "
        "model, 1 rad/sec vs. less than .1 rad/sec. The linear system is significantly less responsive than the "
        "Loads and Motions program, by 11 dB in heave and 6 dB in pitch.")
_V1c = ("This accounts in part for the tendency of the linear model to decrease in response slightly from an "
        "encounter frequency of 1 rad/sec, until just before the onset of resonance, unlike the Loads and Motions "
        "data; the half-power points in the Loads and Motions frequency resonance are more widely separated than "
        "are those of the linear system")
_V1d = ("The linear system shows the distinctly periodic frequency response predicted, with a sharp null occurring "
        "at incident wave frequencies, w_i of 3.14, 4.4, and 5.38 rad/sec. These frequencies correspond to a value "
        "of n, in eqn (V-15), of 1, 2 and 3. These nulls are quite sharp, and are not as well defined in the Loads "
        "and Motions studies due to the coarser frequency resolution, but are nonetheless visible in all runs.")
_V1e = ("For wave amplitudes greater than .1 ft, the resonant peak occurs at a frequency of 4 rad/sec, regardless "
        "of craft speed.")
_V1f = ("Thus the 4 rad/sec period observed for larger wave amplitudes represents the fastest time (.66 sec) over "
        "which gapping can occur and the fans sufficiently replenish the air mass to permit it to recur.")
_V1a1 = ("This behavior makes itself manifest as the 4.0 rad/sec resonance in pitch, compared with 3.39 rad/sec for "
         "the linear model. The Loads and Motions program shows, for small weight disturbances at these speeds, a "
         "natural pitch period of 1.64 secs, or 3.7 rad/sec.")
_V1a2 = ("As previously noted, the magnitude of the linear system pitch response agrees fairly well, within 3 dB, "
         "of the non-linear Loads and Motions data, with a sharper peak due to the lighter linear damping; the "
         "heave magnitudes differ considerably, by -15 dB, due to the absence of plenum waves in the linear system.")
_V1a3 = ("A shallow null, of undetermined origin, appears in both heave curves at 3.0 rad/sec, just slightly before "
         "the onset of resonance. A very sharp null occurs at 8.36 rad/sec in both models; this is at an incident "
         "wave frequency of 3.15 rad/sec, or a wavelength of 20 ft. As predicted by Equations (V-15,16), further "
         "nulls occur at a wave incident frequency of 4.46 and 5.58 rad/sec, corresponding to wavelengths of 10 and "
         "6.6 feet respectively, but the Loads and Motion encounter frequencies did not range sufficiently high to "
         "observe them.")
_V1a4 = ("Pitch also shows general agreement; but Booth's Loads and Motion data shows a null at 6.0 rad/sec, vs. "
         "11.54 rad/sec for the linear system. ... It is suspiciously located at a 3/2 multiple of the non-linear "
         "response frequency of 4.0 rad/sec. In addition, Booth noted this identical discrepancy in comparison with "
         "the linearized Aerojet XR-3 model; the Aerojet model also predicted a null in the vicinity of 12 rad/sec, "
         "which Booth was unable to observe with the Loads and Motions program, but which is distinctly visible in "
         "the linear model at 11.54 rad/sec.")
_V1b1 = ("The linear pitch response is smaller than that observed at 10 kts, being about 6 dB less than the "
         "non-linear data, while the heave response remains consistently less than the non-linear data by 12 dB as "
         "at 10 kts.")
_V1b2 = ("The pitch data shows a distinct flattening at the peak of resonance in both models, although this occurs "
         "somewhat earlier in the non-linear data (4.0 rad/sec) than in the linear data (4.68 rad/sec), due to the "
         "more sharply-peaked pitch response of the latter. Both models resonate at 5.0 rad/sec, and fall off above "
         "resonance with identical roll-offs of 12 dB per octave, after the initially steeper roll-off of the "
         "linear system from peak resonance.")
_V1b3 = ("Heave shows the characteristic null in both models at an encounter frequency of 14 rad/sec; this is a "
         "wave frequency of 3.15 rad/sec, or a wavelength of 20 ft. The linear system predicts a pitch null at "
         "20.0 rad/sec, but the Loads and Motions data does not extend sufficiently high to observe this.")
_V1c1 = ("This is supported by the observation that pitch resonance occurs between the frequency previously observed "
         "as the characteristic non-linear response, and linear resonance, between 4.0 and 5.0 rad/sec; "
         "furthermore, the heave resonance is weakly peaked at a slightly higher frequency than pitch response, "
         "approximately 5.0 rad/sec, still closer to the predicted linear resonance at 6.46 rad/sec.")
_V1c2 = ("The linear model shows still lower magnitudes of pitch response, 6 to 8 dB below the Loads and Motion "
         "data. The heave magnitudes remain consistently 12 dB below the Loads and Motion data.")
_V1c3 = ("Pitch resonates at 6.46 rad/sec in the linear system, and between 4.0 and 5.0 rad/sec in the non-linear "
         "Loads and Motions data. Roll-off in pitch remains the same above resonance, approximately 12 dB per "
         "octave in both models, but heave response in both models falls off more shallowly, approximately 10 dB "
         "per octave in both models. The heave null due to the 20 ft wavelength is still apparent in the linear "
         "model, representing an encounter frequency of 20.0 rad/sec, but the Loads and Motions data did not extend "
         "sufficiently high in frequency for this null to be observed.")
_V1d1 = ("The difference in scale selected for plotting in the linearized model precludes crowding at the low end of "
         "the x-axis, since the bulk of the frequencies studied, 3.15 rad/sec and above, are shorter than craft "
         "length.")
_V1d2 = ("The linear system heave response shows distinct nulls for waves which are integer multiples or "
         "submultiples of the craft length, and may be observed at L/lambda = 1/4, 1.0, 2.0, and 3.0; less distinct "
         "nodes may be observed at L/lambda = 3/2, 5/2, and 7/2.")
_V1d3 = ("The sharp node at L/lambda = .3 corresponding to a wave frequency of 1.75 rad/sec is not the result of the "
         "periodic hull integrals; this wave frequency corresponds to the encounter frequency of 3.4 to 6.0 "
         "rad/sec, and is the craft's natural pitch frequency. It may be observed, also as a node, in the pitch "
         "response.")
_V1d4 = ("The natural pitch frequency variation with speed is obscured in this plot, since as the speed increases, "
         "the natural pitch frequency increases; but this is an encounter frequency, and the wave incident "
         "frequency which produces this encounter frequency decreases with increasing speed. Therefore, the two "
         "effects nearly cancel.")
_V1d5 = ("Figs 25 and 26 show pitch response for the linear system and the non-linear loads and Motion data of ref "
         "[1], plotted as was heave. Note that the nulls and nodes are roughly 180° out of phase, a node in pitch "
         "corresponding to null in heave and vice-versa.")
_VI2 = ("Qualitative sea conditions at the time of observation were noted as wave heights of 3 to 6 inches, with a "
        "wavelength of approximately 6 feet; this wavelength represents an incident wave frequency of approximately "
        "2.2 rad/sec, corresponding to encounter frequencies of 6.2, 2.2, and -1.8 rad/sec, for ahead, cross, and "
        "following seas at 15 kts.")
_VIa1 = ("A qualitative comparison of the two plots shows a rather remarkable similarity; the FFT of pitch shows a "
         "falling off in response from the very low frequency end to a local minima at 2.0 rad/sec with the onset "
         "of resonance occurring in the vicinity of 2.75 rad/sec; resonance peaks at 3.9 rad/sec and is completed "
         "at approximately 5.0 rad/sec. ... The linear model replicates the observed data in pitch almost precisely, "
         "with the exception of the two nodes at 2.2 and 6.28 rad/sec, due to the dominant local wave amplitudes in "
         "the observed data.")
_VIa2 = ("The linear system pitch rate data shows a sharper resonance than did linear pitch, the former being "
         "markedly peaked at 4.26 rad/sec, while the latter was relatively flat from 3.9 to 4.26 rad/sec.")
_VIa3 = ("Resonant rise also occurs earlier in the linear model, at approximately 2.0 rad/sec; but there is no "
         "indication of the peak at 5.25 rad/sec which occurs in the observed data.")
_VIa4 = ("No significant nodes or nulls occur in this frequency range; the pitch node at n=1 (w=3.15 rad/sec) does "
         "not occur until an encounter frequency of 9.75 rad/sec.")
_VIb1 = ("As in the FFT data, linear pitch response decreases until almost the onset of resonance, with a pronounced "
         "null at 3.5 rad/sec. ... Linear system resonance is sharper under these sea conditions, as is the observed "
         "data, and occurs at 4.26 rad/sec. Two high-frequency nulls at 5.25 and 7.0 rad/sec, and a node at 6.0 "
         "rad/sec, are distinctly visible in the observed data, although less prominently.")
_VIb2 = ("Comparison of the pitch rate FFT, Fig 41, with the linear system pitch rate response of Fig 43 shows the "
         "same good agreement as did the pitch data; the low frequency roll-off characteristics are very much the "
         "same, and the null predicted at 3.5 rad/sec by the linear model is prominently visible in the FFT.")
_VIc1 = ("Note that due to the technique utilized in generating encounter frequencies in the linear model, the range "
         "of frequencies plotted in the linear model is much greater, (.3 rad/sec to -40 rad/sec), resulting in a "
         "much coarser frequency resolution in the range of interest.")
_VIc2 = ("The linear system predicts a sharp roll-off in pitch response from the very low frequency end to about "
         "-.25 rad/sec, and a relatively flat response from there until the onset of resonance, at about -2.0 "
         "rad/sec. Resonance occurs quite sharply at -4.11 rad/sec. No nodes or nulls in this frequency range are "
         "predicted by the linear model.")
_VIc3 = ("The linear system and observed data do not agree well in pitch rate, the linear system predicting an "
         "increasing response from the low-frequency end until resonance, while observed data shows, as should be "
         "expected, a low-frequency roll-off to a relatively flat mid-range response.")
_VIIB_DISCREPANCY = ("The 15 dB discrepancy between the Loads and Motions program, which assumes a plenum wave, and this linear "
         "model, which does not, indicates this to be a vital factor in the accuracy of any model.")

_L1a, _L1b, _L1c, _L1d = "ch. V.E.1.a (Fig 17)", "ch. V.E.1.b (Fig 19)", "ch. V.E.1.c (Fig 21)", "ch. V.E.1.d (Fig 23)"
_VIa, _VIb, _VIc = "ch. VI.C.2.a (Figs 38, 39)", "ch. VI.C.2.b (Figs 42, 43)", "ch. VI.C.2.c (Figs 46, 47)"

# --- ch. IV.B, TABLE OF OPERATING PARAMETERS ------------------------------------------------------
TRIM_TABLE_LINEAR = {
    "pbbar_lbf_ft2": _n("24.85", "lbf ft-2", _TABLE, _TQ),
    "omega_p_rad_s": _n("5.02", "rad s-1", _TABLE, _TQ),
    "draft_in": _n("8.497", "in", _TABLE, _TQ),
    "theta_deg": _n("1.21", "degree", _TABLE, _TQ),
}
TRIM_TABLE_LOADS_AND_MOTIONS = {
    "pbbar_lbf_ft2": _n("24.84", "lbf ft-2", _TABLE, _TQ, kind="other model"),
    "omega_p_rad_s": _n("5.46", "rad s-1", _TABLE, _TQ, kind="other model"),
    "draft_in": _n("8.55", "in", _TABLE, _TQ, kind="other model"),
    "theta_deg": _n("1.199", "degree", _TABLE, _TQ, kind="other model"),
}
TRIM_ITERATION = {
    "residual_force_lbf": _n("10", "lbf", "ch. IV.A.2", _IVA2, "order"),
    "residual_moment_ft_lbf": _n("10", "ft lbf", "ch. IV.A.2", _IVA2, "order"),
    "larger_root_reverse_flow": Claim(1.0, "", "ch. IV.A.1, (IV-2)", _IVA1, "", "words", "arithmetic"),
    "lm_speed_kts": _n("20", "kt", "ch. IV.B; listing 1 PARAMETER ... V=33.", _IVB + " The time-domain listing's card "
                       "PARAMETER ZDOT0=0.0,OMEGO=0.0,THETA=0.0,V=33. gives the speed in ft/s.", kind="arithmetic"),
    "lm_xcg_ft": _n("-0.175", "ft", "ch. IV.B", _IVB + " (9.825 ft ahead of the transom of a 20 ft hull is X_cg = "
                    "9.825 - 10 = -0.175 ft.)", kind="other model"),
}

# --- eigenvalues and pitch frequencies, ch. II.D.2.e, II.E, III.F, IV.C.4 ------------------------
EIGENVALUES = {
    "four_at_origin": _w("ch. III.F (Fig 4)", _IIIF),
    "structure": _w("ch. III.F", _IIIF),
    "heave_pressure_real": _n("-30", "s-1", "ch. III.F", _IIIF, "approximately"),
    "heave_pressure_imag": _n("30", "s-1", "ch. III.F", _IIIF, "approximately"),
    "real": _n("-.5", "s-1", "ch. III.F", _IIIF, "approximately"),
    "pitch_real": _n("0", "s-1", "ch. III.F", _IIIF, "approximately"),
    "pitch_imag": _n("4", "s-1", "ch. III.F", _IIIF, "approximately"),
    "pitch_lightly_damped": _w("ch. II.E", _IIE),
}
PITCH_FREQUENCY = {
    "lm_10kts": _n("3.2", "rad s-1", "ch. II.D.2.e", _IIDE, kind="other model"),
    "lm_20kts": _n("5.4", "rad s-1", "ch. II.D.2.e", _IIDE, kind="other model"),
    "linear_without_planing": _n("3.3", "rad s-1", "ch. II.D.2.e", _IIDE),
    "without_planing_constant": _w("ch. II.D.2.e", _IIDE),
    "step_linear": _n("5.04", "rad s-1", "ch. IV.C.4 (Fig 11)", _IVC4c, "record"),
    "step_lm": _n("5.28", "rad s-1", "ch. IV.C.4 (Fig 11)", _IVC4c, "record", "arithmetic"),
    "lm_step_10kts": _n("3.7", "rad s-1", "ch. V.E.1.a", _V1a1, kind="other model"),
    "lm_period_10kts": _n("3.7", "rad s-1", "ch. V.E.1.a", _V1a1, kind="arithmetic"),
}
LINEAR_PITCH_RESONANCE = {        # ahead seas, ch. V.E.1 (encounter frequency of the linear resonance)
    10.0: _n("3.39", "rad s-1", _L1a, _V1a1, "grid_v"),
    20.0: _n("4.68", "rad s-1", _L1b, _V1b2, "grid_v"),
    30.0: _n("6.46", "rad s-1", _L1c, _V1c3, "grid_v"),
}

# --- ch. IV.C, the step-weight run ---------------------------------------------------------------
STEP_RUN = {
    "weight_lbf": Claim(6500.0, "lbf", "ch. IV.B", "run at 6500 lb weight"),
    "speed_kts": Claim(20.0, "kt", "ch. IV.B", "at 20 kts"),
    "wstep_lbf": Claim(100.0, "lbf", "ch. IV.C; listing PARAMETER WSTEP=100.", "a 100 lb step weight reduction"),
    "t_end_s": Claim(3.0, "s", "ch. IV.C; listing FINTIM=3.0", "run 3.0 secs"),
    "dt_s": Claim(0.05, "s", "listing OUTDEL=.05", ""),
    "speed_ft_s": Claim(33.0, "ft s-1", "listing 1, PARAMETER ... V=33.", "PARAMETER ZDOT0=0.0,OMEGO=0.0,THETA=0.0,V=33."),
    "lm_xcg_from_transom_ft": Claim(9.825, "ft", "ch. IV.B", "C.G. 9.825 ft. ahead of the aft transom"),
}
TIME_DOMAIN = {
    "pbbar_error": _n("1e-3", "1", "ch. IV.C.1 (Figs 5, 6)", _IVC1, "parts"),
    "pbbar_greater_reduction": _w("ch. IV.C.1 (Fig 5)", _IVC1),
    "pbbar_more_damped": _w("ch. IV.C.1 (Fig 5)", _IVC1),
    "pbbar_pitch_coupling": _w("ch. IV.C.1 (Fig 5)", _IVC1b),
    "pbbar_lm_tends_higher": _w("ch. IV.C.1 (Fig 5)", _IVC1b),
    "z2dot_overshoot": _w("ch. IV.C.2 (Figs 7, 8)", _IVC2),
    "draft_linear": _w("ch. IV.C.3 (Figs 9, 10)", _IVC3),
    "draft_tends_lower": _w("ch. IV.C.3 (Fig 9)", _IVC3),
    "draft_error": _n("1e-3", "1", "ch. IV.C.3 (Fig 10)", _IVC3, "parts"),
    "pitch_rate_ratio": _n("2", "1", "ch. IV.C.4 (Fig 11)", _IVC4a, "approximately"),
    "pitch_less_damped": _w("ch. IV.C.4 (Fig 11)", _IVC4b),
    "pitch_greater": _w("ch. IV.C.1, IV.C.5 (Fig 13)", _IVC1b),
    "pitch_initial_down": _w("ch. IV.C.5 (Fig 13)", _IVC5),
    "pitch_decays_lower": _w("ch. IV.C.5 (Fig 13)", _IVC5),
    "pitch_error": _n("1e-2", "1", "ch. IV.C.5 (Fig 14)", _IVC5, "parts"),
}

# --- ch. V.E, the linear system in ahead seas (Figs 17, 19, 21, 23, 25) -----------------------------
AHEAD = {
    "heave_peak_10kts": _n("3.39", "rad s-1", "ch. V.E.1", _V1, "grid_v"),
    "heave_peak_30kts": _n("6.45", "rad s-1", "ch. V.E.1", _V1, "grid_v"),
    "heave_peak_30kts_alt": _n("6.46", "rad s-1", _L1c, _V1c1, "grid_v"),
    "pitch_peak_10kts": _n("3.39", "rad s-1", _L1a, _V1a1, "grid_v"),
    "pitch_flattening_20kts": _w(_L1b, _V1b2),
    "pitch_resonance_20kts": _n("5.0", "rad s-1", _L1b, _V1b2, "grid_v"),
    "pitch_peak_30kts": _n("6.46", "rad s-1", _L1c, _V1c3, "grid_v"),
    "pitch_decreases_below_resonance": _w("ch. V.E.1 (Figs 17, 19, 21)", _V1c),
    "pitch_smaller_20_than_10kts": _w(_L1b, _V1b1),
    "pitch_smaller_30_than_20kts": _w(_L1c, _V1c2),
    "heave_shallow_null_10kts": _n("3.0", "rad s-1", _L1a, _V1a3, "grid_v"),
    "heave_null_10kts": _n("8.36", "rad s-1", _L1a, _V1a3, "grid_v"),
    "heave_null_20kts": _n("14", "rad s-1", _L1b, _V1b3, "grid_v"),
    "heave_null_30kts": _n("20.0", "rad s-1", _L1c, _V1c3, "grid_v"),
    "pitch_null_10kts": _n("11.54", "rad s-1", _L1a, _V1a4, "grid_v"),
    "pitch_null_20kts": _n("20.0", "rad s-1", _L1b, _V1b3, "grid_v"),
    "pitch_rolloff_20kts": _n("-12", "dB/octave", _L1b, _V1b2),
    "pitch_steeper_from_peak_20kts": _w(_L1b, _V1b2),
    "pitch_rolloff_30kts": _n("-12", "dB/octave", _L1c, _V1c3, "approximately"),
    "heave_rolloff_30kts": _n("-10", "dB/octave", _L1c, _V1c3, "approximately"),
    "heave_shallower_30kts": _w(_L1c, _V1c3),
    # against Loads and Motions frequency-response data, which the thesis only plots
    "heave_vs_lm_db": _n("-11", "dB", "ch. V.E.1", _V1b),
    "pitch_vs_lm_db": _n("-6", "dB", "ch. V.E.1", _V1b),
    "pitch_vs_lm_10kts_db": _n("3", "dB", _L1a, _V1a2),
    "heave_vs_lm_10kts_db": _n("-15", "dB", _L1a, _V1a2),
    "pitch_vs_lm_20kts_db": _n("-6", "dB", _L1b, _V1b1, "approximately"),
    "heave_vs_lm_20kts_db": _n("-12", "dB", _L1b, _V1b1),
    "pitch_vs_lm_30kts_db": _w(_L1c, _V1c2),
    "heave_vs_lm_30kts_db": _n("-12", "dB", _L1c, _V1c2),
    "sharper_than_lm": _w("ch. V.E.1", _V1c),
    # Loads and Motions and Aerojet numbers, set beside ours
    "lm_heave_peak_10kts": _n("4.0", "rad s-1", "ch. V.E.1", _V1, "lm_grid", "other model"),
    "lm_heave_peak_30kts": _n("5.0", "rad s-1", "ch. V.E.1", _V1, "approximately", "other model"),
    "lm_pitch_peak_10kts": _n("4.0", "rad s-1", _L1a, _V1a1, "lm_grid", "other model"),
    "lm_pitch_flattening_20kts": _n("4.0", "rad s-1", _L1b, _V1b2, "lm_grid", "other model"),
    "lm_pitch_null_10kts": _n("6.0", "rad s-1", _L1a, _V1a4, "lm_grid", "other model"),
    "aerojet_pitch_null_10kts": _n("12", "rad s-1", _L1a, _V1a4, "approximately", "other model"),
    # the thesis's own arithmetic
    "grid_interval": _n(".1", "rad s-1", "ch. V.E.1", _V1b, kind="arithmetic"),
    "heave_null_omega_i_10kts": _n("3.15", "rad s-1", _L1a, _V1a3, kind="arithmetic"),
    "heave_null_wavelength_10kts": _n("20", "ft", _L1a, _V1a3, kind="arithmetic"),
    "heave_null_omega_i_20kts": _n("3.15", "rad s-1", _L1b, _V1b3, kind="arithmetic"),
    "heave_null_wavelength_20kts": _n("20", "ft", _L1b, _V1b3, kind="arithmetic"),
    "heave_null_encounter_30kts": _n("20.0", "rad s-1", _L1c, _V1c3 + " (the 20 ft wave carried by (V-8) to 30 kts)",
                                     kind="arithmetic"),
    "null_wavelength_n2": _n("10", "ft", _L1a, _V1a3, kind="arithmetic"),
    "null_wavelength_n3": _n("6.6", "ft", _L1a, _V1a3, kind="arithmetic"),
    "lm_null_three_halves": _n("3/2", "1", _L1a, _V1a4, kind="arithmetic"),
    "heave_vs_lm_consistent": _n("12", "dB", "ch. V.E.1, V.E.1.a-c, VII.B", _V1b + " / " + _V1a2 + " / " + _V1b1
                                 + " / " + _VIIB_DISCREPANCY, kind="arithmetic"),
}
NULLS = {   # ch. V.E.1 and V.E.1.d: the nulls and nodes against incident frequency and L/lambda
    "heave_null_n1": _n("3.14", "rad s-1", "ch. V.E.1", _V1d, "grid_v"),
    "heave_null_n2": _n("4.4", "rad s-1", "ch. V.E.1", _V1d, "grid_v"),
    "heave_null_n3": _n("5.38", "rad s-1", "ch. V.E.1", _V1d, "grid_v"),
    "heave_null_n2_alt": _n("4.46", "rad s-1", _L1a, _V1a3, "grid_v"),
    "heave_null_n3_alt": _n("5.58", "rad s-1", _L1a, _V1a3, "grid_v"),
    "v15_n1": _n("3.14", "rad s-1", "ch. V.E.1, (V-15)", _V1d, kind="arithmetic"),
    "v15_n2": _n("4.4", "rad s-1", "ch. V.E.1, (V-15)", _V1d, kind="arithmetic"),
    "v15_n3": _n("5.38", "rad s-1", "ch. V.E.1, (V-15)", _V1d, kind="arithmetic"),
    "l_over_lambda_null_1": _n("1.0", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_null_2": _n("2.0", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_null_3": _n("3.0", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_null_quarter": _n("1/4", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_node_1_5": _n("3/2", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_node_2_5": _n("5/2", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_node_3_5": _n("7/2", "1", _L1d, _V1d2, "grid_v"),
    "l_over_lambda_pitch_node": _n(".3", "1", _L1d, _V1d3, "grid_v"),
    "pitch_node_omega_i": _n("1.75", "rad s-1", _L1d, _V1d3, "grid_v"),
    "pitch_node_in_pitch": _w("ch. V.E.1.d (Fig 25)", _V1d3),
    "pitch_node_nearly_constant": _w(_L1d, _V1d4),
    "pitch_heave_alternate": _w("ch. V.E.1.d (Figs 23, 25)", _V1d5),
    "pitch_node_l_over_lambda": _n(".3", "1", _L1d, _V1d3, kind="arithmetic"),
    "pitch_node_encounter_low": _n("3.4", "rad s-1", _L1d, _V1d3, kind="arithmetic"),
    "pitch_node_encounter_high": _n("6.0", "rad s-1", _L1d, _V1d3, kind="arithmetic"),
    "bulk_shorter_than_hull": _w(_L1d, _V1d1, "arithmetic"),
}

# --- ch. V.E.1, the non-linear mode the thesis saw in Loads and Motions ----------------------------------
NONLINEAR_MODE = {
    "lock_frequency": _n("4", "rad s-1", "ch. V.E.1", _V1e, "lm_grid", "other model"),   # "The Loads and Motions studies also demonstrate ..."
    "amplitude_threshold": Claim(0.1, "ft", "ch. V.E.1", "For small wave amplitudes, less than .1 ft, the Loads and "
                                 "Motions resonant pitch frequency varies with craft speed in nearly an identical manner "
                                 "with the linear system"),
    "relaxation_time": _n(".66", "s", "ch. V.E.1", _V1f, kind="arithmetic"),
}

# --- ch. VI.C, the linear-system spectra at 15 kts (Figs 38, 39, 42, 43, 46, 47) ----------------------
_VI = "ch. VI.C.2"
SPECTRA_15KTS = {
    "ahead_pitch_minimum": _n("2.0", "rad s-1", _VIa, _VIa1, "grid_vi"),
    "ahead_pitch_falls_to_minimum": _w(_VIa, _VIa1),
    "ahead_pitch_flat_top": _w(_VIa, _VIa2),
    "ahead_pitch_rate_peak": _n("4.26", "rad s-1", _VIa, _VIa2, "grid_vi"),
    "ahead_pitch_rate_sharper": _w(_VIa, _VIa2),
    "ahead_pitch_rate_rise": _n("2.0", "rad s-1", _VIa, _VIa3, "approximately"),
    "ahead_pitch_rate_no_peak_5_25": _w(_VIa, _VIa3),
    "ahead_no_nodes_or_nulls": _w(_VIa, _VIa4),
    "ahead_pitch_node_encounter": _n("9.75", "rad s-1", _VIa, _VIa4, kind="arithmetic"),
    "cross_pitch_null": _n("3.5", "rad s-1", _VIb, _VIb1, "grid_vi"),
    "cross_pitch_decreases": _w(_VIb, _VIb1),
    "cross_pitch_resonance": _n("4.26", "rad s-1", _VIb, _VIb1, "grid_vi"),
    "cross_sharper_than_ahead": _w(_VIb, _VIb1),
    "cross_pitch_null_high_1": _n("5.25", "rad s-1", _VIb, _VIb1, "grid_vi"),
    "cross_pitch_node_high": _n("6.0", "rad s-1", _VIb, _VIb1, "grid_vi"),
    "cross_pitch_null_high_2": _n("7.0", "rad s-1", _VIb, _VIb1, "grid_vi"),
    "cross_pitch_rate_null": _n("3.5", "rad s-1", "ch. VI.C.2.b (Fig 43)", _VIb2, "grid_vi"),
    "following_pitch_resonance": _n("-4.11", "rad s-1", _VIc, _VIc2, "grid_vi"),
    "following_sharp_rolloff": _w(_VIc, _VIc2),
    "following_flat": _w(_VIc, _VIc2),
    "following_no_nodes_or_nulls": _w(_VIc, _VIc2),
    "following_pitch_rate_increasing": _w("ch. VI.C.2.c (Fig 47)", _VIc3),
    "following_max_encounter": _n(".3", "rad s-1", _VIc, _VIc1, kind="arithmetic"),
    "following_min_encounter": _n("-40", "rad s-1", _VIc, _VIc1, kind="arithmetic"),
    "observed_wave_omega_i": _n("2.2", "rad s-1", _VI, _VI2, "approximately", "arithmetic"),
    "observed_wave_ahead": _n("6.2", "rad s-1", _VI, _VI2, kind="arithmetic"),
    "observed_wave_cross": _n("2.2", "rad s-1", _VI, _VI2, kind="arithmetic"),
    "observed_wave_following": _n("-1.8", "rad s-1", _VI, _VI2, kind="arithmetic"),
    "observed_wavelength_ft": _n("6", "ft", _VI, _VI2, "approximately", "arithmetic"),
}


# --- ch. VII.B, the ride-control recommendation ---------------------------------------------------------
_VIIB = "ch. VII.B"
_VIIB1 = ("a rudimentary pitch control system, based upon this model and utilizing optimal Ricatti solutions, promises "
          "to reduce sea-state pitch accelerations to less than ten percent of the open loop response")
_VIIB2 = ("The practical problems involved in the implementation of a test-bed ride control system for the XR-3 testcraft "
          "do not appear to be severe, aside from the physical installation of a suitable set of stern-plane control "
          "surfaces")
RIDE_CONTROL = {
    # ch. VII.B reports ref [9]'s controller ("An example ... may be seen in ref [9], in which ..."): not this model's result
    "pitch_acceleration_ratio": Claim(0.10, "1", _VIIB + " (citing ref [9])", _VIIB1, "ten percent", "words", "other model"),
    "not_severe": _w(_VIIB + " (of ref [9]'s system)", _VIIB2, "other model"),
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
