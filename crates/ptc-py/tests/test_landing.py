"""``landing=`` of ``ptc.simulate`` and ``ptc.sweep``: the implicit
discretization's landing (docs/method.md section 7.8, "The landing") is on
by default and takes Ex:Linear to the origin before ``Tc``; ``landing=False``
leaves the last samples to the law; the argument is a bool, for the implicit
discretization only, and its errors name it."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import ptc
from ptc import examples, plants

H = 1e-3
TC = 10.0
X0 = np.array([5e4, 5e4, 5e4])
IMPLICIT: dict[str, Any] = dict(mode="sampled", h=H, discretization="implicit")


def _residual(r: Any) -> float:
    """``sup ||x||_inf`` over the samples in ``[Tc + 0.1, Tc + 2]``."""
    return float(np.abs(r.x[r.t >= TC + 0.1 - 1e-9]).max())


def test_the_landing_decides_ex_linears_residual() -> None:
    # With the landing the deadbeat row puts the state on the origin at
    # Tc - h, to the rounding of its n steps: below 1e-12. Without it the
    # law's roots clear Lemma 2's margin by 0.5 only, so the state one period
    # before Tc is O(sqrt(h) |x0|) and w_L removes it slowly: a residual
    # O(h**1.5 |x0|), about 3e-3 here (docs/sampled.md), above 1e-6.
    ctrl = examples.linear()
    on = ptc.simulate(ctrl, X0, TC + 2.0, **IMPLICIT)
    off = ptc.simulate(ctrl, X0, TC + 2.0, **IMPLICIT, landing=False)
    assert not on.diverged and not off.diverged
    assert _residual(on) < 1e-12
    assert 1e-6 < _residual(off) < 1e-1
    # The default is the landing on, bit for bit.
    same = ptc.simulate(ctrl, X0, TC + 2.0, **IMPLICIT, landing=True)
    assert np.array_equal(on.x, same.x) and np.array_equal(on.u, same.u)
    # NumPy's bool is a bool.
    alt = ptc.simulate(ctrl, X0, TC + 2.0, **IMPLICIT, landing=np.False_)  # type: ignore[arg-type]
    assert np.array_equal(alt.x, off.x)


def test_a_sweep_takes_the_landing_switch() -> None:
    # The final states of the sweep are the runs' (same thresholds as
    # above, at t = Tc + 2): the landing's on the origin to rounding, the
    # law's still O(h**1.5 |x0|) after w_L's decay over 2 s (its slowest
    # root is -1, a factor e**-2 at most).
    ctrl = examples.linear()
    x0s = np.array([X0, 0.5 * X0])
    kw: dict[str, Any] = dict(eps=1e-6, threads=2, **IMPLICIT)
    on = ptc.sweep(ctrl, x0s, TC + 2.0, **kw)
    off = ptc.sweep(ctrl, x0s, TC + 2.0, **kw, landing=False)
    assert on.n_failed == 0 and off.n_failed == 0
    assert np.all(on.final_norm < 1e-12), on.final_norm
    assert np.all(off.final_norm > 1e-6), off.final_norm
    single = ptc.simulate(ctrl, X0, TC + 2.0, **IMPLICIT, landing=False)
    assert off.final_norm[0] == pytest.approx(np.linalg.norm(single.x[-1]), rel=1e-12)


MESSAGE = r"^argument `landing`: landing = False applies to the implicit discretization only"


def test_landing_off_needs_the_implicit_discretization() -> None:
    ctrl = examples.linear()
    x0 = np.array([1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.simulate(ctrl, x0, 1.0, landing=False)
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.simulate(ctrl, x0, 1.0, mode="sampled", h=H, landing=False)
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.simulate(ctrl, x0, 1.0, mode="sampled", h=H, discretization="explicit", landing=False)
    chain = plants.Linear(A=[[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]], B=[0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.simulate(ctrl, x0, 1.0, mode="sampled", h=H, plant=chain, landing=False)
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.sweep(ctrl, [x0], 1.0, landing=False)
    with pytest.raises(ValueError, match=MESSAGE):
        ptc.sweep(ctrl, [x0], 1.0, mode="sampled", h=H, landing=False)
    # The explicit loop with the landing on (the default) is unchanged.
    a = ptc.simulate(ctrl, x0, 1.0, mode="sampled", h=H)
    b = ptc.simulate(ctrl, x0, 1.0, mode="sampled", h=H, landing=True)
    assert np.array_equal(a.x, b.x)


@pytest.mark.parametrize("bad", [1, 0, "no", None, 1.0, [True]])
def test_landing_must_be_a_bool(bad: Any) -> None:
    ctrl = examples.linear()
    x0 = np.array([1.0, 1.0, 1.0])
    expect = rf"^argument `landing`: expected a bool, got {type(bad).__name__}\b"
    with pytest.raises(TypeError, match=expect):
        ptc.simulate(ctrl, x0, 1.0, **IMPLICIT, landing=bad)
    with pytest.raises(TypeError, match=expect):
        ptc.sweep(ctrl, [x0], 1.0, **IMPLICIT, landing=bad)
