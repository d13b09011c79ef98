//! Ctrl-C during a native run: the run goes on a worker thread with a
//! `ptc_sim::ode::CancelToken` while the calling thread checks for signals.

use crate::errors::sim_err;
use ptc_sim::closed_loop::{SimError, SimOptions};
use ptc_sim::dynamic::RunOutput;
use ptc_sim::ode::CancelToken;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How often the calling thread of a native run checks for signals
/// ([`interruptible`]): Ctrl-C stops the run about this long after it is
/// pressed, plus the run's own check interval (1024 integrator steps or
/// samples, well under 10 ms).
pub const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// Runs the native `run` (given `opts` with a fresh cancellation token) on a
/// scoped worker thread while the calling thread, with the GIL released,
/// waits for it in slices of [`SIGNAL_POLL`], taking the GIL back between
/// them for `py.check_signals()`. Python runs signal handlers on the main
/// thread only, inside `PyErr_CheckSignals` or the eval loop, and a thread
/// that released the GIL runs neither: so the thread that called into
/// Python (the main thread, for Ctrl-C) must be the one that polls. When a
/// handler raises (`KeyboardInterrupt`), the token is cancelled, the worker
/// joined (it returns `SimError::Cancelled` within its check interval), and
/// the handler's exception is returned. A run finishing within a slice
/// returns at once (the worker wakes the caller). Called from another
/// Python thread, `check_signals` does nothing and the run goes to its end,
/// as Python's own code would.
pub fn interruptible<F>(py: Python<'_>, opts: SimOptions, run: F) -> PyResult<RunOutput>
where
    F: FnOnce(&SimOptions) -> Result<RunOutput, SimError> + Send,
{
    interruptible_with(py, opts, run, sim_err)
}

/// [`interruptible`] for any run: its error `E` becomes a Python exception
/// by `to_py`.
pub fn interruptible_with<T, E, F>(
    py: Python<'_>,
    mut opts: SimOptions,
    run: F,
    to_py: impl FnOnce(E) -> PyErr,
) -> PyResult<T>
where
    T: Send,
    E: Send,
    F: FnOnce(&SimOptions) -> Result<T, E> + Send,
{
    let cancel = CancelToken::new();
    opts.cancel = Some(cancel.clone());
    // Set by the worker before it wakes the caller (`is_finished` becomes
    // true only later, once the thread has stored its result).
    let done = AtomicBool::new(false);
    let caller = std::thread::current();
    let joined = std::thread::scope(|s| {
        let (opts, done) = (&opts, &done);
        let worker = s.spawn(move || {
            let r = run(opts);
            done.store(true, Ordering::Release);
            caller.unpark();
            r
        });
        // (`is_finished` too: a worker that panicked sets no `done`.)
        while !done.load(Ordering::Acquire) && !worker.is_finished() {
            py.detach(|| std::thread::park_timeout(SIGNAL_POLL));
            if let Err(e) = py.check_signals() {
                cancel.cancel();
                // The run's result (`Cancelled`, or done meanwhile) is dropped.
                let _ = py.detach(|| worker.join());
                return Err(e);
            }
        }
        Ok(py.detach(|| worker.join()))
    })?;
    match joined {
        Ok(r) => r.map_err(to_py),
        Err(_) => Err(PyRuntimeError::new_err("the simulation thread panicked")),
    }
}
