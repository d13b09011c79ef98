//! The simulator bindings: `ptc.disturbance.*` (the built-in disturbances),
//! `ptc._ptc._simulate` and `ptc._ptc._sweep` (wrapped by the pure-Python
//! `ptc.simulate` and `ptc.sweep`, which build the result objects).
//!
//! GIL: a run whose law and disturbance are all native releases the GIL, so
//! other Python threads run meanwhile, and stops on Ctrl-C
//! (`interruption`: the run stays on the calling thread, and its
//! `ptc_sim::ode::CancelToken` polls for signals at most every
//! `SIGNAL_POLL`); a run involving a Python callable holds it (each
//! call needs it anyway), and an exception raised by the callable
//! (`KeyboardInterrupt` included) ends the run and propagates as itself. A
//! native sweep goes in chunks with a check for signals between them, so
//! Ctrl-C stops it.

pub mod disturbances;
pub mod interruption;
pub mod options;
pub mod sim_disturbance;
pub mod simulate;
pub mod simulate_plant;
pub mod sweep;

use pyo3::prelude::*;

/// Adds the simulator's classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    disturbances::register(m)?;
    simulate::register(m)?;
    simulate_plant::register(m)?;
    sweep::register(m)
}
