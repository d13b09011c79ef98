//! [`LinearFeedback`]: a chain controller on a [`LinearPlant`]'s state,
//! `u(t, x) = v − k·z` with `z = T x` and `v = C(t, z)` (docs/method.md §9.2).

use super::linear::LinearPlant;
use crate::controller::{Controller, Diagnostics, SwitchingController};
use crate::real::Real;
use nalgebra::SVector;

/// A chain controller `C` composed with the Brunovsky transform of a
/// [`LinearPlant`]: a [`Controller`] on the plant state `x`,
///
/// ```text
/// z = T x,   u = C(t, z) − k·z
/// ```
///
/// As a [`SwitchingController`] it evaluates `C`'s switching function and
/// one-sided limits at `z = T x` and forwards the switch times; it has no
/// closed-form surface in `x` (`z_1 … z_{n−1}` depend on `x_n` through
/// `T`), so [`SwitchingController::surface_last`] is `None` and a simulator
/// root-finds `σ` instead. [`Diagnostics`] are `C`'s at `z` with `u`
/// replaced by the plant input. Safe outputs: those of
/// [`LinearPlant::to_chain`] and [`LinearPlant::input`].
///
/// ```
/// use ptc_core::plant::{LinearFeedback, LinearPlant};
/// use ptc_core::{examples, Controller};
/// use nalgebra::{Matrix3, Vector3};
/// let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, -10.0, 1.0, 0.0, -0.02, -2.0);
/// let plant = LinearPlant::new(a, Vector3::new(0.0, 0.0, 2.0))?;
/// let ctrl = LinearFeedback::new(plant, examples::linear::<f64>()?);
/// let x = Vector3::new(1.0, 0.0, 0.0);
/// let z = plant.to_chain(&x);
/// assert_eq!(ctrl.control(0.0, &x), plant.input(&z, ctrl.controller().control(0.0, &z)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct LinearFeedback<T: Real, const N: usize, C> {
    plant: LinearPlant<T, N>,
    controller: C,
}

impl<T: Real, const N: usize, C> LinearFeedback<T, N, C> {
    /// `controller` on `plant`.
    pub fn new(plant: LinearPlant<T, N>, controller: C) -> Self {
        Self { plant, controller }
    }

    /// The plant.
    pub fn plant(&self) -> &LinearPlant<T, N> {
        &self.plant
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

impl<T: Real, const N: usize, C: Controller<T, N>> Controller<T, N> for LinearFeedback<T, N, C> {
    #[inline]
    fn control(&self, t: T, x: &SVector<T, N>) -> T {
        let z = self.plant.to_chain(x);
        self.plant.input(&z, self.controller.control(t, &z))
    }

    fn diagnostics(&self, t: T, x: &SVector<T, N>) -> Diagnostics<T> {
        let z = self.plant.to_chain(x);
        let mut d = self.controller.diagnostics(t, &z);
        d.u = self.plant.input(&z, d.u);
        d
    }

    #[inline]
    fn kappa(&self, t: T) -> T {
        self.controller.kappa(t)
    }
}

impl<T: Real, const N: usize, C: SwitchingController<T, N>> SwitchingController<T, N>
    for LinearFeedback<T, N, C>
{
    fn switching(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        self.controller.switching(t, &self.plant.to_chain(x))
    }

    fn control_on_side(&self, t: T, x: &SVector<T, N>, side: T) -> T {
        let z = self.plant.to_chain(x);
        self.plant
            .input(&z, self.controller.control_on_side(t, &z, side))
    }

    fn switch_times(&self) -> [Option<T>; 2] {
        self.controller.switch_times()
    }
}
