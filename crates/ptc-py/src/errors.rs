//! Mapping ptc-core's and ptc-sim's errors, and the bindings' own argument
//! checks, to Python exceptions.

use crate::pending;
use ptc_core::Error;
use ptc_sim::closed_loop::SimError;
use ptc_sim::dynamic::{BuildError, LawError};
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::{PyErr, PyResult};

/// The order range the bindings support, in the words of
/// [`Error::UnsupportedDimension`].
pub const SUPPORTED: &str = "1 <= n <= 8";

/// A ptc-core error as `ValueError`, with the core's `Display` message.
pub fn core_err(e: Error) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A ptc-core error about a parameter the bindings call by another name
/// (`renames`: pairs `(core's name, the argument's name)`), as `ValueError`.
pub fn core_err_renamed(e: Error, renames: &[(&'static str, &'static str)]) -> PyErr {
    let rename = |name: &'static str| {
        renames
            .iter()
            .find(|(from, _)| *from == name)
            .map_or(name, |(_, to)| *to)
    };
    core_err(match e {
        Error::NonFinite { name } => Error::NonFinite { name: rename(name) },
        Error::NotPositive { name } => Error::NotPositive { name: rename(name) },
        Error::OutOfRange { name, range } => Error::OutOfRange {
            name: rename(name),
            range,
        },
        e => e,
    })
}

/// `v` if it is finite and `> 0`, else a `ValueError` naming argument `name`.
pub fn positive(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(value_err(
            name,
            format!("must be finite and > 0, got {}", ptc_sim::readable::num(v)),
        ))
    }
}

/// ptc-core's `UnsupportedDimension` error for an order outside `1..=8`.
pub fn unsupported(n: usize) -> PyErr {
    core_err(Error::UnsupportedDimension {
        n,
        supported: SUPPORTED,
    })
}

/// A law that could not be built, as `ValueError`: ptc-core's message for
/// a rejected parameter or order, else a message about the argument `name`.
pub fn law_err(name: &str, e: LawError) -> PyErr {
    match e {
        LawError::Core(e) => core_err(e),
        e => value_err(name, e),
    }
}

/// A controller that could not be built, as `ValueError`, in the words of
/// the bindings' arguments: `law`, `post_law`, `n`.
pub fn build_err(e: BuildError) -> PyErr {
    match e {
        BuildError::Law { part, error } => law_err(part.name(), error),
        BuildError::Core { error, .. } => core_err(error),
        BuildError::UnsupportedOrder(n) => unsupported(n),
        BuildError::OrderMismatch {
            name,
            order,
            other,
            other_order,
        } => value_err(
            name,
            format!("the law has order n = {order}, but `{other}` has n = {other_order}"),
        ),
        BuildError::OrderUnknown => value_err(
            "n",
            "the plant order cannot be inferred from Python-callable laws: pass n=",
        ),
        e => PyValueError::new_err(e.to_string()),
    }
}

/// A `ValueError` about argument `name`.
pub fn value_err(name: &str, msg: impl core::fmt::Display) -> PyErr {
    PyValueError::new_err(format!("argument `{name}`: {msg}"))
}

/// A `TypeError` about argument `name`.
pub fn type_err(name: &str, msg: impl core::fmt::Display) -> PyErr {
    PyTypeError::new_err(format!("argument `{name}`: {msg}"))
}

/// A simulator error as a Python exception: a parked exception of a Python
/// callable first, then `ValueError` for invalid input, `RuntimeError` for an
/// integrator failure.
pub fn sim_err(e: SimError) -> PyErr {
    if let Some(p) = pending::take() {
        return p;
    }
    match e {
        SimError::InvalidInput(m) => PyValueError::new_err(m),
        e @ SimError::Integrator { .. } => PyRuntimeError::new_err(e.to_string()),
        // Only `_simulate` cancels a run, on a pending signal.
        e @ SimError::Cancelled { .. } => PyKeyboardInterrupt::new_err(e.to_string()),
    }
}
