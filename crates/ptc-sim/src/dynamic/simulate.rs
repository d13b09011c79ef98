//! The order-erased entry points: [`simulate`] and [`sweep`].

use super::controller::DynController;
use super::mode::SimMode;
use super::output::RunOutput;
use super::plant_output::PlantOutput;
use super::plant_spec::BuiltPlant;
use super::reference_spec::BuiltReference;
use super::sweep_output::SweepOutput;
use crate::closed_loop::{SimError, SimOptions};
use crate::disturbance::Disturbance;
use crate::plant::PlantRunError;
use crate::sweep::SweepSettings;

/// One closed-loop run of `ctrl` from `x0` (length `ctrl.n()`) under `dist`,
/// with the simulator `mode`: the same run, bit for bit, as
/// [`crate::closed_loop::simulate`] or [`crate::closed_loop::simulate_sampled`]
/// on the controller behind `ctrl`.
///
/// ```
/// use ptc_sim::closed_loop::SimOptions;
/// use ptc_sim::disturbance::BuiltinDisturbance;
/// use ptc_sim::dynamic::{simulate, ControllerSpec, GainSpec, EtaSpec, LawSpec, PostLawSpec, SimMode};
/// let spec = ControllerSpec::from_tables(
///     false,
///     LawSpec::Linear { k: vec![21.0, 134.75, 257.25] },
///     Some(GainSpec { tc: 10.0, alpha: 1.0, eta: EtaSpec::Auto, t0: 0.0, kappa_max: None }),
///     Some(PostLawSpec::Gains(vec![6.0, 11.0, 6.0])),
/// )?;
/// let ctrl = spec.build(spec.order(None)?)?;
/// let opts = SimOptions::new(0.0, 12.0);
/// let run = simulate(ctrl.as_ref(), &BuiltinDisturbance::Zero, &[1.0, 0.0, 0.0], &opts, &SimMode::Continuous)?;
/// assert!(run.settling_time(1e-6).is_some_and(|t| t <= 10.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn simulate(
    ctrl: &dyn DynController,
    dist: &dyn Disturbance,
    x0: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
) -> Result<RunOutput, SimError> {
    ctrl.simulate(dist, x0, opts, mode)
}

/// The settling times of the initial states `x0s` (row-major, `ctrl.n()`
/// columns), in parallel, with the simulator `mode`
/// ([`crate::sweep::sweep`], [`crate::sweep::sweep_sampled`]: a diverged
/// sampled run counts as failed).
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    ctrl: &dyn DynController,
    dist: &dyn Disturbance,
    x0s: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
    settings: SweepSettings<'_>,
) -> Result<SweepOutput, String> {
    ctrl.sweep(dist, x0s, opts, mode, settings)
}

/// One closed-loop run of `plant` from its state `x0`, tracking `reference`
/// ([`DynController::simulate_plant`]).
#[allow(clippy::too_many_arguments)]
pub fn simulate_plant(
    ctrl: &dyn DynController,
    plant: &BuiltPlant,
    reference: &BuiltReference,
    dist: &dyn Disturbance,
    x0: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
) -> Result<PlantOutput, PlantRunError> {
    ctrl.simulate_plant(plant, reference, dist, x0, opts, mode)
}

/// The settling times of the plant states `x0s` (row-major) for a
/// single-chain `plant` tracking `reference` ([`DynController::sweep_plant`]).
#[allow(clippy::too_many_arguments)]
pub fn sweep_plant(
    ctrl: &dyn DynController,
    plant: &BuiltPlant,
    reference: &BuiltReference,
    dist: &dyn Disturbance,
    x0s: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
    settings: SweepSettings<'_>,
) -> Result<SweepOutput, String> {
    ctrl.sweep_plant(plant, reference, dist, x0s, opts, mode, settings)
}
