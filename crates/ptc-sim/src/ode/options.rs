//! Integration options (tolerances, step-size limits, controller constants,
//! hard stop times, cancellation).

use std::fmt;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use nalgebra::SVector;

use super::error::OdeError;
use super::method::Method;

/// A tolerance: one value for all components, or one per component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tolerance<const N: usize> {
    /// The same tolerance for every component.
    Scalar(f64),
    /// One tolerance per component.
    PerComponent(SVector<f64, N>),
}

impl<const N: usize> Tolerance<N> {
    /// The tolerance as a vector (a scalar is repeated).
    pub fn to_vector(&self) -> SVector<f64, N> {
        match self {
            Self::Scalar(v) => SVector::repeat(*v),
            Self::PerComponent(v) => *v,
        }
    }
}

impl<const N: usize> From<f64> for Tolerance<N> {
    fn from(v: f64) -> Self {
        Self::Scalar(v)
    }
}

impl<const N: usize> From<SVector<f64, N>> for Tolerance<N> {
    fn from(v: SVector<f64, N>) -> Self {
        Self::PerComponent(v)
    }
}

/// How often a [`CancelToken`] is looked at: by the integrator every this
/// many step attempts (accepted + rejected, counted over its life as for
/// [`Options::max_steps`], so also across short `advance` calls), by the
/// sampled-data simulator every this many samples, and by both before the
/// first one. A power of two: the test is a mask on a counter the loop keeps
/// anyway. 1024 attempts of a native closed loop take a few milliseconds at
/// most (the slowest step, a sliding-mode step with its surface solves,
/// takes microseconds; `cargo bench --bench sim` times whole runs), so a
/// cancellation is seen within
/// milliseconds, and the relaxed atomic load it costs once per 1024 steps
/// is not measurable.
pub const CANCEL_CHECK_INTERVAL: usize = 1024;

/// A cancellation flag shared between a long run and whoever may want to
/// stop it (another thread, a signal watcher): [`cancel`](Self::cancel)
/// from anywhere, and the run it was given to ([`Options::cancel`],
/// `SimOptions::cancel`) ends with a typed error
/// ([`OdeError::Cancelled`], `SimError::Cancelled`) carrying the last good
/// time, within [`CANCEL_CHECK_INTERVAL`] steps or samples.
///
/// Why an `Arc<AtomicBool>` in the options, not a borrowed `&AtomicBool`, a
/// `&dyn Fn() -> bool` or a trait parameter: the options stay `'static`,
/// `Clone`, `Debug`, `PartialEq`, `Send` and `Sync` (a borrowed hook would
/// put a lifetime on [`Options`] and `SimOptions`, a trait a type parameter
/// on every simulator), a clone of the options or of the token observes the
/// same flag (a sweep's worker threads, the integrator inside a
/// simulator), and the only allocation is the token's own, made once by the
/// caller. Unused (`None`, the default) it costs one predictable branch per
/// [`CANCEL_CHECK_INTERVAL`] steps. Two tokens compare equal when they
/// share the flag.
///
/// A token may also carry a poll ([`with_poll`](Self::with_poll)), asked at
/// each check whether to stop: a run on the thread that must watch for
/// something (Python's signal handlers run only on the main thread) looks
/// for it itself, at the run's own check interval, without a second thread.
#[derive(Clone, Default)]
pub struct CancelToken {
    /// Set by [`cancel`](Self::cancel).
    flag: Arc<AtomicBool>,
    /// Asked at each check while the flag is not set; `true` cancels.
    poll: Option<Arc<dyn Fn() -> bool + Send + Sync>>,
}

impl CancelToken {
    /// A token not (yet) cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// A token that [`is_cancelled`](Self::is_cancelled) also asks `poll`
    /// (while not cancelled): `poll()` returning `true` cancels it. `poll`
    /// runs on the run's thread, at the run's check interval; it may keep
    /// its own rate (it is called every [`CANCEL_CHECK_INTERVAL`] steps).
    pub fn with_poll(poll: impl Fn() -> bool + Send + Sync + 'static) -> Self {
        Self {
            flag: Arc::default(),
            poll: Some(Arc::new(poll)),
        }
    }

    /// Asks every run holding this token (or a clone) to stop.
    pub fn cancel(&self) {
        self.flag.store(true, Ordering::Relaxed);
    }

    /// Whether [`cancel`](Self::cancel) was called, or the token's poll (if
    /// any) says to stop now (which cancels it).
    pub fn is_cancelled(&self) -> bool {
        if self.flag.load(Ordering::Relaxed) {
            return true;
        }
        match &self.poll {
            Some(poll) if poll() => {
                self.cancel();
                true
            }
            _ => false,
        }
    }
}

impl fmt::Debug for CancelToken {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("CancelToken")
            .field(&self.flag.load(Ordering::Relaxed))
            .finish()
    }
}

impl PartialEq for CancelToken {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.flag, &other.flag)
    }
}

/// `true` if `cancel` is given and cancelled (the check of the integrator
/// and the simulators).
#[inline]
pub fn cancelled(cancel: Option<&CancelToken>) -> bool {
    cancel.is_some_and(CancelToken::is_cancelled)
}

/// Options of the [`Dopri5`](super::Dopri5) integrator (which steps with
/// the pair [`Options::method`] selects).
///
/// All fields are public; the `with_*` methods are a builder shorthand.
/// Options are validated by [`Dopri5::new`](super::Dopri5::new).
///
/// Error control: a step of size `h` from `y` to `y_new` with embedded error
/// estimate `e` is accepted iff
///
/// `err = sqrt( (1/N) · Σᵢ ( eᵢ / (atolᵢ + rtolᵢ·max(|yᵢ|, |y_newᵢ|)) )² ) ≤ 1`.
///
/// Step-size controller (Hairer's `DOPRI5`: PI if `beta > 0`, the classical
/// I controller with the default `beta = 0`), with `expo = 0.2 − 0.75·beta`
/// and `facold` the error of the previous accepted step (initially 1e-4):
///
/// `fac = clamp( err^expo / facold^beta / safety, 1/fac_max, 1/fac_min )`,
/// `h_new = h / fac`; after a rejection `h_new = h / min(1/fac_min, err^expo / safety)`,
/// and the step following a rejection may not grow. With `predictive`
/// (the default) an accepted step also bounds `h_new` by Gustafsson's
/// predictive formula (as in Hairer's `RADAU5`), from the previous accepted
/// step `(h_acc, err_acc)` since the last restart:
///
/// `fac_pred = clamp( (h_acc/h) · (err² / max(err_acc, 1e-2))^(1/5) / safety, 1/fac_max, 1/fac_min )`,
/// `h_new = h / max(fac, fac_pred)`:
///
/// a growing error (the approach to a point where the right-hand side is not
/// smooth, e.g. `|s|^p` with `p < 1` at `s = 0`) shrinks the step before it
/// is rejected instead of after.
///
/// Defaults, chosen by measurement on the paper's closed loops at rtol 1e-10,
/// atol 1e-12 (`cargo bench --bench sim`): against Hairer's PI
/// (`beta = 0.04`, `safety = 0.9`, not predictive) they need fewer
/// right-hand-side evaluations and reject fewer steps, with a global error
/// at equal tolerances that grows accordingly (about as `evals^-5`): the
/// same work–precision line, less the rejected steps.
#[derive(Clone, Debug, PartialEq)]
pub struct Options<const N: usize> {
    /// Relative tolerance `rtol` (≥ 0). Default 1e-6.
    pub rtol: Tolerance<N>,
    /// Absolute tolerance `atol` (≥ 0; `atolᵢ + rtolᵢ > 0`). Default 1e-9.
    pub atol: Tolerance<N>,
    /// Initial step size for the first step; `None` selects it automatically
    /// (Hairer's `HINIT`, one extra right-hand-side evaluation). After a hard
    /// stop the initial step is always selected automatically.
    pub h0: Option<f64>,
    /// Maximum step size (> 0, may be `f64::INFINITY`). Default ∞.
    pub h_max: f64,
    /// Minimum step size (≥ 0). A step size below
    /// `max(h_min, 10·ε·|t|)` is a step-size underflow. Default 0.
    pub h_min: f64,
    /// Maximum number of step attempts (accepted + rejected) over the life
    /// of the integrator. Default 100 000.
    pub max_steps: usize,
    /// Safety factor of the controller, in (0, 1]. Default 0.92 (0.9 in
    /// Hairer's codes: with the predictive bound fewer steps are rejected,
    /// so less margin is needed).
    pub safety: f64,
    /// Smallest step-size ratio `h_new/h`, in (0, 1]. Default 0.2.
    pub fac_min: f64,
    /// Largest step-size ratio `h_new/h`, ≥ 1. Default 10.
    pub fac_max: f64,
    /// PI-controller exponent `beta`, in [0, 0.2]. Default 0: the classical
    /// I controller (Hairer's `DOPRI5` uses 0.04, which cost 2–5 % more
    /// evaluations on the paper's examples).
    pub beta: f64,
    /// Bound accepted steps also by Gustafsson's predictive formula (see
    /// above). Default `true`.
    pub predictive: bool,
    /// Fixed-step mode: every step has this size (except the last before a
    /// stop or the end, which is shortened to hit it), no error control.
    /// Meant for convergence studies and sampled-data emulation.
    pub fixed_step: Option<f64>,
    /// Hard stop times, strictly increasing and finite. The integrator ends a
    /// step exactly at each one (bitwise), reports it and restarts there
    /// with a fresh derivative evaluation. Stops at or before the initial
    /// time are ignored.
    pub stops: Vec<f64>,
    /// If `Some(t_ok)`: a step-size underflow at a time `t ≥ t_ok` is not an
    /// error but ends the current `advance` with
    /// [`Outcome::StepSizeCollapse`](super::Outcome::StepSizeCollapse)
    /// (e.g. `eta = 1`, where the step size collapses just before `Tc`).
    pub underflow_ok_after: Option<f64>,
    /// Relative tolerance of event location in `t`: the root bracket is
    /// shrunk until its width is ≤ `event_tol·max(|a|, |b|)` (or to adjacent
    /// floating-point numbers). Default 1e-14.
    pub event_tol: f64,
    /// Cancellation: once the token is cancelled, `advance` returns
    /// [`OdeError::Cancelled`] at the next check (before the first step
    /// attempt and every [`CANCEL_CHECK_INTERVAL`] attempts after it), with
    /// the integrator at the last accepted state. Default `None`.
    pub cancel: Option<CancelToken>,
    /// The Runge–Kutta pair. Default [`Method::Dopri5`]; [`Method::Auto`] is
    /// resolved at construction from the smallest relative tolerance
    /// ([`Method::resolve`]). The controller's exponents and the initial
    /// step follow the pair's order (1/5 or 1/8); the other options apply
    /// unchanged.
    pub method: Method,
    /// Whether every step's [`StepView::dense`](super::StepView::dense) is
    /// the pair's full-order interpolant. Default `true`. With `false`, a
    /// DOP853 step builds its 7th-order interpolant (3 more evaluations) only
    /// when an event changes sign in it (event location always uses the
    /// full order); the other steps carry the cubic Hermite interpolant of
    /// their end values and derivatives ([`DenseOrder::Hermite3`](super::DenseOrder::Hermite3)).
    /// Dormand–Prince 5(4)'s interpolant is free and always built.
    pub dense_every_step: bool,
}

impl<const N: usize> Default for Options<N> {
    fn default() -> Self {
        Self {
            rtol: Tolerance::Scalar(1e-6),
            atol: Tolerance::Scalar(1e-9),
            h0: None,
            h_max: f64::INFINITY,
            h_min: 0.0,
            max_steps: 100_000,
            safety: 0.92,
            fac_min: 0.2,
            fac_max: 10.0,
            beta: 0.0,
            predictive: true,
            fixed_step: None,
            stops: Vec::new(),
            underflow_ok_after: None,
            event_tol: 1e-14,
            cancel: None,
            method: Method::Dopri5,
            dense_every_step: true,
        }
    }
}

impl<const N: usize> Options<N> {
    /// Default options (same as [`Default::default`]).
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets the relative tolerance (scalar `f64` or per-component vector).
    #[must_use]
    pub fn with_rtol(mut self, rtol: impl Into<Tolerance<N>>) -> Self {
        self.rtol = rtol.into();
        self
    }

    /// Sets the absolute tolerance (scalar `f64` or per-component vector).
    #[must_use]
    pub fn with_atol(mut self, atol: impl Into<Tolerance<N>>) -> Self {
        self.atol = atol.into();
        self
    }

    /// Sets the initial step size.
    #[must_use]
    pub fn with_h0(mut self, h0: f64) -> Self {
        self.h0 = Some(h0);
        self
    }

    /// Sets the maximum step size.
    #[must_use]
    pub fn with_h_max(mut self, h_max: f64) -> Self {
        self.h_max = h_max;
        self
    }

    /// Sets the minimum step size.
    #[must_use]
    pub fn with_h_min(mut self, h_min: f64) -> Self {
        self.h_min = h_min;
        self
    }

    /// Sets the maximum number of step attempts.
    #[must_use]
    pub fn with_max_steps(mut self, max_steps: usize) -> Self {
        self.max_steps = max_steps;
        self
    }

    /// Sets the step-size controller: `safety`, the PI exponent `beta` and
    /// whether the predictive bound applies (Hairer's `DOPRI5`:
    /// `(0.9, 0.04, false)`).
    #[must_use]
    pub fn with_controller(mut self, safety: f64, beta: f64, predictive: bool) -> Self {
        self.safety = safety;
        self.beta = beta;
        self.predictive = predictive;
        self
    }

    /// Selects fixed-step mode with step `h`.
    #[must_use]
    pub fn with_fixed_step(mut self, h: f64) -> Self {
        self.fixed_step = Some(h);
        self
    }

    /// Sets the hard stop times (copied; must be strictly increasing).
    #[must_use]
    pub fn with_stops(mut self, stops: &[f64]) -> Self {
        self.stops = stops.to_vec();
        self
    }

    /// Treats a step-size underflow at `t ≥ t_ok` as a normal end
    /// ([`Outcome::StepSizeCollapse`](super::Outcome::StepSizeCollapse)).
    #[must_use]
    pub fn with_underflow_ok_after(mut self, t_ok: f64) -> Self {
        self.underflow_ok_after = Some(t_ok);
        self
    }

    /// Sets the relative event-location tolerance.
    #[must_use]
    pub fn with_event_tol(mut self, tol: f64) -> Self {
        self.event_tol = tol;
        self
    }

    /// Selects the Runge–Kutta pair.
    #[must_use]
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// Sets [`Options::dense_every_step`].
    #[must_use]
    pub fn with_dense_every_step(mut self, every: bool) -> Self {
        self.dense_every_step = every;
        self
    }

    /// Sets (`Some`) or removes (`None`) the cancellation token.
    #[must_use]
    pub fn with_cancel(mut self, cancel: Option<CancelToken>) -> Self {
        self.cancel = cancel;
        self
    }

    /// Checks all options; returns [`OdeError::InvalidInput`] naming the
    /// first invalid one.
    pub fn validate(&self) -> Result<(), OdeError<N>> {
        let rtol = self.rtol.to_vector();
        let atol = self.atol.to_vector();
        if rtol.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(OdeError::InvalidInput("rtol must be finite and >= 0"));
        }
        if atol.iter().any(|v| !v.is_finite() || *v < 0.0) {
            return Err(OdeError::InvalidInput("atol must be finite and >= 0"));
        }
        if rtol.iter().zip(atol.iter()).any(|(r, a)| *r + *a <= 0.0) {
            return Err(OdeError::InvalidInput(
                "atol + rtol must be > 0 for every component",
            ));
        }
        if let Some(h0) = self.h0 {
            if !(h0.is_finite() && h0 > 0.0) {
                return Err(OdeError::InvalidInput("h0 must be finite and > 0"));
            }
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 {
            return Err(OdeError::InvalidInput("h_max must be > 0"));
        }
        if !(self.h_min.is_finite() && self.h_min >= 0.0) {
            return Err(OdeError::InvalidInput("h_min must be finite and >= 0"));
        }
        if self.h_min > self.h_max {
            return Err(OdeError::InvalidInput("h_min must be <= h_max"));
        }
        if self.max_steps == 0 {
            return Err(OdeError::InvalidInput("max_steps must be >= 1"));
        }
        if !(self.safety > 0.0 && self.safety <= 1.0) {
            return Err(OdeError::InvalidInput("safety must be in (0, 1]"));
        }
        if !(self.fac_min > 0.0 && self.fac_min <= 1.0) {
            return Err(OdeError::InvalidInput("fac_min must be in (0, 1]"));
        }
        if !(self.fac_max >= 1.0 && self.fac_max.is_finite()) {
            return Err(OdeError::InvalidInput("fac_max must be finite and >= 1"));
        }
        if !(0.0..=0.2).contains(&self.beta) {
            return Err(OdeError::InvalidInput("beta must be in [0, 0.2]"));
        }
        if let Some(h) = self.fixed_step {
            if !(h.is_finite() && h > 0.0) {
                return Err(OdeError::InvalidInput("fixed_step must be finite and > 0"));
            }
        }
        if self.stops.iter().any(|s| !s.is_finite()) {
            return Err(OdeError::InvalidInput("stop times must be finite"));
        }
        if self.stops.windows(2).any(|w| match w {
            [a, b] => a >= b,
            _ => false,
        }) {
            return Err(OdeError::InvalidInput(
                "stop times must be strictly increasing",
            ));
        }
        if let Some(t_ok) = self.underflow_ok_after {
            if t_ok.is_nan() {
                return Err(OdeError::InvalidInput("underflow_ok_after must not be NaN"));
            }
        }
        if !(self.event_tol.is_finite() && self.event_tol > 0.0) {
            return Err(OdeError::InvalidInput("event_tol must be finite and > 0"));
        }
        Ok(())
    }
}
