//! The Jacobian `∂f/∂y` and the time derivative `∂f/∂t` of a right-hand
//! side, as the Rosenbrock method needs them: the system's own
//! ([`OdeSystem::jacobian`]) or forward differences.

use nalgebra::{SMatrix, SVector};

use super::stats::Stats;
use super::OdeSystem;

/// `∂f/∂y` and `∂f/∂t` at one point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Derivatives<const N: usize> {
    /// `J = ∂f/∂y`.
    pub(crate) dfdy: SMatrix<f64, N, N>,
    /// `∂f/∂t` (zero if it could not be formed finitely).
    pub(crate) dfdt: SVector<f64, N>,
}

/// Hairer's difference increment (`rodas.f`): `δ = sqrt(ε · max(1e-5, |v|))`
/// for a variable of size `|v|`, which balances the truncation error
/// `O(δ)` against the rounding error `O(ε/δ)`.
pub(crate) fn increment(v: f64) -> f64 {
    (f64::EPSILON * v.abs().max(1e-5)).sqrt()
}

/// The derivatives at `(t, y)` with `f0 = f(t, y)`: `J` from
/// [`OdeSystem::jacobian`] if the system provides it, else column by
/// column `J e_j = (f(t, y + δ_j e_j) − f0)/δ_j` (`N` evaluations);
/// `∂f/∂t = (f(t + δ_t, y) − f0)/δ_t` (one evaluation), with the backward
/// difference `(f0 − f(t − δ_t, y))/δ_t` if `t + δ_t` passes `t_limit` (a
/// hard stop, past which `f` may not be defined).
///
/// `None` if `J` is not finite. A non-finite `∂f/∂t` is replaced by zero
/// (the step then loses order in `t`, not stability).
pub(crate) fn derivatives<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    t_limit: f64,
    stats: &mut Stats,
) -> Option<Derivatives<N>> {
    stats.jacobian_evals = stats.jacobian_evals.saturating_add(1);
    let dfdy = match sys.jacobian(t, y) {
        Some(j) => j,
        None => {
            let mut j = SMatrix::<f64, N, N>::zeros();
            for (col, mut column) in j.column_iter_mut().enumerate() {
                let mut yp = *y;
                let yj = y.get(col).copied().unwrap_or(0.0);
                // The increment as stored in floating point, so that the
                // quotient uses the step actually taken.
                let delta = (yj + increment(yj)) - yj;
                if let Some(v) = yp.get_mut(col) {
                    *v = yj + delta;
                }
                let fp = sys.rhs(t, &yp);
                column.copy_from(&((fp - f0) / delta));
            }
            stats.rhs_evals = stats.rhs_evals.saturating_add(N);
            stats.jacobian_rhs_evals = stats.jacobian_rhs_evals.saturating_add(N);
            j
        }
    };
    if !dfdy.iter().all(|v| v.is_finite()) {
        return None;
    }
    let dt = increment(t);
    let (t1, sign) = if t + dt <= t_limit {
        (t + dt, 1.0)
    } else {
        (t - dt, -1.0)
    };
    let f1 = sys.rhs(t1, y);
    stats.rhs_evals = stats.rhs_evals.saturating_add(1);
    stats.jacobian_rhs_evals = stats.jacobian_rhs_evals.saturating_add(1);
    let dfdt = (f1 - f0) * (sign / (t1 - t).abs());
    let dfdt = if dfdt.iter().all(|v| v.is_finite()) {
        dfdt
    } else {
        SVector::zeros()
    };
    Some(Derivatives { dfdy, dfdt })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    /// `f(t, y) = (y₁ y₂ + t², sin y₁)`: `J = [[y₂, y₁], [cos y₁, 0]]`,
    /// `∂f/∂t = (2t, 0)`. Forward differences with `δ ≈ sqrt(ε·|v|)` are
    /// accurate to about `sqrt(ε) ≈ 1.5e-8` relative (truncation
    /// `|f''| δ / 2` plus rounding `ε |f| / δ`), hence the `1e-7` bound.
    #[test]
    fn forward_differences_match_the_analytic_derivatives() {
        let mut f =
            |t: f64, y: &SVector<f64, 2>| SVector::<f64, 2>::new(y[0] * y[1] + t * t, y[0].sin());
        let (t, y) = (1.5, SVector::<f64, 2>::new(0.7, -2.0));
        let f0 = f(t, &y);
        let mut stats = Stats::default();
        let d = derivatives(&mut f, t, &y, &f0, f64::INFINITY, &mut stats).unwrap();
        let j = SMatrix::<f64, 2, 2>::new(y[1], y[0], y[0].cos(), 0.0);
        assert!((d.dfdy - j).abs().max() < 1e-7, "{}", d.dfdy);
        assert!((d.dfdt - SVector::<f64, 2>::new(2.0 * t, 0.0)).abs().max() < 1e-7);
        assert_eq!(stats.rhs_evals, 3);
        assert_eq!(stats.jacobian_rhs_evals, 3);
        assert_eq!(stats.jacobian_evals, 1);
        // Past the limit the time difference looks backwards.
        let d = derivatives(&mut f, t, &y, &f0, t, &mut stats).unwrap();
        assert!((d.dfdt[0] - 2.0 * t).abs() < 1e-7);
    }
}
