"""Ch. II.D.2.e and the parametric eigenvalues: the linear pitch frequency against Loads and Motions, and
without planing (study ``root_locus``)."""

from __future__ import annotations

import math
from functools import partial

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.reductions import quoted
from xr3model.thesis.tolerance import digit_unit

STUDY = "root_locus"


def pitch_natural_frequency(speed: float, ds, reading, cla: float = 1.5) -> float:
    """The linear pitch ω_n at ``speed`` (no fin, the dataset's X_cp), with planing lift slope ``cla``."""
    return float(ds.omega_n_rad_s.sel(mode="pitch", speed_kts=speed, xcp_ft=float(ds.attrs.get("param_xcp_ft", 0.4)),
                                      fin_area_ft2=0.0, cla=cla))


def constant_without_planing(ds, reading):
    """Without planing (C_la = 0) the pitch ω_n is the same at every speed, to the thesis's digits (3.3)."""
    w = ds.omega_n_rad_s.sel(mode="pitch", xcp_ft=float(ds.attrs.get("param_xcp_ft", 0.4)), fin_area_ft2=0.0, cla=0.0)
    w = w.sel(speed_kts=w.speed_kts > 0).dropna("speed_kts")
    spread = float(w.max() - w.min())
    return Result(spread, spread <= digit_unit("3.3"), f"{float(w.min()):.4f} … {float(w.max()):.4f} rad/s over "
                  f"{float(w.speed_kts.min()):g} … {float(w.speed_kts.max()):g} kts")


_LM = "Loads and Motions, with its own damping; ours: the linear pitch ω_n at that speed"
PITCH = statements.PITCH_FREQUENCY

CHECKS = (
    Check("locus.lm_10kts", PITCH["lm_10kts"], STUDY, partial(pitch_natural_frequency, 10.0), note=_LM),
    Check("locus.lm_20kts", PITCH["lm_20kts"], STUDY, partial(pitch_natural_frequency, 20.0), note=_LM),
    Check("locus.lm_step_10kts", PITCH["lm_step_10kts"], STUDY, partial(pitch_natural_frequency, 10.0), note=_LM),
    Check("locus.no_planing_10kts", PITCH["linear_without_planing"], STUDY, partial(pitch_natural_frequency, 10.0, cla=0.0),
          note="ours without planing (C_la = 0), I_yy 9620"),
    Check("locus.no_planing_20kts", PITCH["linear_without_planing"], STUDY, partial(pitch_natural_frequency, 20.0, cla=0.0),
          note="ours without planing (C_la = 0), I_yy 9620"),
    Check("locus.no_planing_constant", PITCH["without_planing_constant"], STUDY, constant_without_planing),
    Check("locus.lm_period_10kts", PITCH["lm_period_10kts"], STUDY, partial(quoted, 2 * math.pi / 1.64), note="2π / 1.64 s"),
)
