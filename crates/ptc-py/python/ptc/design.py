"""Design helpers (Theorem 1, Corollary 2, Remark 3), mirroring ``ptc_core::design``.

::

    eta(alpha)     = 1 - exp(-alpha T_f)
    kappa_max      = eta / (alpha Tc (1 - eta)) = (exp(alpha T_f) - 1) / (alpha Tc)
    slack(alpha)   = Tc - (Tc/eta)(1 - exp(-alpha T_hat))    (T_hat: sup of the true settling time, in tau)

The gain bound grows with ``alpha`` while the slack shrinks: the designer
trades one against the other. Invalid arguments raise ``ValueError`` with
ptc-core's message.
"""

from __future__ import annotations

from . import _ptc

__all__ = [
    "alpha_for_gain_budget",
    "alpha_for_slack",
    "eta",
    "gain_bound",
    "least_ubst",
    "slack",
]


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
