//! `ptc.PythonLaw`: a user law, a Python callable `func(z, kappa)`.

use crate::arrays::{floats_out, States};
use crate::errors::{core_err_renamed, type_err};
use crate::fmt::fmt_opt;
use crate::laws::law_class::LawClass;
use crate::order::check_order;
use crate::pending;
use crate::py_fn_law::PyFnLaw;
use ptc_core::nalgebra::SVector;
use ptc_core::FnLaw;
use ptc_sim::dynamic::{LawSource, SliceLaw};
use pyo3::prelude::*;
use pyo3::types::PyType;
use std::sync::Arc;

/// A user law: a Python callable ``func(z, kappa) -> float``.
///
/// ``z`` is a float64 array of shape ``(n,)``. Slow (one Python call and one
/// array per evaluation): for prototyping. An exception raised by ``func``
/// propagates unchanged out of the call that evaluated the law. A plain
/// callable passed as a law is wrapped as ``PythonLaw(func)``. Called as
/// ``law(x, kappa=1.0)``: ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an
/// array of shape ``(m,)``.
///
/// Parameters
/// ----------
/// func : callable
///     ``func(z, kappa) -> float``.
/// settling_bound : float, optional
///     The declared uniform settling bound ``T_f`` (in ``tau``); without it a
///     redesigned controller needs ``eta = 1``.
/// n : int, optional
///     The declared order (``None``: any order).
///
/// Raises
/// ------
/// TypeError
///     If ``func`` is not callable, naming ``func``.
/// ValueError
///     If ``settling_bound`` is not positive and finite, or ``n`` is out of
///     range.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> law = ptc.PythonLaw(lambda z, kappa: -3.0 * float(z.sum()), n=2)
/// >>> law([1.0, 1.0])
/// -6.0
#[pyclass(frozen, module = "ptc", name = "PythonLaw")]
pub struct PyPythonLaw {
    func: Py<PyAny>,
    settling_bound: Option<f64>,
    n: Option<usize>,
    law: Arc<PyFnLaw>,
}

impl LawClass for PyPythonLaw {
    fn law_source(&self) -> LawSource {
        LawSource::Slice(Arc::clone(&self.law) as Arc<dyn SliceLaw>)
    }
}

#[pymethods]
impl PyPythonLaw {
    #[new]
    #[pyo3(signature = (func, settling_bound = None, n = None))]
    fn new(
        func: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::settling_bound)] settling_bound: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::n)] n: Option<i64>,
    ) -> PyResult<Self> {
        if !func.is_callable() {
            return Err(type_err("func", "expected a callable f(z, kappa) -> float"));
        }
        if let Some(t) = settling_bound {
            // The core's check (and message) for a declared settling bound.
            FnLaw::<_, f64>::new(|_: &SVector<f64, 1>, _: f64| 0.0)
                .with_settling_bound(t)
                .map_err(|e| core_err_renamed(e, &[("t_f", "settling_bound")]))?;
        }
        let n = n.map(check_order).transpose()?;
        let law = Arc::new(PyFnLaw::new(func, settling_bound, n));
        Ok(Self {
            func: func.clone().unbind(),
            settling_bound,
            n,
            law,
        })
    }

    /// The callable ``func(z, kappa)``.
    #[getter]
    fn func(&self, py: Python<'_>) -> Py<PyAny> {
        self.func.clone_ref(py)
    }
    /// The declared settling bound ``T_f`` (in tau), or ``None``.
    #[getter]
    fn settling_bound(&self) -> Option<f64> {
        self.settling_bound
    }
    /// The declared order, or ``None`` (any order).
    #[getter]
    fn n(&self) -> Option<usize> {
        self.n
    }

    #[pyo3(signature = (x, kappa = 1.0))]
    fn __call__<'py>(&self, x: &Bound<'py, PyAny>, kappa: f64) -> PyResult<Bound<'py, PyAny>> {
        let states = States::parse(x, "x", self.n)?;
        let view = states.view()?;
        let mut out = Vec::with_capacity(view.nrows());
        let _ = pending::take();
        for row in view.rows() {
            let z: Vec<f64> = row.iter().copied().collect();
            out.push(self.law.eval(&z, kappa));
            if pending::is_set() {
                break;
            }
        }
        let out = pending::check(out)?;
        Ok(floats_out(x.py(), out, states.single))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let f = self.func.bind(py).repr()?.to_string();
        let n = self
            .n
            .map(|n| n.to_string())
            .unwrap_or_else(|| "None".to_string());
        Ok(format!(
            "PythonLaw({f}, settling_bound={}, n={n})",
            fmt_opt(self.settling_bound)
        ))
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, PyType>, (Py<PyAny>, Option<f64>, Option<usize>)) {
        let s = slf.get();
        (
            slf.get_type(),
            (s.func.clone_ref(slf.py()), s.settling_bound, s.n),
        )
    }
}
