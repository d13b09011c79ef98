"""Sampled mode's divergence outcome: a diverging sampled loop is stopped and
reported as ``result.divergence`` (a ``ptc.Divergence``), not raised and not
recorded as overflowed states; ``divergence_bound`` and its validation."""

from __future__ import annotations

import dataclasses
import math
import pickle
from collections.abc import Callable

import numpy as np
import pytest

import ptc
from ptc import examples

BASIN_X0 = np.array([math.pi / 2, 5.0, 0.0])
POLYAKOV_X0 = np.array([10.0, 10.0])
H = 1e-3


def sampled(
    ctrl: ptc.PredefinedTimeController | ptc.AutonomousController,
    x0: np.ndarray,
    t_end: float,
    disturbance: ptc.Disturbance | Callable[[float], float] | None = None,
    divergence_bound: float | None = None,
) -> ptc.SimulationResult:
    return ptc.simulate(
        ctrl, x0, t_end, disturbance, mode="sampled", h=H, divergence_bound=divergence_bound
    )


def check_stopped_at(r: ptc.SimulationResult) -> ptc.Divergence:
    """What holds for every diverged run: the record ends at or before the
    divergence, holds only finite states within the bound, and the message
    is in the notes, the str and the repr."""
    d = r.divergence
    assert d is not None and r.diverged
    assert len(r.t) > 0 and float(r.t[-1]) <= d.t
    assert np.all(np.isfinite(r.x)) and float(np.max(np.abs(r.x))) <= d.bound
    np.testing.assert_array_equal(r.x_end, r.x[-1])
    assert d.x.shape == (r.n,) and d.h == H
    assert d.max_kappa == r.max_kappa and d.kappa == float(r.kappa[-1])
    with np.errstate(over="ignore"):  # ||x||^2 of states near 1e270 (infinite bound)
        norms = np.linalg.norm(r.x, axis=1)
    assert d.t_min <= float(r.t[-1]) and d.min_norm == pytest.approx(float(np.min(norms)), rel=1e-12)
    assert d.message.startswith("the sampled loop diverged at t = ")
    assert d.message in r.notes and str(d) == d.message
    assert d.message in repr(r)
    return d


def test_a_converging_sampled_run_has_no_divergence() -> None:
    # Ex:Basin1 at h = 1e-3 settles long before it blows up near Tc = 65
    r = sampled(examples.basin(), BASIN_X0, 60.0)
    assert r.divergence is None and not r.diverged
    assert r.stats["samples"] == 60_001 and float(r.t[-1]) == 60.0
    ts = r.settling_time(1e-6)
    assert ts is not None and ts < 60.0
    assert "divergence" not in repr(r) and not any("diverged" in n for n in r.notes)
    # continuous runs never have one
    c = ptc.simulate(examples.basin(), BASIN_X0, 70.0, origin_cutoff=1e-12)
    assert c.divergence is None and not c.diverged


def test_autonomous_polyakov_from_10_diverges_within_milliseconds() -> None:
    # w_L's gain grows with |x|: sampled at h = 1e-3 from (10, 10) the ZOH
    # loop is unstable from the first sample
    r = sampled(examples.polyakov_autonomous(), POLYAKOV_X0, 1.0)
    d = check_stopped_at(r)
    assert d.t == pytest.approx(3e-3, abs=1e-12)
    assert d.reason == "beyond_bound" and d.component == 0
    assert d.bound == 1e12 * 10.0  # the default: 1e12 * max(1, |x0|inf)
    assert abs(d.x[d.component]) > d.bound
    assert len(r.t) == 3 and float(r.t[-1]) == pytest.approx(d.t - H)
    assert d.t_min == 0.0 and d.min_norm == pytest.approx(math.hypot(10.0, 10.0))
    assert r.settling == {1e-3: None, 1e-6: None}


def test_with_a_disturbance_the_integrated_loop_is_stopped_the_same_way() -> None:
    # a disturbance: Dormand-Prince between samples instead of the exact
    # step; a Python callable: the run holds the GIL
    x0 = POLYAKOV_X0
    ref = sampled(examples.polyakov_autonomous(), x0, 1.0).divergence
    for dist in (ptc.disturbance.sine(1.0, 5.0), lambda t: math.sin(2 * math.pi * t / 5.0)):
        r = sampled(examples.polyakov_autonomous(), x0, 1.0, disturbance=dist)
        d = check_stopped_at(r)
        assert ref is not None and d.t == ref.t and d.reason == ref.reason and d.component == 0


def test_redesigned_basin1_stops_near_tc() -> None:
    # kappa h grows towards Tc = 65: the ZOH loop blows up at t ~ 64.93
    r = sampled(examples.basin(), BASIN_X0, 70.0)
    d = check_stopped_at(r)
    assert d.t == pytest.approx(64.93, abs=0.01)
    assert d.reason == "beyond_bound" and d.component == 2
    assert d.bound == 1e12 * 5.0
    assert abs(d.x[2]) > d.bound and np.all(np.isfinite(d.x))
    assert float(r.t[-1]) == pytest.approx(d.t - H, abs=1e-9)
    assert r.stats["samples"] == len(r.t) < 70_000
    assert 1.0 < d.kappa <= d.max_kappa and d.t_min < d.t
    # the settling reached before the blow-up is kept
    t6 = r.settling[1e-6]
    assert t6 is not None and t6 < d.t_min < d.t


def test_a_user_bound_triggers_earlier() -> None:
    default = sampled(examples.basin(), BASIN_X0, 70.0).divergence
    r = sampled(examples.basin(), BASIN_X0, 70.0, divergence_bound=100.0)
    d = check_stopped_at(r)
    assert default is not None and d.t < default.t
    assert d.bound == 100.0 and d.reason == "beyond_bound"
    assert d.component is not None and abs(d.x[d.component]) > 100.0
    assert float(np.max(np.abs(r.x))) <= 100.0
    # the default-bound run's record up to there is the same
    k = len(r.t)
    full = sampled(examples.basin(), BASIN_X0, 70.0)
    np.testing.assert_array_equal(r.x, full.x[:k])


def test_an_infinite_bound_leaves_the_control_overflow_check() -> None:
    r = sampled(examples.basin(), BASIN_X0, 70.0, divergence_bound=math.inf)
    d = check_stopped_at(r)
    assert d.reason == "control_overflow" and d.component is None
    assert d.bound == math.inf
    # the overflowing sample is recorded (its state is finite), its u at the float limit
    assert float(r.t[-1]) == d.t and abs(d.u) == np.finfo(np.float64).max
    np.testing.assert_array_equal(d.x, r.x[-1])


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, -math.inf])
def test_invalid_bounds_raise(bad: float) -> None:
    with pytest.raises(ValueError, match="divergence_bound"):
        sampled(examples.basin(), BASIN_X0, 1.0, divergence_bound=bad)


def test_bound_errors_x0_beyond_and_continuous_mode() -> None:
    with pytest.raises(ValueError, match="x0 is beyond divergence_bound"):
        sampled(examples.basin(), BASIN_X0, 1.0, divergence_bound=2.0)
    # like h, noise and u_sat, a sampled-only option
    with pytest.raises(ValueError, match="divergence_bound apply to mode=\"sampled\" only"):
        ptc.simulate(examples.basin(), BASIN_X0, 1.0, divergence_bound=1e3)


def test_divergence_is_a_frozen_picklable_value() -> None:
    assert "Divergence" in ptc.__all__ and ptc.Divergence is ptc.divergence.Divergence
    r = sampled(examples.polyakov_autonomous(), POLYAKOV_X0, 1.0)
    d = r.divergence
    assert d is not None
    assert [f.name for f in dataclasses.fields(d)] == [
        "t", "reason", "component", "x", "u", "bound", "kappa", "max_kappa", "h",
        "min_norm", "t_min", "message",
    ]
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.t = 0.0  # type: ignore[misc]
    with pytest.raises(ValueError):
        d.x[0] = 0.0
    with pytest.raises(TypeError):
        hash(d)
    e = pickle.loads(pickle.dumps(d))
    assert e == d and e is not d and not e.x.flags.writeable
    assert d != dataclasses.replace(d, t=d.t + 1.0) and d != d.message
    # NaN fields compare equal to themselves
    nan = dataclasses.replace(d, reason="non_finite_state", x=np.array([math.nan, 1.0]), u=math.nan)
    assert nan == pickle.loads(pickle.dumps(nan))
    # the whole result pickles, divergence and all
    r2 = pickle.loads(pickle.dumps(r))
    assert r2.divergence == d and r2.diverged
    np.testing.assert_array_equal(r2.x, r.x)
    assert repr(r2) == repr(r)


def test_an_infinite_bound_with_a_disturbance_reports_the_overflow() -> None:
    # Ex:Linear at h = 0.5 under a sine: the state grows to the float limit,
    # where the integration between samples overflows; reported, not raised.
    r = ptc.simulate(
        examples.linear(),
        [1.0, 1.0, 1.0],
        1e6,
        disturbance=ptc.disturbance.sine(1.0, 5.0),
        mode="sampled",
        h=0.5,
        divergence_bound=math.inf,
    )
    d = r.divergence
    assert d is not None and d.reason == "state_overflow" and d.component is not None
    assert 300.0 < d.t < 400.0 and d.bound == math.inf
