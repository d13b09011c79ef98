//! `ptc.AldanaLopezLaw`: the Aldana-López et al. second-order fixed-time
//! law (n = 2).

use crate::arrays::floats_out;
use crate::errors::core_err;
use crate::fmt::fmt_f;
use crate::laws::builtin::BuiltinLaw;
use crate::laws::law_class::LawClass;
use crate::vectors::row_vector;
use ptc_core::{AldanaLopezLaw, AldanaLopezParams};
use ptc_sim::dynamic::{LawSource, LawSpec};
use pyo3::prelude::*;
use pyo3::types::PyType;

/// The Aldana-López et al. second-order law with disturbance rejection (Corollary 5, n = 2 only).
///
/// ``zeta = l / kappa^2``: with ``kappa = 1`` (autonomous use) ``zeta = l``
/// (docs/method.md §5). ``settling_bound = tc1 + tc2``. Called as
/// ``law(x, kappa=1.0)``: ``x`` of shape ``(2,)`` gives a float, ``(m, 2)``
/// an array of shape ``(m,)``.
///
/// Parameters
/// ----------
/// alpha1, beta1, alpha2, beta2 : float
///     The gains of the two stages, all ``> 0``.
/// p, q, k : float
///     The exponents, all ``> 0``, with ``k p < 1`` and ``k q > 1``.
/// tc1, tc2 : float
///     The settling-time bounds of the two stages, ``> 0``.
/// l : float, default 0.0
///     ``L >= 0``, the bound of the matched disturbance.
///
/// Raises
/// ------
/// ValueError
///     If a parameter is out of its range (ptc-core's message names it).
///
/// Examples
/// --------
/// >>> import ptc
/// >>> law = ptc.examples.polyakov_law()
/// >>> law.n, law.settling_bound
/// (2, 10.0)
/// >>> law([1.0, 0.0]) < 0.0
/// True
#[pyclass(frozen, module = "ptc", name = "AldanaLopezLaw")]
pub struct PyAldanaLopezLaw {
    law: AldanaLopezLaw<f64>,
    built: BuiltinLaw,
}

impl LawClass for PyAldanaLopezLaw {
    fn law_source(&self) -> LawSource {
        self.built.source()
    }
}

#[pymethods]
impl PyAldanaLopezLaw {
    #[new]
    #[pyo3(signature = (alpha1, beta1, alpha2, beta2, p, q, k, tc1, tc2, l = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        #[pyo3(from_py_with = crate::args::name::alpha1)] alpha1: f64,
        #[pyo3(from_py_with = crate::args::name::beta1)] beta1: f64,
        #[pyo3(from_py_with = crate::args::name::alpha2)] alpha2: f64,
        #[pyo3(from_py_with = crate::args::name::beta2)] beta2: f64,
        #[pyo3(from_py_with = crate::args::name::p)] p: f64,
        #[pyo3(from_py_with = crate::args::name::q)] q: f64,
        #[pyo3(from_py_with = crate::args::name::k)] k: f64,
        #[pyo3(from_py_with = crate::args::name::tc1)] tc1: f64,
        #[pyo3(from_py_with = crate::args::name::tc2)] tc2: f64,
        #[pyo3(from_py_with = crate::args::name::l)] l: f64,
    ) -> PyResult<Self> {
        let params = AldanaLopezParams {
            alpha1,
            beta1,
            alpha2,
            beta2,
            p,
            q,
            k,
            tc1,
            tc2,
            l,
        };
        let law = AldanaLopezLaw::new(params).map_err(core_err)?;
        let built = BuiltinLaw::new(LawSpec::AldanaLopez(params))?;
        Ok(Self { law, built })
    }

    /// ``gamma1 = Gamma(1/4)^2 / (2 sqrt(alpha1) Gamma(1/2)) (alpha1/beta1)^(1/4)``.
    #[getter]
    fn gamma1(&self) -> f64 {
        self.law.gamma1()
    }
    /// ``gamma2 = Gamma(m_p) Gamma(m_q) / (alpha2^k Gamma(k) (q - p)) (alpha2/beta2)^m_p``.
    #[getter]
    fn gamma2(&self) -> f64 {
        self.law.gamma2()
    }
    /// The first stage's gain ``alpha1``.
    #[getter]
    fn alpha1(&self) -> f64 {
        self.law.params().alpha1
    }
    /// The first stage's gain ``beta1``.
    #[getter]
    fn beta1(&self) -> f64 {
        self.law.params().beta1
    }
    /// The second stage's gain ``alpha2``.
    #[getter]
    fn alpha2(&self) -> f64 {
        self.law.params().alpha2
    }
    /// The second stage's gain ``beta2``.
    #[getter]
    fn beta2(&self) -> f64 {
        self.law.params().beta2
    }
    /// The exponent ``p``.
    #[getter]
    fn p(&self) -> f64 {
        self.law.params().p
    }
    /// The exponent ``q``.
    #[getter]
    fn q(&self) -> f64 {
        self.law.params().q
    }
    /// The exponent ``k``.
    #[getter]
    fn k(&self) -> f64 {
        self.law.params().k
    }
    /// The first stage's settling bound ``Tc1``.
    #[getter]
    fn tc1(&self) -> f64 {
        self.law.params().tc1
    }
    /// The second stage's settling bound ``Tc2``.
    #[getter]
    fn tc2(&self) -> f64 {
        self.law.params().tc2
    }
    /// ``L``, the disturbance bound.
    #[getter]
    fn l(&self) -> f64 {
        self.law.params().l
    }
    /// The order, always 2.
    #[getter]
    fn n(&self) -> usize {
        2
    }
    /// The settling bound ``Tc1 + Tc2``.
    #[getter]
    fn settling_bound(&self) -> f64 {
        self.law.params().tc1 + self.law.params().tc2
    }

    /// Evaluate the sliding variable ``sigma(z)`` of the law's first stage.
    ///
    /// Parameters
    /// ----------
    /// z : array_like
    ///     Shape ``(2,)`` or ``(m, 2)``.
    ///
    /// Returns
    /// -------
    /// float or numpy.ndarray
    ///     A float for shape ``(2,)``, an array of shape ``(m,)`` for ``(m, 2)``.
    ///
    /// Raises
    /// ------
    /// ValueError
    ///     If ``z`` has another shape, naming ``z``.
    /// TypeError
    ///     If ``z`` is not real, naming ``z``.
    ///
    /// Examples
    /// --------
    /// >>> import ptc
    /// >>> ptc.examples.polyakov_law().sigma([0.0, 0.0])
    /// 0.0
    fn sigma<'py>(&self, z: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let probe = self.built.states(z, "z")?;
        let view = probe.view()?;
        let out: Vec<f64> = view
            .rows()
            .into_iter()
            .map(|r| self.law.sigma(&row_vector::<2>(r)))
            .collect();
        Ok(floats_out(z.py(), out, probe.single))
    }

    #[pyo3(signature = (x, kappa = 1.0))]
    fn __call__<'py>(&self, x: &Bound<'py, PyAny>, kappa: f64) -> PyResult<Bound<'py, PyAny>> {
        self.built.call(x, kappa)
    }

    fn __repr__(&self) -> String {
        let a = self.law.params();
        format!(
            "AldanaLopezLaw(alpha1={}, beta1={}, alpha2={}, beta2={}, p={}, q={}, k={}, tc1={}, tc2={}, l={})",
            fmt_f(a.alpha1),
            fmt_f(a.beta1),
            fmt_f(a.alpha2),
            fmt_f(a.beta2),
            fmt_f(a.p),
            fmt_f(a.q),
            fmt_f(a.k),
            fmt_f(a.tc1),
            fmt_f(a.tc2),
            fmt_f(a.l)
        )
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (
        Bound<'py, PyType>,
        (f64, f64, f64, f64, f64, f64, f64, f64, f64, f64),
    ) {
        let a = slf.get().law.params();
        (
            slf.get_type(),
            (
                a.alpha1, a.beta1, a.alpha2, a.beta2, a.p, a.q, a.k, a.tc1, a.tc2, a.l,
            ),
        )
    }
}
