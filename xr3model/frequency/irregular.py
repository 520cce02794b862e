"""Motions, seal gapping and habitability of the XR-3 in irregular seas, from the linear model (our
extension of ch. V–VII).

:func:`transfer_functions` gives, per unit wave amplitude over the incident frequency, the complex
responses a seakeeping assessment needs — heave, pitch, P̄_b, the vertical acceleration at bow, C.G.
and stern, a(x) = (jω_e)² (z − (x − X_cg) θ) (z and a positive down), and the bow seal's relative
immersion r = z − (L/2 − X_cg) θ + η(L/2) (the wave at the seal raises it; ``forcing.bow_elevation``)
— for every wave forcing of ``waves.WAVE_FORCINGS``; and the seal's immersion r_s, the same with the wave
averaged over one contact length X = k r0 (II-20, the trim's) about the seal's station,
η(L/2) sinc(k_x X/2) (``waves.section_mean``).  :func:`statistics` integrates them against a
wave spectrum over ω_i (``spectra.py``): RMS and significant (4σ, double amplitude) values; the
ISO 2631-1 weighted accelerations with the weighting at the encounter frequency |ω_e|/2π
(``habitability.py``); and for the bow seal, whose trim immersion r0 is about 0.5 ft, the fraction of
time gapped Φ(−r0/σ_r), the probability that a cycle gaps, exp(−r0²/2σ_r²) (the Rayleigh law of the cycle
amplitudes of a narrow-band process; the rate over the zero-crossing rate), and the rate of gapping events
by Rice's formula, down-crossings of −r0, (1/2π)(σ_ṙ/σ_r) exp(−r0²/2σ_r²), of the seal's immersion r_s.

Why r_s for the rate: the point wave at the bow enters r with its full high-frequency tail, and ahead
ω_e² S(ω_i) falls only like 1/ω_i (ω_e ≈ V ω_i²/g, S ∝ ω_i⁻⁵), so σ_ṙ of the point immersion grows like the
logarithm of the frequency cut-off and the point rate with it (``gap_rate_point_per_s``, kept beside it
and labelled so: in the trial sea, 15 kt ahead, 5 ft² fin, 9.3e-4, 1.03e-3 and 1.17e-3 per second at
cut-offs of 12, 24 and 80 rad/s, +11 % per doubling; following, +27 %).  A seal in contact over X does
not follow a wave shorter than X; averaged over X its wave falls off as 1/(k_x X) and σ_ṙ of r_s
converges (8.24e-4, 8.26e-4, 8.26e-4 per second; +0.2 % and +0.6 % per doubling).  The window is centred
on the seal's station so that the long waves, which carry σ_r, keep their phase: σ_r of r_s is that of r
to 0.4 %, and the fraction and the per-cycle probability, which converge already (σ_r only), stay those
of the point immersion, the seal of the linear and the non-linear models.  (Averaged over the contact as
it lies, aft of the bow, the wave's phase centre moves X/2 aft: σ_r falls 4 % and the gapped fraction by
0.57 at γ 3.3 — a different station, not a question of convergence.)
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from xr3model.frequency import forcing, habitability
from xr3model.frequency.response import amplitudes
from xr3model.model import forces
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.sea import spectra, waves

LOCATIONS = ("bow", "cg", "stern")


def location_x(p: CraftParams) -> dict[str, float]:
    """Stations (ft forward of the geometric centre) of bow, C.G. and stern."""
    return {"bow": p.length_ft / 2, "cg": p.xcg_ft, "stern": -p.length_ft / 2}


def seal_contact_ft(p: CraftParams) -> float:
    """The bow seal's contact length at trim, X = k L_d1 (II-20): the seal contact factor times the trim's
    bow-seal immersion."""
    op = trim(p)
    return float(p.seal_contact_factor * forces.end_drafts(p, op.draft_ft, op.theta_rad)[0])


def transfer_functions(p: CraftParams, omega_i, speed_kts, heading_deg, *, hull_wavenumber: str = "projected",
                       wave_forcings=waves.WAVE_FORCINGS, seal_contact=None) -> xr.Dataset:
    """Complex responses per unit wave amplitude over (forcing, heading_deg, speed_kts, omega_i)
    (module docstring): ``tf_heave`` (ft/ft), ``tf_pitch`` (rad/ft), ``tf_pbbar`` (lbf ft-2 per ft),
    ``tf_accel`` (ft s-2 per ft, with a location axis), ``tf_bow_immersion`` (ft/ft) and
    ``tf_seal_immersion`` (ft/ft, the wave averaged over ``seal_contact`` ft about the bow station; by
    default the trim's contact, :func:`seal_contact_ft`)."""
    heading = np.atleast_1d(np.asarray(heading_deg, dtype=float))
    speed = np.atleast_1d(np.asarray(speed_kts, dtype=float))
    wi = np.asarray(omega_i, dtype=float)
    amp = amplitudes(p, wi, speed, heading, hull_wavenumber=hull_wavenumber, wave_forcings=wave_forcings)
    we = amp["omega_e"]
    from xr3model.sea.waves import hull_wavenumber_of
    kx = hull_wavenumber_of(p, wi[None, None, :], heading[:, None, None], hull_wavenumber)
    eta_bow = np.broadcast_to(forcing.bow_elevation(p, kx), we.shape)
    contact = seal_contact_ft(p) if seal_contact is None else float(seal_contact)
    eta_seal = np.broadcast_to(waves.section_mean(kx, p.length_ft / 2 - contact / 2, p.length_ft / 2 + contact / 2),
                               we.shape)
    fwd, _ = forces.arms(p)
    z = np.stack([amp[f][0] for f in wave_forcings])
    th = np.stack([amp[f][1] for f in wave_forcings])
    pb = np.stack([amp[f][2] for f in wave_forcings])
    jw2 = (1j * we) ** 2
    accel = np.stack([jw2 * (z - (x - p.xcg_ft) * th) for x in location_x(p).values()], axis=1)
    dims = ("forcing", "heading_deg", "speed_kts", "omega_i")
    return xr.Dataset(
        {"tf_heave": (dims, z), "tf_pitch": (dims, th), "tf_pbbar": (dims, pb),
         "tf_accel": (("forcing", "location") + dims[1:], accel),
         "tf_bow_immersion": (dims, z - fwd * th + eta_bow), "tf_seal_immersion": (dims, z - fwd * th + eta_seal)},
        coords={"forcing": list(wave_forcings), "location": list(LOCATIONS), "heading_deg": heading,
                "speed_kts": speed, "omega_i": wi, "omega_e": (dims[1:], we)})


def _weights(omega_i):
    """Trapezoidal weights over the ω_i grid."""
    w = np.asarray(omega_i, dtype=float)
    d = np.diff(w)
    return np.concatenate([[d[0] / 2], (d[:-1] + d[1:]) / 2, [d[-1] / 2]])


def statistics(tf: xr.Dataset, wave_spectrum, r0_ft: float, g_ft_s2: float, exposure_s: float) -> xr.Dataset:
    """Response statistics of ``tf`` (``transfer_functions``) in a sea of spectrum ``wave_spectrum``
    (a DataArray over omega_i, any further dims such as a sea state broadcast), every moment over ω_i."""
    wt = xr.DataArray(_weights(tf.omega_i.values), dims="omega_i", coords={"omega_i": tf.omega_i})
    s = wave_spectrum * wt
    total = lambda integrand: xr.dot(integrand, s, dim="omega_i")          # ∫ … S dω_i without broadcasting
    m0 = lambda h: total(np.abs(h) ** 2)
    we = tf.omega_e
    f_e = np.abs(we) / (2 * np.pi)
    wk = xr.apply_ufunc(lambda f: np.abs(habitability.weighting("wk", f)) ** 2, f_e)
    wf = xr.apply_ufunc(lambda f: np.abs(habitability.weighting("wf", f)) ** 2, f_e)
    accel2 = np.abs(tf.tf_accel) ** 2
    m0_r = m0(tf.tf_bow_immersion)
    m2_r = total(we**2 * np.abs(tf.tf_bow_immersion) ** 2)
    m0_s = m0(tf.tf_seal_immersion)
    m2_s = total(we**2 * np.abs(tf.tf_seal_immersion) ** 2)
    to_m = habitability.FT_M
    out = xr.Dataset({
        "heave_rms_ft": np.sqrt(m0(tf.tf_heave)),
        "pitch_rms_deg": np.degrees(np.sqrt(m0(tf.tf_pitch))),
        "pbbar_rms_lbf_ft2": np.sqrt(m0(tf.tf_pbbar)),
        "accel_rms_g": np.sqrt(total(accel2)) / g_ft_s2,
        "wk_rms_m_s2": to_m * np.sqrt(total(wk * accel2)),
        "wf_rms_m_s2": to_m * np.sqrt(total(wf * accel2)),
        "bow_immersion_rms_ft": np.sqrt(m0_r),
        "bow_immersion_rate_rms_ft_s": np.sqrt(m2_r),
        "seal_immersion_rms_ft": np.sqrt(m0_s),
        "seal_immersion_rate_rms_ft_s": np.sqrt(m2_s),
    })
    out["heave_sig_ft"] = 4 * out.heave_rms_ft
    out["pitch_sig_deg"] = 4 * out.pitch_rms_deg
    out["msdv_m_s15"] = habitability.msdv(out.wf_rms_m_s2, exposure_s)
    out["msi_pct"] = habitability.msi_percent(out.msdv_m_s15)
    out["gap_time_fraction"] = spectra.exceedance_fraction(m0_r, r0_ft)
    out["gap_rate_per_s"] = spectra.rice_rate(m0_s, m2_s, r0_ft)
    out["gap_rate_point_per_s"] = spectra.rice_rate(m0_r, m2_r, r0_ft)      # grows with the cut-off (module docstring)
    out["gap_cycle_probability"] = np.exp(-(r0_ft**2) / (2 * m0_r))
    return out


def criterion_ratios(stats: xr.Dataset) -> xr.DataArray:
    """Each criterion of ``habitability.CRITERIA`` as the ratio of the response to its limit (> 1 fails)."""
    values = {"pitch": stats.pitch_rms_deg, "accel_bow": stats.accel_rms_g.sel(location="bow", drop=True),
              "accel_cg": stats.accel_rms_g.sel(location="cg", drop=True),
              "comfort": stats.wk_rms_m_s2.sel(location="cg", drop=True),
              "msi": stats.msi_pct.sel(location="cg", drop=True), "gapping": stats.gap_cycle_probability}
    keys = [c.key for c in habitability.CRITERIA]
    return xr.concat([values[c.key] / c.limit for c in habitability.CRITERIA],
                     dim=xr.DataArray(keys, dims="criterion", name="criterion"))


def limiting_sea(ratios: xr.DataArray, hs_dim: str = "sea_hs_ft"):
    """(limiting H_s, criterion) where the first criterion reaches its limit as H_s grows, interpolated in
    log H_s and log ratio between grid values; NaN (and "") where none fails on the grid, and the
    smallest H_s where all fail already there."""
    hs = ratios[hs_dim].values
    r = ratios.transpose(..., "criterion", hs_dim).values
    crossing = np.full(r.shape[:-1], np.nan)                   # (..., criterion)
    with np.errstate(divide="ignore", invalid="ignore"):
        logr = np.log(r)
        for idx in np.ndindex(*r.shape[:-1]):
            y = logr[idx]
            above = np.nonzero(y > 0)[0]
            if not len(above):
                continue
            j = above[0]
            if j == 0:
                crossing[idx] = hs[0]
                continue
            x0, x1 = np.log(hs[j - 1]), np.log(hs[j])
            crossing[idx] = np.exp(x0 + (0 - y[j - 1]) * (x1 - x0) / (y[j] - y[j - 1]))
    limit = np.nanmin(np.where(np.isnan(crossing), np.inf, crossing), axis=-1)
    which = np.argmin(np.where(np.isnan(crossing), np.inf, crossing), axis=-1)
    names = np.asarray(ratios.criterion.values)
    label = np.where(np.isfinite(limit), names[which], "")
    dims = [d for d in ratios.transpose(..., "criterion", hs_dim).dims[:-2]]
    coords = {d: ratios[d] for d in dims}
    return (xr.DataArray(np.where(np.isfinite(limit), limit, np.nan), dims=dims, coords=coords),
            xr.DataArray(label.astype(str), dims=dims, coords=coords))


def gap_fraction_sampling_std(tf_r, wave_spectrum, omega_e, omega_i, r0_ft: float, duration_s: float,
                              dt_s: float = 0.05, nodes: int = 24) -> float:
    """Standard deviation of the fraction of a record of ``duration_s`` spent below −r0 by a stationary
    Gaussian process (the seal's relative immersion): (2/T) ∫₀ᵀ (1 − τ/T) C(τ) dτ with
    C(τ) = P(r(0) < −r0, r(τ) < −r0) − p² = ∫₀^ρ(τ) exp(−h²/(1+u)) / (2π √(1−u²)) du (h = r0/σ; the
    derivative of the bivariate normal orthant probability in its correlation), ρ(τ) from the spectrum."""
    w = _weights(omega_i)
    s = np.abs(tf_r) ** 2 * wave_spectrum * w
    tau = np.arange(0.0, duration_s, dt_s)
    cov = np.cos(np.multiply.outer(tau, omega_e)) @ s
    rho = np.clip(cov / cov[0], -1.0, 1.0 - 1e-12)
    h = r0_ft / np.sqrt(cov[0])
    x, wq = np.polynomial.legendre.leggauss(nodes)
    u = rho[:, None] * (1 + x[None, :]) / 2
    c = rho / 2 * np.sum(wq * np.exp(-h**2 / (1 + u)) / (2 * np.pi * np.sqrt(1 - u**2)), axis=1)
    var = 2 / duration_s * np.trapezoid((1 - tau / duration_s) * c, tau)
    return float(np.sqrt(max(var, 0.0)))
