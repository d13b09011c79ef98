//! `ptc simulate` with a `[plant]` or a `[reference]`: the run through the
//! plant layer, written as the plant's state `x`, input `u`, chain input `v`
//! and tracking error (CSV, JSON, PNG/SVG).

use crate::common::fmt_opt;
use crate::config::{Config, CsvRows, RunSetup};
use crate::output_files::OutputFiles;
use crate::plant_figure::{figure, labels};
use ptc_sim::dynamic::{self, PlantOutput, PlantSamples};
use serde_json::json;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The CSV of `s`: `t`, the states, the inputs, `v` and the error.
pub fn csv(s: &PlantSamples) -> String {
    let mut out = String::from("t");
    for i in 1..=s.n {
        let _ = write!(out, ",x{i}");
    }
    for j in 1..=s.m {
        if s.m == 1 {
            out.push_str(",u");
        } else {
            let _ = write!(out, ",u{j}");
        }
    }
    for j in 1..=s.m {
        if s.m == 1 {
            out.push_str(",v");
        } else {
            let _ = write!(out, ",v{j}");
        }
    }
    for i in 1..=s.n {
        let _ = write!(out, ",error{i}");
    }
    out.push('\n');
    let rows =
        s.t.iter()
            .zip(s.x.chunks_exact(s.n.max(1)))
            .zip(s.u.chunks_exact(s.m.max(1)))
            .zip(s.v.chunks_exact(s.m.max(1)))
            .zip(s.error.chunks_exact(s.n.max(1)));
    for ((((t, x), u), v), e) in rows {
        let _ = write!(out, "{t:e}");
        for a in x.iter().chain(u).chain(v).chain(e) {
            let _ = write!(out, ",{a:e}");
        }
        out.push('\n');
    }
    out
}

/// The samples to write: the grid if asked for and recorded, else the steps.
fn rows(run: &PlantOutput, rows: CsvRows) -> &PlantSamples {
    match (&run.grid, rows) {
        (Some(g), CsvRows::Grid) if !g.is_empty() => g,
        _ => &run.steps,
    }
}

/// `ptc simulate` of a config with a plant or a reference.
pub fn run(
    cfg: &Config,
    setup: &RunSetup,
    config_path: &Path,
    out: &Path,
    stem: &str,
) -> Result<(), String> {
    let x0 = cfg
        .x0
        .as_ref()
        .ok_or("x0 is required: the plant's initial state")?;
    let start = Instant::now();
    let run = dynamic::simulate_plant(
        setup.ctrl.as_ref(),
        &setup.plant,
        &setup.reference,
        &setup.dist,
        x0,
        &setup.opts,
        &setup.mode,
    )
    .map_err(|e| format!("simulation failed: {e}"))?;
    let wall_s = start.elapsed().as_secs_f64();
    let info = setup.ctrl.info();
    crate::common::make_dir(out)?;
    let mut staged = OutputFiles::new(out);
    if cfg.output.csv {
        staged.stage_text(stem, "csv", &csv(rows(&run, cfg.output.csv_rows)))?;
    }
    let mut eps = setup.opts.settle_eps.clone();
    for e in [1e-3, 1e-6] {
        if !eps.contains(&e) {
            eps.push(e);
        }
    }
    let settling: serde_json::Map<String, serde_json::Value> = eps
        .iter()
        .map(|e| (format!("{e:e}"), json!(run.settling_time(*e))))
        .collect();
    let (state_labels, input_labels) = labels(run.plant, run.steps.n, run.steps.m);
    if cfg.output.json {
        let j = json!({
            "config": config_path.display().to_string(),
            "plant": run.plant,
            "n": cfg.n,
            "x0": x0,
            "states": state_labels,
            "inputs": input_labels,
            "t_settle": settling,
            "t_settle_measures": "first t after which |x - x_r|_inf <= eps at every later sample",
            "ubst": info.ubst,
            "eta": info.eta,
            "tc_end": info.tc_end,
            "max_abs_u": run.max_abs_u,
            "x_end": run.x_end,
            "stats": { "rhs_evals": run.rhs_evals, "wall_time_s": wall_s },
            "notes": run.notes,
        });
        let text = serde_json::to_string_pretty(&j).map_err(|e| e.to_string())?;
        staged.stage_text(stem, "json", &text)?;
    }
    if cfg.output.png || cfg.output.svg {
        let title = cfg.title.clone().unwrap_or_else(|| stem.to_string());
        let vline = info.tc_end.map(|t| (t, format!("t0 + Tc = {t}")));
        let fig = figure(
            rows(&run, CsvRows::Grid),
            run.plant,
            &title,
            (cfg.sim.t_start, cfg.sim.t_end),
            vline,
        );
        if cfg.output.png {
            staged.stage(stem, "png", |p| ptc_cli::plot::write_png(&fig, p))?;
        }
        if cfg.output.svg {
            staged.stage(stem, "svg", |p| ptc_cli::plot::write_svg(&fig, p))?;
        }
    }
    let files = staged.commit()?;
    println!("plant     = {}", run.plant);
    for e in &eps {
        println!(
            "t_settle({e:e}) = {} s (|x - x_r|_inf, staying)",
            fmt_opt(run.settling_time(*e))
        );
    }
    if let Some(b) = info.ubst {
        println!("bound     = {b} s");
    }
    println!("max |u|   = {:.6e}", run.max_abs_u);
    println!("rhs evals = {}, {:.2} ms", run.rhs_evals, wall_s * 1e3);
    for n in &run.notes {
        println!("note: {n}");
    }
    for f in &files {
        println!("wrote {f}");
    }
    Ok(())
}
