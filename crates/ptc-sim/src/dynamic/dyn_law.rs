//! [`DynLaw`]: a law `w(z, κ)` of run-time order `n`, evaluated on slices.

use super::any_law::AnyLaw;
use super::erasure::vector;
use super::error::{BuildError, Part};
use super::law_source::LawSource;
use ptc_core::Law;
use std::sync::Arc;

/// A law of order `n` with `N` erased: `w(z, κ)` for `z` of length `n`
/// (a shorter `z` is padded with zeros, a longer one cut; callers check the
/// length first). It evaluates exactly as the [`AnyLaw<N>`] behind it.
pub trait DynLaw: Send + Sync {
    /// The order `n`.
    fn n(&self) -> usize;

    /// `w(z, κ)`.
    fn eval(&self, z: &[f64], kappa: f64) -> f64;

    /// `T_f`, the settling bound in `τ`, if known.
    fn settling_bound(&self) -> Option<f64>;
}

/// An [`AnyLaw<N>`] seen through [`DynLaw`] (a wrapper, so that the two
/// traits' methods of the same name never meet on one type).
struct AtOrder<const N: usize>(AnyLaw<N>);

impl<const N: usize> DynLaw for AtOrder<N> {
    fn n(&self) -> usize {
        N
    }

    #[inline]
    fn eval(&self, z: &[f64], kappa: f64) -> f64 {
        self.0.eval(&vector::<N>(z), kappa)
    }

    fn settling_bound(&self) -> Option<f64> {
        self.0.settling_bound()
    }
}

impl LawSource {
    /// The law at the run-time order `n` (`1..=N_MAX`), behind [`DynLaw`]:
    /// [`LawSource::build`] at `N = n`. A law that cannot be built gives
    /// [`BuildError::Law`] (with [`Part::Law`]), an order outside the range
    /// [`BuildError::UnsupportedOrder`].
    pub fn build_dyn(&self, n: usize) -> Result<Arc<dyn DynLaw>, BuildError> {
        crate::with_n!(
            n,
            N => match self.build::<N>() {
                Ok(law) => Ok(Arc::new(AtOrder(law)) as Arc<dyn DynLaw>),
                Err(error) => Err(BuildError::Law { part: Part::Law, error }),
            },
            other => Err(BuildError::UnsupportedOrder(other))
        )
    }
}
