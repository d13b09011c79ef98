//! The sampled-data simulator: what firmware does. The controller is
//! evaluated every `h` seconds on the (optionally noisy) measured state, the
//! control is held constant (zero-order hold, optionally saturated), and the
//! plant is integrated between samples — exactly (a polynomial in `h`) when
//! `δ ≡ 0`, by Dormand–Prince otherwise.
//!
//! It shows what sampling costs: a discontinuous law chatters with an
//! amplitude that grows like `h κ²` near `Tc` for the redesigned law, and the
//! state stalls at a precision floor set by `h` and the gain.

use super::options::SimOptions;
use super::plant::{chain, chain_zoh_step};
use super::result::{Mode, Settling, SimError, SimResult, SimStats, Trajectory};
use crate::disturbance::{uniform_pm1, Disturbance};
use crate::ode::{Control, Dopri5, Options, Outcome, Stats};
use nalgebra::SVector;
use ptc_core::Controller;

/// Why a sampled-data run was stopped as diverged (component indices are
/// 0-based: index `i` is the paper's `x_(i+1)`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DivergenceReason {
    /// The state component is ±inf or NaN.
    NonFiniteState(usize),
    /// `|x_i|` exceeded the bound ([`SimOptions::divergence_bound`]).
    BeyondBound(usize),
    /// The law's value overflowed: the controller returned its float-limit
    /// clamp `±f64::MAX` (or its NaN fallback). Held for one period it would
    /// move `x_n` by `|u| h`, beyond any bound.
    ControlOverflow,
}

/// Where, when and why a sampled-data run diverged. The run stops at `t`;
/// the samples up to the last one within the bound are recorded (settling
/// times reached before are kept: a sampled loop can get within `eps` and
/// then blow up).
#[derive(Debug, Clone, PartialEq)]
pub struct Divergence {
    /// The sample time at which the criterion held.
    pub t: f64,
    /// Which criterion.
    pub reason: DivergenceReason,
    /// The state at `t` (beyond the bound or non-finite; for
    /// [`DivergenceReason::ControlOverflow`], the last recorded state).
    pub x: Vec<f64>,
    /// The control held over the last period (for `ControlOverflow`, the
    /// overflowed control at `t`).
    pub u: f64,
    /// The bound `|x_i|` was checked against.
    pub bound: f64,
    /// The gain `κ` at the last recorded sample.
    pub kappa: f64,
    /// The sampling period `h`: `κ h` is the loop's sampled-data gain.
    pub h: f64,
    /// The smallest `‖x‖₂` over the recorded samples, and its time: where
    /// the state stopped converging and began to grow.
    pub min_norm: f64,
    /// The time of `min_norm`.
    pub t_min: f64,
}

/// The sampling, sensing and actuation of a sampled-data run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledOptions {
    /// The control period `h > 0`.
    pub h: f64,
    /// Uniform measurement noise `[−a, a]` on each component, seeded:
    /// `(a, seed)`.
    pub noise: Option<(f64, u64)>,
    /// Actuator saturation `|u| <= u_sat`.
    pub u_sat: Option<f64>,
}

impl SampledOptions {
    /// Sampling every `h` with no noise and no saturation.
    pub fn new(h: f64) -> Self {
        Self {
            h,
            noise: None,
            u_sat: None,
        }
    }

    /// Checks the options against the run's time span.
    pub fn validate(&self, span: f64) -> Result<(), String> {
        if !(self.h.is_finite() && self.h > 0.0) {
            return Err(format!(
                "sampling period h = {} must be finite and > 0",
                self.h
            ));
        }
        if span / self.h > 1e8 {
            return Err(format!(
                "sampling period h = {} gives more than 1e8 samples over {span}",
                self.h
            ));
        }
        if let Some((a, _)) = self.noise {
            if !(a.is_finite() && a >= 0.0) {
                return Err("noise amplitude must be finite and >= 0".into());
            }
        }
        if let Some(s) = self.u_sat {
            if !(s.is_finite() && s > 0.0) {
                return Err("u_sat must be finite and > 0".into());
            }
        }
        Ok(())
    }
}

/// Simulates the sampled-data loop over `[opts.t_start, opts.t_end]`.
/// Every sample is recorded (`steps`); settling times are the first sample
/// with `‖x‖₂ <= eps` (sample resolution). `rtol`/`atol` apply to the
/// integration between samples when `δ ≢ 0`.
pub fn simulate_sampled<C, D, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
    sampling: &SampledOptions,
) -> Result<SimResult<N>, SimError>
where
    C: Controller<f64, N> + ?Sized,
    D: Disturbance + ?Sized,
{
    opts.validate().map_err(SimError::InvalidInput)?;
    sampling
        .validate(opts.t_end - opts.t_start)
        .map_err(SimError::InvalidInput)?;
    if x0.iter().any(|v| !v.is_finite()) {
        return Err(SimError::InvalidInput("x0 must be finite".into()));
    }
    let h = sampling.h;
    let exact = dist.is_zero();
    let mut ode = if exact {
        None
    } else {
        Some(Dopri5::new(
            opts.t_start,
            x0,
            Options::<N>::new()
                .with_rtol(opts.rtol)
                .with_atol(opts.atol)
                .with_max_steps(opts.max_steps),
        )?)
    };
    let mut steps = Trajectory::default();
    let mut settling: Vec<Settling> = opts
        .settle_eps
        .iter()
        .map(|&eps| Settling { eps, t: None })
        .collect();
    let (mut max_abs_u, mut max_kappa) = (0.0f64, 0.0f64);
    let mut x = x0;
    let mut k: u64 = 0;
    let mut samples = 0usize;
    let mut saturated = 0usize;
    loop {
        let t = opts.t_start + h * k as f64;
        if t > opts.t_end + 1e-12 * h {
            break;
        }
        for s in settling.iter_mut() {
            if s.t.is_none() && x.norm() <= s.eps {
                s.t = Some(t);
            }
        }
        let mut measured = x;
        if let Some((a, seed)) = sampling.noise {
            for (i, m) in measured.iter_mut().enumerate() {
                let idx = (k as i64).wrapping_mul(N as i64).wrapping_add(i as i64);
                *m += a * uniform_pm1(seed, idx);
            }
        }
        let d = ctrl.diagnostics(t, &measured);
        let mut u = d.u;
        if let Some(s) = sampling.u_sat {
            if u.abs() > s {
                u = s.copysign(u);
                saturated += 1;
            }
        }
        samples += 1;
        max_abs_u = max_abs_u.max(u.abs());
        max_kappa = max_kappa.max(d.kappa);
        steps.push(t, x, u, d.kappa, d.tau, d.phase, Mode::Sampled);
        let t_next = opts.t_start + h * (k + 1) as f64;
        if t >= opts.t_end {
            break;
        }
        let t_next = t_next.min(opts.t_end);
        x = match ode.as_mut() {
            None => chain_zoh_step(&x, u, t_next - t),
            Some(ode) => {
                ode.invalidate_derivative();
                let mut rhs = |tt: f64, xx: &SVector<f64, N>| chain(xx, u + dist.eval(tt));
                match ode.advance(&mut rhs, t_next, &mut [], |_| Control::Continue)? {
                    Outcome::Finished => *ode.y(),
                    other => {
                        return Err(SimError::Integrator {
                            t: ode.t(),
                            message: format!("unexpected end of a sample interval: {other:?}"),
                        })
                    }
                }
            }
        };
        if x.iter().any(|v| !v.is_finite()) {
            return Err(SimError::Integrator {
                t: t_next,
                message: "the sampled loop diverged to a non-finite state (h too large?)".into(),
            });
        }
        k += 1;
    }
    let mut notes = Vec::new();
    if saturated > 0 {
        notes.push(format!(
            "{saturated} of {samples} samples saturated at u_sat"
        ));
    }
    Ok(SimResult {
        steps,
        grid: None,
        settling,
        max_abs_u,
        max_kappa,
        x_end: x,
        stats: SimStats {
            ode: ode.as_ref().map(|o| o.stats()).unwrap_or(Stats::default()),
            control_evals: samples,
            sigma_evals: 0,
            mode_changes: 0,
            samples,
        },
        notes,
        divergence: None,
    })
}
