"""impactlab: the Liu & von Rosenberg (1973) one-dimensional head-impact model."""

from .params import DEFAULT_T_MAX, Params, Scales
from .presets import PRESETS, preset

__all__ = ["Params", "Scales", "PRESETS", "preset", "DEFAULT_T_MAX"]
__version__ = "0.1.0"
