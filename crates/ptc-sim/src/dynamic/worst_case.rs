//! [`worst_case`]: a global search for the initial state (and disturbance
//! family member) that a controller takes longest to settle from.
//!
//! Three stages of the run budget: a warm start (the box's corners, when
//! there are at most a tenth of the budget of them, and a seeded uniform
//! sample), differential evolution (DE/rand/1/bin, `F = 0.7`, `CR = 0.9`)
//! seeded with the warm start's worst points, and a compass search from the
//! best point (each round tries `±step` along every axis, clamped to the
//! box, and moves to the best improvement or halves the step: it reaches an
//! optimum on the boundary, which the evolution approaches slowly). Every
//! generation and round is one parallel batch ([`run_cases`]).

use super::cases::run_cases;
use super::controller::DynController;
use super::mode::SimMode;
use crate::closed_loop::SimOptions;
use crate::disturbance::{uniform_pm1, BuiltinDisturbance, Disturbance, DisturbanceFamily};

/// What [`worst_case`] searches, and how long.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchSpec {
    /// The box of initial states: lower bounds.
    pub lo: Vec<f64>,
    /// Upper bounds (`lo[i] <= hi[i]`, finite).
    pub hi: Vec<f64>,
    /// A disturbance family whose members are searched too (`None`: the
    /// zero disturbance).
    pub family: Option<DisturbanceFamily>,
    /// The number of runs, at least twice the population.
    pub budget: usize,
    /// The seed of every random choice.
    pub seed: u64,
    /// The settling threshold `eps`.
    pub eps: f64,
    /// Worker threads (all cores if `None`).
    pub threads: Option<usize>,
}

/// The worst case found.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstCase {
    /// The largest settling time found (`None`: the worst case did not
    /// settle within the run, or its run failed).
    pub settling_time: Option<f64>,
    /// The initial state giving it.
    pub x0: Vec<f64>,
    /// The family member giving it (`None` without a family).
    pub disturbance: Option<BuiltinDisturbance>,
    /// Runs used (at most the budget).
    pub evaluations: usize,
    /// The worst settling time of the warm start (`None` as above).
    pub random_best: Option<f64>,
}

/// The fraction of the budget spent on the warm start, and on the compass
/// search.
const WARM: f64 = 0.25;
const POLISH: f64 = 0.25;
/// DE's differential weight and crossover rate.
const F: f64 = 0.7;
const CR: f64 = 0.9;

/// A counter-based uniform stream in `[0, 1)` from the seed.
struct Stream {
    seed: u64,
    next: i64,
}

impl Stream {
    fn uniform(&mut self) -> f64 {
        self.next = self.next.wrapping_add(1);
        0.5 * (uniform_pm1(self.seed, self.next) + 1.0)
    }
    fn below(&mut self, k: usize) -> usize {
        ((self.uniform() * k as f64) as usize).min(k.saturating_sub(1))
    }
}

/// Searches `spec`'s box (and family) for the largest settling time of
/// `ctrl` at `spec.eps` with the run options `opts` (its span and
/// tolerances; `settle_eps` is replaced by `[eps]`) and simulator `mode`.
/// A run that does not settle (or fails) counts as worse than any that
/// does. The message of an error names the bad parameter.
pub fn worst_case(
    ctrl: &dyn DynController,
    spec: &SearchSpec,
    opts: &SimOptions,
    mode: &SimMode,
) -> Result<WorstCase, String> {
    let n = ctrl.n();
    if spec.lo.len() != n || spec.hi.len() != n {
        return Err(format!(
            "the box must have {n} lower and upper bounds (n = {n})"
        ));
    }
    if spec
        .lo
        .iter()
        .zip(&spec.hi)
        .any(|(a, b)| !(a.is_finite() && b.is_finite() && a <= b))
    {
        return Err("the box must have finite bounds with lo <= hi".into());
    }
    if let Some(f) = &spec.family {
        f.validate()?;
    }
    let d = spec.family.map_or(0, |f| f.dimension());
    let dim = n + d;
    let pop = (spec.budget / 20).clamp(5, 15) * dim;
    if spec.budget < 2 * pop {
        return Err(format!(
            "budget = {}: too small for a search in {dim} dimensions (>= {})",
            spec.budget,
            2 * pop
        ));
    }
    let mut opts = opts.clone();
    opts.settle_eps = vec![spec.eps];
    let penalty = 2.0 * (opts.t_end - opts.t_start).abs().max(1.0);
    let bottom: Vec<f64> = spec.lo.iter().copied().chain((0..d).map(|_| 0.0)).collect();
    let top: Vec<f64> = spec.hi.iter().copied().chain((0..d).map(|_| 1.0)).collect();
    let used = std::cell::Cell::new(0usize);
    let evaluate = |points: &[Vec<f64>]| -> Result<Vec<f64>, String> {
        let x0s: Vec<f64> = points
            .iter()
            .flat_map(|p| p.iter().take(n).copied())
            .collect();
        let dists: Vec<BuiltinDisturbance> = match &spec.family {
            Some(f) => points
                .iter()
                .map(|p| f.from_unit(p.get(n..).unwrap_or(&[])))
                .collect(),
            None => Vec::new(),
        };
        let refs: Vec<&dyn Disturbance> = dists.iter().map(|x| x as &dyn Disturbance).collect();
        let cols = run_cases(ctrl, &refs, &x0s, &opts, mode, spec.threads)?;
        used.set(used.get() + points.len());
        Ok(cols
            .settle_at
            .first()
            .map(|c| {
                c.iter()
                    .map(|t| if t.is_nan() { penalty } else { *t })
                    .collect()
            })
            .unwrap_or_default())
    };
    let mut rng = Stream {
        seed: spec.seed,
        next: 0,
    };
    let lerp = |k: usize, u: f64| {
        let (a, b) = (
            bottom.get(k).copied().unwrap_or(0.0),
            top.get(k).copied().unwrap_or(0.0),
        );
        a + u * (b - a)
    };
    // 1. The warm start: the corners first (if few), then uniform points.
    let n_warm = pop.max((WARM * spec.budget as f64) as usize);
    let corners = if n < usize::BITS as usize && (1usize << n) <= spec.budget / 10 {
        1usize << n
    } else {
        0
    };
    let warm: Vec<Vec<f64>> = (0..n_warm)
        .map(|j| {
            (0..dim)
                .map(|k| {
                    let u = rng.uniform();
                    if j < corners && k < n {
                        lerp(k, ((j >> k) & 1) as f64)
                    } else {
                        lerp(k, u)
                    }
                })
                .collect()
        })
        .collect();
    let warm_t = evaluate(&warm)?;
    let mut order: Vec<usize> = (0..warm.len()).collect();
    order.sort_by(|&a, &b| {
        let (ta, tb) = (
            warm_t.get(a).copied().unwrap_or(0.0),
            warm_t.get(b).copied().unwrap_or(0.0),
        );
        tb.total_cmp(&ta)
    });
    let random_best = warm_t.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut popn: Vec<Vec<f64>> = order
        .iter()
        .take(pop)
        .filter_map(|&i| warm.get(i).cloned())
        .collect();
    let mut fit: Vec<f64> = order
        .iter()
        .take(pop)
        .filter_map(|&i| warm_t.get(i).copied())
        .collect();
    // 2. Differential evolution.
    let n_polish = (POLISH * spec.budget as f64) as usize;
    while used.get() + pop + n_polish <= spec.budget {
        let trials: Vec<Vec<f64>> = (0..pop)
            .map(|i| {
                let (mut a, mut b, mut c) = (i, i, i);
                while a == i {
                    a = rng.below(pop);
                }
                while b == i || b == a {
                    b = rng.below(pop);
                }
                while c == i || c == a || c == b {
                    c = rng.below(pop);
                }
                let forced = rng.below(dim);
                let at =
                    |p: usize, k: usize| popn.get(p).and_then(|v| v.get(k)).copied().unwrap_or(0.0);
                (0..dim)
                    .map(|k| {
                        let lo = bottom.get(k).copied().unwrap_or(0.0);
                        let hi = top.get(k).copied().unwrap_or(0.0);
                        if k == forced || rng.uniform() < CR {
                            let v = at(a, k) + F * (at(b, k) - at(c, k));
                            if (lo..=hi).contains(&v) {
                                v
                            } else {
                                lerp(k, rng.uniform())
                            }
                        } else {
                            at(i, k)
                        }
                    })
                    .collect()
            })
            .collect();
        let tried = evaluate(&trials)?;
        for ((p, f), (t, v)) in popn
            .iter_mut()
            .zip(fit.iter_mut())
            .zip(trials.into_iter().zip(tried))
        {
            if v >= *f {
                *p = t;
                *f = v;
            }
        }
    }
    let (mut best, mut best_t) =
        popn.iter()
            .zip(&fit)
            .fold((Vec::new(), f64::NEG_INFINITY), |(bp, bt), (p, f)| {
                if *f > bt {
                    (p.clone(), *f)
                } else {
                    (bp, bt)
                }
            });
    // 3. The compass search, clamped to the box.
    let mut step: Vec<f64> = bottom
        .iter()
        .zip(&top)
        .map(|(a, b)| 0.1 * (b - a))
        .collect();
    while used.get() + 2 * dim <= spec.budget
        && step
            .iter()
            .zip(bottom.iter().zip(&top))
            .any(|(s, (a, b))| *s > 1e-9 * (b - a).max(1.0))
    {
        let trials: Vec<Vec<f64>> = (0..2 * dim)
            .map(|j| {
                let mut p = best.clone();
                let k = j / 2;
                if let (Some(v), Some(s), Some(lo), Some(hi)) =
                    (p.get_mut(k), step.get(k), bottom.get(k), top.get(k))
                {
                    *v = if j % 2 == 0 { *v + s } else { *v - s }.clamp(*lo, *hi);
                }
                p
            })
            .collect();
        let tried = evaluate(&trials)?;
        let (k, v) = tried
            .iter()
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |(bk, bv), (k, v)| {
                if *v > bv {
                    (k, *v)
                } else {
                    (bk, bv)
                }
            });
        if v > best_t {
            best_t = v;
            best = trials.get(k).cloned().unwrap_or(best);
        } else {
            step.iter_mut().for_each(|s| *s /= 2.0);
        }
    }
    let settled = |t: f64| (t < penalty).then_some(t);
    Ok(WorstCase {
        settling_time: settled(best_t),
        x0: best.iter().take(n).copied().collect(),
        disturbance: spec
            .family
            .map(|f| f.from_unit(best.get(n..).unwrap_or(&[]))),
        evaluations: used.get(),
        random_best: settled(random_best),
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::dynamic::{simulate, sweep, Erased};
    use ptc_core::examples;

    #[test]
    fn the_search_beats_a_random_sweep_of_its_budget_and_its_case_replays() {
        // Ex:Linear (Tc = 10): quick runs, for a debug-build test.
        let ctrl = Erased::<_, 3>::new(examples::linear::<f64>().unwrap());
        let opts = SimOptions {
            rtol: 1e-8,
            atol: 1e-10,
            ..SimOptions::new(0.0, 11.0)
        };
        let spec = SearchSpec {
            lo: vec![-5.0; 3],
            hi: vec![5.0; 3],
            family: None,
            budget: 200,
            seed: 1,
            eps: 1e-6,
            threads: None,
        };
        let w = worst_case(&ctrl, &spec, &opts, &SimMode::Continuous).unwrap();
        assert!(w.evaluations <= 200);
        let x0s = crate::dynamic::random_box(&spec.lo, &spec.hi, 200, 9).unwrap();
        let dist = BuiltinDisturbance::Zero;
        let rnd = sweep(
            &ctrl,
            &dist,
            &x0s,
            &opts,
            &SimMode::Continuous,
            crate::sweep::SweepSettings::new(1e-6),
        )
        .unwrap();
        let t = w.settling_time.unwrap();
        assert!(t >= rnd.max_settle.unwrap(), "{t} vs {:?}", rnd.max_settle);
        assert!(t >= w.random_best.unwrap() && t < 10.0);
        let mut single = opts.clone();
        single.settle_eps = vec![1e-6];
        single.record_steps = false;
        let again = simulate(&ctrl, &dist, &w.x0, &single, &SimMode::Continuous).unwrap();
        assert_eq!(again.settling_time(1e-6), Some(t));
        let bad = SearchSpec {
            budget: 10,
            ..spec.clone()
        };
        assert!(worst_case(&ctrl, &bad, &opts, &SimMode::Continuous)
            .is_err_and(|m| m.contains("budget")));
        let bad = SearchSpec {
            lo: vec![1.0; 3],
            hi: vec![0.0; 3],
            ..spec
        };
        assert!(worst_case(&ctrl, &bad, &opts, &SimMode::Continuous).is_err());
    }
}
