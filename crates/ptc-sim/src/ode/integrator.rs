//! The adaptive Dormand–Prince 5(4) driver: step-size control, hard stops,
//! events, observer calls.

mod attempt;

use attempt::StepData;
use nalgebra::SVector;

use super::dense::{DenseOrder, DenseOutput};
use super::dop853;
use super::error::{NonFiniteKind, OdeError};
use super::events::{detect, locate, Event, EventHit};
use super::jacobian::Derivatives;
use super::method::Method;
use super::options::{cancelled, Options, CANCEL_CHECK_INTERVAL};
use super::stats::Stats;
use super::step_size::{initial_step, ErrorOrder, StepSizeController};
use super::{Control, OdeSystem, Outcome, StepView};

fn all_finite<const N: usize>(v: &SVector<f64, N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The controller's error order of a resolved pair.
fn error_order(method: Method) -> ErrorOrder {
    match method {
        Method::Dop853 => ErrorOrder::Eight,
        Method::Rodas => ErrorOrder::Four,
        Method::Dopri5 | Method::Auto => ErrorOrder::Five,
    }
}

/// Adaptive Dormand–Prince 5(4) integrator (`DOPRI5`) for `y' = f(t, y)`,
/// `y ∈ ℝᴺ`, forward in time; with [`Options::method`] =
/// [`Method::Dop853`] (or [`Method::Auto`] at a tight tolerance) it steps
/// with Dormand–Prince 8(5,3) (`DOP853`) instead, with [`Method::Rodas`]
/// with the Rosenbrock method RODAS, behind the same interface.
///
/// The integrator owns the current state `(t, y)`, the FSAL derivative
/// `f(t, y)`, the proposed next step size, the step-size controller history and the
/// statistics; the right-hand side, the events and the observer are passed
/// to each [`advance`](Self::advance) call, so the caller can switch the
/// right-hand side between calls (e.g. at a hard stop).
///
/// Nothing is allocated per step: the only heap buffers (stop list, event
/// values, event hits) are sized once.
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    options: Options<N>,
    /// The pair stepping now (never [`Method::Auto`]).
    method: Method,
    /// The pair each (re)start begins with (`options.method` resolved).
    start_method: Method,
    /// Hairer's stiffness counters of DOP853 under [`Method::Auto`]:
    /// stiff steps, and non-stiff steps in a row.
    stiff_steps: u32,
    non_stiff_steps: u32,
    /// RODAS' `∂f/∂y`, `∂f/∂t` at the current `(t, y)`, once formed.
    jac: Option<Derivatives<N>>,
    atol: SVector<f64, N>,
    rtol: SVector<f64, N>,
    t: f64,
    y: SVector<f64, N>,
    f: SVector<f64, N>,
    f_valid: bool,
    /// The last rejected trial step was non-finite (its state, its stages
    /// or its error estimate overflowed), with no accepted step since.
    overflowed: bool,
    h: f64,
    need_h: bool,
    first_start: bool,
    next_stop: usize,
    step_size: StepSizeController,
    stats: Stats,
    dense: Option<DenseOutput<N>>,
    g_prev: Vec<f64>,
    hits: Vec<EventHit<N>>,
}

impl<const N: usize> Dopri5<N> {
    /// Creates an integrator at `(t0, y0)`. Validates the options
    /// ([`Options::validate`]); `t0` must be finite and `y0` finite.
    pub fn new(t0: f64, y0: SVector<f64, N>, options: Options<N>) -> Result<Self, OdeError<N>> {
        options.validate()?;
        if !t0.is_finite() {
            return Err(OdeError::InvalidInput("t0 must be finite"));
        }
        if !all_finite(&y0) {
            return Err(OdeError::NonFinite {
                t: t0,
                y: y0,
                kind: NonFiniteKind::State,
            });
        }
        let rtol = options.rtol.to_vector();
        let method = options.method.resolve(rtol.min());
        let step_size = StepSizeController::new(
            options.safety,
            options.fac_min,
            options.fac_max,
            options.beta,
            options.predictive,
            error_order(method),
        );
        Ok(Self {
            method,
            start_method: method,
            stiff_steps: 0,
            non_stiff_steps: 0,
            jac: None,
            atol: options.atol.to_vector(),
            rtol: options.rtol.to_vector(),
            options,
            t: t0,
            y: y0,
            f: SVector::zeros(),
            f_valid: false,
            overflowed: false,
            h: 0.0,
            need_h: true,
            first_start: true,
            next_stop: 0,
            step_size,
            stats: Stats::default(),
            dense: None,
            g_prev: Vec::new(),
            hits: Vec::new(),
        })
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Current state.
    pub fn y(&self) -> &SVector<f64, N> {
        &self.y
    }

    /// Statistics so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// The pair stepping (never [`Method::Auto`]: that is resolved at
    /// construction).
    pub fn method(&self) -> Method {
        self.method
    }

    /// The options in use.
    pub fn options(&self) -> &Options<N> {
        &self.options
    }

    /// Step size that the next step will try (`None` before the first step
    /// and after a restart, when it is yet to be selected).
    pub fn next_step_size(&self) -> Option<f64> {
        if self.need_h {
            None
        } else {
            Some(self.h)
        }
    }

    /// Interpolant of the last accepted step (`None` before the first step
    /// and after [`reset_state`](Self::reset_state)).
    pub fn dense_output(&self) -> Option<&DenseOutput<N>> {
        self.dense.as_ref()
    }

    /// Sets the maximum number of step attempts (total over the life of the
    /// integrator; must be ≥ 1).
    pub fn set_max_steps(&mut self, max_steps: usize) -> Result<(), OdeError<N>> {
        if max_steps == 0 {
            return Err(OdeError::InvalidInput("max_steps must be >= 1"));
        }
        self.options.max_steps = max_steps;
        Ok(())
    }

    /// Forces a fresh evaluation of `f(t, y)` before the next step (call it
    /// when passing a different right-hand side to the next `advance` than
    /// to the previous one without a stop in between). Keeps the step size.
    pub fn invalidate_derivative(&mut self) {
        self.f_valid = false;
        self.jac = None;
    }

    /// Restarts from a new state `(t, y)` (e.g. the last good state carried
    /// by an error, or a state modified by the caller): the derivative, the
    /// initial step and the step-size controller history are renewed; stops at or
    /// before `t` are skipped.
    pub fn reset_state(&mut self, t: f64, y: SVector<f64, N>) -> Result<(), OdeError<N>> {
        if !t.is_finite() {
            return Err(OdeError::InvalidInput("t must be finite"));
        }
        if !all_finite(&y) {
            return Err(OdeError::NonFinite {
                t,
                y,
                kind: NonFiniteKind::State,
            });
        }
        self.t = t;
        self.y = y;
        self.f_valid = false;
        self.jac = None;
        self.need_h = true;
        self.next_stop = 0;
        self.dense = None;
        self.step_size.reset();
        Ok(())
    }

    /// The minimum step size at the current time: `max(h_min, 10·ε·|t|, f64::MIN_POSITIVE)`.
    fn h_min_eff(&self) -> f64 {
        self.options
            .h_min
            .max(10.0 * f64::EPSILON * self.t.abs())
            .max(f64::MIN_POSITIVE)
    }

    /// Next target: the first stop `> t` if it is `≤ t_end`, else `t_end`.
    fn next_target(&mut self, t_end: f64) -> (f64, Option<usize>) {
        while let Some(s) = self.options.stops.get(self.next_stop) {
            if *s > self.t {
                break;
            }
            self.next_stop = self.next_stop.saturating_add(1);
        }
        match self.options.stops.get(self.next_stop) {
            Some(s) if *s <= t_end => (*s, Some(self.next_stop)),
            _ => (t_end, None),
        }
    }

    fn underflow(&self, h: f64) -> Result<Outcome<N>, OdeError<N>> {
        match self.options.underflow_ok_after {
            Some(t_ok) if self.t >= t_ok => Ok(Outcome::StepSizeCollapse { t: self.t, h }),
            // The steps shrank because every trial overflowed from a
            // derivative within a factor 1024 of the largest f64 (or the
            // starting step came out 0 from such a derivative): the
            // right-hand side, not the step size, is what failed. A trial
            // that overflows only near a singularity ahead (a moderate
            // derivative at the last good point) stays an underflow.
            _ if (self.overflowed && self.f.amax() >= f64::MAX / 1024.0) || h == 0.0 => {
                Err(OdeError::NonFinite {
                    t: self.t,
                    y: self.y,
                    kind: NonFiniteKind::Overflow,
                })
            }
            _ => Err(OdeError::StepSizeUnderflow {
                t: self.t,
                y: self.y,
                h,
            }),
        }
    }

    /// Makes sure `f(t, y)` and the step size are available.
    fn prepare<S: OdeSystem<N> + ?Sized>(
        &mut self,
        sys: &mut S,
        target: f64,
    ) -> Result<(), OdeError<N>> {
        if !self.f_valid {
            self.f = sys.rhs(self.t, &self.y);
            self.stats.rhs_evals = self.stats.rhs_evals.saturating_add(1);
            self.stats.starts = self.stats.starts.saturating_add(1);
            if !all_finite(&self.f) {
                return Err(OdeError::NonFinite {
                    t: self.t,
                    y: self.y,
                    kind: NonFiniteKind::Derivative,
                });
            }
            self.f_valid = true;
        }
        if self.need_h {
            if self.method != self.start_method {
                self.switch_to(self.start_method);
            }
            self.step_size.reset();
            self.h = match (self.options.fixed_step, self.options.h0) {
                (Some(h), _) => h,
                (None, Some(h0)) if self.first_start => h0.min(self.options.h_max),
                _ => {
                    let cap = self.options.h_max.min(target - self.t);
                    initial_step(
                        sys,
                        self.t,
                        &self.y,
                        &self.f,
                        &self.atol,
                        &self.rtol,
                        cap,
                        error_order(self.method),
                        &mut self.stats,
                    )
                }
            };
            self.need_h = false;
            self.first_start = false;
        }
        Ok(())
    }

    /// Integrates from the current time towards `t_end` (≥ current time).
    ///
    /// Returns at the first of: reaching `t_end` ([`Outcome::Finished`]),
    /// reaching a hard stop ([`Outcome::Stop`], also when the stop equals
    /// `t_end`; the state is then exactly at the stop time and the next call
    /// re-evaluates the derivative and the initial step), a terminal event ([`Outcome::TerminalEvent`], the
    /// state is at the event), the observer returning [`Control::Stop`]
    /// ([`Outcome::Interrupted`]), or a tolerated step-size underflow
    /// ([`Outcome::StepSizeCollapse`]).
    ///
    /// `observer` is called after every accepted step with a [`StepView`]
    /// (time, state, the step's interpolant, the events located in it).
    /// Event functions are evaluated once at the start of each call, then
    /// once at the end of each accepted step (plus the root finder's
    /// evaluations).
    ///
    /// Errors: [`OdeError::InvalidInput`] if `t_end` is not finite or is
    /// before the current time; [`OdeError::StepSizeUnderflow`],
    /// [`OdeError::TooManySteps`], [`OdeError::NonFinite`],
    /// [`OdeError::Cancelled`] (the [`Options::cancel`] token, looked at
    /// before the integrator's first step attempt and every
    /// [`CANCEL_CHECK_INTERVAL`] attempts), all carrying the last good
    /// state, which is also the integrator's state after the error.
    pub fn advance<S, O>(
        &mut self,
        sys: &mut S,
        t_end: f64,
        events: &mut [Event<'_, N>],
        mut observer: O,
    ) -> Result<Outcome<N>, OdeError<N>>
    where
        S: OdeSystem<N> + ?Sized,
        O: FnMut(&StepView<'_, N>) -> Control,
    {
        if !t_end.is_finite() || t_end < self.t {
            return Err(OdeError::InvalidInput(
                "t_end must be finite and >= the current time",
            ));
        }
        if t_end == self.t {
            return Ok(Outcome::Finished);
        }
        let (target0, _) = self.next_target(t_end);
        self.prepare(sys, target0)?;

        self.g_prev.clear();
        for ev in events.iter_mut() {
            let g = ev.eval(self.t, &self.y);
            self.g_prev.push(g);
        }
        self.stats.event_evals = self.stats.event_evals.saturating_add(events.len());
        if self.hits.capacity() < events.len() {
            self.hits.reserve(events.len());
        }

        loop {
            let (target, stop_index) = self.next_target(t_end);
            if self.stats.steps() >= self.options.max_steps {
                return Err(OdeError::TooManySteps {
                    t: self.t,
                    y: self.y,
                    max_steps: self.options.max_steps,
                });
            }
            if self.stats.steps().is_multiple_of(CANCEL_CHECK_INTERVAL)
                && cancelled(self.options.cancel.as_ref())
            {
                return Err(OdeError::Cancelled {
                    t: self.t,
                    y: self.y,
                });
            }
            let remaining = target - self.t;
            let fixed = self.options.fixed_step.is_some();
            let (h, last) = if fixed {
                if self.h >= remaining * (1.0 - 1e-9) {
                    (remaining, true)
                } else {
                    (self.h, false)
                }
            } else {
                let h = self.h.min(self.options.h_max);
                if h * 1.01 >= remaining {
                    (remaining, true)
                } else {
                    (h, false)
                }
            };
            if !last && !fixed && h < self.h_min_eff() {
                return self.underflow(h);
            }
            let t_new = if last { target } else { self.t + h };
            let attempt = self.attempt(sys, h, t_new, target, fixed);
            let finite = attempt.finite;
            if fixed {
                if !finite {
                    self.stats.rejected = self.stats.rejected.saturating_add(1);
                    return Err(OdeError::NonFinite {
                        t: self.t,
                        y: self.y,
                        kind: NonFiniteKind::Step,
                    });
                }
            } else {
                let err = attempt.err;
                let (accepted, h_new) = self.step_size.decide(h, err, self.options.h_max);
                if !accepted {
                    self.stats.rejected = self.stats.rejected.saturating_add(1);
                    self.overflowed = !(finite && err.is_finite());
                    self.h = h_new;
                    if h_new < self.h_min_eff() {
                        return self.underflow(h_new);
                    }
                    continue;
                }
                // A step shortened to hit a target says little about the
                // step size the solution allows: do not let it shrink h.
                self.h = if last {
                    h_new.max(self.h.min(h_new * 10.0))
                } else {
                    h_new
                };
            }
            self.stats.accepted = self.stats.accepted.saturating_add(1);
            self.overflowed = false;
            let trial_y_new = attempt.y_new;
            let trial_f_new = attempt.f_new;

            // The Jacobian belonged to the step's start.
            self.jac = None;
            let (mut dense, pending) = match &attempt.data {
                StepData::Rodas(k) => (
                    DenseOutput::rodas(self.t, t_new, h, &self.y, &trial_y_new, k),
                    None,
                ),
                StepData::Dopri5(r5) => (
                    DenseOutput::new(
                        self.t,
                        t_new,
                        h,
                        &self.y,
                        &trial_y_new,
                        &self.f,
                        &trial_f_new,
                        r5,
                    ),
                    None,
                ),
                StepData::Dop853(stages) => {
                    let high = self
                        .options
                        .dense_every_step
                        .then(|| dop853::dense_coefficients(sys, stages, &mut self.stats));
                    let d = DenseOutput::dop853(
                        self.t,
                        t_new,
                        h,
                        &self.y,
                        &trial_y_new,
                        &self.f,
                        &trial_f_new,
                        high.as_ref(),
                    );
                    (d, high.is_none().then_some(stages))
                }
            };

            // Events: sign changes between the step ends, located on `dense`.
            self.hits.clear();
            for (index, (ev, g_old)) in events.iter_mut().zip(self.g_prev.iter_mut()).enumerate() {
                let g_new = ev.eval(t_new, &trial_y_new);
                self.stats.event_evals = self.stats.event_evals.saturating_add(1);
                if let Some(crossing) = detect(ev.direction, *g_old, g_new) {
                    if let (Some(stages), DenseOrder::Hermite3) = (pending, dense.order()) {
                        let high = dop853::dense_coefficients(sys, stages, &mut self.stats);
                        dense.set_high_order(&high);
                    }
                    let (te, ye) = locate(
                        ev,
                        &dense,
                        crossing,
                        (self.t, *g_old),
                        (t_new, g_new),
                        self.options.event_tol,
                        &mut self.stats.event_evals,
                    );
                    self.hits.push(EventHit {
                        index,
                        t: te,
                        y: ye,
                        crossing,
                        terminal: ev.terminal,
                    });
                }
                *g_old = g_new;
            }
            let mut terminal: Option<EventHit<N>> = None;
            if !self.hits.is_empty() {
                self.hits
                    .sort_unstable_by(|a, b| a.t.total_cmp(&b.t).then(a.index.cmp(&b.index)));
                terminal = self.hits.iter().find(|e| e.terminal).copied();
                if let Some(term) = terminal {
                    let keep = self.hits.iter().take_while(|e| e.t <= term.t).count();
                    self.hits.truncate(keep);
                }
            }

            let at_stop = last && stop_index.is_some();
            match terminal {
                Some(term) => {
                    self.t = term.t;
                    self.y = term.y;
                    self.f_valid = false;
                    if term.t == t_new && at_stop {
                        self.need_h = true;
                    }
                }
                None => {
                    self.t = t_new;
                    self.y = trial_y_new;
                    self.f = trial_f_new;
                    if at_stop {
                        // The caller may switch the right-hand side here.
                        self.f_valid = false;
                        self.need_h = true;
                    }
                }
            }
            let control = {
                let view = StepView {
                    t_prev: dense.t_start(),
                    t: self.t,
                    y: &self.y,
                    dense: &dense,
                    events: &self.hits,
                    stop: if at_stop && self.t == t_new {
                        stop_index
                    } else {
                        None
                    },
                    stats: self.stats,
                };
                observer(&view)
            };
            self.dense = Some(dense);
            if self.stiff_steps >= dop853::STIFF_STEPS && self.method == Method::Dop853 {
                self.switch_to(Method::Dopri5);
                self.stats.stiff_switches = self.stats.stiff_switches.saturating_add(1);
            }

            if let Some(term) = terminal {
                return Ok(Outcome::TerminalEvent(term));
            }
            if control == Control::Stop {
                return Ok(Outcome::Interrupted);
            }
            if last {
                return Ok(match stop_index {
                    Some(index) => Outcome::Stop { index, t: self.t },
                    None => Outcome::Finished,
                });
            }
        }
    }
}
