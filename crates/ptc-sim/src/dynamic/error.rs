//! Why a law or a controller could not be built from its specification.

use core::fmt;

/// Why [`LawSpec::build`](super::LawSpec::build) failed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum LawError {
    /// ptc-core's constructor rejected a parameter (or, for Aldana-López,
    /// the order: [`UnsupportedDimension`](ptc_core::Error::UnsupportedDimension)).
    Core(ptc_core::Error),
    /// The law has `have` gains where the plant order is `order`.
    GainCount {
        /// The number of gains given.
        have: usize,
        /// The plant order.
        order: usize,
    },
    /// A user law declared for order `have` used at order `order`.
    Order {
        /// The law's declared order.
        have: usize,
        /// The plant order.
        order: usize,
    },
}

impl From<ptc_core::Error> for LawError {
    fn from(e: ptc_core::Error) -> Self {
        LawError::Core(e)
    }
}

impl fmt::Display for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LawError::Core(e) => e.fmt(f),
            LawError::GainCount { have, order } => {
                write!(f, "k has {have} values but the plant order is n = {order}")
            }
            LawError::Order { have, order } => write!(
                f,
                "the law has order n = {have}, but the controller has n = {order}"
            ),
        }
    }
}

impl std::error::Error for LawError {}

/// The part of a controller specification an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The redesigned law `w_L0`.
    Law,
    /// The post-window law `w_L`.
    PostLaw,
    /// The time-base generator (`tc`, `alpha`, `eta`, `t0`, `kappa_max`).
    Gain,
    /// The controller itself (Lemma 2's root condition, `η` against the
    /// law's settling bound, `u_max`).
    Controller,
}

impl Part {
    /// `"law"`, `"post_law"`, `"gain"` or `"controller"`.
    pub const fn name(self) -> &'static str {
        match self {
            Part::Law => "law",
            Part::PostLaw => "post_law",
            Part::Gain => "gain",
            Part::Controller => "controller",
        }
    }
}

/// Why a [`ControllerSpec`](super::ControllerSpec) could not be built.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum BuildError {
    /// A law could not be built.
    Law {
        /// Which law.
        part: Part,
        /// Why.
        error: LawError,
    },
    /// ptc-core rejected the gain or the controller.
    Core {
        /// [`Part::Gain`] or [`Part::Controller`].
        part: Part,
        /// Why.
        error: ptc_core::Error,
    },
    /// The plant order is outside `1..=N_MAX`.
    UnsupportedOrder(usize),
    /// Two sources of the plant order disagree: `name` (a law) has order
    /// `order`, `other` (`"n"` or a law) has `other_order`.
    OrderMismatch {
        /// The law whose order disagrees (`"law"`, `"post_law"`).
        name: &'static str,
        /// Its order.
        order: usize,
        /// What it disagrees with (`"n"`, `"law"`).
        other: &'static str,
        /// That order.
        other_order: usize,
    },
    /// No law has an order and none was given.
    OrderUnknown,
    /// The combination of tables is invalid (the message says which).
    Invalid(&'static str),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Law { part, error } => write!(f, "{}: {error}", part.name()),
            BuildError::Core { part, error } => write!(f, "{}: {error}", part.name()),
            BuildError::UnsupportedOrder(n) => write!(
                f,
                "n = {n}: the plant order must be in 1..={}",
                crate::dispatch::N_MAX
            ),
            BuildError::OrderMismatch {
                name,
                order,
                other,
                other_order,
            } => write!(
                f,
                "{name}: the law has order n = {order}, but `{other}` has n = {other_order}"
            ),
            BuildError::OrderUnknown => f.write_str(
                "n: the plant order cannot be inferred from user laws of any order: give n",
            ),
            BuildError::Invalid(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for BuildError {}

/// The parameter of a run that its memory estimate grows with
/// ([`MemoryEstimate`](super::MemoryEstimate)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BudgetDriver {
    /// The uniform output grid's spacing `grid_dt` (points `span / grid_dt`).
    GridDt,
    /// The sample period `h` of a sampled-data run (samples `span / h`).
    SamplePeriod,
    /// The step cap `max_steps` (every accepted step is recorded).
    MaxSteps,
    /// The number of initial states of a sweep.
    States,
}

impl BudgetDriver {
    /// The parameter's name as the front ends spell it: `"grid_dt"`, `"h"`,
    /// `"max_steps"`, `"states"`.
    pub const fn name(self) -> &'static str {
        match self {
            BudgetDriver::GridDt => "grid_dt",
            BudgetDriver::SamplePeriod => "h",
            BudgetDriver::MaxSteps => "max_steps",
            BudgetDriver::States => "states",
        }
    }
}

/// A run or sweep refused before it started: it would need `needs` bytes
/// for its results, above the limit `limit`; `driver = value` is the
/// parameter that makes it that large.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OverBudget {
    /// The estimated bytes ([`MemoryEstimate::bytes`](super::MemoryEstimate::bytes)).
    pub needs: u64,
    /// The limit in bytes.
    pub limit: u64,
    /// The parameter to change.
    pub driver: BudgetDriver,
    /// Its value.
    pub value: f64,
    /// The estimate is within the limit, but the system refused to reserve
    /// that much memory.
    pub refused_by_system: bool,
}

impl BudgetDriver {
    /// What to change to shrink the estimate.
    const fn advice(self) -> &'static str {
        match self {
            BudgetDriver::GridDt => "raise grid_dt",
            BudgetDriver::SamplePeriod => "raise h or shorten the run",
            BudgetDriver::MaxSteps => "lower max_steps",
            BudgetDriver::States => "sweep fewer states per call",
        }
    }
}

impl fmt::Display for OverBudget {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let needs = super::bytes::fmt_bytes(self.needs);
        let (name, value) = (self.driver.name(), self.value);
        if self.refused_by_system {
            write!(
                f,
                "{name} = {value:e} needs {needs} of memory for its results, more than the system can give now: {}",
                self.driver.advice(),
            )
        } else {
            write!(
                f,
                "{name} = {value:e} needs {needs} of memory for its results (limit {}): {}",
                super::bytes::fmt_bytes(self.limit),
                self.driver.advice(),
            )
        }
    }
}

impl std::error::Error for OverBudget {}
