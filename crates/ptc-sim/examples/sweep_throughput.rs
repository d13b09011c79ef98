//! Sweep throughput: 10,000 random initial states of Ex:Basin1 in the box
//! `[-5, 5] x [-50, 50] x [-500, 500]`, on 1 thread and on all threads.
//!
//! Tolerances: rtol 1e-8, atol 1e-10 (the settling time at eps = 1e-6 is then
//! accurate to ~1e-6 s, far below the slack to Tc = 65), converged-state
//! cut-off at 1e-9 (three decades below eps, so it never decides a settling
//! time; it spares the explicit solver the stiff tail near Tc, docs/method.md §7).
//!
//! Run: `cargo run -p ptc-sim --release --example sweep_throughput`.
#![allow(clippy::print_stdout)]

use ptc_core::examples;
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::sweep::{random_box, sweep, SWEEP_ATOL, SWEEP_RTOL};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ctrl = examples::basin::<f64>()?;
    let count = 10_000;
    let x0s = random_box([-5.0, -50.0, -500.0], [5.0, 50.0, 500.0], count, 2020);
    let opts = SimOptions {
        rtol: SWEEP_RTOL,
        atol: SWEEP_ATOL,
        origin_cutoff: Some(1e-9),
        settle_eps: vec![1e-6],
        ..SimOptions::new(0.0, 66.0)
    };
    let threads_all = std::thread::available_parallelism().map_or(1, |n| n.get());
    for threads in [1, threads_all] {
        let start = Instant::now();
        let r = sweep(
            &ctrl,
            &BuiltinDisturbance::Zero,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings::new(1e-6)
                .with_ubst(65.0)
                .with_threads(threads),
        )?;
        let secs = start.elapsed().as_secs_f64();
        println!(
            "{threads} thread(s): {count} states in {secs:.3} s = {:.0} states/s; rhs evals {} ({:.0}/state); max settle {:?} at {:?}; slack {:?}; unsettled {}; failures {}",
            count as f64 / secs,
            r.rhs_evals,
            r.rhs_evals as f64 / count as f64,
            r.max_settle,
            r.argmax.map(|x| x.as_slice().to_vec()),
            r.slack,
            r.unsettled,
            r.n_failed
        );
    }
    Ok(())
}
