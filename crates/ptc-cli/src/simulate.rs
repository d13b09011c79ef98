//! `ptc simulate CONFIG.toml [--out DIR]`: one closed-loop run from a config;
//! writes CSV, JSON and PNG/SVG into the output directory.

use crate::common::{fmt_opt, make_dir, run_panels};
use crate::config::{self, CsvRows, RunSetup};
use crate::output_files::{check_stem, OutputFiles};
use crate::timed_run::TimedRun;
use ptc_cli::plot::Figure;
use ptc_sim::closed_loop::Divergence;
use ptc_sim::dynamic::{self, ControllerInfo, RunOutput};
use serde_json::json;
use std::fmt::Write as _;
use std::path::Path;

fn csv(run: &RunOutput, rows: CsvRows) -> String {
    let mut s = String::from("t");
    for i in 1..=run.n {
        let _ = write!(s, ",x{i}");
    }
    s.push_str(",u,kappa,tau,phase,mode\n");
    let tr = match (&run.grid, rows) {
        (Some(g), CsvRows::Grid) if !g.is_empty() => g,
        _ => &run.steps,
    };
    for i in 0..tr.len() {
        let (Some(t), Some(x), Some(u), Some(kappa), Some(tau), Some(phase), Some(mode)) = (
            tr.t.get(i),
            tr.state(i),
            tr.u.get(i),
            tr.kappa.get(i),
            tr.tau.get(i),
            tr.phase.get(i),
            tr.mode.get(i),
        ) else {
            continue;
        };
        let _ = write!(s, "{t:e}");
        for v in x {
            let _ = write!(s, ",{v:e}");
        }
        let _ = writeln!(s, ",{u:e},{kappa:e},{tau:e},{phase},{mode}");
    }
    s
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
pub fn run(config_path: &Path, out: &Path) -> Result<(), String> {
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
    let timed = TimedRun::time(|| {
        dynamic::simulate(
            setup.ctrl.as_ref(),
            &setup.dist,
            x0,
            &setup.opts,
            &setup.mode,
        )
    })
    .map_err(|e| format!("simulation failed: {e}"))?;
    let run = &timed.output;
    let ControllerInfo { tc_end, ubst, eta } = setup.ctrl.info();
    make_dir(out)?;
    // Every file is staged, then all are renamed into place (or none).
    let mut staged = OutputFiles::new(out);
    if cfg.output.csv {
        staged.stage_text(&stem, "csv", &csv(run, cfg.output.csv_rows))?;
    }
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
