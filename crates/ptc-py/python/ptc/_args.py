"""Converting the arguments of the pure-Python functions, with the messages
of the compiled ones: ``argument `name`: expected a real number, got str``,
``argument `seed`: must be >= 0, got -1`` (``float()`` and ``int()`` alone
say ``could not convert string to float: 'x'``, naming no argument)."""

from __future__ import annotations

import operator
from typing import Any

import numpy as np
import numpy.typing as npt


def real(name: str, value: Any) -> float:
    """``value`` as a float: a Python or numpy real number (not a str, not None)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"argument `{name}`: expected a real number, got {type(value).__name__}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise TypeError(f"argument `{name}`: expected a real number, got {type(value).__name__}") from None


def integer(name: str, value: Any, minimum: int = 0) -> int:
    """``value`` as an int ``>= minimum``: a Python or numpy integer (not a float)."""
    try:
        v = operator.index(value)
    except TypeError:
        raise TypeError(f"argument `{name}`: expected an integer, got {type(value).__name__}") from None
    if v < minimum:
        raise ValueError(f"argument `{name}`: must be \u2265 {minimum}, got {v}")
    return v


def reals(name: str, value: Any) -> list[float]:
    """``value`` as a list of floats: a sequence of real numbers (not a str)."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
        raise TypeError(f"argument `{name}`: expected a sequence of real numbers, got {type(value).__name__}")
    return [real(name, v) for v in value]


def pair(name: str, value: Any) -> tuple[float, float]:
    """``value`` as a pair of floats ``(lo, hi)``."""
    vs = reals(name, value)
    if len(vs) != 2:
        raise ValueError(f"argument `{name}`: expected 2 values, got {len(vs)}")
    return (vs[0], vs[1])


def array(name: str, value: Any) -> npt.NDArray[np.float64]:
    """``value`` as a float64 array (anything ``numpy.asarray`` reads as real numbers)."""
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError(f"argument `{name}`: expected real numbers, got {type(value).__name__}")
    try:
        return np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise TypeError(f"argument `{name}`: expected real numbers (float64): {e}") from None
