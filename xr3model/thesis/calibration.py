"""The calibration rule of :mod:`xr3model.thesis.readings` evaluated over the checks: rules (a) the claims a
reading names, (b) every claim that locates a resonance or node within a quarter octave of the frequency of the
mode a reading sets (our |λ| at the chosen readings, :func:`mode_frequencies`), (c) every other statement of a
feature (:mod:`xr3model.thesis.features`) that holds a calibrated claim."""

from __future__ import annotations

import math
from functools import lru_cache

from xr3model.thesis.features import locus
from xr3model.thesis.readings import READINGS
from xr3model.thesis.tolerance import SEARCH


@lru_cache(maxsize=8)
def mode_frequencies(mode: str = "pitch", speeds: tuple[float, ...] = (10.0, 15.0, 20.0, 30.0)) -> dict[float, float]:
    """|λ| of ``mode`` of the linear model at the chosen readings (the thesis defaults), at each speed (rad/s)."""
    from xr3model.model.linear import linearize
    from xr3model.model.trim import trim
    from xr3model.params import CraftParams
    out = {}
    for v in speeds:
        modes = {m.name: m.eigenvalue for m in linearize(trim(CraftParams(speed_kts=v))).modes()}
        out[v] = float(abs(modes[mode]))
    return out


def at_mode(check, mode: str) -> bool:
    """Rule (b): ``check`` locates a maximum within a quarter octave of ``mode``'s frequency at its speed."""
    lo = locus(check)
    if lo is None or lo.kind != "max" or check.claim.kind != "model":
        return False
    freqs = mode_frequencies(mode)
    if lo.speed_kts not in freqs:
        freqs = mode_frequencies(mode, (lo.speed_kts,))
    return abs(math.log(abs(lo.omega_e) / freqs[lo.speed_kts])) <= math.log(SEARCH)


def calibrated(checks, feature: dict[str, str]) -> dict[str, list[str]]:
    """Claim key → the readings that calibrate it (``feature``: claim key → its feature)."""
    out: dict[str, list[str]] = {}
    for r in READINGS:
        keys = set(r.calibrated_on)
        if r.mode:
            keys |= {c.key for c in checks if at_mode(c, r.mode)}
        named = {feature[k] for k in keys if k in feature}
        keys |= {c.key for c in checks if feature.get(c.key) in named and c.claim.kind == "model"}
        for key in sorted(keys):
            out.setdefault(key, []).append(r.name)
    return out
