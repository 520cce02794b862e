"""Calibration: the readings of the unclear or conflicting source (book page *Reading the source*), the thesis
numbers each was chosen on, and the documented alternatives that :mod:`xr3model.study.sensitivity` re-runs.

**Which claims a reading calibrates** (issue 25, item 2; evaluated by :func:`xr3model.thesis.calibration.calibrated`
when the checks are gathered, and carried by each check as ``Check.calibrated_by``).  A reading chosen by matching
thesis numbers calibrates

(a) the claims it was chosen on (``Reading.calibrated_on``), and every claim stating the same quantity
    elsewhere or computed from it (listed there too: the step run's pitch-rate frequency, the pitch pair's
    |λ| at the listing's speed, the flat tops that span the resonance's grid points, the pitch-node claims
    built from the calibrated L/λ nodes);
(b) where the quantity is the frequency of a mode (``Reading.mode``: I_yy sets the linear pitch frequency),
    every claim that *locates* a maximum (a resonance or a node, :func:`xr3model.thesis.features.locus`)
    within a quarter octave (:data:`~xr3model.thesis.tolerance.SEARCH`, the window every reduction searches)
    of that mode's frequency at its speed, our |λ| at the chosen reading: the resonances at 10, 20, 30 kts
    (3.45, 4.87, 6.58 rad/s), the 15-kt resonance at 4.10 rad/s in ahead and cross seas, the heave node of the
    pitch resonance at L/λ ≈ 0.3;
(c) every other statement of a feature (:mod:`xr3model.thesis.features`) that holds a calibrated claim: one
    feature is one value, and it is calibrated whichever sentence names it.

A reading chosen from the source's text or cards alone (the listing's speed card, the decibels printed in
(V-3)) calibrates nothing; whether a claim *survives* the other reading is the sensitivity's question
(:mod:`xr3model.study.sensitivity`), not calibration."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Reading:
    """A reading of an unclear or conflicting source (book page *Reading the source*).

    ``calibrated_on``: the claims whose thesis numbers were used to choose it (they are *calibrated*, not
    independent confirmation); ``alternatives``: the other documented readings, as study parameters
    (``{label: {parameter: value}}``), which :func:`sensitivity` re-runs."""

    name: str
    chosen: str
    evidence: str
    calibrated_on: tuple[str, ...] = ()
    alternatives: dict = field(default_factory=dict)
    parameter: str | None = None            # the CraftParams field that holds it (None: a formula in the code)
    mode: str = ""                          # the mode whose frequency it sets (rule (b) of the module)


_PITCH_FREQUENCY_CLAIMS = ("trim.omega_p_rad_s", "ahead.heave_peak_10kts", "ahead.heave_peak_30kts",
                           "ahead.heave_peak_30kts_alt", "ahead.pitch_peak_10kts", "ahead.pitch_flattening_20kts",
                           "ahead.pitch_resonance_20kts", "ahead.pitch_peak_30kts", "step.pitch_rate_frequency",
                           "modes.pitch_imag", "spectra.ahead_pitch_flat_top", "spectra.following_pitch_resonance",
                           "nulls.pitch_node_in_pitch", "nulls.pitch_node_nearly_constant",
                           *(f"nulls.l_over_lambda_pitch_node_{v}kts" for v in (10, 20, 30)),
                           *(f"nulls.pitch_node_omega_i_{v}kts" for v in (10, 20, 30)))
READINGS = (
    Reading("leakage area A_l", "0.390 ft² (the table)", "(IV-2) gives P̄b 24.851 with .390, 25.73 with the "
            "listings' .350, 23.84 with the parameter list's .438 (table 24.85)", ("trim.pbbar_lbf_ft2",),
            {"A_l = .350 (listings 1-2)": {"al_ft2": 0.350}, "A_l = .438 (parameter list)": {"al_ft2": 0.438}}, parameter="al_ft2"),
    Reading("pitch inertia I_yy", "9620 slug ft² (parameter list)", "the linear pitch frequency at 10, 20 and 30 kts: "
            "3.45/4.87/6.58 rad/s with 9620, 4.51/6.36/8.59 with the listings' 5620; the thesis quotes "
            "3.39/5.02 (4.68, 5.0 in Fig 19)/6.46. Every claim measuring the linear pitch frequency at those "
            "speeds is calibrated by it", _PITCH_FREQUENCY_CLAIMS,
            {"I_yy = 5620 (listings 1-2)": {"iyy_slug_ft2": 5620.0}, "I_yy = 5020 (listing 3)": {"iyy_slug_ft2": 5020.0}},
            parameter="iyy_slug_ft2", mode="pitch"),
    Reading("C.G. position X_cg", "-0.125 ft (listings 1-2)", "at the true root (33.6 ft/s) draft 8.485 in, θ 1.186° with "
            "-.125; 8.364 in, 1.253° with the text's -.175 (table 8.497, 1.21)", ("trim.draft_in", "trim.theta_deg"),
            {"X_cg = -0.175 (ch. IV.B)": {"xcg_ft": -0.175}}, parameter="xcg_ft"),
    Reading("seal contact length", "2.0 × seal draft (listings XSEAL1=2.0*(...))", "at the true root (33.6 ft/s) draft "
            "8.485 in with 2.0, 8.895 in with the text's 1.65 (table 8.497)", ("trim.draft_in",), {"X_seal = 1.65 L_d (text, II-20)": {"seal_contact_factor": 1.65}}, parameter="seal_contact_factor"),
    Reading("planing force (II-30)", "the listings' -(C_la/2) ρ V² (W_s1+W_s2) L θ", "the text's (II-30, 31) is half "
            "of it; with it (true root, 33.6 ft/s) draft 9.60 in, θ 1.88° (table 8.497 in, 1.21°)", ("trim.draft_in", "trim.theta_deg"),
            {"planing force as (II-30, 31), i.e. C_la/2": {"cla": 0.75}}),
    Reading("planing moment arm (II-40)", "5.0 ft = L/4 (listings PPLAN=5.0*HPLAN)", "at the true root (33.6 ft/s) θ 1.186° "
            "with 5.0, 1.202° with the text's L/4 + X_cg = 4.875 (table 1.21); draft 8.485 against 8.454 in", ("trim.theta_deg", "trim.draft_in"),
            {"arm L/4 + X_cg = 4.875 (text, II-40)": {"planing_arm_ft": 4.875}}, parameter="planing_arm_ft"),
    Reading("cross-sea wave number", "k along the hull, as the listing (hull_wavenumber='thesis')", "the thesis's "
            "cross-sea pitch null at 3.5 rad/s exists only with k along the hull",
            ("spectra.cross_pitch_null", "spectra.cross_pitch_rate_null")),
    Reading("sidewall width W_s", "0.9375 ft", "parameter list and listings 1, 3 against one OCR digit in listing 2 (.9275)",
            (), {"W_s = .9275 (listing 2)": {"ws_ft": 0.9275}}, parameter="ws_ft"),
    Reading("trim iteration", "gain 1.85, 250 passes (listings)", "the listings' cards; the text says 1.9 and 200",
            ()),
    Reading("speed of the time-domain listing", "V = 33 ft/s (listing 1 card PARAMETER ... V=33., no V=1.68*V line)",
            "the card; the text's '20 kts' is 19.64 kts to its printed digits. The listing's iteration at 33 ft/s "
            "gives the table's draft and θ to four digits (8.4973 in, 1.2119°); at 20 × 1.68 = 33.6 ft/s it gives "
            "8.4463 in, 1.1803°", (), {"V = 20 × 1.68 = 33.6 ft/s for the listing's runs": {"trim_table": {"listing_speed_kts": 20.0},
                                                                   "time_validation": {"listing_speed_kts": 20.0}},
         "the true root instead of the listing's iteration": {"claims": {"listing_source": "ours_root"},
                                                               "time_validation": {"listing_trim_method": "root"}}}),
    Reading("start of the step run", "the residuals the listing's loop last computed (Z2DOT0=RES1/M, ALF0=RES2/IY "
            "after the DO 10 loop)", "the listing sets the linear run's start accelerations from RES1, RES2 as the loop "
            "left them: computed in its last pass at the point perturbed by 1 % in draft and θ, before that pass's "
            "step (-10.29 lbf, -7.65 ft lbf at 33 ft/s), not at the final trim point the run starts from (+8.74 lbf, "
            "+6.51 ft lbf); read from the listing's statements, not chosen on any claim", (),
            {"the residuals at the final trim point": {"time_validation": {"listing_start": "trim point"}}}),
    Reading("decibels (V-3)", "10 log10 |H|", "printed in (V-3); the roll-offs of 12 dB per octave follow (in 20 log10 "
            "they would be 26)", (), {"20 log10 |H|": {"claims": {"db_factor": 20.0}}}),
    Reading("earlier model's sidewall (ch. II.C)", "the deadrise sections of ch. II.C", "the text names Gerba and Thaler's "
            "constant sidewall area as the earlier model (A_s = W_s L = 18.75 ft²)", (),
            {"constant sidewall W_s (Gerba and Thaler)": {"ws0_ft": 0.9375}}),
)


@dataclass(frozen=True)
class ChecksReading:
    """The readings that live in the checks, not in a study: the decibel convention of (V-3) and which trim of
    the listing's run holds the table (its own iteration, or the true root).  An alternative of
    :data:`READINGS` under ``"claims"`` names one of these fields; ``table(ds, study, reading=...)`` takes it."""

    db_factor: float = 10.0                          # (V-3): 10 log10 |H|
    listing_source: str = "ours_thesis_iteration"    # the listing's iteration (1.85, 250 passes), or "ours_root"


#: The readings as chosen.
CHOSEN = ChecksReading()


def alternatives() -> list[tuple[str, str, dict]]:
    """(reading, alternative label, parameters) of every documented alternative of :data:`READINGS`."""
    return [(r.name, label, params) for r in READINGS for label, params in r.alternatives.items()]
