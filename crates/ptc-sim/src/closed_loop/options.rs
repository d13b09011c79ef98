//! What a closed-loop simulation is asked to do.

use super::row_sink::RowSink;
use crate::ode::{CancelToken, Method};

/// The default relative tolerance of a closed-loop run (the paper's
/// examples are reproduced at it; every front end's default refers here).
pub const DEFAULT_RTOL: f64 = 1e-10;

/// The default absolute tolerance of a closed-loop run.
pub const DEFAULT_ATOL: f64 = 1e-12;

/// Options of the continuous (ideal) and sampled-data simulators.
#[derive(Debug, Clone, PartialEq)]
pub struct SimOptions {
    /// Start time (the plant's `t0`; the controller's own `t0` is its own).
    pub t_start: f64,
    /// End time.
    pub t_end: f64,
    /// Relative tolerance of the integrator.
    pub rtol: f64,
    /// Absolute tolerance of the integrator.
    pub atol: f64,
    /// Largest step (`∞`: none).
    pub h_max: f64,
    /// Largest number of integrator steps in all.
    pub max_steps: usize,
    /// The `eps` of the settling times: the first `t` with `‖x(t)‖₂ <= eps`.
    pub settle_eps: Vec<f64>,
    /// Converged-state cut-off: once `‖x‖₂ <= cutoff`, and if the active law
    /// can hold the origin (`δ ≡ 0`, or the law slides: it has a switching
    /// function), the state is set to 0 and held there (`u = −δ`, the
    /// equivalent control at the origin). `None`: integrate to the end.
    pub origin_cutoff: Option<f64>,
    /// A step-size collapse within `collapse_window · Tc` of a switch time
    /// ends that phase cleanly (expected when `η = 1`, where `κ → ∞`); the
    /// state jumps from the last good time to the switch time.
    pub collapse_window: f64,
    /// Also record on a uniform grid of this spacing (dense output).
    pub grid_dt: Option<f64>,
    /// Record every accepted step (the default).
    pub record_steps: bool,
    /// Sampled-data runs only (the continuous simulator ignores it): the run
    /// is stopped as diverged once a state component has `|x_i|` above this
    /// bound (or is not finite, or the held control is at the float limit),
    /// see [`crate::closed_loop::Divergence`]. `None` (the default):
    /// `1e12 · max(1, ‖x0‖∞)`. `Some(f64::INFINITY)`: only a non-finite
    /// state or control counts.
    pub divergence_bound: Option<f64>,
    /// Cancellation (e.g. Ctrl-C seen by another thread): once the token is
    /// cancelled the run ends with [`SimError::Cancelled`](super::SimError::Cancelled)
    /// and its last good time. Looked at before the run's first step and
    /// every [`CANCEL_CHECK_INTERVAL`](crate::ode::CANCEL_CHECK_INTERVAL)
    /// integrator steps (continuous mode, and sampled mode with `δ ≢ 0`) or
    /// samples (sampled mode); see [`CancelToken`] for the design. `None`
    /// (the default): never. A sweep gives every run the same token.
    pub cancel: Option<CancelToken>,
    /// The integrator's Runge–Kutta pair (continuous mode). Default
    /// [`Method::Auto`]: DOP853 below rtol [`AUTO_DOP853_BELOW`](crate::ode::AUTO_DOP853_BELOW)
    /// (so at the default tolerances), Dormand–Prince 5(4) above.
    pub method: Method,
    /// Streams the rows of one trajectory (steps or grid) to a callback as
    /// they are recorded, the result keeping an evenly thinned subset
    /// ([`RowSink`]). `None` (the default): every row is kept.
    pub stream: Option<RowSink>,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            t_start: 0.0,
            t_end: 10.0,
            rtol: DEFAULT_RTOL,
            atol: DEFAULT_ATOL,
            h_max: f64::INFINITY,
            max_steps: 5_000_000,
            settle_eps: vec![1e-3, 1e-6],
            origin_cutoff: None,
            collapse_window: 1e-6,
            grid_dt: None,
            record_steps: true,
            divergence_bound: None,
            cancel: None,
            method: Method::Auto,
            stream: None,
        }
    }
}

impl SimOptions {
    /// Options integrating over `[t_start, t_end]` with the defaults
    /// ([`DEFAULT_RTOL`], [`DEFAULT_ATOL`], settling at 1e-3 and 1e-6).
    pub fn new(t_start: f64, t_end: f64) -> Self {
        Self {
            t_start,
            t_end,
            ..Self::default()
        }
    }

    /// Checks the options; the message names the bad field and its value.
    pub fn validate(&self) -> Result<(), String> {
        use crate::readable::num;
        let pos = |v: f64| v.is_finite() && v > 0.0;
        for (name, v) in [("t_start", self.t_start), ("t_end", self.t_end)] {
            if !v.is_finite() {
                return Err(format!("{name} = {}: must be finite", num(v)));
            }
        }
        if self.t_end < self.t_start {
            return Err(format!(
                "t_end = {} is before t_start = {}",
                num(self.t_end),
                num(self.t_start)
            ));
        }
        if !(self.t_end - self.t_start).is_finite() {
            return Err(format!(
                "t_end - t_start = {} - ({}) overflows: the span must be finite",
                num(self.t_end),
                num(self.t_start)
            ));
        }
        for (name, v) in [("rtol", self.rtol), ("atol", self.atol)] {
            if !pos(v) {
                return Err(format!("{name} = {}: must be finite and > 0", num(v)));
            }
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 {
            return Err(format!("h_max = {}: must be > 0", num(self.h_max)));
        }
        if self.max_steps == 0 {
            return Err("max_steps = 0: must be >= 1".into());
        }
        if let Some(e) = self.settle_eps.iter().find(|&&e| !pos(e)) {
            return Err(format!(
                "settle_eps: every threshold must be finite and > 0, got {}",
                num(*e)
            ));
        }
        if let Some(c) = self.origin_cutoff {
            if !pos(c) {
                return Err(format!(
                    "origin_cutoff = {}: must be finite and > 0",
                    num(c)
                ));
            }
        }
        if let Some(b) = self.divergence_bound {
            if b.is_nan() || b <= 0.0 {
                return Err(format!(
                    "divergence_bound = {}: must be > 0 (inf: only non-finite values)",
                    num(b)
                ));
            }
        }
        if !(0.0..1.0).contains(&self.collapse_window) {
            return Err(format!(
                "collapse_window = {}: must lie in [0, 1)",
                num(self.collapse_window)
            ));
        }
        if let Some(dt) = self.grid_dt {
            if !pos(dt) {
                return Err(format!("grid_dt = {}: must be finite and > 0", num(dt)));
            }
            if (self.t_end - self.t_start) / dt > 1e8 {
                return Err(format!(
                    "grid_dt = {} is too small: more than 1e8 grid points",
                    num(dt)
                ));
            }
        }
        Ok(())
    }
}
