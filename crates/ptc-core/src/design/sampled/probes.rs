//! The probe set of the measured (nonlinear) design: directions and scales.

use nalgebra::SVector;

/// The probe directions: `±e_i`, `±(1, 1, …)`, `±(1, −1, 1, …)`; index
/// `0 <= d < 2n + 4`.
pub(super) fn probe_direction<const N: usize>(d: usize) -> SVector<f64, N> {
    let sign = if d & 1 == 0 { 1.0 } else { -1.0 };
    let k = d / 2;
    let mut v = SVector::<f64, N>::zeros();
    for (i, vi) in v.iter_mut().enumerate() {
        *vi = if k < N {
            if i == k {
                sign
            } else {
                0.0
            }
        } else if k == N || i & 1 == 0 {
            sign
        } else {
            -sign
        };
    }
    v
}

/// The probe set's scales (fractions of the radius).
pub(super) const PROBE_SCALES: [f64; 3] = [1.0, 0.1, 0.01];
