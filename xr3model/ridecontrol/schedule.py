"""The ride controller scheduled over speed (ch. VII.B: "storing the optimal gains for several operating
speeds in a table look-up or interpolation method").

**Schedule** (:class:`Schedule`): designs at a few speeds, and at any speed the stored design nearest to it
(the table look-up; outside the table its end designs).  Not an interpolation of the stored matrices: the
coherent wave model's states are the modal coordinates of each speed's own fit (``wave_model``), so its
matrices and the gains on them do not correspond element by element from one design to the next — an
element-wise interpolation between 20 and 25 kts gave an unstable loop (a closed-loop pole at +3.05 s⁻¹).
The digital controller (``digital.discretize``) is looked up the same way.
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
    """Designs at ``speeds_kts`` and the table look-up between them (module docstring)."""

    speeds_kts: np.ndarray
    designs: tuple
    _digital: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if len(self.designs) != len(self.speeds_kts) or np.any(np.diff(self.speeds_kts) <= 0):
            raise ValueError("a schedule needs one design per speed, the speeds strictly increasing")

    def nearest(self, speed_kts: float) -> int:
        """Index of the stored design nearest to ``speed_kts`` (the lower one at a midpoint)."""
        return int(np.argmin(np.abs(np.asarray(self.speeds_kts) - float(speed_kts))))

    def at(self, speed_kts: float) -> ControllerMatrices:
        """The nearest stored design's controller."""
        return self.designs[self.nearest(speed_kts)].matrices

    def controller(self, speed_kts: float) -> control.StateSpace:
        return self.at(speed_kts).statespace()

    def digital_at(self, speed_kts: float, dt_s: float) -> DigitalController:
        """The discrete LQG (:func:`discretize`) at ``dt_s`` of the nearest stored design."""
        j = self.nearest(speed_kts)
        key = (j, float(dt_s))
        if key not in self._digital:
            self._digital[key] = digital_from(*discretize(self.designs[j], dt_s), dt_s)
        return self._digital[key]


def schedule(p: CraftParams, speeds_kts, **kw) -> Schedule:
    """Designs (:func:`design`) at each of ``speeds_kts``."""
    speeds = np.asarray(speeds_kts, dtype=float)
    return Schedule(speeds, tuple(design(p.replace(speed_kts=float(v)), **kw) for v in speeds))
