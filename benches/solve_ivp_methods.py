"""Which scipy ``solve_ivp`` methods follow a ptc loop through ``Tc``.

Ex:Linear from (50, 50, 50) to t = 15 at rtol 1e-8, atol 1e-10, with the
controller's own gain cap (``kappa_max`` = 4.5e14) and with
``ptc.control.capped(ctrl, 1e6)``, in one run and split at ``Tc``. Prints the
table of docs/python.md. Usage: ``python benches/solve_ivp_methods.py``
(needs ptc and scipy).
"""

from __future__ import annotations

import time
import warnings

import numpy as np
from scipy.integrate import solve_ivp

import ptc
import ptc.control


def main() -> None:
    base = ptc.examples.linear()
    x0 = [50.0, 50.0, 50.0]
    tc_end, t_end = base.switch_times[1], 15.0
    kw = {"rtol": 1e-8, "atol": 1e-10}
    print("| gain cap | method | split at Tc | status | ends at | ‖x(end)‖ | RHS evals | wall |")
    print("|---|---|---|---|---|---|---|---|")
    for cap in (None, 1e6):
        ctrl = base if cap is None else ptc.control.capped(base, cap)

        def f(t: float, x: np.ndarray, ctrl: object = ctrl) -> np.ndarray:
            return np.append(x[1:], ctrl.control(t, x))  # type: ignore[attr-defined]

        for method in ("RK45", "DOP853", "LSODA", "Radau", "BDF"):
            for split in (False, True):
                start = time.perf_counter()
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    if split:
                        a = solve_ivp(f, (0.0, tc_end), x0, method=method, **kw)
                        b = a if a.status != 0 else solve_ivp(f, (tc_end, t_end), a.y[:, -1], method=method, **kw)
                        nfev = a.nfev + (b.nfev if b is not a else 0)
                    else:
                        b = solve_ivp(f, (0.0, t_end), x0, method=method, **kw)
                        nfev = b.nfev
                wall = time.perf_counter() - start
                label = "4.5e14 (own)" if cap is None else f"{cap:.0e}"
                print(
                    f"| {label} | {method} | {'yes' if split else 'no'} | {b.status} | "
                    f"{b.t[-1]:.12g} | {np.linalg.norm(b.y[:, -1]):.1e} | {nfev} | {wall:.2f} s |"
                )


if __name__ == "__main__":
    main()
