//! `AldanaLopezLaw::implicit_along`, the sign law's own solve of the
//! implicit equation (docs/method.md §7.8.1), against the law-agnostic
//! bracketing solve of `ImplicitController` over the same law with the
//! hook hidden.

use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::discrete::ImplicitController;
use ptc_core::{
    examples, AldanaLopezLaw, AutonomousController, Controller, ImplicitLine, Law,
    PredefinedTimeController, Real, TimeBaseGenerator,
};

/// The law with `implicit_along` not forwarded: the controller then runs
/// the bracketing solve on exactly the same `w`.
#[derive(Debug, Clone, Copy)]
struct Opaque<T: Real>(AldanaLopezLaw<T>);

impl<T: Real> Law<T, 2> for Opaque<T> {
    fn eval(&self, z: &SVector<T, 2>, kappa: T) -> T {
        self.0.eval(z, kappa)
    }
    fn settling_bound(&self) -> Option<T> {
        self.0.settling_bound()
    }
    fn switching(&self, z: &SVector<T, 2>) -> Option<T> {
        self.0.switching(z)
    }
    fn surface_last(&self, z: &SVector<T, 2>) -> Option<T> {
        self.0.surface_last(z)
    }
    fn eval_on_side(&self, z: &SVector<T, 2>, kappa: T, side: T) -> T {
        self.0.eval_on_side(z, kappa, side)
    }
}

type Redesigned<T> = PredefinedTimeController<T, 2, AldanaLopezLaw<T>, AldanaLopezLaw<T>>;
type Hidden<T> = PredefinedTimeController<T, 2, Opaque<T>, Opaque<T>>;

/// Ex:Polyakov with its own solve, and the same controller with it hidden.
fn pair<T: Real>() -> (Redesigned<T>, Hidden<T>) {
    let own = examples::polyakov::<T>().unwrap();
    let eta = ptc_core::design::eta(1.0, 10.0).unwrap();
    let c = T::of_f64;
    let gain = TimeBaseGenerator::new(c(10.0), c(1.0), c(eta)).unwrap();
    let law = examples::polyakov_law::<T>().unwrap();
    let hidden = PredefinedTimeController::new(gain, Opaque(law), Opaque(law)).unwrap();
    (own, hidden)
}

/// The ZOH step of the double integrator.
fn plant<T: Real>(x: &SVector<T, 2>, u: T, h: T) -> SVector<T, 2> {
    let half = T::of_f64(0.5);
    SVector::from([x[0] + h * x[1] + half * h * h * u, x[1] + h * u])
}

/// The time at which the implicit discretization evaluates the law for the
/// sample at `t`: `t + θh`, or `t` itself when the window ends within the
/// horizon (the gain drops there).
fn prediction_time(t: f64, lead: f64) -> f64 {
    if t < 10.0 && t + lead >= 10.0 {
        t
    } else {
        t + lead
    }
}

/// The tolerance on `u` for a sample:
/// `K (ε |u| + max_i (ε |p_i| + η) / q_i) + 2 μ`, with `x̂ = p + q u`,
/// `p = Φ(θh) x`, `q = Γ(θh) = ((θh)²/2, θh)`, `η` the least subnormal and
/// `μ` the least normal `f32`.
///
/// Both solves place the same root of the same `F`, each to its own
/// rounding. Reaching: `F` is smooth and both solves end within a few
/// `ε |u|` of its root (the bracketing solve's secant test is `64 ε |u|`).
/// Sliding: the root is where `σ(x̂(u))` changes sign. `x̂_i` is rounded at
/// `ε |p_i|` (plus `η` among subnormals), which cancels on the surface near
/// the origin, and since `σ` increases in both components, a shift `δ_i` of
/// `x̂_i` moves the crossing by at most `max_i δ_i / q_i` in `u`. `K = 64`
/// covers the few roundings of `σ` and of the own solve's `z_1` intercept
/// (the observed worst is about 4). `2 μ`: the bracketing solve ends on an
/// absolute bracket width of `μ` for `|u|` below it.
fn tolerance(eps: f64, eta: f64, u: f64, p: &SVector<f64, 2>, q2: f64) -> f64 {
    let q = [0.5 * q2 * q2, q2];
    let crossing = ((eps * p[0].abs() + eta) / q[0]).max((eps * p[1].abs() + eta) / q[1]);
    K_TOL * (eps * u.abs() + crossing) + 2.0 * f64::from(f32::MIN_POSITIVE)
}

/// The factor `K` of [`tolerance`].
const K_TOL: f64 = 64.0;

/// Compares the own solve against the bracketing solve along the sampled
/// loop of Ex:Polyakov (redesigned) from every paper initial state over
/// `[0, 11]` (the window, `Tc`, after it), driven by the bracketing solve,
/// plus the samples at and around `Tc` once per run. Each own result must
/// be a root of `F` to the tolerance (`F(u − δ) <= 0 <= F(u + δ)`, checked
/// by two evaluations of the controller), and equal to the bracketing
/// solve's wherever that one is a root too. Returns (samples where the own
/// solve ran, samples, samples where the bracketing result is not a root).
fn compare_along_the_loop<T: Real>(h: f64) -> (u32, u32, u32) {
    let (own, hidden) = pair::<T>();
    let a = ImplicitController::new(own, T::of_f64(h)).unwrap();
    let b = ImplicitController::new(hidden, T::of_f64(h)).unwrap();
    let eps = T::EPSILON.as_f64();
    let eta = if eps > f64::EPSILON {
        f64::from(f32::from_bits(1))
    } else {
        f64::from_bits(1)
    };
    let lead = a.horizon().as_f64() * h;
    let (mut used, mut total, mut off) = (0u32, 0u32, 0u32);
    for x0 in examples::POLYAKOV_X0 {
        let mut x = SVector::<T, 2>::from(x0.map(T::of_f64));
        let steps = (11.0 / h).round() as usize;
        for k in 0..steps {
            let t = T::of_f64(k as f64 * h);
            let extra = [
                t,
                T::of_f64(10.0),
                T::of_f64(10.0 - 0.5 * h),
                T::of_f64(10.0 + h),
            ];
            let times = if k == steps / 2 {
                &extra[..]
            } else {
                &extra[..1]
            };
            for &tk in times {
                let sa = a.step(tk, &x);
                let sb = b.step(tk, &x);
                total += 1;
                assert!(sa.u.finite(), "t = {tk:?}, x = {x:?}");
                let mine = sa.evaluations == 1 && sa.converged;
                used += u32::from(mine);
                let (ua, ub) = (sa.u.as_f64(), sb.u.as_f64());
                let p = a.predict(&x, T::zero()).map(|v| v.as_f64());
                let tol = tolerance(eps, eta, ua.abs().max(ub.abs()), &p, lead);
                let tp = T::of_f64(prediction_time(tk.as_f64(), lead));
                let f = |u: f64| {
                    let u = T::of_f64(u);
                    (u - b.inner().control(tp, &b.predict(&x, u))).as_f64()
                };
                let is_root = |u: f64| f(u - tol) <= 0.0 && f(u + tol) >= 0.0;
                assert!(
                    !mine || is_root(ua),
                    "h = {h}, t = {tk:?}, x = {x:?}: own {ua:e}: F({:e}) = {:e}, F({:e}) = {:e}",
                    ua - tol,
                    f(ua - tol),
                    ua + tol,
                    f(ua + tol)
                );
                if !mine {
                    assert_eq!(ua.to_bits(), ub.to_bits(), "t = {tk:?}, x = {x:?}");
                } else if is_root(ub) {
                    assert!(
                        (ua - ub).abs() <= tol,
                        "h = {h}, x0 = {x0:?}, t = {tk:?}, x = {x:?}: own {ua:e}, \
                         bracketing {ub:e} (tolerance {tol:e}; {sb:?})"
                    );
                } else {
                    off += 1;
                }
            }
            x = plant(&x, b.control(t, &x), T::of_f64(h));
        }
    }
    (used, total, off)
}

#[test]
fn same_root_as_the_bracketing_solve_f64() {
    for h in [1e-2, 1e-3, 1e-4] {
        let (used, total, off) = compare_along_the_loop::<f64>(h);
        println!("f64 h = {h}: own solve {used} of {total}, bracketing off the root {off}");
        // The own solve declines only where `c <= 0` (κ θ h > 1 at the
        // gain's cap, the last samples of the window).
        assert!(used * 100 >= total * 99, "h = {h}: {used} of {total}");
    }
}

#[test]
fn same_root_as_the_bracketing_solve_f32() {
    for h in [1e-2, 1e-3, 1e-4] {
        let (used, total, off) = compare_along_the_loop::<f32>(h);
        println!("f32 h = {h}: own solve {used} of {total}, bracketing off the root {off}");
        assert!(used * 100 >= total * 99, "h = {h}: {used} of {total}");
    }
}
