//! ptc-sim against a compiled Rust peer, `ode_solvers` (Dopri5, Dop853),
//! on the same closed loops: the right-hand side of the peer is
//! `x' = (x2, …, xn, u(t, x) + δ(t))` with `u` ptc's own controller
//! ([`Controller::control`], so the same law, the same `kappa_max`),
//! integrated at rtol 1e-10, atol 1e-12 to the same end time, split at `Tc`
//! (the user knows the controller switches there; ptc-sim's hard stop does
//! the same). A piece that fails goes on from the last accepted step (the
//! next piece starts there), as `benches/scipy_compare.py` does. The peers
//! run with the crate's default parameters but for its stiffness test,
//! which is off (it would end the runs early).
//!
//! Each row gives the wall time (min and median over the repeats), the RHS
//! evaluations (every call, counted by the right-hand side itself), whether
//! every piece finished (else the peer's error), and the settling time
//! `‖x‖₂ <= 1e-6` first reached: for the peers from the accepted steps,
//! refined by bisection on the cubic Hermite interpolant of the step (the
//! steps' states and derivatives).
//!
//! `cargo bench -p ptc-benches --bench peers`
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    missing_docs
)]

use nalgebra::SVector;
use ode_solvers::{Dop853, Dopri5, OutputType, System};
use ptc_core::{examples, Controller, SwitchingController};
use ptc_sim::closed_loop::{simulate, SimOptions, DEFAULT_ATOL, DEFAULT_RTOL};
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance};
use std::cell::Cell;
use std::time::Instant;

/// The settling threshold of the tables.
const SETTLE_EPS: f64 = 1e-6;

/// The peers' step limit per piece (`ode_solvers`' default).
const MAX_STEPS: u32 = 100_000;

/// `n_stiff` of `ode_solvers` (its stiffness test every `n_stiff` accepted
/// steps): never. With its default (1000) the crate ends a run with
/// "The problem seems to become stiff" (Hairer's code only warns): Dop853
/// within t < 0.1 on Ex:Linear, Dopri5 just before Tc on Ex:Basin1.
const NO_STIFFNESS_TEST: u32 = u32::MAX;

/// End of the Ex:Linear window rows (`Tc = 10`), as in `benches/sim.rs`.
const LINEAR_WINDOW_END: f64 = 9.999;

/// The closed loop of `ctrl` under `dist` as an `ode_solvers` system, with
/// its RHS evaluations counted.
struct Loop<'a, C, const N: usize> {
    ctrl: &'a C,
    dist: &'a BuiltinDisturbance,
    evals: &'a Cell<usize>,
}

impl<C: Controller<f64, N>, const N: usize> System<f64, SVector<f64, N>> for Loop<'_, C, N> {
    fn system(&self, t: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        self.evals.set(self.evals.get() + 1);
        for i in 0..N - 1 {
            dy[i] = y[i + 1];
        }
        dy[N - 1] = self.ctrl.control(t, y) + self.dist.eval(t);
    }
}

/// The peer integrators.
#[derive(Clone, Copy)]
enum Peer {
    Dopri5,
    Dop853,
}

impl Peer {
    fn name(self) -> &'static str {
        match self {
            Peer::Dopri5 => "ode_solvers Dopri5",
            Peer::Dop853 => "ode_solvers Dop853",
        }
    }
}

/// One run of a peer: accepted steps `(t, x)`, RHS evaluations, and the
/// errors of the pieces that failed (with each piece's interval).
struct PeerRun<const N: usize> {
    t: Vec<f64>,
    x: Vec<SVector<f64, N>>,
    evals: usize,
    error: Option<String>,
}

/// Integrates `ctrl` under `dist` from `x0` over `pieces` with `peer`.
fn run_peer<C: Controller<f64, N>, const N: usize>(
    peer: Peer,
    ctrl: &C,
    dist: &BuiltinDisturbance,
    x0: [f64; N],
    pieces: &[(f64, f64)],
) -> PeerRun<N> {
    let mut out = PeerRun {
        t: vec![pieces[0].0],
        x: vec![SVector::from(x0)],
        evals: 0,
        error: None,
    };
    let mut y = SVector::from(x0);
    for &(a, b) in pieces {
        let evals = Cell::new(0);
        let sys = Loop {
            ctrl,
            dist,
            evals: &evals,
        };
        let (res, xs, ys) = match peer {
            Peer::Dopri5 => {
                // The crate's defaults (safety 0.9, β 0.04, factors 0.2 … 10,
                // h_max the span, h from its initial-step guess, 100000
                // steps) but for the stiffness test, which would end the run.
                let mut s = Dopri5::from_param(
                    sys,
                    a,
                    b,
                    b - a,
                    y,
                    DEFAULT_RTOL,
                    DEFAULT_ATOL,
                    0.9,
                    0.04,
                    0.2,
                    10.0,
                    b - a,
                    0.0,
                    MAX_STEPS,
                    NO_STIFFNESS_TEST,
                    OutputType::Sparse,
                );
                let r = s.integrate();
                let (xs, ys) = s.results().get();
                (r.map(|_| ()), xs.clone(), ys.clone())
            }
            Peer::Dop853 => {
                // The crate's defaults (safety 0.9, β 0, factors 0.333 … 6),
                // again without the stiffness test.
                let mut s = Dop853::from_param(
                    sys,
                    a,
                    b,
                    b - a,
                    y,
                    DEFAULT_RTOL,
                    DEFAULT_ATOL,
                    0.9,
                    0.0,
                    0.333,
                    6.0,
                    b - a,
                    0.0,
                    MAX_STEPS,
                    NO_STIFFNESS_TEST,
                    OutputType::Sparse,
                );
                let r = s.integrate();
                let (xs, ys) = s.results().get();
                (r.map(|_| ()), xs.clone(), ys.clone())
            }
        };
        out.evals += evals.get();
        // The first result is the piece's initial state (already stored).
        out.t.extend(xs.iter().skip(1));
        out.x.extend(ys.iter().skip(1));
        if let Some(last) = ys.last() {
            y = *last;
        }
        if let Err(e) = res {
            let msg = format!("[{a}, {b}]: {e}");
            out.error = Some(match out.error.take() {
                Some(prev) => format!("{prev}; {msg}"),
                None => msg,
            });
        }
    }
    out
}

/// The first `t` with `‖x(t)‖₂ <= eps` along the accepted steps, refined
/// on the step's cubic Hermite interpolant (derivatives from the RHS).
fn settle<C: Controller<f64, N>, const N: usize>(
    ctrl: &C,
    dist: &BuiltinDisturbance,
    run: &PeerRun<N>,
    eps: f64,
) -> Option<f64> {
    let k = run.x.iter().position(|x| x.norm() <= eps)?;
    if k == 0 {
        return Some(run.t[0]);
    }
    let (t0, t1) = (run.t[k - 1], run.t[k]);
    let (y0, y1) = (run.x[k - 1], run.x[k]);
    let evals = Cell::new(0);
    let sys = Loop {
        ctrl,
        dist,
        evals: &evals,
    };
    let (mut f0, mut f1) = (SVector::zeros(), SVector::zeros());
    sys.system(t0, &y0, &mut f0);
    sys.system(t1, &y1, &mut f1);
    let h = t1 - t0;
    let at = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        y0 * (2.0 * s3 - 3.0 * s2 + 1.0)
            + f0 * (h * (s3 - 2.0 * s2 + s))
            + y1 * (-2.0 * s3 + 3.0 * s2)
            + f1 * (h * (s3 - s2))
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if at(mid).norm() <= eps {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(t0 + hi * h)
}

/// Min and median of `v` (ms).
fn min_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[0], v[v.len() / 2])
}

/// One Markdown row.
#[allow(clippy::too_many_arguments)]
fn print_row<const N: usize>(
    name: &str,
    x0: [f64; N],
    t_end: f64,
    code: &str,
    wall: (f64, f64),
    evals: usize,
    error: Option<&str>,
    settle: Option<f64>,
) {
    let settle = settle.map_or("-".to_string(), |s| format!("{s:?}"));
    println!(
        "| {name} | {x0:?} | {t_end} | {code} | {:.4} | {:.4} | {evals} | {} | {settle} | {} |",
        wall.0,
        wall.1,
        error.is_none(),
        error.unwrap_or("")
    );
}

/// The rows of one example: ptc-sim (`reps` repeats), then each peer
/// (`peer_reps`), from each of `x0s`.
fn example<C, const N: usize>(
    name: &str,
    ctrl: &C,
    dist: &BuiltinDisturbance,
    x0s: &[[f64; N]],
    t_end: f64,
    (reps, peer_reps): (usize, usize),
) where
    C: SwitchingController<f64, N>,
{
    // Split at the controller's switch times (`t0 = 0` and `t0 + Tc`)
    // inside the run.
    let mut pieces = vec![(0.0, t_end)];
    for t in ctrl.switch_times().into_iter().flatten() {
        if t > 0.0 && t < t_end {
            let last = pieces.len() - 1;
            pieces[last].1 = t;
            pieces.push((t, t_end));
        }
    }
    let mut opts = SimOptions::new(0.0, t_end);
    opts.rtol = DEFAULT_RTOL;
    opts.atol = DEFAULT_ATOL;
    opts.record_steps = false;
    for &x0 in x0s {
        let mut walls = Vec::with_capacity(reps);
        let mut last = None;
        for _ in 0..reps {
            let start = Instant::now();
            let r = simulate(ctrl, dist, SVector::from(x0), &opts).expect("simulate");
            walls.push(start.elapsed().as_secs_f64() * 1e3);
            last = Some(std::hint::black_box(r));
        }
        let r = last.expect("one run");
        let settle_ptc = r.settling_time(SETTLE_EPS);
        let evals = r.stats.ode.rhs_evals;
        print_row(
            name,
            x0,
            t_end,
            "ptc-sim",
            min_median(walls),
            evals,
            None,
            settle_ptc,
        );
        for peer in [Peer::Dopri5, Peer::Dop853] {
            let mut walls = Vec::with_capacity(peer_reps);
            let mut last = None;
            for _ in 0..peer_reps {
                let start = Instant::now();
                let r = run_peer(peer, ctrl, dist, x0, &pieces);
                walls.push(start.elapsed().as_secs_f64() * 1e3);
                last = Some(std::hint::black_box(r));
            }
            let r = last.expect("one run");
            let s = settle(ctrl, dist, &r, SETTLE_EPS);
            let err = r.error.as_deref();
            print_row(
                name,
                x0,
                t_end,
                peer.name(),
                min_median(walls),
                r.evals,
                err,
                s,
            );
        }
    }
}

fn main() {
    // `PEERS_REPS`: repeats per row (default 7; the stalling Ex:Polyakov
    // peers take 3).
    let reps = std::env::var("PEERS_REPS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(7);
    println!(
        "## ptc-sim against ode_solvers, rtol {DEFAULT_RTOL:e}, atol {DEFAULT_ATOL:e} \
         (min / median of {reps}, Ex:Polyakov peers of {}; peers split at Tc)\n",
        reps.min(3)
    );
    println!("| example | x0 | t_end | code | wall min ms | wall median ms | RHS evals | finished | settle(1e-6) | note |");
    println!("|---|---|---:|---|---:|---:|---:|---|---:|---|");
    let zero = BuiltinDisturbance::Zero;
    let sine = BuiltinDisturbance::Sine {
        amplitude: examples::POLYAKOV_L,
        period: 5.0,
        phase: 0.0,
    };
    let lin = examples::linear::<f64>().unwrap();
    let all = (reps, reps);
    example("Ex:Linear", &lin, &zero, &examples::LINEAR_X0, 15.0, all);
    let (x0s, end) = (&examples::LINEAR_X0, LINEAR_WINDOW_END);
    example("Ex:Linear_window", &lin, &zero, x0s, end, all);
    let bas = examples::basin::<f64>().unwrap();
    example("Ex:Basin1", &bas, &zero, &examples::BASIN_X0, 80.0, all);
    let pol = examples::polyakov::<f64>().unwrap();
    let x0s = &examples::POLYAKOV_X0;
    // The peers stall at sliding onset (up to their 100000-step limit):
    // fewer repeats of them.
    let few = (reps, reps.min(3));
    example("Ex:Polyakov", &pol, &sine, x0s, 15.0, few);
    let pol_auto = examples::polyakov_autonomous::<f64>().unwrap();
    example("Ex:Polyakov_autonomous", &pol_auto, &sine, x0s, 15.0, few);
}
