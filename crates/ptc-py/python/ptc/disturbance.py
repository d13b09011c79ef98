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
    """Build the zero disturbance ``delta = 0``.

    Returns
    -------
    Disturbance
        The disturbance.

    Examples
    --------
    >>> import ptc
    >>> ptc.disturbance.zero()(1.0)
    0.0
    """
    return Disturbance("zero", [])


def sine(amplitude: float, period: float, phase: float = 0.0) -> Disturbance:
    """Build ``delta = amplitude * sin(2 pi t / period + phase)`` (Ex:Polyakov: ``sine(1.0, 5.0)``).

    Parameters
    ----------
    amplitude : float
        The amplitude (the bound ``L``).
    period : float
        The period, ``> 0``.
    phase : float, default 0.0
        The phase [rad].

    Returns
    -------
    Disturbance
        The disturbance.

    Raises
    ------
    ValueError
        For a parameter that is not finite, or ``period <= 0``.

    Examples
    --------
    >>> import ptc
    >>> d = ptc.disturbance.sine(1.0, 5.0)
    >>> round(d(1.25), 12), d.bound
    (1.0, 1.0)
    """
    return Disturbance("sine", [real("amplitude", amplitude), real("period", period), real("phase", phase)])


def constant(value: float) -> Disturbance:
    """Build the constant disturbance ``delta = value``.

    Parameters
    ----------
    value : float
        The value, finite.

    Returns
    -------
    Disturbance
        The disturbance.

    Raises
    ------
    ValueError
        For a value that is not finite.

    Examples
    --------
    >>> import ptc
    >>> ptc.disturbance.constant(0.5)(3.0)
    0.5
    """
    return Disturbance("constant", [real("value", value)])


def random(bound: float, interval: float, seed: int) -> Disturbance:
    """Build a seeded bounded random signal, ``|delta| <= bound``.

    Piecewise linear between knots every ``interval`` time units, the knot
    values uniform in ``[-bound, bound]`` from a counter-based hash of
    ``(seed, knot index)``: continuous, reproducible, and independent of the
    evaluation order (so safe for adaptive steps and threads).

    Parameters
    ----------
    bound : float
        The bound, ``>= 0``.
    interval : float
        The knot spacing, ``> 0``.
    seed : int
        The seed.

    Returns
    -------
    Disturbance
        The disturbance.

    Raises
    ------
    ValueError
        For a parameter out of range.

    Examples
    --------
    >>> import ptc
    >>> d = ptc.disturbance.random(1.0, 0.5, seed=7)
    >>> d(2.3) == ptc.disturbance.random(1.0, 0.5, seed=7)(2.3), abs(d(2.3)) <= 1.0
    (True, True)
    """
    return Disturbance("random", [real("bound", bound), real("interval", interval)], integer("seed", seed))


def square(amplitude: float, period: float, phase: float = 0.0) -> Disturbance:
    """Build a square wave at the bound.

    ``delta = amplitude`` where ``sin(2 pi t / period + phase) >= 0`` and
    ``-amplitude`` where it is negative.

    Parameters
    ----------
    amplitude : float
        The amplitude.
    period : float
        The period, ``> 0``.
    phase : float, default 0.0
        The phase [rad].

    Returns
    -------
    Disturbance
        The disturbance.

    Raises
    ------
    ValueError
        For a parameter that is not finite, or ``period <= 0``.

    Examples
    --------
    >>> import ptc
    >>> d = ptc.disturbance.square(2.0, 4.0)
    >>> d(1.0), d(3.0)
    (2.0, -2.0)
    """
    return Disturbance("square", [real("amplitude", amplitude), real("period", period), real("phase", phase)])


def piecewise_constant(bound: float, interval: float, seed: int) -> Disturbance:
    """Build a seeded random piecewise-constant signal.

    Constant on each ``[k interval, (k+1) interval)``, the value uniform in
    ``[-bound, bound)`` from a counter-based hash of ``(seed, k)``
    (reproducible).

    Parameters
    ----------
    bound : float
        The bound, ``>= 0``.
    interval : float
        The length of a piece, ``> 0``.
    seed : int
        The seed.

    Returns
    -------
    Disturbance
        The disturbance.

    Raises
    ------
    ValueError
        For a parameter out of range.

    Examples
    --------
    >>> import ptc
    >>> d = ptc.disturbance.piecewise_constant(1.0, 2.0, seed=3)
    >>> d(0.5) == d(1.5)
    True
    """
    return Disturbance("piecewise_constant", [real("bound", bound), real("interval", interval)], integer("seed", seed))


@dataclass(frozen=True)
class Family:
    """A seeded family of disturbances ``|delta| <= bound``.

    The disturbance dimension of :func:`ptc.sweep` (pass
    ``family.members(count, seed)``) and the disturbance search space of
    :func:`ptc.worst_case`. Build one with :func:`sine_family`,
    :func:`square_family` or :func:`piecewise_constant_family`.

    Parameters
    ----------
    kind : {"sines", "square", "piecewise_constant"}
        ``"sines"``: ``a sin(2 pi f t + phi)``, ``a`` uniform in
        ``[0, bound]``, ``f`` uniform in ``range`` (frequencies), ``phi`` in
        ``[0, 2 pi)``, 3 parameters; ``"square"``: :func:`square` of amplitude
        ``bound``, the period uniform in ``range``, the phase in
        ``[0, 2 pi)``, 2 parameters; ``"piecewise_constant"``:
        :func:`piecewise_constant` with pieces of length ``range[0]``, each
        member its own seed, 1 parameter (the seed).
    bound : float
        The bound ``L``.
    range : tuple of float
        The interval of frequencies or periods (``(interval, interval)`` for
        ``"piecewise_constant"``).

    Examples
    --------
    >>> import ptc
    >>> fam = ptc.disturbance.sine_family(1.0)
    >>> fam.dimension, len(fam.members(4, seed=1))
    (3, 4)
    """

    kind: Literal["sines", "square", "piecewise_constant"]
    bound: float
    range: tuple[float, float]

    @property
    def dimension(self) -> int:
        """The number of a member's parameters (its point in the unit cube)."""
        return {"sines": 3, "square": 2, "piecewise_constant": 1}[self.kind]

    def members(self, count: int, seed: int = 0) -> list[Disturbance]:
        """Return the first ``count`` members for ``seed``.

        Reproducible; a prefix is stable in ``count``.

        Parameters
        ----------
        count : int
            How many members.
        seed : int, default 0
            The seed.

        Returns
        -------
        list of Disturbance
            The members.

        Examples
        --------
        >>> import ptc
        >>> fam = ptc.disturbance.square_family(0.5)
        >>> fam.members(3, seed=2)[:2] == fam.members(2, seed=2)
        True
        """
        count, seed = integer("count", count), integer("seed", seed)
        return _ptc._family_members(self.kind, self.bound, self.range[0], self.range[1], count, seed)

    def at(self, points: Sequence[Sequence[float]]) -> list[Disturbance]:
        """Return the members at ``points`` of the unit cube ``[0, 1]^dimension``.

        Points are clamped to the cube: sines ``(a / bound, (f - f_lo) /
        (f_hi - f_lo), phi / 2 pi)``, square ``((P - P_lo) / (P_hi - P_lo),
        phi / 2 pi)``, piecewise-constant ``(seed / 2^32,)``.

        Parameters
        ----------
        points : sequence of sequence of float
            One row of ``dimension`` values per member.

        Returns
        -------
        list of Disturbance
            The members, one per row.

        Raises
        ------
        ValueError
            For a row of the wrong length.

        Examples
        --------
        >>> import ptc
        >>> [d] = ptc.disturbance.sine_family(2.0).at([[1.0, 0.0, 0.25]])
        >>> round(d(0.0), 12)
        2.0
        """
        if isinstance(points, (str, bytes)) or not hasattr(points, "__iter__"):
            raise TypeError(f"argument `points`: expected a sequence of rows, got {type(points).__name__}")
        rows = [reals("points", p) for p in points]
        return _ptc._family_members(self.kind, self.bound, self.range[0], self.range[1], 0, 0, rows)


def sine_family(bound: float, frequency: tuple[float, float] = (0.1, 2.0)) -> Family:
    """Build the family of sines with random amplitude ``<= bound``, frequency in ``frequency`` and phase.

    Parameters
    ----------
    bound : float
        The bound of the amplitude.
    frequency : tuple of float, default (0.1, 2.0)
        The interval of frequencies.

    Returns
    -------
    Family
        The family.

    Raises
    ------
    ValueError
        For a bound or interval out of range.

    Examples
    --------
    >>> import ptc
    >>> ptc.disturbance.sine_family(1.0).kind
    'sines'
    """
    f = Family("sines", real("bound", bound), pair("frequency", frequency))
    f.members(0)  # validates
    return f


def square_family(bound: float, period: tuple[float, float] = (1.0, 10.0)) -> Family:
    """Build the family of square waves at ``bound`` with random period in ``period`` and phase.

    Parameters
    ----------
    bound : float
        The amplitude.
    period : tuple of float, default (1.0, 10.0)
        The interval of periods.

    Returns
    -------
    Family
        The family.

    Raises
    ------
    ValueError
        For a bound or interval out of range.

    Examples
    --------
    >>> import ptc
    >>> ptc.disturbance.square_family(1.0).dimension
    2
    """
    f = Family("square", real("bound", bound), pair("period", period))
    f.members(0)
    return f


def piecewise_constant_family(bound: float, interval: float = 1.0) -> Family:
    """Build the family of random piecewise-constant signals ``|delta| <= bound``.

    Parameters
    ----------
    bound : float
        The bound.
    interval : float, default 1.0
        The length of a piece.

    Returns
    -------
    Family
        The family.

    Raises
    ------
    ValueError
        For a bound or interval out of range.

    Examples
    --------
    >>> import ptc
    >>> ptc.disturbance.piecewise_constant_family(1.0).dimension
    1
    """
    length = real("interval", interval)
    f = Family("piecewise_constant", real("bound", bound), (length, length))
    f.members(0)
    return f
