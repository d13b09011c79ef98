//! One sample of the chain of integrators under a zero-order hold.

use nalgebra::SVector;

/// One sample of the chain under a held input: `Φ(Δ) y + Γ(Δ) v`, i.e.
/// `y_i(Δ) = Σ_{j>=i} y_j Δ^(j−i)/(j−i)! + v Δ^(n−i+1)/(n−i+1)!`, by Horner's
/// rule for each component.
///
/// ```
/// use nalgebra::SVector;
/// let y = ptc_core::design::sampled::zoh_step(&SVector::from([1.0, 2.0]), 3.0, 0.5);
/// assert_eq!(y, SVector::from([1.0 + 2.0 * 0.5 + 3.0 * 0.125, 2.0 + 3.0 * 0.5]));
/// ```
pub fn zoh_step<const N: usize>(y: &SVector<f64, N>, v: f64, delta: f64) -> SVector<f64, N> {
    let mut out = *y;
    for (i, oi) in out.iter_mut().enumerate() {
        // Σ_{m=0}^{M} c_m Δ^m/m!, c_m = y_{i+m} (m < M), c_M = v, M = n − i.
        let top = N - i;
        let mut acc = v;
        for m in (1..=top).rev() {
            let c = y.get(i + m - 1).copied().unwrap_or(0.0);
            acc = c + acc * delta / m as f64;
        }
        *oi = acc;
    }
    out
}
