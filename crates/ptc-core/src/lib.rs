//! # ptc-core: predefined-time control of chains of integrators
//!
//! Controllers that drive the chain `x_i' = x_{i+1}`, `x_n' = u + δ`
//! (`|δ| <= L`) to the origin **before a time `Tc` that you set**, from any
//! initial state — after D. Gómez-Gutiérrez, *On the design of non-autonomous
//! fixed-time controllers with a predefined upper bound of the settling
//! time*, Int. J. Robust Nonlinear Control, 2020 (doi 10.1002/rnc.4976).
//!
//! `#![no_std]`, no allocation, fixed size (const generic `N`), `f32` or
//! `f64` ([`Real`]). Constructors validate and return [`Result`]; the
//! per-sample [`Controller::control`] cannot fail, panic, or return NaN/inf.
//!
//! The modules follow the paper; `docs/method.md` (the project's account of
//! the method, with the corrections below derived) has a section for each:
//!
//! | module | paper | docs/method.md | what |
//! |---|---|---|---|
//! | [`gain`] | §3, eq. (TBG), Lemma 1 | §2 | the time-base generator `κ(t)`, `τ = φ(t)`, `Ω(t)` |
//! | [`auxiliary`] | §3, §4 | §3 | the auxiliary system, `a_i`, `C(A,B)`, `V`, `Q`, `Q⁻¹` |
//! | [`law`] | §4 Corollaries 3–5, Prop. 1 | §5 | `w_L0`: linear, Basin et al., Aldana-López et al., Bhat–Bernstein, yours |
//! | [`controller`] | Theorem 1 | §4 | `u = κⁿ υ(Ω⁻¹ x)` in the window, `w_L(x)` after |
//! | [`discrete`] | (sampling) | §7.8 | the implicit discretization for a zero-order hold with period `h` |
//! | [`design`] | Corollary 2, Remark 3 | §4.4 | `η`, the gain bound, the slack, choosing `α` |
//! | [`examples`] | §4 examples | §6 | Ex:Linear, Ex:Basin1, Ex:Polyakov |
//! | [`hurwitz`] | Lemma 2 | §5.1 | Routh–Hurwitz and the root condition |
//! | [`plant`] | remarks after Theorem 1 | §9 | tracking, linear `(A, b)` plants, normal forms, several chains |
//!
//! ## Features
//!
//! | feature | default | what |
//! |---|---|---|
//! | `std` | off | builds against `std` instead of `core`: no API or numeric difference (the math is the `libm` crate either way, through nalgebra; nalgebra's own `std` feature, if another crate of the build enables it, switches nalgebra's `f32`/`f64` functions to the platform's) |
//! | `serde` | off, no_std | `Serialize`/`Deserialize` on the configuration types ([`AldanaLopezParams`]), so a configuration file's schema can be the core types themselves |
//! | `defmt` | off, no_std | `defmt::Format` on [`Error`], [`Phase`], [`Saturation`], [`Diagnostics`] and [`TickClock`], for logging from firmware |
//!
//! Without features the crate is `#![no_std]` and allocation-free; it needs
//! no `libm` feature: `libm` is always its math library.
//!
//! ## Firmware: f32, arrays, ticks
//!
//! The state can be an array ([`ControllerExt::control_at`] takes `[T; N]`,
//! `SVector<T, N>` or a reference to either); nalgebra is re-exported as
//! [`nalgebra`], so a firmware crate needs no nalgebra dependency of its
//! own. A timer interrupt counts integer ticks: [`TickController`] is armed
//! at an uptime tick and evaluated at the ticks since then, so an `f32`
//! controller keeps its time resolution whatever the uptime
//! (docs/method.md §2.1).
//!
//! ```
//! use ptc_core::{examples, TickController};
//! // Ex:Basin1 in f32 on a 1 kHz tick, armed at boot + 1 h.
//! let mut ctrl = TickController::new(examples::basin::<f32>()?, 1000)?;
//! let now: u64 = 3_600_000;
//! ctrl.arm(now);
//! let x = [1.5f32, 5.0, 0.0];                    // read from the sensors
//! let u = ctrl.control(now + 10, x);             // 10 ms after the arming
//! assert!(u.is_finite());
//! # Ok::<(), ptc_core::Error>(())
//! ```
//!
//! Construction is not `const`: every constructor validates its parameters
//! and computes with them (Routh–Hurwitz, `Q⁻¹`, the Aldana-López `γ`'s by
//! `tgamma`) through the [`Real`] trait, and trait methods cannot run in a
//! `const fn` on stable Rust. Build the controller once at start-up and
//! share it with the interrupt through a
//! `static C: critical_section::Mutex<RefCell<Option<…>>>` (whose
//! initialiser `Mutex::new(RefCell::new(None))` is `const`):
//! firmware/qemu-m4f/src/bin/systick.rs is the example to copy.
//!
//! ## Formulas that differ from the printed paper
//!
//! * **T1** `A[i][i] = −α (i−1)` (the paper prints `+α(n−2)`, `+α(n−1)`).
//! * **T2** the Basin law's i-th argument is `ρ^−(i−1) z_i` (printed `ρ^(n−1) z_n`).
//! * **T3** settling time `T(x0) = (Tc/η)(1 − exp(−α 𝒯(y0)))` (the paper drops `α`
//!   and has a stray minus sign); the slack is `Tc − least UBST >= 0`.
//! * **T4** Aldana-López `ζ`: `κ⁻² L` redesigned, `L` autonomous (swapped in the text).
//! * **T5** `u = +κⁿ υ(Ω⁻¹ x)` (the proof of Theorem 1 has `−κⁿ υ`).
//! * **T6** `z_0 = Q⁻¹ Ω(0)⁻¹ x_0` in the proof of Proposition 1 (printed `Ω(0)`).
//!
//! Each is derived and checked in `docs/method.md` §8.
//!
//! ## Quickstart
//!
//! ```
//! use ptc_core::{examples, Controller};
//! use ptc_core::nalgebra::SVector;
//! let ctrl = examples::linear::<f64>()?;          // Ex:Linear, Tc = 10
//! let u = ctrl.control(0.0, &SVector::from([50.0, 50.0, 50.0]));
//! assert!(u.is_finite());
//! # Ok::<(), ptc_core::Error>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

pub mod auxiliary;
pub mod clock;
pub mod controller;
pub mod design;
pub mod discrete;
pub mod error;
pub mod examples;
pub mod fixed_log;
pub mod gain;
mod gauss_jordan;
pub mod hurwitz;
pub mod law;
pub mod plant;
pub mod real;

/// The README's Rust code blocks run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
struct ReadmeDoctests;

pub use auxiliary::AuxiliarySystem;
pub use clock::TickClock;
pub use controller::{
    AutonomousController, Controller, ControllerExt, Diagnostics, GainChange, LinearForm,
    PredefinedTimeController, Saturation, State, SwitchingController, TickController,
};
pub use discrete::{ImplicitController, ImplicitStep};
pub use error::Error;
pub use gain::{Phase, TimeBaseGenerator};
pub use law::*;
pub use nalgebra;
pub use plant::{
    FeedbackLinearized, FnReference, LinearFeedback, LinearPlant, MultiChain, MultiLinearized,
    MultiNormalForm, MultiNormalFormFeedback, NormalForm, NormalFormFeedback, PlantError,
    PolynomialReference, Reference, ReferenceSample, SineReference, Tracking,
};
pub use real::Real;
