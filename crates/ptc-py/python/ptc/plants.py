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

from ._args import array, integer, real, reals
from ._ptc import N_MAX, Plant

__all__ = ["Linear", "NormalForm", "PlantModel", "dc_motor", "pendulum", "two_link_arm"]


class PlantModel:
    """A plant the simulators run: its ``kind``, chain order ``n``, ``chains`` and state length.

    The plant's state has length ``n * chains``. Build one with the classes
    and functions of this module, not with this constructor.

    Parameters
    ----------
    native : ptc._ptc.Plant
        The native plant.
    args : tuple
        The arguments that rebuild it (for ``repr``, ``==`` and pickling).

    Examples
    --------
    >>> import ptc
    >>> p = ptc.plants.two_link_arm()
    >>> isinstance(p, ptc.plants.PlantModel), p.kind, p.n, p.chains, p.state_len
    (True, 'two_link_arm', 2, 2, 4)
    """

    _native: Plant
    _args: tuple[Any, ...]

    def __init__(self, native: Plant, args: tuple[Any, ...]) -> None:
        self._native = native
        self._args = args

    @property
    def kind(self) -> str:
        """The kind: ``"linear"``, ``"dc_motor"``, ``"pendulum"``, ``"two_link_arm"`` or ``"normal_form"``."""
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
        """Evaluate the plant's own dynamics ``x' = F(t, x, u, delta)``.

        Parameters
        ----------
        t : float
            The time.
        x : array_like
            The plant's state, of length ``state_len``.
        u : array_like or float
            The plant's input, one value per chain (a float for one chain).
        delta : float, default 0.0
            The matched disturbance.

        Returns
        -------
        numpy.ndarray
            ``x'``, of the state's length.

        Raises
        ------
        ValueError
            For a state or input of the wrong length, naming it.

        Examples
        --------
        >>> import ptc
        >>> ptc.plants.Linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 1.0]).dynamics(0.0, [1.0, 2.0], 3.0)
        array([2., 3.])
        """
        return self._native.dynamics(real("t", t), _row(x), _row(u), real("delta", delta))

    def to_chain(self, t: float, x: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Map the plant state ``x`` to the chain coordinates ``z = Z(t, x)``.

        Parameters
        ----------
        t : float
            The time.
        x : array_like
            The plant's state, of length ``state_len``.

        Returns
        -------
        numpy.ndarray
            ``z``, chain-major for several chains.

        Raises
        ------
        ValueError
            For a state of the wrong length.

        Examples
        --------
        >>> import ptc
        >>> ptc.plants.Linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0]).to_chain(0.0, [1.0, 2.0])
        array([0.5, 1. ])
        """
        return self._native.to_chain(real("t", t), _row(x))

    def feedback(self, t: float, x: npt.ArrayLike, v: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Compute the plant inputs ``u = U(t, x, v)`` that make the chains' inputs ``v``.

        Parameters
        ----------
        t : float
            The time.
        x : array_like
            The plant's state, of length ``state_len``.
        v : array_like or float
            The chain controllers' outputs, one per chain.

        Returns
        -------
        numpy.ndarray
            ``u``, one value per chain.

        Raises
        ------
        RuntimeError
            Where the feedback is undefined (``|g| < g_min``, a singular
            decoupling matrix).

        Examples
        --------
        >>> import ptc
        >>> ptc.plants.Linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0]).feedback(0.0, [1.0, 2.0], 4.0)
        array([4.])
        """
        return self._native.feedback(real("t", t), _row(x), _row(v))

    def reference_scale(self) -> float:
        """Return the factor ``s`` with which a reference on ``x_1`` enters the chain, ``z_1 = s x_1``.

        Returns
        -------
        float
            ``s``: 1 but for a linear plant.

        Raises
        ------
        ValueError
            When ``x_1`` is not a flat output.

        Examples
        --------
        >>> import ptc
        >>> ptc.plants.pendulum().reference_scale()
        1.0
        """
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
    """A controllable single-input linear plant ``x' = A x + B (u + delta)``.

    Parameters
    ----------
    A : array_like
        The ``(n, n)`` state matrix, ``1 <= n <= 8``, finite.
    B : array_like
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
        a = array("A", A)
        b = array("B", B)
        if a.ndim != 2 or a.shape[0] != a.shape[1] or not 1 <= a.shape[0] <= N_MAX:
            raise ValueError(f"argument `A`: must be a square (n, n) array with 1 <= n <= {N_MAX}, got shape {a.shape}")
        n = a.shape[0]
        if b.shape not in ((n,), (n, 1)):
            raise ValueError(f"argument `B`: must have shape ({n},) or ({n}, 1), got {b.shape}")
        b = b.reshape(n)
        for name, m in (("A", a), ("B", b)):
            if not np.all(np.isfinite(m)):
                raise ValueError(f"argument `{name}`: must be finite (no NaN or inf)")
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
    """A feedback-linearizable plant ``x_n' = f(t, x) + g(t, x) (u + delta)`` of Python callables.

    ``x_i' = x_{i+1}`` for ``i < n``: the normal form of order ``n``; with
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
    f, g : callable
        Callables ``(t: float, x: numpy array of length n m) -> float`` (one
        chain), or returning an array of ``m`` values (``f``) and an ``(m,
        m)`` array (``g``). Slow (one Python call each per evaluation) and
        the run holds the GIL; an exception they raise ends the run and
        comes through unchanged; a wrong shape or a non-finite value ends it
        with ``ValueError`` naming ``f`` or ``g``.
    g_min : float
        The declared bound ``|g| >= g_min > 0`` (``1/|G^-1|_1 >= g_min``):
        the run stops with ``RuntimeError`` (saying when) below it.
    n : int
        The order of each chain.
    chains : int, default 1
        The number of chains ``m`` (default 1).
    max_condition : float, optional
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

    Examples
    --------
    >>> import math, ptc
    >>> p = ptc.plants.NormalForm(lambda t, x: -math.sin(x[0]), lambda t, x: 2.0, 1.0, 2)
    >>> r = ptc.simulate(ptc.examples.polyakov(), [1.0, 0.0], 12.0, plant=p)
    >>> r.settling_time(1e-6) < 10.0
    True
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
        g_min, n, chains = real("g_min", g_min), integer("n", n), integer("chains", chains)
        cond = None if max_condition is None else real("max_condition", max_condition)
        native = Plant.normal_form(f, g, g_min, n, chains, cond)
        args: tuple[Any, ...] = (f, g, g_min, n)
        if chains != 1 or cond is not None:
            args = (*args, chains, cond)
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
    if value is None:
        return None
    v = real(name, value)
    if not math.isfinite(v):
        raise ValueError(f"argument `{name}`: must be finite, got {value!r}")
    return v


def dc_motor(
    resistance: float | None = None,
    inductance: float | None = None,
    inertia: float | None = None,
    friction: float | None = None,
    torque_constant: float | None = None,
    back_emf_constant: float | None = None,
) -> PlantModel:
    """Build the DC-motor position servo of the worked example.

    ``x = (theta [rad], omega [rad/s], i [A])``, ``u`` the armature voltage
    [V]; ``J omega' = K_t i - b omega``, ``L i' = u - R i - K_e omega``: a
    linear third-order plant not in chain form (docs/examples.md).

    Parameters
    ----------
    resistance : float, optional
        ``R``, default 1 Ohm.
    inductance : float, optional
        ``L``, default 0.5 H.
    inertia : float, optional
        ``J``, default 0.01 kg m^2.
    friction : float, optional
        ``b``, default 0.1 N m s/rad.
    torque_constant : float, optional
        ``K_t``, default 0.01.
    back_emf_constant : float, optional
        ``K_e``, default 0.01.

    Returns
    -------
    PlantModel
        The plant (``kind`` ``"dc_motor"``, ``n = 3``, one chain).

    Raises
    ------
    ValueError
        For a parameter that is not finite and positive, naming it.

    Examples
    --------
    >>> import ptc
    >>> motor = ptc.plants.dc_motor(inertia=0.02)
    >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0, plant=motor,
    ...                  reference=ptc.references.polynomial([1.0]))
    >>> r.settling_time(1e-6) < 10.0
    True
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
    """Build the damped pendulum of the worked example.

    ``x = (theta [rad] from the downward vertical, theta' [rad/s])``, ``u`` a
    torque [N m]; ``m l^2 theta'' = -m g0 l sin(theta) - b theta' + u + delta``:
    normal form with ``g = 1/(m l^2)``, so the chain sees ``delta/(m l^2)``.

    Parameters
    ----------
    mass : float, optional
        ``m``, default 1 kg.
    length : float, optional
        ``l``, default 0.5 m.
    damping : float, optional
        ``b``, default 0.1 N m s/rad.
    gravity : float, optional
        ``g0``, default 9.80665 m/s^2.

    Returns
    -------
    PlantModel
        The plant (``kind`` ``"pendulum"``, ``n = 2``, one chain).

    Raises
    ------
    ValueError
        For a parameter that is not finite (or out of its range), naming it.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.polyakov(), [3.0, 0.0], 12.0, plant=ptc.plants.pendulum())
    >>> r.settling_time(1e-6) < 10.0
    True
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
    """Build the two-link planar arm of the worked example.

    ``x = (q1, q1', q2, q2')`` [rad, rad/s], ``u`` the two joint torques
    [N m]; two chains of order 2 under the computed torque
    ``tau = M(q) v + c(q, q') + g(q)``. One controller drives both joints; a
    reference for each joint goes in :func:`ptc.references.per_chain`.

    Parameters
    ----------
    masses : tuple of float, optional
        The links' masses, default 1 kg each.
    lengths : tuple of float, optional
        The links' lengths, default 1 m each.
    centers : tuple of float, optional
        The distances of the centres of mass from the joints, default 0.5 m.
    inertias : tuple of float, optional
        The links' inertias, default ``m l^2/12``.
    gravity : float, optional
        ``g0``, default 9.80665 m/s^2.

    Returns
    -------
    PlantModel
        The plant (``kind`` ``"two_link_arm"``, ``n = 2``, two chains).

    Raises
    ------
    ValueError
        For a pair that is not two finite values, or a parameter out of its
        range, naming it.

    Examples
    --------
    >>> import ptc
    >>> arm = ptc.plants.two_link_arm(masses=(1.0, 0.5))
    >>> ref = ptc.references.per_chain([ptc.references.polynomial([0.5]), None])
    >>> r = ptc.simulate(ptc.examples.polyakov(), [0.0, 0.0, 0.0, 0.0], 12.0, plant=arm, reference=ref)
    >>> r.u.shape[1]
    2
    """
    pairs = {"masses": masses, "lengths": lengths, "centers": centers, "inertias": inertias}
    checked: list[Any] = []
    for k, v in pairs.items():
        if v is None:
            checked.append(None)
            continue
        vv = tuple(reals(k, v))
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
