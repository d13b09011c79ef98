//! The exact zero-order-hold step of a linear plant: [`zoh_matrices`].

use nalgebra::{DMatrix, SMatrix, SVector};

/// The Padé degree of the matrix exponential.
const PADE_Q: usize = 6;

/// `e^X` of a square `X` by scaling and squaring with the `[q/q]` Padé
/// approximant (`q = 6`): `X` is scaled by `2⁻ˢ` until `‖X 2⁻ˢ‖₁ <= 1/2`,
/// where the approximant's relative error is below
/// `2 (q!)² / ((2q)! (2q+1)!) · 2⁻¹³ ≈ 2e-17`, then squared `s` times. `None`
/// if `X` is not finite or the denominator is singular.
fn expm(x: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = x.nrows();
    let norm = x
        .column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if !norm.is_finite() {
        return None;
    }
    let mut s = 0i32;
    while norm / 2f64.powi(s) > 0.5 && s < 1100 {
        s += 1;
    }
    let xs = x / 2f64.powi(s);
    // N(X) = Σ c_k X^k, D(X) = Σ c_k (−X)^k, c_k = c_{k−1} (q − k + 1) / (k (2q − k + 1)).
    let mut num = DMatrix::<f64>::identity(n, n);
    let mut den = DMatrix::<f64>::identity(n, n);
    let mut power = DMatrix::<f64>::identity(n, n);
    let mut c = 1.0;
    for k in 1..=PADE_Q {
        c *= (PADE_Q - k + 1) as f64 / (k * (2 * PADE_Q - k + 1)) as f64;
        power = &power * &xs;
        num += &power * c;
        let sign = if k % 2 == 0 { c } else { -c };
        den += &power * sign;
    }
    let mut e = den.lu().solve(&num)?;
    for _ in 0..s {
        e = &e * &e;
    }
    e.iter().all(|v| v.is_finite()).then_some(e)
}

/// `(Φ, Γ) = (e^{A h}, ∫₀ʰ e^{A s} ds b)`, so that the plant
/// `x' = A x + b u` with `u` held over `[t, t + h]` steps exactly as
/// `x(t + h) = Φ x(t) + Γ u`. Both come out of one exponential of the
/// augmented matrix (Van Loan):
///
/// ```text
/// exp([[A, b], [0, 0]] h) = [[e^{A h}, ∫₀ʰ e^{A s} ds b], [0, 1]]
/// ```
///
/// (`d/dh` of the right side is the augmented matrix times it, and both
/// sides are the identity at `h = 0`). `None` if `A`, `b` or `h` is not
/// finite, or the result is not.
pub(super) fn zoh_matrices<const N: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
    h: f64,
) -> Option<(SMatrix<f64, N, N>, SVector<f64, N>)> {
    let aug = DMatrix::<f64>::from_fn(N + 1, N + 1, |i, j| {
        if i >= N {
            0.0
        } else if j < N {
            a.get((i, j)).copied().unwrap_or(0.0) * h
        } else {
            b.get(i).copied().unwrap_or(0.0) * h
        }
    });
    let e = expm(&aug)?;
    let phi = SMatrix::<f64, N, N>::from_fn(|i, j| e.get((i, j)).copied().unwrap_or(0.0));
    let gamma = SVector::<f64, N>::from_fn(|i, _| e.get((i, N)).copied().unwrap_or(0.0));
    Some((phi, gamma))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix2, Vector1, Vector2};

    #[test]
    fn the_closed_forms_of_a_scalar_plant_and_a_double_integrator() {
        // x' = a x + b u: Φ = e^{ah}, Γ = b (e^{ah} − 1)/a.
        for (a, h) in [(-3.0, 0.01), (2.0, 0.5), (-40.0, 1.0)] {
            let (phi, gamma) = zoh_matrices(&Matrix1::new(a), &Vector1::new(1.5), h).unwrap();
            let e = (a * h).exp();
            assert!(
                (phi[0] - e).abs() <= 4.0 * f64::EPSILON * e.max(1.0),
                "{a} {h}"
            );
            let g = 1.5 * (a * h).exp_m1() / a;
            assert!(
                (gamma[0] - g).abs() <= 1e-14 * g.abs().max(1.0),
                "{} vs {g}",
                gamma[0]
            );
        }
        // The chain of two integrators: Φ = [[1, h], [0, 1]], Γ = (h²/2, h).
        let h = 0.3;
        let (phi, gamma) = zoh_matrices(
            &Matrix2::new(0.0, 1.0, 0.0, 0.0),
            &Vector2::new(0.0, 1.0),
            h,
        )
        .unwrap();
        assert!((phi - Matrix2::new(1.0, h, 0.0, 1.0)).amax() < 1e-15);
        assert!((gamma - Vector2::new(h * h / 2.0, h)).amax() < 1e-15);
        assert!(zoh_matrices(&Matrix1::new(f64::NAN), &Vector1::new(1.0), 0.1).is_none());
    }
}
