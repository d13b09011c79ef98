//! A plant's errors as Python exceptions: rejected at construction
//! ([`plant_err`]) or met during a run (`run_err`).

use super::user_calls::user_exception;
use crate::errors::{sim_err, value_err};
use crate::pending;
use ptc_sim::plant::{PlantError, PlantRunError};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// A plant rejected at construction as `ValueError`, naming the argument.
pub fn plant_err(e: PlantError) -> PyErr {
    match e {
        PlantError::DimensionMismatch {
            what,
            have,
            expected,
        } => value_err(what, format!("has {have} values but {expected} are needed")),
        PlantError::Parameter { name, value, must } => {
            value_err(name, format!("= {value} must be {must}"))
        }
        PlantError::Core(c) => PyValueError::new_err(c.to_string()),
        other => PyValueError::new_err(other.to_string()),
    }
}

/// A plant run's failure as a Python exception: the user callable's own
/// exception unchanged; `ValueError` for dimensions and parameters;
/// `RuntimeError` for a condition met during the run (`|g| < g_min`, a
/// singular decoupling matrix, a non-finite reference).
pub(crate) fn run_err(py: Python<'_>, e: PlantRunError) -> PyErr {
    if let Some(p) = pending::take() {
        return p;
    }
    match e {
        PlantRunError::Sim(e) => sim_err(e),
        PlantRunError::User(u) => {
            user_exception(py, &u).unwrap_or_else(|| PyRuntimeError::new_err(u.to_string()))
        }
        PlantRunError::Plant(
            e @ (PlantError::GainBelowMin { .. }
            | PlantError::SingularDecoupling { .. }
            | PlantError::IllConditionedDecoupling { .. }
            | PlantError::NonFiniteReference { .. }),
        ) => PyRuntimeError::new_err(e.to_string()),
        PlantRunError::Plant(e) => plant_err(e),
    }
}
