"""Craft parameters and physical constants of the XR-3 model.

Every constant of the thesis (the CRAFT PARAMETERS list, p. 1, and the CONSTANT / PARAMETER cards of
the three CSMP III listings) is a field of :class:`CraftParams`, with its thesis default, its unit and
a physical range.  Units are the thesis's English engineering units (ft, lbf, slug, s, rad); names carry
the unit where it helps.  Where the text and the listings disagree, the default is the reading that
reproduces the thesis's TABLE OF OPERATING PARAMETERS (see the book page "Reading the source").
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field
from typing import Any

#: Knots to ft/s as the listings convert speed (``V=1.68*V``); the exact factor is 1.6878.
FPS_PER_KNOT = 1.68


def _p(default, unit, lo, hi, doc, source, *, integer=False, lo_open=False):
    """A parameter field with its unit, valid range [lo, hi] (lo excluded when lo_open) and source."""
    return field(default=default, metadata=dict(unit=unit, lo=lo, hi=hi, lo_open=lo_open,
                                                doc=doc, source=source, integer=integer))


@dataclass(frozen=True)
class CraftParams:
    """The XR-3 craft, the sea-level constants and the operating condition (thesis defaults).

    Build one with keyword arguments (``CraftParams(speed_kts=30)``) or change one with
    :meth:`replace`.  Every value is checked on construction: a value outside its physical range, NaN,
    or of the wrong type raises :class:`ValueError` naming the parameter, the value and the range.
    """

    # --- operating condition -------------------------------------------------------------------
    speed_kts: float = _p(20.0, "kt", 0.0, 60.0, "craft speed V",
                          "Table of operating parameters (20 kts); listing PARAMETER V")
    weight_lbf: float = _p(6500.0, "lbf", 0.0, 20000.0, "craft weight W",
                           "ch. IV.B (6500 lb); listing PARAMETER W=6500", lo_open=True)
    # --- craft parameters (the tuned set of ch. IV.B) -------------------------------------------
    xcg_ft: float = _p(-0.125, "ft", -50.0, 50.0, "C.G. ahead of the geometric centre, Xcg",
                       "listings 1-2 XCG=-.125 (ch. IV.B's 9.825 ft from the transom would be -0.175); calibrated on: "
                       "trim.draft_in, trim.theta_deg (the table's draft and pitch)")
    xcp_ft: float = _p(0.4, "ft", -50.0, 50.0, "centre of pressure ahead of the geometric centre, Xcp",
                       "listings PARAMETER XCP=.4")
    cla: float = _p(1.5, "1", 0.0, 10.0, "planing lift-curve slope C_la (II-30)",
                    "Table of operating parameters; listings CV=1.5")
    al_ft2: float = _p(0.390, "ft2", 0.0, 5.0, "stern-seal leakage area A_l (II-11)",
                       "Table of operating parameters A1=.390 (listings 1-2 say .350, the list .438); calibrated on: "
                       "trim.pbbar_lbf_ft2 (24.85 lbf/ft2 by (IV-2))",
                       lo_open=True)
    iyy_slug_ft2: float = _p(9620.0, "slug ft2", 1.0, 1.0e5, "pitch moment of inertia I_yy",
                             "parameter list Iyy=9620 (listings 1-2 IYY=5620): 9620 gives the linear pitch resonances of ch. V.E; "
                             "calibrated on: trim.omega_p_rad_s, ahead.heave_peak_10kts, ahead.heave_peak_30kts and every "
                             "claim on the linear pitch frequency at 10, 20, 30 kts (claims.READINGS); "
                             "range from 1 slug ft2, not 0: the pitch acceleration M / I_yy (II-32) overflows for I_yy "
                             "near 0 (at 5e-324 the linear model holds infinities), and 1 is far below any hull")
    mf0_ft_lbf: float = _p(-1875.0, "ft lbf", -1.0e5, 1.0e5, "residual pitch moment M_f0",
                           "Table of operating parameters; listings MFO=-1875")
    sealp_lbf_ft2: float = _p(2.0, "lbf ft-2", 0.0, 100.0, "stern-seal differential pressure (II-23)",
                              "ch. II.D.2.c; listings SEALP=2.0")
    ws0_ft: float = _p(0.27, "ft", 0.0, 0.9375, "keel-line sidewall width Ws0 (II-3, II-5)",
                       "Table of operating parameters Ws0=.27")
    cf: float = _p(0.9, "1", 0.0, 5.0, "sidewall skin-friction coefficient C_f (II-28, II-29)",
                   "ch. II.D.2.d (.9, as Loads and Motions; the parameter list prints .95)")
    planing_arm_ft: float = _p(5.0, "ft", -10.0, 10.0,
                               "arm of the planing force aft of the C.G. (II-40)",
                               "listings PPLAN=5.0*HPLAN, DPPLTH=(L/4.)*DHPLTH (the text: L/4+Xcg); calibrated on: "
                               "trim.theta_deg, trim.draft_in")
    seal_contact_factor: float = _p(2.0, "1", 0.0, 5.0,
                                    "seal contact length per unit seal draft, X_seal / L_d1 (II-20, II-22)",
                                    "listings XSEAL1=2.0*(...) (the text prints 1.65); calibrated on: trim.draft_in")
    # --- control fin of the third listing (off by default) -----------------------------------------
    fin_area_ft2: float = _p(0.0, "ft2", 0.0, 50.0, "control-fin area S (0: no fin)",
                             "listing 3 CONTROL FIN PARAMETERS S=5.0; listings 1-2 have no fin")
    fin_lift_slope: float = _p(6.28, "rad-1", 0.0, 10.0, "control-fin lift-curve slope C_LF",
                               "listing 3 CLF=6.28 (2 pi, thin-airfoil)")
    fin_from_stern_ft: float = _p(1.0, "ft", 0.0, 100.0, "fin position ahead of the stern (arm L/2 - this + Xcg)",
                                  "listing 3 PFIN=(L/2-1.0+XCG)*HFIN")
    # --- fixed craft geometry (CONSTANT cards) ---------------------------------------------------
    length_ft: float = _p(20.0, "ft", 1.0, 100.0, "craft waterline length L", "listings L=20.0",
                          lo_open=True)
    width_ft: float = _p(10.0, "ft", 0.0, 50.0, "craft beam (seal width)", "listings WIDTH=10.0",
                         lo_open=True)
    ab_ft2: float = _p(200.0, "ft2", 0.0, 2000.0, "plenum upper-surface area A_b",
                       "parameter list (200 ft2); listing 3 AB=200.", lo_open=True)
    vn_ft3: float = _p(383.0, "ft3", 0.0, 10000.0, "empty plenum volume V_n", "listings VN=383.",
                       lo_open=True)
    zs_ft: float = _p(2.5, "ft", 0.0, 20.0, "keel to C.G. height Z_s (II-1)", "listings ZS=2.5")
    n_fans: int = _p(5, "1", 1, 50, "number of lift fans N (II-10)", "listings N=5.0", integer=True)
    qi0_ft3_s: float = _p(35.0, "ft3 s-1", 0.0, 500.0,
                          "static flow of one fan Q_I0; fan map Q is N (Q_I0 - P_bbar) (II-10)",
                          "listings QIO=35.", lo_open=True)
    cn: float = _p(0.9, "1", 0.0, 1.0, "leakage discharge coefficient C_n (II-11)", "listings CN=.9",
                   lo_open=True)
    deadrise_bow_deg: float = _p(60.0, "degree", 0.0, 90.0, "bow sidewall deadrise angle (II-3)",
                                 "ch. II.C; listings DR1=60.0", lo_open=True)
    deadrise_stern_deg: float = _p(80.0, "degree", 0.0, 90.0, "stern sidewall deadrise angle (II-5)",
                                   "ch. II.C; listings DR2=80.", lo_open=True)
    ws_ft: float = _p(0.9375, "ft", 0.0, 5.0, "maximum sidewall width W_s",
                      "parameter list (.9375 ft); listings WS=.9375", lo_open=True)
    # --- constants (CONSTANT card) --------------------------------------------------------------
    g_ft_s2: float = _p(32.0, "ft s-2", 0.0, 100.0, "gravitational acceleration G", "listings G=32.0",
                        lo_open=True)
    gamma: float = _p(1.4, "1", 1.0, 2.0, "ratio of specific heats of air (II-8)", "listings GAMMA=1.4",
                      lo_open=True)
    pa_lbf_ft2: float = _p(2116.0, "lbf ft-2", 1.0, 1.0e5, "atmospheric pressure P_a",
                           "listings PA=2116.0; range from 1 lbf ft-2, not 0: the plenum mass (1 + P_bbar/P_a)^(1/Gamma) "
                           "(IV-3) overflows for P_a near 0 (5e-324 gives an infinite M_b)")
    rho_slug_ft3: float = _p(2.0, "slug ft-3", 0.0, 10.0, "water density rho", "listings RHO=2.0",
                             lo_open=True)
    rhoa_slug_ft3: float = _p(0.002378, "slug ft-3", 1.0e-6, 1.0, "air density rho_a0",
                              "listings RHOA=.002378; range from 1e-6 slug ft-3 (0.04 % of sea level), not 0: the "
                              "leakage term (C_n A_l / N)^2 / rho_a0 of (IV-2) is squared and overflows below "
                              "about 1e-152 (an OverflowError at 1e-200)")

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            _check(f.name, getattr(self, f.name), f.metadata)
        for name in ("xcg_ft", "xcp_ft"):
            value = getattr(self, name)
            if abs(value) >= self.length_ft / 2:
                raise ValueError(f"{name}={value!r} is off the hull: valid is "
                                 f"-{self.length_ft / 2:g} < {name} < {self.length_ft / 2:g} (length_ft/2)")
        if self.ws0_ft > self.ws_ft:
            raise ValueError(f"ws0_ft={self.ws0_ft!r} exceeds the maximum sidewall width ws_ft={self.ws_ft!r}")

    # --- derived quantities ------------------------------------------------------------------
    @property
    def speed_ft_s(self) -> float:
        """Craft speed in ft/s, converted as the listings do (1.68 ft/s per knot)."""
        return FPS_PER_KNOT * self.speed_kts

    @property
    def mass_slug(self) -> float:
        """Craft mass M = W/G."""
        return self.weight_lbf / self.g_ft_s2

    def replace(self, **changes: Any) -> "CraftParams":
        """A copy with some fields changed; an unknown name raises ValueError listing the valid ones."""
        unknown = sorted(set(changes) - set(field_names()))
        if unknown:
            raise ValueError(f"unknown parameter {unknown[0]!r}: valid names are {', '.join(field_names())}")
        return dataclasses.replace(self, **changes)

    @classmethod
    def from_mapping(cls, mapping: dict[str, Any]) -> "CraftParams":
        """Build from the craft-parameter names found in ``mapping`` (e.g. a notebook's globals())."""
        return cls(**{name: mapping[name] for name in field_names() if name in mapping})

    def as_dict(self) -> dict[str, float]:
        return dataclasses.asdict(self)


def _check(name: str, value: Any, meta: dict) -> None:
    lo, hi = meta["lo"], meta["hi"]
    span = f"{'(' if meta['lo_open'] else '['}{lo:g}, {hi:g}] {meta['unit']}"
    if meta["integer"]:
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise ValueError(f"{name}={value!r} must be an integer in {span}")
    elif isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}={value!r} must be a real number in {span}")
    if not math.isfinite(value):
        raise ValueError(f"{name}={value!r} is not finite: valid is {span}")
    if value < lo or value > hi or (meta["lo_open"] and value == lo):
        raise ValueError(f"{name}={value!r} is out of range: valid is {span}")


def field_names() -> list[str]:
    return [f.name for f in dataclasses.fields(CraftParams)]


def describe(name: str) -> dict:
    """Unit, range, description and source of one parameter."""
    for f in dataclasses.fields(CraftParams):
        if f.name == name:
            return dict(name=name, default=f.default, **f.metadata)
    raise ValueError(f"unknown parameter {name!r}: valid names are {', '.join(field_names())}")
