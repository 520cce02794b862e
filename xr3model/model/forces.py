"""Hull forces and moments on the XR-3 and the non-linear heave–pitch state derivative (ch. II).

Axes as Fig 1: x forward, z down, pitch θ positive bow up; a force is positive down and a moment
positive bow up, both about the C.G.  Drafts are measured down from the calm waterline.
All functions take numpy arrays as well as scalars.

The minimal state is ``x = (z, ż, θ, ω, M_b)``: C.G. height below the waterline reference (II-1),
its rate, pitch, pitch rate and the plenum air mass.  P̄_b is an algebraic function of it (II-7, II-8).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from xr3model.model import contact, plenum
from xr3model.params import CraftParams

#: Names of the minimal state vector, in order.
STATE = ("z", "zdot", "theta", "omega", "mb")


def arms(p: CraftParams):
    """Lengths of hull forward and aft of the C.G., L/2 − X_cg and L/2 + X_cg."""
    return p.length_ft / 2 - p.xcg_ft, p.length_ft / 2 + p.xcg_ft


def end_drafts(p: CraftParams, draft_ft, theta_rad):
    """Draft at the bow and at the stern, L_d1 and L_d2 (II-6, II-20, II-22)."""
    fwd, aft = arms(p)
    t = np.tan(theta_rad)
    return draft_ft - fwd * t, draft_ft + aft * t


def mean_drafts(p: CraftParams, draft_ft, theta_rad):
    """Average draft forward and aft of the C.G., L̄_d1 and L̄_d2 (II-15, II-17)."""
    fwd, aft = arms(p)
    t = np.tan(theta_rad)
    return draft_ft - fwd * t / 2, draft_ft + aft * t / 2


def sidewall_widths(p: CraftParams, draft_ft, theta_rad):
    """Effective sidewall widths W_s1, W_s2 of the deadrise sections, held in [0, W_s] (II-2 … II-5).

    The listings replace a width above W_s by W_s − W_s² tan δ / (2 L̄_d); that jumps at the cap, so
    the text's clip to W_s is used.  Neither is reached near trim (W_s1 = W_s needs L̄_d1 > 2.3 ft).
    """
    return widths_at(p, *mean_drafts(p, draft_ft, theta_rad))


def widths_at(p: CraftParams, ld1, ld2):
    """The sidewall widths W_s1, W_s2 of (II-3, II-5) at mean drafts L̄_d1, L̄_d2, held in [0, W_s]."""
    ws1 = ld1 / (2 * np.tan(np.radians(p.deadrise_bow_deg))) + p.ws0_ft
    ws2 = ld2 / (2 * np.tan(np.radians(p.deadrise_stern_deg))) + p.ws0_ft
    return np.minimum(np.maximum(ws1, 0.0), p.ws_ft), np.minimum(np.maximum(ws2, 0.0), p.ws_ft)


@dataclass(frozen=True)
class Loads:
    """Every heave force (lbf) and pitch moment (ft lbf) of ch. II, by source."""

    h_pres: np.ndarray
    h_buoy1: np.ndarray
    h_buoy2: np.ndarray
    h_seal1: np.ndarray
    h_seal2: np.ndarray
    h_damp1: np.ndarray
    h_damp2: np.ndarray
    h_plan: np.ndarray
    h_fin: np.ndarray
    p_pres: np.ndarray
    p_buoy1: np.ndarray
    p_buoy2: np.ndarray
    p_seal1: np.ndarray
    p_seal2: np.ndarray
    p_damp1: np.ndarray
    p_damp2: np.ndarray
    p_plan: np.ndarray
    p_fin: np.ndarray

    @property
    def heave(self):
        """Sum of hull forces, H_pres + H_buoy + H_seal + H_damp + H_plan + H_fin (II-13 without W)."""
        return (self.h_pres + self.h_buoy1 + self.h_buoy2 + self.h_seal1 + self.h_seal2 + self.h_damp1
                + self.h_damp2 + self.h_plan + self.h_fin)

    @property
    def pitch(self):
        """Sum of hull moments, P_pres + P_buoy + P_seal + P_damp + P_plan + P_fin (II-32 without M_f0)."""
        return (self.p_pres + self.p_buoy1 + self.p_buoy2 + self.p_seal1 + self.p_seal2 + self.p_damp1
                + self.p_damp2 + self.p_plan + self.p_fin)


def seal_loads(p: CraftParams, bow_immersion_ft, stern_immersion_ft, pbbar_lbf_ft2):
    """Heave forces and pitch moments of the bow and stern seals, (H_seal1, H_seal2, P_seal1, P_seal2).

    Contact lengths X_seal = k L_d (II-20, II-22) with k the seal contact factor; the bow seal holds the
    plenum pressure, the stern seal its own differential pressure (II-21, II-23); the moments act at the
    middle of each contact (II-36, II-37).
    """
    fwd, aft = arms(p)
    xseal1 = p.seal_contact_factor * bow_immersion_ft                    # (II-20)
    xseal2 = p.seal_contact_factor * stern_immersion_ft                  # (II-22)
    h_seal1 = -pbbar_lbf_ft2 * p.width_ft * xseal1                       # (II-21)
    h_seal2 = -p.sealp_lbf_ft2 * p.width_ft * xseal2                     # (II-23)
    p_seal1 = -h_seal1 * (fwd - xseal1 / 2)                              # (II-36)
    p_seal2 = h_seal2 * (aft + xseal2 / 2)                               # (II-37)
    return h_seal1, h_seal2, p_seal1, p_seal2


@dataclass(frozen=True)
class SealSensitivity:
    """Derivatives of :func:`seal_loads` at one operating point: per foot of each seal's immersion at
    fixed P̄_b (``*_per_ft``), and of the bow seal per unit P̄_b at fixed immersion (``*_per_pb``)."""

    bow_force_per_ft: float       # ∂H_seal1/∂L_d1 = −P̄_b W k
    bow_moment_per_ft: float      # ∂P_seal1/∂L_d1 = −(L/2 − X_cg − X_seal1/2) ∂H_seal1/∂L_d1 + H_seal1 k/2
    bow_force_per_pb: float       # ∂H_seal1/∂P̄_b = −W X_seal1
    bow_moment_per_pb: float      # ∂P_seal1/∂P̄_b
    stern_force_per_ft: float     # ∂H_seal2/∂L_d2 = −P_seal W k
    stern_moment_per_ft: float    # ∂P_seal2/∂L_d2


def seal_sensitivity(p: CraftParams, draft_ft, theta_rad, pbbar_lbf_ft2) -> SealSensitivity:
    """The seal-force algebra of (III-22 … III-30, III-42 … III-50), written once: the influence
    coefficients, the wave's seal forcing and the gap element are all built from it."""
    fwd, aft = arms(p)
    k = p.seal_contact_factor
    bow, stern = end_drafts(p, draft_ft, theta_rad)
    h1, h2, _, _ = seal_loads(p, bow, stern, pbbar_lbf_ft2)
    arm1, arm2 = fwd - k * bow / 2, aft + k * stern / 2
    dh1, dh2 = -pbbar_lbf_ft2 * p.width_ft * k, -p.sealp_lbf_ft2 * p.width_ft * k
    dh1_dpb = -p.width_ft * k * bow
    return SealSensitivity(bow_force_per_ft=float(dh1), bow_moment_per_ft=float(-arm1 * dh1 + h1 * k / 2),
                           bow_force_per_pb=float(dh1_dpb), bow_moment_per_pb=float(-arm1 * dh1_dpb),
                           stern_force_per_ft=float(dh2), stern_moment_per_ft=float(arm2 * dh2 + h2 * k / 2))


def fin_arm(p: CraftParams) -> float:
    """Distance of the control fin aft of the C.G., L/2 − fin_from_stern + X_cg (listing 3)."""
    return p.length_ft / 2 - p.fin_from_stern_ft + p.xcg_ft


def loads(p: CraftParams, draft_ft, theta_rad, pbbar_lbf_ft2, zdot_ft_s=0.0, omega_rad_s=0.0,
          wave_bow_ft=0.0, wave_stern_ft=0.0, wave_fwd_ft=0.0, wave_aft_ft=0.0, wave_slope=0.0,
          fin_deflection_rad=0.0, speed_ft_s=None, wave_fin_ft_s=0.0) -> Loads:
    """Hull forces and moments at a draft, pitch, plenum pressure and motion (II-14 … II-40, and the
    control fin of the third listing).  ``wave_bow_ft``, ``wave_stern_ft``: the wave surface at the bow
    and stern seals, raising their contact (see ``contact.py``); ``wave_fwd_ft``, ``wave_aft_ft``, ``wave_slope``:
    the mean wave height over the hull forward and aft of the C.G. and its mean slope, which in the
    "relative" forcing raise the sidewall mean drafts L̄_d1, L̄_d2 and turn the planing angle to θ − slope
    (``contact.hull_terms``).  ``speed_ft_s``: the craft speed in the planing and fin loads, ``p.speed_ft_s``
    unless given (one per state for a batch of runs at several speeds, ``ensemble.py``).  ``wave_fin_ft_s``: the
    upward velocity of the water at the fin (``contact.fin_water_velocity``)."""
    v = p.speed_ft_s if speed_ft_s is None else speed_ft_s
    fwd, aft = arms(p)
    rho_g = p.rho_slug_ft3 * p.g_ft_s2
    # immersions cannot be negative: a hull section or seal clear of the water carries nothing
    bow, stern = end_drafts(p, draft_ft, theta_rad)
    ld1, ld2 = np.maximum(bow + wave_bow_ft, 0.0), np.maximum(stern + wave_stern_ft, 0.0)
    mean1, mean2 = mean_drafts(p, draft_ft, theta_rad)
    mean1, mean2 = mean1 + wave_fwd_ft, mean2 + wave_aft_ft
    lbar1, lbar2 = np.maximum(mean1, 0.0), np.maximum(mean2, 0.0)
    ws1, ws2 = widths_at(p, mean1, mean2)

    h_pres = -p.ab_ft2 * pbbar_lbf_ft2                                   # (II-14)
    p_pres = -h_pres * (p.xcp_ft - p.xcg_ft)                             # (II-33)

    h_buoy1 = -2 * rho_g * fwd * lbar1 * ws1                             # (II-16)
    h_buoy2 = -2 * rho_g * aft * lbar2 * ws2                             # (II-18)
    p_buoy1 = -0.5 * fwd * h_buoy1                                       # (II-34)
    p_buoy2 = 0.5 * aft * h_buoy2                                        # (II-35)

    h_seal1, h_seal2, p_seal1, p_seal2 = seal_loads(p, ld1, ld2, pbbar_lbf_ft2)

    vbar1 = zdot_ft_s - fwd * omega_rad_s / 2                            # (II-26)
    vbar2 = zdot_ft_s + aft * omega_rad_s / 2                            # (II-27)
    c = 2 * p.cf * p.rho_slug_ft3
    h_damp1 = -c * vbar1 * np.abs(vbar1) * lbar1 * fwd * ws1             # (II-28)
    h_damp2 = -c * vbar2 * np.abs(vbar2) * lbar2 * aft * ws2             # (II-29)
    p_damp1 = -(2 / 3) * fwd * h_damp1                                   # (II-38)
    p_damp2 = (2 / 3) * aft * h_damp2                                    # (II-39)

    h_plan = -(p.cla / 2) * p.rho_slug_ft3 * v**2 * (ws1 + ws2) * p.length_ft * (theta_rad - wave_slope)  # (II-30, 31)
    p_plan = p.planing_arm_ft * h_plan                                   # (II-40)

    # control fin (listing 3): lift on the angle of attack θ + δ + (ż + arm ω + w)/V of the flow at the fin,
    # δ the commanded deflection (positive trailing edge down: more lift, bow down; 0 is the listing's
    # passive fin), w the upward velocity of the water there (the wave's orbital velocity; not in the thesis,
    # whose craft has no fin: a fin riding a long wave then meets the flow at no incidence).
    # H_fin = −(C_LF/2) ρ S (V² (θ + δ) + V (ż + arm ω + w)); P_fin = arm H_fin.
    h_fin = -(p.fin_lift_slope / 2) * p.rho_slug_ft3 * p.fin_area_ft2 * (
        v**2 * (theta_rad + fin_deflection_rad) + v * (zdot_ft_s + fin_arm(p) * omega_rad_s + wave_fin_ft_s))
    p_fin = fin_arm(p) * h_fin

    return Loads(h_pres, h_buoy1, h_buoy2, h_seal1, h_seal2, h_damp1, h_damp2, h_plan, h_fin,
                 p_pres, p_buoy1, p_buoy2, p_seal1, p_seal2, p_damp1, p_damp2, p_plan, p_fin)


def pressure(p: CraftParams, x, sea=None, t_s: float = 0.0):
    """Plenum gauge pressure P̄_b of a state x = (z, ż, θ, ω, M_b) (II-1, II-7 … II-9); with a ``sea``
    whose forcing puts the wave inside the cushion, the plenum volume less the A_b η̄_c it displaces
    (``contact.hull_terms``)."""
    z, _, theta, _, mb = x
    cushion = contact.hull_terms(p, sea, t_s)[0]
    return plenum.gauge_pressure(p, mb, plenum.plenum_volume(p, z + p.zs_ft, theta) - p.ab_ft2 * cushion)


def derivative(p: CraftParams, x, force_lbf=0.0, moment_ft_lbf=0.0, sea=None, t_s: float = 0.0,
               fin_deflection_rad=0.0, speed_ft_s=None):
    """State derivative ẋ = f(x) of the non-linear model (II-12, II-13, II-32).

    ``force_lbf`` (positive down) and ``moment_ft_lbf`` (positive bow up) are external loads about
    the C.G., such as a weight change.  ``sea`` (a ``contact.RegularWave``; None for calm water) adds
    the wave at time ``t_s``: buoyancy and seal contact from the local surface.  Air leaks through any
    gap where the bow seal or a keel is clear of the surface, in calm water too.  The residual moment
    M_f0 is included, as in the listings' trim (RES2).  The sea's ``forcing`` ("seals", the default;
    "cushion"; "relative", see ``contact.hull_terms``) says how the wave acts on the hull.
    ``fin_deflection_rad`` is the control fin's commanded deflection δ (``loads``; a scalar or one per
    state of a batch), 0 for the listing's passive fin; ``speed_ft_s`` the craft speed (``loads``).
    """
    z, zdot, theta, omega, mb = x
    draft = z + p.zs_ft
    cushion, wave_fwd, wave_aft, slope = contact.hull_terms(p, sea, t_s)
    pbbar = plenum.gauge_pressure(p, mb, plenum.plenum_volume(p, draft, theta) - p.ab_ft2 * cushion)
    extra_force, extra_moment, gap, eta_bow, eta_stern = contact.wave_terms(p, draft, theta, sea, t_s)
    f = loads(p, draft, theta, pbbar, zdot, omega, eta_bow, eta_stern, wave_fwd, wave_aft, slope,
              fin_deflection_rad, speed_ft_s, contact.fin_water_velocity(p, draft, theta, sea, t_s))
    leak = contact.gap_leak(p, gap, pbbar)
    z2dot = (f.heave + p.weight_lbf + force_lbf + extra_force) / p.mass_slug
    alfa = (f.pitch + p.mf0_ft_lbf + moment_ft_lbf + extra_moment) / p.iyy_slug_ft2
    return np.array([zdot, z2dot, omega, alfa, plenum.mass_flow(p, pbbar) - leak])
