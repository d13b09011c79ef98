//! `ptc.AutonomousController`: `u = law(x)` with `kappa = 1`.

use crate::controller::batch::{control, diagnostics};
use crate::controller::build::{autonomous, build};
use crate::fmt::fmt_f;
use crate::laws::{extract_law, is_python_law};
use ptc_sim::dynamic::DynController;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use std::sync::Arc;

/// The autonomous controller ``u = law(x)`` (``kappa = 1``), as in the paper's comparisons.
///
/// Parameters
/// ----------
/// law : LinearLaw, BasinLaw, AldanaLopezLaw, BuiltinLaw, PythonLaw or callable
///     The law.
/// u_max : float, optional
///     The output limit: ``u`` is clamped to ``[-u_max, u_max]``.
/// n : int, optional
///     The plant order, needed only for a Python callable of undeclared order.
///
/// Raises
/// ------
/// ValueError
///     If the order cannot be inferred (naming ``n``) or is out of range.
/// TypeError
///     If ``law`` is not a law or a callable, naming ``law``.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> ctrl = ptc.AutonomousController(ptc.LinearLaw([6.0, 11.0, 6.0]), u_max=5.0)
/// >>> ctrl.control(0.0, [1.0, 0.0, 0.0])
/// -5.0
#[pyclass(frozen, module = "ptc", name = "AutonomousController")]
pub struct PyAutonomousController {
    inner: Arc<dyn DynController>,
    law: Py<PyAny>,
    u_max: Option<f64>,
}

impl PyAutonomousController {
    /// The type-erased controller (for the simulator bindings).
    pub(crate) fn dyn_inner(&self) -> Arc<dyn DynController> {
        Arc::clone(&self.inner)
    }
    /// `true` if the law is a Python callable.
    pub(crate) fn has_python_law(&self, py: Python<'_>) -> PyResult<bool> {
        is_python_law(self.law.bind(py))
    }
}

#[pymethods]
impl PyAutonomousController {
    #[new]
    #[pyo3(signature = (law, u_max = None, n = None))]
    fn new(
        law: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::u_max)] u_max: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::n)] n: Option<i64>,
    ) -> PyResult<Self> {
        let w = extract_law(law, "law")?;
        let inner = build(&autonomous(w, u_max), n)?;
        Ok(Self {
            inner,
            law: law.clone().unbind(),
            u_max,
        })
    }

    /// The plant order ``n``.
    #[getter]
    fn n(&self) -> usize {
        self.inner.n()
    }
    /// The law.
    #[getter]
    fn law(&self, py: Python<'_>) -> Py<PyAny> {
        self.law.clone_ref(py)
    }
    /// The output limit, or ``None`` (unlimited).
    #[getter]
    fn u_max(&self) -> Option<f64> {
        self.u_max
    }

    /// Compute the control ``u(t, x) = law(x)``.
    ///
    /// ``t`` only sets the output's shape.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     A time, or times of shape ``(m,)``.
    /// x : array_like
    ///     A state of shape ``(n,)``, or states of shape ``(m, n)``.
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     A float for one ``t`` and one ``x``, else an array of shape ``(m,)``.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a shape does not fit, naming ``t`` or ``x``.
    /// TypeError
    ///     If ``t`` or ``x`` is not real, naming it.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ptc.examples.linear_autonomous().control(0.0, [0.0, 0.0, 1.0])
    /// -21.0
    fn control<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        control(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    /// Compute ``u(t, x)`` with what led to it, as :meth:`PredefinedTimeController.diagnostics`.
    ///
    /// The phase is always ``"after"`` and ``kappa = 1``.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     A time, or times of shape ``(m,)``.
    /// x : array_like
    ///     A state of shape ``(n,)``, or states of shape ``(m, n)``.
    ///
    /// Returns
    /// -------
    /// dict
    ///     The keys of :meth:`PredefinedTimeController.diagnostics`.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If a shape does not fit, naming ``t`` or ``x``.
    /// TypeError
    ///     If ``t`` or ``x`` is not real, naming it.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> d = ptc.examples.linear_autonomous().diagnostics(0.0, [1.0, 0.0, 0.0])
    /// >>> d["u"], d["phase"], d["kappa"]
    /// (-257.25, 'after', 1.0)
    fn diagnostics<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        diagnostics(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let mut s = format!("AutonomousController(law={}", self.law.bind(py).repr()?);
        if let Some(u) = self.u_max {
            s.push_str(&format!(", u_max={}", fmt_f(u)));
        }
        s.push_str(&format!(", n={})", self.inner.n()));
        Ok(s)
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, PyType>, (Py<PyAny>, Option<f64>, usize)) {
        let s = slf.get();
        (
            slf.get_type(),
            (s.law.clone_ref(slf.py()), s.u_max, s.inner.n()),
        )
    }
}
