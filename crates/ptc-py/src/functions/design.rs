//! The design helpers `design_*` (re-exported by `ptc.design` under
//! ptc-core's names).

use crate::errors::{core_err, unsupported};
use nalgebra::SVector;
use ptc_core::design;
use ptc_core::design::sampled::{SampledDesign, SampledSpec};
use ptc_core::examples;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `eta = 1 - exp(-alpha t_f)`.
#[pyfunction]
#[pyo3(signature = (alpha, t_f))]
fn design_eta(
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
) -> PyResult<f64> {
    design::eta(alpha, t_f).map_err(core_err)
}

/// `(exp(alpha t_f) - 1) / (alpha tc)`, or `None` for `t_f = inf`.
#[pyfunction]
#[pyo3(signature = (tc, alpha, t_f))]
fn design_gain_bound(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
) -> PyResult<Option<f64>> {
    design::gain_bound(tc, alpha, t_f).map_err(core_err)
}

/// `(tc / eta)(1 - exp(-alpha t_hat))`.
#[pyfunction]
#[pyo3(signature = (tc, alpha, t_f, t_hat))]
fn design_least_ubst(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
    #[pyo3(from_py_with = crate::args::name::t_hat)] t_hat: f64,
) -> PyResult<f64> {
    design::least_ubst(tc, alpha, t_f, t_hat).map_err(core_err)
}

/// `tc - least_ubst(tc, alpha, t_f, t_hat)`.
#[pyfunction]
#[pyo3(signature = (tc, alpha, t_f, t_hat))]
fn design_slack(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
    #[pyo3(from_py_with = crate::args::name::t_hat)] t_hat: f64,
) -> PyResult<f64> {
    design::slack(tc, alpha, t_f, t_hat).map_err(core_err)
}

/// The largest `alpha` whose gain bound stays within `budget`.
#[pyfunction]
#[pyo3(signature = (tc, t_f, budget))]
fn design_alpha_for_gain_budget(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
    #[pyo3(from_py_with = crate::args::name::budget)] budget: f64,
) -> PyResult<f64> {
    design::alpha_for_gain_budget(tc, t_f, budget).map_err(core_err)
}

/// The smallest `alpha` whose slack is at most `target`.
#[pyfunction]
#[pyo3(signature = (tc, t_f, t_hat, target))]
fn design_alpha_for_slack(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
    #[pyo3(from_py_with = crate::args::name::t_hat)] t_hat: f64,
    #[pyo3(from_py_with = crate::args::name::target)] target: f64,
) -> PyResult<f64> {
    design::alpha_for_slack(tc, t_f, t_hat, target).map_err(core_err)
}

/// `Δ* = sup{Δ: ρ(Φ(Δ) + Γ(Δ) gᵀ) < 1 on (0, Δ]}` of the linear base loop
/// `υ = g · y` (`∞`: stable on the whole grid).
#[pyfunction]
#[pyo3(signature = (g))]
fn design_critical_period_linear(
    #[pyo3(from_py_with = crate::args::name::g)] g: Vec<f64>,
) -> PyResult<f64> {
    macro_rules! go {
        ($($n:literal),*) => {
            match g.len() {
                $($n => design::sampled::critical_period_linear(&SVector::<f64, $n>::from_iterator(g.iter().copied())).map_err(core_err),)*
                n => Err(unsupported(n)),
            }
        };
    }
    go!(1, 2, 3, 4, 5, 6, 7, 8)
}

/// `K = safety · Δ* / h`.
#[pyfunction]
#[pyo3(signature = (delta_star, h, safety))]
fn design_kappa_cap(
    #[pyo3(from_py_with = crate::args::name::delta_star)] delta_star: f64,
    #[pyo3(from_py_with = crate::args::name::h)] h: f64,
    #[pyo3(from_py_with = crate::args::name::safety)] safety: f64,
) -> PyResult<f64> {
    design::sampled::kappa_cap(delta_star, h, safety).map_err(core_err)
}

fn design_dict<'py>(py: Python<'py>, d: &SampledDesign) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("delta_star", d.delta_star)?;
    out.set_item("kappa_cap", d.kappa_cap)?;
    out.set_item("delta", d.delta)?;
    out.set_item("capped", d.capped)?;
    out.set_item("t_cap", d.t_cap)?;
    out.set_item("samples_to_ball", d.samples_to_ball)?;
    out.set_item("time_to_ball", d.time_to_ball)?;
    out.set_item("within_window", d.within_window)?;
    out.set_item("proved", d.proved)?;
    Ok(out)
}

/// The sampling-aware design of a paper example's explicit loop
/// (`ptc_core::design::sampled::design`), as a dict.
#[pyfunction]
#[pyo3(signature = (example, h, safety, noise, ball, radius, disturbance, horizon, max_samples))]
#[allow(clippy::too_many_arguments)]
fn design_sampled<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = crate::args::name::example)] example: String,
    #[pyo3(from_py_with = crate::args::name::h)] h: f64,
    #[pyo3(from_py_with = crate::args::name::safety)] safety: f64,
    #[pyo3(from_py_with = crate::args::name::noise)] noise: f64,
    #[pyo3(from_py_with = crate::args::name::ball)] ball: f64,
    #[pyo3(from_py_with = crate::args::name::radius)] radius: f64,
    #[pyo3(from_py_with = crate::args::name::disturbance)] disturbance: f64,
    #[pyo3(from_py_with = crate::args::name::horizon)] horizon: f64,
    #[pyo3(from_py_with = crate::args::name::max_samples)] max_samples: u32,
) -> PyResult<Bound<'py, PyDict>> {
    let example = example.as_str();
    let spec = SampledSpec {
        h,
        safety,
        noise,
        ball,
        radius,
        disturbance,
        horizon,
        max_samples,
    };
    let d = match example {
        "linear" => Ok(examples::linear::<f64>().and_then(|c| design::sampled::design(&c, &spec))),
        "basin" => Ok(examples::basin::<f64>().and_then(|c| design::sampled::design(&c, &spec))),
        "polyakov" => {
            Ok(examples::polyakov::<f64>().and_then(|c| design::sampled::design(&c, &spec)))
        }
        _ => Err(()),
    };
    match d {
        Ok(r) => design_dict(py, &r.map_err(core_err)?),
        Err(()) => Err(PyValueError::new_err(format!(
            "unknown example {example:?}: expected \"linear\", \"basin\" or \"polyakov\""
        ))),
    }
}

/// Adds the design functions to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(design_eta, m)?)?;
    m.add_function(wrap_pyfunction!(design_gain_bound, m)?)?;
    m.add_function(wrap_pyfunction!(design_least_ubst, m)?)?;
    m.add_function(wrap_pyfunction!(design_slack, m)?)?;
    m.add_function(wrap_pyfunction!(design_alpha_for_gain_budget, m)?)?;
    m.add_function(wrap_pyfunction!(design_alpha_for_slack, m)?)?;
    m.add_function(wrap_pyfunction!(design_critical_period_linear, m)?)?;
    m.add_function(wrap_pyfunction!(design_kappa_cap, m)?)?;
    m.add_function(wrap_pyfunction!(design_sampled, m)?)?;
    Ok(())
}
