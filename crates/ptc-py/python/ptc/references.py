"""References for tracking: ``ptc.simulate(..., reference=...)``.

A reference gives ``r(t)`` and its derivatives ``r, r', ..., r^(n)``; the run
then drives the error ``e = x - (r, r', ..., r^(n-1))`` (in the chain's
coordinates) to zero before ``t0 + Tc``, with ``u = r^(n)(t) + C(t, e)``
(docs/method.md §9.1). Native references are evaluated without Python; a
Python callable ``r(t) -> [r, r', ..., r^(n)]`` (length ``n + 1``) works too,
slower. For a plant with several chains, :func:`per_chain` gives one per chain.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ._ptc import Reference

__all__ = ["Reference", "callable_reference", "per_chain", "polynomial", "sine"]


def _finite(name: str, value: float) -> float:
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"argument `{name}`: must be finite, got {value!r}")
    return v


def sine(amplitude: float, omega: float, phase: float = 0.0) -> Reference:
    """``r(t) = amplitude sin(omega t + phase)``, with its derivatives in closed form."""
    return Reference.sine(_finite("amplitude", amplitude), _finite("omega", omega), _finite("phase", phase))


def polynomial(coeffs: Sequence[float], t0: float = 0.0) -> Reference:
    """``r(t) = sum_j coeffs[j] (t - t0)^j`` (lowest degree first; one
    coefficient is a set-point). Raises ``ValueError`` for no coefficient or
    a non-finite one."""
    cs = [float(c) for c in coeffs]
    if not cs:
        raise ValueError("argument `coeffs`: needs at least one coefficient")
    if not all(math.isfinite(c) for c in cs):
        raise ValueError(f"argument `coeffs`: must be finite, got {list(coeffs)!r}")
    return Reference.polynomial(cs, _finite("t0", t0))


def callable_reference(func: Callable[[float], Any]) -> Reference:
    """A Python callable ``r(t) -> [r, r', ..., r^(n)]`` as a reference. A
    wrong length or a non-finite value stops the run with ``ValueError``; an
    exception of ``func`` comes through unchanged."""
    return Reference.callable(func)


def per_chain(chains: Sequence[Reference | Callable[[float], Any] | None]) -> Reference:
    """One reference per chain of a plant with several (``None``: regulation of that chain)."""
    return Reference.per_chain([as_reference(c) or polynomial([0.0]) for c in chains])


def _chain_row(func: Callable[[float], Any], j: int, chains: int) -> Callable[[float], Any]:
    """Row ``j`` of the ``(chains, n + 1)`` array ``func(t)``."""

    def row(t: float) -> Any:
        a = np.asarray(func(t), dtype=np.float64)
        if a.ndim != 2 or a.shape[0] != chains:
            raise ValueError(
                f"argument `reference`: r(t) must return an array of shape ({chains}, n + 1), one row per chain, "
                f"got shape {a.shape}"
            )
        return a[j]

    return row


def as_reference(obj: Reference | Callable[[float], Any] | None, chains: int = 1) -> Reference | None:
    """``obj`` as a :class:`Reference`: a native one as it is, a callable
    wrapped, ``None`` kept; raises ``TypeError`` otherwise. For ``chains >=
    2`` a callable returns an ``(chains, n + 1)`` array, one row per chain
    (called once per chain and evaluation); another shape stops the run with
    ``ValueError``."""
    if obj is None or isinstance(obj, Reference):
        return obj
    if callable(obj) and chains > 1:
        return per_chain([_chain_row(obj, j, chains) for j in range(chains)])
    if callable(obj):
        return callable_reference(obj)
    if isinstance(obj, np.ndarray):
        raise TypeError("argument `reference`: expected a ptc.references object or a callable r(t), got an array")
    raise TypeError(f"argument `reference`: expected a ptc.references object or a callable r(t), got {type(obj).__name__}")
