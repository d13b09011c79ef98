"""ptc.design's sampling-aware helpers against closed forms and the sampled simulator."""

from __future__ import annotations

import math

import pytest

import ptc
from ptc import design, examples


def test_critical_period_pd_closed_form() -> None:
    # Double integrator, u = -k1 y1 - k2 y2: Jury gives Delta* = min(2 k2/k1, 2/k2, (k2 - sqrt(k2^2 - 4 k1))/k1).
    for k1, k2 in [(1.0, 3.0), (4.0, 1.0), (2.0, 2.0)]:
        cands = [2 * k2 / k1, 2 / k2]
        if k2 * k2 >= 4 * k1:
            cands.append((k2 - math.sqrt(k2 * k2 - 4 * k1)) / k1)
        assert design.critical_period_linear([-k1, -k2]) == pytest.approx(min(cands), rel=1e-9)


def test_kappa_cap_and_errors() -> None:
    assert design.kappa_cap(0.5, 1e-3, 0.5) == pytest.approx(250.0)
    with pytest.raises(ValueError, match="safety"):
        design.kappa_cap(0.5, 1e-3, 1.5)
    with pytest.raises(ValueError, match="g"):
        design.critical_period_linear([1.0, -1.0])
    with pytest.raises(ValueError, match="example"):
        design.sampled("nope", 1e-3)  # type: ignore[arg-type]


def test_capped_basin_does_not_diverge() -> None:
    h = 1e-3
    d = design.sampled("basin", h, ball=1e-2)
    assert d["capped"] and not d["proved"] and d["within_window"]
    assert d["delta"] == pytest.approx(d["kappa_cap"] * h)
    base = examples.basin()
    gain = ptc.TimeBaseGenerator(65.0, 1.0, base.gain.eta, kappa_max=d["kappa_cap"])
    ctrl = ptc.PredefinedTimeController(gain, base.law, base.post_law)
    r = ptc.simulate(ctrl, examples.BASIN_X0[0], t_end=65.0, mode="sampled", h=h)
    assert not r.diverged
    window = (r.t >= d["time_to_ball"]) & (r.t < 65.0)
    assert window.any() and float(abs(r.x[window]).max()) <= 1e-2


def test_any_controller_and_initial_radius() -> None:
    # A controller built in Python with a native law gives the example's design.
    h = 1e-3
    base = examples.linear()
    ctrl = ptc.PredefinedTimeController(base.gain, base.law, base.post_law)
    mine = design.sampled(ctrl, h, ball=1e-2)
    named = design.sampled("linear", h, ball=1e-2)
    assert mine == named and mine["proved"] and mine["radius_at_cap"] is None
    # From Ex:Linear's first initial state the guarantee's radius covers the run.
    d = design.sampled(ctrl, h, ball=1e-2, initial_radius=50.0)
    assert d["radius_at_cap"] is not None and d["radius_at_cap"] <= d["radius"]
    # Ex:Polyakov from (100, 100): the explicit loop diverges before any cap.
    with pytest.raises(ValueError, match="initial_radius"):
        design.sampled("polyakov", h, ball=1e-2, disturbance=1.0, initial_radius=100.0)
    # No gain to cap: an autonomous controller is not accepted.
    with pytest.raises(TypeError, match="PredefinedTimeController"):
        design.sampled(ptc.AutonomousController(base.post_law), h)  # type: ignore[arg-type]
