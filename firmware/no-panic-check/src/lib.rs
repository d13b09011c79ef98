//! Link-time proof that `Controller::control` of every paper controller,
//! `TickController::control` (ticks since the arming, the state as an
//! array), and `ImplicitController::control` and `step` of its implicit
//! discretization, cannot panic, for `f32` and `f64`; module [`plant`] does
//! the same for the per-sample calls of `ptc_core::plant`.
//!
//! Each function below is `#[no_panic]`: the `no-panic` crate wraps its body
//! in a guard whose destructor, reachable only if the body unwinds, calls an
//! undefined symbol. If the optimiser cannot prove that no panic path
//! remains (an index out of bounds, an `unwrap`, an overflow check, a
//! `panic!`), linking any binary that uses the function fails with an error
//! naming it. `cargo test --release` links them into the test binary (and
//! also runs them on hostile inputs). This holds for the code the host
//! optimiser produces; the firmware additionally links with
//! `panic = "abort"` and a panic handler that exits with failure, which its
//! runs never reach.
#![no_std]

pub mod plant;

use ptc_core::examples::{BasinExample, LinearExample, PolyakovExample};
use ptc_core::nalgebra::SVector;
use ptc_core::PredefinedTimeController;
use ptc_core::{AldanaLopezLaw, AutonomousController, BasinLaw, Controller, LinearLaw};
use ptc_core::{ImplicitController, ImplicitStep, TickController};

macro_rules! checked {
    ($($name:ident: $ty:ty, $t:ty, $n:literal;)*) => {$(
        /// The per-sample call, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $name(c: &$ty, t: $t, x: &SVector<$t, $n>) -> $t {
            c.control(t, x)
        }
    )*};
}

/// The linear controller with `n = 2` (as in the firmware).
pub type Linear2<T> = PredefinedTimeController<T, 2, LinearLaw<T, 2>, LinearLaw<T, 2>>;

checked! {
    linear3_f32: LinearExample<f32>, f32, 3;
    linear3_f64: LinearExample<f64>, f64, 3;
    linear2_f32: Linear2<f32>, f32, 2;
    linear2_f64: Linear2<f64>, f64, 2;
    basin3_f32: BasinExample<f32>, f32, 3;
    basin3_f64: BasinExample<f64>, f64, 3;
    aldana2_f32: PolyakovExample<f32>, f32, 2;
    aldana2_f64: PolyakovExample<f64>, f64, 2;
    basin3_autonomous_f32: AutonomousController<f32, BasinLaw<f32, 3>>, f32, 3;
    aldana2_autonomous_f32: AutonomousController<f32, AldanaLopezLaw<f32>>, f32, 2;
}

/// A [`PredefinedTimeController`] type's tick-driven form.
pub type Ticked<C> = <C as IntoTicked>::Ticked;

/// Maps a controller type to its [`TickController`].
pub trait IntoTicked {
    /// The tick-driven controller.
    type Ticked;
}

impl<T: ptc_core::Real, const N: usize, W0, WL> IntoTicked
    for PredefinedTimeController<T, N, W0, WL>
{
    type Ticked = TickController<T, N, W0, WL>;
}

macro_rules! checked_ticks {
    ($($name:ident: $ty:ty, $t:ty, $n:literal;)*) => {$(
        /// The tick-driven per-sample call, proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $name(c: &Ticked<$ty>, now: u64, x: &[$t; $n]) -> $t {
            c.control(now, x)
        }
    )*};
}

checked_ticks! {
    ticks_linear3_f32: LinearExample<f32>, f32, 3;
    ticks_linear3_f64: LinearExample<f64>, f64, 3;
    ticks_basin3_f32: BasinExample<f32>, f32, 3;
    ticks_basin3_f64: BasinExample<f64>, f64, 3;
    ticks_aldana2_f32: PolyakovExample<f32>, f32, 2;
    ticks_aldana2_f64: PolyakovExample<f64>, f64, 2;
}

macro_rules! checked_implicit {
    ($($control:ident, $step:ident: $ty:ty, $t:ty, $n:literal;)*) => {$(
        /// The implicit per-sample call `ImplicitController::control`,
        /// proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $control(c: &ImplicitController<$t, $n, $ty>, t: $t, x: &SVector<$t, $n>) -> $t {
            c.control(t, x)
        }

        /// The implicit per-sample solve `ImplicitController::step`,
        /// proved panic-free at link time.
        #[no_panic::no_panic]
        #[inline(never)]
        pub fn $step(
            c: &ImplicitController<$t, $n, $ty>,
            t: $t,
            x: &SVector<$t, $n>,
        ) -> ImplicitStep<$t> {
            c.step(t, x)
        }
    )*};
}

checked_implicit! {
    implicit_linear3_f32, implicit_linear3_step_f32: LinearExample<f32>, f32, 3;
    implicit_linear3_f64, implicit_linear3_step_f64: LinearExample<f64>, f64, 3;
    implicit_linear2_f32, implicit_linear2_step_f32: Linear2<f32>, f32, 2;
    implicit_linear2_f64, implicit_linear2_step_f64: Linear2<f64>, f64, 2;
    implicit_basin3_f32, implicit_basin3_step_f32: BasinExample<f32>, f32, 3;
    implicit_basin3_f64, implicit_basin3_step_f64: BasinExample<f64>, f64, 3;
    implicit_aldana2_f32, implicit_aldana2_step_f32: PolyakovExample<f32>, f32, 2;
    implicit_aldana2_f64, implicit_aldana2_step_f64: PolyakovExample<f64>, f64, 2;
    implicit_basin3_autonomous_f32, implicit_basin3_autonomous_step_f32:
        AutonomousController<f32, BasinLaw<f32, 3>>, f32, 3;
    implicit_aldana2_autonomous_f32, implicit_aldana2_autonomous_step_f32:
        AutonomousController<f32, AldanaLopezLaw<f32>>, f32, 2;
}
