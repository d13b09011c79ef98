//! [`NormalForm`]: a feedback-linearizable single-input plant in normal form
//! (relative degree `n`; docs/method.md §9.3),
//!
//! ```text
//! x_i' = x_{i+1} (i < n),   x_n' = f(t, x) + g(t, x) (u + δ),   |g| >= g_min > 0
//! u = (v − f(t, x)) / g(t, x)   ⇒   x_n' = v + g δ
//! ```
//!
//! so the chain controller's output `v` drives the chain with the
//! disturbance `π = g δ`: the law's bound must cover `sup |g| · sup |δ|`.

use super::error::{check_positive, PlantError};
use super::safe::saturate;
use crate::controller::{Controller, Diagnostics, SwitchingController};
use crate::real::{all_finite, Real};
use nalgebra::SVector;

/// A plant in normal form: implement `f` and `g` of
/// `x_n' = f(t, x) + g(t, x)(u + δ)` (the other rows are `x_i' = x_{i+1}`).
///
/// Neither may panic; a non-finite value is met by
/// [`NormalFormFeedback::input`]'s safe output.
pub trait NormalForm<T: Real, const N: usize> {
    /// The drift `f(t, x)`.
    fn f(&self, t: T, x: &SVector<T, N>) -> T;
    /// The input gain `g(t, x)`, with `|g| >= g_min` on the region of use.
    fn g(&self, t: T, x: &SVector<T, N>) -> T;
}

impl<T: Real, const N: usize, P: NormalForm<T, N> + ?Sized> NormalForm<T, N> for &P {
    fn f(&self, t: T, x: &SVector<T, N>) -> T {
        (**self).f(t, x)
    }
    fn g(&self, t: T, x: &SVector<T, N>) -> T {
        (**self).g(t, x)
    }
}

/// The linearizing feedback `u = (v − f)/g` of a [`NormalForm`] plant, with
/// the declared bound `|g| >= g_min`.
///
/// **Safe output `u = 0`** when `|g| < g_min` or any of `x`, `v`, `f`, `g`
/// is not finite. Why `0`: there the model's inverse is either unbounded
/// (`g → 0` makes `(v − f)/g` blow up, and its sign flips as `g` crosses
/// zero) or unknown, and any other value is a guess that can push the plant
/// the wrong way at full strength; `0` is the actuator's neutral and what
/// the core's controllers output for a non-finite state, so a failure looks
/// the same everywhere. An overflowing quotient gives `±MAX`.
///
/// ```
/// use ptc_core::plant::{NormalForm, NormalFormFeedback};
/// use nalgebra::SVector;
/// /// A pendulum, θ'' = −(g/l) sin θ − c θ' + u / (m l²).
/// struct Pendulum;
/// impl NormalForm<f64, 2> for Pendulum {
///     fn f(&self, _t: f64, x: &SVector<f64, 2>) -> f64 { -9.81 * x[0].sin() - 0.1 * x[1] }
///     fn g(&self, _t: f64, _x: &SVector<f64, 2>) -> f64 { 1.0 / 0.5 }
/// }
/// let fb = NormalFormFeedback::new(Pendulum, 1.0)?;
/// let x = SVector::from([0.0, 0.0]);
/// assert_eq!(fb.input(0.0, &x, 4.0), 2.0); // (4 − 0) / 2
/// # Ok::<(), ptc_core::plant::PlantError>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct NormalFormFeedback<P, T> {
    plant: P,
    g_min: T,
}

impl<P, T: Real> NormalFormFeedback<P, T> {
    /// The feedback for `plant`, with `g_min` (finite, `> 0`).
    pub fn new(plant: P, g_min: T) -> Result<Self, PlantError> {
        let g_min = check_positive("g_min", g_min)?;
        Ok(Self { plant, g_min })
    }

    /// The plant.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The declared bound `g_min`.
    pub fn g_min(&self) -> T {
        self.g_min
    }

    /// `u = (v − f(t, x)) / g(t, x)`; `0` if `|g| < g_min` or anything is
    /// non-finite (see the type's docs).
    #[inline]
    pub fn input<const N: usize>(&self, t: T, x: &SVector<T, N>, v: T) -> T
    where
        P: NormalForm<T, N>,
    {
        if !(v.finite() && all_finite(x)) {
            return T::zero();
        }
        let g = self.plant.g(t, x);
        if !g.finite() || g.abs() < self.g_min {
            return T::zero();
        }
        let f = self.plant.f(t, x);
        if !f.finite() {
            return T::zero();
        }
        saturate((v - f) / g)
    }
}

/// A chain controller composed with the linearizing feedback of a
/// [`NormalForm`] plant: `u(t, x) = (C(t, x) − f)/g`, a [`Controller`] on
/// the plant state (which, in normal form, is the chain state).
///
/// As a [`SwitchingController`] it forwards `C`'s switching function,
/// switch times and surface (the surface is `C`'s, in the same `x`), and
/// maps each one-sided limit `v±` to `(v± − f)/g`.
///
/// [`Diagnostics`] are `C`'s with `u` replaced by the plant input.
#[derive(Debug, Clone, Copy)]
pub struct FeedbackLinearized<P, C, T> {
    feedback: NormalFormFeedback<P, T>,
    controller: C,
}

impl<P, C, T: Real> FeedbackLinearized<P, C, T> {
    /// `C` on the plant of `feedback`.
    pub fn new(feedback: NormalFormFeedback<P, T>, controller: C) -> Self {
        Self {
            feedback,
            controller,
        }
    }

    /// The linearizing feedback.
    pub fn feedback(&self) -> &NormalFormFeedback<P, T> {
        &self.feedback
    }

    /// The chain controller.
    pub fn controller(&self) -> &C {
        &self.controller
    }

    /// The chain controller, mutably (to re-arm it).
    pub fn controller_mut(&mut self) -> &mut C {
        &mut self.controller
    }
}

impl<T: Real, const N: usize, P: NormalForm<T, N>, C: Controller<T, N>> Controller<T, N>
    for FeedbackLinearized<P, C, T>
{
    #[inline]
    fn control(&self, t: T, x: &SVector<T, N>) -> T {
        self.feedback.input(t, x, self.controller.control(t, x))
    }

    fn diagnostics(&self, t: T, x: &SVector<T, N>) -> Diagnostics<T> {
        let mut d = self.controller.diagnostics(t, x);
        d.u = self.feedback.input(t, x, d.u);
        d
    }

    #[inline]
    fn kappa(&self, t: T) -> T {
        self.controller.kappa(t)
    }
}

impl<T: Real, const N: usize, P: NormalForm<T, N>, C: SwitchingController<T, N>>
    SwitchingController<T, N> for FeedbackLinearized<P, C, T>
{
    fn switching(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        self.controller.switching(t, x)
    }

    fn control_on_side(&self, t: T, x: &SVector<T, N>, side: T) -> T {
        self.feedback
            .input(t, x, self.controller.control_on_side(t, x, side))
    }

    fn switch_times(&self) -> [Option<T>; 2] {
        self.controller.switch_times()
    }

    fn surface_last(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        self.controller.surface_last(t, x)
    }
}
