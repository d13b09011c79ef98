//! The Bhat–Bernstein continuous finite-time law for the double integrator
//! (S. P. Bhat, D. S. Bernstein, "Continuous finite-time stabilization of
//! the translational and rotational double integrators", IEEE TAC 43(5),
//! 1998). The derivation and the redesign conditions are in
//! `docs/method.md` §5.5.

use super::Law;
use crate::error::Error;
use crate::real::FixedPow;
use crate::real::Real;
use nalgebra::SVector;

/// ```text
/// w(z) = −sig(z_2, a) − sig(φ, a/(2 − a)),   φ = z_1 + sig(z_2, 2 − a)/(2 − a),   0 < a < 1
/// ```
///
/// (`sig(s, p) = |s|^p sign(s)`). A continuous (Hölder, not Lipschitz) law
/// that brings `z_1'' = w(z)` to the origin in a finite time that grows
/// with the initial state: it is homogeneous of degree `a − 1 < 0` with
/// weights `(2 − a, 1)`, i.e. `w(λ^(2−a) z_1, λ z_2) = λ^a w(z_1, z_2)`.
///
/// It has no uniform settling bound ([`Law::settling_bound`] is `None`), so
/// the redesigned controller needs `η = 1`; then every trajectory settles
/// before `t0 + Tc`. It does not reject a disturbance: use it with `L = 0`
/// (a matched `δ ≠ 0` leaves a residual set that shrinks with `κ⁻²`).
///
/// The law exists for `N = 2` only; [`BhatBernsteinLaw::new`] rejects any
/// other order with [`Error::UnsupportedDimension`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BhatBernsteinLaw<T, const N: usize = 2> {
    a: T,
    /// `1/(2 − a)`.
    inv_2ma: T,
    /// `|s|^a`.
    pow_a: FixedPow<T>,
    /// `|s|^(2 − a)`.
    pow_2ma: FixedPow<T>,
    /// `|s|^(a/(2 − a))`.
    pow_out: FixedPow<T>,
}

impl<T: Real, const N: usize> BhatBernsteinLaw<T, N> {
    /// The law for the exponent `a ∈ (0, 1)` (the paper's `α`; named `a`
    /// here so as not to clash with the time-base generator's `α`).
    ///
    /// ```
    /// use ptc_core::{BhatBernsteinLaw, Law};
    /// use ptc_core::nalgebra::SVector;
    /// let w = BhatBernsteinLaw::<f64, 2>::new(0.5)?;
    /// // z = (1, 0): φ = 1, w = −1^(1/3) = −1.
    /// assert_eq!(w.eval(&SVector::from([1.0, 0.0]), 1.0), -1.0);
    /// assert!(BhatBernsteinLaw::<f64, 2>::new(1.0).is_err());
    /// assert!(BhatBernsteinLaw::<f64, 3>::new(0.5).is_err());
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(a: T) -> Result<Self, Error> {
        if N != 2 {
            return Err(Error::UnsupportedDimension {
                n: N,
                supported: "n = 2 (Bhat-Bernstein law)",
            });
        }
        if !a.finite() {
            return Err(Error::NonFinite { name: "a" });
        }
        if !(a > T::zero() && a < T::one()) {
            return Err(Error::OutOfRange {
                name: "a",
                range: "(0, 1)",
            });
        }
        let two_minus_a = T::of_f64(2.0) - a;
        Ok(Self {
            a,
            inv_2ma: T::one() / two_minus_a,
            pow_a: FixedPow::new(a),
            pow_2ma: FixedPow::new(two_minus_a),
            pow_out: FixedPow::new(a / two_minus_a),
        })
    }

    /// The exponent `a`.
    pub fn exponent(&self) -> T {
        self.a
    }

    /// `φ(z) = z_1 + sig(z_2, 2 − a)/(2 − a)`: the curve `φ = 0` is the
    /// law's "switching curve" along which `z` slides into the origin.
    #[inline]
    pub fn phi(&self, z1: T, z2: T) -> T {
        z1 + signed(z2, self.pow_2ma.of(z2.abs())) * self.inv_2ma
    }
}

/// `m sign(s)` for `m = |s|^p >= 0` (`0` at `s = 0`, as [`sig`]).
#[inline]
fn signed<T: Real>(s: T, m: T) -> T {
    if s > T::zero() {
        m
    } else if s < T::zero() {
        -m
    } else {
        T::zero()
    }
}

impl<T: Real, const N: usize> Law<T, N> for BhatBernsteinLaw<T, N> {
    /// `w(z) = −sig(z_2, a) − sig(φ(z), a/(2 − a))`; `κ` is not used.
    #[inline]
    fn eval(&self, z: &SVector<T, N>, _kappa: T) -> T {
        let (Some(&z1), Some(&z2)) = (z.get(0), z.get(1)) else {
            return T::of_f64(f64::NAN);
        };
        let phi = self.phi(z1, z2);
        -signed(z2, self.pow_a.of(z2.abs())) - signed(phi, self.pow_out.of(phi.abs()))
    }
}
