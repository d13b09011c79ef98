"""Sweeps at scale: every run's columns, every failure's reason, disturbance
families and sampling options as sweep dimensions, progress, Python-written
laws on worker processes, and the worst-case search."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import ptc
from ptc import examples

BOX_LO = np.array([-5.0, -5.0, -5.0])
BOX_HI = np.array([5.0, 5.0, 5.0])


def _box(m: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(BOX_LO, BOX_HI, size=(m, 3))


def same(a: ptc.SweepResult, b: ptc.SweepResult) -> None:
    """Bit-for-bit equal sweeps (NaN equal to NaN)."""
    np.testing.assert_array_equal(a.x0, b.x0)
    for name in ("settle", "max_abs_u", "max_kappa", "final_norm"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    assert a.settle_at.keys() == b.settle_at.keys()
    for e in a.settle_at:
        np.testing.assert_array_equal(a.settle_at[e], b.settle_at[e])
    assert (a.max_settle, a.slack, a.unsettled, a.n_failed, a.rhs_evals) == (
        b.max_settle, b.slack, b.unsettled, b.n_failed, b.rhs_evals
    )
    np.testing.assert_array_equal(a.argmax, b.argmax)
    assert a.failures == b.failures
    np.testing.assert_array_equal(a.failures.run_index, b.failures.run_index)


def test_each_runs_columns_are_its_own_simulation() -> None:
    ctrl = examples.basin()
    x0s = _box(5, 0)
    s = ptc.sweep(ctrl, x0s, 66.0, ubst=65.0, origin_cutoff=1e-12, settle_eps=(1e-2, 1e-4), threads=2)
    assert list(s.settle_at) == [1e-2, 1e-4, 1e-6]
    for i, x0 in enumerate(x0s):
        r = ptc.simulate(ctrl, x0, 66.0, rtol=1e-8, atol=1e-10, origin_cutoff=1e-12, settle_eps=[1e-2, 1e-4, 1e-6])
        assert s.max_abs_u[i] == r.max_abs_u and s.max_kappa[i] == r.max_kappa
        assert s.final_norm[i] == pytest.approx(float(np.linalg.norm(r.x_end)), rel=4e-16, abs=0.0)
        for e in (1e-2, 1e-4, 1e-6):
            assert s.settle_at[e][i] == r.settling[e]
    # The largest settling time, not another order statistic; the slack from it.
    assert s.max_settle == float(np.max(s.settle))
    assert s.slack == 65.0 - float(np.max(s.settle))
    df = s.to_pandas()
    assert list(df.columns[:4]) == ["x1", "x2", "x3", "settle"]
    assert {"settle@0.01", "max_abs_u", "max_kappa", "final_norm", "failure"} <= set(df.columns)
    assert df["failure"].isna().all() and len(df) == 5


def test_every_failure_is_counted_and_listed_with_its_reason() -> None:
    # States near 1e150 make every run of Ex:Polyakov fail at t = 0: the
    # law's value overflows (|z|^3 beyond the float range).
    x0s = np.random.default_rng(1).uniform(1e150, 1e151, size=(64, 2))
    s = ptc.sweep(examples.polyakov(), x0s, 20.0)
    assert s.n_failed == 64 and len(s.failures) == 64
    assert s.failures.counts() == {"non_finite": 64}
    np.testing.assert_array_equal(s.failures.run_index, np.arange(64))
    assert s.failures[0].startswith("x0 = ") and "non-finite right-hand side" in s.failures[0]
    assert "non_finite" in s.failures[63] and s.failures[-1] == s.failures[63]
    assert len(s.failures[10:20]) == 10 and np.all(np.isnan(s.max_abs_u))
    with pytest.raises(IndexError):
        s.failures[64]


def test_families_are_seeded_bounded_and_picklable() -> None:
    fam = ptc.disturbance.sine_family(1.5, (0.1, 2.0))
    a = fam.members(50, seed=3)
    assert a == fam.members(50, seed=3) and a != fam.members(50, seed=4)
    assert a[:5] == fam.members(5, seed=3)
    ts = np.linspace(0.0, 20.0, 201)
    for d in a:
        assert max(abs(d(t)) for t in ts) <= 1.5
    sq = ptc.disturbance.square_family(0.5, (1.0, 3.0)).members(10, 0)
    assert all(d.kind == "square" and d.bound == 0.5 for d in sq)
    pc = ptc.disturbance.piecewise_constant_family(2.0, 0.25).members(4, 0)
    assert len({d(0.1) for d in pc}) == 4 and all(d(0.1) == d(0.2) for d in pc)
    for d in (sq[0], pc[0], ptc.disturbance.square(1.0, 2.0, 0.5)):
        assert eval(repr(d), {"ptc": ptc}) == d and pickle.loads(pickle.dumps(d)) == d
    # The square wave has the sign of its sine.
    w = ptc.disturbance.square(0.7, 2.0, 0.3)
    for t in (0.05, 0.6, 1.2, 1.9, -0.4):
        assert w(t) == math.copysign(0.7, math.sin(math.pi * t + 0.3))
    assert fam.at([[1.0, 1.0, 0.0]])[0] == ptc.disturbance.sine(1.5, 0.5, 0.0)
    with pytest.raises(ValueError, match="frequency"):
        ptc.disturbance.sine_family(1.0, (2.0, 1.0))


def test_a_list_of_disturbances_is_a_sweep_dimension() -> None:
    ctrl = examples.polyakov()
    x0s = np.array([[1.0, 1.0], [-2.0, 3.0], [0.5, -4.0]])
    dists = ptc.disturbance.sine_family(1.0, (0.1, 1.0)).members(3, seed=0) + [
        ptc.disturbance.square(1.0, 2.0)
    ]
    s = ptc.sweep(ctrl, x0s, 12.0, disturbance=dists, eps=1e-3, ubst=10.0)
    assert len(s.settle) == 12 and list(s.scenario) == [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]
    for k, d in enumerate(dists):
        one = ptc.sweep(ctrl, x0s, 12.0, disturbance=d, eps=1e-3, ubst=10.0)
        np.testing.assert_array_equal(s.settle[3 * k : 3 * k + 3], one.settle)
        assert s.scenarios[k]["disturbance"] == d
    assert s.max_settle == float(np.max(s.settle)) and s.max_settle <= 10.0
    df = s.to_pandas()
    assert df["disturbance"].iloc[-1] == repr(dists[-1])


def test_sampling_options_are_sweep_dimensions() -> None:
    ctrl = examples.polyakov()
    x0s = np.array([[1.0, 1.0], [-2.0, 3.0]])
    kw = dict(mode="sampled", discretization="implicit", eps=1e-2, ubst=10.0)
    s = ptc.sweep(ctrl, x0s, 12.0, h=[1e-3, 1e-2], noise=[None, (1e-6, 1)], u_sat=[None, 50.0], **kw)
    assert len(s.settle) == 16 and len(s.scenarios) == 8
    for k, sc in enumerate(s.scenarios):
        one = ptc.sweep(ctrl, x0s, 12.0, h=sc["h"], noise=sc["noise"], u_sat=sc["u_sat"], **kw)
        np.testing.assert_array_equal(s.settle[2 * k : 2 * k + 2], one.settle)
        np.testing.assert_array_equal(s.max_abs_u[2 * k : 2 * k + 2], one.max_abs_u)
    # A saturated actuator never exceeds its bound.
    for k, sc in enumerate(s.scenarios):
        if sc["u_sat"] == 50.0:
            assert np.all(s.max_abs_u[2 * k : 2 * k + 2] <= 50.0)


def test_progress_callback_sees_every_run() -> None:
    seen: list[tuple[int, int]] = []
    ptc.sweep(examples.linear(), _box(40, 2), 11.0, progress=lambda d, t: seen.append((d, t)))
    assert seen and seen[-1] == (40, 40)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))
    seen.clear()
    dists = [ptc.disturbance.constant(0.1), ptc.disturbance.constant(-0.1)]
    ptc.sweep(examples.linear(), _box(5, 2), 11.0, disturbance=dists, progress=lambda d, t: seen.append((d, t)))
    assert seen[-1] == (10, 10)


def _py_linear(z: np.ndarray, kappa: float) -> float:
    """A Python-written ``w_L0`` (the roots of Ex:Linear), module level so it pickles."""
    return float(-(257.25 * z[0] + 134.75 * z[1] + 21.0 * z[2]))


def test_a_python_law_sweep_runs_on_worker_processes_with_the_same_result() -> None:
    ctrl = ptc.PredefinedTimeController(
        ptc.TimeBaseGenerator(10.0, 1.0, 1.0), ptc.PythonLaw(_py_linear, n=3), examples.linear_post_law()
    )
    x0s = _box(8, 5)
    serial = ptc.sweep(ctrl, x0s, 11.0, eps=1e-3, ubst=10.0, processes=1)
    pooled = ptc.sweep(ctrl, x0s, 11.0, eps=1e-3, ubst=10.0, processes=2)
    same(serial, pooled)
    native = ptc.sweep(examples.linear(), x0s, 11.0, eps=1e-3, ubst=10.0)
    np.testing.assert_allclose(pooled.settle, native.settle, rtol=1e-9)


def test_merging_chunks_gives_the_whole_sweep_bit_for_bit() -> None:
    from ptc import parallel

    ctrl = examples.polyakov()
    x0s = np.concatenate([np.random.default_rng(3).uniform(-3, 3, (9, 2)), [[1e150, 1e150]] * 3])
    whole = ptc.sweep(ctrl, x0s, 12.0, eps=1e-3, ubst=10.0)
    args = dict(
        controller=ctrl, t_end=12.0, disturbance=None, eps=1e-3, ubst=10.0, threads=1, rtol=1e-8,
        atol=1e-10, origin_cutoff=None, mode="continuous", h=None, discretization="explicit",
        settle_eps=[], noise=None, u_sat=None, divergence_bound=None, progress=None, landing=True,
    )
    parts = [parallel.run_part(dict(args, x0s=c)) for c in parallel.split(x0s, 5)]
    same(whole, ptc.SweepResult(parallel.merge(parts, 10.0)))
    assert whole.n_failed == 3 and list(whole.failures.run_index) == [9, 10, 11]
    assert parallel.default_chunk_size(10**7, 2) == parallel.MAX_CHUNK
    assert parallel.default_chunk_size(100, 2) == parallel.MIN_CHUNK


def test_worst_case_beats_a_random_sweep_of_the_same_budget_on_basin1() -> None:
    ctrl = examples.basin()
    budget = 600
    w = ptc.worst_case(ctrl, BOX_LO, BOX_HI, 66.0, budget=budget, seed=1, origin_cutoff=1e-12)
    rnd = ptc.sweep(ctrl, np.random.default_rng(2).uniform(BOX_LO, BOX_HI, (budget, 3)), 66.0, origin_cutoff=1e-12)
    assert w.evaluations <= budget
    assert rnd.max_settle is not None and w.settling_time >= rnd.max_settle
    assert w.settling_time >= w.random_best
    # The reported state gives the reported time, and the bound holds.
    again = ptc.sweep(ctrl, w.x0[None, :], 66.0, origin_cutoff=1e-12)
    assert again.max_settle == w.settling_time
    assert w.slack is not None and w.slack == 65.0 - w.settling_time and w.slack > 0
    assert np.all(w.x0 >= BOX_LO) and np.all(w.x0 <= BOX_HI) and w.disturbance is None


def test_worst_case_searches_a_disturbance_family() -> None:
    ctrl = examples.polyakov()
    fam = ptc.disturbance.sine_family(1.0, (0.05, 1.0))
    w = ptc.worst_case(ctrl, [-3.0, -3.0], [3.0, 3.0], 12.0, disturbances=fam, budget=300, seed=0, eps=1e-3)
    assert w.disturbance is not None and w.disturbance.kind == "sine" and w.disturbance.bound <= 1.0
    again = ptc.sweep(ctrl, w.x0[None, :], 12.0, disturbance=w.disturbance, eps=1e-3)
    assert again.max_settle == w.settling_time
    assert w.slack is not None and w.slack >= 0.0


def test_progress_bar_and_failure_column(capsys: pytest.CaptureFixture[str]) -> None:
    x0s = np.array([[1.0, 1.0], [1e150, 1e150], [-1.0, 2.0]])
    a = ptc.sweep(examples.polyakov(), x0s, 12.0, eps=1e-3)
    b = ptc.sweep(examples.polyakov(), x0s, 12.0, eps=1e-3, progress=True)
    same(a, b)
    assert "3/3" in capsys.readouterr().err
    df = b.to_pandas()
    assert list(df["failure"].isna()) == [True, False, True]
    assert df["failure"].iloc[1] == "non_finite" and np.isnan(df["settle"].iloc[1])
    assert b.failures == [b.failures[0]] and repr(b.failures).startswith("Failures(1")
