//! `ptc._ptc._simulate`: one closed-loop run, returned as a dict (made a
//! `ptc.SimulationResult` by `ptc.simulate`).

use crate::arrays::{array_out, States};
use crate::controller::controller_of;
use crate::errors::{sim_err, value_err};
use crate::pending;
use crate::sim::disturbances::disturbance_of;
use crate::sim::interruption::interruptible;
use crate::sim::options::{check_memory, memory_limit, method_of, run_options, sim_mode};
use crate::sim::sim_disturbance::SimDisturbance;
use ptc_sim::closed_loop::{Divergence, SimOptions};
use ptc_sim::dynamic::{MemoryEstimate, TrajectoryOutput};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

/// A trajectory as a dict of arrays.
fn traj_dict<'py>(py: Python<'py>, tr: TrajectoryOutput) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let len = tr.t.len();
    d.set_item("t", array_out(py, tr.t, &[len])?)?;
    d.set_item("x", array_out(py, tr.x, &[len, tr.n])?)?;
    d.set_item("u", array_out(py, tr.u, &[len])?)?;
    d.set_item("kappa", array_out(py, tr.kappa, &[len])?)?;
    d.set_item("tau", array_out(py, tr.tau, &[len])?)?;
    d.set_item("phase", names_list(py, &tr.phase)?)?;
    d.set_item("mode", names_list(py, &tr.mode)?)?;
    Ok(d)
}

/// A list of a run's per-step names (phases or modes: a few distinct
/// `&'static str`s, repeated once per recorded step) holding one Python
/// string per distinct name, shared: the same list as one new string per
/// step, without a string allocation per step.
fn names_list<'py>(py: Python<'py>, names: &[&'static str]) -> PyResult<Bound<'py, PyList>> {
    let mut seen: Vec<(&'static str, Bound<'py, PyString>)> = Vec::new();
    let mut items = Vec::with_capacity(names.len());
    for &name in names {
        let s = match seen.iter().find(|(k, _)| *k == name) {
            Some((_, s)) => s.clone(),
            None => {
                let s = PyString::new(py, name);
                seen.push((name, s.clone()));
                s
            }
        };
        items.push(s);
    }
    PyList::new(py, items)
}

/// A finite state of order `n` from argument `name`.
fn state_arg(obj: &Bound<'_, PyAny>, name: &str, n: usize) -> PyResult<Vec<f64>> {
    let st = States::parse(obj, name, Some(n))?;
    if !st.single {
        return Err(value_err(
            name,
            format!("expected one state of shape ({n},)"),
        ));
    }
    let v: Vec<f64> = st.view()?.iter().copied().collect();
    if v.iter().any(|x| !x.is_finite()) {
        return Err(value_err(name, "must be finite (no NaN or inf)"));
    }
    Ok(v)
}

/// One closed-loop run as a dict (use :func:`ptc.simulate`, which has the
/// defaults and passes every argument; the dict becomes a
/// ``ptc.SimulationResult``).
///
/// A run with native laws and disturbance releases the GIL and goes on a
/// worker thread while the calling thread checks for signals every 50 ms:
/// Ctrl-C cancels it (``KeyboardInterrupt``).
///
/// ``divergence_bound`` (sampled mode only; ``ValueError`` with
/// ``mode="continuous"``, or when not ``> 0``): a sampled run stops as
/// diverged at the first sample with a state component beyond it or not
/// finite, or with the law's value overflowed (``None``: ``1e12 * max(1,
/// max_i |x0_i|)``). The dict's ``"divergence"`` is then a dict of the
/// fields of :class:`ptc.Divergence` (``reason`` one of ``"beyond_bound"``,
/// ``"non_finite_state"``, ``"control_overflow"``, ``"state_overflow"``; ``component`` 0-based or
/// ``None``; ``x`` an array; ``message``), and ``None`` otherwise.
///
/// ``method``: ``"auto"``, ``"dopri5"`` or ``"dop853"`` (``ValueError``
/// naming ``method`` otherwise).
///
/// ``landing`` (a bool; ``TypeError`` naming it otherwise): ``False`` turns
/// off the implicit discretization's landing, the deadbeat row held over the
/// last samples before ``Tc`` (``ValueError`` naming ``landing`` with
/// ``mode="continuous"`` or the explicit discretization).
#[pyfunction]
#[pyo3(signature = (controller, x0, t_end, disturbance, mode, h, rtol, atol, t_start,
    origin_cutoff, grid_dt, noise, u_sat, settle_eps, divergence_bound, discretization, method,
    max_memory, landing))]
#[allow(clippy::too_many_arguments)]
fn _simulate<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    x0: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::args::name::t_end)] t_end: f64,
    disturbance: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = crate::args::name::mode)] mode: String,
    #[pyo3(from_py_with = crate::args::name::h)] h: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::rtol)] rtol: f64,
    #[pyo3(from_py_with = crate::args::name::atol)] atol: f64,
    #[pyo3(from_py_with = crate::args::name::t_start)] t_start: f64,
    #[pyo3(from_py_with = crate::args::name::origin_cutoff)] origin_cutoff: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::grid_dt)] grid_dt: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::noise)] noise: Option<(f64, u64)>,
    #[pyo3(from_py_with = crate::args::name::u_sat)] u_sat: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::settle_eps)] settle_eps: Vec<f64>,
    #[pyo3(from_py_with = crate::args::name::divergence_bound)] divergence_bound: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::discretization)] discretization: String,
    #[pyo3(from_py_with = crate::args::name::method)] method: String,
    max_memory: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = crate::args::name::landing)] landing: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let mode = mode.as_str();
    let discretization = discretization.as_str();
    let method = method.as_str();
    let method = method_of(method)?;
    let limit = memory_limit(max_memory)?;
    let (ctrl, py_law) = controller_of(controller)?;
    let x0 = state_arg(x0, "x0", ctrl.n())?;
    let dist = disturbance_of(disturbance)?;
    let opts = SimOptions {
        t_start,
        grid_dt,
        divergence_bound,
        method,
        ..run_options(t_end, rtol, atol, origin_cutoff, settle_eps)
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
    // Invalid options are the simulator's to report, naming the option.
    let span = opts.t_end - opts.t_start;
    let valid =
        opts.validate().is_ok() && sampling.sampling().is_none_or(|s| s.validate(span).is_ok());
    if valid {
        check_memory(MemoryEstimate::run(ctrl.n(), &opts, &sampling), limit)?;
    }
    let python = py_law || matches!(dist, SimDisturbance::Python(_));
    let _ = pending::take();
    let r = if python {
        ctrl.simulate(&dist, &x0, &opts, &sampling)
            .map_err(sim_err)?
    } else {
        interruptible(py, opts, |opts| ctrl.simulate(&dist, &x0, opts, &sampling))?
    };
    if let Some(e) = pending::take() {
        return Err(e);
    }
    let d = PyDict::new(py);
    d.set_item("steps", traj_dict(py, r.steps)?)?;
    match r.grid {
        Some(g) => d.set_item("grid", traj_dict(py, g)?)?,
        None => d.set_item("grid", py.None())?,
    }
    let settling = PyDict::new(py);
    for s in r.settling {
        settling.set_item(s.eps, s.t)?;
    }
    d.set_item("settling", settling)?;
    d.set_item("max_abs_u", r.max_abs_u)?;
    d.set_item("max_kappa", r.max_kappa)?;
    let n = r.x_end.len();
    d.set_item("x_end", array_out(py, r.x_end, &[n])?)?;
    let s = PyDict::new(py);
    s.set_item("rhs_evals", r.stats.ode.rhs_evals)?;
    s.set_item("accepted", r.stats.ode.accepted)?;
    s.set_item("rejected", r.stats.ode.rejected)?;
    s.set_item("starts", r.stats.ode.starts)?;
    s.set_item("control_evals", r.stats.control_evals)?;
    s.set_item("sigma_evals", r.stats.sigma_evals)?;
    s.set_item("mode_changes", r.stats.mode_changes)?;
    s.set_item("samples", r.stats.samples)?;
    d.set_item("stats", s)?;
    d.set_item("notes", PyList::new(py, r.notes)?)?;
    match r.divergence {
        Some(dv) => d.set_item("divergence", divergence_dict(py, dv)?)?,
        None => d.set_item("divergence", py.None())?,
    }
    d.set_item("mode", mode)?;
    Ok(d)
}

/// A divergence as a dict (made a `ptc.Divergence` by `ptc.simulate`): the
/// reason's name as in the `ptc` command's JSON, but `component` 0-based
/// (`None` for a control overflow).
fn divergence_dict<'py>(py: Python<'py>, dv: Divergence) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("message", dv.to_string())?;
    d.set_item("t", dv.t)?;
    d.set_item("reason", dv.reason.name())?;
    d.set_item("component", dv.component())?;
    let n = dv.x.len();
    d.set_item("x", array_out(py, dv.x, &[n])?)?;
    d.set_item("u", dv.u)?;
    d.set_item("bound", dv.bound)?;
    d.set_item("kappa", dv.kappa)?;
    d.set_item("max_kappa", dv.max_kappa)?;
    d.set_item("h", dv.h)?;
    d.set_item("min_norm", dv.min_norm)?;
    d.set_item("t_min", dv.t_min)?;
    Ok(d)
}

/// Adds `_simulate` to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_simulate, m)?)
}
