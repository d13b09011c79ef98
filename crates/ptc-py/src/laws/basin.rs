//! `ptc.BasinLaw`: the Basin et al. homogeneous fixed-time law.

use crate::arrays::vector;
use crate::fmt::{fmt_f, fmt_list, fmt_opt};
use crate::laws::builtin::BuiltinLaw;
use crate::laws::law_class::LawClass;
use numpy::{IntoPyArray, PyArray1};
use ptc_sim::dynamic::{LawSource, LawSpec};
use pyo3::prelude::*;
use pyo3::types::PyType;

/// The Basin et al. homogeneous fixed-time law, time-scaled by ``rho`` (Corollary 4).
///
/// ``g_i(s) = sig(s, (n - n eps1)/(n - (i-1) eps1)) + sig(s, (n + n eps2)/(n + (i-1) eps2))``,
/// ``w(z) = rho^n (-k_n g_1(z_1) - ... - k_1 g_n(rho^-(n-1) z_n))``
/// (docs/method.md §5, typo T2 corrected). Called as ``law(x, kappa=1.0)``:
/// ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an array of shape ``(m,)``.
///
/// Parameters
/// ----------
/// k : array_like
///     The gains ``(k_1, ..., k_n)``, Hurwitz as for :class:`LinearLaw`.
/// eps1 : float
///     ``0 < eps1 < 1``.
/// eps2 : float
///     ``eps2 > 0``.
/// rho : float, default 1.0
///     ``rho > 0``, the time scaling of the law.
/// t_bbf : float, optional
///     The unscaled law's UBST ``T_BBF``, giving ``settling_bound = t_bbf / rho``.
///
/// Raises
/// ------
/// ValueError
///     If a parameter is out of its range (ptc-core's message names it).
/// TypeError
///     If ``k`` is not a 1-d sequence of real numbers, naming ``k``.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> law = ptc.BasinLaw([3.0, 3.0, 1.0], 3 / 22, 3 / 18, rho=2.0, t_bbf=578.38)
/// >>> law.settling_bound
/// 289.19
/// >>> law([0.0, 0.0, 0.0])
/// 0.0
#[pyclass(frozen, module = "ptc", name = "BasinLaw")]
pub struct PyBasinLaw {
    k: Vec<f64>,
    eps1: f64,
    eps2: f64,
    rho: f64,
    t_bbf: Option<f64>,
    law: BuiltinLaw,
}

impl LawClass for PyBasinLaw {
    fn law_source(&self) -> LawSource {
        self.law.source()
    }
}

#[pymethods]
impl PyBasinLaw {
    #[new]
    #[pyo3(signature = (k, eps1, eps2, rho = 1.0, t_bbf = None))]
    fn new(
        k: &Bound<'_, PyAny>,
        #[pyo3(from_py_with = crate::args::name::eps1)] eps1: f64,
        #[pyo3(from_py_with = crate::args::name::eps2)] eps2: f64,
        #[pyo3(from_py_with = crate::args::name::rho)] rho: f64,
        #[pyo3(from_py_with = crate::args::name::t_bbf)] t_bbf: Option<f64>,
    ) -> PyResult<Self> {
        let k = vector(k, "k")?;
        let law = BuiltinLaw::new(LawSpec::Basin {
            k: k.clone(),
            eps1,
            eps2,
            rho,
            t_bbf,
        })?;
        Ok(Self {
            k,
            eps1,
            eps2,
            rho,
            t_bbf,
            law,
        })
    }

    /// The gains ``(k_1, ..., k_n)``.
    #[getter]
    fn k<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.k.clone().into_pyarray(py)
    }
    /// The exponent parameter ``eps1``, ``0 < eps1 < 1``.
    #[getter]
    fn eps1(&self) -> f64 {
        self.eps1
    }
    /// The exponent parameter ``eps2 > 0``.
    #[getter]
    fn eps2(&self) -> f64 {
        self.eps2
    }
    /// The time scaling ``rho > 0``.
    #[getter]
    fn rho(&self) -> f64 {
        self.rho
    }
    /// ``T_BBF``, the unscaled law's UBST, or ``None`` when not given.
    #[getter]
    fn t_bbf(&self) -> Option<f64> {
        self.t_bbf
    }
    /// The order ``n``.
    #[getter]
    fn n(&self) -> usize {
        self.k.len()
    }
    /// The settling bound ``T_BBF / rho``, or ``None`` without ``t_bbf``.
    #[getter]
    fn settling_bound(&self) -> Option<f64> {
        self.t_bbf.map(|t| t / self.rho)
    }

    #[pyo3(signature = (x, kappa = 1.0))]
    fn __call__<'py>(&self, x: &Bound<'py, PyAny>, kappa: f64) -> PyResult<Bound<'py, PyAny>> {
        self.law.call(x, kappa)
    }

    fn __repr__(&self) -> String {
        format!(
            "BasinLaw(k={}, eps1={}, eps2={}, rho={}, t_bbf={})",
            fmt_list(&self.k),
            fmt_f(self.eps1),
            fmt_f(self.eps2),
            fmt_f(self.rho),
            fmt_opt(self.t_bbf)
        )
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, PyType>, (Vec<f64>, f64, f64, f64, Option<f64>)) {
        let s = slf.get();
        (
            slf.get_type(),
            (s.k.clone(), s.eps1, s.eps2, s.rho, s.t_bbf),
        )
    }
}
