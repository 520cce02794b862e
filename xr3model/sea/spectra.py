"""Wave spectra and the statistics of a linear response in an irregular sea (our extension of ch. V–VI).

Spectra are one-sided, in rad/s, S(ω) with m0 = ∫ S dω = H_s²/16:

* ``"ittc"`` — the ITTC two-parameter (Bretschneider, Pierson–Moskowitz form) spectrum,
  S(ω) = (5/16) H_s² ω_p⁴ ω⁻⁵ exp(−(5/4)(ω_p/ω)⁴) (15th ITTC 1978; DNV-RP-C205 (2010) eq. 3.5.5.1);
* ``"jonswap"`` — S_PM γ^exp(−(ω − ω_p)²/(2 σ² ω_p²)), σ = 0.07 below ω_p and 0.09 above
  (Hasselmann et al. 1973; DNV-RP-C205 eq. 3.5.5.2), normalised to m0 = H_s²/16 exactly (DNV's
  A_γ = 1 − 0.287 ln γ is the approximation of that factor, held against it in the tests).

A sea is valid when its average steepness S_p = 2π H_s/(g T_p²) is below the breaking limit of
DNV-RP-C205 §3.5.5.4 (1/15 for T_p ≤ 8 s, 1/25 for T_p ≥ 15 s, linear between) and, for JONSWAP,
1 ≤ γ ≤ 7.  Where γ is not measured, :func:`dnv_gamma` gives DNV-RP-C205 §3.5.5.5's from T_p/√H_s.

Responses: a transfer function H(ω_i) per unit wave amplitude, computed over the incident frequency,
gives the response spectrum H² S per unit ω_i, and every moment is taken there,
m_n = ∫ |ω_e(ω_i)|ⁿ |H|² S dω_i — the following-sea map ω_i → ω_e (many-to-one, with the integrable
singularity of |dω_e/dω_i|⁻¹ at ω_i = G/(2V cos β)) needs no special case.  :func:`encounter_spectrum`
gives the spectrum over |ω_e| that a record would show, for figures: the branches folded and the
Jacobian applied.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy import integrate, special

from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.sea import waves

SPECTRA = ("jonswap", "ittc")
#: Metres per foot (DNV's T_p/√H_s is in s/√m).
FT_M = 0.3048
#: JONSWAP peak widths below and above the peak (Hasselmann et al. 1973).
SIGMA_LOW, SIGMA_HIGH = 0.07, 0.09


def check_sea(spectrum: str, hs_ft: float, tp_s: float, gamma: float, g_ft_s2: float = 32.0) -> None:
    """ValueError naming the parameter unless the sea is one the spectrum describes (module docstring)."""
    if spectrum not in SPECTRA:
        raise ValueError(f"spectrum={spectrum!r}: valid are {', '.join(map(repr, SPECTRA))}")
    if not (np.isfinite(hs_ft) and hs_ft > 0):
        raise ValueError(f"hs_ft={hs_ft!r} must be > 0 ft")
    if not (np.isfinite(tp_s) and tp_s > 0):
        raise ValueError(f"tp_s={tp_s!r} must be > 0 s")
    limit = steepness_limit(tp_s)
    steep = steepness(hs_ft, tp_s, g_ft_s2)
    if steep > limit:
        shortest = np.sqrt(2 * np.pi * hs_ft / (g_ft_s2 * limit))
        raise ValueError(f"tp_s={tp_s!r} is outside the {spectrum} spectrum's validity for hs_ft={hs_ft:g}: its steepness "
                         f"2 pi Hs/(g Tp^2) = {steep:.3g} exceeds the breaking limit {limit:.3g} (DNV-RP-C205 3.5.5.4); "
                         f"valid is tp_s >= {shortest:.3g} s")
    if spectrum == "jonswap" and not (np.isfinite(gamma) and 1.0 <= gamma <= 7.0):
        raise ValueError(f"jonswap_gamma={gamma!r} is out of range: valid is [1, 7] (DNV-RP-C205 3.5.5.5)")


def steepness(hs_ft, tp_s, g_ft_s2: float = 32.0):
    """Average wave steepness S_p = 2π H_s / (g T_p²)."""
    return 2 * np.pi * np.asarray(hs_ft) / (g_ft_s2 * np.asarray(tp_s) ** 2)


def steepness_limit(tp_s):
    """The breaking limit of S_p: 1/15 for T_p ≤ 8 s, 1/25 for T_p ≥ 15 s, linear between (DNV-RP-C205 §3.5.5.4)."""
    return np.interp(tp_s, [8.0, 15.0], [1 / 15, 1 / 25])


def pierson_moskowitz(omega, hs_ft, tp_s):
    """The ITTC two-parameter (Bretschneider) spectrum S(ω) in ft² s (module docstring)."""
    w = np.asarray(omega, dtype=float)
    wp = 2 * np.pi / tp_s
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        s = (5 / 16) * hs_ft**2 * wp**4 * w**-5.0 * np.exp(-1.25 * (wp / w) ** 4)
    return np.where(w > 0, s, 0.0)


def _peak_enhancement(u, gamma):
    """γ^exp(−(u − 1)²/(2σ²)) at u = ω/ω_p."""
    sigma = np.where(u <= 1.0, SIGMA_LOW, SIGMA_HIGH)
    return gamma ** np.exp(-((u - 1.0) ** 2) / (2 * sigma**2))


@lru_cache(maxsize=64)
def jonswap_normalisation(gamma: float) -> float:
    """The exact factor that keeps m0 = H_s²/16: 1 / ∫ S_PM γ^… dω over ∫ S_PM dω (a quadrature in ω/ω_p)."""
    shape = lambda u: (5 / 16) * u**-5.0 * np.exp(-1.25 * u**-4.0) * _peak_enhancement(u, gamma)
    total = sum(integrate.quad(shape, a, b, limit=200, epsabs=0, epsrel=1e-12)[0]
                for a, b in ((0.05, 0.8), (0.8, 1.0), (1.0, 1.3), (1.3, 5.0), (5.0, np.inf)))
    return 1.0 / (16 * total)


def dnv_gamma(hs_ft, tp_s):
    """The JONSWAP peak enhancement DNV-RP-C205 (2010) §3.5.5.5 advises where none is measured, from
    ψ = T_p/√H_s (s/√m): 5 for ψ ≤ 3.6, exp(5.75 − 1.15 ψ) between, 1 for ψ ≥ 5 — a steep, young sea peaked,
    a long low one as broad as Pierson–Moskowitz's (the trial sea, 0.375 ft at 2.856 s: ψ = 8.45, γ = 1)."""
    psi = np.asarray(tp_s, dtype=float) / np.sqrt(np.asarray(hs_ft, dtype=float) * FT_M)
    return np.where(psi <= 3.6, 5.0, np.where(psi >= 5.0, 1.0, np.exp(5.75 - 1.15 * psi)))


def dnv_normalisation(gamma):
    """DNV-RP-C205's approximation of the JONSWAP normalising factor, A_γ = 1 − 0.287 ln γ (eq. 3.5.5.2)."""
    return 1 - 0.287 * np.log(gamma)


def jonswap(omega, hs_ft, tp_s, gamma: float = 3.3):
    """The JONSWAP spectrum S(ω) in ft² s, normalised to m0 = H_s²/16 (module docstring)."""
    w = np.asarray(omega, dtype=float)
    u = w * tp_s / (2 * np.pi)
    return jonswap_normalisation(float(gamma)) * pierson_moskowitz(w, hs_ft, tp_s) * _peak_enhancement(u, gamma)


def spectrum(name: str, omega, hs_ft: float, tp_s: float, gamma: float = 3.3):
    """S(ω) of the named spectrum (``SPECTRA``)."""
    if name == "ittc":
        return pierson_moskowitz(omega, hs_ft, tp_s)
    if name == "jonswap":
        return jonswap(omega, hs_ft, tp_s, gamma)
    raise ValueError(f"spectrum={name!r}: valid are {', '.join(map(repr, SPECTRA))}")


def ittc_moment(n: float, hs_ft: float, tp_s: float) -> float:
    """Closed-form moment m_n = ∫ ωⁿ S dω of the ITTC spectrum, (H_s²/16) ω_p^n (5/4)^(n/4) Γ(1 − n/4), n < 4."""
    return hs_ft**2 / 16 * (2 * np.pi / tp_s) ** n * 1.25 ** (n / 4) * special.gamma(1 - n / 4)


# --- response statistics over the incident frequency ------------------------------------------------
def moment(omega_i, response_spectrum, omega_e=None, n: int = 0, axis: int = -1):
    """m_n = ∫ |ω_e|ⁿ S_x(ω_i) dω_i by the trapezoidal rule over the incident-frequency grid (``omega_e``
    needed for n > 0: the moments of a record are in the encounter frequency, taken over ω_i)."""
    weight = 1.0 if n == 0 else np.abs(omega_e) ** n
    return np.trapezoid(weight * response_spectrum, omega_i, axis=axis)


def encounter_spectrum(p: CraftParams, omega_i, response_spectrum, speed_kts, heading_deg, omega_e_grid):
    """The response spectrum over |ω_e| (what a record shows) at ``omega_e_grid`` (> 0): every incident
    frequency with ω_e = ±ω (``waves.incident_frequencies``), S_x(ω_i)/|dω_e/dω_i| summed over them.

    ``response_spectrum`` is tabulated on the 1-D ``omega_i`` and interpolated (in log ω_i, linearly in
    S); a grid fine enough for the moments is fine enough here.  Near ω_e,max of following seas the
    Jacobian's singularity is integrable and the folded spectrum is large but finite between grid points."""
    w = np.asarray(omega_e_grid, dtype=float)
    a = waves.cos_heading(heading_deg) * FPS_PER_KNOT * speed_kts / p.g_ft_s2   # ω_e = ω_i − a ω_i²
    total = np.zeros_like(w)
    logw, sx = np.log(np.asarray(omega_i, dtype=float)), np.asarray(response_spectrum, dtype=float)
    for sign in (1.0, -1.0):
        branches = waves.incident_frequencies(p, sign * w, speed_kts, heading_deg)
        for b in range(branches.shape[-1]):
            wi = branches[..., b]
            ok = np.isfinite(wi) & (wi >= omega_i[0]) & (wi <= omega_i[-1])
            jac = np.abs(1 - 2 * a * np.where(ok, wi, 1.0))
            s = np.interp(np.log(np.where(ok, wi, 1.0)), logw, sx)
            total += np.where(ok & (jac > 0), s / np.where(jac > 0, jac, 1.0), 0.0)
    return total


def rice_rate(m0, m2, level):
    """Rate of down-crossings (or up-crossings) of ``level`` below (above) the mean of a stationary
    Gaussian process with spectral moments m0, m2 (Rice 1944): ν = (1/2π) √(m2/m0) exp(−level²/(2 m0))."""
    return np.sqrt(m2 / m0) / (2 * np.pi) * np.exp(-np.asarray(level) ** 2 / (2 * m0))


def exceedance_fraction(m0, level):
    """Fraction of time a zero-mean Gaussian process of variance m0 lies below −level: Φ(−level/√m0)."""
    return special.ndtr(-np.asarray(level) / np.sqrt(m0))


def sampling_std_of_mean_square(amplitudes, omega_e, duration_s):
    """Standard deviation, over the random phases, of the mean square over a record of ``duration_s``
    of x(t) = Σ c_n cos(ω_n t + φ_n) with independent uniform phases (exact for the finite set):

    Var = Σ_n (c_n²/2)² |I(2ω_n)|²/2 + Σ_{n<m} c_n² c_m² (|I(ω_n − ω_m)|² + |I(ω_n + ω_m)|²)/2,

    with I(Ω) = sinc(ΩT/2) the record's mean of e^{jΩt}.  ``amplitudes``, ``omega_e``: the response's
    component amplitudes and their encounter frequencies (the sign of ω_e is immaterial)."""
    c2 = np.asarray(amplitudes, dtype=float) ** 2
    w = np.abs(np.asarray(omega_e, dtype=float))
    sinc2 = lambda om: np.sinc(om * duration_s / (2 * np.pi)) ** 2
    diff, summ = w[:, None] - w[None, :], w[:, None] + w[None, :]
    pair = np.outer(c2, c2) * (sinc2(diff) + sinc2(summ)) / 2
    var = np.sum(np.triu(pair, 1)) + np.sum((c2 / 2) ** 2 * sinc2(2 * w) / 2)
    return float(np.sqrt(var))


def gaussian_sampling_std_of_mean_square(omega_e_grid, encounter_spectrum_values, duration_s):
    """The same for a Gaussian process of one-sided spectrum S_e(ω) over a long record:
    Var ≈ (2π/T) ∫ S_e² dω (Bendat and Piersol, Random Data, 4th ed., §8.2)."""
    return float(np.sqrt(2 * np.pi / duration_s * np.trapezoid(np.asarray(encounter_spectrum_values) ** 2,
                                                                omega_e_grid)))
