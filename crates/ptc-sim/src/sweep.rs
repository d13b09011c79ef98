//! Sweeps: many initial states in parallel (rayon), and the empirical least
//! UBST — the largest settling time observed — with where it was attained and
//! its slack to the predefined bound.

use crate::closed_loop::{
    simulate, simulate_sampled, SampledOptions, SimError, SimOptions, SimResult,
};
use crate::disturbance::Disturbance;
use nalgebra::SVector;
use ptc_core::SwitchingController;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

mod columns;
mod failure;
mod settings;

pub use crate::readable::scaled_norm;
pub use columns::{RunColumns, RunRecord};
pub use failure::{FailedRun, FailureKind};
pub use settings::{Progress, SweepSettings};

/// The default relative tolerance of a sweep (looser than a single run's
/// [`DEFAULT_RTOL`](crate::closed_loop::DEFAULT_RTOL): a settling time at
/// `eps = 1e-6` needs no more, and a sweep makes many runs).
pub const SWEEP_RTOL: f64 = 1e-8;

/// The default absolute tolerance of a sweep.
pub const SWEEP_ATOL: f64 = 1e-10;

/// How many failure messages a sweep keeps (the first ones, in input order);
/// [`SweepResult::n_failed`] counts every failed run and
/// [`RunColumns::failed`] has the kind and time of each.
pub const MAX_FAILURES: usize = 10;

/// A sweep runs its states in blocks of this many: the runs of a block go
/// in parallel, then are folded into the result in input order, so that
/// what a run leaves besides its columns (a failure's message) is held
/// for one block at most.
pub const SWEEP_BLOCK: usize = 4096;

/// A sweep runs at most this many threads per core: more only adds
/// scheduling and stack memory, since every run is CPU-bound.
pub const THREADS_PER_CORE: usize = 4;

/// The worker threads a sweep of `states` initial states runs for a request
/// of `requested` threads: `min(requested, THREADS_PER_CORE × cores,
/// states)`, at least 1; a request of 0 means all cores, `min(cores,
/// states)`, as no request does.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ThreadCount {
    /// The number of threads used.
    pub used: usize,
    /// Why fewer threads than requested are used (`None`: as requested).
    pub note: Option<String>,
}

impl ThreadCount {
    /// Caps `requested` threads for `states` initial states on `cores`
    /// cores: `used = max(1, min(requested, THREADS_PER_CORE × cores,
    /// states))`, with a note when that is less than the request;
    /// `requested = 0` (all cores) gives `max(1, min(cores, states))` and no
    /// note.
    pub fn capped(requested: usize, states: usize, cores: usize) -> Self {
        if requested == 0 {
            return Self {
                used: cores.min(states).max(1),
                note: None,
            };
        }
        let limit = THREADS_PER_CORE
            .saturating_mul(cores.max(1))
            .min(states)
            .max(1);
        let used = requested.clamp(1, limit);
        let note = (requested > used).then(|| {
            format!(
                "threads = {requested} capped to {used}: at most min({THREADS_PER_CORE} x {} cores, {states} states)",
                cores.max(1)
            )
        });
        Self { used, note }
    }

    /// [`ThreadCount::capped`] on the cores of this machine.
    pub fn for_machine(requested: usize, states: usize) -> Self {
        let cores = std::thread::available_parallelism().map_or(1, |p| p.get());
        Self::capped(requested, states, cores)
    }
}

/// The outcome of a sweep: the aggregate (the empirical least UBST and
/// where it was attained), and one entry per run, in input order, in the
/// per-run columns.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepResult<const N: usize> {
    /// The initial states, in input order.
    pub x0: Vec<SVector<f64, N>>,
    /// Their settling times for `eps` (`None`: not settled within the run, or
    /// the run failed).
    pub settle: Vec<Option<f64>>,
    /// The empirical least UBST: the largest settling time observed.
    pub max_settle: Option<f64>,
    /// The initial state attaining it.
    pub argmax: Option<SVector<f64, N>>,
    /// `ubst − max_settle` (>= 0 if the bound holds on this sample).
    pub slack: Option<f64>,
    /// Runs that did not settle.
    pub unsettled: usize,
    /// Messages of the first failed runs, in input order (at most
    /// [`MAX_FAILURES`]); `failed` has a row for every failed run.
    pub failures: Vec<String>,
    /// How many runs failed (all of them: `failed.len()`).
    pub n_failed: usize,
    /// Total RHS evaluations (of the runs that did not fail).
    pub rhs_evals: usize,
    /// Why the sweep ran fewer threads than requested, if it did
    /// ([`ThreadCount`]).
    pub note: Option<String>,
    /// The per-run columns: settling times at every threshold, `max |u|`,
    /// `max κ`, the final `‖x‖₂`, and every failure.
    pub runs: RunColumns,
}

/// A regular grid over the box `[lo, hi]` with `per_axis` points per axis
/// (`per_axis^N` states; 1 point per axis gives the box centre).
pub fn grid_box<const N: usize>(
    lo: [f64; N],
    hi: [f64; N],
    per_axis: usize,
) -> Vec<SVector<f64, N>> {
    let per = per_axis.max(1);
    let total = per.saturating_pow(N as u32);
    (0..total)
        .map(|mut idx| {
            let mut x = SVector::<f64, N>::zeros();
            for (i, xi) in x.iter_mut().enumerate() {
                let k = idx % per;
                idx /= per;
                let (a, b) = (
                    lo.get(i).copied().unwrap_or(0.0),
                    hi.get(i).copied().unwrap_or(0.0),
                );
                *xi = if per == 1 {
                    0.5 * (a + b)
                } else {
                    a + (b - a) * k as f64 / (per - 1) as f64
                };
            }
            x
        })
        .collect()
}

/// `count` states uniform in the box `[lo, hi]`, reproducible from `seed`.
pub fn random_box<const N: usize>(
    lo: [f64; N],
    hi: [f64; N],
    count: usize,
    seed: u64,
) -> Vec<SVector<f64, N>> {
    (0..count)
        .map(|j| {
            let mut x = SVector::<f64, N>::zeros();
            for (i, xi) in x.iter_mut().enumerate() {
                let idx = (j as i64).wrapping_mul(N as i64).wrapping_add(i as i64);
                let r = 0.5 * (crate::disturbance::uniform_pm1(seed, idx) + 1.0);
                let (a, b) = (
                    lo.get(i).copied().unwrap_or(0.0),
                    hi.get(i).copied().unwrap_or(0.0),
                );
                *xi = a + (b - a) * r;
            }
            x
        })
        .collect()
}

/// Simulates every initial state (in parallel over `settings.threads`
/// threads, all cores if `None`) and reports the empirical least UBST for
/// `settings.eps`. A request for more threads than
/// [`ThreadCount::for_machine`] allows is capped, with a note in the result.
/// `settings.progress(done, total)` is called as runs finish (from worker
/// threads).
pub fn sweep<C, D, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0s: &[SVector<f64, N>],
    opts: &SimOptions,
    settings: SweepSettings<'_>,
) -> Result<SweepResult<N>, String>
where
    C: SwitchingController<f64, N> + Sync + ?Sized,
    D: Disturbance + ?Sized,
{
    let opts = sweep_options(opts, settings.eps)?;
    sweep_runs(x0s, &opts.settle_eps, settings, |x0| {
        simulate(ctrl, dist, x0, &opts)
    })
}

/// [`sweep`] with the sampled-data simulator
/// ([`simulate_sampled`], with `sampled`: period `h`, hold,
/// `discretization`). A run that diverged
/// ([`SimResult::divergence`]) counts as failed, its message giving when
/// and why, and has no settling time. Invalid sampling options (`h`,
/// noise, `u_sat`) are an error of the whole sweep.
pub fn sweep_sampled<C, D, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0s: &[SVector<f64, N>],
    opts: &SimOptions,
    sampled: &SampledOptions,
    settings: SweepSettings<'_>,
) -> Result<SweepResult<N>, String>
where
    C: SwitchingController<f64, N> + Sync + ?Sized,
    D: Disturbance + ?Sized,
{
    let opts = sweep_options(opts, settings.eps)?;
    sampled.validate(opts.t_end - opts.t_start)?;
    sweep_runs(x0s, &opts.settle_eps, settings, |x0| {
        simulate_sampled(ctrl, dist, x0, &opts, sampled)
    })
}

/// The options of every run of a sweep for `eps`: `eps` among the settling
/// thresholds (appended to `opts.settle_eps` if missing: the thresholds of
/// [`RunColumns::settle_at`], in that order), no step log, no output grid.
/// A sweep of any run `run(x0, opts)` over `x0s` (e.g. a plant's closed
/// loop, [`crate::plant`]): `opts` with `settings.eps` among its settling
/// thresholds and nothing recorded, in parallel as [`sweep`].
pub fn sweep_with<const N: usize, F>(
    x0s: &[SVector<f64, N>],
    opts: &SimOptions,
    settings: SweepSettings<'_>,
    run: F,
) -> Result<SweepResult<N>, String>
where
    F: Fn(SVector<f64, N>, &SimOptions) -> Result<SimResult<N>, SimError> + Sync,
{
    let opts = sweep_options(opts, settings.eps)?;
    sweep_runs(x0s, &opts.settle_eps, settings, |x0| run(x0, &opts))
}

fn sweep_options(opts: &SimOptions, eps: f64) -> Result<SimOptions, String> {
    let mut opts = opts.clone();
    if !opts.settle_eps.contains(&eps) {
        opts.settle_eps.push(eps);
    }
    opts.record_steps = false;
    opts.grid_dt = None;
    opts.stream = None;
    opts.validate()?;
    Ok(opts)
}

/// Runs `run` on every initial state (as [`sweep`]) in blocks of
/// [`SWEEP_BLOCK`], and gathers the settling times for `settings.eps` and
/// the other thresholds of `settle_eps`; a run that failed or diverged is a
/// failure.
fn sweep_runs<const N: usize, F>(
    x0s: &[SVector<f64, N>],
    settle_eps: &[f64],
    settings: SweepSettings<'_>,
    run: F,
) -> Result<SweepResult<N>, String>
where
    F: Fn(SVector<f64, N>) -> Result<SimResult<N>, SimError> + Sync,
{
    sweep_record_runs(x0s, settle_eps, settings, |x0| {
        RunRecord::of_run(&run(*x0), settle_eps, |e| {
            format!("x0 = {}: {e}", crate::readable::state(x0.as_slice()))
        })
    })
}

/// A sweep of any run that leaves a [`RunRecord`] (e.g. a plant of several
/// chains, [`crate::plant::sweep_multi`]): `record(x0, opts)` with `opts`
/// having `settings.eps` among its settling thresholds (the record's
/// `settle_at` in the order of `opts.settle_eps`) and nothing recorded, in
/// parallel as [`sweep`].
pub fn sweep_records<const N: usize, F>(
    x0s: &[SVector<f64, N>],
    opts: &SimOptions,
    settings: SweepSettings<'_>,
    record: F,
) -> Result<SweepResult<N>, String>
where
    F: Fn(&SVector<f64, N>, &SimOptions) -> RunRecord + Sync,
{
    let opts = sweep_options(opts, settings.eps)?;
    sweep_record_runs(x0s, &opts.settle_eps, settings, |x0| record(x0, &opts))
}

/// [`sweep_runs`] on the runs' records.
fn sweep_record_runs<const N: usize, F>(
    x0s: &[SVector<f64, N>],
    settle_eps: &[f64],
    settings: SweepSettings<'_>,
    record: F,
) -> Result<SweepResult<N>, String>
where
    F: Fn(&SVector<f64, N>) -> RunRecord + Sync,
{
    let SweepSettings {
        eps,
        ubst,
        threads,
        progress,
    } = settings;
    let done = AtomicUsize::new(0);
    let total = x0s.len();
    let count = threads.map(|n| ThreadCount::for_machine(n, total));
    let pool = match &count {
        Some(c) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(c.used)
                .build()
                .map_err(|e| e.to_string())?,
        ),
        None => None,
    };
    let mut out = SweepResult {
        x0: x0s.to_vec(),
        settle: Vec::with_capacity(total),
        max_settle: None,
        argmax: None,
        slack: None,
        unsettled: 0,
        failures: Vec::new(),
        n_failed: 0,
        rhs_evals: 0,
        note: count.and_then(|c| c.note),
        runs: RunColumns::new(settle_eps.to_vec(), total),
    };
    for (b, block) in x0s.chunks(SWEEP_BLOCK).enumerate() {
        let first = b * SWEEP_BLOCK;
        let work = || {
            block
                .par_iter()
                .map(|x0| {
                    let rec = record(x0);
                    let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                    if let Some(p) = progress {
                        p(n, total);
                    }
                    rec
                })
                .collect::<Vec<_>>()
        };
        let records = match &pool {
            Some(p) => p.install(work),
            None => work(),
        };
        for (j, (x0, rec)) in block.iter().zip(records).enumerate() {
            let ts = rec.settle_time(settle_eps, eps);
            match &rec.failure {
                None => {
                    out.rhs_evals += rec.rhs_evals;
                    match ts {
                        None => out.unsettled += 1,
                        Some(t) => {
                            if out.max_settle.is_none_or(|m| t > m) {
                                out.max_settle = Some(t);
                                out.argmax = Some(*x0);
                            }
                        }
                    }
                }
                Some((_, _, message)) => {
                    out.n_failed += 1;
                    if out.failures.len() < MAX_FAILURES {
                        out.failures.push(message.clone());
                    }
                }
            }
            out.settle.push(ts);
            out.runs.push(first + j, rec);
        }
    }
    out.slack = match (ubst, out.max_settle) {
        (Some(b), Some(m)) => Some(b - m),
        _ => None,
    };
    Ok(out)
}
