//! The law-agnostic solve of `F(u) = u − sat(C(t', Φ(θh) x + Γ(θh) u)) = 0`
//! (docs/method.md §7.8): the law's own solve where it has one, else a
//! safeguarded secant / Illinois regula falsi with bisection on the bit
//! patterns, under a fixed cap on law evaluations.

use super::bits::{key, unkey};
use super::{ImplicitController, ImplicitStep};
use crate::controller::Controller;
use crate::real::all_finite;
use crate::Real;
use nalgebra::SVector;

/// Secant and fixed-point steps allowed before the bracket has a known
/// value at both ends (then bisection on the bit patterns takes over).
const OPEN_STEPS: u32 = 4;

/// A secant step below `STEP_TOLERANCE · ε · |u|` ends the solve: `F` is
/// rounded at the scale of the law's terms, which may exceed `|u|` at the
/// root by a few dozen (cancellation in `K Φ x`), so such a step is the
/// root as well as the arithmetic can place it; larger cancellations end
/// on the bracket instead, a few evaluations later.
const STEP_TOLERANCE: f64 = 64.0;

/// Which end of the bracket the last evaluation replaced.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Low,
    High,
}

impl<T: Real, const N: usize, C: Controller<T, N>> ImplicitController<T, N, C> {
    /// The iterative solve of `F(u) = 0` with the law evaluated at `tp`
    /// (from [`Self::prediction`]; the explicit start value at `t`). Out of
    /// line: the closed form's caller then saves only the registers it uses.
    #[inline(never)]
    pub(super) fn solve(&self, t: T, tp: T, x: &SVector<T, N>) -> ImplicitStep<T> {
        if !t.finite() || !tp.finite() || !all_finite(x) {
            return ImplicitStep {
                u: T::zero(),
                residual: T::zero(),
                evaluations: 0,
                converged: false,
                jump: false,
                landing: false,
                floor: false,
            };
        }
        // Below the resolution floor: the deadbeat row, no solve.
        if self.in_floor(x) {
            if let Some(u) = self.deadbeat_form(x) {
                return ImplicitStep {
                    floor: true,
                    ..ImplicitStep::root(u, T::zero(), 0)
                };
            }
        }
        let free = self.free(x);
        // The law's own solve, where it has one (`Law::implicit_along`).
        if let Some(u) = self.inner.implicit_control(tp, &free, &self.gamma) {
            if u.abs() <= self.u_max {
                return ImplicitStep::root(u, T::zero(), 0);
            }
        }
        let f = |u: T| u - self.sat(self.inner.control(tp, &(free + self.gamma * u)));
        let eps = T::EPSILON;
        let tiny = T::of_f64(f64::from(f32::MIN_POSITIVE));
        let small = eps.sqrt();
        // The bracket: F(lo) <= 0 <= F(hi); values known once evaluated.
        let (mut lo, mut hi) = (-self.u_max, self.u_max);
        let (mut flo, mut fhi): (Option<T>, Option<T>) = (None, None);
        let mut u = self.sat(self.inner.control(t, x));
        let mut evaluations = 1u32;
        let mut prev: Option<(T, T)> = None;
        let mut last_side: Option<Side> = None;
        // The key width of the bracket before the last regula-falsi step
        // (`None`: the last step was not one), and how many such steps
        // failed to halve it.
        let mut width_before: Option<u64> = None;
        let mut rf_failures = 0u32;
        let mut collapsed = false;
        let mut open_steps = 0u32;
        while evaluations < self.max_evaluations {
            let fu = f(u);
            evaluations += 1;
            if fu == T::zero() || fu.abs() <= T::of_f64(16.0) * eps * u.abs() {
                return ImplicitStep::root(u, fu, evaluations);
            }
            // The secant through the last two points moves `u` by less than
            // `STEP_TOLERANCE ε |u|`: `u` is the root to working precision
            // (the linear law's usual exit, four evaluations in all).
            if let Some((up, fp)) = prev {
                let step = fu * (u - up) / (fu - fp);
                // Not across a jump: `F` of one sign at both points, or
                // small at `u` (a jump keeps `|F|` of the size of the jump).
                let smooth = (fu < T::zero()) == (fp < T::zero()) || fu.abs() <= small * u.abs();
                if fp != fu && smooth && step.abs() <= T::of_f64(STEP_TOLERANCE) * eps * u.abs() {
                    return ImplicitStep::root(u, fu, evaluations);
                }
            }
            let side = if fu < T::zero() {
                (lo, flo) = (u, Some(fu));
                Side::Low
            } else {
                (hi, fhi) = (u, Some(fu));
                Side::High
            };
            // Illinois: the end kept twice in a row has its value halved.
            if last_side == Some(side) {
                match side {
                    Side::Low => fhi = fhi.map(|v| v * T::of_f64(0.5)),
                    Side::High => flo = flo.map(|v| v * T::of_f64(0.5)),
                }
            }
            last_side = Some(side);
            let (klo, khi) = (key(lo), key(hi));
            let width = khi.saturating_sub(klo);
            let span = hi - lo;
            if width <= 1 || span <= self.tolerance * lo.abs().max(hi.abs()) || span <= tiny {
                collapsed = true;
                break;
            }
            let candidate = match (flo, fhi) {
                (Some(a), Some(b)) => {
                    // a < 0 < b: the weight stays in (0, 1), no overflow.
                    let w = b / (b - a);
                    w * lo + (T::one() - w) * hi
                }
                _ => match prev {
                    Some((up, fp)) if fp != fu => u - fu * (u - up) / (fu - fp),
                    // The fixed-point step: u − F(u) = sat(C(…)).
                    _ => u - fu,
                },
            };
            // Before both ends are known: at most `OPEN_STEPS` secant or
            // fixed-point steps. After: regula falsi (Illinois) until two of
            // its steps have failed to halve the bracket (a jump, or a
            // root where `F` is flat on one side), then bisection only.
            let closed = flo.is_some() && fhi.is_some();
            if let Some(before) = width_before {
                if width > before / 2 {
                    rf_failures += 1;
                }
            }
            let progressing = if closed {
                rf_failures < 2
            } else {
                open_steps += 1;
                open_steps <= OPEN_STEPS
            };
            let inside = candidate.finite() && candidate > lo && candidate < hi;
            prev = Some((u, fu));
            width_before = (closed && inside && progressing).then_some(width);
            u = if inside && progressing {
                candidate
            } else {
                let mid: T = unkey(klo + width / 2);
                if mid > lo && mid < hi {
                    mid
                } else {
                    // No representable point strictly inside: adjacent in `T`.
                    collapsed = true;
                    break;
                }
            };
        }
        // The end of the bracket with the smaller known |F|.
        let pick = match (flo, fhi) {
            (Some(a), Some(b)) => {
                if a.abs() <= b.abs() {
                    (lo, a)
                } else {
                    (hi, b)
                }
            }
            (Some(a), None) => (lo, a),
            (None, Some(b)) => (hi, b),
            (None, None) => (u, T::zero()),
        };
        let converged = collapsed && flo.is_some() && fhi.is_some();
        ImplicitStep {
            u: pick.0,
            residual: pick.1,
            evaluations,
            converged,
            jump: converged,
            landing: false,
            floor: false,
        }
    }
}
