"""Every public constructor and function, called with a wrong type or value
in one argument at a time: the exception names that argument as the caller
wrote it, says what was expected, and fits on one line of at most 200
characters.

The table lists, per callable, a call that works and the kind of each
argument; the cases are generated from the kinds (a ``str``, ``None``, a
list, NaN, a float, a negative integer for a count, ...).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

import ptc
from ptc import design, disturbance, plants, references

#: Wrong values per kind of argument, each with the exception it must
#: raise (``None``: it may be accepted, or raise either; a message there
#: too must name the argument). ``real``: a float; ``opt_real``: a float or
#: None; ``count``: an int >= 0; ``opt_count``: a count or None;
#: ``order``: the plant order, an int or None; ``text``: a str; ``reals``:
#: a sequence of floats; ``matrix``: rows of floats; ``pair``: two numbers
#: or None; ``flag``: a bool.
T, V = TypeError, ValueError
BAD: dict[str, list[tuple[Any, type[Exception] | None]]] = {
    "real": [("1.0", T), (None, T), ([1.0], T), ({}, T), (math.nan, None), (-math.inf, None)],
    "opt_real": [("1.0", T), ([1.0], T), ({}, T), (math.nan, None), (-math.inf, None)],
    "count": [("1", T), (None, T), ([1], T), (1.5, T), (-1, V), (-(2**70), V)],
    "opt_count": [("1", T), ([1], T), (1.5, T), (-1, V), (-(2**70), V)],
    "order": [("3", T), ([3], T), (1.5, T), (-1, V), (2**70, V)],
    "text": [(1, T), (None, T), ([], T), ("no-such-name", V)],
    "reals": [("abc", T), (None, T), ({}, None), (1.0, None), ([math.nan], None), ([[1.0]], None)],
    "matrix": [("abc", T), (None, T), ([[math.nan, 1.0], [0.0, 0.0]], None), ([1.0, 2.0], None)],
    "pair": [("ab", T), (1.0, T), ([1.0], None), ((1.0, math.nan), None)],
    "flag": [(1, T), (None, T), ("yes", T), (1.0, T)],
}


def _ctrl() -> Any:
    return ptc.AutonomousController(ptc.LinearLaw([6.0, 11.0, 6.0]))


def _gain() -> ptc.TimeBaseGenerator:
    return ptc.TimeBaseGenerator(10.0, 1.0, 1.0)


#: (name, callable, the keyword arguments of a call that works, the kinds
#: of the arguments to spoil).
TABLE: list[tuple[str, Callable[..., Any], dict[str, Any], dict[str, str]]] = [
    (
        "TimeBaseGenerator",
        ptc.TimeBaseGenerator,
        dict(tc=10.0, alpha=1.0, eta=1.0, t0=0.0, kappa_max=None),
        dict(tc="real", alpha="real", eta="real", t0="real", kappa_max="opt_real"),
    ),
    ("aux_coefficients", ptc.aux_coefficients, dict(n=3, alpha=1.0), dict(n="order", alpha="real")),
    ("q_matrix", ptc.q_matrix, dict(n=3, alpha=1.0), dict(n="order", alpha="real")),
    ("q_inverse", ptc.q_inverse, dict(n=3, alpha=1.0), dict(n="order", alpha="real")),
    ("LinearLaw", ptc.LinearLaw, dict(k=[6.0, 11.0, 6.0]), dict(k="reals")),
    (
        "BasinLaw",
        ptc.BasinLaw,
        dict(k=[3.0, 3.0, 1.0], eps1=3 / 22, eps2=3 / 18, rho=1.0, t_bbf=None),
        dict(k="reals", eps1="real", eps2="real", rho="real", t_bbf="opt_real"),
    ),
    (
        "AldanaLopezLaw",
        ptc.AldanaLopezLaw,
        dict(alpha1=4.0, beta1=0.25, alpha2=4.0, beta2=0.25, p=0.5, q=3.0, k=1.5, tc1=5.0, tc2=5.0, l=0.0),
        {name: "real" for name in ("alpha1", "beta1", "alpha2", "beta2", "p", "q", "k", "tc1", "tc2", "l")},
    ),
    (
        "PythonLaw",
        ptc.PythonLaw,
        dict(func=lambda z, k: 0.0, settling_bound=None, n=None),
        dict(settling_bound="opt_real", n="order"),
    ),
    ("BhatBernsteinLaw", ptc.BhatBernsteinLaw, dict(a=0.9), dict(a="real")),
    (
        "AutonomousController",
        ptc.AutonomousController,
        dict(law=ptc.LinearLaw([6.0, 11.0, 6.0]), u_max=None, n=None),
        dict(u_max="opt_real", n="order"),
    ),
    (
        "PredefinedTimeController",
        ptc.PredefinedTimeController,
        dict(gain=_gain(), law=ptc.LinearLaw([21.0, 134.75, 257.25]), post_law=ptc.LinearLaw([6.0, 11.0, 6.0])),
        dict(u_max="opt_real", n="order"),
    ),
    (
        "Disturbance",
        ptc.Disturbance,
        dict(kind="sine", params=[1.0, 5.0], seed=0),
        dict(kind="text", params="reals", seed="count"),
    ),
    ("disturbance.constant", disturbance.constant, dict(value=1.0), dict(value="real")),
    (
        "disturbance.sine",
        disturbance.sine,
        dict(amplitude=1.0, period=5.0, phase=0.0),
        dict(amplitude="real", period="real", phase="real"),
    ),
    (
        "disturbance.square",
        disturbance.square,
        dict(amplitude=1.0, period=5.0, phase=0.0),
        dict(amplitude="real", period="real", phase="real"),
    ),
    (
        "disturbance.random",
        disturbance.random,
        dict(bound=1.0, interval=0.5, seed=3),
        dict(bound="real", interval="real", seed="count"),
    ),
    (
        "disturbance.piecewise_constant",
        disturbance.piecewise_constant,
        dict(bound=1.0, interval=0.5, seed=3),
        dict(bound="real", interval="real", seed="count"),
    ),
    (
        "disturbance.sine_family",
        disturbance.sine_family,
        dict(bound=1.0, frequency=(0.1, 2.0)),
        dict(bound="real", frequency="pair"),
    ),
    (
        "disturbance.square_family",
        disturbance.square_family,
        dict(bound=1.0, period=(1.0, 10.0)),
        dict(bound="real", period="pair"),
    ),
    (
        "disturbance.piecewise_constant_family",
        disturbance.piecewise_constant_family,
        dict(bound=1.0, interval=1.0),
        dict(bound="real", interval="real"),
    ),
    (
        "Family.members",
        disturbance.sine_family(1.0).members,
        dict(count=2, seed=0),
        dict(count="count", seed="count"),
    ),
    ("Family.at", disturbance.sine_family(1.0).at, dict(points=[[0.5, 0.5, 0.5]]), dict(points="reals")),
    ("design.eta", design.eta, dict(alpha=1.0, t_f=2.0), dict(alpha="real", t_f="real")),
    (
        "design.gain_bound",
        design.gain_bound,
        dict(tc=10.0, alpha=1.0, t_f=2.0),
        dict(tc="real", alpha="real", t_f="real"),
    ),
    (
        "design.least_ubst",
        design.least_ubst,
        dict(tc=10.0, alpha=1.0, t_f=5.0, t_hat=2.0),
        dict(tc="real", alpha="real", t_f="real", t_hat="real"),
    ),
    (
        "design.slack",
        design.slack,
        dict(tc=10.0, alpha=1.0, t_f=5.0, t_hat=2.0),
        dict(tc="real", alpha="real", t_f="real", t_hat="real"),
    ),
    (
        "design.alpha_for_gain_budget",
        design.alpha_for_gain_budget,
        dict(tc=10.0, t_f=2.0, budget=10.0),
        dict(tc="real", t_f="real", budget="real"),
    ),
    (
        "design.alpha_for_slack",
        design.alpha_for_slack,
        dict(tc=10.0, t_f=5.0, t_hat=2.0, target=0.5),
        dict(tc="real", t_f="real", t_hat="real", target="real"),
    ),
    ("design.critical_period_linear", design.critical_period_linear, dict(g=[-6.0, -11.0, -6.0]), dict(g="reals")),
    (
        "design.kappa_cap",
        design.kappa_cap,
        dict(delta_star=0.1, h=0.01, safety=0.5),
        dict(delta_star="real", h="real", safety="real"),
    ),
    (
        "simulate",
        ptc.simulate,
        dict(controller=_ctrl(), x0=[1.0, 0.0, 0.0], t_end=0.5),
        dict(
            t_end="real",
            rtol="real",
            atol="real",
            t_start="real",
            origin_cutoff="opt_real",
            grid_dt="opt_real",
            settle_eps="reals",
            mode="text",
            discretization="text",
            method="text",
            landing="flag",
        ),
    ),
    (
        "simulate (sampled)",
        ptc.simulate,
        dict(controller=_ctrl(), x0=[1.0, 0.0, 0.0], t_end=0.5, mode="sampled", h=0.01),
        dict(h="opt_real", u_sat="opt_real", divergence_bound="opt_real", noise="pair"),
    ),
    (
        "sweep",
        ptc.sweep,
        dict(controller=_ctrl(), x0s=[[1.0, 0.0, 0.0]], t_end=0.5, processes=1),
        dict(
            t_end="real",
            eps="real",
            ubst="opt_real",
            threads="opt_count",
            rtol="real",
            atol="real",
            origin_cutoff="opt_real",
            mode="text",
            discretization="text",
            settle_eps="reals",
            landing="flag",
            processes="opt_count",
            chunk_size="opt_count",
        ),
    ),
    ("plants.Linear", plants.Linear, dict(A=[[0.0, 1.0], [0.0, 0.0]], B=[0.0, 1.0]), dict(A="matrix", B="reals")),
    (
        "plants.NormalForm",
        plants.NormalForm,
        dict(f=lambda t, x: 0.0, g=lambda t, x: 1.0, g_min=0.5, n=2),
        dict(g_min="real", n="order"),
    ),
    (
        "plants.dc_motor",
        plants.dc_motor,
        dict(),
        {name: "opt_real" for name in ("resistance", "inductance", "inertia", "friction", "torque_constant")},
    ),
    (
        "plants.pendulum",
        plants.pendulum,
        dict(),
        {name: "opt_real" for name in ("mass", "length", "damping", "gravity")},
    ),
    ("plants.two_link_arm", plants.two_link_arm, dict(), dict(masses="pair", lengths="pair", gravity="opt_real")),
    (
        "references.sine",
        references.sine,
        dict(amplitude=1.0, omega=1.0, phase=0.0),
        dict(amplitude="real", omega="real", phase="real"),
    ),
    ("references.polynomial", references.polynomial, dict(coeffs=[1.0, 0.5], t0=0.0), dict(coeffs="reals", t0="real")),
]


def _cases() -> list[Any]:
    out = []
    for name, func, good, kinds in TABLE:
        for arg, kind in kinds.items():
            for k, (bad, expect) in enumerate(BAD[kind]):
                out.append(pytest.param(func, good, arg, bad, expect, id=f"{name}-{arg}-{k}"))
    return out


CASES = _cases()


def test_the_table_covers_the_public_callables() -> None:
    """The table's calls work as written, and it is a table, not a handful."""
    for name, func, good, _ in TABLE:
        func(**good)
    assert len(CASES) >= 400


def _check(msg: str, arg: str) -> None:
    assert "\n" not in msg, msg
    assert len(msg) <= 200, f"{len(msg)} chars: {msg}"
    assert re.search(rf"(?<![A-Za-z0-9_]){re.escape(arg)}(?![A-Za-z0-9_])", msg), f"{arg!r} not named: {msg}"


@pytest.mark.parametrize(("func", "good", "arg", "bad", "expect"), CASES)
def test_a_wrong_argument_is_named(
    func: Callable[..., Any], good: dict[str, Any], arg: str, bad: Any, expect: type[Exception] | None
) -> None:
    kwargs = dict(good)
    kwargs[arg] = bad
    try:
        func(**kwargs)
    except (TypeError, ValueError) as e:
        _check(str(e), arg)
        if expect is not None:
            assert type(e) is expect, f"{arg} = {bad!r}: {type(e).__name__}: {e}"
    else:
        assert expect is None, f"{arg} = {bad!r} was accepted"


def test_a_wrong_type_is_a_type_error_and_a_negative_count_a_value_error() -> None:
    with pytest.raises(TypeError, match=r"^argument `tc`: expected a real number, got str"):
        ptc.TimeBaseGenerator("10", 1, 1)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^argument `seed`: must be ≥ 0, got -1"):
        ptc.Disturbance("random", [1.0, 1.0], -1)
    with pytest.raises(ValueError, match=r"^argument `seed`: must be ≥ 0, got -1"):
        disturbance.random(1.0, 1.0, -1)
    with pytest.raises(ValueError, match=r"argument `threads`: must be ≥ 0, got -1"):
        ptc.sweep(_ctrl(), [[1.0, 0.0, 0.0]], 0.5, threads=-1)
    with pytest.raises(TypeError, match=r"argument `seed`: expected an integer, got float"):
        ptc.Disturbance("random", [1.0, 1.0], 1.5)  # type: ignore[arg-type]


def test_a_derived_value_is_blamed_on_the_parameter_the_user_set() -> None:
    with pytest.raises(ValueError, match="`alpha1`"):
        ptc.AldanaLopezLaw(1e308, 0.25, 4.0, 0.25, 0.5, 3.0, 1.5, 5.0, 5.0)
    with pytest.raises(ValueError, match="`settling_bound`"):
        ptc.PythonLaw(lambda z, k: 0.0, settling_bound=math.nan)
    with pytest.raises(ValueError, match="`eps2`"):
        ptc.BasinLaw([3.0, 3.0, 1.0], 3 / 22, 1e308)
    with pytest.raises(ValueError, match=r"^argument `eps`: must be finite and > 0, got 0"):
        ptc.sweep(_ctrl(), [[1.0, 0.0, 0.0]], 0.5, eps=0.0)


def _failure(**kwargs: Any) -> str:
    with pytest.raises(RuntimeError) as e:
        ptc.simulate(**kwargs)
    return str(e.value)


def test_an_overflowing_right_hand_side_is_named_without_the_cutoff_hint() -> None:
    inf_law = ptc.AutonomousController(ptc.PythonLaw(lambda z, k: math.inf, n=2))
    msg = _failure(controller=inf_law, x0=[1.0, 0.0], t_end=1.0)
    assert "the law returned inf" in msg and "x = [1, 0]" in msg, msg
    big = _failure(controller=_ctrl(), x0=[1.0, 0.0, 0.0], t_end=1.0, disturbance=lambda t: 1e308)
    assert "the disturbance returned 1e308" in big, big
    far = _failure(
        controller=_ctrl(), x0=[1e200, 0.0, 0.0], t_start=-1e300, t_end=-9e299, disturbance=disturbance.constant(1e308)
    )
    for m in (msg, big, far):
        assert "underflow" not in m and "origin_cutoff" not in m, m
        _check(m, "x")
    assert "t = -1e300" in far and "1e200" in far, far


def test_messages_of_huge_states_are_short() -> None:
    # A state above 1e154 (whose plain norm overflows) in an error message.
    with pytest.raises(ValueError) as e:
        ptc.simulate(_ctrl(), np.array([1e300, math.nan, 0.0]), 1.0)
    _check(str(e.value), "x0")
