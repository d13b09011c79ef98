//! The Dormand–Prince 5(4) tableau (as in Hairer's `DOPRI5`) and one trial
//! step.
//!
//! Butcher tableau (`c`, `a`), 5th-order weights `b` (= row 7 of `a`, FSAL),
//! error weights `e = b − b̂` (5th minus embedded 4th order), and the dense
//! output weights `d` of the 4th-order continuous extension (Dormand–Prince;
//! Hairer's `CONTD5`, Shampine 1986).

use nalgebra::SVector;

use super::stats::Stats;
use super::OdeSystem;

/// `c₂ … c₅` (`c₁ = 0`, `c₆ = c₇ = 1`).
pub(crate) const C2: f64 = 0.2;
pub(crate) const C3: f64 = 0.3;
pub(crate) const C4: f64 = 0.8;
pub(crate) const C5: f64 = 8.0 / 9.0;

pub(crate) const A21: f64 = 0.2;
pub(crate) const A31: f64 = 3.0 / 40.0;
pub(crate) const A32: f64 = 9.0 / 40.0;
pub(crate) const A41: f64 = 44.0 / 45.0;
pub(crate) const A42: f64 = -56.0 / 15.0;
pub(crate) const A43: f64 = 32.0 / 9.0;
pub(crate) const A51: f64 = 19372.0 / 6561.0;
pub(crate) const A52: f64 = -25360.0 / 2187.0;
pub(crate) const A53: f64 = 64448.0 / 6561.0;
pub(crate) const A54: f64 = -212.0 / 729.0;
pub(crate) const A61: f64 = 9017.0 / 3168.0;
pub(crate) const A62: f64 = -355.0 / 33.0;
pub(crate) const A63: f64 = 46732.0 / 5247.0;
pub(crate) const A64: f64 = 49.0 / 176.0;
pub(crate) const A65: f64 = -5103.0 / 18656.0;
/// Row 7 of `a` = 5th-order weights `b` (`b₂ = b₇ = 0`).
pub(crate) const A71: f64 = 35.0 / 384.0;
pub(crate) const A73: f64 = 500.0 / 1113.0;
pub(crate) const A74: f64 = 125.0 / 192.0;
pub(crate) const A75: f64 = -2187.0 / 6784.0;
pub(crate) const A76: f64 = 11.0 / 84.0;

/// Error weights `e = b − b̂` (`e₂ = 0`).
pub(crate) const E1: f64 = 71.0 / 57600.0;
pub(crate) const E3: f64 = -71.0 / 16695.0;
pub(crate) const E4: f64 = 71.0 / 1920.0;
pub(crate) const E5: f64 = -17253.0 / 339200.0;
pub(crate) const E6: f64 = 22.0 / 525.0;
pub(crate) const E7: f64 = -1.0 / 40.0;

/// Dense-output weights (`d₂ = 0`).
pub(crate) const D1: f64 = -12715105075.0 / 11282082432.0;
pub(crate) const D3: f64 = 87487479700.0 / 32700410799.0;
pub(crate) const D4: f64 = -10690763975.0 / 1880347072.0;
pub(crate) const D5: f64 = 701980252875.0 / 199316789632.0;
pub(crate) const D6: f64 = -1453857185.0 / 822651844.0;
pub(crate) const D7: f64 = 69997945.0 / 29380423.0;

/// Result of one trial step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Trial<const N: usize> {
    /// 5th-order solution at `t_new`.
    pub(crate) y_new: SVector<f64, N>,
    /// `k₇ = f(t_new, y_new)` (the next step's `k₁`, FSAL).
    pub(crate) k7: SVector<f64, N>,
    /// Error estimate `h·Σ eᵢ kᵢ`.
    pub(crate) y_err: SVector<f64, N>,
    /// Dense coefficient `h·Σ dᵢ kᵢ`.
    pub(crate) r5: SVector<f64, N>,
}

/// One Dormand–Prince trial step of size `h` from `(t, y)` with
/// `k1 = f(t, y)`; the last two stages are evaluated at exactly `t_new`
/// (which is `t + h` up to rounding, or a stop time hit exactly).
///
/// Costs 6 right-hand-side evaluations.
pub(crate) fn trial_step<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    t_new: f64,
    stats: &mut Stats,
) -> Trial<N> {
    let y2 = y + k1 * (h * A21);
    let k2 = sys.rhs(t + C2 * h, &y2);
    let y3 = y + (k1 * A31 + k2 * A32) * h;
    let k3 = sys.rhs(t + C3 * h, &y3);
    let y4 = y + (k1 * A41 + k2 * A42 + k3 * A43) * h;
    let k4 = sys.rhs(t + C4 * h, &y4);
    let y5 = y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h;
    let k5 = sys.rhs(t + C5 * h, &y5);
    let y6 = y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h;
    let k6 = sys.rhs(t_new, &y6);
    let y_new = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
    let k7 = sys.rhs(t_new, &y_new);
    stats.rhs_evals = stats.rhs_evals.saturating_add(6);
    let y_err = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
    let r5 = (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h;
    Trial {
        y_new,
        k7,
        y_err,
        r5,
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing)]
mod tests {
    use super::*;

    /// Row sums of `a` equal `c`; `b` and `b̂` sum to 1; `e` sums to 0.
    #[test]
    fn tableau_consistency() {
        let tol = 1e-15;
        assert!((A21 - C2).abs() < tol);
        assert!((A31 + A32 - C3).abs() < tol);
        assert!((A41 + A42 + A43 - C4).abs() < tol);
        assert!((A51 + A52 + A53 + A54 - C5).abs() < 1e-14);
        assert!((A61 + A62 + A63 + A64 + A65 - 1.0).abs() < 1e-14);
        assert!((A71 + A73 + A74 + A75 + A76 - 1.0).abs() < tol);
        assert!((E1 + E3 + E4 + E5 + E6 + E7).abs() < tol);
        // Dense weights sum to zero (the interpolant matches y at theta = 0, 1).
        assert!((D1 + D3 + D4 + D5 + D6 + D7).abs() < 1e-14);
        // Order conditions of the 5th-order weights: Σ bᵢ cᵢ^(q−1) = 1/q.
        let b = [A71, 0.0, A73, A74, A75, A76, 0.0];
        let c = [0.0, C2, C3, C4, C5, 1.0, 1.0];
        for q in 1..=5 {
            let s: f64 = b
                .iter()
                .zip(c.iter())
                .map(|(bi, ci)| bi * ci.powi(q - 1))
                .sum();
            assert!((s - 1.0 / f64::from(q)).abs() < 1e-14, "q = {q}: {s}");
        }
    }
}
