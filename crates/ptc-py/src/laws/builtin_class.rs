//! `ptc.BuiltinLaw`: the native class of every built-in law defined in
//! Python (`ptc.laws`), built from a law kind and its parameters.

use crate::fmt::{fmt_f, fmt_list};
use crate::laws::builtin::BuiltinLaw;
use crate::laws::law_class::LawClass;
use crate::laws::params::{field_order, spec, Value};
use ptc_sim::dynamic::LawSource;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

/// A built-in law ``w(z, kappa)`` by its kind and parameters: the base of the classes of :mod:`ptc.laws`.
///
/// ``BuiltinLaw("bhat_bernstein", a=0.5)`` is the law of kind
/// ``"bhat_bernstein"`` (the ``kind`` of the ``ptc`` command's ``[law]``
/// table) with parameter ``a``. A subclass gives the law a constructor taking
/// the parameters by name: ``repr`` writes ``ClassName(p=v, ...)`` and
/// unpickling calls ``ClassName(**params)``. Called as ``law(x, kappa=1.0)``:
/// ``x`` of shape ``(n,)`` gives a float, ``(m, n)`` an array of shape ``(m,)``.
///
/// Parameters
/// ----------
/// kind : str
///     The law kind, e.g. ``"bhat_bernstein"``.
/// **params
///     The law's parameters: real numbers, 1-d sequences of them, strings or
///     ``None``.
///
/// Raises
/// ------
/// ValueError
///     For an unknown ``kind`` (naming ``kind``), or a value the law rejects
///     (ptc-core's message).
/// TypeError
///     For an unknown or missing parameter, or one of the wrong type, naming it.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> law = ptc.BuiltinLaw("bhat_bernstein", a=0.5)
/// >>> law.kind, law.n, law.params
/// ('bhat_bernstein', 2, {'a': 0.5})
/// >>> law([1.0, 0.0]) < 0.0
/// True
#[pyclass(subclass, frozen, module = "ptc", name = "BuiltinLaw")]
pub struct PyBuiltinLaw {
    kind: String,
    /// The parameters given, in the law's field order.
    params: Vec<(String, Value)>,
    law: BuiltinLaw,
}

impl LawClass for PyBuiltinLaw {
    fn law_source(&self) -> LawSource {
        self.law.source()
    }
}

#[pymethods]
impl PyBuiltinLaw {
    #[new]
    #[pyo3(signature = (kind, /, **params))]
    fn new(
        #[pyo3(from_py_with = crate::args::name::kind)] kind: String,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let kind = kind.as_str();
        let mut given = Vec::new();
        if let Some(d) = params {
            for (k, v) in d.iter() {
                let name: String = k.extract()?;
                let value = Value::from_py(&v, &name)?;
                given.push((name, value));
            }
        }
        let law = BuiltinLaw::new(spec(kind, &given)?)?;
        if let Some(order) = field_order(kind) {
            given.sort_by_key(|(name, _)| order.iter().position(|f| f == name));
        }
        Ok(Self {
            kind: kind.to_owned(),
            params: given,
            law,
        })
    }

    /// The law kind, e.g. ``"bhat_bernstein"``.
    #[getter]
    fn kind(&self) -> &str {
        &self.kind
    }

    /// The parameters given, in the law's order (a new dict each time).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, value) in &self.params {
            d.set_item(name, value.to_py(py)?)?;
        }
        Ok(d)
    }

    /// The order ``n``.
    #[getter]
    fn n(&self) -> usize {
        self.law.n()
    }

    /// The uniform bound ``T_f`` of the settling time, ``None`` if the law has none.
    #[getter]
    fn settling_bound(&self) -> Option<f64> {
        self.law.settling_bound()
    }

    #[pyo3(signature = (x, kappa = 1.0))]
    fn __call__<'py>(&self, x: &Bound<'py, PyAny>, kappa: f64) -> PyResult<Bound<'py, PyAny>> {
        self.law.call(x, kappa)
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let this = slf.get();
        let ty = slf.get_type();
        let mut args = Vec::new();
        if ty.is(slf.py().get_type::<Self>()) {
            args.push(py_repr(
                &this.kind.clone().into_pyobject(slf.py())?.into_any(),
            )?);
        }
        for (name, value) in &this.params {
            args.push(format!("{name}={}", repr_value(slf.py(), value)?));
        }
        Ok(format!("{}({})", ty.name()?, args.join(", ")))
    }

    /// `functools.partial(type(self), **params)` (with the kind first for
    /// `BuiltinLaw` itself), called with no arguments.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let this = slf.get();
        let ty: Bound<'py, PyType> = slf.get_type();
        let mut args: Vec<Bound<'py, PyAny>> = vec![ty.clone().into_any()];
        if ty.is(py.get_type::<Self>()) {
            args.push(this.kind.clone().into_pyobject(py)?.into_any());
        }
        let partial = py
            .import("functools")?
            .getattr("partial")?
            .call(PyTuple::new(py, args)?, Some(&this.params(py)?))?;
        Ok((partial, PyTuple::empty(py)))
    }
}

/// A parameter as Python writes it (floats as in the other law reprs).
fn repr_value(py: Python<'_>, v: &Value) -> PyResult<String> {
    Ok(match v {
        Value::Float(x) => fmt_f(*x),
        Value::Floats(xs) => fmt_list(xs),
        Value::Str(_) | Value::None => py_repr(&v.to_py(py)?)?,
    })
}

/// Python's `repr(obj)`.
fn py_repr(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(obj.repr()?.to_string())
}
