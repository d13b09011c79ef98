//! Plants beyond the chain of integrators, and tracking (docs/method.md §9).
//!
//! The controllers of this crate drive the chain `z_i' = z_{i+1}`,
//! `z_n' = v + π` (`|π| <= L`). This module maps other problems onto it:
//!
//! | file | what | chain disturbance `π` |
//! |---|---|---|
//! | `reference` | [`Reference`]: `r, r', …, r⁽ⁿ⁾` at `t`; [`PolynomialReference`], [`SineReference`], [`FnReference`] | — |
//! | `tracking` | [`Tracking`]: `e = x − r`, `u = r⁽ⁿ⁾ + C(t, e)` | `δ` |
//! | `linear` | [`LinearPlant`]: `x' = A x + b (u + δ)`, `z = T x`, `u = v − k·z` | `δ` |
//! | `linear_feedback` | [`LinearFeedback`]: a chain controller on the linear plant's state | `δ` |
//! | `normal_form` | [`NormalForm`]: `x_n' = f + g (u + δ)`, `u = (v − f)/g`; [`NormalFormFeedback`], [`FeedbackLinearized`] | `g δ` |
//! | `multi_chain` | [`MultiChain`]: `m` chains of order `N`; [`MultiNormalForm`]: `u = G⁻¹ (v − f)`; [`MultiNormalFormFeedback`], [`MultiLinearized`] | `G δ` |
//! | `error` | [`PlantError`] | |
//!
//! Everything is `no_std`, allocation-free and fixed-size, for `f32` and
//! `f64`: constructors validate, the per-sample calls never fail, panic or
//! return NaN (their safe outputs are documented on each call; the rule is
//! `0` for a non-finite input or a singular model, `±MAX` for an overflow).
//!
//! A linear plant composes by hand, per sample (or with [`LinearFeedback`]):
//!
//! ```
//! use ptc_core::plant::LinearPlant;
//! use ptc_core::{examples, Controller};
//! use nalgebra::{Matrix3, Vector3};
//! // a DC motor (θ, ω, i): J = 0.01, b = 0.1, K = 0.01, R = 1, L = 0.5
//! let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, -10.0, 1.0, 0.0, -0.02, -2.0);
//! let plant = LinearPlant::new(a, Vector3::new(0.0, 0.0, 2.0))?;
//! let ctrl = examples::linear::<f64>()?;
//! let x = Vector3::new(1.0, 0.0, 0.0);
//! let z = plant.to_chain(&x);
//! let u = plant.input(&z, ctrl.control(0.0, &z));
//! assert!(u.is_finite());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod linear;
mod linear_feedback;
mod multi_chain;
mod normal_form;
mod reference;
mod safe;
mod tracking;

pub use error::PlantError;
pub use linear::LinearPlant;
pub use linear_feedback::LinearFeedback;
pub use multi_chain::{MultiChain, MultiLinearized, MultiNormalForm, MultiNormalFormFeedback};
pub use normal_form::{FeedbackLinearized, NormalForm, NormalFormFeedback};
pub use reference::{FnReference, PolynomialReference, Reference, ReferenceSample, SineReference};
pub use tracking::Tracking;
