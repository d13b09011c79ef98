//! `ptc.TimeBaseGenerator`: the gain `kappa(t)` and the time scaling.

use crate::arrays::{map_real, real, Real};
use crate::errors::core_err;
use crate::fmt::{fmt_f, fmt_opt};
use numpy::ndarray::ArrayD;
use ptc_core::TimeBaseGenerator;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyType};

/// The time-base generator (the gain) of docs/method.md §2.
#[pyclass(frozen, module = "ptc", name = "TimeBaseGenerator")]
pub struct PyTimeBaseGenerator {
    /// The core gain.
    pub inner: TimeBaseGenerator<f64>,
    kappa_max_given: Option<f64>,
}

impl PyTimeBaseGenerator {
    /// Builds the core gain from the Python constructor's arguments.
    pub fn build(tc: f64, alpha: f64, eta: f64, t0: f64, kappa_max: Option<f64>) -> PyResult<Self> {
        let mut g = TimeBaseGenerator::new(tc, alpha, eta)
            .and_then(|g| g.with_t0(t0))
            .map_err(core_err)?;
        if let Some(k) = kappa_max {
            g = g.with_kappa_max(k).map_err(core_err)?;
        }
        Ok(Self {
            inner: g,
            kappa_max_given: kappa_max,
        })
    }

    /// The same gain with its window restarted at `t0` (`kappa_max` as given).
    pub fn rearmed(&self, t0: f64) -> PyResult<Self> {
        let mut g = self.inner;
        g.rearm(t0).map_err(core_err)?;
        Ok(Self {
            inner: g,
            kappa_max_given: self.kappa_max_given,
        })
    }
}

#[pymethods]
impl PyTimeBaseGenerator {
    #[new]
    #[pyo3(signature = (tc, alpha, eta, t0 = 0.0, kappa_max = None))]
    fn new(
        #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
        #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
        #[pyo3(from_py_with = crate::args::name::eta)] eta: f64,
        #[pyo3(from_py_with = crate::args::name::t0)] t0: f64,
        #[pyo3(from_py_with = crate::args::name::kappa_max)] kappa_max: Option<f64>,
    ) -> PyResult<Self> {
        Self::build(tc, alpha, eta, t0, kappa_max)
    }

    /// `Tc`.
    #[getter]
    fn tc(&self) -> f64 {
        self.inner.tc()
    }
    /// `alpha`.
    #[getter]
    fn alpha(&self) -> f64 {
        self.inner.alpha()
    }
    /// `eta`.
    #[getter]
    fn eta(&self) -> f64 {
        self.inner.eta()
    }
    /// `t0`.
    #[getter]
    fn t0(&self) -> f64 {
        self.inner.t0()
    }
    /// The saturation level of `kappa`.
    #[getter]
    fn kappa_max(&self) -> f64 {
        self.inner.kappa_max()
    }
    /// `eta / (alpha Tc (1 - eta))`, or `None` if `eta = 1`.
    #[getter]
    fn bound(&self) -> Option<f64> {
        self.inner.bound()
    }

    /// `kappa(t)`.
    fn kappa<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.kappa(v))
    }
    /// `kappa'(t) = alpha kappa^2` in the window, else 0.
    fn kappa_dot<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.kappa_dot(v))
    }
    /// `tau = phi(t)`.
    fn tau<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.tau(v))
    }
    /// `t = phi^-1(tau)`.
    fn t_of_tau<'py>(&self, tau: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(tau, "tau", |v| self.inner.t_of_tau(v))
    }
    /// `"before"`, `"window"` or `"after"`.
    fn phase<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let py = t.py();
        match real(t, "t")? {
            Real::Scalar(v) => Ok(PyString::new(py, self.inner.phase(v).name()).into_any()),
            Real::Array(a) => {
                let names: ArrayD<&'static str> = a.as_array().mapv(|v| self.inner.phase(v).name());
                let shape = names.shape().to_vec();
                let list: Vec<&str> = names.iter().copied().collect();
                let np = py.import("numpy")?;
                let arr = np.call_method1("array", (list, "<U6"))?;
                let arr = arr.call_method1("reshape", (shape,))?;
                Ok(arr)
            }
        }
    }

    fn __repr__(&self) -> String {
        let g = &self.inner;
        let mut s = format!(
            "TimeBaseGenerator(tc={}, alpha={}, eta={}, t0={}",
            fmt_f(g.tc()),
            fmt_f(g.alpha()),
            fmt_f(g.eta()),
            fmt_f(g.t0())
        );
        if self.kappa_max_given.is_some() {
            s.push_str(&format!(", kappa_max={}", fmt_opt(self.kappa_max_given)));
        }
        s.push(')');
        s
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, PyType>, (f64, f64, f64, f64, Option<f64>)) {
        let s = slf.get();
        let g = &s.inner;
        (
            slf.get_type(),
            (g.tc(), g.alpha(), g.eta(), g.t0(), s.kappa_max_given),
        )
    }
}
