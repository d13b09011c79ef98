//! Python callables inside a run: a normal-form plant `f(t, x)`, `g(t, x)`
//! ([`PyNormalForm`]) and a reference `r(t)` ([`PyReferenceFn`]). Each call
//! that raises, or returns something of the wrong type, shape or a non-finite
//! value, stops the run with the exception itself as the run's
//! [`UserError`]; [`user_exception`] gets it back unchanged.

use crate::errors::{type_err, value_err};
use numpy::PyArray1;
use ptc_sim::dynamic::{SliceNormalForm, SliceReference};
use ptc_sim::plant::{MultiNormalForm, PlantFault, UserError};
use pyo3::prelude::*;
use std::sync::Arc;

/// A Python exception as a run's [`UserError`].
fn user(e: PyErr) -> UserError {
    Arc::new(e)
}

/// The Python exception inside a run's [`UserError`], if it is one.
pub fn user_exception(py: Python<'_>, e: &UserError) -> Option<PyErr> {
    let e: &(dyn std::error::Error + Send + Sync + 'static) = e.as_ref();
    e.downcast_ref::<PyErr>().map(|e| e.clone_ref(py))
}

/// `x_n' = f(t, x) + g(t, x)(u + δ)` with Python callables `f` and `g`.
pub struct PyNormalForm {
    /// `f(t, x) -> float`.
    pub f: Py<PyAny>,
    /// `g(t, x) -> float`.
    pub g: Py<PyAny>,
    /// The declared lower bound of `|g|`.
    pub g_min: f64,
    /// The order `n`.
    pub n: usize,
}

impl PyNormalForm {
    /// `name(t, x)` as a float.
    fn call(&self, func: &Py<PyAny>, name: &str, t: f64, x: &[f64]) -> Result<f64, UserError> {
        Python::attach(|py| {
            let arr = PyArray1::from_slice(py, x);
            let out = func.bind(py).call1((t, arr)).map_err(user)?;
            let v: f64 = out.extract().map_err(|_| {
                user(type_err(
                    name,
                    format!(
                        "must return a float, got {}",
                        out.get_type()
                            .name()
                            .map_or_else(|_| "?".into(), |n| n.to_string())
                    ),
                ))
            })?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(user(value_err(
                    name,
                    format!("returned {v} at t = {t}: must be finite"),
                )))
            }
        })
    }
}

impl SliceNormalForm for PyNormalForm {
    fn n(&self) -> usize {
        self.n
    }
    fn f(&self, t: f64, x: &[f64]) -> Result<f64, UserError> {
        self.call(&self.f, "f", t, x)
    }
    fn g(&self, t: f64, x: &[f64]) -> Result<f64, UserError> {
        self.call(&self.g, "g", t, x)
    }
    fn g_min(&self) -> f64 {
        self.g_min
    }
}

/// `y^(n) = f(t, x) + G(t, x) u` for `m` chains, with Python callables `f`
/// (returning `m` values) and `g` (returning an `(m, m)` array).
pub struct PyMultiNormalForm {
    /// `f(t, x) -> (m,)`.
    pub f: Py<PyAny>,
    /// `g(t, x) -> (m, m)`.
    pub g: Py<PyAny>,
    /// The declared lower bound of `1/‖G⁻¹‖₁`.
    pub g_min: f64,
    /// The largest accepted `κ₁(G)`.
    pub max_condition: f64,
    /// The order `n` of each chain.
    pub n: usize,
    /// The number of chains `m`.
    pub m: usize,
}

/// `values`, each finite, else the named `ValueError` of callable `name`.
fn finite_values(name: &str, t: f64, values: &[f64]) -> Result<(), UserError> {
    match values.iter().find(|v| !v.is_finite()) {
        None => Ok(()),
        Some(v) => Err(user(value_err(
            name,
            format!("returned {v} at t = {t}: must be finite"),
        ))),
    }
}

impl PyMultiNormalForm {
    /// `f(t, x)` into `f_out` and `g(t, x)` row-major into `g_out`.
    fn call(
        &self,
        t: f64,
        x: &[f64],
        f_out: &mut [f64],
        g_out: &mut [f64],
    ) -> Result<(), UserError> {
        let m = self.m;
        Python::attach(|py| {
            let arr = PyArray1::from_slice(py, x);
            let got = self.f.bind(py).call1((t, arr.clone())).map_err(user)?;
            let f: Vec<f64> = got.extract().map_err(|_| {
                user(type_err(
                    "f",
                    format!("must return an array of {m} floats (one per chain)"),
                ))
            })?;
            if f.len() != m {
                return Err(user(value_err(
                    "f",
                    format!("must return {m} values (one per chain), got {}", f.len()),
                )));
            }
            finite_values("f", t, &f)?;
            let got = self.g.bind(py).call1((t, arr)).map_err(user)?;
            let g: Vec<Vec<f64>> = got.extract().map_err(|_| {
                user(type_err(
                    "g",
                    format!("must return an ({m}, {m}) array of floats"),
                ))
            })?;
            if g.len() != m || g.iter().any(|row| row.len() != m) {
                let cols = g.first().map_or(0, Vec::len);
                return Err(user(value_err(
                    "g",
                    format!("must return an ({m}, {m}) array, got ({}, {cols})", g.len()),
                )));
            }
            let flat: Vec<f64> = g.into_iter().flatten().collect();
            finite_values("g", t, &flat)?;
            for (o, v) in f_out.iter_mut().zip(&f) {
                *o = *v;
            }
            for (o, v) in g_out.iter_mut().zip(&flat) {
                *o = *v;
            }
            Ok(())
        })
    }
}

impl MultiNormalForm for PyMultiNormalForm {
    fn chains(&self) -> usize {
        self.m
    }
    fn order(&self) -> usize {
        self.n
    }
    fn f_g(&self, t: f64, x: &[f64], f: &mut [f64], g: &mut [f64]) -> Result<(), PlantFault> {
        self.call(t, x, f, g).map_err(PlantFault::User)
    }
    fn g_min(&self) -> f64 {
        self.g_min
    }
    fn max_condition(&self) -> f64 {
        self.max_condition
    }
}

/// A Python callable `r(t)` returning `[r, r', ..., r^(n)]`.
pub struct PyReferenceFn {
    /// The callable.
    pub func: Py<PyAny>,
}

impl SliceReference for PyReferenceFn {
    fn eval(&self, t: f64, out: &mut [f64]) -> Result<(), UserError> {
        Python::attach(|py| {
            let got = self.func.bind(py).call1((t,)).map_err(user)?;
            let arr = got.extract::<Vec<f64>>().map_err(|_| {
                user(type_err(
                    "reference",
                    format!("r(t) must return a sequence of {} floats", out.len()),
                ))
            })?;
            if arr.len() != out.len() {
                return Err(user(value_err(
                    "reference",
                    format!(
                        "r(t) must return [r, r', ..., r^(n)]: {} values, got {}",
                        out.len(),
                        arr.len()
                    ),
                )));
            }
            if let Some(v) = arr.iter().find(|v| !v.is_finite()) {
                return Err(user(value_err(
                    "reference",
                    format!("r(t) returned {v} at t = {t}: must be finite"),
                )));
            }
            for (o, v) in out.iter_mut().zip(&arr) {
                *o = *v;
            }
            Ok(())
        })
    }
}
