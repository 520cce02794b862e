"""Regular deep-water waves: dispersion, the encounter map for any heading, the along-hull wave number
(ch. V.B–C, V-5 … V-8, V-21 … V-23).

Heading β follows the thesis: 0° following seas, 90° cross seas, 180° ahead seas.  The encounter map
ω_e = ω_i − ω_i² V cos β / G (V-8) is one-to-one where cos β ≤ 0; in following seas (cos β > 0) it
rises to ω_e,max = G/(4 V cos β) at ω_i = G/(2 V cos β) (V-22, V-23) and turns negative past
ω_i = G/(V cos β), where the craft overruns the waves.  :func:`incident_frequencies` returns every
branch of the inverse and never folds them.

The wave surface along the hull is η(x, t) = A sin(ω_e t + k_x x) (V-9); its forcing of the craft is
in ``forcing.py``.  The thesis takes the along-hull wave number k_x as the full k = ω_i²/G at every
heading (``hull_wavenumber="thesis"``);
``"projected"`` uses the geometric k_x = −k cos β (zero in cross seas, and of opposite sign in following
seas, where the crests overtake the craft from astern).
"""

from __future__ import annotations

import numpy as np

from xr3model.params import FPS_PER_KNOT, CraftParams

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


def frequency_of_wavelength_ratio(p: CraftParams, l_over_lambda):
    """Incident frequency of the wave whose length λ is L/(L/λ): ω_i = (2π G (L/λ) / L)^½ (V-6 inverted)."""
    return np.sqrt(2 * np.pi * p.g_ft_s2 * np.asarray(l_over_lambda, dtype=float) / p.length_ft)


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


def section_mean(kx, lo_ft, hi_ft):
    """Mean of the unit wave e^{j k_x x} over the hull section lo ≤ x ≤ hi (x forward of the geometric
    centre): (e^{j k_x hi} − e^{j k_x lo}) / (j k_x (hi − lo)), equal to 1 at k_x = 0.

    Its imaginary part times A e^{jω_e t} is the section's mean wave height; over the whole hull it is
    sinc(k_x L/2), the integral of (V-12)."""
    kx = np.asarray(kx, dtype=float)
    mid, half = (hi_ft + lo_ft) / 2, (hi_ft - lo_ft) / 2
    return np.exp(1j * kx * mid) * np.sinc(kx * half / np.pi)


def mean_slope(kx, length_ft):
    """Mean wave slope over the hull per unit wave amplitude, (η(L/2) − η(−L/2))/L = 2j sin(k_x L/2)/L."""
    return 2j * np.sin(np.asarray(kx, dtype=float) * length_ft / 2) / length_ft


def check_hull_wavenumber(hull_wavenumber: str) -> None:
    if hull_wavenumber not in HULL_WAVENUMBERS:
        raise ValueError(f"hull_wavenumber={hull_wavenumber!r}: valid are {', '.join(map(repr, HULL_WAVENUMBERS))}")


def hull_wavenumber_of(p: CraftParams, omega_i, heading_deg, hull_wavenumber: str = "thesis"):
    """The wave number k_x the hull sees along its length (see the module docstring)."""
    check_hull_wavenumber(hull_wavenumber)
    k = wavenumber(p, omega_i)
    return k if hull_wavenumber == "thesis" else -k * cos_heading(heading_deg)


def orbital_velocity(p: CraftParams, omega_i, depth_ft):
    """Amplitude of the upward orbital velocity of a deep-water wave of unit amplitude at ``depth_ft`` below the
    calm surface, ω_i e^{−k d} (ft/s per ft; Airy theory).  In the craft's frame the phase is that of the surface
    at the same station: w = ω_i e^{−k d} cos(ω_e t + k_x x) where η = sin(ω_e t + k_x x), since the earth-fixed
    rate of the surface, ω_e − V k_x, is ω_i (V-8) in the projected convention."""
    return np.asarray(omega_i) * np.exp(-wavenumber(p, omega_i) * depth_ft)


def hull_unit_means(p: CraftParams, kx):
    """Per unit wave amplitude, the complex means of e^{j k_x x} over the cushion (−L/2 … L/2), over the hull
    forward (X_cg … L/2) and aft (−L/2 … X_cg) of the C.G., and the mean slope over the hull, as
    ``(cushion, fwd, aft, slope)`` (:func:`section_mean`, :func:`mean_slope`)."""
    half = p.length_ft / 2
    return (section_mean(kx, -half, half), section_mean(kx, p.xcg_ft, half),
            section_mean(kx, -half, p.xcg_ft), mean_slope(kx, p.length_ft))


#: How a wave acts on the craft, each model adding to the one before: "thesis", the thesis's sidewall
#: buoyancy of (V-9 … V-14) alone; "seals", and the wave raising the bow and stern seal contact (the
#: non-linear model's contact model, ``model/contact.py``); "cushion", and the wave inside the cushion (its
#: volume, "wave pumping"); "relative", every load on the relative immersion (``frequency/forcing.py``
#: :func:`state_forcing` writes each out).
WAVE_FORCINGS = ("thesis", "seals", "cushion", "relative")
#: Those the non-linear model of ch. II runs (``contact.hull_terms``): the thesis's own is a linear formula.
NONLINEAR_WAVE_FORCINGS = WAVE_FORCINGS[1:]


def check_wave_forcing(wave_forcing: str, valid: tuple[str, ...] = WAVE_FORCINGS) -> None:
    if wave_forcing not in valid:
        raise ValueError(f"wave_forcing={wave_forcing!r}: valid are {', '.join(map(repr, valid))}")
