//! The output stage's NaN fallback: when `w(x)` overflows to NaN, the sign
//! of `w` on the shrunk state `2^-64 x` decides `u = ±u_max`.

use ptc_core::{AutonomousController, Controller, LinearLaw};

#[test]
fn the_nan_fallback_takes_the_sign_of_the_law() {
    // w(x) = −(6 x1 + 11 x2 + 6 x3): at (MAX, −MAX, MAX) the products
    // overflow to inf − inf = NaN, and w(2^-64 x) = −MAX·2^-64 < 0.
    let ctrl = AutonomousController::new(LinearLaw::new([6.0, 11.0, 6.0]).unwrap());
    let m = f64::MAX;
    for (x, u) in [([m, -m, m], -m), ([-m, m, -m], m)] {
        let x = nalgebra::SVector::<f64, 3>::from(x);
        assert_eq!(ctrl.control(0.0, &x), u, "x = {x:?}");
        let d = ctrl.diagnostics(0.0, &x);
        assert_eq!(d.u, u);
        assert!(d.saturation.nan_fallback, "{:?}", d.saturation);
    }
}

/// `Saturation::any` is the disjunction of its four flags.
#[test]
fn saturation_any_is_true_iff_a_flag_is_set() {
    use ptc_core::Saturation;
    assert!(!Saturation::default().any());
    for i in 0..4 {
        let s = Saturation {
            kappa: i == 0,
            output: i == 1,
            nan_fallback: i == 2,
            non_finite_state: i == 3,
        };
        assert!(s.any(), "flag {i}");
    }
}
