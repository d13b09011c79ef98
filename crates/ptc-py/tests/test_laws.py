"""The laws against their formulas (docs/method.md §5), alone as law(x)."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
import reference as ref

import ptc

AL = dict(alpha1=4.0, beta1=0.25, alpha2=4.0, beta2=0.25, p=0.5, q=3.0, k=1.5, tc1=5.0, tc2=5.0, l=1.0)


@pytest.mark.parametrize("n", range(1, ptc.N_MAX + 1))
def test_linear(n: int, rng: np.random.Generator) -> None:
    k = ref.hurwitz_gains([-1.0 - j for j in range(n)])
    law = ptc.LinearLaw(k)
    assert law.n == n and law.settling_bound is None
    np.testing.assert_array_equal(law.k, k)
    w = ref.linear_law(k)
    x = rng.normal(size=(20, n)) * 10
    np.testing.assert_allclose(law(x), [w(r) for r in x], rtol=1e-12, atol=1e-9)
    assert isinstance(law(x[0]), float)
    assert law(x[0]) == pytest.approx(w(x[0]), rel=1e-12, abs=1e-9)


def test_linear_invalid() -> None:
    with pytest.raises(ValueError, match=r"^gains `k`: s\^n \+ k_1 s\^\(n-1\) \+ \.\.\. \+ k_n is not Hurwitz$"):
        ptc.LinearLaw([-1.0, 1.0])
    with pytest.raises(ValueError, match=r"^parameter `k` must be finite$"):
        ptc.LinearLaw([1.0, math.inf])
    with pytest.raises(ValueError, match=r"plant order n = 0 is not supported"):
        ptc.LinearLaw([])
    with pytest.raises(ValueError, match=r"plant order n = 9 is not supported \(supported: 1 <= n <= 8\)"):
        ptc.LinearLaw(ref.hurwitz_gains([-1.0] * 9))
    with pytest.raises(ValueError, match="argument `k`"):
        ptc.LinearLaw(3.0)
    with pytest.raises(ValueError, match="argument `k`"):
        ptc.LinearLaw([[1.0, 2.0]])
    with pytest.raises(TypeError, match="argument `k`"):
        ptc.LinearLaw(["a", "b"])
    law = ptc.LinearLaw([3.0, 2.0])
    with pytest.raises(ValueError, match=r"argument `x`: expected shape \(n,\) or \(m, n\) with n = 2, got \(3,\)"):
        law([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="argument `x`"):
        law(np.zeros((2, 2, 2)))
    with pytest.raises(ValueError, match="argument `x`"):
        law(1.0)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
@pytest.mark.parametrize("rho", [1.0, 578.38 / 15.0])
def test_basin(n: int, rho: float, rng: np.random.Generator) -> None:
    k = ref.hurwitz_gains([-1.0 - 0.5 * j for j in range(n)])
    law = ptc.BasinLaw(k, eps1=3 / 22, eps2=3 / 18, rho=rho, t_bbf=578.38)
    assert law.n == n and law.settling_bound == pytest.approx(578.38 / rho)
    assert (law.eps1, law.eps2, law.rho, law.t_bbf) == (3 / 22, 3 / 18, rho, 578.38)
    w = ref.basin_law(k, 3 / 22, 3 / 18, rho)
    x = rng.normal(size=(15, n)) * np.logspace(-3, 2, 15)[:, None]
    x[0] = 0.0
    np.testing.assert_allclose(law(x), [w(r) for r in x], rtol=1e-11, atol=1e-300)
    assert law(np.zeros(n)) == 0.0  # sig(0, p) = 0, never NaN
    assert ptc.BasinLaw(k, 0.1, 0.1).settling_bound is None


def test_basin_invalid() -> None:
    with pytest.raises(ValueError, match=r"^parameter `eps1` must lie in \(0, 1\)$"):
        ptc.BasinLaw([3.0, 3.0, 1.0], 1.5, 0.1)
    with pytest.raises(ValueError, match=r"^parameter `eps2` must be > 0$"):
        ptc.BasinLaw([3.0, 3.0, 1.0], 0.1, 0.0)
    with pytest.raises(ValueError, match=r"^parameter `rho` must be > 0$"):
        ptc.BasinLaw([3.0, 3.0, 1.0], 0.1, 0.1, rho=-1.0)
    with pytest.raises(ValueError, match=r"^parameter `t_bbf` must be > 0$"):
        ptc.BasinLaw([3.0, 3.0, 1.0], 0.1, 0.1, t_bbf=0.0)
    with pytest.raises(ValueError, match="Hurwitz"):
        ptc.BasinLaw([1.0, 1.0, 5.0], 0.1, 0.1)


def test_aldana_lopez(rng: np.random.Generator) -> None:
    law = ptc.AldanaLopezLaw(**AL)
    g1, g2 = ref.aldana_gammas(4.0, 0.25, 4.0, 0.25, 0.5, 3.0, 1.5)
    assert law.gamma1 == pytest.approx(g1, rel=1e-12)
    assert law.gamma2 == pytest.approx(g2, rel=1e-12)
    assert law.gamma1 == pytest.approx(3.708149, abs=1e-6)
    assert law.n == 2 and law.settling_bound == 10.0
    assert (law.alpha1, law.beta1, law.alpha2, law.beta2, law.p, law.q, law.k, law.tc1, law.tc2, law.l) == tuple(AL.values())
    x = rng.normal(size=(30, 2)) * 5
    w = ref.aldana_law(**AL)
    for kap in (1.0, 0.3, 40.0):
        np.testing.assert_allclose(law(x, kap), [w(r, kap) for r in x], rtol=1e-11)
    np.testing.assert_allclose(law.sigma(x), [ref.aldana_sigma(r, 4.0, 0.25, g1, 5.0) for r in x], rtol=1e-12)
    assert isinstance(law.sigma([1.0, 2.0]), float)
    assert law([0.0, 0.0]) == 0.0  # sign(0) = 0


def test_aldana_lopez_invalid() -> None:
    with pytest.raises(ValueError, match=r"^parameters `k`, `p`: need k\*p < 1$"):
        ptc.AldanaLopezLaw(**{**AL, "p": 1.0})
    with pytest.raises(ValueError, match=r"^parameters `k`, `q`: need k\*q > 1$"):
        ptc.AldanaLopezLaw(**{**AL, "q": 0.6})
    with pytest.raises(ValueError, match=r"^parameter `alpha1` must be > 0$"):
        ptc.AldanaLopezLaw(**{**AL, "alpha1": 0.0})
    with pytest.raises(ValueError, match=r"^parameter `l` must lie in \[0, inf\)$"):
        ptc.AldanaLopezLaw(**{**AL, "l": -1.0})
    law = ptc.AldanaLopezLaw(**AL)
    msg = r"^plant order n = 3 is not supported \(supported: n = 2 \(Aldana-López law\)\)$"
    with pytest.raises(ValueError, match=msg):
        law([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=msg):
        law.sigma(np.zeros((4, 3)))


def test_python_law() -> None:
    calls: list[tuple[np.ndarray, float]] = []

    def f(z: np.ndarray, kappa: float) -> float:
        calls.append((z.copy(), kappa))
        return float(-z[0] - 2 * z[1])

    law = ptc.PythonLaw(f, settling_bound=3.0, n=2)
    assert law.func is f and law.settling_bound == 3.0 and law.n == 2
    assert law([1.0, 1.0]) == -3.0
    np.testing.assert_array_equal(law(np.array([[1.0, 0.0], [0.0, 1.0]]), 2.0), [-1.0, -2.0])
    z, kap = calls[-1]
    assert z.dtype == np.float64 and z.shape == (2,) and kap == 2.0
    free = ptc.PythonLaw(lambda z, k: float(z.sum()))
    assert free.n is None and free([1.0, 2.0, 3.0]) == 6.0
    with pytest.raises(ValueError, match="argument `x`"):
        law([1.0, 2.0, 3.0])


class Boom(Exception):
    pass


def test_python_law_errors_propagate() -> None:
    def bad(z: np.ndarray, kappa: float) -> float:
        raise Boom("from the user law")

    with pytest.raises(Boom, match="from the user law"):
        ptc.PythonLaw(bad)([1.0])
    with pytest.raises(Boom):
        ptc.PythonLaw(bad)(np.ones((5, 2)))
    with pytest.raises(TypeError):
        ptc.PythonLaw(lambda z, k: "not a float")([1.0])
    with pytest.raises(TypeError, match="argument `func`"):
        ptc.PythonLaw(3.0)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"^parameter `settling_bound` must be > 0$"):
        ptc.PythonLaw(lambda z, k: 0.0, settling_bound=-1.0)
    with pytest.raises(ValueError, match="plant order n = 9"):
        ptc.PythonLaw(lambda z, k: 0.0, n=9)
    with pytest.raises(ValueError, match="argument `n`"):
        ptc.PythonLaw(lambda z, k: 0.0, n=-3)
    # The law works again after an exception (no stale error left behind).
    assert ptc.PythonLaw(lambda z, k: 1.5)([1.0]) == 1.5


def _module_level_law(z: np.ndarray, kappa: float) -> float:
    return float(-z[0])


def test_repr_pickle() -> None:
    laws = [
        ptc.LinearLaw([21.0, 134.75, 257.25]),
        ptc.BasinLaw([3.0, 3.0, 1.0], 3 / 22, 3 / 18, rho=578.38 / 15, t_bbf=578.38),
        ptc.BasinLaw([1.0], 0.5, 0.5),
        ptc.AldanaLopezLaw(**AL),
        ptc.PythonLaw(_module_level_law, settling_bound=2.0, n=1),
    ]
    ns = {name: getattr(ptc, name) for name in ptc.__all__} | {"_module_level_law": _module_level_law}
    for law in laws:
        x = np.linspace(-2, 3, law.n or 1)
        for other in (pickle.loads(pickle.dumps(law)), eval(repr(law).replace("<function _module_level_law", "_module_level_law #"), ns) if not isinstance(law, ptc.PythonLaw) else pickle.loads(pickle.dumps(law))):
            assert repr(other) == repr(law)
            assert other(x) == law(x)
