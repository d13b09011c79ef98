//! Wall time and RHS evaluations (and rejected steps) of each paper example
//! in continuous mode (rtol 1e-10, atol 1e-12), Ex:Linear also on
//! `[0, Tc - 1e-3]` (where scipy's RK45 finishes too), and sweep throughput
//! (initial states per second) for Ex:Basin1 on one thread and on all
//! threads.
//!
//! The plants section runs the same closed loop twice: through a plant's
//! change of coordinates (the DC motor, a 3rd-order linear plant; the
//! pendulum, a native normal form) and on the chain from the same chain
//! state, and gives the ratios of wall time and RHS evaluations.
//!
//! `cargo bench -p ptc-benches --bench sim`; `-- plants` runs the plants
//! section only (`-- plants=motor`, `-- plants=pendulum`: one plant) and
//! `-- reps=K` takes the best of `K` runs (1 under a profiler:
//! `valgrind --tool=callgrind <bench binary> plants=motor reps=1`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    missing_docs
)]

use nalgebra::SVector;
use ptc_core::examples;
use ptc_sim::closed_loop::{simulate, SimOptions, DEFAULT_ATOL, DEFAULT_RTOL};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::plant::{simulate_plant, DcMotor, NormalFormPlant, Pendulum, Plant, Polynomial};
use ptc_sim::sweep::{random_box, sweep};
use std::time::Instant;

/// One timed configuration: best-of-`reps` wall ms and the run's counts.
struct Timing {
    ms: f64,
    rhs_evals: usize,
    steps: usize,
    rejected: usize,
    settle: Option<f64>,
}

/// Best-of-`reps` wall time (ms) and RHS evaluations of one run.
fn time_sim<C, const N: usize>(
    ctrl: &C,
    dist: &BuiltinDisturbance,
    x0: [f64; N],
    t_end: f64,
    reps: usize,
) -> Timing
where
    C: ptc_core::SwitchingController<f64, N>,
{
    let mut opts = SimOptions::new(0.0, t_end);
    opts.rtol = DEFAULT_RTOL;
    opts.atol = DEFAULT_ATOL;
    opts.record_steps = false;
    let mut out = Timing {
        ms: f64::INFINITY,
        rhs_evals: 0,
        steps: 0,
        rejected: 0,
        settle: None,
    };
    for _ in 0..reps {
        let start = Instant::now();
        let r = simulate(ctrl, dist, SVector::from(x0), &opts).expect("simulate");
        out = Timing {
            ms: out.ms.min(start.elapsed().as_secs_f64() * 1e3),
            rhs_evals: r.stats.ode.rhs_evals,
            steps: r.stats.ode.steps(),
            rejected: r.stats.ode.rejected,
            settle: r.settling_time(1e-6),
        };
        std::hint::black_box(&r);
    }
    out
}

/// One Markdown row of the continuous-mode table.
fn row<const N: usize>(name: &str, x0: [f64; N], t_end: f64, t: &Timing) {
    println!(
        "| {name} | {x0:?} | {t_end} | {:.3} | {} | {} | {:?} | {} |",
        t.ms, t.rhs_evals, t.steps, t.settle, t.rejected
    );
}

/// One row per initial state: `time_sim` of `ctrl` from each of `x0s`.
fn rows<C: ptc_core::SwitchingController<f64, N>, const N: usize>(
    name: &str,
    ctrl: &C,
    dist: &BuiltinDisturbance,
    x0s: &[[f64; N]],
    t_end: f64,
    reps: usize,
) {
    for &x0 in x0s {
        row(name, x0, t_end, &time_sim(ctrl, dist, x0, t_end, reps));
    }
}

/// Best-of-`reps` wall time (ms) and RHS evaluations of the closed loop of
/// `ctrl` through `plant` from its state `x0`, regulating (`reference`
/// `None`) or tracking `reference`.
#[allow(clippy::too_many_arguments)]
fn time_plant<C, P, const N: usize>(
    ctrl: &C,
    plant: &P,
    reference: Option<&Polynomial>,
    dist: &BuiltinDisturbance,
    x0: SVector<f64, N>,
    t_end: f64,
    reps: usize,
) -> (f64, usize)
where
    C: ptc_core::SwitchingController<f64, N>,
    P: Plant<N>,
{
    let mut opts = SimOptions::new(0.0, t_end);
    opts.record_steps = false;
    let mut best = (f64::INFINITY, 0);
    for _ in 0..reps {
        let start = Instant::now();
        let r = simulate_plant(ctrl, plant, reference, dist, x0, &opts).expect("simulate_plant");
        best = (
            best.0.min(start.elapsed().as_secs_f64() * 1e3),
            r.sim.stats.ode.rhs_evals,
        );
        std::hint::black_box(&r);
    }
    best
}

/// One row of the plants table: the plant run against the chain run.
fn plant_row(name: &str, plant: (f64, usize), chain: &Timing) {
    println!(
        "| {name} | {:.3} | {} | {:.3} | {} | {:.2} | {:.2} |",
        plant.0,
        plant.1,
        chain.ms,
        chain.rhs_evals,
        plant.0 / chain.ms,
        plant.1 as f64 / chain.rhs_evals as f64
    );
}

/// The plants section (see the crate docs): the DC motor's rows if `with_motor`,
/// the pendulum's if `with_pendulum`.
fn plants(reps: usize, with_motor: bool, with_pendulum: bool) {
    println!("\n## Plants: the same closed loop through the plant's coordinates and on the chain (best of {reps})\n");
    println!(
        "| run | plant wall ms | plant RHS | chain wall ms | chain RHS | wall ratio | RHS ratio |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let zero = BuiltinDisturbance::Zero;
    // Ex:Linear on the DC motor from x0 = T⁻¹ z0, against the chain from z0.
    let lin = examples::linear::<f64>().unwrap();
    let motor = DcMotor::example().plant().unwrap();
    for z0 in [[1.0, 0.0, 0.0], [50.0, 50.0, 50.0]]
        .into_iter()
        .filter(|_| with_motor)
    {
        let x0 = motor.to_plant(0.0, &SVector::from(z0));
        let p = time_plant(&lin, &motor, None, &zero, x0, 12.0, reps);
        let c = time_sim(&lin, &zero, z0, 12.0, reps);
        plant_row(&format!("Ex:Linear, DC motor, z0 = {z0:?}"), p, &c);
    }
    // The worked example's set-point (0 -> 1 rad from rest) against the
    // chain from the run's own initial error e0 (the same closed loop).
    if with_motor {
        let step = Polynomial {
            coeffs: vec![1.0],
            t0: 0.0,
        };
        let x0 = SVector::<f64, 3>::zeros();
        let opts = SimOptions::new(0.0, 12.0);
        let first =
            simulate_plant(&lin, &motor, Some(&step), &zero, x0, &opts).expect("simulate_plant");
        let e0 = first.sim.steps.x[0];
        let p = time_plant(&lin, &motor, Some(&step), &zero, x0, 12.0, reps);
        let c = time_sim(&lin, &zero, e0.into(), 12.0, reps);
        plant_row(
            &format!(
                "Ex:Linear, DC motor, 0 -> 1 rad (e0 = {:?})",
                <[f64; 3]>::from(e0)
            ),
            p,
            &c,
        );
    }
    // Ex:Polyakov on the pendulum (δ a torque: π = δ/(m l²) = 4 δ) against
    // the chain under π itself.
    let pol = examples::polyakov::<f64>().unwrap();
    let pend = NormalFormPlant::new(Pendulum::example());
    let torque = BuiltinDisturbance::Sine {
        amplitude: 0.2,
        period: 5.0,
        phase: 0.0,
    };
    let at_chain = BuiltinDisturbance::Sine {
        amplitude: 0.8,
        period: 5.0,
        phase: 0.0,
    };
    for x0 in [[1.0, 1.0], [3.0, -2.0]]
        .into_iter()
        .filter(|_| with_pendulum)
    {
        let p = time_plant(&pol, &pend, None, &torque, SVector::from(x0), 12.0, reps);
        let c = time_sim(&pol, &at_chain, x0, 12.0, reps);
        plant_row(&format!("Ex:Polyakov, pendulum, x0 = {x0:?}"), p, &c);
    }
}

/// End of the Ex:Linear rows on `[0, Tc - 1e-3]` (`Tc = 10`).
const LINEAR_WINDOW_END: f64 = 9.999;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let reps = args
        .iter()
        .find_map(|a| a.strip_prefix("reps=")?.parse().ok())
        .unwrap_or(5);
    let only = args.iter().find_map(|a| a.strip_prefix("plants"));
    if let Some(which) = only {
        plants(reps, which != "=pendulum", which != "=motor");
        return;
    }
    println!("## Continuous mode, rtol {DEFAULT_RTOL:e}, atol {DEFAULT_ATOL:e} (best of {reps})\n");
    println!("| example | x0 | t_end | wall ms | RHS evals | steps | settle(1e-6) | rejected |");
    println!("|---|---|---:|---:|---:|---:|---:|---:|");
    let zero = BuiltinDisturbance::Zero;
    let sine = BuiltinDisturbance::Sine {
        amplitude: examples::POLYAKOV_L,
        period: 5.0,
        phase: 0.0,
    };
    let lin = examples::linear::<f64>().unwrap();
    rows("Ex:Linear", &lin, &zero, &examples::LINEAR_X0, 15.0, reps);
    // The part of the window that scipy's RK45 also finishes (it fails at
    // t = Tc - 2.7e-14, where kappa -> inf for eta = 1): a like-for-like
    // RHS-evaluation comparison for Ex:Linear.
    let (x0s, end) = (&examples::LINEAR_X0, LINEAR_WINDOW_END);
    rows("Ex:Linear_window", &lin, &zero, x0s, end, reps);
    let bas = examples::basin::<f64>().unwrap();
    rows("Ex:Basin1", &bas, &zero, &examples::BASIN_X0, 80.0, reps);
    let pol = examples::polyakov::<f64>().unwrap();
    rows(
        "Ex:Polyakov",
        &pol,
        &sine,
        &examples::POLYAKOV_X0,
        15.0,
        reps,
    );
    let pol_auto = examples::polyakov_autonomous::<f64>().unwrap();
    let name = "Ex:Polyakov_autonomous";
    rows(name, &pol_auto, &sine, &examples::POLYAKOV_X0, 15.0, reps);

    plants(reps, true, true);

    let count = 256;
    let x0s = random_box([-10.0, -10.0, -10.0], [10.0, 10.0, 10.0], count, 1);
    let mut opts = SimOptions::new(0.0, 80.0);
    opts.rtol = DEFAULT_RTOL;
    opts.atol = DEFAULT_ATOL;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("\n## Sweep, Ex:Basin1, {count} random x0 in [-10, 10]^3, t_end 80\n");
    println!("| threads | wall s | states/s | RHS evals | max settle(1e-3) |");
    println!("|---:|---:|---:|---:|---:|");
    for th in [1, threads] {
        let start = Instant::now();
        let r = sweep(
            &bas,
            &zero,
            &x0s,
            &opts,
            ptc_sim::sweep::SweepSettings::new(1e-3)
                .with_ubst(65.0)
                .with_threads(th),
        )
        .expect("sweep");
        let s = start.elapsed().as_secs_f64();
        println!(
            "| {th} | {s:.3} | {:.0} | {} | {:?} |",
            count as f64 / s,
            r.rhs_evals,
            r.max_settle
        );
    }
}
