"""The forcing of the XR-3 by a regular wave, as complex amplitudes per unit wave amplitude (ch. V.C).

* ``direct_forcing``: the thesis's sidewall buoyancy (V-9 … V-14), the hull integrals HBUOYW and
  PBUOYW, whose zeros give the heave and pitch nulls of (V-15) and (V-16);
* ``seal_forcing``: our extension, the wave raising the bow and stern seal contact, linearised with the
  seal algebra of ``forces.seal_sensitivity`` — the thesis's B omits it, the non-linear model has it;
* ``state_forcing``: the whole wave forcing of the state derivative under one of the
  ``waves.WAVE_FORCINGS``, including the wave inside the cushion (its "wave pumping") and the
  relative-motion model whose long-wave limit is exact (see :func:`state_forcing`);
* ``fin_forcing``: the control fin's lift on the water's orbital velocity, in every forcing (not in the
  thesis, whose craft has no fin);
* ``pressure_feedthrough``: the plenum pressure's direct response to the wave inside the cushion, which
  every pressure output adds to C x.

Complex amplitudes use f(t) = Im(f̂ e^{jω_e t}): a sine has amplitude 1 and a cosine j.
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy.optimize import brentq

from xr3model.model import contact, forces
from xr3model.params import CraftParams
from xr3model.sea import waves


def _sinc_integral(u):
    """sin(u)/u, finite at u = 0."""
    return np.sinc(np.asarray(u) / np.pi)


def _moment_integral(u):
    """(sin u − u cos u)/u², the odd part of the moment integral; u/3 − u³/30 near u = 0."""
    u = np.asarray(u, dtype=float)
    small = np.abs(u) < 1e-3
    safe = np.where(small, 1.0, u)
    return np.where(small, u / 3 - u**3 / 30, (np.sin(safe) - safe * np.cos(safe)) / safe**2)


def wave_integrals(p: CraftParams, kx):
    """The thesis's HBUOYW and PBUOYW per unit wave amplitude (V-12, V-14).

    H_buoyw(t) = HBUOYW sin(ω_e t) and P_buoyw(t) = PBUOYW cos(ω_e t) + X_cg HBUOYW sin(ω_e t), with
    HBUOYW = −2 ρ G W_s sin(k_x L/2)/k_x and PBUOYW = 2 ρ G W_s (sin(k_x L/2)/k_x² − (L/2) cos(k_x L/2)/k_x).
    """
    half = p.length_ft / 2
    u = np.asarray(kx) * half
    rgw = p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft
    hbuoyw = -2 * rgw * half * _sinc_integral(u)
    pbuoyw = 2 * rgw * half**2 * _moment_integral(u)
    return hbuoyw, pbuoyw


def direct_forcing(p: CraftParams, kx):
    """Complex amplitudes (heave force lbf, pitch moment ft lbf) per unit wave amplitude.

    With the convention f(t) = Im(f̂ e^{jω_e t}): a sine has amplitude 1 and a cosine j, so
    f̂_heave = ∫ −ρ G W_s e^{j k_x x} dx and f̂_pitch = ∫ ρ G W_s (x − X_cg) e^{j k_x x} dx over the hull.
    """
    hbuoyw, pbuoyw = wave_integrals(p, kx)
    return hbuoyw + 0j, 1j * pbuoyw + p.xcg_ft * hbuoyw


def heave_nulls(length_ft: float, g_ft_s2: float, n_max: int = 3) -> np.ndarray:
    """Incident frequencies where the heave integral vanishes, ω_i = (2 n π G / L)^½ (V-15)."""
    n = np.arange(1, n_max + 1)
    return np.sqrt(2 * n * np.pi * g_ft_s2 / length_ft)


def pitch_nulls(length_ft: float, g_ft_s2: float, n_max: int = 3) -> np.ndarray:
    """Incident frequencies where PBUOYW vanishes: tan(k L/2) = k L/2 (V-16), i.e. ω_i = (2 u_n G / L)^½
    with u_n the n-th positive root of tan u = u (in ((n + ½)π − ½, (n + ½)π))."""
    roots = [brentq(lambda u: np.sin(u) - u * np.cos(u), (n + 0.5) * np.pi - 0.5, (n + 0.5) * np.pi - 1e-9)
             for n in range(1, n_max + 1)]
    return np.sqrt(2 * np.array(roots) * g_ft_s2 / length_ft)


def seal_forcing(p: CraftParams, op, kx):
    """Complex amplitudes (heave force, pitch moment) per unit wave amplitude from the wave raising the
    bow and stern seal contact (our extension, linearised at the operating point ``op``; the thesis's B
    has buoyancy only).  Each seal's immersion grows by the wave at it, η̂ = e^{±j k_x L/2} at bow and
    stern, through ``forces.seal_sensitivity``."""
    seal = forces.seal_sensitivity(p, op.draft_ft, op.theta_rad, op.pbbar_lbf_ft2)
    eta_bow, eta_stern = bow_elevation(p, kx), np.exp(-1j * np.asarray(kx) * p.length_ft / 2)
    return (seal.bow_force_per_ft * eta_bow + seal.stern_force_per_ft * eta_stern,
            seal.bow_moment_per_ft * eta_bow + seal.stern_moment_per_ft * eta_stern)


def bow_elevation(p: CraftParams, kx):
    """Complex wave amplitude at the bow seal per unit wave amplitude, e^{j k_x L/2} (V-9 at x = L/2)."""
    return np.exp(1j * np.asarray(kx) * p.length_ft / 2)


def predicted_nulls(p: CraftParams, speed_kts, heading_deg) -> xr.Dataset:
    """The heave and pitch nulls of the hull integrals (V-15, V-16) as incident frequencies, wavelength
    ratios L/λ and, carried by (V-8), encounter frequencies at each heading and speed."""
    heave, pitch = heave_nulls(p.length_ft, p.g_ft_s2), pitch_nulls(p.length_ft, p.g_ft_s2)
    heading = np.atleast_1d(np.asarray(heading_deg, dtype=float))
    speed = np.atleast_1d(np.asarray(speed_kts, dtype=float))
    out = {}
    for name, wi in (("heave", heave), ("pitch", pitch)):
        out[f"{name}_null_omega_i"] = ("null", wi)
        out[f"{name}_null_l_over_lambda"] = ("null", p.length_ft / waves.wavelength(p, wi))
        we = waves.encounter_frequency(p, wi[None, None, :], speed[None, :, None], heading[:, None, None])
        out[f"{name}_null_omega_e"] = (("heading_deg", "speed_kts", "null"), we)
    return xr.Dataset(out, coords={"null": np.arange(1, len(heave) + 1), "heading_deg": heading, "speed_kts": speed})


def pressure_sensitivity(lm) -> np.ndarray:
    """∂ẋ/∂P̄_b at fixed z, θ, M_b: how a change of plenum pressure alone drives the state (the pressure
    force and moment (II-14, II-33), the bow seal's pressure (II-21, II-36), the fan and leak flow
    (II-10 … II-12)).  The plenum mass acts only through P̄_b, so this is the M_b column of A over
    ∂P̄_b/∂M_b (III-7), the same algebra as the linear model's."""
    return lm.a[:, 4] / lm.coeff.dpbmb


def cushion_forcing(lm, kx):
    """Forcing of ẋ, per unit wave amplitude, by the wave inside the cushion (our extension; ch. V.C
    assumes "that the wave does not exist within the plenum").

    The wave surface under the plenum displaces the volume A_b η̄_c (η̄_c its mean over the cushion), so
    V_b = V_n − A_b (L_d + X_cg tan θ + η̄_c): at fixed M_b the pressure rises by (Γ P_b / V_b) A_b η̄_c
    = D_pbz η̄_c, exactly as if the craft had sunk by η̄_c.  Written with the air mass as the state this
    is the standard "wave pumping" of air-cushion dynamics: in the pressure-rate form
    dP_b/dt = (Γ P_b/V_b)(Q_in − Q_out − dV_b/dt) the wave's share of dV_b/dt is −A_b dη̄_c/dt, the
    volume flux the wave surface sweeps under the cushion.
    """
    cushion, _, _, _ = waves.hull_unit_means(lm.op.params, kx)
    return np.multiply.outer(lm.coeff.dpbz * cushion, pressure_sensitivity(lm))


def relative_loads(lm, kx):
    """(heave force, pitch moment) per unit wave amplitude of the relative-motion model without the
    cushion: sidewall buoyancy of each hull half on its mean relative draft (II-15 … II-18 with
    L̄_d1 + η̄_fwd, L̄_d2 + η̄_aft, the widths held as in ch. III), both seals (``seal_forcing``) and the
    planing force on the hull's angle to the mean wave slope, θ − s̄ (II-30, II-40).  The control fin
    (off by default) sees no wave."""
    p, op = lm.op.params, lm.op
    fwd, aft = forces.arms(p)
    rho_g = p.rho_slug_ft3 * p.g_ft_s2
    ws1, ws2 = forces.sidewall_widths(p, op.draft_ft, op.theta_rad)
    _, mean_fwd, mean_aft, slope = waves.hull_unit_means(p, kx)
    dh1, dh2 = -2 * rho_g * fwd * ws1, -2 * rho_g * aft * ws2            # ∂H_buoy/∂L̄_d of (II-16, II-18)
    sh, sm = seal_forcing(p, op, kx)
    heave = dh1 * mean_fwd + dh2 * mean_aft + sh - lm.coeff.dhplth * slope
    pitch = -0.5 * fwd * dh1 * mean_fwd + 0.5 * aft * dh2 * mean_aft + sm - lm.coeff.dpplth * slope
    return heave, pitch


def state_forcing(lm, kx, wave_forcing: str = "thesis", *, omega_i):
    """Complex forcing of the minimal state derivative ẋ = A x + f, per unit wave amplitude, shape
    ``kx.shape + (5,)``, under one of the ``waves.WAVE_FORCINGS``:

    * ``"thesis"`` — sidewall buoyancy only (V-10 … V-14), the thesis's B;
    * ``"seals"`` — and the wave raising the bow and stern seal contact (what the non-linear model in
      waves has, ``contact.py``);
    * ``"cushion"`` — and the wave inside the cushion, :func:`cushion_forcing`;
    * ``"relative"`` — every load of the model on the relative immersion (:func:`relative_loads` in
      place of (V-10 … V-14), and the cushion): a uniform rise of the water is then exactly the craft
      sinking, and a tilt exactly a pitch, so heave per unit amplitude and pitch per unit slope tend
      to 1 as ω → 0 (the thesis's buoyancy uses the width W_s over the whole hull where the hull's own
      stiffness has W_s1 forward and W_s2 aft, and pushes the hull with no moment balance).

    In every forcing a craft with a control fin adds :func:`fin_forcing`.  ``omega_i``: the incident
    frequencies of the components, of ``kx``'s shape (the fin's orbital velocity needs them).
    """
    fh, fm, extra = forcing_parts(lm, kx, wave_forcing, omega_i=omega_i)
    f = np.multiply.outer(fh, lm.b[:, 0]) + np.multiply.outer(fm, lm.b[:, 1])
    return f if extra is None else f + extra


def forcing_parts(lm, kx, wave_forcing: str = "thesis", *, omega_i):
    """:func:`state_forcing` in parts: (heave force lbf, pitch moment ft lbf, the cushion's forcing of ẋ
    or None), per unit wave amplitude."""
    waves.check_wave_forcing(wave_forcing)
    p = lm.op.params
    kx = np.asarray(kx, dtype=float)
    if wave_forcing == "relative":
        fh, fm = relative_loads(lm, kx)
    else:
        fh, fm = direct_forcing(p, kx)
        if wave_forcing != "thesis":
            sh, sm = seal_forcing(p, lm.op, kx)
            fh, fm = fh + sh, fm + sm
    if p.fin_area_ft2 != 0:
        gh, gm = fin_forcing(lm, omega_i, kx)
        fh, fm = fh + gh, fm + gm
    extra = cushion_forcing(lm, kx) if wave_forcing in ("cushion", "relative") else None
    return fh, fm, extra


def fin_forcing(lm, omega_i, kx):
    """(heave force lbf, pitch moment ft lbf) per unit wave amplitude on the control fin from the water's upward
    orbital velocity at its station, w = j ω_i e^{−k d_f} e^{j k_x x_f} (``waves.orbital_velocity``; x_f the fin's
    station, d_f the keel's trim immersion there): the fin's incidence gains w/V, so H_fin = (∂H_fin/∂ż) w and
    P_fin = arm H_fin (``forces.loads``).  Our extension: the thesis's craft has no fin, and the third listing's
    fin sees the craft's motion only; without it a fin riding a long wave meets the water at an incidence
    ż/V that does not vanish, and pitch per unit slope grows like 1/ω as ω → 0."""
    p, op = lm.op.params, lm.op
    x = contact.fin_station(p)
    depth = max(float(contact.local_drafts(p, op.draft_ft, op.theta_rad, x)), 0.0)
    w = 1j * waves.orbital_velocity(p, np.asarray(omega_i, dtype=float), depth) * np.exp(1j * kx * x)
    return lm.coeff.dhfzd * w, lm.coeff.dpfzd * w


def sea_forcing(lm, sea):
    """The complex forcing of ẋ (5,) by a regular wave ``sea`` (``contact.RegularWave``) of its amplitude, under
    the wave forcing the non-linear model in that sea has (``sea.wave_forcing``): :func:`state_forcing`."""
    p = lm.op.params
    return state_forcing(lm, sea.kx(p), sea.wave_forcing, omega_i=sea.omega_i) * sea.amplitude_ft


def pressure_feedthrough(lm, kx, wave_forcing: str):
    """The plenum pressure's direct response to the wave inside the cushion, D_pbz η̄_c per unit wave amplitude
    (lbf ft-2; η̄_c the cushion mean of e^{j k_x x}): the wave's volume A_b η̄_c changes P̄_b at once, as a sink
    of η̄_c would (:func:`cushion_forcing`), so the linear P̄_b is C x plus this (as ``forces.pressure`` has it).
    Zero where the wave is not in the cushion ("thesis", "seals")."""
    if wave_forcing not in ("cushion", "relative"):
        return 0.0
    return lm.coeff.dpbz * waves.hull_unit_means(lm.op.params, np.asarray(kx, dtype=float))[0]
