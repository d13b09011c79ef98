//! [`MultiChainPlant`]: a plant of `m` chains of order `n` each, in the
//! multivariable normal form, as the several-chain runs see it.

use super::error::PlantFault;

/// `m` chains of order `n` in normal form, state chain-major
/// `x = (y_1, y_1', …, y_1^(n−1), y_2, …, y_m^(n−1))`:
///
/// ```text
/// y_j^(n) = a_j(t, x, u) + δ,     a(t, x, u) = f(t, x) + G(t, x) u
/// ```
///
/// with the decoupling feedback `u = U(t, x, v)` that makes `a = v`, so that
/// each chain is `y_j^(n) = v_j + δ`. The disturbance `δ` enters every
/// chain's top derivative directly (the arm's joint acceleration), so the law
/// is given the bound `L` of `|δ|`.
///
/// Both calls are fallible: a user model's error, or a named condition
/// ([`super::PlantError::SingularDecoupling`]), stops the run and comes out
/// of it unchanged.
pub trait MultiChainPlant: Sync {
    /// The number of chains `m` (and of inputs).
    fn chains(&self) -> usize;

    /// The order `n` of each chain.
    fn order(&self) -> usize;

    /// `u = U(t, x, v)`, the inputs (`m` of them, into `u`) that make the
    /// chains' top derivatives `v` at the state `x` (`m n` entries).
    fn feedback(&self, t: f64, x: &[f64], v: &[f64], u: &mut [f64]) -> Result<(), PlantFault>;

    /// `a(t, x, u)`: the chains' top derivatives `y^(n)` (into `out`, `m`
    /// entries) under the inputs `u`, without the disturbance.
    fn top_derivatives(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), PlantFault>;
}
