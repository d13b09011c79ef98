//! Closed loops on plants that are not the chain (docs/method.md §9.2–9.4),
//! integrated by RK4 with steps of 1e-3 in τ: a DC motor under Ex:Linear
//! through its Brunovsky transform, a pendulum driven to an angle by
//! feedback linearization, and a coupled two-chain plant with two windows
//! (Tc = 1 and Tc = 2) through its decoupling matrix.

use crate::plant_rk4::integrate;
use nalgebra::{Matrix2, Matrix3, SMatrix, SVector, Vector2, Vector3};
use ptc_core::plant::{
    FeedbackLinearized, LinearFeedback, LinearPlant, MultiChain, MultiLinearized, MultiNormalForm,
    MultiNormalFormFeedback, NormalForm, NormalFormFeedback, PolynomialReference, Tracking,
};
use ptc_core::{examples, Controller, LinearLaw, PredefinedTimeController, TimeBaseGenerator};

/// A second-order linear predefined-time controller: Tc, α = η = 1, w_L0
/// with roots −3, −4 (Lemma 2: below −α n = −2), w_L with roots −1, −2,
/// and `kappa_max` as given.
pub fn second_order(
    tc: f64,
    kappa_max: f64,
) -> PredefinedTimeController<f64, 2, LinearLaw<f64, 2>, LinearLaw<f64, 2>> {
    let gain = TimeBaseGenerator::new(tc, 1.0, 1.0)
        .unwrap()
        .with_kappa_max(kappa_max)
        .unwrap();
    PredefinedTimeController::new(
        gain,
        LinearLaw::new([7.0, 12.0]).unwrap(),
        LinearLaw::new([3.0, 2.0]).unwrap(),
    )
    .unwrap()
}

/// The classroom DC motor (J = 0.01 kg m², b = 0.1 N m s, K = 0.01 N m/A,
/// R = 1 Ω, L = 0.5 H; states θ [rad], ω [rad/s], i [A]; input V [V]) from
/// θ = 1 rad at rest, Ex:Linear on z = T x through `LinearFeedback`.
///
/// RK4 is invariant under the linear change of coordinates z = T x, so
/// T x(t) equals the chain run z''' = C(t, z) from z0 = T x0 up to
/// rounding amplified by cond(T) (~1e2 here) on a contracting loop: 1e-12
/// of the largest |z| so far (4500 ε); and x itself is below 1e-9 |x0|
/// from Tc (1 − 1e-6) on.
#[test]
fn dc_motor_settles_before_tc() {
    let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, -10.0, 1.0, 0.0, -0.02, -2.0);
    let b = Vector3::new(0.0, 0.0, 2.0);
    let plant = LinearPlant::new(a, b).unwrap();
    let c = examples::linear::<f64>().unwrap();
    let ctrl = LinearFeedback::new(plant, c);
    let tc = 10.0;
    let x0 = Vector3::new(1.0, 0.0, 0.0);
    // LinearFeedback is z = T x, u = C(t, z) − k·z
    for t in [0.0, 5.0, 11.0] {
        let z = plant.to_chain(&x0);
        assert_eq!(ctrl.control(t, &x0), plant.input(&z, c.control(t, &z)));
        assert_eq!(ctrl.diagnostics(t, &x0).u, ctrl.control(t, &x0));
    }
    let mut xs = Vec::new();
    integrate(
        |t, x| a * x + b * ctrl.control(t, x),
        x0,
        0.0,
        12.0,
        tc,
        1e-3,
        1e-3,
        1e-11,
        |t, x| xs.push((t, *x)),
    );
    let mut zs = Vec::new();
    let chain = |u: f64, z: &Vector3<f64>| Vector3::new(z[1], z[2], u);
    integrate(
        |t, z| chain(c.control(t, z), z),
        plant.to_chain(&x0),
        0.0,
        12.0,
        tc,
        1e-3,
        1e-3,
        1e-11,
        |t, z| zs.push((t, *z)),
    );
    let mut scale = 0.0f64;
    let mut worst = 0.0f64;
    for ((t, x), (_, z)) in xs.iter().zip(&zs) {
        scale = scale.max(z.amax());
        let d = (plant.to_chain(x) - z).amax();
        worst = worst.max(d / scale);
        assert!(
            d <= 1e-12 * scale,
            "t = {t}: T x = {}, z = {z}",
            plant.to_chain(x)
        );
        if *t >= tc * (1.0 - 1e-6) {
            assert!(x.amax() <= 1e-9, "t = {t}: x = {x}");
        }
    }
    eprintln!("DC motor: max |T x - z| / max |z| = {worst:e}");
}

/// A damped pendulum θ'' = −(g0/l) sin θ − (c/(m l²)) θ' + u/(m l²)
/// (m = 0.5 kg, l = 0.8 m, c = 0.05 N m s, g0 = 9.81 m/s²), as a normal
/// form with g = 1/(m l²) = 3.125 (g_min = 1), driven from rest at θ = 0
/// to θ* = π/3 by Tracking(second_order(Tc = 1), θ*).
///
/// The feedback makes θ'' = v exactly (up to rounding), so the error
/// settles like the chain: from Tc (1 − 1e-5) on (κ at kappa_max = 1e4),
/// |e|_∞ <= 1e3 κ_max ε |θ*| + 1e-8 |e0| (the floor of x − r, as in
/// plant_tracking.rs, for n = 2).
#[test]
fn pendulum_reaches_the_angle_before_tc() {
    struct Pendulum;
    const M: f64 = 0.5;
    const L: f64 = 0.8;
    impl NormalForm<f64, 2> for Pendulum {
        fn f(&self, _t: f64, x: &SVector<f64, 2>) -> f64 {
            -(9.81 / L) * x[0].sin() - 0.05 / (M * L * L) * x[1]
        }
        fn g(&self, _t: f64, _x: &SVector<f64, 2>) -> f64 {
            1.0 / (M * L * L)
        }
    }
    let target = core::f64::consts::FRAC_PI_3;
    let r = PolynomialReference::new([target]).unwrap();
    let ctrl = FeedbackLinearized::new(
        NormalFormFeedback::new(Pendulum, 1.0).unwrap(),
        Tracking::new(second_order(1.0, 1e4), r),
    );
    let x0 = Vector2::new(0.0, 0.0);
    let e0 = 1.0_f64 * target;
    let late = 1e3 * 1e4 * f64::EPSILON * target + 1e-8 * e0;
    let mut worst = 0.0f64;
    let mut u_max = 0.0f64;
    integrate(
        |t, x| {
            let u = ctrl.control(t, x);
            Vector2::new(x[1], Pendulum.f(t, x) + Pendulum.g(t, x) * u)
        },
        x0,
        0.0,
        2.0,
        1.0,
        1e-3,
        1e-3,
        1e-12,
        |t, x| {
            u_max = u_max.max(ctrl.control(t, x).abs());
            if t >= 1.0 - 1e-5 {
                let e = Vector2::new(x[0] - target, x[1]);
                worst = worst.max(e.amax() / late);
                assert!(e.amax() <= late, "t = {t}: e = {e}");
            }
        },
    );
    eprintln!("pendulum: max |e| / late = {worst:e}, max |u| = {u_max}");
    assert!(u_max.is_finite());
}

/// Two chains of order 2, y'' = f(y, y') + G(y)(u + δ) with
/// f = (−sin y1 + 0.5 y2', 0.5 y1 y2), G = [[2 + 0.5 cos y2, 0.3],
/// [0.2 sin y1, 1.5]] (diagonally dominant, so invertible), regulated by
/// two windows Tc = 1 and Tc = 2 (default kappa_max): each chain is below
/// 1e-9 of its start from Tc_j (1 − 1e-6) on.
#[test]
fn two_coupled_chains_settle_before_their_own_tc() {
    struct Coupled;
    impl MultiNormalForm<f64, 2, 2> for Coupled {
        fn f(&self, _t: f64, x: &SMatrix<f64, 2, 2>) -> SVector<f64, 2> {
            Vector2::new(
                -x[(0, 0)].sin() + 0.5 * x[(1, 1)],
                0.5 * x[(0, 0)] * x[(0, 1)],
            )
        }
        fn g(&self, _t: f64, x: &SMatrix<f64, 2, 2>) -> SMatrix<f64, 2, 2> {
            Matrix2::new(2.0 + 0.5 * x[(0, 1)].cos(), 0.3, 0.2 * x[(0, 0)].sin(), 1.5)
        }
    }
    let big = f64::MAX;
    let chains = MultiChain::new([second_order(1.0, big), second_order(2.0, big)]);
    let ctrl = MultiLinearized::new(MultiNormalFormFeedback::new(Coupled), chains);
    // column j = (y_j, y_j')
    let x0 = SMatrix::<f64, 2, 2>::new(1.0, -0.5, 0.5, 2.0);
    let rhs = |t: f64, x: &SMatrix<f64, 2, 2>| {
        let u = ctrl.control(t, x);
        let acc = Coupled.f(t, x) + Coupled.g(t, x) * u;
        SMatrix::<f64, 2, 2>::new(x[(1, 0)], x[(1, 1)], acc[0], acc[1])
    };
    let mut check = |t: f64, x: &SMatrix<f64, 2, 2>| {
        for (j, tc) in [1.0, 2.0].into_iter().enumerate() {
            let start = x0.column(j).amax();
            if t >= tc * (1.0 - 1e-6) {
                assert!(
                    x.column(j).amax() <= 1e-9 * start,
                    "t = {t}, chain {j}: {}",
                    x.column(j)
                );
            }
        }
    };
    let x1 = integrate(rhs, x0, 0.0, 1.0, 1.0, 1e-3, 1e-3, 1e-12, &mut check);
    let x2 = integrate(rhs, x1, 1.0, 2.0, 2.0, 1e-3, 1e-3, 1e-12, &mut check);
    let x3 = integrate(
        rhs,
        x2,
        2.0,
        3.0,
        f64::INFINITY,
        1e-3,
        1e-3,
        0.0,
        &mut check,
    );
    eprintln!(
        "two chains: |x| at 1, 2, 3: {:e} {:e} {:e}",
        x1.amax(),
        x2.amax(),
        x3.amax()
    );
}
