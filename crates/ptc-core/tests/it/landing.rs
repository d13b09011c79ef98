//! The implicit discretization's landing (`ptc_core::discrete::deadbeat_row`,
//! `ImplicitController::with_landing`): the deadbeat row against exact
//! rational values, its nilpotency for every period, and the sampled loop
//! arriving at the origin by the deadline.

use crate::common::zoh;
use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::discrete::{deadbeat_row, deadbeat_unit, ImplicitController};
use ptc_core::{examples, Controller};

/// `K` of the unit-period chain from Ackermann's formula in exact rational
/// arithmetic (computed outside the crate, with fractions), `n = 1 … 5`.
/// The crate computes it in `f64` through a Gauss–Jordan inverse of the
/// reachability matrix, whose condition number is below `1e4` for `n <= 5`:
/// `1e-12` relative covers it.
#[test]
fn deadbeat_unit_is_ackermanns_row() {
    fn check<const N: usize>(exact: [f64; N]) {
        let k = deadbeat_unit::<N>().unwrap();
        for (got, want) in k.iter().zip(exact) {
            assert!((got - want).abs() <= 1e-12 * want.abs(), "n = {N}: {k:?}");
        }
    }
    check([1.0]);
    check([1.0, 3.0 / 2.0]);
    check([1.0, 2.0, 11.0 / 6.0]);
    check([1.0, 5.0 / 2.0, 35.0 / 12.0, 25.0 / 12.0]);
    check([1.0, 3.0, 17.0 / 4.0, 15.0 / 4.0, 137.0 / 60.0]);
}

/// `(Φ(h) + Γ(h) dᵀ)ⁿ = 0`: `n` sampled steps from any state end at the
/// origin. Measured in `ξ_i = h^(i−1) x_i`, where the loop is the
/// unit-period one, the result is rounding: `1e-12` of the start.
fn lands_in_n_steps<const N: usize>(h: f64, x0: [f64; N]) {
    let d = deadbeat_row::<f64, N>(h).unwrap();
    let (phi, gamma) = zoh::<N>(h);
    let xi = |x: &SVector<f64, N>| {
        (0..N)
            .map(|i| (x[i] * h.powi(i as i32)).abs())
            .fold(0.0, f64::max)
    };
    let mut x = SVector::from(x0);
    let start = xi(&x);
    for _ in 0..N {
        x = phi * x + gamma * d.dot(&x);
    }
    assert!(xi(&x) <= 1e-12 * start, "h = {h}: {x:?}");
}

proptest! {
    #[test]
    fn deadbeat_row_is_nilpotent(
        log_h in -5.0f64..1.0,
        x in proptest::array::uniform3(-1e3f64..1e3),
    ) {
        let h = 10f64.powf(log_h);
        lands_in_n_steps::<1>(h, [x[0]]);
        lands_in_n_steps::<2>(h, [x[0], x[1]]);
        lands_in_n_steps::<3>(h, x);
        lands_in_n_steps::<4>(h, [x[0], x[1], x[2], x[0] - x[1]]);
    }
}

#[test]
fn deadbeat_row_refuses_bad_periods() {
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(deadbeat_row::<f64, 3>(h).is_none(), "h = {h}");
    }
    // 1/h³ overflows f32 for h = 1e-13.
    assert!(deadbeat_row::<f32, 3>(1e-13).is_none());
    assert!(deadbeat_row::<f32, 3>(1e-3).is_some());
}

/// The sampled loop of a controller under its implicit discretization, on
/// the exact chain (`δ = 0`): the states at `t_k = k h`, `k = 0 … K`.
fn run<C: Controller<f64, N>, const N: usize>(
    imp: &ImplicitController<f64, N, C>,
    x0: [f64; N],
    t_end: f64,
) -> Vec<(f64, SVector<f64, N>)> {
    let h = imp.period();
    let (phi, gamma) = zoh::<N>(h);
    let mut x = SVector::from(x0);
    let steps = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    for k in 0..=steps {
        let t = k as f64 * h;
        out.push((t, x));
        x = phi * x + gamma * imp.control(t, &x);
    }
    out
}

/// Ex:Linear: from every paper initial state, at `h = 1e-3` and `1e-4`, the
/// state at the first sample at or after `Tc − 3h/2` (before `Tc`) is the
/// origin up to rounding, and it stays there: `sup ‖x‖∞` on `[Tc + 0.1, Tc + 2]` is
/// below the issue's `1e-6`. The rounding bound: the deadbeat controls are
/// about `|x_n| / h` with `|x_n| <= 5e4 · (4.5 h)^(1/2)` (the window's
/// `x_3 ∝ (Tc − t)^(1/2)`), and each of the `n` steps leaves `~4 ε` of
/// `|Γ u| <= 1e3` in the state: far below `1e-6`. Without the landing the
/// same loop leaves `O(h^(3/2) ‖x0‖)` (docs/sampled.md): above `1e-6`.
#[test]
fn ex_linear_lands_by_the_deadline() {
    let ctrl = examples::linear::<f64>().unwrap();
    let tc = ctrl.window().unwrap().1;
    for h in [1e-3, 1e-4] {
        let imp = ImplicitController::new(ctrl, h).unwrap();
        let start = imp.landing_start().unwrap();
        assert!((start - (tc - 4.5 * h)).abs() <= 1e-12);
        for x0 in examples::LINEAR_X0 {
            let traj = run(&imp, x0, tc + 2.0);
            let landed = traj.iter().find(|(t, _)| *t >= tc - 1.5 * h).unwrap();
            assert!(landed.0 < tc - 0.5 * h, "h = {h}: {landed:?}");
            assert!(landed.1.amax() <= 1e-9, "h = {h}, x0 = {x0:?}: {landed:?}");
            let after = traj
                .iter()
                .filter(|(t, _)| *t >= tc + 0.1)
                .map(|(_, x)| x.amax())
                .fold(0.0, f64::max);
            assert!(after <= 1e-6, "h = {h}, x0 = {x0:?}: {after:e}");
            let off = ImplicitController::new(ctrl, h)
                .unwrap()
                .with_landing(false);
            assert_eq!(off.landing_start(), None);
            let off_after = run(&off, x0, tc + 2.0)
                .iter()
                .filter(|(t, _)| *t >= tc + 0.1)
                .map(|(_, x)| x.amax())
                .fold(0.0, f64::max);
            assert!(off_after > 1e3 * after.max(1e-12), "h = {h}: {off_after:e}");
        }
    }
}

/// In the landing the call is the deadbeat row (`step` says so); before it
/// and after the deadline it is not; a non-finite state gives `0`; an
/// autonomous controller has no deadline and no landing.
#[test]
fn landing_acts_only_before_the_deadline() {
    let ctrl = examples::linear::<f64>().unwrap();
    let tc = ctrl.window().unwrap().1;
    let h = 1e-3;
    let imp = ImplicitController::new(ctrl, h).unwrap();
    let d = deadbeat_row::<f64, 3>(h).unwrap();
    let x = SVector::from([1e-4, -2e-3, 3e-2]);
    for t in [tc - 4.5 * h, tc - 2.0 * h, tc - 1e-12] {
        let s = imp.step(t, &x);
        assert!(s.landing, "t = {t}");
        assert_eq!(s.u, d.dot(&x));
        assert_eq!(imp.control(t, &x), s.u);
        assert_eq!(imp.control(t, &SVector::from([f64::NAN, 0.0, 0.0])), 0.0);
        assert_eq!(
            imp.control(t, &SVector::from([0.0, f64::INFINITY, 0.0])),
            0.0
        );
        // d · x overflows for a finite state: the limit, with d's sign.
        let huge = SVector::from([f64::MAX, 0.0, 0.0]);
        assert_eq!(imp.control(t, &huge), -imp.u_max());
    }
    for t in [tc - 4.6 * h, 5.0, tc, tc + 1.0] {
        assert!(!imp.step(t, &x).landing, "t = {t}");
    }
    let capped = ImplicitController::new(ctrl, h)
        .unwrap()
        .with_u_max(10.0)
        .unwrap();
    assert_eq!(
        capped.control(tc - h, &SVector::from([0.0, 0.0, 1e3])),
        -10.0
    );
    let auto = ImplicitController::new(examples::basin_autonomous::<f64>().unwrap(), h).unwrap();
    assert_eq!(auto.landing_start(), None);
}

/// `f32`, as firmware runs it: Ex:Linear from `(50, 50, 50)` at `h = 1e-3`
/// lands within `f32` rounding (`|Γ u| ~ 1e2` at `6e-8` relative) and stays
/// below `1e-2` (the firmware's residual ball) after the deadline.
#[test]
fn ex_linear_lands_in_f32() {
    let ctrl = examples::linear::<f32>().unwrap();
    let tc = ctrl.window().unwrap().1;
    let h = 1e-3f32;
    let imp = ImplicitController::new(ctrl, h).unwrap();
    let (phi, gamma) = zoh::<3>(f64::from(h));
    let mut x = SVector::from([50.0f64; 3]);
    let mut worst_after = 0.0f64;
    for k in 0..12_000 {
        let t = k as f32 * h;
        let u = imp.control(t, &x.map(|v| v as f32));
        x = phi * x + gamma * f64::from(u);
        if t >= tc + 0.1 {
            worst_after = worst_after.max(x.amax());
        }
    }
    assert!(worst_after <= 1e-4, "{worst_after:e}");
}
