"""Frequency grids shared by the frequency-response chapters, as study settings."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from xr3model.study.settings import Part, StudySettings, setting

#: Seconds and bytes per point of ``frequency.response.frequency_response`` (one frequency at one speed, heading,
#: forcing and hull wave number), and seconds per speed (its trim and linear model): measured here by
#: ``benchmarks/study_cost.py`` at 3-5 µs and 200-500 B a point (the dataset's variables and the temporaries), held
#: with a margin of about 2.
RESPONSE_POINT_S, RESPONSE_POINT_BYTES, RESPONSE_SPEED_S = 8e-6, 1000.0, 0.01


def response_part(settings: StudySettings, curves: int, points: int, *drivers: str) -> Part:
    """The estimate (:class:`~xr3model.study.settings.Part`) of ``frequency_response`` calls over ``curves`` speeds in
    all (each trimmed and linearised) and ``points`` points in all, growing with the settings ``drivers``."""
    return Part(RESPONSE_SPEED_S * curves + RESPONSE_POINT_S * points, RESPONSE_POINT_BYTES * points,
                settings.named(*drivers))


@dataclass(frozen=True)
class FrequencyGrid(StudySettings):
    """Exponentially spaced frequencies from ``<freq>_min`` to ``<freq>_max``; subclasses name them."""

    n_frequencies: int = setting(1000, "1", "exponentially spaced frequencies (the thesis used 50)",
                                 lo=2, hi=1_000_000, integer=True)

    def bounds(self) -> tuple[str, float, float]:
        raise NotImplementedError

    def check(self):
        name, lo, hi = self.bounds()
        if not lo < hi:
            raise ValueError(f"{name}_min={lo!r} must be below {name}_max={hi!r}")

    def frequencies(self) -> np.ndarray:
        _, lo, hi = self.bounds()
        return np.geomspace(lo, hi, self.n_frequencies)


@dataclass(frozen=True)
class EncounterGrid(FrequencyGrid):
    """An encounter-frequency grid (ahead and cross seas, where ω_e is one-to-one)."""

    omega_e_min: float = setting(1.0, "rad s-1", "lowest encounter frequency (thesis WC 1.0)", lo=0.0, hi=1000.0,
                                 lo_open=True)
    omega_e_max: float = setting(25.0, "rad s-1", "highest encounter frequency (thesis WMAX 25.0)", lo=0.0,
                                 hi=1000.0, lo_open=True)

    def bounds(self):
        return "omega_e", self.omega_e_min, self.omega_e_max


@dataclass(frozen=True)
class IncidentGrid(FrequencyGrid):
    """An incident-frequency grid (any heading; in following seas ω_e folds)."""

    omega_i_min: float = setting(0.1, "rad s-1", "lowest incident frequency (the thesis: 1.0)", lo=0.0, hi=1000.0,
                                 lo_open=True)
    omega_i_max: float = setting(25.0, "rad s-1", "highest incident frequency (thesis 25.0)", lo=0.0, hi=1000.0,
                                 lo_open=True)

    def bounds(self):
        return "omega_i", self.omega_i_min, self.omega_i_max
