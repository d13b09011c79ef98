//! `ptc sweep CONFIG.toml --box lo1,hi1,... (--grid K | --random M --seed S)`:
//! the empirical least UBST over a box of initial states.

use crate::config::{self, RunSetup};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use ptc_sim::dynamic;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ptc sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// The configuration file (x0 is ignored).
    pub config: PathBuf,
    /// The box: lo1,hi1,lo2,hi2,... (2n values).
    #[arg(
        long = "box",
        value_delimiter = ',',
        allow_hyphen_values = true,
        required = true
    )]
    pub bounds: Vec<f64>,
    /// A regular grid with K points per axis (K^n states).
    #[arg(long, conflicts_with = "random", allow_negative_numbers = true, value_parser = whole_number)]
    pub grid: Option<usize>,
    /// M states uniform in the box.
    #[arg(long, requires = "seed", allow_negative_numbers = true, value_parser = whole_number)]
    pub random: Option<usize>,
    /// Seed of --random.
    #[arg(long, allow_negative_numbers = true, value_parser = seed)]
    pub seed: Option<u64>,
    /// Settling threshold.
    #[arg(long, default_value_t = 1e-6, allow_hyphen_values = true)]
    pub eps: f64,
    /// Worker threads (default: all cores; at most min(4 x cores, states)).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub threads: Option<usize>,
}

/// How many failure messages `ptc sweep` prints (it counts every failure).
const SHOWN_FAILURES: usize = 3;

/// A count given on the command line: a whole number `>= 0`. A negative
/// value is named as such instead of being read as a flag.
fn whole_number(s: &str) -> Result<usize, String> {
    if s.trim_start().starts_with('-') {
        return Err("must be a whole number >= 0, not negative".into());
    }
    s.parse::<usize>()
        .map_err(|e| format!("must be a whole number >= 0 ({e})"))
}

/// The seed of `--random`: a whole number in `0..=2^64 - 1`. A negative
/// value is named as such instead of being read as a flag.
fn seed(s: &str) -> Result<u64, String> {
    if s.trim_start().starts_with('-') {
        return Err("the seed must be a whole number >= 0, not negative".into());
    }
    s.parse::<u64>()
        .map_err(|e| format!("the seed must be a whole number in 0..=18446744073709551615 ({e})"))
}

/// The initial states of the box of order `n`, row-major.
fn states(n: usize, a: &SweepArgs) -> Result<Vec<f64>, String> {
    if a.bounds.len() != 2 * n {
        return Err(format!(
            "--box has {} values; n = {n} needs 2n = {} (lo1,hi1,lo2,hi2,...)",
            a.bounds.len(),
            2 * n
        ));
    }
    if a.bounds.iter().any(|v| !v.is_finite()) {
        return Err("--box values must be finite".into());
    }
    if !(a.eps.is_finite() && a.eps > 0.0) {
        return Err(format!("--eps = {}: must be finite and > 0", a.eps));
    }
    let (mut lo, mut hi) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (i, pair) in a.bounds.chunks_exact(2).enumerate() {
        if let [l, h] = *pair {
            if l > h {
                return Err(format!("--box: axis {} has lo = {l} > hi = {h}", i + 1));
            }
            lo.push(l);
            hi.push(h);
        }
    }
    match (a.grid, a.random) {
        (Some(k), None) => {
            if k == 0 {
                return Err("--grid must be >= 1".into());
            }
            let total = (k as f64).powi(n as i32);
            if total > 1e7 {
                return Err(format!("--grid {k} gives {total:e} states (limit 1e7)"));
            }
            dynamic::grid_box(&lo, &hi, k)
        }
        (None, Some(m)) => {
            if m == 0 || m > 10_000_000 {
                return Err("--random must be in 1..=10000000".into());
            }
            dynamic::random_box(&lo, &hi, m, a.seed.unwrap_or(0))
        }
        _ => Err("give exactly one of --grid K or --random M --seed S".into()),
    }
}

/// `ptc sweep ...`.
pub fn run(a: &SweepArgs) -> Result<(), String> {
    let cfg = config::load(&a.config)?;
    let x0s = states(cfg.n, a)?;
    if a.threads == Some(0) {
        return Err("--threads must be >= 1".into());
    }
    let setup = RunSetup::from_config(&cfg)?;
    // Every run uses the simulator of [mode] (sampled: its period, hold,
    // discretization and divergence bound); a diverged run is a failure.
    let opts = &setup.opts;
    let ubst = setup.ctrl.info().ubst;
    let total = x0s.len() / cfg.n;
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    if !std::io::stderr().is_terminal() || total < 200 {
        bar.set_draw_target(ProgressDrawTarget::hidden());
    }
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} states, {per_sec}, eta {eta}")
    {
        bar.set_style(style);
    }
    let progress = |_done: usize, _total: usize| bar.inc(1);
    let start = Instant::now();
    let r = if setup.uses_plant() {
        // The plant's states; settling on the chain-coordinate error.
        dynamic::sweep_plant(
            setup.ctrl.as_ref(),
            &setup.plant,
            &setup.reference,
            &setup.dist,
            &x0s,
            opts,
            &setup.mode,
            a.eps,
            ubst,
            a.threads,
            Some(&progress),
        )
    } else {
        dynamic::sweep(
            setup.ctrl.as_ref(),
            &setup.dist,
            &x0s,
            opts,
            &setup.mode,
            a.eps,
            ubst,
            a.threads,
            Some(&progress),
        )
    }
    .map_err(|e| format!("sweep failed: {e}"))?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    println!("states      = {total}");
    if let Some(note) = &r.note {
        println!("note        = {note}");
    }
    println!(
        "max t_settle({:e}) = {}",
        a.eps,
        r.max_settle
            .map(|t| format!("{t:.9} s"))
            .unwrap_or_else(|| "none settled".into())
    );
    if let Some(x) = r.argmax {
        println!("argmax x0   = {:?}", x.as_slice());
    }
    match (ubst, r.slack) {
        (Some(b), Some(s)) => println!("bound       = {b} s, slack = {s:.9} s"),
        (Some(b), None) => println!("bound       = {b} s"),
        _ => println!("bound       = unknown"),
    }
    println!("unsettled   = {}", r.unsettled);
    if r.n_failed > 0 {
        println!("failures    = {}", r.n_failed);
        for f in r.failures.iter().take(SHOWN_FAILURES) {
            println!("  {f}");
        }
        if r.n_failed > SHOWN_FAILURES {
            println!("  ... and {} more", r.n_failed - SHOWN_FAILURES);
        }
    }
    println!("rhs evals   = {}", r.rhs_evals);
    println!(
        "throughput  = {:.1} states/s ({total} states in {wall:.3} s)",
        total as f64 / wall.max(1e-9)
    );
    if total > 0 && r.n_failed == total {
        return Err(format!("every one of the {total} runs failed"));
    }
    Ok(())
}
