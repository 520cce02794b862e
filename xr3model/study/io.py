"""Dataset conventions: one table of long names and units, provenance attributes, atomic netCDF.

Every variable and coordinate a study writes takes its ``long_name`` and ``units`` (UDUNITS spelling)
from :data:`ATTRS`; :func:`annotate` refuses a dataset with a name that is not in the table, so no
number reaches a file without its unit.  Nothing that changes from run to run (a time stamp) is
written, so the same inputs give the same bytes.
"""

from __future__ import annotations

import hashlib
import errno
import os
import subprocess
from pathlib import Path
from importlib.metadata import version

import numpy as np
import xarray as xr

from xr3model.params import CraftParams, describe, field_names
from xr3model.paths import LOCK, SOURCE_ROOT

ATTRS: dict[str, tuple[str, str]] = {
    # coordinates
    "time_s": ("time after the step", "s"),
    "model": ("model", ""),
    "source": ("source of the value", ""),
    "mode": ("mode of the linear model", ""),
    "eig": ("eigenvalue index, by |lambda| descending", ""),
    "listing_source": ("how the trim at the time-domain listing's speed was found", ""),
    "listing_speed_ft_s": ("speed of the time-domain listing's run (its card V=33.)", "ft s-1"),
    "fig4_eig": ("eigenvalue index of the 9-state matrix of Fig 4, sorted", ""),
    "fig4_eigenvalue_real": ("real part of an eigenvalue of the 9-state matrix of Fig 4", "s-1"),
    "fig4_eigenvalue_imag": ("imaginary part of an eigenvalue of the 9-state matrix of Fig 4", "s-1"),
    "speed_kts": ("craft speed", "kt"),
    "weight_lbf": ("craft weight", "lbf"),
    "branch": ("eigenvalue branch, followed by continuity along the sweep", ""),
    "xcp_ft": ("centre of pressure ahead of the geometric centre", "ft"),
    "fin_area_ft2": ("control-fin area", "ft2"),
    "cla": ("planing lift-curve slope C_la", "1"),
    "branch_real": ("real part of the eigenvalue on the branch", "s-1"),
    "branch_imag": ("imaginary part of the eigenvalue on the branch", "s-1"),
    "branch_mode": ("mode the branch belongs to, named at the first point of the sweep", ""),
    "growth_rate_s": ("largest real part of the mode's eigenvalues (> 0 unstable)", "s-1"),
    # describing function and the non-linear model in waves
    "amplitude_ft": ("regular-wave amplitude", "ft"),
    "omega_factor": ("encounter frequency over the linear pitch frequency", "1"),
    "curve_factor": ("encounter frequency over the linear pitch frequency (prediction grid)", "1"),
    "forced_deg": ("simulated pitch amplitude at the encounter frequency", "degree"),
    "half_deg": ("simulated pitch amplitude at half the encounter frequency", "degree"),
    "second_deg": ("simulated pitch amplitude at twice the encounter frequency", "degree"),
    "free_deg": ("simulated pitch left after the harmonics of the forcing (sqrt 2 rms): self-excited part", "degree"),
    "free_rad_s": ("dominant frequency of the self-excited part", "rad s-1"),
    "heave_ft": ("simulated heave amplitude at the encounter frequency", "ft"),
    "gap_max_ft2": ("largest gap area in the analysis window", "ft2"),
    "gap_fraction": ("fraction of the analysis window with a gap", "1"),
    "sim_converged": ("1 where the run settled: its pitch lines changed by less than rel_change between two windows", "1"),
    "sim_periods": ("encounter periods the run took before its last analysis window", "1"),
    "sim_start_cycle": ("1 where the run started on the predicted calm-water cycle, 0 at trim (study setting start)", "1"),
    "lc_sim_converged": ("1 where the simulated calm-water cycle settled (amplitude change below rel_change)", "1"),
    "lc_sim_duration_s": ("length of the simulated calm-water run", "s"),
    "sim_ok": ("1 where the run kept the plenum clear of the water", "1"),
    "linear_deg": ("pitch amplitude of the linear (thesis) model with seal forcing", "degree"),
    "df_deg": ("pitch amplitude by harmonic balance (describing functions)", "degree"),
    "df_high_deg": ("harmonic-balance pitch amplitude from a start 20 times the first solution", "degree"),
    "curve_df_high_deg": ("harmonic-balance pitch amplitude from a start 20 times the first solution", "degree"),
    "df_stable": ("1 where the quasi-linear model at the harmonic-balance solution is stable", "1"),
    # the locking atlas (locking_atlas; xr3model.nonlinear.locking)
    "la_factor": ("encounter frequency over the calm-water cycle's frequency", "1"),
    "la_section": ("section point of the last analysis window (one an encounter period)", "1"),
    "la_regime": ("regime of the run: 0 locked, 1 quasi-periodic, 2 irregular, 3 plenum contact, 4 quenched; -1 not in this block", "1"),
    "la_p": ("cycles of a locked p:q run in q encounter periods (0 not locked)", "1"),
    "la_q": ("encounter periods of a locked p:q run (0 not locked)", "1"),
    "la_rho": ("rotation number: the cycle's frequency over the encounter frequency (NaN quenched)", "1"),
    "la_rho_prev": ("rotation number of the window before the last", "1"),
    "la_forced_deg": ("pitch line at the encounter frequency, fitted with the self-excited line", "degree"),
    "la_free_deg": ("self-excited pitch line at rho times the encounter frequency (NaN locked 1:1)", "degree"),
    "la_aperiodic_deg": ("pitch left after its encounter-periodic part (sqrt 2 rms)", "degree"),
    "la_gap_fraction": ("fraction of the last window with a gap under a seal", "1"),
    "la_periodic_mismatch": ("largest mismatch of section points q periods apart, smallest q, over the pitch half-range", "1"),
    "la_curve_scatter": ("scatter of the section about a smooth closed curve over its radius (NaN locked)", "1"),
    "la_converged": ("1 where the rotation number and regime settled between two windows", "1"),
    "la_periods": ("encounter periods the run took, ramp included", "1"),
    "la_section_theta_deg": ("pitch at the section points of the last window", "degree"),
    "la_section_rate_deg_s": ("pitch rate at the section points of the last window", "degree s-1"),
    "la_hb_stable": ("1 where harmonic balance predicts a motion at the encounter frequency (stable forced solution)", "1"),
    "la_hb_forced_deg": ("pitch amplitude of the forced harmonic-balance solution", "degree"),
    "la_cycle_rad_s": ("frequency of the calm-water cycle (harmonic balance)", "rad s-1"),
    "la_cycle_deg": ("pitch amplitude of the calm-water cycle (harmonic balance)", "degree"),
    "df_converged": ("1 where the harmonic balance converged", "1"),
    "df_gap_input_ft": ("amplitude of the seal's relative immersion at the harmonic-balance solution", "ft"),
    "curve_linear_deg": ("pitch amplitude of the linear (thesis) model with seal forcing", "degree"),
    "curve_df_deg": ("pitch amplitude by harmonic balance (describing functions)", "degree"),
    "curve_df_stable": ("1 where the quasi-linear model at the harmonic-balance solution is stable", "1"),
    "lc_pred_deg": ("predicted self-excited pitch amplitude, calm water", "degree"),
    "lc_pred_rad_s": ("predicted self-excited pitch frequency, calm water", "rad s-1"),
    "lc_pred_gap_input_ft": ("seal relative-immersion amplitude of the predicted cycle", "ft"),
    "lc_pred_bias_ft": ("mean seal immersion of the predicted cycle (self-consistent bias)", "ft"),
    "lc_sim_deg": ("simulated self-excited pitch amplitude, calm water", "degree"),
    "lc_sim_rad_s": ("simulated self-excited pitch frequency, calm water", "rad s-1"),
    "lc_sim_min_bow_ft": ("lowest bow-seal immersion over the simulated cycle", "ft"),
    "a_over_r0": ("input amplitude over bias of the gap element", "1"),
    "bias_ratio": ("bias over input amplitude of the gap element", "1"),
    "n1_closed": ("first-harmonic gain of the gap, closed form", "1"),
    "n1_numeric": ("first-harmonic gain of the gap, quadrature", "1"),
    "mean_gap_closed": ("mean gap per unit input amplitude, closed form", "1"),
    "mean_gap_numeric": ("mean gap per unit input amplitude, quadrature", "1"),
    "nyquist_omega": ("frequency of the loop broken at the gap", "rad s-1"),
    "gap_loop": ("G(j omega), the loop broken at the gap: seal immersion per ft of gap (complex)", "1"),
    # the claims table
    "claim_key": ("claim", ""),
    "thesis_value": ("the thesis's number", ""),
    "our_value": ("ours, from the study's dataset", ""),
    "difference_value": ("ours minus the thesis's", ""),
    "status": ("reproduced, differs, beside (another model's number), not reproducible or not found", ""),
    "quote": ("the thesis's words", ""),
    "unit_text": ("unit of the claim", ""),
    "tolerance_text": ("tolerance", ""),
    "why": ("what was checked and what was seen", ""),
    "kind": ("independent, calibrated (a reading was chosen on it), consistency (the thesis's own arithmetic) or "
             "other model (a Loads and Motions or Aerojet number)", ""),
    "sensitivity": ("for a claim that differs: the alternative readings that would make it hold and what they break", ""),
    "study_name": ("study whose dataset holds our value", ""),
    "figure": ("figure or table of the thesis", ""),
    "title": ("title in the thesis's list of figures", ""),
    "variables": ("dataset variables that hold it", ""),
    "selection": ("which slice of the dataset is the thesis's figure", ""),
    "built": ("1 where the chapter's dataset has been built", "1"),
    "command": ("the command that made the dataset", ""),
    "book_label": ("label of the book figure that draws it (the chapter itself where empty)", ""),
    "null": ("order n of the null", "1"),
    "heave_null_omega_i": ("incident frequency of the n-th heave null of the hull integral (V-15)", "rad s-1"),
    "pitch_null_omega_i": ("incident frequency of the n-th pitch null of the hull integral (V-16)", "rad s-1"),
    "heave_null_l_over_lambda": ("L/lambda of the n-th heave null (V-15)", "1"),
    "pitch_null_l_over_lambda": ("L/lambda of the n-th pitch null (V-16)", "1"),
    "heave_null_omega_e": ("encounter frequency of the n-th heave null (V-15 carried by V-8)", "rad s-1"),
    "pitch_null_omega_e": ("encounter frequency of the n-th pitch null (V-16 carried by V-8)", "rad s-1"),
    "hull_heave_integral": ("hull integral HBUOYW per unit wave amplitude (V-12)", "lbf ft-1"),
    "hull_pitch_integral": ("hull integral PBUOYW per unit wave amplitude (V-14)", "lbf"),
    "a_relative_difference": ("(numerical - analytic) / |analytic| of the minimal state matrix", "1"),
    "a_eigenvalue": ("eigenvalues of the minimal state matrix, sorted", "s-1"),
    "matrix": ("how the minimal state matrix was obtained", ""),
    "pole": ("pole index", ""),
    "zero": ("transmission-zero index", ""),
    "pz_pole": ("poles of pitch per pitch moment at the operating point", "s-1"),
    "pz_zero": ("transmission zeros of pitch per pitch moment at the operating point", "s-1"),
    "lc_n1": ("first-harmonic gain N_1 of the gap at the predicted cycle", "1"),
    "lc_mismatch": ("harmonic-balance residual |1 - N_1 G(j omega*)| at the gap", "1"),
    "n1_centred_control": ("N_1 of the centred gap by python-control describing_function", "1"),
    "n1_centred_closed": ("N_1 of the centred gap, closed form", "1"),
    "lc_gap_loop": ("G(j omega*), the loop broken at the gap, at the predicted cycle (complex)", "1"),
    "row": ("row of the minimal state matrix", ""),
    "col": ("column of the minimal state matrix", ""),
    # trim
    "pbbar_lbf_ft2": ("plenum gauge pressure P_bbar", "lbf ft-2"),
    "draft_in": ("draft at the C.G., L_d", "in"),
    "theta_deg": ("pitch angle, bow up", "degree"),
    "mb_slug": ("plenum air mass M_b", "slug"),
    "omega_p_rad_s": ("natural frequency of the pitch mode", "rad s-1"),
    "residual_force_lbf": ("trim residual heave force (RES1)", "lbf"),
    "residual_moment_ft_lbf": ("trim residual pitch moment (RES2)", "ft lbf"),
    "trim_ok": ("1 where an equilibrium with the hull in the water exists", "1"),
    "omega_n_rad_s": ("mode natural frequency |lambda|", "rad s-1"),
    "zeta": ("mode damping ratio -Re(lambda)/|lambda|", "1"),
    "mode_eigenvalue_real": ("real part of the mode's eigenvalue (upper member of a pair)", "s-1"),
    "mode_eigenvalue_imag": ("imaginary part of the mode's eigenvalue (upper member of a pair)", "s-1"),
    "eigenvalue_real": ("real part of the eigenvalue", "s-1"),
    "eigenvalue_imag": ("imaginary part of the eigenvalue", "s-1"),
    "a_analytic": ("minimal state matrix from the ch. III influence coefficients", ""),
    "a_numerical": ("minimal state matrix by central differences of the non-linear model", ""),
    # time domain (ch. IV.C)
    "z2dot_ft_s2": ("C.G. vertical acceleration, down", "ft s-2"),
    "omega_deg_s": ("pitch rate, bow up", "degree s-1"),
    "lm_draft_in": ("Loads and Motions draft (listing LDI, repaired)", "in"),
    "lm_theta_deg": ("Loads and Motions pitch angle (listing TH1, repaired)", "degree"),
    "lm_omega_deg_s": ("Loads and Motions pitch rate, central differences of TH1", "degree s-1"),
    "err_lm_draft_pct": ("draft error against Loads and Motions, 2(a-b)/(a+b)", "percent"),
    "err_lm_theta_pct": ("pitch error against Loads and Motions, 2(a-b)/(a+b)", "percent"),
    "err_lm_omega_pct": ("pitch-rate error against Loads and Motions, 2(a-b)/(a+b)", "percent"),
    "err_nl_pbbar_pct": ("P_bbar error, linear against non-linear, 2(a-b)/(a+b)", "percent"),
    "err_nl_z2dot_pct": ("C.G. acceleration error, linear against non-linear, 2(a-b)/(a+b)", "percent"),
    "err_nl_draft_pct": ("draft error, linear against non-linear, 2(a-b)/(a+b)", "percent"),
    "err_nl_omega_pct": ("pitch-rate error, linear against non-linear, 2(a-b)/(a+b)", "percent"),
    # frequency response (ch. V, VI)
    "heading_deg": ("heading, 0 following, 90 cross, 180 ahead seas", "degree"),
    "omega_e": ("wave encounter frequency", "rad s-1"),
    "omega_i": ("incident wave frequency", "rad s-1"),
    "wavelength_ft": ("incident wavelength", "ft"),
    "l_over_lambda": ("craft length over wavelength, L/lambda", "1"),
    "hull_wavenumber": ("along-hull wave number: thesis k, or projected -k cos(heading)", ""),
    "encounter_branch": ("0 omega_e rising with omega_i, 1 falling, 2 craft overruns the waves", "1"),
    "heave": ("heave amplitude per unit wave amplitude (complex)", "1"),
    "heave_rate": ("heave rate per unit wave amplitude (complex)", "s-1"),
    "heave_acceleration": ("heave acceleration per unit wave amplitude (complex)", "s-2"),
    "pitch": ("pitch amplitude per unit wave slope (complex)", "1"),
    "pitch_rate": ("pitch rate per unit wave slope (complex)", "s-1"),
    "pitch_acceleration": ("pitch acceleration per unit wave slope (complex)", "s-2"),
    "pbbar": ("plenum gauge pressure per unit wave amplitude (complex)", "lbf ft-3"),
    "err_nl_theta_pct": ("pitch error, linear against non-linear, 2(a-b)/(a+b)", "percent"),
    # the wave inside the cushion and irregular seas (cushion_waves, irregular_seas, irregular_nonlinear, sea_trial)
    "forcing": ("wave forcing model: thesis, seals, cushion (and the wave inside the cushion), relative (every load "
                "on the relative immersion)", ""),
    "lw_omega_i": ("incident frequency of the long-wave limit", "rad s-1"),
    "lw_omega_e": ("encounter frequency of the long-wave limit", "rad s-1"),
    "lw_heave_abs": ("|heave| per unit wave amplitude, long-wave limit", "1"),
    "lw_pitch_abs": ("|pitch| per unit wave slope, long-wave limit", "1"),
    "heave_gain_db": ("median heave gain over the thesis's forcing in the band, 10 log10 ratio", "dB"),
    "pitch_gain_db": ("median pitch gain over the thesis's forcing in the band, 10 log10 ratio", "dB"),
    "thesis_heave_gap_db": ("the thesis's heave deficit against Loads and Motions (ch. V.E.1)", "dB"),
    "thesis_pitch_gap_db": ("the thesis's pitch deficit against Loads and Motions (ch. V.E.1)", "dB"),
    "location": ("point of the hull: bow, C.G., stern", ""),
    "omega_e_plot": ("encounter frequency |omega_e| of the folded spectra", "rad s-1"),
    "ref_omega_e": ("encounter frequency of the reference sea's incident frequencies", "rad s-1"),
    "wave_spectrum": ("wave spectrum S(omega_i) of the reference sea", "ft2 s"),
    "rs_heave": ("heave response spectrum per unit incident frequency", "ft2 s"),
    "rs_pitch": ("pitch response spectrum per unit incident frequency", "s"),
    "rs_bow_immersion": ("bow-seal relative immersion spectrum per unit incident frequency", "ft2 s"),
    "rs_accel_cg": ("C.G. vertical acceleration spectrum per unit incident frequency", "ft2 s-3"),
    "es_heave": ("heave spectrum over |omega_e|, branches folded, Jacobian applied", "ft2 s"),
    "es_pitch": ("pitch spectrum over |omega_e|, branches folded, Jacobian applied", "s"),
    "es_bow_immersion": ("bow-seal relative immersion spectrum over |omega_e|", "ft2 s"),
    "es_accel_cg": ("C.G. vertical acceleration spectrum over |omega_e|", "ft2 s-3"),
    "heave_rms_ft": ("RMS heave", "ft"),
    "heave_sig_ft": ("significant heave, 4 sigma (double amplitude)", "ft"),
    "pitch_rms_deg": ("RMS pitch", "degree"),
    "pitch_sig_deg": ("significant pitch, 4 sigma (double amplitude)", "degree"),
    "pbbar_rms_lbf_ft2": ("RMS fluctuation of the plenum gauge pressure", "lbf ft-2"),
    "accel_rms_g": ("RMS vertical acceleration", "1"),
    "wk_rms_m_s2": ("ISO 2631-1 W_k-weighted RMS vertical acceleration", "m s-2"),
    "wf_rms_m_s2": ("ISO 2631-1 W_f-weighted RMS vertical acceleration (motion sickness)", "m s-2"),
    "msdv_m_s15": ("motion-sickness dose value over the exposure (ISO 2631-1 Annex D)", "m s-1.5"),
    "msi_pct": ("motion-sickness incidence over the exposure, K_m MSDV (ISO 2631-1 Annex D)", "percent"),
    "bow_immersion_rms_ft": ("RMS of the bow seal's relative immersion about trim", "ft"),
    "bow_immersion_rate_rms_ft_s": ("RMS rate of the bow seal's relative immersion", "ft s-1"),
    "gap_time_fraction": ("fraction of time the bow seal is gapped, Gaussian prediction", "1"),
    "gap_rate_per_s": ("rate of bow-seal gapping events (Rice)", "s-1"),
    "gap_cycle_probability": ("probability that a cycle of the bow seal's relative immersion gaps", "1"),
    "trim_bow_immersion_ft": ("the trim's bow-seal immersion, the bias the seal loses to gap", "ft"),
    "sea_hs_ft": ("significant wave height of the operability seas", "ft"),
    "sea_tp_s": ("peak period of the operability seas, at the chosen steepness", "s"),
    "criterion": ("seakeeping criterion", ""),
    "criterion_ratio": ("response over the criterion's limit (above 1: fails)", "1"),
    "criterion_limit": ("limit of the criterion, in its unit", ""),
    "criterion_unit": ("unit of the criterion's limit", ""),
    "criterion_source": ("source of the criterion", ""),
    "limiting_hs_ft": ("significant wave height at which the first criterion fails", "ft"),
    "limiting_criterion": ("the criterion that fails first", ""),
    "check_forcing": ("wave forcing of the time-domain check", ""),
    "check_heading_deg": ("heading of the time-domain check, 0 following, 180 ahead", "degree"),
    "check_quantity": ("quantity of the time-domain check: heave (ft), pitch (degree), bow immersion (ft)", ""),
    "check_rms_simulated": ("RMS of the linear model integrated in time in the realised sea", ""),
    "check_rms_components": ("RMS of the realised sea's components, sqrt(sum c^2/2)", ""),
    "check_rms_spectral": ("RMS of the spectral integral over omega_i", ""),
    "check_rms_sampling_std": ("standard deviation of a record's RMS over the random phases", ""),
    "craft_fin_area_ft2": ("control-fin area of the craft", "ft2"),
    "pitch_mode_real_s": ("real part of the linear pitch mode's eigenvalue (> 0: unstable)", "s-1"),
    "pitch_mode_imag_s": ("frequency of the linear pitch mode", "rad s-1"),
    "nl_hs_ft": ("significant wave height of the non-linear runs", "ft"),
    "nl_time_s": ("time of the non-linear runs", "s"),
    "nl_pitch_rms_deg": ("RMS pitch of the non-linear model in the realised sea", "degree"),
    "nl_gap_fraction": ("fraction of the record the non-linear model's bow seal is clear of the surface", "1"),
    "nl_linear_pitch_rms_deg": ("RMS pitch of the linear model integrated in time in the same sea", "degree"),
    "nl_linear_gap_fraction": ("fraction of the record the linear model's bow immersion is below zero", "1"),
    "nl_spectral_pitch_rms_deg": ("RMS pitch of the linear spectral prediction", "degree"),
    "nl_spectral_gap_fraction": ("gapped fraction of the linear Gaussian prediction", "1"),
    "nl_gap_fraction_std": ("sampling standard deviation of a record's gapped fraction (Gaussian)", "1"),
    "nl_pitch_rms_std_deg": ("sampling standard deviation of a record's RMS pitch (random phases)", "degree"),
    "nl_ok": ("1 where the run kept the plenum clear of the water", "1"),
    "nl_pitch_mode_real_s": ("real part of the craft's linear pitch mode (> 0: unstable)", "s-1"),
    "nl_theta_deg": ("pitch of the non-linear run about trim", "degree"),
    "nl_bow_immersion_ft": ("the non-linear run's bow-seal immersion from the local surface", "ft"),
    "raw_omega": ("frequency of the thesis's raw FFT lines", "rad s-1"),
    "raw_pitch": ("the thesis's reduction: one raw FFT of the sampled pitch record, density", "degree2 s"),
    "raw_pitch_rate": ("the thesis's reduction: one raw FFT of the sampled pitch-rate record, density",
                       "degree2 s-1"),
    "model_pitch_spectrum": ("the model's pitch spectrum over |omega_e|, |H|^2 S folded", "degree2 s"),
    "model_pitch_rate_spectrum": ("the model's pitch-rate spectrum over |omega_e|, folded", "degree2 s-1"),
    "model_wave_spectrum": ("the encountered wave spectrum over |omega_e|, folded", "ft2 s"),
    "model_pitch_tf_abs": ("|pitch per unit wave amplitude| as a probe at the centre sees it", "degree ft-1"),
    "welch_omega": ("frequency of the Welch estimates", "rad s-1"),
    "welch_pitch": ("Welch estimate of the pitch spectrum (notched, decimated)", "degree2 s"),
    "welch_wave": ("Welch estimate of the probe's wave spectrum", "ft2 s"),
    "coherence": ("magnitude-squared coherence of wave and pitch", "1"),
    "h1_abs": ("|H1| = |S_wave,pitch / S_wave,wave|, pitch per unit wave amplitude", "degree ft-1"),
    "h1_phase_deg": ("phase of H1", "degree"),
    "h1_lo": ("lower edge of the 95 % band of |H1| (Bendat and Piersol)", "degree ft-1"),
    "h1_hi": ("upper edge of the 95 % band of |H1| (Bendat and Piersol)", "degree ft-1"),
    "h1_true_abs": ("the model's |H| as H1 would estimate it (branches mixed by their spectra)", "degree ft-1"),
    "h1_true_phase_deg": ("phase of the model's H as H1 would estimate it", "degree"),
    "h1_input_spectrum": ("the wave spectrum the probe sees over |omega_e| (weights of the branches)", "ft2 s"),
    "h1_median_error": ("median |H1/H - 1| where the wave spectrum exceeds a tenth of its peak", "1"),
    "h1_in_band_fraction": ("fraction of those frequencies where the true |H| lies in the 95 % band", "1"),
    "n_averages": ("equivalent independent averages of the Welch estimate", "1"),
    "folded_rate_peaks": ("local maxima of the model's folded pitch-rate spectrum in 3.5-6.5 rad/s", "1"),
    "double_peak_probability": ("chance that one raw FFT of a Gaussian sea shows a pitch-rate double peak", "1"),
    "ignition_scan_hz": ("engine firing frequency", "Hz"),
    "alias_gain_at_second_peak": ("largest filtered harmonic amplitude (per fundamental) aliased onto 5.25 rad/s",
                                  "1"),
    "ignition_alias_rad_s": ("where the firing frequency's line falls after sampling", "rad s-1"),
    "half_width_db": ("half width of the confidence band, 10 log10", "dB"),
    "target_coherence": ("coherence of the transfer-function estimate", "1"),
    "averages_spectrum": ("equivalent averages for an auto-spectrum within the band at 95 %", "1"),
    "averages_gain": ("equivalent averages for the H1 gain within the band at 95 %", "1"),
    "record_spectrum_s": ("record length for that auto-spectrum at the thesis's resolution", "s"),
    "record_gain_s": ("record length for that gain at the thesis's resolution", "s"),
    "raw_fft_band_lo": ("lower factor of the 95 % band of one raw FFT line (2 degrees of freedom)", "1"),
    "raw_fft_band_hi": ("upper factor of the 95 % band of one raw FFT line", "1"),
    "raw_resolution_rad_s": ("frequency resolution of the thesis's 1024-sample FFT", "rad s-1"),
    "peak": ("peak of the thesis's observed pitch-rate double peak", ""),
    "thesis_double_peak_rad_s": ("the thesis's observed pitch-rate peaks (ch. VI.C.2.a)", "rad s-1"),
    # ride control (study/chapters/ride_control.py, ridecontrol/)
    "design_speed_kts": ("speed of a stored LQG design", "kt"),
    "design_state": ("state of the design model (plant, fin servo, coherent wave model)", ""),
    "measurement": ("sensor: pitch-rate gyro or C.G. vertical accelerometer", ""),
    "design_pole": ("pole index, sorted", ""),
    "wave_input": ("wave input of the plant: a state derivative's forcing or the elevation at the probe", ""),
    "sensor_set": ("sensors of a design: project (gyro, accelerometer), quieter (x quieter_factor), probe (+ bow probe)", ""),
    "loop": ("open loop (passive fin) or closed loop (LQG on the fin)", ""),
    "loop_omega": ("frequency of the loop broken at the fin command", "rad s-1"),
    "bode_omega_e": ("encounter frequency of the design sea's incident frequency", "rad s-1"),
    "lqr_gain": ("LQR gain K (delta_cmd = -K xhat; SI-like units of rad per state unit)", "1"),
    "kalman_gain": ("Kalman gain L (state units per measurement unit)", "1"),
    "lqr_pole": ("closed-loop poles of the LQR on the design model", "s-1"),
    "kalman_pole": ("poles of the Kalman filter on the design model", "s-1"),
    "wave_model_residual": ("coherent wave model's fit: RMS error of the input over its RMS, design sea", "1"),
    "bode_pitch_acceleration": ("pitch acceleration per unit wave amplitude (complex), design sea grid", "rad s-2 ft-1"),
    "bode_pitch": ("pitch per unit wave slope (complex), design sea grid", "1"),
    "loop_gain": ("loop transfer L = -C P at the fin command (complex)", "1"),
    "loop_sensitivity": ("sensitivity S = 1/(1 + L) at the fin command (complex)", "1"),
    "comp_sensitivity": ("complementary sensitivity T = L/(1 + L) at the fin command (complex)", "1"),
    "sensor_ratio_amplitude": ("closed over open RMS pitch acceleration, design sea, the sensor set's own design", "1"),
    "sensor_ratio_mean_square": ("closed over open mean-square pitch acceleration, design sea, the set's design", "1"),
    "sensor_rms_deflection_deg": ("RMS fin deflection closed loop, design sea, the sensor set's design", "degree"),
    "sensor_rms_deflection_rate_deg_s": ("RMS fin rate closed loop, design sea, the sensor set's design", "degree s-1"),
    "sensor_noise_share": ("share of the closed loop's mean-square pitch acceleration that is sensor noise", "1"),
    "sensor_gain_margin_db": ("gain margin of the continuous loop at the fin command, the set's design", "dB"),
    "sensor_phase_margin_deg": ("phase margin of the continuous loop at the fin command, the set's design", "degree"),
    "sensor_stability_margin": ("min |1 + L| of the continuous loop, the set's design", "1"),
    "sensor_digital_gain_margin_db": ("gain margin of the sampled-data loop (ZOH, one-sample delay)", "dB"),
    "sensor_digital_phase_margin_deg": ("phase margin of the sampled-data loop", "degree"),
    "sensor_digital_stability_margin": ("min |1 + L| of the sampled-data loop below the Nyquist frequency", "1"),
    "map_speed_kts": ("speed of the sea map", "kt"),
    "verdict_speed_kts": ("speed of the verdict's table (each sensor set's own design)", "kt"),
    "rate_dt_s": ("sample period of the digital loop (one-sample computation delay)", "s"),
    "sensor_digital_ratio_amplitude": ("closed over open RMS pitch acceleration of the digital loop at the sample "
                                       "instants, design sea (coherent wave model as the sea)", "1"),
    "map_peak_rad_s": ("spectral peak frequency of a sea of the map", "rad s-1"),
    "map_hs_ft": ("significant height of a sea of the map", "ft"),
    "map_ratio_pitch_acceleration": ("closed over open RMS pitch acceleration, scheduled controller (trial-sea "
                                     "design, project sensors) in the map's sea", "1"),
    "ol_max_real": ("largest real part of the open-loop (passive fin) poles", "s-1"),
    "cl_max_real": ("largest real part of the closed-loop poles, scheduled controller at frozen speed", "s-1"),
    "gain_margin_db": ("smallest gain margin either way at the fin command (frequency response, refined)", "dB"),
    "phase_margin_deg": ("smallest phase margin at the fin command, wrapped to 180 degrees", "degree"),
    "delay_margin_s": ("smallest added delay at the fin command that reaches instability", "s"),
    "stability_margin": ("min |1 + L| over frequency (1/peak |S|)", "1"),
    "crossover_rad_s": ("highest gain-crossover frequency of L", "rad s-1"),
    "disk_gain_margin_db": ("balanced disk gain margin at the fin command (control.disk_margins, skew 0)", "dB"),
    "disk_phase_margin_deg": ("balanced disk phase margin at the fin command (control.disk_margins, skew 0)", "degree"),
    "sensitivity_peak_db": ("peak |S| at the fin command", "dB"),
    "comp_sensitivity_peak_db": ("peak |T| at the fin command", "dB"),
    "digital_pole_radius": ("largest |z| of the sampled-data loop at the simulation's sample period", "1"),
    "digital_stability_margin": ("min |1 + L| of the sampled-data loop (discrete LQG) below the Nyquist frequency", "1"),
    "digital_gain_margin_db": ("smallest gain margin either way of the sampled-data loop", "dB"),
    "scheduled_lqr_gain": ("LQR gain of the scheduled controller (the nearest design's)", "1"),
    "sea_state": ("sea state index (0 is the design sea)", ""),
    "sea_state_hs_ft": ("significant wave height of the sea state", "ft"),
    "rms_pitch_acceleration": ("RMS pitch acceleration (linear model, spectral, sensor noise included)", "rad s-2"),
    "rms_pitch_rate_deg_s": ("RMS pitch rate (linear model, spectral)", "degree s-1"),
    "rms_pitch_deg": ("RMS pitch (linear model, spectral)", "degree"),
    "rms_heave_acceleration_g": ("RMS C.G. vertical acceleration (linear model, spectral)", "1"),
    "rms_deflection_deg": ("RMS fin deflection (linear model, spectral)", "degree"),
    "rms_deflection_rate_deg_s": ("RMS fin deflection rate (linear model, spectral)", "degree s-1"),
    "rms_bow_immersion_ft": ("RMS bow-seal relative immersion (linear model, spectral)", "ft"),
    "bow_gap_fraction": ("Gaussian fraction of time the bow seal is clear of the surface", "1"),
    "saturation_fraction": ("Gaussian fraction of time the deflection would exceed its limit", "1"),
    "rate_saturation_fraction": ("Gaussian fraction of time the deflection rate would exceed its limit", "1"),
    "ratio_pitch_acceleration": ("closed over open RMS pitch acceleration", "1"),
    "ride_sea": ("sea state of the non-linear check (index into sea_state)", ""),
    "ride_time_s": ("time of the closed-loop runs", "s"),
    "ride_rms_pitch_acceleration": ("RMS pitch acceleration of the simulated record", "rad s-2"),
    "ride_rms_pitch_deg": ("RMS pitch of the simulated record", "degree"),
    "ride_rms_heave_acceleration_g": ("RMS C.G. vertical acceleration of the simulated record", "1"),
    "ride_rms_deflection_deg": ("RMS fin deflection of the simulated record", "degree"),
    "ride_rms_deflection_rate_deg_s": ("RMS fin deflection rate of the simulated record", "degree s-1"),
    "ride_gap_fraction": ("fraction of the simulated record the bow seal is clear of the surface", "1"),
    "ride_growth": ("RMS pitch of the record's second half over its first (about 1: no loss of stability)", "1"),
    "ride_saturation_fraction": ("fraction of the non-linear record with the command beyond the deflection limit", "1"),
    "ride_rate_saturation_fraction": ("fraction of the non-linear record with the fin at its rate limit", "1"),
    "ride_ok": ("1 where the non-linear run kept the plenum clear of the water", "1"),
    "ride_pred_rms_pitch_acceleration": ("spectral prediction of the RMS pitch acceleration (continuous controller)",
                                         "rad s-2"),
    "ride_pred_rms_deflection_deg": ("spectral prediction of the RMS fin deflection", "degree"),
    "ride_pred_gap_fraction": ("spectral prediction of the bow seal's gapped fraction", "1"),
    "ride_sampling_rel": ("relative sampling standard deviation of a record's RMS pitch acceleration", "1"),
    "ride_hist_pitch_acceleration": ("pitch acceleration, non-linear model, roughest simulated sea", "rad s-2"),
    "ride_hist_deflection_deg": ("fin deflection, non-linear model, roughest simulated sea", "degree"),
    "ride_hist_command_deg": ("fin command before the limits, non-linear model, roughest simulated sea", "degree"),
    "ride_hist_saturated": ("1 where the fin is at its deflection or rate limit", "1"),
    "ride_hist_bow_immersion_ft": ("bow seal's immersion below the local surface, non-linear model", "ft"),
    "ride_speed_kts": ("craft speed of the non-linear check", "kt"),
    "ride_trim_bow_immersion_ft": ("bow-seal immersion at the trim of the non-linear check", "ft"),
    "deflection_limit_deg": ("fin deflection limit", "degree"),
    "rate_limit_deg_s": ("fin deflection-rate limit", "degree s-1"),
    # the irregular-sea chapters: the seal's contact-averaged immersion, the point Rice rate, the JONSWAP gamma
    "seal_immersion_rms_ft": ("RMS of the bow seal's immersion, the wave averaged over the seal's contact length",
                              "ft"),
    "seal_immersion_rate_rms_ft_s": ("RMS rate of the bow seal's immersion, the wave averaged over its contact",
                                     "ft s-1"),
    "gap_rate_point_per_s": ("rate of down-crossings of -r0 by the point immersion at the bow (Rice): grows with "
                             "the frequency cut-off", "s-1"),
    "sea_gamma": ("JONSWAP peak enhancement gamma of the reference-sea table", "1"),
    "operability_gamma": ("JONSWAP gamma of the operability seas, DNV-RP-C205 3.5.5.5's at their Tp/sqrt(Hs)", "1"),
}


#: Prefixes for a quantity of :data:`ATTRS` seen in another role.
PREFIXES = {"table_": "TABLE OF OPERATING PARAMETERS: ", "sweep_": "swept parameter: ",
            "trim_": "the trim the run starts from: ", "listing_table_": "the table at the listing's speed: ",
            "listing_": "the run at the time-domain listing's speed and trim: ",
            "gamma_": "the reference sea at each JONSWAP gamma of sea_gamma: ",
            "cross_": "from abeam (90 degree), the reference speed and sea, in each along-hull wave-number "
                      "convention: "}
#: A response seen as gain or phase.
SUFFIXES = {"_db": ("gain 10 log10 |H| (V-3)", "dB"), "_phase_deg": ("phase, unwrapped along frequency (V-4)", "degree")}
#: Units of a study parameter, by the suffix of its name.
SUFFIX_UNITS = {"_kts": "kt", "_lbf": "lbf", "_ft2": "ft2", "_ft": "ft", "_deg": "degree", "_rad_s": "rad s-1", "_s": "s"}


def _attrs(name: str) -> tuple[str, str] | None:
    if name in ATTRS:
        return ATTRS[name]
    if name in field_names():
        d = describe(name)
        return d["doc"], d["unit"]
    for suffix, (words, unit) in SUFFIXES.items():
        base = name[: -len(suffix)]
        if name.endswith(suffix) and base in ATTRS:
            return f"{ATTRS[base][0].replace(' (complex)', '')}, {words}", unit
    for prefix, words in PREFIXES.items():
        rest = name[len(prefix):]
        if name.startswith(prefix) and _attrs(rest) is not None:
            long_name, units = _attrs(rest)
            return words + long_name, units
        if name.startswith(prefix) and prefix == "sweep_":
            unit = next((u for suffix, u in SUFFIX_UNITS.items() if rest.endswith(suffix)), "")
            return words + rest, unit
    return None


#: CF standard names (CF standard name table) of the quantities that have one, with the coordinate's axis.
STANDARD_NAMES: dict[str, dict[str, str]] = {
    "time_s": dict(standard_name="time", axis="T"),
    "theta_deg": dict(standard_name="platform_pitch"),
    "omega_deg_s": dict(standard_name="platform_pitch_rate"),
    "speed_kts": dict(standard_name="platform_speed_wrt_sea_water"),
}


def annotate(ds: xr.Dataset) -> xr.Dataset:
    """Set ``long_name`` and ``units`` on every variable and coordinate from :data:`ATTRS`, and the CF
    ``standard_name`` and ``axis`` where one exists (:data:`STANDARD_NAMES`).  A text variable (a label
    such as ``hull_wavenumber``) carries no ``units``, as CF asks."""
    names = list(ds.data_vars) + list(ds.coords)
    missing = [n for n in names if _attrs(n) is None]
    if missing:
        raise KeyError(f"no long_name/units in xr3model.study.io.ATTRS for {', '.join(missing)}")
    for name in names:
        long_name, units = _attrs(name)
        ds[name].attrs.update(long_name=long_name, **STANDARD_NAMES.get(name, {}))
        if ds[name].dtype.kind in "OUS":
            ds[name].attrs.pop("units", None)
        else:
            ds[name].attrs["units"] = units or "1"
    return ds


def _git_commit() -> str:
    root = SOURCE_ROOT
    try:
        out = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=10)
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return (out.stdout.strip() + ("-dirty" if dirty else "")) if out.returncode == 0 else "unknown"


def _lock_sha256() -> str:
    return hashlib.sha256(LOCK.read_bytes()).hexdigest() if LOCK.exists() else "unknown"


def command_value(value) -> str:
    """A parameter value as ``xr3 studies run -p NAME VALUE`` reads it back (a Python literal, full
    precision), quoted for a POSIX shell."""
    import numbers
    import shlex

    def plain(v):
        if isinstance(v, (list, tuple)):
            return [plain(x) for x in v]
        if isinstance(v, numbers.Integral) and not isinstance(v, bool):
            return int(v)
        if isinstance(v, numbers.Real) and not isinstance(v, bool):
            return float(v)
        return v
    v = plain(value)
    return shlex.quote(v if isinstance(v, str) else repr(v))


def rerun_command(study: str, params: CraftParams | None, **study_params) -> str:
    """The shell command that reruns a study: the craft parameters that differ from the thesis
    defaults and every study parameter."""
    changed = {} if params is None else {n: getattr(params, n) for n in field_names()
                                         if getattr(params, n) != getattr(CraftParams(), n)}
    return " ".join(["xr3 studies run", study] + [f"-p {k} {command_value(v)}"
                                                 for k, v in {**changed, **study_params}.items()])


def provenance(ds: xr.Dataset, params: CraftParams | None, study: str, **study_params) -> xr.Dataset:
    """Attach what made the dataset: every parameter (with its unit), the code, the environment and
    the command that reruns it (:func:`rerun_command`)."""
    ds.attrs.update(study=study, xr3model_version=version("xr3model"), git_commit=_git_commit(),
                    environment_lock_sha256=_lock_sha256(), command=rerun_command(study, params, **study_params),
                    Conventions="CF-1.8")
    for name in field_names() if params is not None else ():
        ds.attrs[f"param_{name}"] = getattr(params, name)
        ds.attrs[f"param_{name}_units"] = describe(name)["unit"]
    for name, value in study_params.items():
        ds.attrs[f"study_{name}"] = value if isinstance(value, (int, float, str)) and not isinstance(value, bool) else str(value)
    return ds


def stored_digest(path: str | os.PathLike) -> str:
    """The ``inputs_sha256`` attribute of a dataset file, or "" when it is missing or unreadable (read by
    netCDF4 alone: 13 ms, where opening the dataset with xarray took 100 ms; a gathering page reads 14)."""
    import netCDF4
    try:
        with netCDF4.Dataset(path) as nc:
            return str(nc.__dict__.get("inputs_sha256", ""))
    except (OSError, ValueError):
        return ""


def craft_params(ds: xr.Dataset) -> CraftParams:
    """The craft parameters a dataset was computed with, from its ``param_*`` attributes."""
    return CraftParams(**{n: ds.attrs[f"param_{n}"].item() if hasattr(ds.attrs[f"param_{n}"], "item")
                          else ds.attrs[f"param_{n}"] for n in field_names()})


def _split_complex(ds: xr.Dataset) -> xr.Dataset:
    """Complex variables as ``<name>_real`` and ``<name>_imag`` pairs: netCDF-4's complex type stores
    creation times in the file, which would break identical bytes for identical inputs."""
    out = ds.copy()
    for name in [n for n in ds.data_vars if np.iscomplexobj(ds[n])]:
        var = out[name]
        out = out.drop_vars(name)
        for part, values in (("real", var.real), ("imag", var.imag)):
            out[f"{name}_{part}"] = values.assign_attrs(var.attrs, complex_part=part, complex_of=name)
    return out


def open_dataset(path: str | os.PathLike) -> xr.Dataset:
    """Open a study's netCDF file, joining ``<name>_real`` / ``<name>_imag`` pairs back into complex.
    The file is read whole and closed, so no handle outlives the call (a file rewritten later is
    read afresh)."""
    with xr.open_dataset(path, cache=False) as opened:
        ds = opened.load()
    for name in [n for n in ds.data_vars if ds[n].attrs.get("complex_part") == "real"]:
        base = ds[name].attrs["complex_of"]
        imag = ds[f"{base}_imag"]
        attrs = {k: v for k, v in ds[name].attrs.items() if k not in ("complex_part", "complex_of")}
        data = ds[name].values.astype(complex)          # parts set apart: real + 1j·inf would make the real part NaN
        data.imag = imag.transpose(*ds[name].dims).values
        joined = ds[name].copy(data=data)
        joined.attrs = attrs
        ds[base] = joined
        ds = ds.drop_vars([name, f"{base}_imag"])
    return ds


def _partial_name(path: Path) -> Path:
    """The scratch file :func:`write_netcdf` writes ``path`` to before renaming it: ``.<name>.<pid>.tmp``."""
    return path.with_name(f".{path.name}.{os.getpid()}.tmp")


def remove_stale_partials(folder: str | os.PathLike) -> list[Path]:
    """Remove the scratch files of :func:`write_netcdf` in ``folder`` whose writing process is gone (one killed
    before it could clean up: a SIGKILLed worker or notebook kernel); returns what was removed.  A scratch
    file of a process still running is left alone."""
    removed = []
    for tmp in Path(folder).glob(".*.tmp") if Path(folder).is_dir() else ():
        try:
            pid = int(tmp.name.rsplit(".", 2)[1])
            os.kill(pid, 0)                      # still running: leave it
        except ProcessLookupError:
            try:
                tmp.unlink(missing_ok=True)
                removed.append(tmp)
            except OSError:
                pass
        except (ValueError, IndexError, OSError):
            pass
    return removed


#: Free bytes below which a failed write is put down to a full disk (netCDF4 says only "NetCDF: HDF error").
FULL_DISK_BYTES = 16 * 2**20


def _disk_full(folder: Path) -> bool:
    import shutil
    for f in (folder, *folder.parents):
        if f.exists():
            try:
                return shutil.disk_usage(f).free < FULL_DISK_BYTES
            except OSError:
                return False
    return False


def write_cause(err: BaseException, folder: str | os.PathLike) -> str:
    """The cause of a failed write into ``folder`` in one line: "no space left on the device" (with the bytes
    free) when the disk is full, whatever the library said; else the error's own first line."""
    import shutil
    folder = Path(folder)
    if getattr(err, "errno", None) in (errno.ENOSPC, errno.EDQUOT) or _disk_full(folder):
        try:
            free = next(shutil.disk_usage(f).free for f in (folder, *folder.parents) if f.exists())
        except (OSError, StopIteration):
            free = None
        return "no space left on the device" + (f" ({free} bytes free in {folder})" if free is not None else "")
    text = str(getattr(err, "strerror", None) or err).strip()
    return (text.splitlines() or [type(err).__name__])[0]


def write_netcdf(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write ``ds`` to ``path`` atomically: a temporary file in the same folder, renamed when complete,
    so an interrupted or failed write leaves no partial file.  Complex variables are stored as real and
    imaginary parts (read them back with :func:`open_dataset`)."""
    path = Path(path)
    tmp = _partial_name(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        _split_complex(ds).to_netcdf(tmp, engine="netcdf4")
        os.replace(tmp, path)
    except (OSError, RuntimeError) as err:           # netCDF4 reports a full disk as "NetCDF: HDF error"
        raise OSError(errno.ENOSPC if _disk_full(path.parent) else getattr(err, "errno", None),
                      f"cannot write {path}: {write_cause(err, path.parent)}") from None
    finally:
        try:
            tmp.unlink(missing_ok=True)
        except OSError:                     # the folder itself is unusable: the error above says so
            pass
    return path
