"""ptc.examples (the paper's configurations) and ptc.design (against numpy)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference as ref

import ptc
from ptc import design, examples


def test_initial_states() -> None:
    np.testing.assert_array_equal(examples.LINEAR_X0, [[50.0] * 3, [500.0] * 3, [50000.0] * 3])
    np.testing.assert_array_equal(examples.BASIN_X0, [[math.pi / 2, 5, 0], [math.pi, 10, 0], [3 * math.pi / 2, 500, -144e3]])
    np.testing.assert_array_equal(examples.POLYAKOV_X0, [[1, 1], [10, 10], [100, 100]])
    assert examples.T_BBF == 578.38 and examples.POLYAKOV_L == 1.0
    with pytest.raises(ValueError):
        examples.LINEAR_X0[0, 0] = 1.0


def test_configurations() -> None:
    lin = examples.linear()
    assert (lin.gain.tc, lin.gain.alpha, lin.gain.eta) == (10.0, 1.0, 1.0)
    np.testing.assert_array_equal(lin.law.k, [21.0, 134.75, 257.25])
    np.testing.assert_array_equal(lin.post_law.k, [6.0, 11.0, 6.0])
    bas = examples.basin()
    assert (bas.gain.tc, bas.gain.alpha) == (65.0, 1.0)
    assert bas.gain.eta == pytest.approx(1 - math.exp(-15.0), rel=1e-15)
    assert bas.law.rho == pytest.approx(578.38 / 15) and bas.law.settling_bound == pytest.approx(15.0)
    pol = examples.polyakov()
    assert pol.gain.eta == pytest.approx(1 - math.exp(-10.0), rel=1e-15) and pol.n == 2
    assert pol.law.l == 1.0 and pol.post_law.l == 1.0
    assert examples.basin_autonomous().law.rho == 1.0
    assert examples.basin_autonomous().law.settling_bound == pytest.approx(578.38)
    assert examples.polyakov_autonomous().law.settling_bound == 10.0
    assert examples.linear_autonomous().n == 3


@pytest.mark.parametrize(
    ("ctrl", "u_ref", "x0"),
    [
        (examples.linear(), ref.controller(10.0, 1.0, 1.0, ref.linear_law([21.0, 134.75, 257.25]), ref.linear_law([6.0, 11.0, 6.0]), 3), examples.LINEAR_X0),
        (examples.basin(), ref.controller(65.0, 1.0, -math.expm1(-15.0), ref.basin_law([3.0, 3.0, 1.0], 3 / 22, 3 / 18, 578.38 / 15), ref.linear_law([6.0, 11.0, 6.0]), 3), examples.BASIN_X0),
    ],
)
def test_control_at_initial_states(ctrl: ptc.PredefinedTimeController, u_ref, x0: np.ndarray) -> None:
    for t in (0.0, 1.0, 0.5 * ctrl.gain.tc, 0.99 * ctrl.gain.tc, ctrl.gain.tc):
        np.testing.assert_allclose(ctrl.control(t, x0), [u_ref(t, x) for x in x0], rtol=1e-9)


def test_redesigned_control_smaller_at_start() -> None:
    # Ex:Basin1: the redesigned control at t0 is smaller than the autonomous law's.
    red = np.abs(examples.basin().control(0.0, examples.BASIN_X0))
    aut = np.abs(examples.basin_autonomous().control(0.0, examples.BASIN_X0))
    assert np.all(red < aut)


def test_design_against_numpy() -> None:
    for alpha, t_f in [(1.0, 15.0), (0.1, 3.0), (2.0, 0.5)]:
        assert design.eta(alpha, t_f) == pytest.approx(1 - math.exp(-alpha * t_f), rel=1e-14)
        tc = 65.0
        e = 1 - math.exp(-alpha * t_f)
        gb = design.gain_bound(tc, alpha, t_f)
        assert gb is not None and gb == pytest.approx(math.expm1(alpha * t_f) / (alpha * tc), rel=1e-12)
        t_hat = 0.4 * t_f
        lu = design.least_ubst(tc, alpha, t_f, t_hat)
        assert lu == pytest.approx((tc / e) * (1 - math.exp(-alpha * t_hat)), rel=1e-12)
        assert design.slack(tc, alpha, t_f, t_hat) == pytest.approx(tc - lu, rel=1e-12)
    assert design.eta(1.0, math.inf) == 1.0
    assert design.gain_bound(10.0, 1.0, math.inf) is None
    a = design.alpha_for_gain_budget(10.0, 10.0, 100.0)
    assert math.expm1(a * 10.0) / (a * 10.0) == pytest.approx(100.0, rel=1e-8)
    a = design.alpha_for_slack(10.0, 10.0, 4.0, 0.5)
    assert 10.0 - (10.0 / -math.expm1(-a * 10.0)) * -math.expm1(-a * 4.0) == pytest.approx(0.5, rel=1e-8)
    # The gain-bound / slack trade-off (Remark 3): both monotone in alpha.
    alphas = np.linspace(0.05, 3.0, 20)
    bounds = [design.gain_bound(10.0, x, 10.0) for x in alphas]
    slacks = [design.slack(10.0, x, 10.0, 4.0) for x in alphas]
    assert np.all(np.diff(bounds) > 0) and np.all(np.diff(slacks) < 0)


def test_design_errors() -> None:
    with pytest.raises(ValueError, match=r"^parameter `alpha` must be > 0$"):
        design.eta(0.0, 1.0)
    with pytest.raises(ValueError, match=r"^parameter `t_f` must be > 0$"):
        design.eta(1.0, -1.0)
    with pytest.raises(ValueError, match=r"^parameter `t_hat` must lie in \(0, t_f\]$"):
        design.least_ubst(10.0, 1.0, 1.0, 2.0)
    with pytest.raises(ValueError, match=r"^target `budget` is infeasible"):
        design.alpha_for_gain_budget(10.0, 10.0, 0.5)
    with pytest.raises(ValueError, match=r"^target `target` is infeasible"):
        design.alpha_for_slack(10.0, 10.0, 9.99, 5.0)
    with pytest.raises(TypeError):
        design.eta("1", 1.0)  # type: ignore[arg-type]


def test_package_surface() -> None:
    assert ptc.__version__ == ptc._ptc.__version__ and ptc.__version__.count(".") == 2
    for name in ptc.__all__:
        obj = getattr(ptc, name)
        if callable(obj):
            assert obj.__doc__, name
    for mod in (design, examples):
        for name in mod.__all__:
            assert getattr(mod, name) is not None


def test_design_subnormal_inputs_are_valid_or_named() -> None:
    # Subnormal alpha * t_f: a named ValueError, never -inf, inf or 0.0.
    for call in (
        lambda: design.slack(65.0, 5e-324, 15.0, 10.0),
        lambda: design.least_ubst(65.0, 5e-324, 15.0, 10.0),
        lambda: design.eta(1e-300, 1e-300),
    ):
        with pytest.raises(ValueError, match="alpha"):
            call()
    with pytest.raises(ValueError, match="budget"):
        design.alpha_for_gain_budget(65.0, 5e-324, 5.0)


def test_alpha_comes_with_its_eta() -> None:
    # for_gain_budget / for_slack: the alpha of alpha_for_* together with
    # eta = 1 - exp(-alpha t_f) and the gain bound (exp(alpha t_f) - 1)/(alpha tc)
    # at that alpha, computed here with math (to rounding: 1e-14 relative).
    tc, t_f = 65.0, 15.0
    c = design.for_gain_budget(tc, t_f, 50.0)
    assert c.alpha == design.alpha_for_gain_budget(tc, t_f, 50.0)
    assert c.eta == pytest.approx(-math.expm1(-c.alpha * t_f), rel=1e-14)
    assert c.gain_bound is not None
    assert c.gain_bound == pytest.approx(math.expm1(c.alpha * t_f) / (c.alpha * tc), rel=1e-14)
    assert c.gain_bound == pytest.approx(50.0, rel=1e-8)
    # The pair builds the gain whose own bound is the budget.
    g = ptc.TimeBaseGenerator(tc, c.alpha, c.eta)
    assert g.bound == pytest.approx(50.0, rel=1e-8)
    s = design.for_slack(tc, t_f, 6.0, 1.0)
    assert s.alpha == design.alpha_for_slack(tc, t_f, 6.0, 1.0)
    assert s.eta == pytest.approx(-math.expm1(-s.alpha * t_f), rel=1e-14)
    assert tc - (tc / s.eta) * -math.expm1(-s.alpha * 6.0) == pytest.approx(1.0, rel=1e-8)
    assert tuple(s) == (s.alpha, s.eta, s.gain_bound)
    with pytest.raises(ValueError, match="budget"):
        design.for_gain_budget(10.0, 10.0, 0.5)
    with pytest.raises(ValueError, match="target"):
        design.for_slack(10.0, 10.0, 9.99, 5.0)
