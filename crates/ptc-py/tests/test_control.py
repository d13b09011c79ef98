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


def _arm_model(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The worked example's arm (docs/examples.md): ``M(q)`` and ``c + g``."""
    m1 = m2 = 1.0
    l1, c1, c2, i1, i2, g0 = 1.0, 0.5, 0.5, 1.0 / 12.0, 1.0 / 12.0, 9.80665
    q1, dq1, q2, dq2 = (float(v) for v in x)
    cos2 = math.cos(q2)
    m11 = m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * cos2) + i1 + i2
    m12 = m2 * (c2 * c2 + l1 * c2 * cos2) + i2
    m22 = m2 * c2 * c2 + i2
    h = -m2 * l1 * c2 * math.sin(q2)
    gr2 = m2 * c2 * g0 * math.cos(q1 + q2)
    gr1 = (m1 * c1 + m2 * l1) * g0 * math.cos(q1) + gr2
    return np.array([[m11, m12], [m12, m22]]), np.array([h * (2 * dq1 * dq2 + dq2 * dq2) + gr1, -h * dq1 * dq1 + gr2])


def _arm_normal_form() -> ptc.plants.NormalForm:
    def f(t: float, x: np.ndarray) -> np.ndarray:
        m, b = _arm_model(x)
        return -np.linalg.solve(m, b)

    def g(t: float, x: np.ndarray) -> np.ndarray:
        return np.linalg.inv(_arm_model(x)[0])

    return ptc.plants.NormalForm(f, g, 0.01, 2, chains=2)


def _order2() -> ptc.PredefinedTimeController:
    return ptc.PredefinedTimeController(
        ptc.TimeBaseGenerator(2.0, 1.0, 1.0), ptc.LinearLaw([9.0, 18.0]), ptc.LinearLaw([4.0, 4.0])
    )


def _settled(time: np.ndarray, err: np.ndarray, eps: float) -> float | None:
    """``PlantSimulationResult.settling_time``'s rule on a response: the first
    sample after which ``max_i |err_i| <= eps`` at every later sample."""
    inside = np.max(np.abs(err), axis=0) <= eps
    if not inside[-1]:
        return None
    outside = np.nonzero(~inside)[0]
    return float(time[0 if outside.size == 0 else int(outside[-1]) + 1])


def _pendulum_f(t: float, x: np.ndarray) -> float:
    return float((-9.80665 * 0.5 * math.sin(x[0]) - 0.1 * x[1]) / 0.25)


@pytest.mark.parametrize(
    ("label", "ctrl", "plant", "x0", "t_end"),
    [
        ("linear", ptc.examples.linear(), ptc.plants.Linear([[0.0, 1.0, 0.0], [0.0, -1.0, 1.0], [-1.0, 0.0, -2.0]],
                                                             [0.0, 0.0, 1.0]), [1.0, -1.0, 0.5], 11.0),
        ("dc_motor", ptc.examples.linear(), ptc.plants.dc_motor(), [1.0, 0.0, 0.0], 11.0),
        ("pendulum", _order2(), ptc.plants.pendulum(), [1.0, 0.0], 2.5),
        ("normal_form", _order2(), ptc.plants.NormalForm(_pendulum_f, lambda t, x: 4.0, 1.0, 2), [1.0, 0.0], 2.5),
        ("two_link_arm", _order2(), ptc.plants.two_link_arm(), [-0.5, 0.0, 1.0, 0.0], 2.5),
        ("arm_normal_form", _order2(), _arm_normal_form(), [-0.5, 0.0, 1.0, 0.0], 2.5),
    ],
)
def test_nlsys_of_a_plant_settles_as_ptc_simulate(
    label: str, ctrl: ptc.PredefinedTimeController, plant: ptc.plants.PlantModel, x0: list[float], t_end: float
) -> None:
    """The closed loop of every kind of plant as a python-control system:
    input_output_response (RK45 at SOLVE_IVP_KWARGS) settles at
    ptc.simulate(plant=...)'s settling time within 1e-4 (ptc's on its 1e-4
    output grid: the true crossing lies in the grid step before it; the
    response's is on a 1e-5 grid around it). Regulation for one chain,
    tracking two sines (the reference as the system's inputs) for two."""
    eps = 1e-3
    m, n = plant.chains, plant.n
    sines = [(0.5, 1.0, 0.0), (0.3, 2.0, 0.5)][:m] if m > 1 else []
    ref = ptc.references.per_chain([ptc.references.sine(*s) for s in sines]) if sines else None
    run = ptc.simulate(ctrl, x0, t_end, plant=plant, reference=ref, grid_dt=1e-4)
    want = run.settling_time(eps)
    assert want is not None and want < ctrl.gain.tc
    time = _grid_around(t_end, want) if m == 1 else np.arange(0.0, t_end + 1e-9, 1e-4)
    sys = pcc.nlsys(ctrl, plant=plant, tracking=bool(sines))
    assert sys.nstates == plant.state_len and sys.noutputs == plant.state_len + m
    if sines:
        # r_j^(k) = A w^k sin(w t + phi + k pi/2), k = 0 .. n, as the inputs after delta.
        rows = [a * w**k * np.sin(w * time + p + k * math.pi / 2) for a, w, p in sines for k in range(n + 1)]
        u_in = np.vstack([np.zeros_like(time), *rows])
        x_ref = np.vstack([rows[j * (n + 1) + k] for j in range(m) for k in range(n)])
    else:
        u_in = np.zeros_like(time)
        x_ref = np.zeros((plant.state_len, len(time)))
    resp = ct.input_output_response(sys, time, u_in, x0, solve_ivp_kwargs=pcc.SOLVE_IVP_KWARGS)
    got = _settled(resp.time, resp.outputs[: plant.state_len] - x_ref, eps)
    print(f"{label}: ptc.simulate {want}, input_output_response {got}")
    assert got is not None
    assert abs(got - want) < 1e-4
    # The outputs u are the plant's inputs ptc.simulate applies (at the end).
    k = np.searchsorted(run.t, resp.time[-1])
    np.testing.assert_allclose(resp.outputs[plant.state_len :, -1], run.u[min(k, len(run.t) - 1)], rtol=1e-3, atol=1e-3)


def test_nlsys_of_a_plant_rejects_bad_input() -> None:
    with pytest.raises(TypeError, match="^argument `plant`: expected None or a ptc.plants model"):
        pcc.nlsys(ptc.examples.linear(), plant="dc_motor")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="^argument `plant`: its chains have order 2"):
        pcc.nlsys(ptc.examples.linear(), plant=ptc.plants.pendulum())
    with pytest.raises(ValueError, match="^argument `tracking`: needs a plant"):
        pcc.nlsys(ptc.examples.linear(), tracking=True)
    sys = pcc.nlsys(_order2(), plant=ptc.plants.two_link_arm(), tracking=True)
    assert sys.input_labels == ["delta", "r1_0", "r1_1", "r1_2", "r2_0", "r2_1", "r2_2"]
    assert sys.output_labels == ["x1", "x2", "x3", "x4", "u1", "u2"]
