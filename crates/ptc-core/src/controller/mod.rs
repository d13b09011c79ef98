//! The predefined-time controller of Theorem 1 (docs/method.md §4; the
//! paper's §3)
//!
//! ```text
//! u(t) = κ(t)ⁿ · υ(Ω(t)⁻¹ x)    for t ∈ [t0, t0 + Tc)
//! u(t) = w_L(x)                  otherwise
//! υ(y) = w_L0(z) + a_n z_1 + … + a_1 z_n,   z = Q⁻¹ y        (Proposition 1)
//! ```
//!
//! and the autonomous controller `u = w(x)` that the paper compares it with.
//!
//! The per-sample call is total: it never panics and never returns NaN or
//! ±inf. Numerically, `y = Ω⁻¹ x` is formed by multiplying with `1/κ` (which
//! is computed directly as `α Tc/η − α (t − t0)` and stays finite), and
//! `κⁿ υ` by `n` successive multiplications of `υ` by `κ`, so nothing
//! overflows before the result itself would. For a linear `w_L0` the whole
//! law collapses to `u = Σ g_i κ^(n−i+1) x_i` with `g = (f + ā)ᵀ Q⁻¹`
//! precomputed, evaluated by Horner's rule in `κ` (2n flops).
//!
//! What the output does at the edges (each case is flagged in
//! [`Saturation`]):
//! * `κ` saturates at the gain's `kappa_max` (needed when `η = 1`, where
//!   `κ → ∞` at `Tc`);
//! * `u` is clamped to `±u_max` (default: the type's `MAX`), an infinite
//!   intermediate result giving `±u_max`;
//! * if the arithmetic produced NaN (an overflow `∞ − ∞` for astronomically
//!   large states) the law is re-evaluated at `x · 2⁻⁶⁴` (then `x · 2⁻¹²⁸`)
//!   and `±u_max` is returned with that sign, or `0` if that is NaN too;
//! * a non-finite state (a failed sensor) gives `u = 0`.
//!
//! | file | what |
//! |---|---|
//! | `traits` | [`Controller`] (what firmware calls) and [`SwitchingController`] (what a simulator adds) |
//! | `output` | the output stage: [`Saturation`], [`Diagnostics`], clamping and sanitising |
//! | `predefined` | [`PredefinedTimeController`], Theorem 1 |
//! | `autonomous` | [`AutonomousController`], `u = w(x)` |
//! | `state` | [`State`] (arrays in) and [`ControllerExt`], the calls that take it |
//! | `ticks` | [`TickController`], Theorem 1's controller on integer ticks since the arming |

mod autonomous;
mod output;
mod predefined;
mod state;
mod ticks;
mod traits;

pub use autonomous::AutonomousController;
pub use output::{Diagnostics, Saturation};
pub use predefined::PredefinedTimeController;
pub use state::{ControllerExt, State};
pub use ticks::TickController;
pub use traits::{Controller, GainChange, LinearForm, SwitchingController};
