//! Runs with a plant at a fixed order: what [`DynController::simulate_plant`]
//! and [`DynController::sweep_plant`] of [`Erased`] do.
//!
//! [`DynController::simulate_plant`]: super::DynController::simulate_plant
//! [`DynController::sweep_plant`]: super::DynController::sweep_plant
//! [`Erased`]: super::Erased

use super::erasure::vector;
use super::mode::SimMode;
use super::plant_output::PlantOutput;
use super::plant_spec::{linear, BuiltPlant};
use super::reference_spec::BuiltReference;
use super::slice_plant::AtOrder;
use super::sweep_output::SweepOutput;
use crate::closed_loop::SimOptions;
use crate::disturbance::Disturbance;
use crate::plant::{
    simulate_arm, simulate_multi, simulate_plant, simulate_plant_sampled, sweep_multi, sweep_plant,
    Chain, NormalFormPlant, Plant, PlantError, PlantRunError,
};
use crate::sweep::SweepSettings;
use nalgebra::{SVector, Vector4};
use ptc_core::SwitchingController;

/// The reference of a single chain, `None` for regulation.
fn single(reference: &BuiltReference) -> Result<Option<&BuiltReference>, PlantError> {
    match reference {
        BuiltReference::None => Ok(None),
        BuiltReference::PerChain(v) if v.len() != 1 => Err(PlantError::DimensionMismatch {
            what: "reference (chains)",
            have: v.len(),
            expected: 1,
        }),
        BuiltReference::PerChain(v) => Ok(v.first().filter(|r| !r.is_none())),
        r => Ok(Some(r)),
    }
}

/// The references of the `m` chains of a plant with several, `None` for
/// regulation.
fn per_chain(
    reference: &BuiltReference,
    m: usize,
) -> Result<Vec<Option<&BuiltReference>>, PlantError> {
    (0..m)
        .map(|j| {
            reference
                .chain(j, m)
                .map(|r| Some(r).filter(|r| !r.is_none()))
        })
        .collect()
}

/// The error of a plant of several chains asked for as a single chain.
fn several_chains() -> PlantRunError {
    PlantError::UnsupportedMode("the plant has several chains: run it through simulate_plant")
        .into()
}

/// One run of a single-chain plant.
#[allow(clippy::too_many_arguments)]
fn one<C, P, D, const N: usize>(
    name: &'static str,
    ctrl: &C,
    plant: &P,
    reference: Option<&BuiltReference>,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
    mode: &SimMode,
) -> Result<PlantOutput, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    P: Plant<N> + ?Sized,
    D: Disturbance + ?Sized,
{
    let r = match mode {
        SimMode::Continuous => simulate_plant(ctrl, plant, reference, dist, x0, opts)?,
        SimMode::Sampled(s) => simulate_plant_sampled(ctrl, plant, reference, dist, x0, opts, s)?,
    };
    Ok(PlantOutput::from_result(name, r))
}

/// `plant` at order `N` as a `&dyn Plant<N>` for `f`, or the named error.
pub(super) fn with_plant<const N: usize, T>(
    plant: &BuiltPlant,
    f: impl FnOnce(&dyn Plant<N>) -> Result<T, PlantRunError>,
) -> Result<T, PlantRunError> {
    plant.check_order(N)?;
    match plant {
        BuiltPlant::Chain => f(&Chain),
        BuiltPlant::Linear { a, b, .. } => f(&linear::<N>(a, b)?),
        BuiltPlant::DcMotor(m) => {
            let (a, b) = m.matrices();
            f(&linear::<N>(a.transpose().as_slice(), b.as_slice())?)
        }
        BuiltPlant::Pendulum(p) => f(&NormalFormPlant::new(*p)),
        BuiltPlant::NormalForm(u) => f(&NormalFormPlant::new(AtOrder(u.as_ref()))),
        BuiltPlant::TwoLinkArm(_) | BuiltPlant::MultiNormalForm(_) => Err(several_chains()),
    }
}

/// [`super::DynController::simulate_plant`] at order `N`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn simulate_at<C, const N: usize>(
    ctrl: &C,
    plant: &BuiltPlant,
    reference: &BuiltReference,
    dist: &dyn Disturbance,
    x0: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
) -> Result<PlantOutput, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
{
    plant.check_order(N)?;
    let len = plant.state_len(N);
    if x0.len() != len {
        return Err(PlantError::DimensionMismatch {
            what: "x0",
            have: x0.len(),
            expected: len,
        }
        .into());
    }
    if let BuiltPlant::TwoLinkArm(arm) = plant {
        let refs = [reference.chain(0, 2)?, reference.chain(1, 2)?];
        let refs = refs.map(|r| Some(r).filter(|r| !r.is_none()));
        let x0 = Vector4::from_fn(|i, _| x0.get(i).copied().unwrap_or(0.0));
        let r = simulate_arm(arm, [ctrl, ctrl], refs, dist, x0, opts, mode.sampling())?;
        return Ok(PlantOutput::from_arm(r));
    }
    if plant.chains() > 1 {
        let m = plant.chains();
        let refs = per_chain(reference, m)?;
        let ctrls = vec![ctrl; m];
        let r = plant
            .with_multi(|p| simulate_multi(p, &ctrls, &refs, dist, x0, opts, mode.sampling()))
            .ok_or_else(several_chains)??;
        return Ok(PlantOutput::from_multi(plant.name(), r));
    }
    let reference = single(reference)?;
    let name = plant.name();
    with_plant::<N, _>(plant, |p| {
        one(name, ctrl, p, reference, dist, vector::<N>(x0), opts, mode)
    })
}

/// [`super::DynController::sweep_plant`] at order `N`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep_at<C, const N: usize>(
    ctrl: &C,
    plant: &BuiltPlant,
    reference: &BuiltReference,
    dist: &dyn Disturbance,
    x0s: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
    settings: SweepSettings<'_>,
) -> Result<SweepOutput, String>
where
    C: SwitchingController<f64, N> + Sync + ?Sized,
{
    plant.check_order(N).map_err(|e| e.to_string())?;
    let len = plant.state_len(N);
    if !x0s.len().is_multiple_of(len) {
        return Err(format!(
            "x0s has {} values, not a whole number of plant states of {len} values",
            x0s.len()
        ));
    }
    if plant.chains() > 1 {
        let m = plant.chains();
        let refs = per_chain(reference, m).map_err(|e| e.to_string())?;
        let ctrls = vec![ctrl; m];
        return crate::with_n!(len, S => {
            let states: Vec<SVector<f64, S>> = x0s.chunks_exact(S).map(vector::<S>).collect();
            plant
                .with_multi(|p| {
                    sweep_multi::<C, BuiltReference, dyn Disturbance, N, S>(
                        p,
                        &ctrls,
                        &refs,
                        dist,
                        &states,
                        opts,
                        mode.sampling(),
                        settings,
                    )
                })
                .ok_or_else(|| several_chains().to_string())?
                .map(SweepOutput::from_result)
        }, other => Err(format!(
            "a plant state of {other} values: sweeps of several chains need at most {} values",
            crate::dispatch::N_MAX
        )));
    }
    let reference = single(reference).map_err(|e| e.to_string())?;
    let states: Vec<SVector<f64, N>> = x0s.chunks_exact(N).map(vector::<N>).collect();
    let r = with_plant::<N, _>(plant, |p| {
        sweep_plant(
            ctrl,
            p,
            reference,
            dist,
            &states,
            opts,
            mode.sampling(),
            settings,
        )
        .map_err(|m| PlantRunError::Sim(crate::closed_loop::SimError::InvalidInput(m)))
    })
    .map_err(|e| e.to_string())?;
    Ok(SweepOutput::from_result(r))
}
