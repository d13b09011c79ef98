//! The linear law (Corollary 3, Lemma 2).

use super::Law;
use crate::error::Error;
use crate::hurwitz::check_hurwitz_gains;
use crate::real::Real;
use nalgebra::SVector;

/// Linear state feedback `w(z) = −k_n z_1 − … − k_1 z_n`, with
/// `sⁿ + k_1 sⁿ⁻¹ + … + k_n` Hurwitz.
///
/// Redesigned (as `w_L0`), every root must also satisfy `|Re λ|/α > n`
/// (Lemma 2; checked by the controller, which knows `α`); then `η = 1` and
/// every nonzero trajectory settles exactly at `Tc`. Used autonomously it is
/// the usual `w_L` for `L = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearLaw<T: Real, const N: usize> {
    k: SVector<T, N>,
    /// `f_i = −k_{n+1−i}`: `w = f · z`.
    row: SVector<T, N>,
}

impl<T: Real, const N: usize> LinearLaw<T, N> {
    /// The law for gains `k = (k_1, …, k_n)`; rejects non-finite gains and a
    /// non-Hurwitz polynomial (Routh–Hurwitz, no root finding).
    ///
    /// ```
    /// use ptc_core::{Law, LinearLaw};
    /// use ptc_core::nalgebra::SVector;
    /// let w_l = LinearLaw::<f64, 3>::new([6.0, 11.0, 6.0])?; // (s+1)(s+2)(s+3)
    /// assert_eq!(w_l.eval(&SVector::from([1.0, 0.0, 0.0]), 1.0), -6.0);
    /// assert!(LinearLaw::<f64, 2>::new([-1.0, 1.0]).is_err());
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(k: impl Into<SVector<T, N>>) -> Result<Self, Error> {
        let k: SVector<T, N> = k.into();
        check_hurwitz_gains(&k)?;
        let mut row = -k;
        row.as_mut_slice().reverse();
        Ok(Self { k, row })
    }

    /// The gains `(k_1, …, k_n)`.
    pub fn gains(&self) -> &SVector<T, N> {
        &self.k
    }
}

impl<T: Real, const N: usize> Law<T, N> for LinearLaw<T, N> {
    #[inline]
    fn eval(&self, z: &SVector<T, N>, _kappa: T) -> T {
        self.row.dot(z)
    }
    fn linear_row(&self) -> Option<SVector<T, N>> {
        Some(self.row)
    }
}
