"""Built-in laws ``w(z, kappa)`` defined in Python on the native :class:`BuiltinLaw`.

Each class here is a :class:`BuiltinLaw` of one kind (the ``kind`` of the
``ptc`` command's ``[law]`` table) with a typed constructor taking the law's
parameters by name, and a property per parameter. Evaluation, validation
(ptc-core's, whose ``ValueError`` names the parameter), ``n``,
``settling_bound``, ``repr`` and pickling come from :class:`BuiltinLaw`.
Controllers accept every class here. ``ptc`` re-exports ``__all__``.
"""

from __future__ import annotations

from typing import Self, cast

from ._ptc import BuiltinLaw

__all__ = ["BhatBernsteinLaw", "BuiltinLaw"]


class BhatBernsteinLaw(BuiltinLaw):
    """The Bhat-Bernstein continuous finite-time law for the double integrator (n = 2 only).

    ``w(z) = -sig(z2, a) - sig(phi, a/(2-a))``, ``phi = z1 + sig(z2, 2-a)/(2-a)``,
    ``sig(s, p) = |s|^p sign(s)``, with ``0 < a < 1`` (``docs/method.md`` §5.5).
    It has no uniform settling bound (``settling_bound`` is ``None``), so a
    redesigned controller needs ``eta = 1``; it does not reject a disturbance.
    Small ``a`` makes the closed loop stiff: ``a = 0.9`` simulates quickly.

    Parameters
    ----------
    a : float
        The exponent, ``0 < a < 1``.

    Raises
    ------
    ValueError
        If ``a`` is outside ``(0, 1)`` (ptc-core's message names it).

    Examples
    --------
    >>> import ptc
    >>> law = ptc.BhatBernsteinLaw(a=0.9)
    >>> law, law.n, law.settling_bound
    (BhatBernsteinLaw(a=0.9), 2, None)
    >>> ctrl = ptc.PredefinedTimeController(ptc.TimeBaseGenerator(5.0, 1.0, 1.0), law, law)
    >>> ptc.simulate(ctrl, [1.0, 0.0], 6.0).settling_time(1e-6) < 5.0
    True
    """

    __slots__ = ()

    def __new__(cls, a: float) -> Self:
        return super().__new__(cls, "bhat_bernstein", a=a)

    @property
    def a(self) -> float:
        """The exponent ``a``, ``0 < a < 1``."""
        return cast(float, self.params["a"])
