"""Ch. IV.B's table of operating parameters and ch. III.F's eigenvalues at 20 kts (study ``trim_table``).

The table is held at the listing's own conditions: its iteration (gain 1.85, 250 passes) at its card
V = 33 ft/s; the modes at 20 kts (33.6 ft/s) from the true root."""

from __future__ import annotations

import math
from functools import partial

import numpy as np

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result
from xr3model.thesis.grids import LISTING_SPEED_KTS
from xr3model.thesis.tolerance import LIGHT_DAMPING

STUDY = "trim_table"
AT_20_KTS = "at 20 kts (33.6 ft/s) from the true root"
#: |a + bj| of the heave-pressure pair -30 ± 30j: the 'approximately' of both parts is 10 % of it.
HEAVE_PRESSURE_SCALE = abs(complex(-30, 30))
#: 'near 0 ± 4j': the 10 % of |0 + 4j| for both parts of the pitch pair.
PITCH_PAIR_SCALE = 4.0


# --- ch. IV.B: the table, from the listing's run ------------------------------------------------------------
def listing_table_value(quantity: str, ds, reading) -> float:
    """The table's ``quantity`` as the listing's run prints it, from the trim ``reading.listing_source``."""
    return float(ds[f"listing_table_{quantity}"].sel(listing_source=reading.listing_source))


def listing_residual(quantity: str, ds, reading) -> float:
    """The magnitude of a residual the listing's loop leaves."""
    return abs(listing_table_value(quantity, ds, reading))


def reverse_flow(ds, reading):
    """The larger root of (IV-2) with the table's A_l = .390: above Q_I0, i.e. inflow N (Q_I0 − P̄b) < 0."""
    qi0, cn, al, n, rho = 35.0, 0.9, 0.390, 5.0, 0.002378
    b = -2 * (qi0 + (cn * al / n) ** 2 / rho)
    big = (-b + math.sqrt(b * b - 4 * qi0**2)) / 2
    return Result(big, big > qi0, f"larger root {big:.4g} lbf/ft² > Q_I0 = 35: the fans would run backwards")


def listing_speed_kts(ds, reading) -> float:
    """The listing's 33 ft/s in knots (1.68 ft/s per kt)."""
    return LISTING_SPEED_KTS


def stored_xcg(ds, reading) -> float:
    """The X_cg the dataset was run at."""
    return float(ds.attrs.get("param_xcg_ft", np.nan))


# --- ch. III.F: the eigenvalues ------------------------------------------------------------------------------
def _fig4_eigenvalues(ds):
    return ds["fig4_eigenvalue_real"].values + 1j * ds["fig4_eigenvalue_imag"].values


def four_at_origin(ds, reading):
    """Four of Fig 4's nine eigenvalues at the origin."""
    ev = _fig4_eigenvalues(ds)
    zero = np.abs(ev) < 1e-8 * np.abs(ev).max()
    return Result(float(zero.sum()), bool(zero.sum() == 4), f"{int(zero.sum())} of {len(ev)} at the origin")


def structure(ds, reading):
    """Besides the origin: two complex pairs and one real root."""
    ev = _fig4_eigenvalues(ds)
    ev = ev[np.abs(ev) >= 1e-8 * np.abs(ev).max()]
    pairs, real = int(np.sum(ev.imag > 1e-9)), int(np.sum(np.abs(ev.imag) <= 1e-9))
    return Result(float(pairs), pairs == 2 and real == 1, f"{pairs} complex pairs and {real} real root besides the origin")


def mode_eigenvalue(part: str, mode: str, ds, reading, speed: float = 20.0) -> float:
    """The ``part`` ("real", "imag") of the eigenvalue of ``mode`` at ``speed``, the dataset's weight."""
    return float(ds[f"mode_eigenvalue_{part}"].sel(mode=mode, speed_kts=speed, weight_lbf=float(ds.attrs.get(
        "param_weight_lbf", 6500.0))))


def pitch_damped(ds, reading):
    """'Very lightly-damped': the pitch pair's real part is negative."""
    re = mode_eigenvalue("real", "pitch", ds, reading)
    return re < 0, f"Re λ = {re:+.4f}: {'damped' if re < 0 else 'unstable'}"


def pitch_lightly_damped(ds, reading):
    """0 < ζ < 0.1 for the pitch mode at 20 kts."""
    z = float(ds.zeta.sel(mode="pitch", speed_kts=20.0, weight_lbf=float(ds.attrs.get("param_weight_lbf", 6500.0))))
    return Result(z, 0 < z < LIGHT_DAMPING, f"pitch ζ = {z:+.4f} at 20 kts" + ("" if z > 0 else ": unstable, not damped"))


#: One eigenvalue, one feature: its real part, imaginary part and damping ratio (ch. III.F, II.E).
PITCH_PAIR = "pitch pair at 20 kts"
_LISTING_RUN = "ours: the listing's iteration (1.85, 250 passes) at the listing's V = 33 ft/s"
_LM_TABLE = "Loads and Motions, a six-degree-of-freedom model; ours as in the linear column"
_LOOP = "the listing's loop (1.85, 250 passes; the text says 1.9 and 200) at 33 ft/s"
EIGENVALUE_CLAIMS = statements.EIGENVALUES

CHECKS = (
    *(row for k in ("pbbar_lbf_ft2", "draft_in", "theta_deg", "omega_p_rad_s") for row in (
        Check(f"trim.{k}", statements.TRIM_TABLE_LINEAR[k], STUDY, partial(listing_table_value, k),
              note=_LISTING_RUN + ("; |λ| of the pitch pair there" if k == "omega_p_rad_s" else "")),
        Check(f"trim.lm_{k}", statements.TRIM_TABLE_LOADS_AND_MOTIONS[k], STUDY, partial(listing_table_value, k),
              note=_LM_TABLE))),
    Check("trim.residual_force_lbf", statements.TRIM_ITERATION["residual_force_lbf"], STUDY,
          partial(listing_residual, "residual_force_lbf"), note=_LOOP),
    Check("trim.residual_moment_ft_lbf", statements.TRIM_ITERATION["residual_moment_ft_lbf"], STUDY,
          partial(listing_residual, "residual_moment_ft_lbf"), note=_LOOP),
    Check("trim.larger_root_reverse_flow", statements.TRIM_ITERATION["larger_root_reverse_flow"], STUDY, reverse_flow),
    Check("trim.lm_speed_kts", statements.TRIM_ITERATION["lm_speed_kts"], STUDY, listing_speed_kts,
          note="the listing's 33 ft/s in knots (1.68 ft/s per kt, as the listings)"),
    Check("trim.lm_xcg_ft", statements.TRIM_ITERATION["lm_xcg_ft"], STUDY, stored_xcg,
          note="ours: the X_cg of the listings, -0.125"),
    # ---- ch. III.F and II.E: the modes at 20 kts ---------------------------------------------------------
    Check("modes.four_at_origin", EIGENVALUE_CLAIMS["four_at_origin"], STUDY, four_at_origin, note="the 9-state matrix of Fig 4"),
    Check("modes.structure", EIGENVALUE_CLAIMS["structure"], STUDY, structure),
    Check("modes.heave_pressure_real", EIGENVALUE_CLAIMS["heave_pressure_real"], STUDY, partial(mode_eigenvalue, "real", "heave-pressure"),
          scale=HEAVE_PRESSURE_SCALE, feature="heave-pressure pair", note=AT_20_KTS),
    Check("modes.heave_pressure_imag", EIGENVALUE_CLAIMS["heave_pressure_imag"], STUDY, partial(mode_eigenvalue, "imag", "heave-pressure"),
          scale=HEAVE_PRESSURE_SCALE, feature="heave-pressure pair", note=AT_20_KTS),
    Check("modes.real", EIGENVALUE_CLAIMS["real"], STUDY, partial(mode_eigenvalue, "real", "real"),
          note=AT_20_KTS + "; -0.33 s-1 with the exact Jacobian instead of the ch. III coefficients"),
    Check("modes.pitch_real", EIGENVALUE_CLAIMS["pitch_real"], STUDY, partial(mode_eigenvalue, "real", "pitch"), scale=PITCH_PAIR_SCALE,
          require=pitch_damped, note=AT_20_KTS + "; 'very lightly-damped': the sign must be negative", feature=PITCH_PAIR),
    Check("modes.pitch_imag", EIGENVALUE_CLAIMS["pitch_imag"], STUDY, partial(mode_eigenvalue, "imag", "pitch"), scale=PITCH_PAIR_SCALE,
          note=AT_20_KTS, feature=PITCH_PAIR),
    Check("modes.pitch_lightly_damped", EIGENVALUE_CLAIMS["pitch_lightly_damped"], STUDY, pitch_lightly_damped, feature=PITCH_PAIR),
)
