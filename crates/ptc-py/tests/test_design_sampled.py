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
