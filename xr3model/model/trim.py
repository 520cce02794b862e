"""The equilibrium operating point (ch. II.E, IV.A).

P̄_b comes from the fan/leak balance (IV-2); draft and pitch from the force and moment balance with
all rates zero; the plenum mass from the adiabatic law (IV-3).  Two methods solve the balance:

* ``"root"`` — scipy's hybrid Powell root finder, then Newton polishing, to residuals below
  1e-6 lbf and 1e-6 ft lbf: first from a few fixed starts, and if none of them reaches an equilibrium
  with the hull in the water, from every crossing of the two residuals' zero contours on a grid over
  the whole physical box: both ends in the water, a plenum volume left, |θ| ≤ 0.5 rad
  (:func:`box_point`); when there is none, the error gives the box's point of smallest residual;
* ``"thesis"`` — the listings' own loop (ch. IV.A.2): 1 % finite-difference partials taken
  without undoing the perturbation, a Newton ("Bairstow") step amplified by 1.85, 250 iterations,
  stopped there whatever the residual, as the thesis did.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from xr3model.model import forces, plenum
from xr3model.params import CraftParams

FORCE_TOL_LBF = 1e-6
MOMENT_TOL_FT_LBF = 1e-6


class TrimError(RuntimeError):
    """The equilibrium could not be found; carries the point where the search stopped (``draft_ft``,
    ``theta_rad``: for ``method="root"`` the point of smallest residual it met) and the residuals there."""

    def __init__(self, message: str, residual_force_lbf=float("nan"), residual_moment_ft_lbf=float("nan"),
                 draft_ft=float("nan"), theta_rad=float("nan")):
        super().__init__(f"{message} (residual force {residual_force_lbf:.4g} lbf, "
                         f"residual moment {residual_moment_ft_lbf:.4g} ft lbf)")
        self.residual_force_lbf = residual_force_lbf
        self.residual_moment_ft_lbf = residual_moment_ft_lbf
        self.draft_ft = draft_ft
        self.theta_rad = theta_rad


@dataclass(frozen=True)
class OperatingPoint:
    """An equilibrium of the non-linear model and how it was found."""

    params: CraftParams
    pbbar_lbf_ft2: float
    draft_ft: float
    theta_rad: float
    mb_slug: float
    vb_ft3: float
    residual_force_lbf: float
    residual_moment_ft_lbf: float
    method: str
    iterations: int

    @property
    def z_ft(self) -> float:
        return self.draft_ft - self.params.zs_ft                     # (II-1)

    @property
    def state(self) -> np.ndarray:
        """The minimal state (z, ż, θ, ω, M_b) at equilibrium."""
        return np.array([self.z_ft, 0.0, self.theta_rad, 0.0, self.mb_slug])

    @property
    def draft_in(self) -> float:
        return 12.0 * self.draft_ft

    @property
    def theta_deg(self) -> float:
        return float(np.degrees(self.theta_rad))


def residuals(p: CraftParams, pbbar: float, draft_ft, theta_rad):
    """Net force (lbf, down) and moment (ft lbf, bow up) at rest: RES1, RES2 of the listings."""
    f = forces.loads(p, draft_ft, theta_rad, pbbar)
    return np.array([f.heave + p.weight_lbf, f.pitch + p.mf0_ft_lbf])


def _initial_draft(p: CraftParams, pbbar: float) -> float:
    """Draft carrying W − A_b P̄_b on full-width sidewalls at zero pitch and no seals (ch. IV.A.2)."""
    return (p.weight_lbf - p.ab_ft2 * pbbar) / (2 * p.rho_slug_ft3 * p.g_ft_s2 * p.ws_ft * p.length_ft)


def _physical(p: CraftParams, x) -> bool:
    """Hull in the water at both ends and a plenum left: the equilibrium the thesis looks for."""
    bow, stern = forces.end_drafts(p, *x)
    return bool(min(bow, stern) > 0 and plenum.plenum_volume(p, *x) > 0)


def _newton(fun, x, steps: int = 20):
    """Newton polishing on a central-difference Jacobian, to a tenth of the tolerances."""
    for _ in range(steps):
        r = fun(x)
        if abs(r[0]) < FORCE_TOL_LBF / 10 and abs(r[1]) < MOMENT_TOL_FT_LBF / 10:
            break
        h = 1e-7 * np.maximum(np.abs(x), 1e-3)
        jac = np.column_stack([(fun(x + h[i] * np.eye(2)[i]) - fun(x - h[i] * np.eye(2)[i])) / (2 * h[i])
                               for i in range(2)])
        x = x - np.linalg.solve(jac, r)
    return x


#: Largest |pitch| the root search considers (0.5 rad, 28.6 deg): the planing lift (II-30) is linear in
#: θ, a small-angle model; the multi-start search has always discarded roots beyond it.
THETA_LIMIT_RAD = 0.5
#: The search grid over the physical box (:func:`box_point`): nodes of the pitch fraction; the mean end
#: draft (ft) below which mean-draft nodes are spaced evenly (geometrically above it, 5 % apart, with 48
#: to 320 nodes: 109 at the thesis defaults); the deepest mean draft searched (ft: reached only if
#: A_b < V_n / 1e6); the most groups of grid cells searched for a root, best first.
_GRID_PITCH, _GRID_DRAFT_SCALE_FT, _GRID_DRAFT_RATIO, _GRID_DRAFT_NODES = 101, 0.01, 1.05, (48, 320)
_MAX_DRAFT_FT, _MAX_SEEDS = 1.0e6, 24


def box_depth(p: CraftParams) -> float:
    """Deepest mean end draft of the physical box, V_n / A_b, where the plenum volume vanishes (ft)."""
    return min(p.vn_ft3 / p.ab_ft2, _MAX_DRAFT_FT)


def box_point(p: CraftParams, mean_draft_ft, pitch_fraction):
    """Draft L_d and pitch θ of the point of the physical box at mean end draft m and pitch fraction r.

    The bow and stern drafts are L_d1 = m (1 − q r) and L_d2 = m (1 + q r); both ends are in the water
    for m > 0, |r| < 1, and the plenum volume V_n − A_b (L_d + X_cg tan θ) is V_n − A_b m (II-6, II-7:
    L_d + X_cg tan θ is the mean of the end drafts), so the physical box is 0 < m < V_n / A_b, |r| < 1.
    q = min(1, L tan θ_max / 2m) holds |θ| to :data:`THETA_LIMIT_RAD`.  Then tan θ = (L_d2 − L_d1) / L
    and L_d = ((L/2 + X_cg) L_d1 + (L/2 − X_cg) L_d2) / L.
    """
    fwd, aft = forces.arms(p)
    m = np.asarray(mean_draft_ft, dtype=float)
    q = np.minimum(1.0, p.length_ft * np.tan(THETA_LIMIT_RAD) / (2 * np.maximum(m, 1e-300)))
    bow, stern = m * (1 - q * pitch_fraction), m * (1 + q * pitch_fraction)
    return (aft * bow + fwd * stern) / p.length_ft, np.arctan((stern - bow) / p.length_ft)


def theta_range(p: CraftParams) -> float:
    """Largest |θ| in the physical box: arctan(min(2 V_n / (A_b L), tan θ_max)) (:func:`box_point`)."""
    return float(np.arctan(min(2 * box_depth(p) / p.length_ft, np.tan(THETA_LIMIT_RAD))))


def _box_grid(p: CraftParams):
    """Nodes over the physical box, its edges included: mean draft and pitch fraction (:func:`box_point`),
    mean draft × pitch fraction arrays."""
    depth = box_depth(p)
    a = max(float(np.log1p(depth / _GRID_DRAFT_SCALE_FT)), 1e-9)
    n = int(np.clip(np.ceil(a / np.log(_GRID_DRAFT_RATIO)) + 1, *_GRID_DRAFT_NODES))
    m = depth * np.expm1(np.linspace(0.0, a, n)) / np.expm1(a)
    return np.meshgrid(m, np.linspace(-1.0, 1.0, _GRID_PITCH), indexing="ij")


@functools.lru_cache(maxsize=4)
def _grid_residuals(p: CraftParams, pbbar: float):
    """The grid of :func:`_box_grid` with its (L_d, θ) and residuals, read-only (the search and the
    diagnosis of a failure share it)."""
    m, f = _box_grid(p)
    d, th = box_point(p, m, f)
    with np.errstate(all="ignore"):
        r = residuals(p, pbbar, d, th)
    for a in (m, f, d, th, r):
        a.flags.writeable = False
    return m, f, d, th, r


def _size(p: CraftParams, r):
    """Size of a residual pair, force and moment / L in lbf: what "closest" means in the error."""
    return np.hypot(r[0], r[1] / p.length_ft)


def _search_box(p: CraftParams, pbbar: float):
    """The equilibrium in the physical box nearest level trim, or the point of smallest residual in it.

    The residuals are evaluated on a grid over the box (:func:`_box_grid`).  A root is where the zero
    contours of force and moment cross; each connected group of grid cells over whose corners both
    residuals change sign is searched from its best node by bounded least squares in the box's
    coordinates (so it stays in the box), then Newton polishing.  Of the roots with the hull in the water
    the one of least |θ| is kept.  When there is none, the same least squares from the grid's three best
    local minima of :func:`_size` give the closest point of the closed box.
    Returns (x, residual evaluations, roots found).
    """
    count = [0]

    def fun(x):
        count[0] += 1
        return residuals(p, pbbar, *x)

    depth = box_depth(p)

    def scaled(v):
        r = fun(np.array(box_point(p, v[0] * depth, v[1])))
        return np.array([r[0], r[1] / p.length_ft]) if np.all(np.isfinite(r)) else np.full(2, 1e300)

    def descend(i, j):
        start = np.clip([m[i, j] / depth if depth > 0 else 0.0, f[i, j]], [0.0, -1.0], [1.0, 1.0])
        sol = optimize.least_squares(scaled, start, bounds=([0.0, -1.0], [1.0, 1.0]), x_scale="jac",
                                     method="trf", xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=200)
        return np.array(box_point(p, sol.x[0] * depth, sol.x[1]), dtype=float)

    from scipy import ndimage  # 0.3 s to import, for this fallback only
    m, f, d, th, r = _grid_residuals(p, pbbar)
    count[0] += d.size
    size = np.where(np.all(np.isfinite(r), axis=0), _size(p, r), np.inf)
    corners = lambda a: np.stack([a[:-1, :-1], a[1:, :-1], a[:-1, 1:], a[1:, 1:]])
    signs = [corners(r[k] > 0) for k in range(2)]
    crossing = np.logical_and.reduce([s.any(0) & ~s.all(0) for s in signs])
    labels, groups = ndimage.label(crossing, structure=np.ones((3, 3)))
    cell_size = corners(size).min(0)
    seeds = []
    for i, j in ndimage.minimum_position(cell_size, labels, range(1, groups + 1)) if groups else []:
        block = size[i:i + 2, j:j + 2]
        a, b = np.unravel_index(np.argmin(block), block.shape)
        seeds.append((block[a, b], i + a, j + b))
    seeds = [s[1:] for s in sorted(seeds)[:_MAX_SEEDS]]
    # the grid's local minima of the residual size, best first, for the closest point
    padded = np.pad(size, 1, constant_values=np.inf)
    neighbours = np.stack([padded[1 + di:padded.shape[0] - 1 + di, 1 + dj:padded.shape[1] - 1 + dj]
                           for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj])
    minima = np.argwhere((size <= neighbours.min(0)) & np.isfinite(size))
    minima = [tuple(ij) for ij in minima[np.argsort(size[tuple(minima.T)])][:3]]
    roots, closest, closest_size = [], None, np.inf
    for k, (i, j) in enumerate(seeds + minima):
        x = descend(i, j)
        if k < len(seeds):
            try:
                y = _newton(fun, x)
            except np.linalg.LinAlgError:
                y = x
            ry = np.abs(fun(y))
            if (np.all(np.isfinite(y)) and abs(y[1]) < THETA_LIMIT_RAD and _physical(p, y)
                    and ry[0] < FORCE_TOL_LBF and ry[1] < MOMENT_TOL_FT_LBF):
                roots.append(y)
                continue
        s = _size(p, fun(x))
        if s < closest_size:
            closest, closest_size = x, s
    if roots:
        return min(roots, key=lambda y: (abs(y[1]), y[0])), count[0], len(roots)
    if closest is None:                                   # nothing finite anywhere: report the best node
        i, j = np.unravel_index(np.argmin(size), size.shape)
        closest = np.array([d[i, j], th[i, j]])
    return closest, count[0], 0


def _why_none(p: CraftParams, pbbar: float):
    """Why the physical box holds no equilibrium, as far as the search grid tells; None if it cannot tell."""
    force, moment = _grid_residuals(p, pbbar)[4]
    ok = np.isfinite(force) & np.isfinite(moment)
    if not ok.any():
        return None
    if np.all(force[ok] > 0):
        return ("the cushion cannot lift the craft: its weight exceeds the cushion, buoyancy and planing lift "
                "at every pitch and draft until the plenum volume vanishes")
    if np.all(force[ok] < 0):
        return ("the lift exceeds the weight at every pitch and draft, even with an end of the hull at the "
                "waterline: the craft rises until the hull leaves the water")
    # the moment along the force balance: interpolated where the force changes sign between mean drafts
    f0, f1, m0, m1 = force[:-1], force[1:], moment[:-1], moment[1:]
    cross = ok[:-1] & ok[1:] & ((f0 > 0) != (f1 > 0))
    with np.errstate(all="ignore"):
        m = (m0 + (m1 - m0) * f0 / (f0 - f1))[cross]
    if m.size and (np.all(m > 0) or np.all(m < 0)):
        return (f"the pitch moment cannot be balanced: wherever the force balances, the net moment is "
                f"{'bow up' if m[0] > 0 else 'bow down'}")
    return None


def _solve_root(p: CraftParams, pbbar: float):
    """Hybrid Powell from a few starts (the residual has kinks where a section leaves the water), keeping
    the first root with the hull in the water; if none, the search of the whole physical box
    (:func:`_search_box`): its root nearest level trim, or else its point of smallest residual."""
    fun = lambda x: residuals(p, pbbar, *x)
    starts = [(d, t) for d in (max(_initial_draft(p, pbbar), 0.3), 0.7, 1.2, 0.3) for t in (0.0, 0.03, -0.03)]
    n = 0
    for start in starts:
        sol = optimize.root(fun, np.array(start), method="hybr", options=dict(xtol=1e-14))
        n += sol.nfev
        try:
            x = _newton(fun, sol.x)
        except np.linalg.LinAlgError:
            continue
        if not (np.all(np.isfinite(x)) and 0 < x[0] < 10 * p.zs_ft and abs(x[1]) < THETA_LIMIT_RAD):
            continue                          # wandered off: no draft or pitch the model means
        r = np.abs(fun(x))
        if _physical(p, x) and r[0] < FORCE_TOL_LBF and r[1] < MOMENT_TOL_FT_LBF:
            return x, n
    x, m, _ = _search_box(p, pbbar)
    return x, n + m


def _solve_thesis(p: CraftParams, pbbar: float, gain: float = 1.85, iterations: int = 250):
    """The listings' DO 10 loop, transcribed: perturb L_d by 1 %, then θ by 1 % (0.001 if zero)."""
    res = lambda ld, th: residuals(p, pbbar, ld, th)
    ld, th = _initial_draft(p, pbbar), 0.0
    for _ in range(iterations):
        r0 = res(ld, th)
        dld = 0.01 * ld or 0.001
        ld += dld
        r1 = res(ld, th)
        d_dld = (r1 - r0) / dld
        dth = 0.01 * th or 0.001
        th += dth
        r2 = res(ld, th)
        d_dth = (r2 - r1) / dth
        det = d_dld[0] * d_dth[1] - d_dth[0] * d_dld[1]
        step_ld = (-r2[0] * d_dth[1] + d_dth[0] * r2[1]) / det
        step_th = (-r2[1] * d_dld[0] + d_dld[1] * r2[0]) / det
        th += gain * step_th
        ld += gain * step_ld
    return np.array([ld, th]), iterations


def trim(p: CraftParams, method: str = "root") -> OperatingPoint:
    """Equilibrium P̄_b, draft, θ and M_b of the craft (ch. IV.A).

    Raises :class:`TrimError` when the balance has no physical solution (the plenum would be
    crushed, or the hull leaves the water) or, for ``method="root"``, when the residuals do not fall
    below 1e-6 lbf and 1e-6 ft lbf.  For ``method="root"`` that means no equilibrium anywhere in the
    physical box (:func:`box_point`); the error then gives the box's point of smallest residual, its
    residuals, and why there is none when the search grid tells (the weight exceeds the lift
    everywhere, the lift exceeds the weight everywhere, or the moment keeps one sign along the force
    balance).  ``method="thesis"`` returns whatever residual its 250 iterations leave, as the thesis
    did; it raises only when they diverge.
    """
    solvers = {"root": _solve_root, "thesis": _solve_thesis}
    if method not in solvers:
        raise ValueError(f"method={method!r}: valid are {', '.join(map(repr, solvers))}")
    pbbar = float(plenum.equilibrium_pressure(p))
    with np.errstate(all="ignore"):
        (draft, theta), iterations = solvers[method](p, pbbar)
        r = residuals(p, pbbar, draft, theta)
    vb = float(plenum.plenum_volume(p, draft, theta))
    at = (float(draft), float(theta))
    if not np.all(np.isfinite(r)) or not np.isfinite(draft + theta):
        raise TrimError(f"trim ({method}) diverged at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts", *r, *at)
    bow, stern = forces.end_drafts(p, draft, theta)
    point = (f"draft {draft:.6g} ft, pitch {np.degrees(theta):.6g} deg, bow draft {bow:.4g} ft, stern draft "
             f"{stern:.4g} ft, plenum volume {vb:.4g} ft3")
    if method == "root" and (abs(r[0]) >= FORCE_TOL_LBF or abs(r[1]) >= MOMENT_TOL_FT_LBF):
        closest = f"the closest point (smallest hypot(force, moment / L)) has {point}"
        reason = _why_none(p, pbbar)
        if reason is None:
            raise TrimError(f"trim did not converge at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts: no equilibrium "
                            f"found from {iterations} residual evaluations; {closest}", *r, *at)
        raise TrimError(f"no equilibrium at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts with the hull in the water "
                        f"and a plenum left (pitch within +-{np.degrees(theta_range(p)):.3g} deg): {reason}; "
                        f"{closest}", *r, *at)
    if vb <= 0:
        raise TrimError(f"no equilibrium at {p.weight_lbf:g} lbf: the cushion cannot lift the craft "
                        f"(the balance found has {point})", *r, *at)
    if min(bow, stern) <= 0:
        raise TrimError(f"no equilibrium at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts with the hull in "
                        f"the water (the balance found has {point})", *r, *at)
    return OperatingPoint(params=p, pbbar_lbf_ft2=pbbar, draft_ft=float(draft), theta_rad=float(theta),
                          mb_slug=float(plenum.plenum_mass(p, pbbar, vb)), vb_ft3=vb,
                          residual_force_lbf=float(r[0]), residual_moment_ft_lbf=float(r[1]),
                          method=method, iterations=int(iterations))
