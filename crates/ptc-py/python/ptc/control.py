"""python-control interop: a ptc controller as a ``control.NonlinearIOSystem``.

Needs the ``control`` package (``pip install "ptc[control]"``); importing
this module without it raises ``ImportError`` naming the extra.

* :func:`nlsys` gives the closed loop (controller and chain plant, or a
  :mod:`ptc.plants` model) as one I/O system: states the plant's ``x``,
  input the matched disturbance ``delta`` (and the reference when
  tracking), outputs ``x`` and ``u``. ``control.input_output_response`` on it follows the
  predefined-time loop through ``Tc`` with python-control's default solver.
* :func:`controller_io` gives the controller alone, a static system with
  inputs ``x`` and output ``u``, for a user's own interconnection.

Why a gain cap: inside the window the gain ``kappa(t) = eta / (alpha (Tc -
eta (t - t0)))`` grows without bound as ``t -> Tc`` when ``eta = 1``; ptc's
own simulator stops the window where the step size collapses and carries the
state to ``Tc`` (docs/method.md §7.2), but a general-purpose solver such as
scipy's ``solve_ivp`` (what python-control uses) takes ever smaller steps and
fails ("required step size is less than spacing between numbers") or, with
an implicit method, ends far from the origin without an error. Both
functions therefore evaluate a copy of the controller whose ``kappa_max`` is
at most ``kappa_max`` (default :data:`IO_KAPPA_MAX`). With the gain saturated
at ``K`` from ``t_K = t0 + (Tc - 1/(alpha K))/eta`` on, the auxiliary system
still advances ``K (t0 + Tc - t_K) >= 1/alpha`` units of ``tau`` before
``Tc``, so the state reaches ``Tc`` at a distance of the order of the
continuous loop's state at ``t_K``: a settling time measured at any
threshold well above that distance is unchanged.
"""

from __future__ import annotations

import math
import warnings
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from ._ptc import (
    AldanaLopezLaw,
    AutonomousController,
    Disturbance,
    PredefinedTimeController,
    TimeBaseGenerator,
)
from .plants import PlantModel

try:
    import control as _ct
except ImportError as _missing:  # pragma: no cover - exercised without the extra
    raise ImportError(
        'ptc.control needs python-control: pip install "ptc[control]" (or pip install control)'
    ) from _missing

if TYPE_CHECKING:
    from collections.abc import Callable

__all__ = ["IO_KAPPA_MAX", "SOLVE_IVP_KWARGS", "capped", "controller_io", "nlsys", "settling_time"]

IO_KAPPA_MAX: float = 1e6
"""The default gain cap of :func:`nlsys` and :func:`controller_io`.

At ``1e6`` scipy's RK45 (python-control's default) crosses ``Tc`` in a few
hundred steps on the paper's examples; the gain is saturated only on the last
``1/(alpha 1e6)`` time units of the window.
"""

SOLVE_IVP_KWARGS: dict[str, float] = {"rtol": 1e-8, "atol": 1e-10}
"""Tolerances to pass as ``input_output_response(..., solve_ivp_kwargs=SOLVE_IVP_KWARGS)``.

scipy's defaults (``rtol = 1e-3``, ``atol = 1e-6``) cross ``Tc`` too but
move the settling time by up to a few ``1e-3``; at these tolerances it agrees
with :func:`ptc.simulate` to about ``1e-6`` on the paper's continuous laws
when ``T`` samples the approach to the threshold finely (see
:func:`settling_time`).
"""

_Controller = PredefinedTimeController | AutonomousController


def _switching(ctrl: _Controller) -> bool:
    """Whether a law of ``ctrl`` is sign-discontinuous (Aldana-López)."""
    laws = [ctrl.law] if isinstance(ctrl, AutonomousController) else [ctrl.law, ctrl.post_law]
    return any(isinstance(law, AldanaLopezLaw) for law in laws)


def capped(
    ctrl: _Controller, kappa_max: float = IO_KAPPA_MAX
) -> PredefinedTimeController | AutonomousController:
    """Return ``ctrl`` with its gain saturated at ``min(ctrl.gain.kappa_max, kappa_max)``.

    An :class:`~ptc.AutonomousController` (``kappa = 1``) comes back as it is;
    so does a controller whose cap is already at or below ``kappa_max``.

    Parameters
    ----------
    ctrl : PredefinedTimeController or AutonomousController
        The controller.
    kappa_max : float, default IO_KAPPA_MAX
        The gain cap, finite and ``>= 1``.

    Returns
    -------
    PredefinedTimeController or AutonomousController
        The capped controller.

    Raises
    ------
    ValueError
        For a ``kappa_max`` that is not finite or below 1, naming it.
    TypeError
        For anything but a ptc controller, naming ``ctrl``.

    Examples
    --------
    >>> import ptc, ptc.control
    >>> ptc.control.capped(ptc.examples.linear(), 1e6).gain.kappa_max
    1000000.0
    """
    if not isinstance(ctrl, (PredefinedTimeController, AutonomousController)):
        raise TypeError(
            f"argument `ctrl`: expected a PredefinedTimeController or AutonomousController, got {type(ctrl).__name__}"
        )
    k = float(kappa_max)
    if not math.isfinite(k) or k < 1.0:
        raise ValueError(f"argument `kappa_max`: must be finite and >= 1, got {kappa_max!r}")
    if isinstance(ctrl, AutonomousController):
        return ctrl
    g = ctrl.gain
    if g.kappa_max <= k:
        return ctrl
    gain = TimeBaseGenerator(g.tc, g.alpha, g.eta, t0=g.t0, kappa_max=k)
    return PredefinedTimeController(gain, ctrl.law, ctrl.post_law, u_max=ctrl.u_max, n=ctrl.n)


def _warn_if_switching(ctrl: _Controller) -> None:
    if _switching(ctrl):
        warnings.warn(
            "argument `ctrl`: the Aldana-Lopez law is discontinuous (sign terms): solve_ivp chatters on its "
            "sliding surface and stalls (RK45) or leaves it (Radau); ptc.simulate follows the "
            "Filippov sliding motion exactly",
            RuntimeWarning,
            stacklevel=3,
        )


def _state_names(n: int) -> list[str]:
    return [f"x{i + 1}" for i in range(n)]


def _disturbance_fn(
    disturbance: Disturbance | Callable[[float], float] | float | None,
) -> Callable[[float], float] | None:
    if disturbance is None:
        return None
    if isinstance(disturbance, (int, float)):
        value = float(disturbance)
        if not math.isfinite(value):
            raise ValueError(f"argument `disturbance`: must be finite, got {disturbance!r}")
        return lambda _t: value
    if callable(disturbance):
        return disturbance
    raise TypeError(
        "argument `disturbance`: expected a ptc.disturbance object, a callable delta(t) or a number, "
        f"got {type(disturbance).__name__}"
    )


def nlsys(
    ctrl: _Controller,
    plant: PlantModel | None = None,
    disturbance: Disturbance | Callable[[float], float] | float | None = None,
    *,
    tracking: bool = False,
    kappa_max: float = IO_KAPPA_MAX,
    name: str | None = None,
) -> Any:
    """Build the closed loop (the chain, or a :mod:`ptc.plants` model, with the controller) as a ``control.NonlinearIOSystem``.

    Parameters
    ----------
    ctrl : PredefinedTimeController or AutonomousController
        A :class:`~ptc.PredefinedTimeController` or
        :class:`~ptc.AutonomousController`; evaluated through :func:`capped`.
    plant : ptc.plants.PlantModel, optional
        ``None``: the chain of ``ctrl.n`` integrators. A :mod:`ptc.plants`
        model (linear, normal form of one or several chains, the native
        built-ins): the states are the plant's ``x`` (``plant.state_len``)
        and the loop is ``u = U(t, x, v)``, ``v_j = s r_j^(n) + C(t, e_j)``,
        ``e = Z(t, x) - s (r_j, ..., r_j^(n-1))_j`` (``s`` the plant's
        :meth:`~ptc.plants.PlantModel.reference_scale`), as
        :func:`ptc.simulate` runs it.
    disturbance : Disturbance, callable or float, optional
        Added to the system's input ``delta``: a :mod:`ptc.disturbance`
        object, a callable ``delta(t)``, a number, or ``None`` (the input alone).
    tracking : bool, default False
        With a plant: the reference is an input, ``r{j}_{k}`` the ``k``-th
        derivative of chain ``j``'s reference (``k = 0 ... n``, ``j = 1 ...
        m``) after ``delta``; ``False``: regulation to ``z = 0``.
    kappa_max : float, default IO_KAPPA_MAX
        The gain cap (see the module's doc); default :data:`IO_KAPPA_MAX`.
    name : str, optional
        The system's name (python-control's default when ``None``).

    Returns
    -------
    control.NonlinearIOSystem
        States ``x1 ... xN``; inputs ``delta`` (and the references); outputs
        ``x1 ... xN`` and ``u`` (``u1 ... um`` for ``m >= 2`` chains).

    Raises
    ------
    TypeError
        ``ctrl`` is not a ptc controller, ``plant`` is not ``None`` or a
        :mod:`ptc.plants` model, or ``disturbance`` has an unsupported type, naming it.
    ValueError
        ``kappa_max`` is not finite or below 1, a constant ``disturbance``
        is not finite, the plant's order is not ``ctrl.n``, or ``tracking``
        without a plant.

    Examples
    --------
    >>> import numpy as np, control, ptc, ptc.control
    >>> sys = ptc.control.nlsys(ptc.examples.linear())
    >>> resp = control.input_output_response(sys, np.linspace(0, 12, 1201), 0, [5, 5, 5])
    >>> bool(abs(resp.outputs[:3, -1]).max() < 1e-6)
    True
    """
    if plant is not None:
        return _plant_nlsys(ctrl, plant, disturbance, tracking, kappa_max, name)
    if tracking:
        raise ValueError("argument `tracking`: needs a plant (a reference on the chain is the chain's error)")
    c = capped(ctrl, kappa_max)
    _warn_if_switching(c)
    n = c.n
    delta = _disturbance_fn(disturbance)
    control_at = c.control

    def updfcn(t: float, x: npt.NDArray[np.float64], w: npt.NDArray[np.float64], params: Any) -> Any:
        d = float(w[0])
        if delta is not None:
            d += float(delta(t))
        dx = np.empty(n)
        dx[:-1] = x[1:]
        dx[-1] = control_at(t, x) + d
        return dx

    def outfcn(t: float, x: npt.NDArray[np.float64], w: npt.NDArray[np.float64], params: Any) -> Any:
        return np.append(x, control_at(t, x))

    names = _state_names(n)
    kwargs: dict[str, Any] = {} if name is None else {"name": name}
    return _ct.nlsys(
        updfcn, outfcn, states=names, inputs=["delta"], outputs=[*names, "u"], **kwargs
    )


def _plant_nlsys(
    ctrl: _Controller,
    plant: PlantModel,
    disturbance: Disturbance | Callable[[float], float] | float | None,
    tracking: bool,
    kappa_max: float,
    name: str | None,
) -> Any:
    """:func:`nlsys` of ``ctrl`` driving ``plant``."""
    if not isinstance(plant, PlantModel):
        raise TypeError(f"argument `plant`: expected None or a ptc.plants model, got {type(plant).__name__}")
    c = capped(ctrl, kappa_max)
    _warn_if_switching(c)
    n, m = plant.n, plant.chains
    if c.n != n:
        raise ValueError(f"argument `plant`: its chains have order {n}, the controller's is {c.n}")
    delta = _disturbance_fn(disturbance)
    control_at = c.control
    scale = plant.reference_scale() if tracking else 1.0
    native = plant._native
    refs = [f"r{j + 1}_{k}" for j in range(m) for k in range(n + 1)] if tracking else []

    def inputs_of(t: float, x: npt.NDArray[np.float64], w: npt.NDArray[np.float64]) -> list[float]:
        z = native.to_chain(t, [float(c) for c in x])
        r = np.asarray(w[1:], dtype=np.float64).reshape(m, n + 1) if tracking else np.zeros((m, n + 1))
        v = [
            scale * float(r[j, n]) + float(control_at(t, z[j * n : (j + 1) * n] - scale * r[j, :n])) for j in range(m)
        ]
        return [float(u) for u in native.feedback(t, [float(c) for c in x], v)]

    def updfcn(t: float, x: npt.NDArray[np.float64], w: npt.NDArray[np.float64], params: Any) -> Any:
        d = float(w[0])
        if delta is not None:
            d += float(delta(t))
        return native.dynamics(t, [float(c) for c in x], inputs_of(t, x, w), d)

    def outfcn(t: float, x: npt.NDArray[np.float64], w: npt.NDArray[np.float64], params: Any) -> Any:
        return np.append(x, inputs_of(t, x, w))

    states = _state_names(plant.state_len)
    outputs = [*states, *(["u"] if m == 1 else [f"u{j + 1}" for j in range(m)])]
    kwargs: dict[str, Any] = {} if name is None else {"name": name}
    return _ct.nlsys(updfcn, outfcn, states=states, inputs=["delta", *refs], outputs=outputs, **kwargs)


def controller_io(ctrl: _Controller, *, kappa_max: float = IO_KAPPA_MAX, name: str | None = None) -> Any:
    """Build the controller alone, ``u = u(t, x)``, as a static ``control.NonlinearIOSystem``.

    Parameters
    ----------
    ctrl : PredefinedTimeController or AutonomousController
        The controller; evaluated through :func:`capped`.
    kappa_max : float, default IO_KAPPA_MAX
        The gain cap (see the module's doc).
    name : str, optional
        The system's name.

    Returns
    -------
    control.NonlinearIOSystem
        No states; inputs ``x1 ... xn``; output ``u``. Connect it with
        ``control.interconnect`` to a plant whose outputs are named
        ``x1 ... xn``.

    Raises
    ------
    TypeError
        As :func:`capped`, naming ``ctrl``.
    ValueError
        As :func:`capped`, naming ``kappa_max``.

    Examples
    --------
    >>> import ptc, ptc.control
    >>> io = ptc.control.controller_io(ptc.examples.linear())
    >>> io.ninputs, io.noutputs, io.nstates
    (3, 1, 0)
    """
    c = capped(ctrl, kappa_max)
    _warn_if_switching(c)
    control_at = c.control

    def outfcn(t: float, x: Any, xin: npt.NDArray[np.float64], params: Any) -> Any:
        return np.array([control_at(t, xin)])

    kwargs: dict[str, Any] = {} if name is None else {"name": name}
    return _ct.nlsys(None, outfcn, inputs=_state_names(c.n), outputs=["u"], **kwargs)


def settling_time(response: Any, eps: float, n: int | None = None) -> float | None:
    """Return the first time with ``||x(t)||_2 <= eps`` in a python-control response.

    ``x`` is the first ``n`` outputs (default: every output but the last, as
    :func:`nlsys` orders them). The crossing is interpolated in ``log ||x||``
    between the two bracketing samples of ``response.time``, which the
    predefined-time approach to the origin makes accurate only when ``T``
    samples it finely (``1e-4`` apart near ``Tc`` is enough for ``1e-6``).

    Parameters
    ----------
    response : control.TimeResponseData
        The response (``.time`` and ``.outputs``).
    eps : float
        The threshold, finite and ``> 0``.
    n : int, optional
        How many leading outputs are the state.

    Returns
    -------
    float or None
        The time, or ``None`` when ``||x|| > eps`` throughout.

    Raises
    ------
    ValueError
        For an ``eps`` that is not finite and positive, naming ``eps``.

    Examples
    --------
    >>> import numpy as np, control, ptc, ptc.control
    >>> sys = ptc.control.nlsys(ptc.examples.linear())
    >>> resp = control.input_output_response(sys, np.linspace(0, 12, 12001), 0, [1, 0, 0],
    ...                                      solve_ivp_kwargs=ptc.control.SOLVE_IVP_KWARGS)
    >>> t = ptc.control.settling_time(resp, 1e-6)
    >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
    >>> abs(t - r.settling_time(1e-6)) < 1e-4
    True
    """
    e = float(eps)
    if not math.isfinite(e) or e <= 0.0:
        raise ValueError(f"argument `eps`: must be finite and > 0, got {eps!r}")
    outputs = np.asarray(response.outputs, dtype=np.float64)
    if outputs.ndim == 1:
        outputs = outputs[np.newaxis, :]
    k_states = outputs.shape[0] - 1 if n is None else int(n)
    time = np.asarray(response.time, dtype=np.float64)
    norms = np.sqrt(np.sum(outputs[:k_states] ** 2, axis=0))
    hit = np.nonzero(norms <= e)[0]
    if hit.size == 0:
        return None
    k = int(hit[0])
    if k == 0 or norms[k] <= 0.0:
        return float(time[k])
    a, b = math.log(float(norms[k - 1])), math.log(float(norms[k]))
    return float(time[k - 1] + (time[k] - time[k - 1]) * (a - math.log(e)) / (a - b))
