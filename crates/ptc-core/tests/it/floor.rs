//! The implicit discretization's resolution floor
//! (`ImplicitController::floor`): below `√MIN_POSITIVE` a sample that would
//! go to the iterative solve gets the deadbeat row's control, so the `f32`
//! loop of a fractional-power law that has converged into the subnormal
//! range neither spends its evaluation caps on rounding nor leaves the
//! origin.

use crate::common::zoh;
use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::discrete::{deadbeat_row, deadbeat_unit, shift_coordinates, ImplicitController};
use ptc_core::{examples, Controller};

/// One period of the chain of three integrators under zero-order hold, in
/// `f32` as firmware steps it: `x_i ← Σ_m v_{i+m} h^m / m!`, `v = (x, u)`.
fn zoh_step_f32(x: &mut [f32; 3], u: f32, h: f32) {
    let v = [x[0], x[1], x[2], u];
    for (i, xi) in x.iter_mut().enumerate() {
        let mut acc = 0.0f32;
        let mut c = 1.0f32;
        for (m, vm) in v.iter().skip(i).enumerate() {
            if m > 0 {
                c *= h / m as f32;
            }
            acc += vm * c;
        }
        *xi = acc;
    }
}

/// The shift coordinates of the unit-period deadbeat loop: `T A = S T`
/// (`S` the shift, `(S w)_j = w_(j+1)`, `w_n ↦ 0`), computed here from
/// `K` (itself checked against exact rationals in landing.rs), for
/// `n = 1 … 5`: so `‖T ξ‖∞` cannot grow along the loop. `1e-10` relative
/// to the entries' scale covers the `f64` Gauss–Jordan inverse behind `K`
/// and `T⁻¹` (condition numbers below `1e4`).
#[test]
fn the_deadbeat_loop_is_a_shift_in_its_coordinates() {
    fn check<const N: usize>() {
        let (t, inv_norm) = shift_coordinates::<N>().unwrap();
        let k = deadbeat_unit::<N>().unwrap();
        let (phi, gamma) = zoh::<N>(1.0);
        let a = phi - gamma * k.transpose();
        let ta = t * a;
        let scale = t.amax().max(1.0);
        for i in 0..N {
            for j in 0..N {
                let shifted = if i + 1 < N { t[(i + 1, j)] } else { 0.0 };
                assert!(
                    (ta[(i, j)] - shifted).abs() <= 1e-10 * scale,
                    "n = {N}: {ta} vs {t}"
                );
            }
        }
        let inv = t.try_inverse().unwrap();
        let norm = (0..N)
            .map(|i| (0..N).map(|j| inv[(i, j)].abs()).sum::<f64>())
            .fold(0.0, f64::max);
        assert!((norm - inv_norm).abs() <= 1e-10 * norm, "n = {N}");
    }
    check::<1>();
    check::<2>();
    check::<3>();
    check::<4>();
    check::<5>();
    // `‖T⁻¹‖∞` in exact rationals (computed outside the crate): the floor's
    // radius divides by it.
    let exact = [1.0, 2.0, 4.5, 32.0 / 3.0, 625.0 / 24.0];
    let got = [
        shift_coordinates::<1>().unwrap().1,
        shift_coordinates::<2>().unwrap().1,
        shift_coordinates::<3>().unwrap().1,
        shift_coordinates::<4>().unwrap().1,
        shift_coordinates::<5>().unwrap().1,
    ];
    for (g, e) in got.iter().zip(exact) {
        assert!((g - e).abs() <= 1e-10 * e, "{got:?}");
    }
}

proptest! {
    /// Inside the floor the deadbeat loop stays inside it (the shift
    /// coordinates do not grow), every state of it is within
    /// `‖x‖∞ < √MIN_POSITIVE`, and it is at the origin after `n` samples,
    /// to the rounding of its steps: `64 ε` of the largest state on the way
    /// (each of the three steps rounds `Φ x + Γ u` at a few `ε` of its
    /// terms, which `d` weighs by up to `|K|_1 <= 5` on the way).
    #[test]
    fn the_floor_holds_the_deadbeat_loop(
        h in 1e-5f64..1e-1,
        w in proptest::array::uniform3(-1.0f64..1.0),
        r in 0.0f64..0.999,
    ) {
        let imp = ImplicitController::new(examples::basin::<f64>().unwrap(), h).unwrap();
        let (t, inv_norm) = shift_coordinates::<3>().unwrap();
        // A state in the ball: w scaled to ‖w‖∞ = r F, back to x.
        let f = f64::MIN_POSITIVE.sqrt() * h * h / inv_norm;
        let w = SVector::from(w);
        let w = w * (r * f / w.amax().max(1e-300));
        let xi = t.try_inverse().unwrap() * w;
        let mut x = SVector::from([xi[0], xi[1] / h, xi[2] / (h * h)]);
        let d = deadbeat_row::<f64, 3>(h).unwrap();
        let (phi, gamma) = zoh::<3>(h);
        let mut largest = x.amax();
        for k in 0..3 {
            prop_assert!(x.amax() < f64::MIN_POSITIVE.sqrt(), "k = {k}: {x:?}");
            prop_assert!(imp.in_floor(&x) || x.amax() == 0.0 || r * f < 1e-300, "k = {k}: {x:?}");
            let s = imp.step(40.0, &x);
            prop_assert!(s.floor && s.u == d.dot(&x), "k = {k}: {s:?}");
            x = phi * x + gamma * s.u;
            largest = largest.max(x.amax());
        }
        prop_assert!(x.amax() <= 64.0 * f64::EPSILON * largest, "{x:?} against {largest:e}");
    }
}

/// A state in the floor gets the deadbeat row's control (`step` says so,
/// with no evaluation); ten orders of magnitude above it, the law's own
/// solve; a law with a closed form (Ex:Linear) keeps its closed form at
/// any scale.
#[test]
fn in_the_floor_the_sample_is_the_deadbeat_rows() {
    let h = 1e-3;
    let basin = ImplicitController::new(examples::basin::<f64>().unwrap(), h).unwrap();
    let d = deadbeat_row::<f64, 3>(h).unwrap();
    let tiny = SVector::from([1e-170, -3e-168, 2e-166]);
    assert!(basin.in_floor(&tiny));
    assert!(!basin.in_floor(&(tiny * 1e10)));
    for t in [1.0, 40.0, 64.0] {
        let s = basin.step(t, &tiny);
        assert!(s.floor && !s.landing && s.converged, "t = {t}: {s:?}");
        assert_eq!((s.u, s.evaluations, s.residual), (d.dot(&tiny), 0, 0.0));
        assert_eq!(basin.control(t, &tiny), s.u);
        let above = basin.step(t, &(tiny * 1e10));
        assert!(!above.floor, "t = {t}: {above:?}");
    }
    let linear = ImplicitController::new(examples::linear::<f64>().unwrap(), h).unwrap();
    let s = linear.step(1.0, &tiny);
    assert!(!s.floor && s.evaluations == 0, "{s:?}");
}

/// Ex:Basin1 in `f32`, as the firmware runs it (`h = 1e-3`, from the first
/// paper state over `[0, Tc + 1)`): the state converges through `f32`'s
/// normal range into the floor, and from then on every sample up to `Tc`
/// is the deadbeat row's. So no sample of the loop needs
/// more than 7 law evaluations (the own solve's, with its residual check;
/// without the floor the subnormal states, from `t ≈ 44.5` on, sent about
/// one sample in two to the bracketing solve with 20 or more), and the
/// state after `Tc` is the origin to `f32` rounding of subnormals.
#[test]
fn the_f32_basin_loop_stays_cheap_and_at_the_origin_below_the_floor() {
    let ctrl = examples::basin::<f32>().unwrap();
    let tc = ctrl.window().unwrap().1;
    let h = 1e-3f32;
    let imp = ImplicitController::new(ctrl, h).unwrap();
    let x0 = examples::BASIN_X0[0];
    let mut x = x0.map(|v| v as f32);
    let steps = ((f64::from(tc) + 1.0) / 1e-3).round() as usize;
    let (mut worst, mut floored, mut after) = (0u32, 0usize, 0.0f32);
    for k in 0..steps {
        let t = k as f32 * h;
        let s = imp.step(t, &SVector::from(x));
        worst = worst.max(s.evaluations);
        floored += usize::from(s.floor);
        if t >= tc {
            after = after.max(x.iter().fold(0.0f32, |m, v| m.max(v.abs())));
        }
        zoh_step_f32(&mut x, s.u, h);
    }
    assert!(worst <= 7, "{worst}");
    assert!(floored > 10_000, "{floored}");
    assert!(after < f32::MIN_POSITIVE.sqrt(), "{after:e}");
}
