//! The plant bindings: `ptc._ptc.Plant` (a plant the simulators run: the
//! chain, linear `(A, b)`, the worked examples' models, or a normal form of
//! Python callables), `ptc._ptc.Reference` (what a tracking run follows) and
//! the adapters that call Python from the simulators ([`user_calls`]).
//! `ptc.plants` and `ptc.references` wrap them in the documented classes.

pub mod plant_class;
pub mod plant_errors;
pub mod reference_class;
pub mod user_calls;

use pyo3::prelude::*;

/// Adds `Plant` and `Reference` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<plant_class::PyPlant>()?;
    m.add_class::<reference_class::PyReference>()
}
