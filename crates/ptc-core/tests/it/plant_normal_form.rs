//! `NormalFormFeedback` and `FeedbackLinearized` (docs/method.md §9.3):
//! `u = (v − f)/g` against hand values, `g` crossing `g_min`, non-finite
//! `f`, `g`, `v`, `x`, overflow, validation, and the forwarded switching
//! data of a sign law.

use nalgebra::{SVector, Vector2};
use ptc_core::plant::{FeedbackLinearized, NormalForm, NormalFormFeedback, PlantError};
use ptc_core::{examples, Controller, SwitchingController};

/// f = x1² − x2, g = cos(x1): g crosses g_min = 0.1 near x1 = ±1.4706 and
/// changes sign at π/2.
#[derive(Clone, Copy)]
struct Cosine;
impl NormalForm<f64, 2> for Cosine {
    fn f(&self, _t: f64, x: &SVector<f64, 2>) -> f64 {
        x[0] * x[0] - x[1]
    }
    fn g(&self, _t: f64, x: &SVector<f64, 2>) -> f64 {
        x[0].cos()
    }
}

/// A plant returning whatever it is given.
struct Fixed(f64, f64);
impl NormalForm<f64, 2> for Fixed {
    fn f(&self, _t: f64, _x: &SVector<f64, 2>) -> f64 {
        self.0
    }
    fn g(&self, _t: f64, _x: &SVector<f64, 2>) -> f64 {
        self.1
    }
}

#[test]
fn input_is_v_minus_f_over_g() {
    let fb = NormalFormFeedback::new(Cosine, 0.1).unwrap();
    // x = (0, 1): f = −1, g = 1, u = (v + 1)
    assert_eq!(fb.input(0.0, &Vector2::new(0.0, 1.0), 2.0), 3.0);
    // x = (π/3, 0): f = π²/9, g = 1/2 (cos rounds to 0.5000000000000001)
    let x1 = core::f64::consts::FRAC_PI_3;
    let u = fb.input(0.0, &Vector2::new(x1, 0.0), 1.0);
    let want = (1.0 - x1 * x1) / 0.5;
    assert!(
        (u - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
        "{u} vs {want}"
    );
    // a negative g beyond g_min is used as is: x1 = 2, g = cos 2 = −0.416
    let u = fb.input(0.0, &Vector2::new(2.0, 0.0), 0.0);
    assert_eq!(u, (0.0 - 4.0) / 2f64.cos());
}

/// Sweeping x1 across the zero of g = cos x1: u is (v − f)/g where
/// |g| >= g_min and exactly 0 where |g| < g_min; never NaN or ∞.
#[test]
fn g_crossing_g_min_gives_zero() {
    let g_min = 0.1;
    let fb = NormalFormFeedback::new(Cosine, g_min).unwrap();
    let mut zeros = 0;
    for k in 0..=2000 {
        let x1 = 1.3 + 0.5 * k as f64 / 2000.0; // across π/2 ≈ 1.5708
        let x = Vector2::new(x1, 0.3);
        let u = fb.input(0.0, &x, 5.0);
        assert!(u.is_finite());
        if x1.cos().abs() < g_min {
            assert_eq!(u, 0.0, "x1 = {x1}");
            zeros += 1;
        } else {
            assert_eq!(u, (5.0 - (x1 * x1 - 0.3)) / x1.cos(), "x1 = {x1}");
        }
    }
    // |cos x1| < 0.1 on (π/2 − 0.10017, π/2 + 0.10017): 0.2003 of the 0.5 sweep
    assert!((790..=812).contains(&zeros), "{zeros}");
}

#[test]
fn non_finite_model_or_input_gives_zero() {
    let x = Vector2::new(0.1, 0.2);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(
            NormalFormFeedback::new(Fixed(bad, 1.0), 0.5)
                .unwrap()
                .input(0.0, &x, 1.0),
            0.0
        );
        assert_eq!(
            NormalFormFeedback::new(Fixed(0.0, bad), 0.5)
                .unwrap()
                .input(0.0, &x, 1.0),
            0.0
        );
        let fb = NormalFormFeedback::new(Fixed(0.0, 1.0), 0.5).unwrap();
        assert_eq!(fb.input(0.0, &x, bad), 0.0);
        assert_eq!(fb.input(0.0, &Vector2::new(bad, 0.0), 1.0), 0.0);
    }
    // overflow: (MAX − (−MAX)) / g → ±MAX with the sign of g
    let fb = NormalFormFeedback::new(Fixed(-f64::MAX, -0.5), 0.5).unwrap();
    assert_eq!(fb.input(0.0, &x, f64::MAX), -f64::MAX);
    // validation of g_min
    assert!(matches!(
        NormalFormFeedback::new(Fixed(0.0, 1.0), 0.0),
        Err(PlantError::NotPositive { name: "g_min" })
    ));
    assert!(matches!(
        NormalFormFeedback::new(Fixed(0.0, 1.0), f64::NAN),
        Err(PlantError::NonFinite { name: "g_min" })
    ));
}

/// Composed with Ex:Polyakov (sign law, n = 2): u = (v − f)/g for `control`
/// and each one-sided limit; σ, the surface and the switch times are the
/// controller's (the chain state is x).
#[test]
fn feedback_linearized_forwards_the_controller() {
    let c = examples::polyakov::<f64>().unwrap();
    let fb = NormalFormFeedback::new(Cosine, 0.1).unwrap();
    let fl = FeedbackLinearized::new(fb, c);
    for t in [0.0, 0.5, 2.0] {
        let x = Vector2::new(0.4, -0.7);
        assert_eq!(fl.control(t, &x), fb.input(t, &x, c.control(t, &x)));
        assert_eq!(fl.diagnostics(t, &x).u, fl.control(t, &x));
        for side in [-1.0, 1.0] {
            assert_eq!(
                fl.control_on_side(t, &x, side),
                fb.input(t, &x, c.control_on_side(t, &x, side))
            );
        }
        assert_eq!(fl.switching(t, &x), c.switching(t, &x));
        assert_eq!(fl.surface_last(t, &x), c.surface_last(t, &x));
        assert_eq!(fl.kappa(t), c.kappa(t));
    }
    assert_eq!(fl.switch_times(), c.switch_times());
}
