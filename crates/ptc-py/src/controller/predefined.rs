//! `ptc.PredefinedTimeController`: Theorem 1's controller.

use crate::controller::batch::{control, diagnostics};
use crate::controller::build::{build, predefined};
use crate::controller::z_coordinates::z_coordinates;
use crate::fmt::fmt_f;
use crate::gain::PyTimeBaseGenerator;
use crate::laws::{extract_law, is_python_law};
use ptc_sim::dynamic::DynController;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyType};
use std::sync::Arc;

/// Theorem 1's controller: `u = kappa^n upsilon(Omega^-1 x)` in the window,
/// `post_law(x)` outside it.
#[pyclass(frozen, module = "ptc", name = "PredefinedTimeController")]
pub struct PyPredefinedTimeController {
    inner: Arc<dyn DynController>,
    gain: Py<PyTimeBaseGenerator>,
    law: Py<PyAny>,
    post_law: Py<PyAny>,
    u_max: Option<f64>,
}

impl PyPredefinedTimeController {
    /// The type-erased controller (for the simulator bindings).
    pub(crate) fn dyn_inner(&self) -> Arc<dyn DynController> {
        Arc::clone(&self.inner)
    }
    /// `true` if the law or the post-law is a Python callable.
    pub(crate) fn has_python_law(&self, py: Python<'_>) -> PyResult<bool> {
        Ok(is_python_law(self.law.bind(py))? || is_python_law(self.post_law.bind(py))?)
    }
}

#[pymethods]
impl PyPredefinedTimeController {
    #[new]
    #[pyo3(signature = (gain, law, post_law, u_max = None, n = None))]
    fn new(
        gain: &Bound<'_, PyTimeBaseGenerator>,
        law: &Bound<'_, PyAny>,
        post_law: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::u_max)] u_max: Option<f64>,
        #[pyo3(from_py_with = crate::args::name::n)] n: Option<i64>,
    ) -> PyResult<Self> {
        let w0 = extract_law(law, "law")?;
        let wl = extract_law(post_law, "post_law")?;
        let inner = build(&predefined(&gain.get().inner, w0, wl, u_max), n)?;
        Ok(Self {
            inner,
            gain: gain.clone().unbind(),
            law: law.clone().unbind(),
            post_law: post_law.clone().unbind(),
            u_max,
        })
    }

    /// The plant order `n`.
    #[getter]
    fn n(&self) -> usize {
        self.inner.n()
    }
    /// The gain.
    #[getter]
    fn gain(&self, py: Python<'_>) -> Py<PyTimeBaseGenerator> {
        self.gain.clone_ref(py)
    }
    /// The redesigned law `w_L0`.
    #[getter]
    fn law(&self, py: Python<'_>) -> Py<PyAny> {
        self.law.clone_ref(py)
    }
    /// The post-window law `w_L`.
    #[getter]
    fn post_law(&self, py: Python<'_>) -> Py<PyAny> {
        self.post_law.clone_ref(py)
    }
    /// The output limit, or `None` (unlimited: the largest float).
    #[getter]
    fn u_max(&self) -> Option<f64> {
        self.u_max
    }

    /// `(t0, t0 + Tc)`: the times where the law switches.
    #[getter]
    fn switch_times(&self, py: Python<'_>) -> (f64, f64) {
        let g = &self.gain.bind(py).get().inner;
        (g.t0(), g.t0() + g.tc())
    }

    /// A new controller, equal to this one but with the window restarted at
    /// `t0` (the class is immutable, so this one is left as it is).
    fn rearm(slf: &Bound<'_, Self>, t0: f64) -> PyResult<Self> {
        let py = slf.py();
        let s = slf.get();
        let gain = Bound::new(py, s.gain.bind(py).get().rearmed(t0)?)?;
        Self::new(
            &gain,
            s.law.bind(py),
            s.post_law.bind(py),
            s.u_max,
            i64::try_from(s.inner.n()).ok(),
        )
    }

    /// `z = Q^-1 Omega(t)^-1 x` in the window, `x` outside it.
    fn z_coordinates<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let g = &self.gain.bind(t.py()).get().inner;
        z_coordinates(g, self.inner.n(), t, x)
    }

    /// `u(t, x)`.
    fn control<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        control(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    /// `u(t, x)` with what led to it.
    fn diagnostics<'py>(
        &self,
        t: &Bound<'py, PyAny>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        diagnostics(self.inner.as_ref(), t, x, || self.has_python_law(t.py()))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let mut s = format!(
            "PredefinedTimeController(gain={}, law={}, post_law={}",
            self.gain.bind(py).repr()?,
            self.law.bind(py).repr()?,
            self.post_law.bind(py).repr()?
        );
        if let Some(u) = self.u_max {
            s.push_str(&format!(", u_max={}", fmt_f(u)));
        }
        s.push_str(&format!(", n={})", self.inner.n()));
        Ok(s)
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (
        Bound<'py, PyType>,
        (
            Py<PyTimeBaseGenerator>,
            Py<PyAny>,
            Py<PyAny>,
            Option<f64>,
            usize,
        ),
    ) {
        let s = slf.get();
        let py = slf.py();
        (
            slf.get_type(),
            (
                s.gain.clone_ref(py),
                s.law.clone_ref(py),
                s.post_law.clone_ref(py),
                s.u_max,
                s.inner.n(),
            ),
        )
    }
}
