//! A classical fixed-step RK4 for the plant tests' closed loops, with steps
//! that shrink geometrically towards a time `tc` (constant steps in the
//! controller's time scale `τ = −ln(1 − t/Tc)`, where the closed loop is
//! not stiff): `h = min(h_max, frac (tc − t))`, and a last step landing on
//! `tc` exactly once `tc − t` is below `gap`.

use nalgebra::SMatrix;

/// One RK4 step of `x' = f(t, x)`.
pub fn rk4_step<const R: usize, const C: usize>(
    f: &impl Fn(f64, &SMatrix<f64, R, C>) -> SMatrix<f64, R, C>,
    t: f64,
    x: &SMatrix<f64, R, C>,
    h: f64,
) -> SMatrix<f64, R, C> {
    let k1 = f(t, x);
    let k2 = f(t + h / 2.0, &(x + k1 * (h / 2.0)));
    let k3 = f(t + h / 2.0, &(x + k2 * (h / 2.0)));
    let k4 = f(t + h, &(x + k3 * h));
    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

/// Integrates from `(t0, x0)` to `t1`, steps `min(h_max, frac (tc − t))`
/// while `t < tc` (landing on `tc` once `tc − t < gap`), `h_max` after;
/// calls `watch(t, x)` after every step.
#[allow(clippy::too_many_arguments)]
pub fn integrate<const R: usize, const C: usize>(
    f: impl Fn(f64, &SMatrix<f64, R, C>) -> SMatrix<f64, R, C>,
    x0: SMatrix<f64, R, C>,
    t0: f64,
    t1: f64,
    tc: f64,
    h_max: f64,
    frac: f64,
    gap: f64,
    mut watch: impl FnMut(f64, &SMatrix<f64, R, C>),
) -> SMatrix<f64, R, C> {
    let (mut t, mut x) = (t0, x0);
    while t < t1 {
        let h = if t < tc {
            let left = tc - t;
            if left < gap {
                left
            } else {
                h_max.min(frac * left)
            }
        } else {
            h_max
        };
        let h = h.min(t1 - t);
        x = rk4_step(&f, t, &x, h);
        t = if t < tc && h == tc - t { tc } else { t + h };
        watch(t, &x);
    }
    x
}
