//! The safe outputs of the plant module's per-sample calls: what a
//! non-finite input or an overflowing result becomes.
//!
//! The rule is the core controller's (docs/method.md §9.7): a non-finite
//! input gives `0` (a failed sensor must not drive the actuator), a
//! result that overflowed to `±∞` from finite inputs gives `±MAX`, and a NaN
//! produced by the arithmetic (`∞ − ∞`) gives `0`.

use crate::real::Real;
use nalgebra::SMatrix;

/// `u` if finite, `±MAX` for `±∞`, `0` for NaN.
#[inline]
pub(crate) fn saturate<T: Real>(u: T) -> T {
    if u.finite() {
        u
    } else if u.nan() {
        T::zero()
    } else if u > T::zero() {
        T::MAX
    } else {
        -T::MAX
    }
}

/// [`saturate`] componentwise.
#[inline]
pub(crate) fn saturate_all<T: Real, const R: usize, const C: usize>(
    m: SMatrix<T, R, C>,
) -> SMatrix<T, R, C> {
    m.map(saturate)
}
