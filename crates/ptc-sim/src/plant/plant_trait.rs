//! [`Plant`]: a single-input plant whose state need not be the chain's, with
//! its change of coordinates to the chain and its linearizing feedback.

use super::error::{PlantError, PlantFault};
use nalgebra::SVector;

/// A single-input plant `x' = F(t, x, u, δ)` of order `n = N` that a change
/// of coordinates `z = Z(t, x)` and a feedback `u = U(t, x, v)` turn into the
/// chain `z_i' = z_{i+1}`, `z_n' = v + π` (`π = P(t, x) δ`, the matched
/// disturbance as the chain sees it).
///
/// The methods that evaluate the model are fallible: a user model's error,
/// or a named condition ([`PlantError::GainBelowMin`]), stops the run and
/// comes out of it unchanged.
pub trait Plant<const N: usize>: Sync {
    /// `x' = F(t, x, u, δ)`: the plant's own dynamics.
    fn dynamics(
        &self,
        t: f64,
        x: &SVector<f64, N>,
        u: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault>;

    /// `z = Z(t, x)`, the chain coordinates of the plant state.
    fn to_chain(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;

    /// `x = Z⁻¹(t, z)`, the plant state of the chain coordinates.
    fn to_plant(&self, t: f64, z: &SVector<f64, N>) -> SVector<f64, N>;

    /// `u = U(t, x, v)`: the plant input that makes the chain's input `v`.
    fn feedback(&self, t: f64, x: &SVector<f64, N>, v: f64) -> Result<f64, PlantFault>;

    /// The chain input `v` that the plant input `u` makes at `x` (the
    /// inverse of [`Plant::feedback`] in `v`).
    fn chain_input(&self, t: f64, x: &SVector<f64, N>, u: f64) -> Result<f64, PlantFault>;

    /// `π = P(t, x) δ`: the disturbance at the chain's input.
    fn chain_disturbance(&self, t: f64, x: &SVector<f64, N>, delta: f64)
        -> Result<f64, PlantFault>;

    /// `z' = ∂Z/∂x · F(t, x, U(t, x, v), δ) + ∂Z/∂t` at `x = Z⁻¹(t, z)`: the
    /// plant's dynamics pushed through the map, under the feedback.
    fn chain_rhs(
        &self,
        t: f64,
        z: &SVector<f64, N>,
        v: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault>;

    /// `true` when the closed loop in chain coordinates is the chain itself
    /// with the disturbance unscaled, for every `t` and `z`:
    /// [`Plant::chain_rhs`]`(t, z, v, δ) = (z_2, …, z_n, v + δ)`,
    /// [`Plant::chain_disturbance`]`(t, x, δ) = δ`, neither fails and the
    /// feedback is defined at every state. A
    /// continuous run under regulation, or tracking a reference with exact
    /// derivatives ([`super::Reference::exact_derivatives`]), then
    /// integrates the chain's own right-hand side, and forms
    /// `x = Z⁻¹(t, e + R)` and `u` only where it records them. `false` unless
    /// a plant declares it.
    fn closed_loop_is_chain(&self) -> bool {
        false
    }

    /// `1/γ` with `z_1 = x_1/γ`: the factor that puts a reference on `x_1`
    /// on the chain (1 when `z_1 = x_1`). An error when `x_1` is not a flat
    /// output of relative degree `n` ([`PlantError::ReferenceOutput`]).
    fn reference_scale(&self) -> Result<f64, PlantError>;

    /// The exact step of `x' = F(t, x, u, 0)` over `[t, t + h]` with `u`
    /// held, if known in closed form (`None`: the sampled simulator
    /// integrates the plant).
    fn exact_step(&self, t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>> {
        let _ = (t, x, u, h);
        None
    }
}
