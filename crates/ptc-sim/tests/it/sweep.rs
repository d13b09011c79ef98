//! Sweeps: the box samplers' shapes and determinism, and the empirical
//! least UBST of Ex:Basin1 over a box (below `Tc`, independent of the number
//! of threads).

use ptc_core::examples;
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::sweep::{grid_box, random_box, sweep};

const LO: [f64; 3] = [-5.0, -50.0, -500.0];
const HI: [f64; 3] = [5.0, 50.0, 500.0];

fn inside(x: &nalgebra::SVector<f64, 3>) -> bool {
    (0..3).all(|i| x[i] >= LO[i] && x[i] <= HI[i])
}

#[test]
fn grid_box_shape() {
    let g = grid_box(LO, HI, 3);
    assert_eq!(g.len(), 27);
    assert!(g.iter().all(inside));
    // Corners and centre are on a 3-point grid; all points distinct.
    assert!(g.iter().any(|x| x.as_slice() == LO));
    assert!(g.iter().any(|x| x.as_slice() == HI));
    assert!(g.iter().any(|x| x.as_slice() == [0.0, 0.0, 0.0]));
    for (i, a) in g.iter().enumerate() {
        for b in &g[i + 1..] {
            assert_ne!(a, b);
        }
    }
    assert_eq!(grid_box(LO, HI, 3), g, "grid is deterministic");
    let c = grid_box(LO, HI, 1);
    assert_eq!(c.len(), 1);
    assert_eq!(c[0].as_slice(), [0.0, 0.0, 0.0]);
    assert_eq!(grid_box([0.0; 2], [1.0; 2], 5).len(), 25);
}

#[test]
fn random_box_shape_and_seed() {
    let a = random_box(LO, HI, 1000, 42);
    assert_eq!(a.len(), 1000);
    assert!(a.iter().all(inside));
    assert_eq!(random_box(LO, HI, 1000, 42), a, "same seed, same sample");
    assert_ne!(random_box(LO, HI, 1000, 43), a, "different seeds");
    // A prefix is stable in `count` (counter-based), and the sample fills the
    // box: each coordinate's range covers > 90 % of the side for 1000 points
    // (the chance of missing that is ~2·0.95^1000 per side).
    assert_eq!(random_box(LO, HI, 10, 42), a[..10].to_vec());
    for i in 0..3 {
        let min = a.iter().map(|x| x[i]).fold(f64::INFINITY, f64::min);
        let max = a.iter().map(|x| x[i]).fold(f64::NEG_INFINITY, f64::max);
        assert!(max - min > 0.9 * (HI[i] - LO[i]), "axis {i}: {min}..{max}");
    }
}

#[test]
fn basin_sweep_stays_below_tc_with_any_thread_count() {
    let ctrl = examples::basin::<f64>().unwrap();
    let x0s = grid_box(LO, HI, 4); // 64 states, corners included
                                   // Sweep tolerances (looser than the accuracy tests, see
                                   // examples/sweep_throughput.rs): the settling time at 1e-6 is then
                                   // accurate to ~1e-6 s, far inside the slack being checked.
    let opts = SimOptions {
        rtol: 1e-8,
        atol: 1e-10,
        origin_cutoff: Some(1e-9),
        settle_eps: vec![1e-6],
        ..SimOptions::new(0.0, 66.0)
    };
    let run = |threads| {
        sweep(
            &ctrl,
            &BuiltinDisturbance::Zero,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings::new(1e-6)
                .with_ubst(65.0)
                .with_threads(threads),
        )
        .unwrap()
    };
    let one = run(1);
    let two = run(2);
    eprintln!(
        "basin sweep, 64 states: max settle {:?} at {:?}, slack {:?}, rhs evals {}",
        one.max_settle,
        one.argmax.map(|x| x.as_slice().to_vec()),
        one.slack,
        one.rhs_evals
    );
    assert!(one.failures.is_empty(), "{:?}", one.failures);
    // The origin is in the grid? No: 4 points per axis miss 0, so every run
    // must settle.
    assert_eq!(one.unsettled, 0);
    let max = one.max_settle.unwrap();
    assert!(max < 65.0, "empirical UBST {max} >= Tc");
    assert!(one.slack.unwrap() > 0.0);
    // The empirical least UBST is the largest settling time, attained at
    // argmax, and the slack is measured from it.
    let largest = one
        .settle
        .iter()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(max, largest);
    let at = one.settle.iter().position(|s| *s == Some(max)).unwrap();
    assert_eq!(one.argmax, Some(x0s[at]));
    assert_eq!(one.slack, Some(65.0 - max));
    assert_eq!(one.settle, two.settle, "thread count changed the results");
    assert_eq!(one.max_settle, two.max_settle);
    assert_eq!(one.rhs_evals, two.rhs_evals);
}

#[test]
fn every_failed_run_is_counted_and_the_first_messages_kept() {
    use ptc_sim::sweep::{FailureKind, MAX_FAILURES};
    let ctrl = examples::basin::<f64>().unwrap();
    let x0s = random_box(LO, HI, 25, 7);
    // Two steps cannot reach t_end: every run fails.
    let opts = SimOptions {
        max_steps: 2,
        ..SimOptions::new(0.0, 66.0)
    };
    for threads in [1, 3] {
        let r = sweep(
            &ctrl,
            &BuiltinDisturbance::Zero,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings::new(1e-6)
                .with_ubst(65.0)
                .with_threads(threads),
        )
        .unwrap();
        assert_eq!(r.n_failed, 25);
        assert_eq!(r.failures.len(), MAX_FAILURES);
        // Every failure has its row, with its reason, in input order.
        assert_eq!(r.runs.failed.len(), 25);
        assert!(r
            .runs
            .failed
            .iter()
            .enumerate()
            .all(|(i, f)| f.index == i && f.kind == FailureKind::TooManySteps));
        assert_eq!(r.runs.failure_counts(), [(FailureKind::TooManySteps, 25)]);
        assert!(r.runs.max_abs_u.iter().all(|u| u.is_nan()));
        assert!(r.settle.iter().all(Option::is_none));
        // The kept messages are those of the first states, in input order.
        let first = format!("x0 = {:?}", x0s[0].as_slice());
        assert!(r.failures[0].starts_with(&first), "{}", r.failures[0]);
    }
}

#[test]
fn thread_count_is_capped_by_cores_and_states() {
    use ptc_sim::sweep::{ThreadCount, THREADS_PER_CORE};
    assert_eq!(
        ThreadCount::capped(3, 27, 2),
        ThreadCount {
            used: 3,
            note: None
        }
    );
    let c = ThreadCount::capped(100_000, 27, 2);
    assert_eq!(c.used, THREADS_PER_CORE * 2);
    assert!(c.note.unwrap().contains("threads = 100000 capped to 8"));
    assert_eq!(ThreadCount::capped(100_000, 5, 64).used, 5);
    // 0 means all cores (as no request does): min(cores, states), no note.
    assert_eq!(
        ThreadCount::capped(0, 5, 2),
        ThreadCount {
            used: 2,
            note: None
        }
    );
    assert_eq!(ThreadCount::capped(0, 3, 64).used, 3);
    assert_eq!(ThreadCount::capped(0, 0, 2).used, 1);
    assert_eq!(ThreadCount::capped(7, 0, 2).used, 1);

    // A huge request runs (quickly) with the capped pool and says so.
    let ctrl = examples::basin::<f64>().unwrap();
    let x0s = grid_box(LO, HI, 2);
    let opts = SimOptions {
        rtol: 1e-8,
        atol: 1e-10,
        origin_cutoff: Some(1e-9),
        ..SimOptions::new(0.0, 66.0)
    };
    let run = |threads| {
        sweep(
            &ctrl,
            &BuiltinDisturbance::Zero,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings {
                eps: 1e-6,
                ubst: Some(65.0),
                threads,
                progress: None,
            },
        )
        .unwrap()
    };
    let capped = run(Some(100_000));
    let note = capped.note.clone().unwrap();
    assert!(note.contains("capped to"), "{note}");
    let plain = run(Some(1));
    assert_eq!(plain.note, None);
    assert_eq!(capped.settle, plain.settle);
}

#[test]
fn the_per_run_columns_are_each_runs_own_values() {
    use ptc_sim::closed_loop::simulate;
    use ptc_sim::sweep::scaled_norm;
    let ctrl = examples::basin::<f64>().unwrap();
    let x0s = random_box(LO, HI, 6, 3);
    let opts = SimOptions {
        rtol: 1e-8,
        atol: 1e-10,
        origin_cutoff: Some(1e-12),
        settle_eps: vec![1e-2, 1e-4],
        ..SimOptions::new(0.0, 66.0)
    };
    let dist = BuiltinDisturbance::Zero;
    let r = sweep(
        &ctrl,
        &dist,
        &x0s,
        &opts,
        ptc_sim::sweep::SweepSettings::new(1e-6)
            .with_ubst(65.0)
            .with_threads(2),
    )
    .unwrap();
    // The sweep's eps is appended to the thresholds.
    assert_eq!(r.runs.settle_eps, [1e-2, 1e-4, 1e-6]);
    assert_eq!(r.runs.len(), 6);
    let mut single = opts.clone();
    single.settle_eps.push(1e-6);
    single.record_steps = false;
    for (i, x0) in x0s.iter().enumerate() {
        let one = simulate(&ctrl, &dist, *x0, &single).unwrap();
        for (k, eps) in [1e-2, 1e-4, 1e-6].into_iter().enumerate() {
            let t = one.settling_time(eps).unwrap();
            assert_eq!(r.runs.settle_at[k][i], t, "run {i}, eps {eps}");
        }
        assert_eq!(r.settle[i], one.settling_time(1e-6));
        assert_eq!(r.runs.max_abs_u[i], one.max_abs_u);
        assert_eq!(r.runs.max_kappa[i], one.max_kappa);
        assert_eq!(r.runs.final_norm[i], scaled_norm(one.x_end.as_slice()));
        // Settling is monotone in the threshold.
        assert!(r.runs.settle_at[0][i] <= r.runs.settle_at[1][i]);
        assert!(r.runs.settle_at[1][i] <= r.runs.settle_at[2][i]);
    }
    // Every run settled by Tc = 65 and, undisturbed, stays settled to t_end.
    assert!(
        r.runs.final_norm.iter().all(|n| *n <= 1e-6),
        "{:?}",
        r.runs.final_norm
    );
    assert!(r.runs.failed.is_empty());
    // max_settle is the maximum (not any other order statistic) and the
    // slack is measured from it.
    let largest = r
        .settle
        .iter()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(r.max_settle, Some(largest));
    assert_eq!(r.slack, Some(65.0 - largest));
}
