"""The memory limit of a run and of a sweep (``max_memory``): a run whose
results cannot fit is refused before it starts, with a ``ValueError`` that
names ``max_memory`` and the parameter to change."""

from __future__ import annotations

import resource
import time

import numpy as np
import pytest

import ptc
from ptc import examples


def test_a_sampled_run_at_a_tiny_period_is_refused_before_it_starts() -> None:
    # Ex:Basin1 sampled at h = 1e-6 over [0, 70]: 7e7 samples (13.8 GB
    # before the check). Refused at once, allocating nothing.
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    start = time.perf_counter()
    with pytest.raises(ValueError) as e:
        ptc.simulate(examples.basin(), [np.pi / 2, 5.0, 0.0], 70.0, mode="sampled", h=1e-6)
    assert time.perf_counter() - start < 5.0
    msg = str(e.value)
    assert msg.startswith("argument `max_memory`: h = 1e-6 needs 13.2 GiB"), msg
    assert "(limit 2.0 GiB)" in msg and "max_memory" in msg
    # ru_maxrss is in KiB on Linux: the refusal did not grow the process.
    assert resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before < 100_000


def test_max_memory_sets_the_limit_and_a_bad_value_names_it() -> None:
    ctrl = examples.linear()
    x0 = [1.0, 0.0, 0.0]
    # The default run (5e6 steps at most, n = 3) needs about 0.9 GiB.
    with pytest.raises(ValueError, match=r"max_steps = 5e6 needs .* \(limit 1\.0 MiB\)"):
        ptc.simulate(ctrl, x0, 12.0, max_memory="1MiB")
    with pytest.raises(ValueError, match=r"grid_dt = 2e-7 needs 12\.2 GiB"):
        ptc.simulate(ctrl, x0, 12.0, grid_dt=2e-7)
    r = ptc.simulate(ctrl, x0, 12.0, max_memory=4 << 30)
    assert r.settling_time(1e-6) is not None
    for bad in (0, -5, "2 parsecs", 1.5, True):
        with pytest.raises(ValueError, match="argument `max_memory`"):
            ptc.simulate(ctrl, x0, 12.0, max_memory=bad)  # type: ignore[arg-type]


def test_a_sweep_too_large_for_its_limit_is_refused() -> None:
    ctrl = examples.linear()
    x0s = np.zeros((1000, 3))
    # 1000 runs of n = 3 with one threshold: 1000 * 2 * (48 + 16 + 8 + 24) B.
    with pytest.raises(ValueError, match=r"argument `max_memory`: states = 1e3 needs 187\.5 KiB"):
        ptc.sweep(ctrl, x0s, 11.0, max_memory=100_000)
    s = ptc.sweep(ctrl, x0s[:4], 11.0, max_memory="1MiB")
    assert s.settle.shape == (4,)
