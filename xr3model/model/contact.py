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

import functools
from dataclasses import dataclass

import numpy as np

from xr3model.params import CraftParams
from xr3model.sea import waves

#: Hull stations for the wave integrals; 81 put the sampling error of (V-12) below 1e-4 up to k L/2 = 3π.
STATIONS = 81


@dataclass(frozen=True)
class RegularWave:
    """A regular wave of amplitude ``amplitude_ft`` (the thesis's W_vht) and incident frequency
    ``omega_i`` from heading ``heading_deg`` (0 following, 180 ahead).

    ``amplitude_ft``, ``omega_i`` and ``ramp_s`` may also be arrays of one shape: a batch of waves, one
    per run of a batch of states (``ensemble.py``); :meth:`omega_e`, :meth:`kx` and :meth:`elevation`
    then broadcast over that trailing batch axis.  (A batch is not hashable and has no ``==``.)
    ``speed_kts``, for such a batch, is the speed of the craft meeting each wave when the runs differ in
    speed (None: the craft's own ``CraftParams.speed_kts``); it sets the encounter frequency."""

    amplitude_ft: float
    omega_i: float
    heading_deg: float = 180.0
    hull_wavenumber: str = "thesis"
    ramp_s: float = 0.0          # the amplitude grows smoothly from 0 over this time (a gentle start)
    wave_forcing: str = "seals"  # how the wave acts on the hull: one of waves.NONLINEAR_WAVE_FORCINGS (hull_terms)
    speed_kts: float | None = None

    def __post_init__(self):
        a, w, r = (np.asarray(v, dtype=float) for v in (self.amplitude_ft, self.omega_i, self.ramp_s))
        if not np.all(np.isfinite(a) & (a >= 0)):
            raise ValueError(f"amplitude_ft={self.amplitude_ft!r} must be finite and >= 0 ft")
        if not np.all(np.isfinite(w) & (w > 0)):
            raise ValueError(f"omega_i={self.omega_i!r} must be finite and > 0 rad/s")
        waves.check_hull_wavenumber(self.hull_wavenumber)
        if not np.all(np.isfinite(r) & (r >= 0)):
            raise ValueError(f"ramp_s={self.ramp_s!r} must be finite and >= 0 s")
        waves.check_wave_forcing(self.wave_forcing, waves.NONLINEAR_WAVE_FORCINGS)
        v = np.asarray(0.0 if self.speed_kts is None else self.speed_kts, dtype=float)
        if not np.all(np.isfinite(v) & (v >= 0)):
            raise ValueError(f"speed_kts={self.speed_kts!r} must be finite and >= 0 kt (or None: the craft's)")

    def omega_e(self, p: CraftParams):
        """Encounter frequency (rad/s): a float, or an array for a batch of waves."""
        return self._of_craft(p)[0]

    def kx(self, p: CraftParams):
        """Along-hull wave number (1/ft): a float, or an array for a batch of waves."""
        return self._of_craft(p)[1]

    def _of_craft(self, p: CraftParams):
        """(ω_e, k_x) for the craft ``p``, computed once per craft (read-only arrays for a batch): the right-hand
        side of a run asks for them at every evaluation (13 and 3 µs for a batch of 12, 5 % of a batched call)."""
        last = self.__dict__.get("_last")
        if last is not None and last[0] is p:            # the same craft as the call before: no hashing
            return last[1]
        memo = self.__dict__.setdefault("_memo", {})
        found = memo.get(p)
        if found is None:
            found = memo[p] = tuple(_read_only(_float_or_array(v)) for v in (
                waves.encounter_frequency(p, self.omega_i, p.speed_kts if self.speed_kts is None else self.speed_kts,
                                          self.heading_deg),
                waves.hull_wavenumber_of(p, self.omega_i, self.heading_deg, self.hull_wavenumber)))
        self.__dict__["_last"] = (p, found)
        return found

    def elevation(self, p: CraftParams, x_ft, t_s):
        """η(x, t) = A(t) sin(ω_e t + k_x x) (V-9), A(t) rising as a smoothstep over ``ramp_s``, evaluated as
        A sin ω_e t · cos k_x x + A cos ω_e t · sin k_x x.

        ``x_ft`` and ``t_s`` broadcast with the wave's fields: for a batch of N waves, stations of
        shape (S, 1) and times of shape (N,) (each run its own clock) give η of shape (S, N)."""
        cos_kx, sin_kx = self._phases(p, x_ft)
        phase, a = self.omega_e(p) * t_s, self._amplitude(t_s)
        return (a * np.sin(phase)) * cos_kx + (a * np.cos(phase)) * sin_kx

    def _phases(self, p: CraftParams, x_ft):
        """(cos k_x x, sin k_x x), kept for a read-only ``x_ft`` (the hull stations of ``wave_terms``, asked for
        at every evaluation of a run: two sines of S × N angles become two of N)."""
        last = self.__dict__.get("_along")
        if last is not None and last[0] is p and last[1] is x_ft:
            return last[2]
        kx = self.kx(p) * np.asarray(x_ft)
        found = (np.cos(kx), np.sin(kx))
        if isinstance(x_ft, np.ndarray) and not x_ft.flags.writeable:
            self.__dict__["_along"] = (p, x_ft, found)
        return found

    def _amplitude(self, t_s):
        divisor, offset = self._ramp
        s = np.minimum(1.0, t_s / divisor + offset)
        return self.amplitude_ft * s * s * (3 - 2 * s)

    @functools.cached_property
    def _ramp(self):
        """(divisor, offset) of s = min(1, t/divisor + offset): t/ramp, and 1 where there is no ramp (there
        t/1 + 1 ≥ 1), formed once per wave."""
        r = np.asarray(self.ramp_s, dtype=float)
        return np.where(r > 0, r, 1.0), np.where(r > 0, 0.0, 1.0)

    def hull_means(self, p: CraftParams, t_s):
        """(cushion, fwd, aft, slope): the mean wave height over the cushion and over the hull forward
        and aft of the C.G., and the mean slope, at time ``t_s``, in closed form (``waves.section_mean``)."""
        phasor = self._amplitude(t_s) * np.exp(1j * self.omega_e(p) * np.asarray(t_s))
        return tuple((phasor * m).imag for m in waves.hull_unit_means(p, self.kx(p)))

    def vertical_velocity(self, p: CraftParams, x_ft, depth_ft, t_s):
        """Upward velocity of the water (ft/s) at hull station ``x_ft``, ``depth_ft`` below the calm surface:
        the linear deep-water orbital velocity ω_i A e^{−k d} cos(ω_e t + k_x x) (``waves.orbital_velocity``),
        the ramp's own rate left out (it is slow against the wave)."""
        return waves.orbital_velocity(p, self.omega_i, depth_ft) * self._amplitude(t_s) * np.cos(
            self.omega_e(p) * t_s + self.kx(p) * np.asarray(x_ft))


def hull_terms(p: CraftParams, sea, t_s):
    """What the sea adds to the hull in the "cushion" and "relative" forcings, ``(cushion, fwd, aft,
    slope)``: the mean wave height over the cushion (ft; it takes A_b times it from the plenum volume,
    ``forces.pressure``), the mean heights over the hull forward and aft of the C.G. (ft) and the mean
    slope (rad), which raise the sidewall drafts and turn the planing angle in the "relative" model
    (``forces.loads``).  Zeros in calm water and for the "seals" forcing; a sea gives them by its
    ``hull_means(p, t_s)``."""
    wave_forcing = "seals" if sea is None else getattr(sea, "wave_forcing", "seals")
    if wave_forcing == "seals":
        return 0.0, 0.0, 0.0, 0.0
    cushion, fwd, aft, slope = sea.hull_means(p, t_s)
    relative = wave_forcing == "relative"
    return cushion, (fwd if relative else 0.0), (aft if relative else 0.0), (slope if relative else 0.0)


def _float_or_array(v):
    return float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float)


def _read_only(v):
    if isinstance(v, np.ndarray):
        v = v.copy()
        v.setflags(write=False)
    return v


def stations(p: CraftParams) -> np.ndarray:
    return _stations(p.length_ft, p.xcg_ft)[0].copy()


@functools.lru_cache(maxsize=64)
def _stations(length_ft: float, xcg_ft: float):
    """The hull stations and the trapezoid-rule weights (those of ``np.trapezoid``) of ∫ · dx and
    ∫ (x − X_cg) · dx over them, computed once per hull: the right-hand side integrates at every step."""
    x = np.linspace(-length_ft / 2, length_ft / 2, STATIONS)
    w = np.full(STATIONS, x[1] - x[0])
    w[[0, -1]] /= 2
    return x, w, w * (x - xcg_ft)


@functools.lru_cache(maxsize=64)
def _station_column(length_ft: float, xcg_ft: float, batch_ndim: int) -> np.ndarray:
    """The stations ahead of ``batch_ndim`` batch axes, one read-only array per hull and shape (so that a
    wave can keep its phases along them, ``RegularWave._phases``)."""
    x = _stations(length_ft, xcg_ft)[0]
    column = x.reshape(x.shape + (1,) * batch_ndim).copy()
    column.setflags(write=False)
    return column


def _along_hull(weights: np.ndarray, f: np.ndarray):
    """Σ_s weights_s f[s, ...]: a quadrature over the stations (the leading axis) of f."""
    return (weights @ f.reshape(len(weights), -1)).reshape(f.shape[1:])


def local_drafts(p: CraftParams, draft_ft, theta_rad, x_ft):
    """Calm-water keel immersion d(x) = L_d − (x − X_cg) tan θ along the hull."""
    return draft_ft - (np.asarray(x_ft) - p.xcg_ft) * np.tan(theta_rad)


def wave_terms(p: CraftParams, draft_ft, theta_rad, sea: RegularWave | None, t_s):
    """Extra heave force (lbf, down), pitch moment (ft lbf, bow up) and gap area (ft²) from the sea
    (``None``: calm water, where only gaps can arise).

    Returns ``(force, moment, gap_area, eta_bow, eta_stern)``; see the module docstring.  ``draft_ft``,
    ``theta_rad`` (and ``t_s``, and the fields of a batch ``sea``) may be arrays of a batch of states:
    the hull stations then run along a leading axis and every result has the batch's shape.
    """
    _, w, w_arm = _stations(p.length_ft, p.xcg_ft)
    xs = _station_column(p.length_ft, p.xcg_ft, np.broadcast(draft_ft, theta_rad).ndim)
    d = local_drafts(p, draft_ft, theta_rad, xs)
    eta = sea.elevation(p, xs, t_s) if sea is not None else np.zeros_like(d)
    wet = d + eta                                # keel immersion below the local surface
    extra = np.maximum(0.0, wet) - np.maximum(0.0, d)
    if getattr(sea, "wave_forcing", "seals") == "relative":
        extra = np.zeros_like(extra)             # the hull's own buoyancy sees the wave (forces.loads)
    rgw = p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft
    force = -rgw * _along_hull(w, extra)                         # (V-11, V-12)
    moment = rgw * _along_hull(w_arm, extra)                     # (V-13, V-14)
    keel_gap = np.maximum(0.0, -wet)
    bow_gap = keel_gap[-1]
    gap_area = p.width_ft * bow_gap + 2 * _along_hull(w, keel_gap)
    return force, moment, gap_area, eta[-1], eta[0]


def fin_station(p: CraftParams) -> float:
    """The control fin's station x (forward from the geometric centre), ``fin_from_stern`` ahead of the stern."""
    return p.fin_from_stern_ft - p.length_ft / 2


def fin_water_velocity(p: CraftParams, draft_ft, theta_rad, sea, t_s):
    """Upward velocity of the water at the control fin (ft/s), which adds to its angle of attack (``forces.loads``):
    the sea's orbital velocity at the fin's station, at the keel's local immersion there (the fin hangs at the
    keel).  Zero without a fin or a sea."""
    if sea is None or p.fin_area_ft2 == 0:
        return 0.0
    x = fin_station(p)
    return sea.vertical_velocity(p, x, np.maximum(local_drafts(p, draft_ft, theta_rad, x), 0.0), t_s)


def gap_leak(p: CraftParams, gap_area_ft2, pbbar_lbf_ft2):
    """Air mass flow out through the gaps, ρ_a0 C_n A_gap (2 P̄_b/ρ_a0)^½ (the law of II-11)."""
    return p.rhoa_slug_ft3 * p.cn * gap_area_ft2 * np.sqrt(2 * np.maximum(pbbar_lbf_ft2, 0.0) / p.rhoa_slug_ft3)
