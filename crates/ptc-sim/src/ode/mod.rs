//! Adaptive explicit Runge–Kutta ODE integrator (Dormand–Prince 5(4), and
//! Dormand–Prince 8(5,3) as [`Method::Dop853`]) with dense output, hard stop
//! times and events.
//!
//! DOP853 (Hairer's `dop853.f`, see `dop853.rs`) and the Rosenbrock method
//! RODAS (Hairer's `rodas.f`, see `rodas.rs`, [`Method::Rodas`], for stiff
//! stretches) run behind the same stepping interface: the same hard stops,
//! events, observer and errors; only the stages, the error norm, the
//! controller's exponent (1/8, 1/4) and the interpolant (order 7, 3)
//! differ. RODAS also needs the Jacobian `∂f/∂y`
//! ([`OdeSystem::jacobian`], forward differences by default).
//!
//! Method: explicit Runge–Kutta pair of Dormand and Prince (1980), orders 5
//! (propagated, "local extrapolation") and 4 (embedded error estimate),
//! 7 stages with FSAL (the last stage is `f(t+h, y_new)`, reused as the
//! first stage of the next step), so that each step attempt costs 6
//! evaluations of `f`. Error norm, step-size controller and initial step
//! selection follow Hairer's `DOPRI5` (Hairer, Nørsett, Wanner, *Solving
//! Ordinary Differential Equations I*, §II.4–II.6), the controller by default
//! as the I controller with Gustafsson's predictive bound of Hairer's `RADAU5`
//! (fewer rejected steps; see [`Options`]); the dense output is the
//! 4th-order continuous extension (`CONTD5`).
//!
//! Typical use (closed-loop phases with a law switch at a hard stop):
//!
//! ```
//! use nalgebra::SVector;
//! use ptc_sim::ode::{Control, Dopri5, Options, Outcome};
//!
//! # fn main() -> Result<(), ptc_sim::ode::OdeError<1>> {
//! let opts = Options::new().with_rtol(1e-9).with_atol(1e-12).with_stops(&[0.5]);
//! let mut ode = Dopri5::new(0.0, SVector::<f64, 1>::new(1.0), opts)?;
//! // Phase 1: y' = -y up to the stop at t = 0.5.
//! let mut phase1 = |_t: f64, y: &SVector<f64, 1>| -y;
//! let out = ode.advance(&mut phase1, 2.0, &mut [], |_| Control::Continue)?;
//! assert_eq!(out, Outcome::Stop { index: 0, t: 0.5 });
//! assert_eq!(ode.t(), 0.5); // bitwise
//! // Phase 2: y' = -3y from the stop on (the derivative is re-evaluated).
//! let mut phase2 = |_t: f64, y: &SVector<f64, 1>| -3.0 * y;
//! let out = ode.advance(&mut phase2, 2.0, &mut [], |_| Control::Continue)?;
//! assert_eq!(out, Outcome::Finished);
//! let exact = (-0.5f64).exp() * (-3.0 * 1.5f64).exp();
//! assert!((ode.y()[0] - exact).abs() < 1e-9);
//! # Ok(())
//! # }
//! ```

mod dense;
mod dop853;
mod dopri5;
mod error;
mod events;
mod grid;
mod integrator;
mod jacobian;
mod lu;
mod method;
mod options;
mod rodas;
mod stats;
mod step_size;

use nalgebra::{SMatrix, SVector};

pub use dense::{DenseOrder, DenseOutput};
pub use error::{NonFiniteKind, OdeError};
pub use events::{Crossing, Direction, Event, EventHit};
pub use grid::UniformGrid;
pub use integrator::Dopri5;
pub use method::{Method, UnknownMethod, AUTO_DOP853_BELOW};
pub use options::{cancelled, CancelToken, Options, Tolerance, CANCEL_CHECK_INTERVAL};
pub use stats::Stats;

/// A right-hand side `f(t, y)` of `y' = f(t, y)`.
///
/// Implemented for every closure `FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>`.
/// It may return NaN/∞ (e.g. past a singular time): such trial steps are
/// rejected and the step size shrinks, ending in
/// [`OdeError::StepSizeUnderflow`] if it persists.
pub trait OdeSystem<const N: usize> {
    /// Evaluates `f(t, y)`.
    fn rhs(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// The Jacobian `J = ∂f/∂y (t, y)`, if the system knows it in closed
    /// form; `None` (the default) makes [`Method::Rodas`] form it by forward
    /// differences, `J e_j ≈ (f(t, y + δ_j e_j) − f(t, y))/δ_j` with
    /// `δ_j = sqrt(ε·max(1e-5, |y_j|))` (`N` evaluations of `f`). The
    /// explicit pairs never ask for it.
    fn jacobian(&mut self, t: f64, y: &SVector<f64, N>) -> Option<SMatrix<f64, N, N>> {
        let _ = (t, y);
        None
    }
}

impl<const N: usize, F> OdeSystem<N> for F
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    fn rhs(&mut self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, y)
    }
}

/// What the observer wants after a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// Go on integrating.
    Continue,
    /// End the current `advance` call with [`Outcome::Interrupted`] (the
    /// state is the end of this step; the call can be resumed).
    Stop,
}

/// Why an [`Dopri5::advance`] call returned successfully.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome<const N: usize> {
    /// `t_end` was reached exactly.
    Finished,
    /// The hard stop `stops[index]` was reached exactly (`t` is bitwise
    /// that stop time). The next `advance` re-evaluates the derivative, so
    /// it may use another right-hand side.
    Stop {
        /// Index in `Options::stops`.
        index: usize,
        /// The stop time.
        t: f64,
    },
    /// A terminal event ended the integration; the state is at the event.
    TerminalEvent(EventHit<N>),
    /// The observer returned [`Control::Stop`].
    Interrupted,
    /// The step size underflowed at `t ≥ Options::underflow_ok_after`; the
    /// state is the last accepted one.
    StepSizeCollapse {
        /// Last accepted time.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
}

/// What the observer sees after each accepted step.
#[derive(Clone, Copy, Debug)]
pub struct StepView<'a, const N: usize> {
    /// Start of the step.
    pub t_prev: f64,
    /// End of the step (the event time if a terminal event truncated it).
    pub t: f64,
    /// State at `t`.
    pub y: &'a SVector<f64, N>,
    /// Interpolant of the step, valid on `[t_prev, t]`.
    pub dense: &'a DenseOutput<N>,
    /// Events located in `(t_prev, t]`, sorted by time.
    pub events: &'a [EventHit<N>],
    /// `Some(index)` if the step ended exactly at hard stop `stops[index]`.
    pub stop: Option<usize>,
    /// Statistics including this step.
    pub stats: Stats,
}

/// What [`solve`] records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    /// The initial point and the end of every accepted step.
    Steps,
    /// The points of a uniform grid (via dense output).
    Grid(UniformGrid),
}

/// Result of [`solve`].
#[derive(Clone, Debug, PartialEq)]
pub struct Solution<const N: usize> {
    /// Output times.
    pub t: Vec<f64>,
    /// States at the output times.
    pub y: Vec<SVector<f64, N>>,
    /// All events located (terminal or not).
    pub events: Vec<EventHit<N>>,
    /// Work statistics.
    pub stats: Stats,
    /// How the integration ended (never [`Outcome::Stop`]: stops are passed
    /// through).
    pub outcome: Outcome<N>,
}

/// Convenience driver: integrates `sys` from `(t0, y0)` to `t_end` with one
/// right-hand side, passing through the hard stops of `options`, until
/// `t_end`, a terminal event or a tolerated step-size collapse, and records
/// `output`. (The output vectors grow as needed; use [`Dopri5::advance`]
/// directly for allocation-free stepping.)
pub fn solve<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    options: Options<N>,
    events: &mut [Event<'_, N>],
    output: Output,
) -> Result<Solution<N>, OdeError<N>> {
    let mut ode = Dopri5::new(t0, y0, options)?;
    let mut sol = Solution {
        t: Vec::new(),
        y: Vec::new(),
        events: Vec::new(),
        stats: Stats::default(),
        outcome: Outcome::Finished,
    };
    let mut grid = match output {
        Output::Steps => {
            sol.t.push(t0);
            sol.y.push(y0);
            None
        }
        Output::Grid(g) => {
            sol.t.reserve(g.len());
            sol.y.reserve(g.len());
            if t_end == t0 && !g.is_empty() && g.time(0) == t0 {
                sol.t.push(t0);
                sol.y.push(y0);
            }
            Some(g)
        }
    };
    loop {
        let outcome = ode.advance(sys, t_end, events, |step: &StepView<'_, N>| {
            sol.events.extend_from_slice(step.events);
            match grid.as_mut() {
                None => {
                    sol.t.push(step.t);
                    sol.y.push(*step.y);
                }
                Some(g) => g.sample(step, |_, t, y| {
                    sol.t.push(t);
                    sol.y.push(y);
                }),
            }
            Control::Continue
        })?;
        if let Outcome::Stop { .. } = outcome {
            continue;
        }
        sol.outcome = outcome;
        break;
    }
    sol.stats = ode.stats();
    Ok(sol)
}
