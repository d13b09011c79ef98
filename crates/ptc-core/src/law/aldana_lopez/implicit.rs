//! The Aldana-López law's own solve of the implicit equation
//! `c v − m ∈ W(z0 + e v, κ)` ([`ImplicitLine`]; docs/method.md §7.8.1).
//!
//! With `W = −M sign(σ)` closed at `σ = 0` to `[−M, M]`, and
//! `F(v) = c v − m + M(z(v)) sign(σ(z(v)))` (the interval `[c v − m − M,
//! c v − m + M]` at `σ = 0`):
//!
//! ```text
//! ψ(v)  = z_2 |z_2| + g(z_1)/2,   z = z0 + e v       (sign ψ = sign σ; ψ = 0 ⇔ σ = 0)
//! v_s   : ψ(v_s) = 0                                   (the line meets the surface)
//! M_s   = (γ1²/(2 Tc1²))(α1 + 3 β1 z_1(v_s)²) + ζ       (M on the surface: |σ| = 0)
//! |c v_s − m| <= M_s            ⇒  v = v_s              (sliding)
//! c v_s − m < −M_s (S = +1)     ⇒  c v − m + M(z(v)) = 0 on (v_s, m/c)
//! c v_s − m >  M_s (S = −1)     ⇒  c v − m − M(z(v)) = 0 on (m/c, v_s)   (reaching)
//! ```
//!
//! Sliding needs `v_s` within `m/c ± M̄/c`, `M̄ = M_s`'s bound with
//! `|z_1| <= |a|` (below); where `ψ` has one sign at both ends the reaching
//! root is sought without `v_s`.
//!
//! `F` is strictly increasing (so the root is unique and both solves find
//! it) when `c > 0`, `e_2 > 0`, `e_1 >= 0` and
//! `c e_2 > 6 (γ1²/(2 Tc1²)) β1 e_1 |e_2 z0_1 − e_1 z0_2|`; otherwise the
//! solve declines (`None`).

use super::{at, signed_sqrt, AldanaLopezLaw};
use crate::law::ImplicitLine;
use crate::real::sign;
use crate::real::Real;

/// Newton steps allowed for the surface crossing `v_s`.
const SURFACE_STEPS: u32 = 16;

/// Secant, regula-falsi or bisection steps allowed for the reaching root.
const REACH_STEPS: u32 = 80;

/// A step below `STEP_TOLERANCE · ε · |v|` ends an iteration: the equation
/// is rounded at the scale of its terms, a few units of `|v|`.
const STEP_TOLERANCE: f64 = 4.0;

/// One end of a bracket of the reaching equation: `(v, G(v))`.
type End<T> = Option<(T, T)>;

impl<T: Real, const N: usize> AldanaLopezLaw<T, N> {
    /// The solve of [`ImplicitLine`] described in the module docs; `None`
    /// where the root is not shown unique, the input is not finite, or an
    /// iteration fails to converge within its cap. Out of line: the
    /// implicit discretization's caller then keeps its own frame small.
    #[inline(never)]
    pub(super) fn solve_line(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        let ImplicitLine { z0, e, c, m, kappa } = *line;
        let (z01, z02, e1, e2) = (at(&z0, 0), at(&z0, 1), at(&e, 0), at(&e, 1));
        let zeta = self.params.l / (kappa * kappa);
        let inputs = [z01, z02, e1, e2, c, m, zeta];
        if !inputs.iter().all(|v| v.finite()) {
            return None;
        }
        // `e_2 > 0` makes `σ(z(v))` strictly increasing (`e_1 >= 0` keeps
        // it nondecreasing in `z_1`); `c > 0` the linear part.
        if !(c > T::zero() && e2 > T::zero() && e1 >= T::zero()) {
            return None;
        }
        // Uniqueness: the slope of `c v ± c_z1 (α1 + 3 β1 z_1²)` stays
        // positive where `z_1` works against it, `|z_1| <= |a|`,
        // `a = z0_1 − (e_1/e_2) z0_2` (the line's `z_1` at `z_2 = 0`).
        let a_e2 = e2 * z01 - e1 * z02;
        let bound = T::of_f64(2.0) * self.c_z1 * self.three_beta1 * e1 * a_e2.abs();
        // (An overflow to NaN fails the comparison as well.)
        let unique = c * e2 > bound;
        if !unique {
            return None;
        }
        // Sliding needs `|c v_s − m| <= M_s <= M̄ = Z(|a|) + ζ`, i.e. `v_s`
        // within `m/c ± M̄/c`; where `ψ` has one sign at both ends (`σ` is
        // increasing) the crossing is not needed: reaching, on that side.
        let vm = m / c;
        let a = a_e2 / e2;
        let width = (self.c_z1 * (self.params.alpha1 + self.three_beta1 * a * a) + zeta) / c;
        let known = if self.psi(line, vm + width) < T::zero() {
            Some(-T::one())
        } else if self.psi(line, vm - width) > T::zero() {
            Some(T::one())
        } else {
            None
        };
        if let Some(side) = known {
            if let Some(v) = self.two_newton_steps(line, zeta, side, vm) {
                return Some(v);
            }
        }
        let vs = self.surface_crossing(z01, z02, e1, e2)?;
        let z1s = z01 + e1 * vs;
        let ms = self.c_z1 * (self.params.alpha1 + self.three_beta1 * z1s * z1s) + zeta;
        let rs = c * vs - m;
        if !(rs.finite() && ms.finite()) {
            return None;
        }
        if rs.abs() <= ms {
            return Some(vs);
        }
        let side = if rs < T::zero() { T::one() } else { -T::one() };
        known
            .is_none()
            .then(|| self.two_newton_steps(line, zeta, side, vm))
            .flatten()
            .or_else(|| self.reaching_root(line, zeta, side, (vs, rs + side * ms)))
    }

    /// `ψ(v) = z_2 |z_2| + g(z_1)/2` at `z = z0 + e v`: of the sign of
    /// `σ(z)`, zero exactly where `σ` is (`sig(·, 2)` is increasing and
    /// `σ = 0 ⇔ sig(z_2, 2) = −g/2`).
    #[inline(always)]
    fn psi(&self, line: &ImplicitLine<T, N>, v: T) -> T {
        let z = line.point(v);
        let z2 = at(&z, 1);
        z2 * z2.abs() + self.g(at(&z, 0)) * T::of_f64(0.5)
    }

    /// `v_s` with `ψ(v_s) = 0` on `z = z0 + e v`, solved in `z_2`: along
    /// the line `z_1 = a + b z_2` (`b = e_1/e_2 >= 0`, `a = z0_1 − b z0_2`),
    /// `φ(z_2) = z_2 |z_2| + g(a + b z_2)/2` is increasing
    /// (`φ' = 2 |z_2| + b g'(z_1)/2 > 0`). Newton from the root of `φ` with
    /// the cubic of `g` linearised at `a`,
    /// `z_2 |z_2| + B z_2 + C = 0` (`B = b g'(a)/2`, `C = g(a)/2`):
    /// `z_2 = −2 C / (B + √(B² + 4 |C|))`, exact for `b = 0` and to second
    /// order in `b z_2` otherwise; then `v_s = (z_2 − z0_2)/e_2`.
    fn surface_crossing(&self, z01: T, z02: T, e1: T, e2: T) -> Option<T> {
        let half = T::of_f64(0.5);
        let two = T::of_f64(2.0);
        let eps = T::EPSILON * T::of_f64(STEP_TOLERANCE);
        let tiny = T::of_f64(f64::from(f32::MIN_POSITIVE));
        let b = e1 / e2;
        let a = z01 - b * z02;
        // g'(z)/2 = hc (α1 + 3 β1 z²).
        let (alpha1, hc) = (self.params.alpha1, half * self.c_sigma);
        let c0 = self.g(a) * half;
        let b0 = b * hc * (alpha1 + self.three_beta1 * a * a);
        let root = (b0 * b0 + T::of_f64(4.0) * c0.abs()).sqrt();
        let mut z2 = if c0 == T::zero() {
            T::zero()
        } else {
            -(c0 + c0) / (b0 + root)
        };
        if !z2.finite() {
            return None;
        }
        if b > T::zero() {
            let mut converged = false;
            for _ in 0..SURFACE_STEPS {
                let z1 = a + b * z2;
                let phi = z2 * z2.abs() + self.g(z1) * half;
                let slope = two * z2.abs() + b * hc * (alpha1 + self.three_beta1 * z1 * z1);
                let step = phi / slope;
                if !step.finite() {
                    return None;
                }
                z2 -= step;
                if step.abs() <= eps * z2.abs() || step.abs() <= tiny {
                    converged = true;
                    break;
                }
            }
            if !converged {
                return None;
            }
        }
        let vs = (z2 - z02) / e2;
        vs.finite().then_some(vs)
    }

    /// `(G(v), G'(v), σ)` of the reaching equation on the side `S`:
    /// `G = c v − m + S M(z0 + e v)` (the bracket as [`Self::magnitude_of`]
    /// forms it, `ζ` given) and
    ///
    /// ```text
    /// G'  = c + S (R'(|σ|) sign(σ) σ' + 6 (γ1²/(2 Tc1²)) β1 z_1 e_1)
    /// σ'  = e_2 + (2 |z_2| e_2 + g'(z_1) e_1) / (2 √|A|),   A = z_2 |z_2| + g(z_1)
    /// R'  = k R (α2 p |σ|^p + β2 q |σ|^q) / (P |σ|),     P = α2 |σ|^p + β2 |σ|^q
    /// ```
    ///
    /// (`G'` is `±inf` or NaN on the surface or where `A = 0`; the caller
    /// then takes a secant step).
    #[inline(always)]
    fn reaching(&self, line: &ImplicitLine<T, N>, zeta: T, side: T, v: T) -> (T, T, T) {
        let a = &self.params;
        let z = line.point(v);
        let (z1, z2) = (at(&z, 0), at(&z, 1));
        let big_a = z2 * z2.abs() + self.g(z1);
        let r = signed_sqrt(big_a);
        let sigma = z2 + r;
        let m = sigma.abs();
        let (sp, sq) = (self.pow_p.of(m), self.pow_q.of(m));
        let pp = a.alpha2 * sp + a.beta2 * sq;
        let reach = self.c_reach * self.pow_k.of(pp);
        let z1_part = self.c_z1 * (a.alpha1 + self.three_beta1 * z1 * z1);
        let g = line.c * v - line.m + side * (reach + z1_part + zeta);
        let two = T::of_f64(2.0);
        let gp1 = self.c_sigma * (a.alpha1 + self.three_beta1 * z1 * z1);
        let (e1, e2) = (at(&line.e, 0), at(&line.e, 1));
        let dsigma = e2 + (two * z2.abs() * e2 + gp1 * e1) / (two * r.abs());
        let dreach = a.k * reach * (a.alpha2 * a.p * sp + a.beta2 * a.q * sq) / (pp * m);
        let dm = dreach * dsigma * sign(sigma) + two * self.c_z1 * self.three_beta1 * z1 * e1;
        (g, line.c + side * dm, sigma)
    }

    /// The usual reaching solve: two Newton steps on [`Self::reaching`]
    /// from `m/c` towards the surface, each landing on the side `S`
    /// (`S ψ > 0`) short of `m/c` (`S (v − m/c) < 0`), where the root is;
    /// the second step below `4 ε |v|` or its predicted error
    /// `|G''/(2 G')| step²` (with `G''` from the two slopes) below that.
    /// `None` (then the crossing and [`Self::reaching_root`]) otherwise.
    #[inline(always)]
    fn two_newton_steps(&self, line: &ImplicitLine<T, N>, zeta: T, side: T, vm: T) -> Option<T> {
        let eps = T::EPSILON * T::of_f64(STEP_TOLERANCE);
        let short = |w: T| side * (w - vm) < T::zero();
        let (g0, d0, _) = self.reaching(line, zeta, side, vm);
        let v1 = vm - g0 / d0;
        if !short(v1) {
            return None;
        }
        let (g1, d1, s1) = self.reaching(line, zeta, side, v1);
        let on_side = side * s1 > T::zero();
        if !on_side {
            return None;
        }
        let step = g1 / d1;
        let v2 = v1 - step;
        let curvature = (d1 - d0).abs() / ((v1 - vm).abs() * T::of_f64(2.0) * d1);
        let small = step.abs() <= eps * v2.abs() || curvature * step * step <= eps * v2.abs();
        (d1 > T::zero() && small && short(v2) && side * self.psi(line, v2) > T::zero())
            .then_some(v2)
    }

    /// The root of the (increasing) reaching equation [`Self::reaching`]
    /// between `v_s` (where `G` is `g_s`, of sign `−S`) and `m/c` (where
    /// `G = S M`): a secant from `m/c` and its fixed-point step
    /// `m/c − G(m/c)/c`, inside the bracket, with Illinois regula falsi and
    /// bisection when a step leaves it or fails to shrink it. Out of line:
    /// the usual path ([`Self::two_newton_steps`]) does not carry its frame.
    #[inline(never)]
    fn reaching_root(
        &self,
        line: &ImplicitLine<T, N>,
        zeta: T,
        side: T,
        (vs, gs): (T, T),
    ) -> Option<T> {
        let half = T::of_f64(0.5);
        let two = T::of_f64(2.0);
        let eps = T::EPSILON * T::of_f64(STEP_TOLERANCE);
        let tiny = T::of_f64(f64::from(f32::MIN_POSITIVE));
        // neg: G < 0, pos: G > 0 (G increasing: neg < pos).
        let (mut neg, mut pos): (End<T>, End<T>) = if gs < T::zero() {
            (Some((vs, gs)), None)
        } else {
            (None, Some((vs, gs)))
        };
        let mut v = line.m / line.c;
        let mut prev: End<T> = None;
        let mut prev_slope: Option<(T, T)> = None;
        let mut kept: Option<bool> = None;
        let mut last_step: Option<T> = None;
        let mut slow = 0u32;
        for _ in 0..REACH_STEPS {
            let (g, slope, _) = self.reaching(line, zeta, side, v);
            if !g.finite() {
                return None;
            }
            if g == T::zero() {
                return Some(v);
            }
            let low = g < T::zero();
            if low {
                neg = Some((v, g));
            } else {
                pos = Some((v, g));
            }
            // Illinois: the end kept twice in a row has its value halved.
            if kept == Some(low) {
                if low {
                    pos = pos.map(|(pv, pg)| (pv, pg * half));
                } else {
                    neg = neg.map(|(nv, ng)| (nv, ng * half));
                }
            }
            kept = Some(low);
            let ((lv, lg), (hv, hg)) = (neg?, pos?);
            let (a, b) = if lv < hv { (lv, hv) } else { (hv, lv) };
            let span = b - a;
            if span <= eps * a.abs().max(b.abs()) || span <= tiny {
                return Some(if -lg < hg { lv } else { hv });
            }
            let inside = |w: T| w.finite() && w > a && w < b;
            // Newton where `G'` is finite and positive, else the secant
            // (the fixed-point step `v − G/c` first); regula falsi when the
            // step leaves the bracket, bisection once two steps in a row
            // have failed to halve the step before them.
            let newton = (slope.finite() && slope > T::zero()).then(|| v - g / slope);
            let secant = match (newton, prev) {
                (Some(n), _) => Some(n),
                (None, None) => Some(v - g / line.c),
                (None, Some((pv, pg))) if pg != g => Some(v - g * (v - pv) / (g - pg)),
                (None, Some(_)) => None,
            };
            let falsi = {
                let w = hg / (hg - lg);
                w * lv + (T::one() - w) * hv
            };
            let next = match secant {
                Some(s) if slow < 2 && inside(s) => s,
                _ if slow < 2 && inside(falsi) => falsi,
                _ => half * a + half * b,
            };
            let step = (next - v).abs();
            if step <= eps * next.abs() || step <= tiny {
                return Some(next);
            }
            // Newton converges quadratically: the error of `next` is about
            // `|G''/(2 G')| step²`, with `G''` from the last two slopes.
            if let (Some(_), Some((pv, ps))) = (newton, prev_slope) {
                let curvature = (slope - ps).abs() / ((v - pv).abs() * two * slope);
                if curvature * step * step <= eps * next.abs() {
                    return Some(next);
                }
            }
            if last_step.is_some_and(|l| step > half * l) {
                slow += 1;
            } else {
                slow = 0;
            }
            last_step = Some(step);
            prev = Some((v, g));
            prev_slope = newton.map(|_| (v, slope));
            v = next;
        }
        None
    }
}
