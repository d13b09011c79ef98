//! `MultiChain` and `MultiNormalFormFeedback` (docs/method.md §9.4):
//! `u = G⁻¹ (v − f)` against the hand 2×2 inverse `adj(G)/det(G)`, the
//! computed torque of a two-link arm, singular and ill-conditioned `G`,
//! non-finite values, and the per-chain controllers.

use nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use ptc_core::plant::{MultiChain, MultiNormalForm, MultiNormalFormFeedback, PlantError};
use ptc_core::{examples, Controller};

/// A plant returning fixed f and G.
struct Fixed(Vector2<f64>, Matrix2<f64>);
impl MultiNormalForm<f64, 2, 2> for Fixed {
    fn f(&self, _t: f64, _x: &SMatrix<f64, 2, 2>) -> SVector<f64, 2> {
        self.0
    }
    fn g(&self, _t: f64, _x: &SMatrix<f64, 2, 2>) -> SMatrix<f64, 2, 2> {
        self.1
    }
}

fn x() -> SMatrix<f64, 2, 2> {
    SMatrix::<f64, 2, 2>::new(0.1, 0.2, 0.3, 0.4)
}

#[test]
fn input_is_g_inverse_times_v_minus_f() {
    let g = Matrix2::new(2.0, 0.3, -0.7, 1.5);
    let f = Vector2::new(0.25, -1.0);
    let v = Vector2::new(1.0, 2.0);
    let fb = MultiNormalFormFeedback::new(Fixed(f, g));
    let u = fb.input(0.0, &x(), &v);
    // adj(G)/det(G) by hand: det = 3 + 0.21 = 3.21
    let det = 2.0 * 1.5 - 0.3 * -0.7;
    let r = v - f; // (0.75, 3)
    let want = Vector2::new(1.5 * r[0] - 0.3 * r[1], 0.7 * r[0] + 2.0 * r[1]) / det;
    // a 2×2 Gauss–Jordan: a few roundings on entries <= 2: 8 ε of |u|
    assert!(
        (u - want).amax() <= 8.0 * f64::EPSILON * want.amax(),
        "{u} vs {want}"
    );
    // and G u = v − f
    assert!((g * u - r).amax() <= 8.0 * f64::EPSILON * r.amax());
}

/// The computed torque of a two-link planar arm (links 1 m, masses 1 kg,
/// point masses at the tips): with f = −M⁻¹(c + g), G = M⁻¹ the feedback is
/// τ = M(q) v + c + g, formed here directly.
#[test]
fn two_link_arm_gives_the_computed_torque() {
    struct Arm;
    fn mass(q2: f64) -> Matrix2<f64> {
        // m1 = m2 = 1, l1 = l2 = 1 (point masses at the link ends)
        let c2 = q2.cos();
        Matrix2::new(3.0 + 2.0 * c2, 1.0 + c2, 1.0 + c2, 1.0)
    }
    fn bias(x: &SMatrix<f64, 2, 2>) -> Vector2<f64> {
        let (q1, q2, d1, d2) = (x[(0, 0)], x[(0, 1)], x[(1, 0)], x[(1, 1)]);
        let s2 = q2.sin();
        let coriolis = Vector2::new(-s2 * (2.0 * d1 * d2 + d2 * d2), s2 * d1 * d1);
        let g0 = 9.81;
        let gravity = Vector2::new(
            2.0 * g0 * q1.cos() + g0 * (q1 + q2).cos(),
            g0 * (q1 + q2).cos(),
        );
        coriolis + gravity
    }
    impl MultiNormalForm<f64, 2, 2> for Arm {
        fn f(&self, _t: f64, x: &SMatrix<f64, 2, 2>) -> SVector<f64, 2> {
            -(mass(x[(0, 1)]).try_inverse().unwrap() * bias(x))
        }
        fn g(&self, _t: f64, x: &SMatrix<f64, 2, 2>) -> SMatrix<f64, 2, 2> {
            mass(x[(0, 1)]).try_inverse().unwrap()
        }
    }
    let fb = MultiNormalFormFeedback::new(Arm);
    for (q, v) in [
        ([0.3, 1.1, -0.4, 0.8], [1.0, -2.0]),
        ([-1.0, 2.5, 2.0, -1.0], [0.5, 0.25]),
    ] {
        let x = SMatrix::<f64, 2, 2>::new(q[0], q[1], q[2], q[3]);
        let v = Vector2::from(v);
        let tau = fb.input(0.0, &x, &v);
        let want = mass(q[1]) * v + bias(&x);
        // two inversions of M (cond(M) < 40 here) and the products: 1e-13
        // relative to |τ| + |M||v| is ~ 450 ε.
        let scale = want.amax() + mass(q[1]).abs().max() * v.amax();
        assert!((tau - want).amax() <= 1e-13 * scale, "{tau} vs {want}");
    }
}

#[test]
fn singular_or_ill_conditioned_g_gives_zeros() {
    let f = Vector2::new(0.0, 0.0);
    let v = Vector2::new(1.0, 1.0);
    let singular = Fixed(f, Matrix2::new(1.0, 2.0, 2.0, 4.0));
    assert_eq!(
        MultiNormalFormFeedback::new(singular).input(0.0, &x(), &v),
        Vector2::zeros()
    );
    let zero = Fixed(f, Matrix2::zeros());
    assert_eq!(
        MultiNormalFormFeedback::new(zero).input(0.0, &x(), &v),
        Vector2::zeros()
    );
    // κ₁ of [[1, 1], [1, 1 + d]] is (2 + d)² / d: 4e10 for d = 1e-10 —
    // accepted in f64 (threshold 2^42 ≈ 4.4e12), and with d = 1e-13 (4e13)
    // rejected.
    let near = |d: f64| Fixed(f, Matrix2::new(1.0, 1.0, 1.0, 1.0 + d));
    let u = MultiNormalFormFeedback::new(near(1e-10)).input(0.0, &x(), &v);
    assert_ne!(u, Vector2::zeros());
    assert_eq!(
        MultiNormalFormFeedback::new(near(1e-13)).input(0.0, &x(), &v),
        Vector2::zeros()
    );
    // a caller's threshold
    let strict = MultiNormalFormFeedback::with_max_condition(near(1e-3), 100.0).unwrap();
    assert_eq!(strict.input(0.0, &x(), &v), Vector2::zeros());
    assert!(matches!(
        MultiNormalFormFeedback::with_max_condition(near(1.0), 0.5),
        Err(PlantError::OutOfRange {
            name: "max_condition",
            ..
        })
    ));
    assert_eq!(
        MultiNormalFormFeedback::<Fixed, f32>::default_max_condition(),
        8192.0
    );
    assert_eq!(
        MultiNormalFormFeedback::<Fixed, f64>::default_max_condition(),
        2f64.powi(42)
    );
}

#[test]
fn non_finite_values_give_zeros() {
    let g = Matrix2::new(2.0, 0.0, 0.0, 1.0);
    let ok = Vector2::new(1.0, 1.0);
    for bad in [f64::NAN, f64::INFINITY] {
        let fb = MultiNormalFormFeedback::new(Fixed(Vector2::new(bad, 0.0), g));
        assert_eq!(fb.input(0.0, &x(), &ok), Vector2::zeros());
        let fb =
            MultiNormalFormFeedback::new(Fixed(Vector2::zeros(), Matrix2::new(bad, 0.0, 0.0, 1.0)));
        assert_eq!(fb.input(0.0, &x(), &ok), Vector2::zeros());
        let fb = MultiNormalFormFeedback::new(Fixed(Vector2::zeros(), g));
        assert_eq!(
            fb.input(0.0, &x(), &Vector2::new(0.0, bad)),
            Vector2::zeros()
        );
        let mut xb = x();
        xb[(1, 1)] = bad;
        assert_eq!(fb.input(0.0, &xb, &ok), Vector2::zeros());
    }
    // overflow saturates: G = diag(1e-300·…) would be ill-conditioned, so
    // overflow through v − f instead
    let fb = MultiNormalFormFeedback::new(Fixed(Vector2::new(-f64::MAX, 0.0), g));
    let u = fb.input(0.0, &x(), &Vector2::new(f64::MAX, 0.0));
    assert_eq!(u, Vector2::new(f64::MAX / 2.0, 0.0));
}

/// `control` evaluates controller j on column j; `shared` copies one.
#[test]
fn multi_chain_evaluates_each_chain() {
    let a = examples::linear::<f64>().unwrap();
    let b = a.gain().with_kappa_max(100.0).unwrap();
    let b = ptc_core::PredefinedTimeController::new(b, *a.w_l0(), *a.w_l()).unwrap();
    let m = MultiChain::new([a, b]);
    let x = SMatrix::<f64, 3, 2>::new(1.0, -1.0, 2.0, 0.5, 3.0, -2.0);
    for t in [0.0, 9.995, 11.0] {
        let v = m.control(t, &x);
        assert_eq!(v[0], a.control(t, &x.column(0).into_owned()));
        assert_eq!(v[1], b.control(t, &x.column(1).into_owned()));
    }
    let s = MultiChain::<_, 3>::shared(a);
    let x3 = SMatrix::<f64, 3, 3>::from_fn(|r, c| (r + 2 * c) as f64 - 2.0);
    let v = s.control(1.0, &x3);
    for j in 0..3 {
        assert_eq!(v[j], a.control(1.0, &x3.column(j).into_owned()));
    }
}
