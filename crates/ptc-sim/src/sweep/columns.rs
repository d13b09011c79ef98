//! The per-run columns of a sweep: [`RunRecord`], what one run leaves, and
//! [`RunColumns`], every run's, in input order.

use super::failure::{FailedRun, FailureKind};
use crate::closed_loop::{SimError, SimResult};
use crate::readable::scaled_norm;
use core::fmt::Display;

/// What one run of a sweep leaves.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// The settling time at each threshold of the sweep's `settle_eps`, in
    /// that order (`None`: not settled, or the run failed).
    pub settle_at: Vec<Option<f64>>,
    /// `max |u|` over the run (NaN if the simulator failed; up to the
    /// divergence for a diverged sampled run).
    pub max_abs_u: f64,
    /// `max κ` over the run (as `max_abs_u`).
    pub max_kappa: f64,
    /// `‖x(t_end)‖₂` ([`scaled_norm`]; the last sample's before a
    /// divergence; NaN if the simulator failed).
    pub final_norm: f64,
    /// The run's RHS evaluations.
    pub rhs_evals: usize,
    /// Why, when and the message, if the run failed.
    pub failure: Option<(FailureKind, f64, String)>,
}

impl RunRecord {
    /// The record of a run's result; `message` formats the failure (the
    /// error or the divergence) into the message kept for it.
    pub fn of_run<const N: usize>(
        r: &Result<SimResult<N>, SimError>,
        settle_eps: &[f64],
        message: impl Fn(&dyn Display) -> String,
    ) -> Self {
        match r {
            Ok(r) => {
                let failure = r.divergence.as_ref().map(|d| {
                    let row = FailedRun::of_divergence(0, d);
                    (row.kind, row.t, message(d))
                });
                let settle_at = settle_eps
                    .iter()
                    .map(|&e| match failure {
                        None => r.settling_time(e),
                        Some(_) => None,
                    })
                    .collect();
                Self {
                    settle_at,
                    max_abs_u: r.max_abs_u,
                    max_kappa: r.max_kappa,
                    final_norm: scaled_norm(r.x_end.as_slice()),
                    rhs_evals: r.stats.ode.rhs_evals,
                    failure,
                }
            }
            Err(e) => {
                let row = FailedRun::of_error(0, e);
                Self::failed(settle_eps.len(), row.kind, row.t, message(e))
            }
        }
    }

    /// The record of a run that failed with no result.
    pub fn failed(thresholds: usize, kind: FailureKind, t: f64, message: String) -> Self {
        Self {
            settle_at: vec![None; thresholds],
            max_abs_u: f64::NAN,
            max_kappa: f64::NAN,
            final_norm: f64::NAN,
            rhs_evals: 0,
            failure: Some((kind, t, message)),
        }
    }

    /// The settling time for `eps` (one of `settle_eps`, the thresholds the
    /// record was made for), `None` if the run failed.
    pub fn settle_time(&self, settle_eps: &[f64], eps: f64) -> Option<f64> {
        if self.failure.is_some() {
            return None;
        }
        let k = settle_eps.iter().position(|&e| e == eps)?;
        self.settle_at.get(k).copied().flatten()
    }
}

/// Every run's entry, in input order: one column per threshold of
/// settling times, `max |u|`, `max κ` and the final norm (f64, NaN where
/// there is none, so that a column is 8 bytes per run), and a compact
/// [`FailedRun`] row for every failed run. Equal when bit for bit equal
/// (NaN equal to NaN: a column holds NaN for "none").
#[derive(Debug, Clone, Default)]
pub struct RunColumns {
    /// The settling thresholds, in the order of `settle_at`.
    pub settle_eps: Vec<f64>,
    /// `settle_at[k][i]`: run `i`'s settling time at `settle_eps[k]` (NaN:
    /// not settled, or failed).
    pub settle_at: Vec<Vec<f64>>,
    /// Each run's `max |u|` ([`RunRecord::max_abs_u`]).
    pub max_abs_u: Vec<f64>,
    /// Each run's `max κ`.
    pub max_kappa: Vec<f64>,
    /// Each run's final `‖x‖₂` ([`RunRecord::final_norm`]).
    pub final_norm: Vec<f64>,
    /// Every failed run, in input order.
    pub failed: Vec<FailedRun>,
}

/// Bitwise equality of two columns.
fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

impl PartialEq for RunColumns {
    fn eq(&self, other: &Self) -> bool {
        same(&self.settle_eps, &other.settle_eps)
            && self.settle_at.len() == other.settle_at.len()
            && self
                .settle_at
                .iter()
                .zip(&other.settle_at)
                .all(|(a, b)| same(a, b))
            && same(&self.max_abs_u, &other.max_abs_u)
            && same(&self.max_kappa, &other.max_kappa)
            && same(&self.final_norm, &other.final_norm)
            && self.failed.len() == other.failed.len()
            && self.failed.iter().zip(&other.failed).all(|(a, b)| {
                a.index == b.index && a.kind == b.kind && a.t.to_bits() == b.t.to_bits()
            })
    }
}

impl RunColumns {
    /// Empty columns for the thresholds `settle_eps`, with room for
    /// `capacity` runs.
    pub fn new(settle_eps: Vec<f64>, capacity: usize) -> Self {
        Self {
            settle_at: settle_eps
                .iter()
                .map(|_| Vec::with_capacity(capacity))
                .collect(),
            settle_eps,
            max_abs_u: Vec::with_capacity(capacity),
            max_kappa: Vec::with_capacity(capacity),
            final_norm: Vec::with_capacity(capacity),
            failed: Vec::new(),
        }
    }

    /// The number of runs.
    pub fn len(&self) -> usize {
        self.max_abs_u.len()
    }

    /// `true` if there are no runs.
    pub fn is_empty(&self) -> bool {
        self.max_abs_u.is_empty()
    }

    /// Appends run `index`'s record (its failure, if any, as a row).
    pub fn push(&mut self, index: usize, rec: RunRecord) {
        for (col, t) in self.settle_at.iter_mut().zip(&rec.settle_at) {
            col.push(t.unwrap_or(f64::NAN));
        }
        self.max_abs_u.push(rec.max_abs_u);
        self.max_kappa.push(rec.max_kappa);
        self.final_norm.push(rec.final_norm);
        if let Some((kind, t, _)) = rec.failure {
            self.failed.push(FailedRun { index, kind, t });
        }
    }

    /// Appends the columns of the next chunk of runs (a sweep run in
    /// chunks): its failure rows' indices are shifted by the runs already
    /// here. Columns of empty `settle_eps` take the chunk's thresholds.
    pub fn append(&mut self, chunk: RunColumns) {
        let offset = self.len();
        if self.settle_at.is_empty() && offset == 0 {
            self.settle_eps = chunk.settle_eps;
            self.settle_at = chunk.settle_at;
        } else {
            for (col, c) in self.settle_at.iter_mut().zip(chunk.settle_at) {
                col.extend(c);
            }
        }
        self.max_abs_u.extend(chunk.max_abs_u);
        self.max_kappa.extend(chunk.max_kappa);
        self.final_norm.extend(chunk.final_norm);
        self.failed
            .extend(chunk.failed.into_iter().map(|f| FailedRun {
                index: f.index + offset,
                ..f
            }));
    }

    /// How many runs failed with each kind, in the order of
    /// [`FailureKind::ALL`], kinds that did not occur left out.
    pub fn failure_counts(&self) -> Vec<(FailureKind, usize)> {
        let mut counts = [0usize; FailureKind::ALL.len()];
        for f in &self.failed {
            if let Some(c) = counts.get_mut(usize::from(f.kind.code())) {
                *c += 1;
            }
        }
        FailureKind::ALL
            .iter()
            .zip(counts)
            .filter(|(_, c)| *c > 0)
            .map(|(k, c)| (*k, c))
            .collect()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn scaled_norm_does_not_overflow_and_matches_the_plain_norm() {
        // 3-4-5 triangle at every scale.
        assert_eq!(scaled_norm(&[3.0, 4.0]), 5.0);
        // Within two roundings of the exact 5·10^±200 (the plain sum of
        // squares overflows to inf, or underflows to 0).
        let near = |a: f64, b: f64| (a - b).abs() <= 2.0 * f64::EPSILON * b;
        assert!(near(scaled_norm(&[3e200, -4e200]), 5e200));
        assert!(near(scaled_norm(&[3e-200, 4e-200]), 5e-200));
        assert_eq!((3e200f64 * 3e200 + 4e200 * 4e200).sqrt(), f64::INFINITY);
        assert_eq!(scaled_norm(&[0.0, 0.0]), 0.0);
        assert!(scaled_norm(&[1.0, f64::NAN]).is_nan());
        assert_eq!(scaled_norm(&[1.0, f64::NEG_INFINITY]), f64::INFINITY);
        let x = [0.3, -1.7, 2.9];
        let plain = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        // Two roundings apart at most (the scaling adds one per term).
        assert!((scaled_norm(&x) - plain).abs() <= 4.0 * f64::EPSILON * plain);
    }

    fn rec(t: Option<f64>, fail: Option<FailureKind>) -> RunRecord {
        match fail {
            Some(k) => RunRecord::failed(2, k, 1.5, "m".into()),
            None => RunRecord {
                settle_at: vec![t.map(|t| t / 2.0), t],
                max_abs_u: 1.0,
                max_kappa: 2.0,
                final_norm: 0.0,
                rhs_evals: 7,
                failure: None,
            },
        }
    }

    #[test]
    fn columns_hold_every_run_and_every_failure_with_its_index() {
        let eps = vec![1e-3, 1e-6];
        let mut a = RunColumns::new(eps.clone(), 2);
        a.push(0, rec(Some(4.0), None));
        a.push(1, rec(None, Some(FailureKind::TooManySteps)));
        let mut b = RunColumns::new(eps.clone(), 2);
        b.push(0, rec(None, Some(FailureKind::BeyondBound)));
        b.push(1, rec(None, None));
        a.append(b);
        assert_eq!(a.len(), 4);
        assert_eq!(a.settle_at[1][0], 4.0);
        assert_eq!(a.settle_at[0][0], 2.0);
        assert!(a.settle_at[1][1..].iter().all(|t| t.is_nan()));
        assert!(a.max_abs_u[1].is_nan());
        assert_eq!(
            a.failed
                .iter()
                .map(|f| (f.index, f.kind))
                .collect::<Vec<_>>(),
            [
                (1, FailureKind::TooManySteps),
                (2, FailureKind::BeyondBound)
            ]
        );
        assert_eq!(
            a.failure_counts(),
            [
                (FailureKind::TooManySteps, 1),
                (FailureKind::BeyondBound, 1)
            ]
        );
        let r = rec(Some(4.0), None);
        assert_eq!(r.settle_time(&eps, 1e-6), Some(4.0));
        assert_eq!(r.settle_time(&eps, 1e-9), None);
        let mut empty = RunColumns::default();
        let mut c = RunColumns::new(eps.clone(), 1);
        c.push(0, rec(Some(1.0), None));
        empty.append(c);
        assert_eq!(empty.settle_eps, eps);
        assert_eq!(empty.settle_at[1], [1.0]);
    }
}
