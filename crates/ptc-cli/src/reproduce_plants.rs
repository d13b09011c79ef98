//! The worked examples on real plants (docs/examples.md), run by
//! `ptc reproduce` from the configs in `examples/config/` (embedded, so the
//! command and `ptc simulate` of a config run the same thing): each run's
//! figure, and `plants.json` / `plants.md` with its settling time against
//! `Tc`, `max |u|` and cost.

use crate::common::{fmt_opt, write_figure, write_file};
use crate::config::{Config, RunSetup};
use crate::plant_figure::figure;
use ptc_sim::dynamic::{self, PlantOutput};
use serde_json::{json, Value};
use std::path::Path;
use std::time::Instant;

/// The worked examples: (name, config text).
const EXAMPLES: [(&str, &str); 4] = [
    (
        "dc_motor_linear",
        include_str!("../../../examples/config/dc_motor_linear.toml"),
    ),
    (
        "dc_motor_basin",
        include_str!("../../../examples/config/dc_motor_basin.toml"),
    ),
    (
        "pendulum",
        include_str!("../../../examples/config/pendulum.toml"),
    ),
    (
        "two_link_arm",
        include_str!("../../../examples/config/two_link_arm.toml"),
    ),
];

/// The tracking-error threshold of the claim.
const EPS: f64 = 1e-6;

/// One worked example's run.
struct PlantEntry {
    name: &'static str,
    title: String,
    run: PlantOutput,
    tc_end: f64,
    t_end: f64,
    wall_s: f64,
    /// `max |u|` on the uniform grid (the figure's), next to the run's own
    /// maximum over every step (which includes the last steps before `Tc`).
    max_abs_u_grid: f64,
}

impl PlantEntry {
    /// The claim: the error is within [`EPS`] from before `Tc` (one grid
    /// interval of slack for laws that arrive at `Tc` itself) to the end.
    fn holds(&self) -> bool {
        let dt = self.t_end / 2000.0;
        self.run
            .settling_time(EPS)
            .is_some_and(|t| t <= self.tc_end + dt)
    }
}

fn run_one(name: &'static str, text: &str) -> Result<PlantEntry, String> {
    let cfg: Config = toml::from_str(text).map_err(|e| format!("{name}.toml: {e}"))?;
    let setup = RunSetup::from_config(&cfg).map_err(|e| format!("{name}.toml: {e}"))?;
    let x0 = cfg.x0.clone().ok_or(format!("{name}.toml: no x0"))?;
    let start = Instant::now();
    let run = dynamic::simulate_plant(
        setup.ctrl.as_ref(),
        &setup.plant,
        &setup.reference,
        &setup.dist,
        &x0,
        &setup.opts,
        &setup.mode,
    )
    .map_err(|e| format!("{name}: {e}"))?;
    let wall_s = start.elapsed().as_secs_f64();
    let tc_end = setup
        .ctrl
        .info()
        .tc_end
        .ok_or(format!("{name}: not a redesigned controller"))?;
    let max_abs_u_grid = run.grid.as_ref().unwrap_or(&run.steps).max_abs_u();
    Ok(PlantEntry {
        name,
        title: cfg.title.clone().unwrap_or_else(|| name.to_string()),
        run,
        tc_end,
        t_end: cfg.sim.t_end,
        wall_s,
        max_abs_u_grid,
    })
}

fn entry_json(e: &PlantEntry) -> Value {
    json!({
        "example": e.name,
        "plant": e.run.plant,
        "t_settle": { "1e-3": e.run.settling_time(1e-3), "1e-6": e.run.settling_time(1e-6) },
        "t_settle_measures": "first t after which |x - x_r|_inf <= eps at every later grid sample",
        "tc_end": e.tc_end,
        "max_abs_u": e.run.max_abs_u,
        "max_abs_u_grid": e.max_abs_u_grid,
        "rhs_evals": e.run.rhs_evals,
        "wall_time_s": e.wall_s,
        "claim": format!("|x - x_r|_inf <= {EPS:e} from t <= Tc on"),
        "claim_holds": e.holds(),
        "x_end": e.run.x_end,
        "notes": e.run.notes,
    })
}

fn summary_md(entries: &[PlantEntry]) -> String {
    let mut s = String::from(
        "# ptc reproduce: the worked examples on real plants (docs/examples.md)\n\n\
         Settling time: the first t after which |x - x_r|_inf <= eps at every later grid sample.\n\n\
         | example | plant | t_settle(1e-3) [s] | t_settle(1e-6) [s] | t0 + Tc [s] | max abs(u) grid | max abs(u) steps | RHS evals | wall [ms] | holds |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for e in entries {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {:.4e} | {:.4e} | {} | {:.1} | {} |\n",
            e.name,
            e.run.plant,
            fmt_opt(e.run.settling_time(1e-3)),
            fmt_opt(e.run.settling_time(1e-6)),
            e.tc_end,
            e.max_abs_u_grid,
            e.run.max_abs_u,
            e.run.rhs_evals,
            e.wall_s * 1e3,
            if e.holds() { "yes" } else { "**no**" },
        ));
    }
    s
}

/// Runs the worked examples and writes their figures and tables into `out`;
/// returns the files written and how many claims hold.
pub fn run(out: &Path) -> Result<(Vec<String>, usize, usize), String> {
    let entries = EXAMPLES
        .iter()
        .map(|(name, text)| run_one(name, text))
        .collect::<Result<Vec<_>, _>>()?;
    let json = json!({ "runs": entries.iter().map(entry_json).collect::<Vec<_>>() });
    let text = serde_json::to_string_pretty(&json).map_err(|e| format!("plants.json: {e}"))?;
    write_file(out, "plants", "json", &text)?;
    write_file(out, "plants", "md", &summary_md(&entries))?;
    let mut files = Vec::new();
    for e in &entries {
        let samples = e.run.grid.as_ref().unwrap_or(&e.run.steps);
        let vline = Some((e.tc_end, format!("t0 + Tc = {}", e.tc_end)));
        let fig = figure(samples, e.run.plant, &e.title, (0.0, e.t_end), vline);
        files.extend(write_figure(&fig, out, &format!("fig_{}", e.name))?);
    }
    for e in &entries {
        println!(
            "  {:<16} {:<13} t_settle(1e-6) = {:>10} s (Tc {})  max|u| = {:.3e} (grid {:.3e})  rhs = {:>6}  {:.1} ms  {}",
            e.name,
            e.run.plant,
            fmt_opt(e.run.settling_time(1e-6)),
            e.tc_end,
            e.run.max_abs_u,
            e.max_abs_u_grid,
            e.run.rhs_evals,
            e.wall_s * 1e3,
            if e.holds() { "ok" } else { "CLAIM FAILS" }
        );
    }
    let holds = entries.iter().filter(|e| e.holds()).count();
    Ok((files, holds, entries.len()))
}
