//! The closed loop's right-hand side in the controller's coordinates: what
//! the continuous simulator integrates.
//!
//! The simulator integrates the state `e` the controller sees (the chain
//! coordinates, or the tracking error in them), so that the Filippov sliding
//! logic, which works on the controller's surface `σ(t, e) = 0`, is the same
//! for every plant. A plant whose state is not the chain's supplies `e'` as
//! its own dynamics pushed through its change of coordinates
//! ([`crate::plant`]); the chain of integrators is [`IntegratorChain`].

use super::plant::chain;
use nalgebra::SVector;

/// `e' = F(t, e, w, δ)`: the closed loop in the controller's coordinates `e`
/// with the controller's output `w` and the matched disturbance `δ(t)`.
///
/// Implementations make the chain `e_i' = e_{i+1}`, `e_n' = w + π` (with
/// `π` the disturbance as the chain sees it, [`ChainDynamics::chain_disturbance`])
/// up to rounding; the sliding motion is computed on that chain.
pub trait ChainDynamics<const N: usize>: Sync {
    /// `e'` at `(t, e)` for the controller output `w` and disturbance `delta`.
    fn rhs(&self, t: f64, e: &SVector<f64, N>, w: f64, delta: f64) -> SVector<f64, N>;

    /// `π`, the disturbance `delta` as it reaches the chain's last integrator
    /// at `(t, e)` (`π = δ` for the chain; `π = g(t, x) δ` for a normal form).
    fn chain_disturbance(&self, t: f64, e: &SVector<f64, N>, delta: f64) -> f64;

    /// `false` where the plant's feedback is not defined at `(t, e)` (a
    /// normal form's `|g| < g_min`, a user model's error): asked along the
    /// sliding motion, whose field is the chain's and does not evaluate the
    /// plant; the run then stops there.
    #[inline]
    fn admissible(&self, t: f64, e: &SVector<f64, N>) -> bool {
        let _ = (t, e);
        true
    }
}

/// The chain of integrators itself, `e' = (e_2, …, e_n, w + δ)`: the
/// simulators' default plant (the paper's).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegratorChain;

impl<const N: usize> ChainDynamics<N> for IntegratorChain {
    #[inline]
    fn rhs(&self, _t: f64, e: &SVector<f64, N>, w: f64, delta: f64) -> SVector<f64, N> {
        chain(e, w + delta)
    }

    #[inline]
    fn chain_disturbance(&self, _t: f64, _e: &SVector<f64, N>, delta: f64) -> f64 {
        delta
    }
}
