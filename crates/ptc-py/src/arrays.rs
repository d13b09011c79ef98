//! Converting Python arguments to `f64` arrays, and results back.
//!
//! Everything is `f64` on the Python side. An argument may be a Python
//! number, a numpy scalar, a numpy array of a real dtype (bool, integer or
//! floating: converted to float64), or anything `numpy.asarray` turns into
//! one (lists, tuples). Complex, string and object data raise `TypeError`
//! naming the argument.

use crate::errors::{type_err, value_err};
use numpy::ndarray::{ArrayD, ArrayView1, ArrayView2, Ix1, Ix2, IxDyn};
use numpy::{
    IntoPyArray, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt};

/// A real argument: a scalar, or an array of any shape.
pub enum Real<'py> {
    /// A Python number or numpy scalar (or a 0-d array given as such).
    Scalar(f64),
    /// A float64 array (possibly 0-d).
    Array(PyReadonlyArrayDyn<'py, f64>),
}

/// Converts `obj` (argument `name`) to a [`Real`].
pub fn real<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Real<'py>> {
    if let Ok(a) = obj.cast::<PyArrayDyn<f64>>() {
        return Ok(Real::Array(a.readonly()));
    }
    if obj.is_instance_of::<PyFloat>()
        || (obj.is_instance_of::<PyInt>() && !obj.is_instance_of::<PyBool>())
    {
        return match obj.extract::<f64>() {
            Ok(v) => Ok(Real::Scalar(v)),
            Err(e) => Err(value_err(name, e)),
        };
    }
    let was_array = obj.is_instance_of::<PyUntypedArray>();
    let np = obj.py().import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj,))
        .map_err(|e| type_err(name, format!("expected real numbers (float64): {e}")))?;
    let untyped = arr
        .cast::<PyUntypedArray>()
        .map_err(|e| type_err(name, format!("expected real numbers (float64): {e}")))?;
    let kind = untyped.dtype().kind();
    if !matches!(kind, b'b' | b'i' | b'u' | b'f') {
        let dtype = untyped
            .dtype()
            .str()
            .map(|s| s.to_string())
            .unwrap_or_default();
        return Err(type_err(
            name,
            format!("expected real numbers (float64), got an array of dtype {dtype}"),
        ));
    }
    let f = arr.call_method1("astype", ("float64",))?;
    let f = f
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|e| type_err(name, e))?;
    if !was_array && f.ndim() == 0 {
        let v = f
            .readonly()
            .as_array()
            .iter()
            .copied()
            .next()
            .unwrap_or(f64::NAN);
        return Ok(Real::Scalar(v));
    }
    Ok(Real::Array(f.readonly()))
}

/// A scalar argument (a Python number, numpy scalar or 0-d array).
pub fn scalar(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    match real(obj, name)? {
        Real::Scalar(v) => Ok(v),
        Real::Array(a) => {
            let v = a.as_array();
            match (v.ndim(), v.iter().next()) {
                (0, Some(x)) => Ok(*x),
                _ => Err(value_err(
                    name,
                    format!(
                        "expected a scalar, got an array of shape {}",
                        fmt_shape(v.shape())
                    ),
                )),
            }
        }
    }
}

/// A 1-d argument of any length (a scalar is rejected).
pub fn vector(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    match real(obj, name)? {
        Real::Scalar(_) => Err(value_err(name, "expected a 1-d sequence, got a scalar")),
        Real::Array(a) => {
            let v = a.as_array();
            if v.ndim() != 1 {
                return Err(value_err(
                    name,
                    format!(
                        "expected a 1-d sequence, got shape {}",
                        fmt_shape(v.shape())
                    ),
                ));
            }
            Ok(v.iter().copied().collect())
        }
    }
}

/// Applies `f` elementwise: a scalar gives a Python float, an array an array
/// of the same shape.
pub fn map_real<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyAny>> {
    let py = obj.py();
    Ok(match real(obj, name)? {
        Real::Scalar(v) => PyFloat::new(py, f(v)).into_any(),
        Real::Array(a) => a.as_array().mapv(f).into_pyarray(py).into_any(),
    })
}

/// States: `x` of shape `(n,)` (one state) or `(m, n)` (a batch).
pub struct States<'py> {
    arr: PyReadonlyArrayDyn<'py, f64>,
    /// `true` for a single state of shape `(n,)`.
    pub single: bool,
}

impl<'py> States<'py> {
    /// Parses argument `name` as states of order `n` (`None`: any order,
    /// taken from the last axis).
    pub fn parse(obj: &Bound<'py, PyAny>, name: &str, n: Option<usize>) -> PyResult<Self> {
        let want = match n {
            Some(n) => format!("(n,) or (m, n) with n = {n}"),
            None => "(n,) or (m, n)".to_string(),
        };
        let arr = match real(obj, name)? {
            Real::Scalar(_) => {
                return Err(value_err(
                    name,
                    format!("expected shape {want}, got a scalar"),
                ))
            }
            Real::Array(a) => a,
        };
        let shape = arr.as_array().shape().to_vec();
        let (single, cols) = match shape.as_slice() {
            [c] => (true, *c),
            [_, c] => (false, *c),
            _ => {
                return Err(value_err(
                    name,
                    format!("expected shape {want}, got {}", fmt_shape(&shape)),
                ))
            }
        };
        if let Some(n) = n {
            if cols != n {
                return Err(value_err(
                    name,
                    format!("expected shape {want}, got {}", fmt_shape(&shape)),
                ));
            }
        } else if cols == 0 {
            return Err(value_err(
                name,
                format!("expected shape {want}, got {}", fmt_shape(&shape)),
            ));
        }
        Ok(Self { arr, single })
    }

    /// The states as an `(m, n)` view (`m = 1` for a single state).
    pub fn view(&self) -> PyResult<ArrayView2<'_, f64>> {
        let v = self.arr.as_array();
        let v = if self.single {
            v.into_dimensionality::<Ix1>()
                .map(|r| r.insert_axis(numpy::ndarray::Axis(0)))
        } else {
            v.into_dimensionality::<Ix2>()
        };
        v.map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    /// The order `n` (the last axis).
    pub fn n(&self) -> usize {
        self.arr.as_array().shape().last().copied().unwrap_or(0)
    }
}

/// A shape as Python writes it: `(3,)`, `(2, 3)`.
pub fn fmt_shape(shape: &[usize]) -> String {
    match shape {
        [a] => format!("({a},)"),
        _ => {
            let items: Vec<String> = shape.iter().map(|s| s.to_string()).collect();
            format!("({})", items.join(", "))
        }
    }
}

/// Times: a scalar `t`, or a 1-d array broadcast against the states.
pub enum Times<'py> {
    /// One time for every state.
    Scalar([f64; 1]),
    /// One time per state (or several times for one state).
    Array(PyReadonlyArrayDyn<'py, f64>),
}

impl<'py> Times<'py> {
    /// Parses argument `name` (a scalar or shape `(m,)`).
    pub fn parse(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        match real(obj, name)? {
            Real::Scalar(v) => Ok(Times::Scalar([v])),
            Real::Array(a) => match a.as_array().ndim() {
                0 => Ok(Times::Scalar([a
                    .as_array()
                    .iter()
                    .copied()
                    .next()
                    .unwrap_or(f64::NAN)])),
                1 => Ok(Times::Array(a)),
                _ => Err(value_err(
                    name,
                    format!(
                        "expected a scalar or shape (m,), got {}",
                        fmt_shape(a.as_array().shape())
                    ),
                )),
            },
        }
    }

    /// `true` for a scalar time.
    pub fn is_scalar(&self) -> bool {
        matches!(self, Times::Scalar(_))
    }

    /// The times as a 1-d view.
    pub fn view(&self) -> ArrayView1<'_, f64> {
        match self {
            Times::Scalar(t) => ArrayView1::from(&t[..]),
            Times::Array(a) => a
                .as_array()
                .into_dimensionality::<Ix1>()
                .unwrap_or_else(|_| ArrayView1::from(&[][..])),
        }
    }
}

/// Checks that `m` times and `k` states broadcast (each is 1 or the same),
/// returning the batch size.
pub fn broadcast(times: usize, states: usize) -> PyResult<usize> {
    if times == states || times == 1 {
        Ok(states)
    } else if states == 1 {
        Ok(times)
    } else {
        Err(value_err(
            "t",
            format!("{times} times do not broadcast against {states} states"),
        ))
    }
}

/// A vector of results as a float (one result of a single call) or a 1-d array.
pub fn floats_out(py: Python<'_>, v: Vec<f64>, scalar: bool) -> Bound<'_, PyAny> {
    match (scalar, v.first()) {
        (true, Some(x)) => PyFloat::new(py, *x).into_any(),
        _ => v.into_pyarray(py).into_any(),
    }
}

/// A flat row-major vector as an array of `shape`.
pub fn array_out<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    let a = ArrayD::from_shape_vec(IxDyn(shape), v)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    Ok(a.into_pyarray(py).into_any())
}
