"""Benchmark: the locking atlas's runs — the batched integrator (xr3model.timedomain.ensemble, as
xr3model.nonlinear.locking drives it) against the scalar solve_ivp path, and the right-hand side's cost per state
against its flop count.

    .venv/bin/python benchmarks/locking.py [--quick]

Prints, from one run (ratios, not absolute times, compare across machines):
1. runs × encounter periods per CPU-second: the atlas's batch (every run held to the same number of periods, the
   settling test switched off) at 3 speeds × 8 frequencies × 4 amplitudes = 96 runs in one batch, against
   ``simulate.wave_run`` (solve_ivp DOP853, rtol 1e-8, today's scalar path) and solve_ivp RK45 at the atlas's
   tolerance (rtol 1e-4), one run at a time, on three of those runs;
2. the right-hand side (``forces.derivative``): µs per state at batches of 1, 36, 400 and 2400 states, its
   arithmetic per state counted by running it on arrays that count every ufunc's elements (an elementwise
   operation one flop an element, a transcendental one ``TRANSCENDENTAL`` flops; a lower bound: operations on
   Python floats are not seen), and the flop rate that gives against this core's peak (``PEAK_FLOPS_PER_CYCLE``
   double-precision flops a cycle at the clock of /proc/cpuinfo).
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import collections  # noqa: E402
import resource  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from xr3model import CraftParams  # noqa: E402
from xr3model.model import contact, forces  # noqa: E402
from xr3model.model.trim import trim  # noqa: E402
from xr3model.nonlinear import locking  # noqa: E402
from xr3model.params import FPS_PER_KNOT  # noqa: E402
from xr3model.sea import waves  # noqa: E402
from xr3model.timedomain.simulate import wave_run  # noqa: E402

QUICK = "--quick" in sys.argv
SPEEDS = (10.0, 20.0, 30.0)
AMPLITUDES = (0.1, 0.3, 0.45, 0.6)
FACTORS = tuple(np.geomspace(0.3, 2.5, 8))
PERIODS = 18 if QUICK else 30                      # ramp 6 + two windows of 6 (quick) or 12
TRANSCENDENTAL = 20                                # flops counted for one sin, cos, exp, sqrt, power, ...
PEAK_FLOPS_PER_CYCLE = 16                          # AVX2: two 256-bit FMA units, 4 doubles, 2 flops each


def cpu_s() -> float:
    return sum(r.ru_utime + r.ru_stime for r in map(resource.getrusage, (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)))


def batched():
    """The atlas's batch, every run to PERIODS encounter periods."""
    window = 6 if QUICK else 12
    crit = locking.Criterion(window_periods=window, q_max=3 if QUICK else 6, ramp_periods=6, max_periods=PERIODS,
                             rho_tol=1e-300)
    p = CraftParams()
    stats = {}
    t0 = cpu_s()
    out = locking.map_runs(p, SPEEDS, AMPLITUDES, FACTORS, crit, stats=stats)
    cpu = cpu_s() - t0
    runs = len(out["cell"])
    return runs, int(out["periods"].max()), cpu, stats


def scalar(method: str):
    """Three runs of the grid (one per speed, at 0.3 ft near each cycle) one at a time: today's wave_run (DOP853,
    rtol 1e-8) or solve_ivp RK45 at rtol 1e-4 on the same right-hand side."""
    p = CraftParams()
    cyc = locking.cycles(p, SPEEDS)
    periods, cpu = 0, 0.0
    for s in SPEEDS:
        ps = p.replace(speed_kts=s)
        we = 1.2 * cyc[s][0]
        wi = float(waves.incident_frequencies(ps, we, s, 180.0)[0])
        sea = contact.RegularWave(0.3, wi, 180.0)
        t0 = cpu_s()
        if method == "DOP853":
            wave_run(ps, sea, settle_periods=PERIODS - 10, analysis_periods=10, samples_per_period=24, ramp_periods=6)
        else:
            period = 2 * np.pi / we
            ramped = contact.RegularWave(0.3, wi, 180.0, ramp_s=6 * period)
            solve_ivp(lambda t, x: forces.derivative(ps, x, sea=ramped, t_s=t), (0, PERIODS * period), cyc[s][2],
                      method="RK45", rtol=1e-4, atol=1e-6, t_eval=np.linspace(0, PERIODS * period, PERIODS * 24 + 1))
        cpu += cpu_s() - t0
        periods += PERIODS
    return 3, periods, cpu


class Counted(np.ndarray):
    """An array that counts the elements every ufunc it meets produces (or reduces)."""

    counts: collections.Counter = collections.Counter()

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        args = [np.asarray(i) if isinstance(i, Counted) else i for i in inputs]
        if "out" in kwargs:
            kwargs["out"] = tuple(np.asarray(o) if isinstance(o, Counted) else o for o in kwargs["out"])
        result = getattr(ufunc, method)(*args, **kwargs)
        size = np.size(args[0]) if method in ("reduce", "accumulate", "reduceat") else np.size(result)
        Counted.counts[ufunc.__name__] += size
        return result.view(Counted) if isinstance(result, np.ndarray) else result


ELEMENTWISE = {"add", "subtract", "multiply", "true_divide", "divide", "negative", "absolute", "maximum", "minimum",
               "square", "fmax", "fmin", "sign", "positive", "reciprocal", "matmul"}
FREE = {"greater", "less", "greater_equal", "less_equal", "equal", "not_equal", "logical_and", "logical_or",
        "logical_not", "isfinite", "isnan", "clip"}


def rhs_states(p, n):
    x0 = trim(p).state
    rng = np.random.default_rng(0)
    x = x0[:, None] + 1e-3 * rng.standard_normal((5, n))
    speed = np.full(n, p.speed_kts)
    we = np.geomspace(2.0, 10.0, n)
    wi = waves.incident_frequencies(p, we, speed, 180.0)[..., 0]
    sea = contact.RegularWave(np.full(n, 0.3), wi, 180.0, ramp_s=np.full(n, 1.0), speed_kts=speed)
    return x, sea, np.full(n, 3.0), speed * FPS_PER_KNOT


def rhs_cost():
    p = CraftParams()
    rows = []
    for n in (1, 36, 400, 2400):
        x, sea, t, v = rhs_states(p, n)
        if n == 1:
            args = dict(sea=contact.RegularWave(0.3, float(sea.omega_i[0]), 180.0, ramp_s=1.0), t_s=3.0)
            call = lambda: forces.derivative(p, x[:, 0], **args)             # noqa: E731
        else:
            call = lambda: forces.derivative(p, x, sea=sea, t_s=t, speed_ft_s=v)   # noqa: E731
        call()
        reps = max(5, int(4000 / n)) // (4 if QUICK else 1)
        t0 = time.perf_counter()
        for _ in range(reps):
            call()
        rows.append((n, (time.perf_counter() - t0) / reps / n * 1e6))
    x, sea, t, v = rhs_states(p, 400)
    Counted.counts.clear()
    forces.derivative(p, x.view(Counted), sea=sea, t_s=t.view(Counted), speed_ft_s=v.view(Counted))
    flops = 0
    for name, count in Counted.counts.items():
        flops += 0 if name in FREE else count if name in ELEMENTWISE else TRANSCENDENTAL * count
    return rows, flops / 400, dict(Counted.counts.most_common(8))


def clock_hz() -> float:
    try:
        mhz = [float(line.split(":")[1]) for line in open("/proc/cpuinfo") if line.startswith("cpu MHz")]
        return 1e6 * max(mhz)
    except (OSError, ValueError):
        return float("nan")


def main():
    runs, periods, cpu, stats = batched()
    rate = runs * periods / cpu
    print(f"1. runs × periods per CPU-second ({PERIODS} encounter periods a run, 24 samples a period)")
    print(f"   ensemble batch, {runs} runs:   {rate:8.1f}   ({cpu:.1f} CPU-s; {stats['steps']} batch steps, "
          f"{stats['calls']} right-hand-side calls, {stats['evaluations'] / stats['calls']:.1f} states a call)")
    for method in ("DOP853", "RK45"):
        n, per, c = scalar(method)
        label = "wave_run, DOP853 rtol 1e-8" if method == "DOP853" else "solve_ivp RK45 rtol 1e-4"
        print(f"   {label:27s} {n * per / c / n * n:8.1f}   ({c:.1f} CPU-s for {n} runs; the batch: "
              f"{rate / (n * per / c):.1f} × faster)")
    rows, flops, top = rhs_cost()
    peak = PEAK_FLOPS_PER_CYCLE * clock_hz()
    print("2. the right-hand side, forces.derivative")
    print(f"   counted arithmetic: {flops:.0f} flops a state (elementwise 1, transcendental {TRANSCENDENTAL}); "
          f"largest ufunc counts at 400 states: {top}")
    for n, us in rows:
        achieved = flops / (us * 1e-6)
        print(f"   {n:5d} states a call: {us:8.2f} µs a state = {achieved / 1e9:6.3f} GFLOP/s, "
              f"{100 * achieved / peak:5.2f} % of one core's peak ({peak / 1e9:.0f} GFLOP/s at {clock_hz() / 1e9:.2f} GHz)")


if __name__ == "__main__":
    main()
