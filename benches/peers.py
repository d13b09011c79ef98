#!/usr/bin/env python3
"""ptc against the strongest compiled peers, in one run: numbalsoda's LSODA
and DOP853 with a numba cfunc right-hand side of the same closed loop,
`ptc.simulate` (native law) from Python, and the Rust rows of the same run
(`cargo bench -p ptc-benches --bench peers`: ptc-sim and ode_solvers'
Dopri5 / Dop853; `cargo bench -p ptc-benches --bench sim`: the sweep).

Usage:
  peers.py PEERS_RS_OUTPUT SIM_OUTPUT [--markdown OUT.md] [--splice BENCHMARKS.md]

The closed loops are the paper's, at rtol 1e-10, atol 1e-12, from the
paper's initial states, to the same end time as ptc: Ex:Linear to t = 15 and
its window to 9.999, Ex:Basin1 to 80, Ex:Polyakov (delta = sin(2 pi t / 5))
redesigned and autonomous to 15. The cfuncs are the laws of
benches/scipy_compare.py (kappa = 1 / max(alpha Tc/eta - alpha t,
(alpha Tc/eta) eps): ptc's default kappa_max = eta / (alpha Tc eps)),
counting their own calls. The peers' runs are split at Tc (the user knows
the controller switches there; ptc's hard stop does the same); a piece that
fails hands its last evaluated state to the next one. mxstep (steps per
piece) is 100000, as ode_solvers' step limit.

Per peer and state: wall (min / median over the repeats), RHS evaluations,
whether every piece finished, the settling time |x| <= 1e-6 first reached
(from the peer's own interpolant on output grids refined three times by
1000, resolution (b - a) 1e-9) against ptc's, and where a failed piece
stopped (the last time its RHS was evaluated at).

--markdown writes the summary (the goals of the peers issue, met or missed
in this run) and every row as Markdown; --splice replaces the text between
the markers `<!-- peers:begin -->` and `<!-- peers:end -->` of the given
file with it, so the BENCHMARKS.md table is the run's output.
"""
import argparse
import ctypes
import datetime
import math
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np
from numba import carray, cfunc

import ptc
from numbalsoda import dop853, lsoda, lsoda_sig

RTOL, ATOL = 1e-10, 1e-12
SETTLE_EPS = 1e-6
MXSTEP = 100000
EPS = np.finfo(float).eps
REPS = 7
STALL_REPS = 3  # Ex:Polyakov: the stalled peers take long

# --- the closed loops as numba cfuncs ----------------------------------------
#
# p: [evaluation count, t of the last evaluation, its state (n)].

LIN_TC, LIN_KINV0 = 10.0, 10.0  # alpha = eta = 1
LIN_F = (-257.25, -134.75, -21.0)
LIN_POST = (-6.0, -11.0, -6.0)


@cfunc(lsoda_sig)
def rhs_linear(t, u_, du_, p_):
    u = carray(u_, (3,))
    du = carray(du_, (3,))
    p = carray(p_, (5,))
    p[0] += 1.0
    p[1] = t
    p[2], p[3], p[4] = u[0], u[1], u[2]
    if t < LIN_TC:
        kinv = max(LIN_KINV0 - t, LIN_KINV0 * 2.220446049250313e-16)
        kappa = 1.0 / kinv
        z0, y1, y2 = u[0], u[1] * kinv, u[2] * kinv * kinv
        z1, z2 = y1, y2 - y1
        w = LIN_F[0] * z0 + LIN_F[1] * z1 + LIN_F[2] * z2 + 2.0 * z1 + 3.0 * z2
        c = kappa * kappa * kappa * w
    else:
        c = LIN_POST[0] * u[0] + LIN_POST[1] * u[1] + LIN_POST[2] * u[2]
    du[0], du[1], du[2] = u[1], u[2], c


BAS_TC = 65.0
BAS_ETA = -math.expm1(-15.0)
BAS_KINV0 = BAS_TC / BAS_ETA
RHO = 578.38 / 15.0
E1, E2 = 3.0 / 22.0, 3.0 / 18.0
BAS_COEF = (-1.0 * RHO**3, -3.0 * RHO**3, -3.0 * RHO**3)  # -K[::-1] rho^3, K = (3, 3, 1)
BAS_SCALE = (1.0, 1.0 / RHO, 1.0 / RHO**2)
BAS_PL = tuple((3 - 3 * E1) / (3 - i * E1) for i in range(3))
BAS_PH = tuple((3 + 3 * E2) / (3 + i * E2) for i in range(3))


@cfunc(lsoda_sig)
def rhs_basin(t, u_, du_, p_):
    u = carray(u_, (3,))
    du = carray(du_, (3,))
    p = carray(p_, (5,))
    p[0] += 1.0
    p[1] = t
    p[2], p[3], p[4] = u[0], u[1], u[2]
    if t < BAS_TC:
        kinv = max(BAS_KINV0 - t, BAS_KINV0 * 2.220446049250313e-16)
        kappa = 1.0 / kinv
        z0, y1, y2 = u[0], u[1] * kinv, u[2] * kinv * kinv
        z = (z0, y1, y2 - y1)
        w = 0.0
        for i in range(3):
            s = z[i] * BAS_SCALE[i]
            a = abs(s)
            sg = 1.0 if s > 0 else (-1.0 if s < 0 else 0.0)
            w += BAS_COEF[i] * sg * (a ** BAS_PL[i] + a ** BAS_PH[i])
        w += 2.0 * z[1] + 3.0 * z[2]
        c = kappa * kappa * kappa * w
    else:
        c = LIN_POST[0] * u[0] + LIN_POST[1] * u[1] + LIN_POST[2] * u[2]
    du[0], du[1], du[2] = u[1], u[2], c


A1, B1, A2, B2, PP, QQ, KP, TC1, TC2, LP = 4.0, 0.25, 4.0, 0.25, 0.5, 3.0, 1.5, 5.0, 5.0, 1.0
G1 = math.gamma(0.25) ** 2 / (2 * math.sqrt(A1) * math.gamma(0.5)) * (A1 / B1) ** 0.25
MP, MQ = (1 - KP * PP) / (QQ - PP), (KP * QQ - 1) / (QQ - PP)
G2 = math.gamma(MP) * math.gamma(MQ) / (A2**KP * math.gamma(KP) * (QQ - PP)) * (A2 / B2) ** MP
C_SIGMA, C_REACH, C_Z1 = 2 * G1**2 / TC1**2, G2 / TC2, G1**2 / (2 * TC1**2)
POL_TC = 10.0
POL_KINV0 = POL_TC / -math.expm1(-10.0)
TWO_PI_5 = 2.0 * math.pi / 5.0


@cfunc(lsoda_sig)
def rhs_polyakov(t, u_, du_, p_):
    u = carray(u_, (2,))
    du = carray(du_, (2,))
    p = carray(p_, (4,))
    p[0] += 1.0
    p[1] = t
    p[2], p[3] = u[0], u[1]
    if t < POL_TC:
        kinv = max(POL_KINV0 - t, POL_KINV0 * 2.220446049250313e-16)
        kappa = 1.0 / kinv
    else:
        kinv, kappa = 1.0, 1.0
    z1, z2 = u[0], u[1] * kinv
    v = z2 * abs(z2) + C_SIGMA * (A1 * z1 + B1 * z1 * z1 * z1)
    s = z2 + math.copysign(math.sqrt(abs(v)), v)
    m = abs(s)
    mag = (C_REACH * (A2 * m**PP + B2 * m**QQ) ** KP + C_Z1 * (A1 + 3 * B1 * z1 * z1)
           + LP / (kappa * kappa))
    w = -mag * (1.0 if s > 0 else (-1.0 if s < 0 else 0.0))
    c = kappa * kappa * (w + z2) if t < POL_TC else w
    du[0], du[1] = u[1], c + math.sin(TWO_PI_5 * t)


@cfunc(lsoda_sig)
def rhs_polyakov_auto(t, u_, du_, p_):
    u = carray(u_, (2,))
    du = carray(du_, (2,))
    p = carray(p_, (4,))
    p[0] += 1.0
    p[1] = t
    p[2], p[3] = u[0], u[1]
    z1, z2 = u[0], u[1]
    v = z2 * abs(z2) + C_SIGMA * (A1 * z1 + B1 * z1 * z1 * z1)
    s = z2 + math.copysign(math.sqrt(abs(v)), v)
    m = abs(s)
    mag = C_REACH * (A2 * m**PP + B2 * m**QQ) ** KP + C_Z1 * (A1 + 3 * B1 * z1 * z1) + LP
    w = -mag * (1.0 if s > 0 else (-1.0 if s < 0 else 0.0))
    du[0], du[1] = u[1], w + math.sin(TWO_PI_5 * t)


LIN_X0 = [[50.0] * 3, [500.0] * 3, [50000.0] * 3]
BAS_X0 = [[math.pi / 2, 5.0, 0.0], [math.pi, 10.0, 0.0], [3 * math.pi / 2, 500.0, -144e3]]
POL_X0 = [[1.0, 1.0], [10.0, 10.0], [100.0, 100.0]]
SINE = ptc.disturbance.sine(1.0, 5.0)

# name, cfunc, Tc (None: no split), t_end, x0s, ptc controller, disturbance
EXAMPLES = [
    ("Ex:Linear", rhs_linear, LIN_TC, 15.0, LIN_X0, ptc.examples.linear(), None),
    ("Ex:Linear_window", rhs_linear, LIN_TC, 9.999, LIN_X0, ptc.examples.linear(), None),
    ("Ex:Basin1", rhs_basin, BAS_TC, 80.0, BAS_X0, ptc.examples.basin(), None),
    ("Ex:Polyakov", rhs_polyakov, POL_TC, 15.0, POL_X0, ptc.examples.polyakov(), SINE),
    ("Ex:Polyakov_autonomous", rhs_polyakov_auto, None, 15.0, POL_X0,
     ptc.examples.polyakov_autonomous(), SINE),
]

PEERS = {"numbalsoda LSODA": lsoda, "numbalsoda DOP853": dop853}


def check_laws(rng=np.random.default_rng(0), count=200):
    """Each cfunc's control equals ptc's own (`controller.control`) at random
    (t, x), in the window and after it: relative 1e-9 (the same formulas in
    another order of operations; the largest difference seen is ~1e-13).
    Returns the largest relative difference."""
    worst = 0.0
    dptr = ctypes.POINTER(ctypes.c_double)
    for name, fn, tc, t_end, x0s, ctrl, dist in EXAMPLES:
        n = len(x0s[0])
        scale = np.max(np.abs(np.array(x0s)), axis=0)
        for _ in range(count):
            t = rng.uniform(0.0, t_end)
            x = rng.uniform(-1.0, 1.0, n) * scale * rng.choice([1e-6, 1e-2, 1.0])
            du, p = np.zeros(n), np.zeros(2 + n)
            fn.ctypes(t, x.ctypes.data_as(dptr), du.ctypes.data_as(dptr), p.ctypes.data_as(dptr))
            u = du[-1] - (0.0 if dist is None else math.sin(TWO_PI_5 * t))
            ref = ctrl.control(t, x)
            rel = abs(u - ref) / max(abs(ref), 1e-300)
            worst = max(worst, rel)
            if rel > 1e-9:
                sys.exit(f"{name}: the cfunc's law differs from ptc's at t = {t}, x = {x}: "
                         f"{u} against {ref}")
    return worst


def pieces(tc, t_end):
    return [(0.0, tc), (tc, t_end)] if tc is not None and tc < t_end else [(0.0, t_end)]


class QuietStdout:
    """Sends file descriptors 1 and 2 to /dev/null while open: the peers' C
    and Fortran codes print their failures there ("more than nmax steps");
    the failure is reported in the table instead."""

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        self.saved = [os.dup(1), os.dup(2)]
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        os.close(null)

    def __exit__(self, *exc):
        for fd, saved in zip((1, 2), self.saved):
            os.dup2(saved, fd)
            os.close(saved)


def run_peer(solve, fptr, x0, parts, grids=None):
    """One run over `parts`. `grids` (one t_eval per piece, or None for the
    piece's end only) are the output times. Returns (evals, finished,
    outputs [(t_eval, usol, ok)], where the first failed piece stopped)."""
    n = len(x0)
    y = np.array(x0, float)
    evals, finished, outs, stop = 0, True, [], None
    for k, (a, b) in enumerate(parts):
        p = np.zeros(2 + n)
        te = np.array([a, b]) if grids is None or grids[k] is None else grids[k]
        usol, ok = solve(fptr, y, te, p, RTOL, ATOL, MXSTEP)
        evals += int(p[0])
        outs.append((te, usol, ok))
        if ok:
            y = usol[-1].copy()
        else:
            finished = False
            stop = stop if stop is not None else p[1]
            y = p[2:].copy()
    return evals, finished, outs, stop


def first_below(te, usol, ok, stop):
    """Index of the first output with |x| <= eps (outputs past a failure's
    stopping time are not valid)."""
    for i, t in enumerate(te):
        if not ok and t > stop:
            return None
        if np.linalg.norm(usol[i]) <= SETTLE_EPS:
            return i
    return None


def settle_peer(solve, fptr, x0, parts):
    """The settling time from the peer's output: the first output with
    |x| <= eps on a grid of 1001 times per piece, then three times on a grid
    of 1001 times between it and the output before it."""
    for k, (a, b) in enumerate(parts):
        lo, hi, found = a, b, None
        for _ in range(4):
            grid = np.linspace(lo, hi, 1001)
            te = grid if lo == a else np.concatenate(([a], grid))
            grids = [None] * (k + 1)
            grids[k] = te
            _, _, outs, stop = run_peer(solve, fptr, x0, parts[: k + 1], grids)
            te, usol, ok = outs[k]
            i = first_below(te, usol, ok, math.inf if stop is None else stop)
            if i is None:
                break
            found = te[i]
            if i == 0 or te[i - 1] == a and lo != a:
                break
            lo, hi = te[i - 1], te[i]
        if found is not None:
            return found
    return None


def timed(f, reps):
    walls, r = [], None
    for _ in range(reps):
        t0 = time.perf_counter()
        r = f()
        walls.append((time.perf_counter() - t0) * 1e3)
    return min(walls), statistics.median(walls), r


def parse_rust(path):
    """(example, x0 index, code) -> (min ms, median ms, evals, finished,
    settle, note) from the peers bench."""
    rows, count = {}, {}
    pat = re.compile(r"^\| (Ex:\w+) \| (\[.*?\]) \| [\d.]+ \| ([^|]+?) \| ([\d.]+) \| ([\d.]+) "
                     r"\| (\d+) \| (true|false) \| ([^|]+?) \| ([^|]*?) ?\|$")
    with open(path) as fh:
        for line in fh:
            m = pat.match(line.rstrip("\n"))
            if not m:
                continue
            name, x0, code = m.group(1), m.group(2), m.group(3)
            j = count.setdefault((name, x0), len([k for k in count if k[0] == name]))
            s = m.group(8).strip()
            rows[(name, j, code)] = (float(m.group(4)), float(m.group(5)), int(m.group(6)),
                                     m.group(7) == "true", None if s == "-" else float(s),
                                     m.group(9).strip())
    return rows


def parse_sweep(path):
    """(threads, states/s) rows of the sim bench's sweep table."""
    out, on = [], False
    with open(path) as fh:
        for line in fh:
            if line.startswith("## Sweep"):
                on = True
            elif on:
                m = re.match(r"^\| (\d+) \| [\d.]+ \| (\d+) \|", line)
                if m:
                    out.append((int(m.group(1)), float(m.group(2))))
    return out


def fmt_settle(s, ref):
    if s is None:
        return "-"
    if ref is None:
        return f"{s:.9f}"
    return f"{s:.9f} ({abs(s - ref) / ref:.0e})"


def verdict(finished, settle, ref, note):
    """How the peer settles the closed loop, in words."""
    if not finished:
        if settle is not None and ref is not None and abs(settle - ref) <= 1e-6 * ref:
            return f"a piece fails ({note}); the next piece, restarted, settles right"
        return f"fails: {note}"
    if ref is None or settle is None:
        return "finishes" if settle == ref else "finishes, wrong settle (silently)"
    rel = abs(settle - ref) / ref
    return "correct" if rel <= 1e-6 else f"finishes, settle off by {rel:.0e} (silently wrong)"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("peers_rs")
    ap.add_argument("sim")
    ap.add_argument("--markdown")
    ap.add_argument("--splice")
    args = ap.parse_args()
    load0 = os.getloadavg()
    law_diff = check_laws()
    rust = parse_rust(args.peers_rs)
    sweep = parse_sweep(args.sim)
    rows = []  # (example, x0, code, min, median, evals, finished, settle, ref, note)
    for name, fn, tc, t_end, x0s, ctrl, dist in EXAMPLES:
        parts = pieces(tc, t_end)
        reps = STALL_REPS if name.startswith("Ex:Polyakov") else REPS
        for j, x0 in enumerate(x0s):
            rs = rust.get((name, j, "ptc-sim"))
            ref = rs[4] if rs else None
            if rs:
                rows.append((name, x0, "ptc-sim (Rust)", rs[0], rs[1], rs[2], rs[3], rs[4], ref, ""))
            x = np.array(x0, float)
            lo, med, r = timed(lambda: ptc.simulate(ctrl, x, t_end, disturbance=dist,
                                                    rtol=RTOL, atol=ATOL), REPS)
            rows.append((name, x0, "ptc.simulate (Python)", lo, med, r.stats["rhs_evals"], True,
                         r.settling.get(SETTLE_EPS), ref, ""))
            for code in ("ode_solvers Dopri5", "ode_solvers Dop853"):
                q = rust.get((name, j, code))
                if q:
                    rows.append((name, x0, code + " (Rust)", q[0], q[1], q[2], q[3], q[4], ref,
                                 q[5]))
            for code, solve in PEERS.items():
                with QuietStdout():
                    run_peer(solve, fn.address, x0, parts)  # compiles / warms up
                    lo, med, (ev, fin, _, stop) = timed(
                        lambda: run_peer(solve, fn.address, x0, parts), reps)
                    s = settle_peer(solve, fn.address, x0, parts)
                note = "" if fin else f"piece stopped at t = {stop:.6g}"
                rows.append((name, x0, code, lo, med, ev, fin, s, ref, note))
                if len(parts) > 1:
                    # The same peer not split at Tc: what the split is for.
                    whole = [(0.0, t_end)]
                    with QuietStdout():
                        lo, med, (ev, fin, _, stop) = timed(
                            lambda: run_peer(solve, fn.address, x0, whole), STALL_REPS)
                        s = settle_peer(solve, fn.address, x0, whole)
                    note = "" if fin else f"stopped at t = {stop:.6g}"
                    rows.append((name, x0, code + ", not split", lo, med, ev, fin, s, ref, note))
            print(f"# {name} {x0} done", file=sys.stderr)
    meta = run_meta(load0, os.getloadavg()) + (
        f" The cfuncs' laws equal ptc's `control` at 200 random (t, x) per example to "
        f"{law_diff:.1e} relative.")
    md = meta + "\n\n" + markdown(rows, sweep)
    print(md)
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(md + "\n")
    if args.splice:
        splice(args.splice, md)


def run_meta(load0, load1):
    """Date, commit, machine and load of the run."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        head = "-"
    cpu = "-"
    try:
        with open("/proc/cpuinfo") as fh:
            cpu = next((ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name")),
                       "-")
    except OSError:
        pass
    loaded = max(load0[0], load1[0]) > 1.5
    return (f"Run of {datetime.date.today()}, HEAD `{head}`, {os.cpu_count()} cores ({cpu}); "
            f"1-minute load average {load0[0]:.1f} at the start of the Python part, "
            f"{load1[0]:.1f} at its end"
            + (" (**loaded machine**: wall times and their ratios are not idle-machine "
               "numbers; RHS evaluations are)." if loaded else "."))


def ratio_range(v):
    fmt = (lambda r: f"{r:.2f}") if min(v) >= 0.01 else (lambda r: f"{r:.1e}")
    return f"{fmt(min(v))}–{fmt(max(v))}x" if len(v) > 1 else f"{fmt(v[0])}x"


def eligible(row):
    """A peer's run counts against ptc when every piece finished, or when a
    piece failed but the run still settles within 1e-6 relative of ptc."""
    fin, s, ref = row[6], row[7], row[8]
    return fin or (s is not None and ref is not None and abs(s - ref) <= 1e-6 * ref)


def markdown(rows, sweep):
    out = []
    peers = ("ode_solvers Dopri5 (Rust)", "ode_solvers Dop853 (Rust)", "numbalsoda LSODA",
             "numbalsoda DOP853")
    goals = []
    names = []
    for r in rows:
        if r[0] not in names:
            names.append(r[0])
    wall_ok = rhs_ok = py_ok = True
    for name in names:
        wall_r, rhs_r, py_r, best_w, best_e = [], [], [], set(), set()
        for x0 in [r[1] for r in rows if r[0] == name and r[2] == "ptc-sim (Rust)"]:
            sel = [r for r in rows if r[0] == name and r[1] == x0]
            me = next(r for r in sel if r[2] == "ptc-sim (Rust)")
            pyr = next(r for r in sel if r[2] == "ptc.simulate (Python)")
            py_r.append(pyr[3] / me[3])
            ok = [r for r in sel if r[2] in peers and eligible(r)]
            if ok:
                bw = min(ok, key=lambda r: r[3])
                be = min(ok, key=lambda r: r[5])
                best_w.add(bw[2])
                best_e.add(be[2])
                wall_r.append(me[3] / bw[3])
                rhs_r.append(me[5] / be[5])
        if wall_r:
            w_met, e_met = max(wall_r) <= 0.8, max(rhs_r) <= 1.0
            wall_ok &= w_met
            rhs_ok &= e_met
            goals.append(f"| {name}: wall ≤ 0.8x best peer | {ratio_range(wall_r)} "
                         f"(best: {', '.join(sorted(best_w))}) | {'met' if w_met else 'missed'} |")
            goals.append(f"| {name}: RHS ≤ 1.0x best peer | {ratio_range(rhs_r)} "
                         f"(fewest: {', '.join(sorted(best_e))}) | {'met' if e_met else 'missed'} |")
        else:
            # No peer gives an answer: ptc's time against the fastest peer
            # run, stalled or failed, for scale.
            stalled = []
            for x0 in [r[1] for r in rows if r[0] == name and r[2] == "ptc-sim (Rust)"]:
                sel = [r for r in rows if r[0] == name and r[1] == x0]
                me = next(r for r in sel if r[2] == "ptc-sim (Rust)")
                others = [r for r in sel if r[2] in peers]
                if others:
                    stalled.append(me[3] / min(r[3] for r in others))
            scale = f"; ptc / the fastest failed peer run: {ratio_range(stalled)}" if stalled else ""
            goals.append(f"| {name}: against the best peer | no peer finishes{scale} "
                         f"| met (no peer) |")
        p_met = max(py_r) <= 1.3
        py_ok &= p_met
        goals.append(f"| {name}: ptc.simulate ≤ 1.3x Rust | {ratio_range(py_r)} "
                     f"| {'met' if p_met else 'missed'} |")
    all_threads = max(sweep, default=(0, 0.0))
    if sweep:
        s_met = all_threads[1] >= 4000
        goals.append(f"| Sweep ≥ 4000 Ex:Basin1 states/s | {all_threads[1]:.0f} on "
                     f"{all_threads[0]} threads (sim bench, its settings) "
                     f"| {'met' if s_met else 'missed'} |")
    out.append("| goal | measured in this run | |")
    out.append("|---|---|---|")
    out.extend(goals)
    out.append("")
    out.append("The best peer of a state is the fastest (fewest RHS evaluations) of the peers, "
               "split at Tc, that finish every piece or settle within 1e-6 of ptc anyway; ratios are ptc-sim (Rust) over it, per "
               "state, the range over the example's states. The rows \"not split\" are the "
               "same peer over [0, t_end] in one piece (not counted as peers).")
    out.append("")
    out.append("| example | x0 | code | wall min ms | wall median ms | RHS evals | settle(1e-6) "
               "(rel. to ptc) | verdict |")
    out.append("|---|---|---|---:|---:|---:|---:|---|")
    for name, x0, code, lo, med, ev, fin, s, ref, note in rows:
        v = "reference" if code == "ptc-sim (Rust)" else verdict(fin, s, ref, note)
        out.append(f"| {name} | {x0} | {code} | {lo:.4g} | {med:.4g} | {ev} "
                   f"| {fmt_settle(s, ref if code != 'ptc-sim (Rust)' else None)} | {v} |")
    return "\n".join(out)


def splice(path, md):
    with open(path) as fh:
        text = fh.read()
    begin, end = "<!-- peers:begin -->", "<!-- peers:end -->"
    i, k = text.find(begin), text.find(end)
    if i < 0 or k < i:
        sys.exit(f"{path}: markers {begin} / {end} not found")
    text = text[: i + len(begin)] + "\n" + md + "\n" + text[k:]
    with open(path, "w") as fh:
        fh.write(text)


if __name__ == "__main__":
    main()
