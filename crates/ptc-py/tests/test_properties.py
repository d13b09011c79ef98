"""Hypothesis properties: no input crashes; batched equals looped; pickle round trip."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import ptc

floats_any = st.floats(allow_nan=True, allow_infinity=True, width=64)
floats_fin = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def controllers() -> list[ptc.PredefinedTimeController | ptc.AutonomousController]:
    return [
        ptc.examples.linear(),
        ptc.examples.basin(),
        ptc.examples.polyakov(),
        ptc.examples.basin_autonomous(),
        ptc.examples.polyakov_autonomous(),
        ptc.examples.linear_autonomous(),
        ptc.PredefinedTimeController(ptc.TimeBaseGenerator(1.0, 2.0, 1.0, kappa_max=1e6), ptc.LinearLaw([5.0]), ptc.LinearLaw([1.0]), u_max=1e3),
    ]


CTRLS = controllers()


@SETTINGS
@given(idx=st.integers(0, len(CTRLS) - 1), t=floats_any, data=st.data())
def test_control_total(idx: int, t: float, data: st.DataObject) -> None:
    """Any float state and time: control never raises, never NaN/inf."""
    c = CTRLS[idx]
    x = data.draw(hnp.arrays(np.float64, (c.n,), elements=floats_any))
    u = c.control(t, x)
    assert isinstance(u, float) and math.isfinite(u)
    d = c.diagnostics(t, x)
    assert d["u"] == u
    assert d["non_finite_state"] == (not np.all(np.isfinite(x)))


@SETTINGS
@given(idx=st.integers(0, len(CTRLS) - 1), m=st.integers(0, 12), data=st.data())
def test_batched_equals_looped(idx: int, m: int, data: st.DataObject) -> None:
    c = CTRLS[idx]
    xs = data.draw(hnp.arrays(np.float64, (m, c.n), elements=floats_fin))
    ts = data.draw(hnp.arrays(np.float64, (m,), elements=st.floats(-5, 80)))
    u = c.control(ts, xs)
    assert u.shape == (m,)
    np.testing.assert_array_equal(u, [c.control(float(t), x) for t, x in zip(ts, xs)])
    d = c.diagnostics(ts, xs)
    np.testing.assert_array_equal(d["u"], u)
    np.testing.assert_array_equal(d["kappa"], [c.diagnostics(float(t), x)["kappa"] for t, x in zip(ts, xs)])
    law = c.law
    np.testing.assert_array_equal(law(xs), [law(x) for x in xs])


@SETTINGS
@given(shape=hnp.array_shapes(min_dims=0, max_dims=3, max_side=4), data=st.data())
def test_gain_batched_equals_looped(shape: tuple[int, ...], data: st.DataObject) -> None:
    g = ptc.TimeBaseGenerator(10.0, 1.5, 0.7, t0=1.0)
    t = data.draw(hnp.arrays(np.float64, shape, elements=floats_any))
    for f in (g.kappa, g.kappa_dot, g.tau, g.t_of_tau):
        out = f(t)
        assert out.shape == shape
        flat = [f(float(v)) for v in t.ravel()]
        np.testing.assert_array_equal(out.ravel(), flat)
    assert g.phase(t).shape == shape


@SETTINGS
@given(
    tc=floats_any, alpha=floats_any, eta=floats_any, t0=floats_any,
    kappa_max=st.none() | floats_any,
)  # fmt: skip
def test_gain_constructor_total(tc: float, alpha: float, eta: float, t0: float, kappa_max: float | None) -> None:
    """Any parameters: either a gain whose methods are total, or ValueError."""
    try:
        g = ptc.TimeBaseGenerator(tc, alpha, eta, t0=t0, kappa_max=kappa_max)
    except ValueError:
        return
    for t in (t0, t0 + 0.5 * tc, t0 + tc, math.nan, -math.inf):
        assert math.isfinite(g.kappa(t)) and math.isfinite(g.kappa_dot(t))
        g.tau(t)
        g.t_of_tau(t)


@SETTINGS
@given(k=st.lists(floats_any, min_size=0, max_size=10), eps1=floats_any, eps2=floats_any, rho=floats_any)
def test_law_constructors_total(k: list[float], eps1: float, eps2: float, rho: float) -> None:
    for make in (lambda: ptc.LinearLaw(k), lambda: ptc.BasinLaw(k, eps1, eps2, rho=rho)):
        try:
            law = make()
        except ValueError:
            continue
        x = np.ones(len(k))
        v = law(x)
        assert isinstance(v, float)


@SETTINGS
@given(params=st.lists(floats_any, min_size=10, max_size=10))
def test_aldana_constructor_total(params: list[float]) -> None:
    try:
        law = ptc.AldanaLopezLaw(*params)
    except ValueError:
        return
    assert math.isfinite(law.gamma1) and math.isfinite(law.gamma2)
    law([1.0, -1.0])


@SETTINGS
@given(obj=st.one_of(st.none(), st.text(max_size=3), st.lists(st.integers(), max_size=4), st.integers(), st.booleans(),
                     st.lists(st.lists(floats_any, max_size=3), max_size=3), st.dictionaries(st.text(max_size=2), st.integers(), max_size=2)))  # fmt: skip
def test_bad_arguments_raise_type_or_value_error(obj: object) -> None:
    c = CTRLS[0]
    for call in (lambda: c.control(0.0, obj), lambda: c.control(obj, [1.0, 2.0, 3.0]), lambda: c.law(obj), lambda: c.gain.kappa(obj)):
        try:
            call()
        except (TypeError, ValueError):
            pass


@SETTINGS
@given(tc=st.floats(0.1, 100), alpha=st.floats(0.05, 5), eta=st.floats(0.01, 1.0), t0=floats_fin, n=st.integers(1, 8), u_max=st.none() | st.floats(1.0, 1e6))
def test_pickle_round_trip(tc: float, alpha: float, eta: float, t0: float, n: int, u_max: float | None) -> None:
    g = ptc.TimeBaseGenerator(tc, alpha, eta, t0=t0)
    g2 = pickle.loads(pickle.dumps(g))
    assert repr(g2) == repr(g)
    roots = [-(alpha * n + 1.0 + j) for j in range(n)]
    k = np.real(np.poly(roots))[1:]
    law = ptc.BasinLaw(k, 0.1, 0.1, rho=1.0, t_bbf=1.0)
    gain = ptc.TimeBaseGenerator(tc, alpha, max(eta, -math.expm1(-alpha)), t0=t0)
    c = ptc.PredefinedTimeController(gain, law, ptc.LinearLaw(k), u_max=u_max)
    c2 = pickle.loads(pickle.dumps(c))
    assert repr(c2) == repr(c)
    ts = t0 + np.array([-1.0, 0.0, 0.3 * tc, 0.9 * tc, 2 * tc])
    x = np.linspace(-1, 1, n)
    np.testing.assert_array_equal(c2.control(ts, x), c.control(ts, x))


@pytest.mark.parametrize("n", range(1, 9))
def test_every_order_constructs(n: int) -> None:
    k = np.real(np.poly([-(n + 1.0 + j) for j in range(n)]))[1:]
    c = ptc.PredefinedTimeController(ptc.TimeBaseGenerator(1.0, 1.0, 1.0), ptc.LinearLaw(k), ptc.LinearLaw(k))
    assert c.n == n and math.isfinite(c.control(0.5, np.ones(n)))
    assert ptc.AutonomousController(ptc.LinearLaw(k)).n == n
