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
from ._args import array, integer
from ._ptc import AutonomousController, Disturbance, Plant, PredefinedTimeController, Reference
from .plant_result import PlantSimulationResult
from .plants import PlantModel
from .references import as_reference

__all__ = ["Divergence", "Failures", "SimulationResult", "SweepResult", "Trajectory", "simulate", "sweep"]

_Array = npt.NDArray[np.float64]
_Controller = PredefinedTimeController | AutonomousController
_Dist = Disturbance | Callable[[float], SupportsFloat] | None


class Trajectory:
    """Recorded samples of a run.

    ``t``, ``x`` (shape ``(len(t), n)``), ``u`` (the control applied; the
    equivalent control while sliding), ``kappa``, ``tau`` (numpy arrays),
    ``phase`` (``"before"``, ``"window"``, ``"after"``) and ``mode``
    (``"free"``, ``"sliding"``, ``"at_origin"``, ``"sampled"``) (lists of str).

    :attr:`delta` is the matched disturbance ``delta(t)`` at the recorded
    times (the run's disturbance is a function of ``t`` alone, so this is what
    the simulator applied there).

    The same samples shaped like python-control's ``TimeResponseData`` (and
    scipy's ``solve_ivp`` result), one row per signal, one column per sample:
    :attr:`time` (``t``), :attr:`states` (``x.T``, shape ``(n, len(t))``),
    :attr:`inputs` (``u`` over ``delta``, shape ``(2, len(t))``) and
    :attr:`outputs` (``x.T`` over ``u``, shape ``(n + 1, len(t))``). ``t``,
    ``x`` and ``u`` stay as the sample-major aliases.

    Parameters
    ----------
    data : dict
        The simulator's samples (built by :func:`simulate`, not by hand).
    tc : float, optional
        ``t0 + Tc`` of a predefined-time controller.
    disturbance : Disturbance or callable, optional
        The run's disturbance, evaluated for :attr:`delta`.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, grid_dt=1.0)
    >>> g = r.grid
    >>> g.states.shape == (3, len(g.time)), g.inputs.shape[0], g.outputs.shape[0]
    (True, 2, 4)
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
        """The states, one row per ``x_i``: ``x.T``, shape ``(n, len(t))``.

        python-control's and scipy's layout; a view of :attr:`x`.
        """
        return self.x.T

    @property
    def delta(self) -> _Array:
        """The disturbance ``delta(t)`` at the recorded times, shape ``(len(t),)``.

        Zeros without a disturbance; computed once, on first use.
        """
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
        """The closed loop's inputs, one row each: ``u(t)`` over :attr:`delta`.

        Shape ``(2, len(t))`` (a new array).
        """
        return np.vstack((self.u, self.delta))

    @property
    def outputs(self) -> _Array:
        """The closed loop's outputs ``y = (x_1, ..., x_n, u)``: :attr:`states` over ``u``.

        Shape ``(n + 1, len(t))`` (a new array).
        """
        return np.vstack((self.states, self.u))

    def settling_time(self, eps: float) -> float | None:
        """Return the first recorded time with ``||x(t)||_2 <= eps``.

        Resolution: the recorded samples. The true first crossing lies in
        ``(t[k-1], t[k]]``, so the value is an upper bound within one recorded
        step (or grid spacing). :meth:`SimulationResult.settling_time` returns
        the simulator's event-located time instead for the ``settle_eps`` the
        run was asked for.

        Parameters
        ----------
        eps : float
            The threshold on ``||x||_2``.

        Returns
        -------
        float or None
            The time, or ``None`` if no sample is within ``eps``.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, grid_dt=0.5)
        >>> r.grid.settling_time(1e-3) <= 10.0
        True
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
        """Draw the run as a matplotlib figure.

        Needs matplotlib (``pip install matplotlib``, or the ``ptc[plot]``
        extra). A dashed line marks ``t0 + Tc``. The figure is returned without
        being shown (once in a notebook). See :func:`ptc.plotting.plot`.

        Parameters
        ----------
        title : str, optional
            The figure's title.
        kind : {"states", "norm", "control"}, default "states"
            ``"states"``: one row per ``x_i(t)``, then ``u(t)`` (symlog);
            ``"norm"``: ``||x||_2`` on a log axis with the settling time at
            ``eps`` marked; ``"control"``: ``u(t)``.
        ax : matplotlib.axes.Axes or sequence of Axes, optional
            The axes to draw on (one, or ``n + 1`` for ``"states"``); a new figure
            when ``None``.
        eps : float, default 1e-3
            The threshold of the settling time marked by ``kind="norm"``.
        time_unit : str, default "s"
            The unit on the time axis.

        Returns
        -------
        matplotlib.figure.Figure
            The figure drawn on.

        Raises
        ------
        ValueError
            For an unknown ``kind`` or the wrong number of axes, naming it.
        ImportError
            Without matplotlib.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
        >>> fig = r.plot(kind="norm", title="Ex:Linear")
        >>> len(fig.axes)
        1
        """
        return plotting.plot(self, kind=kind, ax=ax, title=title, eps=eps, time_unit=time_unit)

    def to_pandas(self) -> Any:
        """Return the samples as a pandas DataFrame, one row per sample.

        Needs pandas (``pip install pandas``, or the ``ptc[pandas]`` extra).

        Returns
        -------
        pandas.DataFrame
            Columns ``time`` (python-control's name for :attr:`t`), ``x1`` ...
            ``xn``, ``u``, ``delta``, ``kappa``, ``tau``, ``phase``, ``mode``.

        Raises
        ------
        ImportError
            Without pandas.

        Examples
        --------
        >>> import ptc
        >>> df = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0).to_pandas()
        >>> list(df.columns[:5])
        ['time', 'x1', 'x2', 'x3', 'u']
        """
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
    """Where, when and why a sampled-data run was stopped as diverged (:attr:`SimulationResult.divergence`).

    A sampled loop diverges when it is sampled too slowly: a predefined-time
    law near ``Tc``, where ``kappa`` grows without bound at a fixed ``h``, or
    a law whose gain grows with ``|x|`` sampled at a large state. The
    simulator stops at the first sample where a state component is not finite
    or exceeds ``bound``, or where the law's value overflowed, or where a
    state near the float limit made the next period's integration overflow;
    the result keeps the samples up to the last one within the bound.
    ``str()`` is :attr:`message`. Equal when every field is (``x``
    elementwise, NaN equal to NaN); picklable; not hashable.

    Parameters
    ----------
    t : float
        The sample time at which the criterion held.
    reason : {"beyond_bound", "non_finite_state", "control_overflow", "state_overflow"}
        Which criterion: ``|x[component]| > bound``, ``x[component]`` inf or
        NaN, the law's value at the float limit, or ``x[component]`` near the
        float limit with the next period's integration overflowed.
    component : int or None
        The offending state component, 0-based (``x[component]`` is the
        paper's ``x_(component+1)``; the ``ptc`` command's JSON counts from 1);
        ``None`` for ``"control_overflow"``.
    x : numpy.ndarray
        The state at ``t`` (for ``"control_overflow"``, the last recorded
        state), shape ``(n,)``, read-only.
    u : float
        The control held over the last period (for ``"control_overflow"``,
        the overflowed value at ``t``).
    bound : float
        The bound ``|x_i|`` was checked against (``divergence_bound``, or the
        default ``1e12 * max(1, max_i |x0_i|)``).
    kappa : float
        The gain ``kappa`` at the last recorded sample.
    max_kappa : float
        The largest ``kappa`` over the recorded samples (``max_kappa * h``:
        the largest gain-per-sample the loop ran at).
    h : float
        The sampling period ``h``.
    min_norm : float
        The smallest ``||x||_2`` over the recorded samples: where the state
        stopped converging and began to grow.
    t_min : float
        The time of ``min_norm``.
    message : str
        The simulator's one-line account (also in :attr:`SimulationResult.notes`).

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.basin(), [1.0, 5.0, 0.0], 70.0, mode="sampled", h=0.1)
    >>> r.diverged, r.divergence.reason
    (True, 'beyond_bound')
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
    """The result of :func:`simulate`: the recorded steps (the :class:`Trajectory` attributes) and the run's summary.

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

    Parameters
    ----------
    data : dict
        The simulator's result (built by :func:`simulate`, not by hand).
    tc : float, optional
        ``t0 + Tc`` of a predefined-time controller.
    disturbance : Disturbance or callable, optional
        The run's disturbance, evaluated for :attr:`delta`.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
    >>> r.settling_time(1e-6) < 10.0, r.sim_mode, r.diverged
    (True, 'continuous', False)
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
        """Return the first time with ``||x(t)||_2 <= eps``.

        For an ``eps`` in the run's ``settle_eps``, the simulator's value
        (located on the dense output, continuous mode; the first sample, sampled
        mode); otherwise from the recorded samples (and the grid, if any), an
        upper bound within one recorded step: see :meth:`Trajectory.settling_time`.

        Parameters
        ----------
        eps : float
            The threshold on ``||x||_2``.

        Returns
        -------
        float or None
            The time, or ``None`` if the run did not settle to ``eps``.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, settle_eps=1e-6)
        >>> r.settling_time(1e-6) == r.settling[1e-6]
        True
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
    max_memory: int | str | None = None,
) -> Any:
    """Simulate the closed loop from ``x0`` over ``[t_start, t_end]``.

    Without ``plant`` and ``reference`` the plant is the chain of integrators
    ``x_i' = x_{i+1}``, ``x_n' = u(t, x) + delta(t)`` and the result a
    :class:`SimulationResult`. With ``plant`` (a :mod:`ptc.plants` model)
    and/or ``reference`` (a :mod:`ptc.references` object or a callable
    ``r(t) -> [r, r', ..., r^(n)]``), the controller drives the plant (``x0``
    is then the plant's state, of length ``plant.state_len``) through its
    change of coordinates, tracking the reference, and the result is a
    :class:`~ptc.PlantSimulationResult` (``.x``, ``.u``, ``.v``, ``.error``;
    ``settling_time`` on the error); ``origin_cutoff`` and ``settle_eps`` do
    not apply then.

    ``mode="continuous"`` is the ideal (Filippov) simulator: adaptive
    Runge-Kutta, switch times hit exactly, sliding handled with the
    equivalent control. ``mode="sampled"`` is what firmware does: the control
    is evaluated every ``h`` and held. A loop sampled too slowly diverges (a
    predefined-time law near ``Tc``, where ``kappa`` grows at a fixed ``h``;
    a law whose gain grows with ``|x|``, at a large state): the run then stops
    at the first sample where a state component is not finite or has
    ``|x_i| > divergence_bound``, or where the law's value overflowed, and
    returns normally, with the samples up to the last one within the bound,
    ``result.divergence`` (a :class:`Divergence`: when, which component, why)
    set and its message in ``result.notes``.

    A run with a Python callable disturbance holds the GIL (an exception
    raised by it, ``KeyboardInterrupt`` included, propagates as itself);
    otherwise the run releases the GIL and Ctrl-C stops it with
    ``KeyboardInterrupt`` within about 0.05 s (the run takes the GIL back
    briefly to check for signals, at most every 0.05 s).

    Parameters
    ----------
    controller : PredefinedTimeController or AutonomousController
        The controller.
    x0 : array_like
        The initial state, shape ``(n,)``, finite.
    t_end : float
        The end of the run.
    disturbance : Disturbance or callable, optional
        ``None`` (zero), a :mod:`ptc.disturbance` built-in, or a Python
        callable ``f(t) -> float`` (slower).
    mode : {"continuous", "sampled"}, default "continuous"
        The simulator.
    h : float, optional
        The control period; required by (and only for) ``mode="sampled"``.
    rtol, atol : float, default 1e-10, 1e-12
        The integration tolerances.
    t_start : float, default 0.0
        The start of the run.
    origin_cutoff : float, optional
        Once ``||x||_2 <= origin_cutoff`` (and the law can hold the origin)
        the state is set to 0 and held there.
    grid_dt : float, optional
        Also record on a uniform grid of this spacing (``result.grid``).
    noise : tuple of (float, int), optional
        ``(amplitude, seed)``: uniform measurement noise (sampled mode only).
    u_sat : float, optional
        The actuator's saturation (sampled mode only).
    settle_eps : float or sequence of float, default (1e-3, 1e-6)
        The thresholds of the settling times the simulator locates.
    divergence_bound : float, optional
        Sampled mode only: the divergence threshold on ``|x_i|``, ``> 0``
        (``None``: ``1e12 * max(1, max_i |x0_i|)``, far above any transient of
        a converging loop; ``math.inf`` keeps only the non-finite state and
        control overflow checks).
    discretization : {"explicit", "implicit"}, default "explicit"
        Sampled mode: ``"explicit"`` holds the law's value at the sample (the
        paper's law); ``"implicit"`` holds the control that solves
        ``u = C(t_k + theta h, Phi x_k + Gamma u)``, which converges where the
        explicit loop diverges near ``Tc`` (docs/sampled.md).
    method : {"auto", "dopri5", "dop853", "rodas"}, default "auto"
        The integrator of the continuous simulator (``"auto"``: DOP853 when
        ``rtol < 5e-9``, so at the default tolerances, else Dormand-Prince
        5(4); ``"rodas"``: the Rosenbrock method RODAS, for stiff problems
        with smooth solutions, which costs more on the paper's examples,
        docs/method.md section 7.9).
    plant : ptc.plants.PlantModel, optional
        The plant to drive (default: the chain of integrators).
    reference : Reference or callable, optional
        What the plant's output tracks (default: the origin).

    max_memory : int or str, optional
        The memory the run may need for its results, in bytes or a size such
        as ``"4GiB"`` (``None``: 2 GiB). It is estimated before the run from
        the grid points, the samples (sampled mode) and the recorded steps (at
        most 5e6); a run above it raises ``ValueError`` naming the parameter
        to change, instead of allocating until the process is killed (it does
        not apply with ``plant`` or ``reference``).

    Returns
    -------
    SimulationResult or PlantSimulationResult
        The run: a :class:`PlantSimulationResult` with ``plant`` or
        ``reference``, else a :class:`SimulationResult`.

    Raises
    ------
    ValueError
        For a bad ``x0`` (shape, NaN or inf, naming ``x0``), an invalid option
        (the simulator's message, naming it, e.g. ``divergence_bound``), a
        sampled-mode option (``h``, ``noise``, ``u_sat``,
        ``divergence_bound``, an implicit ``discretization``) given with
        ``mode="continuous"``, ``origin_cutoff`` with a plant or reference, or
        a run whose results need more than ``max_memory``.
    TypeError
        If ``plant`` is not a :mod:`ptc.plants` model, naming ``plant``.
    RuntimeError
        When the integration fails (a diverged sampled run is a result, not
        an error).

    Examples
    --------
    >>> import numpy as np, ptc
    >>> r = ptc.simulate(ptc.examples.basin(), np.array([np.pi / 2, 5.0, 0.0]), 70.0,
    ...                  origin_cutoff=1e-12)
    >>> r.settling_time(1e-6) < 65.0
    True
    >>> s = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, mode="sampled", h=1e-3)
    >>> s.sim_mode, s.diverged
    ('sampled', False)
    """
    if plant is not None or reference is not None:
        return _simulate_plant(
            controller, x0, t_end, disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
            grid_dt, noise, u_sat, divergence_bound, discretization, method, plant, reference
        )
    eps = [settle_eps] if isinstance(settle_eps, (int, float)) else settle_eps
    # Every argument, in the order of the parameters (`_simulate` has no defaults).
    data = _ptc._simulate(
        controller, x0, t_end, disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
        grid_dt, noise, u_sat, eps, divergence_bound, discretization, method, max_memory
    )
    return SimulationResult(data, _tc_of(controller), disturbance)


class Failures(Sequence[str]):
    """Every failed run of a sweep, in input order: a sequence of messages (``str``).

    The compact rows behind it are arrays: :attr:`run_index` (the run's row
    in the result), :attr:`kind` (the reason's name, see :attr:`kinds`) and
    :attr:`t` (when it failed; NaN when the simulator gave no time). The first
    10 messages are the simulator's own; the others are made on access from
    the rows (``"x0 = [...]: <kind> at t = ..."``), so that a sweep with
    millions of failures holds 24 bytes per failure, not a string. Compares
    equal to a list of the same messages.

    Parameters
    ----------
    data : dict
        The sweep's columns (built by :func:`sweep`, not by hand).

    Examples
    --------
    >>> import ptc
    >>> s = ptc.sweep(ptc.examples.linear(), [[1.0, 0.0, 0.0], [1e300, 0.0, 0.0]], 12.0)
    >>> len(s.failures), s.failures == list(s.failures)
    (1, True)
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
        """Each failed run's reason, e.g. ``"too_many_steps"`` (a list of ``n_failed`` str)."""
        return [self.kinds[c] for c in self._codes]

    def counts(self) -> dict[str, int]:
        """Count the failed runs by reason.

        Returns
        -------
        dict of str to int
            How many runs failed with each reason that occurred.

        Examples
        --------
        >>> import ptc
        >>> s = ptc.sweep(ptc.examples.linear(), [[1.0, 0.0, 0.0]], 12.0)
        >>> s.failures.counts()
        {}
        """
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
    x = array("x0", x0)
    want = controller.n if plant is None else plant.state_len
    if x.shape != (want,):
        raise ValueError(f"argument `x0`: expected the plant's state of shape ({want},), got {x.shape}")
    data = _ptc._simulate_plant(
        controller, native, as_reference(reference, 1 if plant is None else plant.chains), x.tolist(), t_end, disturbance, mode, h,
        rtol, atol, t_start, grid_dt, noise, u_sat, divergence_bound, discretization, method
    )
    return PlantSimulationResult(data, _tc_of(controller))


class SweepResult:
    """The result of :func:`sweep`, one entry per run in input order.

    A sweep over several scenarios runs every initial state under each:
    scenario ``s``, state ``i`` is run ``s * m + i``.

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

    Parameters
    ----------
    data : dict
        The sweep's columns (built by :func:`sweep`, not by hand).

    Examples
    --------
    >>> import ptc
    >>> s = ptc.sweep(ptc.examples.linear(), ptc.examples.LINEAR_X0, 12.0, ubst=10.0)
    >>> s.settle.shape, s.n_failed, s.slack > 0
    ((3,), 0, True)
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
        """Return the sweep as a pandas DataFrame, one row per run.

        Needs pandas (``pip install pandas``, or the ``ptc[pandas]`` extra).

        Returns
        -------
        pandas.DataFrame
            Columns ``x1`` ... ``xn``, ``settle``, ``settle@<eps>`` for each
            threshold, ``max_abs_u``, ``max_kappa``, ``final_norm``, ``failure``
            (the reason, or ``None``), ``scenario`` and, for a sweep over several
            scenarios, the scenario's ``disturbance`` (repr), ``h``, ``noise`` and
            ``u_sat``.

        Raises
        ------
        ImportError
            Without pandas.

        Examples
        --------
        >>> import ptc
        >>> df = ptc.sweep(ptc.examples.linear(), ptc.examples.LINEAR_X0, 12.0).to_pandas()
        >>> len(df), list(df.columns[:4])
        (3, ['x1', 'x2', 'x3', 'settle'])
        """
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
    max_memory: int | str | None = None,
) -> SweepResult:
    """Simulate from every row of ``x0s`` and report the settling times.

    Each run goes over ``[0, t_end]``; the result has the settling times for
    ``eps`` (and for each of ``settle_eps``), each run's ``max |u|``,
    ``max kappa`` and final norm, and every failure with its reason. A sampled
    run that diverged counts as failed (in ``n_failed``, its reason in
    ``failures``) and has no settling time.

    **Scenarios.** A *list* as ``disturbance`` (e.g.
    ``ptc.disturbance.sine_family(1.0).members(16, seed=0)``), ``h``,
    ``noise`` or ``u_sat`` is a sweep dimension: every initial state runs
    under every combination (disturbance outermost, then ``h``, ``noise``,
    ``u_sat``), scenario by scenario; ``result.scenario`` and
    ``result.scenarios`` say which run had which.

    **Where the runs go.** With a native law and disturbance the GIL is
    released and the runs go in parallel on ``threads`` threads, in chunks of
    about 0.1 s with a check for signals between them (Ctrl-C stops the sweep
    with ``KeyboardInterrupt``). A Python-written law (or a Python callable
    disturbance) holds the GIL, so its runs are spread over ``processes``
    worker processes; the law and disturbance must then pickle (a lambda does
    not: such a sweep runs in this process). With a Dask ``client`` the
    states go in chunks of ``chunk_size`` to the cluster's workers, each chunk
    on ``threads`` threads (default 1; ``0``: all the worker's cores); the results come back in order, bit
    for bit the local sweep's, and a chunk whose worker died is rerun
    elsewhere.

    Parameters
    ----------
    controller : PredefinedTimeController or AutonomousController
        The controller.
    x0s : array_like
        The initial states, shape ``(m, n)``.
    t_end : float
        The end of each run.
    disturbance : Disturbance, callable or list of Disturbance, optional
        As in :func:`simulate`; a list is a sweep dimension.
    eps : float, default 1e-6
        The threshold of ``settle``.
    ubst : float, optional
        The bound to report the slack against (e.g. ``Tc``).
    threads : int, optional
        Threads for native runs (all cores if ``None`` or ``0``; at most
        ``min(4 x cores, m)``, a larger request is capped and the result's
        ``note`` says so).
    rtol, atol : float, default 1e-8, 1e-10
        The integration tolerances.
    origin_cutoff : float, optional
        As in :func:`simulate`.
    mode : {"continuous", "sampled"}, default "continuous"
        The simulator, as in :func:`simulate`.
    h : float or list of float, optional
        The control period of ``mode="sampled"``; a list is a sweep dimension.
    discretization : {"explicit", "implicit"}, default "explicit"
        As in :func:`simulate`.
    settle_eps : sequence of float, default ()
        More settling thresholds (``settle_at``).
    noise : tuple of (float, int) or list of them, optional
        ``(amplitude, seed)`` measurement noise (sampled mode); a list is a
        sweep dimension.
    u_sat : float or list of float, optional
        The actuator's saturation (sampled mode); a list is a sweep dimension.
    divergence_bound : float, optional
        As in :func:`simulate`.
    progress : bool or callable, optional
        ``True`` for a tqdm bar (if tqdm is installed), or a callable
        ``progress(done, total)`` called as chunks finish.
    client : dask.distributed.Client, optional
        Run the chunks on this Dask cluster (docs/cluster.md).
    processes : int, optional
        Worker processes for a Python-written law (all cores if ``None``;
        ``1``: one after the other in this process, where an exception of the
        callable propagates as itself).
    chunk_size : int, optional
        States per cluster task (default :func:`ptc.parallel.default_chunk_size`).
    plant : ptc.plants.PlantModel, optional
        A native model (linear, ``dc_motor``, ``pendulum``, ``two_link_arm``;
        rows of length ``plant.state_len``): every row is the plant's state,
        settling on the tracking error in the chain's coordinates (with
        several chains, on ``max_j ||e_j||_2``); local runs with native laws
        and disturbances only.
    reference : Reference, optional
        A native :mod:`ptc.references` object to track.
    max_memory : int or str, optional
        The memory the sweep's results may need, in bytes or a size such as
        ``"4GiB"`` (``None``: 2 GiB; about ``2 (16 n + 8 k + 40)`` bytes a run
        for ``k`` thresholds); above it ``ValueError`` names it before any run
        starts.

    Returns
    -------
    SweepResult
        One entry per run, in input order.

    Raises
    ------
    ValueError
        For invalid states or options (naming them), a sampled-mode option
        with ``mode="continuous"``, a ``client`` with a plant or reference, or
        a ``client`` with a controller or disturbance that does not pickle,
        or results that need more than ``max_memory``.
    TypeError
        If ``plant`` or ``reference`` is of the wrong type, naming it.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> x0s = np.random.default_rng(0).uniform(-10, 10, (16, 3))
    >>> s = ptc.sweep(ptc.examples.basin(), x0s, 70.0, ubst=65.0, origin_cutoff=1e-12)
    >>> s.n_failed, s.max_settle < 65.0
    (0, True)
    """
    from . import parallel

    processes = None if processes is None else integer("processes", processes, 1)
    chunk_size = None if chunk_size is None else integer("chunk_size", chunk_size, 1)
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
    n_cols = int(np.shape(states)[1]) if np.ndim(states) == 2 else int(np.size(states))
    _ptc._check_sweep_memory(n_cols, total, len(settle_eps) + 1, max_memory)
    report, close = _progress_of(progress, total)

    def args(sc: dict[str, Any], rows: Any, part_threads: int | None, cb: Any) -> dict[str, Any]:
        # Every argument of `_sweep` (it has no defaults).
        return dict(
            controller=controller, x0s=rows, t_end=t_end, disturbance=sc["disturbance"], eps=eps,
            ubst=ubst, threads=part_threads, rtol=rtol, atol=atol, origin_cutoff=origin_cutoff, mode=mode,
            h=sc["h"], discretization=discretization, settle_eps=settle_eps,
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
