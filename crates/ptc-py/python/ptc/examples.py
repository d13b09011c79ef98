"""The paper's examples (docs/method.md §6) as ready-made controllers.

=============  ==  ==============================================  =====================================
name           n   redesigned law ``w_L0``                          gain
=============  ==  ==============================================  =====================================
Ex:Linear      3   linear ``k = (21, 134.75, 257.25)``              ``Tc = 10, alpha = eta = 1``
Ex:Basin1      3   Basin ``k = (3,3,1), eps1 = 3/22, eps2 = 3/18``  ``Tc = 65, alpha = 1, eta = 1 - e^-15``
Ex:Polyakov    2   Aldana-López, ``L = 1``                          ``Tc = 10, alpha = 1, eta = 1 - e^-10``
=============  ==  ==============================================  =====================================

The post-window law ``w_L`` is ``-6 x1 - 11 x2 - 6 x3`` for the first two;
for Ex:Polyakov (the paper gives none, and a linear law cannot hold the
origin against a non-vanishing disturbance) it is the autonomous
Aldana-López law with ``zeta = L``. The ``*_autonomous()`` functions give
the autonomous counterparts the paper compares with (``u = w_L0(x)``, with
``rho = 1`` for Basin); ``linear_autonomous()`` is not in the paper: the
same linear gains used as plain state feedback.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from ._ptc import (
    AldanaLopezLaw,
    AutonomousController,
    BasinLaw,
    LinearLaw,
    PredefinedTimeController,
    TimeBaseGenerator,
)

__all__ = [
    "BASIN_X0",
    "LINEAR_X0",
    "POLYAKOV_L",
    "POLYAKOV_X0",
    "T_BBF",
    "basin",
    "basin_autonomous",
    "basin_law",
    "linear",
    "linear_autonomous",
    "linear_post_law",
    "polyakov",
    "polyakov_autonomous",
    "polyakov_law",
]

#: Initial states of Ex:Linear, shape (3, 3).
LINEAR_X0: npt.NDArray[np.float64] = np.array([[50.0] * 3, [500.0] * 3, [50000.0] * 3])
#: Initial states of Ex:Basin1, shape (3, 3).
BASIN_X0: npt.NDArray[np.float64] = np.array(
    [[math.pi / 2, 5.0, 0.0], [math.pi, 10.0, 0.0], [3 * math.pi / 2, 500.0, -144e3]]
)
#: Initial states of Ex:Polyakov, shape (3, 2).
POLYAKOV_X0: npt.NDArray[np.float64] = np.array([[1.0, 1.0], [10.0, 10.0], [100.0, 100.0]])
#: The UBST of the unscaled Basin law (Basin et al. 2016, eq. 10).
T_BBF: float = 578.38
#: The disturbance bound of Ex:Polyakov (``delta(t) = sin(2 pi t / 5)``).
POLYAKOV_L: float = 1.0

for _a in (LINEAR_X0, BASIN_X0, POLYAKOV_X0):
    _a.setflags(write=False)


def linear_post_law() -> LinearLaw:
    """Return ``w_L = -6 x1 - 11 x2 - 6 x3``: ``LinearLaw(k=(6, 11, 6))``.

    Returns
    -------
    LinearLaw
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.linear_post_law()([1.0, 0.0, 0.0])
    -6.0
    """
    return LinearLaw([6.0, 11.0, 6.0])


def linear() -> PredefinedTimeController:
    """Return Ex:Linear: ``Tc = 10, alpha = eta = 1, k = (21, 134.75, 257.25)``.

    Returns
    -------
    PredefinedTimeController
        A new object on each call.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), ptc.examples.LINEAR_X0[0], 12.0)
    >>> r.settling_time(1e-6) < 10.0
    True
    """
    gain = TimeBaseGenerator(tc=10.0, alpha=1.0, eta=1.0)
    return PredefinedTimeController(gain, LinearLaw([21.0, 134.75, 257.25]), linear_post_law())


def linear_autonomous() -> AutonomousController:
    """Return Ex:Linear's gains as plain state feedback ``u = w_L0(x)`` (not in the paper).

    Returns
    -------
    AutonomousController
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.linear_autonomous().law.k.tolist()
    [21.0, 134.75, 257.25]
    """
    return AutonomousController(LinearLaw([21.0, 134.75, 257.25]))


def basin_law(rho: float = T_BBF / 15.0) -> BasinLaw:
    """Return the Basin law of Ex:Basin1 with time scaling ``rho``.

    Parameters
    ----------
    rho : float, default T_BBF / 15
        The time scaling (``rho = 1``: unscaled, UBST ``T_BBF``).

    Returns
    -------
    BasinLaw
        A new law.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.basin_law(rho=1.0).settling_bound == examples.T_BBF
    True
    """
    return BasinLaw([3.0, 3.0, 1.0], eps1=3.0 / 22.0, eps2=3.0 / 18.0, rho=rho, t_bbf=T_BBF)


def basin() -> PredefinedTimeController:
    """Return Ex:Basin1 redesigned: ``rho = 578.38/15, Tc = 65, alpha = 1, eta = 1 - e^-15``.

    Returns
    -------
    PredefinedTimeController
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.basin().switch_times
    (0.0, 65.0)
    """
    gain = TimeBaseGenerator(tc=65.0, alpha=1.0, eta=-math.expm1(-15.0))
    return PredefinedTimeController(gain, basin_law(), linear_post_law())


def basin_autonomous() -> AutonomousController:
    """Return Ex:Basin1 autonomous: ``u = w_L0(x)`` with ``rho = 1`` (UBST 578.38).

    Returns
    -------
    AutonomousController
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.basin_autonomous().law.rho
    1.0
    """
    return AutonomousController(basin_law(rho=1.0))


def polyakov_law() -> AldanaLopezLaw:
    """Return the Aldana-López law of Ex:Polyakov (``L = 1``).

    Returns
    -------
    AldanaLopezLaw
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.polyakov_law().l
    1.0
    """
    return AldanaLopezLaw(
        alpha1=4.0, beta1=0.25, alpha2=4.0, beta2=0.25, p=0.5, q=3.0, k=1.5,
        tc1=5.0, tc2=5.0, l=POLYAKOV_L,
    )  # fmt: skip


def polyakov() -> PredefinedTimeController:
    """Return Ex:Polyakov redesigned: ``Tc = 10, alpha = 1, eta = 1 - e^-10``; ``w_L`` the autonomous law.

    Returns
    -------
    PredefinedTimeController
        A new object on each call.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.polyakov(), [10.0, 10.0], 12.0,
    ...                  disturbance=ptc.disturbance.sine(1.0, 5.0))
    >>> r.settling_time(1e-3) < 10.0
    True
    """
    gain = TimeBaseGenerator(tc=10.0, alpha=1.0, eta=-math.expm1(-10.0))
    return PredefinedTimeController(gain, polyakov_law(), polyakov_law())


def polyakov_autonomous() -> AutonomousController:
    """Return Ex:Polyakov autonomous: ``u = w_L0(x)`` with ``zeta = L`` (UBST ``Tc1 + Tc2 = 10``).

    Returns
    -------
    AutonomousController
        A new object on each call.

    Examples
    --------
    >>> from ptc import examples
    >>> examples.polyakov_autonomous().law.settling_bound
    10.0
    """
    return AutonomousController(polyakov_law())
