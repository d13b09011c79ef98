//! ns per `Controller::control` call, per law, float type and phase, and
//! ptc's ratio to the hand-specialised straight-line code of
//! `ptc_benches::hand_f64`/`hand_f32` for Ex:Linear and Ex:Basin1.
//!
//! `cargo bench -p ptc-benches --bench control`
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    missing_docs
)]

use criterion::{black_box, Criterion};
use nalgebra::SVector;
use ptc_benches::{hand_f32, hand_f64, linear_n};
use ptc_core::{examples, Controller};
use std::time::{Duration, Instant};

/// (name, t) of the three phases for a controller with UBST `tc`.
fn phases(tc: f64) -> [(&'static str, f64); 3] {
    [
        ("early", 0.1 * tc),
        ("nearTc", 0.999 * tc),
        ("after", 1.5 * tc),
    ]
}

macro_rules! bench_ctrl {
    ($c:expr, $group:expr, $name:expr, $ty:ty, $ctrl:expr, $tc:expr, $x:expr) => {{
        let ctrl = $ctrl;
        let x: SVector<$ty, _> = SVector::from($x.map(|v: f64| v as $ty));
        for (ph, t) in phases($tc) {
            let t = t as $ty;
            $group.bench_function(format!("{}/{}/{}", $name, stringify!($ty), ph), |b| {
                b.iter(|| ctrl.control(black_box(t), black_box(&x)))
            });
        }
    }};
}

fn control_benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("control");
    g.measurement_time(Duration::from_secs(1))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(20);
    let x2 = [1.0, 1.0];
    let x3 = [50.0, 50.0, 50.0];
    let x6 = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    let xb = [core::f64::consts::PI, 10.0, 0.0];
    bench_ctrl!(
        c,
        g,
        "linear2",
        f64,
        linear_n::<f64, 2>().unwrap(),
        10.0,
        x2
    );
    bench_ctrl!(
        c,
        g,
        "linear2",
        f32,
        linear_n::<f32, 2>().unwrap(),
        10.0,
        x2
    );
    bench_ctrl!(
        c,
        g,
        "linear3",
        f64,
        examples::linear::<f64>().unwrap(),
        10.0,
        x3
    );
    bench_ctrl!(
        c,
        g,
        "linear3",
        f32,
        examples::linear::<f32>().unwrap(),
        10.0,
        x3
    );
    bench_ctrl!(
        c,
        g,
        "linear6",
        f64,
        linear_n::<f64, 6>().unwrap(),
        10.0,
        x6
    );
    bench_ctrl!(
        c,
        g,
        "linear6",
        f32,
        linear_n::<f32, 6>().unwrap(),
        10.0,
        x6
    );
    bench_ctrl!(
        c,
        g,
        "basin3",
        f64,
        examples::basin::<f64>().unwrap(),
        65.0,
        xb
    );
    bench_ctrl!(
        c,
        g,
        "basin3",
        f32,
        examples::basin::<f32>().unwrap(),
        65.0,
        xb
    );
    bench_ctrl!(
        c,
        g,
        "aldana2",
        f64,
        examples::polyakov::<f64>().unwrap(),
        10.0,
        x2
    );
    bench_ctrl!(
        c,
        g,
        "aldana2",
        f32,
        examples::polyakov::<f32>().unwrap(),
        10.0,
        x2
    );

    macro_rules! hand {
        ($name:expr, $ty:ty, $h:expr, $tc:expr, $x:expr) => {{
            let h = $h;
            let x = $x.map(|v: f64| v as $ty);
            for (ph, t) in phases($tc) {
                let t = t as $ty;
                g.bench_function(format!("{}-hand/{}/{}", $name, stringify!($ty), ph), |b| {
                    b.iter(|| h.control(black_box(t), black_box(&x)))
                });
            }
        }};
    }
    hand!(
        "linear3",
        f64,
        hand_f64::HandLinear3::from_ptc(&examples::linear().unwrap()),
        10.0,
        x3
    );
    hand!(
        "linear3",
        f32,
        hand_f32::HandLinear3::from_ptc(&examples::linear().unwrap()),
        10.0,
        x3
    );
    hand!(
        "basin3",
        f64,
        hand_f64::HandBasin3::from_ptc(&examples::basin().unwrap()),
        65.0,
        xb
    );
    hand!(
        "basin3",
        f32,
        hand_f32::HandBasin3::from_ptc(&examples::basin().unwrap()),
        65.0,
        xb
    );
    g.finish();
}

/// ns per call of `f`, best of 7 batches of `n` calls.
fn ns_per_call(n: u32, mut f: impl FnMut() -> f64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let start = Instant::now();
        let mut acc = 0.0;
        for _ in 0..n {
            acc += f();
        }
        black_box(acc);
        best = best.min(start.elapsed().as_secs_f64() * 1e9 / f64::from(n));
    }
    best
}

/// ptc against the hand-specialised code, interleaved in one run: prints a
/// Markdown table (ns per call and the ratio).
fn ratio_table() {
    println!("\n## ptc / hand-specialised (same run, best of 7 x 2e6 calls)\n");
    println!("| law | type | phase | ptc ns | hand ns | ratio |");
    println!("|---|---|---|---:|---:|---:|");
    macro_rules! row {
        ($name:expr, $ty:ty, $ctrl:expr, $h:expr, $tc:expr, $x:expr) => {{
            let ctrl = $ctrl;
            let h = $h;
            let xa = $x.map(|v: f64| v as $ty);
            let xv: SVector<$ty, 3> = SVector::from(xa);
            for (ph, t) in phases($tc) {
                let t = t as $ty;
                let p = ns_per_call(2_000_000, || {
                    f64::from(ctrl.control(black_box(t), black_box(&xv)))
                });
                let q = ns_per_call(2_000_000, || {
                    f64::from(h.control(black_box(t), black_box(&xa)))
                });
                println!(
                    "| {} | {} | {} | {:.2} | {:.2} | {:.2} |",
                    $name,
                    stringify!($ty),
                    ph,
                    p,
                    q,
                    p / q
                );
            }
        }};
    }
    let x3 = [50.0, 50.0, 50.0];
    let xb = [core::f64::consts::PI, 10.0, 0.0];
    let l64 = examples::linear::<f64>().unwrap();
    let l32 = examples::linear::<f32>().unwrap();
    let b64 = examples::basin::<f64>().unwrap();
    let b32 = examples::basin::<f32>().unwrap();
    row!(
        "linear3",
        f64,
        l64,
        hand_f64::HandLinear3::from_ptc(&l64),
        10.0,
        x3
    );
    row!(
        "linear3",
        f32,
        l32,
        hand_f32::HandLinear3::from_ptc(&l32),
        10.0,
        x3
    );
    row!(
        "basin3",
        f64,
        b64,
        hand_f64::HandBasin3::from_ptc(&b64),
        65.0,
        xb
    );
    row!(
        "basin3",
        f32,
        b32,
        hand_f32::HandBasin3::from_ptc(&b32),
        65.0,
        xb
    );
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    control_benches(&mut c);
    c.final_summary();
    ratio_table();
}
