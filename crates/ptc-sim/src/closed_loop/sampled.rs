//! The sampled-data simulator: what firmware does. The controller is
//! evaluated every `h` seconds on the (optionally noisy) measured state, the
//! control is held constant (zero-order hold, optionally saturated), and the
//! plant is integrated between samples — exactly (a polynomial in `h`) when
//! `δ ≡ 0`, by Dormand–Prince otherwise.
//!
//! It shows what sampling costs: a discontinuous law chatters with an
//! amplitude that grows like `h κ²` near `Tc` for the redesigned law, and the
//! state stalls at a precision floor set by `h` and the gain. Sampled too
//! slowly, the loop diverges: the run is then stopped and the result says
//! where, when and why ([`Divergence`]).

use super::chain_dynamics::IntegratorChain;
use super::divergence::{
    Divergence, DivergenceReason, DEFAULT_DIVERGENCE_RATIO, OVERFLOW_HEADROOM,
};
use super::held_plant::HeldPlant;
use super::options::SimOptions;
use super::plant::chain_zoh_step;
use super::recorder::{Recorder, Sample};
use super::result::{Regime, SimError, SimResult, SimStats};
use crate::disturbance::{uniform_pm1, Disturbance};
use crate::ode::{
    cancelled, Control, Dopri5, OdeError, Options, Outcome, Stats, CANCEL_CHECK_INTERVAL,
};
use nalgebra::SVector;
use ptc_core::discrete::ImplicitController;
use ptc_core::{Controller, Diagnostics, GainChange, LinearForm};

/// How the sampled loop computes the control it holds over a period
/// (serde: `"explicit"`, `"implicit"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Discretization {
    /// `u_k = C(t_k, x_k)`: the paper's law, evaluated at the sample and
    /// held (the default).
    #[default]
    Explicit,
    /// `u_k` solves `u = C(t_k + θh, Φ(θh) x_k + Γ(θh) u)`: the law at the
    /// state the held control itself produces (the consistent
    /// discretization of docs/method.md §7.8, by
    /// [`ptc_core::discrete::ImplicitController`] with its defaults).
    Implicit,
}

impl Discretization {
    /// The name in the `ptc` command's config and in Python: `"explicit"`
    /// or `"implicit"`.
    pub fn name(&self) -> &'static str {
        match self {
            Discretization::Explicit => "explicit",
            Discretization::Implicit => "implicit",
        }
    }

    /// The discretization named `name` ([`Discretization::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "explicit" => Some(Discretization::Explicit),
            "implicit" => Some(Discretization::Implicit),
            _ => None,
        }
    }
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
    /// How `u_k` is computed from the measured state.
    pub discretization: Discretization,
    /// The implicit discretization's landing (docs/method.md §7.8, "The
    /// landing"): `true` (the default) holds the deadbeat row
    /// `u_k = d · x_k` from `T − (n + 3/2) h` until the window's end `T`
    /// ([`ImplicitController::with_landing`]), which takes the undisturbed
    /// chain to the origin before `T`; `false` leaves those samples to the
    /// window's law (under measurement noise of amplitude `a` the row moves
    /// the state by `~ a K_i / h^(i−1)` a sample). Only `true` applies to
    /// [`Discretization::Explicit`] ([`SampledOptions::validate`]).
    pub landing: bool,
}

impl SampledOptions {
    /// Sampling every `h` with no noise and no saturation.
    pub fn new(h: f64) -> Self {
        Self {
            h,
            noise: None,
            u_sat: None,
            discretization: Discretization::Explicit,
            landing: true,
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
        if !self.landing && self.discretization == Discretization::Explicit {
            return Err("landing = false applies to the implicit discretization only".into());
        }
        Ok(())
    }
}

/// A borrowed controller as a controller, for the implicit wrapper (which
/// owns what it discretizes).
struct ByRef<'a, C: ?Sized>(&'a C);

impl<C: Controller<f64, N> + ?Sized, const N: usize> Controller<f64, N> for ByRef<'_, C> {
    #[inline]
    fn control(&self, t: f64, x: &SVector<f64, N>) -> f64 {
        self.0.control(t, x)
    }
    fn diagnostics(&self, t: f64, x: &SVector<f64, N>) -> Diagnostics<f64> {
        self.0.diagnostics(t, x)
    }
    #[inline]
    fn kappa(&self, t: f64) -> f64 {
        self.0.kappa(t)
    }
    #[inline]
    fn linear_at(&self, t: f64) -> Option<(SVector<f64, N>, f64)> {
        self.0.linear_at(t)
    }
    #[inline]
    fn linear_form_at(&self, t: f64) -> Option<LinearForm<f64, N>> {
        self.0.linear_form_at(t)
    }
    #[inline]
    fn gain_change(&self, t: f64, later: f64, kappa_later: f64) -> GainChange {
        self.0.gain_change(t, later, kappa_later)
    }
    fn steady_linear(&self) -> Option<(SVector<f64, N>, f64)> {
        self.0.steady_linear()
    }
    #[inline]
    fn implicit_control(&self, t: f64, p: &SVector<f64, N>, q: &SVector<f64, N>) -> Option<f64> {
        self.0.implicit_control(t, p, q)
    }
    fn window(&self) -> Option<(f64, f64)> {
        self.0.window()
    }
    #[inline]
    fn steady_at(&self, t: f64) -> bool {
        self.0.steady_at(t)
    }
}

/// The divergence criterion on a state: the first non-finite component,
/// else the first with `|x_i| > bound`.
fn state_diverged<const N: usize>(x: &SVector<f64, N>, bound: f64) -> Option<DivergenceReason> {
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Some(DivergenceReason::NonFiniteState(i));
    }
    x.iter()
        .position(|v| v.abs() > bound)
        .map(DivergenceReason::BeyondBound)
}

/// The overflow criterion, asked only when the integration of a sample
/// period `[t, t + dt]` failed: the first component of `x`, or of its
/// undisturbed zero-order-hold step under the held `u`, that is not finite
/// or exceeds `f64::MAX / OVERFLOW_HEADROOM`.
fn state_overflowed<const N: usize>(
    x: &SVector<f64, N>,
    u: f64,
    dt: f64,
    chain_plant: bool,
) -> Option<usize> {
    let level = f64::MAX / OVERFLOW_HEADROOM;
    // A plant other than the chain is judged on its state alone.
    let next = if chain_plant {
        chain_zoh_step(x, u, dt)
    } else {
        *x
    };
    x.iter()
        .zip(next.iter())
        .position(|(a, b)| !(a.abs() <= level && b.abs() <= level))
}

/// What a divergence report needs from the samples so far (with the
/// recorder's `max κ`).
struct Watch {
    bound: f64,
    h: f64,
    /// The control and gain of the last recorded sample.
    u: f64,
    kappa: f64,
    /// The smallest `‖x‖₂` so far, and when.
    min_norm: f64,
    t_min: f64,
}

impl Watch {
    fn report<const N: usize>(
        &self,
        t: f64,
        reason: DivergenceReason,
        x: &SVector<f64, N>,
        u: f64,
        max_kappa: f64,
    ) -> Divergence {
        Divergence {
            t,
            reason,
            x: x.iter().copied().collect(),
            u,
            bound: self.bound,
            kappa: self.kappa,
            max_kappa,
            h: self.h,
            min_norm: self.min_norm,
            t_min: self.t_min,
        }
    }
}

/// Simulates the sampled-data loop over `[opts.t_start, opts.t_end]`.
/// Every sample is recorded (`steps`); settling times are the first sample
/// with `‖x‖₂ <= eps` (sample resolution). `rtol`/`atol` apply to the
/// integration between samples when `δ ≢ 0`.
///
/// A sampled loop can diverge (a predefined-time law sampled too slowly near
/// `Tc`, where `κ h ≫ 1`; a fixed-time law sampled at a large state). The
/// run then stops at the first sample where a state component is not
/// finite or exceeds [`SimOptions::divergence_bound`] (default
/// `1e12 · max(1, ‖x0‖∞)`), where the controller's output overflowed, or
/// where the integration of the next period failed on a state near the
/// float limit ([`DivergenceReason::StateOverflow`]),
/// and returns `Ok` with [`SimResult::divergence`] set (and a note): the
/// samples up to there are kept. `Err` is for invalid input, integrator
/// failures and a cancellation ([`SimOptions::cancel`], looked at every
/// [`CANCEL_CHECK_INTERVAL`] samples from the first: [`SimError::Cancelled`]
/// with the sample time reached).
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
    simulate_sampled_on(ctrl, &IntegratorChain, dist, x0, opts, sampling)
}

/// [`simulate_sampled`] for the plant `plant` ([`HeldPlant`]): the plant's
/// own state `x` (from `x0`) is stepped between samples with its input `u`
/// held, the measurement noise is added to `x`, the controller sees
/// `e = plant.error(t_k, x̃_k)`, and `u_k = plant.input(t_k, x̃_k, w_k)` is
/// saturated at `u_sat`. The recorded states are `x` and the recorded
/// control is `u`; the settling times are on `‖e‖₂` of the true state. The
/// implicit discretization is for the chain plant only (an
/// [`SimError::InvalidInput`] otherwise). With [`IntegratorChain`] it is
/// [`simulate_sampled`].
pub fn simulate_sampled_on<C, P, D, const N: usize>(
    ctrl: &C,
    plant: &P,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
    sampling: &SampledOptions,
) -> Result<SimResult<N>, SimError>
where
    C: Controller<f64, N> + ?Sized,
    P: HeldPlant<N> + ?Sized,
    D: Disturbance + ?Sized,
{
    opts.validate().map_err(SimError::InvalidInput)?;
    sampling
        .validate(opts.t_end - opts.t_start)
        .map_err(SimError::InvalidInput)?;
    if x0.iter().any(|v| !v.is_finite()) {
        return Err(SimError::InvalidInput("x0 must be finite".into()));
    }
    let bound = opts
        .divergence_bound
        .unwrap_or(DEFAULT_DIVERGENCE_RATIO * x0.amax().max(1.0));
    if x0.amax() > bound {
        return Err(SimError::InvalidInput(format!(
            "x0 is beyond divergence_bound = {bound:e}"
        )));
    }
    let h = sampling.h;
    let implicit = match sampling.discretization {
        Discretization::Explicit => None,
        Discretization::Implicit if !plant.is_chain() => return Err(SimError::InvalidInput(
            "implicit discretization: only for the chain of integrators (this plant is not one)"
                .into(),
        )),
        Discretization::Implicit => Some(
            ImplicitController::new(ByRef(ctrl), h)
                .map_err(|e| SimError::InvalidInput(format!("implicit discretization: {e}")))?
                .with_landing(sampling.landing),
        ),
    };
    let exact = dist.is_zero()
        && plant
            .exact_step(opts.t_start, &x0, 0.0, sampling.h)
            .is_some();
    let mut ode = if exact {
        None
    } else {
        Some(Dopri5::new(
            opts.t_start,
            x0,
            Options::<N>::new()
                .with_rtol(opts.rtol)
                .with_atol(opts.atol)
                .with_max_steps(opts.max_steps)
                .with_cancel(opts.cancel.clone()),
        )?)
    };
    let mut rec = Recorder::new(
        &opts.settle_eps,
        true,
        None,
        (opts.t_start, opts.t_end),
        opts.stream.as_ref(),
    );
    let mut watch = Watch {
        bound,
        h,
        u: 0.0,
        kappa: 1.0,
        min_norm: f64::INFINITY,
        t_min: opts.t_start,
    };
    let mut x = x0;
    let mut k: u64 = 0;
    let mut samples = 0usize;
    let mut saturated = 0usize;
    let mut divergence = None;
    loop {
        let t = opts.t_start + h * k as f64;
        // Past the end: `x` is the state at `t_end` (not a sample time when
        // `t_end` is not a multiple of `h`), checked but not recorded.
        let past_end = t > opts.t_end + 1e-12 * h;
        if let Some(reason) = state_diverged(&x, bound) {
            let t = if past_end { opts.t_end } else { t };
            divergence = Some(watch.report(t, reason, &x, watch.u, rec.max_kappa()));
            break;
        }
        if past_end {
            break;
        }
        if k.is_multiple_of(CANCEL_CHECK_INTERVAL as u64) && cancelled(opts.cancel.as_ref()) {
            return Err(SimError::Cancelled { t });
        }
        let norm = plant.error(t, &x).norm();
        rec.settle_within(t, norm);
        if norm < watch.min_norm {
            (watch.min_norm, watch.t_min) = (norm, t);
        }
        let mut measured = x;
        if let Some((a, seed)) = sampling.noise {
            for (i, m) in measured.iter_mut().enumerate() {
                let idx = (k as i64).wrapping_mul(N as i64).wrapping_add(i as i64);
                *m += a * uniform_pm1(seed, idx);
            }
        }
        let e = plant.error(t, &measured);
        let d = ctrl.diagnostics(t, &e);
        let mut u = match &implicit {
            Some(imp) => imp.control(t, &e),
            None => plant.input(t, &measured, d.u),
        };
        if let Some(s) = sampling.u_sat {
            if u.abs() > s {
                u = s.copysign(u);
                saturated += 1;
            }
        }
        samples += 1;
        let sample = Sample {
            t,
            x: &x,
            u,
            regime: Regime::Sampled,
        };
        rec.sample(sample, &d);
        (watch.u, watch.kappa) = (u, d.kappa);
        // The NaN fallback flags the explicit law's arithmetic; the implicit
        // solve's output is finite and bounded by construction.
        let fallback = implicit.is_none() && d.saturation.nan_fallback;
        if u.is_nan() || u.abs() >= f64::MAX || fallback {
            let reason = DivergenceReason::ControlOverflow;
            divergence = Some(watch.report(t, reason, &x, u, rec.max_kappa()));
            break;
        }
        let t_next = opts.t_start + h * (k + 1) as f64;
        if t >= opts.t_end {
            break;
        }
        let t_next = t_next.min(opts.t_end);
        x = match ode.as_mut() {
            None => plant.exact_step(t, &x, u, t_next - t).unwrap_or(x),
            Some(ode) => {
                ode.invalidate_derivative();
                let mut rhs = |tt: f64, xx: &SVector<f64, N>| plant.rhs(tt, xx, u, dist.eval(tt));
                match ode.advance(&mut rhs, t_next, &mut [], |_| Control::Continue) {
                    Ok(Outcome::Finished) => *ode.y(),
                    Err(e @ (OdeError::StepSizeUnderflow { .. } | OdeError::NonFinite { .. })) => {
                        match state_overflowed(&x, u, t_next - t, plant.is_chain()) {
                            Some(i) => {
                                let reason = DivergenceReason::StateOverflow(i);
                                divergence = Some(watch.report(t, reason, &x, u, rec.max_kappa()));
                                break;
                            }
                            None => return Err(e.into()),
                        }
                    }
                    Err(e) => return Err(e.into()),
                    Ok(other) => {
                        return Err(SimError::Integrator {
                            t: ode.t(),
                            message: format!("unexpected end of a sample interval: {other:?}"),
                        })
                    }
                }
            }
        };
        k += 1;
    }
    let mut notes = Vec::new();
    if saturated > 0 {
        notes.push(format!(
            "{saturated} of {samples} samples saturated at u_sat"
        ));
    }
    if let Some(d) = &divergence {
        notes.push(d.to_string());
    }
    let x_end = match divergence {
        Some(_) => rec.last_state().unwrap_or(x0),
        None => x,
    };
    let recording = rec.finish();
    Ok(SimResult {
        steps: recording.steps,
        grid: recording.grid,
        settling: recording.settling,
        max_abs_u: recording.max_abs_u,
        max_kappa: recording.max_kappa,
        x_end,
        stats: SimStats {
            ode: ode.as_ref().map(|o| o.stats()).unwrap_or(Stats::default()),
            control_evals: samples,
            sigma_evals: 0,
            mode_changes: 0,
            samples,
        },
        notes,
        divergence,
    })
}
