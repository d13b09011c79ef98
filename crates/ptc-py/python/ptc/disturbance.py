"""Built-in matched disturbances ``delta(t)`` for :func:`ptc.simulate` and
:func:`ptc.sweep` (the plant is ``x_n' = u + delta(t)``).

They are evaluated natively (the simulation releases the GIL and a sweep runs
in parallel); a plain Python callable ``f(t) -> float`` works too, but is
slower and makes the run hold the GIL. Each object is callable
(``d(t) -> float``), picklable, comparable and has a repr that rebuilds it.

:class:`Family` (:func:`sine_family`, :func:`square_family`,
:func:`piecewise_constant_family`) draws seeded, reproducible members: a
list of them as :func:`ptc.sweep`'s ``disturbance`` runs every initial
state under each, and :func:`ptc.worst_case` searches a family's
parameters.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

from . import _ptc
from ._args import integer, pair, real, reals
from ._ptc import Disturbance

__all__ = [
    "Disturbance",
    "Family",
    "constant",
    "piecewise_constant",
    "piecewise_constant_family",
    "random",
    "sine",
    "sine_family",
    "square",
    "square_family",
    "zero",
]


def zero() -> Disturbance:
    """``delta = 0``."""
    return Disturbance("zero", [])


def sine(amplitude: float, period: float, phase: float = 0.0) -> Disturbance:
    """``delta = amplitude * sin(2 pi t / period + phase)`` (Ex:Polyakov: ``sine(1.0, 5.0)``).

    Requires finite parameters and ``period > 0`` (``ValueError`` otherwise).
    """
    return Disturbance("sine", [real("amplitude", amplitude), real("period", period), real("phase", phase)])


def constant(value: float) -> Disturbance:
    """``delta = value`` (finite)."""
    return Disturbance("constant", [real("value", value)])


def random(bound: float, interval: float, seed: int) -> Disturbance:
    """A seeded bounded random signal, ``|delta| <= bound``.

    Piecewise linear between knots every ``interval`` time units, the knot
    values uniform in ``[-bound, bound]`` from a counter-based hash of
    ``(seed, knot index)``: continuous, reproducible, and independent of the
    evaluation order (so safe for adaptive steps and threads).
    """
    return Disturbance("random", [real("bound", bound), real("interval", interval)], integer("seed", seed))


def square(amplitude: float, period: float, phase: float = 0.0) -> Disturbance:
    """A square wave at the bound: ``delta = amplitude`` where
    ``sin(2 pi t / period + phase) >= 0`` and ``-amplitude`` where it is
    negative. Requires finite parameters and ``period > 0``."""
    return Disturbance("square", [real("amplitude", amplitude), real("period", period), real("phase", phase)])


def piecewise_constant(bound: float, interval: float, seed: int) -> Disturbance:
    """A seeded random piecewise-constant signal: constant on each
    ``[k interval, (k+1) interval)``, the value uniform in ``[-bound, bound)``
    from a counter-based hash of ``(seed, k)`` (reproducible)."""
    return Disturbance("piecewise_constant", [real("bound", bound), real("interval", interval)], integer("seed", seed))


@dataclass(frozen=True)
class Family:
    """A seeded family of disturbances ``|delta| <= bound``: the disturbance
    dimension of :func:`ptc.sweep` (pass ``family.members(count, seed)``)
    and the disturbance search space of :func:`ptc.worst_case`.

    * ``"sines"``: ``a sin(2 pi f t + phi)``, ``a`` uniform in
      ``[0, bound]``, ``f`` uniform in ``range`` (frequencies), ``phi`` in
      ``[0, 2 pi)``; 3 parameters;
    * ``"square"``: :func:`square` of amplitude ``bound``, the period uniform
      in ``range``, the phase in ``[0, 2 pi)``; 2 parameters;
    * ``"piecewise_constant"``: :func:`piecewise_constant` with pieces of
      length ``range[0]``, each member its own seed; 1 parameter (the seed).

    Build one with :func:`sine_family`, :func:`square_family` or
    :func:`piecewise_constant_family`.
    """

    kind: Literal["sines", "square", "piecewise_constant"]
    bound: float
    range: tuple[float, float]

    @property
    def dimension(self) -> int:
        """The number of a member's parameters (its point in the unit cube)."""
        return {"sines": 3, "square": 2, "piecewise_constant": 1}[self.kind]

    def members(self, count: int, seed: int = 0) -> list[Disturbance]:
        """The first ``count`` members for ``seed`` (reproducible; a prefix is
        stable in ``count``)."""
        count, seed = integer("count", count), integer("seed", seed)
        return _ptc._family_members(self.kind, self.bound, self.range[0], self.range[1], count, seed)

    def at(self, points: Sequence[Sequence[float]]) -> list[Disturbance]:
        """The members at ``points`` (rows in the unit cube
        ``[0, 1]^dimension``, clamped): sines ``(a / bound, (f - f_lo) /
        (f_hi - f_lo), phi / 2 pi)``, square ``((P - P_lo) / (P_hi - P_lo),
        phi / 2 pi)``, piecewise-constant ``(seed / 2^32,)``."""
        if isinstance(points, (str, bytes)) or not hasattr(points, "__iter__"):
            raise TypeError(f"argument `points`: expected a sequence of rows, got {type(points).__name__}")
        rows = [reals("points", p) for p in points]
        return _ptc._family_members(self.kind, self.bound, self.range[0], self.range[1], 0, 0, rows)


def sine_family(bound: float, frequency: tuple[float, float] = (0.1, 2.0)) -> Family:
    """Sines with random amplitude ``<= bound``, frequency in ``frequency``
    and phase (:class:`Family`)."""
    f = Family("sines", real("bound", bound), pair("frequency", frequency))
    f.members(0)  # validates
    return f


def square_family(bound: float, period: tuple[float, float] = (1.0, 10.0)) -> Family:
    """Square waves at ``bound`` with random period in ``period`` and phase
    (:class:`Family`)."""
    f = Family("square", real("bound", bound), pair("period", period))
    f.members(0)
    return f


def piecewise_constant_family(bound: float, interval: float = 1.0) -> Family:
    """Random piecewise-constant signals ``|delta| <= bound`` with pieces of
    length ``interval`` (:class:`Family`)."""
    length = real("interval", interval)
    f = Family("piecewise_constant", real("bound", bound), (length, length))
    f.members(0)
    return f
