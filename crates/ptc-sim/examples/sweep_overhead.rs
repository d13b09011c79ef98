//! The sweep's overhead above single runs: 2,000 random initial states of
//! Ex:Basin1 (the box and tolerances of `sweep_throughput`), run one after
//! the other with `closed_loop::simulate`, then swept on one thread (the
//! per-run columns and failure rows included). Each is timed 3 times,
//! alternating, and the best of each is kept (the machine may be shared).
//!
//! Run: `cargo run -p ptc-sim --release --example sweep_overhead`.
#![allow(clippy::print_stdout)]

use ptc_core::examples;
use ptc_sim::closed_loop::{simulate, SimOptions};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::sweep::{random_box, sweep, SWEEP_ATOL, SWEEP_RTOL};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ctrl = examples::basin::<f64>()?;
    let count = 2_000;
    let x0s = random_box([-5.0, -50.0, -500.0], [5.0, 50.0, 500.0], count, 2020);
    let opts = SimOptions {
        rtol: SWEEP_RTOL,
        atol: SWEEP_ATOL,
        origin_cutoff: Some(1e-9),
        settle_eps: vec![1e-6],
        record_steps: false,
        ..SimOptions::new(0.0, 66.0)
    };
    let dist = BuiltinDisturbance::Zero;
    let (mut single, mut swept) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        let start = Instant::now();
        let mut settled = 0usize;
        for x0 in &x0s {
            if simulate(&ctrl, &dist, *x0, &opts)?
                .settling_time(1e-6)
                .is_some()
            {
                settled += 1;
            }
        }
        single = single.min(start.elapsed().as_secs_f64());
        let start = Instant::now();
        let r = sweep(
            &ctrl,
            &dist,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings::new(1e-6)
                .with_ubst(65.0)
                .with_threads(1),
        )?;
        swept = swept.min(start.elapsed().as_secs_f64());
        assert_eq!(settled, count - r.unsettled);
    }
    println!(
        "single runs: {:.0} states/s; sweep, 1 thread: {:.0} states/s; overhead {:+.1} %",
        count as f64 / single,
        count as f64 / swept,
        100.0 * (swept / single - 1.0)
    );
    Ok(())
}
