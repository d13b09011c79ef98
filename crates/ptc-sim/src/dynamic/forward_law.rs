//! `forward_law!`: `impl Law<f64, N>` for an enum of laws by forwarding
//! every method to the variant's law, through the enum's own `forward!`
//! match (so each enum lists its variants once).

/// `impl<const N: usize> Law<f64, N> for $ty<N>`, each method written as
/// `$forward!(self, l => l.method(..))`.
macro_rules! forward_law {
    ($ty:ident, $forward:ident) => {
        impl<const N: usize> ptc_core::Law<f64, N> for $ty<N> {
            #[inline]
            fn eval(&self, z: &nalgebra::SVector<f64, N>, kappa: f64) -> f64 {
                $forward!(self, l => l.eval(z, kappa))
            }
            fn linear_row(&self) -> Option<nalgebra::SVector<f64, N>> {
                $forward!(self, l => l.linear_row())
            }
            fn settling_bound(&self) -> Option<f64> {
                $forward!(self, l => l.settling_bound())
            }
            fn switching(&self, z: &nalgebra::SVector<f64, N>) -> Option<f64> {
                $forward!(self, l => l.switching(z))
            }
            fn surface_last(&self, z: &nalgebra::SVector<f64, N>) -> Option<f64> {
                $forward!(self, l => l.surface_last(z))
            }
            #[inline]
            fn eval_on_side(&self, z: &nalgebra::SVector<f64, N>, kappa: f64, side: f64) -> f64 {
                $forward!(self, l => l.eval_on_side(z, kappa, side))
            }
            fn implicit_along(&self, line: &ptc_core::ImplicitLine<f64, N>) -> Option<f64> {
                $forward!(self, l => l.implicit_along(line))
            }
        }
    };
}
