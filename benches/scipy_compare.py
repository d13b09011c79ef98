#!/usr/bin/env python3
"""Ex:Linear and Ex:Basin1 with scipy.integrate.solve_ivp(method="RK45",
rtol=1e-10, atol=1e-12) and a straightforward numpy right-hand side (what a
Python user writes today), timed, with nfev.

Usage: scipy_compare.py [SIM_BENCH_OUTPUT]  -- if given the output of
`cargo bench -p ptc-benches --bench sim` from the same run, prints the
wall-time and RHS-evaluation ratios against ptc-sim.

The integration is split at Tc (the user knows the controller switches
there), as ptc-sim's hard stop does. Ex:Polyakov (discontinuous sign(sigma)
law, sliding mode) is not included yet: see BENCHMARKS.md.
"""
import math
import re
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

EPS = np.finfo(float).eps


def make_rhs(tc, alpha, eta, w0, wl):
    """Closed loop x' = (x2, x3, u), u = kappa^3 (w0(z) + a_rev.z) in the
    window (z = Q^-1 Omega^-1 x, alpha = 1), u = wl(x) after it."""
    kinv0 = alpha * tc / eta
    kinv_min = kinv0 * EPS
    a_rev = np.array([0.0, 2.0 * alpha**2, 3.0 * alpha])  # prod (s + alpha (i-1)), n = 3

    def rhs(t, x):
        if t < tc:
            kinv = max(kinv0 - alpha * t, kinv_min)
            kappa = 1.0 / kinv
            y = np.array([x[0], x[1] * kinv, x[2] * kinv**2])
            z = np.array([y[0], y[1] + 0.0 * y[0], y[2] - alpha * y[1]])
            u = kappa**3 * (w0(z) + a_rev @ z)
        else:
            u = wl(x)
        return np.array([x[1], x[2], u])

    return rhs


f_lin = -np.array([257.25, 134.75, 21.0])
f_post = -np.array([6.0, 11.0, 6.0])


def w_linear(z):
    return f_lin @ z


def w_post(x):
    return f_post @ x


def sig(s, p):
    return np.sign(s) * np.abs(s) ** p


RHO = 578.38 / 15.0
K = np.array([3.0, 3.0, 1.0])
E1, E2 = 3.0 / 22.0, 3.0 / 18.0
COEF = -K[::-1] * RHO**3
SCALE = RHO ** -np.arange(3.0)
PL = (3 - 3 * E1) / (3 - np.arange(3.0) * E1)
PH = (3 + 3 * E2) / (3 + np.arange(3.0) * E2)


def w_basin(z):
    s = z * SCALE
    return COEF @ (sig(s, PL) + sig(s, PH))


EXAMPLES = [
    ("Ex:Linear", make_rhs(10.0, 1.0, 1.0, w_linear, w_post), 10.0, 15.0,
     [[50.0] * 3, [500.0] * 3, [50000.0] * 3]),
    ("Ex:Basin1", make_rhs(65.0, 1.0, -math.expm1(-15.0), w_basin, w_post), 65.0, 80.0,
     [[math.pi / 2, 5.0, 0.0], [math.pi, 10.0, 0.0], [3 * math.pi / 2, 500.0, -144e3]]),
]


def run(rhs, tc, t_end, x0):
    s1 = solve_ivp(rhs, (0.0, tc), x0, method="RK45", rtol=1e-10, atol=1e-12)
    s2 = solve_ivp(rhs, (tc, t_end), s1.y[:, -1], method="RK45", rtol=1e-10, atol=1e-12)
    return s1.nfev + s2.nfev, s1.status == 0 and s2.status == 0, s2.y[:, -1]


def parse_ptc(path):
    rows = {}
    if not path:
        return rows
    pat = re.compile(r"^\| (Ex:\w+) \| (\[.*?\]) \| [\d.]+ \| ([\d.]+) \| (\d+) \|")
    with open(path) as fh:
        for line in fh:
            m = pat.match(line)
            if m:
                rows[(m.group(1), len([r for r in rows if r[0] == m.group(1)]))] = (
                    float(m.group(3)), int(m.group(4)))
    return rows


def main():
    ptc = parse_ptc(sys.argv[1] if len(sys.argv) > 1 else None)
    print("## scipy solve_ivp RK45, rtol 1e-10, atol 1e-12, numpy RHS (best of 3)\n")
    print("| example | x0 | scipy ms | scipy nfev | ok | ptc ms | ptc RHS | wall ratio scipy/ptc | nfev ratio ptc/scipy |")
    print("|---|---|---:|---:|---|---:|---:|---:|---:|")
    for name, rhs, tc, t_end, x0s in EXAMPLES:
        for j, x0 in enumerate(x0s):
            best = math.inf
            for _ in range(3):
                t = time.perf_counter()
                nfev, ok, _ = run(rhs, tc, t_end, np.array(x0))
                best = min(best, (time.perf_counter() - t) * 1e3)
            p = ptc.get((name, j))
            if p:
                extra = f"{p[0]:.3f} | {p[1]} | {best / p[0]:.0f}x | {p[1] / nfev:.2f}x"
            else:
                extra = "- | - | - | -"
            print(f"| {name} | {x0} | {best:.1f} | {nfev} | {ok} | {extra} |")


if __name__ == "__main__":
    main()
