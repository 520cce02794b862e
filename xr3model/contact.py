"""Hull–wave contact in a regular sea: immersion measured from the local wave surface, and gapping.

Our extension of ch. II (the thesis proposed it in ch. V.E and VII.B).  The wave surface along the
hull, in the thesis's form (V-9), is η(x, t) = A sin(ω_e t + k_x x), x forward from the geometric
centre.  Over hull stations (trapezoidal rule):

* sidewall buoyancy: the wave adds, at each station, the immersion max(0, d + η) − max(0, d) above
  the calm-water immersion d(x) = L_d − (x − X_cg) tan θ, over the width W_s of (V-10), so that for a
  hull in the water it is exactly the thesis's wave force (V-11 … V-14);
* seals: the bow and stern seal drafts are raised by the wave at the bow and the stern
  (``forces.loads``), so a seal loses its force when it lifts clear of the local surface;
* gapping leak: where the bow seal or a sidewall keel is above the local surface, plenum air escapes
  through the gap: area W·g at the bow seal (g the gap height), ∫ g dx under each sidewall, through
  the orifice law of (II-11).

When a sidewall section lifts clear the wave term removes ρ G W_s d of buoyancy per length against
the 2 ρ G W_s1 d the calm model holds there (W_s = .9375 against 2 W_s1 = .89 ft at the bow): a 5 %
residual of a local force that is then small.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import waves
from .params import CraftParams

#: Hull stations for the wave integrals; 81 put the sampling error of (V-12) below 1e-4 up to k L/2 = 3π.
STATIONS = 81


@dataclass(frozen=True)
class RegularWave:
    """A regular wave of amplitude ``amplitude_ft`` (the thesis's W_vht) and incident frequency
    ``omega_i`` from heading ``heading_deg`` (0 following, 180 ahead)."""

    amplitude_ft: float
    omega_i: float
    heading_deg: float = 180.0
    hull_wavenumber: str = "thesis"
    ramp_s: float = 0.0          # the amplitude grows smoothly from 0 over this time (a gentle start)

    def __post_init__(self):
        if not (np.isfinite(self.amplitude_ft) and self.amplitude_ft >= 0):
            raise ValueError(f"amplitude_ft={self.amplitude_ft!r} must be finite and >= 0 ft")
        if not (np.isfinite(self.omega_i) and self.omega_i > 0):
            raise ValueError(f"omega_i={self.omega_i!r} must be finite and > 0 rad/s")
        waves.check_hull_wavenumber(self.hull_wavenumber)
        if not (np.isfinite(self.ramp_s) and self.ramp_s >= 0):
            raise ValueError(f"ramp_s={self.ramp_s!r} must be finite and >= 0 s")

    def omega_e(self, p: CraftParams) -> float:
        return float(waves.encounter_frequency(p, self.omega_i, p.speed_kts, self.heading_deg))

    def kx(self, p: CraftParams) -> float:
        return float(waves.hull_wavenumber_of(p, self.omega_i, self.heading_deg, self.hull_wavenumber))

    def elevation(self, p: CraftParams, x_ft, t_s):
        """η(x, t) = A(t) sin(ω_e t + k_x x) (V-9), A(t) rising as a smoothstep over ``ramp_s``."""
        s = min(1.0, t_s / self.ramp_s) if self.ramp_s > 0 else 1.0
        return self.amplitude_ft * s * s * (3 - 2 * s) * np.sin(self.omega_e(p) * t_s + self.kx(p) * np.asarray(x_ft))


def stations(p: CraftParams) -> np.ndarray:
    return np.linspace(-p.length_ft / 2, p.length_ft / 2, STATIONS)


def local_drafts(p: CraftParams, draft_ft, theta_rad, x_ft):
    """Calm-water keel immersion d(x) = L_d − (x − X_cg) tan θ along the hull."""
    return draft_ft - (np.asarray(x_ft) - p.xcg_ft) * np.tan(theta_rad)


def wave_terms(p: CraftParams, draft_ft, theta_rad, sea: RegularWave | None, t_s):
    """Extra heave force (lbf, down), pitch moment (ft lbf, bow up) and gap area (ft²) from the sea
    (``None``: calm water, where only gaps can arise).

    Returns ``(force, moment, gap_area, eta_bow, eta_stern)``; see the module docstring.
    """
    x = stations(p)
    eta = sea.elevation(p, x, t_s) if sea is not None else np.zeros_like(x)
    d = local_drafts(p, draft_ft, theta_rad, x)
    extra = np.maximum(0.0, d + eta) - np.maximum(0.0, d)
    rgw = p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft
    force = -rgw * np.trapezoid(extra, x)                                 # (V-11, V-12)
    moment = rgw * np.trapezoid((x - p.xcg_ft) * extra, x)                # (V-13, V-14)
    keel_gap = np.maximum(0.0, -(d + eta))
    bow_gap = max(0.0, -(d[-1] + eta[-1]))
    gap_area = p.width_ft * bow_gap + 2 * np.trapezoid(keel_gap, x)
    return force, moment, gap_area, eta[-1], eta[0]


def gap_leak(p: CraftParams, gap_area_ft2, pbbar_lbf_ft2):
    """Air mass flow out through the gaps, ρ_a0 C_n A_gap (2 P̄_b/ρ_a0)^½ (the law of II-11)."""
    return p.rhoa_slug_ft3 * p.cn * gap_area_ft2 * np.sqrt(2 * np.maximum(pbbar_lbf_ft2, 0.0) / p.rhoa_slug_ft3)
