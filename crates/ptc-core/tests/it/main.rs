//! Integration tests of ptc-core: one test crate, one module per concept.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::needless_range_loop,
    missing_docs
)]

mod common;

mod basin_implicit;
mod bhat_bernstein;
mod closed_loop_linear;
mod design;
mod design_sampled;
mod discrete;
mod exact_q;
mod fallback;
mod floor;
mod fuzz;
mod gain;
mod gammas;
mod implicit_aldana;
mod implicit_line;
mod landing;
mod laws;
mod plant_closed_loop;
mod plant_linear;
mod plant_multi_chain;
mod plant_normal_form;
mod plant_reference;
mod plant_rk4;
mod plant_tracking;
mod properties;
mod ticks;
