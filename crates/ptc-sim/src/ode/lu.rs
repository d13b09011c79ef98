//! LU factorisation with partial pivoting of a small fixed-size matrix, on
//! the stack (no allocation): the linear solves of the Rosenbrock stages.

use nalgebra::{SMatrix, SVector};

/// `P A = L U` of an `N × N` matrix `A`: `L` unit lower triangular, `U`
/// upper triangular, stored together in one matrix; `perm[i]` is the row
/// of `A` that became row `i`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    perm: [usize; N],
}

/// `a[(i, j)]`, or 0 outside the matrix (never reached: every index below
/// is `< N`).
#[inline]
fn at<const N: usize>(a: &SMatrix<f64, N, N>, i: usize, j: usize) -> f64 {
    a.get((i, j)).copied().unwrap_or(0.0)
}

impl<const N: usize> Lu<N> {
    /// Factors `a` by Gaussian elimination with partial pivoting (Doolittle,
    /// the largest `|a_ik|` of column `k` at or below the diagonal as pivot).
    /// `None` if a pivot is zero or the result is not finite (`a` singular
    /// to working precision, or not finite).
    pub(crate) fn factor(a: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut lu = *a;
        let mut perm = [0usize; N];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        for k in 0..N {
            let mut p = k;
            let mut best = at(&lu, k, k).abs();
            for i in k + 1..N {
                let v = at(&lu, i, k).abs();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            if !(best > 0.0 && best.is_finite()) {
                return None;
            }
            if p != k {
                lu.swap_rows(k, p);
                perm.swap(k, p);
            }
            let pivot = at(&lu, k, k);
            for i in k + 1..N {
                let m = at(&lu, i, k) / pivot;
                if let Some(x) = lu.get_mut((i, k)) {
                    *x = m;
                }
                for j in k + 1..N {
                    let ukj = at(&lu, k, j);
                    if let Some(x) = lu.get_mut((i, j)) {
                        *x -= m * ukj;
                    }
                }
            }
        }
        lu.iter()
            .all(|v| v.is_finite())
            .then_some(Self { lu, perm })
    }

    /// `x` with `A x = b`: the permutation, forward substitution with `L`,
    /// back substitution with `U`.
    pub(crate) fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut x = SVector::<f64, N>::zeros();
        for (xi, &p) in x.iter_mut().zip(self.perm.iter()) {
            *xi = b.get(p).copied().unwrap_or(0.0);
        }
        for i in 0..N {
            let mut s = x.get(i).copied().unwrap_or(0.0);
            for j in 0..i {
                s -= at(&self.lu, i, j) * x.get(j).copied().unwrap_or(0.0);
            }
            if let Some(xi) = x.get_mut(i) {
                *xi = s;
            }
        }
        for i in (0..N).rev() {
            let mut s = x.get(i).copied().unwrap_or(0.0);
            for j in i + 1..N {
                s -= at(&self.lu, i, j) * x.get(j).copied().unwrap_or(0.0);
            }
            if let Some(xi) = x.get_mut(i) {
                *xi = s / at(&self.lu, i, i);
            }
        }
        x
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A matrix that needs a row swap (zero leading entry): the solution
    /// of `A x = b` with `b = A x*` is `x*` to rounding (cond(A) ≈ 20).
    #[test]
    fn solves_with_pivoting() {
        let a = SMatrix::<f64, 3, 3>::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, -1.0, 4.0);
        let x_star = SVector::<f64, 3>::new(1.0, -2.0, 0.5);
        let b = a * x_star;
        let x = Lu::factor(&a).unwrap().solve(&b);
        assert!((x - x_star).norm() < 1e-14, "{x}");
    }

    #[test]
    fn singular_is_none() {
        let a = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0);
        assert!(Lu::factor(&a).is_none());
        let a = SMatrix::<f64, 2, 2>::new(f64::NAN, 0.0, 0.0, 1.0);
        assert!(Lu::factor(&a).is_none());
    }
}
