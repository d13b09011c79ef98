//! [`SweepOutput`]: a sweep's result with the plant order erased.

use super::output::RunOutput;
use crate::closed_loop::SimError;
pub use crate::sweep::MAX_FAILURES;
use crate::sweep::{scaled_norm, FailedRun, RunColumns, RunRecord, SweepResult};
use core::fmt::Display;

/// The outcome of a sweep over initial states of order `n`
/// ([`SweepResult`] with the order erased).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepOutput {
    /// Settling time of each initial state (`None`: not settled or failed).
    pub settle: Vec<Option<f64>>,
    /// The largest settling time: the empirical least UBST.
    pub max_settle: Option<f64>,
    /// The initial state attaining it.
    pub argmax: Option<Vec<f64>>,
    /// `ubst − max_settle`.
    pub slack: Option<f64>,
    /// Runs that did not settle.
    pub unsettled: usize,
    /// Messages of the first failed runs, in input order (at most
    /// [`MAX_FAILURES`]); `runs.failed` has a row for every failed run.
    pub failures: Vec<String>,
    /// How many runs failed (all of them, not only those in `failures`).
    pub n_failed: usize,
    /// Total RHS evaluations.
    pub rhs_evals: usize,
    /// Why the sweep ran fewer threads than requested, if it did
    /// ([`ThreadCount`](crate::sweep::ThreadCount)).
    pub note: Option<String>,
    /// The per-run columns ([`RunColumns`]: settling times at every
    /// threshold, `max |u|`, `max κ`, final `‖x‖₂`, every failure).
    pub runs: RunColumns,
}

impl SweepOutput {
    /// Erases the order of a sweep result (its `x0` list is dropped: the
    /// caller has the states).
    pub fn from_result<const N: usize>(r: SweepResult<N>) -> Self {
        Self {
            settle: r.settle,
            max_settle: r.max_settle,
            argmax: r.argmax.map(|v| v.iter().copied().collect()),
            slack: r.slack,
            unsettled: r.unsettled,
            failures: r.failures,
            n_failed: r.n_failed,
            rhs_evals: r.rhs_evals,
            note: r.note,
            runs: r.runs,
        }
    }

    /// Appends the result of the next chunk of initial states (a sweep run
    /// in chunks): the first state attaining the largest settling time keeps
    /// it, the failed runs are counted, at most [`MAX_FAILURES`] failure
    /// messages are kept, and the per-run columns are appended (the chunk's
    /// failure rows renumbered after the runs already here). `slack` and
    /// `note` are left to the caller ([`SweepOutput::set_slack`]).
    pub fn absorb(&mut self, chunk: SweepOutput) {
        self.settle.extend(chunk.settle);
        if let Some(m) = chunk.max_settle {
            if self.max_settle.is_none_or(|s| m > s) {
                self.max_settle = Some(m);
                self.argmax = chunk.argmax;
            }
        }
        self.unsettled += chunk.unsettled;
        let room = MAX_FAILURES.saturating_sub(self.failures.len());
        self.failures.extend(chunk.failures.into_iter().take(room));
        self.n_failed += chunk.n_failed;
        self.rhs_evals += chunk.rhs_evals;
        self.runs.append(chunk.runs);
    }

    /// `slack = ubst − max_settle` when both are known, else `None`.
    pub fn set_slack(&mut self, ubst: Option<f64>) {
        self.slack = match (ubst, self.max_settle) {
            (Some(b), Some(m)) => Some(b - m),
            _ => None,
        };
    }
}

/// The [`RunRecord`] of an order-erased run (as
/// [`RunRecord::of_run`] for the generic result): the settling times at
/// `settle_eps`, `max |u|`, `max κ`, the final norm, and the failure (the
/// error, or a sampled run's divergence) with the message `message` makes.
pub fn record_of_output(
    r: &Result<RunOutput, SimError>,
    settle_eps: &[f64],
    message: impl Fn(&dyn Display) -> String,
) -> RunRecord {
    match r {
        Ok(r) => {
            let failure = r.divergence.as_ref().map(|d| {
                let row = FailedRun::of_divergence(0, d);
                (row.kind, row.t, message(d))
            });
            RunRecord {
                settle_at: settle_eps
                    .iter()
                    .map(|&e| match failure {
                        None => r.settling_time(e),
                        Some(_) => None,
                    })
                    .collect(),
                max_abs_u: r.max_abs_u,
                max_kappa: r.max_kappa,
                final_norm: scaled_norm(&r.x_end),
                rhs_evals: r.stats.ode.rhs_evals,
                failure,
            }
        }
        Err(e) => {
            let row = FailedRun::of_error(0, e);
            RunRecord::failed(settle_eps.len(), row.kind, row.t, message(e))
        }
    }
}
