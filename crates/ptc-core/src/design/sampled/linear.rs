//! The linear base loop `y_{k+1} = M(Δ) y_k`, `M(Δ) = Φ(Δ) + Γ(Δ) gᵀ`, of a
//! law `υ = g · y` (docs/method.md §7.10): its matrix, the Schur–Cohn test
//! on its characteristic polynomial, the critical period `Δ*`, a certified
//! contraction, and the noise ball and sample count of the guarantee.

use super::search::scan_then_bisect;
use super::zoh::zoh_step;
use crate::error::Error;
use nalgebra::{SMatrix, SVector};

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
pub(super) fn linear_samples_to_ball<const N: usize>(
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
