//! What a closed-loop simulation returns.

use super::divergence::Divergence;
use crate::ode::Stats;
use crate::readable;
use nalgebra::SVector;
use ptc_core::Phase;
use std::fmt;

/// The continuous simulator's discrete mode (a hybrid automaton for
/// discontinuous laws).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Ordinary integration of `x' = f(t, x, u)` (for a discontinuous law,
    /// with its sign held on one side of the switching surface).
    Free,
    /// Filippov sliding motion on `σ(t, x) = 0` with the equivalent control.
    Sliding,
    /// Converged: the state is held at the origin (`u = −δ`).
    AtOrigin,
}

impl Mode {
    /// A short lowercase name: `"free"`, `"sliding"` or `"at_origin"`.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Free => "free",
            Mode::Sliding => "sliding",
            Mode::AtOrigin => "at_origin",
        }
    }
}

/// How a recorded sample was produced: by the continuous simulator in one
/// of its [`Mode`]s, or by the sampled-data simulator (zero-order hold),
/// which has no modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Regime {
    /// The continuous simulator, in this mode.
    Continuous(Mode),
    /// The sampled-data simulator: `u` held over one sampling period.
    Sampled,
}

impl Regime {
    /// A short lowercase name, the one recorded in outputs: the mode's
    /// [`Mode::name`] for a continuous sample, `"sampled"` otherwise.
    pub fn name(&self) -> &'static str {
        match self {
            Regime::Continuous(mode) => mode.name(),
            Regime::Sampled => "sampled",
        }
    }
}

impl From<Mode> for Regime {
    fn from(mode: Mode) -> Self {
        Regime::Continuous(mode)
    }
}

/// Recorded samples of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trajectory<const N: usize> {
    /// Times.
    pub t: Vec<f64>,
    /// States.
    pub x: Vec<SVector<f64, N>>,
    /// Control applied (`u`; the equivalent control while sliding).
    pub u: Vec<f64>,
    /// Gain `κ(t)` (1 outside the window or for an autonomous controller).
    pub kappa: Vec<f64>,
    /// Scaled time `τ = φ(t)`.
    pub tau: Vec<f64>,
    /// Controller phase.
    pub phase: Vec<Phase>,
    /// How each sample was produced (its [`Regime::name`] is the recorded
    /// mode string).
    pub mode: Vec<Regime>,
}

impl<const N: usize> Trajectory<N> {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }
    /// `true` if nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
    /// Appends one sample.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        t: f64,
        x: SVector<f64, N>,
        u: f64,
        kappa: f64,
        tau: f64,
        phase: Phase,
        mode: Regime,
    ) {
        self.t.push(t);
        self.x.push(x);
        self.u.push(u);
        self.kappa.push(kappa);
        self.tau.push(tau);
        self.phase.push(phase);
        self.mode.push(mode);
    }
}

/// A settling time: the first `t` with `‖x(t)‖₂ <= eps`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settling {
    /// The threshold.
    pub eps: f64,
    /// The first time, `None` if never within the run.
    pub t: Option<f64>,
}

/// Work counts of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SimStats {
    /// The integrator's counts (RHS evaluations, accepted/rejected steps).
    pub ode: Stats,
    /// Evaluations of the controller (in the RHS, events and recording).
    pub control_evals: usize,
    /// Evaluations of the switching function `σ` (events, sliding solves).
    pub sigma_evals: usize,
    /// Number of mode changes.
    pub mode_changes: usize,
    /// Control samples (sampled-data mode).
    pub samples: usize,
}

/// The result of a closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimResult<const N: usize> {
    /// Every accepted step (if `record_steps`).
    pub steps: Trajectory<N>,
    /// The uniform grid (if `grid_dt`).
    pub grid: Option<Trajectory<N>>,
    /// Settling times, one per `settle_eps`.
    pub settling: Vec<Settling>,
    /// `max |u|` over the recorded samples and mode switches.
    pub max_abs_u: f64,
    /// `max κ` over the recorded samples.
    pub max_kappa: f64,
    /// The state at `t_end` (at the last sample before the divergence, if
    /// the run diverged).
    pub x_end: SVector<f64, N>,
    /// Work counts.
    pub stats: SimStats,
    /// Notable things that happened (a phase ended by step-size collapse, the
    /// cut-off fired, sliding started), in order, for the user to read.
    pub notes: Vec<String>,
    /// A sampled-data run that diverged: when, where and why it was stopped
    /// (`None` for a run that went to `t_end`, and for continuous runs).
    pub divergence: Option<Divergence>,
}

impl<const N: usize> SimResult<N> {
    /// The settling time for `eps` if it was requested and reached.
    pub fn settling_time(&self, eps: f64) -> Option<f64> {
        self.settling
            .iter()
            .find(|s| s.eps == eps)
            .and_then(|s| s.t)
    }
}

/// Why a simulation failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// The options or the initial state are invalid.
    InvalidInput(String),
    /// The integrator failed (message with `t` and the state).
    Integrator {
        /// Time of the failure.
        t: f64,
        /// The integrator's message.
        message: String,
    },
    /// The run was cancelled through [`SimOptions::cancel`](super::SimOptions::cancel)
    /// (looked at every [`CANCEL_CHECK_INTERVAL`](crate::ode::CANCEL_CHECK_INTERVAL)
    /// integrator steps or samples).
    Cancelled {
        /// The last good time: the last accepted integrator time, or the
        /// sample time (sampled-data mode) at which the run stopped.
        t: f64,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidInput(m) => write!(f, "invalid input: {m}"),
            SimError::Integrator { t, message } => {
                write!(
                    f,
                    "integration failed at t = {}: {message}",
                    readable::num(*t)
                )
            }
            SimError::Cancelled { t } => write!(f, "cancelled at t = {}", readable::num(*t)),
        }
    }
}

impl std::error::Error for SimError {}

impl<const N: usize> From<crate::ode::OdeError<N>> for SimError {
    fn from(e: crate::ode::OdeError<N>) -> Self {
        match e {
            crate::ode::OdeError::Cancelled { t, .. } => SimError::Cancelled { t },
            // Not a failure of the integration: there is no time to report.
            crate::ode::OdeError::InvalidInput(what) => SimError::InvalidInput(what.to_string()),
            e => SimError::Integrator {
                t: e.time().unwrap_or(f64::NAN),
                message: e.to_string(),
            },
        }
    }
}
