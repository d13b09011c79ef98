//! The runs with a plant: [`simulate_plant`] (continuous),
//! [`simulate_plant_sampled`] (zero-order hold) and [`sweep_plant`].

use super::error::PlantRunError;
use super::output::{PlantResult, PlantTrajectory};
use super::plant_trait::Plant;
use super::reference::Reference;
use super::tracking::Tracking;
use crate::closed_loop::{
    simulate_on, simulate_sampled_on, IntegratorChain, SampledOptions, SimError, SimOptions,
    SimResult, Trajectory,
};
use crate::disturbance::Disturbance;
use crate::sweep::{sweep_with, SweepResult, SweepSettings};
use nalgebra::SVector;
use ptc_core::SwitchingController;

/// The run's fault, if any, else `r`.
fn checked<T, P: ?Sized, R: ?Sized>(
    lp: &Tracking<'_, P, R>,
    r: Result<T, SimError>,
) -> Result<T, PlantRunError> {
    if let Some(f) = lp.fault() {
        return Err(f.clone().into());
    }
    Ok(r?)
}

/// Continuous-mode samples `(t, e, w)` in the plant's terms.
fn from_chain_samples<P, R, const N: usize>(
    lp: &Tracking<'_, P, R>,
    tr: &Trajectory<N>,
) -> PlantTrajectory<N>
where
    P: Plant<N> + ?Sized,
    R: Reference + ?Sized,
{
    let mut out = PlantTrajectory::default();
    for ((&t, e), &w) in tr.t.iter().zip(&tr.x).zip(&tr.u) {
        let x = lp.plant_state(t, e);
        let v = lp.chain_input(t, w);
        out.t.push(t);
        out.u.push(lp.plant_input(t, &x, v));
        out.v.push(v);
        out.error.push(x - lp.reference_state(t));
        out.x.push(x);
        out.e.push(*e);
    }
    out
}

/// Sampled-mode samples `(t, x, u)` in the plant's terms.
fn from_plant_samples<P, R, const N: usize>(
    lp: &Tracking<'_, P, R>,
    tr: &Trajectory<N>,
) -> PlantTrajectory<N>
where
    P: Plant<N> + ?Sized,
    R: Reference + ?Sized,
{
    use crate::closed_loop::HeldPlant;
    let mut out = PlantTrajectory::default();
    for ((&t, x), &u) in tr.t.iter().zip(&tr.x).zip(&tr.u) {
        out.t.push(t);
        out.u.push(u);
        out.v.push(lp.chain_input_of(t, x, u));
        out.error.push(x - lp.reference_state(t));
        out.e.push(HeldPlant::error(lp, t, x));
        out.x.push(*x);
    }
    out
}

/// The result in the plant's terms.
fn plant_result<const N: usize>(
    sim: SimResult<N>,
    map: impl Fn(&Trajectory<N>) -> PlantTrajectory<N>,
    x_end: SVector<f64, N>,
) -> PlantResult<N> {
    let steps = map(&sim.steps);
    let grid = sim.grid.as_ref().map(&map);
    let max_abs_u = steps
        .max_abs_u()
        .max(grid.as_ref().map_or(0.0, |g| g.max_abs_u()));
    PlantResult {
        sim,
        steps,
        grid,
        max_abs_u,
        x_end,
    }
}

/// The continuous run of `lp` from `e0`: on the chain's own right-hand side
/// ([`IntegratorChain`]) when the closed loop is the chain
/// ([`Tracking::is_chain`]: the same `e'`, `π` and run, without the plant
/// per evaluation), else on the plant's dynamics pushed through its map.
fn continuous<C, P, R, D, const N: usize>(
    ctrl: &C,
    lp: &Tracking<'_, P, R>,
    dist: &D,
    e0: SVector<f64, N>,
    opts: &SimOptions,
) -> Result<SimResult<N>, SimError>
where
    C: SwitchingController<f64, N> + ?Sized,
    P: Plant<N> + ?Sized,
    R: Reference + ?Sized,
    D: Disturbance + ?Sized,
{
    if lp.is_chain::<N>() {
        simulate_on(ctrl, &IntegratorChain, dist, e0, opts)
    } else {
        simulate_on(ctrl, lp, dist, e0, opts)
    }
}

/// The continuous closed loop of `plant` from its state `x0` under
/// `ctrl`, tracking `reference` (`None`: regulation to the origin of the
/// chain coordinates), with the matched disturbance `dist`: the simulator
/// integrates the controller's coordinates `e = Z(t, x) − R(t)`
/// ([`Tracking`]) with the plant's dynamics pushed through the map (the
/// chain's own right-hand side when that is the chain,
/// [`Plant::closed_loop_is_chain`], under regulation or a built-in
/// reference, [`Tracking::is_chain`]), so the Filippov
/// sliding of a sign law is computed on the controller's surface.
pub fn simulate_plant<C, P, R, D, const N: usize>(
    ctrl: &C,
    plant: &P,
    reference: Option<&R>,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
) -> Result<PlantResult<N>, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    P: Plant<N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    let lp = Tracking::new::<N>(plant, reference)?;
    let e0 = crate::closed_loop::HeldPlant::error(&lp, opts.t_start, &x0);
    let r = continuous(ctrl, &lp, dist, e0, opts);
    let sim = checked(&lp, r)?;
    let x_end = lp.plant_state(opts.t_end.min(f64::MAX), &sim.x_end);
    let out = plant_result(sim, |tr| from_chain_samples(&lp, tr), x_end);
    checked(&lp, Ok(out))
}

/// The sampled-data loop of `plant` from its state `x0`
/// ([`crate::closed_loop::simulate_sampled_on`]): noise on the measured
/// plant state, saturation of the plant input, the plant integrated between
/// samples (exactly for the chain, by Dormand–Prince to `opts`' tolerances
/// otherwise).
pub fn simulate_plant_sampled<C, P, R, D, const N: usize>(
    ctrl: &C,
    plant: &P,
    reference: Option<&R>,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
    sampling: &SampledOptions,
) -> Result<PlantResult<N>, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    P: Plant<N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    let lp = Tracking::new::<N>(plant, reference)?;
    let r = simulate_sampled_on(ctrl, &lp, dist, x0, opts, sampling);
    let sim = checked(&lp, r)?;
    let x_end = sim.x_end;
    let out = plant_result(sim, |tr| from_plant_samples(&lp, tr), x_end);
    checked(&lp, Ok(out))
}

/// The settling times (on `‖e‖₂ <= settings.eps`) of the plant states `x0s`, in
/// parallel ([`crate::sweep::sweep_with`]): continuous mode when `sampling`
/// is `None`; a plant fault fails that run (with its message).
#[allow(clippy::too_many_arguments)]
pub fn sweep_plant<C, P, R, D, const N: usize>(
    ctrl: &C,
    plant: &P,
    reference: Option<&R>,
    dist: &D,
    x0s: &[SVector<f64, N>],
    opts: &SimOptions,
    sampling: Option<&SampledOptions>,
    settings: SweepSettings<'_>,
) -> Result<SweepResult<N>, String>
where
    C: SwitchingController<f64, N> + Sync + ?Sized,
    P: Plant<N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    Tracking::new::<N>(plant, reference).map_err(|e| e.to_string())?;
    sweep_with(x0s, opts, settings, |x0, o| {
        let lp = Tracking::new::<N>(plant, reference)
            .map_err(|e| SimError::InvalidInput(e.to_string()))?;
        let r = match sampling {
            None => {
                let e0 = crate::closed_loop::HeldPlant::error(&lp, o.t_start, &x0);
                continuous(ctrl, &lp, dist, e0, o)
            }
            Some(s) => simulate_sampled_on(ctrl, &lp, dist, x0, o, s),
        };
        match lp.fault() {
            Some(f) => Err(SimError::InvalidInput(f.to_string())),
            None => r,
        }
    })
}
