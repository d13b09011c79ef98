//! [`ImplicitStep`]: one sample of the implicit discretization with how
//! its control was found.

#[cfg(doc)]
use super::ImplicitController;
#[cfg(doc)]
use crate::controller::Controller;

/// One implicit control sample with how it was found, for logging.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImplicitStep<T> {
    /// The control `u_k` to hold over `[t_k, t_k + h)`.
    pub u: T,
    /// `F(u)`: `0` at a root; at a jump of the law, the value on the side
    /// returned.
    pub residual: T,
    /// Law evaluations made (the explicit start included); `0` for the
    /// closed form of a law linear in `x` ([`Controller::linear_form_at`],
    /// [`Controller::steady_linear`]; `1` for a steady law whose controller
    /// gives no linear form, the evaluation that forms the residual).
    pub evaluations: u32,
    /// The solve ended at a root (`|F| <= 16 ε |u|`, or a secant step
    /// below `64 ε |u|`) or on a bracket of
    /// adjacent floating-point values; `false` when the cap was reached
    /// first (the best point of the bracket is returned) or the input was
    /// not finite.
    pub converged: bool,
    /// The solve ended on a bracket of (numerically) adjacent points across
    /// which `F` changes sign without a representable root: a jump of the
    /// law (the implicit selection of a set-valued `sign`) or a slope too
    /// steep for the grid.
    pub jump: bool,
    /// The sample lies in the landing before the controller's deadline
    /// ([`ImplicitController::with_landing`]): `u` is the deadbeat row's,
    /// not a root of `F` (`residual` is then `0`).
    pub landing: bool,
    /// The state lies below the resolution floor
    /// ([`ImplicitController::in_floor`]): `u` is the deadbeat row's, not a
    /// root of `F` (`residual` is then `0`).
    pub floor: bool,
}

impl<T> ImplicitStep<T> {
    /// A solve that ended at a root (or the closed form's): converged, not
    /// on a jump, not in the landing.
    pub(super) fn root(u: T, residual: T, evaluations: u32) -> Self {
        Self {
            u,
            residual,
            evaluations,
            converged: true,
            jump: false,
            landing: false,
            floor: false,
        }
    }
}
