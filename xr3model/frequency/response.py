"""Frequency response of the linear model to regular waves (ch. V.A, V.D; V-1 … V-4, V-18 … V-20).

:func:`frequency_response` evaluates G(jω_e) = (jω_e I − A)⁻¹ B(ω) (V-20) over every heading, speed
and frequency at once: one trim and linearisation per speed, then the modal form
(jω_e I − A)⁻¹ = V (jω_e I − Λ)⁻¹ V⁻¹, so each point costs two 5-vector products instead of a
5 × 5 solve.  python-control's ``frequency_response`` evaluates a fixed B; here B changes with the
incident frequency and the heading, which is why this is written by hand (and held against
``control.frequency_response`` in the tests and the benchmark).  A speed whose eigenvector matrix is
ill-conditioned (cond > 1e8, near a defective A) falls back to batched ``numpy.linalg.solve``.

Complex amplitudes use f(t) = Im(f̂ e^{jω_e t}) (a wave-forcing sine has amplitude 1, a cosine j).
Heave and P̄_b are per unit wave amplitude A, pitch per unit wave slope k A, as the thesis plots them;
each comes with its gain in the thesis's decibels (``<name>_db``, V-3) and its phase unwrapped along
the frequency (``<name>_phase_deg``, V-4).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from xr3model.frequency import forcing
from xr3model.model.linear import OUTPUTS, linearize
from xr3model.model.trim import trim
from xr3model.params import CraftParams
from xr3model.sea import waves
from xr3model.series import db

#: Complex response variables of :func:`frequency_response`.
RESPONSES = ("heave", "heave_rate", "heave_acceleration", "pitch", "pitch_rate", "pitch_acceleration", "pbbar")
_ROWS = [OUTPUTS.index(n) for n in ("z", "theta", "pbbar")]


def _models(p: CraftParams, speeds):
    """Per speed: eigenvalues Λ, output map C V, and V⁻¹ B for the heave force and pitch moment."""
    lam, cv, vinv_b, models = [], [], [], []
    for s in speeds:
        lm = linearize(trim(p.replace(speed_kts=float(s))))
        ev, vec = np.linalg.eig(lm.a)
        models.append(lm)
        if np.linalg.cond(vec) > 1e8:
            lam.append(np.full(5, np.nan + 0j)); cv.append(None); vinv_b.append(None)
            continue
        lam.append(ev)
        cv.append(lm.c[_ROWS] @ vec)
        vinv_b.append(np.linalg.solve(vec, np.hstack([lm.b, np.eye(5)])))     # V⁻¹ [B | I]
    return lam, cv, vinv_b, models


def _outputs(omega_e, fh, fm, lam, cv, vinv_b, lm, extra=None):
    """z, θ, P̄_b amplitudes for one speed, arrays (..., F) in, (..., F, 3) out.  ``fh``, ``fm``: heave
    force and pitch moment; ``extra`` (..., F, 5): any further forcing of ẋ (the cushion's)."""
    if cv is None:                                    # defective eigenbasis: solve directly
        b = np.einsum("...,k->...k", fh, lm.b[:, 0]) + np.einsum("...,k->...k", fm, lm.b[:, 1])
        b = b if extra is None else b + extra
        m = 1j * omega_e[..., None, None] * np.eye(5) - lm.a
        return np.einsum("ok,...k->...o", lm.c[_ROWS], np.linalg.solve(m, b[..., None])[..., 0])
    q = fh[..., None] * vinv_b[:, 0]                  # modal coordinates, built in place
    q += fm[..., None] * vinv_b[:, 1]
    if extra is not None:
        q += extra @ vinv_b[:, 2:].T
    q /= 1j * omega_e[..., None] - lam
    return q @ cv.T                                   # matmul: a third quicker than the same einsum


def _amplitudes(models, we, wi, kx, wave_forcing: str):
    """z, θ, P̄_b per unit wave amplitude on ``we``'s shape (heading, speed, frequency), for the per-speed
    ``models`` of :func:`_models`, the incident frequency ``wi`` and the hull wave number ``kx`` (both broadcast
    to ``we``'s shape): each speed's linear model asks the forcing layer once for every load of ``wave_forcing``
    (``forcing.forcing_parts``).  P̄_b is C x plus the pressure's direct response to the wave in the cushion
    (``forcing.pressure_feedthrough``)."""
    shape = we.shape
    z, theta, pbbar = (np.empty(shape, dtype=complex) for _ in range(3))
    for j, parts in enumerate(zip(*models)):
        kx_j, wi_j = np.broadcast_to(kx, shape)[:, j], np.broadcast_to(wi, shape)[:, j]
        fh, fm, extra = forcing.forcing_parts(parts[-1], kx_j, wave_forcing, omega_i=wi_j)
        y = _outputs(we[:, j], np.broadcast_to(fh, kx_j.shape), np.broadcast_to(fm, kx_j.shape), *parts,
                     extra=None if extra is None else np.broadcast_to(extra, kx_j.shape + (5,)))
        z[:, j], theta[:, j], pbbar[:, j] = y[..., 0], y[..., 1], y[..., 2]
        pbbar[:, j] += forcing.pressure_feedthrough(parts[-1], kx_j, wave_forcing)
    return z, theta, pbbar


def frequency_response(p: CraftParams, *, omega_e=None, omega_i=None, speed_kts, heading_deg,
                       hull_wavenumber: str = "thesis", seal_forcing: bool = False,
                       wave_forcing: str | None = None) -> xr.Dataset:
    """Wave response over dims (heading_deg, speed_kts, omega_e | omega_i).

    Give exactly one of ``omega_e`` (accepted only where the encounter map is one-to-one, cos β ≤ 0)
    or ``omega_i`` (any heading; in following seas ω_e is computed and may be negative).  Coordinates:
    both frequencies, wavelength, L/λ and, for ``omega_i``, the encounter branch.  ``seal_forcing``
    adds the wave's action on the seal contact (``forcing.seal_forcing``), which the thesis's B omits
    and the non-linear model in waves has.  ``wave_forcing`` names any of ``waves.WAVE_FORCINGS``
    (``"thesis"``, ``"seals"``, ``"cushion"``: the wave inside the cushion, ``"relative"``); it replaces
    ``seal_forcing`` (True is ``"seals"``).
    """
    waves.check_hull_wavenumber(hull_wavenumber)
    if wave_forcing is None:
        wave_forcing = "seals" if seal_forcing else "thesis"
    elif seal_forcing:
        raise ValueError("give seal_forcing or wave_forcing, not both")
    waves.check_wave_forcing(wave_forcing)
    if (omega_e is None) == (omega_i is None):
        raise ValueError("give exactly one of omega_e or omega_i")
    heading = np.atleast_1d(np.asarray(heading_deg, dtype=float))
    speed = np.atleast_1d(np.asarray(speed_kts, dtype=float))
    for s in speed:
        p.replace(speed_kts=float(s))                 # validates each speed
    given_name, given = ("omega_e", omega_e) if omega_e is not None else ("omega_i", omega_i)
    given = np.atleast_1d(np.asarray(given, dtype=float))
    if given.ndim != 1 or not np.all(np.isfinite(given)) or np.any(given <= 0):
        raise ValueError(f"{given_name} must be a 1-D array of finite frequencies > 0 rad/s")
    shape = (len(heading), len(speed), len(given))
    h, s, f = heading[:, None, None], speed[None, :, None], given[None, None, :]    # broadcast, not meshed
    if omega_e is not None:
        if np.any(waves.cos_heading(heading) > 0):
            bad = heading[waves.cos_heading(heading) > 0][0]
            raise ValueError(f"omega_e is one-to-one only where cos(heading) <= 0 (90 to 270 deg); "
                             f"heading_deg={bad:g} has following-sea branches: give omega_i instead")
        wi, we = waves.incident_frequencies(p, f, s, h)[..., 0], np.broadcast_to(f, shape)
    else:
        wi, we = f, waves.encounter_frequency(p, f, s, h)
    k = waves.wavenumber(p, wi)
    kx = waves.hull_wavenumber_of(p, wi, h, hull_wavenumber)
    z, theta, pbbar = _amplitudes(_models(p, speed), np.broadcast_to(we, shape), wi, kx, wave_forcing)
    data = {"heave": z, "pitch": theta / k, "pbbar": pbbar}
    del theta
    gain = {name: db(x) for name, x in data.items()}               # as the thesis plots them (V-3, V-4)
    phase = {name: _phase_deg(x) for name, x in data.items()}
    # rates and accelerations: (jω_e)^n times the displacement, so n·10 log10|ω_e| on its gain and a constant
    # on its phase along every row where ω_e keeps its sign
    factor, log_w = {1: 1j * we, 2: -we**2}, 10 * np.log10(np.abs(we))        # (jω_e)^n, 10 log10|ω_e|
    steady = np.all(we > 0, axis=-1) | np.all(we < 0, axis=-1)
    for base in ("heave", "pitch"):
        for n, name in ((1, f"{base}_rate"), (2, f"{base}_acceleration")):
            data[name] = factor[n] * data[base]
            gain[name] = gain[base] + n * log_w
            phase[name] = _phase_times_jw(phase[base], data[base], data[name], steady)
    del factor, log_w
    dims = ("heading_deg", "speed_kts", given_name)
    lam = waves.wavelength(p, wi)
    full = lambda a: np.broadcast_to(a, shape)        # a coordinate constant along some axes: no copy
    coords = {"heading_deg": heading, "speed_kts": speed, given_name: given,
              "omega_e" if omega_i is not None else "omega_i": (dims, full(we if omega_i is not None else wi)),
              "wavelength_ft": (dims, full(lam)), "l_over_lambda": (dims, full(p.length_ft / lam))}
    if omega_i is not None:
        coords["encounter_branch"] = (dims, full(encounter_branch(p, wi, s, h)))
    ds = xr.Dataset({name: (dims, data[name]) for name in RESPONSES}, coords=coords)
    for name in RESPONSES:
        ds[f"{name}_db"] = (dims, gain[name])
        ds[f"{name}_phase_deg"] = (dims, phase[name])
    return ds


def _unwrap(phase: np.ndarray) -> np.ndarray:
    """``numpy.unwrap`` along the last axis, value for value, computing the 2π corrections only where
    a step exceeds π (a handful of points among a million) instead of over the whole array."""
    dd = np.diff(phase, axis=-1)
    jumps = np.nonzero(np.abs(dd) >= np.pi)
    correct = np.zeros_like(dd)
    d = dd[jumps]
    dmod = np.mod(d + np.pi, 2 * np.pi) - np.pi
    dmod[(dmod == -np.pi) & (d > 0)] = np.pi
    correct[jumps] = dmod - d
    out = phase.copy()
    out[..., 1:] += np.cumsum(correct, axis=-1)
    return out


def _phase_deg(x: np.ndarray) -> np.ndarray:
    """Phase of x in degrees, unwrapped along the last axis (:func:`phase_deg` on a numpy array)."""
    out = _unwrap(np.angle(x))
    np.degrees(out, out=out)
    return out


def _phase_times_jw(phase_of_x: np.ndarray, x: np.ndarray, y: np.ndarray, steady: np.ndarray) -> np.ndarray:
    """:func:`_phase_deg` of y = (jω_e)^n x from x's: where ω_e keeps its sign along a row (``steady``) the
    factor turns every point by the same angle, so the unwrapped phases differ by the first point's (to
    rounding); a row where ω_e changes sign (a following sea, overrun) is unwrapped afresh."""
    out = phase_of_x + np.degrees(np.angle(y[..., :1]) - np.angle(x[..., :1]))
    if not steady.all():
        out[~steady] = _phase_deg(y[~steady])
    return out


def encounter_branch(p: CraftParams, omega_i, speed_kts, heading_deg):
    """0 where ω_e rises with ω_i, 1 where it falls but stays positive (G/2Vc < ω_i < G/Vc), 2 where
    the craft overruns the waves (ω_i > G/Vc, ω_e < 0); always 0 when cos β ≤ 0."""
    peak, _, zero = waves.following_extremes(p, speed_kts, heading_deg)
    following = waves.cos_heading(heading_deg) > 0
    branch = np.where(omega_i > peak, 1, 0) + np.where(omega_i > zero, 1, 0)
    return np.where(following, branch, 0).astype(np.int8)


def phase_deg(x, dim: str):
    """Phase angle (V-4) in degrees, unwrapped along ``dim``."""
    return xr.apply_ufunc(lambda a: np.degrees(np.unwrap(np.angle(a), axis=-1)), x,
                          input_core_dims=[[dim]], output_core_dims=[[dim]])


def fig16_system(lm, omega_e: float, hbuoyw: float, pbuoyw: float):
    """The thesis's wave-forced system (Fig 16, V-17): the 9-state A of Fig 4 with a 10th dummy state
    x10 = (PBUOYW/I_yy) cos(ω_e t), driven by the single input sin(ω_e t).

    B = (0, HBUOYW/M, 0, 0, X_cg HBUOYW/I_yy, 0, 0, 0, 0, −ω_e PBUOYW/I_yy); x10 feeds ω̇ (A[4, 9] = 1).
    Returns (A10, B10) for one frequency; its response G = (jω_e I − A10)⁻¹ B10 (V-18) must equal the
    direct complex-amplitude form of :func:`frequency_response`.
    """
    p = lm.op.params
    a10 = np.zeros((10, 10))
    a10[:9, :9] = lm.a_thesis
    a10[4, 9] = 1.0
    b10 = np.zeros(10)
    b10[1] = hbuoyw / p.mass_slug
    b10[4] = p.xcg_ft * hbuoyw / p.iyy_slug_ft2
    b10[9] = -omega_e * pbuoyw / p.iyy_slug_ft2
    return a10, b10


def amplitudes(p: CraftParams, omega_i, speed_kts, heading_deg, *, hull_wavenumber: str = "thesis",
               wave_forcings=("thesis",)) -> dict:
    """The complex amplitudes behind :func:`frequency_response`, without the dataset: for each of
    ``wave_forcings``, arrays (heading, speed, ω_i) of z (ft), θ (rad) and P̄_b (lbf ft-2) per unit wave
    amplitude, from one trim and linearisation per speed shared by the forcings.  Returns
    ``{"omega_e": ω_e, "models": [LinearModel per speed], forcing: (z, θ, P̄_b), ...}``."""
    waves.check_hull_wavenumber(hull_wavenumber)
    heading = np.atleast_1d(np.asarray(heading_deg, dtype=float))
    speed = np.atleast_1d(np.asarray(speed_kts, dtype=float))
    wi = np.atleast_1d(np.asarray(omega_i, dtype=float))
    if wi.ndim != 1 or not np.all(np.isfinite(wi)) or np.any(wi <= 0):
        raise ValueError("omega_i must be a 1-D array of finite frequencies > 0 rad/s")
    for name in wave_forcings:
        waves.check_wave_forcing(name)
    shape = (len(heading), len(speed), len(wi))
    h, s, f = heading[:, None, None], speed[None, :, None], wi[None, None, :]
    we = np.broadcast_to(waves.encounter_frequency(p, f, s, h), shape)
    kx = np.broadcast_to(waves.hull_wavenumber_of(p, f, h, hull_wavenumber), (len(heading), 1, len(wi)))[:, 0]
    models = _models(p, speed)
    out = {"omega_e": we, "models": models[-1]}
    for name in wave_forcings:
        out[name] = _amplitudes(models, we, f, kx[:, None, :], name)
    return out
