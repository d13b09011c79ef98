//! The autonomous laws `w_L0` that the method redesigns (docs/method.md §5;
//! the paper's §4, Corollaries 3–5), and the trait through which any law (the paper's or a user's)
//! plugs into the controller.
//!
//! A law is evaluated as `w(z, κ)`: inside the window the controller passes
//! the `z` coordinates of the auxiliary system and the current gain `κ(t)`
//! (a law that must dominate the disturbance sees it scaled by `κ⁻ⁿ`); used
//! autonomously, as `u = w(x)` or as the post-window law `w_L`, it gets
//! `z = x` and `κ = 1`.

mod aldana_lopez;
mod basin;
mod bhat_bernstein;
mod implicit;
mod linear;
mod user;

pub use aldana_lopez::{AldanaLopezLaw, AldanaLopezParams};
pub use basin::BasinLaw;
pub use bhat_bernstein::BhatBernsteinLaw;
pub use implicit::ImplicitLine;
pub use linear::LinearLaw;
pub use user::FnLaw;

use crate::real::Real;
use nalgebra::SVector;

/// An autonomous stabiliser `w` of the chain of `N` integrators
/// `z_i' = z_{i+1}`, `z_n' = w(z) + π`.
///
/// Implement [`Law::eval`]; the other methods describe the law to the
/// controller (design checks, fast paths) and to the simulator.
pub trait Law<T: Real, const N: usize> {
    /// `w(z, κ)`. `kappa` is the gain at which the law is evaluated: `κ(t)`
    /// inside the window, `1` when the law is used autonomously. Must not
    /// panic; the controller sanitises whatever non-finite value it returns.
    fn eval(&self, z: &SVector<T, N>, kappa: T) -> T;

    /// If the law is linear, `w(z) = f · z`, its row `f` (the controller then
    /// uses a Horner fast path instead of [`Law::eval`], and checks Lemma 2's
    /// root condition). A law that returns `Some(f)` must have
    /// `eval(z, κ) = eval_on_side(z, κ, ±1) = f · z` for every `z` and `κ`.
    fn linear_row(&self) -> Option<SVector<T, N>> {
        None
    }

    /// `T_f`: a known upper bound of the settling time (in `τ`) of the
    /// z-system under this law, used to check `η >= 1 − exp(−α T_f)`.
    /// `None` means unknown or infinite (then the controller needs `η = 1`).
    fn settling_bound(&self) -> Option<T> {
        None
    }

    /// The switching function of a discontinuous law (`w` jumps where it
    /// changes sign), for Filippov simulation and sliding detection.
    fn switching(&self, _z: &SVector<T, N>) -> Option<T> {
        None
    }

    /// The switching surface in closed form: the `z_n` at which
    /// [`Law::switching`] vanishes given `z_1 … z_{n−1}` (the `z_n` passed
    /// in is ignored), if the law knows it. `σ` must be increasing in `z_n`,
    /// so the root is unique. `None` (the default) makes a simulator solve
    /// `σ = 0` numerically; a law that returns `Some(r)` must have
    /// `switching(z with z_n = r) ≈ 0` to a few ε of the scale of `z`
    /// (a non-finite `r` means unknown here).
    ///
    /// Aldana-López (`n = 2`):
    /// `σ = 0 ⇔ z_2 = −sig((γ1²/Tc1²)(α1 z_1 + β1 z_1³), 1/2)`.
    fn surface_last(&self, _z: &SVector<T, N>) -> Option<T> {
        None
    }

    /// A discontinuous law's continuation from one side of its switching
    /// surface: `w` evaluated as if `sign(σ) = side` (`side = ±1`). An
    /// event-driven simulator keeps the side fixed over a step so that the
    /// right-hand side is smooth within it, and changes it only at a located
    /// crossing. Continuous laws ignore `side` (the default).
    fn eval_on_side(&self, z: &SVector<T, N>, kappa: T, _side: T) -> T {
        self.eval(z, kappa)
    }

    /// The law's own solve of the implicit discretization's equation
    /// `c v − m ∈ W(z0 + e v, κ)` ([`ImplicitLine`]; `W` the law with its
    /// jumps closed): a `v` that satisfies it to working precision, or
    /// `None` (the default), and then the implicit discretization
    /// ([`ImplicitController`](crate::ImplicitController)) runs its
    /// law-agnostic bracketing solve. Override it when the law's structure
    /// gives the root in fewer law evaluations than a bracketing solve
    /// (derivatives, a switching surface in closed form); the result must
    /// be a root the bracketing solve could return (where the root is
    /// unique, that one), finite, and the call must not panic.
    fn implicit_along(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        let _ = line;
        None
    }
}

impl<T: Real, const N: usize, L: Law<T, N> + ?Sized> Law<T, N> for &L {
    fn eval(&self, z: &SVector<T, N>, kappa: T) -> T {
        (**self).eval(z, kappa)
    }
    fn linear_row(&self) -> Option<SVector<T, N>> {
        (**self).linear_row()
    }
    fn settling_bound(&self) -> Option<T> {
        (**self).settling_bound()
    }
    fn switching(&self, z: &SVector<T, N>) -> Option<T> {
        (**self).switching(z)
    }
    fn surface_last(&self, z: &SVector<T, N>) -> Option<T> {
        (**self).surface_last(z)
    }
    fn eval_on_side(&self, z: &SVector<T, N>, kappa: T, side: T) -> T {
        (**self).eval_on_side(z, kappa, side)
    }
    fn implicit_along(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        (**self).implicit_along(line)
    }
}
