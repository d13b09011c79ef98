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
mod probes;
mod zoh;

pub use initial::{cover_initial, InitialCover};
pub use zoh::zoh_step;

use crate::controller::PredefinedTimeController;
use crate::error::{check_positive, Error};
use crate::law::Law;
use nalgebra::{SMatrix, SVector};
use probes::{probe_direction, PROBE_SCALES};

/// The base loop's matrix `M(Δ) = Φ(Δ) + Γ(Δ) gᵀ` for a linear `υ(y) = g · y`
/// (column `j` is one [`zoh_step`] of `e_j` with input `g_j`).
pub fn loop_matrix<const N: usize>(g: &SVector<f64, N>, delta: f64) -> SMatrix<f64, N, N> {
    let mut m = SMatrix::<f64, N, N>::zeros();
    for (j, mut col) in m.column_iter_mut().enumerate() {
        let mut e = SVector::<f64, N>::zeros();
        if let Some(ej) = e.get_mut(j) {
            *ej = 1.0;
        }
        let gj = g.get(j).copied().unwrap_or(0.0);
        col.copy_from(&zoh_step(&e, gj, delta));
    }
    m
}

/// The characteristic polynomial `det(z I − A) = zⁿ + p_1 zⁿ⁻¹ + … + p_n`,
/// returned as `(p_1, …, p_n)`, by Faddeev–LeVerrier:
/// `B_0 = I`, `A_k = A B_{k−1}`, `p_k = −tr(A_k)/k`, `B_k = A_k + p_k I`.
///
/// ```
/// use nalgebra::SMatrix;
/// let a = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 3.0, 4.0);
/// let p = ptc_core::design::sampled::char_poly(&a);
/// assert_eq!(p, [-5.0, -2.0]); // z² − tr z + det
/// ```
pub fn char_poly<const N: usize>(a: &SMatrix<f64, N, N>) -> [f64; N] {
    let mut p = [0.0; N];
    let mut b = SMatrix::<f64, N, N>::identity();
    for (k, pk) in p.iter_mut().enumerate() {
        let ak = a * b;
        let c = -ak.trace() / (k + 1) as f64;
        *pk = c;
        b = ak + SMatrix::<f64, N, N>::identity() * c;
    }
    p
}

/// `true` if every root of `zⁿ + p_1 zⁿ⁻¹ + … + p_n` lies strictly inside
/// the unit circle (Schur stable). Schur–Cohn reduction on
/// `q(z) = Σ a_k z^k`: `q` is Schur iff `|a_0| < |a_m|` and
/// `(a_m q(z) − a_0 q*(z))/z` is Schur, `q*` the reversed polynomial; the
/// reduced coefficients are `b_j = a_m a_(j+1) − a_0 a_(m−1−j)`. A root on
/// the circle, or a non-finite coefficient, is not Schur.
///
/// ```
/// use ptc_core::design::sampled::is_schur;
/// assert!(is_schur(&[-1.0, 0.21]));    // (z − 0.3)(z − 0.7)
/// assert!(!is_schur(&[-1.5, 0.5]));    // (z − 1)(z − 0.5)
/// ```
pub fn is_schur<const N: usize>(p: &[f64; N]) -> bool {
    if p.iter().any(|c| !c.is_finite()) {
        return false;
    }
    // Ascending coefficients a_0 … a_{m−1}; the leading one is `lead`.
    let mut a = [0.0; N];
    for (k, ak) in a.iter_mut().enumerate() {
        *ak = p.get(N - 1 - k).copied().unwrap_or(0.0);
    }
    let mut lead = 1.0_f64;
    let mut m = N;
    while m >= 1 {
        let a0 = a.first().copied().unwrap_or(0.0);
        if a0.is_nan() || libm::fabs(a0) >= libm::fabs(lead) {
            return false;
        }
        let mut next = [0.0; N];
        for (j, nj) in next.iter_mut().enumerate().take(m - 1) {
            let up = a.get(j + 1).copied().unwrap_or(0.0);
            let down = a.get(m - 1 - j).copied().unwrap_or(0.0);
            *nj = lead * up - a0 * down;
        }
        let new_lead = lead * lead - a0 * a0;
        // Normalise (new_lead > 0 here) so the reduction neither over- nor underflows.
        if !(new_lead > 0.0 && new_lead.is_finite()) {
            return false;
        }
        for nj in next.iter_mut() {
            *nj /= new_lead;
        }
        a = next;
        lead = 1.0;
        m -= 1;
    }
    true
}

/// `true` if the linear base loop at period `delta` is Schur stable:
/// `ρ(Φ(Δ) + Γ(Δ) gᵀ) < 1`.
pub fn linear_loop_is_stable<const N: usize>(g: &SVector<f64, N>, delta: f64) -> bool {
    is_schur(&char_poly(&loop_matrix(g, delta)))
}

/// The coefficients `k` of the frozen continuous loop's polynomial
/// `sⁿ − g_n sⁿ⁻¹ − … − g_1` (the chain `y' = A₀ y + e_n gᵀ y`).
fn frozen_poly<const N: usize>(g: &SVector<f64, N>) -> [f64; N] {
    let mut k = [0.0; N];
    for (i, ki) in k.iter_mut().enumerate() {
        *ki = -g.get(N - 1 - i).copied().unwrap_or(0.0);
    }
    k
}

/// The root scale of the frozen loop, `max_i |g_i|^(1/(n−i+1))` (at least
/// `1e-300`): the grid of [`critical_period_linear`] starts at `1e-3` of its
/// inverse.
fn root_scale<const N: usize>(g: &SVector<f64, N>) -> f64 {
    let mut s = 1e-300_f64;
    for (i, gi) in g.iter().enumerate() {
        let e = 1.0 / (N - i) as f64;
        s = s.max(libm::pow(libm::fabs(*gi), e));
    }
    s
}

/// Number of grid points per octave of the scans.
const GRID_PER_OCTAVE: u32 = 8;
/// Octaves scanned above the first grid point (`1e-3/scale` to `~1e15/scale`).
const GRID_OCTAVES: u32 = 60;

/// The critical period `Δ* = sup{Δ : ρ(M(s)) < 1 for every s <= Δ}` of the
/// linear base loop `M(Δ) = Φ(Δ) + Γ(Δ) gᵀ`.
///
/// Scans `Δ` on a geometric grid (8 points per octave) from `1e-3/r` (`r`
/// the root scale `max |g_i|^(1/(n−i+1))`) up to the first unstable point,
/// then bisects between it and the last stable one to relative `1e-12`.
/// Returns `f64::INFINITY` if the loop is stable on the whole grid (up to
/// `~1e15/r`). Needs the frozen continuous loop `sⁿ − g_n sⁿ⁻¹ − … − g_1` to
/// be Hurwitz (else [`Error::NotHurwitz`] naming `g`), which makes the loop
/// stable for small `Δ` (its eigenvalues are `1 + Δ μ_i + O(Δ²)`); the grid
/// starts at `1e-3/r` because below it the `n` eigenvalues cluster at `1`
/// closer than the characteristic polynomial resolves them in `f64`. If
/// the loop is not Schur at that first point, [`Error::Infeasible`] naming
/// `g` (a frozen root much slower than `r`).
///
/// ```
/// use nalgebra::SVector;
/// // n = 1, υ = −k y: y_{k+1} = (1 − k Δ) y_k is stable iff Δ < 2/k.
/// let d = ptc_core::design::sampled::critical_period_linear(&SVector::from([-4.0]))?;
/// assert!((d - 0.5).abs() < 1e-10);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn critical_period_linear<const N: usize>(g: &SVector<f64, N>) -> Result<f64, Error> {
    if g.iter().any(|v| !v.is_finite()) {
        return Err(Error::NonFinite { name: "g" });
    }
    if !crate::hurwitz::is_hurwitz(&frozen_poly(g)) {
        return Err(Error::NotHurwitz { name: "g" });
    }
    let start = 1e-3 / root_scale(g);
    let stable = |d: f64| linear_loop_is_stable(g, d);
    let d = scan_then_bisect(start, stable);
    if d > 0.0 {
        Ok(d)
    } else {
        Err(Error::Infeasible {
            name: "g",
            reason: "the sampled loop is not Schur at the smallest period scanned (1e-3 of the root scale)",
        })
    }
}

/// The scan and bisection of the critical-period searches: the last grid
/// point `start · 2^(j/8)` up to which `stable` holds, refined by bisection
/// against the first point where it fails; `0` if it fails at `start`,
/// `∞` if it never fails on the grid.
fn scan_then_bisect(start: f64, stable: impl Fn(f64) -> bool) -> f64 {
    let step = libm::exp2(1.0 / GRID_PER_OCTAVE as f64);
    let mut lo = 0.0;
    let mut d = start;
    let mut hi = f64::INFINITY;
    for _ in 0..=(GRID_PER_OCTAVE * GRID_OCTAVES) {
        if stable(d) {
            lo = d;
            d *= step;
        } else {
            hi = d;
            break;
        }
    }
    if !hi.is_finite() || lo == 0.0 {
        return if hi.is_finite() { 0.0 } else { f64::INFINITY };
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    lo
}

/// `‖A‖∞`, the largest absolute row sum.
fn norm_inf<const N: usize>(a: &SMatrix<f64, N, N>) -> f64 {
    a.row_iter()
        .map(|r| r.iter().map(|v| libm::fabs(*v)).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The most samples [`contraction`] multiplies out.
pub const MAX_CONTRACTION_SAMPLES: u32 = 1_000_000;

/// A certified decay of a Schur matrix: `‖Mᵐ‖∞ <= 1/2` and
/// `‖Mʳ‖∞ <= C` for `0 <= r < m`, hence `‖M^j‖∞ <= C 2^(−⌊j/m⌋)` for all
/// `j`, and `Σ_j ‖M^j‖∞ <= 2 m C`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contraction {
    /// `m`, the fewest samples with `‖Mᵐ‖∞ <= 1/2`.
    pub samples_to_halve: u32,
    /// `C = max_{0 <= r < m} ‖Mʳ‖∞ >= 1`.
    pub transient: f64,
}

/// The [`Contraction`] of `M` by repeated multiplication, at most
/// [`MAX_CONTRACTION_SAMPLES`] products; [`Error::Infeasible`] naming
/// `delta` if `‖Mʲ‖∞` has not reached `1/2` by then (or overflowed).
pub fn contraction<const N: usize>(m: &SMatrix<f64, N, N>) -> Result<Contraction, Error> {
    let mut p = SMatrix::<f64, N, N>::identity();
    let mut c = 1.0_f64;
    for j in 1..=MAX_CONTRACTION_SAMPLES {
        p = m * p;
        let nrm = norm_inf(&p);
        if !nrm.is_finite() {
            break;
        }
        if nrm <= 0.5 {
            return Ok(Contraction {
                samples_to_halve: j,
                transient: c,
            });
        }
        c = c.max(nrm);
    }
    Err(Error::Infeasible {
        name: "delta",
        reason: "the sampled loop does not contract within MAX_CONTRACTION_SAMPLES samples",
    })
}

/// The most samples per probe run in [`SampledSpec::new`].
pub const DEFAULT_PROBE_SAMPLES: u32 = 200_000;

/// What [`probe_loop`] measures at one period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbeOutcome {
    /// Every probe ended inside the ball: in it for the last quarter of the
    /// samples, finite and below `1e6` times the probe radius throughout.
    pub converged: bool,
    /// Over the probes, the most samples before the trajectory stayed in the
    /// ball for good (the run's length if it never did).
    pub samples_to_ball: u32,
    /// The largest `‖y‖∞` seen on any probe.
    pub peak: f64,
    /// Some probe left the bound `1e6 · max(radius, ball)` or became non-finite.
    pub diverged: bool,
}

/// Runs the base ZOH loop `y_{k+1} = Φ(Δ) y_k + Γ(Δ) (υ(y_k + ν_k) + d)` for
/// `samples` samples from each of the `3 (2n + 4)` probe states
/// `radius · s · d` (`s ∈ {1, 0.1, 0.01}`, `d` in `±e_i`, `±(1, …, 1)`,
/// `±(1, −1, 1, …)`), with the deterministic measurement error
/// `ν_k = (−1)^k noise · (1, −1, 1, …)` and the constant disturbance `d`,
/// and reports whether all of them end in the ball `‖y‖∞ <= ball`. Bounded work: at most
/// `3 (2n + 4) · samples` evaluations of `υ`. A measurement, not a proof.
pub fn probe_loop<const N: usize>(
    upsilon: &impl Fn(&SVector<f64, N>) -> f64,
    delta: f64,
    radius: f64,
    ball: f64,
    noise: f64,
    disturbance: f64,
    samples: u32,
) -> ProbeOutcome {
    let limit = 1e6 * radius.max(ball);
    let tail = samples - samples / 4;
    let mut out = ProbeOutcome {
        converged: true,
        samples_to_ball: 0,
        peak: 0.0,
        diverged: false,
    };
    let alt = probe_direction::<N>(2 * N + 2);
    for scale in PROBE_SCALES {
        for d in 0..(2 * N + 4) {
            let mut y = probe_direction::<N>(d) * (radius * scale);
            let mut last_out = 0u32;
            let mut ok = true;
            for k in 0..samples {
                let nrm = y.iter().map(|v| libm::fabs(*v)).fold(0.0, f64::max);
                if !(nrm.is_finite() && nrm <= limit) {
                    ok = false;
                    out.diverged = true;
                    last_out = samples;
                    out.peak = f64::MAX;
                    break;
                }
                out.peak = out.peak.max(nrm);
                if nrm > ball {
                    last_out = k + 1;
                }
                let nu = if k & 1 == 0 { noise } else { -noise };
                let v = upsilon(&(y + alt * nu)) + disturbance;
                let v = if v.is_finite() { v } else { f64::MAX };
                y = zoh_step(&y, v, delta);
            }
            if !ok || last_out > tail {
                out.converged = false;
            }
            out.samples_to_ball = out.samples_to_ball.max(last_out);
        }
    }
    out
}

/// The critical period of a nonlinear base loop, measured: the largest `Δ`
/// on the scan grid of [`critical_period_linear`] (starting at
/// `start`) up to which [`probe_loop`] converges at every grid point,
/// refined by bisection (which assumes the stable set is an interval
/// there). `0` if it fails at `start`.
pub fn critical_period_probed<const N: usize>(
    upsilon: &impl Fn(&SVector<f64, N>) -> f64,
    start: f64,
    radius: f64,
    ball: f64,
    noise: f64,
    disturbance: f64,
    samples: u32,
) -> Result<f64, Error> {
    check_positive("start", start)?;
    check_positive("radius", radius)?;
    check_positive("ball", ball)?;
    check_nonnegative("noise", noise)?;
    if samples < 4 {
        return Err(Error::OutOfRange {
            name: "samples",
            range: "[4, u32::MAX]",
        });
    }
    if !disturbance.is_finite() {
        return Err(Error::NonFinite {
            name: "disturbance",
        });
    }
    Ok(scan_then_bisect(start, |d| {
        probe_loop(upsilon, d, radius, ball, noise, disturbance, samples).converged
    }))
}

fn check_nonnegative(name: &'static str, v: f64) -> Result<f64, Error> {
    if !v.is_finite() {
        return Err(Error::NonFinite { name });
    }
    if v < 0.0 {
        return Err(Error::OutOfRange {
            name,
            range: "[0, inf)",
        });
    }
    Ok(v)
}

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

/// The largest gain in `[lo, hi]` at which `converges` holds, searched
/// downward from `hi` on a grid of 4 points per octave and refined by
/// bisection to relative `1e-3` against the grid point above; `None` if it
/// holds at no grid point.
fn largest_converging(lo: f64, hi: f64, converges: impl Fn(f64) -> bool) -> Option<f64> {
    if converges(hi) {
        return Some(hi);
    }
    let step = libm::exp2(0.25);
    let mut above = hi;
    for _ in 0..(4 * GRID_OCTAVES) {
        let k = above / step;
        if k < lo {
            break;
        }
        if converges(k) {
            let (mut a, mut b) = (k, above);
            for _ in 0..12 {
                let mid = 0.5 * (a + b);
                if converges(mid) {
                    a = mid;
                } else {
                    b = mid;
                }
                if b - a <= 1e-3 * b {
                    break;
                }
            }
            return Some(a);
        }
        above = k;
    }
    None
}

/// The largest `k` in `[lo, hi]` with `ok(k)` (assumed monotone), or `lo`.
fn bisect_down(lo: f64, hi: f64, ok: impl Fn(f64) -> bool) -> f64 {
    let (mut a, mut b) = (lo, hi);
    for _ in 0..60 {
        let mid = 0.5 * (a + b);
        if ok(mid) {
            a = mid;
        } else {
            b = mid;
        }
        if b - a <= 1e-12 * b {
            break;
        }
    }
    a
}

/// The noise ball in `y` of the linear base loop at period `delta`:
/// `Σ_j ‖M^j Γ(Δ)‖∞ ‖g‖₁ a` (the noise on `y_i` is `a/K^(i−1) <= a` and
/// enters as `Γ gᵀ ν`), summed explicitly over `J = 8m` samples and the
/// tail bounded by the [`Contraction`]: `‖Γ‖∞ 2 m C 2^(−8)`.
pub fn linear_noise_ball<const N: usize>(
    g: &SVector<f64, N>,
    delta: f64,
    noise: f64,
) -> Result<f64, Error> {
    let m = loop_matrix(g, delta);
    let c = contraction(&m)?;
    let amax = |v: &SVector<f64, N>| v.iter().map(|x| libm::fabs(*x)).fold(0.0, f64::max);
    let mut v = zoh_step(&SVector::<f64, N>::zeros(), 1.0, delta);
    let gamma_inf = amax(&v);
    let mut sum = 0.0;
    for _ in 0..(8 * c.samples_to_halve) {
        sum += amax(&v);
        v = m * v;
    }
    let tail = gamma_inf * 2.0 * c.samples_to_halve as f64 * c.transient / 256.0;
    let g1: f64 = g.iter().map(|x| libm::fabs(*x)).sum();
    Ok((sum + tail) * g1 * noise)
}

/// Samples of the linear base loop at gain `k` within which
/// `K^(n−1) (C 2^(−q) R + r_noise) <= ball`, `q = ⌊j/m⌋`: `j = m q` with
/// `q = ⌈log2(C R / (ball/K^(n−1) − r_noise))⌉` (`0` if already inside).
fn linear_samples_to_ball<const N: usize>(
    g: &SVector<f64, N>,
    k: f64,
    h: f64,
    radius: f64,
    ball: f64,
    noise: f64,
) -> Result<u32, Error> {
    let delta = k * h;
    let c = contraction(&loop_matrix(g, delta))?;
    let up = libm::pow(k.max(1.0), (N - 1) as f64);
    let down = libm::pow((1.0 / k).max(1.0), (N - 1) as f64);
    let r_noise = if noise > 0.0 {
        linear_noise_ball(g, delta, noise)?
    } else {
        0.0
    };
    let room = ball / up - r_noise;
    if room.is_nan() || room <= 0.0 {
        return Err(Error::Infeasible {
            name: "ball",
            reason: "the noise ball at the cap is larger than the ball",
        });
    }
    let ratio = c.transient * radius * down / room;
    let q = if ratio <= 1.0 {
        0.0
    } else {
        libm::ceil(libm::log2(ratio))
    };
    let j = q * c.samples_to_halve as f64;
    if j.is_finite() && j <= u32::MAX as f64 {
        Ok(j as u32)
    } else {
        Err(Error::Infeasible {
            name: "ball",
            reason: "more than u32::MAX samples",
        })
    }
}
