//! Why a plant, a reference or a run with them was rejected or stopped.

use core::fmt;
use std::sync::Arc;

/// A user plant's own failure (e.g. a Python callable that raised), passed
/// through unchanged: downcast it to get the original error back.
pub type UserError = Arc<dyn std::error::Error + Send + Sync>;

/// Why a plant or a reference was rejected at construction, or why a run
/// with it was stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum PlantError {
    /// `what` has `have` entries where `expected` are needed (plant order
    /// against the controller's, `x0`, `a`, `b`, the reference's derivatives).
    DimensionMismatch {
        /// The argument (`"x0"`, `"a"`, `"b"`, `"reference"`, `"plant"`).
        what: &'static str,
        /// Its size.
        have: usize,
        /// The size needed.
        expected: usize,
    },
    /// A physical parameter is not finite or out of its range.
    Parameter {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must be (`"finite and > 0"`, …).
        must: &'static str,
    },
    /// ptc-core rejected the plant: an uncontrollable or ill-conditioned
    /// `(A, b)` ([`ptc_core::plant::PlantError::Uncontrollable`]), a
    /// non-finite entry, a transform that overflows.
    Core(ptc_core::plant::PlantError),
    /// A reference was given for a linear plant whose first state `x_1` does
    /// not have relative degree `n` (`e_1ᵀ A^k b ≠ 0` for some `k < n − 1`,
    /// or `e_1ᵀ A^(n−1) b = 0`): the reference cannot be put on the chain.
    ReferenceOutput,
    /// The reference returned a non-finite value at `t`.
    NonFiniteReference {
        /// The time.
        t: f64,
    },
    /// The input gain `|g(t, x)|` fell below the declared `g_min` (or `f`,
    /// `g` were not finite) at `t`: the feedback `u = (v − f)/g` is not
    /// defined there.
    GainBelowMin {
        /// The time.
        t: f64,
        /// `g(t, x)` there (NaN if not finite).
        g: f64,
    },
    /// The decoupling matrix `G(x)` (the arm's inertia matrix) is singular
    /// or not finite at `t`.
    SingularDecoupling {
        /// The time.
        t: f64,
    },
    /// The decoupling matrix `G(t, x)` of a multivariable normal form is
    /// singular or ill-conditioned at `t`: `κ₁(G) = ‖G‖₁ ‖G⁻¹‖₁` above
    /// `max_condition`, or `1/‖G⁻¹‖₁` below the declared `g_min` (both NaN
    /// when `f` or `G` is not finite; `κ₁ = ∞` when `G` is singular).
    IllConditionedDecoupling {
        /// The time.
        t: f64,
        /// `κ₁(G)`.
        condition: f64,
        /// The largest accepted `κ₁(G)`.
        max_condition: f64,
        /// `1/‖G⁻¹‖₁` (`|g|` for one chain).
        gain: f64,
        /// The declared `g_min`.
        g_min: f64,
    },
    /// Several chains in continuous mode under a law with a switching
    /// function (sliding of several coupled chains is not simulated).
    MultiChainSwitchingLaw,
    /// The mode cannot run this plant (the message names the combination).
    UnsupportedMode(&'static str),
}

impl fmt::Display for PlantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantError::DimensionMismatch {
                what,
                have,
                expected,
            } => write!(f, "{what} has {have} values but {expected} are needed"),
            PlantError::Parameter { name, value, must } => {
                write!(f, "plant parameter {name} = {} must be {must}", crate::readable::num(*value))
            }
            PlantError::Core(e) => e.fmt(f),
            PlantError::ReferenceOutput => f.write_str(
                "reference: the linear plant's x1 does not have relative degree n, so a reference on x1 is not a chain reference",
            ),
            PlantError::NonFiniteReference { t } => {
                write!(f, "reference: not finite at t = {}", crate::readable::num(*t))
            }
            PlantError::GainBelowMin { t, g } => write!(
                f,
                "plant: |g| = {} fell below g_min at t = {}: the feedback u = (v - f)/g is undefined",
                crate::readable::num(g.abs()),
                crate::readable::num(*t)
            ),
            PlantError::SingularDecoupling { t } => {
                write!(f, "plant: the decoupling matrix is singular at t = {}", crate::readable::num(*t))
            }
            PlantError::IllConditionedDecoupling {
                t,
                condition,
                max_condition,
                gain,
                g_min,
            } => write!(
                f,
                "plant: the decoupling matrix G is singular, ill-conditioned or not finite at t = {t}: \
                 cond_1(G) = {condition:e} (at most {max_condition:e}), 1/|G^-1|_1 = {gain:e} (at least g_min = {g_min:e}); \
                 the feedback u = G^-1 (v - f) is undefined"
            ),
            PlantError::MultiChainSwitchingLaw => f.write_str(
                "plant: several chains under a law with a switching function (sign law) are simulated in sampled mode only",
            ),
            PlantError::UnsupportedMode(m) => write!(f, "plant: {m}"),
        }
    }
}

/// Checks physical parameters `(name, value, positive)`: each finite and
/// `> 0` (`positive`) or `>= 0`; the first that is not is the
/// [`PlantError::Parameter`] naming it.
pub(crate) fn check_parameters(params: &[(&'static str, f64, bool)]) -> Result<(), PlantError> {
    for &(name, value, positive) in params {
        let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
        if !ok {
            let must = if positive {
                "finite and > 0"
            } else {
                "finite and >= 0"
            };
            return Err(PlantError::Parameter { name, value, must });
        }
    }
    Ok(())
}

impl std::error::Error for PlantError {}

impl From<ptc_core::plant::PlantError> for PlantError {
    fn from(e: ptc_core::plant::PlantError) -> Self {
        PlantError::Core(e)
    }
}

/// A plant's failure during a run: a [`PlantError`], or a user plant's own
/// error.
#[derive(Debug, Clone)]
pub enum PlantFault {
    /// A named condition.
    Plant(PlantError),
    /// The user plant's own error, unchanged.
    User(UserError),
}

impl From<PlantError> for PlantFault {
    fn from(e: PlantError) -> Self {
        PlantFault::Plant(e)
    }
}

impl fmt::Display for PlantFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantFault::Plant(e) => e.fmt(f),
            PlantFault::User(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PlantFault {}

/// Why a run with a plant failed.
#[derive(Debug, Clone)]
pub enum PlantRunError {
    /// The simulator's own error (invalid options, integrator failure,
    /// cancellation).
    Sim(crate::closed_loop::SimError),
    /// The plant, the reference or their dimensions.
    Plant(PlantError),
    /// The user plant's own error, unchanged.
    User(UserError),
}

impl From<crate::closed_loop::SimError> for PlantRunError {
    fn from(e: crate::closed_loop::SimError) -> Self {
        PlantRunError::Sim(e)
    }
}

impl From<PlantError> for PlantRunError {
    fn from(e: PlantError) -> Self {
        PlantRunError::Plant(e)
    }
}

impl From<PlantFault> for PlantRunError {
    fn from(e: PlantFault) -> Self {
        match e {
            PlantFault::Plant(e) => PlantRunError::Plant(e),
            PlantFault::User(e) => PlantRunError::User(e),
        }
    }
}

impl fmt::Display for PlantRunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlantRunError::Sim(e) => e.fmt(f),
            PlantRunError::Plant(e) => e.fmt(f),
            PlantRunError::User(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PlantRunError {}
