//! # ptc-py: the `ptc` Python package's native module `ptc._ptc`
//!
//! PyO3 + rust-numpy bindings of `ptc-core`, built by maturin into an abi3
//! wheel (CPython >= 3.11). The Python-facing API is documented in
//! `python/ptc/_ptc.pyi`; this crate is its implementation.
//!
//! ## How the plant order `n` is chosen at run time
//!
//! ptc-core is generic over a const `N`; the bindings read `n` at run time.
//! The step from one to the other is ptc-sim's run-time layer
//! `ptc_sim::dynamic`, shared with the `ptc` command:
//!
//! * a built-in law class holds its `LawSpec` (and the law built at its
//!   order, a `DynLaw`, for `__call__`); a Python callable is a
//!   [`py_fn_law::PyFnLaw`], a `SliceLaw` of any (or a declared) order;
//! * a controller class builds a `ControllerSpec` from its laws
//!   (`LawSource`s) and keeps the `Arc<dyn DynController>` it builds, whose
//!   `simulate` and `sweep` return `RunOutput` and `SweepOutput`;
//! * the layer's typed errors become Python exceptions in [`errors`],
//!   named after the arguments (`law`, `post_law`, `n`).
//!
//! ## Module tree
//!
//! Each module imports only modules listed below it (a folder's `mod.rs`
//! imports only its own files, and no file imports its `mod.rs`), so the
//! imports form no cycle:
//!
//! ```text
//! lib                      registers the classes and functions
//! ├── sim                  the simulator bindings
//! │   ├── simulate         _simulate, result dicts
//! │   ├── sweep            _sweep, chunked and serial sweeps
//! │   ├── interruption     Ctrl-C: signal polling from the run
//! │   ├── options          the SimOptions both take
//! │   ├── disturbances     Disturbance class, the `disturbance` argument
//! │   └── sim_disturbance  SimDisturbance: built-in or Python delta(t)
//! ├── functions
//! │   ├── auxiliary        aux_coefficients, q_matrix, q_inverse
//! │   └── design           design_*
//! ├── controller           controller_of
//! │   ├── predefined       PredefinedTimeController
//! │   ├── autonomous       AutonomousController
//! │   ├── batch            control / diagnostics over batches
//! │   ├── build            ControllerSpec of the classes, build
//! │   └── z_coordinates    z = Q^-1 Omega(t)^-1 x over batches
//! ├── laws                 the list of law classes: register, extract_law
//! │   ├── linear           LinearLaw
//! │   ├── basin            BasinLaw
//! │   ├── aldana_lopez     AldanaLopezLaw
//! │   ├── builtin_class    BuiltinLaw (the Python class; subclassed in laws.py)
//! │   ├── python           PythonLaw
//! │   ├── params           the keyword arguments as a serde Deserializer
//! │   ├── builtin          BuiltinLaw: what a built-in law class holds
//! │   └── law_class        LawClass: the law a class gives a controller
//! ├── gain                 TimeBaseGenerator
//! ├── py_fn_law            PyFnLaw: a Python callable as a SliceLaw
//! └── leaves: order (N_MAX, with_n!, check_order) → errors → pending;
//!     arrays → errors; fmt; vectors
//! ```

pub mod args;
pub mod arrays;
pub mod controller;
pub mod errors;
pub mod fmt;
pub mod functions;
pub mod gain;
pub mod laws;
pub mod order;
pub mod pending;
pub mod plant;
pub mod py_fn_law;
pub mod sim;
pub mod vectors;

use pyo3::prelude::*;

/// The native module `ptc._ptc` (re-exported by the pure-Python package `ptc`).
#[pymodule]
fn _ptc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("N_MAX", order::N_MAX)?;
    m.add_class::<gain::PyTimeBaseGenerator>()?;
    laws::register(m)?;
    m.add_class::<controller::predefined::PyPredefinedTimeController>()?;
    m.add_class::<controller::autonomous::PyAutonomousController>()?;
    functions::register(m)?;
    plant::register(m)?;
    sim::register(m)?;
    Ok(())
}
