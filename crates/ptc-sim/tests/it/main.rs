//! Integration tests of ptc-sim: one test crate, one module per concept.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    missing_docs
)]

mod common;

mod accuracy;
mod bhat_bernstein;
mod cancel;
mod firmware_controller;
mod implicit;
mod landing;
mod methods;
mod multi_chain;
mod ode_accuracy;
mod ode_dop853;
mod ode_errors;
mod ode_events;
mod ode_order;
mod ode_rodas;
mod ode_stops;
mod paper_claims;
mod plants;
mod rearm;
mod robustness;
mod row_sink;
mod sampled;
mod sampled_design;
mod surface_solve;
mod sweep;
