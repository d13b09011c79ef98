//! [`Tracking`]: a chain controller used on the tracking error
//! (docs/method.md §9.1; the paper's remark after Theorem 1 that the closed
//! loop may be read as error dynamics).
//!
//! ```text
//! e = x − (r, r', …, r⁽ⁿ⁻¹⁾)(t),   u = r⁽ⁿ⁾(t) + C(t, e)
//! ```
//!
//! For `x_n' = u + δ` this gives `e_i' = e_{i+1}`, `e_n' = C(t, e) + δ`: the
//! chain in `e` with the same disturbance, so every claim of the controller
//! `C` holds for `e` (it reaches 0 before `t0 + Tc` and stays there).

use super::reference::{Reference, ReferenceSample};
use super::safe::saturate;
use crate::controller::{Controller, Diagnostics, SwitchingController};
use crate::real::Real;
use nalgebra::SVector;

/// A chain controller `C` tracking the reference `R`:
/// `u = r⁽ⁿ⁾(t) + C(t, x − r(t))`.
///
/// It is itself a [`Controller`] and a [`SwitchingController`] on the chain
/// state `x` (switching function, one-sided limits and surface of `C`, in
/// `e`), so a simulator of the chain runs it unchanged.
///
/// Safe outputs: a non-finite reference sample gives `u = 0` (reported as
/// `non_finite_state` in [`Diagnostics`]; the core's output for a failed
/// sensor, since a corrupt reference is as unusable as a corrupt state); an
/// overflowing sum `r⁽ⁿ⁾ + C` gives `±MAX`. A non-finite `x` reaches `C` as a
/// non-finite `e`, where `C` outputs `0`, and then `u = r⁽ⁿ⁾`.
///
/// ```
/// use ptc_core::plant::{SineReference, Tracking};
/// use ptc_core::{examples, Controller};
/// use nalgebra::SVector;
/// let r = SineReference::new(1.0, 2.0, 0.0)?;
/// let ctrl = Tracking::new(examples::linear::<f64>()?, r);
/// // on the reference, e = 0 and u is the feed-forward r''' = −A ω³ cos(0) = −8
/// let on = SVector::from([0.0, 2.0, 0.0]);
/// assert_eq!(ctrl.control(0.0, &on), -8.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Tracking<C, R> {
    controller: C,
    reference: R,
}

impl<C, R> Tracking<C, R> {
    /// `C` tracking `R`.
    pub fn new(controller: C, reference: R) -> Self {
        Self {
            controller,
            reference,
        }
    }

    /// The chain controller `C`.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The chain controller, mutably (to re-arm it).
    pub fn controller_mut(&mut self) -> &mut C {
        &mut self.controller
    }

    /// The reference.
    pub fn reference(&self) -> &R {
        &self.reference
    }

    /// The tracking error `e = x − (r, …, r⁽ⁿ⁻¹⁾)(t)`, with the sample it
    /// used; `None` if the sample is not finite.
    #[inline]
    pub fn error<T: Real, const N: usize>(
        &self,
        t: T,
        x: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, ReferenceSample<T, N>)>
    where
        R: Reference<T, N>,
    {
        let s = self.reference.sample(t);
        if s.is_finite() {
            Some((x - s.lower, s))
        } else {
            None
        }
    }
}

impl<T: Real, const N: usize, C: Controller<T, N>, R: Reference<T, N>> Controller<T, N>
    for Tracking<C, R>
{
    #[inline]
    fn control(&self, t: T, x: &SVector<T, N>) -> T {
        match self.error(t, x) {
            Some((e, s)) => saturate(s.top + self.controller.control(t, &e)),
            None => T::zero(),
        }
    }

    fn diagnostics(&self, t: T, x: &SVector<T, N>) -> Diagnostics<T> {
        match self.error(t, x) {
            Some((e, s)) => {
                let mut d = self.controller.diagnostics(t, &e);
                d.u = saturate(s.top + d.u);
                d
            }
            None => {
                // The controller's report at the origin, with u = 0 flagged.
                let mut d = self.controller.diagnostics(t, &SVector::zeros());
                d.u = T::zero();
                d.upsilon = T::zero();
                d.saturation.non_finite_state = true;
                d
            }
        }
    }

    #[inline]
    fn kappa(&self, t: T) -> T {
        self.controller.kappa(t)
    }
}

impl<T: Real, const N: usize, C: SwitchingController<T, N>, R: Reference<T, N>>
    SwitchingController<T, N> for Tracking<C, R>
{
    /// `σ` of `C` at `(t, e)`; `None` for a non-finite reference (`u = 0`
    /// there, continuous).
    fn switching(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let (e, _) = self.error(t, x)?;
        self.controller.switching(t, &e)
    }

    fn control_on_side(&self, t: T, x: &SVector<T, N>, side: T) -> T {
        match self.error(t, x) {
            Some((e, s)) => saturate(s.top + self.controller.control_on_side(t, &e, side)),
            None => T::zero(),
        }
    }

    fn switch_times(&self) -> [Option<T>; 2] {
        self.controller.switch_times()
    }

    /// `x_n = e_n* + r⁽ⁿ⁻¹⁾(t)`, `e_n*` the surface value of `C` at `e`.
    fn surface_last(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let (e, s) = self.error(t, x)?;
        let en = self.controller.surface_last(t, &e)?;
        let r_last = s.lower.iter().last().copied().unwrap_or_else(T::zero);
        Some(en + r_last)
    }
}
