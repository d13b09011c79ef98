//! The Rosenbrock method RODAS (order 4, embedded order 3, 6 stages,
//! stiffly accurate, L-stable) of Hairer and Wanner, one trial step and its
//! 3rd-order dense output.
//!
//! Source of the coefficients: E. Hairer and G. Wanner, `rodas.f`
//! (`RODCOE`, method 1; Hairer, Wanner, *Solving Ordinary Differential
//! Equations II*, 2nd ed., §IV.7, Table 7.2 and the dense output of
//! §IV.7), in the transformed variables of that code.
//!
//! With `W = I/(hγ) − J`, `J = ∂f/∂y(t, y)`, `f_t = ∂f/∂t(t, y)`, the
//! stages `kᵢ` solve
//!
//! `W kᵢ = f(t + cᵢh, y + Σ_{j<i} aᵢⱼ kⱼ) + Σ_{j<i} (Cᵢⱼ/h) kⱼ + h dᵢ f_t`,
//!
//! (`c₁ = 0`, `c₅ = c₆ = 1`, `d₅ = d₆ = 0`, stages 5 and 6 at `y + Σ a₅ⱼkⱼ`
//! and `y + Σ a₅ⱼkⱼ + k₅`), and `y_new = y + Σ a₅ⱼkⱼ + k₅ + k₆`. The
//! embedded 3rd-order solution is `y_new − k₆`: the error estimate is `k₆`,
//! `O(h⁴)`, and the controller's exponent is 1/4. One LU factorisation of
//! `W` per attempt, five evaluations of `f` (stages 2–6; stage 1 is the
//! step's `f(t, y)`).
//!
//! Dense output (`θ = (t − t_old)/h`, `θ₁ = 1 − θ`):
//! `u(θ) = θ₁ y_old + θ (y_new + θ₁ (K₁ + θ K₂))`, `K₁ = Σ h₂ⱼ kⱼ`,
//! `K₂ = Σ h₃ⱼ kⱼ` (`j = 1 … 5`), of order 3.

// The coefficients keep all the digits of Hairer's code.
#![allow(clippy::excessive_precision)]

use nalgebra::{SMatrix, SVector};

use super::jacobian::Derivatives;
use super::lu::Lu;
use super::stats::Stats;
use super::OdeSystem;

/// `γ`, the diagonal of the method.
pub(crate) const GAMMA: f64 = 0.25;

pub(crate) const C2: f64 = 0.386;
pub(crate) const C3: f64 = 0.21;
pub(crate) const C4: f64 = 0.63;

pub(crate) const D1: f64 = 0.25;
pub(crate) const D2: f64 = -0.1043;
pub(crate) const D3: f64 = 0.1035;
pub(crate) const D4: f64 = -0.0362;

pub(crate) const A21: f64 = 1.544;
pub(crate) const A31: f64 = 0.946_678_528_081_582_6;
pub(crate) const A32: f64 = 0.255_701_169_898_328_4;
pub(crate) const A41: f64 = 3.314_825_187_068_521;
pub(crate) const A42: f64 = 2.896_124_015_972_201;
pub(crate) const A43: f64 = 0.998_641_913_997_781_7;
pub(crate) const A51: f64 = 1.221_224_509_226_641;
pub(crate) const A52: f64 = 6.019_134_481_288_629;
pub(crate) const A53: f64 = 12.537_083_329_320_87;
pub(crate) const A54: f64 = -0.687_886_036_105_895;

pub(crate) const C21: f64 = -5.6688;
pub(crate) const C31: f64 = -2.430_093_356_833_875;
pub(crate) const C32: f64 = -0.206_359_915_709_191_5;
pub(crate) const C41: f64 = -0.107_352_905_815_137_5;
pub(crate) const C42: f64 = -9.594_562_251_023_355;
pub(crate) const C43: f64 = -20.470_286_148_096_16;
pub(crate) const C51: f64 = 7.496_443_313_967_647;
pub(crate) const C52: f64 = -10.246_804_314_643_52;
pub(crate) const C53: f64 = -33.999_903_528_199_05;
pub(crate) const C54: f64 = 11.708_908_932_061_6;
pub(crate) const C61: f64 = 8.083_246_795_921_522;
pub(crate) const C62: f64 = -7.981_132_988_064_893;
pub(crate) const C63: f64 = -31.521_594_328_743_71;
pub(crate) const C64: f64 = 16.319_305_431_231_36;
pub(crate) const C65: f64 = -6.058_818_238_834_054;

pub(crate) const H21: f64 = 10.126_235_083_445_86;
pub(crate) const H22: f64 = -7.487_995_877_610_167;
pub(crate) const H23: f64 = -34.800_918_615_557_47;
pub(crate) const H24: f64 = -7.992_771_707_568_823;
pub(crate) const H25: f64 = 1.025_137_723_295_662;
pub(crate) const H31: f64 = -0.676_280_339_280_125_3;
pub(crate) const H32: f64 = 6.087_714_651_680_015;
pub(crate) const H33: f64 = 16.430_843_208_924_78;
pub(crate) const H34: f64 = 24.767_225_114_183_86;
pub(crate) const H35: f64 = -6.594_389_125_716_872;

/// Result of one trial step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Trial<const N: usize> {
    /// 4th-order solution at `t_new`.
    pub(crate) y_new: SVector<f64, N>,
    /// Error estimate `k₆` (`y_new` minus the embedded 3rd-order solution).
    pub(crate) y_err: SVector<f64, N>,
    /// Dense coefficients `K₁`, `K₂`.
    pub(crate) dense: [SVector<f64, N>; 2],
}

/// One RODAS trial step of size `h` from `(t, y)` with `f0 = f(t, y)` and
/// the derivatives `d` there; stages 5 and 6 are evaluated at exactly
/// `t_new`. `None` if `W = I/(hγ) − J` is singular to working precision.
///
/// Costs 5 right-hand-side evaluations and one LU factorisation.
#[allow(clippy::too_many_arguments)]
pub(crate) fn trial_step<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    d: &Derivatives<N>,
    h: f64,
    t_new: f64,
    stats: &mut Stats,
) -> Option<Trial<N>> {
    let w = SMatrix::<f64, N, N>::identity() * (1.0 / (h * GAMMA)) - d.dfdy;
    stats.lu_decompositions = stats.lu_decompositions.saturating_add(1);
    let lu = Lu::factor(&w)?;
    let inv_h = 1.0 / h;
    let ft = &d.dfdt;
    let k1 = lu.solve(&(f0 + ft * (h * D1)));
    let u = y + k1 * A21;
    let du = sys.rhs(t + C2 * h, &u);
    let k2 = lu.solve(&(du + ft * (h * D2) + k1 * (C21 * inv_h)));
    let u = y + k1 * A31 + k2 * A32;
    let du = sys.rhs(t + C3 * h, &u);
    let k3 = lu.solve(&(du + ft * (h * D3) + (k1 * C31 + k2 * C32) * inv_h));
    let u = y + k1 * A41 + k2 * A42 + k3 * A43;
    let du = sys.rhs(t + C4 * h, &u);
    let k4 = lu.solve(&(du + ft * (h * D4) + (k1 * C41 + k2 * C42 + k3 * C43) * inv_h));
    let u = y + k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54;
    let du = sys.rhs(t_new, &u);
    let k5 = lu.solve(&(du + (k1 * C51 + k2 * C52 + k3 * C53 + k4 * C54) * inv_h));
    let u = u + k5;
    let du = sys.rhs(t_new, &u);
    let k6 = lu.solve(&(du + (k1 * C61 + k2 * C62 + k3 * C63 + k4 * C64 + k5 * C65) * inv_h));
    stats.rhs_evals = stats.rhs_evals.saturating_add(5);
    let y_new = u + k6;
    let dense = [
        k1 * H21 + k2 * H22 + k3 * H23 + k4 * H24 + k5 * H25,
        k1 * H31 + k2 * H32 + k3 * H33 + k4 * H34 + k5 * H35,
    ];
    Some(Trial {
        y_new,
        y_err: k6,
        dense,
    })
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::unwrap_used)]
mod tests {
    use super::*;

    /// On `y' = λy` (autonomous, exact `J = λ`) one step is `R(hλ) y` with
    /// RODAS' stability function; L-stability: `R(z) → 0` as `z → −∞`, so
    /// a step with `hλ = −1e8` all but annihilates `y`. At `hλ = −0.1` the
    /// step agrees with `e^(hλ)` to `O((hλ)⁵)` (order 4): below `1e-6`.
    #[test]
    fn linear_test_equation() {
        for (lambda, bound) in [(-1e8_f64, 1e-6), (-0.1, 1e-6)] {
            let mut f = |_t: f64, y: &SVector<f64, 1>| y * lambda;
            let y = SVector::<f64, 1>::new(1.0);
            let f0 = f(0.0, &y);
            let d = Derivatives {
                dfdy: SMatrix::<f64, 1, 1>::new(lambda),
                dfdt: SVector::zeros(),
            };
            let mut stats = Stats::default();
            let tr = trial_step(&mut f, 0.0, &y, &f0, &d, 1.0, 1.0, &mut stats).unwrap();
            let exact = lambda.exp();
            assert!(
                (tr.y_new[0] - exact).abs() < bound,
                "{lambda}: {}",
                tr.y_new[0]
            );
            assert_eq!(stats.rhs_evals, 5);
        }
    }

    /// The transformed coefficients reproduce `y' = 1` (`f ≡ 1`, `J = 0`)
    /// to rounding: `y_new = y + h`, and the error estimate vanishes (both
    /// the 4th- and the 3rd-order solutions integrate constants exactly).
    #[test]
    fn constant_field_is_exact() {
        let mut f = |_t: f64, _y: &SVector<f64, 1>| SVector::<f64, 1>::new(1.0);
        let y = SVector::<f64, 1>::new(0.0);
        let d = Derivatives {
            dfdy: SMatrix::<f64, 1, 1>::zeros(),
            dfdt: SVector::zeros(),
        };
        let mut stats = Stats::default();
        let f0 = f(0.0, &y);
        let tr = trial_step(&mut f, 0.0, &y, &f0, &d, 0.5, 0.5, &mut stats).unwrap();
        assert!((tr.y_new[0] - 0.5).abs() < 1e-13, "{}", tr.y_new[0]);
        assert!(tr.y_err[0].abs() < 1e-13);
    }
}
