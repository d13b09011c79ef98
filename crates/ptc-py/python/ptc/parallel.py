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
    """One part of a sweep: ``_ptc._sweep(**args)`` (a module-level function,
    so that a worker process or a Dask worker can run it)."""
    return _ptc._sweep(**args)


def default_chunk_size(states: int, workers: int) -> int:
    """The chunk size of a sweep of ``states`` initial states over
    ``workers`` workers: about 4 chunks per worker (so that the load evens
    out and a lost worker's chunk is a small part of the sweep), between
    :data:`MIN_CHUNK` (a chunk of Ex:Basin1 then takes about 0.2 s on one
    core, far above a task's scheduling cost of about a millisecond) and
    :data:`MAX_CHUNK` (a chunk's result, about 60 bytes per state, stays
    under 2 MB)."""
    per = math.ceil(states / max(1, 4 * workers))
    return int(min(MAX_CHUNK, max(MIN_CHUNK, per)))


def split(x0s: npt.NDArray[np.float64], chunk: int) -> list[npt.NDArray[np.float64]]:
    """The rows of ``x0s`` in consecutive chunks of ``chunk`` rows (the last
    one shorter; one empty chunk for no rows)."""
    m = x0s.shape[0]
    if m == 0:
        return [x0s]
    return [x0s[i : i + chunk] for i in range(0, m, max(1, chunk))]


def merge(parts: Sequence[dict[str, Any]], ubst: float | None) -> dict[str, Any]:
    """The parts' results (``_sweep`` dicts, in input order) as one sweep's
    dict (see the module's doc)."""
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
    """Whether every object pickles (a lambda law or disturbance does not)."""
    try:
        pickle.dumps(objs)
    except Exception:  # pickling raises several types (PicklingError, TypeError, AttributeError)
        return False
    return True


def run_on_pool(
    payloads: Sequence[dict[str, Any]], processes: int | None, progress: _Progress | None, total: int
) -> list[dict[str, Any]]:
    """Every part on a pool of ``processes`` worker processes (all cores if
    ``None``), started with ``spawn`` (a fork of a process with running
    native threads is unsafe); the results in input order, each reported to
    ``progress`` as it arrives in that order."""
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
    """Every part as a task of the Dask ``client``; the results gathered in
    input order as they complete (each reported to ``progress``). A worker
    that dies with a task in flight has that task rerun on another worker
    by the scheduler; ``retries`` more runs are allowed for a task that
    raised. The parts' keys are distinct, so no part is counted twice."""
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
