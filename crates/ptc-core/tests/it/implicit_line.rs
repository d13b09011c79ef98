//! The law-level implicit equation (`ptc_core::ImplicitLine`,
//! `Law::implicit_along`, `Controller::implicit_control`): a law that
//! solves its line by plain bisection gives the controller the same
//! control as the law-agnostic solve of `u = C(t', Φ x + Γ u)`, in the
//! window (where the controller forms `z0`, `e`, `c`, `m` through `Q⁻¹`,
//! `Ω⁻¹` and `κⁿ`), after it, and autonomously. This checks the
//! formulation the laws' own solves rely on, independently of them.

use nalgebra::SVector;
use ptc_core::discrete::ImplicitController;
use ptc_core::{
    examples, AutonomousController, Controller, ImplicitLine, Law, PredefinedTimeController,
    TimeBaseGenerator,
};

/// A law whose implicit solve is bisection on `φ(v) = c v − m − w(z0 + e
/// v)`, bracketed by doubling; everything else forwarded.
#[derive(Debug, Clone, Copy)]
struct Bisected<L>(L);

impl<L: Law<f64, N>, const N: usize> Law<f64, N> for Bisected<L> {
    fn eval(&self, z: &SVector<f64, N>, kappa: f64) -> f64 {
        self.0.eval(z, kappa)
    }
    fn settling_bound(&self) -> Option<f64> {
        self.0.settling_bound()
    }
    fn switching(&self, z: &SVector<f64, N>) -> Option<f64> {
        self.0.switching(z)
    }
    fn eval_on_side(&self, z: &SVector<f64, N>, kappa: f64, side: f64) -> f64 {
        self.0.eval_on_side(z, kappa, side)
    }
    fn implicit_along(&self, line: &ImplicitLine<f64, N>) -> Option<f64> {
        let phi = |v: f64| line.residual(v, self.0.eval(&line.point(v), line.kappa));
        let mut b = 1.0;
        while !(phi(-b) < 0.0 && phi(b) > 0.0) {
            b *= 2.0;
            if b > 1e300 {
                return None;
            }
        }
        let (mut lo, mut hi) = (-b, b);
        for _ in 0..2200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if phi(mid) < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(if phi(lo).abs() <= phi(hi).abs() {
            lo
        } else {
            hi
        })
    }
}

/// A law with its own solve hidden: the implicit discretization then runs
/// its law-agnostic bracketing solve.
#[derive(Debug, Clone, Copy)]
struct Agnostic<L>(L);

impl<L: Law<f64, N>, const N: usize> Law<f64, N> for Agnostic<L> {
    fn eval(&self, z: &SVector<f64, N>, kappa: f64) -> f64 {
        self.0.eval(z, kappa)
    }
    fn settling_bound(&self) -> Option<f64> {
        self.0.settling_bound()
    }
    fn switching(&self, z: &SVector<f64, N>) -> Option<f64> {
        self.0.switching(z)
    }
    fn eval_on_side(&self, z: &SVector<f64, N>, kappa: f64, side: f64) -> f64 {
        self.0.eval_on_side(z, kappa, side)
    }
}

/// `|a − b| <= tol · max(|a|, |b|, floor)`.
fn close(a: f64, b: f64, tol: f64, floor: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(floor)
}

/// Ex:Basin1 redesigned, with the law solving its own line and without:
/// the same `u` across the window (from `κ = κ(t0)` to saturated), at
/// several periods and states. Both solves end within a few ε of the law's
/// terms at the root, which Ex:Basin1 amplifies about `1e4` times in `u`
/// (docs/method.md §5.2.1): `1e-10` relative to `max(|u|, 1e-12)` covers it.
#[test]
fn basin_line_solve_is_the_controllers_root() {
    let eta = ptc_core::design::eta(1.0, 15.0).unwrap();
    let gain = TimeBaseGenerator::new(65.0, 1.0, eta).unwrap();
    let law = examples::basin_law::<f64>(examples::T_BBF / 15.0).unwrap();
    let post = examples::linear_post_law::<f64>().unwrap();
    let plain = PredefinedTimeController::new(gain, Agnostic(law), post).unwrap();
    let own = PredefinedTimeController::new(gain, Bisected(law), post).unwrap();
    let mut checked = 0;
    for h in [1e-2, 1e-3, 1e-4] {
        let a = ImplicitController::new(plain, h).unwrap();
        let b = ImplicitController::new(own, h).unwrap();
        for t in [0.0, 6.5, 30.0, 60.0, 64.0, 64.9] {
            for x in [
                [1.0, -2.0, 3.0],
                [1e-3, 1e-2, -0.5],
                [-4.0, 50.0, -1e3],
                [1e-9, 0.0, 0.0],
            ] {
                let x = SVector::from(x);
                let (ua, ub) = (a.step(t, &x), b.step(t, &x));
                assert!(ub.converged && ub.evaluations == 1, "{ub:?}");
                assert!(
                    close(ua.u, ub.u, 1e-10, 1e-12),
                    "h = {h}, t = {t}, x = {x:?}: {} vs {}",
                    ua.u,
                    ub.u
                );
                assert_eq!(b.control(t, &x), ub.u);
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 72);
}

/// The autonomous Basin law (`z0 = p`, `e = q`, `c = 1`, `m = 0`).
#[test]
fn autonomous_line_solve_is_the_controllers_root() {
    let law = examples::basin_law::<f64>(1.0).unwrap();
    let a = ImplicitController::new(AutonomousController::new(Agnostic(law)), 1e-2).unwrap();
    let b = ImplicitController::new(AutonomousController::new(Bisected(law)), 1e-2).unwrap();
    for x in [[1.0, -2.0, 3.0], [1e-3, 1e-2, -0.5], [-4.0, 50.0, -1e3]] {
        let x = SVector::from(x);
        let (ua, ub) = (a.control(0.0, &x), b.control(0.0, &x));
        assert!(close(ua, ub, 1e-10, 1e-12), "{x:?}: {ua} vs {ub}");
    }
}

/// Ex:Polyakov (the sign law, whose jump both solves place on adjacent
/// floats: the Filippov selection), in the window and after it, with the
/// disturbance term `ζ = L/κ²` the line's `κ` carries. Sliding samples
/// end on the same jump to `1e-12` relative; reaching samples at a root
/// of a smooth equation, as the Basin case.
#[test]
fn sign_law_line_solve_is_the_controllers_root() {
    let eta = ptc_core::design::eta(1.0, 10.0).unwrap();
    let gain = TimeBaseGenerator::new(10.0, 1.0, eta).unwrap();
    let law = examples::polyakov_law::<f64>().unwrap();
    let plain = PredefinedTimeController::new(gain, Agnostic(law), Agnostic(law)).unwrap();
    let own = PredefinedTimeController::new(gain, Bisected(law), Bisected(law)).unwrap();
    for h in [1e-2, 1e-3] {
        let a = ImplicitController::new(plain, h).unwrap();
        let b = ImplicitController::new(own, h).unwrap();
        for t in [0.5, 5.0, 9.0, 9.9, 10.5] {
            for x in [[1.0, 1.0], [10.0, -10.0], [1e-3, -2e-3], [-0.5, 0.2]] {
                let x = SVector::from(x);
                let (ua, ub) = (a.control(t, &x), b.control(t, &x));
                assert!(
                    close(ua, ub, 1e-12, 1e-12),
                    "h = {h}, t = {t}, x = {x:?}: {ua} vs {ub}"
                );
            }
        }
    }
}

/// A law without its own solve leaves `implicit_control` at `None`.
#[test]
fn default_law_has_no_line_solve() {
    let ctrl = examples::linear::<f64>().unwrap();
    let p = SVector::from([1.0, 2.0, 3.0]);
    for t in [1.0, 11.0] {
        assert_eq!(ctrl.implicit_control(t, &p, &p), None);
    }
}
