//! Ctrl-C during a native run: the run goes on the calling thread with the
//! GIL released, and its `ptc_sim::ode::CancelToken` polls for signals.

use crate::errors::sim_err;
use ptc_sim::closed_loop::{SimError, SimOptions};
use ptc_sim::dynamic::RunOutput;
use ptc_sim::ode::CancelToken;
use pyo3::prelude::*;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

/// How often a native run looks for signals at most ([`interruptible`]):
/// Ctrl-C stops the run about this long after it is pressed, plus the run's
/// own check interval (1024 integrator steps or samples, well under 10 ms).
pub const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// The signal check of one native run: called at each of the run's
/// cancellation checks, it takes the GIL back for `py.check_signals()` once
/// [`SIGNAL_POLL`] has passed since the last time (or since the start), and
/// keeps the exception a handler raised.
struct SignalPoll {
    /// When signals were last checked.
    last: Mutex<Instant>,
    /// The exception a signal handler raised (`KeyboardInterrupt`).
    raised: Arc<Mutex<Option<PyErr>>>,
}

impl SignalPoll {
    /// `true` (stop the run) once a signal handler has raised.
    fn check(&self) -> bool {
        let now = Instant::now();
        {
            let mut last = self.last.lock().unwrap_or_else(PoisonError::into_inner);
            if now.duration_since(*last) < SIGNAL_POLL {
                return false;
            }
            *last = now;
        }
        match Python::attach(|py| py.check_signals()) {
            Ok(()) => false,
            Err(e) => {
                let mut raised = self.raised.lock().unwrap_or_else(PoisonError::into_inner);
                raised.get_or_insert(e);
                true
            }
        }
    }
}

/// Runs the native `run` (given `opts` with a fresh cancellation token) on
/// the calling thread with the GIL released. The token polls for signals
/// (a `SignalPoll`) at the run's cancellation checks: Python runs signal
/// handlers on the main thread only, inside `PyErr_CheckSignals` or the eval
/// loop, and a thread that released the GIL runs neither, so the run takes
/// the GIL back briefly, at most every [`SIGNAL_POLL`], to let them run.
/// When a handler raises (`KeyboardInterrupt`), the token is cancelled, the
/// run returns `SimError::Cancelled` at once, and the handler's exception is
/// returned instead. Called from another Python thread, `check_signals`
/// does nothing and the run goes to its end, as Python's own code would.
/// (No worker thread: a run costs no thread hand-off, and its result is the
/// same bit for bit on any thread.)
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
    let raised = Arc::new(Mutex::new(None));
    let poll = SignalPoll {
        last: Mutex::new(Instant::now()),
        raised: Arc::clone(&raised),
    };
    opts.cancel = Some(CancelToken::with_poll(move || poll.check()));
    let r = py.detach(|| run(&opts));
    let raised = raised.lock().unwrap_or_else(PoisonError::into_inner).take();
    match raised {
        // The run's result (`Cancelled`) is dropped.
        Some(e) => Err(e),
        None => r.map_err(to_py),
    }
}
