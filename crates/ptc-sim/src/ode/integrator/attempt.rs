//! One step attempt of the integrator: the trial of the pair in use
//! (Dormand–Prince 5(4), DOP853 or RODAS) with its error norm and the stage
//! data of its interpolant, and the switch between pairs that the stiffness
//! watch asks for.

use super::{all_finite, error_order, Dopri5};
use crate::ode::dopri5::trial_step;
use crate::ode::jacobian;
use crate::ode::method::Method;
use crate::ode::step_size::{error_norm, StepSizeController};
use crate::ode::{dop853, rodas, OdeSystem};
use nalgebra::SVector;

/// An attempted step: the new state, the derivative there (if evaluated),
/// the error norm (`+∞` for a non-finite trial) and the stage data of the
/// interpolant.
pub(super) struct Attempt<const N: usize> {
    pub(super) y_new: SVector<f64, N>,
    pub(super) f_new: SVector<f64, N>,
    pub(super) err: f64,
    pub(super) finite: bool,
    pub(super) data: StepData<N>,
}

/// What the interpolant of an accepted step is built from.
pub(super) enum StepData<const N: usize> {
    /// Dormand–Prince 5(4): the dense coefficient `r₅`.
    Dopri5(SVector<f64, N>),
    /// DOP853: the stages (`k₁₃` filled in once evaluated).
    Dop853(dop853::Stages<N>),
    /// RODAS: the dense coefficients `K₁`, `K₂`.
    Rodas([SVector<f64, N>; 2]),
}

impl<const N: usize> Attempt<N> {
    /// A trial that could not be formed (a non-finite Jacobian, a singular
    /// `I/(hγ) − J`): rejected like a non-finite step.
    pub(super) fn failed(y: &SVector<f64, N>) -> Self {
        Self {
            y_new: *y,
            f_new: SVector::zeros(),
            err: f64::INFINITY,
            finite: false,
            data: StepData::Rodas([SVector::zeros(); 2]),
        }
    }
}

impl<const N: usize> Dopri5<N> {
    /// Steps with `method` from the next step on: the controller takes the
    /// pair's exponents (its history is dropped), the step size is kept.
    pub(super) fn switch_to(&mut self, method: Method) {
        self.method = method;
        self.step_size = StepSizeController::new(
            self.options.safety,
            self.options.fac_min,
            self.options.fac_max,
            self.options.beta,
            self.options.predictive,
            error_order(method),
        );
        self.stiff_steps = 0;
        self.non_stiff_steps = 0;
    }

    /// Under [`Method::Auto`], Hairer's stiffness test on a DOP853 step
    /// whose error passed: `|hλ| > 6.1` counts as stiff, 6 non-stiff steps
    /// in a row clear the count, and 15 stiff steps make the integrator
    /// switch to Dormand–Prince 5(4) (its cost at the stability limit is
    /// lower: 6 evaluations for `|hλ| ≈ 3.3` against 12 for `6.1`, and its
    /// rejected steps are cheaper) until the next restart. (Not to RODAS:
    /// on the paper's closed loops its steps past convergence are limited
    /// by accuracy, not stability, and cost more; see [`Method`].)
    pub(super) fn watch_stiffness(
        &mut self,
        h: f64,
        trial: &dop853::Trial<N>,
        k13: &SVector<f64, N>,
    ) {
        if self.options.method != Method::Auto {
            return;
        }
        match dop853::stiffness_ratio(h, trial, k13) {
            Some(hl) if hl > dop853::STIFF_H_LAMBDA => {
                self.non_stiff_steps = 0;
                self.stiff_steps = self.stiff_steps.saturating_add(1);
            }
            _ => {
                self.non_stiff_steps = self.non_stiff_steps.saturating_add(1);
                if self.non_stiff_steps >= dop853::NON_STIFF_STEPS {
                    self.stiff_steps = 0;
                }
            }
        }
    }

    /// One RODAS trial step (see [`attempt`](Self::attempt)): the Jacobian
    /// at `(t, y)` is formed once per starting point (rejected attempts
    /// reuse it), `∂f/∂t` looking no further than `target`.
    pub(super) fn attempt_rodas<S: OdeSystem<N> + ?Sized>(
        &mut self,
        sys: &mut S,
        h: f64,
        t_new: f64,
        target: f64,
        fixed: bool,
    ) -> Attempt<N> {
        let d = match self.jac {
            Some(d) => d,
            None => {
                let Some(d) =
                    jacobian::derivatives(sys, self.t, &self.y, &self.f, target, &mut self.stats)
                else {
                    return Attempt::failed(&self.y);
                };
                self.jac = Some(d);
                d
            }
        };
        let Some(trial) =
            rodas::trial_step(sys, self.t, &self.y, &self.f, &d, h, t_new, &mut self.stats)
        else {
            return Attempt::failed(&self.y);
        };
        let mut finite = all_finite(&trial.y_new);
        let mut err = if finite && !fixed {
            error_norm(&trial.y_err, &self.y, &trial.y_new, &self.atol, &self.rtol)
        } else {
            f64::INFINITY
        };
        let mut f_new = SVector::zeros();
        if finite && (fixed || err <= 1.0) {
            f_new = sys.rhs(t_new, &trial.y_new);
            self.stats.rhs_evals = self.stats.rhs_evals.saturating_add(1);
            if !all_finite(&f_new) {
                finite = false;
                err = f64::INFINITY;
            }
        }
        Attempt {
            y_new: trial.y_new,
            f_new,
            err,
            finite,
            data: StepData::Rodas(trial.dense),
        }
    }

    /// One trial step of size `h` ending at `t_new` with the resolved
    /// method (`target` is the end of the current stretch: `t_new` on the
    /// last step before it).
    ///
    /// Dormand–Prince 5(4) evaluates `f(t_new, y_new)` in every attempt
    /// (its 7th stage); DOP853 and RODAS only once the error passes (or
    /// always in fixed-step mode), and a non-finite `f(t_new, y_new)` then
    /// counts as a non-finite trial.
    pub(super) fn attempt<S: OdeSystem<N> + ?Sized>(
        &mut self,
        sys: &mut S,
        h: f64,
        t_new: f64,
        target: f64,
        fixed: bool,
    ) -> Attempt<N> {
        match self.method {
            Method::Rodas => self.attempt_rodas(sys, h, t_new, target, fixed),
            Method::Dop853 => {
                let trial =
                    dop853::trial_step(sys, self.t, &self.y, &self.f, h, t_new, &mut self.stats);
                let mut finite = all_finite(&trial.y_new);
                let mut err = if finite {
                    dop853::error_norm(h, &self.y, &self.f, &trial, &self.atol, &self.rtol)
                } else {
                    f64::INFINITY
                };
                let mut f_new = SVector::zeros();
                if fixed || err <= 1.0 {
                    f_new = sys.rhs(t_new, &trial.y_new);
                    self.stats.rhs_evals = self.stats.rhs_evals.saturating_add(1);
                    if !all_finite(&f_new) {
                        finite = false;
                        err = f64::INFINITY;
                    } else if !fixed {
                        self.watch_stiffness(h, &trial, &f_new);
                    }
                }
                Attempt {
                    y_new: trial.y_new,
                    f_new,
                    err,
                    finite,
                    data: StepData::Dop853(dop853::Stages {
                        t: self.t,
                        h,
                        y: self.y,
                        k1: self.f,
                        k6_12: trial.k6_12,
                        k13: f_new,
                    }),
                }
            }
            Method::Dopri5 | Method::Auto => {
                let trial = trial_step(sys, self.t, &self.y, &self.f, h, t_new, &mut self.stats);
                let finite = all_finite(&trial.y_new) && all_finite(&trial.k7);
                let err = if finite && !fixed {
                    error_norm(&trial.y_err, &self.y, &trial.y_new, &self.atol, &self.rtol)
                } else {
                    f64::INFINITY
                };
                Attempt {
                    y_new: trial.y_new,
                    f_new: trial.k7,
                    err,
                    finite,
                    data: StepData::Dopri5(trial.r5),
                }
            }
        }
    }
}
