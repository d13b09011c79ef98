"""Sweeps on a Dask cluster: chunks over two worker processes, results in
order and bit for bit the local sweep's, a killed worker's chunk rerun
(nothing lost, nothing counted twice), and the worst-case search on the
cluster. Skipped when dask.distributed is not installed."""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

import ptc
from ptc import examples

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client() -> Iterator[Any]:
    with distributed.LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None, silence_logs=40
    ) as cluster, distributed.Client(cluster) as c:
        yield c


def _check_same(a: ptc.SweepResult, b: ptc.SweepResult) -> None:
    np.testing.assert_array_equal(a.x0, b.x0)
    for name in ("settle", "max_abs_u", "max_kappa", "final_norm"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    for e in a.settle_at:
        np.testing.assert_array_equal(a.settle_at[e], b.settle_at[e])
    assert (a.max_settle, a.slack, a.unsettled, a.n_failed, a.rhs_evals) == (
        b.max_settle, b.slack, b.unsettled, b.n_failed, b.rhs_evals
    )
    np.testing.assert_array_equal(a.argmax, b.argmax)
    assert a.failures == b.failures
    np.testing.assert_array_equal(a.failures.run_index, b.failures.run_index)


def test_a_cluster_sweep_is_the_local_sweep_bit_for_bit(client: Any) -> None:
    ctrl = examples.polyakov()
    x0s = np.concatenate([np.random.default_rng(0).uniform(-5, 5, (90, 2)), [[1e150, 1e150]] * 4])
    dists = ptc.disturbance.sine_family(1.0, (0.1, 1.0)).members(2, seed=1)
    local = ptc.sweep(ctrl, x0s, 12.0, disturbance=dists, eps=1e-3, ubst=10.0, settle_eps=[1e-2])
    seen: list[int] = []
    remote = ptc.sweep(
        ctrl, x0s, 12.0, disturbance=dists, eps=1e-3, ubst=10.0, settle_eps=[1e-2],
        client=client, chunk_size=20, progress=lambda d, t: seen.append(d),
    )
    _check_same(local, remote)
    assert remote.n_failed == 8 and seen[-1] == 2 * 94 and seen == sorted(seen)


def test_a_killed_workers_chunk_is_rerun(client: Any) -> None:
    ctrl = examples.basin()
    x0s = np.random.default_rng(4).uniform(-5, 5, (160, 3))
    local = ptc.sweep(ctrl, x0s, 66.0, ubst=65.0, origin_cutoff=1e-12)
    pids = client.run(os.getpid)
    killed: list[int] = []

    def kill_one(done: int, total: int) -> None:
        # After the first chunk is back, kill a worker that is running the next.
        if not killed:
            pid = next(iter(pids.values()))
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

    remote = ptc.sweep(
        ctrl, x0s, 66.0, ubst=65.0, origin_cutoff=1e-12, client=client, chunk_size=8, progress=kill_one
    )
    assert killed, "no worker was killed"
    _check_same(local, remote)
    assert len(remote.settle) == 160
    # The nanny restarted the worker: the cluster has two workers again.
    client.wait_for_workers(2, timeout=30)
    assert killed[0] not in client.run(os.getpid).values()


def test_worst_case_on_the_cluster_is_the_local_search(client: Any) -> None:
    ctrl = examples.basin()
    lo, hi = [-5.0, -5.0, -5.0], [5.0, 5.0, 5.0]
    local = ptc.worst_case(ctrl, lo, hi, 66.0, budget=200, seed=3, origin_cutoff=1e-12)
    remote = ptc.worst_case(ctrl, lo, hi, 66.0, budget=200, seed=3, origin_cutoff=1e-12, client=client, chunk_size=16)
    assert remote.settling_time == local.settling_time
    np.testing.assert_array_equal(remote.x0, local.x0)
    assert remote.evaluations == local.evaluations
