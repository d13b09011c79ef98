//! Work counters of the integrator.

/// Work statistics, cumulative over the life of a [`Dopri5`](super::Dopri5).
///
/// With Dormand–Prince 5(4) (FSAL) every step attempt, accepted or
/// rejected, costs 6 evaluations of the right-hand side, so that
///
/// `rhs_evals = 6·(accepted + rejected) + starts + initial_step_evals`.
///
/// With DOP853 an attempt costs 11, an accepted step (or an attempt whose
/// error passed) 1 more for `f(t_new, y_new)`, and a 7th-order dense output 3
/// more (`dense_evals`).
///
/// With RODAS an attempt costs 5 evaluations and one LU factorisation, an
/// accepted step 1 more for `f(t_new, y_new)`, and every step that starts
/// from a new point one Jacobian (`jacobian_evals`; by forward differences
/// `N + 1` evaluations, counted in both `rhs_evals` and
/// `jacobian_rhs_evals`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Number of evaluations of the right-hand side `f(t, y)`.
    pub rhs_evals: usize,
    /// Number of accepted steps.
    pub accepted: usize,
    /// Number of rejected steps (error estimate > 1 or non-finite trial).
    pub rejected: usize,
    /// Number of fresh derivative evaluations `f(t, y)` at a (re)start: the
    /// first start, after every hard stop, after a terminal event and after
    /// [`Dopri5::reset_state`](super::Dopri5::reset_state) or
    /// [`Dopri5::invalidate_derivative`](super::Dopri5::invalidate_derivative).
    pub starts: usize,
    /// Right-hand-side evaluations spent by the automatic initial step
    /// selection (one per selection).
    pub initial_step_evals: usize,
    /// Right-hand-side evaluations spent on dense output beyond the steps
    /// themselves (DOP853's three extra stages per interpolant built; 0 for
    /// Dormand–Prince 5(4)).
    pub dense_evals: usize,
    /// Switches from DOP853 to Dormand–Prince 5(4) on detected stiffness
    /// ([`Method::Auto`](super::Method::Auto) only; each restart begins with
    /// DOP853 again).
    pub stiff_switches: usize,
    /// Jacobians `∂f/∂y` (with `∂f/∂t`) formed by RODAS, one per step that
    /// starts from a new point.
    pub jacobian_evals: usize,
    /// Right-hand-side evaluations spent on finite-difference Jacobians and
    /// time derivatives (included in `rhs_evals`).
    pub jacobian_rhs_evals: usize,
    /// LU factorisations of RODAS' `I/(hγ) − J`, one per step attempt.
    pub lu_decompositions: usize,
    /// Number of evaluations of event functions `g(t, y)`.
    pub event_evals: usize,
}

impl Stats {
    /// Total number of step attempts: `accepted + rejected`.
    pub fn steps(&self) -> usize {
        self.accepted.saturating_add(self.rejected)
    }
}
