//! What a sweep runs: the initial states of the box and the scenarios (the
//! members of the disturbance family crossed with the modes asked for).

use super::args::{box_bounds, SweepArgs};
use ptc_sim::closed_loop::SampledOptions;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::dynamic::{BoxStates, SimMode};

/// The initial states of the box of order `n`, computed a block at a time.
pub(super) fn states(n: usize, a: &SweepArgs) -> Result<BoxStates, String> {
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
pub(super) fn disturbances(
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
pub(super) struct Scenario {
    pub(super) dist: BuiltinDisturbance,
    pub(super) mode: SimMode,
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
pub(super) fn scenarios(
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
pub(super) fn scenario_json(s: &Scenario) -> serde_json::Value {
    let sampling = s.mode.sampling();
    serde_json::json!({
        "disturbance": s.dist,
        "mode": s.mode.name(),
        "h": sampling.map(|m| m.h),
        "noise": sampling.and_then(|m| m.noise).map(|(a, _)| a),
        "u_sat": sampling.and_then(|m| m.u_sat),
    })
}
