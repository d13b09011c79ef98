//! [`run_cases`]: many runs, each from its own initial state under its own
//! disturbance, in parallel (a worst-case search's population).

use super::controller::DynController;
use super::mode::SimMode;
use super::sweep_output::record_of_output;
use crate::closed_loop::SimOptions;
use crate::disturbance::Disturbance;
use crate::sweep::{RunColumns, ThreadCount};
use rayon::prelude::*;

/// Runs case `i` from row `i` of `x0s` (row-major, `ctrl.n()` columns)
/// under `dists[i]` (or `dists[0]` for every row when it has one entry,
/// `δ ≡ 0` when empty), in parallel over `threads` threads (all cores if
/// `None`; capped as [`ThreadCount::for_machine`]), each the same run, bit
/// for bit, as [`super::simulate`]: the per-run columns, in row order, for
/// the thresholds `opts.settle_eps`.
pub fn run_cases(
    ctrl: &dyn DynController,
    dists: &[&dyn Disturbance],
    x0s: &[f64],
    opts: &SimOptions,
    mode: &SimMode,
    threads: Option<usize>,
) -> Result<RunColumns, String> {
    let n = ctrl.n().max(1);
    if !x0s.len().is_multiple_of(n) {
        return Err(format!(
            "x0s has {} values, not a whole number of states of n = {n}",
            x0s.len()
        ));
    }
    let rows = x0s.len() / n;
    if dists.len() > 1 && dists.len() != rows {
        return Err(format!(
            "{} disturbances for {rows} initial states (give one, or one per state)",
            dists.len()
        ));
    }
    let mut opts = opts.clone();
    opts.record_steps = false;
    opts.stream = None;
    opts.grid_dt = None;
    opts.validate()?;
    let zero = crate::disturbance::BuiltinDisturbance::Zero;
    let eps = opts.settle_eps.clone();
    let work = || {
        x0s.par_chunks_exact(n)
            .enumerate()
            .map(|(i, x0)| {
                let d: &dyn Disturbance = match dists {
                    [] => &zero,
                    [one] => *one,
                    many => many.get(i).copied().unwrap_or(&zero),
                };
                let r = ctrl.simulate(d, x0, &opts, mode);
                record_of_output(&r, &eps, |e| {
                    format!("x0 = {}: {e}", crate::readable::state(x0))
                })
            })
            .collect::<Vec<_>>()
    };
    let records = match threads {
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(ThreadCount::for_machine(t, rows).used)
            .build()
            .map_err(|e| e.to_string())?
            .install(work),
        None => work(),
    };
    let mut cols = RunColumns::new(eps.clone(), rows);
    for (i, r) in records.into_iter().enumerate() {
        cols.push(i, r);
    }
    Ok(cols)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::disturbance::BuiltinDisturbance;
    use crate::dynamic::{simulate, Erased};
    use ptc_core::examples;

    #[test]
    fn each_case_is_its_own_run_under_its_own_disturbance() {
        let ctrl = Erased::<_, 2>::new(examples::polyakov::<f64>().unwrap());
        let dists = [
            BuiltinDisturbance::Sine {
                amplitude: 1.0,
                period: 5.0,
                phase: 0.0,
            },
            BuiltinDisturbance::Square {
                amplitude: 1.0,
                period: 2.0,
                phase: 1.0,
            },
            BuiltinDisturbance::Zero,
        ];
        let refs: Vec<&dyn Disturbance> = dists.iter().map(|d| d as &dyn Disturbance).collect();
        let x0s = [1.0, 1.0, -3.0, 2.0, 0.5, -0.5];
        let opts = SimOptions {
            settle_eps: vec![1e-3],
            ..SimOptions::new(0.0, 12.0)
        };
        let cols = run_cases(&ctrl, &refs, &x0s, &opts, &SimMode::Continuous, Some(2)).unwrap();
        assert_eq!(cols.len(), 3);
        let mut single = opts.clone();
        single.record_steps = false;
        for i in 0..3 {
            let one = simulate(
                &ctrl,
                &dists[i],
                &x0s[2 * i..2 * i + 2],
                &single,
                &SimMode::Continuous,
            )
            .unwrap();
            assert_eq!(
                cols.settle_at[0][i],
                one.settling_time(1e-3).unwrap(),
                "case {i}"
            );
            assert_eq!(cols.max_abs_u[i], one.max_abs_u);
        }
        // Ex:Polyakov settles by Tc = 10 under every disturbance |δ| <= 1.
        assert!(cols.settle_at[0].iter().all(|t| *t <= 10.0));
        assert!(run_cases(&ctrl, &refs[..2], &x0s, &opts, &SimMode::Continuous, None).is_err());
        assert!(run_cases(&ctrl, &[], &x0s[..3], &opts, &SimMode::Continuous, None).is_err());
    }
}
