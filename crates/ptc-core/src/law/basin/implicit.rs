//! Basin's own solve of the implicit equation `c v − m = w(z0 + e v)`
//! ([`ImplicitLine`]; docs/method.md §7.8.2): a safeguarded Newton solve on
//! `φ(v) = c v − m − w(z0 + e v)` where `φ` is shown increasing, with the
//! derivatives from the same shared-logarithm powers as the value.

use super::BasinLaw;
use crate::law::ImplicitLine;
use crate::real::Real;

/// `min_{s>0} g'(s)` for `g'(s) = a s^(a−1) + b s^(b−1)`, `0 < a < 1 < b`:
/// at `s* = (a (1 − a) / (b (b − 1)))^(1/(b − a))`, where `g''` vanishes
/// (`g'` falls then rises). `0` for other exponents or a non-finite result
/// (no bound claimed).
pub(super) fn min_slope<T: Real>(a: T, b: T) -> T {
    let one = T::one();
    if !(a > T::zero() && a < one && b > one) {
        return T::zero();
    }
    let s = (a * (one - a) / (b * (b - one))).powf(one / (b - a));
    let m = a * s.powf(a - one) + b * s.powf(b - one);
    if m.finite() && m > T::zero() {
        m
    } else {
        T::zero()
    }
}

/// The implicit solve's constants of one term `k ρⁿ g(ρ^−(i−1) z_i)`,
/// derived at construction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct ImplicitTerm<T> {
    /// `coef = −k ρⁿ`.
    coef: T,
    /// `ρ^−(i−1)`.
    scale: T,
    /// The exponents of `g`, `a < 1 < b`.
    a: T,
    b: T,
    /// `½ k ρⁿ ρ^−(i−1) min_s g'(s)`: a lower bound of the term's slope
    /// along `z_i` (the monotonicity test; `0` where none is shown).
    slope_min: T,
    /// `b − a`.
    gap: T,
    /// `a (a − 1)`.
    curv_low: T,
    /// `b (b − 1)`.
    curv_high: T,
    /// `b (b − 1) − a (a − 1)`.
    curv_gap: T,
}

impl<T: Real> ImplicitTerm<T> {
    /// The constants of the term `coef g(scale z_i)` (`coef = −k ρⁿ`,
    /// `scale = ρ^−(i−1)`) with the exponents `a < 1 < b` of `g`.
    pub(super) fn new(coef: T, scale: T, a: T, b: T) -> Self {
        let bound = (-coef * scale * min_slope(a, b) * T::of_f64(0.5)).abs();
        let (curv_low, curv_high) = (a * (a - T::one()), b * (b - T::one()));
        Self {
            coef,
            scale,
            a,
            b,
            slope_min: if bound.finite() { bound } else { T::zero() },
            gap: b - a,
            curv_low,
            curv_high,
            curv_gap: curv_high - curv_low,
        }
    }
}

/// Law evaluations the law's own implicit solve makes at most before it
/// leaves the sample to the bracketing solve (`None`).
const IMPLICIT_CAP: u32 = 12;

/// Newton steps on the rough model before the exact solve starts.
const ROUGH_CAP: u32 = 4;

/// `φ(v) = c v − m − w(z0 + e v)` with its first two derivatives and the
/// size of its terms, at one `v`.
#[derive(Debug, Clone, Copy)]
struct Residual<T> {
    /// `φ(v)`.
    phi: T,
    /// `φ'(v) = c + Σ k_{n+1−i} ρⁿ ρ^−(i−1) e_i g_i'(s_i)` (the terms with
    /// `s_i = 0`, where `g_i'` is infinite, left out).
    slope: T,
    /// `φ''(v)`.
    curvature: T,
    /// `|c v| + |m| + Σ |k_{n+1−i} ρⁿ g_i(s_i)|`: the scale of `φ`'s
    /// rounding.
    size: T,
}

impl<T: Real, const N: usize> BasinLaw<T, N> {
    /// [`Residual`] at `v`: per term `s_i = ρ^−(i−1) (z0_i + e_i v)`, the
    /// value `g_i(s_i)` and both powers from one shared logarithm
    /// ([`Real::sig_sum_parts`]), then
    ///
    /// ```text
    /// g_i'(s)  = (a |s|^a + b |s|^b) / |s|
    /// g_i''(s) = sign(s) (a (a−1) |s|^a + b (b−1) |s|^b) / s²
    /// ```
    ///
    /// with `ds_i/dv = ρ^−(i−1) e_i` (one division per term, `r = (ds/dv)/s`).
    #[inline]
    fn residual_along(&self, line: &ImplicitLine<T, N>, v: T) -> Residual<T> {
        let mut w = T::zero();
        let mut slope = line.c;
        let mut curvature = T::zero();
        let mut size = (line.c * v).abs() + line.m.abs();
        for (c, (&z0, &e)) in self.implicit.iter().zip(along(line)) {
            let (coef, k, a, b) = (c.coef, c.scale, c.a, c.b);
            let s = (z0 + e * v) * k;
            let (g, pa) = T::sig_sum_parts(s, a, b);
            let t = coef * g;
            w += t;
            size += t.abs();
            if s != T::zero() {
                let r = e * k / s;
                // |s|^b = |g| − |s|^a: a |s|^a + b |s|^b = b |g| − (b − a) |s|^a.
                let m = g.abs();
                let d1 = b * m - c.gap * pa;
                let d2 = c.curv_high * m - c.curv_gap * pa;
                slope -= coef * d1 * r.abs();
                curvature -= coef * d2 * r * r.abs();
            }
        }
        Residual {
            phi: line.c * v - line.m - w,
            slope,
            curvature,
            size,
        }
    }

    /// `φ`, `φ'`, `φ''` at `v` as [`Self::residual_along`], with the rough
    /// powers `|s|^a = 2^(a log2|s|)` of [`Real::log2_rough`] and
    /// [`Real::exp2_rough`] (within about `3e-4` relative): the model the
    /// start is found on.
    #[inline]
    fn rough_residual(&self, line: &ImplicitLine<T, N>, v: T) -> (T, T, T) {
        let mut w = T::zero();
        let mut slope = line.c;
        let mut curvature = T::zero();
        for (c, (&z0, &e)) in self.implicit.iter().zip(along(line)) {
            let (coef, k, a, b) = (c.coef, c.scale, c.a, c.b);
            let s = (z0 + e * v) * k;
            if s == T::zero() {
                continue;
            }
            let l = s.abs().log2_rough();
            let (pa, pb) = ((a * l).exp2_rough(), (b * l).exp2_rough());
            let g = pa + pb;
            w += if s < T::zero() { -coef * g } else { coef * g };
            let r = e * k / s;
            let d1 = a * pa + b * pb;
            let d2 = c.curv_low * pa + c.curv_high * pb;
            slope -= coef * d1 * r.abs();
            curvature -= coef * d2 * r * r.abs();
        }
        (line.c * v - line.m - w, slope, curvature)
    }

    /// The start of the solve: Newton on the rough model from `v = 0`, at
    /// most [`ROUGH_CAP`] steps, until Newton's predicted error `p =
    /// |φ''| Δ² / φ'` of the next point is so small that one Newton step
    /// of the exact `φ` from there is expected to be accepted
    /// (`|φ''| p² / φ' <= ε |v|`). The model's roots differ from `φ`'s by
    /// its rounding of the powers (`3e-4` of the terms), which the exact
    /// steps remove; a non-finite step ends it at the last finite point.
    #[inline]
    fn rough_start(&self, line: &ImplicitLine<T, N>, floor: T) -> T {
        let mut v = T::zero();
        for _ in 0..ROUGH_CAP {
            let (phi, slope, curvature) = self.rough_residual(line, v);
            let slope = if slope > floor { slope } else { floor };
            let step = -phi / slope;
            let next = v + step;
            if !next.finite() {
                return v;
            }
            v = next;
            let predicted = curvature.abs() * step * step / slope;
            if curvature.abs() * predicted * predicted / slope <= T::EPSILON * v.abs() {
                break;
            }
        }
        v
    }

    /// The root of `φ(v) = c v − m − w(z0 + e v)` (docs/method.md §7.8.2), or
    /// `None` where `φ` is not shown increasing (some `e_i < 0`, or
    /// `c + Σ e_i min φ_i' <= 0`), an input or a value is not finite, or
    /// [`IMPLICIT_CAP`] evaluations do not place it.
    ///
    /// Newton from `v = 0` (its first step is the linear-implicit point),
    /// or, where the law's share of the slope is large, from the root of
    /// the rough model ([`Self::rough_start`]), inside the bracket the
    /// signs of `φ` have built, bisection when a step leaves it; it ends at
    /// `|φ(v)| <= 4 ε size` (the root to the
    /// rounding of `φ`), or, without evaluating there, at the Newton point
    /// `v + Δ` when its predicted error `|φ''| Δ² / φ'` (twice Newton's
    /// `φ'' Δ² / (2 φ')`) is below the root's resolution
    /// `2 ε |v + Δ| + 4 ε size / φ'` and no `s_i` changes sign on the step.
    pub(super) fn solve_line(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        if !(line.c.finite() && line.m.finite()) {
            return None;
        }
        // φ' >= c + Σ e_i · (the term's least slope) for every v, if every
        // e_i >= 0 (each g_i is increasing).
        let mut floor = line.c;
        for ((&z0, &e), c) in along(line).zip(&self.implicit) {
            // `e ∈ [0, MAX]`: finite and non-negative (a NaN fails both).
            if !(z0.finite() && e >= T::zero() && e <= T::MAX) {
                return None;
            }
            floor += e * c.slope_min;
        }
        if !(floor > T::zero() && floor <= T::MAX) {
            return None;
        }
        let eps = T::EPSILON;
        let four = T::of_f64(4.0);
        let (mut lo, mut hi): (Option<T>, Option<T>) = (None, None);
        // Where the law's share of the slope is small (`φ'_min <= 2c`: early
        // in the window, autonomous at small `h`) `φ` is nearly linear and
        // the exact Newton point from `v = 0` is usually accepted at once;
        // otherwise the start is found on the rough model.
        let mut v = if floor > T::of_f64(2.0) * line.c {
            self.rough_start(line, floor)
        } else {
            T::zero()
        };
        for _ in 0..IMPLICIT_CAP {
            let r = self.residual_along(line, v);
            if !(r.phi.finite() && r.size.finite()) {
                return None;
            }
            let noise = four * eps * r.size;
            if r.phi.abs() <= noise {
                return Some(v);
            }
            if r.phi < T::zero() {
                lo = Some(v);
            } else {
                hi = Some(v);
            }
            let slope = if r.slope > floor { r.slope } else { floor };
            let step = -r.phi / slope;
            let next = v + step;
            let inside =
                step.finite() && lo.is_none_or(|l| next > l) && hi.is_none_or(|h| next < h);
            // A step below the resolution (possibly below an ulp of `v`,
            // `next == v`) ends the solve as well as a predicted error does.
            let predicted = r.curvature.abs() * step * step / slope;
            let resolution = T::of_f64(2.0) * eps * next.abs() + noise / slope;
            if (inside || step.abs() <= resolution)
                && predicted <= resolution
                && Self::no_sign_change(line, v, next)
            {
                return Some(next);
            }
            if inside {
                v = next;
            } else {
                let (Some(l), Some(h)) = (lo, hi) else {
                    return None;
                };
                let mid = l + (h - l) * T::of_f64(0.5);
                if !(mid > l && mid < h) {
                    // Adjacent values across which φ changes sign.
                    return Some(if r.phi < T::zero() { h } else { l });
                }
                v = mid;
            }
        }
        None
    }

    /// No `s_i = ρ^−(i−1) (z0_i + e_i v)` changes sign (or reaches zero)
    /// between `v` and `next`: where one does, `g_i''` is unbounded and
    /// Newton's error estimate at `v` does not hold.
    #[inline]
    fn no_sign_change(line: &ImplicitLine<T, N>, v: T, next: T) -> bool {
        along(line).all(|(&z0, &e)| e == T::zero() || (z0 + e * v) * (z0 + e * next) > T::zero())
    }
}

/// The line's `(z0_i, e_i)` per term.
#[inline]
fn along<T: Real, const N: usize>(line: &ImplicitLine<T, N>) -> impl Iterator<Item = (&T, &T)> {
    line.z0.as_slice().iter().zip(line.e.as_slice())
}
