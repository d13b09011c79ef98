//! `Tracking` (docs/method.md §9.1): the formula `u = r⁽ⁿ⁾ + C(t, x − r)`,
//! the forwarded switching data, the safe output for a non-finite
//! reference, and the closed loop: the tracking error of the chain under
//! Ex:Linear (Tc = 10) follows the regulation loop from `e0` step for step
//! and reaches 0 before Tc.

use crate::plant_rk4::integrate;
use nalgebra::{SVector, Vector1, Vector3};
use ptc_core::plant::{FnReference, Reference, ReferenceSample, SineReference, Tracking};
use ptc_core::{examples, Controller, PredefinedTimeController, SwitchingController};

const KAPPA_MAX: f64 = 1e4;

#[test]
fn control_is_feed_forward_plus_controller_on_the_error() {
    let c = examples::linear::<f64>().unwrap();
    let r = SineReference::new(2.0, 1.0, 0.3).unwrap();
    let tr = Tracking::new(c, r);
    for t in [0.0, 2.0, 9.5, 10.0, 11.0] {
        let x = Vector3::new(1.0, -2.0, 0.5);
        let s = Reference::<f64, 3>::sample(&r, t);
        let want = s.top + c.control(t, &(x - s.lower));
        assert_eq!(tr.control(t, &x), want, "t = {t}");
        assert_eq!(tr.diagnostics(t, &x).u, want);
        assert_eq!(tr.kappa(t), c.kappa(t));
    }
    assert_eq!(tr.switch_times(), c.switch_times());
}

/// With the sign law (Ex:Polyakov, n = 2) the switching function, the
/// one-sided limits and the surface are the controller's in `e`.
#[test]
fn switching_data_is_the_controllers_in_the_error() {
    let c = examples::polyakov::<f64>().unwrap();
    let r = SineReference::new(1.0, 2.0, 0.0).unwrap();
    let tr = Tracking::new(c, r);
    for t in [0.0, 0.5, 0.9, 3.0] {
        let x = SVector::from([0.4, -1.0]);
        let s = Reference::<f64, 2>::sample(&r, t);
        let e = x - s.lower;
        assert_eq!(tr.switching(t, &x), c.switching(t, &e));
        for side in [-1.0, 1.0] {
            assert_eq!(
                tr.control_on_side(t, &x, side),
                s.top + c.control_on_side(t, &e, side)
            );
        }
        let x2 = tr.surface_last(t, &x).unwrap();
        assert_eq!(x2, c.surface_last(t, &e).unwrap() + s.lower[1]);
        // on that surface, σ(t, e) ≈ 0
        let on = SVector::from([x[0], x2]);
        let sigma = tr.switching(t, &on).unwrap();
        assert!(sigma.abs() < 1e-12, "t = {t}: σ = {sigma:e}");
    }
}

#[test]
fn non_finite_reference_gives_zero() {
    let c = examples::linear::<f64>().unwrap();
    let bad = FnReference::new(|t: f64| ReferenceSample {
        lower: Vector3::new(t, f64::NAN, 0.0),
        top: 1.0,
    });
    let tr = Tracking::new(c, bad);
    let x = Vector3::new(1.0, 1.0, 1.0);
    assert_eq!(tr.control(1.0, &x), 0.0);
    let d = tr.diagnostics(1.0, &x);
    assert_eq!(d.u, 0.0);
    assert!(d.saturation.non_finite_state);
    assert_eq!(tr.switching(1.0, &x), None);
    assert_eq!(tr.control_on_side(1.0, &x, 1.0), 0.0);
    let inf_top = FnReference::new(|_t: f64| ReferenceSample {
        lower: Vector1::new(0.0),
        top: f64::INFINITY,
    });
    let a = ptc_core::AutonomousController::new(ptc_core::LinearLaw::new([1.0]).unwrap());
    assert_eq!(
        Tracking::new(a, inf_top).control(0.0, &Vector1::new(1.0)),
        0.0
    );
    // an overflowing sum saturates
    let huge = FnReference::new(|_t: f64| ReferenceSample {
        lower: Vector1::new(0.0),
        top: f64::MAX,
    });
    let tr = Tracking::new(a, huge);
    assert_eq!(tr.control(0.0, &Vector1::new(-f64::MAX)), f64::MAX);
}

/// The chain x''' = u under Tracking(Ex:Linear with `kappa_max = 1e4`,
/// 2 sin(t + 0.3)) from x0 = (5, −3, 1), RK4 with steps of 1e-3 in τ.
///
/// The tracking error e = x − r obeys the regulation loop z''' = C(t, z)
/// from z0 = e0 (the same RK4 and steps) down to a floor: x ≈ r ≠ 0 is held
/// to ε |r| absolutely, and the window's gain turns that rounding of e_1
/// into e_i ~ κ^(i−1) ε |r| (docs/method.md §9.1; the reason for
/// `kappa_max`). So, with `floor_i(t) = 1e3 · κ(t)^(i−1) · ε · 2` (|r| <= 2,
/// 1e3 covering the law's gains up to 257 and the accumulation of the
/// contracting loop):
/// * until κ saturates (t < Tc (1 − 1e-5)): |e_i − z_i| <= floor_i(t) +
///   1e-7 |z_i| (the second term: RK4's truncation error on the reference's
///   share of x, (h κ)⁴ ~ 1e-12 a step);
/// * from there on, through Tc and after it: |e|_∞ <= floor_3(κ_max) +
///   1e-8 |e0|₁ (the regulation envelope of closed_loop_linear.rs is
///   below 1e-7 M there; after Tc, w_L has real roots −1, −2, −3 and carries
///   the acceleration floor into e_1, e_2 without growth).
#[test]
fn tracking_error_reaches_zero_before_tc() {
    let c = examples::linear::<f64>().unwrap();
    let gain = c.gain().with_kappa_max(KAPPA_MAX).unwrap();
    let c = PredefinedTimeController::new(gain, *c.w_l0(), *c.w_l()).unwrap();
    let r = SineReference::new(2.0, 1.0, 0.3).unwrap();
    let tr = Tracking::new(c, r);
    let x0 = Vector3::new(5.0, -3.0, 1.0);
    let e0 = x0 - Reference::<f64, 3>::sample(&r, 0.0).lower;
    let tc = 10.0;
    let chain = |u: f64, x: &Vector3<f64>| Vector3::new(x[1], x[2], u);
    let run = |f: &dyn Fn(f64, &Vector3<f64>) -> Vector3<f64>,
               x0: Vector3<f64>,
               out: &dyn Fn(f64, &Vector3<f64>) -> Vector3<f64>| {
        let mut v = Vec::new();
        integrate(f, x0, 0.0, 12.0, tc, 1e-3, 1e-3, 1e-11, |t, x| {
            v.push((t, out(t, x)))
        });
        v
    };
    let tracked = run(&|t, x| chain(tr.control(t, x), x), x0, &|t, x| {
        x - Reference::<f64, 3>::sample(&r, t).lower
    });
    let regulated = run(&|t, z| chain(c.control(t, z), z), e0, &|_, z| *z);
    assert_eq!(tracked.len(), regulated.len());
    let n0 = e0.lp_norm(1);
    // κ(t) in the window, until it saturates at KAPPA_MAX
    let floor = |t: f64, i: usize| 1e3 * c.kappa(t).powi(i as i32) * f64::EPSILON * 2.0;
    let sat = tc * (1.0 - 1e-5);
    let late = floor(sat, 2) + 1e-8 * n0;
    let (mut worst_diff, mut worst_after) = (0.0f64, 0.0f64);
    for ((t, e), (t2, z)) in tracked.iter().zip(&regulated) {
        assert_eq!(t, t2);
        if *t < sat {
            for i in 0..3 {
                let tol = floor(*t, i) + 1e-7 * z[i].abs();
                let d = (e[i] - z[i]).abs();
                worst_diff = worst_diff.max(d / tol);
                assert!(d <= tol, "t = {t}, i = {i}: e = {e}, z = {z}");
            }
        } else {
            worst_after = worst_after.max(e.amax() / late);
            assert!(e.amax() <= late, "t = {t}: e = {e}");
        }
    }
    eprintln!(
        "max |e_i - z_i| / tol_i before Tc(1-1e-5): {worst_diff:e}; \
         max |e|_inf / late after: {worst_after:e}"
    );
}
