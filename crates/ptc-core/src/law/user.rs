//! User laws from closures.

use super::Law;
use crate::real::Real;
use nalgebra::SVector;

/// A law from a closure `w(z, κ)` (Proposition 1 is general: any autonomous
/// stabiliser of the chain can be redesigned), with an optional settling
/// bound `T_f`.
///
/// ```
/// use ptc_core::{FnLaw, Law};
/// use ptc_core::nalgebra::SVector;
/// let w = FnLaw::new(|z: &SVector<f64, 2>, _kappa: f64| -z[0] - 2.0 * z[1]);
/// assert_eq!(w.eval(&SVector::from([1.0, 1.0]), 1.0), -3.0);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct FnLaw<F, T = f64> {
    f: F,
    settling_bound: Option<T>,
}

impl<F, T: Real> FnLaw<F, T> {
    /// Wraps `f(z, κ)`, with no known settling bound (so the controller needs
    /// `η = 1`).
    pub fn new(f: F) -> Self {
        Self {
            f,
            settling_bound: None,
        }
    }

    /// Declares `T_f`, the law's settling bound in `τ` (finite, `> 0`).
    ///
    /// ```
    /// use ptc_core::FnLaw;
    /// use ptc_core::nalgebra::SVector;
    /// let w = FnLaw::new(|z: &SVector<f64, 1>, _k: f64| -z[0].signum())
    ///     .with_settling_bound(3.0)?;
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn with_settling_bound(mut self, t_f: T) -> Result<Self, crate::error::Error> {
        self.settling_bound = Some(crate::error::check_positive("t_f", t_f)?);
        Ok(self)
    }
}

impl<F, T: Real, const N: usize> Law<T, N> for FnLaw<F, T>
where
    F: Fn(&SVector<T, N>, T) -> T,
{
    fn eval(&self, z: &SVector<T, N>, kappa: T) -> T {
        (self.f)(z, kappa)
    }
    fn settling_bound(&self) -> Option<T> {
        self.settling_bound
    }
}
