//! The sliding motion on `σ(t, x) = 0` in the integrator's coordinates, and
//! the equivalent control along it.
//!
//! While sliding, `x_1 … x_{n−1}` are integrated and `x_n` is solved from
//! `σ = 0` at every evaluation. For `n = 2` the integrated coordinate is
//! `w = sig(x_1, 1/2) = sign(x_1) √|x_1|` instead of `x_1`: the sliding motion
//! reaches the origin along `x_2 ≈ −C √|x_1|`, where in `x_1` the solution
//! is `∝ (T − t)²` through a non-Lipschitz right-hand side (and the step
//! size shrinks by a fixed factor per step all the way down), while in `w`
//! it is `≈ −(C/2)(t − T)`, smooth (`dw/dt = x_2 / (2|w|)`), so the
//! integrator takes long steps.

use super::plant::chain;
use super::recorder::Recorder;
use nalgebra::SVector;

/// The integrator's coordinates of a state while sliding: `x` itself,
/// except for `n = 2`, where the first one is `w = sig(x_1, 1/2)`.
pub(super) fn to_sliding_coords<const N: usize>(x: &SVector<f64, N>) -> SVector<f64, N> {
    let mut v = *x;
    if N == 2 {
        if let Some(first) = v.iter_mut().next() {
            *first = first.abs().sqrt().copysign(*first);
        }
    }
    v
}

/// The state from the sliding coordinates, before `x_n` is put on the
/// surface: `x_1 = w |w|` for `n = 2`, `v` itself otherwise.
pub(super) fn from_sliding_coords<const N: usize>(v: &SVector<f64, N>) -> SVector<f64, N> {
    let mut x = *v;
    if N == 2 {
        if let Some(first) = x.iter_mut().next() {
            *first *= first.abs();
        }
    }
    x
}

/// The sliding motion's right-hand side in the sliding coordinates `v`,
/// given the state `full` on the surface: `x_i' = x_{i+1}` (for `n = 2`:
/// `w' = x_2 / (2|w|)`); the integrator's own `x_n` is frozen (`0`).
pub(super) fn sliding_field<const N: usize>(
    full: &SVector<f64, N>,
    v: &SVector<f64, N>,
) -> SVector<f64, N> {
    let mut dx = chain(full, 0.0);
    if let Some(last) = dx.iter_mut().last() {
        *last = 0.0;
    }
    if N == 2 {
        let w = v.iter().next().copied().unwrap_or(0.0).abs();
        if let Some(first) = dx.iter_mut().next() {
            *first = if w > 0.0 { *first / (2.0 * w) } else { 0.0 };
        }
    }
    dx
}

/// The equivalent control `u_eq = d x_n/dt − δ(t)` along the sliding motion
/// at the state `full` on the surface at `t`, by a one-sided difference
/// `(x_n(t + h) − x_n(t)) / h`, `h = ±1e-7 max(1, |t|)`, that stays inside
/// the current segment (backward if the next switch time `next_switch` is
/// within `h`). `on_surface(t, x)` puts `x` on the surface at `t`; `delta`
/// is the disturbance.
pub(super) fn equivalent_control<const N: usize>(
    t: f64,
    full: &SVector<f64, N>,
    next_switch: Option<f64>,
    on_surface: impl FnOnce(f64, &SVector<f64, N>) -> SVector<f64, N>,
    delta: impl FnOnce(f64) -> f64,
) -> f64 {
    let h = 1e-7 * t.abs().max(1.0);
    let forward = next_switch.is_none_or(|s| t + h < s);
    let hs = if forward { h } else { -h };
    let dx = chain(full, 0.0);
    let moved = on_surface(t + hs, &(full + dx * hs));
    let xn1 = moved.iter().next_back().copied().unwrap_or(0.0);
    let xn0 = full.iter().next_back().copied().unwrap_or(0.0);
    (xn1 - xn0) / hs - delta(t)
}

/// Finishes a second-order sliding motion (`n = 2`) near the origin in
/// closed form. Near `x_1 = 0` the surface is `x_2 = −C √|x_1|`, so
/// `x_1(s) = x_1(0)(1 − s/T)²` and `x_2(s) = x_2(0)(1 − s/T)` with
/// `T = 2 |x_1(0)| / |x_2(0)|`: the origin is reached at `t + T`, and
/// `‖x‖ ≈ |x_2|` falls to `eps` at `s = T (1 − eps/|x_2(0)|)`. Records the
/// settling times that fall in `[t, t + T]` and returns `t + T`.
pub(super) fn sqrt_finish<const N: usize>(
    rec: &mut Recorder<N>,
    t: f64,
    x: &SVector<f64, N>,
) -> f64 {
    let x1 = x.iter().next().copied().unwrap_or(0.0).abs();
    let x2 = x.iter().nth(1).copied().unwrap_or(0.0).abs();
    if x2 <= 0.0 || !x2.is_finite() {
        return t;
    }
    let big_t = 2.0 * x1 / x2;
    for k in rec.unsettled() {
        let eps = rec.eps(k);
        let ts = if x.norm() <= eps {
            t
        } else {
            t + big_t * (1.0 - eps / x2).max(0.0)
        };
        rec.settle(k, ts);
    }
    t + big_t
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    /// The difference is one-sided, forward unless the next switch is
    /// within `h`: a surface whose `x_n` has a kink at `t` (flat before,
    /// slope 1 after) tells the two sides apart (`u_eq = 1 − δ` forward,
    /// `−δ` backward).
    #[test]
    fn equivalent_control_steps_away_from_the_next_switch() {
        let t = 2.0;
        let h = 1e-7 * t;
        let kinked = |s: f64, x: &SVector<f64, 2>| SVector::from([x[0], (s - t).max(0.0)]);
        let full = SVector::from([0.5, 0.0]);
        let u = |next: Option<f64>| equivalent_control(t, &full, next, kinked, |_| 0.25);
        let forward = u(None);
        assert!((forward - 0.75).abs() <= 1e-6, "{forward}");
        assert_eq!(u(Some(t + 1.0)), forward);
        assert_eq!(u(Some(t + 0.5 * h)), -0.25);
    }

    #[test]
    fn second_order_coordinates_round_trip() {
        for x1 in [0.0, 4.0, -9.0, 1e-300, -2.5e7] {
            let x = SVector::from([x1, 3.0]);
            let v = to_sliding_coords(&x);
            assert_eq!(v[0], x1.abs().sqrt().copysign(x1));
            let back = from_sliding_coords(&v);
            assert!((back[0] - x1).abs() <= 4.0 * f64::EPSILON * x1.abs());
            assert_eq!(back[1], 3.0);
        }
        let x3 = SVector::from([-4.0, 1.0, 2.0]);
        assert_eq!(to_sliding_coords(&x3), x3);
        assert_eq!(from_sliding_coords(&x3), x3);
    }

    #[test]
    fn field_freezes_the_solved_coordinate() {
        let full = SVector::from([4.0, -6.0]);
        let v = to_sliding_coords(&full);
        // w = 2, w' = x_2 / (2|w|) = −1.5.
        assert_eq!(sliding_field(&full, &v), SVector::from([-1.5, 0.0]));
        let full3 = SVector::from([1.0, 2.0, 3.0]);
        assert_eq!(
            sliding_field(&full3, &full3),
            SVector::from([2.0, 3.0, 0.0])
        );
    }

    #[test]
    fn equivalent_control_of_a_linear_surface() {
        // Surface x_2 = −x_1: along it x_2' = −x_1' = −x_2, so u_eq = −x_2 − δ.
        let surface = |_t: f64, x: &SVector<f64, 2>| SVector::from([x[0], -x[0]]);
        let full = SVector::from([2.0, -2.0]);
        let u = equivalent_control(0.0, &full, None, surface, |_| 0.5);
        assert!((u - 1.5).abs() < 1e-6, "{u}");
        // Just before a switch the difference is backward, same value.
        let u = equivalent_control(1.0, &full, Some(1.0 + 1e-9), surface, |_| 0.5);
        assert!((u - 1.5).abs() < 1e-6, "{u}");
    }
}
