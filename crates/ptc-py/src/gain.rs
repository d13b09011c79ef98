//! `ptc.TimeBaseGenerator`: the gain `kappa(t)` and the time scaling.

use crate::arrays::{map_real, real, Real};
use crate::errors::core_err;
use crate::fmt::{fmt_f, fmt_opt};
use numpy::ndarray::ArrayD;
use ptc_core::TimeBaseGenerator;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyType};

/// The time-base generator: the gain ``kappa(t)`` and the time scaling ``tau = phi(t)``.
///
/// ``kappa(t) = eta / (alpha (Tc - eta (t - t0)))`` on the window
/// ``[t0, t0 + Tc)``, 1 outside it, saturated at ``kappa_max``
/// (docs/method.md §2). The time methods take a scalar (giving a float) or an
/// array of any shape (giving an array of that shape).
///
/// Parameters
/// ----------
/// tc : float
///     ``Tc > 0``, the predefined upper bound of the settling time.
/// alpha : float
///     ``alpha > 0``, the rate of the time scaling.
/// eta : float
///     ``0 < eta <= 1``; ``eta = 1 - exp(-alpha T_f)`` makes a law of
///     settling bound ``T_f`` settle before ``t0 + Tc``.
/// t0 : float, default 0.0
///     The time the window opens.
/// kappa_max : float, optional
///     The saturation level of ``kappa`` (default: the gain at
///     ``Tc - t = Tc * machine epsilon``; never inf).
///
/// Raises
/// ------
/// ValueError
///     If a parameter is out of its range or not finite (ptc-core's
///     message names it).
///
/// Examples
/// --------
/// >>> import ptc
/// >>> g = ptc.TimeBaseGenerator(tc=1.0, alpha=2.0, eta=0.5)
/// >>> g.kappa(0.0)
/// 0.25
/// >>> g.phase([-1.0, 0.5, 2.0]).tolist()
/// ['before', 'window', 'after']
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

    /// ``Tc``, the predefined upper bound of the settling time.
    #[getter]
    fn tc(&self) -> f64 {
        self.inner.tc()
    }
    /// ``alpha``, the rate of the time scaling.
    #[getter]
    fn alpha(&self) -> f64 {
        self.inner.alpha()
    }
    /// ``eta``, with ``0 < eta <= 1``.
    #[getter]
    fn eta(&self) -> f64 {
        self.inner.eta()
    }
    /// The start time ``t0`` of the window.
    #[getter]
    fn t0(&self) -> f64 {
        self.inner.t0()
    }
    /// The saturation level of ``kappa``.
    #[getter]
    fn kappa_max(&self) -> f64 {
        self.inner.kappa_max()
    }
    /// The gain bound ``eta / (alpha Tc (1 - eta))`` (Corollary 2), ``None`` when ``eta = 1``.
    #[getter]
    fn bound(&self) -> Option<f64> {
        self.inner.bound()
    }

    /// Evaluate the gain ``kappa(t)``.
    ///
    /// ``kappa(t) = eta / (alpha (Tc - eta (t - t0)))`` on ``[t0, t0 + Tc)``, 1
    /// outside it, saturated at ``kappa_max``.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     The time(s).
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     ``kappa(t)``, a float for a scalar ``t``, else an array of ``t``'s shape.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``t`` is not real (complex, string or object data), naming ``t``.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
    /// >>> g.kappa([0.0, 5.0]).tolist()
    /// [0.25, 1.0]
    fn kappa<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.kappa(v))
    }
    /// Evaluate the gain's derivative ``kappa'(t) = alpha kappa(t)^2``.
    ///
    /// It is 0 outside the window and where ``kappa`` is saturated.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     The time(s).
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     ``kappa'(t)``, a float for a scalar ``t``, else an array of ``t``'s shape.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``t`` is not real, naming ``t``.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ptc.TimeBaseGenerator(1.0, 2.0, 0.5).kappa_dot(0.0)
    /// 0.125
    fn kappa_dot<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.kappa_dot(v))
    }
    /// Evaluate the time scaling ``tau = phi(t)``.
    ///
    /// ``tau = -(1/alpha) ln(1 - eta (t - t0)/Tc)`` on the window; 0 before it,
    /// its end value ``-(1/alpha) ln(1 - eta)`` after it.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     The time(s).
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     ``tau``, a float for a scalar ``t``, else an array of ``t``'s shape.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``t`` is not real, naming ``t``.
    ///
    /// Examples
    /// --------
    /// >>> import math, ptc
    /// >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
    /// >>> math.isclose(g.tau(1.0), -math.log(0.5) / 2.0)
    /// True
    fn tau<'py>(&self, t: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(t, "t", |v| self.inner.tau(v))
    }
    /// Evaluate the inverse time scaling ``t = phi^-1(tau)``.
    ///
    /// ``t = (Tc/eta)(1 - exp(-alpha tau)) + t0``.
    ///
    /// Parameters
    /// ----------
    /// tau : float or array_like
    ///     The scaled time(s).
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     ``t``, a float for a scalar ``tau``, else an array of ``tau``'s shape.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``tau`` is not real, naming ``tau``.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> g = ptc.TimeBaseGenerator(1.0, 2.0, 0.5)
    /// >>> round(g.t_of_tau(g.tau(0.3)), 12)
    /// 0.3
    fn t_of_tau<'py>(&self, tau: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        map_real(tau, "tau", |v| self.inner.t_of_tau(v))
    }
    /// Tell where ``t`` lies relative to the window.
    ///
    /// Parameters
    /// ----------
    /// t : float or array_like
    ///     The time(s).
    ///
    /// Returns
    /// -------
    /// str or numpy.ndarray
    ///     ``"before"`` (``t < t0``), ``"window"`` (``t0 <= t < t0 + Tc``) or
    ///     ``"after"`` (also for NaN): a str for a scalar ``t``, else an array of
    ///     strings of ``t``'s shape.
    ///
    /// Raises
    /// ------
    /// TypeError
    ///     If ``t`` is not real, naming ``t``.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ptc.TimeBaseGenerator(1.0, 2.0, 0.5, t0=3.0).phase(3.5)
    /// 'window'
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
