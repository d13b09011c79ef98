//! `ptc._ptc.Reference`: what a tracking run follows, validated at
//! construction.

use super::plant_class::plant_err;
use super::user_calls::PyReferenceFn;
use crate::errors::type_err;
use ptc_sim::dynamic::{BuiltReference, ReferenceSpec};
use pyo3::prelude::*;
use std::sync::Arc;

/// A reference `r(t)` with its derivatives: what `ptc.references` builds.
#[pyclass(frozen, module = "ptc._ptc", name = "Reference")]
pub struct PyReference {
    /// The validated reference.
    pub built: BuiltReference,
}

#[pymethods]
impl PyReference {
    /// `r = amplitude sin(omega t + phase)`.
    #[staticmethod]
    #[pyo3(signature = (amplitude, omega, phase=0.0))]
    fn sine(
        #[pyo3(from_py_with = crate::args::name::amplitude)] amplitude: f64,
        #[pyo3(from_py_with = crate::args::name::omega)] omega: f64,
        #[pyo3(from_py_with = crate::args::name::phase)] phase: f64,
    ) -> PyResult<Self> {
        let spec = ReferenceSpec::Sine {
            amplitude,
            omega,
            phase,
        };
        Ok(Self {
            built: spec.build().map_err(plant_err)?,
        })
    }

    /// `r = sum_j coeffs[j] (t - t0)^j`.
    #[staticmethod]
    #[pyo3(signature = (coeffs, t0=0.0))]
    fn polynomial(
        #[pyo3(from_py_with = crate::args::name::coeffs)] coeffs: Vec<f64>,
        #[pyo3(from_py_with = crate::args::name::t0)] t0: f64,
    ) -> PyResult<Self> {
        let spec = ReferenceSpec::Polynomial { coeffs, t0 };
        Ok(Self {
            built: spec.build().map_err(plant_err)?,
        })
    }

    /// A Python callable `r(t) -> [r, r', ..., r^(n)]`.
    #[staticmethod]
    fn callable(func: &Bound<'_, PyAny>) -> PyResult<Self> {
        if !func.is_callable() {
            return Err(type_err(
                "reference",
                "must be a callable r(t) -> [r, r', ..., r^(n)]",
            ));
        }
        Ok(Self {
            built: BuiltReference::User(Arc::new(PyReferenceFn {
                func: func.clone().unbind(),
            })),
        })
    }

    /// One reference per chain of a plant with several.
    #[staticmethod]
    fn per_chain(chains: Vec<PyRef<'_, PyReference>>) -> Self {
        Self {
            built: BuiltReference::PerChain(chains.iter().map(|r| r.built.clone()).collect()),
        }
    }

    fn __repr__(&self) -> String {
        format!("<ptc._ptc.Reference {:?}>", self.built)
    }
}
