//! The scalar helpers of the implicit solve: symmetric clamps, and the
//! order-preserving map of a float to the integers on which the bracket is
//! bisected.

use crate::Real;

/// `v` clamped to `[−lim, lim]` (`lim >= 0`; `v` finite).
#[inline]
pub(super) fn clamp_sym<T: Real>(v: T, lim: T) -> T {
    if v > lim {
        lim
    } else if v < -lim {
        -lim
    } else {
        v
    }
}

/// `Some(clamp(q, ±lim))` for a finite `q`, `None` otherwise; one
/// comparison on the usual path `|q| <= lim` (a NaN or ±inf `q` fails it).
#[inline]
pub(super) fn clamp_finite<T: Real>(q: T, lim: T) -> Option<T> {
    if q.abs() <= lim {
        Some(q)
    } else if q.finite() {
        Some(clamp_sym(q, lim))
    } else {
        None
    }
}

/// `true` for `f32` (the bisection works on its own bit patterns).
#[inline]
fn single<T: Real>() -> bool {
    T::EPSILON.as_f64() > f64::EPSILON
}

/// The order-preserving map of a `T` to `u64` (`−0 < +0` adjacent) on `T`'s
/// own bit patterns: adjacent values of `T` have adjacent keys (an `f32`
/// through the `f64` patterns would not: the `f64` midpoint of two `f32`
/// rounds back to one of them, e.g. `0` and `1e4` meet at `1e-150`).
#[inline]
pub(super) fn key<T: Real>(v: T) -> u64 {
    if single::<T>() {
        // `as f32` is exact: `v` is an `f32`.
        let b = (v.as_f64() as f32).to_bits();
        u64::from(if b >> 31 == 1 { !b } else { b | (1 << 31) })
    } else {
        let b = v.as_f64().to_bits();
        if b >> 63 == 1 {
            !b
        } else {
            b | (1 << 63)
        }
    }
}

/// The inverse of [`key`].
#[inline]
pub(super) fn unkey<T: Real>(k: u64) -> T {
    if single::<T>() {
        // Keys of `f32` are below 2^32.
        let k = (k & 0xffff_ffff) as u32;
        T::of_f64(f64::from(f32::from_bits(if k >> 31 == 1 {
            k & !(1 << 31)
        } else {
            !k
        })))
    } else {
        T::of_f64(f64::from_bits(if k >> 63 == 1 {
            k & !(1 << 63)
        } else {
            !k
        }))
    }
}
