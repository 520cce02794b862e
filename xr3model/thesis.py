"""The thesis's published numbers, each with its source, for the chapters and tests to compare against.

Page numbers are not printed in the OCR text; a source names the section, table, figure or equation
and quotes the words the number stands in.  Values are as printed.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from importlib import resources

import numpy as np


@dataclass(frozen=True)
class Claim:
    value: float
    unit: str
    source: str
    quote: str = ""


# --- ch. IV.B, TABLE OF OPERATING PARAMETERS ------------------------------------------------------
_TABLE = "ch. IV.B, TABLE OF OPERATING PARAMETERS"
TRIM_TABLE_LINEAR = {
    "pbbar_lbf_ft2": Claim(24.85, "lbf ft-2", _TABLE, "A1=.390  P1bar  24.85 lbf/ft2"),
    "omega_p_rad_s": Claim(5.02, "rad s-1", _TABLE, "C=1.5 la  w p  5.02 rad/sec"),
    "draft_in": Claim(8.497, "in", _TABLE, "Ws0=.27  ld  8.497 in."),
    "theta_deg": Claim(1.21, "degree", _TABLE, "Mf0=-1875  Theta  1.21 deg"),
}
TRIM_TABLE_LOADS_AND_MOTIONS = {
    "pbbar_lbf_ft2": Claim(24.84, "lbf ft-2", _TABLE, "24.84 lbf/ft2"),
    "omega_p_rad_s": Claim(5.46, "rad s-1", _TABLE, "5.46 rad/sec"),
    "draft_in": Claim(8.55, "in", _TABLE, "8.55 in."),
    "theta_deg": Claim(1.199, "degree", _TABLE, "1.199 deg"),
}

# --- eigenvalues and pitch frequencies, ch. II.D.2.e, III.F, IV.C.4 ------------------------------
EIGENVALUES = {
    "heave_pressure": Claim(complex(-30, 30), "s-1", "ch. III.F",
                            "a complex pair, located in the vicinity of -30 +- 30j"),
    "real": Claim(-0.5, "s-1", "ch. III.F", "a real eigenvalue in the vicinity of -.5"),
    "pitch": Claim(complex(0, 4), "s-1", "ch. III.F",
                   "an additional complex pair near 0 +- 4j, representing the very lightly-damped pitch response"),
}
PITCH_FREQUENCY = {
    "lm_10kts": Claim(3.2, "rad s-1", "ch. II.D.2.e",
                      "the Loads and Motions program predicted a natural pitch frequency of 3.2 rad/sec at 10 kts"),
    "lm_20kts": Claim(5.4, "rad s-1", "ch. II.D.2.e", "and 5.4 rad/sec at 20 kts"),
    "linear_without_planing": Claim(3.3, "rad s-1", "ch. II.D.2.e",
                                    "compared with a constant pitch frequency of 3.3 rad/sec for the linear model"),
    "step_linear": Claim(5.04, "rad s-1", "ch. IV.C.4 (Fig 11)",
                         "The frequencies compare favorably, 5.04 rad/sec for the linear model"),
    "step_lm": Claim(5.28, "rad s-1", "ch. IV.C.4 (Fig 11)", "and 5.28 for the Loads and Motion program"),
    "lm_step_10kts": Claim(3.7, "rad s-1", "ch. V.E.1.a",
                           "a natural pitch period of 1.64 secs, or 3.7 rad/sec"),
}
LINEAR_PITCH_RESONANCE = {        # ahead seas, ch. V.E.1 (encounter frequency of the linear resonance)
    10.0: Claim(3.39, "rad s-1", "ch. V.E.1 and V.E.1.a (Fig 17)", "3.39 rad/sec at 10 knots"),
    20.0: Claim(4.68, "rad s-1", "ch. V.E.1.b (Fig 19)", "in the linear data (4.68 rad/sec)"),
    30.0: Claim(6.46, "rad s-1", "ch. V.E.1.c (Fig 21)", "Pitch resonates at 6.46 rad/sec in the linear system"),
}

@dataclass(frozen=True)
class Tolerance:
    """How close ours must be to a thesis number, and why (relative or absolute)."""

    rel: float | None = None
    abs: float | None = None
    reason: str = ""

    def holds(self, ours: float, theirs: float) -> bool:
        err = abs(ours - theirs)
        return err <= (self.abs if self.abs is not None else self.rel * abs(theirs))

    def describe(self) -> str:
        return f"±{self.abs:g}" if self.abs is not None else f"±{100 * self.rel:g} %"


TRIM_TOLERANCE = {
    "pbbar_lbf_ft2": Tolerance(abs=0.01, reason="closed form (IV-2); the table prints two decimals"),
    "draft_in": Tolerance(rel=0.005, reason="the thesis's iteration stops 0.46 % short of the root on our model, and "
                          "the readings of the planing arm span 0.4 % of draft"),
    "theta_deg": Tolerance(rel=0.03, reason="θ balances moments of ~2600 ft lbf; the planing-arm reading alone "
                           "(L/4 or L/4 + Xcg) moves it 1.3 %, Xcg -0.125 or -0.175 moves it 5.7 %"),
    "omega_p_rad_s": Tolerance(rel=0.05, reason="the thesis quotes this model's pitch frequency at 20 kts as 4.68 "
                               "(Fig 19 peak), 5.0, 5.02 (table) and 5.04 rad/s (Fig 11): a 7 % spread"),
}

# --- ch. IV.C, the step-weight run ---------------------------------------------------------------
STEP_RUN = {
    "weight_lbf": Claim(6500.0, "lbf", "ch. IV.B", "run at 6500 lb weight"),
    "speed_kts": Claim(20.0, "kt", "ch. IV.B", "at 20 kts"),
    "wstep_lbf": Claim(100.0, "lbf", "ch. IV.C; listing PARAMETER WSTEP=100.", "a 100 lb step weight reduction"),
    "t_end_s": Claim(3.0, "s", "ch. IV.C; listing FINTIM=3.0", "run 3.0 secs"),
    "dt_s": Claim(0.05, "s", "listing OUTDEL=.05", ""),
    "lm_xcg_from_transom_ft": Claim(9.825, "ft", "ch. IV.B", "C.G. 9.825 ft. ahead of the aft transom"),
}


def loads_and_motions_step():
    """The Loads and Motions draft and pitch series of the step run, as repaired from the listing.

    Returns ``(time_s, draft_in, pitch_deg)``; entries the OCR lost are NaN.  Every repair is listed
    in ``data/loads_and_motions_repairs.csv`` and described in ``data/README.md``.
    """
    text = resources.files("xr3model").joinpath("data/loads_and_motions_step.csv").read_text()
    table = np.genfromtxt(text.splitlines(), delimiter=",", names=True)
    return table["time_s"], table["draft_in"], table["pitch_deg"]


def loads_and_motions_repairs() -> list[dict[str, str]]:
    """The repair log of :func:`loads_and_motions_step`, one dict per repair."""
    text = resources.files("xr3model").joinpath("data/loads_and_motions_repairs.csv").read_text()
    return list(csv.DictReader(text.splitlines()))
