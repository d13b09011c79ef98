//! [`Reference`]: a reference `r(t)` with its derivatives `r, r', …, r⁽ⁿ⁾`
//! for tracking (docs/method.md §9.1), and three built-ins: a polynomial, a
//! sine and a closure.

use super::error::{check_all_finite, PlantError};
use crate::real::{all_finite, Real};
use nalgebra::SVector;

/// The `n + 1` values `r(t), r'(t), …, r⁽ⁿ⁾(t)` of a reference at one `t`,
/// split as the chain needs them (stable Rust cannot write `N + 1`):
/// `lower = (r, r', …, r⁽ⁿ⁻¹⁾)`, what the state is compared with, and
/// `top = r⁽ⁿ⁾`, the feed-forward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceSample<T: Real, const N: usize> {
    /// `(r, r', …, r⁽ⁿ⁻¹⁾)`.
    pub lower: SVector<T, N>,
    /// `r⁽ⁿ⁾`.
    pub top: T,
}

impl<T: Real, const N: usize> ReferenceSample<T, N> {
    /// `true` if all `n + 1` values are finite.
    pub fn is_finite(&self) -> bool {
        self.top.finite() && all_finite(&self.lower)
    }
}

/// A reference for a chain of order `N`: at `t`, the values
/// `r, r', …, r⁽ᴺ⁾` ([`ReferenceSample`]).
///
/// Implement it for a precomputed spline segment, a trajectory generator,
/// a filter state. [`Reference::sample`] must not panic; it may return a
/// non-finite value, which [`Tracking`](super::Tracking) meets with its
/// documented safe output (`u = 0`).
pub trait Reference<T: Real, const N: usize> {
    /// `r, r', …, r⁽ᴺ⁾` at `t`.
    fn sample(&self, t: T) -> ReferenceSample<T, N>;
}

impl<T: Real, const N: usize, R: Reference<T, N> + ?Sized> Reference<T, N> for &R {
    fn sample(&self, t: T) -> ReferenceSample<T, N> {
        (**self).sample(t)
    }
}

/// The polynomial `r(t) = c_0 + c_1 t + … + c_{D−1} t^(D−1)` (degree
/// `< D`), each derivative by Horner's rule:
///
/// ```text
/// r⁽ᵏ⁾(t) = Σ_{j>=k} c_j · j!/(j−k)! · t^(j−k)
/// ```
///
/// (the falling factorials `j!/(j−k)!` are integers, exact in `T` up to
/// `2^24` resp. `2^53`). A set-point is `D = 1`; a rest-to-rest move of
/// degree 5 is `D = 6`. For large `|t|` the powers overflow: the sample is
/// then non-finite, and [`Tracking`](super::Tracking) outputs `0`.
///
/// ```
/// use ptc_core::plant::{PolynomialReference, Reference};
/// // r = 1 + 2t + 3t²: r(2) = 17, r'(2) = 14, r''(2) = 6
/// let r = PolynomialReference::new([1.0, 2.0, 3.0])?;
/// let s = Reference::<f64, 2>::sample(&r, 2.0);
/// assert_eq!((s.lower[0], s.lower[1], s.top), (17.0, 14.0, 6.0));
/// # Ok::<(), ptc_core::plant::PlantError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolynomialReference<T: Real, const D: usize> {
    coeffs: [T; D],
}

impl<T: Real, const D: usize> PolynomialReference<T, D> {
    /// The polynomial with coefficients `coeffs = [c_0, …, c_{D−1}]`
    /// (ascending powers; all finite).
    pub fn new(coeffs: [T; D]) -> Result<Self, PlantError> {
        check_all_finite("coeffs", coeffs.iter().copied())?;
        Ok(Self { coeffs })
    }

    /// The coefficients, ascending powers.
    pub fn coeffs(&self) -> &[T; D] {
        &self.coeffs
    }

    /// `r⁽ᵏ⁾(t)` by Horner's rule on the `k`-th derivative's coefficients.
    #[inline]
    pub fn derivative(&self, k: usize, t: T) -> T {
        let mut acc = T::zero();
        for (j, c) in self.coeffs.iter().enumerate().skip(k).rev() {
            // j!/(j−k)! = j (j−1) … (j−k+1)
            let mut falling = T::one();
            for i in 0..k {
                falling *= T::of_f64((j - i) as f64);
            }
            acc = acc * t + *c * falling;
        }
        acc
    }
}

impl<T: Real, const N: usize, const D: usize> Reference<T, N> for PolynomialReference<T, D> {
    #[inline]
    fn sample(&self, t: T) -> ReferenceSample<T, N> {
        let mut lower = SVector::<T, N>::zeros();
        for (k, l) in lower.iter_mut().enumerate() {
            *l = self.derivative(k, t);
        }
        ReferenceSample {
            lower,
            top: self.derivative(N, t),
        }
    }
}

/// The sine `r(t) = A sin(ω t + φ)`, with
/// `r⁽ᵏ⁾(t) = A ωᵏ sin(ω t + φ + k π/2)`: one `sin` and one `cos` per
/// sample, the derivatives cycling through `(s, c, −s, −c)`.
///
/// ```
/// use ptc_core::plant::{Reference, SineReference};
/// let r = SineReference::new(2.0, 3.0, 0.0)?;
/// let s = Reference::<f64, 2>::sample(&r, 0.0);
/// assert_eq!((s.lower[0], s.lower[1], s.top), (0.0, 6.0, 0.0)); // 0, Aω, 0
/// # Ok::<(), ptc_core::plant::PlantError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineReference<T: Real> {
    amplitude: T,
    omega: T,
    phase: T,
}

impl<T: Real> SineReference<T> {
    /// `A sin(ω t + φ)`: `amplitude`, `omega` (rad per unit time) and `phase`
    /// (rad), all finite.
    pub fn new(amplitude: T, omega: T, phase: T) -> Result<Self, PlantError> {
        if !amplitude.finite() {
            return Err(PlantError::NonFinite { name: "amplitude" });
        }
        if !omega.finite() {
            return Err(PlantError::NonFinite { name: "omega" });
        }
        if !phase.finite() {
            return Err(PlantError::NonFinite { name: "phase" });
        }
        Ok(Self {
            amplitude,
            omega,
            phase,
        })
    }

    /// `(A, ω, φ)`.
    pub fn parameters(&self) -> (T, T, T) {
        (self.amplitude, self.omega, self.phase)
    }
}

impl<T: Real, const N: usize> Reference<T, N> for SineReference<T> {
    #[inline]
    fn sample(&self, t: T) -> ReferenceSample<T, N> {
        let theta = self.omega * t + self.phase;
        let (s, c) = (theta.sin(), theta.cos());
        let mut scale = self.amplitude;
        let mut value = |k: usize| {
            let v = match k % 4 {
                0 => s,
                1 => c,
                2 => -s,
                _ => -c,
            } * scale;
            scale *= self.omega;
            v
        };
        let mut lower = SVector::<T, N>::zeros();
        for (k, l) in lower.iter_mut().enumerate() {
            *l = value(k);
        }
        ReferenceSample {
            lower,
            top: value(N),
        }
    }
}

/// A reference from a closure `t ↦ ReferenceSample` (a spline segment, a
/// table lookup).
///
/// ```
/// use ptc_core::plant::{FnReference, Reference, ReferenceSample};
/// use nalgebra::SVector;
/// // r = t²: (t², 2t) and r'' = 2
/// let r = FnReference::new(|t: f64| ReferenceSample {
///     lower: SVector::from([t * t, 2.0 * t]),
///     top: 2.0,
/// });
/// assert_eq!(r.sample(3.0).lower[0], 9.0);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct FnReference<F> {
    f: F,
}

impl<F> FnReference<F> {
    /// Wraps `f(t) -> ReferenceSample`.
    pub fn new(f: F) -> Self {
        Self { f }
    }
}

impl<T: Real, const N: usize, F: Fn(T) -> ReferenceSample<T, N>> Reference<T, N>
    for FnReference<F>
{
    #[inline]
    fn sample(&self, t: T) -> ReferenceSample<T, N> {
        (self.f)(t)
    }
}
