//! `ptc._ptc._sweep`: the settling times of many initial states, returned
//! as a dict (made a `ptc.SweepResult` by `ptc.sweep`), and
//! `ptc._ptc._run_cases`: runs each under its own disturbance (the
//! population of `ptc.worst_case`).

use crate::arrays::{array_out, States};
use crate::controller::controller_of;
use crate::errors::{positive, value_err};
use crate::pending;
use crate::plant::plant_class::PyPlant;
use crate::plant::reference_class::PyReference;
use crate::sim::disturbances::{disturbance_of, PyDisturbance};
use crate::sim::options::{run_options, sim_mode};
use crate::sim::sim_disturbance::SimDisturbance;
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance};
use ptc_sim::dynamic::{
    record_of_output, run_cases, BuiltPlant, BuiltReference, DynController, SimMode, SweepOutput,
};
use ptc_sim::sweep::{FailureKind, RunColumns, SweepSettings, ThreadCount, MAX_FAILURES};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::time::Instant;

/// A sweep as a dict (use :func:`ptc.sweep`, which has the defaults and
/// passes every argument; the dict becomes a ``ptc.SweepResult``).
/// ``progress(done, total)`` is called with the GIL between chunks.
#[pyfunction]
#[pyo3(signature = (controller, x0s, t_end, disturbance, eps, ubst, threads, rtol, atol,
    origin_cutoff, mode, h, discretization, settle_eps, noise, u_sat, divergence_bound, progress,
    landing, plant=None, reference=None))]
#[allow(clippy::too_many_arguments)]
fn _sweep<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    x0s: &Bound<'py, PyAny>,
    #[pyo3(from_py_with = crate::args::name::t_end)] t_end: f64,
    disturbance: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = crate::args::name::eps)] eps: f64,
    #[pyo3(from_py_with = crate::args::name::ubst)] ubst: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::threads)] threads: Option<usize>,
    #[pyo3(from_py_with = crate::args::name::rtol)] rtol: f64,
    #[pyo3(from_py_with = crate::args::name::atol)] atol: f64,
    #[pyo3(from_py_with = crate::args::name::origin_cutoff)] origin_cutoff: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::mode)] mode: String,
    #[pyo3(from_py_with = crate::args::name::h)] h: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::discretization)] discretization: String,
    #[pyo3(from_py_with = crate::args::name::settle_eps)] settle_eps: Vec<f64>,
    #[pyo3(from_py_with = crate::args::name::noise)] noise: Option<(f64, u64)>,
    #[pyo3(from_py_with = crate::args::name::u_sat)] u_sat: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::divergence_bound)] divergence_bound: Option<f64>,
    progress: Option<&Bound<'py, PyAny>>,
    #[pyo3(from_py_with = crate::args::name::landing)] landing: bool,
    plant: Option<&Bound<'py, PyPlant>>,
    reference: Option<&Bound<'py, PyReference>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mode = mode.as_str();
    let discretization = discretization.as_str();
    let (ctrl, py_law) = controller_of(controller)?;
    let plant = match (plant, reference) {
        (None, None) => None,
        (p, r) => Some((
            p.map_or(BuiltPlant::Chain, |p| p.get().built.clone()),
            r.map(|r| r.get().built.clone()).unwrap_or_default(),
        )),
    };
    positive("eps", eps)?;
    let n = plant
        .as_ref()
        .map_or(ctrl.n(), |(p, _)| p.state_len(ctrl.n()));
    let states = States::parse(x0s, "x0s", Some(n))?;
    let flat: Vec<f64> = states.view()?.iter().copied().collect();
    if flat.iter().any(|v| !v.is_finite()) {
        return Err(value_err("x0s", "must be finite (no NaN or inf)"));
    }
    let m = flat.len() / n.max(1);
    let dist = disturbance_of(disturbance)?;
    let mut opts = run_options(
        t_end,
        rtol,
        atol,
        origin_cutoff,
        thresholds(&settle_eps, eps),
    );
    opts.divergence_bound = divergence_bound;
    let mode = sim_mode(
        mode,
        h,
        noise,
        u_sat,
        divergence_bound,
        discretization,
        landing,
    )?;
    if let SimMode::Sampled(s) = &mode {
        s.validate(opts.t_end - opts.t_start)
            .map_err(PyValueError::new_err)?;
    }
    let python = py_law || matches!(dist, SimDisturbance::Python(_));
    if let Some((p, r)) = &plant {
        if python || p.is_user() || matches!(r, BuiltReference::User(_)) {
            return Err(value_err(
                "plant",
                "a sweep with a plant or a reference runs native models only (no Python-written law, disturbance, plant or reference)",
            ));
        }
    }
    let job = SweepJob {
        plant: plant.as_ref(),
        ctrl: ctrl.as_ref(),
        dist: &dist,
        flat: &flat,
        width: n,
        opts: &opts,
        mode: &mode,
        eps,
        progress,
    };
    let mut out: SweepOutput = if python {
        serial_sweep(&job)?
    } else {
        chunked_sweep(py, &job, threads)?
    };
    out.set_slack(ubst);
    let d = PyDict::new(py);
    d.set_item("x0", array_out(py, flat, &[m, n])?)?;
    // The settling times for `eps` are the column of `eps` (NaN: none),
    // the same array: a sweep of 10^7 states holds each column once.
    let k_eps = out.runs.settle_eps.iter().position(|&e| e == eps);
    let runs = std::mem::take(&mut out.runs);
    columns_into(py, &d, runs)?;
    match k_eps {
        Some(k) => {
            let col = d
                .get_item("settle_at")?
                .ok_or_else(|| PyValueError::new_err("settle_at missing"))?
                .get_item(k)?;
            d.set_item("settle", col)?;
        }
        None => d.set_item("settle", array_out(py, vec![f64::NAN; m], &[m])?)?,
    }
    d.set_item("max_settle", out.max_settle)?;
    match out.argmax {
        Some(a) => d.set_item("argmax", array_out(py, a, &[n])?)?,
        None => d.set_item("argmax", py.None())?,
    }
    d.set_item("slack", out.slack)?;
    d.set_item("unsettled", out.unsettled)?;
    d.set_item("failures", PyList::new(py, out.failures)?)?;
    d.set_item("n_failed", out.n_failed)?;
    d.set_item("note", out.note)?;
    d.set_item("rhs_evals", out.rhs_evals)?;
    d.set_item("eps", eps)?;
    d.set_item("ubst", ubst)?;
    Ok(d)
}

/// The settling thresholds of a sweep: `extra`, then `eps` if it is not
/// among them (the order of the `settle_at` columns).
fn thresholds(extra: &[f64], eps: f64) -> Vec<f64> {
    let mut all = extra.to_vec();
    if !all.contains(&eps) {
        all.push(eps);
    }
    all
}

/// Puts the per-run columns into `d` (each moved into its array, not
/// copied): `settle_eps` (list), `settle_at` (a list of arrays of shape
/// `(m,)`, one per threshold), `max_abs_u`, `max_kappa`, `final_norm`
/// (shape `(m,)`), and the failure rows `failed_index`, `failed_kind`
/// (codes into `failure_kinds`), `failed_t`.
fn columns_into<'py>(py: Python<'py>, d: &Bound<'py, PyDict>, c: RunColumns) -> PyResult<()> {
    let m = c.len();
    d.set_item("settle_eps", PyList::new(py, &c.settle_eps)?)?;
    let cols = c
        .settle_at
        .into_iter()
        .map(|col| array_out(py, col, &[m]))
        .collect::<PyResult<Vec<_>>>()?;
    d.set_item("settle_at", PyList::new(py, cols)?)?;
    d.set_item("max_abs_u", array_out(py, c.max_abs_u, &[m])?)?;
    d.set_item("max_kappa", array_out(py, c.max_kappa, &[m])?)?;
    d.set_item("final_norm", array_out(py, c.final_norm, &[m])?)?;
    let f = c.failed.len();
    let index: Vec<f64> = c.failed.iter().map(|r| r.index as f64).collect();
    let kind: Vec<f64> = c.failed.iter().map(|r| f64::from(r.kind.code())).collect();
    let t: Vec<f64> = c.failed.iter().map(|r| r.t).collect();
    d.set_item("failed_index", array_out(py, index, &[f])?)?;
    d.set_item("failed_kind", array_out(py, kind, &[f])?)?;
    d.set_item("failed_t", array_out(py, t, &[f])?)?;
    let names: Vec<&str> = FailureKind::ALL.iter().map(|k| k.name()).collect();
    d.set_item("failure_kinds", PyList::new(py, names)?)?;
    Ok(())
}

/// What a sweep runs: every row of `flat` (row-major, `width` columns)
/// as an initial state, with the simulator `mode` and the settling
/// threshold `eps`.
struct SweepJob<'a> {
    /// The plant and the reference, for a sweep of a plant's states.
    plant: Option<&'a (BuiltPlant, BuiltReference)>,
    ctrl: &'a dyn DynController,
    dist: &'a SimDisturbance,
    flat: &'a [f64],
    /// The state length (the columns of `flat`).
    width: usize,
    opts: &'a SimOptions,
    mode: &'a SimMode,
    eps: f64,
    progress: Option<&'a Bound<'a, PyAny>>,
}

/// Calls the sweep's `progress(done, total)`, if given (with the GIL); an
/// exception it raises stops the sweep.
fn report(job: &SweepJob<'_>, done: usize, total: usize) -> PyResult<()> {
    if let Some(p) = job.progress {
        p.call1((done, total))?;
    }
    Ok(())
}

/// The wall time each chunk of a native sweep aims at. Between chunks the
/// GIL is taken back to check for signals, so Ctrl-C stops a long sweep
/// (with `KeyboardInterrupt`) about this long after it is pressed, once the
/// runs in flight have finished.
const SWEEP_CHUNK_SECS: f64 = 0.1;

/// A native sweep with the GIL released, in chunks of initial states sized
/// (from the previous chunk's wall time) to take about [`SWEEP_CHUNK_SECS`]
/// each, with `py.check_signals()` between chunks. The chunks' results are
/// merged as one sweep's ([`SweepOutput::absorb`]).
fn chunked_sweep(
    py: Python<'_>,
    job: &SweepJob<'_>,
    threads: Option<usize>,
) -> PyResult<SweepOutput> {
    let n = job.width.max(1);
    // Capped once for the whole sweep, so that a short last chunk adds no note.
    let count = threads.map(|t| ThreadCount::for_machine(t, job.flat.len() / n));
    let threads = count.as_ref().map(|c| c.used);
    let workers = threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |p| p.get()))
        .max(1);
    let mut rows = 2 * workers;
    let mut out = SweepOutput::default();
    let mut rest = job.flat;
    loop {
        // At least one chunk, so that an empty sweep still validates `opts`.
        let (chunk, tail) = rest.split_at((rows * n).min(rest.len()));
        let start = Instant::now();
        let (ctrl, dist, opts, mode, eps) = (job.ctrl, job.dist, job.opts, job.mode, job.eps);
        let plant = job.plant;
        let part = py
            .detach(|| {
                let settings = SweepSettings {
                    threads,
                    ..SweepSettings::new(eps)
                };
                match plant {
                    None => ctrl.sweep(dist, chunk, opts, mode, settings),
                    Some((p, r)) => ctrl.sweep_plant(p, r, dist, chunk, opts, mode, settings),
                }
            })
            .map_err(PyValueError::new_err)?;
        let per_row = start.elapsed().as_secs_f64() / (chunk.len() / n).max(1) as f64;
        // The settling times are also the column of `eps`: kept once.
        let mut part = part;
        part.settle = Vec::new();
        out.absorb(part);
        report(job, out.runs.len(), job.flat.len() / n)?;
        rest = tail;
        if rest.is_empty() {
            break;
        }
        py.check_signals()?;
        let fit = if per_row > 0.0 {
            (SWEEP_CHUNK_SECS / per_row) as usize
        } else {
            usize::MAX
        };
        rows = fit.clamp(workers, rows.saturating_mul(4).max(workers));
    }
    out.note = count.and_then(|c| c.note);
    Ok(out)
}

/// The sweep of a run involving a Python callable: one run after the other
/// on this thread, holding the GIL; an exception of the callable propagates.
fn serial_sweep(job: &SweepJob<'_>) -> PyResult<SweepOutput> {
    let mut opts = job.opts.clone();
    opts.record_steps = false;
    opts.validate().map_err(PyValueError::new_err)?;
    let n = job.ctrl.n().max(1);
    let total = job.flat.len() / n;
    let mut out = SweepOutput {
        runs: RunColumns::new(opts.settle_eps.clone(), total),
        ..SweepOutput::default()
    };
    let _ = pending::take();
    for (i, x0) in job.flat.chunks_exact(n).enumerate() {
        let r = job.ctrl.simulate(job.dist, x0, &opts, job.mode);
        if let Some(e) = pending::take() {
            return Err(e);
        }
        let rec = record_of_output(&r, &opts.settle_eps, |e| {
            format!("x0 = {}: {e}", ptc_sim::readable::state(x0))
        });
        let ts = rec.settle_time(&opts.settle_eps, job.eps);
        match &rec.failure {
            None => {
                out.rhs_evals += rec.rhs_evals;
                match ts {
                    None => out.unsettled += 1,
                    Some(t) => {
                        if out.max_settle.is_none_or(|m| t > m) {
                            out.max_settle = Some(t);
                            out.argmax = Some(x0.to_vec());
                        }
                    }
                }
            }
            Some((_, _, message)) => {
                out.n_failed += 1;
                if out.failures.len() < MAX_FAILURES {
                    out.failures.push(message.clone());
                }
            }
        }
        out.runs.push(i, rec);
    }
    report(job, total, total)?;
    Ok(out)
}

/// The per-run columns of runs each under its own built-in disturbance
/// (`ptc.worst_case`'s population): row `i` of `x0s` under
/// `disturbances[i]` (one for every row if a single one, zero if none), in
/// parallel with the GIL released (a Python law: one after the other,
/// holding it). Returns a dict as `_sweep`'s columns.
#[pyfunction]
#[pyo3(signature = (controller, x0s, disturbances, t_end, eps, threads, rtol, atol,
    origin_cutoff, mode, h, discretization))]
#[allow(clippy::too_many_arguments)]
fn _run_cases<'py>(
    py: Python<'py>,
    controller: &Bound<'py, PyAny>,
    x0s: &Bound<'py, PyAny>,
    disturbances: Vec<Bound<'py, PyDisturbance>>,
    #[pyo3(from_py_with = crate::args::name::t_end)] t_end: f64,
    #[pyo3(from_py_with = crate::args::name::eps)] eps: f64,
    #[pyo3(from_py_with = crate::args::name::threads)] threads: Option<usize>,
    #[pyo3(from_py_with = crate::args::name::rtol)] rtol: f64,
    #[pyo3(from_py_with = crate::args::name::atol)] atol: f64,
    #[pyo3(from_py_with = crate::args::name::origin_cutoff)] origin_cutoff: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::mode)] mode: String,
    #[pyo3(from_py_with = crate::args::name::h)] h: Option<f64>,
    #[pyo3(from_py_with = crate::args::name::discretization)] discretization: String,
) -> PyResult<Bound<'py, PyDict>> {
    let mode = mode.as_str();
    let discretization = discretization.as_str();
    positive("eps", eps)?;
    let (ctrl, py_law) = controller_of(controller)?;
    let n = ctrl.n();
    let states = States::parse(x0s, "x0s", Some(n))?;
    let flat: Vec<f64> = states.view()?.iter().copied().collect();
    if flat.iter().any(|v| !v.is_finite()) {
        return Err(value_err("x0s", "must be finite (no NaN or inf)"));
    }
    let dists: Vec<BuiltinDisturbance> = disturbances.iter().map(|d| d.get().builtin()).collect();
    let refs: Vec<&dyn Disturbance> = dists.iter().map(|d| d as &dyn Disturbance).collect();
    let opts = run_options(t_end, rtol, atol, origin_cutoff, vec![eps]);
    let mode = sim_mode(mode, h, None, None, None, discretization, true)?;
    let cols = if py_law {
        let _ = pending::take();
        let mut cols = RunColumns::new(opts.settle_eps.clone(), flat.len() / n.max(1));
        for (i, x0) in flat.chunks_exact(n.max(1)).enumerate() {
            let d = match refs.as_slice() {
                [] => &BuiltinDisturbance::Zero as &dyn Disturbance,
                [one] => *one,
                many => many.get(i).copied().ok_or_else(|| {
                    value_err("disturbances", "give one, or one per initial state")
                })?,
            };
            let mut o = opts.clone();
            o.record_steps = false;
            let r = ctrl.simulate(d, x0, &o, &mode);
            if let Some(e) = pending::take() {
                return Err(e);
            }
            cols.push(i, record_of_output(&r, &o.settle_eps, |e| e.to_string()));
        }
        cols
    } else {
        py.detach(|| run_cases(ctrl.as_ref(), &refs, &flat, &opts, &mode, threads))
            .map_err(PyValueError::new_err)?
    };
    let d = PyDict::new(py);
    columns_into(py, &d, cols)?;
    Ok(d)
}

/// Whether `controller` runs a Python-written law (`PythonLaw`): its
/// sweeps then hold the GIL, and `ptc.sweep` spreads them over processes.
#[pyfunction]
fn _has_python_law(controller: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(controller_of(controller)?.1)
}

/// Checks that a sweep of `runs` runs of order `n` with `thresholds`
/// settling thresholds fits in `max_memory`
/// ([`ptc_sim::dynamic::MemoryEstimate::sweep`]); a `ValueError` naming
/// `max_memory` otherwise.
#[pyfunction]
#[pyo3(signature = (n, runs, thresholds, max_memory))]
fn _check_sweep_memory(
    n: usize,
    runs: usize,
    thresholds: usize,
    max_memory: Option<&Bound<'_, PyAny>>,
) -> PyResult<()> {
    let limit = crate::sim::options::memory_limit(max_memory)?;
    crate::sim::options::check_memory(
        ptc_sim::dynamic::MemoryEstimate::sweep(n, runs, thresholds),
        limit,
    )
}

/// Adds `_sweep`, `_run_cases`, `_has_python_law` and `_check_sweep_memory`
/// to `m`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_check_sweep_memory, m)?)?;
    m.add_function(wrap_pyfunction!(_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(_run_cases, m)?)?;
    m.add_function(wrap_pyfunction!(_has_python_law, m)?)
}
