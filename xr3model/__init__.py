"""xr3model: McIntyre (1977), a linear heave–pitch model of the XR-3 CAB craft, as executable physics.

The front door: the craft, its trim and linear model, the frequency response in waves and the
studies of the book, by name.  Each is loaded when first asked for, so ``import xr3model.params``
loads no more than the craft's parameters.  The layers, lowest first: ``params``/``series``/``paths``,
``sea``, ``model``, ``frequency``, ``timedomain``, ``nonlinear``, ``ridecontrol``, ``thesis``, ``study``,
``book``, ``pipeline`` (README: the table of what each holds)."""

from importlib import import_module
from importlib.metadata import version

#: name → the module that holds it
_EXPORTS = {
    "CraftParams": "xr3model.params",
    "OperatingPoint": "xr3model.model.trim", "TrimError": "xr3model.model.trim", "trim": "xr3model.model.trim",
    "LinearModel": "xr3model.model.linear", "linearize": "xr3model.model.linear",
    "frequency_response": "xr3model.frequency.response",
    "run_study": "xr3model.study.registry",
}
_RENAMED = {"run_study": "run"}

__all__ = sorted(_EXPORTS)
__version__ = version("xr3model")


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'xr3model' has no attribute {name!r}")
    value = getattr(import_module(_EXPORTS[name]), _RENAMED.get(name, name))
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))
