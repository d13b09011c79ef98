//! Sampling-aware design (docs/method.md §7.10): the gain cap `K` that keeps
//! the explicit zero-order-hold loop stable for a sample period `h`, and the
//! practical guarantee that goes with it.
//!
//! With the gain frozen at `κ`, `y = Ω⁻¹ x` and `s = κ t` turn the explicit
//! ZOH loop with period `h` into the base loop
//!
//! ```text
//! y_{k+1} = Φ(Δ) y_k + Γ(Δ) υ(y_k),     Δ = κ h
//! Φ(Δ)_ij = Δ^(j−i)/(j−i)!  (j >= i),     Γ(Δ)_i = Δ^(n−i+1)/(n−i+1)!
//! ```
//!
//! so the loop at gain `κ` and period `h` is the loop at gain 1 and period
//! `κ h`. Near `Tc` the gain sits at its cap `K`, hence the explicit loop is
//! stable there iff the base loop is stable at `Δ = K h`, and
//!
//! ```text
//! Δ* = sup { Δ : the base loop is stable for every period s <= Δ },     K = c Δ*/h
//! ```
//!
//! with a safety factor `0 < c < 1`. For a linear `υ = g · y` the base loop
//! is `y_{k+1} = M(Δ) y_k`, `M = Φ(Δ) + Γ(Δ) gᵀ`; stability is decided by the
//! Schur–Cohn test on the characteristic polynomial of `M` (Faddeev–LeVerrier,
//! no root finding). For a nonlinear `υ` it is measured from a fixed set of
//! probe states ([`probe_loop`]). Everything runs in `f64` with fixed-size
//! arrays and bounded loops: no allocation.

mod initial;
mod linear;
mod probes;
mod search;
mod zoh;

pub use initial::{cover_initial, InitialCover};
pub use linear::{
    char_poly, contraction, critical_period_linear, is_schur, linear_loop_is_stable,
    linear_noise_ball, loop_matrix, Contraction, MAX_CONTRACTION_SAMPLES,
};
pub use probes::{critical_period_probed, probe_loop, ProbeOutcome, DEFAULT_PROBE_SAMPLES};
pub use zoh::zoh_step;

use crate::controller::PredefinedTimeController;
use crate::error::{check_nonnegative, check_positive, Error};
use crate::law::Law;
use linear::linear_samples_to_ball;
use nalgebra::SVector;
use search::{bisect_down, largest_converging};

/// The gain cap `K = c Δ*/h` for a critical period `Δ*`, sample period `h`
/// and safety factor `0 < c < 1`; `f64::MAX` where it overflows, and
/// [`Error::OutOfRange`] naming `h` where it underflows below
/// `f64::MIN_POSITIVE` (no valid `kappa_max`).
///
/// ```
/// let k = ptc_core::design::sampled::kappa_cap(0.5, 1e-3, 0.5)?;
/// assert!((k - 250.0).abs() < 1e-9);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn kappa_cap(delta_star: f64, h: f64, safety: f64) -> Result<f64, Error> {
    check_positive("delta_star", delta_star)?;
    check_positive("h", h)?;
    check_safety(safety)?;
    let k = safety * delta_star / h;
    if !k.is_finite() {
        Ok(f64::MAX)
    } else if k < f64::MIN_POSITIVE {
        // An underflowed cap is no valid `kappa_max`.
        Err(Error::OutOfRange {
            name: "h",
            range: "values with safety*delta_star/h >= MIN_POSITIVE",
        })
    } else {
        Ok(k)
    }
}

fn check_safety(safety: f64) -> Result<f64, Error> {
    check_positive("safety", safety)?;
    if safety >= 1.0 {
        return Err(Error::OutOfRange {
            name: "safety",
            range: "(0, 1)",
        });
    }
    Ok(safety)
}

/// The design targets of [`design`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledSpec {
    /// The sample period `h > 0` (s).
    pub h: f64,
    /// The safety factor `0 < c < 1` on the critical period: `K = c Δ*/h`.
    pub safety: f64,
    /// The measurement noise bound `a >= 0` on each component of `x`.
    pub noise: f64,
    /// The residual ball `‖x‖∞ <= ball` of the guarantee.
    pub ball: f64,
    /// A bound `R` on `‖x(t_K)‖∞` at the time the gain reaches its cap (the
    /// probe radius for a nonlinear law).
    pub radius: f64,
    /// The disturbance bound `L >= 0` (`|δ| <= L`); in `y` it is `L/Kⁿ`,
    /// applied as a constant input in the probe runs of a nonlinear law.
    pub disturbance: f64,
    /// The probe runs' length in the base loop's time `s = K t`: each run
    /// has `⌈horizon/Δ⌉` samples (at most `max_samples`).
    pub horizon: f64,
    /// The most samples of one probe run.
    pub max_samples: u32,
    /// A bound `R0` on `‖x(t0)‖∞`: the initial states the design must
    /// cover (`None`: not checked). The explicit loop is run from the probe
    /// states of radius `R0` up to `t_K` ([`cover_initial`]); if it ends
    /// outside `radius`, the design is redone with `radius` raised to what
    /// it measured (at most [`COVER_ROUNDS`] times).
    pub initial_radius: Option<f64>,
}

/// The most designs [`design`] makes to cover [`SampledSpec::initial_radius`].
pub const COVER_ROUNDS: u32 = 4;

impl SampledSpec {
    /// `h` with the defaults `safety = 0.5`, `noise = 0`, `ball = 1e-3`,
    /// `radius = 1`, `disturbance = 0`, `horizon = 20`,
    /// `max_samples = DEFAULT_PROBE_SAMPLES`, `initial_radius = None`.
    pub fn new(h: f64) -> Self {
        Self {
            h,
            safety: 0.5,
            noise: 0.0,
            ball: 1e-3,
            radius: 1.0,
            disturbance: 0.0,
            horizon: 20.0,
            max_samples: DEFAULT_PROBE_SAMPLES,
            initial_radius: None,
        }
    }
}

/// The result of [`design`]: the gain cap for `TimeBaseGenerator::with_kappa_max`
/// and the practical guarantee that goes with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledDesign {
    /// `Δ*`, the critical period of the base loop (`∞`: stable on the whole grid).
    pub delta_star: f64,
    /// The cap `K` (at least `κ(t0) = η/(α Tc)`, at most the gain bound when
    /// there is one).
    pub kappa_cap: f64,
    /// `K h`, the base loop's period once the gain is capped.
    pub delta: f64,
    /// `true` if `K` is below the gain's own bound, so that the cap binds
    /// from [`SampledDesign::t_cap`] to the end of the window.
    pub capped: bool,
    /// `t_K = t0 + Tc/η − 1/(α K)`, where `κ` reaches `K` (the window's end
    /// `t0 + Tc` if the cap does not bind).
    pub t_cap: f64,
    /// Samples after `t_K` within which `‖x‖∞ <= ball` from `‖x(t_K)‖∞ <= R`
    /// and stays there while the gain is capped.
    pub samples_to_ball: u32,
    /// `t_K + samples_to_ball · h`: the time by which the ball is reached.
    pub time_to_ball: f64,
    /// `true` if `time_to_ball <= t0 + Tc`, inside the capped phase that the
    /// guarantee covers (after it, `w_L` acts).
    pub within_window: bool,
    /// `true` for a linear law (Schur–Cohn and a certified contraction);
    /// `false` for a nonlinear one (measured on the probe states).
    pub proved: bool,
    /// The radius `R` at `t_K` the guarantee starts from: the spec's
    /// `radius`, or the larger one measured from `initial_radius`.
    pub radius: f64,
    /// What the run from [`SampledSpec::initial_radius`] measured (`None`
    /// when not asked).
    pub initial: Option<InitialCover>,
}

/// The sampling-aware design of a redesigned controller for the explicit
/// ZOH loop (docs/method.md §7.10).
///
/// * Linear `w_L0`: `υ = g · y` with `g = Q⁻ᵀ(f + ā)`; `Δ*` from
///   [`critical_period_linear`]; then `K = c Δ*/h`, lowered (by bisection)
///   until the noise ball `K^(n−1) r_ν` ([`linear_noise_ball`]) is at most
///   `ball/2`; the guarantee: `‖y_j‖∞ <= C 2^(−⌊j/m⌋) R + r_ν`
///   ([`Contraction`] of `M(Kh)`), `‖x‖∞ <= K^(n−1) ‖y‖∞`.
/// * Nonlinear `w_L0`: `υ(y) = w_L0(Q⁻¹ y, K) + ā · Q⁻¹ y` (the law is
///   evaluated at the gain `K`, as the controller does once capped); with
///   `K_b` the gain bound (or `kappa_max`), the largest
///   `K` whose base loop at `Δ = K h` brings every probe of radius `R` into
///   the ball `ball/K^(n−1)` (in `y`) within the base time `horizon` (with
///   the disturbance `L/Kⁿ` and the noise `a`) is found by a downward search
///   on `K` from `K_b`, then multiplied by `c`; the loop is checked not to
///   diverge at `K/2, K/4, K/8`, and the sample count is measured at `K`.
///
/// The cap is clamped to `[κ(t0), K_b]`.
///
/// With [`SampledSpec::initial_radius`] `R0`, the explicit loop is run from
/// the probe states of radius `R0` at `t0` to `t_K` ([`cover_initial`]): a
/// run that diverges is the error `Infeasible { name: "initial_radius" }`
/// (no cap prevents it: the gain is below the cap then); one that ends
/// outside `radius` makes the design start again from the radius measured,
/// up to [`COVER_ROUNDS`] designs (then `Infeasible { name: "radius" }`).
pub fn design<const N: usize, W0: Law<f64, N>, WL: Law<f64, N>>(
    ctrl: &PredefinedTimeController<f64, N, W0, WL>,
    spec: &SampledSpec,
) -> Result<SampledDesign, Error> {
    let Some(r0) = spec.initial_radius else {
        return design_from(ctrl, spec);
    };
    let r0 = check_positive("initial_radius", r0)?;
    let dist = check_nonnegative("disturbance", spec.disturbance)?;
    let noise = check_nonnegative("noise", spec.noise)?;
    let h = check_positive("h", spec.h)?;
    let mut spec = *spec;
    for _ in 0..COVER_ROUNDS {
        let mut d = design_from(ctrl, &spec)?;
        let c = cover_initial(ctrl, d.t_cap, h, r0, noise, dist);
        if c.diverged {
            return Err(Error::Infeasible {
                name: "initial_radius",
                reason: "the explicit loop diverges from initial states of this radius before the gain reaches its cap (no cap prevents it; a shorter h or a smaller radius does)",
            });
        }
        if c.radius_at_cap <= spec.radius {
            d.initial = Some(c);
            return Ok(d);
        }
        // The states at t_K are larger than the design assumed: design
        // again from them (with a margin, so that a lower cap, reached
        // earlier, is still covered).
        spec.radius = 2.0 * c.radius_at_cap;
    }
    Err(Error::Infeasible {
        name: "radius",
        reason: "the states reached from initial_radius when the gain reaches its cap are not covered after the last design round",
    })
}

/// [`design`] from `‖x(t_K)‖∞ <= spec.radius` (no initial-state run).
fn design_from<const N: usize, W0: Law<f64, N>, WL: Law<f64, N>>(
    ctrl: &PredefinedTimeController<f64, N, W0, WL>,
    spec: &SampledSpec,
) -> Result<SampledDesign, Error> {
    let h = check_positive("h", spec.h)?;
    check_safety(spec.safety)?;
    let noise = check_nonnegative("noise", spec.noise)?;
    let ball = check_positive("ball", spec.ball)?;
    let radius = check_positive("radius", spec.radius)?;
    let gain = ctrl.gain();
    let (tc, alpha, eta, t0) = (gain.tc(), gain.alpha(), gain.eta(), gain.t0());
    let kappa0 = eta / (alpha * tc);
    let bound = gain
        .bound()
        .unwrap_or(gain.kappa_max())
        .min(gain.kappa_max());
    let aux = ctrl.auxiliary();
    let up = |k: f64| libm::pow(k.max(1.0), (N - 1) as f64);
    let mut measured = 0u32;
    let (delta_star, k_raw, proved) = match ctrl.w_l0().linear_row() {
        Some(f) => {
            let g = aux.q_inv().transpose() * (f + aux.coefficients_rev());
            let ds = critical_period_linear(&g)?;
            let mut k = if ds.is_finite() {
                kappa_cap(ds, h, spec.safety)?
            } else {
                bound
            };
            k = k.min(bound);
            if noise > 0.0 {
                let ok = |k: f64| {
                    linear_noise_ball(&g, k * h, noise)
                        .map(|r| up(k) * r <= 0.5 * ball)
                        .unwrap_or(false)
                };
                if !ok(k) {
                    k = bisect_down(kappa0, k, ok);
                }
            }
            (ds, k, true)
        }
        None => {
            let horizon = check_positive("horizon", spec.horizon)?;
            let dist = check_nonnegative("disturbance", spec.disturbance)?;
            if spec.max_samples < 4 {
                return Err(Error::OutOfRange {
                    name: "max_samples",
                    range: "[4, u32::MAX]",
                });
            }
            let w0 = ctrl.w_l0();
            let run = |k: f64| {
                let upsilon = |y: &SVector<f64, N>| {
                    let z = aux.to_z(y);
                    aux.upsilon_from(w0.eval(&z, k), &z)
                };
                let delta = k * h;
                let samples =
                    libm::ceil(horizon / delta).clamp(4.0, spec.max_samples.max(4) as f64) as u32;
                let d_y = dist / libm::pow(k, N as f64);
                probe_loop(&upsilon, delta, radius, ball / up(k), noise, d_y, samples)
            };
            let k_star = largest_converging(kappa0, bound, |k| run(k).converged).ok_or(
                Error::Infeasible {
                    name: "h",
                    reason: "the sampled base loop brings the probes into the ball at no gain in [eta/(alpha tc), bound]",
                },
            )?;
            let k = (spec.safety * k_star).min(bound).max(kappa0);
            // The gain passes through every level below the cap on its way up:
            // the loop must not diverge there either.
            let mut kj = k;
            for _ in 0..3 {
                kj *= 0.5;
                if kj < kappa0 {
                    break;
                }
                if run(kj).diverged {
                    return Err(Error::Infeasible {
                        name: "h",
                        reason: "the sampled base loop diverges below the designed cap",
                    });
                }
            }
            let o = run(k);
            if !o.converged {
                return Err(Error::Infeasible {
                    name: "ball",
                    reason: "the probes do not settle in the ball at the designed cap",
                });
            }
            measured = o.samples_to_ball;
            (k_star * h, k, false)
        }
    };
    let k = k_raw.max(kappa0);
    let capped = k < bound;
    let t_end = t0 + tc;
    let t_cap = if capped {
        (t0 + tc / eta - 1.0 / (alpha * k)).min(t_end)
    } else {
        t_end
    };
    let samples_to_ball = match ctrl.w_l0().linear_row() {
        Some(f) => {
            let g = aux.q_inv().transpose() * (f + aux.coefficients_rev());
            linear_samples_to_ball(&g, k, h, radius, ball, noise)?
        }
        None => measured,
    };
    let time_to_ball = t_cap + samples_to_ball as f64 * h;
    Ok(SampledDesign {
        delta_star,
        kappa_cap: k,
        delta: k * h,
        capped,
        t_cap,
        samples_to_ball,
        time_to_ball,
        within_window: time_to_ball <= t_end,
        proved,
        radius,
        initial: None,
    })
}
