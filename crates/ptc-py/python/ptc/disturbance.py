"""Built-in matched disturbances ``delta(t)`` for :func:`ptc.simulate` and
:func:`ptc.sweep` (the plant is ``x_n' = u + delta(t)``).

They are evaluated natively (the simulation releases the GIL and a sweep runs
in parallel); a plain Python callable ``f(t) -> float`` works too, but is
slower and makes the run hold the GIL. Each object is callable
(``d(t) -> float``), picklable, comparable and has a repr that rebuilds it.
"""

from __future__ import annotations

from ._ptc import Disturbance

__all__ = ["Disturbance", "constant", "random", "sine", "zero"]


def zero() -> Disturbance:
    """``delta = 0``."""
    return Disturbance("zero", [])


def sine(amplitude: float, period: float, phase: float = 0.0) -> Disturbance:
    """``delta = amplitude * sin(2 pi t / period + phase)`` (Ex:Polyakov: ``sine(1.0, 5.0)``).

    Requires finite parameters and ``period > 0`` (``ValueError`` otherwise).
    """
    return Disturbance("sine", [float(amplitude), float(period), float(phase)])


def constant(value: float) -> Disturbance:
    """``delta = value`` (finite)."""
    return Disturbance("constant", [float(value)])


def random(bound: float, interval: float, seed: int) -> Disturbance:
    """A seeded bounded random signal, ``|delta| <= bound``.

    Piecewise linear between knots every ``interval`` time units, the knot
    values uniform in ``[-bound, bound]`` from a counter-based hash of
    ``(seed, knot index)``: continuous, reproducible, and independent of the
    evaluation order (so safe for adaptive steps and threads).
    """
    return Disturbance("random", [float(bound), float(interval)], int(seed))
