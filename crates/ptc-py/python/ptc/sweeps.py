"""Many closed-loop runs in parallel: :func:`sweep`, over initial states and
the sweep dimensions (disturbances, sample periods, noise, saturation).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from . import _ptc
from ._args import integer, reals
from ._ptc import Disturbance, Reference
from ._types import _Controller, _Dist
from .plants import PlantModel
from .sweep_result import SweepResult

__all__ = ["sweep"]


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
    landing: bool = True,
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
    landing : bool, default True
        The implicit discretization's landing, as in :func:`simulate`.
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
        with ``mode="continuous"``, ``landing=False`` without
        ``discretization="implicit"``, a ``client`` with a plant or reference, or
        a ``client`` with a controller or disturbance that does not pickle,
        or results that need more than ``max_memory``.
    TypeError
        If ``plant``, ``reference`` or ``landing`` is of the wrong type,
        naming it.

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
    settle_eps = reals("settle_eps", settle_eps)
    _ptc._check_sweep_memory(n_cols, total, len(settle_eps) + 1, max_memory)
    report, close = _progress_of(progress, total)

    def args(sc: dict[str, Any], rows: Any, part_threads: int | None, cb: Any) -> dict[str, Any]:
        # Every argument of `_sweep` (it has no defaults).
        return dict(
            controller=controller, x0s=rows, t_end=t_end, disturbance=sc["disturbance"], eps=eps,
            ubst=ubst, threads=part_threads, rtol=rtol, atol=atol, origin_cutoff=origin_cutoff, mode=mode,
            h=sc["h"], discretization=discretization, settle_eps=settle_eps,
            noise=sc["noise"], u_sat=sc["u_sat"], divergence_bound=divergence_bound, progress=cb,
            landing=landing,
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
