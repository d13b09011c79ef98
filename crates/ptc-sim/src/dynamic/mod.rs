//! The order-erased run-time layer shared by the front ends (the Python
//! bindings and the `ptc` command): laws, controllers, simulation modes and
//! results whose plant order `n` is chosen at run time.
//!
//! ptc-core and the simulators are generic over a `const N`; a front end
//! reads `n` at run time. This module turns one into the other once:
//!
//! | concept | type |
//! |---|---|
//! | a built-in law by its parameters (serde: the `[law]` table) | [`LawSpec`] |
//! | a user law of run-time order (a Python callable) | [`SliceLaw`] |
//! | either of them | [`LawSource`] |
//! | a built-in law built at order `N` | [`BuiltLaw`] ([`LawSpec::build`]) |
//! | every law of order `N`, one type, `Law<f64, N>` | [`AnyLaw`] |
//! | the gain (serde: the `[gain]` table), `η` or `"auto"`, `w_l` | [`GainSpec`], [`EtaSpec`], [`PostLawSpec`] |
//! | a controller by its parts, and its builder | [`ControllerSpec`] |
//! | a built law of order `n`, evaluated on slices | [`DynLaw`] ([`LawSource::build_dyn`]) |
//! | a built controller of order `n` | [`DynController`] (from any `SwitchingController<f64, N>` by [`Erased`]) |
//! | continuous or sampled-data (serde: the `[mode]` table) | [`SimMode`], [`ModeSpec`] |
//! | a run's and a sweep's results | [`RunOutput`] ([`TrajectoryOutput`]), [`SweepOutput`] |
//! | runs each under its own disturbance (a search's population) | [`run_cases`] |
//! | the slowest-settling initial state (and disturbance) of a box | [`worst_case`] ([`SearchSpec`], [`WorstCase`]) |
//! | why a build failed | [`LawError`], [`BuildError`] |
//! | a run's or a sweep's memory, estimated before it starts, and the refusal | [`MemoryEstimate`], [`OverBudget`] |
//! | a plant (serde: the `[plant]` table), validated | [`PlantSpec`], [`BuiltPlant`] |
//! | a reference (serde: the `[reference]` table), validated; a user one | [`ReferenceSpec`], [`BuiltReference`], [`SliceReference`] |
//! | a user plant in normal form on slices (Python callables) | [`SliceNormalForm`] |
//! | a run with a plant: `x`, `u`, `v`, the error | [`PlantOutput`] ([`PlantSamples`]) |
//! | a box of initial states for a sweep, row-major | [`grid_box`], [`random_box`], [`BoxStates`] (a block at a time) |
//!
//! Building goes `spec.order(n)` (the order the laws agree on), then
//! `spec.build(n)`, which monomorphises through [`with_n!`](crate::with_n)
//! once; every later call is a virtual call into code generic in `N`, so a
//! run is the same run, bit for bit, as the generic simulator's.
//!
//! ```
//! use ptc_sim::closed_loop::SimOptions;
//! use ptc_sim::disturbance::BuiltinDisturbance;
//! use ptc_sim::dynamic::{simulate, ControllerSpec, LawSpec, SimMode};
//! use ptc_core::AldanaLopezParams;
//! // Ex:Polyakov's law used autonomously.
//! let law = LawSpec::AldanaLopez(AldanaLopezParams {
//!     alpha1: 4.0, beta1: 0.25, alpha2: 4.0, beta2: 0.25,
//!     p: 0.5, q: 3.0, k: 1.5, tc1: 5.0, tc2: 5.0, l: 1.0,
//! });
//! let spec = ControllerSpec::from_tables(true, law, None, None)?;
//! let ctrl = spec.build(spec.order(None)?)?;
//! assert_eq!(ctrl.info().ubst, Some(10.0));
//! let dist = BuiltinDisturbance::Sine { amplitude: 1.0, period: 5.0, phase: 0.0 };
//! let run = simulate(ctrl.as_ref(), &dist, &[1.0, 1.0], &SimOptions::new(0.0, 12.0), &SimMode::Continuous)?;
//! assert!(run.settling_time(1e-3).is_some_and(|t| t < 10.0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#[macro_use]
mod forward_law;

mod any_law;
mod budget;
mod builtin_law;
mod bytes;
mod cases;
mod controller;
mod controller_spec;
mod dyn_law;
mod erasure;
mod error;
mod initial_states;
mod law_source;
mod mode;
mod mode_spec;
mod output;
mod plant_eval;
mod plant_output;
mod plant_run;
mod plant_spec;
mod reference_spec;
mod simulate;
mod slice_law;
mod slice_plant;
mod sweep_output;
mod worst_case;

pub use any_law::AnyLaw;
pub use budget::{sample_bytes, sweep_row_bytes, MemoryEstimate, DEFAULT_MAX_MEMORY, STEP_EXTRAS};
pub use builtin_law::{BuiltLaw, LawSpec};
pub use bytes::{fmt_bytes, parse_bytes};
pub use cases::run_cases;
pub use controller::{ControllerInfo, DesignFn, DynController, Erased, StopFn};
pub use controller_spec::{
    ControllerKind, ControllerSpec, EtaSpec, GainSpec, PostLaw, PostLawSpec,
};
pub use dyn_law::DynLaw;
pub use error::{BudgetDriver, BuildError, LawError, OverBudget, Part};
pub use initial_states::{grid_box, random_box, BoxStates};
pub use law_source::LawSource;
pub use mode::SimMode;
pub use mode_spec::ModeSpec;
pub use output::{RunOutput, TrajectoryOutput};
pub use plant_output::{PlantOutput, PlantSamples};
pub use plant_spec::{BuiltPlant, DcMotorTable, PendulumTable, PlantSpec, TwoLinkArmTable};
pub use reference_spec::{BuiltReference, ReferenceSpec, SliceReference};
pub use simulate::{simulate, simulate_plant, sweep, sweep_plant};
pub use slice_law::SliceLaw;
pub use slice_plant::SliceNormalForm;
pub use sweep_output::{record_of_output, SweepOutput, MAX_FAILURES};
pub use worst_case::{worst_case, SearchSpec, WorstCase};

#[cfg(test)]
mod tests;
