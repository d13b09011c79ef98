//! Set-up shared by several test modules: reference transcriptions written
//! with `powf`, independent of the library's fast powers.

use nalgebra::{SMatrix, SVector};

/// `sig(s, p) = |s|^p sign(s)`, with `sig(0, p) = 0`, by `powf`.
pub fn sig_ref(s: f64, p: f64) -> f64 {
    if s == 0.0 {
        0.0
    } else {
        s.abs().powf(p) * s.signum()
    }
}

/// `Φ(σ)` and `Γ(σ)` of the chain, from the formula (independently of the
/// crate's Horner-free coefficients).
pub fn zoh<const N: usize>(sigma: f64) -> (SMatrix<f64, N, N>, SVector<f64, N>) {
    let fact = |m: usize| (1..=m).map(|v| v as f64).product::<f64>();
    let mut phi = SMatrix::<f64, N, N>::zeros();
    let mut gamma = SVector::<f64, N>::zeros();
    for i in 0..N {
        for j in i..N {
            phi[(i, j)] = sigma.powi((j - i) as i32) / fact(j - i);
        }
        gamma[i] = sigma.powi((N - i) as i32) / fact(N - i);
    }
    (phi, gamma)
}
