"""Sweeps at scale: Ex:Basin1 states/s locally and on a Dask LocalCluster
of 1 and 2 worker processes, the sweep's overhead over single runs, and the
resident memory of a large sweep.

    python benches/sweep_scale.py throughput [STATES]
    python benches/sweep_scale.py memory [STATES]

``throughput`` sweeps STATES (default 2000) random Ex:Basin1 states in the
box of examples/sweep_throughput.rs (rtol 1e-8, atol 1e-10, origin cut-off
1e-9, t_end 66): locally on every core, locally on one thread, with 1 and
2 LocalCluster workers (one thread each), and the same states one
``ptc.simulate`` call at a time (the overhead baseline). ``memory`` sweeps
STATES (default 10**7) states of Ex:Linear over t_end = 1e-3 (a few steps
per run, so that the sweep's own memory, not its run time, is measured)
and prints the peak resident set size. The numbers depend on the machine's
load: run it on an idle machine.
"""

from __future__ import annotations

import resource
import sys
import time

import numpy as np

import ptc

LO = np.array([-5.0, -50.0, -500.0])
HI = np.array([5.0, 50.0, 500.0])
KW = dict(rtol=1e-8, atol=1e-10, origin_cutoff=1e-9)


def throughput(m: int) -> None:
    ctrl = ptc.examples.basin()
    x0s = np.random.default_rng(2020).uniform(LO, HI, (m, 3))
    t = time.perf_counter()
    local = ptc.sweep(ctrl, x0s, 66.0, ubst=65.0, **KW)
    wall = time.perf_counter() - t
    print(f"local, all cores:     {m / wall:8.0f} states/s ({wall:.2f} s)")
    t = time.perf_counter()
    one = ptc.sweep(ctrl, x0s, 66.0, ubst=65.0, threads=1, **KW)
    wall1 = time.perf_counter() - t
    print(f"local, 1 thread:      {m / wall1:8.0f} states/s ({wall1:.2f} s)")
    k = min(m, 400)
    t = time.perf_counter()
    for x0 in x0s[:k]:
        ptc.simulate(ctrl, x0, 66.0, settle_eps=[1e-6], **KW)
    single = (time.perf_counter() - t) / k
    print(f"single runs:          {1 / single:8.0f} runs/s; sweep overhead over them: "
          f"{100 * (wall1 / m / single - 1):+.1f} %")
    assert np.array_equal(local.settle, one.settle, equal_nan=True)
    from distributed import Client, LocalCluster

    for workers in (1, 2):
        with LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                          dashboard_address=None, silence_logs=40) as cluster, Client(cluster) as client:
            ptc.sweep(ctrl, x0s[:workers * 8], 66.0, client=client, chunk_size=8, **KW)  # warm up
            t = time.perf_counter()
            remote = ptc.sweep(ctrl, x0s, 66.0, ubst=65.0, client=client, **KW)
            wall_c = time.perf_counter() - t
            same = np.array_equal(remote.settle, local.settle, equal_nan=True)
            print(f"LocalCluster {workers} worker(s): {m / wall_c:8.0f} states/s ({wall_c:.2f} s), "
                  f"same as local: {same}")


def memory(m: int) -> None:
    ctrl = ptc.examples.linear()
    x0s = np.random.default_rng(1).uniform(-1.0, 1.0, (m, 3))
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    t = time.perf_counter()
    s = ptc.sweep(ctrl, x0s, 1e-3, eps=1e-6)
    wall = time.perf_counter() - t
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"{m} states in {wall:.1f} s: peak RSS {peak:.0f} MiB "
          f"(before the sweep, with x0s: {base:.0f} MiB); unsettled {s.unsettled}")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "throughput"
    count = int(float(sys.argv[2])) if len(sys.argv) > 2 else (2000 if what == "throughput" else 10**7)
    {"throughput": throughput, "memory": memory}[what](count)
