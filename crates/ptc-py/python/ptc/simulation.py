"""Closed-loop simulation: :func:`simulate` (one run) and :func:`sweep`
(many initial states, in parallel), on the Rust simulators of ``ptc-sim``.

The plant is the chain of integrators ``x_i' = x_{i+1}``,
``x_n' = u(t, x) + delta(t)``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy.typing as npt

from . import _ptc
from ._args import array
from ._ptc import Plant, PredefinedTimeController, Reference
from ._types import _Array, _Controller, _Dist
from .divergence import Divergence
from .plant_result import PlantSimulationResult
from .plants import PlantModel
from .references import as_reference
from .trajectory import Trajectory

__all__ = ["Divergence", "SimulationResult", "simulate"]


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
    landing: bool = True,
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
    landing : bool, default True
        With ``discretization="implicit"``: ``True`` holds the deadbeat row
        over the last samples before ``Tc`` (from ``Tc - (n + 3/2) h``), which
        puts the undisturbed chain on the origin before ``Tc``
        (docs/method.md section 7.8, "The landing"); ``False`` leaves those
        samples to the law, for a noisy sensor (the deadbeat row's gains grow
        like ``1 / h**n``, and so does the noise it passes on).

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
        ``mode="continuous"``, ``landing=False`` without
        ``discretization="implicit"``, ``origin_cutoff`` with a plant or
        reference, or a run whose results need more than ``max_memory``.
    TypeError
        If ``plant`` is not a :mod:`ptc.plants` model, naming ``plant``, or
        ``landing`` is not a bool, naming ``landing``.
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
            grid_dt, noise, u_sat, divergence_bound, discretization, method, plant, reference, landing
        )
    eps = [settle_eps] if isinstance(settle_eps, (int, float)) else settle_eps
    # Every argument, in the order of the parameters (`_simulate` has no defaults).
    data = _ptc._simulate(
        controller, x0, t_end, disturbance, mode, h, rtol, atol, t_start, origin_cutoff,
        grid_dt, noise, u_sat, eps, divergence_bound, discretization, method, max_memory, landing
    )
    return SimulationResult(data, _tc_of(controller), disturbance)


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
    landing: bool,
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
        rtol, atol, t_start, grid_dt, noise, u_sat, divergence_bound, discretization, method, landing
    )
    return PlantSimulationResult(data, _tc_of(controller))
