"""The estimator's side of the ride-control system: the sensors' noise and the wave model the Kalman filter
carries (ch. VII.B: "an observer, based on a linear model, could be utilized as an optimal observer in a
Kalman filtering scheme").

* **Measurements** (:class:`Sensors`): a pitch-rate gyro and a vertical accelerometer at the C.G. — the
  instruments the XR-3 carried for its trials (ch. VI: "pitch rate ... gyros"; the accelerometer
  of ch. IV's C.G. acceleration), both reading zero at trim, so the controller needs no trim.  The
  accelerometer feels the wave's heave force directly.  Noise as white densities from a commodity MEMS
  part's data sheet (InvenSense MPU-6000/6050 product specification rev. 3.4: gyro rate-noise density
  0.005 °/s/√Hz, accelerometer 400 µg/√Hz).  The thesis's noise (ch. VI, appendix A) was electrical —
  ignition, fans near 40 Hz, mains at 55–60 Hz — far above the 0–2 Hz band of the motions, where an
  anti-alias filter removes it; the white in-band floor is the part that reaches the estimator.
  A one-sided density n (units/√Hz) is a continuous white noise of intensity n²/2.
* **Bow wave probe** (optional, ``probe_ahead_ft``): the wave's elevation a little ahead of the bow, noise as a
  white density in ft/√Hz (5e-3 by default: a capacitance or ultrasonic probe's resolution of a few mm in the
  band); the thesis's "observer ... to generate some of the system states" allows it.  The Kalman filter
  uses it as a third measurement, so the regulator's gain on the estimated wave is the feed-forward.
* **Wave forcing as process noise**: one coherent wave (``wave_model``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


#: Standard gravity for the accelerometer's specification in g (ft s-2; the model's G is the listings' 32.0).
G0_FT_S2 = 32.174


@dataclass(frozen=True)
class Sensors:
    """White noise densities of the pitch-rate gyro (°/s/√Hz), the C.G. accelerometer (g/√Hz) and, when
    ``probe_ahead_ft`` is not None, a wave probe that far ahead of the bow (ft/√Hz)."""

    gyro_noise_deg_s_rthz: float = 0.005
    accel_noise_g_rthz: float = 4e-4
    probe_ahead_ft: float | None = None
    probe_noise_ft_rthz: float = 5e-3

    def scaled(self, factor: float) -> "Sensors":
        """Every noise density times ``factor``."""
        return Sensors(self.gyro_noise_deg_s_rthz * factor, self.accel_noise_g_rthz * factor, self.probe_ahead_ft,
                       self.probe_noise_ft_rthz * factor)

    def intensities(self) -> np.ndarray:
        """Continuous white-noise intensities (rad² s-1, ft² s-3, ft² s): a one-sided density n is n²/2."""
        values = [("gyro_noise_deg_s_rthz", np.radians(self.gyro_noise_deg_s_rthz)),
                  ("accel_noise_g_rthz", self.accel_noise_g_rthz * G0_FT_S2)]
        if self.probe_ahead_ft is not None:
            values.append(("probe_noise_ft_rthz", self.probe_noise_ft_rthz))
        for name, v in values:
            if not v > 0:
                raise ValueError(f"{name}={v!r} must be > 0: the Kalman filter needs measurement noise")
        return np.diag([v**2 / 2 for _, v in values])
