//! Arrays in: [`State`], what a control call accepts (`[T; N]`,
//! `SVector<T, N>`, or a reference to either), and [`ControllerExt`], the
//! calls of every [`Controller`] that take it.

use super::output::Diagnostics;
use super::traits::Controller;
use crate::real::Real;
use nalgebra::SVector;

/// A state `x = (x_1, …, x_n)` as a control call accepts it: `[T; N]`,
/// `SVector<T, N>`, or a reference to either.
///
/// The conversion copies `N` values into an `SVector` (which is an array
/// itself); inlined into the control call it costs nothing.
pub trait State<T: Real, const N: usize> {
    /// The state as the `SVector` that [`Controller::control`] takes.
    fn to_svector(&self) -> SVector<T, N>;
}

impl<T: Real, const N: usize> State<T, N> for [T; N] {
    #[inline(always)]
    fn to_svector(&self) -> SVector<T, N> {
        SVector::from(*self)
    }
}

impl<T: Real, const N: usize> State<T, N> for SVector<T, N> {
    #[inline(always)]
    fn to_svector(&self) -> SVector<T, N> {
        *self
    }
}

impl<T: Real, const N: usize, S: State<T, N> + ?Sized> State<T, N> for &S {
    #[inline(always)]
    fn to_svector(&self) -> SVector<T, N> {
        (**self).to_svector()
    }
}

/// The control calls with the state as any [`State`] (an array, typically):
/// implemented for every [`Controller`], including `dyn` ones.
///
/// ```
/// use ptc_core::{examples, Controller, ControllerExt};
/// let ctrl = examples::linear::<f32>()?;          // Ex:Linear in f32, Tc = 10
/// let x = [50.0f32, 50.0, 50.0];                  // the state as firmware has it
/// let u = ctrl.control_at(0.0, &x);
/// assert_eq!(u, ctrl.control(0.0, &ptc_core::nalgebra::SVector::from(x)));
/// assert!(ctrl.diagnostics_at(0.0, x).phase == ptc_core::Phase::Window);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub trait ControllerExt<T: Real, const N: usize>: Controller<T, N> {
    /// [`Controller::control`] at the state `x`.
    #[inline(always)]
    fn control_at(&self, t: T, x: impl State<T, N>) -> T {
        self.control(t, &x.to_svector())
    }

    /// [`Controller::diagnostics`] at the state `x`.
    #[inline(always)]
    fn diagnostics_at(&self, t: T, x: impl State<T, N>) -> Diagnostics<T> {
        self.diagnostics(t, &x.to_svector())
    }
}

impl<T: Real, const N: usize, C: Controller<T, N> + ?Sized> ControllerExt<T, N> for C {}
