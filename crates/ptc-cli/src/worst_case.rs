//! `ptc worst-case CONFIG.toml --box lo1,hi1,... [--budget B] [--seed S]
//! [--family ...]`: a global search for the slowest-settling initial state
//! (and family member) of the box ([`ptc_sim::dynamic::worst_case`]).

use crate::config::{self, RunSetup};
use crate::sweep::{box_bounds, seed, whole_number, FamilyArgs};
use clap::Args;
use ptc_sim::dynamic::{self, SearchSpec};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ptc worst-case`.
#[derive(Debug, Args)]
pub struct WorstCaseArgs {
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
    /// The number of runs.
    #[arg(long, default_value_t = 2000, allow_negative_numbers = true, value_parser = whole_number)]
    pub budget: usize,
    /// The seed of the search.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = seed)]
    pub seed: u64,
    /// Settling threshold.
    #[arg(long, default_value_t = 1e-6, allow_hyphen_values = true)]
    pub eps: f64,
    /// Worker threads (default or 0: all cores).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub threads: Option<usize>,
    /// A disturbance family whose members are searched too.
    #[command(flatten)]
    pub family: FamilyArgs,
}

/// `ptc worst-case ...`.
pub fn run(a: &WorstCaseArgs) -> Result<(), String> {
    let cfg = config::load(&a.config)?;
    let (lo, hi) = box_bounds(cfg.n, &a.bounds)?;
    if !(a.eps.is_finite() && a.eps > 0.0) {
        return Err(format!("--eps = {}: must be finite and > 0", a.eps));
    }
    let setup = RunSetup::from_config(&cfg)?;
    let family = a.family.family(setup.dist)?;
    let spec = SearchSpec {
        lo,
        hi,
        family,
        budget: a.budget,
        seed: a.seed,
        eps: a.eps,
        threads: a.threads,
    };
    let start = Instant::now();
    let w = dynamic::worst_case(setup.ctrl.as_ref(), &spec, &setup.opts, &setup.mode)?;
    let wall = start.elapsed().as_secs_f64();
    let ubst = setup.ctrl.info().ubst;
    let show =
        |t: Option<f64>| t.map_or_else(|| "did not settle".to_string(), |t| format!("{t:.9} s"));
    println!("worst t_settle({:e}) = {}", a.eps, show(w.settling_time));
    println!("x0          = {:?}", w.x0);
    if let Some(d) = &w.disturbance {
        println!("disturbance = {d:?}");
    }
    match (ubst, w.settling_time) {
        (Some(b), Some(t)) => println!("bound       = {b} s, slack = {:.9} s", b - t),
        (Some(b), None) => println!("bound       = {b} s, violated (did not settle)"),
        _ => println!("bound       = unknown"),
    }
    println!("random best = {}", show(w.random_best));
    println!("evaluations = {} in {wall:.3} s", w.evaluations);
    Ok(())
}
