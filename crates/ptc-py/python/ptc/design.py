"""Design helpers (Theorem 1, Corollary 2, Remark 3), mirroring ``ptc_core::design``.

::

    eta(alpha)     = 1 - exp(-alpha T_f)
    kappa_max      = eta / (alpha Tc (1 - eta)) = (exp(alpha T_f) - 1) / (alpha Tc)
    slack(alpha)   = Tc - (Tc/eta)(1 - exp(-alpha T_hat))    (T_hat: sup of the true settling time, in tau)

The gain bound grows with ``alpha`` while the slack shrinks: the designer
trades one against the other. Invalid arguments raise ``ValueError`` with
ptc-core's message.

Sampling-aware design (docs/method.md §7.10), mirroring
``ptc_core::design::sampled``: with the gain frozen at ``kappa``, the
explicit zero-order-hold loop with period ``h`` is the base (``kappa = 1``)
loop with period ``Delta = kappa h``, so the cap ``K = c Delta*/h`` keeps it
stable, ``Delta*`` the base loop's critical period::

    y_{k+1} = Phi(Delta) y_k + Gamma(Delta) upsilon(y_k),   Delta = K h
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, NamedTuple, TypedDict, cast

from . import _ptc
from ._args import reals

__all__ = [
    "AlphaChoice",
    "SampledDesign",
    "alpha_for_gain_budget",
    "alpha_for_slack",
    "critical_period_linear",
    "eta",
    "for_gain_budget",
    "for_slack",
    "gain_bound",
    "kappa_cap",
    "least_ubst",
    "sampled",
    "slack",
]


class SampledDesign(TypedDict):
    """The result of :func:`sampled` (``ptc_core::design::sampled::SampledDesign``).

    A dict with the keys ``delta_star``, ``kappa_cap``, ``delta``, ``capped``,
    ``t_cap``, ``samples_to_ball``, ``time_to_ball``, ``within_window`` and
    ``proved``, documented at each key.

    Examples
    --------
    >>> from ptc import design
    >>> d: design.SampledDesign = design.sampled("linear", 1e-2)
    >>> sorted(d)[:3]
    ['capped', 'delta', 'delta_star']
    """

    delta_star: float
    """``Delta*``, the base loop's critical period (``inf``: stable on the whole grid)."""
    kappa_cap: float
    """The cap ``K``, for ``TimeBaseGenerator(..., kappa_max=K)``."""
    delta: float
    """``K h``."""
    capped: bool
    """``K`` is below the gain's own bound (the cap binds from ``t_cap``)."""
    t_cap: float
    """``t_K = t0 + Tc/eta - 1/(alpha K)``, where the gain reaches ``K``."""
    samples_to_ball: int
    """Samples after ``t_K`` within which ``|x|_inf <= ball`` (from ``|x(t_K)|_inf <= radius``)."""
    time_to_ball: float
    """``t_cap + samples_to_ball h``."""
    within_window: bool
    """``time_to_ball <= t0 + Tc``: inside the capped phase the guarantee covers."""
    proved: bool
    """``True`` for a linear law (Schur-Cohn, certified contraction); ``False``: measured on probes."""
    radius: float
    """The radius at ``t_K`` the guarantee starts from (``radius``, or larger: what ``initial_radius`` reaches)."""
    radius_at_cap: float | None
    """``max |x(t_K)|_inf`` measured from ``initial_radius`` (``None`` when not asked)."""


def eta(alpha: float, t_f: float) -> float:
    """Compute ``eta = 1 - exp(-alpha t_f)``, the ``eta`` that settles a law of bound ``t_f`` before ``Tc``.

    Parameters
    ----------
    alpha : float
        ``alpha > 0``.
    t_f : float
        The law's uniform settling bound ``T_f`` (in ``tau``), ``> 0``;
        ``inf`` gives ``1.0``.

    Returns
    -------
    float
        ``eta``.

    Raises
    ------
    ValueError
        For a parameter out of range (ptc-core's message names it).

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> math.isclose(design.eta(1.0, 15.0), 1 - math.exp(-15.0))
    True
    >>> design.eta(1.0, math.inf)
    1.0
    """
    return _ptc.design_eta(alpha, t_f)


def gain_bound(tc: float, alpha: float, t_f: float) -> float | None:
    """Compute the gain bound ``(exp(alpha t_f) - 1) / (alpha tc)`` (Corollary 2).

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    alpha : float
        ``alpha > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.

    Returns
    -------
    float or None
        The bound of ``kappa`` with ``eta = eta(alpha, t_f)``; ``None`` if
        infinite (``t_f = inf``).

    Raises
    ------
    ValueError
        For a parameter out of range (ptc-core's message names it).

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> math.isclose(design.gain_bound(10.0, 1.0, 2.0), math.expm1(2.0) / 10.0)
    True
    """
    return _ptc.design_gain_bound(tc, alpha, t_f)


def least_ubst(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """Compute the least UBST ``(tc/eta)(1 - exp(-alpha t_hat))`` for ``0 < t_hat <= t_f``.

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    alpha : float
        ``alpha > 0``.
    t_f : float
        The law's settling bound ``T_f > 0`` (which sets ``eta``).
    t_hat : float
        The supremum of the true settling time in ``tau``, ``0 < t_hat <= t_f``.

    Returns
    -------
    float
        The least upper bound of the settling time.

    Raises
    ------
    ValueError
        For a parameter out of range (ptc-core's message names it).

    Examples
    --------
    >>> from ptc import design
    >>> design.least_ubst(10.0, 1.0, 5.0, 5.0) == 10.0
    True
    """
    return _ptc.design_least_ubst(tc, alpha, t_f, t_hat)


def slack(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """Compute the slack ``tc - least_ubst(tc, alpha, t_f, t_hat) >= 0``.

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    alpha : float
        ``alpha > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.
    t_hat : float
        The supremum of the true settling time in ``tau``, ``0 < t_hat <= t_f``.

    Returns
    -------
    float
        The slack.

    Raises
    ------
    ValueError
        For a parameter out of range (ptc-core's message names it).

    Examples
    --------
    >>> from ptc import design
    >>> 0.0 < design.slack(10.0, 1.0, 5.0, 2.0) < 10.0
    True
    """
    return _ptc.design_slack(tc, alpha, t_f, t_hat)


def alpha_for_gain_budget(tc: float, t_f: float, budget: float) -> float:
    """Find the largest ``alpha`` whose gain bound is at most ``budget``.

    Feasible when ``budget > t_f/tc``. The ``eta`` that belongs to it is
    ``eta(alpha, t_f)``; :func:`for_gain_budget` returns both.

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.
    budget : float
        The largest gain bound allowed.

    Returns
    -------
    float
        ``alpha``.

    Raises
    ------
    ValueError
        If the budget is infeasible (naming ``budget``) or a parameter is out
        of range.

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> a = design.alpha_for_gain_budget(10.0, 10.0, 100.0)
    >>> math.isclose(design.gain_bound(10.0, a, 10.0), 100.0, rel_tol=1e-8)
    True
    """
    return _ptc.design_alpha_for_gain_budget(tc, t_f, budget)


def alpha_for_slack(tc: float, t_f: float, t_hat: float, target: float) -> float:
    """Find the smallest ``alpha`` whose slack is at most ``target``.

    Feasible when ``t_hat < t_f``. The ``eta`` that belongs to it is
    ``eta(alpha, t_f)``; :func:`for_slack` returns both.

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.
    t_hat : float
        The supremum of the true settling time in ``tau``, ``0 < t_hat < t_f``.
    target : float
        The largest slack wanted.

    Returns
    -------
    float
        ``alpha``.

    Raises
    ------
    ValueError
        If the target is infeasible (naming ``target``) or a parameter is out
        of range.

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> a = design.alpha_for_slack(10.0, 10.0, 4.0, 0.5)
    >>> math.isclose(design.slack(10.0, a, 10.0, 4.0), 0.5, rel_tol=1e-8)
    True
    """
    return _ptc.design_alpha_for_slack(tc, t_f, t_hat, target)


class AlphaChoice(NamedTuple):
    """An ``alpha`` found by :func:`for_gain_budget` or :func:`for_slack`, with the ``eta`` that belongs to it.

    ``eta = 1 - exp(-alpha t_f)`` and the gain bound
    ``(exp(alpha t_f) - 1) / (alpha tc)`` at that ``alpha``: what
    ``TimeBaseGenerator(tc, choice.alpha, choice.eta)`` needs.

    Parameters
    ----------
    alpha : float
        The ``alpha`` found.
    eta : float
        ``eta(alpha, t_f)``.
    gain_bound : float or None
        ``gain_bound(tc, alpha, t_f)`` (``None``: unbounded).

    Examples
    --------
    >>> import ptc
    >>> c = ptc.design.for_gain_budget(10.0, 10.0, 100.0)
    >>> g = ptc.TimeBaseGenerator(10.0, c.alpha, c.eta)
    >>> abs(g.bound - c.gain_bound) < 1e-9 * c.gain_bound
    True
    """

    alpha: float
    eta: float
    gain_bound: float | None


def for_gain_budget(tc: float, t_f: float, budget: float) -> AlphaChoice:
    """Find the largest ``alpha`` whose gain bound is at most ``budget``, with its ``eta``.

    :func:`alpha_for_gain_budget` with :func:`eta` and :func:`gain_bound` at
    the ``alpha`` it finds (what ``ptc design --gain-budget`` prints).

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.
    budget : float
        The largest gain bound allowed (feasible when ``budget > t_f/tc``).

    Returns
    -------
    AlphaChoice
        ``(alpha, eta, gain_bound)``.

    Raises
    ------
    ValueError
        If the budget is infeasible (naming ``budget``) or a parameter is out
        of range.

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> c = design.for_gain_budget(10.0, 10.0, 100.0)
    >>> c.eta == design.eta(c.alpha, 10.0), math.isclose(c.gain_bound, 100.0, rel_tol=1e-8)
    (True, True)
    """
    alpha = alpha_for_gain_budget(tc, t_f, budget)
    return AlphaChoice(alpha, eta(alpha, t_f), gain_bound(tc, alpha, t_f))


def for_slack(tc: float, t_f: float, t_hat: float, target: float) -> AlphaChoice:
    """Find the smallest ``alpha`` whose slack is at most ``target``, with its ``eta``.

    :func:`alpha_for_slack` with :func:`eta` and :func:`gain_bound` at the
    ``alpha`` it finds (what ``ptc design --slack-target`` prints).

    Parameters
    ----------
    tc : float
        ``Tc > 0``.
    t_f : float
        The law's settling bound ``T_f > 0``.
    t_hat : float
        The supremum of the true settling time in ``tau``, ``0 < t_hat < t_f``.
    target : float
        The largest slack wanted.

    Returns
    -------
    AlphaChoice
        ``(alpha, eta, gain_bound)``.

    Raises
    ------
    ValueError
        If the target is infeasible (naming ``target``) or a parameter is out
        of range.

    Examples
    --------
    >>> import math
    >>> from ptc import design
    >>> c = design.for_slack(10.0, 10.0, 4.0, 0.5)
    >>> math.isclose(design.slack(10.0, c.alpha, 10.0, 4.0), 0.5, rel_tol=1e-8)
    True
    """
    alpha = alpha_for_slack(tc, t_f, t_hat, target)
    return AlphaChoice(alpha, eta(alpha, t_f), gain_bound(tc, alpha, t_f))


def critical_period_linear(g: Sequence[float]) -> float:
    """Compute the critical period ``Delta*`` of the sampled linear base loop ``upsilon = g . y``.

    ``Delta* = sup{Delta: rho(Phi(Delta) + Gamma(Delta) g^T) < 1 on (0, Delta]}``.

    Parameters
    ----------
    g : sequence of float
        The gains of the base loop's linear control ``upsilon = g . y``.

    Returns
    -------
    float
        ``Delta*`` (``inf``: stable on the whole grid).

    Raises
    ------
    ValueError
        For an empty or non-finite ``g``, or a base loop that is not stable.

    Examples
    --------
    >>> from ptc import design
    >>> 0.0 < design.critical_period_linear([-1.0]) < 10.0
    True
    """
    gains = reals("g", g)
    if not 1 <= len(gains) <= 8:
        raise ValueError(f"argument `g`: expected 1 to 8 gains (one per state), got {len(gains)}")
    return _ptc.design_critical_period_linear(gains)


def kappa_cap(delta_star: float, h: float, safety: float = 0.5) -> float:
    """Compute the gain cap ``K = safety * delta_star / h``.

    Parameters
    ----------
    delta_star : float
        The base loop's critical period ``Delta*``.
    h : float
        The sampling period, ``> 0``.
    safety : float, default 0.5
        ``0 < safety < 1``.

    Returns
    -------
    float
        ``K``, for ``TimeBaseGenerator(..., kappa_max=K)``.

    Raises
    ------
    ValueError
        For a parameter out of range, naming it.

    Examples
    --------
    >>> from ptc import design
    >>> design.kappa_cap(2.0, 0.01, 0.5)
    100.0
    """
    return _ptc.design_kappa_cap(delta_star, h, safety)


def sampled(
    controller: Literal["linear", "basin", "polyakov"] | _ptc.PredefinedTimeController,
    h: float,
    *,
    safety: float = 0.5,
    noise: float = 0.0,
    ball: float = 1e-3,
    radius: float = 1.0,
    disturbance: float = 0.0,
    horizon: float = 20.0,
    max_samples: int = 200_000,
    initial_radius: float | None = None,
) -> SampledDesign:
    """Find the gain cap that keeps a redesigned controller's explicit ZOH loop with period ``h`` stable.

    Returns ``K`` and the practical guarantee: from ``|x(t_K)|_inf <= radius``,
    ``|x|_inf <= ball`` by ``time_to_ball`` while the gain is capped (proved for
    a linear law, measured on probe states for a nonlinear one,
    docs/method.md §7.10).

    Parameters
    ----------
    controller : PredefinedTimeController or {"linear", "basin", "polyakov"}
        A redesigned controller built with any law (a native one or a Python
        callable), or a paper example's name (:mod:`ptc.examples`).
    h : float
        The sampling period, ``> 0``.
    safety : float, default 0.5
        The factor ``c`` of ``K = c Delta*/h``, ``0 < c < 1``.
    noise : float, default 0.0
        The bound of the measurement error per component.
    ball : float, default 1e-3
        The radius ``|x|_inf`` to reach.
    radius : float, default 1.0
        The bound of ``|x(t_K)|_inf`` the guarantee starts from.
    disturbance : float, default 0.0
        The bound ``L`` of the matched disturbance ``|delta| <= L``.
    horizon : float, default 20.0
        The time horizon of the probe runs.
    max_samples : int, default 200000
        The most samples a probe runs.
    initial_radius : float, optional
        A bound of ``|x(t0)|_inf``: the initial states to cover
        (docs/method.md §7.10.1). The explicit loop is run from them to
        ``t_K`` and the guarantee starts from the radius they reach.

    Returns
    -------
    SampledDesign
        ``K`` (``kappa_cap``) with ``Delta*``, where the cap binds and the
        guarantee.

    Raises
    ------
    TypeError
        For a ``controller`` that is neither a ``PredefinedTimeController``
        nor an example name (an autonomous controller included).
    ValueError
        For an unknown example, a parameter out of range, or
        ``initial_radius`` when the loop diverges from those states before
        the gain reaches any cap.

    Examples
    --------
    >>> from ptc import design
    >>> d = design.sampled("linear", 1e-2)
    >>> d["proved"], d["kappa_cap"] > 1.0
    (True, True)
    """
    d = _ptc.design_sampled(
        controller, h, safety, noise, ball, radius, disturbance, horizon, max_samples, initial_radius
    )
    return cast(SampledDesign, d)
