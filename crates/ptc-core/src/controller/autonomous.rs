//! [`AutonomousController`]: the law used alone, `u = w(x)`, which the
//! paper compares the redesigned controller with.

use super::output::{check_u_max, sanitized_law, Diagnostics, Saturation};
use super::traits::{Controller, GainChange, SwitchingController};
use crate::error::Error;
use crate::gain::Phase;
use crate::law::{ImplicitLine, Law};
use crate::real::Real;
use nalgebra::SVector;

/// The autonomous controller `u = w(x)` (`κ ≡ 1`), as in the paper's
/// comparisons.
#[derive(Debug, Clone, Copy)]
pub struct AutonomousController<T, W> {
    law: W,
    u_max: T,
}

impl<T: Real, W> AutonomousController<T, W> {
    /// `u = w(x)`; the output is sanitised like the predefined-time
    /// controller's (clamped to `±MAX`, never NaN).
    ///
    /// ```
    /// use ptc_core::{AutonomousController, Controller, LinearLaw};
    /// use ptc_core::nalgebra::SVector;
    /// let c = AutonomousController::new(LinearLaw::<f64, 2>::new([3.0, 2.0])?);
    /// assert_eq!(c.control(0.0, &SVector::from([1.0, 0.0])), -2.0);
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(law: W) -> Self {
        Self { law, u_max: T::MAX }
    }

    /// The same controller with the output clamped to `±u_max`.
    pub fn with_u_max(mut self, u_max: T) -> Result<Self, Error> {
        self.u_max = check_u_max(u_max)?;
        Ok(self)
    }

    /// The law.
    pub fn law(&self) -> &W {
        &self.law
    }
}

impl<T: Real, const N: usize, W: Law<T, N>> Controller<T, N> for AutonomousController<T, W> {
    #[inline]
    fn control(&self, _t: T, x: &SVector<T, N>) -> T {
        let mut sat = Saturation::default();
        sanitized_law(&self.law, x, self.u_max, &mut sat, |x| {
            self.law.eval(x, T::one())
        })
    }

    fn diagnostics(&self, _t: T, x: &SVector<T, N>) -> Diagnostics<T> {
        let mut saturation = Saturation::default();
        let u = sanitized_law(&self.law, x, self.u_max, &mut saturation, |x| {
            self.law.eval(x, T::one())
        });
        Diagnostics {
            u,
            phase: Phase::After,
            kappa: T::one(),
            tau: T::zero(),
            upsilon: u,
            saturation,
        }
    }

    /// The law's row, if it is linear.
    fn linear_at(&self, _t: T) -> Option<(SVector<T, N>, T)> {
        self.law.linear_row().map(|f| (f, self.u_max))
    }

    /// One law at every time, `κ ≡ 1`: the gain never drops.
    fn gain_change(&self, _t: T, _later: T, _kappa_later: T) -> GainChange {
        GainChange::Holds
    }

    /// One law at every time: `true` for a finite `t`.
    fn steady_at(&self, t: T) -> bool {
        t.finite()
    }

    /// The law's row, if it is linear.
    fn steady_linear(&self) -> Option<(SVector<T, N>, T)> {
        self.linear_at(T::zero())
    }

    /// The law's solve on `z0 = p`, `e = q`, `c = 1`, `m = 0`, `κ = 1`.
    fn implicit_control(&self, _t: T, p: &SVector<T, N>, q: &SVector<T, N>) -> Option<T> {
        let u = self.law.implicit_along(&ImplicitLine::autonomous(p, q))?;
        (u.finite() && u.abs() <= self.u_max).then_some(u)
    }
}

impl<T: Real, const N: usize, W: Law<T, N>> SwitchingController<T, N>
    for AutonomousController<T, W>
{
    fn switching(&self, _t: T, x: &SVector<T, N>) -> Option<T> {
        self.law.switching(x)
    }

    fn surface_last(&self, _t: T, x: &SVector<T, N>) -> Option<T> {
        self.law.surface_last(x)
    }

    fn control_on_side(&self, _t: T, x: &SVector<T, N>, side: T) -> T {
        let mut sat = Saturation::default();
        sanitized_law(&self.law, x, self.u_max, &mut sat, |x| {
            self.law.eval_on_side(x, T::one(), side)
        })
    }
}
