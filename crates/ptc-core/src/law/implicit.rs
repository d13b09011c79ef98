//! [`ImplicitLine`]: the implicit discretization's equation as a law sees
//! it (docs/method.md §7.8), for a law that solves it itself
//! ([`Law::implicit_along`](crate::Law::implicit_along)).

use crate::real::Real;
use nalgebra::SVector;

/// The implicit equation of one sample in the law's own coordinates: find
/// `v` with
///
/// ```text
/// c v − m ∈ W(z0 + e v, κ)
/// ```
///
/// where `W` is the law `w` with its jumps closed (on a switching surface
/// `σ = 0`, every value between the one-sided limits
/// [`Law::eval_on_side`](crate::Law::eval_on_side)`(·, κ, ∓1)`: the
/// Filippov selection, which puts the predicted state on the surface
/// whenever the admissible control can reach it).
///
/// How the controller forms it. The implicit discretization holds the `u`
/// with `u = C(t', x̂(u))`, `x̂(u) = p + q u` (`p = Φ(θh) x_k`, `q = Γ(θh)`).
/// In a predefined-time window `C = κⁿ (w(z) + ā · z)`, `z = Q⁻¹ Ω⁻¹ x̂`,
/// so with `u = κⁿ v`, `z0 = Q⁻¹ Ω⁻¹ p`, `e = κⁿ Q⁻¹ Ω⁻¹ q`:
///
/// ```text
/// κⁿ v = κⁿ (w(z0 + e v) + ā · z0 + (ā · e) v)
/// ⇔  (1 − ā · e) v − ā · z0 = w(z0 + e v),   c = 1 − ā · e,  m = ā · z0
/// ```
///
/// For a law used autonomously (`u = w(x)`, or `w_L` after the window):
/// `z0 = p`, `e = q`, `c = 1`, `m = 0`, `κ = 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImplicitLine<T, const N: usize> {
    /// `z0`: the predicted state for `v = 0`, in the law's coordinates.
    pub z0: SVector<T, N>,
    /// `e`: how the predicted state moves with `v`.
    pub e: SVector<T, N>,
    /// `c`: the coefficient of `v` on the left.
    pub c: T,
    /// `m`: the constant on the left.
    pub m: T,
    /// `κ` at which the law is evaluated (`w(z, κ)`).
    pub kappa: T,
}

impl<T: Real, const N: usize> ImplicitLine<T, N> {
    /// The line of a law used autonomously (`u = w(x)`, or `w_L` after the
    /// window): `z0 = p`, `e = q`, `c = 1`, `m = 0`, `κ = 1`.
    #[inline]
    pub fn autonomous(p: &SVector<T, N>, q: &SVector<T, N>) -> Self {
        Self {
            z0: *p,
            e: *q,
            c: T::one(),
            m: T::zero(),
            kappa: T::one(),
        }
    }

    /// `z0 + e v`: the predicted state for `v`, in the law's coordinates.
    #[inline]
    pub fn point(&self, v: T) -> SVector<T, N> {
        self.z0 + self.e * v
    }

    /// `c v − m − w`: the residual of the equation for a law value `w` at
    /// [`ImplicitLine::point`]`(v)`.
    #[inline]
    pub fn residual(&self, v: T, w: T) -> T {
        self.c * v - self.m - w
    }
}
