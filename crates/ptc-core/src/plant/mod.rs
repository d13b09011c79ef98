//! Plants beyond the chain of integrators, and tracking (docs/method.md §9).
//!
//! The controllers of this crate drive the chain `z_i' = z_{i+1}`,
//! `z_n' = v + π` (`|π| <= L`). This module maps other problems onto it:
//!
//! | file | what | chain disturbance `π` |
//! |---|---|---|
//! | `linear` | [`LinearPlant`]: `x' = A x + b (u + δ)`, `z = T x`, `u = v − k·z` | `δ` |
//! | `error` | [`PlantError`] | |
//!
//! Everything is `no_std`, allocation-free and fixed-size, for `f32` and
//! `f64`: constructors validate, the per-sample calls never fail, panic or
//! return NaN (their safe outputs are documented on each call).

mod error;
mod gauss_jordan;
mod linear;
mod safe;

pub use error::PlantError;
pub use linear::LinearPlant;
