//! What order erasure shares between the erased controller and the runs it
//! forwards to: a slice as a fixed-size vector, and the progress callback.

use nalgebra::SVector;

/// A progress callback `progress(done, total)` (called from worker threads).
pub type ProgressFn<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// A slice as an `SVector` (zeros past its end).
#[inline]
pub(crate) fn vector<const N: usize>(s: &[f64]) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| s.get(i).copied().unwrap_or(0.0))
}
