//! The multivariable normal form: [`MultiNormalForm`] (the model `f`, `G`)
//! and [`MultiNormalFormPlant`] (it as a [`MultiChainPlant`]).

use super::error::{PlantError, PlantFault};
use super::multi_plant::MultiChainPlant;
use nalgebra::{DMatrix, DVector};

/// `m` chains of order `n`, state chain-major, with
/// `y^(n) = f(t, x) + G(t, x) u` (`f` of `m` entries, `G` `m × m`), and the
/// declared bound `1/‖G⁻¹‖₁ >= g_min > 0` (for `m = 1`, `|g| >= g_min`).
pub trait MultiNormalForm: Send + Sync {
    /// The number of chains `m`.
    fn chains(&self) -> usize;
    /// The order `n` of each chain.
    fn order(&self) -> usize;
    /// `f(t, x)` into `f` (`m` entries) and `G(t, x)` row-major into `g`
    /// (`m²` entries).
    fn f_g(&self, t: f64, x: &[f64], f: &mut [f64], g: &mut [f64]) -> Result<(), PlantFault>;
    /// The declared `g_min > 0`.
    fn g_min(&self) -> f64;
    /// The largest accepted `κ₁(G) = ‖G‖₁ ‖G⁻¹‖₁`.
    fn max_condition(&self) -> f64 {
        default_max_condition()
    }
}

/// The default bound on `κ₁(G)`: ptc-core's
/// `MultiNormalFormFeedback::default_max_condition()` for `f64`,
/// `2⁻¹⁰/ε = 2⁴² ≈ 4.4e12` (the computed `u` keeps about three significant
/// digits, docs/method.md §9.4).
pub fn default_max_condition() -> f64 {
    ptc_core::plant::MultiNormalFormFeedback::<(), f64>::default_max_condition()
}

/// A [`MultiNormalForm`] model as a [`MultiChainPlant`]:
/// `u = G⁻¹ (v − f)`, `a(x, u) = f + G u`.
///
/// The feedback stops the run with [`PlantError::IllConditionedDecoupling`]
/// when `f` or `G` is not finite, `G` is singular, `κ₁(G)` exceeds
/// [`MultiNormalForm::max_condition`], or `1/‖G⁻¹‖₁ < g_min`: the inverse
/// model is then unbounded or unknown, and the chain claim needs it.
pub struct MultiNormalFormPlant<'a> {
    model: &'a dyn MultiNormalForm,
}

impl<'a> MultiNormalFormPlant<'a> {
    /// Wraps `model`.
    pub fn new(model: &'a dyn MultiNormalForm) -> Self {
        Self { model }
    }
}

/// `‖M‖₁ = max_j Σ_i |m_ij|`.
fn norm_1(m: &DMatrix<f64>) -> f64 {
    m.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

impl MultiNormalFormPlant<'_> {
    /// `(f, G)` at `(t, x)`.
    fn model_at(&self, t: f64, x: &[f64]) -> Result<(DVector<f64>, DMatrix<f64>), PlantFault> {
        let m = self.model.chains();
        let mut f = vec![0.0; m];
        let mut g = vec![0.0; m * m];
        self.model.f_g(t, x, &mut f, &mut g)?;
        Ok((DVector::from_vec(f), DMatrix::from_row_slice(m, m, &g)))
    }
}

impl MultiChainPlant for MultiNormalFormPlant<'_> {
    fn chains(&self) -> usize {
        self.model.chains()
    }
    fn order(&self) -> usize {
        self.model.order()
    }
    fn feedback(&self, t: f64, x: &[f64], v: &[f64], u: &mut [f64]) -> Result<(), PlantFault> {
        let (f, g) = self.model_at(t, x)?;
        let max = self.model.max_condition();
        let g_min = self.model.g_min();
        let fail = |condition: f64, gain: f64| {
            PlantFault::from(PlantError::IllConditionedDecoupling {
                t,
                condition,
                max_condition: max,
                gain,
                g_min,
            })
        };
        if !(f.iter().chain(g.iter()).all(|c| c.is_finite())) {
            return Err(fail(f64::NAN, f64::NAN));
        }
        let Some(g_inv) = g.clone().try_inverse() else {
            return Err(fail(f64::INFINITY, 0.0));
        };
        let inv_norm = norm_1(&g_inv);
        let condition = norm_1(&g) * inv_norm;
        let gain = 1.0 / inv_norm;
        if !(condition.is_finite() && condition <= max && gain >= g_min) {
            return Err(fail(condition, gain));
        }
        let rhs = DVector::from_fn(f.len(), |i, _| {
            v.get(i).copied().unwrap_or(0.0) - f.get(i).copied().unwrap_or(0.0)
        });
        for (o, w) in u.iter_mut().zip((g_inv * rhs).iter()) {
            *o = *w;
        }
        Ok(())
    }
    fn top_derivatives(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), PlantFault> {
        let (f, g) = self.model_at(t, x)?;
        let uv = DVector::from_fn(f.len(), |i, _| u.get(i).copied().unwrap_or(0.0));
        for (o, a) in out.iter_mut().zip((f + g * uv).iter()) {
            *o = *a;
        }
        Ok(())
    }
}
