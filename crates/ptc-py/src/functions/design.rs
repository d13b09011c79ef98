//! The design helpers `design_*` (re-exported by `ptc.design` under
//! ptc-core's names).

use crate::controller::predefined::PyPredefinedTimeController;
use crate::errors::{core_err, unsupported};
use crate::pending;
use nalgebra::SVector;
use ptc_core::design;
use ptc_core::design::sampled::{SampledDesign, SampledSpec};
use ptc_core::examples;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The native :func:`ptc.design.eta` (use that function; it documents the formula).
#[pyfunction]
#[pyo3(signature = (alpha, t_f))]
fn design_eta(
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
) -> PyResult<f64> {
    design::eta(alpha, t_f).map_err(core_err)
}

/// The native :func:`ptc.design.gain_bound` (use that function; it documents the formula).
#[pyfunction]
#[pyo3(signature = (tc, alpha, t_f))]
fn design_gain_bound(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::alpha)] alpha: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
) -> PyResult<Option<f64>> {
    design::gain_bound(tc, alpha, t_f).map_err(core_err)
}

/// The native :func:`ptc.design.least_ubst` (use that function; it documents the formula).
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

/// The native :func:`ptc.design.slack` (use that function; it documents the formula).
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

/// The native :func:`ptc.design.alpha_for_gain_budget` (use that function; it documents the formula).
#[pyfunction]
#[pyo3(signature = (tc, t_f, budget))]
fn design_alpha_for_gain_budget(
    #[pyo3(from_py_with = crate::args::name::tc)] tc: f64,
    #[pyo3(from_py_with = crate::args::name::t_f)] t_f: f64,
    #[pyo3(from_py_with = crate::args::name::budget)] budget: f64,
) -> PyResult<f64> {
    design::alpha_for_gain_budget(tc, t_f, budget).map_err(core_err)
}

/// The native :func:`ptc.design.alpha_for_slack` (use that function; it documents the formula).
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

/// The native :func:`ptc.design.critical_period_linear` (use that function; it documents the formula).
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

/// The native :func:`ptc.design.kappa_cap` (use that function; it documents the formula).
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
    out.set_item("radius", d.radius)?;
    out.set_item("radius_at_cap", d.initial.map(|c| c.radius_at_cap))?;
    Ok(out)
}

/// The native :func:`ptc.design.sampled`, for a paper example (`source` a name) or a
/// `PredefinedTimeController` with any law (use that function; it documents the formula).
#[pyfunction]
#[pyo3(signature = (source, h, safety, noise, ball, radius, disturbance, horizon, max_samples, initial_radius = None))]
#[allow(clippy::too_many_arguments)]
fn design_sampled<'py>(
    py: Python<'py>,
    source: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::args::name::h)] h: f64,
    #[pyo3(from_py_with = crate::args::name::safety)] safety: f64,
    #[pyo3(from_py_with = crate::args::name::noise)] noise: f64,
    #[pyo3(from_py_with = crate::args::name::ball)] ball: f64,
    #[pyo3(from_py_with = crate::args::name::radius)] radius: f64,
    #[pyo3(from_py_with = crate::args::name::disturbance)] disturbance: f64,
    #[pyo3(from_py_with = crate::args::name::horizon)] horizon: f64,
    #[pyo3(from_py_with = crate::args::name::max_samples)] max_samples: u32,
    #[pyo3(from_py_with = crate::args::name::initial_radius)] initial_radius: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let spec = SampledSpec {
        h,
        safety,
        noise,
        ball,
        radius,
        disturbance,
        horizon,
        max_samples,
        initial_radius,
    };
    if let Ok(ctrl) = source.cast::<PyPredefinedTimeController>() {
        let inner = ctrl.get().dyn_inner();
        let _ = pending::take();
        let d = inner.design_sampled(&spec);
        // A Python law that raised returned NaN and parked its exception.
        pending::check(())?;
        let d = d.ok_or_else(|| {
            PyValueError::new_err("the controller has no gain to cap (autonomous)")
        })?;
        return design_dict(py, &d.map_err(core_err)?);
    }
    let Ok(example) = source.extract::<String>() else {
        return Err(PyTypeError::new_err(format!(
            "argument `controller`: expected an example name or a ptc.PredefinedTimeController, got {}",
            source.get_type().name()?
        )));
    };
    let d = match example.as_str() {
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
            "argument `controller`: unknown example {example:?}: expected \"linear\", \"basin\" or \"polyakov\""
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
