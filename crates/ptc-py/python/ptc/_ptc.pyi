"""The native module of ``ptc`` (PyO3 + rust-numpy bindings of ptc-core).

Conventions: every value is float64. "Real" arguments accept Python numbers,
numpy scalars, numpy arrays of a real dtype (bool, int, float) and anything
``numpy.asarray`` turns into one; complex, string or object data raise
``TypeError`` naming the argument, wrong shapes raise ``ValueError`` naming
it. Invalid parameters raise ``ValueError`` with ptc-core's message.
"""

from collections.abc import Callable, Sequence
from typing import Any, Self, SupportsFloat, TypeAlias, final, overload

import numpy as np
import numpy.typing as npt
from typing_extensions import disjoint_base

_Array: TypeAlias = npt.NDArray[np.float64]
_ArrayLike: TypeAlias = npt.ArrayLike
_Param: TypeAlias = float | Sequence[float] | _Array | str | None
_Law: TypeAlias = (
    LinearLaw | BasinLaw | AldanaLopezLaw | BuiltinLaw | PythonLaw | Callable[[_Array, float], SupportsFloat]
)

__all__ = [
    "N_MAX",
    "AldanaLopezLaw",
    "AutonomousController",
    "BasinLaw",
    "BuiltinLaw",
    "Disturbance",
    "LinearLaw",
    "Plant",
    "PredefinedTimeController",
    "PythonLaw",
    "Reference",
    "TimeBaseGenerator",
    "__version__",
    "_check_sweep_memory",
    "_family_members",
    "_has_python_law",
    "_run_cases",
    "_simulate",
    "_simulate_plant",
    "_sweep",
    "aux_coefficients",
    "design_alpha_for_gain_budget",
    "design_alpha_for_slack",
    "design_critical_period_linear",
    "design_eta",
    "design_gain_bound",
    "design_kappa_cap",
    "design_least_ubst",
    "design_sampled",
    "design_slack",
    "q_inverse",
    "q_matrix",
]

__version__: str
#: The largest plant order (``n`` runs from 1 to ``N_MAX``).
N_MAX: int

@final
class TimeBaseGenerator:
    """The time-base generator: the gain ``kappa(t)`` and the time scaling ``tau = phi(t)``.

    ``kappa(t) = eta / (alpha (Tc - eta (t - t0)))`` on the window
    ``[t0, t0 + Tc)``, 1 outside it, saturated at ``kappa_max``
    (docs/method.md §2). The time methods take a scalar (giving a float) or an
    array of any shape (giving an array of that shape).

    Parameters
    ----------
    tc : float
        ``Tc > 0``, the predefined upper bound of the settling time.
    alpha : float
        ``alpha > 0``, the rate of the time scaling.
    eta : float
        ``0 < eta <= 1``; ``eta = 1 - exp(-alpha T_f)`` makes a law of
        settling bound ``T_f`` settle before ``t0 + Tc``.
    t0 : float, default 0.0
        The time the window opens.
    kappa_max : float, optional
        The saturation level of ``kappa`` (default: the gain at
        ``Tc - t = Tc * machine epsilon``; never inf).

    Raises
    ------
    ValueError
        If a parameter is out of its range or not finite (ptc-core's
        message names it).

    Examples
    --------
    >>> import ptc
    >>> g = ptc.TimeBaseGenerator(tc=1.0, alpha=2.0, eta=0.5)
    >>> g.kappa(0.0)
    0.25
    >>> g.phase([-1.0, 0.5, 2.0]).tolist()
    ['before', 'window', 'after']
    """

    def __new__(
        cls, tc: float, alpha: float, eta: float, t0: float = 0.0, kappa_max: float | None = None
    ) -> TimeBaseGenerator: ...
    @property
    def tc(self) -> float:
        """``Tc``, the predefined upper bound of the settling time."""
    @property
    def alpha(self) -> float:
        """``alpha``, the rate of the time scaling."""
    @property
    def eta(self) -> float:
        """``eta``, with ``0 < eta <= 1``."""
    @property
    def t0(self) -> float:
        """The start time ``t0`` of the window."""
    @property
    def kappa_max(self) -> float:
        """The saturation level of ``kappa``."""
    @property
    def bound(self) -> float | None:
        """The gain bound ``eta / (alpha Tc (1 - eta))`` (Corollary 2), ``None`` when ``eta = 1``."""
    @overload
    def kappa(self, t: float) -> float:
        """Evaluate the gain ``kappa(t)``.

        ``kappa(t) = eta / (alpha (Tc - eta (t - t0)))`` on ``[t0, t0 + Tc)``, 1
        outside it, saturated at ``kappa_max``.

        Parameters
        ----------
        t : float or array_like
            The time(s).

        Returns
        -------
        float or numpy.ndarray
            ``kappa(t)``, a float for a scalar ``t``, else an array of ``t``'s shape.

        Raises
        ------
        TypeError
            If ``t`` is not real (complex, string or object data), naming ``t``.

        Examples
        --------
        >>> import ptc
        >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
        >>> g.kappa([0.0, 5.0]).tolist()
        [0.25, 1.0]
        """
    @overload
    def kappa(self, t: _ArrayLike) -> _Array: ...
    @overload
    def kappa_dot(self, t: float) -> float:
        """Evaluate the gain's derivative ``kappa'(t) = alpha kappa(t)^2``.

        It is 0 outside the window and where ``kappa`` is saturated.

        Parameters
        ----------
        t : float or array_like
            The time(s).

        Returns
        -------
        float or numpy.ndarray
            ``kappa'(t)``, a float for a scalar ``t``, else an array of ``t``'s shape.

        Raises
        ------
        TypeError
            If ``t`` is not real, naming ``t``.

        Examples
        --------
        >>> import ptc
        >>> ptc.TimeBaseGenerator(1.0, 2.0, 0.5).kappa_dot(0.0)
        0.125
        """
    @overload
    def kappa_dot(self, t: _ArrayLike) -> _Array: ...
    @overload
    def tau(self, t: float) -> float:
        """Evaluate the time scaling ``tau = phi(t)``.

        ``tau = -(1/alpha) ln(1 - eta (t - t0)/Tc)`` on the window; 0 before it,
        its end value ``-(1/alpha) ln(1 - eta)`` after it.

        Parameters
        ----------
        t : float or array_like
            The time(s).

        Returns
        -------
        float or numpy.ndarray
            ``tau``, a float for a scalar ``t``, else an array of ``t``'s shape.

        Raises
        ------
        TypeError
            If ``t`` is not real, naming ``t``.

        Examples
        --------
        >>> import math, ptc
        >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
        >>> math.isclose(g.tau(1.0), -math.log(0.5) / 2.0)
        True
        """
    @overload
    def tau(self, t: _ArrayLike) -> _Array: ...
    @overload
    def t_of_tau(self, tau: float) -> float:
        """Evaluate the inverse time scaling ``t = phi^-1(tau)``.

        ``t = (Tc/eta)(1 - exp(-alpha tau)) + t0``.

        Parameters
        ----------
        tau : float or array_like
            The scaled time(s).

        Returns
        -------
        float or numpy.ndarray
            ``t``, a float for a scalar ``tau``, else an array of ``tau``'s shape.

        Raises
        ------
        TypeError
            If ``tau`` is not real, naming ``tau``.

        Examples
        --------
        >>> import ptc
        >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
        >>> round(g.t_of_tau(g.tau(0.3)), 12)
        0.3
        """
    @overload
    def t_of_tau(self, tau: _ArrayLike) -> _Array: ...
    @overload
    def phase(self, t: float) -> str:
        """Tell where ``t`` lies relative to the window.

        Parameters
        ----------
        t : float or array_like
            The time(s).

        Returns
        -------
        str or numpy.ndarray
            ``"before"`` (``t < t0``), ``"window"`` (``t0 <= t < t0 + Tc``) or
            ``"after"`` (also for NaN): a str for a scalar ``t``, else an array of
            strings of ``t``'s shape.

        Raises
        ------
        TypeError
            If ``t`` is not real, naming ``t``.

        Examples
        --------
        >>> import ptc
        >>> ptc.TimeBaseGenerator(1.0, 2.0, 0.5, t0=3.0).phase(3.5)
        'window'
        """
    @overload
    def phase(self, t: _ArrayLike) -> npt.NDArray[np.str_]: ...
    def __reduce__(self) -> tuple[type[TimeBaseGenerator], tuple[float, float, float, float, float | None]]: ...

def aux_coefficients(n: int, alpha: float) -> _Array:
    """Compute the auxiliary system's coefficients ``(a_1, ..., a_n)``.

    ``prod_{i=1..n} (s + alpha (i-1)) = s^n + a_1 s^(n-1) + ... + a_n``
    (docs/method.md §3).

    Parameters
    ----------
    n : int
        The plant order, from 1 to ``N_MAX``.
    alpha : float
        ``alpha > 0``.

    Returns
    -------
    numpy.ndarray
        ``(a_1, ..., a_n)``, shape ``(n,)``.

    Raises
    ------
    ValueError
        If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.

    Examples
    --------
    >>> import ptc
    >>> ptc.aux_coefficients(3, 1.0).tolist()
    [3.0, 2.0, 0.0]
    """

def q_matrix(n: int, alpha: float) -> _Array:
    """Compute the transform ``Q = C V`` of the auxiliary system (``y = Q z``).

    ``C`` is the controllability matrix of the auxiliary system and ``V`` the
    Hankel matrix of its coefficients (docs/method.md §3).

    Parameters
    ----------
    n : int
        The plant order, from 1 to ``N_MAX``.
    alpha : float
        ``alpha > 0``.

    Returns
    -------
    numpy.ndarray
        ``Q``, shape ``(n, n)``.

    Raises
    ------
    ValueError
        If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> q = ptc.q_matrix(3, 1.0)
    >>> bool(np.allclose(q @ ptc.q_inverse(3, 1.0), np.eye(3)))
    True
    """

def q_inverse(n: int, alpha: float) -> _Array:
    """Compute ``Q^-1`` (``z = Q^-1 y``).

    Parameters
    ----------
    n : int
        The plant order, from 1 to ``N_MAX``.
    alpha : float
        ``alpha > 0``.

    Returns
    -------
    numpy.ndarray
        ``Q^-1``, shape ``(n, n)``.

    Raises
    ------
    ValueError
        If ``n`` is outside ``1..=N_MAX`` or ``alpha`` is invalid.

    Examples
    --------
    >>> import ptc
    >>> ptc.q_inverse(1, 1.0).tolist()
    [[1.0]]
    """

@final
class LinearLaw:
    """Linear state feedback ``w(z) = -k_n z_1 - ... - k_1 z_n``.

    The order is ``n = len(k)``, from 1 to ``N_MAX``; it settles
    asymptotically, so a redesigned controller with it needs ``eta = 1``.
    Called as ``law(x, kappa=1.0)``: ``x`` of shape ``(n,)`` gives a float,
    ``(m, n)`` an array of shape ``(m,)``.

    Parameters
    ----------
    k : array_like
        The gains ``(k_1, ..., k_n)``: ``s^n + k_1 s^(n-1) + ... + k_n`` must
        be Hurwitz.

    Raises
    ------
    ValueError
        If the polynomial is not Hurwitz or ``n`` is out of range.
    TypeError
        If ``k`` is not a 1-d sequence of real numbers, naming ``k``.

    Examples
    --------
    >>> import ptc
    >>> law = ptc.LinearLaw([6.0, 11.0, 6.0])
    >>> law([1.0, 0.0, 0.0])
    -6.0
    >>> law.n
    3
    """

    def __new__(cls, k: _ArrayLike) -> LinearLaw: ...
    @property
    def k(self) -> _Array:
        """The gains ``(k_1, ..., k_n)``."""
    @property
    def n(self) -> int:
        """The order ``n``."""
    @property
    def settling_bound(self) -> None:
        """``None``: the linear law settles asymptotically."""
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(self) -> tuple[type[LinearLaw], tuple[list[float]]]: ...

@final
class BasinLaw:
    """The Basin et al. homogeneous fixed-time law, time-scaled by ``rho`` (Corollary 4).

    ``g_i(s) = sig(s, (n - n eps1)/(n - (i-1) eps1)) + sig(s, (n + n eps2)/(n + (i-1) eps2))``,
    ``w(z) = rho^n (-k_n g_1(z_1) - ... - k_1 g_n(rho^-(n-1) z_n))``
    (docs/method.md §5, typo T2 corrected). Called as ``law(x, kappa=1.0)``:
    ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an array of shape ``(m,)``.

    Parameters
    ----------
    k : array_like
        The gains ``(k_1, ..., k_n)``, Hurwitz as for :class:`LinearLaw`.
    eps1 : float
        ``0 < eps1 < 1``.
    eps2 : float
        ``eps2 > 0``.
    rho : float, default 1.0
        ``rho > 0``, the time scaling of the law.
    t_bbf : float, optional
        The unscaled law's UBST ``T_BBF``, giving ``settling_bound = t_bbf / rho``.

    Raises
    ------
    ValueError
        If a parameter is out of its range (ptc-core's message names it).
    TypeError
        If ``k`` is not a 1-d sequence of real numbers, naming ``k``.

    Examples
    --------
    >>> import ptc
    >>> law = ptc.BasinLaw([3.0, 3.0, 1.0], 3 / 22, 3 / 18, rho=2.0, t_bbf=578.38)
    >>> law.settling_bound
    289.19
    >>> law([0.0, 0.0, 0.0])
    0.0
    """

    def __new__(
        cls, k: _ArrayLike, eps1: float, eps2: float, rho: float = 1.0, t_bbf: float | None = None
    ) -> BasinLaw: ...
    @property
    def k(self) -> _Array:
        """The gains ``(k_1, ..., k_n)``."""
    @property
    def eps1(self) -> float:
        """The exponent parameter ``eps1``, ``0 < eps1 < 1``."""
    @property
    def eps2(self) -> float:
        """The exponent parameter ``eps2 > 0``."""
    @property
    def rho(self) -> float:
        """The time scaling ``rho > 0``."""
    @property
    def t_bbf(self) -> float | None:
        """``T_BBF``, the unscaled law's UBST, or ``None`` when not given."""
    @property
    def n(self) -> int:
        """The order ``n``."""
    @property
    def settling_bound(self) -> float | None:
        """The settling bound ``T_BBF / rho``, or ``None`` without ``t_bbf``."""
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(
        self,
    ) -> tuple[type[BasinLaw], tuple[list[float], float, float, float, float | None]]: ...

@final
class AldanaLopezLaw:
    """The Aldana-López et al. second-order law with disturbance rejection (Corollary 5, n = 2 only).

    ``zeta = l / kappa^2``: with ``kappa = 1`` (autonomous use) ``zeta = l``
    (docs/method.md §5). ``settling_bound = tc1 + tc2``. Called as
    ``law(x, kappa=1.0)``: ``x`` of shape ``(2,)`` gives a float, ``(m, 2)``
    an array of shape ``(m,)``.

    Parameters
    ----------
    alpha1, beta1, alpha2, beta2 : float
        The gains of the two stages, all ``> 0``.
    p, q, k : float
        The exponents, all ``> 0``, with ``k p < 1`` and ``k q > 1``.
    tc1, tc2 : float
        The settling-time bounds of the two stages, ``> 0``.
    l : float, default 0.0
        ``L >= 0``, the bound of the matched disturbance.

    Raises
    ------
    ValueError
        If a parameter is out of its range (ptc-core's message names it).

    Examples
    --------
    >>> import ptc
    >>> law = ptc.examples.polyakov_law()
    >>> law.n, law.settling_bound
    (2, 10.0)
    >>> law([1.0, 0.0]) < 0.0
    True
    """

    def __new__(
        cls,
        alpha1: float,
        beta1: float,
        alpha2: float,
        beta2: float,
        p: float,
        q: float,
        k: float,
        tc1: float,
        tc2: float,
        l: float = 0.0,  # noqa: E741
    ) -> AldanaLopezLaw: ...
    @property
    def gamma1(self) -> float:
        """``gamma1 = Gamma(1/4)^2 / (2 sqrt(alpha1) Gamma(1/2)) (alpha1/beta1)^(1/4)``."""
    @property
    def gamma2(self) -> float:
        """``gamma2 = Gamma(m_p) Gamma(m_q) / (alpha2^k Gamma(k) (q - p)) (alpha2/beta2)^m_p``."""
    @property
    def alpha1(self) -> float:
        """The first stage's gain ``alpha1``."""
    @property
    def beta1(self) -> float:
        """The first stage's gain ``beta1``."""
    @property
    def alpha2(self) -> float:
        """The second stage's gain ``alpha2``."""
    @property
    def beta2(self) -> float:
        """The second stage's gain ``beta2``."""
    @property
    def p(self) -> float:
        """The exponent ``p``."""
    @property
    def q(self) -> float:
        """The exponent ``q``."""
    @property
    def k(self) -> float:
        """The exponent ``k``."""
    @property
    def tc1(self) -> float:
        """The first stage's settling bound ``Tc1``."""
    @property
    def tc2(self) -> float:
        """The second stage's settling bound ``Tc2``."""
    @property
    def l(self) -> float:  # noqa: E743
        """``L``, the disturbance bound."""
    @property
    def n(self) -> int:
        """The order, always 2."""
    @property
    def settling_bound(self) -> float:
        """The settling bound ``Tc1 + Tc2``."""
    @overload
    def sigma(self, z: list[float] | tuple[float, ...]) -> float:
        """Evaluate the sliding variable ``sigma(z)`` of the law's first stage.

        Parameters
        ----------
        z : array_like
            Shape ``(2,)`` or ``(m, 2)``.

        Returns
        -------
        float or numpy.ndarray
            A float for shape ``(2,)``, an array of shape ``(m,)`` for ``(m, 2)``.

        Raises
        ------
        ValueError
            If ``z`` has another shape, naming ``z``.
        TypeError
            If ``z`` is not real, naming ``z``.

        Examples
        --------
        >>> import ptc
        >>> ptc.examples.polyakov_law().sigma([0.0, 0.0])
        0.0
        """
    @overload
    def sigma(self, z: _ArrayLike) -> float | _Array: ...
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(
        self,
    ) -> tuple[
        type[AldanaLopezLaw], tuple[float, float, float, float, float, float, float, float, float, float]
    ]: ...

@disjoint_base
class BuiltinLaw:
    """A built-in law ``w(z, kappa)`` by its kind and parameters: the base of the classes of :mod:`ptc.laws`.

    ``BuiltinLaw("bhat_bernstein", a=0.5)`` is the law of kind
    ``"bhat_bernstein"`` (the ``kind`` of the ``ptc`` command's ``[law]``
    table) with parameter ``a``. A subclass gives the law a constructor taking
    the parameters by name: ``repr`` writes ``ClassName(p=v, ...)`` and
    unpickling calls ``ClassName(**params)``. Called as ``law(x, kappa=1.0)``:
    ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an array of shape ``(m,)``.

    Parameters
    ----------
    kind : str
        The law kind, e.g. ``"bhat_bernstein"``.
    **params
        The law's parameters: real numbers, 1-d sequences of them, strings or
        ``None``.

    Raises
    ------
    ValueError
        For an unknown ``kind`` (naming ``kind``), or a value the law rejects
        (ptc-core's message).
    TypeError
        For an unknown or missing parameter, or one of the wrong type, naming it.

    Examples
    --------
    >>> import ptc
    >>> law = ptc.BuiltinLaw("bhat_bernstein", a=0.5)
    >>> law.kind, law.n, law.params
    ('bhat_bernstein', 2, {'a': 0.5})
    >>> law([1.0, 0.0]) < 0.0
    True
    """

    def __new__(cls, kind: str, /, **params: _Param) -> Self: ...
    @property
    def kind(self) -> str:
        """The law kind, e.g. ``"bhat_bernstein"``."""
    @property
    def params(self) -> dict[str, float | list[float] | str | None]:
        """The parameters given, in the law's order (a new dict each time)."""
    @property
    def n(self) -> int:
        """The order ``n``."""
    @property
    def settling_bound(self) -> float | None:
        """The uniform bound ``T_f`` of the settling time, ``None`` if the law has none."""
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(self) -> tuple[Callable[[], Self], tuple[()]]: ...

@final
class PythonLaw:
    """A user law: a Python callable ``func(z, kappa) -> float``.

    ``z`` is a float64 array of shape ``(n,)``. Slow (one Python call and one
    array per evaluation): for prototyping. An exception raised by ``func``
    propagates unchanged out of the call that evaluated the law. A plain
    callable passed as a law is wrapped as ``PythonLaw(func)``. Called as
    ``law(x, kappa=1.0)``: ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an
    array of shape ``(m,)``.

    Parameters
    ----------
    func : callable
        ``func(z, kappa) -> float``.
    settling_bound : float, optional
        The declared uniform settling bound ``T_f`` (in ``tau``); without it a
        redesigned controller needs ``eta = 1``.
    n : int, optional
        The declared order (``None``: any order).

    Raises
    ------
    TypeError
        If ``func`` is not callable, naming ``func``.
    ValueError
        If ``settling_bound`` is not positive and finite, or ``n`` is out of
        range.

    Examples
    --------
    >>> import ptc
    >>> law = ptc.PythonLaw(lambda z, kappa: -3.0 * float(z.sum()), n=2)
    >>> law([1.0, 1.0])
    -6.0
    """

    def __new__(
        cls,
        func: Callable[[_Array, float], SupportsFloat],
        settling_bound: float | None = None,
        n: int | None = None,
    ) -> PythonLaw: ...
    @property
    def func(self) -> Callable[[_Array, float], SupportsFloat]:
        """The callable ``func(z, kappa)``."""
    @property
    def settling_bound(self) -> float | None:
        """The declared settling bound ``T_f`` (in tau), or ``None``."""
    @property
    def n(self) -> int | None:
        """The declared order, or ``None`` (any order)."""
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(self) -> tuple[type[PythonLaw], tuple[Any, float | None, int | None]]: ...

@final
class PredefinedTimeController:
    """Theorem 1's controller: ``u = kappa^n upsilon(Omega^-1 x)`` on ``[t0, t0 + Tc)``, ``post_law(x)`` outside.

    ``upsilon(y) = w_L0(z) + a_n z_1 + ... + a_1 z_n`` at ``z = Q^-1 y``
    (docs/method.md §4). Construction checks ``eta >= 1 - exp(-alpha T_f)``
    and, for a linear law, Lemma 2's root condition. ``control`` never returns
    NaN or inf: a non-finite state gives ``u = 0`` (flagged
    ``non_finite_state`` in ``diagnostics``); the simulator, not ``control``,
    rejects NaN states.

    Parameters
    ----------
    gain : TimeBaseGenerator
        The gain ``kappa(t)``.
    law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
        The law ``w_L0`` redesigned on the window.
    post_law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
        The law ``w_L`` used outside the window.
    u_max : float, optional
        The output limit: ``u`` is clamped to ``[-u_max, u_max]``.
    n : int, optional
        The plant order, needed only when both laws are Python callables of
        undeclared order.

    Raises
    ------
    ValueError
        If the laws' orders differ (naming ``law`` or ``post_law``), the order
        cannot be inferred (naming ``n``), or ``eta`` is too small for the
        law's settling bound (ptc-core's message).
    TypeError
        If ``law`` or ``post_law`` is not a law or a callable, naming it.

    Examples
    --------
    >>> import ptc
    >>> gain = ptc.TimeBaseGenerator(tc=10.0, alpha=1.0, eta=1.0)
    >>> ctrl = ptc.PredefinedTimeController(gain, ptc.LinearLaw([21.0, 134.75, 257.25]),
    ...                                     ptc.LinearLaw([6.0, 11.0, 6.0]))
    >>> ctrl.n, ctrl.switch_times
    (3, (0.0, 10.0))
    >>> ctrl.control(20.0, [1.0, 0.0, 0.0])
    -6.0
    """

    def __new__(
        cls,
        gain: TimeBaseGenerator,
        law: _Law,
        post_law: _Law,
        u_max: float | None = None,
        n: int | None = None,
    ) -> PredefinedTimeController: ...
    @property
    def n(self) -> int:
        """The plant order ``n``."""
    @property
    def gain(self) -> TimeBaseGenerator:
        """The gain, a :class:`TimeBaseGenerator`."""
    @property
    def law(self) -> _Law:
        """The redesigned law ``w_L0``."""
    @property
    def post_law(self) -> _Law:
        """The post-window law ``w_L``."""
    @property
    def u_max(self) -> float | None:
        """The output limit, or ``None`` (unlimited)."""
    @property
    def switch_times(self) -> tuple[float, float]:
        """The times ``(t0, t0 + Tc)`` where the window opens and where ``post_law`` takes over."""
    def rearm(self, t0: float) -> PredefinedTimeController:
        """Return a new controller with the window restarted at ``t0``.

        For a set-point change or a new manoeuvre: the same gain parameters,
        laws, ``u_max`` and ``n``. The classes are immutable, so ``self`` is left
        as it is.

        Parameters
        ----------
        t0 : float
            The new start time of the window.

        Returns
        -------
        PredefinedTimeController
            The rearmed controller.

        Raises
        ------
        ValueError
            If ``t0`` is not finite.

        Examples
        --------
        >>> import ptc
        >>> ctrl = ptc.examples.linear()
        >>> ctrl.rearm(5.0).switch_times
        (5.0, 15.0)
        >>> ctrl.switch_times
        (0.0, 10.0)
        """
    def z_coordinates(self, t: _ArrayLike, x: _ArrayLike) -> _Array:
        """Compute the coordinates ``z`` in which the law is evaluated.

        ``z = Q^-1 Omega(t)^-1 x`` inside the window ``[t0, t0 + Tc)`` (with
        ``Omega^-1 x = (x_1, x_2/kappa, ..., x_n/kappa^(n-1))`` and ``Q^-1`` as
        :func:`q_inverse` gives it), ``z = x`` outside it.

        Parameters
        ----------
        t : float or array_like
            A time, or times of shape ``(m,)``.
        x : array_like
            A state of shape ``(n,)``, or states of shape ``(m, n)``.

        Returns
        -------
        numpy.ndarray
            Shape ``(n,)`` for one ``t`` and one ``x``, else ``(m, n)`` (a length-1
            side broadcasts).

        Raises
        ------
        ValueError
            If a shape does not fit, naming ``t`` or ``x``.
        TypeError
            If ``t`` or ``x`` is not real, naming it.

        Examples
        --------
        >>> import ptc
        >>> ctrl = ptc.examples.linear()
        >>> ctrl.z_coordinates(20.0, [1.0, 2.0, 3.0]).tolist()
        [1.0, 2.0, 3.0]
        """
    @overload
    def control(self, t: float, x: list[float] | tuple[float, ...]) -> float:
        """Compute the control ``u(t, x)``.

        A batch of 4096 or more rows with native laws releases the GIL (other
        Python threads run meanwhile) and is computed in chunks of 65536, checking
        for Ctrl-C between them.

        Parameters
        ----------
        t : float or array_like
            A time, or times of shape ``(m,)``.
        x : array_like
            A state of shape ``(n,)``, or states of shape ``(m, n)``.

        Returns
        -------
        float or numpy.ndarray
            A float for one ``t`` and one ``x``, else an array of shape ``(m,)``
            (a length-1 side broadcasts).

        Raises
        ------
        ValueError
            If a shape does not fit, naming ``t`` or ``x``.
        TypeError
            If ``t`` or ``x`` is not real, naming it.
        KeyboardInterrupt
            On Ctrl-C during a long batch.

        Examples
        --------
        >>> import ptc
        >>> ctrl = ptc.examples.linear()
        >>> ctrl.control([20.0, 30.0], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).tolist()
        [-6.0, -11.0]
        """
    @overload
    def control(self, t: _ArrayLike, x: _ArrayLike) -> float | _Array: ...
    def diagnostics(self, t: _ArrayLike, x: _ArrayLike) -> dict[str, Any]:
        """Compute ``u(t, x)`` together with what led to it.

        Parameters
        ----------
        t : float or array_like
            A time, or times of shape ``(m,)``.
        x : array_like
            A state of shape ``(n,)``, or states of shape ``(m, n)``.

        Returns
        -------
        dict
            Keys ``u``, ``phase``, ``kappa``, ``tau``, ``upsilon``,
            ``kappa_saturated``, ``output_saturated``, ``nan_fallback`` and
            ``non_finite_state``: floats, str and bools for one sample, arrays for
            a batch.

        Raises
        ------
        ValueError
            If a shape does not fit, naming ``t`` or ``x``.
        TypeError
            If ``t`` or ``x`` is not real, naming it.

        Examples
        --------
        >>> import ptc
        >>> d = ptc.examples.linear().diagnostics(20.0, [1.0, 0.0, 0.0])
        >>> d["phase"], d["u"], d["kappa"]
        ('after', -6.0, 1.0)
        """
    def __reduce__(
        self,
    ) -> tuple[type[PredefinedTimeController], tuple[TimeBaseGenerator, Any, Any, float | None, int]]: ...

@final
class AutonomousController:
    """The autonomous controller ``u = law(x)`` (``kappa = 1``), as in the paper's comparisons.

    Parameters
    ----------
    law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
        The law.
    u_max : float, optional
        The output limit: ``u`` is clamped to ``[-u_max, u_max]``.
    n : int, optional
        The plant order, needed only for a Python callable of undeclared order.

    Raises
    ------
    ValueError
        If the order cannot be inferred (naming ``n``) or is out of range.
    TypeError
        If ``law`` is not a law or a callable, naming ``law``.

    Examples
    --------
    >>> import ptc
    >>> ctrl = ptc.AutonomousController(ptc.LinearLaw([6.0, 11.0, 6.0]), u_max=5.0)
    >>> ctrl.control(0.0, [1.0, 0.0, 0.0])
    -5.0
    """

    def __new__(
        cls, law: _Law, u_max: float | None = None, n: int | None = None
    ) -> AutonomousController: ...
    @property
    def n(self) -> int:
        """The plant order ``n``."""
    @property
    def law(self) -> _Law:
        """The law."""
    @property
    def u_max(self) -> float | None:
        """The output limit, or ``None`` (unlimited)."""
    @overload
    def control(self, t: float, x: list[float] | tuple[float, ...]) -> float:
        """Compute the control ``u(t, x) = law(x)``.

        ``t`` only sets the output's shape.

        Parameters
        ----------
        t : float or array_like
            A time, or times of shape ``(m,)``.
        x : array_like
            A state of shape ``(n,)``, or states of shape ``(m, n)``.

        Returns
        -------
        float or numpy.ndarray
            A float for one ``t`` and one ``x``, else an array of shape ``(m,)``.

        Raises
        ------
        ValueError
            If a shape does not fit, naming ``t`` or ``x``.
        TypeError
            If ``t`` or ``x`` is not real, naming it.

        Examples
        --------
        >>> import ptc
        >>> ptc.examples.linear_autonomous().control(0.0, [0.0, 0.0, 1.0])
        -21.0
        """
    @overload
    def control(self, t: _ArrayLike, x: _ArrayLike) -> float | _Array: ...
    def diagnostics(self, t: _ArrayLike, x: _ArrayLike) -> dict[str, Any]:
        """Compute ``u(t, x)`` with what led to it, as :meth:`PredefinedTimeController.diagnostics`.

        The phase is always ``"after"`` and ``kappa = 1``.

        Parameters
        ----------
        t : float or array_like
            A time, or times of shape ``(m,)``.
        x : array_like
            A state of shape ``(n,)``, or states of shape ``(m, n)``.

        Returns
        -------
        dict
            The keys of :meth:`PredefinedTimeController.diagnostics`.

        Raises
        ------
        ValueError
            If a shape does not fit, naming ``t`` or ``x``.
        TypeError
            If ``t`` or ``x`` is not real, naming it.

        Examples
        --------
        >>> import ptc
        >>> d = ptc.examples.linear_autonomous().diagnostics(0.0, [1.0, 0.0, 0.0])
        >>> d["u"], d["phase"], d["kappa"]
        (-257.25, 'after', 1.0)
        """
    def __reduce__(self) -> tuple[type[AutonomousController], tuple[Any, float | None, int]]: ...

def design_eta(alpha: float, t_f: float) -> float:
    """The native :func:`ptc.design.eta` (use that function; it documents the formula)."""

def design_gain_bound(tc: float, alpha: float, t_f: float) -> float | None:
    """The native :func:`ptc.design.gain_bound` (use that function; it documents the formula)."""

def design_least_ubst(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """The native :func:`ptc.design.least_ubst` (use that function; it documents the formula)."""

def design_slack(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """The native :func:`ptc.design.slack` (use that function; it documents the formula)."""

def design_alpha_for_gain_budget(tc: float, t_f: float, budget: float) -> float:
    """The native :func:`ptc.design.alpha_for_gain_budget` (use that function; it documents the formula)."""

def design_alpha_for_slack(tc: float, t_f: float, t_hat: float, target: float) -> float:
    """The native :func:`ptc.design.alpha_for_slack` (use that function; it documents the formula)."""

@final
class Disturbance:
    """A built-in matched disturbance ``delta(t)``, evaluated natively by the simulators.

    Build one with the :mod:`ptc.disturbance` functions (``zero()``,
    ``sine(amplitude, period, phase=0.0)``, ``constant(value)``,
    ``random(bound, interval, seed)``, ``square(amplitude, period, phase=0.0)``,
    ``piecewise_constant(bound, interval, seed)``) or a family's ``members``.
    Callable as ``d(t)``, picklable, comparable, hashable; the repr rebuilds it.

    Parameters
    ----------
    kind : str
        ``"zero"``, ``"sine"``, ``"constant"``, ``"random"``, ``"square"`` or
        ``"piecewise_constant"``.
    params : sequence of float
        The kind's parameters, in the order of its :mod:`ptc.disturbance`
        function.
    seed : int, default 0
        The seed of ``"random"`` and ``"piecewise_constant"``.

    Raises
    ------
    ValueError
        For an unknown kind or a wrong number of parameters (naming ``kind``),
        or an invalid parameter value.

    Examples
    --------
    >>> import ptc
    >>> d = ptc.Disturbance("constant", [0.5])
    >>> d(3.0), d.bound, d.kind
    (0.5, 0.5, 'constant')
    """

    def __new__(cls, kind: str, params: Sequence[float], seed: int = 0) -> Disturbance: ...
    @property
    def kind(self) -> str:
        """The kind: ``"zero"``, ``"sine"``, ``"constant"``, ``"random"``, ``"square"`` or ``"piecewise_constant"``."""
    @property
    def bound(self) -> float:
        """The bound ``L`` with ``|delta(t)| <= L``."""
    def __call__(self, t: float) -> float: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __reduce__(self) -> tuple[type[Disturbance], tuple[str, list[float], int]]: ...

@final
class Plant:
    """A plant the simulators run; build one with :mod:`ptc.plants`.

    Examples
    --------
    >>> from ptc import _ptc
    >>> _ptc.Plant.chain().kind
    'chain'
    """

    @staticmethod
    def chain() -> Plant:
        """Build the chain of integrators ``x_n' = u + delta`` (what ``plant=None`` runs).

        Returns
        -------
        Plant
            The chain plant, of any order.
        """
    @staticmethod
    def linear(a: Sequence[Sequence[float]], b: Sequence[float]) -> Plant:
        """Build the linear plant ``x' = A x + b (u + delta)``.

        Parameters
        ----------
        a : sequence of sequence of float
            ``A``: ``n`` rows of ``n`` values.
        b : sequence of float
            ``b``: ``n`` values.

        Returns
        -------
        Plant
            The plant.

        Raises
        ------
        ValueError
            If the pair is not controllable or badly conditioned, naming ``a`` or ``b``.
        """
    @staticmethod
    def dc_motor(
        resistance: float | None = None,
        inductance: float | None = None,
        inertia: float | None = None,
        friction: float | None = None,
        torque_constant: float | None = None,
        back_emf_constant: float | None = None,
    ) -> Plant:
        """Build the DC motor of the worked example (:func:`ptc.plants.dc_motor`).

        Parameters
        ----------
        resistance, inductance, inertia, friction, torque_constant, back_emf_constant : float, optional
            The physical parameters; ``None`` takes the example's value.

        Returns
        -------
        Plant
            The plant.

        Raises
        ------
        ValueError
            If a parameter is not positive and finite, naming it.
        """
    @staticmethod
    def pendulum(
        mass: float | None = None,
        length: float | None = None,
        damping: float | None = None,
        gravity: float | None = None,
    ) -> Plant:
        """Build the damped pendulum of the worked example (:func:`ptc.plants.pendulum`).

        Parameters
        ----------
        mass, length, damping, gravity : float, optional
            The physical parameters; ``None`` takes the example's value.

        Returns
        -------
        Plant
            The plant.

        Raises
        ------
        ValueError
            If a parameter is out of its range, naming it.
        """
    @staticmethod
    def two_link_arm(
        masses: tuple[float, float] | None = None,
        lengths: tuple[float, float] | None = None,
        centers: tuple[float, float] | None = None,
        inertias: tuple[float, float] | None = None,
        gravity: float | None = None,
    ) -> Plant:
        """Build the two-link planar arm of the worked example (:func:`ptc.plants.two_link_arm`).

        Parameters
        ----------
        masses, lengths, centers, inertias : tuple of float, optional
            The links' parameters, one per link; ``None`` takes the example's value.
        gravity : float, optional
            The gravity; ``None`` takes the example's value.

        Returns
        -------
        Plant
            The plant, of two chains.

        Raises
        ------
        ValueError
            If a parameter is out of its range, naming it.
        """
    @staticmethod
    def normal_form(
        f: Callable[..., Any],
        g: Callable[..., Any],
        g_min: float,
        n: int,
        chains: int = 1,
        max_condition: float | None = None,
    ) -> Plant:
        """Build the normal-form plant ``x_i' = x_{i+1}``, ``x_n' = f(t, x) + g(t, x)(u + delta)``.

        With ``chains = m >= 2``, the plant is ``m`` chains of order ``n``
        (the state chain-major, of length ``m n``) with
        ``y^(n) = f(t, x) + G(t, x) u + delta``; the feedback is
        ``u = G^-1 (v - f)`` (docs/method.md §9.4).

        Parameters
        ----------
        f, g : callable
            Python callables ``(t, x) -> float`` (one chain), or ``f`` returning
            ``m`` values and ``g`` an ``(m, m)`` array (``m`` chains).
        g_min : float
            The declared lower bound ``g_min > 0`` of ``|g|`` (of
            ``1/|G^-1|_1`` for several chains).
        n : int
            The order of each chain.
        chains : int, default 1
            The number ``m`` of chains.
        max_condition : float, optional
            The largest accepted ``cond_1(G)`` (default ``2**42``).

        Returns
        -------
        Plant
            The plant.

        Raises
        ------
        TypeError
            If ``f`` or ``g`` is not callable, naming it.
        ValueError
            If ``g_min`` is not positive and finite (naming ``g_min``), or ``n``,
            ``chains`` or ``max_condition`` is out of range.

        Examples
        --------
        >>> from ptc import _ptc
        >>> p = _ptc.Plant.normal_form(lambda t, x: 0.0, lambda t, x: 2.0, 0.5, 2)
        >>> p.kind
        'normal_form'
        """
    def dynamics(
        self, t: float, x: Sequence[float], u: Sequence[float], delta: float = 0.0
    ) -> npt.NDArray[np.float64]:
        """Evaluate the plant's own dynamics ``x' = F(t, x, u, delta)``.

        Parameters
        ----------
        t : float
            The time.
        x : list of float
            The plant's state.
        u : list of float
            The plant's input, one value per chain.
        delta : float, default 0.0
            The matched disturbance.

        Returns
        -------
        numpy.ndarray
            ``x'``.

        Raises
        ------
        ValueError
            For a state or input of the wrong length.

        Examples
        --------
        >>> from ptc import _ptc
        >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
        >>> p.dynamics(0.0, [1.0, 2.0], [3.0])
        array([2., 6.])
        """
    def to_chain(self, t: float, x: Sequence[float]) -> npt.NDArray[np.float64]:
        """Map the plant state ``x`` to the chain coordinates ``z = Z(t, x)``.

        Parameters
        ----------
        t : float
            The time.
        x : list of float
            The plant's state.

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
        >>> from ptc import _ptc
        >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
        >>> p.to_chain(0.0, [1.0, 2.0])
        array([0.5, 1. ])
        """
    def feedback(self, t: float, x: Sequence[float], v: Sequence[float]) -> npt.NDArray[np.float64]:
        """Compute the plant inputs ``u = U(t, x, v)`` that make the chains' inputs ``v``.

        Parameters
        ----------
        t : float
            The time.
        x : list of float
            The plant's state.
        v : list of float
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
        >>> from ptc import _ptc
        >>> p = _ptc.Plant.linear([[0.0, 1.0], [0.0, 0.0]], [0.0, 2.0])
        >>> p.feedback(0.0, [1.0, 2.0], [4.0])
        array([4.])
        """
    def reference_scale(self, n: int) -> float:
        """Return the factor ``s`` with which a reference on ``x_1`` enters the chain, ``z_1 = s x_1``.

        Parameters
        ----------
        n : int
            The order of the chains.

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
        >>> from ptc import _ptc
        >>> _ptc.Plant.chain().reference_scale(2)
        1.0
        """
    @property
    def kind(self) -> str:
        """The plant's kind: ``"chain"``, ``"linear"``, ``"dc_motor"``, ``"pendulum"``, ``"two_link_arm"`` or ``"normal_form"``."""
    @property
    def n(self) -> int | None:
        """The order of each chain (``None`` for the chain plant: any)."""
    @property
    def chains(self) -> int:
        """The number of chains (inputs)."""

@final
class Reference:
    """A reference ``r(t)`` with its derivatives: what :mod:`ptc.references` builds.

    Examples
    --------
    >>> from ptc import _ptc
    >>> type(_ptc.Reference.polynomial([1.0])).__name__
    'Reference'
    """

    @staticmethod
    def sine(amplitude: float, omega: float, phase: float = 0.0) -> Reference:
        """Build the reference ``r = amplitude sin(omega t + phase)``.

        Parameters
        ----------
        amplitude : float
            The amplitude.
        omega : float
            The angular frequency.
        phase : float, default 0.0
            The phase.

        Returns
        -------
        Reference
            The reference.

        Raises
        ------
        ValueError
            If a parameter is not finite, naming it.

        Examples
        --------
        >>> from ptc.references import Reference
        >>> type(Reference.sine(1.0, 2.0)).__name__
        'Reference'
        """
    @staticmethod
    def polynomial(coeffs: Sequence[float], t0: float = 0.0) -> Reference:
        """Build the reference ``r = sum_j coeffs[j] (t - t0)^j``.

        Parameters
        ----------
        coeffs : sequence of float
            The coefficients, constant term first.
        t0 : float, default 0.0
            The time origin.

        Returns
        -------
        Reference
            The reference.

        Raises
        ------
        ValueError
            If a coefficient is not finite or there is none.

        Examples
        --------
        >>> import ptc
        >>> from ptc.references import Reference
        >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
        ...                  reference=Reference.polynomial([1.0]))
        >>> round(float(r.x[-1, 0]), 6)
        1.0
        """
    @staticmethod
    def callable(func: Callable[[float], Any]) -> Reference:
        """Wrap a Python callable ``r(t) -> [r, r', ..., r^(n)]`` as a reference.

        Parameters
        ----------
        func : callable
            ``func(t)`` giving ``r`` and its first ``n`` derivatives.

        Returns
        -------
        Reference
            The reference.

        Raises
        ------
        TypeError
            If ``func`` is not callable, naming ``reference``.

        Examples
        --------
        >>> from ptc.references import Reference
        >>> type(Reference.callable(lambda t: [0.0, 0.0, 0.0])).__name__
        'Reference'
        """
    @staticmethod
    def per_chain(chains: Sequence[Reference]) -> Reference:
        """Combine one reference per chain of a plant with several.

        Parameters
        ----------
        chains : sequence of Reference
            One reference per chain.

        Returns
        -------
        Reference
            The combined reference.

        Examples
        --------
        >>> from ptc.references import Reference
        >>> one = Reference.polynomial([0.5])
        >>> type(Reference.per_chain([one, one])).__name__
        'Reference'
        """

def _simulate_plant(
    controller: PredefinedTimeController | AutonomousController,
    plant: Plant,
    reference: Reference | None,
    x0: Sequence[float],
    t_end: float,
    disturbance: Disturbance | Callable[[float], SupportsFloat] | None,
    mode: str,
    h: float | None,
    rtol: float,
    atol: float,
    t_start: float,
    grid_dt: float | None,
    noise: tuple[float, int] | None,
    u_sat: float | None,
    divergence_bound: float | None,
    discretization: str,
    method: str,
    landing: bool,
) -> dict[str, Any]:
    """One closed-loop run of `plant` tracking `reference`; every argument is
    passed by `ptc.simulate` (the defaults are written there only).
    """

def _check_sweep_memory(n: int, runs: int, thresholds: int, max_memory: int | str | None) -> None:
    """Checks that a sweep of `runs` runs of order `n` with `thresholds`
    settling thresholds fits in `max_memory`
    ([`ptc_sim::dynamic::MemoryEstimate::sweep`]); a `ValueError` naming
    `max_memory` otherwise.
    """

def _simulate(
    controller: PredefinedTimeController | AutonomousController,
    x0: _ArrayLike,
    t_end: float,
    disturbance: Disturbance | Callable[[float], SupportsFloat] | None,
    mode: str,
    h: float | None,
    rtol: float,
    atol: float,
    t_start: float,
    origin_cutoff: float | None,
    grid_dt: float | None,
    noise: tuple[float, int] | None,
    u_sat: float | None,
    settle_eps: Sequence[float],
    divergence_bound: float | None,
    discretization: str,
    method: str,
    max_memory: int | str | None,
    landing: bool,
) -> dict[str, Any]:
    """One closed-loop run as a dict (use :func:`ptc.simulate`, which has the
    defaults and passes every argument; the dict becomes a
    ``ptc.SimulationResult``).

    A run with native laws and disturbance releases the GIL and goes on a
    worker thread while the calling thread checks for signals every 50 ms:
    Ctrl-C cancels it (``KeyboardInterrupt``).

    ``divergence_bound`` (sampled mode only; ``ValueError`` with
    ``mode="continuous"``, or when not ``> 0``): a sampled run stops as
    diverged at the first sample with a state component beyond it or not
    finite, or with the law's value overflowed (``None``: ``1e12 * max(1,
    max_i |x0_i|)``). The dict's ``"divergence"`` is then a dict of the
    fields of :class:`ptc.Divergence` (``reason`` one of ``"beyond_bound"``,
    ``"non_finite_state"``, ``"control_overflow"``, ``"state_overflow"``; ``component`` 0-based or
    ``None``; ``x`` an array; ``message``), and ``None`` otherwise.

    ``method``: ``"auto"``, ``"dopri5"`` or ``"dop853"`` (``ValueError``
    naming ``method`` otherwise).

    ``landing`` (a bool; ``TypeError`` naming it otherwise): ``False`` turns
    off the implicit discretization's landing, the deadbeat row held over the
    last samples before ``Tc`` (``ValueError`` naming ``landing`` with
    ``mode="continuous"`` or the explicit discretization).
    """

def _sweep(
    controller: PredefinedTimeController | AutonomousController,
    x0s: _ArrayLike,
    t_end: float,
    disturbance: Disturbance | Callable[[float], SupportsFloat] | None,
    eps: float,
    ubst: float | None,
    threads: int | None,
    rtol: float,
    atol: float,
    origin_cutoff: float | None,
    mode: str,
    h: float | None,
    discretization: str,
    settle_eps: Sequence[float],
    noise: tuple[float, int] | None,
    u_sat: float | None,
    divergence_bound: float | None,
    progress: Callable[[int, int], object] | None,
    landing: bool,
    plant: Plant | None = None,
    reference: Reference | None = None,
) -> dict[str, Any]:
    """A sweep as a dict (use :func:`ptc.sweep`, which has the defaults and
    passes every argument; the dict becomes a ``ptc.SweepResult``).
    ``progress(done, total)`` is called with the GIL between chunks.
    """

def _run_cases(
    controller: PredefinedTimeController | AutonomousController,
    x0s: _ArrayLike,
    disturbances: Sequence[Disturbance],
    t_end: float,
    eps: float,
    threads: int | None,
    rtol: float,
    atol: float,
    origin_cutoff: float | None,
    mode: str,
    h: float | None,
    discretization: str,
) -> dict[str, Any]:
    """The per-run columns of runs each under its own built-in disturbance
    (`ptc.worst_case`'s population): row `i` of `x0s` under
    `disturbances[i]` (one for every row if a single one, zero if none), in
    parallel with the GIL released (a Python law: one after the other,
    holding it). Returns a dict as `_sweep`'s columns.
    """

def _has_python_law(controller: PredefinedTimeController | AutonomousController) -> bool:
    """Whether `controller` runs a Python-written law (`PythonLaw`): its
    sweeps then hold the GIL, and `ptc.sweep` spreads them over processes.
    """

def _family_members(
    kind: str,
    bound: float,
    a: float,
    b: float,
    count: int,
    seed: int,
    points: Sequence[Sequence[float]] | None = None,
) -> list[Disturbance]:
    """Members of a disturbance family (use :class:`ptc.disturbance.Family`).

    ``kind`` ``"sines"`` (``bound``, frequencies ``[a, b]``), ``"square"``
    (``bound``, periods ``[a, b]``) or ``"piecewise_constant"`` (``bound``,
    interval ``a``; ``b`` unused); with ``points`` (rows in the unit cube),
    the members at those points, else the first ``count`` members for
    ``seed``.
    """

def design_critical_period_linear(g: list[float] | tuple[float, ...]) -> float:
    """The native :func:`ptc.design.critical_period_linear` (use that function; it documents the formula)."""

def design_kappa_cap(delta_star: float, h: float, safety: float) -> float:
    """The native :func:`ptc.design.kappa_cap` (use that function; it documents the formula)."""

def design_sampled(
    source: str | PredefinedTimeController,
    h: float,
    safety: float,
    noise: float,
    ball: float,
    radius: float,
    disturbance: float,
    horizon: float,
    max_samples: int,
    initial_radius: float | None = None,
) -> dict[str, float | int | bool | None]:
    """The native :func:`ptc.design.sampled`, for a paper example (`source` a name) or a
    `PredefinedTimeController` with any law (use that function; it documents the formula).
    """
