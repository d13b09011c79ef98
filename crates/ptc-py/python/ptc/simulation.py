"""Closed-loop simulation: :func:`simulate` (one run) and :func:`sweep`
(many initial states, in parallel), on the Rust simulators of ``ptc-sim``.

The plant is the chain of integrators ``x_i' = x_{i+1}``,
``x_n' = u(t, x) + delta(t)``.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Any, Literal, SupportsFloat, overload

import numpy as np
import numpy.typing as npt

from . import _ptc, plotting
from ._ptc import AutonomousController, Disturbance, Plant, PredefinedTimeController, Reference
from .plant_result import PlantSimulationResult
from .plants import PlantModel
from .references import as_reference

__all__ = ["Divergence", "Failures", "SimulationResult", "SweepResult", "Trajectory", "simulate", "sweep"]

_Array = npt.NDArray[np.float64]
_Controller = PredefinedTimeController | AutonomousController
_Dist = Disturbance | Callable[[float], SupportsFloat] | None


class Trajectory:
    """Recorded samples of a run: ``t``, ``x`` (shape ``(len(t), n)``),
    ``u`` (the control applied; the equivalent control while sliding),
    ``kappa``, ``tau`` (numpy arrays), ``phase`` (``"before"``, ``"window"``,
    ``"after"``) and ``mode`` (``"free"``, ``"sliding"``, ``"at_origin"``,
    ``"sampled"``) (lists of str).

    :attr:`delta` is the matched disturbance ``delta(t)`` at the recorded
    times (the run's disturbance is a function of ``t`` alone, so this is what
    the simulator applied there).

    The same samples shaped like python-control's ``TimeResponseData`` (and
    scipy's ``solve_ivp`` result), one row per signal, one column per sample:
    :attr:`time` (``t``), :attr:`states` (``x.T``, shape ``(n, len(t))``),
    :attr:`inputs` (``u`` over ``delta``, shape ``(2, len(t))``) and
    :attr:`outputs` (``x.T`` over ``u``, shape ``(n + 1, len(t))``). ``t``,
    ``x`` and ``u`` stay as the sample-major aliases.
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

    def __init__(
        self, data: dict[str, Any], tc: float | None = None, disturbance: _Dist = None
    ) -> None:
        self._disturbance = disturbance
        self._delta: _Array | None = None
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
    def delta(self) -> _Array:
        """``delta(t)`` at the recorded times, shape ``(len(t),)`` (zeros
        without a disturbance; computed once, on first use)."""
        if self._delta is None:
            d = self._disturbance
            if d is None:
                self._delta = np.zeros(len(self.t))
            else:
                self._delta = np.fromiter((float(d(float(t))) for t in self.t), dtype=np.float64, count=len(self.t))
            self._delta.setflags(write=False)
        return self._delta

    @property
    def inputs(self) -> _Array:
        """The closed loop's inputs, one row each: the control ``u(t)`` over
        the disturbance :attr:`delta`, shape ``(2, len(t))`` (a new array)."""
        return np.vstack((self.u, self.delta))

    @property
    def outputs(self) -> _Array:
        """The outputs of the closed loop, ``y = (x_1, ..., x_n, u)``: the
        :attr:`states` over ``u``, shape ``(n + 1, len(t))`` (a new array)."""
        return np.vstack((self.states, self.u))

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

    def plot(
        self,
        title: str | None = None,
        *,
        kind: Literal["states", "norm", "control"] = "states",
        ax: Any = None,
        eps: float = 1e-3,
        time_unit: str = "s",
    ) -> Any:
        """A matplotlib figure of the run (needs matplotlib: ``pip install
        matplotlib``, or the ``ptc[plot]`` extra).

        ``kind="states"``: one row per ``x_i(t)``, then ``u(t)`` (symlog);
        ``"norm"``: ``||x||_2`` on a log axis with the settling time at ``eps``
        marked; ``"control"``: ``u(t)``. A dashed line marks ``t0 + Tc``.
        ``ax``: the axes to draw on (one, or ``n + 1`` for ``"states"``);
        ``time_unit`` labels the time axis. Returns the figure without showing
        it (once in a notebook). See :func:`ptc.plotting.plot`.
        """
        return plotting.plot(self, kind=kind, ax=ax, title=title, eps=eps, time_unit=time_unit)

    def to_pandas(self) -> Any:
        """A pandas DataFrame with columns ``time`` (python-control's name
        for :attr:`t`), ``x1`` ... ``xn``, ``u``, ``delta``, ``kappa``, ``tau``,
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
        cols.update(u=self.u, delta=self.delta, kappa=self.kappa, tau=self.tau, phase=self.phase, mode=self.mode)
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

    def __init__(self, data: dict[str, Any], tc: float | None = None, disturbance: _Dist = None) -> None:
        super().__init__(data["steps"], tc, disturbance)
        self.settling = dict(data["settling"])
        self.max_abs_u = float(data["max_abs_u"])
        self.max_kappa = float(data["max_kappa"])
        self.x_end = data["x_end"]
        self.stats = dict(data["stats"])
        self.notes = list(data["notes"])
        self.grid = None if data["grid"] is None else Trajectory(data["grid"], tc, disturbance)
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
    plant: PlantModel | None = None,
    reference: Reference | Callable[[float], Any] | None = None,
) -> Any:
    """Simulates the closed loop from ``x0`` (shape ``(n,)``, finite) over
    ``[t_start, t_end]``.

    With ``plant`` (a :mod:`ptc.plants` model) and/or ``reference`` (a
    :mod:`ptc.references` object or a callable ``r(t) -> [r, r', ...,
    r^(n)]``), the controller drives the plant (``x0`` is then the plant's
    state, of length ``plant.state_len``) through its change of coordinates,
    tracking the reference, and the result is a
    :class:`~ptc.PlantSimulationResult` (``.x``, ``.u``, ``.v``, ``.error``;
    ``settling_time`` on the error). ``origin_cutoff`` and ``settle_eps`` do
    not apply then (``ValueError`` for a cut-off). Without them, the plant is
    the chain of integrators and the result a :class:`SimulationResult`:

    * ``mode="continuous"``: the ideal (Filippov) simulator, adaptive
      Dormand-Prince with tolerances ``rtol``/``atol``, switch times hit
      exactly, sliding handled with the equivalent control. ``method``:
      the integrator, ``"auto"`` (the default: DOP853 when
      ``rtol < 5e-9``, so at the default tolerances, else Dormand-Prince
      5(4)), ``"dopri5"``, ``"dop853"`` or ``"rodas"`` (the Rosenbrock
      method RODAS, for stiff problems with smooth solutions; it costs
      more on the paper's examples, docs/method.md section 7.9)
      (``ValueError`` otherwise).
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
    if plant is not None or reference is not None:
        return _simulate_plant(
            controller, x0, t_end, disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
            grid_dt, noise, u_sat, divergence_bound, discretization, method, plant, reference
        )
    eps = [float(settle_eps)] if isinstance(settle_eps, (int, float)) else [float(e) for e in settle_eps]
    # Every argument, in the order of the parameters (`_simulate` has no defaults).
    data = _ptc._simulate(
        controller, x0, float(t_end), disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
        grid_dt, noise, u_sat, eps, divergence_bound, discretization, method
    )
    return SimulationResult(data, _tc_of(controller), disturbance)


class Failures(Sequence[str]):
    """Every failed run of a sweep, in input order: a sequence of messages
    (``str``), with the compact rows behind it as arrays: :attr:`run_index`
    (the run's row in the result), :attr:`kind` (the reason's name, see
    :attr:`kinds`) and :attr:`t` (when it failed; NaN when the simulator
    gave no time). The first 10 messages are the simulator's own; the others
    are made on access from the rows (``"x0 = [...]: <kind> at t = ..."``),
    so that a sweep with millions of failures holds 24 bytes per failure,
    not a string. Compares equal to a list of the same messages.
    """

    #: Every reason a run can fail with, in the order of their codes.
    kinds: list[str]
    #: The failed runs' rows in the result, shape ``(n_failed,)``.
    run_index: npt.NDArray[np.int64]
    #: The failed runs' time of failure, shape ``(n_failed,)``.
    t: _Array

    def __init__(self, data: dict[str, Any]) -> None:
        self._messages = list(data["failures"])
        self.kinds = list(data["failure_kinds"])
        self.run_index = np.asarray(data["failed_index"]).astype(np.int64)
        self._codes = np.asarray(data["failed_kind"]).astype(np.int64)
        self.t = np.asarray(data["failed_t"], dtype=np.float64)
        self._x0 = data["x0"]

    @property
    def kind(self) -> list[str]:
        """Each failed run's reason, e.g. ``"too_many_steps"``,
        ``"beyond_bound"`` (a list of ``n_failed`` str)."""
        return [self.kinds[c] for c in self._codes]

    def counts(self) -> dict[str, int]:
        """How many runs failed with each reason (reasons that occurred)."""
        codes, counts = np.unique(self._codes, return_counts=True)
        return {self.kinds[int(c)]: int(k) for c, k in zip(codes, counts)}

    def __len__(self) -> int:
        return int(self.run_index.shape[0])

    def _message(self, i: int) -> str:
        if i < len(self._messages):
            return str(self._messages[i])
        x0 = [float(v) for v in self._x0[self.run_index[i]]]
        return f"x0 = {x0}: {self.kinds[self._codes[i]]} at t = {float(self.t[i]):g}"

    @overload
    def __getitem__(self, i: int) -> str: ...
    @overload
    def __getitem__(self, i: slice) -> list[str]: ...
    def __getitem__(self, i: int | slice) -> str | list[str]:
        if isinstance(i, slice):
            return [self._message(j) for j in range(*i.indices(len(self)))]
        n = len(self)
        if not -n <= i < n:
            raise IndexError(f"failure {i} out of range ({n} failures)")
        return self._message(i % n)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, (Failures, list, tuple)):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other))
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Failures({len(self)}: {self.counts()})"


def _simulate_plant(
    controller: _Controller,
    x0: npt.ArrayLike,
    t_end: float,
    disturbance: _Dist,
    mode: str,
    h: float | None,
    rtol: float,
    atol: float,
    t_start: float,
    origin_cutoff: float | None,
    grid_dt: float | None,
    noise: tuple[float, int] | None,
    u_sat: float | None,
    divergence_bound: float | None,
    discretization: str,
    method: str,
    plant: PlantModel | None,
    reference: Reference | Callable[[float], Any] | None,
) -> PlantSimulationResult:
    if plant is not None and not isinstance(plant, PlantModel):
        raise TypeError(f"argument `plant`: expected a ptc.plants model or None, got {type(plant).__name__}")
    if origin_cutoff is not None:
        raise ValueError("argument `origin_cutoff`: does not apply to a run with a plant or a reference")
    native = Plant.chain() if plant is None else plant._native
    x = np.asarray(x0, dtype=np.float64)
    want = controller.n if plant is None else plant.state_len
    if x.shape != (want,):
        raise ValueError(f"argument `x0`: expected the plant's state of shape ({want},), got {x.shape}")
    data = _ptc._simulate_plant(
        controller, native, as_reference(reference), x.tolist(), float(t_end), disturbance, mode, h,
        rtol, atol, t_start, grid_dt, noise, u_sat, divergence_bound, discretization, method
    )
    return PlantSimulationResult(data, _tc_of(controller))


class SweepResult:
    """The result of :func:`sweep`, one entry per run in input order (a
    sweep over several scenarios runs every initial state under each:
    scenario ``s``, state ``i`` is run ``s * m + i``).

    * ``x0``: the initial states, shape ``(runs, n)``;
    * ``settle``: their settling times for ``eps`` (NaN: not settled within
      the run, or the run failed), shape ``(runs,)``;
    * ``settle_at``: ``{threshold: settling times}`` for ``eps`` and every
      ``settle_eps`` (arrays as ``settle``);
    * ``max_abs_u``, ``max_kappa``: each run's ``max |u|`` and largest gain
      ``kappa``; ``final_norm``: its ``||x(t_end)||_2`` (scaled, no overflow)
      (NaN for a run that failed; a diverged sampled run's are up to the
      divergence);
    * ``max_settle``: the empirical least UBST (the largest settling time),
      ``argmax``: the state attaining it, ``slack``: ``ubst - max_settle``;
    * ``unsettled``: runs that did not settle; ``n_failed``: how many runs
      failed (every one), ``failures``: every failed run's reason
      (:class:`Failures`: messages, with ``.run_index``, ``.kind``, ``.t`` and
      ``.counts()``); ``rhs_evals``: total work;
    * ``scenario``: each run's scenario index, shape ``(runs,)``, and
      ``scenarios``: what each scenario was (``disturbance``, ``h``,
      ``noise``, ``u_sat``);
    * ``note``: why fewer threads than requested ran (at most
      ``min(4 x cores, states)``), or ``None``.

    :meth:`to_pandas` gives one row per run.
    """

    x0: _Array
    settle: _Array
    max_settle: float | None
    argmax: _Array | None
    slack: float | None
    unsettled: int
    failures: Failures
    n_failed: int
    note: str | None
    rhs_evals: int
    eps: float
    ubst: float | None
    settle_at: dict[float, _Array]
    max_abs_u: _Array
    max_kappa: _Array
    final_norm: _Array
    scenario: npt.NDArray[np.int64]
    scenarios: list[dict[str, Any]]

    def __init__(self, data: dict[str, Any]) -> None:
        self.x0 = data["x0"]
        self.settle = data["settle"]
        self.max_settle = data["max_settle"]
        self.argmax = data["argmax"]
        self.slack = data["slack"]
        self.unsettled = int(data["unsettled"])
        self.failures = Failures(data)
        self.n_failed = int(data["n_failed"])
        self.note = data["note"]
        self.rhs_evals = int(data["rhs_evals"])
        self.eps = float(data["eps"])
        self.ubst = data["ubst"]
        self.settle_at = {float(e): data["settle_at"][k] for k, e in enumerate(data["settle_eps"])}
        self.max_abs_u = data["max_abs_u"]
        self.max_kappa = data["max_kappa"]
        self.final_norm = data["final_norm"]
        runs = len(self.settle)
        self.scenario = np.asarray(data.get("scenario", np.zeros(runs, dtype=np.int64)), dtype=np.int64)
        self.scenarios = list(data.get("scenarios", [{}]))

    def to_pandas(self) -> Any:
        """A pandas DataFrame, one row per run: ``x1`` ... ``xn``, ``settle``,
        ``settle@<eps>`` for each threshold, ``max_abs_u``, ``max_kappa``,
        ``final_norm``, ``failure`` (the reason, or ``None``), ``scenario``
        and, for a sweep over several scenarios, the scenario's
        ``disturbance`` (repr), ``h``, ``noise`` and ``u_sat``. Needs pandas."""
        try:
            import pandas as pd  # type: ignore[import-untyped,unused-ignore]
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "to_pandas() needs pandas, which is not installed: "
                "pip install pandas (or the ptc[pandas] extra)"
            ) from e
        cols: dict[str, Any] = {}
        for i in range(self.x0.shape[1]):
            cols[f"x{i + 1}"] = self.x0[:, i]
        cols["settle"] = self.settle
        for threshold, v in self.settle_at.items():
            cols[f"settle@{threshold:g}"] = v
        cols.update(max_abs_u=self.max_abs_u, max_kappa=self.max_kappa, final_norm=self.final_norm)
        failure: list[str | None] = [None] * len(self.settle)
        for i, k in zip(self.failures.run_index, self.failures.kind):
            failure[int(i)] = k
        cols["failure"] = failure
        cols["scenario"] = self.scenario
        if len(self.scenarios) > 1:
            for key in ("disturbance", "h", "noise", "u_sat"):
                vals = [self.scenarios[int(s)].get(key) for s in self.scenario]
                cols[key] = [repr(v) if key == "disturbance" else v for v in vals]
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return (
            f"SweepResult(runs={len(self.settle)}, eps={self.eps:g}, max_settle={self.max_settle}, "
            f"slack={self.slack}, unsettled={self.unsettled}, failures={self.n_failed})"
        )


def _grid(value: Any) -> list[Any]:
    """A sweep dimension: a list gives its values, anything else is one."""
    return list(value) if isinstance(value, list) else [value]


def _progress_of(progress: bool | Callable[[int, int], object] | None, total: int) -> tuple[Any, Any]:
    """The callback ``f(done, total)`` for ``progress`` and what closes it:
    ``True`` draws a tqdm bar (if tqdm is installed; otherwise a line on
    stderr at the end), a callable is called as it is."""
    if progress is None or progress is False:
        return None, None
    if callable(progress):
        return progress, None
    try:
        from tqdm import tqdm  # type: ignore[import-untyped,unused-ignore]
    except ImportError:
        import sys

        def line(done: int, tot: int) -> None:
            if done == tot:
                print(f"ptc.sweep: {done}/{tot} runs", file=sys.stderr)

        return line, None
    bar = tqdm(total=total, unit="run")

    def update(done: int, tot: int) -> None:
        bar.update(done - bar.n)

    return update, bar.close


def sweep(
    controller: _Controller,
    x0s: npt.ArrayLike,
    t_end: float,
    disturbance: _Dist | list[Disturbance] = None,
    eps: float = 1e-6,
    ubst: float | None = None,
    threads: int | None = None,
    rtol: float = 1e-8,
    atol: float = 1e-10,
    origin_cutoff: float | None = None,
    mode: str = "continuous",
    h: float | list[float] | None = None,
    discretization: str = "explicit",
    *,
    settle_eps: Sequence[float] = (),
    noise: tuple[float, int] | list[tuple[float, int] | None] | None = None,
    u_sat: float | list[float | None] | None = None,
    divergence_bound: float | None = None,
    progress: bool | Callable[[int, int], object] | None = None,
    client: Any = None,
    processes: int | None = None,
    chunk_size: int | None = None,
    plant: PlantModel | None = None,
    reference: Reference | None = None,
) -> SweepResult:
    """Simulates (over ``[0, t_end]``) from every row of ``x0s`` (shape
    ``(m, n)``) and reports the settling times for ``eps`` (and for each of
    ``settle_eps``), each run's ``max |u|``, ``max kappa`` and final norm,
    and every failure with its reason.

    ``plant`` (a native :mod:`ptc.plants` model with one chain: linear,
    ``dc_motor``, ``pendulum``) and ``reference`` (a native
    :mod:`ptc.references` object) run every row as the plant's state
    tracking the reference, as :func:`simulate` does, and settle on the
    error in the chain's coordinates; they run locally (``client`` raises
    ``ValueError``) and with native laws and disturbances only.

    ``mode``, ``h`` and ``discretization`` choose the simulator as in
    :func:`simulate`: ``"continuous"`` (the default) or ``"sampled"`` with
    the period ``h`` (required) and ``discretization`` ``"explicit"`` (the
    default) or ``"implicit"``; ``noise=(amplitude, seed)``, ``u_sat`` and
    ``divergence_bound`` as there. A sampled run that diverged counts as
    failed (in ``n_failed``, its reason in ``failures``) and has no settling
    time; the sampling options with ``mode="continuous"`` raise
    ``ValueError``.

    **Scenarios.** A *list* as ``disturbance`` (e.g.
    ``ptc.disturbance.sine_family(1.0).members(16, seed=0)``), ``h``,
    ``noise`` or ``u_sat`` is a sweep dimension: every initial state runs
    under every combination (disturbance outermost, then ``h``, ``noise``,
    ``u_sat``), scenario by scenario; ``result.scenario`` and
    ``result.scenarios`` say which run had which.

    **Where the runs go.** With a native law and disturbance the GIL is
    released and the runs go in parallel on ``threads`` threads (all cores
    if ``None``; at most ``min(4 x cores, m)``, a larger request is capped
    and the result's ``note`` says so), in chunks of about 0.1 s with a
    check for signals between them (Ctrl-C stops the sweep with
    ``KeyboardInterrupt``). A Python-written law (or a Python callable
    disturbance) holds the GIL, so its runs are spread over ``processes``
    worker processes (all cores if ``None``; ``1``: one after the other in
    this process, where an exception of the callable propagates as itself);
    the law and disturbance must then pickle (a lambda does not: such a
    sweep runs in this process). With a ``dask.distributed.Client`` as
    ``client``, the states go in chunks of ``chunk_size`` (default
    :func:`ptc.parallel.default_chunk_size`) to the cluster's workers, each
    chunk on ``threads`` threads (default 1); the results come back in
    order, bit for bit the local sweep's, and a chunk whose worker died is
    rerun elsewhere. ``progress``: ``True`` for a tqdm bar (if tqdm is
    installed), or a callable ``progress(done, total)`` called as chunks
    finish. ``ubst``: the bound to report the slack against (e.g. ``Tc``).
    """
    from . import parallel

    if plant is not None and not isinstance(plant, PlantModel):
        raise TypeError(f"argument `plant`: expected a ptc.plants model or None, got {type(plant).__name__}")
    if reference is not None and not isinstance(reference, Reference):
        raise TypeError(f"argument `reference`: expected a ptc.references object or None, got {type(reference).__name__}")
    with_plant = plant is not None or reference is not None
    if with_plant and client is not None:
        raise ValueError("argument `client`: a sweep with a plant or a reference runs locally only")
    native_plant = None if plant is None else plant._native
    scenarios = [
        {"disturbance": d, "h": hv, "noise": nv, "u_sat": uv}
        for d in _grid(disturbance)
        for hv in _grid(h)
        for nv in _grid(noise)
        for uv in _grid(u_sat)
    ]
    python_law = _ptc._has_python_law(controller)
    python_dist = any(
        sc["disturbance"] is not None and not isinstance(sc["disturbance"], Disturbance) for sc in scenarios
    )
    elsewhere = not with_plant and (client is not None or ((python_law or python_dist) and processes != 1))
    if elsewhere and not parallel.picklable(controller, [sc["disturbance"] for sc in scenarios]):
        if client is not None:
            raise ValueError("client: the controller and disturbance must pickle to run on a cluster")
        elsewhere = False
    states = np.asarray(x0s, dtype=np.float64) if elsewhere or len(scenarios) > 1 else x0s
    m = int(np.shape(states)[0]) if np.ndim(states) == 2 else 1
    total = m * len(scenarios)
    report, close = _progress_of(progress, total)

    def args(sc: dict[str, Any], rows: Any, part_threads: int | None, cb: Any) -> dict[str, Any]:
        # Every argument of `_sweep` (it has no defaults).
        return dict(
            controller=controller, x0s=rows, t_end=float(t_end), disturbance=sc["disturbance"], eps=eps,
            ubst=ubst, threads=part_threads, rtol=rtol, atol=atol, origin_cutoff=origin_cutoff, mode=mode,
            h=sc["h"], discretization=discretization, settle_eps=[float(e) for e in settle_eps],
            noise=sc["noise"], u_sat=sc["u_sat"], divergence_bound=divergence_bound, progress=cb,
            **({"plant": native_plant, "reference": reference} if with_plant else {}),
        )

    try:
        parts: list[dict[str, Any]] = []
        if elsewhere:
            if client is not None:
                workers = max(1, len(client.scheduler_info().get("workers", {})))
            else:
                workers = processes or os.cpu_count() or 1
            chunk = chunk_size or parallel.default_chunk_size(m, workers)
            if client is None:
                chunk = chunk_size or max(1, math.ceil(m / (4 * workers)))
            payloads = [
                args(sc, rows, threads if threads is not None else 1, None)
                for sc in scenarios
                for rows in parallel.split(np.asarray(states, dtype=np.float64), chunk)
            ]
            if client is not None:
                parts = parallel.run_on_client(client, payloads, report, total)
            else:
                parts = parallel.run_on_pool(payloads, processes, report, total)
        else:
            for s, sc in enumerate(scenarios):
                offset = s * m
                cb = None if report is None else (lambda done, tot, o=offset: report(o + done, total))
                parts.append(_ptc._sweep(**args(sc, states, threads, cb)))
    finally:
        if close is not None:
            close()
    data = parallel.merge(parts, ubst)
    data["scenario"] = np.repeat(np.arange(len(scenarios), dtype=np.int64), m)
    data["scenarios"] = scenarios
    return SweepResult(data)
