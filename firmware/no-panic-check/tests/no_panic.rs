//! Links every `#[no_panic]` wrapper (a link error if any could panic) and
//! runs it on ordinary and hostile inputs (NaN, ±inf, huge, subnormal, all
//! phases of the window): the output is always finite.

use ptc_core::nalgebra::SVector;
use ptc_core::{
    examples, ImplicitController, LinearLaw, PredefinedTimeController, TickController,
    TimeBaseGenerator,
};
use ptc_no_panic_check::*;

fn linear2<T: ptc_core::Real>() -> Linear2<T> {
    let c = T::of_f64;
    PredefinedTimeController::new(
        TimeBaseGenerator::new(c(10.0), c(1.0), c(1.0)).unwrap(),
        LinearLaw::new([c(7.0), c(12.0)]).unwrap(),
        LinearLaw::new([c(3.0), c(2.0)]).unwrap(),
    )
    .unwrap()
}

const VALUES: [f64; 12] = [
    0.0,
    -0.0,
    1.0,
    -3.5,
    1e-40,
    -1e-310,
    1e30,
    -1e300,
    f64::MAX,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
];
const TIMES: [f64; 9] = [
    -1.0,
    0.0,
    1.0,
    9.99,
    9.999_999,
    10.0,
    64.999_999,
    65.0,
    f64::NAN,
];

/// Calls `f(t, x3, x2)` on every time of [`TIMES`] and every state built
/// from [`VALUES`] (`x3 = (a, b, c)`, `c` in `{0, 2, NaN}`; `x2 = (a, b)`),
/// and checks that the whole grid was visited.
fn each_input(mut f: impl FnMut(f64, SVector<f64, 3>, SVector<f64, 2>)) {
    let mut n = 0usize;
    for &t in &TIMES {
        for &a in &VALUES {
            for &b in &VALUES {
                for &c in &[0.0, 2.0, f64::NAN] {
                    f(t, SVector::from([a, b, c]), SVector::from([a, b]));
                    n += 1;
                }
            }
        }
    }
    assert_eq!(n, TIMES.len() * VALUES.len() * VALUES.len() * 3);
}

#[test]
fn every_per_sample_call_links_without_a_panic_path_and_is_finite() {
    let (l3s, l3d) = (
        examples::linear::<f32>().unwrap(),
        examples::linear::<f64>().unwrap(),
    );
    let (l2s, l2d) = (linear2::<f32>(), linear2::<f64>());
    let (bs, bd) = (
        examples::basin::<f32>().unwrap(),
        examples::basin::<f64>().unwrap(),
    );
    let (as_, ad) = (
        examples::polyakov::<f32>().unwrap(),
        examples::polyakov::<f64>().unwrap(),
    );
    let ba = examples::basin_autonomous::<f32>().unwrap();
    let aa = examples::polyakov_autonomous::<f32>().unwrap();
    each_input(|t, x3d, x2d| {
        let (a, b, c) = (x3d[0], x3d[1], x3d[2]);
        let x3s = x3d.map(|v| v as f32);
        let x2s = x2d.map(|v| v as f32);
        let ts = t as f32;
        let outs32 = [
            linear3_f32(&l3s, ts, &x3s),
            linear2_f32(&l2s, ts, &x2s),
            basin3_f32(&bs, ts, &x3s),
            aldana2_f32(&as_, ts, &x2s),
            basin3_autonomous_f32(&ba, ts, &x3s),
            aldana2_autonomous_f32(&aa, ts, &x2s),
        ];
        let outs64 = [
            linear3_f64(&l3d, t, &x3d),
            linear2_f64(&l2d, t, &x2d),
            basin3_f64(&bd, t, &x3d),
            aldana2_f64(&ad, t, &x2d),
        ];
        assert!(
            outs32.iter().all(|u| u.is_finite()),
            "t={t} x=({a},{b},{c}) {outs32:?}"
        );
        assert!(
            outs64.iter().all(|u| u.is_finite()),
            "t={t} x=({a},{b},{c}) {outs64:?}"
        );
    });
}

/// The tick-driven calls at ticks before the arming, in the window, at its
/// end and long after, on the same hostile states.
#[test]
fn every_tick_driven_call_links_without_a_panic_path_and_is_finite() {
    let hz = 1000;
    let mut l3s = TickController::new(examples::linear::<f32>().unwrap(), hz).unwrap();
    let mut l3d = TickController::new(examples::linear::<f64>().unwrap(), hz).unwrap();
    let mut bs = TickController::new(examples::basin::<f32>().unwrap(), hz).unwrap();
    let mut bd = TickController::new(examples::basin::<f64>().unwrap(), hz).unwrap();
    let mut as_ = TickController::new(examples::polyakov::<f32>().unwrap(), hz).unwrap();
    let mut ad = TickController::new(examples::polyakov::<f64>().unwrap(), hz).unwrap();
    let armed = 3_600_000u64;
    l3s.arm(armed);
    l3d.arm(armed);
    bs.arm(armed);
    bd.arm(armed);
    as_.arm(armed);
    ad.arm(armed);
    let ticks = [
        0u64,
        armed - 1,
        armed,
        armed + 9_999,
        armed + 10_000,
        armed + 64_999,
        u64::MAX,
    ];
    each_input(|t, x3d, x2d| {
        // The time grid picks a tick (each tick is met many times).
        let i = TIMES
            .iter()
            .position(|v| v.to_bits() == t.to_bits())
            .unwrap_or(0);
        let now = ticks[i % ticks.len()];
        let x3: [f64; 3] = x3d.into();
        let x2: [f64; 2] = x2d.into();
        let (x3s, x2s) = (x3.map(|v| v as f32), x2.map(|v| v as f32));
        let outs32 = [
            ticks_linear3_f32(&l3s, now, &x3s),
            ticks_basin3_f32(&bs, now, &x3s),
            ticks_aldana2_f32(&as_, now, &x2s),
        ];
        let outs64 = [
            ticks_linear3_f64(&l3d, now, &x3),
            ticks_basin3_f64(&bd, now, &x3),
            ticks_aldana2_f64(&ad, now, &x2),
        ];
        assert!(
            outs32.iter().all(|u| u.is_finite()),
            "{now} {x3:?} {outs32:?}"
        );
        assert!(
            outs64.iter().all(|u| u.is_finite()),
            "{now} {x3:?} {outs64:?}"
        );
    });
}

#[test]
fn every_implicit_per_sample_call_links_without_a_panic_path_and_is_finite() {
    let h32 = 1e-3f32;
    let h64 = 1e-3f64;
    let l3s = ImplicitController::new(examples::linear::<f32>().unwrap(), h32).unwrap();
    let l3d = ImplicitController::new(examples::linear::<f64>().unwrap(), h64).unwrap();
    let l2s = ImplicitController::new(linear2::<f32>(), h32).unwrap();
    let l2d = ImplicitController::new(linear2::<f64>(), h64).unwrap();
    let bs = ImplicitController::new(examples::basin::<f32>().unwrap(), h32).unwrap();
    let bd = ImplicitController::new(examples::basin::<f64>().unwrap(), h64).unwrap();
    let as_ = ImplicitController::new(examples::polyakov::<f32>().unwrap(), h32).unwrap();
    let ad = ImplicitController::new(examples::polyakov::<f64>().unwrap(), h64).unwrap();
    let ba = ImplicitController::new(examples::basin_autonomous::<f32>().unwrap(), h32).unwrap();
    let aa = ImplicitController::new(examples::polyakov_autonomous::<f32>().unwrap(), h32).unwrap();
    each_input(|t, x3d, x2d| {
        let (a, b, c) = (x3d[0], x3d[1], x3d[2]);
        let x3s = x3d.map(|v| v as f32);
        let x2s = x2d.map(|v| v as f32);
        let ts = t as f32;
        let outs32 = [
            implicit_linear3_f32(&l3s, ts, &x3s),
            implicit_linear2_f32(&l2s, ts, &x2s),
            implicit_basin3_f32(&bs, ts, &x3s),
            implicit_aldana2_f32(&as_, ts, &x2s),
            implicit_basin3_autonomous_f32(&ba, ts, &x3s),
            implicit_aldana2_autonomous_f32(&aa, ts, &x2s),
        ];
        let steps32 = [
            implicit_linear3_step_f32(&l3s, ts, &x3s),
            implicit_linear2_step_f32(&l2s, ts, &x2s),
            implicit_basin3_step_f32(&bs, ts, &x3s),
            implicit_aldana2_step_f32(&as_, ts, &x2s),
            implicit_basin3_autonomous_step_f32(&ba, ts, &x3s),
            implicit_aldana2_autonomous_step_f32(&aa, ts, &x2s),
        ];
        let outs64 = [
            implicit_linear3_f64(&l3d, t, &x3d),
            implicit_linear2_f64(&l2d, t, &x2d),
            implicit_basin3_f64(&bd, t, &x3d),
            implicit_aldana2_f64(&ad, t, &x2d),
        ];
        let steps64 = [
            implicit_linear3_step_f64(&l3d, t, &x3d),
            implicit_linear2_step_f64(&l2d, t, &x2d),
            implicit_basin3_step_f64(&bd, t, &x3d),
            implicit_aldana2_step_f64(&ad, t, &x2d),
        ];
        let ctx = format!("t={t} x=({a},{b},{c})");
        assert!(outs32.iter().all(|u| u.is_finite()), "{ctx} {outs32:?}");
        assert!(outs64.iter().all(|u| u.is_finite()), "{ctx} {outs64:?}");
        assert!(
            steps32
                .iter()
                .all(|s| s.u.is_finite() && s.residual.is_finite()),
            "{ctx} {steps32:?}"
        );
        assert!(
            steps64
                .iter()
                .all(|s| s.u.is_finite() && s.residual.is_finite()),
            "{ctx} {steps64:?}"
        );
        // `control` is `step(..).u`.
        for (u, s) in outs32.iter().zip(&steps32) {
            assert_eq!(u.to_bits(), s.u.to_bits(), "{ctx}");
        }
        for (u, s) in outs64.iter().zip(&steps64) {
            assert_eq!(u.to_bits(), s.u.to_bits(), "{ctx}");
        }
    });
}
