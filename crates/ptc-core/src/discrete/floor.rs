//! The resolution floor of the implicit discretization: the states so
//! small that the laws' powers of them underflow, where the deadbeat row
//! replaces the iterative solve (docs/method.md §7.8, "The floor").
//!
//! Below `√MIN_POSITIVE` the squares and higher powers of the state that
//! the laws form are subnormal numbers, with fewer significant bits, and
//! the implicit equation can no longer be resolved to relative precision.
//! The deadbeat row `u = d · x` ([`deadbeat_row`](super::deadbeat_row)) is
//! linear and takes the chain to the origin in `n` samples, but its
//! intermediate states can be larger than the first one, so a test on
//! `‖x‖∞` alone would hand the sample back to the law one period later.
//! The test is therefore made in the coordinates where the deadbeat loop
//! is a shift: with `ξ_i = h^(i−1) x_i` the loop is `ξ⁺ = A ξ`,
//! `A = Φ(1) − Γ(1) K`, and `w = T ξ`, `T = [K; K A; …; K A^(n−1)]`, moves
//! as `w⁺ = (w_2, …, w_n, 0)` (`K A^n = 0`), so `‖w‖∞` never grows along
//! it. The floor is the ball `‖w‖∞ < F`,
//!
//! ```text
//! F = √MIN_POSITIVE · min(1, h^(n−1)) / ‖T⁻¹‖∞
//! ```
//!
//! which lies inside `‖x‖∞ < √MIN_POSITIVE` (`|x_i| = h^−(i−1) |(T⁻¹ w)_i|
//! <= h^−(i−1) ‖T⁻¹‖∞ ‖w‖∞`): once the loop enters it, every later sample
//! is the deadbeat row's.

use super::landing::{deadbeat_unit, unit_zoh};
use crate::gauss_jordan::invert;
use crate::real::Real;
use nalgebra::{SMatrix, SVector};

/// `(T, ‖T⁻¹‖∞)` for the unit-period deadbeat loop (module docs), in
/// `f64`; `None` if `K` or `T⁻¹` does not exist (not for `N <= 12`).
pub fn shift_coordinates<const N: usize>() -> Option<(SMatrix<f64, N, N>, f64)> {
    shift_coordinates_of(&deadbeat_unit::<N>()?)
}

/// [`shift_coordinates`] from the unit-period row `K`
/// ([`deadbeat_unit`]).
fn shift_coordinates_of<const N: usize>(k: &SVector<f64, N>) -> Option<(SMatrix<f64, N, N>, f64)> {
    let (phi, gamma) = unit_zoh::<N>();
    let a = phi - gamma * k.transpose();
    let mut t = SMatrix::<f64, N, N>::zeros();
    let mut row = k.transpose();
    for mut r in t.row_iter_mut() {
        r.copy_from(&row);
        row *= a;
    }
    let inv = invert(&t)?;
    let norm = inv
        .row_iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    (norm.is_finite() && norm > 0.0).then_some((t, norm))
}

/// The floor test for the period `h` (module docs).
#[derive(Debug, Clone, Copy)]
pub(super) struct Floor<T, const N: usize> {
    /// `T D_h`, `D_h = diag(1, h, …, h^(n−1))`: `w` from `x`.
    rows: SMatrix<T, N, N>,
    /// `F`.
    radius: T,
    /// `√MIN_POSITIVE`: the cube the ball lies in (a cheap first test).
    cube: T,
}

impl<T: Real, const N: usize> Floor<T, N> {
    /// The floor for the period `h` from the unit-period deadbeat row `K`
    /// ([`deadbeat_unit`]); empty (no state lies in it) without `K` or
    /// shift coordinates, or for an `h` whose `F` underflows or whose rows
    /// overflow `T`.
    pub(super) fn new(k: Option<&SVector<f64, N>>, h: T) -> Self {
        let cube = T::MIN_POSITIVE.sqrt();
        let empty = Self {
            rows: SMatrix::zeros(),
            radius: T::zero(),
            cube,
        };
        let Some((t, inv_norm)) = k.and_then(shift_coordinates_of) else {
            return empty;
        };
        let h = h.as_f64();
        // D_h's diagonal h^j, j = 0 … n−1.
        let mut powers = SVector::<f64, N>::zeros();
        let mut p = 1.0f64;
        for v in powers.iter_mut() {
            *v = p;
            p *= h;
        }
        let rows = (t * SMatrix::from_diagonal(&powers)).map(T::of_f64);
        let least = powers.iter().copied().fold(1.0, f64::min);
        let radius = T::of_f64(cube.as_f64() * least / inv_norm);
        if radius > T::zero() && radius.finite() && rows.iter().all(|v| v.finite()) {
            Self { rows, radius, cube }
        } else {
            empty
        }
    }

    /// `x` lies in the floor: `‖x‖∞ < √MIN_POSITIVE` (which the ball
    /// implies; the cheap test first, which for a state of normal size
    /// ends at its first component) and `‖T D_h x‖∞ < F`.
    #[inline]
    pub(super) fn contains(&self, x: &SVector<T, N>) -> bool {
        x.iter().all(|v| v.abs() < self.cube) && (self.rows * x).amax() < self.radius
    }
}
