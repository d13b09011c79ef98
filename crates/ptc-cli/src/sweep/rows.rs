//! What a sweep writes as its chunks finish: the rows of `sweep.csv`, the
//! failures of `sweep-failures.csv`, and the aggregate of `sweep.json`.

use super::scenarios::{scenario_json, Scenario};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::dynamic::SweepOutput;
use ptc_sim::sweep::FailureKind;
use std::io::Write;

/// The sweep's aggregate over chunks whose rows were written and dropped:
/// the failures are counted by reason (each row goes to the failures CSV).
pub(super) struct Summary {
    pub(super) out: SweepOutput,
    pub(super) counts: [usize; FailureKind::ALL.len()],
    pub(super) runs: usize,
}

impl Summary {
    /// Folds in a chunk of runs (its columns and failure rows are dropped,
    /// after being written).
    pub(super) fn absorb(&mut self, mut part: SweepOutput) {
        for f in &part.runs.failed {
            if let Some(pos) = FailureKind::ALL.iter().position(|k| *k == f.kind) {
                if let Some(c) = self.counts.get_mut(pos) {
                    *c += 1;
                }
            }
        }
        self.runs += part.settle.len();
        part.runs = Default::default();
        part.settle.clear();
        self.out.absorb(part);
    }

    /// How many runs failed with each reason, in the order of
    /// [`FailureKind::ALL`], the reasons with none left out.
    pub(super) fn failure_counts(&self) -> Vec<(&'static str, usize)> {
        FailureKind::ALL
            .iter()
            .zip(self.counts)
            .filter(|(_, c)| *c > 0)
            .map(|(k, c)| (k.name(), c))
            .collect()
    }
}

/// Writes the failure rows of a chunk whose first run is `first`: run,
/// scenario, reason, t (empty when the simulator gave no time).
pub(super) fn write_failures(
    w: &mut (impl Write + ?Sized),
    first: usize,
    scenario: usize,
    part: &SweepOutput,
) -> std::io::Result<()> {
    for f in &part.runs.failed {
        let t = if f.t.is_finite() {
            format!("{:?}", f.t)
        } else {
            String::new()
        };
        writeln!(w, "{},{scenario},{},{t}", first + f.index, f.kind.name())?;
    }
    Ok(())
}

/// A CSV field: the shortest round-trip decimal, empty for NaN (none).
fn field(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        format!("{v:?}")
    }
}

/// Writes the rows of a chunk: run, scenario, x1..xn, settle@eps...,
/// max_abs_u, max_kappa, final_norm, failure.
pub(super) fn write_rows(
    w: &mut (impl Write + ?Sized),
    first: usize,
    scenario: usize,
    n: usize,
    x0s: &[f64],
    part: &SweepOutput,
) -> std::io::Result<()> {
    let mut kinds = part.runs.failed.iter().peekable();
    for (j, x0) in x0s.chunks_exact(n.max(1)).enumerate() {
        let mut line = format!("{},{scenario}", first + j);
        for v in x0 {
            line.push(',');
            line.push_str(&field(*v));
        }
        for col in &part.runs.settle_at {
            line.push(',');
            line.push_str(&field(col.get(j).copied().unwrap_or(f64::NAN)));
        }
        for col in [
            &part.runs.max_abs_u,
            &part.runs.max_kappa,
            &part.runs.final_norm,
        ] {
            line.push(',');
            line.push_str(&field(col.get(j).copied().unwrap_or(f64::NAN)));
        }
        line.push(',');
        if let Some(f) = kinds.next_if(|f| f.index == j) {
            line.push_str(f.kind.name());
        }
        writeln!(w, "{line}")?;
    }
    Ok(())
}

/// The open outputs of a sweep: its rows and its failures, written as the
/// chunks finish.
pub(super) struct Writers<'a> {
    pub(super) rows: &'a mut dyn Write,
    pub(super) failures: &'a mut dyn Write,
}

/// The JSON summary: the aggregate, the failure counts by reason and the
/// first messages (every failure is a row of `sweep-failures.csv`).
pub(super) fn summary_json(
    sum: &Summary,
    ubst: Option<f64>,
    eps: f64,
    thresholds: &[f64],
    dists: &[BuiltinDisturbance],
    scenarios: &[Scenario],
    total: usize,
) -> serde_json::Value {
    let r = &sum.out;
    let slack = match (ubst, r.max_settle) {
        (Some(b), Some(m)) => Some(b - m),
        _ => None,
    };
    let counts: serde_json::Map<String, serde_json::Value> = sum
        .failure_counts()
        .into_iter()
        .map(|(k, c)| (k.to_string(), c.into()))
        .collect();
    serde_json::json!({
        "runs": total,
        "eps": eps,
        "settle_eps": thresholds,
        "disturbances": dists,
        "scenarios": scenarios.iter().map(scenario_json).collect::<Vec<_>>(),
        "max_settle": r.max_settle,
        "argmax": r.argmax,
        "bound": ubst,
        "slack": slack,
        "unsettled": r.unsettled,
        "n_failed": r.n_failed,
        "failure_counts": counts,
        "failure_messages": r.failures,
        "failures_file": "sweep-failures.csv",
        "rhs_evals": r.rhs_evals,
        "note": r.note,
    })
}
