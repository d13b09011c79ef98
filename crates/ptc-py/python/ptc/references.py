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

from ._args import real, reals
from ._ptc import Reference

__all__ = ["Reference", "callable_reference", "per_chain", "polynomial", "sine"]


def _finite(name: str, value: float) -> float:
    v = real(name, value)
    if not math.isfinite(v):
        raise ValueError(f"argument `{name}`: must be finite, got {value!r}")
    return v


def sine(amplitude: float, omega: float, phase: float = 0.0) -> Reference:
    """Build the reference ``r(t) = amplitude sin(omega t + phase)``.

    Its derivatives are in closed form.

    Parameters
    ----------
    amplitude : float
        The amplitude.
    omega : float
        The angular frequency [rad per time unit].
    phase : float, default 0.0
        The phase [rad].

    Returns
    -------
    Reference
        The reference.

    Raises
    ------
    ValueError
        For a value that is not finite, naming it.

    Examples
    --------
    >>> import ptc
    >>> ref = ptc.references.sine(0.5, 1.0)
    >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
    ...                  plant=ptc.plants.dc_motor(), reference=ref)
    >>> float(abs(r.error[-1]).max()) < 1e-6
    True
    """
    return Reference.sine(_finite("amplitude", amplitude), _finite("omega", omega), _finite("phase", phase))


def polynomial(coeffs: Sequence[float], t0: float = 0.0) -> Reference:
    """Build the reference ``r(t) = sum_j coeffs[j] (t - t0)^j``.

    Lowest degree first; one coefficient is a set-point.

    Parameters
    ----------
    coeffs : sequence of float
        The coefficients, at least one, finite.
    t0 : float, default 0.0
        The time origin.

    Returns
    -------
    Reference
        The reference.

    Raises
    ------
    ValueError
        For no coefficient or a non-finite one (naming ``coeffs``), or a
        non-finite ``t0``.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
    ...                  reference=ptc.references.polynomial([2.0]))
    >>> round(float(r.x[-1, 0]), 6)
    2.0
    """
    cs = reals("coeffs", coeffs)
    if not cs:
        raise ValueError("argument `coeffs`: needs at least one coefficient")
    if not all(math.isfinite(c) for c in cs):
        raise ValueError(f"argument `coeffs`: must be finite, got {list(coeffs)!r}")
    return Reference.polynomial(cs, _finite("t0", t0))


def callable_reference(func: Callable[[float], Any]) -> Reference:
    """Wrap a Python callable ``r(t) -> [r, r', ..., r^(n)]`` as a reference.

    A wrong length or a non-finite value stops the run with ``ValueError``;
    an exception of ``func`` comes through unchanged.

    Parameters
    ----------
    func : callable
        ``func(t)`` giving the reference and its first ``n`` derivatives.

    Returns
    -------
    Reference
        The reference.

    Raises
    ------
    TypeError
        If ``func`` is not callable, naming ``reference``.

    Examples
    --------
    >>> import ptc
    >>> ref = ptc.references.callable_reference(lambda t: [1.0, 0.0, 0.0, 0.0])
    >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0, reference=ref)
    >>> round(float(r.x[-1, 0]), 6)
    1.0
    """
    return Reference.callable(func)


def per_chain(chains: Sequence[Reference | Callable[[float], Any] | None]) -> Reference:
    """Combine one reference per chain of a plant with several.

    Parameters
    ----------
    chains : sequence of Reference, callable or None
        One per chain; ``None`` regulates that chain to the origin.

    Returns
    -------
    Reference
        The combined reference.

    Raises
    ------
    TypeError
        For an entry that is neither a reference, a callable nor ``None``.

    Examples
    --------
    >>> import ptc
    >>> ref = ptc.references.per_chain([ptc.references.polynomial([0.5]), None])
    >>> r = ptc.simulate(ptc.examples.polyakov(), [0.0] * 4, 12.0,
    ...                  plant=ptc.plants.two_link_arm(), reference=ref)
    >>> round(float(r.x[-1, 0]), 6), round(float(r.x[-1, 2]), 6)
    (0.5, 0.0)
    """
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
