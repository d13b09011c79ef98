//! `LinearPlant` (docs/method.md §9.2): the Brunovsky transform against
//! hand-derived and independently computed values, round trips, and bad
//! input.
//!
//! Independent values: for `n = 3`, `det(sI − A) = s³ + c2 s² + c1 s + c0`
//! with `c2 = −tr A`, `c1` the sum of the principal 2×2 minors,
//! `c0 = −det A`; and `T⁻¹ = W H` with the Hankel matrix
//! `H = [[c1, c2, 1], [c2, 1, 0], [1, 0, 0]]` (the classical formula of the
//! controller form, not the library's route through `W⁻¹`).

use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3};
use proptest::prelude::*;
use ptc_core::plant::{LinearPlant, PlantError};

/// `|m|` entrywise.
fn abs<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> SMatrix<f64, R, C> {
    m.map(f64::abs)
}

/// The DC-motor position servo, states (θ [rad], ω [rad/s], i [A]), input
/// the armature voltage [V]: `J ω' = −b ω + K i`, `L i' = −K ω − R i + V`.
fn dc_motor(j: f64, b: f64, k: f64, r: f64, l: f64) -> (Matrix3<f64>, Vector3<f64>) {
    (
        Matrix3::new(0.0, 1.0, 0.0, 0.0, -b / j, k / j, 0.0, -k / l, -r / l),
        Vector3::new(0.0, 0.0, 1.0 / l),
    )
}

/// `(c0, c1, c2)` of `det(sI − A)` for a 3×3 `A`.
fn charpoly3(a: &Matrix3<f64>) -> [f64; 3] {
    let m = |i: usize, j: usize| a[(i, i)] * a[(j, j)] - a[(i, j)] * a[(j, i)];
    [-a.determinant(), m(0, 1) + m(0, 2) + m(1, 2), -a.trace()]
}

fn controllability3(a: &Matrix3<f64>, b: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[*b, a * b, a * a * b])
}

/// Hand-derived: A = [[1, 2], [3, 4]], b = (1, 0): W = [[1, 1], [0, 3]],
/// qᵀ = (0, 1/3), T = [[0, 1/3], [1, 4/3]], T⁻¹ = [[−4, 1], [3, 0]],
/// kᵀ = qᵀA²T⁻¹ = (5, 22/3) T⁻¹ = (2, 5) (det(sI − A) = s² − 5s − 2).
#[test]
fn hand_derived_two_by_two() {
    let p = LinearPlant::new(Matrix2::new(1.0, 2.0, 3.0, 4.0), Vector2::new(1.0, 0.0)).unwrap();
    let t = Matrix2::new(0.0, 1.0 / 3.0, 1.0, 4.0 / 3.0);
    let t_inv = Matrix2::new(-4.0, 1.0, 3.0, 0.0);
    // Entries of size <= 4 from a handful of f64 operations: 1e-14 absolute
    // is ~ 20 eps of the largest.
    assert!((p.transform() - t).amax() < 1e-14, "{}", p.transform());
    assert!((p.inverse_transform() - t_inv).amax() < 1e-14);
    assert!((p.feedback_gain() - Vector2::new(2.0, 5.0)).amax() < 1e-14);
    // input: u = v − k·z
    let z = Vector2::new(0.25, -2.0);
    let u: f64 = p.input(&z, 1.5);
    assert!((u - (1.5 - (2.0 * 0.25 - 5.0 * 2.0))).abs() < 1e-13);
    // the same plant in f32: the f64 values rounded to f32 (construction is
    // in f64), so within 1 ulp of each.
    let p32 = LinearPlant::<f32, 2>::new(Matrix2::new(1.0, 2.0, 3.0, 4.0), Vector2::new(1.0, 0.0))
        .unwrap();
    for (a, b) in p32.transform().iter().zip(t.iter()) {
        assert!((f64::from(*a) - b).abs() <= f64::from(f32::EPSILON) * b.abs().max(1e-30));
    }
    for (a, b) in p32.feedback_gain().iter().zip([2.0, 5.0]) {
        assert!((f64::from(*a) - b).abs() <= f64::from(f32::EPSILON) * b);
    }
}

/// Checks T b = e_n, T A T⁻¹ = companion of det(sI − A), T⁻¹ = W H and
/// k = −(c0, c1, c2) for a 3×3 plant, with tolerances relative to the
/// scale of each product (|T||A||T⁻¹| etc., entrywise, times 16 n ε plus the
/// construction error n κ ε).
fn check_brunovsky3(a: Matrix3<f64>, b: Vector3<f64>) -> LinearPlant<f64, 3> {
    let p = LinearPlant::new(a, b).unwrap();
    let (t, ti, k) = (*p.transform(), *p.inverse_transform(), *p.feedback_gain());
    let c = charpoly3(&a);
    let eps = f64::EPSILON;
    let kappa = p.condition_number();
    let rel = 16.0 * 3.0 * eps * (1.0 + kappa);

    // T b = e_3
    let tb = t * b;
    let tb_scale = abs(&t) * abs(&b);
    for i in 0..3 {
        let want = if i == 2 { 1.0 } else { 0.0 };
        assert!(
            (tb[i] - want).abs() <= rel * tb_scale[i].max(1.0),
            "T b = {tb}, scale {tb_scale}"
        );
    }
    // T A T⁻¹ = [[0, 1, 0], [0, 0, 1], [−c0, −c1, −c2]]
    let comp = Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -c[0], -c[1], -c[2]);
    let tat = t * a * ti;
    let scale = abs(&t) * abs(&a) * abs(&ti);
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (tat[(i, j)] - comp[(i, j)]).abs() <= rel * scale[(i, j)].max(comp[(i, j)].abs()),
                "TAT⁻¹ = {tat}, companion {comp}"
            );
        }
    }
    for i in 0..3 {
        let s = scale.row(2).sum().max(c[i].abs());
        assert!((k[i] + c[i]).abs() <= rel * s, "k = {k}, c = {c:?}");
    }
    // T⁻¹ = W H
    let w = controllability3(&a, &b);
    let h = Matrix3::new(c[1], c[2], 1.0, c[2], 1.0, 0.0, 1.0, 0.0, 0.0);
    let wh = w * h;
    let wh_scale = abs(&w) * abs(&h);
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (ti[(i, j)] - wh[(i, j)]).abs() <= rel * wh_scale[(i, j)].max(wh[(i, j)].abs()),
                "T⁻¹ = {ti}, W H = {wh}"
            );
        }
    }
    p
}

/// Two DC motors: a classroom model (J = 0.01 kg m², b = 0.1 N m s,
/// K = 0.01 N m/A, R = 1 Ω, L = 0.5 H) and a small servo motor (J = 3.2284e-6
/// kg m², b = 3.5077e-6 N m s, K = 0.0274 N m/A, R = 4 Ω, L = 2.75e-6 H), and
/// a 3×3 with a full A.
#[test]
fn brunovsky_form_of_dc_motors() {
    let (a, b) = dc_motor(0.01, 0.1, 0.01, 1.0, 0.5);
    let p = check_brunovsky3(a, b);
    eprintln!("classroom motor: condition {:e}", p.condition_number());
    let (a, b) = dc_motor(3.2284e-6, 3.5077e-6, 0.0274, 4.0, 2.75e-6);
    let p = check_brunovsky3(a, b);
    eprintln!("small servo motor: condition {:e}", p.condition_number());
    let a = Matrix3::new(0.5, -1.0, 2.0, 1.5, 0.0, -0.7, -2.0, 0.3, 1.1);
    check_brunovsky3(a, Vector3::new(1.0, -0.5, 0.25));
}

/// An uncontrollable pair is a named error with its condition number: two
/// equal modes driven alike (W singular), an unactuated mode, and a pair
/// that is controllable in f64 but numerically not in f32.
#[test]
fn uncontrollable_pairs_are_rejected() {
    let same = LinearPlant::new(Matrix2::new(1.0, 0.0, 0.0, 1.0), Vector2::new(1.0, 1.0));
    assert!(matches!(
        same,
        Err(PlantError::Uncontrollable { condition, .. }) if condition > 1e15
    ));
    let cut = LinearPlant::new(Matrix2::new(1.0, 0.0, 0.0, 2.0), Vector2::new(1.0, 0.0));
    assert!(
        matches!(cut, Err(PlantError::Uncontrollable { .. })),
        "{cut:?}"
    );
    // modes 1 and 1 + 1e-6: W = [[1, 1], [1, 1 + 1e-6]], κ₁(W_s) ≈ 4e6:
    // accepted in f64 (threshold 2^42), rejected in f32 (2^13).
    let a = Matrix2::new(1.0, 0.0, 0.0, 1.0 + 1e-6);
    let p = LinearPlant::new(a, Vector2::new(1.0, 1.0)).unwrap();
    let kappa = p.condition_number();
    assert!((1e6..1e7).contains(&kappa), "κ = {kappa:e}");
    let p32 = LinearPlant::<f32, 2>::new(a.map(|v| v as f32), Vector2::new(1.0, 1.0));
    assert!(matches!(p32, Err(PlantError::Uncontrollable { max, .. }) if max == 8192.0));
    assert_eq!(
        LinearPlant::<f64, 2>::default_max_condition(),
        2f64.powi(42)
    );
    assert_eq!(LinearPlant::<f32, 2>::default_max_condition(), 8192.0);
    // the caller's own threshold
    let strict = LinearPlant::with_max_condition(a, Vector2::new(1.0, 1.0), 1e3);
    assert!(matches!(strict, Err(PlantError::Uncontrollable { max, .. }) if max == 1e3));
    let bad = LinearPlant::with_max_condition(a, Vector2::new(1.0, 1.0), 0.5);
    assert!(matches!(
        bad,
        Err(PlantError::OutOfRange {
            name: "max_condition",
            ..
        })
    ));
    let small_motor = dc_motor(3.2284e-6, 3.5077e-6, 0.0274, 4.0, 2.75e-6);
    let m32 = LinearPlant::<f32, 3>::new(
        small_motor.0.map(|v| v as f32),
        small_motor.1.map(|v| v as f32),
    );
    assert!(
        matches!(m32, Err(PlantError::Uncontrollable { .. })),
        "{m32:?}"
    );
}

#[test]
fn non_finite_and_empty_plants_are_rejected() {
    let a = Matrix2::new(1.0, f64::NAN, 0.0, 1.0);
    assert_eq!(
        LinearPlant::new(a, Vector2::new(1.0, 0.0)),
        Err(PlantError::NonFinite { name: "a" })
    );
    assert_eq!(
        LinearPlant::new(Matrix2::identity(), Vector2::new(f64::INFINITY, 0.0)),
        Err(PlantError::NonFinite { name: "b" })
    );
    let empty = LinearPlant::<f64, 0>::new(SMatrix::zeros(), SVector::zeros());
    assert!(matches!(
        empty,
        Err(PlantError::UnsupportedDimension { n: 0, .. })
    ));
    // A whose powers overflow f32: T = [qᵀ; qᵀA] has entries ~1e30 · 1e30.
    let huge =
        LinearPlant::<f32, 2>::new(Matrix2::new(0.0, 1e30, -1e30, 0.0), Vector2::new(0.0, 1.0));
    assert!(
        matches!(huge, Err(PlantError::NotRepresentable { .. })),
        "{huge:?}"
    );
}

/// The per-sample calls on non-finite and overflowing inputs: 0 for a
/// non-finite input, ±MAX for an overflow, never NaN.
#[test]
fn per_sample_calls_have_safe_outputs() {
    let p = LinearPlant::new(Matrix2::new(1.0, 2.0, 3.0, 4.0), Vector2::new(1.0, 0.0)).unwrap();
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    for b in bad {
        let x = Vector2::new(b, 1.0);
        assert_eq!(p.to_chain(&x), Vector2::zeros());
        assert_eq!(p.from_chain(&x), Vector2::zeros());
        assert_eq!(p.input(&x, 1.0), 0.0);
        assert_eq!(p.input(&Vector2::new(1.0, 1.0), b), 0.0);
    }
    // z_2 = x1 + (4/3) x2 overflows for x = (MAX, MAX): +MAX
    let big = Vector2::new(f64::MAX, f64::MAX);
    let z = p.to_chain(&big);
    assert_eq!(z[1], f64::MAX);
    assert!(z[0].is_finite());
    // u = v − (2 z1 + 5 z2) overflows to −∞: −MAX
    assert_eq!(p.input(&big, 0.0), -f64::MAX);
}

proptest! {
    /// For random controllable 3×3 pairs: the independent checks of
    /// `check_brunovsky3`, and the round trip x → z → x within the rounding
    /// bound `|T⁻¹T − I| |x| + 4 n ε |T⁻¹| |T| |x|` (entrywise).
    #[test]
    fn brunovsky_form_and_round_trip(
        a in proptest::array::uniform9(-3.0f64..3.0),
        b in proptest::array::uniform3(-3.0f64..3.0),
        x in proptest::array::uniform3(-1e3f64..1e3),
    ) {
        let a = Matrix3::from_row_slice(&a);
        let b = Vector3::from(b);
        let Ok(probe) = LinearPlant::new(a, b) else {
            return Err(TestCaseError::reject("uncontrollable"));
        };
        prop_assume!(probe.condition_number() < 1e6);
        let p = check_brunovsky3(a, b);
        let x = Vector3::from(x);
        let back = p.from_chain(&p.to_chain(&x));
        let (t, ti) = (*p.transform(), *p.inverse_transform());
        let resid = abs(&(ti * t - Matrix3::identity()));
        let bound = resid * abs(&x) + abs(&ti) * abs(&t) * abs(&x) * (4.0 * 3.0 * f64::EPSILON);
        for i in 0..3 {
            prop_assert!((back[i] - x[i]).abs() <= bound[i] * 2.0 + f64::MIN_POSITIVE,
                "x = {x}, back = {back}, bound = {bound}");
        }
    }
}
