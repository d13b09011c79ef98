"""ptc.control: the python-control interop (nlsys, controller_io, capped)."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

ct = pytest.importorskip("control")

import ptc  # noqa: E402
import ptc.control as pcc  # noqa: E402


def _grid_around(t_end: float, t_cross: float, half: float = 0.01, step: float = 1e-5) -> np.ndarray:
    """A time grid, coarse (0.05) except ``1e-5``-fine around ``t_cross``."""
    coarse = np.arange(0.0, t_end, 0.05)
    fine = np.arange(t_cross - half, t_cross + half, step)
    return np.unique(np.concatenate([coarse, fine, [t_end]]))


def test_nlsys_signals_and_rhs() -> None:
    ctrl = ptc.examples.linear()
    sys = pcc.nlsys(ctrl, disturbance=0.5)
    assert (sys.nstates, sys.ninputs, sys.noutputs) == (3, 1, 4)
    assert sys.input_labels == ["delta"]
    assert sys.output_labels == ["x1", "x2", "x3", "u"]
    x = np.array([1.0, -2.0, 3.0])
    t = 2.5  # kappa(2.5) = 1/(alpha (10 - 2.5)) is far below the cap
    u = ctrl.control(t, x)
    # x' = (x2, x3, u + delta_in + delta(t)) with delta(t) = 0.5
    np.testing.assert_array_equal(sys.dynamics(t, x, np.array([0.25])), [-2.0, 3.0, u + 0.75])
    np.testing.assert_array_equal(sys.output(t, x, np.array([0.0])), [1.0, -2.0, 3.0, u])


def test_capped_gain() -> None:
    ctrl = ptc.examples.linear()
    c = pcc.capped(ctrl, 1e3)
    assert isinstance(c, ptc.PredefinedTimeController)
    assert c.gain.kappa_max == 1e3
    assert c.gain.tc == ctrl.gain.tc and c.gain.alpha == ctrl.gain.alpha
    # below the cap, the same controller
    assert c.control(1.0, [1.0, 2.0, 3.0]) == ctrl.control(1.0, [1.0, 2.0, 3.0])
    # a cap above the controller's own leaves it as it is
    assert pcc.capped(c, 1e9) is c
    auto = ptc.examples.linear_autonomous()
    assert pcc.capped(auto, 10.0) is auto


@pytest.mark.parametrize("bad", [0.5, math.inf, math.nan, -1.0])
def test_capped_rejects_bad_cap(bad: float) -> None:
    with pytest.raises(ValueError, match="^argument `kappa_max`: must be finite and >= 1"):
        pcc.capped(ptc.examples.linear(), bad)


def test_type_errors_name_the_argument() -> None:
    with pytest.raises(TypeError, match="^argument `ctrl`: "):
        pcc.nlsys("not a controller")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="^argument `disturbance`: "):
        pcc.nlsys(ptc.examples.linear(), disturbance="sine")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="^argument `disturbance`: must be finite"):
        pcc.nlsys(ptc.examples.linear(), disturbance=math.nan)
    with pytest.raises(ValueError, match="^argument `eps`: "):
        pcc.settling_time(None, 0.0)


@pytest.mark.parametrize(
    ("name", "x0", "t_end"),
    [("linear", [50.0, 50.0, 50.0], 12.0), ("basin", [math.pi / 2, 5.0, 0.0], 70.0)],
)
def test_input_output_response_settles_as_ptc_simulate(name: str, x0: list[float], t_end: float) -> None:
    """Through Tc with solve_ivp (RK45) at SOLVE_IVP_KWARGS: the settling time
    agrees with ptc's event-located one within 1e-4 (measured: ~1e-7), and the
    run ends at the origin."""
    ctrl = getattr(ptc.examples, name)()
    eps = 1e-3
    ref = ptc.simulate(ctrl, x0, t_end, settle_eps=[eps]).settling_time(eps)
    assert ref is not None
    resp = ct.input_output_response(
        pcc.nlsys(ctrl), _grid_around(t_end, ref), 0.0, x0, solve_ivp_kwargs=pcc.SOLVE_IVP_KWARGS
    )
    got = pcc.settling_time(resp, eps)
    assert got is not None
    assert abs(got - ref) < 1e-4
    assert np.linalg.norm(resp.outputs[: len(x0), -1]) < 1e-6


def test_controller_io_in_an_interconnection() -> None:
    """The controller alone, closed around python-control's own chain plant,
    gives the nlsys closed loop's response."""
    ctrl = ptc.examples.linear()
    a = np.diag([1.0, 1.0], 1)
    b = np.array([[0.0], [0.0], [1.0]])
    plant = ct.ss(a, b, np.eye(3), 0, inputs="u", outputs=["x1", "x2", "x3"], name="chain")
    loop = ct.interconnect(
        [plant, pcc.controller_io(ctrl, name="ptc")], inplist=[], outlist=["x1", "x2", "x3", "u"]
    )
    t = np.linspace(0.0, 5.0, 51)
    x0 = [5.0, 5.0, 5.0]
    mine = ct.input_output_response(loop, t, 0.0, x0, solve_ivp_kwargs=pcc.SOLVE_IVP_KWARGS)
    ref = ct.input_output_response(pcc.nlsys(ctrl), t, 0.0, x0, solve_ivp_kwargs=pcc.SOLVE_IVP_KWARGS)
    np.testing.assert_allclose(mine.outputs, ref.outputs, rtol=1e-6, atol=1e-8)


def test_switching_law_warns() -> None:
    with pytest.warns(RuntimeWarning, match="^argument `ctrl`: the Aldana-Lopez law is discontinuous"):
        pcc.nlsys(ptc.examples.polyakov())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pcc.nlsys(ptc.examples.basin())
