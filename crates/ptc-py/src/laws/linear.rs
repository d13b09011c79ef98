//! `ptc.LinearLaw`: linear state feedback.

use crate::arrays::vector;
use crate::fmt::fmt_list;
use crate::laws::builtin::BuiltinLaw;
use crate::laws::law_class::LawClass;
use numpy::{IntoPyArray, PyArray1};
use ptc_sim::dynamic::{LawSource, LawSpec};
use pyo3::prelude::*;
use pyo3::types::PyType;

/// Linear state feedback ``w(z) = -k_n z_1 - ... - k_1 z_n``.
///
/// The order is ``n = len(k)``, from 1 to ``N_MAX``; it settles
/// asymptotically, so a redesigned controller with it needs ``eta = 1``.
/// Called as ``law(x, kappa=1.0)``: ``x`` of shape ``(n,)`` gives a float,
/// ``(m, n)`` an array of shape ``(m,)``.
///
/// Parameters
/// ----------
/// k : array_like
///     The gains ``(k_1, ..., k_n)``: ``s^n + k_1 s^(n-1) + ... + k_n`` must
///     be Hurwitz.
///
/// Raises
/// ------
/// ValueError
///     If the polynomial is not Hurwitz or ``n`` is out of range.
/// TypeError
///     If ``k`` is not a 1-d sequence of real numbers, naming ``k``.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> law = ptc.LinearLaw([6.0, 11.0, 6.0])
/// >>> law([1.0, 0.0, 0.0])
/// -6.0
/// >>> law.n
/// 3
#[pyclass(frozen, module = "ptc", name = "LinearLaw")]
pub struct PyLinearLaw {
    k: Vec<f64>,
    law: BuiltinLaw,
}

impl LawClass for PyLinearLaw {
    fn law_source(&self) -> LawSource {
        self.law.source()
    }
}

#[pymethods]
impl PyLinearLaw {
    #[new]
    #[pyo3(signature = (k))]
    fn new(k: &Bound<'_, PyAny>) -> PyResult<Self> {
        let k = vector(k, "k")?;
        let law = BuiltinLaw::new(LawSpec::Linear { k: k.clone() })?;
        Ok(Self { k, law })
    }

    /// The gains ``(k_1, ..., k_n)``.
    #[getter]
    fn k<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.k.clone().into_pyarray(py)
    }

    /// The order ``n``.
    #[getter]
    fn n(&self) -> usize {
        self.k.len()
    }

    /// ``None``: the linear law settles asymptotically.
    #[getter]
    fn settling_bound(&self) -> Option<f64> {
        None
    }

    #[pyo3(signature = (x, kappa = 1.0))]
    fn __call__<'py>(&self, x: &Bound<'py, PyAny>, kappa: f64) -> PyResult<Bound<'py, PyAny>> {
        self.law.call(x, kappa)
    }

    fn __repr__(&self) -> String {
        format!("LinearLaw(k={})", fmt_list(&self.k))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> (Bound<'py, PyType>, (Vec<f64>,)) {
        (slf.get_type(), (slf.get().k.clone(),))
    }
}
