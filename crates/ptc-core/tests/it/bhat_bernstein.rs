//! The Bhat–Bernstein law against a direct `powf` transcription of
//! `w = −sig(z2, a) − sig(φ, a/(2−a))`, `φ = z1 + sig(z2, 2−a)/(2−a)`, its
//! homogeneity (the property behind its finite-time convergence), its
//! validation, and the redesigned controller built on it.

use crate::common::sig_ref;
use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::{
    BhatBernsteinLaw, Controller, Error, Law, LinearLaw, PredefinedTimeController,
    TimeBaseGenerator,
};

/// `(w, φ, Φ)`: the law by `powf`, its `φ`, and `Φ = |z1| + |z2|^(2−a)/(2−a)`,
/// the scale of the sum that forms `φ`.
fn reference(a: f64, z1: f64, z2: f64) -> (f64, f64, f64) {
    let b = 2.0 - a;
    let phi = z1 + sig_ref(z2, b) / b;
    let scale = z1.abs() + z2.abs().powf(b) / b;
    (-sig_ref(z2, a) - sig_ref(phi, a / b), phi, scale)
}

/// The tolerance of one evaluation. `φ` is a sum of terms of total size `Φ`,
/// each within a few ε (the fast powers are within `3.5 ε`, `powf` 1 ulp),
/// so `|Δφ| <= 8 ε Φ`; the outer power `p = a/(2−a) < 1` turns that into
/// `p |φ|^(p−1) |Δφ|`. The `z2` term is within `8 ε` of its value. The
/// points used keep `|φ| >= 1e-6 Φ`, where this first-order bound holds.
fn tolerance(a: f64, z2: f64, phi: f64, scale: f64) -> f64 {
    let p = a / (2.0 - a);
    let eps = f64::EPSILON;
    8.0 * eps * z2.abs().powf(a)
        + p * phi.abs().powf(p - 1.0) * 8.0 * eps * scale
        + 8.0 * eps * phi.abs().powf(p)
}

#[test]
fn matches_the_powf_transcription() {
    let zs = [
        [1.0, 0.0],
        [0.0, 1.0],
        [-3.0, 2.5],
        [1e-3, -4e-2],
        [250.0, -30.0],
        [-1e6, 1e3],
        [7.5, 1e-9],
    ];
    for a in [0.1, 0.25, 0.5, 2.0 / 3.0, 0.9] {
        let w = BhatBernsteinLaw::<f64, 2>::new(a).unwrap();
        for z in zs {
            let (want, phi, scale) = reference(a, z[0], z[1]);
            assert!(phi.abs() >= 1e-6 * scale);
            let got = w.eval(&SVector::from(z), 1.0);
            let tol = tolerance(a, z[1], phi, scale);
            assert!(
                (got - want).abs() <= tol,
                "a={a} z={z:?}: {got} vs {want} (tol {tol})"
            );
            // phi() is the same sum
            assert!((w.phi(z[0], z[1]) - phi).abs() <= 8.0 * f64::EPSILON * scale);
        }
    }
}

#[test]
fn is_zero_only_at_the_origin_and_odd() {
    let w = BhatBernsteinLaw::<f64, 2>::new(0.5).unwrap();
    assert_eq!(w.eval(&SVector::from([0.0, 0.0]), 1.0), 0.0);
    for z in [[1.0, -2.0], [-0.5, 0.25], [3.0, 3.0]] {
        let u = w.eval(&SVector::from(z), 1.0);
        let v = w.eval(&SVector::from([-z[0], -z[1]]), 1.0);
        assert_eq!(u, -v, "w(-z) = -w(z) at {z:?}");
    }
}

#[test]
fn f32_agrees_with_f64() {
    let w64 = BhatBernsteinLaw::<f64, 2>::new(0.5).unwrap();
    let w32 = BhatBernsteinLaw::<f32, 2>::new(0.5).unwrap();
    for z in [[1.0f32, 0.5], [-3.0, 2.0], [0.01, -0.2]] {
        let u32 = w32.eval(&SVector::from(z), 1.0);
        let u64 = w64.eval(&SVector::from([f64::from(z[0]), f64::from(z[1])]), 1.0);
        let (_, phi, scale) = reference(0.5, f64::from(z[0]), f64::from(z[1]));
        // the f64 tolerance rescaled to f32's epsilon
        let tol =
            tolerance(0.5, f64::from(z[1]), phi, scale) * f64::from(f32::EPSILON) / f64::EPSILON;
        assert!((f64::from(u32) - u64).abs() <= tol, "{z:?}: {u32} vs {u64}");
    }
}

#[test]
fn validates_its_exponent_and_order() {
    for bad in [0.0, 1.0, -0.5, 1.5] {
        assert_eq!(
            BhatBernsteinLaw::<f64, 2>::new(bad).unwrap_err(),
            Error::OutOfRange {
                name: "a",
                range: "(0, 1)"
            }
        );
    }
    assert_eq!(
        BhatBernsteinLaw::<f64, 2>::new(f64::NAN).unwrap_err(),
        Error::NonFinite { name: "a" }
    );
    assert!(matches!(
        BhatBernsteinLaw::<f64, 3>::new(0.5).unwrap_err(),
        Error::UnsupportedDimension { n: 3, .. }
    ));
    assert!(matches!(
        BhatBernsteinLaw::<f64, 1>::new(0.5).unwrap_err(),
        Error::UnsupportedDimension { n: 1, .. }
    ));
}

#[test]
fn has_no_uniform_settling_bound() {
    let w = BhatBernsteinLaw::<f64, 2>::new(0.5).unwrap();
    assert_eq!(Law::<f64, 2>::settling_bound(&w), None);
    assert_eq!(Law::<f64, 2>::linear_row(&w), None);
}

#[test]
fn redesign_needs_eta_one() {
    // No settling bound: Theorem 1 needs eta = 1.
    let w_l = LinearLaw::<f64, 2>::new([3.0, 2.0]).unwrap();
    let law = BhatBernsteinLaw::<f64, 2>::new(0.5).unwrap();
    let short = TimeBaseGenerator::new(2.0, 1.0, 0.5).unwrap();
    assert!(matches!(
        PredefinedTimeController::<f64, 2, _, _>::new(short, law, w_l),
        Err(Error::EtaTooSmall { .. })
    ));
    let gain = TimeBaseGenerator::new(2.0, 1.0, 1.0).unwrap();
    let ctrl = PredefinedTimeController::<f64, 2, _, _>::new(gain, law, w_l).unwrap();
    for x in [[1.0, -1.0], [-20.0, 3.0], [f64::NAN, 0.0], [1e300, 1e300]] {
        assert!(ctrl.control(0.5, &SVector::from(x)).is_finite());
    }
}

proptest! {
    /// `w(λ^(2−a) z1, λ z2) = λ^a w(z1, z2)`: homogeneity of degree `a − 1`
    /// with weights `(2 − a, 1)` (the closed loop `z1' = z2, z2' = w` is then
    /// homogeneous of negative degree, hence finite-time stable given its
    /// asymptotic stability; Bhat & Bernstein 1998). Both sides are
    /// evaluated in floating point, each within [`tolerance`].
    #[test]
    fn is_homogeneous(a in 0.1f64..0.9, lambda in 0.1f64..10.0,
                      z1 in -10.0f64..10.0, z2 in -10.0f64..10.0) {
        let (_, phi, scale) = reference(a, z1, z2);
        prop_assume!(phi.abs() >= 1e-6 * scale);
        let w = BhatBernsteinLaw::<f64, 2>::new(a).unwrap();
        let (y1, y2) = (lambda.powf(2.0 - a) * z1, lambda * z2);
        let lhs = w.eval(&SVector::from([y1, y2]), 1.0);
        let rhs = lambda.powf(a) * w.eval(&SVector::from([z1, z2]), 1.0);
        let (_, phi_l, scale_l) = reference(a, y1, y2);
        // each side within its tolerance; the powers of λ add 4 ε relative
        // (of rounded λ^(2−a), λ^a) times the conditioning of φ, |φ|/Φ >= 1e-6
        let tol = tolerance(a, y2, phi_l, scale_l)
            + lambda.powf(a) * tolerance(a, z2, phi, scale)
            + 4.0 * f64::EPSILON * lhs.abs() * (1.0 + scale / phi.abs());
        prop_assert!((lhs - rhs).abs() <= tol, "{} vs {} (tol {})", lhs, rhs, tol);
    }
}

#[test]
fn exponent_is_the_one_built_with() {
    for a in [0.25, 0.5, 0.9] {
        assert_eq!(BhatBernsteinLaw::<f64, 2>::new(a).unwrap().exponent(), a);
    }
}
