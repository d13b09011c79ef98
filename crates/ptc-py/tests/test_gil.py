"""The long native calls release the GIL (another Python thread makes
progress while they run), and a long sweep or native run stops on Ctrl-C.

Without the GIL released, the second thread cannot run at all while the
native call runs (it needs the GIL for every tick), so no tick lands in the
middle half of the call; with it released, it ticks about every millisecond.
"""

from __future__ import annotations

import _thread
import signal
import threading
import time
from collections.abc import Callable, Iterator

import numpy as np
import pytest

import ptc
from ptc import examples

BASIN_X0 = np.array([np.pi / 2, 5.0, 0.0])


@pytest.fixture(autouse=True)
def python_sigint_handler() -> Iterator[None]:
    """Python's own SIGINT handler for each test, whatever an earlier test
    left installed (``_thread.interrupt_main`` does nothing while SIGINT is
    ignored or at its default), restored afterwards."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, before)


def ticks_during(call: Callable[[], object]) -> tuple[int, float]:
    """Runs ``call()`` while a second thread records a time stamp about every
    millisecond; returns the number of stamps in the middle half of the call
    and the call's duration (s)."""
    stamps: list[float] = []
    stop = threading.Event()

    def ticker() -> None:
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(1e-3)

    th = threading.Thread(target=ticker)
    th.start()
    try:
        while not stamps:
            time.sleep(1e-3)
        t0 = time.perf_counter()
        call()
        t1 = time.perf_counter()
    finally:
        stop.set()
        th.join()
    q = (t1 - t0) / 4
    return sum(1 for s in stamps if t0 + q < s < t1 - q), t1 - t0


def assert_releases_gil(call: Callable[[], object], min_seconds: float = 0.04) -> None:
    ticks, secs = ticks_during(call)
    assert secs >= min_seconds, f"the call took {secs:.3f} s: too short to tell"
    assert ticks >= 2, f"the other thread ticked {ticks} times during {secs:.3f} s"


def test_batched_control_releases_the_gil() -> None:
    ctrl = examples.basin()
    x = np.random.default_rng(1).uniform(-10, 10, (1_000_000, 3))
    assert_releases_gil(lambda: ctrl.control(1.0, x))


def test_batched_diagnostics_release_the_gil() -> None:
    ctrl = examples.basin()
    x = np.random.default_rng(2).uniform(-10, 10, (400_000, 3))
    assert_releases_gil(lambda: ctrl.diagnostics(1.0, x))


def test_chunked_batch_equals_row_by_row() -> None:
    # more rows than one chunk (65536), broadcast both ways
    ctrl = examples.basin()
    x = np.random.default_rng(3).uniform(-10, 10, (70_000, 3))
    t = np.linspace(0.0, 70.0, x.shape[0])
    u = ctrl.control(t, x)
    idx = [0, 1, 65_535, 65_536, 65_537, 69_999]
    np.testing.assert_array_equal(u[idx], [ctrl.control(t[i], x[i]) for i in idx])
    ut = ctrl.control(t, x[7])
    assert ut[65_536] == ctrl.control(t[65_536], x[7])
    ux = ctrl.control(3.0, x)
    assert ux[69_999] == ctrl.control(3.0, x[69_999])


def test_simulate_releases_the_gil() -> None:
    # a long forced run (about 1e6 steps: long enough to time with DOP853)
    ctrl, dist = examples.linear(), ptc.disturbance.sine(1.0, 5.0)
    assert_releases_gil(lambda: ptc.simulate(ctrl, np.ones(3), 20000.0, disturbance=dist))


def test_sampled_simulate_releases_the_gil() -> None:
    ctrl = examples.basin()
    assert_releases_gil(lambda: ptc.simulate(ctrl, BASIN_X0, 70.0, mode="sampled", h=2e-4))


def test_sweep_releases_the_gil() -> None:
    ctrl = examples.basin()
    x0s = np.random.default_rng(4).uniform(-10, 10, (64, 3))
    assert_releases_gil(lambda: ptc.sweep(ctrl, x0s, 70.0, threads=1))


def test_chunked_sweep_equals_one_sweep_per_state() -> None:
    # enough states for several chunks; the merged result is the sweep's
    ctrl = examples.basin()
    x0s = np.random.default_rng(5).uniform(-10, 10, (40, 3))
    s = ptc.sweep(ctrl, x0s, 70.0, eps=1e-3, ubst=65.0, threads=1)
    one = [ptc.sweep(ctrl, x0[None, :], 70.0, eps=1e-3, threads=1) for x0 in x0s]
    np.testing.assert_array_equal(s.settle, [o.settle[0] for o in one])
    assert s.max_settle == max(o.max_settle for o in one if o.max_settle is not None)
    assert s.argmax is not None
    np.testing.assert_array_equal(s.argmax, x0s[int(np.nanargmax(s.settle))])
    assert s.slack == pytest.approx(65.0 - s.max_settle)
    assert s.rhs_evals == sum(o.rhs_evals for o in one)


def test_ctrl_c_stops_a_long_sweep() -> None:
    # Uninterrupted, this sweep takes many seconds (thousands of Basin runs on
    # one thread); Ctrl-C (simulated by _thread.interrupt_main) must stop it
    # within about one chunk (0.1 s) of runs.
    ctrl = examples.basin()
    x0s = np.random.default_rng(6).uniform(-10, 10, (5_000, 3))
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            ptc.sweep(ctrl, x0s, 70.0, threads=1)
        elapsed = time.perf_counter() - t0
    finally:
        timer.cancel()
        timer.join()
    assert elapsed < 2.5, f"the sweep stopped {elapsed:.2f} s after it started"
    # the module is usable afterwards
    assert ptc.sweep(ctrl, x0s[:2], 70.0, threads=1).settle.shape == (2,)


def interrupted_after(call: Callable[[], object], delay: float = 0.3) -> float:
    """Runs ``call()``, which must take much longer than ``delay``, with
    Ctrl-C (simulated by ``_thread.interrupt_main``) after ``delay`` seconds;
    asserts that it raises ``KeyboardInterrupt`` and returns how long after
    the interrupt it did."""
    timer = threading.Timer(delay, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
        return time.perf_counter() - t0 - delay
    finally:
        timer.cancel()
        timer.join()


@pytest.mark.parametrize("dist", [None, ptc.disturbance.sine(0.5, 2.0)], ids=["exact", "dopri"])
def test_ctrl_c_stops_a_long_sampled_run(dist: ptc.Disturbance | None) -> None:
    # 1.2e7 samples (seconds of work, ~1 GB recorded, an estimated 2.3 GiB at
    # the peak: above the default max_memory): one native run with the GIL
    # released, checking for signals at most every 50 ms.
    ctrl = examples.linear()
    late = interrupted_after(
        lambda: ptc.simulate(
            ctrl, np.ones(3), 12.0, mode="sampled", h=1e-6, disturbance=dist, max_memory="4GiB"
        )
    )
    assert late < 0.5, f"the run stopped {late:.2f} s after Ctrl-C"
    # the module is usable afterwards
    r = ptc.simulate(ctrl, np.ones(3), 1.0, mode="sampled", h=1e-3, disturbance=dist)
    assert r.stats["samples"] == 1001


def test_ctrl_c_stops_a_long_continuous_run() -> None:
    # about 1e7 forced steps uninterrupted
    ctrl, dist = examples.linear(), ptc.disturbance.sine(1.0, 5.0)
    late = interrupted_after(lambda: ptc.simulate(ctrl, np.ones(3), 1.2e5, disturbance=dist))
    assert late < 0.5, f"the run stopped {late:.2f} s after Ctrl-C"


def test_a_short_native_run_returns_at_once() -> None:
    # Signals are polled at most every 50 ms from within the run: a run of
    # a millisecond does not wait for a poll.
    ctrl = examples.linear()
    secs = []
    for _ in range(5):
        t0 = time.perf_counter()
        ptc.simulate(ctrl, np.ones(3), 1.0, mode="sampled", h=1e-2)
        secs.append(time.perf_counter() - t0)
    assert min(secs) < 0.025, secs


def test_a_native_run_off_the_main_thread_goes_to_its_end() -> None:
    # Signals are checked (and handled) on the main thread only: elsewhere the
    # run is the same run.
    ctrl, dist = examples.polyakov(), ptc.disturbance.sine(0.5, 2.0)
    x0 = np.array([1.0, 1.0])
    main = ptc.simulate(ctrl, x0, 12.0, disturbance=dist)
    out: list[ptc.SimulationResult] = []
    th = threading.Thread(target=lambda: out.append(ptc.simulate(ctrl, x0, 12.0, disturbance=dist)))
    th.start()
    th.join()
    (other,) = out
    np.testing.assert_array_equal(other.t, main.t)
    np.testing.assert_array_equal(other.x, main.x)
    assert other.stats == main.stats


def test_ctrl_c_stops_a_run_with_a_python_disturbance() -> None:
    # A run with a Python callable holds the GIL; Ctrl-C is raised inside
    # the callable, ends the run and propagates as itself.
    calls = 0

    def dist(t: float) -> float:
        nonlocal calls
        calls += 1
        if calls == 100:
            _thread.interrupt_main()
        return 0.0

    with pytest.raises(KeyboardInterrupt):
        ptc.simulate(examples.linear(), np.ones(3), 1e4, disturbance=dist)
    assert calls < 10_000


def test_ctrl_c_stops_a_batch_with_a_python_law() -> None:
    calls = 0

    def law(z: np.ndarray, kappa: float) -> float:
        nonlocal calls
        calls += 1
        if calls == 100:
            _thread.interrupt_main()
        return float(-z[0] - z[1])

    ctrl = ptc.AutonomousController(ptc.PythonLaw(law, n=2))
    with pytest.raises(KeyboardInterrupt):
        ctrl.control(0.0, np.ones((100_000, 2)))
    assert calls < 10_000
