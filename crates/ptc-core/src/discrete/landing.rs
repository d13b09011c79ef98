//! The landing: the deadbeat row that takes the sampled chain to the
//! origin in `n` samples, which the implicit discretization holds over the
//! last samples before a controller's deadline (docs/method.md §7.8).
//!
//! Under a zero-order hold with period `h` the chain moves as
//! `x_{k+1} = Φ(h) x_k + Γ(h) u_k`. With `ξ_i = h^(i−1) x_i` and `v = hⁿ u`
//! this is the chain sampled with period `1` (`Φ(1)`, `Γ(1)`), so a row `K`
//! that makes `Φ(1) − Γ(1) K` nilpotent gives, for every `h`,
//!
//! ```text
//! u_k = d · x_k,   d_i = −K_i / h^(n−i+1),   (Φ(h) + Γ(h) dᵀ)ⁿ = 0
//! ```
//!
//! `K` is Ackermann's formula for the characteristic polynomial `zⁿ`:
//! `K = e_nᵀ R⁻¹ Φ(1)ⁿ`, `R = [Γ, Φ Γ, …, Φ^(n−1) Γ]` (the reachability
//! matrix of the unit-period chain, invertible for every `n`):
//! `K = (1)`, `(1, 3/2)`, `(1, 2, 11/6)`, `(1, 5/2, 35/12, 25/12)` for
//! `n = 1 … 4`.

use super::zoh::zoh_coefficients;
use crate::gauss_jordan::invert;
use crate::real::Real;
use nalgebra::{SMatrix, SVector};

/// `(Φ(1), Γ(1))` of the chain of `N` integrators: `Φ_ij = 1/(j−i)!`
/// (`j >= i`), `Γ_i = 1/(n−i+1)!` (1-based), from the implicit
/// discretization's own ZOH coefficients at `σ = 1`.
pub(super) fn unit_zoh<const N: usize>() -> (SMatrix<f64, N, N>, SVector<f64, N>) {
    let (c, gamma) = zoh_coefficients::<f64, N>(1.0);
    let phi = SMatrix::<f64, N, N>::from_fn(|i, j| {
        j.checked_sub(i)
            .and_then(|m| c.get(m).copied())
            .unwrap_or(0.0)
    });
    (phi, gamma)
}

/// The deadbeat row `K` of the unit-period chain (module docs), in `f64`;
/// `None` only if `R` could not be inverted (not for `N <= 12`).
pub fn deadbeat_unit<const N: usize>() -> Option<SVector<f64, N>> {
    let (phi, gamma) = unit_zoh::<N>();
    let mut r = SMatrix::<f64, N, N>::zeros();
    let mut col = gamma;
    for mut c in r.column_iter_mut() {
        c.copy_from(&col);
        col = phi * col;
    }
    let mut phi_n = SMatrix::<f64, N, N>::identity();
    for _ in 0..N {
        phi_n *= phi;
    }
    let last = invert(&r)?.row(N.checked_sub(1)?).into_owned();
    let k = (last * phi_n).transpose();
    k.iter().all(|v| v.is_finite()).then_some(k)
}

/// The deadbeat row for the period `h`: `d_i = −K_i / h^(n−i+1)` (module
/// docs), so that `u_k = d · x_k` brings the undisturbed sampled chain to
/// the origin in `n` samples from any state; `None` for a non-finite or
/// non-positive `h` or a row that overflows `T`.
///
/// ```
/// use ptc_core::discrete::deadbeat_row;
/// // The double integrator: u = −x1/h² − 1.5 x2/h.
/// let d = deadbeat_row::<f64, 2>(0.1).unwrap();
/// assert!((d[0] + 100.0).abs() < 1e-9 && (d[1] + 15.0).abs() < 1e-12);
/// ```
pub fn deadbeat_row<T: Real, const N: usize>(h: T) -> Option<SVector<T, N>> {
    deadbeat_row_of(&deadbeat_unit::<N>()?, h)
}

/// [`deadbeat_row`] from the unit-period row `K` ([`deadbeat_unit`]),
/// for a caller that needs `K` for more than the row.
pub(super) fn deadbeat_row_of<T: Real, const N: usize>(
    k: &SVector<f64, N>,
    h: T,
) -> Option<SVector<T, N>> {
    let h = h.as_f64();
    if !(h.is_finite() && h > 0.0) {
        return None;
    }
    let mut d = SVector::<T, N>::zeros();
    // d_i = −K_i / h^(n−i+1), from the last entry (h¹) up.
    let mut p = h;
    for (di, ki) in d.iter_mut().zip(k.iter()).rev() {
        *di = T::of_f64(-ki / p);
        p *= h;
    }
    d.iter().all(|v| v.finite()).then_some(d)
}

/// The start of the landing of an implicit discretization, from which the
/// deadbeat row ([`deadbeat_row`]) is held until the window's end `T`
/// ([`Controller::window`](crate::Controller::window)):
/// `start = T − (n + 3/2) h`, the sample `n + 1` periods before `T`, so
/// that the origin is reached a period before `T`, with half a period for
/// the rounding of sample times. The origin is reached `n` samples after
/// the first sample at or after `start`, in `[T − 3h/2, T − h/2)`: before
/// `T`. `None` for a non-finite start.
pub(super) fn landing_start<T: Real, const N: usize>(deadline: T, h: T) -> Option<T> {
    let start = deadline - T::of_f64(N as f64 + 1.5) * h;
    start.finite().then_some(start)
}
