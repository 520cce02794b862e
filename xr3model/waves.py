"""Regular deep-water waves and their forcing of the XR-3 (ch. V.B–C, V-5 … V-17, V-21 … V-23).

Heading β follows the thesis: 0° following seas, 90° cross seas, 180° ahead seas.  The encounter map
ω_e = ω_i − ω_i² V cos β / G (V-8) is one-to-one where cos β ≤ 0; in following seas (cos β > 0) it
rises to ω_e,max = G/(4 V cos β) at ω_i = G/(2 V cos β) (V-22, V-23) and turns negative past
ω_i = G/(V cos β), where the craft overruns the waves.  :func:`incident_frequencies` returns every
branch of the inverse and never folds them.

Forcing (V-9 … V-14): the wave surface along the hull is η(x, t) = A sin(ω_e t + k_x x); the sidewalls'
extra immersed volume gives the heave force H_buoyw and the pitch moment P_buoyw.  The thesis takes the
along-hull wave number k_x as the full k = ω_i²/G at every heading (``hull_wavenumber="thesis"``);
``"projected"`` uses the geometric k_x = −k cos β (zero in cross seas, and of opposite sign in following
seas, where the crests overtake the craft from astern).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .params import FPS_PER_KNOT, CraftParams

HULL_WAVENUMBERS = ("thesis", "projected")


def wavenumber(p: CraftParams, omega_i):
    """Deep-water wave number k = ω_i²/G (from V-5, V-6)."""
    return np.asarray(omega_i) ** 2 / p.g_ft_s2


def celerity(p: CraftParams, omega_i):
    """Wave celerity C = G/ω_i (V-5)."""
    return p.g_ft_s2 / np.asarray(omega_i)


def wavelength(p: CraftParams, omega_i):
    """Wavelength λ = 2π G/ω_i² (V-6)."""
    return 2 * np.pi * p.g_ft_s2 / np.asarray(omega_i) ** 2


def encounter_frequency(p: CraftParams, omega_i, speed_kts, heading_deg):
    """ω_e = ω_i − ω_i² V cos β / G (V-8); negative when the craft overruns following waves."""
    omega_i = np.asarray(omega_i, dtype=float)
    return omega_i - omega_i**2 * _fps(speed_kts) * cos_heading(heading_deg) / p.g_ft_s2


def _fps(speed_kts):
    return FPS_PER_KNOT * np.asarray(speed_kts, dtype=float)


def cos_heading(heading_deg):
    """cos β, with the rounding of cos 90° (6e-17) taken as the exact zero it stands for."""
    c = np.cos(np.radians(np.asarray(heading_deg, dtype=float)))
    return np.where(np.abs(c) < 1e-12, 0.0, c)


def following_extremes(p: CraftParams, speed_kts, heading_deg=0.0):
    """(ω_i at ω_e,max, ω_e,max, ω_i where ω_e = 0) in following seas: G/(2Vc), G/(4Vc), G/(Vc)
    with Vc = V cos β (V-21 … V-23)."""
    vc = _fps(speed_kts) * cos_heading(heading_deg)
    g = p.g_ft_s2
    with np.errstate(divide="ignore"):                 # no turning point where cos β = 0: inf
        return g / (2 * vc), g / (4 * vc), g / vc


def incident_frequencies(p: CraftParams, omega_e, speed_kts, heading_deg):
    """Every ω_i > 0 with encounter frequency ``omega_e``, as an array with a last axis of 2 branches.

    Branch 0 is the lower ω_i, branch 1 the higher; a branch that does not exist is NaN.  Where
    cos β ≤ 0 (ahead and cross seas) only branch 0 exists.  In following seas both exist for
    0 < ω_e < G/(4 V cos β); for ω_e ≤ 0 only branch 1 (ω_i ≥ G/(V cos β), the craft overrunning).
    """
    omega_e, speed, heading = np.broadcast_arrays(np.asarray(omega_e, dtype=float),
                                                  np.asarray(speed_kts, dtype=float),
                                                  np.asarray(heading_deg, dtype=float))
    a = _fps(speed) * cos_heading(heading) / p.g_ft_s2       # ω_e = ω_i − a ω_i²
    disc = 1 - 4 * a * omega_e
    out = np.full(omega_e.shape + (2,), np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        root = np.sqrt(disc)
        low = np.where(a == 0, omega_e, 2 * omega_e / (1 + root))           # stable form of (1 − √d)/(2a)
        high = (1 + root) / (2 * a)
    single = a <= 0
    out[..., 0] = np.where(single, np.where(low > 0, low, np.nan),
                           np.where((disc >= 0) & (omega_e > 0), low, np.nan))
    out[..., 1] = np.where(~single & (disc >= 0), high, np.nan)
    return out


def check_hull_wavenumber(hull_wavenumber: str) -> None:
    if hull_wavenumber not in HULL_WAVENUMBERS:
        raise ValueError(f"hull_wavenumber={hull_wavenumber!r}: valid are {', '.join(map(repr, HULL_WAVENUMBERS))}")


def hull_wavenumber_of(p: CraftParams, omega_i, heading_deg, hull_wavenumber: str = "thesis"):
    """The wave number k_x the hull sees along its length (see the module docstring)."""
    check_hull_wavenumber(hull_wavenumber)
    k = wavenumber(p, omega_i)
    return k if hull_wavenumber == "thesis" else -k * cos_heading(heading_deg)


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
    bow and stern seal contact (our extension, linearised at ``op``; the thesis's B has buoyancy only).

    The seal draft grows by η at the seal, η̂ = e^{±j k_x L/2} at bow and stern; the forces follow from
    (II-20 … II-23, II-36, II-37) as in (III-22 … III-30, III-42 … III-50).
    """
    from .forces import arms, end_drafts
    fwd, aft = arms(p)
    k = p.seal_contact_factor
    bow, stern = end_drafts(p, op.draft_ft, op.theta_rad)
    x1, x2 = k * bow, k * stern
    h1, h2 = -op.pbbar_lbf_ft2 * p.width_ft * x1, -p.sealp_lbf_ft2 * p.width_ft * x2
    eta_bow, eta_stern = np.exp(1j * np.asarray(kx) * p.length_ft / 2), np.exp(-1j * np.asarray(kx) * p.length_ft / 2)
    dh1 = -op.pbbar_lbf_ft2 * p.width_ft * k * eta_bow
    dh2 = -p.sealp_lbf_ft2 * p.width_ft * k * eta_stern
    dp1 = -(fwd - x1 / 2) * dh1 + h1 * k * eta_bow / 2
    dp2 = (aft + x2 / 2) * dh2 + h2 * k * eta_stern / 2
    return dh1 + dh2, dp1 + dp2
