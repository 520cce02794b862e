"""xr3model: McIntyre (1977), a linear heave–pitch model of the XR-3 CAB craft, as executable physics."""

from .params import CraftParams
from .trim import OperatingPoint, TrimError, trim
from .linear import LinearModel, linearize

__all__ = ["CraftParams", "OperatingPoint", "TrimError", "trim", "LinearModel", "linearize"]
__version__ = "0.1.0"
