"""A study's own parameters: type, unit, default, valid range and source, checked like ``CraftParams``.

Each chapter module (``xr3model.study.chapters.<study>``) declares a frozen dataclass deriving from
:class:`StudySettings` whose fields are made by :func:`setting`.  Construction checks every value and
raises ``ValueError`` with one line naming the parameter, its value and what would be valid, before
anything is computed.  The notebooks' parameters cells are generated from these declarations
(``xr3 studies sync``), so a default lives in one place.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field
from typing import Any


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


def describe(cls: type[StudySettings]) -> list[dict]:
    """Name, default, type, unit, range and description of every setting of ``cls``."""
    out = []
    for f in dataclasses.fields(cls):
        default = f.default_factory() if f.default is dataclasses.MISSING else f.default
        out.append(dict(name=f.name, default=default, **f.metadata))
    return out
