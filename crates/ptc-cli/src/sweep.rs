//! `ptc sweep CONFIG.toml --box lo1,hi1,... (--grid K | --random M --seed S)`:
//! the empirical least UBST over a box of initial states, optionally under
//! every member of a disturbance family, with every run's row streamed to
//! `--out DIR/sweep.csv` and the summary (every failure's reason included)
//! in `DIR/sweep.json`.

mod args;
mod rows;
mod scenarios;

pub use args::{box_bounds, seed, whole_number, FamilyArgs, SweepArgs};

use crate::config::{self, RunSetup};
use crate::output_files::OutputFiles;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use ptc_sim::dynamic::{self, SweepOutput};
use ptc_sim::sweep::{FailureKind, SweepSettings};
use rows::{summary_json, write_failures, write_rows, Summary, Writers};
use scenarios::{disturbances, scenarios, states};
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::time::Instant;

/// How many states a streamed sweep runs at a time (its rows are then
/// written and dropped): memory stays bounded whatever the state count.
const STREAM_CHUNK: usize = 8192;

/// How many failure messages `ptc sweep` prints (it counts every failure).
const SHOWN_FAILURES: usize = 3;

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
