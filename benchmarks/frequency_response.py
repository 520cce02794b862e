"""Benchmark: the batched wave response against python-control, and its throughput.

    .venv/bin/python benchmarks/frequency_response.py

Prints, from one run (ratios, not absolute times, are what compare across machines):
1. 10^4 frequencies, one speed, a fixed B (the heave-force input): our modal evaluation against
   control.frequency_response of the same StateSpace, and against the per-frequency
   ``numpy.linalg.solve`` loop that RAFT-style seakeeping codes use — speed ratios and largest
   relative differences;
2. the throughput of xr3model.frequency_response on 10^6 (omega, V, beta) points, wave forcing
   included, and its peak memory.
Runs on one core (BLAS threads pinned to 1 before numpy loads).
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"

import time  # noqa: E402
import tracemalloc  # noqa: E402

import control  # noqa: E402
import numpy as np  # noqa: E402

from xr3model import CraftParams, linearize
from xr3model.model.trim import trim  # noqa: E402
from xr3model.frequency.response import _models, _outputs, frequency_response  # noqa: E402


def best(fn, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def main():
    p = CraftParams()
    omega = np.geomspace(0.1, 100.0, 10_000)
    sys = linearize(trim(p)).statespace()

    def ours():
        lam, cv, vinv_b, models = _models(p, [p.speed_kts])
        return _outputs(omega, np.ones_like(omega) + 0j, np.zeros_like(omega) + 0j, lam[0], cv[0], vinv_b[0], models[0])

    def theirs():
        return control.frequency_response(sys, omega).complex[[0, 2, 5], 0, :].T   # z, theta, pbbar to the force

    lm = linearize(trim(p))
    rows = [0, 2, 5]                                    # z, theta, pbbar

    def solve_loop():
        """One complex 5 x 5 solve per frequency, as a RAFT-style code does (its model built once)."""
        out = np.empty((len(omega), 3), dtype=complex)
        eye = np.eye(5)
        for i, w in enumerate(omega):
            out[i] = lm.c[rows] @ np.linalg.solve(1j * w * eye - lm.a, lm.b[:, 0])
        return out

    t_ours, y_ours = best(ours)
    t_ctrl, y_ctrl = best(theirs)
    t_loop, y_loop = best(solve_loop, repeat=3)
    rel = np.max(np.abs(y_ours - y_ctrl) / np.abs(y_ctrl))
    rel_loop = np.max(np.abs(y_ours - y_loop) / np.abs(y_loop))
    print("1. 10^4 frequencies, fixed B (heave force), one speed (trim and linearisation included in ours)")
    print(f"   xr3model modal   {t_ours * 1e3:9.2f} ms")
    print(f"   python-control   {t_ctrl * 1e3:9.2f} ms   speed ratio {t_ctrl / t_ours:7.1f} x (aim >= 20 x), "
          f"max rel. diff. {rel:.2e} (aim <= 1e-9)")
    print(f"   solve per freq.  {t_loop * 1e3:9.2f} ms   speed ratio {t_loop / t_ours:7.1f} x (aim >= 40 x), "
          f"max rel. diff. {rel_loop:.2e} (aim <= 1e-9)")

    speeds = np.linspace(5.0, 35.0, 10)
    headings = np.linspace(90.0, 270.0, 10)
    omega_i = np.geomspace(0.2, 10.0, 10_000)
    big = lambda: frequency_response(p, omega_i=omega_i, speed_kts=speeds, heading_deg=headings)
    t_big, ds = best(big, repeat=3)
    n, size = ds.heave.size, ds.nbytes
    del ds                                             # one dataset alive while memory is traced
    tracemalloc.start()
    big()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    print(f"2. {n:.0e} (omega_i, V, beta) points, wave forcing, 7 complex outputs, 10 trims")
    print(f"   wall time        {t_big:9.3f} s     (aim < 0.5 s)")
    print(f"   throughput       {n / t_big:9.3e} points/s")
    print(f"   peak memory      {peak / 2**20:9.0f} MiB (tracemalloc, Python allocations; aim < 300 MiB)")
    print(f"   of which output  {size / 2**20:9.0f} MiB (the dataset returned)")


if __name__ == "__main__":
    main()
