//! The zero-order-hold coefficients of the chain over the horizon `θh`,
//! and the steady law's closed-form row built from them.

use crate::real::all_finite;
use crate::Real;
use nalgebra::SVector;

/// The closed form's row for the steady law `(r, c)`: `w = Φ(θh)ᵀ r / (1 −
/// r · Γ(θh))`, `w_j = Σ_{i<=j} r_i c_{j−i} / d`; `None` for `d <= 0` or a
/// non-finite `w` (the per-sample path then runs).
pub(super) fn steady_row<T: Real, const N: usize>(
    (r, c): (SVector<T, N>, T),
    phi: &SVector<T, N>,
    gamma: &SVector<T, N>,
) -> Option<(SVector<T, N>, T)> {
    let d = T::one() - r.dot(gamma);
    if d.nan() || d <= T::zero() {
        return None;
    }
    let mut w = SVector::<T, N>::zeros();
    for (j, wj) in w.iter_mut().enumerate() {
        let mut acc = T::zero();
        for (ri, cm) in r.iter().take(j + 1).zip(phi.iter().take(j + 1).rev()) {
            acc += *ri * *cm;
        }
        *wj = acc / d;
    }
    all_finite(&w).then_some((w, c))
}

/// `(c_0 … c_{n−1}, Γ)` with `c_m = σ^m/m!` and `Γ_i = c_{n−i+1}`.
pub(super) fn zoh_coefficients<T: Real, const N: usize>(
    sigma: T,
) -> (SVector<T, N>, SVector<T, N>) {
    let mut phi = SVector::<T, N>::zeros();
    let mut c = T::one();
    for (m, p) in phi.iter_mut().enumerate() {
        *p = c;
        c = c * sigma / T::of_f64((m + 1) as f64);
    }
    // `c` is now σ^n/n!; Γ_i (0-based i) is σ^(n−i)/(n−i)! = c_{n−i}.
    let mut gamma = SVector::<T, N>::zeros();
    for (i, gi) in gamma.iter_mut().enumerate() {
        *gi = if i == 0 {
            c
        } else {
            phi.get(N - i).copied().unwrap_or(T::zero())
        };
    }
    (phi, gamma)
}
