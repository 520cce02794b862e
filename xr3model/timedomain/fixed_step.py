"""One fixed-step integrator for every run that samples at a fixed rate: the classical fourth-order
Runge–Kutta scheme, on a state of any shape (a batch of runs is a trailing axis).

scipy's ``solve_ivp`` chooses its own steps; the runs in an irregular sea and the sampled-data ride-control
loop need the state at every sample (the sea tabulated at the stage times, a controller updated between
steps), which is what this scheme gives.
"""

from __future__ import annotations

import numpy as np


def rk4_step(rhs, t, x, dt, k1=None):
    """x(t + dt) by one classical RK4 step of ẋ = rhs(t, x); ``k1``: rhs(t, x) when the caller has it."""
    half = dt / 2
    k1 = rhs(t, x) if k1 is None else k1
    k2 = rhs(t + half, x + half * k1)
    k3 = rhs(t + half, x + half * k2)
    k4 = rhs(t + dt, x + dt * k3)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def rk4(rhs, x0, t0, dt, n_steps, record):
    """Classical RK4 from x0 at t0, n_steps of dt; ``record(k, t, x)`` after each step (and at k = 0)."""
    x = np.array(x0, dtype=float)
    t = t0
    record(0, t, x)
    for k in range(1, n_steps + 1):
        x = rk4_step(rhs, t, x, dt)
        t = t0 + k * dt
        record(k, t, x)
    return x
