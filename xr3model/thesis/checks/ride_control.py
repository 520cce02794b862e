"""Ch. VII.B, ride control: our LQG on the listing-3 fin, tested in irregular seas (study ``ride_control``)."""

from __future__ import annotations

from functools import partial

from xr3model.thesis import statements
from xr3model.thesis.evaluate import Check, Result

STUDY = "ride_control"
#: 'Reduced by an order of magnitude': closed over open below this.
ORDER_OF_MAGNITUDE = 0.10


def pitch_acceleration_ratio(ds, reading, sea=None):
    """Closed/open RMS pitch acceleration with the project's sensors: the largest over the verdict speeds in the design
    sea (``sea`` 0: each speed's own design), or the smallest over every speed and sea of the scheduled controller
    (``sea`` None); the detail gives the mean-square ratio and the other sensor sets beside it."""
    if sea is None:
        r = ds.ratio_pitch_acceleration
        v = float(r.min())
        at = r.where(r == r.min(), drop=True)
        best = ds.sensor_ratio_amplitude.min("verdict_speed_kts")
        others = ", ".join(f"{n} {float(best.sel(sensor_set=n)):.3f}" for n in best.sensor_set.values if n != "project")
        return Result(v, v < ORDER_OF_MAGNITUDE, f"smallest closed/open ratio {v:.3f} at {float(at.speed_kts[0]):g} kt, "
                                                 f"H_s {float(ds.sea_state_hs_ft.sel(sea_state=at.sea_state[0])):g} ft "
                                                 f"(the other sensor sets' best in the design sea: {others})")
    x = ds.sensor_ratio_amplitude.sel(sensor_set="project")
    ms = ds.sensor_ratio_mean_square.sel(sensor_set="project")
    v = float(x.max())
    speeds = ", ".join(f"{float(s):g}" for s in x.verdict_speed_kts.values)
    return Result(v, v < ORDER_OF_MAGNITUDE, f"closed/open RMS from {float(x.min()):.3f} to {v:.3f} at {speeds} kts in "
                                             f"the design sea (H_s {float(ds.sea_state_hs_ft.sel(sea_state=sea)):g} ft); "
                                             f"as mean squares {float(ms.min()):.3f} to {float(ms.max()):.3f}")


def not_severe(ds, reading):
    """A stable, robust schedule at every frozen speed, the sampled loop stable, and over the verdict's speeds a fin
    that seldom reaches its deflection or rate limit in any of the chapter's seas."""
    stable = float(ds.cl_max_real.max()) < 0 and float(ds.digital_pole_radius.max()) < 1
    sm = float(ds.stability_margin.min())
    span = slice(float(ds.verdict_speed_kts.min()), float(ds.verdict_speed_kts.max()))

    def over_design_speeds(x):
        return float(x.sel(speed_kts=span).max())
    sat = max(over_design_speeds(ds.saturation_fraction), over_design_speeds(ds.rate_saturation_fraction))
    low = max(float(ds.saturation_fraction.max()), float(ds.rate_saturation_fraction.max()))
    ok = stable and sm > 0.4 and sat < 0.01
    return Result(float(ok), ok, f"closed loop {'stable' if stable else 'UNSTABLE'} at every frozen speed "
                                 f"{float(ds.speed_kts.min()):g}-{float(ds.speed_kts.max()):g} kts (sampled loop too); "
                                 f"min |1 + L| {sm:.2f}; fin at a limit at most {100 * sat:.2g} % of the time over "
                                 f"{span.start:g}-{span.stop:g} kts ({100 * low:.2g} % below them, where the fin has "
                                 f"little lift)")


RIDE = statements.RIDE_CONTROL

CHECKS = (
    Check("ride.pitch_acceleration_ratio_trial", RIDE["pitch_acceleration_ratio"], STUDY,
          partial(pitch_acceleration_ratio, sea=0),
          criterion="closed/open RMS pitch acceleration < 0.10 at every verdict speed in the design (trial) sea, the "
                    "project's gyro and accelerometer",
          note="our design (weights, sensors, servo of the chapter's settings); ref [9] is not available, and the "
               "thesis does not say amplitude or power: the mean-square ratio is in the detail"),
    Check("ride.pitch_acceleration_ratio_best", RIDE["pitch_acceleration_ratio"], STUDY, pitch_acceleration_ratio,
          criterion="closed/open RMS pitch acceleration < 0.10 at some speed and sea"),
    Check("ride.not_severe", RIDE["not_severe"], STUDY, not_severe,
          criterion="stable at every frozen speed (continuous and sampled), min |1 + L| > 0.4, at a limit < 1 % of the "
                    "time over the verdict's speeds in every sea of the chapter"),
)
