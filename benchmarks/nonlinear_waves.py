"""Benchmark: the batched non-linear runs in regular waves (xr3model.timedomain.ensemble) against today's scalar path.

    .venv/bin/python benchmarks/nonlinear_waves.py

Prints, from one run (ratios, not absolute times, are what compare across machines):
1. right-hand-side throughput: run-states evaluated per second by ``forces.derivative``, one state a
   call (as ``solve_ivp`` calls it), a batch of 12 states a call (one speed of the default grid) and
   of 36 (the whole grid, three speeds);
2. the describing-function chapter's default grid (10, 20, 30 kts × 0.05, 0.1, 0.2, 0.3 ft × 0.8, 1,
   1.25 times each speed's linear pitch frequency) at today's fixed length (90 settle + 20 analysed
   encounter periods, 24 samples a period): the CPU time of the ensemble as one batch of all 36 runs
   (as the chapter runs it) against one batch per speed, and both against ``simulate.wave_point``'s.
   Today's path is timed on three runs (one per speed) of 30 settle + 20 analysed periods and
   extrapolated linearly — per period, per run — to the grid; the largest differences of the forced and
   self-excited pitch amplitudes on those three runs, and between the one batch and the three;
3. the chapter's wave runs at its defaults (``nonlinear_waves.experiment``: each run started where the
   harmonic balance says it ends, run until its lines change by less than 2 % (0.01 deg floor) between
   successive 20-period windows, at most 200 periods), end to end with the predictions: wall time, how
   many runs settled and after how many periods;
4. the same grid with every run started at trim (at most 400 periods): how many settled, and the largest
   relative difference of the forced and self-excited lines between the two starts where both settled
   (the start must decide only how long a run takes, not where it ends).
Sections 2–4 report CPU time (this process and its workers), which is what the main job, two studies
at a time on two cores, pays; two worker processes for today's path, BLAS threads pinned
to 1.
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import itertools  # noqa: E402
import resource  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402

import numpy as np  # noqa: E402

from xr3model import CraftParams
from xr3model.model import contact, forces
from xr3model.model.trim import trim
from xr3model.sea import waves  # noqa: E402
from xr3model.params import FPS_PER_KNOT  # noqa: E402
from xr3model.timedomain.ensemble import SETTLE_KEYS, TOL, wave_runs  # noqa: E402
from xr3model.study.chapters.describing_function import Settings  # noqa: E402
from xr3model.nonlinear.regular_waves import experiment, pitch_frequency  # noqa: E402
from xr3model.timedomain.simulate import wave_point  # noqa: E402

SPEEDS, AMPLITUDES, FACTORS = (10.0, 20.0, 30.0), (0.05, 0.1, 0.2, 0.3), (0.8, 1.0, 1.25)
SETTLE, ANALYSIS, SAMPLES, WORKERS = 90, 20, 24, 2
SUBSET = ((10.0, 0.2, 0.8), (20.0, 0.2, 1.0), (30.0, 0.2, 1.25))      # today's path: one run per speed
SUBSET_SETTLE = 30
NEVER = dict(rel_change=1e-300, floor_deg=0.0)                       # hold every run to max_periods


def cpu_s() -> float:
    """CPU seconds of this process and its finished workers."""
    return sum(r.ru_utime + r.ru_stime for r in map(resource.getrusage, (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)))


def best(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def grid(speeds=SPEEDS):
    """(amplitude, encounter frequency, speed) of every run of the default grid at ``speeds``, speed-major."""
    runs = [(a, f * pitch_frequency(CraftParams(speed_kts=s)), s)
            for s in speeds for a, f in itertools.product(AMPLITUDES, FACTORS)]
    return tuple(np.array(v) for v in zip(*runs))


def throughput():
    p = CraftParams()
    print("1. forces.derivative, run-states evaluated per second (best of 5 × 200 calls)")
    calls, t_one = 200, None
    for speeds in ((20.0,), SPEEDS):
        amps, we, sp = grid(speeds)
        wi = waves.incident_frequencies(p, we, sp, 180.0)[..., 0]
        batch = contact.RegularWave(amps, wi, 180.0, ramp_s=10 * 2 * np.pi / we, speed_kts=sp)
        x = np.stack([trim(CraftParams(speed_kts=s)).state for s in sp], axis=1)
        t, v = np.full(len(amps), 3.0), FPS_PER_KNOT * sp
        if t_one is None:
            one = contact.RegularWave(float(amps[0]), float(wi[0]), 180.0, ramp_s=float(10 * 2 * np.pi / we[0]))
            t_one = best(lambda: [forces.derivative(p, x[:, 0], sea=one, t_s=3.0) for _ in range(calls)]) / calls
            print(f"   one state a call      {1 / t_one:10.0f} /s   ({t_one * 1e6:.0f} us a call)")
        t_batch = best(lambda: [forces.derivative(p, x, sea=batch, t_s=t, speed_ft_s=v) for _ in range(calls)]) / calls
        print(f"   {len(amps):2d} states a call      {len(amps) / t_batch:10.0f} /s   ({t_batch * 1e6:.0f} us a call, "
              f"{len(amps) * t_one / t_batch:.1f} x one a call)")


def _today(args):
    s, a, f = args
    p = CraftParams(speed_kts=s)
    t = time.perf_counter()
    r = wave_point(p, a, f * pitch_frequency(p), SUBSET_SETTLE, ANALYSIS, SAMPLES)
    return r, time.perf_counter() - t


def _ensemble(amps, we, sp):
    """The runs at their speeds in one batch, held to the fixed length: (runs, stats, CPU s)."""
    stats, cpu = {}, cpu_s()
    runs = wave_runs(CraftParams(), amps, we, speeds_kts=sp, max_periods=SETTLE + ANALYSIS, stats=stats, **NEVER)
    return runs, stats, cpu_s() - cpu


def fixed_length():
    with ProcessPoolExecutor(max_workers=WORKERS) as pool:
        today = list(pool.map(_today, SUBSET))
    params = [CraftParams(speed_kts=s) for s, _, _ in SUBSET]
    ours = [wave_runs(p, [a], [f * pitch_frequency(p)], max_periods=SUBSET_SETTLE + ANALYSIS, **NEVER)[0]
            for p, (_, a, f) in zip(params, SUBSET)]
    d_forced = max(abs(o["forced_deg"] - r["forced_deg"]) for o, (r, _) in zip(ours, today))
    d_free = max(abs(o["free_deg"] - r["free_deg"]) for o, (r, _) in zip(ours, today))
    rel = max(abs(o[k] - r[k]) / r[k] for o, (r, _) in zip(ours, today) for k in ("forced_deg", "free_deg"))
    per_period = [w / (SUBSET_SETTLE + ANALYSIS) for _, w in today]
    extrapolated = sum(per_period) * (SETTLE + ANALYSIS) * len(AMPLITUDES) * len(FACTORS)

    amps, we, sp = grid()
    one, stats, cpu_one = _ensemble(amps, we, sp)
    per_speed = [_ensemble(*(v[sp == s] for v in (amps, we, sp))) for s in SPEEDS]
    cpu_three = sum(c for _, _, c in per_speed)
    three = [r for runs, _, _ in per_speed for r in runs]
    worst = max(abs(a[k] - b[k]) / max(b["forced_deg"], b["free_deg"]) for a, b in zip(one, three) for k in SETTLE_KEYS)
    print(f"2. default grid, {len(one)} runs of {SETTLE} + {ANALYSIS} periods, {SAMPLES} samples a period, CPU time")
    print(f"   ensemble, one batch (DP5(4), tol {TOL:g})   {cpu_one:8.1f} s   ({stats['steps']} steps, "
          f"{stats['calls']} calls, {stats['evaluations'] / cpu_one:.0f} run-states/s)")
    print(f"   ensemble, one batch per speed          {cpu_three:8.1f} s   ("
          + ", ".join(f"{s:g} kts {c:.1f} s, {st['steps']} steps" for s, (_, st, c) in zip(SPEEDS, per_speed)) + ")")
    print(f"   one batch over one per speed           {cpu_one / cpu_three:8.2f}     (largest difference of the "
          f"forced and self-excited lines: {worst:.1e} of the run's larger line)")
    print(f"   simulate.wave_point (DOP853)           {extrapolated:8.1f} s   extrapolated from 3 runs of "
          f"{SUBSET_SETTLE} + {ANALYSIS} periods ({', '.join(f'{w:.1f}' for _, w in today)} s)")
    print(f"   DOP853 over one batch                  {extrapolated / cpu_one:8.1f} x")
    print(f"   on those 3 runs: max |forced diff| {d_forced:.2e} deg, max |self-excited diff| {d_free:.2e} deg,"
          f" max relative {rel:.2e}")


def _experiment(start, max_periods):
    d = Settings()
    cpu, t = cpu_s(), time.perf_counter()
    ds = experiment(CraftParams(), d.speeds_kts, d.amplitudes_ft, d.omega_factors, analysis_periods=d.analysis_periods,
                    samples_per_period=d.samples_per_period, max_periods=max_periods, rel_change=d.rel_change,
                    start=start)
    return ds, time.perf_counter() - t, cpu_s() - cpu


def converged():
    d = Settings()
    ds, wall, cpu = _experiment(d.start, d.max_periods)
    print(f"3. the chapter's wave runs at its defaults (start {d.start!r}, {d.rel_change:g} between windows of "
          f"{d.analysis_periods} periods, at most {d.max_periods}), one batch")
    print(f"   wall and CPU time, predictions included {wall:7.1f} s, {cpu:.1f} s")
    print(f"   settled                        {int(ds.sim_converged.sum()):8d} of {ds.sim_converged.size}"
          f"   ({int(ds.sim_start_cycle.sum())} started on the calm-water cycle)")
    for s in ds.speed_kts.values:
        r = ds.sel(speed_kts=s)
        print(f"   {s:4.0f} kts periods before the last window " + " ".join(
            f"{p}{'' if c else '*'}" for p, c in zip(r.sim_periods.values.ravel(), r.sim_converged.values.ravel())))
    print("   (* not settled by max_periods; grid order amplitude-major, factors 0.8, 1, 1.25)")
    return ds


def two_starts(ds):
    trimmed, wall, _ = _experiment("trim", 400)
    both = (ds.sim_converged == 1) & (trimmed.sim_converged == 1)
    print(f"4. every run started at trim instead (at most 400 periods): {wall:.1f} s, "
          f"{int(trimmed.sim_converged.sum())} of {trimmed.sim_converged.size} settled")
    for k in ("forced_deg", "free_deg"):
        # relative to the larger of the forced and self-excited lines: a vanishing line has no relative error
        scale = np.maximum(ds.forced_deg, ds.free_deg)
        rel = (abs(ds[k] - trimmed[k]) / scale).where(both)
        worst = rel.where(rel == rel.max(), drop=True)
        at = {d: float(worst[d].values[0]) for d in worst.dims}
        print(f"   {k:10s} largest difference {float(rel.max()):.2%} of the run's larger line "
              f"(over the {int(both.sum())} runs settled from both starts), at {at}: "
              f"{float(ds[k].sel(at)):.3f} against {float(trimmed[k].sel(at)):.3f} deg")
    print("   trim-start periods before the last window, by speed: " + "; ".join(
        " ".join(str(v) for v in trimmed.sim_periods.sel(speed_kts=s).values.ravel()) for s in trimmed.speed_kts.values))


def main():
    throughput()
    fixed_length()
    two_starts(converged())


if __name__ == "__main__":
    main()
