//! `ptc simulate CONFIG.toml [--out DIR]`: one closed-loop run from a config;
//! writes CSV, JSON and PNG/SVG into the output directory.

use crate::common::{fmt_opt, make_dir, run_panels};
use crate::config::{self, CsvRows, RunSetup};
use crate::output_files::{check_stem, OutputFiles};
use crate::timed_run::TimedRun;
use ptc_cli::plot::Figure;
use ptc_sim::closed_loop::{Divergence, Row, RowSink, SimOptions, Streamed};
use ptc_sim::dynamic::{
    self, parse_bytes, ControllerInfo, MemoryEstimate, SimMode, DEFAULT_MAX_MEMORY,
};
use ptc_sim::ode::CancelToken;
use serde_json::json;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// How many rows of the streamed trajectory the run keeps for the figure
/// (the CSV has every row): a figure is a few thousand pixels wide.
const FIGURE_ROWS: usize = 100_000;

/// The CSV's header: `t,x1..xn,u,kappa,tau,phase,mode`.
fn csv_header(n: usize) -> String {
    let mut s = String::from("t");
    for i in 1..=n {
        let _ = write!(s, ",x{i}");
    }
    s.push_str(",u,kappa,tau,phase,mode\n");
    s
}

/// One CSV row.
fn write_row(w: &mut impl Write, r: &Row<'_>) -> std::io::Result<()> {
    write!(w, "{:e}", r.t)?;
    for v in r.x {
        write!(w, ",{v:e}")?;
    }
    writeln!(
        w,
        ",{:e},{:e},{:e},{},{}",
        r.u, r.kappa, r.tau, r.phase, r.mode
    )
}

/// The CSV being written as the run records its rows, and the first write
/// error (after which the run is cancelled and nothing more is written).
struct CsvStream {
    w: BufWriter<File>,
    err: Option<std::io::Error>,
}

/// The trajectory the CSV holds: the grid if asked for and there is one
/// (continuous mode), else the steps (samples).
fn csv_trajectory(rows: CsvRows, opts: &SimOptions, mode: &SimMode) -> Streamed {
    match (rows, mode, opts.grid_dt) {
        (CsvRows::Grid, SimMode::Continuous, Some(_)) => Streamed::Grid,
        _ => Streamed::Steps,
    }
}

/// The memory limit: `--max-memory`, else `[output] max_memory`, else
/// [`DEFAULT_MAX_MEMORY`].
pub fn memory_limit(flag: Option<&str>, config: Option<u64>) -> Result<u64, String> {
    match flag {
        Some(text) => parse_bytes(text).map_err(|e| format!("--max-memory {e}")),
        None => Ok(config.unwrap_or(DEFAULT_MAX_MEMORY)),
    }
}

/// Runs the simulation with its `which` trajectory streamed to the CSV at
/// `path` (header first): `Ok` with the run or why it failed, `Err` with
/// a write error (which also cancels the run).
fn run_streamed(
    path: &Path,
    which: Streamed,
    n: usize,
    setup: &RunSetup,
    x0: &[f64],
) -> Result<Result<TimedRun, String>, String> {
    let file = File::create(path).map_err(|e| e.to_string())?;
    let mut w = BufWriter::new(file);
    w.write_all(csv_header(n).as_bytes())
        .map_err(|e| e.to_string())?;
    let stream = Arc::new(Mutex::new(CsvStream { w, err: None }));
    let mut opts = setup.opts.clone();
    let cancel = opts.cancel.get_or_insert_with(CancelToken::new).clone();
    let sink_stream = Arc::clone(&stream);
    opts.stream = Some(RowSink::new(which, FIGURE_ROWS, move |row| {
        let mut s = sink_stream.lock().unwrap_or_else(|p| p.into_inner());
        if s.err.is_none() {
            if let Err(e) = write_row(&mut s.w, row) {
                s.err = Some(e);
                cancel.cancel();
            }
        }
    }));
    let timed = TimedRun::time(|| {
        dynamic::simulate(setup.ctrl.as_ref(), &setup.dist, x0, &opts, &setup.mode)
    });
    drop(opts);
    let mut s = stream.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(e) = s.err.take() {
        return Err(e.to_string());
    }
    s.w.flush().map_err(|e| e.to_string())?;
    Ok(timed.map_err(|e| format!("simulation failed: {e}")))
}

/// The JSON record of a divergence (components 1-based, as in the CSV).
fn divergence_json(d: &Divergence) -> serde_json::Value {
    // JSON has no inf/NaN: non-finite components are written as strings.
    let x: Vec<serde_json::Value> =
        d.x.iter()
            .map(|v| match serde_json::Number::from_f64(*v) {
                Some(n) => serde_json::Value::Number(n),
                None => json!(v.to_string()),
            })
            .collect();
    json!({
        "t": d.t,
        "reason": d.reason.name(),
        "component": d.component().map(|i| i + 1),
        "x": x,
        "u": d.u,
        "bound": d.bound,
        "kappa": d.kappa,
        "max_kappa": d.max_kappa,
        "h": d.h,
        "min_norm": d.min_norm,
        "t_min": d.t_min,
        "message": d.to_string(),
    })
}

/// `ptc simulate CONFIG --out DIR`.
pub fn run(config_path: &Path, out: &Path, max_memory: Option<&str>) -> Result<(), String> {
    let cfg = config::load(config_path)?;
    let setup = RunSetup::from_config(&cfg)?;
    let stem = cfg.output.name.clone().unwrap_or_else(|| {
        config_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "run".into())
    });
    check_stem(&stem).map_err(|e| format!("[output] name: {e}"))?;
    if setup.uses_plant() {
        return crate::plant_run::run(&cfg, &setup, config_path, out, &stem);
    }
    let x0 = cfg
        .x0
        .as_ref()
        .ok_or("x0 is required: a list of n initial values")?;
    if x0.len() != cfg.n {
        return Err(format!(
            "x0 has {} values but the plant order is n = {}",
            x0.len(),
            cfg.n
        ));
    }
    let limit = memory_limit(max_memory, cfg.output.max_memory)?;
    let which = csv_trajectory(cfg.output.csv_rows, &setup.opts, &setup.mode);
    let estimate = MemoryEstimate::run(cfg.n, &setup.opts, &setup.mode);
    let estimate = match (cfg.output.csv, which) {
        (false, _) => estimate,
        (true, Streamed::Grid) => estimate.streaming_grid(FIGURE_ROWS as u64),
        (true, Streamed::Steps) => estimate.streaming_steps(FIGURE_ROWS as u64),
    };
    estimate
        .check(limit)
        .map_err(|e| format!("{e}, or set [output] max_memory or --max-memory"))?;
    make_dir(out)?;
    // Every file is staged, then all are renamed into place (or none); the
    // CSV is written row by row as the run records them.
    let mut staged = OutputFiles::new(out);
    let timed = if cfg.output.csv {
        let mut result = None;
        staged.stage(&stem, "csv", |p| {
            result = Some(run_streamed(p, which, cfg.n, &setup, x0)?);
            Ok(())
        })?;
        result.ok_or("the CSV was not written")??
    } else {
        TimedRun::time(|| {
            dynamic::simulate(
                setup.ctrl.as_ref(),
                &setup.dist,
                x0,
                &setup.opts,
                &setup.mode,
            )
        })
        .map_err(|e| format!("simulation failed: {e}"))?
    };
    let run = &timed.output;
    let ControllerInfo { tc_end, ubst, eta } = setup.ctrl.info();
    let settling: serde_json::Map<String, serde_json::Value> = run
        .settling
        .iter()
        .map(|s| (format!("{:e}", s.eps), json!(s.t)))
        .collect();
    if cfg.output.json {
        let j = json!({
            "config": config_path.display().to_string(),
            "n": run.n,
            "x0": cfg.x0,
            "t_settle": settling,
            "ubst": ubst,
            "eta": eta,
            "tc_end": tc_end,
            "max_abs_u": run.max_abs_u,
            "max_kappa": run.max_kappa,
            "x_end": run.x_end,
            "stats": {
                "rhs_evals": run.stats.ode.rhs_evals,
                "accepted_steps": run.stats.ode.accepted,
                "rejected_steps": run.stats.ode.rejected,
                "control_evals": run.stats.control_evals,
                "mode_changes": run.stats.mode_changes,
                "samples": run.stats.samples,
                "wall_time_s": timed.wall_s,
            },
            "notes": run.notes,
            "divergence": run.divergence.as_ref().map(divergence_json),
        });
        let text = serde_json::to_string_pretty(&j).map_err(|e| e.to_string())?;
        staged.stage_text(&stem, "json", &text)?;
    }
    if cfg.output.png || cfg.output.svg {
        let mut title = cfg.title.clone().unwrap_or_else(|| stem.clone());
        if let Some(d) = &run.divergence {
            let _ = write!(title, " (diverged at t = {})", d.t);
        }
        let vline = tc_end.map(|t| (t, format!("t0 + Tc = {t}")));
        let panels = run_panels(run, &title, (cfg.sim.t_start, cfg.sim.t_end), vline);
        let fig = Figure {
            title: title.clone(),
            x_label: "t [s]".into(),
            rows: 2,
            cols: 1,
            panels: panels.to_vec(),
        };
        if cfg.output.png {
            staged.stage(&stem, "png", |p| ptc_cli::plot::write_png(&fig, p))?;
        }
        if cfg.output.svg {
            staged.stage(&stem, "svg", |p| ptc_cli::plot::write_svg(&fig, p))?;
        }
    }
    let files = staged.commit()?;
    for s in &run.settling {
        println!("t_settle({:e}) = {} s", s.eps, fmt_opt(s.t));
    }
    if let Some(b) = ubst {
        println!("bound     = {b} s");
    }
    println!("max |u|   = {:.6e}", run.max_abs_u);
    println!("max kappa = {:.6e}", run.max_kappa);
    println!(
        "rhs evals = {} ({} accepted, {} rejected steps), {:.2} ms",
        run.stats.ode.rhs_evals,
        run.stats.ode.accepted,
        run.stats.ode.rejected,
        timed.wall_s * 1e3
    );
    match &run.divergence {
        Some(d) => println!("outcome   = {d}"),
        None => println!("outcome   = ran to t_end = {}", cfg.sim.t_end),
    }
    // The divergence note is the outcome line above.
    let outcome = run.divergence.as_ref().map(|d| d.to_string());
    for n in run.notes.iter().filter(|n| Some(*n) != outcome.as_ref()) {
        println!("note: {n}");
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
