//! What order erasure shares between the erased controller and the runs it
//! forwards to: a slice as a fixed-size vector.

use nalgebra::SVector;

/// A slice as an `SVector` (zeros past its end).
#[inline]
pub(crate) fn vector<const N: usize>(s: &[f64]) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| s.get(i).copied().unwrap_or(0.0))
}
