"""Time-domain validation (ch. IV.B–C, Figs 5–14): the 100 lb step weight reduction, linear against
non-linear against the Loads and Motions series of the first listing.

Two runs: the craft's own (``speed_kts``, 20 kts = 33.6 ft/s, from the trim ``trim_method``), and the
listing's (``listing_*`` variables): its card ``V=33.`` ft/s (``listing_speed_kts``) from the listing's
own 250-pass iteration, whose residuals start the linear model's accelerations, as the thesis ran it.

**The start of the listing's linear run** (``listing_start``; issue 25, item 6).  After its trim loop the listing
sets ``Z2DOT0=RES1/M`` and ``ALF0=RES2/IY`` ("ADD ANY REMAINING RESIDUALS TO ACCELERATION TERMS") from RES1 and
RES2 as the loop last computed them: inside its last pass, at the point perturbed in draft and then in θ (1 %
each) before that pass's Bairstow step, not at the point the step leads to, where the run starts.  At the
listing's 33 ft/s those residuals are −10.29 lbf and −7.65 ft lbf; at the final trim point, +8.74 lbf and
+6.51 ft lbf (the table's "residuals on the order of ten lbf").  ``"listing"`` (the default) starts the linear
model's z̈ and α from the former, read from the listing: the linear response to the difference of the two
start accelerations is added to the run from the trim point (the model is linear); ``"trim point"`` starts
them from the residuals at the final trim point (the chapter's run before issue 25, an alternative of
*Reading the source*).  The non-linear run is the physics from the trim point either way."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from xr3model.model.eigen import MODES
from xr3model.params import FPS_PER_KNOT, CraftParams
from xr3model.study.registry import finish
from xr3model.study.settings import Part, StudySettings, estimate, setting
from xr3model.thesis import statements
from xr3model.timedomain.simulate import relative_error_pct, step_dataset, weight_step


@dataclass(frozen=True)
class Settings(StudySettings):
    wstep_lbf: float = setting(100.0, "lbf", "step weight reduction at time zero (listing WSTEP 100.)",
                               lo=-20000.0, hi=20000.0)
    t_end_s: float = setting(3.0, "s", "run length (listing FINTIM 3.0)", lo=0.0, hi=600.0, lo_open=True)
    dt_s: float = setting(0.05, "s", "output interval (listing OUTDEL .05, the Loads and Motions grid)",
                          lo=0.0, hi=600.0, lo_open=True)
    trim_method: str = setting("root", "", "the trim the run starts from: the true equilibrium, or the "
                               "thesis's 250-pass iteration with its residuals", choices=("root", "thesis"))

    listing_speed_kts: float = setting(33.0 / FPS_PER_KNOT, "kt", "speed of the listing_* run (the listing's card "
                                       "V 33. ft/s, 19.64 kts)", lo=0.0, hi=60.0)
    listing_trim_method: str = setting("thesis", "", "the trim of the listing_* run (the listing's own iteration)",
                                       choices=("root", "thesis"))
    listing_start: str = setting("listing", "", "the residuals that start the listing_* linear run's accelerations "
                                 "(the listing's Z2DOT0 and ALF0): as the listing last computed them, at the perturbed "
                                 "point of its loop's last pass, or at the final trim point",
                                 choices=("listing", "trim point"))

    def check(self):
        if self.dt_s > self.t_end_s:
            raise ValueError(f"dt_s={self.dt_s!r} must not exceed t_end_s={self.t_end_s!r}")

    def cost(self):
        """Two step runs (the craft's and the listing's), each non-linear by ``solve_ivp`` over ``t_end_s`` and linear,
        sampled every ``dt_s``: measured here by ``benchmarks/study_cost.py`` at 0.06 s per simulated second and 0.1 ms
        per output sample for the two, held at 0.15 s and 0.3 ms; 4 kB a sample (the series of both models, the
        integrator's output); the two trims, 1.3 s measured, at 1.5 s."""
        samples = 2 * (round(self.t_end_s / self.dt_s) + 1)
        return estimate(Part(1.5, 0.0, "its trims (the listing's 250-pass iteration)"),
                        Part(0.15 * self.t_end_s, 0.0, self.named("t_end_s")),
                        Part(3e-4 * samples, 4000.0 * samples, self.named("t_end_s", "dt_s")))


def with_loads_and_motions(ds: xr.Dataset) -> xr.Dataset:
    """The step run ``ds`` (``simulate.step_dataset``) with the Loads and Motions series of the listing
    and the errors of ch. IV.C of each model against them."""
    t_lm, draft_lm, theta_lm = statements.loads_and_motions_step()
    lm = xr.Dataset({"lm_draft_in": ("time_s", draft_lm), "lm_theta_deg": ("time_s", theta_lm),
                     "lm_omega_deg_s": ("time_s", np.gradient(theta_lm, t_lm))}, coords={"time_s": t_lm})
    ds = ds.merge(lm.reindex(time_s=ds.time_s.values, method="nearest", tolerance=1e-9))   # NaN off the 0.05 s grid
    for short, name in (("draft", "draft_in"), ("theta", "theta_deg"), ("omega", "omega_deg_s")):
        ds[f"err_lm_{short}_pct"] = relative_error_pct(ds[name], ds[f"lm_{name}"])
    return ds


def last_loop_residuals(p: CraftParams) -> np.ndarray:
    """RES1, RES2 as the listing's trim loop last computes them: in its last (250th) pass, at the point
    perturbed by 1 % in draft and then in θ, before that pass's step (lbf, ft lbf)."""
    from xr3model.model import plenum
    from xr3model.model import trim as trim_loop
    pbbar = float(plenum.equilibrium_pressure(p))
    (ld, th), _ = trim_loop._solve_thesis(p, pbbar, iterations=249)     # the loop up to its last pass
    ld += 0.01 * ld or 0.001
    th += 0.01 * th or 0.001
    return np.asarray(trim_loop.residuals(p, pbbar, ld, th), dtype=float)


def _listing_start(r, p: CraftParams, s: Settings):
    """The run ``r`` with its linear series started from the loop's last residuals (:func:`last_loop_residuals`)
    instead of those at the trim point: the linear response to the difference of the start accelerations,
    z̈0 by ΔRES1/M (M after the step, as the run's) and α0 by ΔRES2/IY, added (the model is linear)."""
    import dataclasses

    import control
    after = p.replace(weight_lbf=p.weight_lbf - s.wstep_lbf)
    last = last_loop_residuals(p)
    d_force, d_moment = last[0] - r.op.residual_force_lbf, last[1] - r.op.residual_moment_ft_lbf
    dx = np.zeros(9)
    dx[2], dx[5] = d_force * after.g_ft_s2 / after.weight_lbf, d_moment / after.iyy_slug_ft2
    z, _, z2dot, theta, omega, _, pbbar, _, _ = control.initial_response(r.model.thesis_statespace(), r.time_s, dx).outputs
    lin = dict(r.linear)
    lin.update(pbbar_lbf_ft2=lin["pbbar_lbf_ft2"] + pbbar, z2dot_ft_s2=lin["z2dot_ft_s2"] + z2dot,
               draft_in=lin["draft_in"] + 12.0 * z, omega_deg_s=lin["omega_deg_s"] + np.degrees(omega),
               theta_deg=lin["theta_deg"] + np.degrees(theta))
    return dataclasses.replace(r, linear=lin), last


def _trimmed_run(p: CraftParams, s: Settings, trim_method: str, start: str = "trim point") -> xr.Dataset:
    r = weight_step(p, wstep_lbf=s.wstep_lbf, t_end_s=s.t_end_s, dt_s=s.dt_s, trim_method=trim_method)
    if start == "listing" and trim_method == "thesis":
        r, _ = _listing_start(r, p, s)
    modes = {m.name: m.eigenvalue for m in r.model.modes()}
    lam = np.array([modes.get(n, np.nan) for n in MODES], dtype=complex)
    ds = with_loads_and_motions(step_dataset(r)).assign(
        trim_draft_in=r.op.draft_in, trim_theta_deg=r.op.theta_deg, trim_residual_force_lbf=r.op.residual_force_lbf,
        trim_residual_moment_ft_lbf=r.op.residual_moment_ft_lbf,
        mode_eigenvalue_real=("mode", lam.real), mode_eigenvalue_imag=("mode", lam.imag)).assign_coords(mode=list(MODES))
    return ds


def listing_run(p: CraftParams, s: Settings) -> xr.Dataset:
    """The run as the listing made it: at ``s.listing_speed_kts`` from ``s.listing_trim_method``, every
    variable prefixed ``listing_`` (the Loads and Motions series are the same)."""
    ds = _trimmed_run(p.replace(speed_kts=float(s.listing_speed_kts)), s, s.listing_trim_method, s.listing_start)
    ds = ds.rename({v: f"listing_{v}" for v in ds.data_vars})
    return ds.assign(listing_speed_ft_s=FPS_PER_KNOT * float(s.listing_speed_kts))


def listing_view(ds: xr.Dataset) -> xr.Dataset:
    """The listing's run of a time-validation dataset under the names of the craft's own run (so
    :func:`end_of_run` and the figures take it as they take the other)."""
    names = [v for v in ds.data_vars if v.startswith("listing_") and v != "listing_speed_ft_s"]
    return ds[names].rename({v: v[len("listing_"):] for v in names})


def run(p: CraftParams, s: Settings) -> xr.Dataset:
    ds = xr.merge([_trimmed_run(p, s, s.trim_method), listing_run(p, s)])
    return finish(ds, "time_validation", p, s)


#: The five quantities of Figs 5–14: (variable, error suffix, label, thesis figures).
ROWS = (("pbbar_lbf_ft2", "pbbar", "P̄b [lbf/ft²]", "Figs 5, 6"),
        ("z2dot_ft_s2", "z2dot", "C.G. acceleration, down [ft/s²]", "Figs 7, 8"),
        ("draft_in", "draft", "draft [in]", "Figs 9, 10"),
        ("omega_deg_s", "omega", "pitch rate [deg/s]", "Figs 11, 12"),
        ("theta_deg", "theta", "pitch angle [deg]", "Figs 13, 14"))


def end_of_run(ds: xr.Dataset) -> pd.DataFrame:
    """Each quantity at the end of the run, linear against non-linear, and against Loads and Motions at
    its last printed time (the thesis sizes these errors in ch. IV.C)."""
    rows = []
    for var, short, label, _ in ROWS:
        row = {"quantity": label, "linear": float(ds[var].sel(model="linear").isel(time_s=-1)),
               "non-linear": float(ds[var].sel(model="nonlinear").isel(time_s=-1)),
               "linear vs non-linear [%]": float(ds[f"err_nl_{short}_pct"].isel(time_s=-1))}
        if f"err_lm_{short}_pct" in ds and short != "omega":
            last = ds[f"lm_{var}"].dropna("time_s").time_s[-1]
            row.update({"Loads and Motions at [s]": float(last), "Loads and Motions": float(ds[f"lm_{var}"].sel(time_s=last)),
                        "linear vs L&M [%]": float(ds[f"err_lm_{short}_pct"].sel(model="linear", time_s=last)),
                        "non-linear vs L&M [%]": float(ds[f"err_lm_{short}_pct"].sel(model="nonlinear", time_s=last))})
        rows.append(row)
    return pd.DataFrame(rows).set_index("quantity")
