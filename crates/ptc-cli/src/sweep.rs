//! `ptc sweep CONFIG.toml --box lo1,hi1,... (--grid K | --random M --seed S)`:
//! the empirical least UBST over a box of initial states, optionally under
//! every member of a disturbance family, with every run's row streamed to
//! `--out DIR/sweep.csv` and the summary (every failure's reason included)
//! in `DIR/sweep.json`.

use crate::config::{self, RunSetup};
use crate::output_files::OutputFiles;
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use ptc_sim::closed_loop::SampledOptions;
use ptc_sim::disturbance::{BuiltinDisturbance, DisturbanceFamily};
use ptc_sim::dynamic::{self, BoxStates, SimMode, SweepOutput};
use ptc_sim::sweep::{FailureKind, SweepSettings};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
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
    /// Worker threads (default or 0: all cores; at most min(4 x cores, states)).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub threads: Option<usize>,
    /// More settling thresholds, reported per run in the CSV: e1,e2,...
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub settle_eps: Vec<f64>,
    /// A disturbance family as a sweep dimension.
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Sample periods as a sweep dimension (sampled mode): h1,h2,...
    #[arg(long = "h", value_delimiter = ',', allow_hyphen_values = true)]
    pub h: Vec<f64>,
    /// Measurement-noise amplitudes as a sweep dimension (sampled mode,
    /// seeded by its noise_seed): a1,a2,... (0: none)
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub noise: Vec<f64>,
    /// Actuator saturations as a sweep dimension (sampled mode):
    /// s1,s2,... (inf: none)
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub u_sat: Vec<f64>,
    /// Writes sweep.csv (one row per run, streamed) and sweep.json here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A disturbance family on the command line (replacing the config's
/// disturbance).
#[derive(Debug, Args)]
pub struct FamilyArgs {
    /// The family: sines, square or piecewise_constant.
    #[arg(long)]
    pub family: Option<String>,
    /// Its bound L (default: the config disturbance's bound).
    #[arg(long, allow_hyphen_values = true)]
    pub family_bound: Option<f64>,
    /// Its range: frequencies (sines) or periods (square) lo,hi; the piece
    /// length (piecewise_constant).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub family_range: Vec<f64>,
    /// How many members of the family each state runs under (ptc sweep).
    #[arg(long, allow_negative_numbers = true, value_parser = whole_number)]
    pub members: Option<usize>,
    /// The family's seed (ptc sweep).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = seed)]
    pub family_seed: u64,
}

impl FamilyArgs {
    /// The family, if `--family` was given; `dist` is the config's
    /// disturbance (its bound is the default bound).
    pub fn family(&self, dist: BuiltinDisturbance) -> Result<Option<DisturbanceFamily>, String> {
        let Some(kind) = &self.family else {
            return Ok(None);
        };
        let bound = self.family_bound.unwrap_or(dist.bound());
        let range = |what: &str| match self.family_range.as_slice() {
            [lo, hi] => Ok([*lo, *hi]),
            _ => Err(format!(
                "--family {kind} needs --family-range lo,hi ({what})"
            )),
        };
        let fam = match kind.as_str() {
            "sines" => DisturbanceFamily::Sines {
                bound,
                frequency: range("frequencies")?,
            },
            "square" => DisturbanceFamily::Square {
                bound,
                period: range("periods")?,
            },
            "piecewise_constant" => match self.family_range.as_slice() {
                [interval] => DisturbanceFamily::PiecewiseConstant {
                    bound,
                    interval: *interval,
                },
                _ => return Err("--family piecewise_constant needs --family-range INTERVAL".into()),
            },
            other => {
                return Err(format!(
                    "--family {other:?}: expected sines, square or piecewise_constant"
                ))
            }
        };
        fam.validate()?;
        Ok(Some(fam))
    }
}

/// The box `--box lo1,hi1,...` of order `n` as its lower and upper bounds.
pub fn box_bounds(n: usize, bounds: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
    if bounds.len() != 2 * n {
        return Err(format!(
            "--box has {} values; n = {n} needs 2n = {} (lo1,hi1,lo2,hi2,...)",
            bounds.len(),
            2 * n
        ));
    }
    if bounds.iter().any(|v| !v.is_finite()) {
        return Err("--box values must be finite".into());
    }
    let (mut lo, mut hi) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (i, pair) in bounds.chunks_exact(2).enumerate() {
        if let [l, h] = *pair {
            if l > h {
                return Err(format!("--box: axis {} has lo = {l} > hi = {h}", i + 1));
            }
            lo.push(l);
            hi.push(h);
        }
    }
    Ok((lo, hi))
}

/// How many states a streamed sweep runs at a time (its rows are then
/// written and dropped): memory stays bounded whatever the state count.
const STREAM_CHUNK: usize = 8192;

/// How many failure messages `ptc sweep` prints (it counts every failure).
const SHOWN_FAILURES: usize = 3;

/// A count given on the command line: a whole number `>= 0`. A negative
/// value is named as such instead of being read as a flag.
pub fn whole_number(s: &str) -> Result<usize, String> {
    if s.trim_start().starts_with('-') {
        return Err("must be a whole number >= 0, not negative".into());
    }
    s.parse::<usize>()
        .map_err(|e| format!("must be a whole number >= 0 ({e})"))
}

/// The seed of `--random`: a whole number in `0..=2^64 - 1`. A negative
/// value is named as such instead of being read as a flag.
pub fn seed(s: &str) -> Result<u64, String> {
    if s.trim_start().starts_with('-') {
        return Err("the seed must be a whole number >= 0, not negative".into());
    }
    s.parse::<u64>()
        .map_err(|e| format!("the seed must be a whole number in 0..=18446744073709551615 ({e})"))
}

/// The initial states of the box of order `n`, computed a block at a time.
fn states(n: usize, a: &SweepArgs) -> Result<BoxStates, String> {
    let (lo, hi) = box_bounds(n, &a.bounds)?;
    if !(a.eps.is_finite() && a.eps > 0.0) {
        return Err(format!("--eps = {}: must be finite and > 0", a.eps));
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
            Ok(BoxStates::Grid {
                lo,
                hi,
                per_axis: k,
            })
        }
        (None, Some(m)) => {
            if m == 0 || m > 10_000_000 {
                return Err("--random must be in 1..=10000000".into());
            }
            Ok(BoxStates::Random {
                lo,
                hi,
                count: m,
                seed: a.seed.unwrap_or(0),
            })
        }
        _ => Err("give exactly one of --grid K or --random M --seed S".into()),
    }
}

/// The disturbances the states run under: the config's, or the members of
/// `--family`.
fn disturbances(
    a: &SweepArgs,
    dist: BuiltinDisturbance,
) -> Result<Vec<BuiltinDisturbance>, String> {
    let Some(fam) = a.family.family(dist)? else {
        return Ok(vec![dist]);
    };
    match a.family.members {
        Some(0) | None => Err("--family needs --members K (K >= 1)".into()),
        Some(k) => Ok(fam.members(k, a.family.family_seed)),
    }
}

/// One combination of the sweep's dimensions: a disturbance and a
/// simulator.
struct Scenario {
    dist: BuiltinDisturbance,
    mode: SimMode,
}

/// `values` as a dimension: the values, or the config's one value if none.
fn dimension<T: Copy>(values: &[f64], config: T, of: impl Fn(f64) -> T) -> Vec<T> {
    if values.is_empty() {
        vec![config]
    } else {
        values.iter().map(|v| of(*v)).collect()
    }
}

/// Every combination of the disturbances and the sampled-mode dimensions
/// `--h`, `--noise`, `--u-sat` (disturbance outermost, then h, noise,
/// u_sat, as `ptc.sweep` orders them), each checked.
fn scenarios(
    a: &SweepArgs,
    dists: &[BuiltinDisturbance],
    mode: &SimMode,
    span: f64,
) -> Result<Vec<Scenario>, String> {
    let sampled_dims = !(a.h.is_empty() && a.noise.is_empty() && a.u_sat.is_empty());
    let base = match mode {
        SimMode::Sampled(s) => *s,
        SimMode::Continuous if sampled_dims => return Err(
            "--h, --noise and --u-sat sweep a sampled [mode]: set kind = \"sampled\" in the config"
                .into(),
        ),
        SimMode::Continuous => {
            return Ok(dists
                .iter()
                .map(|d| Scenario {
                    dist: *d,
                    mode: *mode,
                })
                .collect())
        }
    };
    let seed = base.noise.map_or(0, |(_, s)| s);
    let hs = dimension(&a.h, base.h, |h| h);
    let noises = dimension(&a.noise, base.noise, |v| (v != 0.0).then_some((v, seed)));
    let sats = dimension(&a.u_sat, base.u_sat, |v| (v != f64::INFINITY).then_some(v));
    if let Some(v) = a.noise.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(format!(
            "--noise {v}: every amplitude must be finite and >= 0"
        ));
    }
    if let Some(v) = a.u_sat.iter().find(|v| v.is_nan() || **v <= 0.0) {
        return Err(format!(
            "--u-sat {v}: every saturation must be > 0 (inf: none)"
        ));
    }
    let mut out = Vec::new();
    for d in dists {
        for h in &hs {
            for noise in &noises {
                for u_sat in &sats {
                    let s = SampledOptions {
                        h: *h,
                        noise: *noise,
                        u_sat: *u_sat,
                        ..base
                    };
                    s.validate(span)
                        .map_err(|e| format!("--h/--noise/--u-sat: {e}"))?;
                    out.push(Scenario {
                        dist: *d,
                        mode: SimMode::Sampled(s),
                    });
                }
            }
        }
    }
    Ok(out)
}

/// A scenario in the JSON summary.
fn scenario_json(s: &Scenario) -> serde_json::Value {
    let sampling = s.mode.sampling();
    serde_json::json!({
        "disturbance": s.dist,
        "mode": s.mode.name(),
        "h": sampling.map(|m| m.h),
        "noise": sampling.and_then(|m| m.noise).map(|(a, _)| a),
        "u_sat": sampling.and_then(|m| m.u_sat),
    })
}

/// The sweep's aggregate over chunks whose rows were written and dropped:
/// the failures are counted by reason (each row goes to the failures CSV).
struct Summary {
    out: SweepOutput,
    counts: [usize; FailureKind::ALL.len()],
    runs: usize,
}

impl Summary {
    /// Folds in a chunk of runs (its columns and failure rows are dropped,
    /// after being written).
    fn absorb(&mut self, mut part: SweepOutput) {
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
    fn failure_counts(&self) -> Vec<(&'static str, usize)> {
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
fn write_failures(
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
fn write_rows(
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
struct Writers<'a> {
    rows: &'a mut dyn Write,
    failures: &'a mut dyn Write,
}

/// `ptc sweep ...`.
pub fn run(a: &SweepArgs) -> Result<(), String> {
    let cfg = config::load(&a.config)?;
    let setup = RunSetup::from_config(&cfg)?;
    // The plant's state: n values per chain (n for one chain).
    let n = setup.plant.state_len(cfg.n);
    let states = states(n, a)?;
    if let Some(e) = a.settle_eps.iter().find(|e| !(e.is_finite() && **e > 0.0)) {
        return Err(format!(
            "--settle-eps {e}: every threshold must be finite and > 0"
        ));
    }
    let dists = disturbances(a, setup.dist)?;
    let span = setup.opts.t_end - setup.opts.t_start;
    let scenarios = scenarios(a, &dists, &setup.mode, span)?;
    // Every run uses the simulator of its scenario ([mode], with the
    // sampled dimensions); a diverged run is a failure.
    let mut opts = setup.opts.clone();
    opts.settle_eps = a.settle_eps.clone();
    let ubst = setup.ctrl.info().ubst;
    let per_scenario = states.len();
    let total = per_scenario.saturating_mul(scenarios.len());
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
    let mut sum = Summary {
        out: SweepOutput::default(),
        counts: [0; FailureKind::ALL.len()],
        runs: 0,
    };
    let mut thresholds = Vec::new();
    let mut sweep_all = |out: &mut Option<Writers<'_>>| -> Result<(), String> {
        let settings = SweepSettings {
            eps: a.eps,
            ubst,
            threads: a.threads,
            progress: Some(&progress),
        };
        for (s, sc) in scenarios.iter().enumerate() {
            for first_state in (0..per_scenario).step_by(STREAM_CHUNK) {
                let chunk = states.rows(first_state, STREAM_CHUNK)?;
                let first = s * per_scenario + first_state;
                let part = if setup.uses_plant() {
                    // The plant's states; settling on the chain-coordinate error.
                    dynamic::sweep_plant(
                        setup.ctrl.as_ref(),
                        &setup.plant,
                        &setup.reference,
                        &sc.dist,
                        &chunk,
                        &opts,
                        &sc.mode,
                        settings,
                    )
                } else {
                    dynamic::sweep(
                        setup.ctrl.as_ref(),
                        &sc.dist,
                        &chunk,
                        &opts,
                        &sc.mode,
                        settings,
                    )
                }
                .map_err(|e| format!("sweep failed: {e}"))?;
                if first == 0 {
                    thresholds = part.runs.settle_eps.clone();
                    if let Some(w) = out.as_mut() {
                        let mut head = String::from("run,scenario");
                        for i in 1..=n {
                            head.push_str(&format!(",x{i}"));
                        }
                        for e in &thresholds {
                            head.push_str(&format!(",settle@{e:e}"));
                        }
                        head.push_str(",max_abs_u,max_kappa,final_norm,failure");
                        writeln!(w.rows, "{head}").map_err(|e| e.to_string())?;
                        writeln!(w.failures, "run,scenario,reason,t").map_err(|e| e.to_string())?;
                    }
                }
                if let Some(w) = out.as_mut() {
                    write_rows(w.rows, first, s, n, &chunk, &part).map_err(|e| e.to_string())?;
                    write_failures(w.failures, first, s, &part).map_err(|e| e.to_string())?;
                }
                sum.absorb(part);
            }
        }
        Ok(())
    };
    match &a.out {
        None => sweep_all(&mut None)?,
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            let mut files = OutputFiles::new(dir);
            let create = |p: &Path| {
                std::fs::File::create(p)
                    .map(std::io::BufWriter::new)
                    .map_err(|e| e.to_string())
            };
            // The failures file is written alongside the rows: its writer
            // lives through the rows' staging and is staged right after.
            let mut failures_file = None;
            files
                .stage("sweep", "csv", |p: &Path| {
                    let mut rows = create(p)?;
                    let fail_path = p.with_extension("failures.csv");
                    let mut failures = create(&fail_path)?;
                    let result = sweep_all(&mut Some(Writers {
                        rows: &mut rows,
                        failures: &mut failures,
                    }));
                    let flushed = failures.flush().map_err(|e| e.to_string());
                    failures_file = Some(fail_path.clone());
                    result.and(flushed)?;
                    rows.flush().map_err(|e| e.to_string())
                })
                .inspect_err(|_| {
                    if let Some(f) = &failures_file {
                        let _ = std::fs::remove_file(f);
                    }
                })?;
            if let Some(f) = failures_file {
                files.stage("sweep-failures", "csv", |p: &Path| {
                    std::fs::rename(&f, p).map_err(|e| {
                        let _ = std::fs::remove_file(&f);
                        e.to_string()
                    })
                })?;
            }
            let json = summary_json(&sum, ubst, a.eps, &thresholds, &dists, &scenarios, total);
            let text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
            files.stage_text("sweep", "json", &text)?;
            for f in files.commit()? {
                println!("wrote {f}");
            }
        }
    }
    bar.finish_and_clear();
    let counts = sum.failure_counts();
    let mut r = sum.out;
    r.set_slack(ubst);
    let wall = start.elapsed().as_secs_f64();
    println!("states      = {total}");
    let samplings = scenarios.len() / dists.len().max(1);
    if samplings > 1 {
        println!(
            "scenarios   = {} disturbances x {samplings} samplings x {per_scenario} states",
            dists.len()
        );
    } else if scenarios.len() > 1 {
        println!(
            "scenarios   = {} disturbances x {per_scenario} states",
            dists.len()
        );
    }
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
        let by_kind: Vec<String> = counts.iter().map(|(k, c)| format!("{k}: {c}")).collect();
        println!("  by reason: {}", by_kind.join(", "));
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

/// The JSON summary: the aggregate, the failure counts by reason and the
/// first messages (every failure is a row of `sweep-failures.csv`).
fn summary_json(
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
