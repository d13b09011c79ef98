"""Why and when a sampled run diverged: :class:`Divergence`."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Literal

import numpy as np

from ._types import _Array

__all__ = ["Divergence"]


def _same(a: Any, b: Any) -> bool:
    """``a == b`` for a field of :class:`Divergence` (arrays elementwise; NaN
    equals NaN: a diverged state can hold one)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(a, b, equal_nan=True))
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    return bool(a == b)


@dataclass(frozen=True, eq=False)
class Divergence:
    """Where, when and why a sampled-data run was stopped as diverged (:attr:`SimulationResult.divergence`).

    A sampled loop diverges when it is sampled too slowly: a predefined-time
    law near ``Tc``, where ``kappa`` grows without bound at a fixed ``h``, or
    a law whose gain grows with ``|x|`` sampled at a large state. The
    simulator stops at the first sample where a state component is not finite
    or exceeds ``bound``, or where the law's value overflowed, or where a
    state near the float limit made the next period's integration overflow;
    the result keeps the samples up to the last one within the bound.
    ``str()`` is :attr:`message`. Equal when every field is (``x``
    elementwise, NaN equal to NaN); picklable; not hashable.

    Parameters
    ----------
    t : float
        The sample time at which the criterion held.
    reason : {"beyond_bound", "non_finite_state", "control_overflow", "state_overflow"}
        Which criterion: ``|x[component]| > bound``, ``x[component]`` inf or
        NaN, the law's value at the float limit, or ``x[component]`` near the
        float limit with the next period's integration overflowed.
    component : int or None
        The offending state component, 0-based (``x[component]`` is the
        paper's ``x_(component+1)``; the ``ptc`` command's JSON counts from 1);
        ``None`` for ``"control_overflow"``.
    x : numpy.ndarray
        The state at ``t`` (for ``"control_overflow"``, the last recorded
        state), shape ``(n,)``, read-only.
    u : float
        The control held over the last period (for ``"control_overflow"``,
        the overflowed value at ``t``).
    bound : float
        The bound ``|x_i|`` was checked against (``divergence_bound``, or the
        default ``1e12 * max(1, max_i |x0_i|)``).
    kappa : float
        The gain ``kappa`` at the last recorded sample.
    max_kappa : float
        The largest ``kappa`` over the recorded samples (``max_kappa * h``:
        the largest gain-per-sample the loop ran at).
    h : float
        The sampling period ``h``.
    min_norm : float
        The smallest ``||x||_2`` over the recorded samples: where the state
        stopped converging and began to grow.
    t_min : float
        The time of ``min_norm``.
    message : str
        The simulator's one-line account (also in :attr:`SimulationResult.notes`).

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.basin(), [1.0, 5.0, 0.0], 70.0, mode="sampled", h=0.1)
    >>> r.diverged, r.divergence.reason
    (True, 'beyond_bound')
    """

    #: The sample time at which the criterion held.
    t: float
    #: Which criterion: ``"beyond_bound"`` (``|x[component]| > bound``),
    #: ``"non_finite_state"`` (``x[component]`` is inf or NaN),
    #: ``"control_overflow"`` (the law's value reached the float limit) or
    #: ``"state_overflow"`` (``x[component]`` is near the float limit and the
    #: next period's integration overflowed).
    reason: Literal["beyond_bound", "non_finite_state", "control_overflow", "state_overflow"]
    #: The offending state component, 0-based (``x[component]`` is the paper's
    #: ``x_(component+1)``; the ``ptc`` command's JSON counts from 1); ``None``
    #: for ``"control_overflow"``.
    component: int | None
    #: The state at ``t`` (beyond the bound or non-finite; for
    #: ``"control_overflow"``, the last recorded state), shape ``(n,)``, read-only.
    x: _Array
    #: The control held over the last period (for ``"control_overflow"``, the
    #: overflowed value at ``t``).
    u: float
    #: The bound ``|x_i|`` was checked against (``divergence_bound``, or the
    #: default ``1e12 * max(1, max_i |x0_i|)``).
    bound: float
    #: The gain ``kappa`` at the last recorded sample.
    kappa: float
    #: The largest ``kappa`` over the recorded samples (``max_kappa * h``: the
    #: largest gain-per-sample the loop ran at).
    max_kappa: float
    #: The sampling period ``h``.
    h: float
    #: The smallest ``||x||_2`` over the recorded samples: where the state
    #: stopped converging and began to grow.
    min_norm: float
    #: The time of ``min_norm``.
    t_min: float
    #: The simulator's one-line account (also in :attr:`SimulationResult.notes`).
    message: str

    def __post_init__(self) -> None:
        x = np.array(self.x, dtype=np.float64)
        x.setflags(write=False)
        object.__setattr__(self, "x", x)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Divergence):
            return NotImplemented
        return all(_same(getattr(self, f.name), getattr(other, f.name)) for f in fields(self))

    def __reduce__(self) -> tuple[type[Divergence], tuple[Any, ...]]:
        # Through __init__, so that an unpickled ``x`` is read-only too.
        return (type(self), tuple(getattr(self, f.name) for f in fields(self)))

    def __str__(self) -> str:
        return self.message
