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
from typing import Literal, TypedDict, cast

from . import _ptc
from ._args import reals

__all__ = [
    "SampledDesign",
    "alpha_for_gain_budget",
    "alpha_for_slack",
    "critical_period_linear",
    "eta",
    "gain_bound",
    "kappa_cap",
    "least_ubst",
    "sampled",
    "slack",
]


class SampledDesign(TypedDict):
    """The result of :func:`sampled` (``ptc_core::design::sampled::SampledDesign``)."""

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


def eta(alpha: float, t_f: float) -> float:
    """``eta = 1 - exp(-alpha t_f)`` (``1.0`` for ``t_f = inf``)."""
    return _ptc.design_eta(alpha, t_f)


def gain_bound(tc: float, alpha: float, t_f: float) -> float | None:
    """The gain bound ``(exp(alpha t_f) - 1) / (alpha tc)``; ``None`` if infinite."""
    return _ptc.design_gain_bound(tc, alpha, t_f)


def least_ubst(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """The least UBST ``(tc/eta)(1 - exp(-alpha t_hat))`` for ``0 < t_hat <= t_f``."""
    return _ptc.design_least_ubst(tc, alpha, t_f, t_hat)


def slack(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """The slack ``tc - least_ubst(tc, alpha, t_f, t_hat) >= 0``."""
    return _ptc.design_slack(tc, alpha, t_f, t_hat)


def alpha_for_gain_budget(tc: float, t_f: float, budget: float) -> float:
    """The largest ``alpha`` whose gain bound is at most ``budget`` (needs ``budget > t_f/tc``)."""
    return _ptc.design_alpha_for_gain_budget(tc, t_f, budget)


def alpha_for_slack(tc: float, t_f: float, t_hat: float, target: float) -> float:
    """The smallest ``alpha`` whose slack is at most ``target`` (needs ``t_hat < t_f``)."""
    return _ptc.design_alpha_for_slack(tc, t_f, t_hat, target)


def critical_period_linear(g: Sequence[float]) -> float:
    """``Delta* = sup{Delta: rho(Phi(Delta) + Gamma(Delta) g^T) < 1 on (0, Delta]}`` for ``upsilon = g . y``."""
    gains = reals("g", g)
    if not 1 <= len(gains) <= 8:
        raise ValueError(f"argument `g`: expected 1 to 8 gains (one per state), got {len(gains)}")
    return _ptc.design_critical_period_linear(gains)


def kappa_cap(delta_star: float, h: float, safety: float = 0.5) -> float:
    """The gain cap ``K = safety * delta_star / h`` (``0 < safety < 1``)."""
    return _ptc.design_kappa_cap(delta_star, h, safety)


def sampled(
    example: Literal["linear", "basin", "polyakov"],
    h: float,
    *,
    safety: float = 0.5,
    noise: float = 0.0,
    ball: float = 1e-3,
    radius: float = 1.0,
    disturbance: float = 0.0,
    horizon: float = 20.0,
    max_samples: int = 200_000,
) -> SampledDesign:
    """The gain cap that keeps a paper example's explicit ZOH loop with period ``h`` stable.

    Returns ``K`` and the practical guarantee: from ``|x(t_K)|_inf <= radius``,
    ``|x|_inf <= ball`` by ``time_to_ball`` while the gain is capped (proved for
    the linear law, measured on probe states for the nonlinear ones).
    ``noise`` bounds the measurement error per component, ``disturbance`` the
    matched disturbance ``|delta| <= L``.
    """
    d = _ptc.design_sampled(example, h, safety, noise, ball, radius, disturbance, horizon, max_samples)
    return cast(SampledDesign, d)
