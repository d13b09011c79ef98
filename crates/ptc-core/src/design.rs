//! Design helpers (Theorem 1, Corollary 2, Remark 3): `η` from `(α, T_f)`,
//! the gain bound, the slack, and the `α` that meets a gain budget or a
//! slack target.
//!
//! ```text
//! η(α)        = 1 − exp(−α T_f)
//! κ_max(α)    = η / (α Tc (1 − η)) = (exp(α T_f) − 1) / (α Tc)
//! s(α)        = Tc − (Tc/η)(1 − exp(−α T̂))         (T̂ = sup of the true settling time in τ)
//! ```
//!
//! `κ_max(α)` increases from `T_f/Tc` (as `α → 0`) to `∞`; `s(α)` decreases
//! from `Tc (1 − T̂/T_f)` to `0`. The designer trades one against the other
//! (Remark 3). These run in `f64`: they are design-time computations.
//!
//! [`sampled`] chooses the gain cap for a sampled (zero-order-hold) loop
//! with period `h` (docs/method.md §7.10).

use crate::error::{check_positive, Error};

pub mod sampled;

/// `η = 1 − exp(−α T_f)` (computed as `−expm1(−α T_f)`); `1` for
/// `T_f = ∞`.
///
/// `η` must be a normal `f64` (`η >= f64::MIN_POSITIVE`, about `2.2e-308`):
/// a smaller `α T_f` cannot be represented to working precision and `Tc/η`
/// overflows, so it is rejected with [`Error::OutOfRange`] naming `alpha`.
///
/// ```
/// assert_eq!(ptc_core::design::eta(1.0, f64::INFINITY)?, 1.0);
/// assert!((ptc_core::design::eta(1.0, 15.0)? - (1.0 - (-15.0f64).exp())).abs() < 1e-16);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn eta(alpha: f64, t_f: f64) -> Result<f64, Error> {
    check_positive("alpha", alpha)?;
    if t_f.is_nan() {
        return Err(Error::NonFinite { name: "t_f" });
    }
    if t_f <= 0.0 {
        return Err(Error::NotPositive { name: "t_f" });
    }
    let e = -libm::expm1(-alpha * t_f);
    if e < f64::MIN_POSITIVE {
        return Err(Error::OutOfRange {
            name: "alpha",
            range: "alpha * t_f >= 2.2250738585072014e-308 (a normal f64)",
        });
    }
    Ok(e)
}

/// The gain bound `κ_max = (exp(α T_f) − 1)/(α Tc)`; `None` for `T_f = ∞`.
///
/// ```
/// let b = ptc_core::design::gain_bound(65.0, 1.0, 15.0)?.unwrap();
/// assert!((b - 15.0f64.exp_m1() / 65.0).abs() < 1e-9);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn gain_bound(tc: f64, alpha: f64, t_f: f64) -> Result<Option<f64>, Error> {
    check_positive("tc", tc)?;
    eta(alpha, t_f)?;
    if t_f.is_infinite() {
        return Ok(None);
    }
    let b = libm::expm1(alpha * t_f) / (alpha * tc);
    if b.is_finite() {
        Ok(Some(b))
    } else {
        Ok(None)
    }
}

/// The least UBST `(Tc/η)(1 − exp(−α T̂))` for a measured (or known)
/// supremum `T̂ <= T_f` of the z-system's settling time in `τ`.
///
/// Where `Tc/η` overflows it is computed as
/// `Tc · (expm1(−α T̂)/expm1(−α T_f))` instead; the result is at most `Tc`.
pub fn least_ubst(tc: f64, alpha: f64, t_f: f64, t_hat: f64) -> Result<f64, Error> {
    check_positive("tc", tc)?;
    let e = eta(alpha, t_f)?;
    check_positive("t_hat", t_hat)?;
    if t_hat > t_f {
        return Err(Error::OutOfRange {
            name: "t_hat",
            range: "(0, t_f]",
        });
    }
    let scale = tc / e;
    let ubst = if scale.is_finite() {
        -scale * libm::expm1(-alpha * t_hat)
    } else {
        tc * (libm::expm1(-alpha * t_hat) / libm::expm1(-alpha * t_f))
    };
    Ok(ubst.min(tc))
}

/// The slack `s = Tc − (Tc/η)(1 − exp(−α T̂)) >= 0` (Corollary 2, with the
/// paper's sign corrected).
///
/// ```
/// let s = ptc_core::design::slack(10.0, 1.0, 10.0, 10.0)?;
/// assert!(s.abs() < 1e-12); // T̂ = T_f: no slack
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn slack(tc: f64, alpha: f64, t_f: f64, t_hat: f64) -> Result<f64, Error> {
    Ok(tc - least_ubst(tc, alpha, t_f, t_hat)?)
}

/// Bisection on a monotone function over `[lo, hi]` (in `α`): returns the
/// point where `pred` switches from true to false, to relative precision
/// `1e-13`.
fn bisect(mut lo: f64, mut hi: f64, pred: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if pred(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-13 * hi {
            break;
        }
    }
    lo
}

/// The largest `α` whose gain bound `(exp(α T_f) − 1)/(α Tc)` stays within
/// `budget` (the least slack for that budget). Needs `budget > T_f/Tc`, the
/// bound's infimum. An `α` that is not finite, or for which `η` is not a
/// normal `f64` (see [`eta`]), is reported as [`Error::Infeasible`].
///
/// ```
/// use ptc_core::design::{alpha_for_gain_budget, gain_bound};
/// let a = alpha_for_gain_budget(10.0, 10.0, 100.0)?;
/// assert!((gain_bound(10.0, a, 10.0)?.unwrap() - 100.0).abs() < 1e-6);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn alpha_for_gain_budget(tc: f64, t_f: f64, budget: f64) -> Result<f64, Error> {
    check_positive("tc", tc)?;
    check_positive("t_f", t_f)?;
    check_positive("budget", budget)?;
    if budget <= t_f / tc {
        return Err(Error::Infeasible {
            name: "budget",
            reason: "the gain bound is at least T_f/Tc for every alpha",
        });
    }
    let bound = |a: f64| libm::expm1(a * t_f) / (a * tc);
    // bound(a) >= exp(a T_f)/(a Tc) - ..., so a <= (ln(budget Tc) + ln(a))/T_f: expand.
    let mut hi = 1.0 / t_f;
    while hi.is_finite() && bound(hi) <= budget {
        hi *= 2.0;
    }
    if !hi.is_finite() {
        return Err(Error::Infeasible {
            name: "budget",
            reason: "the alpha that meets it overflows f64 (t_f too small)",
        });
    }
    let alpha = bisect(0.0, hi, |a| a == 0.0 || bound(a) <= budget);
    if eta(alpha, t_f).is_err() {
        return Err(Error::Infeasible {
            name: "budget",
            reason: "the alpha that meets it makes alpha * t_f underflow",
        });
    }
    Ok(alpha)
}

/// The smallest `α` (the least gain bound) whose slack
/// `Tc − (Tc/η)(1 − exp(−α T̂))` is at most `target`. Needs `T̂ < T_f`
/// (otherwise the slack is 0 for every `α`) and `target > 0`.
///
/// ```
/// use ptc_core::design::{alpha_for_slack, slack};
/// let a = alpha_for_slack(10.0, 10.0, 4.0, 0.5)?;
/// assert!((slack(10.0, a, 10.0, 4.0)? - 0.5).abs() < 1e-9);
/// # Ok::<(), ptc_core::Error>(())
/// ```
pub fn alpha_for_slack(tc: f64, t_f: f64, t_hat: f64, target: f64) -> Result<f64, Error> {
    check_positive("tc", tc)?;
    check_positive("t_f", t_f)?;
    check_positive("t_hat", t_hat)?;
    check_positive("target", target)?;
    if t_hat > t_f {
        return Err(Error::OutOfRange {
            name: "t_hat",
            range: "(0, t_f]",
        });
    }
    let s = |a: f64| tc - tc * libm::expm1(-a * t_hat) / libm::expm1(-a * t_f);
    // s(0+) = Tc (1 − T̂/T_f): no α needed if already within target.
    if tc * (1.0 - t_hat / t_f) <= target {
        return Err(Error::Infeasible {
            name: "target",
            reason:
                "the slack is within the target for every alpha; take alpha as small as you like",
        });
    }
    let mut hi = 1.0 / t_f;
    while hi.is_finite() && s(hi) > target {
        hi *= 2.0;
    }
    if !hi.is_finite() {
        return Err(Error::Infeasible {
            name: "target",
            reason: "no finite alpha reaches it",
        });
    }
    // smallest α with s(α) <= target: s is decreasing, so bisect on s > target.
    let lo = bisect(0.0, hi, |a| a == 0.0 || s(a) > target);
    // `lo` is the last α with s > target (to 1e-13): step to the boundary.
    let alpha = lo * (1.0 + 1e-13);
    if eta(alpha, t_f).is_err() {
        return Err(Error::Infeasible {
            name: "target",
            reason: "the alpha that meets it makes alpha * t_f underflow",
        });
    }
    Ok(alpha)
}
