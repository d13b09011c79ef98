//! `ptc._ptc.Reference`: what a tracking run follows, validated at
//! construction.

use super::plant_errors::plant_err;
use super::user_calls::PyReferenceFn;
use crate::errors::type_err;
use ptc_sim::dynamic::{BuiltReference, ReferenceSpec};
use pyo3::prelude::*;
use std::sync::Arc;

/// A reference ``r(t)`` with its derivatives: what :mod:`ptc.references` builds.
///
/// Examples
/// --------
/// >>> from ptc import _ptc
/// >>> type(_ptc.Reference.polynomial([1.0])).__name__
/// 'Reference'
#[pyclass(frozen, module = "ptc._ptc", name = "Reference")]
pub struct PyReference {
    /// The validated reference.
    pub built: BuiltReference,
}

#[pymethods]
impl PyReference {
    /// Build the reference ``r = amplitude sin(omega t + phase)``.
    ///
    /// Parameters
    /// ----------
    /// amplitude : float
    ///     The amplitude.
    /// omega : float
    ///     The angular frequency.
    /// phase : float, default 0.0
    ///     The phase.
    ///
    /// Returns
    /// -------
    /// Reference
    ///     The reference.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a parameter is not finite, naming it.
    ///
    /// Examples
    /// --------
    /// >>> from ptc.references import Reference
    /// >>> type(Reference.sine(1.0, 2.0)).__name__
    /// 'Reference'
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

    /// Build the reference ``r = sum_j coeffs[j] (t - t0)^j``.
    ///
    /// Parameters
    /// ----------
    /// coeffs : sequence of float
    ///     The coefficients, constant term first.
    /// t0 : float, default 0.0
    ///     The time origin.
    ///
    /// Returns
    /// -------
    /// Reference
    ///     The reference.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a coefficient is not finite or there is none.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> from ptc.references import Reference
    /// >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
    /// ...                  reference=Reference.polynomial([1.0]))
    /// >>> round(float(r.x[-1, 0]), 6)
    /// 1.0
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

    /// Wrap a Python callable ``r(t) -> [r, r', ..., r^(n)]`` as a reference.
    ///
    /// Parameters
    /// ----------
    /// func : callable
    ///     ``func(t)`` giving ``r`` and its first ``n`` derivatives.
    ///
    /// Returns
    /// -------
    /// Reference
    ///     The reference.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``func`` is not callable, naming ``reference``.
    ///
    /// Examples
    /// --------
    /// >>> from ptc.references import Reference
    /// >>> type(Reference.callable(lambda t: [0.0, 0.0, 0.0])).__name__
    /// 'Reference'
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

    /// Combine one reference per chain of a plant with several.
    ///
    /// Parameters
    /// ----------
    /// chains : sequence of Reference
    ///     One reference per chain.
    ///
    /// Returns
    /// -------
    /// Reference
    ///     The combined reference.
    ///
    /// Examples
    /// --------
    /// >>> from ptc.references import Reference
    /// >>> one = Reference.polynomial([0.5])
    /// >>> type(Reference.per_chain([one, one])).__name__
    /// 'Reference'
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
