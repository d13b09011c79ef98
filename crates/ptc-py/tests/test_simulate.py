"""ptc.simulate, ptc.sweep and ptc.disturbance: the paper's three claims,
a closed-form cross-check, sampled mode, callables, errors, pickling."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import ptc
from ptc import examples

PI = math.pi
LINEAR_X0 = [50.0 * np.ones(3), 500.0 * np.ones(3), 50000.0 * np.ones(3)]
BASIN_X0 = [
    np.array([PI / 2, 5.0, 0.0]),
    np.array([PI, 10.0, 0.0]),
    np.array([3 * PI / 2, 500.0, -144e3]),
]
POLYAKOV_X0 = [np.array([1.0, 1.0]), np.array([10.0, 10.0]), np.array([100.0, 100.0])]


# --- the paper's three claims ----------------------------------------------


@pytest.mark.parametrize("x0", LINEAR_X0, ids=["50", "500", "50000"])
def test_ex_linear_settles_at_tc(x0: np.ndarray) -> None:
    r = ptc.simulate(examples.linear(), x0, 12.0, rtol=1e-10, atol=1e-12)
    ts = r.settling_time(1e-6)
    assert ts is not None
    assert ts <= 10.0
    assert abs(ts - 10.0) <= 1e-4, ts
    assert np.linalg.norm(r.x_end) < 1e-6


@pytest.mark.parametrize("x0", BASIN_X0, ids=["pi/2", "pi", "3pi/2"])
def test_ex_basin1_settles_before_65_and_autonomous_before_50(x0: np.ndarray) -> None:
    red = ptc.simulate(examples.basin(), x0, 70.0, origin_cutoff=1e-12)
    ts = red.settling_time(1e-6)
    assert ts is not None and ts < 65.0, (ts, red.notes)
    aut = ptc.simulate(examples.basin_autonomous(), x0, 60.0, origin_cutoff=1e-12)
    ta = aut.settling_time(1e-6)
    assert ta is not None and ta < 50.0, (ta, aut.notes)


@pytest.mark.parametrize("x0", POLYAKOV_X0, ids=["1", "10", "100"])
def test_ex_polyakov_settles_before_10_despite_the_disturbance(x0: np.ndarray) -> None:
    # The paper's tolerances; the Filippov simulation needs the law's
    # one-sided evaluation (eval_on_side) forwarded through the bindings.
    d = ptc.disturbance.sine(1.0, 5.0)
    for ctrl in (examples.polyakov(), examples.polyakov_autonomous()):
        r = ptc.simulate(ctrl, x0, 12.0, disturbance=d, rtol=1e-10, atol=1e-12)
        ts = r.settling_time(1e-6)
        assert ts is not None and ts < 10.0, (ctrl, ts, r.notes)


# --- an independent cross-check: Ex:Linear in closed form -------------------


def test_ex_linear_matches_the_modal_solution() -> None:
    """z' = A z in tau (companion of roots -3.5, -7, -10.5), x = Omega Q z,
    tau = -ln(1 - t/10), kappa = 1/(10 - t), solved through the eigenbasis."""
    x0 = 50.0 * np.ones(3)
    r = ptc.simulate(examples.linear(), x0, 9.5, grid_dt=0.5)
    assert r.grid is not None
    lam = np.array([-3.5, -7.0, -10.5])
    v = np.vander(lam, 3, increasing=True).T  # columns (1, l, l^2)
    q = ptc.q_matrix(3, 1.0)

    def omega(t: float) -> np.ndarray:
        k = 1.0 / (10.0 - t)
        return np.diag([1.0, k, k * k])

    z0 = np.linalg.solve(q, np.linalg.solve(omega(0.0), x0))
    c = np.linalg.solve(v, z0)
    checked = 0
    for t, x in zip(r.grid.t, r.grid.x):
        if not 0.0 < t <= 9.5:
            continue
        tau = -math.log(1.0 - t / 10.0)
        z = v @ (c * np.exp(lam * tau))
        x_ref = omega(t) @ q @ z
        assert np.linalg.norm(x - x_ref) <= 1e-6 * np.linalg.norm(x_ref) + 1e-12, (t, x, x_ref)
        checked += 1
    assert checked >= 15
    # the same on the recorded steps
    i = len(r.t) // 2
    t = float(r.t[i])
    tau = -math.log(1.0 - t / 10.0)
    x_ref = omega(t) @ q @ (v @ (c * np.exp(lam * tau)))
    assert np.linalg.norm(r.x[i] - x_ref) <= 1e-6 * np.linalg.norm(x_ref) + 1e-12


# --- the result object ------------------------------------------------------


def test_result_shapes_and_fields() -> None:
    r = ptc.simulate(examples.basin(), BASIN_X0[0], 70.0, origin_cutoff=1e-12, grid_dt=1.0)
    m = len(r.t)
    assert r.x.shape == (m, 3) and r.u.shape == (m,) and r.kappa.shape == (m,)
    assert r.tau.shape == (m,) and len(r.phase) == m and len(r.mode) == m
    assert set(r.phase) <= {"before", "window", "after"}
    assert set(r.mode) <= {"free", "sliding", "at_origin"}
    assert np.all(np.diff(r.t) >= 0) and r.t[0] == 0.0 and r.t[-1] == 70.0
    assert set(r.settling) == {1e-3, 1e-6}
    assert r.settling_time(1e-3) == r.settling[1e-3]
    assert r.max_abs_u >= float(np.max(np.abs(r.u))) * (1 - 1e-12)
    assert r.max_kappa >= 1.0
    for key in ("rhs_evals", "accepted", "rejected", "control_evals"):
        assert isinstance(r.stats[key], int)
    assert r.stats["rhs_evals"] > r.stats["accepted"] > 0
    assert isinstance(r.notes, list)
    assert r.sim_mode == "continuous"
    assert r.tc == 65.0
    assert r.grid is not None and len(r.grid.t) == 71
    # settling from the samples: an upper bound within one step of the located time
    t6 = r.settling[1e-6]
    assert t6 is not None
    t_s = ptc.Trajectory.settling_time(r, 1e-6)
    assert t_s is not None and t6 <= t_s
    k = int(np.searchsorted(r.t, t_s))
    assert k == 0 or r.t[k - 1] < t6 + 1e-12
    t5 = r.settling_time(1e-5)  # not requested: from the samples
    assert t5 is not None and r.settling[1e-3] is not None and r.settling[1e-3] <= t5 <= t6 + 1.0
    assert "SimulationResult" in repr(r)


def test_method_selects_the_integrator_pair() -> None:
    # Both pairs settle Ex:Linear at the same time; DOP853 with fewer
    # evaluations at rtol 1e-10, where "auto" (the default) is DOP853.
    runs = {
        m: ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0, method=m)
        for m in ("dopri5", "dop853", "auto")
    }
    t5, t8 = runs["dopri5"].settling[1e-6], runs["dop853"].settling[1e-6]
    assert t5 is not None and t8 is not None
    assert abs(t5 - t8) <= 1e-10 * t5
    assert runs["dop853"].stats["rhs_evals"] < runs["dopri5"].stats["rhs_evals"]
    assert runs["auto"].settling == runs["dop853"].settling
    assert runs["auto"].stats == runs["dop853"].stats
    rodas = ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0, method="rodas")
    assert rodas.settling[1e-6] is not None
    assert abs(rodas.settling[1e-6] - t8) <= 1e-10 * t8
    default = ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0)
    assert default.stats == runs["auto"].stats
    # Looser than 1e-7: "auto" is Dormand-Prince 5(4).
    loose = {
        m: ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0, rtol=1e-6, atol=1e-8, method=m)
        for m in ("dopri5", "auto")
    }
    assert loose["auto"].stats == loose["dopri5"].stats
    with pytest.raises(ValueError, match="method"):
        ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0, method="rk4")


def test_settle_eps_is_configurable() -> None:
    r = ptc.simulate(examples.linear(), LINEAR_X0[0], 11.0, settle_eps=(1e-2, 1e-4, 1e-8))
    assert set(r.settling) == {1e-2, 1e-4, 1e-8}
    a, b, c = (r.settling[e] for e in (1e-2, 1e-4, 1e-8))
    assert a is not None and b is not None and c is not None and a <= b <= c <= 10.0
    r1 = ptc.simulate(examples.linear(), LINEAR_X0[0], 11.0, settle_eps=1e-3)
    assert list(r1.settling) == [1e-3]


def test_sampled_mode() -> None:
    x0 = BASIN_X0[0]
    r = ptc.simulate(examples.basin(), x0, 70.0, mode="sampled", h=1e-3)
    assert r.sim_mode == "sampled"
    assert set(r.mode) == {"sampled"}
    # sampled at h up to t_end, unless reported diverged first (the ZOH loop
    # of Ex:Basin1 at h = 1e-3 blows up near Tc as kappa h grows; the
    # simulator stops there: test_divergence.py)
    assert r.stats["samples"] >= 70_000 - 1 or r.diverged
    assert r.stats["samples"] >= 60_000
    assert np.allclose(np.diff(r.t[:100]), 1e-3)
    ts = r.settling_time(1e-3)
    assert ts is not None and ts < 65.0
    # saturation and noise are accepted and bound u
    rs = ptc.simulate(examples.basin(), x0, 20.0, mode="sampled", h=1e-2, u_sat=5.0, noise=(1e-6, 3))
    assert np.max(np.abs(rs.u)) <= 5.0 + 1e-12


def test_sampled_mode_close_to_continuous_early_on() -> None:
    x0 = LINEAR_X0[0]
    c = ptc.simulate(examples.linear(), x0, 2.0, grid_dt=0.5)
    s = ptc.simulate(examples.linear(), x0, 2.0, mode="sampled", h=1e-4)
    assert c.grid is not None
    i = int(np.argmin(np.abs(s.t - 2.0)))
    assert np.linalg.norm(s.x[i] - c.grid.x[-1]) <= 1e-2 * np.linalg.norm(c.grid.x[-1])


# --- disturbances -----------------------------------------------------------


def test_callable_disturbance_equals_the_builtin_sine() -> None:
    x0 = POLYAKOV_X0[1]
    builtin = ptc.simulate(examples.polyakov(), x0, 12.0, disturbance=ptc.disturbance.sine(1.0, 5.0))
    calls = 0

    def sine(t: float) -> float:
        nonlocal calls
        calls += 1
        return math.sin(2.0 * math.pi * t / 5.0)

    py = ptc.simulate(examples.polyakov(), x0, 12.0, disturbance=sine)
    assert calls > 0
    assert len(py.t) == len(builtin.t)
    np.testing.assert_allclose(py.t, builtin.t, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(py.x, builtin.x, rtol=1e-9, atol=1e-12)
    assert py.settling == pytest.approx(builtin.settling, rel=1e-9)


def test_exceptions_from_a_callable_disturbance_propagate() -> None:
    class Boom(Exception):
        pass

    def bad(t: float) -> float:
        if t > 1.0:
            raise Boom("at t > 1")
        return 0.0

    with pytest.raises(Boom, match="at t > 1"):
        ptc.simulate(examples.linear(), LINEAR_X0[0], 5.0, disturbance=bad)
    with pytest.raises(TypeError):
        ptc.simulate(examples.linear(), LINEAR_X0[0], 5.0, disturbance=lambda t: "x")  # type: ignore[arg-type,return-value]
    # the module still works afterwards
    assert ptc.simulate(examples.linear(), LINEAR_X0[0], 1.0).stats["accepted"] > 0


def test_builtin_disturbances_values_repr_pickle() -> None:
    ds = [
        ptc.disturbance.zero(),
        ptc.disturbance.sine(1.0, 5.0),
        ptc.disturbance.sine(2.0, 3.0, phase=0.5),
        ptc.disturbance.constant(-0.25),
        ptc.disturbance.random(1.5, 0.1, 42),
    ]
    for d in ds:
        e = pickle.loads(pickle.dumps(d))
        assert e == d and hash(e) == hash(d)
        assert repr(e) == repr(d) and repr(d).startswith("ptc.disturbance.")
        assert eval(repr(d), {"ptc": ptc}) == d
        for t in (0.0, 0.3, 1.7, 12.5):
            assert e(t) == d(t)
            assert abs(d(t)) <= d.bound + 1e-15
    assert ds[0](3.0) == 0.0
    assert ds[1](1.25) == pytest.approx(1.0, abs=1e-15)
    assert ds[2](0.7) == pytest.approx(2.0 * math.sin(2 * math.pi * 0.7 / 3.0 + 0.5), abs=1e-15)
    assert ds[3](9.0) == -0.25
    assert ds[4](3.3) == ds[4](3.3) and ds[4] != ptc.disturbance.random(1.5, 0.1, 43)
    with pytest.raises(ValueError):
        ptc.disturbance.sine(1.0, 0.0)
    with pytest.raises(ValueError):
        ptc.disturbance.random(1.0, -1.0, 1)


# --- errors -----------------------------------------------------------------


def test_errors() -> None:
    c = examples.linear()
    with pytest.raises(ValueError, match="x0"):
        ptc.simulate(c, [1.0, 2.0], 5.0)
    with pytest.raises(ValueError, match="x0"):
        ptc.simulate(c, np.ones((2, 3)), 5.0)
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(ValueError, match="x0"):
            ptc.simulate(c, [1.0, bad, 0.0], 5.0)
    with pytest.raises(ValueError, match="rtol"):
        ptc.simulate(c, np.ones(3), 5.0, rtol=-1.0)
    with pytest.raises(ValueError, match="t_end"):
        ptc.simulate(c, np.ones(3), -5.0)
    with pytest.raises(ValueError, match="origin_cutoff"):
        ptc.simulate(c, np.ones(3), 5.0, origin_cutoff=0.0)
    with pytest.raises(ValueError, match="settle_eps"):
        ptc.simulate(c, np.ones(3), 5.0, settle_eps=[0.0])
    with pytest.raises(ValueError, match="h"):
        ptc.simulate(c, np.ones(3), 5.0, mode="sampled")
    with pytest.raises(ValueError, match="sampling period"):
        ptc.simulate(c, np.ones(3), 5.0, mode="sampled", h=0.0)
    with pytest.raises(ValueError, match="sampled"):
        ptc.simulate(c, np.ones(3), 5.0, h=0.1)
    with pytest.raises(ValueError, match="mode"):
        ptc.simulate(c, np.ones(3), 5.0, mode="euler")
    with pytest.raises(TypeError, match="controller"):
        ptc.simulate(ptc.LinearLaw([1.0, 2.0]), np.ones(2), 5.0)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="disturbance"):
        ptc.simulate(c, np.ones(3), 5.0, disturbance=3.0)  # type: ignore[arg-type]


# --- sweep ------------------------------------------------------------------


def test_sweep_equals_a_loop_of_simulate() -> None:
    ctrl = examples.basin()
    x0s = np.array(BASIN_X0 + [np.array([1.0, -1.0, 2.0])])
    s = ptc.sweep(ctrl, x0s, 70.0, eps=1e-6, ubst=65.0, threads=2, origin_cutoff=1e-12)
    loop = [
        ptc.simulate(ctrl, x0, 70.0, rtol=1e-8, atol=1e-10, origin_cutoff=1e-12, settle_eps=[1e-6]).settling[1e-6]
        for x0 in x0s
    ]
    assert s.x0.shape == (4, 3) and s.settle.shape == (4,)
    np.testing.assert_array_equal(s.x0, x0s)
    ref = np.array([np.nan if t is None else t for t in loop])
    np.testing.assert_allclose(s.settle, ref, rtol=1e-12, atol=0.0)
    assert s.max_settle == pytest.approx(float(np.nanmax(ref)), rel=1e-12)
    assert s.argmax is not None
    np.testing.assert_array_equal(s.argmax, x0s[int(np.nanargmax(ref))])
    assert s.slack == pytest.approx(65.0 - float(np.nanmax(ref)))
    assert s.slack is not None and s.slack > 0
    assert s.unsettled == 0 and s.failures == []
    assert s.rhs_evals > 0 and "SweepResult" in repr(s)


def test_sweep_counts_every_failed_run() -> None:
    # States near 1e150 make every run of Ex:Polyakov fail at t = 0.
    rng = np.random.default_rng(1)
    x0s = rng.uniform(1e150, 1e151, size=(64, 2))
    for threads in (None, 2):
        s = ptc.sweep(examples.polyakov(), x0s, 20.0, threads=threads)
        assert s.n_failed == 64
        assert len(s.failures) == 64
        assert np.all(np.isnan(s.settle)) and s.max_settle is None
        assert "failures=64" in repr(s)


def test_sweep_caps_the_thread_count_with_a_note() -> None:
    x0s = np.array(LINEAR_X0)
    s = ptc.sweep(examples.linear(), x0s, 11.0, threads=100_000)
    assert s.note is not None and "capped to" in s.note
    plain = ptc.sweep(examples.linear(), x0s, 11.0, threads=1)
    assert plain.note is None
    np.testing.assert_array_equal(s.settle, plain.settle)


def test_sweep_threads_zero_means_all_cores_as_the_cli() -> None:
    # `threads=0` runs on all cores, as `threads=None` and `ptc sweep --threads 0` do.
    x0s = np.array(LINEAR_X0)
    zero = ptc.sweep(examples.linear(), x0s, 11.0, threads=0)
    plain = ptc.sweep(examples.linear(), x0s, 11.0)
    assert zero.note is None
    np.testing.assert_array_equal(zero.settle, plain.settle)


def test_sweep_unsettled_is_nan_and_one_thread_equals_default() -> None:
    ctrl = examples.linear()
    x0s = np.array(LINEAR_X0)
    short = ptc.sweep(ctrl, x0s, 5.0)
    assert short.unsettled == 3 and np.all(np.isnan(short.settle)) and short.max_settle is None
    a = ptc.sweep(ctrl, x0s, 11.0, threads=1)
    b = ptc.sweep(ctrl, x0s, 11.0)
    np.testing.assert_array_equal(a.settle, b.settle)


def test_sweep_with_a_python_disturbance_runs_serially_and_agrees() -> None:
    ctrl = examples.polyakov()
    x0s = np.array(POLYAKOV_X0)
    native = ptc.sweep(ctrl, x0s, 12.0, disturbance=ptc.disturbance.sine(1.0, 5.0))
    py = ptc.sweep(ctrl, x0s, 12.0, disturbance=lambda t: math.sin(2 * math.pi * t / 5.0))
    np.testing.assert_allclose(py.settle, native.settle, rtol=1e-9)
    assert native.max_settle is not None and native.max_settle < 10.0

    def bad(t: float) -> float:
        raise KeyError("nope")

    with pytest.raises(KeyError):
        ptc.sweep(ctrl, x0s, 12.0, disturbance=bad)


def test_sweep_errors() -> None:
    with pytest.raises(ValueError, match="x0s"):
        ptc.sweep(examples.linear(), np.ones((2, 2)), 5.0)
    with pytest.raises(ValueError, match="x0s"):
        ptc.sweep(examples.linear(), [[1.0, math.nan, 0.0]], 5.0)


# --- plot and pandas (optional) -------------------------------------------


def test_plot() -> None:
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.pyplot as plt

    r = ptc.simulate(examples.basin(), BASIN_X0[0], 70.0, origin_cutoff=1e-12)
    fig = r.plot(title="Ex:Basin1")
    axes = fig.get_axes()
    assert len(axes) == 4
    assert axes[-1].get_yscale() == "symlog"
    assert any(abs(line.get_xdata()[0] - 65.0) < 1e-12 for line in axes[0].get_lines()[1:])
    plt.close(fig)


def test_to_pandas() -> None:
    pd = pytest.importorskip("pandas")
    r = ptc.simulate(examples.linear(), LINEAR_X0[0], 11.0)
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["time", "x1", "x2", "x3", "u", "delta", "kappa", "tau", "phase", "mode"]
    assert len(df) == len(r.t)
    np.testing.assert_array_equal(df["x2"].to_numpy(), r.x[:, 1])
    np.testing.assert_array_equal(df["time"].to_numpy(), r.time)


def test_delta_is_recorded() -> None:
    """delta(t) at the recorded times: the disturbance the run applied, for a
    built-in one and for a Python callable; read-only, on the grid too."""
    dist = ptc.disturbance.sine(1.0, 5.0)
    r = ptc.simulate(examples.polyakov(), [1.0, 1.0], 3.0, disturbance=dist, grid_dt=0.1)
    np.testing.assert_array_equal(r.delta, [dist(t) for t in r.t])
    np.testing.assert_allclose(r.delta, np.sin(2 * np.pi * r.t / 5.0), rtol=0, atol=1e-15)
    assert not r.delta.flags.writeable
    assert r.grid is not None
    np.testing.assert_array_equal(r.grid.delta, [dist(t) for t in r.grid.t])
    np.testing.assert_array_equal(r.inputs[1], r.delta)
    calls = ptc.simulate(examples.polyakov(), [1.0, 1.0], 1.0, disturbance=lambda t: 0.5 * t)
    np.testing.assert_array_equal(calls.delta, 0.5 * calls.t)


def test_time_response_shapes() -> None:
    # python-control's TimeResponseData layout: one row per signal.
    r = ptc.simulate(examples.linear(), LINEAR_X0[0], 11.0, grid_dt=0.5)
    m, n = len(r), r.n
    assert r.time is r.t and r.time.shape == (m,)
    assert r.states.shape == (n, m) and r.inputs.shape == (2, m)
    assert r.outputs.shape == (n + 1, m)
    np.testing.assert_array_equal(r.states, r.x.T)
    np.testing.assert_array_equal(r.inputs[0], r.u)
    np.testing.assert_array_equal(r.inputs[1], 0.0)  # no disturbance
    np.testing.assert_array_equal(r.outputs[:n], r.x.T)
    np.testing.assert_array_equal(r.outputs[n], r.u)
    # The views share the recorded samples; outputs is a copy.
    assert np.shares_memory(r.states, r.x) and not np.shares_memory(r.inputs, r.u)
    assert not np.shares_memory(r.outputs, r.x)
    g = r.grid
    assert g is not None
    assert g.states.shape == (n, len(g)) and g.outputs.shape == (n + 1, len(g))
    np.testing.assert_array_equal(g.time, g.t)
