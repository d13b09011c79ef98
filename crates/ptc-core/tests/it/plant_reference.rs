//! References (docs/method.md §9.1): the polynomial's derivatives against
//! the derivative coefficients formed independently (differentiate the
//! coefficient list, then sum `c_j t^j` by `powi`); the sine's against the
//! closed forms `A ω sin`, `A ω cos` written out; bad input.

use ptc_core::plant::{PlantError, PolynomialReference, Reference, SineReference};

/// `d/dt` of a coefficient list.
fn differentiate(c: &[f64]) -> Vec<f64> {
    c.iter()
        .enumerate()
        .skip(1)
        .map(|(j, cj)| j as f64 * cj)
        .collect()
}

fn eval(c: &[f64], t: f64) -> f64 {
    c.iter()
        .enumerate()
        .map(|(j, cj)| cj * t.powi(j as i32))
        .sum()
}

#[test]
fn polynomial_derivatives_match_differentiated_coefficients() {
    // a degree-5 rest-to-rest move 10 t³ − 15 t⁴ + 6 t⁵ plus a constant and a ramp
    let coeffs = [0.5, -2.0, 0.0, 10.0, -15.0, 6.0];
    let r = PolynomialReference::new(coeffs).unwrap();
    for t in [0.0, 0.3, 1.0, -1.7, 2.5] {
        let s = Reference::<f64, 4>::sample(&r, t);
        let mut c = coeffs.to_vec();
        let mut want = Vec::new();
        for _ in 0..=4 {
            want.push(eval(&c, t));
            c = differentiate(&c);
        }
        let got = [s.lower[0], s.lower[1], s.lower[2], s.lower[3], s.top];
        for k in 0..=4 {
            // sums of <= 6 terms of size <= 6!·15·|t|^5 ≈ 1e6: 1e-12 relative
            // to that scale is ~ 4000 eps.
            let scale = 1.0 + 720.0 * 15.0 * t.abs().max(1.0).powi(5);
            assert!(
                (got[k] - want[k]).abs() <= 1e-14 * scale,
                "t = {t}, k = {k}: {} vs {}",
                got[k],
                want[k]
            );
        }
    }
    // derivatives beyond the degree are 0; D = 1 is a set-point
    let step = PolynomialReference::new([3.0]).unwrap();
    let s = Reference::<f64, 2>::sample(&step, 7.0);
    assert_eq!((s.lower[0], s.lower[1], s.top), (3.0, 0.0, 0.0));
    assert_eq!(r.derivative(6, 1.3), 0.0);
}

#[test]
fn sine_derivatives_match_closed_forms() {
    let (a, w, p): (f64, f64, f64) = (1.5, 2.5, 0.4);
    let r = SineReference::new(a, w, p).unwrap();
    for t in [0.0, 0.7, 3.1, -2.0, 100.0] {
        let th = w * t + p;
        let want = [
            a * th.sin(),
            a * w * th.cos(),
            -a * w * w * th.sin(),
            -a * w * w * w * th.cos(),
            a * w.powi(4) * th.sin(),
        ];
        let s = Reference::<f64, 4>::sample(&r, t);
        let got = [s.lower[0], s.lower[1], s.lower[2], s.lower[3], s.top];
        for k in 0..=4 {
            // the same sin/cos, powers of ω by products vs powi: a few ulp
            assert!(
                (got[k] - want[k]).abs() <= 8.0 * f64::EPSILON * a * w.powi(k as i32),
                "t = {t}, k = {k}"
            );
        }
    }
    // f32
    let r32 = SineReference::<f32>::new(1.0, 2.0, 0.0).unwrap();
    let s = Reference::<f32, 1>::sample(&r32, 0.0);
    assert_eq!((s.lower[0], s.top), (0.0, 2.0));
}

#[test]
fn bad_references() {
    assert_eq!(
        PolynomialReference::new([1.0, f64::NAN]),
        Err(PlantError::NonFinite { name: "coeffs" })
    );
    assert_eq!(
        SineReference::new(1.0, f64::INFINITY, 0.0),
        Err(PlantError::NonFinite { name: "omega" })
    );
    assert_eq!(
        SineReference::new(f64::NAN, 1.0, 0.0),
        Err(PlantError::NonFinite { name: "amplitude" })
    );
    assert_eq!(
        SineReference::new(1.0, 1.0, f64::NEG_INFINITY),
        Err(PlantError::NonFinite { name: "phase" })
    );
    // t⁵ overflows f32 at |t| > 4e7: the sample says it is not finite
    let r = PolynomialReference::<f32, 6>::new([0.0, 0.0, 0.0, 0.0, 0.0, 1.0]).unwrap();
    assert!(!Reference::<f32, 2>::sample(&r, 1e8).is_finite());
    assert!(Reference::<f32, 2>::sample(&r, 10.0).is_finite());
}

/// The accessors return what was given, `is_finite` looks at all `n + 1`
/// values, and the error messages name the parameter.
#[test]
fn accessors_finiteness_and_messages() {
    use nalgebra::Vector2;
    use ptc_core::plant::ReferenceSample;
    let s = SineReference::new(2.0, 3.0, 0.5).unwrap();
    assert_eq!(s.parameters(), (2.0, 3.0, 0.5));
    let p = PolynomialReference::new([1.0, -2.0, 4.0]).unwrap();
    assert_eq!(p.coeffs(), &[1.0, -2.0, 4.0]);
    let ok = ReferenceSample {
        lower: Vector2::new(1.0, 2.0),
        top: 3.0,
    };
    assert!(ok.is_finite());
    assert!(!ReferenceSample {
        top: f64::NAN,
        ..ok
    }
    .is_finite());
    assert!(!ReferenceSample {
        lower: Vector2::new(1.0, f64::INFINITY),
        ..ok
    }
    .is_finite());
    assert_eq!(
        PlantError::NonFinite { name: "omega" }.to_string(),
        "parameter `omega` must be finite"
    );
    assert_eq!(
        PlantError::NotPositive { name: "g_min" }.to_string(),
        "parameter `g_min` must be > 0"
    );
}
