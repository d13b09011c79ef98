"""Where the parts of a sweep run: in this process (native laws release the
GIL and use every core), in worker processes (a Python-written law, which
holds the GIL), or on a Dask cluster; and how the parts' results merge, in
input order, into one sweep's.

A part is one ``_ptc._sweep`` call over a chunk of initial states under one
scenario (disturbance and sampling options). Every run is deterministic, so
a part computed anywhere gives the same values bit for bit, and merging the
parts in order gives the local sweep's result: the settling times, columns
and failure rows concatenated (failure indices shifted by the runs before
them), the counts summed, and the largest settling time taken at its first
occurrence, as the Rust sweep does.
"""

from __future__ import annotations

import math
import os
import pickle
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from . import _ptc

__all__ = ["default_chunk_size", "merge", "run_on_client", "run_on_pool", "run_part", "split"]

#: How many failure messages a sweep keeps (the first ones); every failure
#: has its row (index, kind, time) all the same.
MAX_FAILURES = 10

#: The fewest and the most initial states in one chunk of a distributed
#: sweep (see :func:`default_chunk_size`).
MIN_CHUNK = 256
MAX_CHUNK = 20_000

_Progress = Callable[[int, int], object]


def run_part(args: dict[str, Any]) -> dict[str, Any]:
    """Run one part of a sweep: ``_ptc._sweep(**args)``.

    A module-level function, so that a worker process or a Dask worker can run
    it.

    Parameters
    ----------
    args : dict
        Every argument of ``_ptc._sweep``, by name (as :func:`ptc.sweep`
        builds them).

    Returns
    -------
    dict
        The part's columns.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> from ptc import parallel
    >>> args = dict(controller=ptc.examples.linear(), x0s=np.array([[1.0, 0.0, 0.0]]), t_end=12.0,
    ...             disturbance=None, eps=1e-6, ubst=None, threads=1, rtol=1e-8, atol=1e-10,
    ...             origin_cutoff=None, mode="continuous", h=None, discretization="explicit",
    ...             settle_eps=[], noise=None, u_sat=None, divergence_bound=None, progress=None, landing=True)
    >>> parallel.run_part(args)["settle"].shape
    (1,)
    """
    return _ptc._sweep(**args)


def default_chunk_size(states: int, workers: int) -> int:
    """Choose the chunk size of a sweep of ``states`` initial states over ``workers`` workers.

    About 4 chunks per worker (so that the load evens out and a lost worker's
    chunk is a small part of the sweep), between :data:`MIN_CHUNK` (a chunk of
    Ex:Basin1 then takes about 0.2 s on one core, far above a task's
    scheduling cost of about a millisecond) and :data:`MAX_CHUNK` (a chunk's
    result, about 60 bytes per state, stays under 2 MB).

    Parameters
    ----------
    states : int
        The number of initial states.
    workers : int
        The number of workers.

    Returns
    -------
    int
        The chunk size.

    Examples
    --------
    >>> from ptc import parallel
    >>> parallel.default_chunk_size(100_000, 4), parallel.default_chunk_size(10, 4)
    (6250, 256)
    """
    per = math.ceil(states / max(1, 4 * workers))
    return int(min(MAX_CHUNK, max(MIN_CHUNK, per)))


def split(x0s: npt.NDArray[np.float64], chunk: int) -> list[npt.NDArray[np.float64]]:
    """Split the rows of ``x0s`` in consecutive chunks of ``chunk`` rows.

    Parameters
    ----------
    x0s : numpy.ndarray
        The initial states, shape ``(m, n)``.
    chunk : int
        The rows per chunk.

    Returns
    -------
    list of numpy.ndarray
        The chunks (the last one shorter; one empty chunk for no rows).

    Examples
    --------
    >>> import numpy as np
    >>> from ptc import parallel
    >>> [len(c) for c in parallel.split(np.zeros((5, 2)), 2)]
    [2, 2, 1]
    """
    m = x0s.shape[0]
    if m == 0:
        return [x0s]
    return [x0s[i : i + chunk] for i in range(0, m, max(1, chunk))]


def merge(parts: Sequence[dict[str, Any]], ubst: float | None) -> dict[str, Any]:
    """Merge the parts' results (``_sweep`` dicts, in input order) into one sweep's dict.

    See the module's doc for how the columns, counts and the largest settling
    time combine.

    Parameters
    ----------
    parts : sequence of dict
        The parts' results, in input order.
    ubst : float or None
        The bound to compute the slack against.

    Returns
    -------
    dict
        The sweep's columns, as one ``_sweep`` call over every part's states
        gives them.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> from ptc import parallel
    >>> args = dict(controller=ptc.examples.linear(), x0s=np.array([[1.0, 0.0, 0.0]]), t_end=12.0,
    ...             disturbance=None, eps=1e-6, ubst=None, threads=1, rtol=1e-8, atol=1e-10,
    ...             origin_cutoff=None, mode="continuous", h=None, discretization="explicit",
    ...             settle_eps=[], noise=None, u_sat=None, divergence_bound=None, progress=None, landing=True)
    >>> part = parallel.run_part(args)
    >>> merged = parallel.merge([part, part], ubst=10.0)
    >>> merged["settle"].shape, merged["slack"] == 10.0 - part["max_settle"]
    ((2,), True)
    """
    if len(parts) == 1:
        return dict(parts[0])
    first = parts[0]
    out: dict[str, Any] = {
        "eps": first["eps"],
        "ubst": ubst,
        "settle_eps": list(first["settle_eps"]),
        "failure_kinds": list(first["failure_kinds"]),
    }
    out["x0"] = np.concatenate([p["x0"] for p in parts], axis=0)
    for key in ("settle", "max_abs_u", "max_kappa", "final_norm", "failed_kind", "failed_t"):
        out[key] = np.concatenate([p[key] for p in parts])
    out["settle_at"] = [
        np.concatenate([p["settle_at"][k] for p in parts]) for k in range(len(first["settle_eps"]))
    ]
    offsets = np.cumsum([0] + [len(p["settle"]) for p in parts[:-1]])
    out["failed_index"] = np.concatenate([p["failed_index"] + off for p, off in zip(parts, offsets)])
    out["failures"] = [f for p in parts for f in p["failures"]][:MAX_FAILURES]
    for key in ("n_failed", "unsettled", "rhs_evals"):
        out[key] = sum(int(p[key]) for p in parts)
    out["note"] = next((p["note"] for p in parts if p["note"] is not None), None)
    settle = out["settle"]
    if settle.size and not np.all(np.isnan(settle)):
        i = int(np.nanargmax(settle))  # the first occurrence of the maximum
        out["max_settle"] = float(settle[i])
        out["argmax"] = out["x0"][i].copy()
    else:
        out["max_settle"] = None
        out["argmax"] = None
    out["slack"] = None if ubst is None or out["max_settle"] is None else ubst - out["max_settle"]
    return out


def picklable(*objs: object) -> bool:
    """Tell whether every object pickles (a lambda law or disturbance does not).

    Parameters
    ----------
    *objs : object
        The objects.

    Returns
    -------
    bool
        ``True`` when ``pickle.dumps(objs)`` succeeds.

    Examples
    --------
    >>> import ptc
    >>> from ptc import parallel
    >>> parallel.picklable(ptc.examples.linear()), parallel.picklable(lambda t: 0.0)
    (True, False)
    """
    try:
        pickle.dumps(objs)
    except Exception:  # pickling raises several types (PicklingError, TypeError, AttributeError)
        return False
    return True


def run_on_pool(
    payloads: Sequence[dict[str, Any]], processes: int | None, progress: _Progress | None, total: int
) -> list[dict[str, Any]]:
    """Run every part on a pool of worker processes, started with ``spawn``.

    A fork of a process with running native threads is unsafe, hence
    ``spawn``. The results come in input order, each reported to ``progress``
    as it arrives in that order.

    Parameters
    ----------
    payloads : sequence of dict
        The parts' arguments (see :func:`run_part`).
    processes : int or None
        The number of worker processes (all cores if ``None``).
    progress : callable or None
        ``progress(done, total)``, called after each part.
    total : int
        The number of runs, passed to ``progress``.

    Returns
    -------
    list of dict
        The parts' results, in input order.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> from ptc import parallel
    >>> args = dict(controller=ptc.examples.linear(), x0s=np.array([[1.0, 0.0, 0.0]]), t_end=12.0,
    ...             disturbance=None, eps=1e-6, ubst=None, threads=1, rtol=1e-8, atol=1e-10,
    ...             origin_cutoff=None, mode="continuous", h=None, discretization="explicit",
    ...             settle_eps=[], noise=None, u_sat=None, divergence_bound=None, progress=None, landing=True)
    >>> [part] = parallel.run_on_pool([args], processes=1, progress=None, total=1)
    >>> part["n_failed"]
    0
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    workers = min(len(payloads), processes or os.cpu_count() or 1)
    ctx = multiprocessing.get_context("spawn")
    out: list[dict[str, Any]] = []
    with ProcessPoolExecutor(max_workers=max(1, workers), mp_context=ctx) as pool:
        done = 0
        for part in pool.map(run_part, payloads):
            out.append(part)
            done += len(part["settle"])
            if progress is not None:
                progress(done, total)
    return out


def run_on_client(
    client: Any, payloads: Sequence[dict[str, Any]], progress: _Progress | None, total: int, retries: int = 3
) -> list[dict[str, Any]]:
    """Run every part as a task of the Dask ``client``; gather the results in input order.

    Each result is reported to ``progress`` as it completes. A worker that
    dies with a task in flight has that task rerun on another worker by the
    scheduler; ``retries`` more runs are allowed for a task that raised. The
    parts' keys are distinct, so no part is counted twice.

    Parameters
    ----------
    client : dask.distributed.Client
        The cluster's client.
    payloads : sequence of dict
        The parts' arguments (see :func:`run_part`).
    progress : callable or None
        ``progress(done, total)``, called after each part.
    total : int
        The number of runs, passed to ``progress``.
    retries : int, default 3
        The reruns allowed for a task that raised.

    Returns
    -------
    list of dict
        The parts' results, in input order.

    Examples
    --------
    >>> import numpy as np, ptc
    >>> from ptc import parallel
    >>> args = dict(controller=ptc.examples.linear(), x0s=np.array([[1.0, 0.0, 0.0]]), t_end=12.0,
    ...             disturbance=None, eps=1e-6, ubst=None, threads=1, rtol=1e-8, atol=1e-10,
    ...             origin_cutoff=None, mode="continuous", h=None, discretization="explicit",
    ...             settle_eps=[], noise=None, u_sat=None, divergence_bound=None, progress=None, landing=True)
    >>> from distributed import Client
    >>> with Client(processes=False, dashboard_address=":0") as client:
    ...     [part] = parallel.run_on_client(client, [args], None, 1)
    >>> part["n_failed"]
    0
    """
    futures = client.map(run_part, list(payloads), pure=False, retries=retries)
    out: list[dict[str, Any]] = []
    done = 0
    try:
        for f in futures:
            part = f.result()
            out.append(part)
            done += len(part["settle"])
            if progress is not None:
                progress(done, total)
    finally:
        for f in futures:
            f.release()
    return out
