"""The equilibrium operating point (ch. II.E, IV.A).

P̄_b comes from the fan/leak balance (IV-2); draft and pitch from the force and moment balance with
all rates zero; the plenum mass from the adiabatic law (IV-3).  Two methods solve the balance:

* ``"root"`` — scipy's hybrid Powell root finder, then Newton polishing, to residuals below
  1e-6 lbf and 1e-6 ft lbf;
* ``"thesis"`` — the listings' own loop (ch. IV.A.2): 1 % finite-difference partials taken
  without undoing the perturbation, a Newton ("Bairstow") step amplified by 1.85, 250 iterations,
  stopped there whatever the residual, as the thesis did.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from . import forces, plenum
from .params import CraftParams

FORCE_TOL_LBF = 1e-6
MOMENT_TOL_FT_LBF = 1e-6


class TrimError(RuntimeError):
    """The equilibrium could not be found; carries the residuals where the solver stopped."""

    def __init__(self, message: str, residual_force_lbf=float("nan"), residual_moment_ft_lbf=float("nan")):
        super().__init__(f"{message} (residual force {residual_force_lbf:.3g} lbf, "
                         f"residual moment {residual_moment_ft_lbf:.3g} ft lbf)")
        self.residual_force_lbf = residual_force_lbf
        self.residual_moment_ft_lbf = residual_moment_ft_lbf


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


def _solve_root(p: CraftParams, pbbar: float):
    """Hybrid Powell from a few starts (the residual has kinks where a section leaves the water), keeping
    the first root with the hull in the water; else the start that came closest, for the error."""
    fun = lambda x: residuals(p, pbbar, *x)
    starts = [(d, t) for d in (max(_initial_draft(p, pbbar), 0.3), 0.7, 1.2, 0.3) for t in (0.0, 0.03, -0.03)]
    best, best_norm, n = np.array(starts[0], dtype=float), np.inf, 0
    for start in starts:
        sol = optimize.root(fun, np.array(start), method="hybr", options=dict(xtol=1e-14))
        n += sol.nfev
        try:
            x = _newton(fun, sol.x)
        except np.linalg.LinAlgError:
            continue
        if not (np.all(np.isfinite(x)) and 0 < x[0] < 10 * p.zs_ft and abs(x[1]) < 0.5):
            continue                          # wandered off: no draft or pitch the model means
        r = np.abs(fun(x))
        if _physical(p, x) and r[0] < FORCE_TOL_LBF and r[1] < MOMENT_TOL_FT_LBF:
            return x, n
        norm = r.max()
        if norm < best_norm:
            best, best_norm = x, norm
    return best, n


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
    below 1e-6 lbf and 1e-6 ft lbf.  ``method="thesis"`` returns whatever residual its 250 iterations
    leave, as the thesis did; it raises only when they diverge.
    """
    solvers = {"root": _solve_root, "thesis": _solve_thesis}
    if method not in solvers:
        raise ValueError(f"method={method!r}: valid are {', '.join(map(repr, solvers))}")
    pbbar = float(plenum.equilibrium_pressure(p))
    with np.errstate(all="ignore"):
        (draft, theta), iterations = solvers[method](p, pbbar)
        r = residuals(p, pbbar, draft, theta)
    vb = float(plenum.plenum_volume(p, draft, theta))
    if not np.all(np.isfinite(r)) or not np.isfinite(draft + theta):
        raise TrimError(f"trim ({method}) diverged at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts", *r)
    if method == "root" and (abs(r[0]) >= FORCE_TOL_LBF or abs(r[1]) >= MOMENT_TOL_FT_LBF):
        raise TrimError(f"trim did not converge at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts: no equilibrium "
                        f"found from {iterations} residual evaluations; the closest point has draft "
                        f"{draft:.3g} ft, pitch {np.degrees(theta):.3g} deg", *r)
    bow, stern = forces.end_drafts(p, draft, theta)
    if vb <= 0:
        raise TrimError(f"no equilibrium at {p.weight_lbf:g} lbf: the cushion cannot lift the craft "
                        f"(the draft {draft:.3g} ft leaves plenum volume {vb:.3g} ft3)", *r)
    if min(bow, stern) <= 0:
        raise TrimError(f"no equilibrium at {p.weight_lbf:g} lbf, {p.speed_kts:g} kts with the hull in "
                        f"the water (bow draft {bow:.3g} ft, stern draft {stern:.3g} ft)", *r)
    return OperatingPoint(params=p, pbbar_lbf_ft2=pbbar, draft_ft=float(draft), theta_rad=float(theta),
                          mb_slug=float(plenum.plenum_mass(p, pbbar, vb)), vb_ft3=vb,
                          residual_force_lbf=float(r[0]), residual_moment_ft_lbf=float(r[1]),
                          method=method, iterations=int(iterations))
