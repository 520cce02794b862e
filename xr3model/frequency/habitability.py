"""Habitability: the ISO 2631-1 frequency weightings, motion-sickness dose and published seakeeping criteria.

* ISO 2631-1:1997 (Mechanical vibration and shock — evaluation of human exposure to whole-body
  vibration), Annex A: each weighting is the product of a band-limiting high pass and low pass
  (second-order Butterworth, Q = 1/√2), an acceleration–velocity transition and an upward step, with the
  parameters of its Table A.2 (:data:`FILTERS`); its Table 3 tabulates the result at the one-third-octave
  frequencies (:data:`TABLE_3`), against which the tests hold the filters.  W_k: vertical vibration,
  health and comfort (0.5–80 Hz); W_f: motion sickness (0.1–0.5 Hz).
* Motion sickness, Annex D: MSDV_z = (∫ a_w² dt)^½ with a_w the W_f-weighted vertical acceleration
  (m s^-1.5; for a stationary sea a_w,rms √T), and the percentage of unadapted adults who may vomit,
  MSI = K_m MSDV_z with K_m = 1/3 for a mixed population of men and women.
* Criteria (:data:`CRITERIA`): RMS limits for small fast craft from NORDFORSK (1987), *Assessment of ship
  performance in a seaway* (fast small craft: vertical acceleration 0.65 g at the forward perpendicular,
  0.275 g at the bridge; as tabulated in Faltinsen, *Hydrodynamics of High-Speed Marine Vehicles*, 2005,
  Table 1.2), NATO STANAG 4154 (1.5° RMS pitch; MSI 20 %, there over 4 h), ISO 2631-1 Annex C (above
  0.8 m s⁻² W_k-weighted the ride is "uncomfortable"), and for the bow seal — which has no published
  criterion — NORDFORSK's slamming limit (probability 0.03 per encounter cycle) taken for the
  probability that a cycle of the seal's relative immersion gaps, the onset of the thesis's non-linear
  mode (ch. V.E.1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

G_M_S2 = 9.80665
FT_M = 0.3048
Q_BUTTERWORTH = 1 / np.sqrt(2)

#: ISO 2631-1 Table A.2: f1, f2, f3, f4 (Hz), Q4, f5 (Hz), Q5, f6 (Hz), Q6 (f3 = inf: no velocity term).
FILTERS = {
    "wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91),
    "wf": dict(f1=0.08, f2=0.63, f3=np.inf, f4=0.25, q4=0.86, f5=0.0625, q5=0.80, f6=0.10, q6=0.80),
}

#: ISO 2631-1:1997 Table 3, weighting factors × 1000 at the nominal one-third-octave frequencies (Hz).
TABLE_3 = {
    "wk": {0.1: 31.2, 0.125: 48.6, 0.16: 79.0, 0.2: 121, 0.25: 182, 0.315: 263, 0.4: 352, 0.5: 418, 0.63: 459,
           0.8: 477, 1.0: 482, 1.25: 484, 1.6: 494, 2.0: 531, 2.5: 631, 3.15: 804, 4.0: 967, 5.0: 1039, 6.3: 1054,
           8.0: 1036, 10.0: 988, 12.5: 902, 16.0: 768, 20.0: 636, 25.0: 513, 31.5: 405, 40.0: 314, 50.0: 246,
           63.0: 186, 80.0: 132},
    "wf": {0.02: 24.2, 0.025: 37.7, 0.0315: 59.7, 0.04: 97.1, 0.05: 157, 0.063: 267, 0.08: 461, 0.1: 695,
           0.125: 895, 0.16: 1006, 0.2: 992, 0.25: 854, 0.315: 619, 0.4: 384, 0.5: 224, 0.63: 116, 0.8: 53.0,
           1.0: 23.5, 1.25: 9.98, 1.6: 3.77, 2.0: 1.55, 2.5: 0.64, 3.15: 0.25, 4.0: 0.097},
}

#: Annex D: K_m for a mixed population of unadapted male and female adults.
K_M = 1 / 3


def weighting(name: str, f_hz):
    """Complex ISO 2631-1 weighting H(j 2π f) (Annex A) of ``name`` ("wk" or "wf") at ``f_hz``."""
    if name not in FILTERS:
        raise ValueError(f"weighting {name!r}: valid are {', '.join(map(repr, FILTERS))}")
    c = FILTERS[name]
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * c[k] for k in ("f1", "f2", "f3", "f4", "f5", "f6"))
    high = s**2 / (s**2 + w1 * s / Q_BUTTERWORTH + w1**2)
    low = w2**2 / (s**2 + w2 * s / Q_BUTTERWORTH + w2**2)
    transition = (1 + s / w3) / (1 + s / (c["q4"] * w4) + s**2 / w4**2)
    step = (1 + s / (c["q5"] * w5) + s**2 / w5**2) / (1 + s / (c["q6"] * w6) + s**2 / w6**2) * (w5 / w6) ** 2
    return high * low * transition * step


def msdv(weighted_rms_m_s2, duration_s):
    """Motion-sickness dose value of a stationary motion, MSDV_z = a_w,rms √T (m s^-1.5, Annex D)."""
    return weighted_rms_m_s2 * np.sqrt(duration_s)


def msi_percent(msdv_m_s15):
    """Motion-sickness incidence, the percentage who may vomit, K_m MSDV_z (Annex D), held below 100."""
    return np.minimum(K_M * msdv_m_s15, 100.0)


@dataclass(frozen=True)
class Criterion:
    key: str
    limit: float
    unit: str
    what: str
    source: str


CRITERIA = (
    Criterion("pitch", 1.5, "degree", "RMS pitch", "NATO STANAG 4154 (all tasks)"),
    Criterion("accel_bow", 0.65, "g", "RMS vertical acceleration at the bow",
              "NORDFORSK 1987, fast small craft, forward perpendicular"),
    Criterion("accel_cg", 0.275, "g", "RMS vertical acceleration at the C.G. (the crew)",
              "NORDFORSK 1987, fast small craft, bridge"),
    Criterion("comfort", 0.8, "m s-2", "W_k-weighted RMS vertical acceleration at the C.G.",
              "ISO 2631-1 Annex C: 'uncomfortable' from 0.8 m/s2"),
    Criterion("msi", 20.0, "percent", "motion-sickness incidence at the C.G. over the exposure",
              "STANAG 4154 (20 %, over 4 h there); ISO 2631-1 Annex D"),
    Criterion("gapping", 0.03, "1", "probability that a cycle of the bow seal's relative immersion gaps",
              "NORDFORSK 1987 slamming probability (L < 100 m), taken for seal gapping"),
)
