//! [`SimSettings`]: the `[sim]` table, the integration settings of a run.

use ptc_sim::closed_loop::{SimOptions, DEFAULT_ATOL, DEFAULT_RTOL};
use ptc_sim::ode::Method;
use serde::Deserialize;

/// The `[sim]` table.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimSettings {
    /// Start time (default 0).
    #[serde(default)]
    pub t_start: f64,
    /// End time (default 10).
    #[serde(default = "ten")]
    pub t_end: f64,
    /// Relative tolerance (default [`DEFAULT_RTOL`]).
    #[serde(default = "rtol")]
    pub rtol: f64,
    /// Absolute tolerance (default [`DEFAULT_ATOL`]).
    #[serde(default = "atol")]
    pub atol: f64,
    /// Converged-state cut-off (default none).
    pub origin_cutoff: Option<f64>,
    /// Settling thresholds (default `[1e-3, 1e-6]`).
    #[serde(default = "eps")]
    pub settle_eps: Vec<f64>,
    /// Uniform output grid spacing (default `(t_end − t_start) / 2000`).
    pub grid_dt: Option<f64>,
    /// Largest step.
    pub h_max: Option<f64>,
    /// Largest number of steps.
    pub max_steps: Option<usize>,
    /// The integrator's method: `"auto"` (default), `"dopri5"`, `"dop853"`
    /// or `"rodas"` ([`Method`]).
    pub method: Option<String>,
}

fn ten() -> f64 {
    10.0
}
fn rtol() -> f64 {
    DEFAULT_RTOL
}
fn atol() -> f64 {
    DEFAULT_ATOL
}
fn eps() -> Vec<f64> {
    vec![1e-3, 1e-6]
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            t_start: 0.0,
            t_end: ten(),
            rtol: rtol(),
            atol: atol(),
            origin_cutoff: None,
            settle_eps: eps(),
            grid_dt: None,
            h_max: None,
            max_steps: None,
            method: None,
        }
    }
}

impl SimSettings {
    /// The simulator options, validated (messages start with `sim:`).
    pub fn to_options(&self) -> Result<SimOptions, String> {
        let span = self.t_end - self.t_start;
        let mut o = SimOptions::new(self.t_start, self.t_end);
        o.rtol = self.rtol;
        o.atol = self.atol;
        o.origin_cutoff = self.origin_cutoff;
        o.settle_eps = self.settle_eps.clone();
        // The default grid only for a span it can divide (an infinite span
        // is the error `validate` reports, not the grid's).
        o.grid_dt = (span > 0.0 && span.is_finite()).then(|| self.grid_dt.unwrap_or(span / 2000.0));
        if let Some(h) = self.h_max {
            o.h_max = h;
        }
        if let Some(m) = self.max_steps {
            o.max_steps = m;
        }
        if let Some(name) = &self.method {
            o.method = name
                .parse::<Method>()
                .map_err(|e| format!("sim: method = {name:?}: {e}"))?;
        }
        o.validate().map_err(|e| format!("sim: {e}"))?;
        Ok(o)
    }
}
