"""The air cushion: plenum volume, adiabatic pressure, fan map and leakage (II-6 … II-12, IV-2, IV-3).

All functions take numpy arrays as well as scalars.
"""

from __future__ import annotations

import numpy as np

from xr3model.params import CraftParams


def plenum_volume(p: CraftParams, draft_ft, theta_rad):
    """Net plenum volume V_b = V_n − A_b (L_d + X_cg tan θ) (II-6, II-7)."""
    return p.vn_ft3 - p.ab_ft2 * (draft_ft + p.xcg_ft * np.tan(theta_rad))


#: The model holds while the plenum keeps this fraction of its nominal volume V_n: below it the wave reaches
#: the plenum roof, outside ch. II.
MIN_VOLUME_FRACTION = 0.05


def clearance(p: CraftParams, draft_ft, theta_rad, cushion_wave_ft=0.0):
    """V_b − A_b η̄_c − 0.05 V_n (ft³): the plenum volume left, less what a wave inside the cushion displaces
    (mean height ``cushion_wave_ft``, ``contact.hull_terms``), above the model's limit; it holds while > 0."""
    return plenum_volume(p, draft_ft, theta_rad) - p.ab_ft2 * cushion_wave_ft - MIN_VOLUME_FRACTION * p.vn_ft3


def gauge_pressure(p: CraftParams, mb_slug, vb_ft3):
    """Plenum gauge pressure P̄_b = P_a (M_b / (V_b ρ_a0))^Γ − P_a (II-8, II-9)."""
    return p.pa_lbf_ft2 * ((mb_slug / (vb_ft3 * p.rhoa_slug_ft3)) ** p.gamma - 1.0)


def mass_flow(p: CraftParams, pbbar_lbf_ft2):
    """Net air mass flow into the plenum, dM_b/dt = ρ_a0 (Q_in − Q_out) (II-10 … II-12).

    Q_in = N (Q_I0 − P̄_b) is the linear fan map; Q_out = C_n A_l (2 P̄_b / ρ_a0)^½ the leak through
    the stern seal, taken with the sign of P̄_b so that a sub-atmospheric plenum draws air in.
    """
    q_in = p.n_fans * (p.qi0_ft3_s - pbbar_lbf_ft2)
    q_out = p.cn * p.al_ft2 * np.sign(pbbar_lbf_ft2) * np.sqrt(2.0 * np.abs(pbbar_lbf_ft2) / p.rhoa_slug_ft3)
    return p.rhoa_slug_ft3 * (q_in - q_out)


def equilibrium_pressure(p: CraftParams) -> float:
    """P̄_b at which fan inflow equals leakage, the smaller root of (IV-2).

    P̄_b² − 2 (Q_I0 + (C_n A_l / N)² / ρ_a0) P̄_b + Q_I0² = 0; the larger root would need reverse flow
    through the fans (P̄_b > Q_I0) and is rejected, as in ch. IV.A.1.
    """
    k2 = (p.cn * p.al_ft2 / p.n_fans) ** 2 / p.rhoa_slug_ft3
    half_b = p.qi0_ft3_s + k2
    # smaller root written as c / larger root, which does not lose digits to cancellation
    return p.qi0_ft3_s**2 / (half_b + np.sqrt(half_b**2 - p.qi0_ft3_s**2))


def plenum_mass(p: CraftParams, pbbar_lbf_ft2, vb_ft3):
    """Adiabatic plenum air mass M_b0 = ρ_a0 V_b (1 + P̄_b/P_a)^(1/Γ) (IV-3)."""
    return p.rhoa_slug_ft3 * vb_ft3 * (1.0 + pbbar_lbf_ft2 / p.pa_lbf_ft2) ** (1.0 / p.gamma)
