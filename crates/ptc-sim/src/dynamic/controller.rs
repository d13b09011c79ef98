//! [`DynController`]: a controller of run-time order `n`, and [`Erased`],
//! which makes one of any `SwitchingController<f64, N>`.

use super::erasure::vector;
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
use nalgebra::SVector;
use ptc_core::design::sampled::{SampledDesign, SampledSpec};
use ptc_core::{Diagnostics, SwitchingController};

/// What a built controller tells about its bound.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ControllerInfo {
    /// `t0 + Tc`, the end of the window (redesigned controllers).
    pub tc_end: Option<f64>,
    /// The settling bound that applies: `t0 + Tc` (redesigned), the law's
    /// `T_f` (autonomous, if known).
    pub ubst: Option<f64>,
    /// The `η` used (redesigned).
    pub eta: Option<f64>,
}

/// The sampling-aware design of a controller of type `C`
/// ([`ptc_core::design::sampled::design`] for a predefined-time controller).
pub type DesignFn<C> = fn(&C, &SampledSpec) -> Result<SampledDesign, ptc_core::Error>;

/// The stop condition of a batch, asked after each row (e.g. "a Python
/// law has raised").
pub type StopFn<'a> = &'a dyn Fn() -> bool;

/// A controller of plant order `n` with `N` erased: the control law and the
/// simulator entry points on slices.
///
/// States are slices of length `n`; a shorter one is padded with zeros and
/// a longer one cut (callers check the length first, as the simulator entry
/// points do). Batches are row-major: `x` holds `rows` (or 1) states of
/// length `n`, `t` holds `rows` (or 1) times; a single state or time is used
/// for every row.
pub trait DynController: Send + Sync {
    /// The plant order `n`.
    fn n(&self) -> usize;

    /// The controller's bound and `η`.
    fn info(&self) -> ControllerInfo;

    /// `u(t, x)`.
    fn control(&self, t: f64, x: &[f64]) -> f64;

    /// `u(t, x)` with what led to it.
    fn diagnostics(&self, t: f64, x: &[f64]) -> Diagnostics<f64>;

    /// `u(t_i, x_i)` for `rows` rows; stops early (returning fewer values)
    /// once `stop()` is true after a row, or when `t` or `x` has too few rows.
    fn control_many(&self, t: &[f64], x: &[f64], rows: usize, stop: StopFn<'_>) -> Vec<f64>;

    /// The diagnostics of each row (as [`DynController::control_many`]).
    fn diagnostics_many(
        &self,
        t: &[f64],
        x: &[f64],
        rows: usize,
        stop: StopFn<'_>,
    ) -> Vec<Diagnostics<f64>>;

    /// One closed-loop run from `x0` (length `n`) with the simulator `mode`.
    fn simulate(
        &self,
        dist: &dyn Disturbance,
        x0: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
    ) -> Result<RunOutput, SimError>;

    /// [`crate::sweep::sweep`] (continuous `mode`) or
    /// [`crate::sweep::sweep_sampled`] (sampled `mode`) over the rows of
    /// `x0s` (row-major, `n` columns), in parallel as `settings` asks.
    fn sweep(
        &self,
        dist: &dyn Disturbance,
        x0s: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
        settings: SweepSettings<'_>,
    ) -> Result<SweepOutput, String>;

    /// One closed-loop run of `plant` from its state `x0` (length
    /// [`BuiltPlant::state_len`]), tracking `reference`, with the simulator
    /// `mode` ([`crate::plant`]): the plant's order must be `n`, named
    /// errors ([`crate::plant::PlantError`]) for every mismatch.
    #[allow(clippy::too_many_arguments)]
    fn simulate_plant(
        &self,
        plant: &BuiltPlant,
        reference: &BuiltReference,
        dist: &dyn Disturbance,
        x0: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
    ) -> Result<PlantOutput, PlantRunError>;

    /// [`DynController::sweep`] of a `plant` tracking `reference`
    /// ([`crate::plant::sweep_plant`], or [`crate::plant::sweep_multi`] for
    /// several chains; settling on `‖e‖₂`, `max_j ‖e_j‖₂` for several).
    #[allow(clippy::too_many_arguments)]
    fn sweep_plant(
        &self,
        plant: &BuiltPlant,
        reference: &BuiltReference,
        dist: &dyn Disturbance,
        x0s: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
        settings: SweepSettings<'_>,
    ) -> Result<SweepOutput, String>;

    /// The sampling-aware design of this controller's explicit ZOH loop
    /// ([`ptc_core::design::sampled::design`], docs/method.md §7.10), or
    /// `None` when it has none (an autonomous controller: no gain to cap).
    /// The default is `None`.
    fn design_sampled(&self, spec: &SampledSpec) -> Option<Result<SampledDesign, ptc_core::Error>> {
        let _ = spec;
        None
    }
}

/// Any `SwitchingController<f64, N>` as a [`DynController`].
#[derive(Debug, Clone)]
pub struct Erased<C, const N: usize> {
    ctrl: C,
    info: ControllerInfo,
    design: Option<DesignFn<C>>,
}

impl<C, const N: usize> Erased<C, N>
where
    C: SwitchingController<f64, N> + Send + Sync,
{
    /// Wraps `ctrl` (with no bound information).
    pub fn new(ctrl: C) -> Self {
        Self::with_info(ctrl, ControllerInfo::default())
    }

    /// Wraps `ctrl` with what it tells about its bound.
    pub fn with_info(ctrl: C, info: ControllerInfo) -> Self {
        Self {
            ctrl,
            info,
            design: None,
        }
    }

    /// The same wrapper answering [`DynController::design_sampled`] with
    /// `design` (for a predefined-time controller:
    /// `ptc_core::design::sampled::design`).
    pub fn with_design(mut self, design: DesignFn<C>) -> Self {
        self.design = Some(design);
        self
    }

    /// The wrapped controller.
    pub fn inner(&self) -> &C {
        &self.ctrl
    }
}

/// Row `i` of a broadcast batch: its time and state, `None` past the end.
#[inline]
fn row<'a, const N: usize>(t: &[f64], x: &'a [f64], i: usize) -> Option<(f64, &'a [f64])> {
    let ti = if t.len() == 1 { 0 } else { i };
    let xi = if x.len() == N { 0 } else { i };
    let tv = *t.get(ti)?;
    let xs = x.get(xi * N..(xi + 1) * N)?;
    Some((tv, xs))
}

impl<C, const N: usize> DynController for Erased<C, N>
where
    C: SwitchingController<f64, N> + Send + Sync,
{
    fn n(&self) -> usize {
        N
    }

    fn info(&self) -> ControllerInfo {
        self.info
    }

    fn control(&self, t: f64, x: &[f64]) -> f64 {
        self.ctrl.control(t, &vector::<N>(x))
    }

    fn diagnostics(&self, t: f64, x: &[f64]) -> Diagnostics<f64> {
        self.ctrl.diagnostics(t, &vector::<N>(x))
    }

    fn control_many(&self, t: &[f64], x: &[f64], rows: usize, stop: StopFn<'_>) -> Vec<f64> {
        each_row::<N, _>(t, x, rows, stop, |ti, xi| self.ctrl.control(ti, xi))
    }

    fn diagnostics_many(
        &self,
        t: &[f64],
        x: &[f64],
        rows: usize,
        stop: StopFn<'_>,
    ) -> Vec<Diagnostics<f64>> {
        each_row::<N, _>(t, x, rows, stop, |ti, xi| self.ctrl.diagnostics(ti, xi))
    }

    fn simulate(
        &self,
        dist: &dyn Disturbance,
        x0: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
    ) -> Result<RunOutput, SimError> {
        if x0.len() != N {
            return Err(SimError::InvalidInput(format!(
                "x0 has {} values but the plant order is n = {N}",
                x0.len()
            )));
        }
        let r = mode.run(&self.ctrl, dist, vector::<N>(x0), opts)?;
        Ok(RunOutput::from_result(r))
    }

    fn sweep(
        &self,
        dist: &dyn Disturbance,
        x0s: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
        settings: SweepSettings<'_>,
    ) -> Result<SweepOutput, String> {
        if !x0s.len().is_multiple_of(N) {
            return Err(format!(
                "x0s has {} values, not a whole number of states of n = {N}",
                x0s.len()
            ));
        }
        let states: Vec<SVector<f64, N>> = x0s.chunks_exact(N).map(vector::<N>).collect();
        let r = match mode {
            SimMode::Continuous => crate::sweep::sweep(&self.ctrl, dist, &states, opts, settings)?,
            SimMode::Sampled(s) => {
                crate::sweep::sweep_sampled(&self.ctrl, dist, &states, opts, s, settings)?
            }
        };
        Ok(SweepOutput::from_result(r))
    }

    fn simulate_plant(
        &self,
        plant: &BuiltPlant,
        reference: &BuiltReference,
        dist: &dyn Disturbance,
        x0: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
    ) -> Result<PlantOutput, PlantRunError> {
        super::plant_run::simulate_at::<C, N>(&self.ctrl, plant, reference, dist, x0, opts, mode)
    }

    fn sweep_plant(
        &self,
        plant: &BuiltPlant,
        reference: &BuiltReference,
        dist: &dyn Disturbance,
        x0s: &[f64],
        opts: &SimOptions,
        mode: &SimMode,
        settings: SweepSettings<'_>,
    ) -> Result<SweepOutput, String> {
        super::plant_run::sweep_at::<C, N>(
            &self.ctrl, plant, reference, dist, x0s, opts, mode, settings,
        )
    }

    fn design_sampled(&self, spec: &SampledSpec) -> Option<Result<SampledDesign, ptc_core::Error>> {
        self.design.map(|d| d(&self.ctrl, spec))
    }
}

/// `f(t_i, x_i)` for the rows `i < rows` of a broadcast batch ([`row`]),
/// stopping after the row at which `stop()` turns true.
fn each_row<const N: usize, R>(
    t: &[f64],
    x: &[f64],
    rows: usize,
    stop: StopFn<'_>,
    f: impl Fn(f64, &SVector<f64, N>) -> R,
) -> Vec<R> {
    let mut out = Vec::with_capacity(rows);
    for i in 0..rows {
        let Some((ti, xi)) = row::<N>(t, x, i) else {
            break;
        };
        out.push(f(ti, &vector::<N>(xi)));
        if stop() {
            break;
        }
    }
    out
}
