//! The one error type of ptc-core: what a constructor rejects, and why.
//!
//! Every constructor validates its parameters and returns `Result<_, Error>`;
//! the per-sample calls (`control`, `kappa`, ...) cannot fail. [`Error`] is
//! `Copy`, names the offending parameter, and says which condition it violates.

use core::fmt;

/// A parameter that a constructor rejected.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Error {
    /// A parameter is NaN or infinite.
    NonFinite {
        /// The parameter's name as in docs/method.md / the paper (`"tc"`, `"k[2]"`, ...).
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
        /// The admissible range, in words (`"(0, 1]"`).
        range: &'static str,
    },
    /// `s^n + k_1 s^(n-1) + ... + k_n` is not Hurwitz (some root has `Re λ >= 0`).
    NotHurwitz {
        /// Which law's gains: `"k"`.
        name: &'static str,
    },
    /// Lemma 2 fails: some root of the linear law has `|Re λ| / alpha <= n`.
    RootCondition {
        /// The required margin `alpha · n`: every root needs `Re λ < -alpha · n`.
        required: f64,
    },
    /// The Aldana-López exponents violate `k p < 1`.
    KpNotBelowOne,
    /// The Aldana-López exponents violate `k q > 1`.
    KqNotAboveOne,
    /// `eta` is too small for the law's settling bound: Theorem 1 needs
    /// `eta >= 1 - exp(-alpha T_f)` (and `eta = 1` when `T_f` is infinite,
    /// as for the linear law).
    EtaTooSmall {
        /// The least admissible `eta`, `1 - exp(-alpha T_f)`.
        required: f64,
    },
    /// The law does not support this plant order `n`.
    UnsupportedDimension {
        /// The requested order.
        n: usize,
        /// The orders the law supports, in words.
        supported: &'static str,
    },
    /// A design target cannot be met (e.g. a gain budget below `T_f / Tc`).
    Infeasible {
        /// Which target.
        name: &'static str,
        /// Why, in words.
        reason: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { name } => write!(f, "parameter `{name}` must be finite"),
            Error::NotPositive { name } => write!(f, "parameter `{name}` must be > 0"),
            Error::OutOfRange { name, range } => {
                write!(f, "parameter `{name}` must lie in {range}")
            }
            Error::NotHurwitz { name } => write!(
                f,
                "gains `{name}`: s^n + {name}_1 s^(n-1) + ... + {name}_n is not Hurwitz"
            ),
            Error::RootCondition { required } => write!(
                f,
                "gains `k`: every root must satisfy Re(lambda) < -alpha*n = -{required} (Lemma 2)"
            ),
            Error::KpNotBelowOne => write!(f, "parameters `k`, `p`: need k*p < 1"),
            Error::KqNotAboveOne => write!(f, "parameters `k`, `q`: need k*q > 1"),
            Error::EtaTooSmall { required } => write!(
                f,
                "parameter `eta` must be >= 1 - exp(-alpha*T_f) = {required} for the law's settling bound T_f"
            ),
            Error::UnsupportedDimension { n, supported } => {
                write!(f, "plant order n = {n} is not supported (supported: {supported})")
            }
            Error::Infeasible { name, reason } => write!(f, "target `{name}` is infeasible: {reason}"),
        }
    }
}

impl core::error::Error for Error {}

/// Checks that `v` is finite and `> 0`.
pub(crate) fn check_positive<T: crate::real::Real>(name: &'static str, v: T) -> Result<T, Error> {
    if !v.finite() {
        Err(Error::NonFinite { name })
    } else if v > T::zero() {
        Ok(v)
    } else {
        Err(Error::NotPositive { name })
    }
}

/// Checks that `v` is finite and `>= 0` (`OutOfRange` with `[0, inf)`).
pub(crate) fn check_nonnegative<T: crate::real::Real>(
    name: &'static str,
    v: T,
) -> Result<T, Error> {
    if !v.finite() {
        Err(Error::NonFinite { name })
    } else if v < T::zero() {
        Err(Error::OutOfRange {
            name,
            range: "[0, inf)",
        })
    } else {
        Ok(v)
    }
}

/// Checks that `v` is finite.
pub(crate) fn check_finite<T: crate::real::Real>(name: &'static str, v: T) -> Result<T, Error> {
    if v.finite() {
        Ok(v)
    } else {
        Err(Error::NonFinite { name })
    }
}
