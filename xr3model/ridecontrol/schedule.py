"""The ride controller scheduled over speed (ch. VII.B: "storing the optimal gains for several operating
speeds in a table look-up or interpolation method").

**Schedule** (:class:`Schedule`): designs at a few speeds, and the controller at any speed from the
element-wise linear interpolation of its stored matrices — the gains K and L and the observer's model
(A, B, C of the design model, which is in physical coordinates at every speed, so the interpolation
means something) — held at the end values outside the design range, as a table look-up would.  The
digital controller (``digital.discretize``) is interpolated the same way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np

from xr3model.params import CraftParams
from xr3model.ridecontrol.design import design
from xr3model.ridecontrol.digital import DigitalController, digital_from, discretize
from xr3model.ridecontrol.performance import ControllerMatrices


@dataclass(frozen=True)
class Schedule:
    """Designs at ``speeds_kts`` and the controller between them (module docstring)."""

    speeds_kts: np.ndarray
    designs: tuple
    _stack: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if len(self.designs) != len(self.speeds_kts) or np.any(np.diff(self.speeds_kts) <= 0):
            raise ValueError("a schedule needs one design per speed, the speeds strictly increasing")
        shapes = {d.matrices.aa.shape for d in self.designs}
        if len(shapes) != 1:
            raise ValueError("the designs of a schedule must share one wave model (the same forced rows)")
        for name in ("aa", "ba", "cy", "k", "l"):
            self._stack[name] = np.stack([getattr(d.matrices, name) for d in self.designs])

    def at(self, speed_kts: float) -> ControllerMatrices:
        """The stored matrices interpolated linearly in speed, held at the end values outside the table."""
        j, u = self._where(speed_kts)
        last = len(self.speeds_kts) - 1
        return ControllerMatrices(*((1 - u) * self._stack[n][j] + u * self._stack[n][min(j + 1, last)]
                                    for n in ("aa", "ba", "cy", "k", "l")))

    def controller(self, speed_kts: float) -> control.StateSpace:
        return self.at(speed_kts).statespace()

    def digital_at(self, speed_kts: float, dt_s: float) -> DigitalController:
        """The discrete LQG (:func:`discretize`) of each design at ``dt_s``, interpolated as :meth:`at`."""
        key = ("digital", float(dt_s))
        if key not in self._stack:
            parts = [discretize(d, dt_s) for d in self.designs]
            self._stack[key] = [np.stack([q[i] for q in parts]) for i in range(5)]
        stack = self._stack[key]
        j, u = self._where(speed_kts)
        mats = [(1 - u) * x[j] + u * x[min(j + 1, len(x) - 1)] for x in stack]
        return digital_from(*mats, dt_s)

    def _where(self, speed_kts: float):
        """(j, u): the table interval and the fraction along it (held at the ends)."""
        if len(self.speeds_kts) == 1:
            return 0, 0.0
        v = float(np.clip(speed_kts, self.speeds_kts[0], self.speeds_kts[-1]))
        j = int(np.clip(np.searchsorted(self.speeds_kts, v) - 1, 0, len(self.speeds_kts) - 2))
        return j, (v - self.speeds_kts[j]) / (self.speeds_kts[j + 1] - self.speeds_kts[j])


def schedule(p: CraftParams, speeds_kts, **kw) -> Schedule:
    """Designs (:func:`design`) at each of ``speeds_kts``."""
    speeds = np.asarray(speeds_kts, dtype=float)
    return Schedule(speeds, tuple(design(p.replace(speed_kts=float(v)), **kw) for v in speeds))
