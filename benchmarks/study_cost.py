"""Each study's cost estimate (its ``Settings.cost()``: seconds on this machine and peak bytes) against a measured run.

For a few settings inside the declared ranges per study, the chapter's computation (``registry.run``: what a sweep
point or the notebook's one call computes, without the figures) runs in a fresh process; the table gives the
estimate, the wall time of the run (imports included, as in a kernel) and the process's peak resident memory, and
their ratios.  The estimate should be above the measurement on every row (ratio est/measured > 1): it is what
refuses, before a run starts, one beyond the budget (``xr3model.study.settings.BUDGET_SECONDS`` and
``BUDGET_BYTES``).  The seconds per unit in the chapters were measured with this script on the project's machine
(two cores); on another machine compare the ratios.

    .venv/bin/python benchmarks/study_cost.py [STUDY ...]      # about 4 minutes for all
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

from xr3model.study import registry

#: In-range settings per study (the defaults first); a few times the defaults' size, each run under a minute.  A study
#: not named here is run at its defaults.
CASES = {
    "trim_table": [{}, {"speed_step_kts": 0.1}],
    "time_validation": [{}, {"t_end_s": 60.0}, {"dt_s": 0.0005}],
    "bode_ahead": [{}, {"n_frequencies": 300000}],
    "wavelength_nulls": [{}, {"n_frequencies": 300000}],
    "bode_cross": [{}, {"n_frequencies": 100000}],
    "bode_following": [{}, {"n_frequencies": 300000}],
    "pitch_spectra": [{}, {"n_frequencies": 100000}],
    "root_locus": [{}, {"speed_step_kts": 0.1}],
    "describing_function": [
        {"speeds_kts": [20.0], "amplitudes_ft": [0.2], "omega_factors": [1.0], "analysis_periods": 6,
         "max_periods": 60, "curve_points": 8, "lc_window_s": 15.0, "lc_max_s": 60.0, "workers": 1},
        {"speeds_kts": [20.0], "amplitudes_ft": [0.2], "omega_factors": [1.0], "analysis_periods": 6,
         "max_periods": 60, "curve_points": 100, "lc_window_s": 15.0, "lc_max_s": 600.0, "workers": 1},
        {"amplitudes_ft": [0.1, 0.2], "omega_factors": [1.0], "max_periods": 100, "curve_points": 10,
         "lc_max_s": 60.0, "workers": 1},
        {}],
    "cushion_waves": [{}, {"n_frequencies": 100000, "lw_n": 20000}],
    "irregular_seas": [{}, {"sim_duration_s": 2400.0}, {"n_frequencies": 20000}],
    "irregular_nonlinear": [{}, {"nl_duration_s": 150.0}, {"sim_components": 1500}],
    "sea_trial": [{}, {"modern_duration_s": 3000.0}, {"mc_trials": 3000}, {"n_samples": 16384},
                  {"sim_components": 10000}],
    "claims": [{}],
    "figure_index": [{}],
}

_CHILD = """
import json, resource, sys, time
t0 = time.perf_counter()
from xr3model.study import registry
registry.run(sys.argv[1], json.loads(sys.argv[2]))
self_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
workers_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
print(json.dumps(dict(seconds=time.perf_counter() - t0, kb=max(self_kb, workers_kb))))
"""


def measure(study: str, values: dict) -> dict:
    """Wall seconds (imports included) and peak resident memory of one run in a fresh process: the larger of the
    process's and of its largest child's (a forked worker's pages are mostly its parent's, shared; Linux carries a
    forked child's peak through ``exec``, so a ``git`` call reports its parent's)."""
    out = subprocess.run([sys.executable, "-c", _CHILD, study, json.dumps(values)], capture_output=True, text=True,
                         cwd=os.environ.get("XR3_ROOT", None), check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(studies: list[str]) -> None:
    print(f"{'study':20s} {'settings':58s} {'est s':>7s} {'meas s':>7s} {'ratio':>6s} {'est MiB':>8s} "
          f"{'meas MiB':>8s} {'ratio':>6s}")
    worst_s = worst_b = float("inf")
    under = []
    start = time.perf_counter()
    for study in studies:
        for values in CASES.get(study, [{}]):
            _, settings, _ = registry.resolve(study, values)
            if not hasattr(settings, "cost"):
                print(f"{study:20s} (no cost estimate declared)")
                break
            cost = settings.cost()
            got = measure(study, values)
            rs, rb = cost.seconds / got["seconds"], cost.bytes / (got["kb"] * 1024)
            worst_s, worst_b = min(worst_s, rs), min(worst_b, rb)
            if min(rs, rb) <= 1:
                under.append(f"{study} {json.dumps(values)}")
            shown = json.dumps(values)
            shown = shown if len(shown) <= 58 else shown[:55] + "..."
            print(f"{study:20s} {shown:58s} {cost.seconds:7.1f} {got['seconds']:7.1f} {rs:6.2f} "
                  f"{cost.bytes / 2**20:8.0f} {got['kb'] / 1024:8.0f} {rb:6.2f}", flush=True)
    verdict = ("the estimate is conservative on every row" if not under else
               f"the estimate is NOT conservative on {len(under)} row(s): {'; '.join(under)}")
    print(f"smallest ratio estimate/measured: time {worst_s:.2f}, memory {worst_b:.2f}: {verdict}; "
          f"{time.perf_counter() - start:.0f} s in all; load average at the end {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores")


if __name__ == "__main__":
    main(sys.argv[1:] or list(registry.ORDER))         # a chapter without cases here: its defaults
