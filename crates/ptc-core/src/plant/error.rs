//! [`PlantError`]: what a plant or reference constructor rejects, and why.

use core::fmt;

/// A plant, feedback or reference parameter that a constructor rejected.
///
/// `Copy`, names the offending parameter; the per-sample calls of the
/// [`plant`](crate::plant) module cannot fail.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PlantError {
    /// A parameter is NaN or infinite.
    NonFinite {
        /// The parameter's name (`"a"`, `"b"`, `"g_min"`, `"coeffs"`, ...).
        name: &'static str,
    },
    /// A parameter that must be `> 0` is not.
    NotPositive {
        /// The parameter's name.
        name: &'static str,
    },
    /// A parameter lies outside its admissible range.
    OutOfRange {
        /// The parameter's name.
        name: &'static str,
        /// The admissible range, in words.
        range: &'static str,
    },
    /// The plant order `n` is not supported.
    UnsupportedDimension {
        /// The requested order.
        n: usize,
        /// The orders supported, in words.
        supported: &'static str,
    },
    /// The pair `(A, b)` is uncontrollable, or too close to it for the
    /// transform to the chain to be trusted: the 1-norm condition number of
    /// the column-scaled controllability matrix `[b, Ab, …, Aⁿ⁻¹b]`
    /// exceeds `max` (`∞` when it is singular in the arithmetic).
    Uncontrollable {
        /// The condition number found (`∞` if singular).
        condition: f64,
        /// The threshold it had to stay below.
        max: f64,
    },
    /// A derived quantity (the transform `T`, `T⁻¹`, the gain `k`) is not
    /// finite in the scalar type: the plant's entries overflow it.
    NotRepresentable {
        /// Which quantity: `"transform"`, `"inverse_transform"`, `"feedback_gain"`.
        name: &'static str,
    },
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            PlantError::NonFinite { name } => write!(f, "parameter `{name}` must be finite"),
            PlantError::NotPositive { name } => write!(f, "parameter `{name}` must be > 0"),
            PlantError::OutOfRange { name, range } => {
                write!(f, "parameter `{name}` must lie in {range}")
            }
            PlantError::UnsupportedDimension { n, supported } => {
                write!(f, "plant order n = {n} is not supported (supported: {supported})")
            }
            PlantError::Uncontrollable { condition, max } => write!(
                f,
                "parameters `a`, `b`: the pair is uncontrollable or ill-conditioned \
                 (condition number of the column-scaled controllability matrix {condition:e} > {max:e})"
            ),
            PlantError::NotRepresentable { name } => write!(
                f,
                "the plant's `{name}` is not finite in the scalar type (its entries overflow)"
            ),
        }
    }
}

impl core::error::Error for PlantError {}

/// Checks that every entry of `v` is finite.
pub(crate) fn check_all_finite<T: crate::real::Real>(
    name: &'static str,
    mut v: impl Iterator<Item = T>,
) -> Result<(), PlantError> {
    if v.all(|c| c.finite()) {
        Ok(())
    } else {
        Err(PlantError::NonFinite { name })
    }
}
