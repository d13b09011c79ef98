//! The plant as the sampled-data simulator sees it: stepped in its own
//! coordinates between samples under a held input, measured and fed back
//! through the controller's coordinates.

use super::plant::{chain, chain_zoh_step};
use nalgebra::SVector;

/// A plant under a zero-order hold: `x' = f(t, x, u + δ)` integrated over each
/// period with the plant input `u` held, the controller fed `e = error(t, x̃)`
/// of the measured state `x̃`, and `u = input(t, x̃, w)` from its output `w`.
pub trait HeldPlant<const N: usize>: Sync {
    /// `x' = f(t, x, u, δ)`, the plant's dynamics.
    fn rhs(&self, t: f64, x: &SVector<f64, N>, u: f64, delta: f64) -> SVector<f64, N>;

    /// The controller's coordinates `e` of the plant state `x` at `t`.
    fn error(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;

    /// The plant input `u` for the controller output `w` at the measured
    /// state `x` (before saturation).
    fn input(&self, t: f64, x: &SVector<f64, N>, w: f64) -> f64;

    /// The exact step of `x' = f(t, x, u, 0)` over `[t, t + h]`, if the plant
    /// has one in closed form (`None`: the simulator integrates).
    fn exact_step(&self, t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>>;

    /// `true` for the chain of integrators itself (the implicit
    /// discretization predicts with the chain's exact step).
    fn is_chain(&self) -> bool {
        false
    }
}

impl<const N: usize> HeldPlant<N> for super::chain_dynamics::IntegratorChain {
    #[inline]
    fn rhs(&self, _t: f64, x: &SVector<f64, N>, u: f64, delta: f64) -> SVector<f64, N> {
        chain(x, u + delta)
    }

    #[inline]
    fn error(&self, _t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        *x
    }

    #[inline]
    fn input(&self, _t: f64, _x: &SVector<f64, N>, w: f64) -> f64 {
        w
    }

    #[inline]
    fn exact_step(&self, _t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>> {
        Some(chain_zoh_step(x, u, h))
    }

    fn is_chain(&self) -> bool {
        true
    }
}
