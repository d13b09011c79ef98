//! `ptc reproduce`: the paper's three examples (docs/method.md §6), then the
//! worked examples on real plants (`reproduce_plants`).

use crate::common::{fmt_opt, make_dir, run_panels, write_figure, write_file};
use crate::timed_run::TimedRun;
use ptc_cli::plot::Figure;
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0, T_BBF};
use ptc_sim::closed_loop::SimOptions;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::dynamic::{self, DynController, Erased, SimMode};
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

/// One run of the reproduction with its claim.
struct Entry {
    example: &'static str,
    controller: &'static str,
    x0: Vec<f64>,
    run: TimedRun,
    ubst: f64,
    claim: String,
    claim_holds: bool,
}

fn sim(
    ctrl: &dyn DynController,
    dist: &BuiltinDisturbance,
    x0: &[f64],
    opts: &SimOptions,
) -> Result<TimedRun, String> {
    TimedRun::time(|| dynamic::simulate(ctrl, dist, x0, opts, &SimMode::Continuous))
        .map_err(|e| format!("simulation from x0 = {x0:?} failed: {e}"))
}

fn opts(t_end: f64, cutoff: Option<f64>) -> SimOptions {
    SimOptions {
        grid_dt: Some(t_end / 2000.0),
        origin_cutoff: cutoff,
        ..SimOptions::new(0.0, t_end)
    }
}

fn err(e: ptc_core::Error) -> String {
    format!("building an example controller failed: {e}")
}

/// Runs every example; returns the entries in a fixed order.
fn run_all() -> Result<Vec<Entry>, String> {
    let mut out = Vec::new();
    let zero = BuiltinDisturbance::Zero;

    // Ex:Linear (redesigned only): settles exactly at Tc = 10.
    let lin = Erased::new(examples::linear::<f64>().map_err(err)?);
    let o = opts(12.0, None);
    for x0 in LINEAR_X0 {
        let run = sim(&lin, &zero, &x0, &o)?;
        let t6 = run.output.settling_time(1e-6);
        let holds = t6.is_some_and(|t| (t - 10.0).abs() <= 1e-4);
        out.push(Entry {
            example: "linear",
            controller: "redesigned",
            x0: x0.to_vec(),
            run,
            ubst: 10.0,
            claim: "settles at Tc = 10 (within 1e-4)".into(),
            claim_holds: holds,
        });
    }

    // Ex:Basin1: autonomous (rho = 1, bound 578.38) and redesigned (Tc = 65).
    let b_auto = Erased::new(examples::basin_autonomous::<f64>().map_err(err)?);
    let b_red = Erased::new(examples::basin::<f64>().map_err(err)?);
    let o = opts(70.0, Some(1e-12));
    for x0 in BASIN_X0 {
        let run = sim(&b_auto, &zero, &x0, &o)?;
        let holds = run.output.settling_time(1e-6).is_some_and(|t| t < 50.0);
        out.push(Entry {
            example: "basin",
            controller: "autonomous",
            x0: x0.to_vec(),
            run,
            ubst: T_BBF,
            claim: format!("settles before 50 (bound {T_BBF})"),
            claim_holds: holds,
        });
    }
    for x0 in BASIN_X0 {
        let run = sim(&b_red, &zero, &x0, &o)?;
        let holds = run.output.settling_time(1e-6).is_some_and(|t| t < 65.0);
        out.push(Entry {
            example: "basin",
            controller: "redesigned",
            x0: x0.to_vec(),
            run,
            ubst: 65.0,
            claim: "settles before 65".into(),
            claim_holds: holds,
        });
    }

    // Ex:Polyakov: delta(t) = sin(2 pi t / 5), both laws before 10.
    let p_auto = Erased::new(examples::polyakov_autonomous::<f64>().map_err(err)?);
    let p_red = Erased::new(examples::polyakov::<f64>().map_err(err)?);
    let dist = BuiltinDisturbance::Sine {
        amplitude: 1.0,
        period: 5.0,
        phase: 0.0,
    };
    let o = opts(12.0, None);
    for (controller, ctrl) in [
        ("autonomous", &p_auto as &dyn DynController),
        ("redesigned", &p_red as &dyn DynController),
    ] {
        for x0 in POLYAKOV_X0 {
            let run = sim(ctrl, &dist, &x0, &o)?;
            let holds = run.output.settling_time(1e-6).is_some_and(|t| t < 10.0);
            out.push(Entry {
                example: "polyakov",
                controller,
                x0: x0.to_vec(),
                run,
                ubst: 10.0,
                claim: "settles before 10 despite the disturbance".into(),
                claim_holds: holds,
            });
        }
    }
    Ok(out)
}

fn entry_json(e: &Entry) -> Value {
    json!({
        "example": e.example,
        "controller": e.controller,
        "x0": e.x0,
        "t_settle": { "1e-3": e.run.output.settling_time(1e-3), "1e-6": e.run.output.settling_time(1e-6) },
        "max_abs_u": e.run.output.max_abs_u,
        "max_kappa": e.run.output.max_kappa,
        "ubst": e.ubst,
        "rhs_evals": e.run.output.stats.ode.rhs_evals,
        "claim_holds": e.claim_holds,
        "claim": e.claim,
        "wall_time_s": e.run.wall_s,
        "accepted_steps": e.run.output.stats.ode.accepted,
        "rejected_steps": e.run.output.stats.ode.rejected,
        "x_end": e.run.output.x_end,
        "notes": e.run.output.notes,
    })
}

fn fmt_x0(x0: &[f64]) -> String {
    let parts: Vec<String> = x0
        .iter()
        .map(|v| {
            if v.fract() == 0.0 {
                format!("{v}")
            } else {
                format!("{v:.4}")
            }
        })
        .collect();
    format!("({})", parts.join(", "))
}

fn summary_md(entries: &[Entry]) -> String {
    let mut s = String::from(
        "# ptc reproduce: the paper's examples (Gómez-Gutiérrez 2020)\n\n\
         Settling time: first t with ||x(t)||_2 <= eps (located on the dense output).\n\n\
         | example | controller | x0 | t_settle(1e-3) [s] | t_settle(1e-6) [s] | max abs(u) | max kappa | UBST [s] | RHS evals | wall [ms] | claim | holds |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for e in entries {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {:.4e} | {:.4e} | {} | {} | {:.1} | {} | {} |\n",
            e.example,
            e.controller,
            fmt_x0(&e.x0),
            fmt_opt(e.run.output.settling_time(1e-3)),
            fmt_opt(e.run.output.settling_time(1e-6)),
            e.run.output.max_abs_u,
            e.run.output.max_kappa,
            e.ubst,
            e.run.output.stats.ode.rhs_evals,
            e.run.wall_s * 1e3,
            e.claim,
            if e.claim_holds { "yes" } else { "**no**" },
        ));
    }
    let all = entries.iter().all(|e| e.claim_holds);
    s.push_str(&format!(
        "\nAll claims hold: {}.\n\nNotes: Ex:Linear uses rtol 1e-10, atol 1e-12 (its gain is unbounded at Tc; \
         the phase ends at the expected step-size collapse just before Tc). Ex:Basin1 runs use the \
         converged-state cut-off 1e-12. Ex:Polyakov has delta(t) = sin(2 pi t/5) and, after Tc, the \
         autonomous Aldana-López law (zeta = L) as w_L; it is simulated as a Filippov system \
         (reaching, then sliding on sigma = 0).\n",
        if all { "yes" } else { "NO" }
    ));
    s
}

/// Builds the figure of one example: autonomous rows above redesigned rows,
/// one column per initial state.
fn example_figure(
    title: &str,
    entries: &[&Entry],
    t_end: f64,
    tc: f64,
    auto_line: Option<(f64, &str)>,
) -> Figure {
    let mut rows: Vec<Vec<[ptc_cli::plot::Panel; 2]>> = Vec::new();
    for controller in ["autonomous", "redesigned"] {
        let row: Vec<_> = entries
            .iter()
            .filter(|e| e.controller == controller)
            .map(|e| {
                let name = format!("{controller}, x0 = {}", fmt_x0(&e.x0));
                let line = if controller == "autonomous" {
                    auto_line.map(|(t, l)| (t, l.to_string()))
                } else {
                    Some((tc, format!("Tc = {tc}")))
                };
                run_panels(&e.run.output, &name, (0.0, t_end), line)
            })
            .collect();
        if !row.is_empty() {
            rows.push(row);
        }
    }
    let cols = rows.iter().map(|r| r.len()).max().unwrap_or(1);
    let mut panels = Vec::new();
    for row in &rows {
        for k in 0..2 {
            for p in row {
                if let Some(p) = p.get(k) {
                    panels.push(p.clone());
                }
            }
        }
    }
    Figure {
        title: title.into(),
        x_label: "t [s]".into(),
        rows: rows.len() * 2,
        cols,
        panels,
    }
}

/// `ptc reproduce --out DIR`.
pub fn run(out: &Path) -> Result<(), String> {
    make_dir(out)?;
    ptc_cli::plot::ensure_font()?;
    let t_all = Instant::now();
    let entries = run_all()?;
    let sim_time = t_all.elapsed().as_secs_f64();
    let json = json!({ "runs": entries.iter().map(entry_json).collect::<Vec<_>>() });
    let text = serde_json::to_string_pretty(&json).map_err(|e| format!("summary.json: {e}"))?;
    write_file(out, "summary", "json", &text)?;
    write_file(out, "summary", "md", &summary_md(&entries))?;
    let mut files = Vec::new();
    for (ex, title, t_end, tc, auto_line) in [
        (
            "linear",
            "Ex:Linear (Tc = 10, alpha = eta = 1): redesigned linear law",
            12.0,
            10.0,
            None,
        ),
        (
            "basin",
            "Ex:Basin1: autonomous Basin law (rho = 1, UBST 578.38) vs redesigned (Tc = 65)",
            70.0,
            65.0,
            Some((50.0, "t = 50 (claim)")),
        ),
        (
            "polyakov",
            "Ex:Polyakov, delta(t) = sin(2 pi t/5): autonomous Aldana-López (UBST 10) vs redesigned (Tc = 10)",
            12.0,
            10.0,
            Some((10.0, "UBST = 10")),
        ),
    ] {
        let es: Vec<&Entry> = entries.iter().filter(|e| e.example == ex).collect();
        let fig = example_figure(title, &es, t_end, tc, auto_line);
        files.extend(write_figure(&fig, out, &format!("fig_{ex}"))?);
    }
    let holds = entries.iter().filter(|e| e.claim_holds).count();
    println!(
        "{} runs in {:.2} s, {holds}/{} claims hold",
        entries.len(),
        sim_time,
        entries.len()
    );
    for e in &entries {
        println!(
            "  {:<8} {:<10} x0 = {:<28} t_settle(1e-6) = {:>12} s  max|u| = {:.3e}  rhs = {:>7}  {:.1} ms  {}",
            e.example,
            e.controller,
            fmt_x0(&e.x0),
            fmt_opt(e.run.output.settling_time(1e-6)),
            e.run.output.max_abs_u,
            e.run.output.stats.ode.rhs_evals,
            e.run.wall_s * 1e3,
            if e.claim_holds { "ok" } else { "CLAIM FAILS" }
        );
    }
    println!("worked examples on plants:");
    let (plant_files, plant_holds, plant_total) = crate::reproduce_plants::run(out)?;
    println!("  {plant_holds}/{plant_total} claims hold");
    files.extend(plant_files);
    println!("figures:");
    for f in &files {
        println!("  {f}");
    }
    println!("table:   {}", out.join("summary.md").display());
    println!("summary: {}", out.join("summary.json").display());
    println!("plants:  {}", out.join("plants.md").display());
    Ok(())
}
