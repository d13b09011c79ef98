//! Streaming a trajectory through a `RowSink`: the sink sees every row of
//! the unstreamed run, bit for bit and in order; the result keeps an evenly
//! thinned subset (every `2^k`-th row and the last), at most `keep + 1`
//! rows; everything else about the run is unchanged.

use ptc_core::examples::{self, BASIN_X0, LINEAR_X0};
use ptc_sim::closed_loop::{
    simulate, simulate_sampled, RowSink, SampledOptions, SimOptions, SimResult, Streamed,
    Trajectory,
};
use ptc_sim::disturbance::BuiltinDisturbance;
use std::sync::{Arc, Mutex};

/// `(t, x, u, κ, τ, phase, mode)` of one row, owned.
type Owned = (f64, Vec<f64>, f64, f64, f64, &'static str, &'static str);

fn rows_of<const N: usize>(tr: &Trajectory<N>) -> Vec<Owned> {
    (0..tr.len())
        .map(|i| {
            (
                tr.t[i],
                tr.x[i].as_slice().to_vec(),
                tr.u[i],
                tr.kappa[i],
                tr.tau[i],
                tr.phase[i].name(),
                tr.mode[i].name(),
            )
        })
        .collect()
}

/// A sink collecting every row it is given.
fn collecting(which: Streamed, keep: usize) -> (RowSink, Arc<Mutex<Vec<Owned>>>) {
    let seen = Arc::new(Mutex::new(Vec::new()));
    let s = seen.clone();
    let sink = RowSink::new(which, keep, move |r| {
        s.lock()
            .unwrap()
            .push((r.t, r.x.to_vec(), r.u, r.kappa, r.tau, r.phase, r.mode));
    });
    (sink, seen)
}

/// `kept` is `all` at positions `0, s, 2s, …` for a power of two `s`, plus
/// the last row, and has at most `keep + 1` rows.
fn assert_thinned(kept: &[Owned], all: &[Owned], keep: usize) {
    assert!(kept.len() <= keep + 1, "{} > {keep} + 1", kept.len());
    let stride = (1..=40)
        .map(|k| 1usize << k)
        .find(|s| all.len().div_ceil(*s) <= keep)
        .unwrap();
    let mut want: Vec<Owned> = all.iter().step_by(stride).cloned().collect();
    if !(all.len() - 1).is_multiple_of(stride) {
        want.push(all.last().unwrap().clone());
    }
    assert_eq!(kept, want.as_slice(), "stride {stride}");
}

fn same_run_otherwise<const N: usize>(a: &SimResult<N>, b: &SimResult<N>) {
    assert_eq!(a.settling, b.settling);
    assert_eq!(a.max_abs_u, b.max_abs_u);
    assert_eq!(a.max_kappa, b.max_kappa);
    assert_eq!(a.x_end, b.x_end);
    assert_eq!(a.stats, b.stats);
}

#[test]
fn a_streamed_grid_is_every_grid_row_and_the_result_keeps_a_thinned_subset() {
    let ctrl = examples::linear::<f64>().unwrap();
    let mut opts = SimOptions::new(0.0, 12.0);
    opts.grid_dt = Some(1e-3);
    let plain = simulate(&ctrl, &BuiltinDisturbance::Zero, LINEAR_X0[0].into(), &opts).unwrap();
    let all = rows_of(plain.grid.as_ref().unwrap());
    assert_eq!(all.len(), 12_001);
    let keep = 1000;
    let (sink, seen) = collecting(Streamed::Grid, keep);
    opts.stream = Some(sink);
    let streamed = simulate(&ctrl, &BuiltinDisturbance::Zero, LINEAR_X0[0].into(), &opts).unwrap();
    assert_eq!(*seen.lock().unwrap(), all);
    assert_thinned(&rows_of(streamed.grid.as_ref().unwrap()), &all, keep);
    // The steps are not streamed: kept whole.
    assert_eq!(streamed.steps, plain.steps);
    same_run_otherwise(&streamed, &plain);
}

#[test]
fn streamed_samples_keep_every_row_below_the_cap_and_the_divergence_state() {
    let ctrl = examples::linear::<f64>().unwrap();
    let opts = SimOptions::new(0.0, 12.0);
    let mode = SampledOptions::new(0.01);
    let x0 = LINEAR_X0[1].into();
    let plain = simulate_sampled(&ctrl, &BuiltinDisturbance::Zero, x0, &opts, &mode).unwrap();
    let all = rows_of(&plain.steps);
    // Below the cap every row is kept.
    let (sink, seen) = collecting(Streamed::Steps, all.len());
    let whole = simulate_sampled(
        &ctrl,
        &BuiltinDisturbance::Zero,
        x0,
        &SimOptions {
            stream: Some(sink),
            ..opts.clone()
        },
        &mode,
    )
    .unwrap();
    assert_eq!(*seen.lock().unwrap(), all);
    assert_eq!(whole.steps, plain.steps);
    // Above it, thinned; an odd cap exercises the kept last row.
    for keep in [2, 7, 100] {
        let (sink, seen) = collecting(Streamed::Steps, keep);
        let o = SimOptions {
            stream: Some(sink),
            ..opts.clone()
        };
        let r = simulate_sampled(&ctrl, &BuiltinDisturbance::Zero, x0, &o, &mode).unwrap();
        assert_eq!(*seen.lock().unwrap(), all);
        assert_thinned(&rows_of(&r.steps), &all, keep);
        same_run_otherwise(&r, &plain);
    }
    // A diverged run reports the state of its last sample, streamed or not
    // (Ex:Basin1 at h = 1e-2 is stopped as diverged before Tc).
    let basin = examples::basin::<f64>().unwrap();
    let run = |o: &SimOptions| {
        simulate_sampled(
            &basin,
            &BuiltinDisturbance::Zero,
            BASIN_X0[0].into(),
            o,
            &SampledOptions::new(1e-2),
        )
        .unwrap()
    };
    let long = SimOptions::new(0.0, 70.0);
    let bad = run(&long);
    assert!(bad.divergence.is_some());
    let (sink, _) = collecting(Streamed::Steps, 3);
    let streamed = run(&SimOptions {
        stream: Some(sink),
        ..long.clone()
    });
    assert_eq!(streamed.x_end, bad.x_end);
    assert_eq!(streamed.divergence, bad.divergence);
}
