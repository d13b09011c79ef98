//! The fixed-size inverse by Gauss–Jordan elimination with partial pivoting,
//! and the 1-norm condition number it gives: used at construction (a
//! plant's controllability matrix and `T`, the reachability matrix of the
//! implicit discretization's landing) and per sample (a multi-chain plant's
//! decoupling matrix `G`).
//!
//! No allocation, no panic: every element access is `get`/`get_mut` with
//! indices below the const size.

use crate::real::Real;
use nalgebra::SMatrix;

/// `M⁻¹` by Gauss–Jordan elimination with partial pivoting (`[M | I] →
/// [I | M⁻¹]`, the row of largest `|pivot|` swapped up in each column), or
/// `None` if a pivot is zero or the result is not finite.
///
/// Backward stable in practice: the computed inverse has a relative error of
/// about `n κ(M) ε` (ε the machine epsilon of `T`).
pub(crate) fn invert<T: Real, const N: usize>(m: &SMatrix<T, N, N>) -> Option<SMatrix<T, N, N>> {
    let mut a = *m;
    let mut inv = SMatrix::<T, N, N>::identity();
    for col in 0..N {
        let mut piv_row = col;
        let mut best = T::zero();
        for r in col..N {
            let v = a.get((r, col)).copied().unwrap_or_else(T::zero).abs();
            if v > best {
                best = v;
                piv_row = r;
            }
        }
        if !(best > T::zero() && best.finite()) {
            return None;
        }
        if piv_row != col {
            swap_rows(&mut a, col, piv_row);
            swap_rows(&mut inv, col, piv_row);
        }
        let piv = a.get((col, col)).copied().unwrap_or_else(T::one);
        let s = T::one() / piv;
        scale_row(&mut a, col, s);
        scale_row(&mut inv, col, s);
        for r in 0..N {
            if r == col {
                continue;
            }
            let f = a.get((r, col)).copied().unwrap_or_else(T::zero);
            if f != T::zero() {
                axpy_row(&mut a, r, col, f);
                axpy_row(&mut inv, r, col, f);
            }
        }
    }
    if inv.iter().all(|v| v.finite()) {
        Some(inv)
    } else {
        None
    }
}

/// `‖M‖₁ = max_j Σ_i |m_ij|` (largest column sum).
pub(crate) fn norm_1<T: Real, const R: usize, const C: usize>(m: &SMatrix<T, R, C>) -> T {
    m.column_iter()
        .map(|c| c.iter().fold(T::zero(), |s, v| s + v.abs()))
        .fold(T::zero(), |a, b| if b > a { b } else { a })
}

/// Swaps rows `i` and `j` (both `< N`).
fn swap_rows<T: Real, const N: usize>(m: &mut SMatrix<T, N, N>, i: usize, j: usize) {
    for c in 0..N {
        let vi = m.get((i, c)).copied().unwrap_or_else(T::zero);
        let vj = m.get((j, c)).copied().unwrap_or_else(T::zero);
        if let Some(e) = m.get_mut((i, c)) {
            *e = vj;
        }
        if let Some(e) = m.get_mut((j, c)) {
            *e = vi;
        }
    }
}

/// Row `i` ← `s` · row `i`.
fn scale_row<T: Real, const N: usize>(m: &mut SMatrix<T, N, N>, i: usize, s: T) {
    for c in 0..N {
        if let Some(e) = m.get_mut((i, c)) {
            *e *= s;
        }
    }
}

/// Row `r` ← row `r` − `f` · row `p`.
fn axpy_row<T: Real, const N: usize>(m: &mut SMatrix<T, N, N>, r: usize, p: usize, f: T) {
    for c in 0..N {
        let vp = m.get((p, c)).copied().unwrap_or_else(T::zero);
        if let Some(e) = m.get_mut((r, c)) {
            *e -= f * vp;
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    /// A matrix needing a row swap (zero leading pivot), against its
    /// hand-computed inverse; a singular one gives `None`.
    #[test]
    fn inverse_with_pivoting() {
        // M = [[0, 2, 0], [1, 0, 0], [0, 0, 4]] → M⁻¹ = [[0, 1, 0], [1/2, 0, 0], [0, 0, 1/4]]
        let m = Matrix3::new(0.0, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 4.0);
        let inv = invert(&m).unwrap();
        let want = Matrix3::new(0.0, 1.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.25);
        assert_eq!(inv, want);
        let sing = Matrix3::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0);
        assert!(invert(&sing).is_none());
        assert_eq!(norm_1(&m), 4.0);
    }
}
