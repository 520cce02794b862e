"""The linear heave–pitch model about an operating point (ch. III, Fig 4).

:func:`coefficients` evaluates every influence coefficient of ch. III as the listings do;
:func:`linearize` assembles them into the thesis's 9-state matrix (Fig 4) and an equivalent minimal
5-state form, both also as ``control.StateSpace``.  :func:`numerical_jacobian` differentiates the
non-linear model (``forces.derivative``) for the cross-check of the analytic coefficients.

What ch. III neglects (each measured by the linear model's tests and in the trim chapter):

* the change of effective sidewall width with draft, ∂W_s/∂L_d = 1/(2 tan δ), in the buoyancy and
  planing forces (III-20, III-21, III-31, III-40, III-41 hold W_s1, W_s2 at their trim values);
* sec² θ0 from the tan θ of the hull geometry (III-3, III-23: tan θ ≈ θ), a 4.5e-4 relative effect at
  1.2°.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import TYPE_CHECKING

import numpy as np

from xr3model.model import forces
from xr3model.model.trim import OperatingPoint
from xr3model.params import CraftParams

if TYPE_CHECKING:                                      # python-control costs 0.9 s to import (scipy.signal);
    import control  # most studies never build a StateSpace

#: The thesis's 9-state vector (Fig 4), in order.
THESIS_STATE = ("z", "zdot", "z2dot", "theta", "omega", "alfa", "pbbar", "mb", "mbdot")
#: Outputs of the minimal-state model: the state, then P̄_b, z̈ and α.
OUTPUTS = forces.STATE + ("pbbar", "z2dot", "alfa")


@dataclass(frozen=True)
class Coefficients:
    """The influence coefficients of ch. III at one operating point (units as the thesis's list)."""

    dpbz: float     # (III-5)  lbf ft-3
    dpbth: float    # (III-6)  lbf ft-2 rad-1
    dpbmb: float    # (III-7)  lbf ft-2 slug-1
    dhpz: float     # (III-17) lbf ft-1
    dhpth: float    # (III-18) lbf rad-1
    dhpmb: float    # (III-19) lbf slug-1
    dhbz: float     # (III-20) lbf ft-1
    dhbth: float    # (III-21) lbf rad-1
    dhsz1: float    # (III-25)
    dhsth1: float   # (III-26)
    dhsmb: float    # (III-27)
    dhsz2: float    # (III-29)
    dhsth2: float   # (III-30)
    dhplth: float   # (III-31)
    dhfth: float    # listing 3 DHFTH: fin force per θ
    dhfzd: float    # listing 3: fin force per ż
    dhfom: float    # listing 3 DHPF: fin force per ω
    dppz: float     # (III-37) ft lbf ft-1
    dppth: float    # (III-38)
    dppmb: float    # (III-39)
    dpbyz: float    # (III-40)
    dpbyth: float   # (III-41)
    dpsz1: float    # (III-44)
    dpsth1: float   # (III-45)
    dpsmb: float    # (III-46)
    dpsz2: float    # (III-49)
    dpsth2: float   # (III-50)
    dpplth: float   # (III-51)
    dpfth: float    # fin moment per θ
    dpfzd: float    # fin moment per ż
    dpfom: float    # fin moment per ω
    dhfde: float    # fin force per commanded deflection δ, lbf rad-1 (∂H_fin/∂δ = −(C_LF/2) ρ S V², = dhfth)
    dpfde: float    # fin moment per δ, ft lbf rad-1 (arm ∂H_fin/∂δ)
    dzz: float      # (III-33) s-2
    dzth: float     # (III-34) ft s-2 rad-1
    dzmb: float     # (III-35) ft s-2 slug-1
    dpz: float      # (III-53) rad s-2 ft-1
    dpth: float     # (III-54) s-2
    dpmb: float     # (III-55) rad s-2 slug-1
    dzzd: float     # fin: z̈ per ż, s-1
    dzom: float     # fin: z̈ per ω, ft s-1 rad-1
    dpzd: float     # fin: α per ż, rad s-1 ft-1
    dpom: float     # fin: α per ω, s-1
    dzde: float     # fin: z̈ per δ, ft s-2 rad-1 (the δ column of B)
    dpde: float     # fin: α per δ, s-2
    dmbz: float     # (III-13) slug s-1 ft-1
    dmbth: float    # (III-14) slug s-1 rad-1
    dmbmb: float    # (III-15) s-1

    def as_dict(self) -> dict[str, float]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def coefficients(op: OperatingPoint, params: CraftParams | None = None) -> Coefficients:
    """Influence coefficients of ch. III at ``op``, as the listings compute them.

    ``params`` (default ``op.params``) may differ from the trim's in mass or inertia, as for the
    step-weight run where the listing uses M = (W − W_step)/G about the 6500 lb trim.
    The seal terms come from ``forces.seal_sensitivity``.  Where text and listings differ the listings
    are followed: the seal terms use H_seal1 (not X_seal1) in (III-44), the planing derivative carries the C_la/2 of the listing's
    H_plan, and (III-53) sums D_psz (the text prints D_psmb).
    """
    p = params or op.params
    fwd, aft = forces.arms(p)
    rho_g = p.rho_slug_ft3 * p.g_ft_s2
    pbbar = op.pbbar_lbf_ft2
    pb = pbbar + p.pa_lbf_ft2
    ws1, ws2 = forces.sidewall_widths(p, op.draft_ft, op.theta_rad)
    seal = forces.seal_sensitivity(p, op.draft_ft, op.theta_rad, pbbar)

    dpbz = p.gamma * p.ab_ft2 * pb / op.vb_ft3
    dpbth = p.gamma * p.ab_ft2 * p.xcg_ft * pb / op.vb_ft3
    dpbmb = p.gamma * pb / op.mb_slug
    dhpz, dhpth, dhpmb = (-p.ab_ft2 * d for d in (dpbz, dpbth, dpbmb))
    dhbz = -2 * rho_g * (ws1 * fwd + ws2 * aft)
    dhbth = rho_g * (ws1 * fwd**2 - ws2 * aft**2)
    # the seals through their immersion (bow L_d − fwd θ, stern L_d + aft θ) and, at the bow, through P̄_b
    dhsz1 = seal.bow_force_per_ft + seal.bow_force_per_pb * dpbz
    dhsth1 = -fwd * seal.bow_force_per_ft + seal.bow_force_per_pb * dpbth
    dhsmb = seal.bow_force_per_pb * dpbmb
    dhsz2 = seal.stern_force_per_ft
    dhsth2 = aft * seal.stern_force_per_ft
    dhplth = -(p.cla / 2) * p.rho_slug_ft3 * p.speed_ft_s**2 * (ws1 + ws2) * p.length_ft

    lever = p.xcg_ft - p.xcp_ft
    dppz, dppth, dppmb = lever * dhpz, lever * dhpth, lever * dhpmb
    dpbyz = rho_g * (ws1 * fwd**2 - ws2 * aft**2)
    dpbyth = -rho_g * (ws1 * fwd**3 + ws2 * aft**3) / 2
    dpsz1 = seal.bow_moment_per_ft + seal.bow_moment_per_pb * dpbz
    dpsth1 = -fwd * seal.bow_moment_per_ft + seal.bow_moment_per_pb * dpbth
    dpsmb = seal.bow_moment_per_pb * dpbmb
    dpsz2 = seal.stern_moment_per_ft
    dpsth2 = aft * seal.stern_moment_per_ft
    dpplth = p.planing_arm_ft * dhplth
    q_fin = (p.fin_lift_slope / 2) * p.rho_slug_ft3 * p.fin_area_ft2
    arm_fin = forces.fin_arm(p)
    dhfth, dhfzd, dhfom = -q_fin * p.speed_ft_s**2, -q_fin * p.speed_ft_s, -q_fin * p.speed_ft_s * arm_fin
    dpfth, dpfzd, dpfom = arm_fin * dhfth, arm_fin * dhfzd, arm_fin * dhfom
    # the commanded deflection δ adds to the fin's angle of attack as θ does (forces.loads):
    # H_fin = −(C_LF/2) ρ S (V² (θ + δ) + V (ż + arm ω)), so ∂H_fin/∂δ = ∂H_fin/∂θ and P_fin = arm H_fin
    dhfde, dpfde = dhfth, dpfth

    m, iyy = p.mass_slug, p.iyy_slug_ft2
    leak = -(p.n_fans * p.rhoa_slug_ft3 + p.cn * p.al_ft2 / np.sqrt(2 * pbbar / p.rhoa_slug_ft3))
    return Coefficients(
        dpbz=dpbz, dpbth=dpbth, dpbmb=dpbmb, dhpz=dhpz, dhpth=dhpth, dhpmb=dhpmb, dhbz=dhbz, dhbth=dhbth,
        dhsz1=dhsz1, dhsth1=dhsth1, dhsmb=dhsmb, dhsz2=dhsz2, dhsth2=dhsth2, dhplth=dhplth,
        dppz=dppz, dppth=dppth, dppmb=dppmb, dpbyz=dpbyz, dpbyth=dpbyth, dpsz1=dpsz1, dpsth1=dpsth1,
        dpsmb=dpsmb, dpsz2=dpsz2, dpsth2=dpsth2, dpplth=dpplth,
        dhfth=dhfth, dhfzd=dhfzd, dhfom=dhfom, dpfth=dpfth, dpfzd=dpfzd, dpfom=dpfom, dhfde=dhfde, dpfde=dpfde,
        dzz=(dhpz + dhbz + dhsz1 + dhsz2) / m,
        dzth=(dhpth + dhbth + dhsth1 + dhsth2 + dhplth + dhfth) / m,
        dzmb=(dhpmb + dhsmb) / m,
        dpz=(dppz + dpbyz + dpsz1 + dpsz2) / iyy,
        dpth=(dppth + dpbyth + dpsth1 + dpsth2 + dpplth + dpfth) / iyy,
        dpmb=(dppmb + dpsmb) / iyy,
        dzzd=dhfzd / m, dzom=dhfom / m, dpzd=dpfzd / iyy, dpom=dpfom / iyy, dzde=dhfde / m, dpde=dpfde / iyy,
        dmbz=leak * dpbz, dmbth=leak * dpbth, dmbmb=leak * dpbmb,
    )


@dataclass(frozen=True)
class Mode:
    """One mode of the linear model: a conjugate pair, an overdamped pair of real roots, or a real root."""

    name: str
    eigenvalues: tuple[complex, ...]  # the pair's upper member, both real roots, or the one root
    omega_n_rad_s: float              # |λ|, or √(λ1 λ2) for an overdamped pair
    zeta: float                       # −Re λ / |λ|, or −(λ1 + λ2)/(2 ω_n); ±1 for a real root

    @property
    def eigenvalue(self) -> complex:
        return self.eigenvalues[0]


@dataclass(frozen=True)
class LinearModel:
    """The linearised model at one operating point."""

    op: OperatingPoint
    coeff: Coefficients
    a_thesis: np.ndarray          # 9 × 9, Fig 4
    a: np.ndarray                 # 5 × 5 on forces.STATE
    b: np.ndarray                 # 5 × 2: inputs (heave force lbf, pitch moment ft lbf)
    c: np.ndarray                 # 8 × 5 on OUTPUTS
    b_fin: np.ndarray | None = None   # 5: the fin-deflection column of B, per rad of δ (0 without a fin)

    @property
    def b_actuated(self) -> np.ndarray:
        """5 × 3: B with the fin deflection δ as a third input (force lbf, moment ft lbf, δ rad).

        The δ column is (0, D_zδ, 0, D_pδ, 0) with D_zδ = ∂H_fin/∂δ / M and D_pδ = arm ∂H_fin/∂δ / I_yy,
        ∂H_fin/∂δ = −(C_LF/2) ρ S V² (``coefficients``: dzde, dpde).  It is kept beside ``b`` rather than
        in it so that ``b @ (force, moment)``, the wave-load products of the other chapters, stay as they were."""
        return np.column_stack([self.b, np.zeros(5) if self.b_fin is None else self.b_fin])

    def statespace(self, actuated: bool = False) -> control.StateSpace:
        """Minimal model, inputs (force, moment), outputs ``OUTPUTS``.

        ``actuated``: the fin deflection ``fin_deflection_rad`` as a third input (``b_actuated``), and the
        accelerations z̈ and α then carry the inputs' direct part in D (with the default D = 0 they are the
        state part only, as the other chapters use them)."""
        import control
        if not actuated:
            return control.ss(self.a, self.b, self.c, np.zeros((len(OUTPUTS), 2)),
                              inputs=["force_lbf", "moment_ft_lbf"], outputs=list(OUTPUTS), states=list(forces.STATE))
        b = self.b_actuated
        d = np.zeros((len(OUTPUTS), 3))
        d[OUTPUTS.index("z2dot")], d[OUTPUTS.index("alfa")] = b[1], b[3]
        return control.ss(self.a, b, self.c, d, inputs=["force_lbf", "moment_ft_lbf", "fin_deflection_rad"],
                          outputs=list(OUTPUTS), states=list(forces.STATE))

    def thesis_statespace(self) -> control.StateSpace:
        """The thesis's 9-state system of Fig 4 (unforced; B = 0, all states out)."""
        import control
        n = len(THESIS_STATE)
        return control.ss(self.a_thesis, np.zeros((n, 1)), np.eye(n), np.zeros((n, 1)),
                          outputs=list(THESIS_STATE), states=list(THESIS_STATE))

    def eigenvalues(self) -> np.ndarray:
        """Eigenvalues of the minimal model (the non-zero ones of Fig 4), ordered by |λ| descending."""
        ev = np.linalg.eigvals(self.a)
        return ev[np.lexsort((-ev.imag, -np.abs(ev)))]

    def modes(self) -> list[Mode]:
        return name_modes(self.eigenvalues())


def name_modes(ev: np.ndarray) -> list[Mode]:
    """Name eigenvalues as ch. III.F does: the fast heave–pressure pair (near −30 ± 30j), the lightly
    damped pitch pair (near 0 ± 4j) and the real plenum root (near −0.5).

    The slowest real root is the plenum root.  Of the other four, two complex pairs are told apart by
    |λ| (heave–pressure the faster); one complex pair with two real roots is the pitch pair beside an
    overdamped heave–pressure mode (heavy craft, low speed), described by ω_n = √(λ1 λ2) and
    ζ = −(λ1 + λ2)/(2 ω_n).  Any other pattern is named by kind and rank.
    """
    ev = np.asarray(ev, dtype=complex)
    tol = 1e-9 * max(1.0, np.abs(ev).max())
    upper = sorted((l for l in ev if l.imag > tol), key=abs, reverse=True)
    real = sorted((complex(l.real, 0.0) for l in ev if abs(l.imag) <= tol), key=abs, reverse=True)
    pair = lambda name, l: Mode(name, (l,), abs(l), -l.real / abs(l))
    root = lambda name, l: Mode(name, (l,), abs(l), -np.sign(l.real))
    if len(upper) == 2 and len(real) == 1:
        return [pair("heave-pressure", upper[0]), pair("pitch", upper[1]), root("real", real[0])]
    if len(upper) == 1 and len(real) == 3 and real[0].real < 0 and real[1].real < 0:
        wn = float(np.sqrt(real[0].real * real[1].real))
        return [Mode("heave-pressure", (real[0], real[1]), wn, -(real[0].real + real[1].real) / (2 * wn)),
                pair("pitch", upper[0]), root("real", real[2])]
    return ([pair(f"pair {i + 1}", l) for i, l in enumerate(upper)]
            + [root(f"real {i + 1}", l) for i, l in enumerate(real)])


def linearize(op: OperatingPoint, params: CraftParams | None = None) -> LinearModel:
    """The linear model at ``op`` (Fig 4 and its minimal equivalent); see :func:`coefficients`."""
    p = params or op.params
    d = coefficients(op, p)
    a9 = np.zeros((9, 9))
    a9[0, 1] = a9[1, 2] = a9[3, 4] = a9[4, 5] = a9[7, 8] = 1.0
    for row, (cz, cth, cmb) in {2: (d.dzz, d.dzth, d.dzmb), 5: (d.dpz, d.dpth, d.dpmb),
                                6: (d.dpbz, d.dpbth, d.dpbmb), 8: (d.dmbz, d.dmbth, d.dmbmb)}.items():
        a9[row, [1, 4, 8]] = cz, cth, cmb        # driven by ż, ω and Ṁ_b (III-8, III-16, III-36, III-56)
    a9[2, [2, 5]] = d.dzzd, d.dzom               # the fin's rate terms, driven by z̈ and α
    a9[5, [2, 5]] = d.dpzd, d.dpom
    a5 = np.array([[0, 1, 0, 0, 0],
                   [d.dzz, d.dzzd, d.dzth, d.dzom, d.dzmb],
                   [0, 0, 0, 1, 0],
                   [d.dpz, d.dpzd, d.dpth, d.dpom, d.dpmb],
                   [d.dmbz, 0, d.dmbth, 0, d.dmbmb]])
    b5 = np.zeros((5, 2))
    b5[1, 0], b5[3, 1] = 1 / p.mass_slug, 1 / p.iyy_slug_ft2
    c = np.vstack([np.eye(5), [d.dpbz, 0, d.dpbth, 0, d.dpbmb], a5[1], a5[3]])
    b_fin = np.array([0.0, d.dzde, 0.0, d.dpde, 0.0])
    return LinearModel(op=op, coeff=d, a_thesis=a9, a=a5, b=b5, c=c, b_fin=b_fin)


def numerical_fin_column(p: CraftParams, x0, step_rad: float = 1e-6) -> np.ndarray:
    """∂f/∂δ of the non-linear derivative at x0 by central differences in the fin deflection (for
    checking ``LinearModel.b_fin``)."""
    x0 = np.asarray(x0, dtype=float)
    return (forces.derivative(p, x0, fin_deflection_rad=step_rad)
            - forces.derivative(p, x0, fin_deflection_rad=-step_rad)) / (2 * step_rad)


def numerical_jacobian(p: CraftParams, x0, rel_step: float = 1e-6) -> np.ndarray:
    """∂f/∂x of the non-linear derivative at x0 by central differences (for checking ch. III)."""
    x0 = np.asarray(x0, dtype=float)
    jac = np.empty((5, 5))
    for j in range(5):
        h = rel_step * max(abs(x0[j]), 1e-2)
        e = np.zeros(5)
        e[j] = h
        jac[:, j] = (forces.derivative(p, x0 + e) - forces.derivative(p, x0 - e)) / (2 * h)
    return jac
