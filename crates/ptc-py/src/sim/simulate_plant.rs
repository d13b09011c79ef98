//! `ptc._ptc._simulate_plant`: one closed-loop run of a plant (and a
//! reference to track), returned as a dict (made a
//! `ptc.PlantSimulationResult` by `ptc.simulate`).

use crate::arrays::array_out;
use crate::controller::controller_of;
use crate::errors::value_err;
use crate::pending;
use crate::plant::plant_class::PyPlant;
use crate::plant::plant_errors::run_err;
use crate::plant::reference_class::PyReference;
use crate::sim::disturbances::disturbance_of;
use crate::sim::interruption::interruptible_with;
use crate::sim::options::{method_of, run_options, sim_mode};
use crate::sim::sim_disturbance::SimDisturbance;
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::dynamic::{BuiltReference, PlantSamples};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The samples as a dict of arrays.
fn samples_dict<'py>(py: Python<'py>, s: PlantSamples) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let len = s.t.len();
    d.set_item("t", array_out(py, s.t, &[len])?)?;
    d.set_item("x", array_out(py, s.x, &[len, s.n])?)?;
    d.set_item("u", array_out(py, s.u, &[len, s.m])?)?;
    d.set_item("v", array_out(py, s.v, &[len, s.m])?)?;
    d.set_item("error", array_out(py, s.error, &[len, s.n])?)?;
    Ok(d)
}

/// Whether `r` calls Python.
fn python_reference(r: &BuiltReference) -> bool {
    match r {
        BuiltReference::User(_) => true,
        BuiltReference::PerChain(v) => v.iter().any(python_reference),
        _ => false,
    }
}

/// One closed-loop run of `plant` tracking `reference`; every argument is
/// passed by `ptc.simulate` (the defaults are written there only).
#[pyfunction]
#[pyo3(signature = (controller, plant, reference, x0, t_end, disturbance, mode, h, rtol, atol,
    t_start, grid_dt, noise, u_sat, divergence_bound, discretization, method, landing))]
#[allow(clippy::too_many_arguments)]
fn _simulate_plant<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    plant: &Bound<'py, PyPlant>,
    reference: Option<&Bound<'py, PyReference>>,
    #[pyo3(from_py_with = crate::args::name::x0)] x0: Vec<f64>,
    #[pyo3(from_py_with = crate::args::name::t_end)] t_end: f64,
    disturbance: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = crate::args::name::mode)] mode: String,
    #[pyo3(from_py_with = crate::args::name::h)] h: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::rtol)] rtol: f64,
    #[pyo3(from_py_with = crate::args::name::atol)] atol: f64,
    #[pyo3(from_py_with = crate::args::name::t_start)] t_start: f64,
    #[pyo3(from_py_with = crate::args::name::grid_dt)] grid_dt: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::noise)] noise: Option<(f64, u64)>,
    #[pyo3(from_py_with = crate::args::name::u_sat)] u_sat: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::divergence_bound)] divergence_bound: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::discretization)] discretization: String,
    #[pyo3(from_py_with = crate::args::name::method)] method: String,
    #[pyo3(from_py_with = crate::args::name::landing)] landing: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let mode = mode.as_str();
    let discretization = discretization.as_str();
    let method = method.as_str();
    let (ctrl, py_law) = controller_of(controller)?;
    if x0.iter().any(|v| !v.is_finite()) {
        return Err(value_err("x0", "must be finite (no NaN or inf)"));
    }
    let plant = plant.get().built.clone();
    let reference = reference.map(|r| r.get().built.clone()).unwrap_or_default();
    let dist = disturbance_of(disturbance)?;
    let opts = SimOptions {
        t_start,
        grid_dt,
        divergence_bound,
        method: method_of(method)?,
        ..run_options(t_end, rtol, atol, None, Vec::new())
    };
    let sampling = sim_mode(
        mode,
        h,
        noise,
        u_sat,
        divergence_bound,
        discretization,
        landing,
    )?;
    let python = py_law
        || matches!(dist, SimDisturbance::Python(_))
        || plant.is_user()
        || python_reference(&reference);
    let _ = pending::take();
    let run =
        |opts: &SimOptions| ctrl.simulate_plant(&plant, &reference, &dist, &x0, opts, &sampling);
    let r = if python {
        run(&opts).map_err(|e| run_err(py, e))?
    } else {
        interruptible_with(py, opts.clone(), run, |e| run_err(py, e))?
    };
    if let Some(e) = pending::take() {
        return Err(e);
    }
    let d = PyDict::new(py);
    d.set_item("plant", r.plant)?;
    d.set_item("steps", samples_dict(py, r.steps)?)?;
    match r.grid {
        Some(g) => d.set_item("grid", samples_dict(py, g)?)?,
        None => d.set_item("grid", py.None())?,
    }
    d.set_item("max_abs_u", r.max_abs_u)?;
    let n = r.x_end.len();
    d.set_item("x_end", array_out(py, r.x_end, &[n])?)?;
    d.set_item("rhs_evals", r.rhs_evals)?;
    d.set_item("notes", PyList::new(py, r.notes)?)?;
    d.set_item("mode", mode)?;
    Ok(d)
}

/// Adds `_simulate_plant` to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_simulate_plant, m)?)
}
