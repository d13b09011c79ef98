"""Plants for :func:`ptc.simulate`: what the controller drives, when it is not
the chain of integrators ``x_n' = u + delta``.

Each plant is turned into the chain the controller was designed for by a
change of coordinates ``z = Z(t, x)`` and a feedback ``u = U(t, x, v)``, where
``v`` is the chain controller's output (docs/method.md §9):

* :class:`Linear` ``(A, B)``: ``x' = A x + B (u + delta)``, controllable;
  ``z = T x`` (the controllability-matrix transform), ``u = v - k.z``; the
  matched disturbance reaches the chain unscaled, so the law's ``L`` bounds
  ``|delta|``.
* :class:`NormalForm` ``(f, g, g_min)``: ``x_i' = x_{i+1}``,
  ``x_n' = f(t, x) + g(t, x) (u + delta)`` with ``|g| >= g_min``;
  ``u = (v - f)/g``; the chain sees ``g delta``, so ``L`` must bound
  ``sup |g| sup |delta|``.
* the worked examples' models, native (run at the chain's speed):
  :func:`dc_motor` (linear, third order), :func:`pendulum` (normal form,
  second order) and :func:`two_link_arm` (two chains of order 2, computed
  torque ``tau = M(q) v + c(q, q') + g(q)``).

``x0`` of a run is the plant's state; the result's ``.x`` is the plant's
state, ``.u`` its input and ``.v`` the chain controller's output. Every plant
is picklable and compares by its parameters.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from ._ptc import N_MAX, Plant

__all__ = ["Linear", "NormalForm", "PlantModel", "dc_motor", "pendulum", "two_link_arm"]


class PlantModel:
    """A plant the simulators run: its ``kind``, the order ``n`` of each
    chain, the number of ``chains`` (inputs) and the plant's state length
    ``n * chains``. Build one with the classes and functions of this module."""

    _native: Plant
    _args: tuple[Any, ...]

    def __init__(self, native: Plant, args: tuple[Any, ...]) -> None:
        self._native = native
        self._args = args

    @property
    def kind(self) -> str:
        """``"linear"``, ``"dc_motor"``, ``"pendulum"``, ``"two_link_arm"`` or ``"normal_form"``."""
        return self._native.kind

    @property
    def n(self) -> int:
        """The order of each chain (the controller's ``n``)."""
        n = self._native.n
        assert n is not None  # every model here has an order
        return n

    @property
    def chains(self) -> int:
        """The number of chains, and of plant inputs."""
        return self._native.chains

    @property
    def state_len(self) -> int:
        """The length of the plant's state, ``n * chains``."""
        return self.n * self.chains

    def dynamics(self, t: float, x: npt.ArrayLike, u: npt.ArrayLike, delta: float = 0.0) -> npt.NDArray[np.float64]:
        """``x' = F(t, x, u, delta)``, the plant's own dynamics; ``u`` has one
        value per chain (a float for one chain)."""
        return self._native.dynamics(float(t), _row(x), _row(u), float(delta))

    def to_chain(self, t: float, x: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """``z = Z(t, x)``, the chain coordinates of the plant state ``x``
        (chain-major for several chains)."""
        return self._native.to_chain(float(t), _row(x))

    def feedback(self, t: float, x: npt.ArrayLike, v: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """``u = U(t, x, v)``, the plant inputs that make the chains' inputs
        ``v`` (one per chain); ``RuntimeError`` where the feedback is
        undefined (``|g| < g_min``, a singular decoupling matrix)."""
        return self._native.feedback(float(t), _row(x), _row(v))

    def reference_scale(self) -> float:
        """The factor ``s`` with which a reference on ``x_1`` enters the
        chain, ``z_1 = s x_1`` (1 but for a linear plant); ``ValueError``
        when ``x_1`` is not a flat output."""
        return self._native.reference_scale(self.n)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PlantModel) and type(other) is type(self) and _same(self._args, other._args)

    def __hash__(self) -> int:
        return hash((type(self).__name__, self.kind))

    def __reduce__(self) -> tuple[Any, tuple[Any, ...]]:
        return (_rebuild, (type(self).__name__, self._args))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({', '.join(map(repr, self._args))})"


def _row(v: npt.ArrayLike) -> list[float]:
    return [float(c) for c in np.atleast_1d(np.asarray(v, dtype=np.float64)).ravel()]


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(np.asarray(a), np.asarray(b)))
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


class Linear(PlantModel):
    """``x' = A x + B (u + delta)``: a controllable single-input linear plant.

    Parameters
    ----------
    A
        The ``(n, n)`` state matrix, ``1 <= n <= 8``, finite.
    B
        The input matrix, shape ``(n,)`` or ``(n, 1)``, finite.

    Raises
    ------
    ValueError
        Wrong shapes (naming ``A`` or ``B``), non-finite entries, or an
        uncontrollable or ill-conditioned pair (the message gives the
        condition number of the scaled controllability matrix and the bound).

    Examples
    --------
    >>> import numpy as np, ptc
    >>> p = ptc.plants.Linear([[0.0, 1.0], [-2.0, -3.0]], [0.0, 1.0])
    >>> p.n, p.chains
    (2, 1)
    """

    def __init__(self, A: npt.ArrayLike, B: npt.ArrayLike) -> None:
        a = np.asarray(A, dtype=np.float64)
        b = np.asarray(B, dtype=np.float64)
        if a.ndim != 2 or a.shape[0] != a.shape[1] or not 1 <= a.shape[0] <= N_MAX:
            raise ValueError(f"argument `A`: must be a square (n, n) array with 1 <= n <= {N_MAX}, got shape {a.shape}")
        n = a.shape[0]
        if b.shape not in ((n,), (n, 1)):
            raise ValueError(f"argument `B`: must have shape ({n},) or ({n}, 1), got {b.shape}")
        b = b.reshape(n)
        a.setflags(write=False)
        b.setflags(write=False)
        super().__init__(Plant.linear(a.tolist(), b.tolist()), (a, b))

    @property
    def A(self) -> npt.NDArray[np.float64]:
        """``A`` (read-only)."""
        return self._args[0]  # type: ignore[no-any-return]

    @property
    def B(self) -> npt.NDArray[np.float64]:
        """``B`` as shape ``(n,)`` (read-only)."""
        return self._args[1]  # type: ignore[no-any-return]


class NormalForm(PlantModel):
    """``x_i' = x_{i+1}``, ``x_n' = f(t, x) + g(t, x) (u + delta)``: a
    feedback-linearizable plant of order ``n`` given by Python callables; with
    ``chains = m >= 2``, the multivariable normal form of ``m`` chains.

    **Several chains.** The state is chain-major, ``x = (y_1, y_1', ...,
    y_1^(n-1), y_2, ..., y_m^(n-1))`` (length ``m n``, the order ``n`` of
    every chain and ``m`` given, not inferred), and ``y^(n) = f(t, x) + G(t,
    x) u + delta`` with ``f`` returning ``m`` values and ``g`` the ``(m, m)``
    decoupling matrix ``G``; the feedback is ``u = G^-1 (v - f)``. The
    disturbance enters every chain's top derivative directly (as for
    :func:`two_link_arm`), so the law's ``L`` bounds ``|delta|``. The run
    stops with ``RuntimeError`` (saying when) where ``G`` is singular, its
    condition number ``cond_1(G) = |G|_1 |G^-1|_1`` exceeds
    ``max_condition`` (default ``2**42 ~ 4.4e12``: ``u`` then keeps about
    three significant digits) or ``1/|G^-1|_1 < g_min`` (for ``m = 1`` this
    is ``|g| < g_min``). In continuous mode the chains are simulated
    decoupled and ``G`` is evaluated on the output grid; sampled mode needs
    ``m n <= 8``. A reference is an ``(m, n + 1)`` array ``r(t)`` (one row
    per chain) or :func:`ptc.references.per_chain`.

    Parameters
    ----------
    f, g
        Callables ``(t: float, x: numpy array of length n m) -> float`` (one
        chain), or returning an array of ``m`` values (``f``) and an ``(m,
        m)`` array (``g``). Slow (one Python call each per evaluation) and
        the run holds the GIL; an exception they raise ends the run and
        comes through unchanged; a wrong shape or a non-finite value ends it
        with ``ValueError`` naming ``f`` or ``g``.
    g_min
        The declared bound ``|g| >= g_min > 0`` (``1/|G^-1|_1 >= g_min``):
        the run stops with ``RuntimeError`` (saying when) below it.
    n
        The order of each chain.
    chains
        The number of chains ``m`` (default 1).
    max_condition
        The largest accepted ``cond_1(G)`` (several chains only), finite and
        ``>= 1``.

    Raises
    ------
    TypeError
        ``f`` or ``g`` is not callable.
    ValueError
        ``g_min`` is not finite and positive, ``n`` is not in ``1..8``,
        ``chains`` is below 1, or ``max_condition`` is given for one chain
        or is not finite and ``>= 1``.
    """

    def __init__(
        self,
        f: Callable[[float, npt.NDArray[np.float64]], Any],
        g: Callable[[float, npt.NDArray[np.float64]], Any],
        g_min: float,
        n: int,
        chains: int = 1,
        max_condition: float | None = None,
    ) -> None:
        cond = None if max_condition is None else float(max_condition)
        native = Plant.normal_form(f, g, float(g_min), int(n), int(chains), cond)
        args: tuple[Any, ...] = (f, g, float(g_min), int(n))
        if int(chains) != 1 or cond is not None:
            args = (*args, int(chains), cond)
        super().__init__(native, args)


class _Builtin(PlantModel):
    """A native model of the worked examples (see :func:`dc_motor`,
    :func:`pendulum`, :func:`two_link_arm`)."""

    def __repr__(self) -> str:
        func = _BUILTINS[self._args[0]]
        names = func.__code__.co_varnames[: func.__code__.co_argcount]
        given = ", ".join(f"{k}={v!r}" for k, v in zip(names, self._args[1:], strict=True) if v is not None)
        return f"ptc.plants.{self._args[0]}({given})"


def _checked(name: str, value: float | None) -> float | None:
    if value is not None and not math.isfinite(float(value)):
        raise ValueError(f"argument `{name}`: must be finite, got {value!r}")
    return None if value is None else float(value)


def dc_motor(
    resistance: float | None = None,
    inductance: float | None = None,
    inertia: float | None = None,
    friction: float | None = None,
    torque_constant: float | None = None,
    back_emf_constant: float | None = None,
) -> PlantModel:
    """The DC-motor position servo of the worked example: ``x = (theta [rad],
    omega [rad/s], i [A])``, ``u`` the armature voltage [V].

    ``J omega' = K_t i - b omega``, ``L i' = u - R i - K_e omega``: a linear
    third-order plant not in chain form. Defaults (``None``): ``R = 1 Ohm``,
    ``L = 0.5 H``, ``J = 0.01 kg m^2``, ``b = 0.1 N m s/rad``,
    ``K_t = K_e = 0.01`` (docs/examples.md). Raises ``ValueError`` for a
    parameter that is not finite and positive.
    """
    args = tuple(
        _checked(k, v)
        for k, v in (
            ("resistance", resistance),
            ("inductance", inductance),
            ("inertia", inertia),
            ("friction", friction),
            ("torque_constant", torque_constant),
            ("back_emf_constant", back_emf_constant),
        )
    )
    return _Builtin(Plant.dc_motor(*args), ("dc_motor", *args))


def pendulum(
    mass: float | None = None,
    length: float | None = None,
    damping: float | None = None,
    gravity: float | None = None,
) -> PlantModel:
    """The damped pendulum of the worked example: ``x = (theta [rad] from the
    downward vertical, theta' [rad/s])``, ``u`` a torque [N m].

    ``m l^2 theta'' = -m g0 l sin(theta) - b theta' + u + delta``: normal form
    with ``g = 1/(m l^2)``, so the chain sees ``delta/(m l^2)``. Defaults
    (``None``): ``m = 1 kg``, ``l = 0.5 m``, ``b = 0.1 N m s/rad``,
    ``g0 = 9.80665 m/s^2``.
    """
    args = tuple(
        _checked(k, v) for k, v in (("mass", mass), ("length", length), ("damping", damping), ("gravity", gravity))
    )
    return _Builtin(Plant.pendulum(*args), ("pendulum", *args))


def two_link_arm(
    masses: tuple[float, float] | None = None,
    lengths: tuple[float, float] | None = None,
    centers: tuple[float, float] | None = None,
    inertias: tuple[float, float] | None = None,
    gravity: float | None = None,
) -> PlantModel:
    """The two-link planar arm of the worked example: ``x = (q1, q1', q2,
    q2')`` [rad, rad/s], ``u`` the two joint torques [N m]; two chains of
    order 2 under the computed torque ``tau = M(q) v + c(q, q') + g(q)``.

    Defaults (``None``): uniform links of 1 kg and 1 m, centres of mass at
    0.5 m, inertias ``m l^2/12``, ``g0 = 9.80665 m/s^2``. One controller
    drives both joints; a reference for each joint goes in
    :func:`ptc.references.per_chain`.
    """
    pairs = {"masses": masses, "lengths": lengths, "centers": centers, "inertias": inertias}
    checked: list[Any] = []
    for k, v in pairs.items():
        if v is None:
            checked.append(None)
            continue
        vv = tuple(float(x) for x in v)
        if len(vv) != 2 or not all(math.isfinite(x) for x in vv):
            raise ValueError(f"argument `{k}`: must be two finite values, got {v!r}")
        checked.append(vv)
    checked.append(_checked("gravity", gravity))
    return _Builtin(Plant.two_link_arm(*checked), ("two_link_arm", *checked))


_BUILTINS: dict[str, Callable[..., PlantModel]] = {
    "dc_motor": dc_motor,
    "pendulum": pendulum,
    "two_link_arm": two_link_arm,
}


def _rebuild(cls: str, args: tuple[Any, ...]) -> PlantModel:
    if cls == "Linear":
        return Linear(*args)
    if cls == "NormalForm":
        return NormalForm(*args)
    return _BUILTINS[args[0]](*args[1:])
