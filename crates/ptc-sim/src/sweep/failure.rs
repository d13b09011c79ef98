//! Why a run of a sweep failed: [`FailureKind`], and [`FailedRun`], the
//! compact `(index, kind, t)` row a sweep keeps for every failed run.

use crate::closed_loop::{Divergence, DivergenceReason, SimError};

/// Why a run of a sweep failed: the simulator's error
/// ([`SimError`], the integrator's failure told apart by its message) or,
/// for a sampled run stopped as diverged, the divergence criterion
/// ([`DivergenceReason`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum FailureKind {
    /// The options or the initial state are invalid ([`SimError::InvalidInput`]).
    InvalidInput,
    /// The integrator's step size fell below its minimum.
    StepSizeUnderflow,
    /// The integrator reached `max_steps`.
    TooManySteps,
    /// A state or derivative of the integrator was NaN or infinite.
    NonFinite,
    /// Another integrator failure ([`SimError::Integrator`]).
    Integrator,
    /// The run was cancelled ([`SimError::Cancelled`]).
    Cancelled,
    /// Diverged: `|x_i|` exceeded the divergence bound.
    BeyondBound,
    /// Diverged: a state component was not finite.
    NonFiniteState,
    /// Diverged: the law's value overflowed.
    ControlOverflow,
    /// Diverged: the integration overflowed near the float limit.
    StateOverflow,
}

impl FailureKind {
    /// Every kind, in the order of their codes ([`FailureKind::code`]).
    pub const ALL: [FailureKind; 10] = [
        FailureKind::InvalidInput,
        FailureKind::StepSizeUnderflow,
        FailureKind::TooManySteps,
        FailureKind::NonFinite,
        FailureKind::Integrator,
        FailureKind::Cancelled,
        FailureKind::BeyondBound,
        FailureKind::NonFiniteState,
        FailureKind::ControlOverflow,
        FailureKind::StateOverflow,
    ];

    /// The kind's name in snake case (the CSV, JSON and Python spelling;
    /// the divergence kinds are [`DivergenceReason::name`]'s).
    pub const fn name(self) -> &'static str {
        match self {
            FailureKind::InvalidInput => "invalid_input",
            FailureKind::StepSizeUnderflow => "step_size_underflow",
            FailureKind::TooManySteps => "too_many_steps",
            FailureKind::NonFinite => "non_finite",
            FailureKind::Integrator => "integrator",
            FailureKind::Cancelled => "cancelled",
            FailureKind::BeyondBound => "beyond_bound",
            FailureKind::NonFiniteState => "non_finite_state",
            FailureKind::ControlOverflow => "control_overflow",
            FailureKind::StateOverflow => "state_overflow",
        }
    }

    /// The kind's index in [`FailureKind::ALL`] (a `u8`, for compact
    /// storage).
    pub const fn code(self) -> u8 {
        self as u8
    }

    /// The kind of code `code` (`None` past [`FailureKind::ALL`]).
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(usize::from(code)).copied()
    }

    /// Whether the run was a sampled run stopped as diverged.
    pub const fn is_divergence(self) -> bool {
        matches!(
            self,
            FailureKind::BeyondBound
                | FailureKind::NonFiniteState
                | FailureKind::ControlOverflow
                | FailureKind::StateOverflow
        )
    }

    /// The kind of a simulator error: an integrator failure is told apart
    /// by the start of its message (the integrator's own wording).
    pub fn of_error(e: &SimError) -> Self {
        match e {
            SimError::InvalidInput(_) => FailureKind::InvalidInput,
            SimError::Cancelled { .. } => FailureKind::Cancelled,
            SimError::Integrator { message, .. } => {
                if message.starts_with("step size underflow") {
                    FailureKind::StepSizeUnderflow
                } else if message.starts_with("too many steps") {
                    FailureKind::TooManySteps
                } else if message.starts_with("non-finite") {
                    FailureKind::NonFinite
                } else {
                    FailureKind::Integrator
                }
            }
        }
    }

    /// The kind of a divergence.
    pub const fn of_divergence(d: &Divergence) -> Self {
        match d.reason {
            DivergenceReason::BeyondBound(_) => FailureKind::BeyondBound,
            DivergenceReason::NonFiniteState(_) => FailureKind::NonFiniteState,
            DivergenceReason::ControlOverflow => FailureKind::ControlOverflow,
            DivergenceReason::StateOverflow(_) => FailureKind::StateOverflow,
        }
    }
}

impl core::fmt::Display for FailureKind {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// A failed run of a sweep: which run (its index in the sweep's input
/// order), why, and when (the time of the failure or divergence; NaN when
/// the simulator gave none, as for invalid input).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FailedRun {
    /// The run's index in the sweep (input order).
    pub index: usize,
    /// Why it failed.
    pub kind: FailureKind,
    /// When it failed.
    pub t: f64,
}

impl FailedRun {
    /// The row of run `index` that failed with `e`.
    pub fn of_error(index: usize, e: &SimError) -> Self {
        let t = match e {
            SimError::InvalidInput(_) => f64::NAN,
            SimError::Integrator { t, .. } | SimError::Cancelled { t } => *t,
        };
        Self {
            index,
            kind: FailureKind::of_error(e),
            t,
        }
    }

    /// The row of run `index` stopped as diverged by `d`.
    pub fn of_divergence(index: usize, d: &Divergence) -> Self {
        Self {
            index,
            kind: FailureKind::of_divergence(d),
            t: d.t,
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_names_are_distinct() {
        for (i, k) in FailureKind::ALL.iter().enumerate() {
            assert_eq!(usize::from(k.code()), i);
            assert_eq!(FailureKind::from_code(k.code()), Some(*k));
        }
        assert_eq!(FailureKind::from_code(10), None);
        let mut names: Vec<_> = FailureKind::ALL.iter().map(|k| k.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), FailureKind::ALL.len());
    }

    #[test]
    fn integrator_failures_are_told_apart_by_their_message() {
        let e = |m: &str| SimError::Integrator {
            t: 2.5,
            message: m.into(),
        };
        assert_eq!(
            FailureKind::of_error(&e("step size underflow at t = 2.5e0 (h = 1e-20)")),
            FailureKind::StepSizeUnderflow
        );
        assert_eq!(
            FailureKind::of_error(&e("too many steps (2) at t = 1e-3")),
            FailureKind::TooManySteps
        );
        assert_eq!(
            FailureKind::of_error(&e("non-finite derivative at t = 0e0")),
            FailureKind::NonFinite
        );
        assert_eq!(
            FailureKind::of_error(&e("step size collapsed (h = 1e-300) with no switch ahead")),
            FailureKind::Integrator
        );
        let row = FailedRun::of_error(4, &e("too many steps (2) at t = 1e-3"));
        assert_eq!((row.index, row.t), (4, 2.5));
        let bad = FailedRun::of_error(1, &SimError::InvalidInput("x0".into()));
        assert_eq!(bad.kind, FailureKind::InvalidInput);
        assert!(bad.t.is_nan());
        assert_eq!(
            FailureKind::of_error(&SimError::Cancelled { t: 1.0 }),
            FailureKind::Cancelled
        );
    }
}
