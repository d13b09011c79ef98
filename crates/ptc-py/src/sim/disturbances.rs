//! `ptc.Disturbance`, the built-in disturbances `delta(t)` (made by the
//! `ptc.disturbance` functions), and [`disturbance_of`], which reads the
//! `disturbance` argument of a run.

use crate::errors::{type_err, value_err};
use crate::fmt::fmt_f;
use crate::sim::sim_disturbance::SimDisturbance;
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance, DisturbanceFamily};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// A built-in matched disturbance ``delta(t)``, evaluated natively by the simulators.
///
/// Build one with the :mod:`ptc.disturbance` functions (``zero()``,
/// ``sine(amplitude, period, phase=0.0)``, ``constant(value)``,
/// ``random(bound, interval, seed)``, ``square(amplitude, period, phase=0.0)``,
/// ``piecewise_constant(bound, interval, seed)``) or a family's ``members``.
/// Callable as ``d(t)``, picklable, comparable, hashable; the repr rebuilds it.
///
/// Parameters
/// ----------
/// kind : str
///     ``"zero"``, ``"sine"``, ``"constant"``, ``"random"``, ``"square"`` or
///     ``"piecewise_constant"``.
/// params : sequence of float
///     The kind's parameters, in the order of its :mod:`ptc.disturbance`
///     function.
/// seed : int, default 0
///     The seed of ``"random"`` and ``"piecewise_constant"``.
///
/// Raises
/// ------
/// ValueError
///     For an unknown kind or a wrong number of parameters (naming ``kind``),
///     or an invalid parameter value.
///
/// Examples
/// --------
/// >>> import ptc
/// >>> d = ptc.Disturbance("constant", [0.5])
/// >>> d(3.0), d.bound, d.kind
/// (0.5, 0.5, 'constant')
#[pyclass(frozen, module = "ptc", name = "Disturbance")]
pub struct PyDisturbance {
    inner: BuiltinDisturbance,
}

impl PyDisturbance {
    fn kind_params(&self) -> (&'static str, Vec<f64>, u64) {
        match self.inner {
            BuiltinDisturbance::Zero => ("zero", vec![], 0),
            BuiltinDisturbance::Sine {
                amplitude,
                period,
                phase,
            } => ("sine", vec![amplitude, period, phase], 0),
            BuiltinDisturbance::Constant { value } => ("constant", vec![value], 0),
            BuiltinDisturbance::Random {
                bound,
                interval,
                seed,
            } => ("random", vec![bound, interval], seed),
            BuiltinDisturbance::Square {
                amplitude,
                period,
                phase,
            } => ("square", vec![amplitude, period, phase], 0),
            BuiltinDisturbance::PiecewiseConstant {
                bound,
                interval,
                seed,
            } => ("piecewise_constant", vec![bound, interval], seed),
        }
    }

    /// The native disturbance.
    pub fn builtin(&self) -> BuiltinDisturbance {
        self.inner
    }
}

#[pymethods]
impl PyDisturbance {
    /// `Disturbance(kind, params, seed=0)`: prefer the `ptc.disturbance`
    /// functions.
    #[new]
    #[pyo3(signature = (kind, params, seed = 0))]
    fn new(
        #[pyo3(from_py_with = crate::args::name::kind)] kind: String,
        #[pyo3(from_py_with = crate::args::name::params)] params: Vec<f64>,
        #[pyo3(from_py_with = crate::args::name::seed)] seed: u64,
    ) -> PyResult<Self> {
        let kind = kind.as_str();
        let inner = match (kind, params.as_slice()) {
            ("zero", []) => BuiltinDisturbance::Zero,
            ("sine", [a, p]) => BuiltinDisturbance::Sine {
                amplitude: *a,
                period: *p,
                phase: 0.0,
            },
            ("sine", [a, p, ph]) => BuiltinDisturbance::Sine {
                amplitude: *a,
                period: *p,
                phase: *ph,
            },
            ("constant", [v]) => BuiltinDisturbance::Constant { value: *v },
            ("random", [b, i]) => BuiltinDisturbance::Random {
                bound: *b,
                interval: *i,
                seed,
            },
            ("square", [a, p]) => BuiltinDisturbance::Square {
                amplitude: *a,
                period: *p,
                phase: 0.0,
            },
            ("square", [a, p, ph]) => BuiltinDisturbance::Square {
                amplitude: *a,
                period: *p,
                phase: *ph,
            },
            ("piecewise_constant", [b, i]) => BuiltinDisturbance::PiecewiseConstant {
                bound: *b,
                interval: *i,
                seed,
            },
            _ => {
                let counts = "zero: 0; sine, square: 2 or 3; constant: 1; random, piecewise_constant: 2 and a seed";
                let known = [
                    "zero",
                    "sine",
                    "square",
                    "constant",
                    "random",
                    "piecewise_constant",
                ];
                // A known kind with the wrong count is the parameters' fault.
                return Err(if known.contains(&kind) {
                    value_err(
                        "params",
                        format!("{} values for {kind:?} ({counts})", params.len()),
                    )
                } else {
                    value_err("kind", format!("unknown disturbance {kind:?} ({counts})"))
                });
            }
        };
        inner.validate().map_err(PyValueError::new_err)?;
        Ok(Self { inner })
    }

    /// The kind: ``"zero"``, ``"sine"``, ``"constant"``, ``"random"``, ``"square"`` or ``"piecewise_constant"``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind_params().0
    }

    /// The bound ``L`` with ``|delta(t)| <= L``.
    #[getter]
    fn bound(&self) -> f64 {
        self.inner.bound()
    }

    /// ``delta(t)``.
    fn __call__(&self, t: f64) -> f64 {
        self.inner.eval(t)
    }

    fn __repr__(&self) -> String {
        match self.inner {
            BuiltinDisturbance::Zero => "ptc.disturbance.zero()".into(),
            BuiltinDisturbance::Sine {
                amplitude,
                period,
                phase,
            } => format!(
                "ptc.disturbance.sine({}, {}, phase={})",
                fmt_f(amplitude),
                fmt_f(period),
                fmt_f(phase)
            ),
            BuiltinDisturbance::Constant { value } => {
                format!("ptc.disturbance.constant({})", fmt_f(value))
            }
            BuiltinDisturbance::Random {
                bound,
                interval,
                seed,
            } => format!(
                "ptc.disturbance.random({}, {}, {seed})",
                fmt_f(bound),
                fmt_f(interval)
            ),
            BuiltinDisturbance::Square {
                amplitude,
                period,
                phase,
            } => format!(
                "ptc.disturbance.square({}, {}, phase={})",
                fmt_f(amplitude),
                fmt_f(period),
                fmt_f(phase)
            ),
            BuiltinDisturbance::PiecewiseConstant {
                bound,
                interval,
                seed,
            } => format!(
                "ptc.disturbance.piecewise_constant({}, {}, {seed})",
                fmt_f(bound),
                fmt_f(interval)
            ),
        }
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyDisturbance>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    fn __hash__(&self) -> u64 {
        let (k, p, s) = self.kind_params();
        let mut h: u64 = k.len() as u64 ^ s.rotate_left(17);
        for v in p {
            h = h.rotate_left(7) ^ v.to_bits();
        }
        h
    }

    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, PyType>, (&'static str, Vec<f64>, u64)) {
        (slf.get_type(), slf.get().kind_params())
    }
}

/// `None`, a built-in disturbance or a Python callable.
pub fn disturbance_of(obj: Option<&Bound<'_, PyAny>>) -> PyResult<SimDisturbance> {
    match obj {
        None => Ok(SimDisturbance::Builtin(BuiltinDisturbance::Zero)),
        Some(o) if o.is_none() => Ok(SimDisturbance::Builtin(BuiltinDisturbance::Zero)),
        Some(o) => {
            if let Ok(d) = o.cast::<PyDisturbance>() {
                Ok(SimDisturbance::Builtin(d.get().inner))
            } else if o.is_callable() {
                Ok(SimDisturbance::Python(o.clone().unbind()))
            } else {
                Err(type_err(
                    "disturbance",
                    format!(
                        "expected None, a ptc.disturbance object or a callable f(t) -> float, got {}",
                        o.get_type().name()?
                    ),
                ))
            }
        }
    }
}

/// Members of a disturbance family (use :class:`ptc.disturbance.Family`).
///
/// ``kind`` ``"sines"`` (``bound``, frequencies ``[a, b]``), ``"square"``
/// (``bound``, periods ``[a, b]``) or ``"piecewise_constant"`` (``bound``,
/// interval ``a``; ``b`` unused); with ``points`` (rows in the unit cube),
/// the members at those points, else the first ``count`` members for
/// ``seed``.
#[pyfunction]
#[pyo3(signature = (kind, bound, a, b, count, seed, points=None))]
fn _family_members(
    #[pyo3(from_py_with = crate::args::name::kind)] kind: String,
    #[pyo3(from_py_with = crate::args::name::bound)] bound: f64,
    #[pyo3(from_py_with = crate::args::name::a)] a: f64,
    #[pyo3(from_py_with = crate::args::name::b)] b: f64,
    #[pyo3(from_py_with = crate::args::name::count)] count: usize,
    #[pyo3(from_py_with = crate::args::name::seed)] seed: u64,
    #[pyo3(from_py_with = crate::args::name::points)] points: Option<Vec<Vec<f64>>>,
) -> PyResult<Vec<PyDisturbance>> {
    let kind = kind.as_str();
    let fam = match kind {
        "sines" => DisturbanceFamily::Sines {
            bound,
            frequency: [a, b],
        },
        "square" => DisturbanceFamily::Square {
            bound,
            period: [a, b],
        },
        "piecewise_constant" => DisturbanceFamily::PiecewiseConstant { bound, interval: a },
        other => {
            return Err(value_err(
                "kind",
                format!("expected \"sines\", \"square\" or \"piecewise_constant\", got {other:?}"),
            ))
        }
    };
    fam.validate().map_err(PyValueError::new_err)?;
    let members = match points {
        Some(p) => p.iter().map(|u| fam.from_unit(u)).collect(),
        None => fam.members(count, seed),
    };
    Ok(members
        .into_iter()
        .map(|inner| PyDisturbance { inner })
        .collect())
}

/// Adds `Disturbance` and `_family_members` to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyDisturbance>()?;
    m.add_function(wrap_pyfunction!(_family_members, m)?)
}
