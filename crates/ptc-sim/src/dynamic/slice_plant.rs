//! [`SliceNormalForm`]: a user plant in normal form of run-time order, on
//! slices (the Python callables `f(t, x)`, `g(t, x)`), and its adapter to
//! [`NormalForm`] at a fixed order.

use crate::plant::{NormalForm, PlantFault, UserError};
use nalgebra::SVector;

/// `x_i' = x_{i+1}`, `x_n' = f(t, x) + g(t, x)(u + δ)` with `|g| >= g_min`,
/// `x` a slice of length `n`. Either call may fail: its error stops the run
/// and comes out of it unchanged ([`crate::plant::PlantRunError::User`]).
pub trait SliceNormalForm: Send + Sync {
    /// The order `n`.
    fn n(&self) -> usize;
    /// `f(t, x)`.
    fn f(&self, t: f64, x: &[f64]) -> Result<f64, UserError>;
    /// `g(t, x)`.
    fn g(&self, t: f64, x: &[f64]) -> Result<f64, UserError>;
    /// The declared `g_min > 0`.
    fn g_min(&self) -> f64;
}

/// A [`SliceNormalForm`] as a [`NormalForm`] of order `N`.
pub(crate) struct AtOrder<'a>(pub(crate) &'a dyn SliceNormalForm);

impl<const N: usize> NormalForm<N> for AtOrder<'_> {
    fn f_g(&self, t: f64, x: &SVector<f64, N>) -> Result<(f64, f64), PlantFault> {
        let s = x.as_slice();
        let f = self.0.f(t, s).map_err(PlantFault::User)?;
        let g = self.0.g(t, s).map_err(PlantFault::User)?;
        Ok((f, g))
    }

    fn g_min(&self) -> f64 {
        self.0.g_min()
    }
}
