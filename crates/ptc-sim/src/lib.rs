//! # ptc-sim
//!
//! Simulation support for the `ptc` project (predefined-time control of
//! chains of integrators).
//!
//! The crate currently provides [`ode`], an allocation-free (per step)
//! adaptive Dormand–Prince 5(4) integrator for `f64` states of fixed size
//! `N` (`nalgebra::SVector<f64, N>`), built for closed-loop simulation of
//! predefined-time controllers:
//!
//! * adaptive steps (Hairer's `DOPRI5` step-size controller: by default the
//!   I controller with Gustafsson's predictive bound as in `RADAU5`, PI on
//!   request), FSAL, automatic initial step (Hairer's `HINIT`), or fixed
//!   steps;
//! * 4th-order dense output (Dormand–Prince continuous extension);
//! * hard stop times that are hit exactly (bitwise) and never stepped across,
//!   with a fresh derivative evaluation after each stop, so the caller can
//!   switch the right-hand side there (e.g. at `t0 + Tc`);
//! * event location (sign changes of `g(t, y)`) on the dense output,
//!   terminal or not, with direction filtering;
//! * a per-step observer that can stop the integration early, a uniform
//!   output grid, statistics and typed errors that carry the last good
//!   state (so that a step-size collapse just before a singular time can be
//!   treated as the normal end of a phase).
//!
//! The `ptc` command line (`reproduce`, `simulate`, `design`, `sweep`) and
//! the figures it draws live in the `ptc-cli` crate, so that this library
//! (and the Python wheel built on it) carries no CLI or plotting dependency.
//!
//! The integrator never panics: every failure is an [`ode::OdeError`].

pub mod closed_loop;
pub mod dispatch;
pub mod disturbance;
pub mod dynamic;
pub mod ode;
pub mod plant;
pub mod readable;
pub mod sweep;
