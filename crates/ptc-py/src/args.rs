//! Converting the arguments of the bindings' constructors and functions,
//! with messages that name the argument.
//!
//! PyO3's own conversions say `must be real number, not str` (the argument's
//! name only in an exception note) and `can't convert negative int to
//! unsigned`. Each argument here is converted by the function of the same
//! name in [`name`] (`#[pyo3(from_py_with = name::tc)] tc: f64`), which
//! raises `TypeError: argument `tc`: expected a real number, got str` or
//! `ValueError: argument `seed`: must be ≥ 0, got -1`.

use crate::arrays::vector;
use crate::errors::{type_err, value_err};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};

/// A value that an argument named `name` converts to.
pub trait Arg<'py>: Sized {
    /// Converts `obj`, the argument `name`.
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self>;
}

/// The Python type name of `obj` (`str`, `NoneType`, `list`).
fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| "object".to_string())
}

/// `repr(obj)`, cut to 40 characters (a message stays on one short line).
fn short_repr(obj: &Bound<'_, PyAny>) -> String {
    let r = obj
        .repr()
        .map(|s| s.to_string())
        .unwrap_or_else(|_| "?".to_string());
    if r.chars().count() > 40 {
        let head: String = r.chars().take(37).collect();
        format!("{head}...")
    } else {
        r
    }
}

impl<'py> Arg<'py> for f64 {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        match obj.extract::<f64>() {
            Ok(v) => Ok(v),
            Err(e) if e.is_instance_of::<PyTypeError>(obj.py()) => Err(type_err(
                name,
                format!("expected a real number, got {}", type_name(obj)),
            )),
            Err(e) => Err(value_err(name, e.value(obj.py()))),
        }
    }
}

/// An integer argument in `0..=max`, as `u64`.
fn unsigned(obj: &Bound<'_, PyAny>, name: &str, max: u64) -> PyResult<u64> {
    let py = obj.py();
    match obj.extract::<u64>() {
        Ok(v) if v <= max => Ok(v),
        Ok(v) => Err(value_err(name, format!("must be ≤ {max}, got {v}"))),
        Err(e) if e.is_instance_of::<PyTypeError>(py) => Err(type_err(
            name,
            format!("expected an integer, got {}", type_name(obj)),
        )),
        Err(_) => match obj.lt(0) {
            Ok(true) => Err(value_err(
                name,
                format!("must be ≥ 0, got {}", short_repr(obj)),
            )),
            _ => Err(value_err(
                name,
                format!("must be ≤ {max}, got {}", short_repr(obj)),
            )),
        },
    }
}

impl<'py> Arg<'py> for u64 {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        unsigned(obj, name, u64::MAX)
    }
}

impl<'py> Arg<'py> for u32 {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        let v = unsigned(obj, name, u64::from(u32::MAX))?;
        u32::try_from(v).map_err(|_| value_err(name, format!("must be ≤ {}, got {v}", u32::MAX)))
    }
}

impl<'py> Arg<'py> for usize {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        let max = u64::try_from(usize::MAX).unwrap_or(u64::MAX);
        let v = unsigned(obj, name, max)?;
        usize::try_from(v).map_err(|_| value_err(name, format!("must be ≤ {max}, got {v}")))
    }
}

impl<'py> Arg<'py> for i64 {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        match obj.extract::<i64>() {
            Ok(v) => Ok(v),
            Err(e) if e.is_instance_of::<PyTypeError>(obj.py()) => Err(type_err(
                name,
                format!("expected an integer, got {}", type_name(obj)),
            )),
            Err(_) => Err(value_err(
                name,
                format!("out of range: {}", short_repr(obj)),
            )),
        }
    }
}

/// A flag: a Python `bool` (or NumPy's `bool_`); an int, `None` or any
/// other object is a `TypeError`, not read for its truth value.
impl<'py> Arg<'py> for bool {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        obj.extract::<bool>()
            .map_err(|_| type_err(name, format!("expected a bool, got {}", type_name(obj))))
    }
}

impl<'py> Arg<'py> for String {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        match obj.cast::<PyString>() {
            Ok(s) => Ok(s.to_string()),
            Err(_) => Err(type_err(
                name,
                format!("expected a str, got {}", type_name(obj)),
            )),
        }
    }
}

impl<'py> Arg<'py> for Vec<f64> {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        if obj.is_instance_of::<PyString>() || obj.is_none() {
            return Err(type_err(
                name,
                format!(
                    "expected a sequence of real numbers, got {}",
                    type_name(obj)
                ),
            ));
        }
        vector(obj, name)
    }
}

impl<'py> Arg<'py> for Vec<Vec<f64>> {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        let rows = obj.try_iter().map_err(|_| {
            type_err(
                name,
                format!("expected a sequence of rows, got {}", type_name(obj)),
            )
        })?;
        rows.map(|row| Vec::<f64>::from_arg(&row?, name)).collect()
    }
}

impl<'py> Arg<'py> for [f64; 2] {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        let v = Vec::<f64>::from_arg(obj, name)?;
        <[f64; 2]>::try_from(v.as_slice())
            .map_err(|_| value_err(name, format!("expected 2 values, got {}", v.len())))
    }
}

/// `(sigma, seed)`: a noise level and its seed.
impl<'py> Arg<'py> for (f64, u64) {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        let pair = obj
            .cast::<PyTuple>()
            .ok()
            .filter(|t| t.len() == 2)
            .ok_or_else(|| {
                type_err(
                    name,
                    format!("expected a pair (sigma, seed), got {}", type_name(obj)),
                )
            })?;
        let sigma = f64::from_arg(&pair.get_item(0)?, name)?;
        let seed = u64::from_arg(&pair.get_item(1)?, name)?;
        Ok((sigma, seed))
    }
}

impl<'py, T: Arg<'py>> Arg<'py> for Option<T> {
    fn from_arg(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<Self> {
        if obj.is_none() {
            Ok(None)
        } else {
            T::from_arg(obj, name).map(Some)
        }
    }
}

/// Declares, for each argument name, the converter of that name.
macro_rules! converters {
    ($($arg:ident)*) => {
        $(
            #[doc = concat!("Converts the argument `", stringify!($arg), "`.")]
            pub fn $arg<'py, T: super::Arg<'py>>(obj: &Bound<'py, PyAny>) -> PyResult<T> {
                T::from_arg(obj, stringify!($arg))
            }
        )*
    };
}

/// One converter per argument name of the bindings.
#[allow(non_snake_case)]
pub mod name {
    use pyo3::prelude::*;

    converters! {
        a alpha alpha1 alpha2 amplitude atol b back_emf_constant ball beta1 beta2 bound budget
        centers chains coeffs count damping delta delta_star discretization disturbance divergence_bound eps
        eps1 eps2 eta example friction g g_min gravity grid_dt h horizon inductance inertia
        inertias initial_radius k kappa_max kind l landing length lengths mass masses max_condition max_samples method mode n noise
        omega origin_cutoff p params phase points q radius resistance rho rtol safety seed
        settle_eps settling_bound t t0 t_bbf t_end t_f t_hat t_start target tc tc1 tc2 threads
        torque_constant u u_max u_sat ubst v x x0
    }
}
