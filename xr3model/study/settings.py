"""A study's own parameters: type, unit, default, valid range and source, checked like ``CraftParams``.

Each chapter module (``xr3model.study.chapters.<study>``) declares a frozen dataclass deriving from
:class:`StudySettings` whose fields are made by :func:`setting`.  Construction checks every value and
raises ``ValueError`` with one line naming the parameter, its value and what would be valid, before
anything is computed.  The notebooks' parameters cells are generated from these declarations
(``xr3 studies sync``), so a default lives in one place.

A value inside the declared ranges is not always affordable: a study's run time and memory grow with its counts,
durations and list lengths (``n_frequencies`` near 1e6 at many speeds, a long ``t_end_s``, many wave runs).  Every
chapter's ``Settings`` therefore declares ``cost()``, its estimate of the run (:class:`Cost`: the seconds of its
work counts on this machine, calibrated by ``benchmarks/study_cost.py``, and the bytes of its largest arrays), and
:func:`afford` refuses, before anything runs, a run beyond :data:`BUDGET_SECONDS` or :data:`BUDGET_BYTES`, in one
line naming the study, the settings that drive the estimate, the estimate and the budget.  ``StudySettings``
itself declares no ``cost``: a chapter without its own fails ``tests/test_pipeline_robustness.py``.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field
from typing import Any

#: What one study may ask of this machine (2 cores, 23 GiB): a run estimated beyond either is refused before
#: it starts (:func:`afford`).
BUDGET_SECONDS = 600.0
BUDGET_BYTES = 4 * 2**30
#: Peak resident memory of a process that has imported a chapter and its libraries, before its arrays (measured
#: here: 130-390 MB for the chapters at their defaults); part of every estimate.
BASE_BYTES = 500e6
#: Seconds of a run besides its work counts: the imports (of the package, xarray, scipy, the chapter) and the first
#: trims (measured here: 1-1.6 s, on two cores busy with other work too).
BASE_SECONDS = 3.0


def setting(default, unit: str, doc: str, *, lo: float | None = None, hi: float | None = None,
            lo_open: bool = False, integer: bool = False, choices: tuple[str, ...] | None = None,
            increasing: bool = False):
    """A study-setting field.  The kind follows the default: a number (``integer`` for counts), a string
    (one of ``choices``) or a list of numbers (each in [lo, hi]; ``increasing``: strictly rising)."""
    kind = ("list" if isinstance(default, (list, tuple)) else "str" if isinstance(default, str)
            else "int" if integer else "float")
    meta = dict(unit=unit, doc=doc, lo=lo, hi=hi, lo_open=lo_open, kind=kind, integer=integer,
                choices=choices, increasing=increasing)
    if kind == "list":
        return field(default_factory=lambda: list(default), metadata=meta)
    return field(default=default, metadata=meta)


def _span(meta: dict) -> str:
    lo, hi = meta["lo"], meta["hi"]
    left = "(" if meta["lo_open"] else "["
    return f"{left}{'-inf' if lo is None else f'{lo:g}'}, {'inf' if hi is None else f'{hi:g}'}] {meta['unit']}"


def _number(label: str, value: Any, meta: dict):
    """``value`` as a Python int or float within the field's range, or ValueError naming ``label``."""
    integer = meta["integer"]
    wanted = f"{'an integer' if integer else 'a real number'} in {_span(meta)}"
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{label}={value!r} must be {wanted}")
    if integer:
        if not (isinstance(value, numbers.Integral) or (math.isfinite(value) and float(value).is_integer())):
            raise ValueError(f"{label}={value!r} must be {wanted}")
        value = int(value)
    else:
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"{label}={value!r} is not finite: valid is {_span(meta)}")
    lo, hi = meta["lo"], meta["hi"]
    if (lo is not None and (value < lo or (meta["lo_open"] and value == lo))) or (hi is not None and value > hi):
        raise ValueError(f"{label}={value!r} is out of range: valid is {_span(meta)}")
    return value


def check(name: str, value: Any, meta: dict):
    """The checked, normalised value of one setting (lists become lists of Python numbers)."""
    if meta["kind"] == "str":
        if not isinstance(value, str) or (meta["choices"] and value not in meta["choices"]):
            raise ValueError(f"{name}={value!r}: valid are {', '.join(map(repr, meta['choices']))}")
        return value
    if meta["kind"] != "list":
        return _number(name, value, meta)
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        value = [value]                                  # one value stands for a list of one
    if isinstance(value, (set, frozenset, dict)):
        raise ValueError(f"{name}={value!r}: a {type(value).__name__} has no order; give a list, e.g. "
                         f"[{meta['lo'] or 0:g}]")
    if isinstance(value, str) or not hasattr(value, "__iter__"):
        raise ValueError(f"{name}={value!r} must be a list of {'integers' if meta['integer'] else 'real numbers'} "
                         f"in {_span(meta)}, e.g. [{meta['lo'] or 0:g}]")
    items = [_number(f"{name}[{i}]", v, meta) for i, v in enumerate(value)]
    if not items:
        raise ValueError(f"{name}={value!r} must hold at least one value in {_span(meta)}")
    if meta["increasing"] and any(b <= a for a, b in zip(items, items[1:])):
        raise ValueError(f"{name}={items!r} must be strictly increasing")
    if len(set(items)) != len(items):
        raise ValueError(f"{name}={items!r} holds a value twice")
    return items


@dataclass(frozen=True)
class StudySettings:
    """Base of every chapter's settings; see the module docstring."""

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            object.__setattr__(self, f.name, check(f.name, getattr(self, f.name), f.metadata))
        self.check()

    def check(self) -> None:
        """Conditions between settings (override; raise ValueError naming them)."""

    @classmethod
    def names(cls) -> list[str]:
        return [f.name for f in dataclasses.fields(cls)]

    @classmethod
    def from_mapping(cls, mapping: dict[str, Any]) -> "StudySettings":
        """Build from the setting names found in ``mapping`` (a notebook's globals())."""
        return cls(**{name: mapping[name] for name in cls.names() if name in mapping})

    def as_dict(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def named(self, *names: str) -> str:
        """``name=value, …`` of the settings ``names`` (a list of more than four values by its length), for the one
        line of :func:`afford`."""
        def shown(name):
            value = getattr(self, name)
            if isinstance(value, list) and len(value) > 4:
                return f"{name}=[{len(value)} values]"
            return f"{name}={value!r}"
        return ", ".join(map(shown, names))


def describe(cls: type[StudySettings]) -> list[dict]:
    """Name, default, type, unit, range and description of every setting of ``cls``."""
    out = []
    for f in dataclasses.fields(cls):
        default = f.default_factory() if f.default is dataclasses.MISSING else f.default
        out.append(dict(name=f.name, default=default, **f.metadata))
    return out


@dataclass(frozen=True)
class Part:
    """One stage of a run in an estimate: its seconds on this machine, the bytes of its largest arrays, and the
    settings it grows with (``name=value, …``, as :meth:`StudySettings.named` writes them)."""

    seconds: float
    bytes: float
    drivers: str


@dataclass(frozen=True)
class Cost:
    """The estimate of one run of a study: seconds on this machine (two cores; the stages' work counts times the
    seconds per unit measured here by ``benchmarks/study_cost.py``, with a margin, plus :data:`BASE_SECONDS`)
    and peak bytes (:data:`BASE_BYTES` plus every stage's arrays, as if all were held at once)."""

    parts: tuple[Part, ...]

    @property
    def seconds(self) -> float:
        return BASE_SECONDS + sum(p.seconds for p in self.parts)

    @property
    def bytes(self) -> float:
        return BASE_BYTES + sum(p.bytes for p in self.parts)


def estimate(*parts: Part) -> Cost:
    """The :class:`Cost` of a run made of the stages ``parts`` (what a chapter's ``Settings.cost()`` returns)."""
    return Cost(tuple(parts))


def span_count(first: float, last: float, step: float) -> int:
    """How many values ``numpy.arange(first, last + step / 2, step)`` gives, without making them (a step of 1e-9 kt
    would make 6e10)."""
    return math.floor((last - first) / step + 0.5) + 1


#: Seconds and bytes per operating point of ``model.eigen.sweep`` (a trim, its linear model and modes): measured
#: here by ``benchmarks/study_cost.py`` at 1.1-1.6 ms and about 1.2 kB a point, held with a margin of about 2.
EIGEN_POINT_S, EIGEN_POINT_BYTES = 3e-3, 3000.0


def eigen_part(settings: StudySettings, points: int, *drivers: str) -> Part:
    """The estimate of ``model.eigen.sweep`` over ``points`` operating points, growing with the settings ``drivers``."""
    return Part(EIGEN_POINT_S * points, EIGEN_POINT_BYTES * points, settings.named(*drivers))


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    if seconds < 172800:
        return f"{seconds / 3600:.1f} h"
    return f"{seconds / 86400:.3g} days"


def _size(n: float) -> str:
    return f"{n / 2**30:.3g} GiB" if n >= 2**30 / 10 else f"{n / 2**20:.0f} MiB"


def afford(study: str, cost: Cost) -> None:
    """Refuse, in one line (ValueError), a run of ``study`` whose estimate exceeds the budget, naming the settings of
    the stage that drives it, the estimate and the budget."""
    slow, big = cost.seconds > BUDGET_SECONDS, cost.bytes > BUDGET_BYTES
    if not (slow or big):
        return
    driver = max(cost.parts, key=(lambda p: p.seconds) if slow else (lambda p: p.bytes)).drivers
    what = " and ".join(([f"take about {_duration(cost.seconds)}"] if slow else []) +
                        ([f"need about {_size(cost.bytes)}"] if big else []))
    raise ValueError(f"study {study!r} at {driver} would {what} (estimated for this machine), over the budget of "
                     f"{_duration(BUDGET_SECONDS)} and {_size(BUDGET_BYTES)} per study: lower "
                     f"{'it' if driver.count('=') == 1 else 'them'}")
