//! Feedback-linearizable plants in normal form: [`NormalForm`] (the model
//! `f`, `g`) and [`NormalFormPlant`] (it as a [`Plant`]).

use super::error::{PlantError, PlantFault};
use super::plant_trait::Plant;
use nalgebra::SVector;

/// `x_i' = x_{i+1}` (`i < n`), `x_n' = f(t, x) + g(t, x)(u + δ)`, with the
/// declared bound `|g| >= g_min > 0`.
pub trait NormalForm<const N: usize>: Sync {
    /// `(f(t, x), g(t, x))`.
    fn f_g(&self, t: f64, x: &SVector<f64, N>) -> Result<(f64, f64), PlantFault>;

    /// The declared `g_min > 0`: below it the feedback is not applied.
    fn g_min(&self) -> f64;
}

/// A [`NormalForm`] model as a [`Plant`]: `z = x`, `u = (v − f)/g`,
/// `v = f + g u`, `π = g δ` (so the law's `L` must cover
/// `sup |g| · sup |δ|`).
///
/// If `|g| < g_min`, or `f` or `g` is not finite, the run stops with
/// [`PlantError::GainBelowMin`] (the chain claim needs the feedback).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalFormPlant<F> {
    model: F,
}

impl<F> NormalFormPlant<F> {
    /// Wraps `model`.
    pub fn new(model: F) -> Self {
        Self { model }
    }

    /// The model.
    pub fn model(&self) -> &F {
        &self.model
    }
}

/// `(f, g)` at `(t, x)` with `|g| >= g_min` and both finite, else the
/// named error.
fn checked<F: NormalForm<N>, const N: usize>(
    model: &F,
    t: f64,
    x: &SVector<f64, N>,
) -> Result<(f64, f64), PlantFault> {
    {
        let (f, g) = model.f_g(t, x)?;
        if f.is_finite() && g.is_finite() && g.abs() >= model.g_min() {
            Ok((f, g))
        } else {
            let g = if g.is_finite() { g } else { f64::NAN };
            Err(PlantError::GainBelowMin { t, g }.into())
        }
    }
}

/// `(x_2, …, x_n, a)`.
fn shifted<const N: usize>(x: &SVector<f64, N>, a: f64) -> SVector<f64, N> {
    crate::closed_loop::chain(x, a)
}

impl<F: NormalForm<N>, const N: usize> Plant<N> for NormalFormPlant<F> {
    fn dynamics(
        &self,
        t: f64,
        x: &SVector<f64, N>,
        u: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        let (f, g) = self.model.f_g(t, x)?;
        Ok(shifted(x, f + g * (u + delta)))
    }
    fn to_chain(&self, _t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        *x
    }
    fn to_plant(&self, _t: f64, z: &SVector<f64, N>) -> SVector<f64, N> {
        *z
    }
    fn feedback(&self, t: f64, x: &SVector<f64, N>, v: f64) -> Result<f64, PlantFault> {
        let (f, g) = checked(&self.model, t, x)?;
        Ok((v - f) / g)
    }
    fn chain_input(&self, t: f64, x: &SVector<f64, N>, u: f64) -> Result<f64, PlantFault> {
        let (f, g) = self.model.f_g(t, x)?;
        Ok(f + g * u)
    }
    fn chain_disturbance(
        &self,
        t: f64,
        x: &SVector<f64, N>,
        delta: f64,
    ) -> Result<f64, PlantFault> {
        let (_, g) = self.model.f_g(t, x)?;
        Ok(g * delta)
    }
    fn chain_rhs(
        &self,
        t: f64,
        z: &SVector<f64, N>,
        v: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        let (f, g) = checked(&self.model, t, z)?;
        let u = (v - f) / g;
        Ok(shifted(z, f + g * (u + delta)))
    }
    fn reference_scale(&self) -> Result<f64, PlantError> {
        Ok(1.0)
    }
}
