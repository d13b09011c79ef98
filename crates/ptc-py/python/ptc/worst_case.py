""":func:`worst_case`: a global search for the initial state (and
disturbance) that a controller takes longest to settle from, to test its
settling bound where a random sweep is unlikely to look.

The search is scipy's ``differential_evolution`` over the box of initial
states ``[low, high]`` times the unit cube of a disturbance family's
parameters (:class:`ptc.disturbance.Family`), maximising the settling time,
in three stages of the budget:

1. a warm start (``warm_start``, a quarter by default): the box's corners
   (the largest initial states, where settling times peak for the paper's
   laws; when there are at most a tenth of the budget of them) and a seeded
   uniform sample; its worst points seed the evolution's population;
2. the evolution, on what is left but the last ``polish`` fraction;
3. a compass search from the best point (``polish``, a quarter by
   default): each round tries ``+-step`` along every axis, clamped to the
   box, moves to the best improvement or halves the step. Differential
   evolution replaces a trial point outside the box by a random one, so it
   approaches an optimum on the box's boundary slowly; the compass search
   reaches it.

Every generation and round is one parallel batch of runs
(``_ptc._run_cases``), on this machine or, with a Dask ``client``, in
chunks on the cluster.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from . import _ptc
from ._args import array, integer, real
from ._ptc import AutonomousController, Disturbance, PredefinedTimeController
from .disturbance import Family

__all__ = ["WorstCase", "worst_case"]

_Array = npt.NDArray[np.float64]


@dataclass(frozen=True)
class WorstCase:
    """The result of :func:`worst_case`.

    Parameters
    ----------
    settling_time : float
        The largest settling time found (``math.inf`` if the worst case found
        did not settle by ``t_end``, or its run failed).
    x0 : numpy.ndarray
        The initial state giving it.
    disturbance : Disturbance or None
        The family member giving it (``None`` without a family).
    params : numpy.ndarray
        The member's point in the family's unit cube.
    evaluations : int
        The runs used (at most the budget).
    slack : float or None
        ``ubst - settling_time``, the empirical margin to the bound (negative:
        the bound was violated; ``None`` without a bound).
    random_best : float
        The worst settling time of the warm-start sample.
    ubst : float or None
        The bound the slack is measured against.

    Examples
    --------
    >>> import ptc
    >>> w = ptc.worst_case(ptc.examples.linear(), [-1.0] * 3, [1.0] * 3, 12.0, budget=200)
    >>> w.slack > 0.0, w.evaluations <= 200
    (True, True)
    """

    settling_time: float
    x0: _Array
    disturbance: Disturbance | None
    params: _Array
    evaluations: int
    slack: float | None
    random_best: float
    ubst: float | None


def _bound_of(controller: Any, ubst: float | None) -> float | None:
    if ubst is not None:
        return float(ubst)
    if isinstance(controller, PredefinedTimeController):
        g = controller.gain
        return float(g.t0 + g.tc)
    return None


def worst_case(
    controller: PredefinedTimeController | AutonomousController,
    low: npt.ArrayLike,
    high: npt.ArrayLike,
    t_end: float,
    disturbances: Family | None = None,
    budget: int = 2000,
    seed: int = 0,
    client: Any = None,
    *,
    eps: float = 1e-6,
    ubst: float | None = None,
    threads: int | None = None,
    rtol: float = 1e-8,
    atol: float = 1e-10,
    origin_cutoff: float | None = None,
    warm_start: float = 0.25,
    polish: float = 0.25,
    chunk_size: int = 256,
) -> WorstCase:
    """Search the box ``[low, high]`` of initial states for the largest settling time.

    With a :class:`ptc.disturbance.Family` as ``disturbances`` the search also
    goes over its members. The settling time is to ``||x|| <= eps`` over
    ``[0, t_end]``, searched with a seeded random sample then differential
    evolution (see the module's doc), within ``budget`` runs. A run that does
    not settle by ``t_end`` (or fails) counts as worse than any that does.
    Needs scipy.

    Parameters
    ----------
    controller : PredefinedTimeController or AutonomousController
        The controller.
    low, high : array_like
        The corners of the box of initial states, shape ``(n,)``.
    t_end : float
        The end of each run.
    disturbances : ptc.disturbance.Family, optional
        A family of disturbances to search too.
    budget : int, default 2000
        The most runs.
    seed : int, default 0
        The seed of the search.
    client : dask.distributed.Client, optional
        A cluster to evaluate each generation on, in chunks of ``chunk_size``
        runs.
    eps : float, default 1e-6
        The settling threshold.
    ubst : float, optional
        The bound for the slack (default: ``t0 + Tc`` of a predefined-time
        controller).
    threads : int, optional
        Threads per batch of runs (all cores if ``None`` or ``0``).
    rtol, atol : float, default 1e-8, 1e-10
        The integration tolerances.
    origin_cutoff : float, optional
        As in :func:`ptc.simulate`.
    warm_start : float, default 0.25
        The fraction of the budget spent on the seeded random sample.
    polish : float, default 0.25
        The fraction of the budget spent refining the best case found.
    chunk_size : int, default 256
        Runs per cluster task.

    Returns
    -------
    WorstCase
        The worst case found.

    Raises
    ------
    ValueError
        For a box that is not finite with ``low <= high`` (naming ``low`` and
        ``high``), or a ``budget`` too small for the search's dimension.
    ImportError
        Without scipy.

    Examples
    --------
    >>> import ptc
    >>> w = ptc.worst_case(ptc.examples.polyakov(), [-5.0, -5.0], [5.0, 5.0], 12.0,
    ...                    disturbances=ptc.disturbance.sine_family(1.0), budget=300, seed=1)
    >>> w.settling_time < 10.0, w.disturbance is not None
    (True, True)
    """
    from scipy.optimize import differential_evolution  # type: ignore[import-untyped,unused-ignore]

    lo = array("low", low).ravel()
    hi = array("high", high).ravel()
    if lo.shape != hi.shape or np.any(~np.isfinite(lo)) or np.any(~np.isfinite(hi)) or np.any(lo > hi):
        raise ValueError("low, high: the box must have finite bounds of equal length with low <= high")
    n = lo.shape[0]
    d = 0 if disturbances is None else disturbances.dimension
    dim = n + d
    budget = integer("budget", budget)
    seed = integer("seed", seed)
    t_end = real("t_end", t_end)
    pop = max(5, min(15, budget // 20)) * dim
    if budget < 2 * pop:
        raise ValueError(f"budget = {budget}: too small for a search in {dim} dimensions (>= {2 * pop})")
    penalty = 2.0 * t_end
    used = 0

    def evaluate(points: _Array) -> _Array:
        """Settling times of the rows of ``points`` (state, then unit-cube
        parameters); ``penalty`` where a run did not settle."""
        nonlocal used
        x0s = np.ascontiguousarray(points[:, :n])
        dists = [] if disturbances is None else disturbances.at(points[:, n:].tolist())
        common: dict[str, Any] = dict(
            controller=controller, t_end=t_end, eps=eps, rtol=rtol, atol=atol,
            origin_cutoff=origin_cutoff, mode="continuous", h=None, discretization="explicit",
        )
        if client is None:
            cols = [_ptc._run_cases(x0s=x0s, disturbances=dists, threads=threads, **common)]
        else:
            tasks = []
            for i in range(0, x0s.shape[0], chunk_size):
                tasks.append(
                    dict(common, x0s=x0s[i : i + chunk_size], disturbances=dists[i : i + chunk_size],
                         threads=1 if threads is None else threads)
                )
            futures = client.map(_cases_part, tasks, pure=False, retries=3)
            cols = [f.result() for f in futures]
        settle = np.concatenate([c["settle_at"][-1] for c in cols])
        used += points.shape[0]
        return np.where(np.isnan(settle), penalty, settle)

    rng = np.random.default_rng(seed)
    n_warm = max(pop, int(warm_start * budget))
    unit = rng.random((n_warm, dim))
    corners = np.array(np.meshgrid(*[[0.0, 1.0]] * n, indexing="ij")).reshape(n, -1).T
    if corners.shape[0] <= budget // 10:
        unit[: corners.shape[0], :n] = corners[: n_warm]
    warm = np.concatenate([lo + unit[:, :n] * (hi - lo), unit[:, n:]], axis=1)
    warm_t = evaluate(warm)
    order = np.argsort(-warm_t, kind="stable")
    init = warm[order[:pop]]
    best_i = int(order[0])
    best_t, best_p = float(warm_t[best_i]), warm[best_i].copy()

    n_polish = int(polish * budget)
    generations = (budget - n_polish - used) // pop - 1
    bounds = list(zip(lo.tolist(), hi.tolist())) + [(0.0, 1.0)] * d
    # A degenerate axis (low == high) is fixed: scipy needs lo < hi.
    bounds = [(a, b) if b > a else (a, math.nextafter(a, math.inf)) for a, b in bounds]
    if generations >= 1:
        res = differential_evolution(
            lambda pts: -evaluate(np.asarray(pts, dtype=np.float64).T),
            bounds, init=np.clip(init, [b[0] for b in bounds], [b[1] for b in bounds]),
            maxiter=generations, popsize=1, tol=0.0, atol=0.0, polish=False, seed=seed,
            vectorized=True, updating="deferred",
        )
        if -float(res.fun) > best_t:
            best_t, best_p = -float(res.fun), np.asarray(res.x, dtype=np.float64)
    # Compass search, clamped to the box (the unit cube for the family).
    top = np.concatenate([hi, np.ones(d)])
    bottom = np.concatenate([lo, np.zeros(d)])
    step = 0.1 * (top - bottom)
    while budget - used >= 2 * dim and np.any(step > 1e-9 * np.maximum(1.0, top - bottom)):
        trials = np.repeat(best_p[None, :], 2 * dim, axis=0)
        for k in range(dim):
            trials[2 * k, k] += step[k]
            trials[2 * k + 1, k] -= step[k]
        trials = np.clip(trials, bottom, top)
        tried = evaluate(trials)
        k = int(np.argmax(tried))
        if tried[k] > best_t:
            best_t, best_p = float(tried[k]), trials[k].copy()
        else:
            step = step / 2.0
    x0 = best_p[:n].copy()
    params = best_p[n:].copy()
    dist = None if disturbances is None else disturbances.at([params.tolist()])[0]
    settling = math.inf if best_t >= penalty else best_t
    bound = _bound_of(controller, ubst)
    random_best = float(np.max(warm_t))
    return WorstCase(
        settling_time=settling,
        x0=x0,
        disturbance=dist,
        params=params,
        evaluations=used,
        slack=None if bound is None else bound - settling,
        random_best=math.inf if random_best >= penalty else random_best,
        ubst=bound,
    )


def _cases_part(args: dict[str, Any]) -> dict[str, Any]:
    """One chunk of a generation (module-level, for a Dask worker)."""
    return _ptc._run_cases(**args)
