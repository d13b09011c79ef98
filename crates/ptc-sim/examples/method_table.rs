//! Work of each integration method on the paper's examples at rtol 1e-10,
//! atol 1e-12 (the settings): right-hand-side evaluations (those
//! spent on finite-difference Jacobians shown apart), Jacobians, steps, and
//! the settling times to 1e-3 and 1e-6 relative to the `auto` run.
//!
//! Run: `cargo run -p ptc-sim --release --example method_table [METHOD …]`
//! (default: all methods; `auto` alone for a callgrind run).
#![allow(clippy::print_stdout)]

use nalgebra::SVector;
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0};
use ptc_core::SwitchingController;
use ptc_sim::closed_loop::{simulate, SimOptions};
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance};
use ptc_sim::ode::Method;

/// One run's `(t_settle(1e-3), t_settle(1e-6))` and its line of the table.
fn row<C, D, const N: usize>(
    what: &str,
    ctrl: &C,
    dist: &D,
    x0: [f64; N],
    t_end: f64,
    method: Method,
    reference: Option<(f64, f64)>,
) -> Result<(f64, f64), Box<dyn std::error::Error>>
where
    C: SwitchingController<f64, N>,
    D: Disturbance,
{
    let opts = SimOptions {
        method,
        rtol: 1e-10,
        atol: 1e-12,
        settle_eps: vec![1e-3, 1e-6],
        record_steps: false,
        ..SimOptions::new(0.0, t_end)
    };
    let r = simulate(ctrl, dist, SVector::from(x0), &opts)?;
    let s = r.stats.ode;
    let t3 = r.settling_time(1e-3).unwrap_or(f64::NAN);
    let t6 = r.settling_time(1e-6).unwrap_or(f64::NAN);
    let (r3, r6) = reference.map_or((0.0, 0.0), |(a, b)| {
        ((t3 - a).abs() / a.abs(), (t6 - b).abs() / b.abs())
    });
    println!(
        "| {what} | {:?} | {} | {} | {} | {} | {} | {} | {} | {r3:.1e} | {r6:.1e} |",
        x0,
        method.name(),
        s.rhs_evals,
        s.jacobian_rhs_evals,
        s.jacobian_evals,
        s.accepted,
        s.rejected,
        s.stiff_switches,
    );
    Ok((t3, t6))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let methods: Vec<Method> = if args.is_empty() {
        Method::ALL.to_vec()
    } else {
        args.iter()
            .map(|a| a.parse::<Method>())
            .collect::<Result<_, _>>()?
    };
    println!("| example | x0 | method | rhs evals | of them Jacobian | Jacobians | accepted | rejected | stiffness switches | rel. diff t(1e-3) | rel. diff t(1e-6) |");
    println!("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let zero = BuiltinDisturbance::Zero;
    let sine = BuiltinDisturbance::Sine {
        amplitude: 1.0,
        period: 5.0,
        phase: 0.0,
    };
    macro_rules! table {
        ($what:expr, $ctrl:expr, $dist:expr, $x0s:expr, $t_end:expr) => {
            for x0 in $x0s {
                let mut reference = None;
                for &m in &methods {
                    let t = row($what, $ctrl, $dist, x0, $t_end, m, reference)?;
                    reference = reference.or(Some(t));
                }
            }
        };
    }
    let lin = examples::linear::<f64>()?;
    table!("Ex:Linear to 15", &lin, &zero, LINEAR_X0, 15.0);
    table!("Ex:Linear to 9.999", &lin, &zero, LINEAR_X0, 9.999);
    let basin = examples::basin::<f64>()?;
    table!("Ex:Basin1 to 65", &basin, &zero, BASIN_X0, 65.0);
    let basin_a = examples::basin_autonomous::<f64>()?;
    table!(
        "Ex:Basin1 autonomous to 65",
        &basin_a,
        &zero,
        BASIN_X0,
        65.0
    );
    let pol = examples::polyakov::<f64>()?;
    table!("Ex:Polyakov to 12", &pol, &sine, POLYAKOV_X0, 12.0);
    let pol_a = examples::polyakov_autonomous::<f64>()?;
    table!(
        "Ex:Polyakov autonomous to 12",
        &pol_a,
        &sine,
        POLYAKOV_X0,
        12.0
    );
    Ok(())
}
