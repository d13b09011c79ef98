"""Type aliases shared by the simulation modules (private)."""

from __future__ import annotations

from collections.abc import Callable
from typing import SupportsFloat

import numpy as np
import numpy.typing as npt

from ._ptc import AutonomousController, Disturbance, PredefinedTimeController

_Array = npt.NDArray[np.float64]
_Controller = PredefinedTimeController | AutonomousController
_Dist = Disturbance | Callable[[float], SupportsFloat] | None
