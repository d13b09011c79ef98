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
    """The gain ``kappa(t)`` and the time scaling ``tau = phi(t)`` (docs/method.md §2).

    ``kappa(t) = eta / (alpha (Tc - eta (t - t0)))`` on ``[t0, t0 + Tc)``, 1
    elsewhere, saturated at ``kappa_max`` (default: the gain at
    ``Tc - t = Tc * machine epsilon``; never inf). Requires ``tc > 0``,
    ``alpha > 0``, ``0 < eta <= 1``, all finite. Time methods take a scalar
    (giving a float) or an array of any shape (giving an array of that shape).
    """

    def __new__(
        cls, tc: float, alpha: float, eta: float, t0: float = 0.0, kappa_max: float | None = None
    ) -> TimeBaseGenerator: ...
    @property
    def tc(self) -> float:
        """``Tc``, the predefined upper bound of the settling time."""
    @property
    def alpha(self) -> float:
        """``alpha``."""
    @property
    def eta(self) -> float:
        """``eta``."""
    @property
    def t0(self) -> float:
        """The start time ``t0``."""
    @property
    def kappa_max(self) -> float:
        """The saturation level of ``kappa``."""
    @property
    def bound(self) -> float | None:
        """``eta / (alpha Tc (1 - eta))`` (Corollary 2), ``None`` when ``eta = 1``."""
    @overload
    def kappa(self, t: float) -> float:
        """``kappa(t)`` (saturated; 1 outside the window)."""
    @overload
    def kappa(self, t: _ArrayLike) -> _Array: ...
    @overload
    def kappa_dot(self, t: float) -> float:
        """``kappa'(t) = alpha kappa^2`` where ``kappa`` is not saturated, else 0."""
    @overload
    def kappa_dot(self, t: _ArrayLike) -> _Array: ...
    @overload
    def tau(self, t: float) -> float:
        """``tau = -(1/alpha) ln(1 - eta (t - t0)/Tc)``; 0 before the window, its end value after."""
    @overload
    def tau(self, t: _ArrayLike) -> _Array: ...
    @overload
    def t_of_tau(self, tau: float) -> float:
        """``t = (Tc/eta)(1 - exp(-alpha tau)) + t0``."""
    @overload
    def t_of_tau(self, tau: _ArrayLike) -> _Array: ...
    @overload
    def phase(self, t: float) -> str:
        """``"before"`` (``t < t0``), ``"window"`` (``t0 <= t < t0 + Tc``) or ``"after"`` (also for NaN)."""
    @overload
    def phase(self, t: _ArrayLike) -> npt.NDArray[np.str_]: ...
    def __reduce__(self) -> tuple[type[TimeBaseGenerator], tuple[float, float, float, float, float | None]]: ...

def aux_coefficients(n: int, alpha: float) -> _Array:
    """``(a_1, ..., a_n)``: ``prod_{i=1..n} (s + alpha (i-1)) = s^n + a_1 s^(n-1) + ... + a_n``."""

def q_matrix(n: int, alpha: float) -> _Array:
    """``Q = C V`` (``y = Q z``), shape ``(n, n)``: controllability matrix times the Hankel ``V``."""

def q_inverse(n: int, alpha: float) -> _Array:
    """``Q^-1`` (``z = Q^-1 y``), shape ``(n, n)``."""

@final
class LinearLaw:
    """``w(z) = -k_n z_1 - ... - k_1 z_n``; ``s^n + k_1 s^(n-1) + ... + k_n`` must be Hurwitz.

    ``n = len(k)``, from 1 to 8. Called as ``law(x, kappa=1.0)``: ``x`` of
    shape ``(n,)`` gives a float, ``(m, n)`` an array of shape ``(m,)``.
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
    """The Basin et al. homogeneous fixed-time law, time-scaled (Corollary 4, typo T2 corrected).

    ``g_i(s) = sig(s, (n - n eps1)/(n - (i-1) eps1)) + sig(s, (n + n eps2)/(n + (i-1) eps2))``,
    ``w(z) = rho^n (-k_n g_1(z_1) - ... - k_1 g_n(rho^-(n-1) z_n))``; ``k`` Hurwitz,
    ``0 < eps1 < 1``, ``eps2 > 0``, ``rho > 0``. ``t_bbf``: the unscaled law's UBST,
    giving ``settling_bound = t_bbf / rho``.
    """

    def __new__(
        cls, k: _ArrayLike, eps1: float, eps2: float, rho: float = 1.0, t_bbf: float | None = None
    ) -> BasinLaw: ...
    @property
    def k(self) -> _Array:
        """The gains ``(k_1, ..., k_n)``."""
    @property
    def eps1(self) -> float:
        """``eps1``."""
    @property
    def eps2(self) -> float:
        """``eps2``."""
    @property
    def rho(self) -> float:
        """``rho``."""
    @property
    def t_bbf(self) -> float | None:
        """``T_BBF``, if given."""
    @property
    def n(self) -> int:
        """The order ``n``."""
    @property
    def settling_bound(self) -> float | None:
        """``T_BBF / rho``, or ``None`` without ``t_bbf``."""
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

    ``zeta = l / kappa^2``: with ``kappa = 1`` (autonomous use) ``zeta = l``.
    Requires all of ``alpha1, beta1, alpha2, beta2, p, q, k, tc1, tc2 > 0``,
    ``k p < 1``, ``k q > 1``, ``l >= 0``. ``settling_bound = tc1 + tc2``.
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
        """``Gamma(1/4)^2 / (2 sqrt(alpha1) Gamma(1/2)) (alpha1/beta1)^(1/4)``."""
    @property
    def gamma2(self) -> float:
        """``Gamma(m_p) Gamma(m_q) / (alpha2^k Gamma(k) (q - p)) (alpha2/beta2)^m_p``."""
    @property
    def alpha1(self) -> float:
        """``alpha1``."""
    @property
    def beta1(self) -> float:
        """``beta1``."""
    @property
    def alpha2(self) -> float:
        """``alpha2``."""
    @property
    def beta2(self) -> float:
        """``beta2``."""
    @property
    def p(self) -> float:
        """``p``."""
    @property
    def q(self) -> float:
        """``q``."""
    @property
    def k(self) -> float:
        """``k``."""
    @property
    def tc1(self) -> float:
        """``Tc1``."""
    @property
    def tc2(self) -> float:
        """``Tc2``."""
    @property
    def l(self) -> float:  # noqa: E743
        """``L``, the disturbance bound."""
    @property
    def n(self) -> int:
        """Always 2."""
    @property
    def settling_bound(self) -> float:
        """``Tc1 + Tc2``."""
    @overload
    def sigma(self, z: list[float] | tuple[float, ...]) -> float:
        """The sliding variable ``sigma(z)``: shape ``(2,)`` gives a float, ``(m, 2)`` shape ``(m,)``."""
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

    ``BuiltinLaw("bhat_bernstein", a=0.5)`` is the law of kind ``"bhat_bernstein"``
    (the ``kind`` of the ``ptc`` command's ``[law]`` table) with parameter ``a``.
    Parameters are real numbers, 1-d sequences of them, strings or ``None``.
    An unknown kind raises ``ValueError`` naming ``kind``; an unknown or missing
    parameter, or one of the wrong type, ``TypeError`` naming it; a value the
    law rejects ``ValueError`` with ptc-core's message. A subclass gives the law a
    constructor taking the parameters by name: ``repr`` writes
    ``ClassName(p=v, ...)`` and unpickling calls ``ClassName(**params)``.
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
    """A user law: ``func(z, kappa) -> float``, ``z`` a float64 array of shape ``(n,)``.

    Slow (one Python call and one array per evaluation): for prototyping.
    ``settling_bound`` declares ``T_f`` (in tau; without it the controller
    needs ``eta = 1``). ``n`` declares the order (``None``: any). An
    exception raised by ``func`` propagates unchanged out of the call that
    evaluated the law. A plain callable passed as a law is wrapped as
    ``PythonLaw(func)``.
    """

    def __new__(
        cls,
        func: Callable[[_Array, float], SupportsFloat],
        settling_bound: float | None = None,
        n: int | None = None,
    ) -> PythonLaw: ...
    @property
    def func(self) -> Callable[[_Array, float], SupportsFloat]:
        """The callable."""
    @property
    def settling_bound(self) -> float | None:
        """The declared settling bound ``T_f``, or ``None``."""
    @property
    def n(self) -> int | None:
        """The declared order, or ``None``."""
    @overload
    def __call__(self, x: list[float] | tuple[float, ...], kappa: float = 1.0) -> float: ...
    @overload
    def __call__(self, x: _ArrayLike, kappa: float = 1.0) -> float | _Array: ...
    def __reduce__(self) -> tuple[type[PythonLaw], tuple[Any, float | None, int | None]]: ...

@final
class PredefinedTimeController:
    """Theorem 1: ``u = kappa^n upsilon(Omega^-1 x)`` on ``[t0, t0 + Tc)``, ``post_law(x)`` outside.

    ``upsilon(y) = w_L0(z) + a_n z_1 + ... + a_1 z_n`` at ``z = Q^-1 y``. The
    order ``n`` comes from the laws (or from ``n`` when both are Python
    callables of undeclared order). Checks ``eta >= 1 - exp(-alpha T_f)`` and,
    for a linear law, Lemma 2's root condition. ``u_max`` clamps the output.

    ``control`` never returns NaN or inf: a non-finite state gives ``u = 0``
    (flagged ``non_finite_state`` in ``diagnostics``), as in ptc-core's
    per-sample call; the simulator, not ``control``, rejects NaN states.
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
        """The gain."""
    @property
    def law(self) -> _Law:
        """The redesigned law ``w_L0``."""
    @property
    def post_law(self) -> _Law:
        """The post-window law ``w_L``."""
    @property
    def u_max(self) -> float | None:
        """The output limit, or ``None``."""
    @property
    def switch_times(self) -> tuple[float, float]:
        """``(t0, t0 + Tc)``: where the window opens and where ``post_law`` takes over."""
    def rearm(self, t0: float) -> PredefinedTimeController:
        """A NEW controller with the window restarted at ``t0`` (a set-point change, a new
        manoeuvre): the same gain parameters, laws, ``u_max`` and ``n``. The classes are
        immutable, so ``self`` is left as it is; raises ``ValueError`` for a non-finite ``t0``."""
    def z_coordinates(self, t: _ArrayLike, x: _ArrayLike) -> _Array:
        """``z = Q^-1 Omega(t)^-1 x`` inside the window ``[t0, t0 + Tc)`` (with
        ``Omega^-1 x = (x_1, x_2/kappa, ..., x_n/kappa^(n-1))`` and ``Q^-1`` as
        :func:`q_inverse` gives it), ``z = x`` outside it: the coordinates in which the law is
        evaluated. ``x`` of shape ``(n,)`` and scalar ``t`` give shape ``(n,)``; ``x`` of shape
        ``(m, n)`` and/or ``t`` of shape ``(m,)`` give shape ``(m, n)``."""
    @overload
    def control(self, t: float, x: list[float] | tuple[float, ...]) -> float:
        """``u(t, x)``: ``x`` of shape ``(n,)`` and scalar ``t`` give a float; ``x`` of shape
        ``(m, n)`` and/or ``t`` of shape ``(m,)`` give shape ``(m,)`` (a length-1 side broadcasts).
        A batch of 4096 or more with native laws releases the GIL (other Python threads run
        meanwhile) and is computed in chunks of 65536, checking for Ctrl-C between them."""
    @overload
    def control(self, t: _ArrayLike, x: _ArrayLike) -> float | _Array: ...
    def diagnostics(self, t: _ArrayLike, x: _ArrayLike) -> dict[str, Any]:
        """``u`` with what led to it: keys ``u``, ``phase``, ``kappa``, ``tau``, ``upsilon``,
        ``kappa_saturated``, ``output_saturated``, ``nan_fallback``, ``non_finite_state``
        (floats/str/bools for one sample, arrays for a batch)."""
    def __reduce__(
        self,
    ) -> tuple[type[PredefinedTimeController], tuple[TimeBaseGenerator, Any, Any, float | None, int]]: ...

@final
class AutonomousController:
    """The autonomous controller ``u = law(x)`` (``kappa = 1``), as in the paper's comparisons."""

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
        """The output limit, or ``None``."""
    @overload
    def control(self, t: float, x: list[float] | tuple[float, ...]) -> float:
        """``u(t, x) = law(x)`` (``t`` only sets the output shape)."""
    @overload
    def control(self, t: _ArrayLike, x: _ArrayLike) -> float | _Array: ...
    def diagnostics(self, t: _ArrayLike, x: _ArrayLike) -> dict[str, Any]:
        """As :meth:`PredefinedTimeController.diagnostics` (phase ``"after"``, ``kappa = 1``)."""
    def __reduce__(self) -> tuple[type[AutonomousController], tuple[Any, float | None, int]]: ...

def design_eta(alpha: float, t_f: float) -> float:
    """``1 - exp(-alpha t_f)``; see :func:`ptc.design.eta`."""

def design_gain_bound(tc: float, alpha: float, t_f: float) -> float | None:
    """See :func:`ptc.design.gain_bound`."""

def design_least_ubst(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """See :func:`ptc.design.least_ubst`."""

def design_slack(tc: float, alpha: float, t_f: float, t_hat: float) -> float:
    """See :func:`ptc.design.slack`."""

def design_alpha_for_gain_budget(tc: float, t_f: float, budget: float) -> float:
    """See :func:`ptc.design.alpha_for_gain_budget`."""

def design_alpha_for_slack(tc: float, t_f: float, t_hat: float, target: float) -> float:
    """See :func:`ptc.design.alpha_for_slack`."""

@final
class Disturbance:
    """A built-in matched disturbance ``delta(t)`` (build one with the
    :mod:`ptc.disturbance` functions: ``zero()``, ``sine(amplitude, period,
    phase=0.0)``, ``constant(value)``, ``random(bound, interval, seed)``,
    ``square(amplitude, period, phase=0.0)``, ``piecewise_constant(bound,
    interval, seed)``, or a family's ``members``).

    Evaluated natively by the simulators; callable, picklable, comparable,
    hashable; the repr rebuilds it.
    """

    def __new__(cls, kind: str, params: Sequence[float], seed: int = 0) -> Disturbance: ...
    @property
    def kind(self) -> str:
        """``"zero"``, ``"sine"``, ``"constant"``, ``"random"``, ``"square"``
        or ``"piecewise_constant"``."""
    @property
    def bound(self) -> float:
        """The bound ``L`` with ``|delta(t)| <= L``."""
    def __call__(self, t: float) -> float:
        """``delta(t)``."""
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...
    def __reduce__(self) -> tuple[type[Disturbance], tuple[str, list[float], int]]: ...

@final
class Plant:
    """A plant the simulators run; build one with :mod:`ptc.plants`."""

    @staticmethod
    def chain() -> Plant:
        """The chain of integrators ``x_n' = u + delta`` (what ``plant=None`` runs)."""
    @staticmethod
    def linear(a: Sequence[Sequence[float]], b: Sequence[float]) -> Plant:
        """``x' = A x + b (u + delta)``; ``a`` is ``n`` rows of ``n`` values, ``b`` has ``n``."""
    @staticmethod
    def dc_motor(
        resistance: float | None = None,
        inductance: float | None = None,
        inertia: float | None = None,
        friction: float | None = None,
        torque_constant: float | None = None,
        back_emf_constant: float | None = None,
    ) -> Plant:
        """The DC motor of the worked example; ``None`` takes the example's value."""
    @staticmethod
    def pendulum(
        mass: float | None = None,
        length: float | None = None,
        damping: float | None = None,
        gravity: float | None = None,
    ) -> Plant:
        """The damped pendulum of the worked example; ``None`` takes the example's value."""
    @staticmethod
    def two_link_arm(
        masses: tuple[float, float] | None = None,
        lengths: tuple[float, float] | None = None,
        centers: tuple[float, float] | None = None,
        inertias: tuple[float, float] | None = None,
        gravity: float | None = None,
    ) -> Plant:
        """The two-link planar arm of the worked example; ``None`` takes the
        example's value."""
    @staticmethod
    def normal_form(f: Callable[..., Any], g: Callable[..., Any], g_min: float, n: int) -> Plant:
        """``x_i' = x_{i+1}``, ``x_n' = f(t, x) + g(t, x)(u + delta)`` with Python
        callables ``f`` and ``g`` of order ``n`` and the declared ``g_min > 0``."""
    @property
    def kind(self) -> str:
        """The plant's kind: ``"chain"``, ``"linear"``, ``"dc_motor"``, ``"pendulum"``,
        ``"two_link_arm"`` or ``"normal_form"``."""
    @property
    def n(self) -> int | None:
        """The order of each chain (``None`` for the chain plant: any)."""
    @property
    def chains(self) -> int:
        """The number of chains (inputs)."""

@final
class Reference:
    """A reference ``r(t)`` with its derivatives: what :mod:`ptc.references` builds."""

    @staticmethod
    def sine(amplitude: float, omega: float, phase: float = 0.0) -> Reference:
        """``r = amplitude sin(omega t + phase)``."""
    @staticmethod
    def polynomial(coeffs: Sequence[float], t0: float = 0.0) -> Reference:
        """``r = sum_j coeffs[j] (t - t0)^j``."""
    @staticmethod
    def callable(func: Callable[[float], Any]) -> Reference:
        """A Python callable ``r(t) -> [r, r', ..., r^(n)]``."""
    @staticmethod
    def per_chain(chains: Sequence[Reference]) -> Reference:
        """One reference per chain of a plant with several."""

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
) -> dict[str, Any]: ...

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
) -> dict[str, Any]:
    """One closed-loop run as a dict (use :func:`ptc.simulate`, which has the
    defaults and passes every argument).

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

    ``method``: ``"auto"``, ``"dopri5"``, ``"dop853"`` or ``"rodas"``
    (``ValueError`` naming ``method`` otherwise).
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
    plant: Plant | None = None,
    reference: Reference | None = None,
) -> dict[str, Any]:
    """A sweep as a dict (use :func:`ptc.sweep`, which has the defaults and
    passes every argument). ``progress(done, total)`` is called with the GIL
    between chunks."""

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
    """Row ``i`` of ``x0s`` under ``disturbances[i]`` (one for all, or none),
    in parallel: the per-run columns as ``_sweep``'s dict has them."""

def _has_python_law(controller: PredefinedTimeController | AutonomousController) -> bool:
    """Whether the controller runs a Python-written law."""

def _family_members(
    kind: str,
    bound: float,
    a: float,
    b: float,
    count: int,
    seed: int,
    points: Sequence[Sequence[float]] | None = None,
) -> list[Disturbance]:
    """Members of a disturbance family (use :class:`ptc.disturbance.Family`)."""

def design_critical_period_linear(g: list[float] | tuple[float, ...]) -> float:
    """See :func:`ptc.design.critical_period_linear`."""

def design_kappa_cap(delta_star: float, h: float, safety: float) -> float:
    """See :func:`ptc.design.kappa_cap`."""

def design_sampled(
    example: str,
    h: float,
    safety: float,
    noise: float,
    ball: float,
    radius: float,
    disturbance: float,
    horizon: float,
    max_samples: int,
) -> dict[str, float | int | bool]:
    """See :func:`ptc.design.sampled`."""
