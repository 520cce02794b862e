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
* **Wave forcing as process noise** (:func:`fit_wave_filter`): each state-derivative row the sea forces
  (ż and ω for the sidewall and seal forcing; ṁ_b too with the cushion wave) gets its own second-order
  shaping filter, ξ̈ + 2ζω₀ξ̇ + ω₀²ξ = K w with the forcing ξ̇ (the linear wave model of ship control),
  fitted to that row's forcing spectrum in encounter frequency: ω₀ at its peak, and ζ and K so that the
  filter has the spectrum's variance and its peak value exactly (variance K²/(4ζω₀), peak
  K²/(4πζ²ω₀²) for unit white w).  A filter rather than white noise on the wave channels because the sea
  is narrow-band: the estimator must know the forcing is a slowly modulated oscillation near ω₀ to
  separate it from the motion; one filter per row rather than one coherent wave because the heave
  force and pitch moment keep no fixed phase over the spectrum (the hull integrals (V-12, V-14) have
  nulls at different frequencies), and a model that ties them makes the estimator confidently wrong.
  Designed for one sea (the trial's by default) and used in every other, as a fixed-gain controller is.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from xr3model.ridecontrol.plant import Plant, Sea, design_frequencies, wave_inputs
from xr3model.sea import spectra

#: Standard gravity for the accelerometer's specification in g (ft s-2; the model's G is the listings' 32.0).
G0_FT_S2 = 32.174


@dataclass(frozen=True)
class Sensors:
    """White noise densities of the pitch-rate gyro (°/s/√Hz) and the C.G. accelerometer (g/√Hz)."""

    gyro_noise_deg_s_rthz: float = 0.005
    accel_noise_g_rthz: float = 4e-4

    def intensities(self) -> np.ndarray:
        """Continuous white-noise intensities (rad² s-1, ft² s-3): a one-sided density n is n²/2."""
        g, a = np.radians(self.gyro_noise_deg_s_rthz), self.accel_noise_g_rthz * G0_FT_S2
        for name, v in (("gyro_noise_deg_s_rthz", g), ("accel_noise_g_rthz", a)):
            if not v > 0:
                raise ValueError(f"{name}={v!r} must be > 0: the Kalman filter needs measurement noise")
        return np.diag([g**2 / 2, a**2 / 2])


@dataclass(frozen=True)
class WaveFilter:
    """One second-order shaping filter per forced state-derivative row (module docstring)."""

    rows: tuple
    omega0: np.ndarray
    zeta: np.ndarray
    gain: np.ndarray

    def matrices(self):
        """(A_w, G_w, E_w): filter dynamics (2m × 2m), white-noise input (2m × m), and the forcing of the
        five plant rows by the filter states (5 × 2m), states ordered (ξ_1, ξ̇_1, ξ_2, ξ̇_2, …)."""
        m = len(self.rows)
        aw, gw, ew = np.zeros((2 * m, 2 * m)), np.zeros((2 * m, m)), np.zeros((5, 2 * m))
        for i, (row, w0, z, k) in enumerate(zip(self.rows, self.omega0, self.zeta, self.gain)):
            aw[2 * i, 2 * i + 1] = 1.0
            aw[2 * i + 1, 2 * i], aw[2 * i + 1, 2 * i + 1] = -w0**2, -2 * z * w0
            gw[2 * i + 1, i] = k
            ew[row, 2 * i + 1] = 1.0
        return aw, gw, ew

    def spectrum(self, omega_e):
        """The filters' one-sided output spectra, (m, F): K² ω²/(π((ω₀² − ω²)² + 4ζ²ω₀²ω²))."""
        w = np.abs(np.asarray(omega_e, dtype=float))[None, :]
        w0, z, k = (np.asarray(v)[:, None] for v in (self.omega0, self.zeta, self.gain))
        return k**2 * w**2 / (np.pi * ((w0**2 - w**2) ** 2 + 4 * z**2 * w0**2 * w**2))


def fit_wave_filter(plant: Plant, sea: Sea, wave_forcing: str = "seals", hull_wavenumber: str = "projected",
                    omega_i=None) -> WaveFilter:
    """The shaping filters of the module docstring, fitted at the plant's speed."""
    p = plant.params
    wi = design_frequencies(sea) if omega_i is None else np.asarray(omega_i, dtype=float)
    we, f, _ = wave_inputs(plant, wi, sea, wave_forcing, hull_wavenumber)
    s = sea.values(wi)
    grid = np.geomspace(max(np.abs(we).min(), 1e-3), np.abs(we).max(), 3000)
    rows, w0s, zetas, gains = [], [], [], []
    for row in range(5):
        rs = np.abs(f[:, row]) ** 2 * s
        var = spectra.moment(wi, rs)
        if not var > 1e-30:
            continue
        es = spectra.encounter_spectrum(p, wi, rs, p.speed_kts, sea.heading_deg, grid)
        k = int(np.argmax(es))
        w0, peak = grid[k], es[k]
        zeta = var / (np.pi * w0 * peak)
        rows.append(row); w0s.append(w0); zetas.append(zeta); gains.append(np.sqrt(4 * zeta * w0 * var))
    if not rows:
        raise ValueError("the design sea does not force the craft: no wave model for the estimator")
    return WaveFilter(tuple(rows), np.array(w0s), np.array(zetas), np.array(gains))
