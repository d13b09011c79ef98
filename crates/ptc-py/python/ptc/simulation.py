"""Closed-loop simulation: :func:`simulate` (one run) and :func:`sweep`
(many initial states, in parallel), on the Rust simulators of ``ptc-sim``.

The plant is the chain of integrators ``x_i' = x_{i+1}``,
``x_n' = u(t, x) + delta(t)``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Any, Literal, SupportsFloat

import numpy as np
import numpy.typing as npt

from . import _ptc
from ._ptc import AutonomousController, Disturbance, PredefinedTimeController

__all__ = ["Divergence", "SimulationResult", "SweepResult", "Trajectory", "simulate", "sweep"]

_Array = npt.NDArray[np.float64]
_Controller = PredefinedTimeController | AutonomousController
_Dist = Disturbance | Callable[[float], SupportsFloat] | None


class Trajectory:
    """Recorded samples of a run: ``t``, ``x`` (shape ``(len(t), n)``),
    ``u`` (the control applied; the equivalent control while sliding),
    ``kappa``, ``tau`` (numpy arrays), ``phase`` (``"before"``, ``"window"``,
    ``"after"``) and ``mode`` (``"free"``, ``"sliding"``, ``"at_origin"``,
    ``"sampled"``) (lists of str).

    The same samples shaped like python-control's ``TimeResponseData`` (and
    scipy's ``solve_ivp`` result), one row per signal, one column per sample:
    :attr:`time` (``t``), :attr:`states` (``x.T``, shape ``(n, len(t))``),
    :attr:`inputs` (``u``, shape ``(1, len(t))``) and :attr:`outputs`
    (``x.T`` over ``u``, shape ``(n + 1, len(t))``). ``t``, ``x`` and ``u``
    stay as the sample-major aliases.
    """

    t: _Array
    x: _Array
    u: _Array
    kappa: _Array
    tau: _Array
    phase: list[str]
    mode: list[str]
    #: ``t0 + Tc`` of a predefined-time controller (``None`` for an autonomous one).
    tc: float | None

    def __init__(self, data: dict[str, Any], tc: float | None = None) -> None:
        self.t = data["t"]
        self.x = data["x"]
        self.u = data["u"]
        self.kappa = data["kappa"]
        self.tau = data["tau"]
        self.phase = data["phase"]
        self.mode = data["mode"]
        self.tc = tc

    def __len__(self) -> int:
        return len(self.t)

    @property
    def n(self) -> int:
        """The plant order."""
        return int(self.x.shape[1])

    @property
    def time(self) -> _Array:
        """The sample times, shape ``(len(t),)``: :attr:`t` itself (python-control's name)."""
        return self.t

    @property
    def states(self) -> _Array:
        """The states, one row per ``x_i``: ``x.T``, shape ``(n, len(t))``
        (python-control's and scipy's layout; a view of :attr:`x`)."""
        return self.x.T

    @property
    def inputs(self) -> _Array:
        """The plant input ``u(t)`` as one row: shape ``(1, len(t))`` (a view
        of :attr:`u`)."""
        return self.u.reshape(1, -1)

    @property
    def outputs(self) -> _Array:
        """The outputs of the closed loop, ``y = (x_1, ..., x_n, u)``: the
        :attr:`states` over the :attr:`inputs`, shape ``(n + 1, len(t))`` (a
        new array)."""
        return np.vstack((self.states, self.inputs))

    def settling_time(self, eps: float) -> float | None:
        """The first recorded time with ``||x(t)||_2 <= eps`` (``None``: never).

        Resolution: the recorded samples. The true first crossing lies in
        ``(t[k-1], t[k]]``, so the value is an upper bound within one recorded
        step (or grid spacing). :meth:`SimulationResult.settling_time` returns
        the simulator's event-located time instead for the ``settle_eps`` the
        run was asked for.
        """
        if len(self.t) == 0:
            return None
        norms = np.sqrt(np.sum(self.x * self.x, axis=1))
        hit = np.nonzero(norms <= eps)[0]
        return float(self.t[hit[0]]) if hit.size else None

    def plot(self, title: str | None = None) -> Any:
        """A matplotlib figure: one row per ``x_i(t)``, then ``u(t)`` on a
        symlog axis, with a dashed line at ``t0 + Tc``. Needs matplotlib
        (``pip install matplotlib``, or the ``ptc[plot]`` extra).
        """
        try:
            import matplotlib.pyplot as plt
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "plot() needs matplotlib, which is not installed: "
                "pip install matplotlib (or the ptc[plot] extra)"
            ) from e
        n = self.n
        fig, axes = plt.subplots(n + 1, 1, sharex=True, figsize=(7.0, 1.7 * (n + 1)), squeeze=False)
        rows = [axes[i, 0] for i in range(n + 1)]
        for i in range(n):
            rows[i].plot(self.t, self.x[:, i], lw=1.2)
            rows[i].set_ylabel(f"$x_{i + 1}$")
        rows[n].plot(self.t, self.u, lw=1.0, color="C3")
        rows[n].set_yscale("symlog", linthresh=1.0)
        rows[n].set_ylabel("$u$")
        rows[n].set_xlabel("$t$")
        if self.tc is not None:
            for ax in rows:
                ax.axvline(self.tc, ls="--", lw=0.8, color="k")
            rows[0].annotate(
                "$T_c$", (self.tc, 1.0), xycoords=("data", "axes fraction"), ha="right", va="top"
            )
        for ax in rows:
            ax.grid(True, alpha=0.3)
        if title is not None:
            rows[0].set_title(title)
        fig.tight_layout()
        return fig

    def to_pandas(self) -> Any:
        """A pandas DataFrame with columns ``time`` (python-control's name
        for :attr:`t`), ``x1`` ... ``xn``, ``u``, ``kappa``, ``tau``,
        ``phase``, ``mode``, one row per sample. Needs pandas
        (``pip install pandas``, or the ``ptc[pandas]`` extra)."""
        try:
            import pandas as pd  # type: ignore[import-untyped,unused-ignore]
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "to_pandas() needs pandas, which is not installed: "
                "pip install pandas (or the ptc[pandas] extra)"
            ) from e
        cols: dict[str, Any] = {"time": self.t}
        for i in range(self.n):
            cols[f"x{i + 1}"] = self.x[:, i]
        cols.update(u=self.u, kappa=self.kappa, tau=self.tau, phase=self.phase, mode=self.mode)
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(n={self.n}, samples={len(self)})"


def _same(a: Any, b: Any) -> bool:
    """``a == b`` for a field of :class:`Divergence` (arrays elementwise; NaN
    equals NaN: a diverged state can hold one)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(a, b, equal_nan=True))
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    return bool(a == b)


@dataclass(frozen=True, eq=False)
class Divergence:
    """Where, when and why a sampled-data run was stopped as diverged
    (:attr:`SimulationResult.divergence`).

    A sampled loop diverges when it is sampled too slowly: a predefined-time
    law near ``Tc``, where ``kappa`` grows without bound at a fixed ``h``, or
    a law whose gain grows with ``|x|`` sampled at a large state. The simulator stops at the first
    sample where a state component is not finite or exceeds ``bound``, or
    where the law's value overflowed, or where a state near the float limit
    made the next period's integration overflow; the result keeps the samples up to the
    last one within the bound. ``str()`` is :attr:`message`. Equal when every
    field is (``x`` elementwise, NaN equal to NaN); picklable; not hashable.
    """

    #: The sample time at which the criterion held.
    t: float
    #: Which criterion: ``"beyond_bound"`` (``|x[component]| > bound``),
    #: ``"non_finite_state"`` (``x[component]`` is inf or NaN),
    #: ``"control_overflow"`` (the law's value reached the float limit) or
    #: ``"state_overflow"`` (``x[component]`` is near the float limit and the
    #: next period's integration overflowed).
    reason: Literal["beyond_bound", "non_finite_state", "control_overflow", "state_overflow"]
    #: The offending state component, 0-based (``x[component]`` is the paper's
    #: ``x_(component+1)``; the ``ptc`` command's JSON counts from 1); ``None``
    #: for ``"control_overflow"``.
    component: int | None
    #: The state at ``t`` (beyond the bound or non-finite; for
    #: ``"control_overflow"``, the last recorded state), shape ``(n,)``, read-only.
    x: _Array
    #: The control held over the last period (for ``"control_overflow"``, the
    #: overflowed value at ``t``).
    u: float
    #: The bound ``|x_i|`` was checked against (``divergence_bound``, or the
    #: default ``1e12 * max(1, max_i |x0_i|)``).
    bound: float
    #: The gain ``kappa`` at the last recorded sample.
    kappa: float
    #: The largest ``kappa`` over the recorded samples (``max_kappa * h``: the
    #: largest gain-per-sample the loop ran at).
    max_kappa: float
    #: The sampling period ``h``.
    h: float
    #: The smallest ``||x||_2`` over the recorded samples: where the state
    #: stopped converging and began to grow.
    min_norm: float
    #: The time of ``min_norm``.
    t_min: float
    #: The simulator's one-line account (also in :attr:`SimulationResult.notes`).
    message: str

    def __post_init__(self) -> None:
        x = np.array(self.x, dtype=np.float64)
        x.setflags(write=False)
        object.__setattr__(self, "x", x)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Divergence):
            return NotImplemented
        return all(_same(getattr(self, f.name), getattr(other, f.name)) for f in fields(self))

    def __reduce__(self) -> tuple[type[Divergence], tuple[Any, ...]]:
        # Through __init__, so that an unpickled ``x`` is read-only too.
        return (type(self), tuple(getattr(self, f.name) for f in fields(self)))

    def __str__(self) -> str:
        return self.message


class SimulationResult(Trajectory):
    """The result of :func:`simulate`: the recorded steps (the
    :class:`Trajectory` attributes), and

    * ``settling``: ``{eps: first time with ||x||_2 <= eps, or None}`` for
      each requested ``settle_eps`` (located by the simulator);
    * ``max_abs_u``, ``max_kappa``; ``x_end`` (the state at ``t_end``, or at
      the last sample before a divergence);
    * ``stats``: ``rhs_evals``, ``accepted``, ``rejected``, ``starts``,
      ``control_evals``, ``sigma_evals``, ``mode_changes``, ``samples``;
    * ``notes``: what the simulator noted (collapse before a switch time, the
      cut-off firing, sliding), in order;
    * ``grid``: the uniform-grid :class:`Trajectory` (``grid_dt``) or ``None``;
    * ``sim_mode``: ``"continuous"`` or ``"sampled"``;
    * ``divergence``: a sampled run stopped as diverged, the
      :class:`Divergence` (``None`` otherwise, and always in continuous
      mode); ``diverged``: whether it is set. The recorded samples then end at
      or before ``divergence.t``, and the repr shows the message.
    """

    settling: dict[float, float | None]
    max_abs_u: float
    max_kappa: float
    x_end: _Array
    stats: dict[str, int]
    notes: list[str]
    grid: Trajectory | None
    sim_mode: str
    divergence: Divergence | None

    def __init__(self, data: dict[str, Any], tc: float | None = None) -> None:
        super().__init__(data["steps"], tc)
        self.settling = dict(data["settling"])
        self.max_abs_u = float(data["max_abs_u"])
        self.max_kappa = float(data["max_kappa"])
        self.x_end = data["x_end"]
        self.stats = dict(data["stats"])
        self.notes = list(data["notes"])
        self.grid = None if data["grid"] is None else Trajectory(data["grid"], tc)
        self.sim_mode = str(data["mode"])
        div = data["divergence"]
        self.divergence = None if div is None else Divergence(**div)

    @property
    def diverged(self) -> bool:
        """Whether the (sampled) run was stopped as diverged (:attr:`divergence`)."""
        return self.divergence is not None

    def settling_time(self, eps: float) -> float | None:
        """The first time with ``||x(t)||_2 <= eps`` (``None``: not within the run).

        For an ``eps`` in the run's ``settle_eps``, the simulator's value
        (located on the dense output, continuous mode; the first sample,
        sampled mode); otherwise from the recorded samples (and the grid, if
        any), an upper bound within one recorded step: see
        :meth:`Trajectory.settling_time`.
        """
        if eps in self.settling:
            return self.settling[eps]
        found = [s for s in (super().settling_time(eps),) if s is not None]
        if self.grid is not None:
            g = self.grid.settling_time(eps)
            if g is not None:
                found.append(g)
        return min(found) if found else None

    def __repr__(self) -> str:
        st = ", ".join(f"{e:g}: {t}" for e, t in self.settling.items())
        return (
            f"SimulationResult(n={self.n}, mode={self.sim_mode!r}, samples={len(self)}, "
            f"t_end={float(self.t[-1]) if len(self.t) else None}, settling={{{st}}}, "
            f"max_abs_u={self.max_abs_u:g}"
            + ("" if self.divergence is None else f", divergence={self.divergence.message!r}")
            + ")"
        )


def _tc_of(controller: _Controller) -> float | None:
    if isinstance(controller, PredefinedTimeController):
        g = controller.gain
        return g.t0 + g.tc
    return None


def simulate(
    controller: _Controller,
    x0: npt.ArrayLike,
    t_end: float,
    disturbance: _Dist = None,
    mode: str = "continuous",
    h: float | None = None,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    t_start: float = 0.0,
    origin_cutoff: float | None = None,
    grid_dt: float | None = None,
    noise: tuple[float, int] | None = None,
    u_sat: float | None = None,
    settle_eps: float | Sequence[float] = (1e-3, 1e-6),
    divergence_bound: float | None = None,
    discretization: str = "explicit",
    method: str = "auto",
) -> SimulationResult:
    """Simulates the closed loop from ``x0`` (shape ``(n,)``, finite) over
    ``[t_start, t_end]``.

    * ``mode="continuous"``: the ideal (Filippov) simulator, adaptive
      Dormand-Prince with tolerances ``rtol``/``atol``, switch times hit
      exactly, sliding handled with the equivalent control. ``method``:
      the Runge-Kutta pair, ``"auto"`` (the default: DOP853 when
      ``rtol < 5e-9``, so at the default tolerances, else Dormand-Prince
      5(4)), ``"dopri5"`` or ``"dop853"`` (``ValueError`` otherwise).
      ``origin_cutoff``: once ``||x||_2 <= origin_cutoff`` (and the law can
      hold the origin) the state is set to 0 and held there.
    * ``mode="sampled"``: what firmware does; requires ``h`` (the control
      period); ``noise=(amplitude, seed)`` adds uniform measurement noise,
      ``u_sat`` saturates the actuator. A loop sampled too slowly diverges
      (a predefined-time law near ``Tc``, where ``kappa`` grows at a fixed
      ``h``; a law whose gain grows with ``|x|``, at a large state). The run
      then stops at the first sample where a state component is not finite
      or has ``|x_i| > divergence_bound``, or where the law's value
      overflowed, and returns normally: the samples up to the last one within the bound,
      ``result.divergence`` (a :class:`Divergence`: when, which component,
      why) set, its message in ``result.notes``. It does not raise, nor
      record overflowed (``+-1.8e308``) or non-finite states.
      ``divergence_bound``: ``None`` (the default) is
      ``1e12 * max(1, max_i |x0_i|)``, far above any transient of a
      converging loop; ``math.inf`` keeps only the non-finite state and
      control overflow checks. It must be ``> 0`` (not NaN), and ``x0`` within
      it. ``discretization``: ``"explicit"`` (the default, the paper's law:
      evaluated at the sample and held) or ``"implicit"`` (the held control
      solves ``u = C(t_k + theta h, Phi x_k + Gamma u)``, the law at the
      state it produces, which converges where the explicit loop diverges
      near ``Tc``; docs/method.md section 7.8, docs/sampled.md).

    ``h``, ``noise``, ``u_sat``, ``divergence_bound`` and an implicit
    ``discretization`` apply to sampled mode
    only: given with ``mode="continuous"`` they raise ``ValueError`` (the
    continuous simulator has no divergence stop; ``result.divergence`` is
    then ``None``).

    ``disturbance``: ``None`` (zero), a :mod:`ptc.disturbance` built-in, or a
    Python callable ``f(t) -> float`` (slower: the run then holds the GIL, and
    an exception raised by ``f``, ``KeyboardInterrupt`` included, propagates
    as itself; otherwise the run releases the GIL and Ctrl-C stops it with
    ``KeyboardInterrupt`` within about 0.05 s: the calling thread checks for
    signals while the run goes on a worker thread). ``grid_dt`` also records on a uniform grid (``result.grid``). ``settle_eps``: the
    thresholds of the settling times the simulator locates.

    Raises ``ValueError`` for a bad ``x0`` (shape, NaN or inf, naming
    ``x0``) or invalid options (the simulator's message, naming the option,
    e.g. ``divergence_bound``), ``RuntimeError`` when the integration fails
    (a diverged sampled run is a result, not an error).
    """
    eps = [float(settle_eps)] if isinstance(settle_eps, (int, float)) else [float(e) for e in settle_eps]
    # Every argument, in the order of the parameters (`_simulate` has no defaults).
    data = _ptc._simulate(
        controller, x0, float(t_end), disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
        grid_dt, noise, u_sat, eps, divergence_bound, discretization, method
    )
    return SimulationResult(data, _tc_of(controller))


class SweepResult:
    """The result of :func:`sweep`.

    * ``x0``: the initial states, shape ``(m, n)``;
    * ``settle``: their settling times for ``eps`` (NaN: not settled within
      the run, or the run failed), shape ``(m,)``;
    * ``max_settle``: the empirical least UBST (the largest settling time),
      ``argmax``: the state attaining it, ``slack``: ``ubst - max_settle``;
    * ``unsettled``: runs that did not settle; ``n_failed``: how many runs
      failed, ``failures``: the messages of the first of them (at most 10);
      ``rhs_evals``: total work;
    * ``note``: why fewer threads than requested ran (at most
      ``min(4 x cores, states)``), or ``None``.
    """

    x0: _Array
    settle: _Array
    max_settle: float | None
    argmax: _Array | None
    slack: float | None
    unsettled: int
    failures: list[str]
    n_failed: int
    note: str | None
    rhs_evals: int
    eps: float
    ubst: float | None

    def __init__(self, data: dict[str, Any]) -> None:
        self.x0 = data["x0"]
        self.settle = data["settle"]
        self.max_settle = data["max_settle"]
        self.argmax = data["argmax"]
        self.slack = data["slack"]
        self.unsettled = int(data["unsettled"])
        self.failures = list(data["failures"])
        self.n_failed = int(data["n_failed"])
        self.note = data["note"]
        self.rhs_evals = int(data["rhs_evals"])
        self.eps = float(data["eps"])
        self.ubst = data["ubst"]

    def __repr__(self) -> str:
        return (
            f"SweepResult(runs={len(self.settle)}, eps={self.eps:g}, max_settle={self.max_settle}, "
            f"slack={self.slack}, unsettled={self.unsettled}, failures={self.n_failed})"
        )


def sweep(
    controller: _Controller,
    x0s: npt.ArrayLike,
    t_end: float,
    disturbance: _Dist = None,
    eps: float = 1e-6,
    ubst: float | None = None,
    threads: int | None = None,
    rtol: float = 1e-8,
    atol: float = 1e-10,
    origin_cutoff: float | None = None,
    mode: str = "continuous",
    h: float | None = None,
    discretization: str = "explicit",
) -> SweepResult:
    """Simulates (over ``[0, t_end]``) from every row of ``x0s`` (shape
    ``(m, n)``) and reports the settling times for ``eps``.

    ``mode``, ``h`` and ``discretization`` choose the simulator as in
    :func:`simulate`: ``"continuous"`` (the default) or ``"sampled"`` with
    the period ``h`` (required) and ``discretization`` ``"explicit"`` (the
    default) or ``"implicit"``. A sampled run that diverged counts as failed
    (in ``n_failed``, its message, saying when and why, in ``failures``) and
    has no settling time; ``h`` or an implicit discretization with
    ``mode="continuous"`` raise ``ValueError``.

    With a native law and disturbance the GIL is released and the runs go in
    parallel on ``threads`` threads (all cores if ``None``; at most
    ``min(4 x cores, m)``, a larger request is capped and the result's
    ``note`` says so). With a Python
    callable law or disturbance the runs go one after the other on the
    calling thread, holding the GIL (``threads`` is then ignored), and an
    exception of the callable propagates. A native sweep goes in chunks of
    about 0.1 s of runs with a check for signals between them: Ctrl-C stops
    it with ``KeyboardInterrupt``. ``ubst``: the bound to report the
    slack against (e.g. ``Tc``).
    """
    # Every argument, in the order of the parameters (`_sweep` has no defaults).
    data = _ptc._sweep(
        controller, x0s, float(t_end), disturbance, eps, ubst, threads, rtol, atol, origin_cutoff,
        mode, h, discretization
    )
    return SweepResult(data)
