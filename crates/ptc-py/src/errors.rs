//! Mapping ptc-core's [`Error`] and the bindings' own argument checks to
//! Python exceptions.

use ptc_core::Error;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::PyErr;

/// The order range the bindings support, in the words of
/// [`Error::UnsupportedDimension`].
pub const SUPPORTED: &str = "1 <= n <= 8";

/// A ptc-core error as `ValueError`, with the core's `Display` message.
pub fn core_err(e: Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// ptc-core's `UnsupportedDimension` error for an order outside `1..=8`.
pub fn unsupported(n: usize) -> PyErr {
    core_err(Error::UnsupportedDimension {
        n,
        supported: SUPPORTED,
    })
}

/// A `ValueError` about argument `name`.
pub fn value_err(name: &str, msg: impl core::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("argument `{name}`: {msg}"))
}

/// A `TypeError` about argument `name`.
pub fn type_err(name: &str, msg: impl core::fmt::Display) -> PyErr {
    PyTypeError::new_err(format!("argument `{name}`: {msg}"))
}

/// An order `n` given as a Python int, checked to lie in `1..=8`.
pub fn check_order(n: i64) -> Result<usize, PyErr> {
    match usize::try_from(n) {
        Ok(u) if (1..=crate::dispatch::N_MAX).contains(&u) => Ok(u),
        Ok(u) => Err(unsupported(u)),
        Err(_) => Err(value_err(
            "n",
            format!("the plant order must be >= 1, got {n}"),
        )),
    }
}
