"""ptc.plants and ptc.references: runs with a plant and tracking, their
results, and bad input."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import ptc
from ptc import plants, references

PI4 = math.pi / 4


def _pendulum_f(t: float, x: np.ndarray) -> float:
    m, l, b, g0 = 1.0, 0.5, 0.1, 9.80665
    return float((-m * g0 * l * math.sin(x[0]) - b * x[1]) / (m * l * l))


def _pendulum_g(t: float, x: np.ndarray) -> float:
    return 1.0 / (1.0 * 0.5 * 0.5)


def test_dc_motor_reaches_the_set_point_before_tc() -> None:
    ctrl = ptc.examples.linear()  # Tc = 10, order 3
    r = ptc.simulate(ctrl, [0.0, 0.0, 0.0], 12.0, plant=plants.dc_motor(), reference=references.polynomial([1.0]))
    assert isinstance(r, ptc.PlantSimulationResult)
    assert r.x.shape == (len(r.t), 3) and r.u.shape == (len(r.t), 1) and r.v.shape == (len(r.t), 1)
    settle = r.settling_time(1e-6)
    assert settle is not None and settle < 10.0
    assert abs(r.x_end[0] - 1.0) < 1e-9
    assert r.max_abs_u == pytest.approx(np.max(np.abs(r.u)))
    assert r.states.shape == (3, len(r.t)) and r.outputs.shape == (4, len(r.t))


def test_linear_plant_equals_the_chain_when_it_is_the_chain() -> None:
    """(A, B) of the chain itself: z = x (up to the transform's rounding), so
    the run matches plant=None."""
    ctrl = ptc.examples.linear()
    chain = plants.Linear(np.diag([1.0, 1.0], 1), [0.0, 0.0, 1.0])
    r = ptc.simulate(ctrl, [1.0, 2.0, 3.0], 11.0, plant=chain)
    ref = ptc.simulate(ctrl, [1.0, 2.0, 3.0], 11.0)
    np.testing.assert_allclose(r.x_end, ref.x_end, atol=1e-12)


def test_pendulum_native_and_python_normal_form_agree() -> None:
    """The native pendulum and the same model as Python callables give the
    same run, with the sign law's sliding handled; the angle reaches pi/4
    before Tc = 10 against the disturbance torque and stays there."""
    ctrl = ptc.examples.polyakov()
    dist = ptc.disturbance.sine(0.2, 5.0)
    ref = references.polynomial([PI4])
    native = ptc.simulate(ctrl, [0.0, 0.0], 15.0, plant=plants.pendulum(), reference=ref, disturbance=dist)
    python = ptc.simulate(
        ctrl, [0.0, 0.0], 15.0, plant=plants.NormalForm(_pendulum_f, _pendulum_g, 1.0, 2), reference=ref,
        disturbance=dist,
    )
    settle = native.settling_time(1e-6)
    assert settle is not None and settle < 10.0
    np.testing.assert_allclose(python.x, native.x, rtol=0, atol=1e-12)
    assert abs(native.x_end[0] - PI4) < 1e-9


def test_two_link_arm_tracks_both_joints() -> None:
    ctrl = ptc.PredefinedTimeController(
        ptc.TimeBaseGenerator(2.0, 1.0, 1.0), ptc.LinearLaw([9.0, 18.0]), ptc.LinearLaw([4.0, 4.0])
    )
    ref = references.per_chain([references.sine(0.5, 1.0), references.sine(0.3, 2.0, 0.5)])
    r = ptc.simulate(ctrl, [-0.5, 0.0, 1.0, 0.0], 4.0, plant=plants.two_link_arm(), reference=ref)
    assert r.u.shape == (len(r.t), 2) and r.error.shape == (len(r.t), 4)
    settle = r.settling_time(1e-6)
    assert settle is not None and settle <= 2.0
    t = r.t[-1]
    np.testing.assert_allclose(r.x_end[[0, 2]], [0.5 * math.sin(t), 0.3 * math.sin(2 * t + 0.5)], atol=1e-8)


def test_callable_reference_on_the_chain() -> None:
    ctrl = ptc.examples.polyakov()
    r = ptc.simulate(ctrl, [0.0, 0.0], 15.0, reference=lambda t: [math.sin(t), math.cos(t), -math.sin(t)])
    settle = r.settling_time(1e-6)
    assert settle is not None and settle < 10.0
    assert r.plant == "chain"


def test_sampled_mode_with_a_plant() -> None:
    ctrl = ptc.examples.linear()
    r = ptc.simulate(
        ctrl, [0.0, 0.0, 0.0], 12.0, plant=plants.dc_motor(), reference=references.polynomial([1.0]),
        mode="sampled", h=1e-3,
    )
    assert r.sim_mode == "sampled"
    assert abs(r.x_end[0] - 1.0) < 1e-3


def test_plants_pickle_and_compare() -> None:
    for p in (plants.dc_motor(), plants.pendulum(mass=2.0), plants.two_link_arm(), plants.Linear([[0.0]], [1.0])):
        q = pickle.loads(pickle.dumps(p))
        assert q == p and repr(q) == repr(p)
    assert plants.pendulum(mass=2.0) != plants.pendulum()
    assert repr(plants.pendulum(mass=2.0)) == "ptc.plants.pendulum(mass=2.0)"


@pytest.mark.parametrize(
    ("build", "exc", "match"),
    [
        (lambda: plants.Linear([[1.0, 0.0], [0.0, 1.0]], [1.0, 1.0]), ValueError, "uncontrollable"),
        (lambda: plants.Linear([[1.0, 0.0]], [1.0]), ValueError, "^argument `A`: must be a square"),
        (lambda: plants.Linear([[1.0]], [1.0, 2.0]), ValueError, r"^argument `B`: must have shape \(1,\)"),
        (lambda: plants.Linear([[math.nan]], [1.0]), ValueError, "finite"),
        (lambda: plants.NormalForm(_pendulum_f, 3.0, 1.0, 2), TypeError, "^argument `g`: must be a callable"),
        (lambda: plants.NormalForm(_pendulum_f, _pendulum_g, 0.0, 2), ValueError, "^argument `g_min`"),
        (lambda: plants.pendulum(mass=-1.0), ValueError, "mass"),
        (lambda: plants.pendulum(mass=math.inf), ValueError, "^argument `mass`: must be finite"),
        (lambda: plants.two_link_arm(masses=(1.0,)), ValueError, "^argument `masses`: must be two finite values"),
        (lambda: references.polynomial([]), ValueError, "^argument `coeffs`: needs at least one"),
        (lambda: references.sine(1.0, math.nan), ValueError, "^argument `omega`: must be finite"),
    ],
)
def test_bad_construction(build: object, exc: type[Exception], match: str) -> None:
    with pytest.raises(exc, match=match):
        build()  # type: ignore[operator]


def test_bad_runs() -> None:
    ctrl = ptc.examples.polyakov()
    with pytest.raises(ValueError, match=r"^argument `x0`: expected the plant's state of shape \(4,\)"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, plant=plants.two_link_arm())
    with pytest.raises(ValueError, match="plant"):
        ptc.simulate(ptc.examples.linear(), [0.0, 0.0], 1.0, plant=plants.pendulum())
    with pytest.raises(TypeError, match="^argument `plant`: expected a ptc.plants model"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, plant="pendulum")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="^argument `reference`: expected"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, reference=3.0)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="^argument `origin_cutoff`: does not apply"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, plant=plants.pendulum(), origin_cutoff=1e-9)
    with pytest.raises(ValueError, match="r\\(t\\) must return"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, reference=lambda t: [1.0])
    with pytest.raises(ValueError, match="returned NaN"):
        ptc.simulate(ctrl, [0.0, 0.0], 1.0, reference=lambda t: [math.nan, 0.0, 0.0])
    # g crosses g_min: the run stops, naming when
    with pytest.raises(RuntimeError, match="fell below g_min"):
        ptc.simulate(
            ctrl, [0.0, 0.0], 1.0, plant=plants.NormalForm(_pendulum_f, lambda t, x: 1.0 - t, 0.5, 2)
        )


def test_callable_exception_comes_through_unchanged() -> None:
    class Boom(Exception):
        pass

    def f(t: float, x: np.ndarray) -> float:
        if t > 0.5:
            raise Boom("at t > 0.5")
        return 0.0

    with pytest.raises(Boom, match="at t > 0.5"):
        ptc.simulate(ptc.examples.polyakov(), [1.0, 1.0], 2.0, plant=plants.NormalForm(f, _pendulum_g, 1.0, 2))


def test_plot_and_pandas_of_a_plant_run() -> None:
    pd = pytest.importorskip("pandas")
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.pyplot as plt

    r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0, plant=plants.dc_motor(),
                     reference=references.polynomial([1.0]))
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["time", "x1", "x2", "x3", "u1", "v1", "e1", "e2", "e3"]
    for kind in ("states", "norm", "control"):
        plt.close(r.plot(kind=kind))  # type: ignore[arg-type]


def test_sweep_with_a_plant() -> None:
    """Every row is the plant's state: a sweep of the DC motor to 1 rad
    settles each run before Tc, and its settling times are the single runs'
    (on the chain-coordinate error)."""
    ctrl = ptc.examples.linear()
    x0s = np.array([[0.0, 0.0, 0.0], [0.5, -1.0, 0.2], [-1.0, 2.0, 0.0]])
    ref = references.polynomial([1.0])
    s = ptc.sweep(ctrl, x0s, 12.0, eps=1e-3, plant=plants.dc_motor(), reference=ref, ubst=10.0)
    assert s.n_failed == 0 and s.unsettled == 0
    assert s.max_settle is not None and s.max_settle < 10.0
    assert s.slack is not None and s.slack > 0.0
    with pytest.raises(ValueError, match="^argument `client`: a sweep with a plant"):
        ptc.sweep(ctrl, x0s, 12.0, plant=plants.dc_motor(), client=object())
    with pytest.raises(ValueError, match="^argument `plant`: a sweep with a plant or a reference runs native"):
        ptc.sweep(ptc.examples.polyakov(), [[0.0, 0.0]], 1.0, plant=plants.NormalForm(_pendulum_f, _pendulum_g, 1.0, 2))
    with pytest.raises(TypeError, match="^argument `plant`: expected"):
        ptc.sweep(ctrl, x0s, 12.0, plant="dc_motor")  # type: ignore[arg-type]


def _arm_model(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The worked example's arm (docs/examples.md) written independently of
    the native one: ``M(q)`` and ``c(q, q') + g(q)``."""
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


def _arm_f(t: float, x: np.ndarray) -> np.ndarray:
    m, b = _arm_model(x)
    return -np.linalg.solve(m, b)


def _arm_g(t: float, x: np.ndarray) -> np.ndarray:
    return np.linalg.inv(_arm_model(x)[0])


def _arm_ctrl() -> ptc.PredefinedTimeController:
    return ptc.PredefinedTimeController(
        ptc.TimeBaseGenerator(2.0, 1.0, 1.0), ptc.LinearLaw([9.0, 18.0]), ptc.LinearLaw([4.0, 4.0])
    )


def _arm_reference(t: float) -> np.ndarray:
    """Both joints' ``[r, r', r'']``, as an (m, n + 1) array."""
    return np.array(
        [[0.5 * math.sin(t), 0.5 * math.cos(t), -0.5 * math.sin(t)],
         [0.3 * math.sin(2 * t + 0.5), 0.6 * math.cos(2 * t + 0.5), -1.2 * math.sin(2 * t + 0.5)]]
    )


@pytest.mark.parametrize("mode", ["continuous", "sampled"])
def test_multivariable_normal_form_runs_as_the_native_arm(mode: str) -> None:
    """The arm as Python callables f (2 values) and G = M^-1 (2 x 2), with an
    (m, n + 1) callable reference, against the native arm and native sines.
    Continuous: the same decoupled chains, so x agrees to the references'
    rounding (1e-12) and u = G^-1 (v - f) to the solve's (1e-9 relative).
    Sampled (h = 1e-3): q'' = f + G tau against M^-1 (tau - c - g) differ
    by rounding that the integrator carries (1e-9)."""
    ctrl = _arm_ctrl()
    x0 = [-0.5, 0.0, 1.0, 0.0]
    kw = {"mode": mode, "h": 1e-3} if mode == "sampled" else {}
    native = ptc.simulate(
        ctrl, x0, 4.0, plant=plants.two_link_arm(),
        reference=references.per_chain([references.sine(0.5, 1.0), references.sine(0.3, 2.0, 0.5)]), **kw,
    )
    arm = plants.NormalForm(_arm_f, _arm_g, 0.01, 2, chains=2)
    assert (arm.n, arm.chains, arm.state_len, arm.kind) == (2, 2, 4, "normal_form")
    python = ptc.simulate(ctrl, x0, 4.0, plant=arm, reference=_arm_reference, **kw)
    assert python.x.shape == native.x.shape and python.u.shape == (len(native.t), 2)
    np.testing.assert_allclose(python.x, native.x, rtol=0, atol=1e-9 if mode == "sampled" else 1e-12)
    np.testing.assert_allclose(python.u, native.u, rtol=1e-9, atol=1e-9)
    settle = python.settling_time(1e-2 if mode == "sampled" else 1e-6)
    assert settle is not None and settle <= 2.0
    q = pickle.loads(pickle.dumps(arm))
    assert q.chains == 2 and q.n == 2


def test_multivariable_normal_form_bad_input() -> None:
    ctrl = _arm_ctrl()
    x0 = [0.1, 0.0, 0.2, 0.0]
    eye = lambda t, x: np.eye(2)  # noqa: E731
    zero2 = lambda t, x: np.zeros(2)  # noqa: E731
    with pytest.raises(ValueError, match=r"^argument `f`: must return 2 values \(one per chain\), got 3"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(lambda t, x: np.zeros(3), eye, 0.1, 2, chains=2))
    with pytest.raises(TypeError, match="^argument `f`: must return an array of 2 floats"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(lambda t, x: 1.0, eye, 0.1, 2, chains=2))
    with pytest.raises(ValueError, match=r"^argument `g`: must return an \(2, 2\) array, got \(3, 3\)"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(zero2, lambda t, x: np.eye(3), 0.1, 2, chains=2))
    with pytest.raises(ValueError, match="^argument `g`: returned NaN at t = 0"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(zero2, lambda t, x: np.full((2, 2), np.nan), 0.1, 2,
                                                              chains=2))
    # A singular G, and one that becomes ill-conditioned at t = 0.5: named stops, in both modes.
    singular = plants.NormalForm(zero2, lambda t, x: np.ones((2, 2)), 0.1, 2, chains=2)
    fading = plants.NormalForm(zero2, lambda t, x: np.diag([1.0, max(1.0 - 2.0 * t, 0.0) + 1e-14]), 1e-20, 2,
                               chains=2)
    for kw in ({}, {"mode": "sampled", "h": 1e-2}):
        with pytest.raises(RuntimeError, match="decoupling matrix G is singular, ill-conditioned or not finite at t = 0"):
            ptc.simulate(ctrl, x0, 1.0, plant=singular, **kw)  # type: ignore[arg-type]
        with pytest.raises(RuntimeError, match=r"at t = 0\.5"):
            ptc.simulate(ctrl, x0, 1.0, plant=fading, **kw)  # type: ignore[arg-type]

    class Boom(Exception):
        pass

    def raising(t: float, x: np.ndarray) -> np.ndarray:
        raise Boom("G is not available")

    with pytest.raises(Boom, match="G is not available"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(zero2, raising, 0.1, 2, chains=2))
    with pytest.raises(ValueError, match=r"r\(t\) must return an array of shape \(2, n \+ 1\)"):
        ptc.simulate(ctrl, x0, 1.0, plant=plants.NormalForm(zero2, eye, 0.1, 2, chains=2),
                     reference=lambda t: [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="^argument `chains`: must be at least 1"):
        plants.NormalForm(zero2, eye, 0.1, 2, chains=0)
    with pytest.raises(ValueError, match="^argument `max_condition`: applies to several chains"):
        plants.NormalForm(_pendulum_f, _pendulum_g, 0.1, 2, max_condition=10.0)
    with pytest.raises(ValueError, match="^argument `max_condition`: = 0.5 must be finite and >= 1"):
        plants.NormalForm(zero2, eye, 0.1, 2, chains=2, max_condition=0.5)


def test_sweep_of_the_arm() -> None:
    """Rows are the arm's states (4 values); each settles on both chains'
    errors before Tc, as the single runs do."""
    ctrl = _arm_ctrl()
    x0s = np.array([[-0.5, 0.0, 1.0, 0.0], [0.2, 1.0, -0.4, 0.5]])
    ref = references.per_chain([references.sine(0.5, 1.0), references.sine(0.3, 2.0, 0.5)])
    s = ptc.sweep(ctrl, x0s, 4.0, eps=1e-3, plant=plants.two_link_arm(), reference=ref, ubst=2.0)
    assert s.n_failed == 0 and s.unsettled == 0
    assert s.x0.shape == (2, 4)
    assert s.max_settle is not None and s.max_settle < 2.0
    single = [ptc.simulate(ctrl, x0, 4.0, plant=plants.two_link_arm(), reference=ref, grid_dt=1e-3) for x0 in x0s]
    for st, r in zip(s.settle, single, strict=True):
        # the sweep's time is the chains' event-located one; the single run's
        # the first 1e-3 grid sample after it (on the infinity norm, <= the 2-norm)
        ts = r.settling_time(1e-3)
        assert ts is not None and st - 1e-3 <= ts <= st + 1e-3
    sampled = ptc.sweep(ctrl, x0s, 4.0, eps=1e-2, plant=plants.two_link_arm(), reference=ref, mode="sampled", h=1e-3)
    assert sampled.n_failed == 0 and sampled.max_settle is not None and sampled.max_settle < 2.0
