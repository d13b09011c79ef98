//! Typed errors of the integrator.

use core::fmt;

use nalgebra::SVector;

/// What was found to be non-finite (NaN or ±∞).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NonFiniteKind {
    /// The state `y` itself (e.g. a non-finite initial state).
    State,
    /// The derivative `f(t, y)` at an accepted state.
    Derivative,
    /// A trial step produced a non-finite state or stage in fixed-step mode
    /// (where no step can be rejected).
    Step,
    /// Every trial step overflowed (its state, its stages or its error
    /// estimate) down to the least step size, from a derivative within a
    /// factor 1024 of the largest `f64`: the right-hand side is too large
    /// for `f64` (an adaptive step is rejected, not reported, until then).
    Overflow,
}

impl fmt::Display for NonFiniteKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::State => f.write_str("state"),
            Self::Derivative => f.write_str("derivative"),
            Self::Step => f.write_str("fixed-step trial state"),
            Self::Overflow => f.write_str("trial state (the right-hand side overflows)"),
        }
    }
}

/// Errors of the ODE integrator.
///
/// Every run-time variant carries the last *good* (accepted, finite) time
/// `t` and state `y`, so that a caller can inspect it or continue from it
/// (e.g. with [`Dopri5::reset_state`](super::Dopri5::reset_state)).
#[derive(Clone, Debug, PartialEq)]
pub enum OdeError<const N: usize> {
    /// An argument or option is invalid (negative tolerance, unsorted stop
    /// list, `t_end` before the current time, …). The string says which.
    InvalidInput(&'static str),
    /// The step size fell below the minimum step size
    /// `max(h_min, 10·ε·|t|)` (ε = machine epsilon): the problem is probably
    /// singular or too stiff near `t`.
    StepSizeUnderflow {
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        y: SVector<f64, N>,
        /// The step size that was too small.
        h: f64,
    },
    /// The total number of step attempts (accepted + rejected) reached
    /// `Options::max_steps`.
    TooManySteps {
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        y: SVector<f64, N>,
        /// The limit that was reached.
        max_steps: usize,
    },
    /// A state or derivative was NaN or infinite.
    NonFinite {
        /// Time of the offending evaluation's base point.
        t: f64,
        /// Last good state (for [`NonFiniteKind::State`] of the initial
        /// state: the offending state itself).
        y: SVector<f64, N>,
        /// What was non-finite.
        kind: NonFiniteKind,
    },
    /// The run's [`CancelToken`](super::CancelToken) was cancelled
    /// ([`Options::cancel`](super::Options::cancel)). An error, not an
    /// [`Outcome`](super::Outcome): the integration did not get where it
    /// was asked to (unlike [`Outcome::Interrupted`](super::Outcome::Interrupted),
    /// which the caller's own observer asked for).
    Cancelled {
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        y: SVector<f64, N>,
    },
}

impl<const N: usize> OdeError<N> {
    /// The time attached to the error (`None` for [`OdeError::InvalidInput`]).
    pub fn time(&self) -> Option<f64> {
        match self {
            Self::InvalidInput(_) => None,
            Self::StepSizeUnderflow { t, .. }
            | Self::TooManySteps { t, .. }
            | Self::NonFinite { t, .. }
            | Self::Cancelled { t, .. } => Some(*t),
        }
    }

    /// The last good state attached to the error (`None` for
    /// [`OdeError::InvalidInput`]).
    pub fn state(&self) -> Option<&SVector<f64, N>> {
        match self {
            Self::InvalidInput(_) => None,
            Self::StepSizeUnderflow { y, .. }
            | Self::TooManySteps { y, .. }
            | Self::NonFinite { y, .. }
            | Self::Cancelled { y, .. } => Some(y),
        }
    }
}

impl<const N: usize> fmt::Display for OdeError<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidInput(what) => write!(f, "invalid input: {what}"),
            Self::StepSizeUnderflow { t, h, .. } => {
                write!(f, "step size underflow at t = {t:e} (h = {h:e})")
            }
            Self::TooManySteps { t, max_steps, .. } => {
                write!(f, "too many steps ({max_steps}) at t = {t:e}")
            }
            Self::NonFinite { t, kind, .. } => write!(f, "non-finite {kind} at t = {t:e}"),
            Self::Cancelled { t, .. } => write!(f, "cancelled at t = {t:e}"),
        }
    }
}

impl<const N: usize> std::error::Error for OdeError<N> {}
