//! The output stage every controller shares: what a call saturated
//! ([`Saturation`]), the sample with what led to it ([`Diagnostics`]), and
//! the clamping and sanitising that make the per-sample call total.

use crate::error::{check_positive, Error};
use crate::gain::Phase;
use crate::law::Law;
use crate::real::all_finite;
use crate::real::Real;
use nalgebra::SVector;

/// What a control call had to saturate or sanitise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Saturation {
    /// `κ` was held at `kappa_max`.
    pub kappa: bool,
    /// `u` was clamped to `±u_max` (or was infinite).
    pub output: bool,
    /// The arithmetic produced NaN and the fallback decided `u`.
    pub nan_fallback: bool,
    /// The state was not finite; `u = 0`.
    pub non_finite_state: bool,
}

impl Saturation {
    /// `true` if anything was saturated or sanitised.
    pub fn any(&self) -> bool {
        self.kappa || self.output || self.nan_fallback || self.non_finite_state
    }
}

/// One control sample with what led to it, for logging.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Diagnostics<T> {
    /// The control `u`.
    pub u: T,
    /// Where `t` lies relative to the window (an autonomous controller
    /// reports [`Phase::After`]: `κ ≡ 1`).
    pub phase: Phase,
    /// The gain `κ(t)` used (saturated; `1` outside the window).
    pub kappa: T,
    /// `τ = φ(t)` (see [`TimeBaseGenerator::tau`](crate::TimeBaseGenerator::tau); for an autonomous
    /// controller, `0`).
    pub tau: T,
    /// The auxiliary control `υ(Ω⁻¹ x)` inside the window; the law's output
    /// `w(x)` outside it.
    pub upsilon: T,
    /// What was saturated or sanitised.
    pub saturation: Saturation,
}

/// The output stage: clamps to `±u_max`, and maps a NaN to the fallback.
#[inline]
pub(super) fn clamp_output<T: Real>(u: T, u_max: T, sat: &mut Saturation) -> Option<T> {
    if u.nan() {
        None
    } else if u > u_max {
        sat.output = true;
        Some(u_max)
    } else if u < -u_max {
        sat.output = true;
        Some(-u_max)
    } else {
        Some(u)
    }
}

/// Runs `eval` on `x`, sanitising the result (see the module docs).
#[inline]
pub(super) fn sanitized<T: Real, const N: usize>(
    x: &SVector<T, N>,
    u_max: T,
    sat: &mut Saturation,
    eval: impl Fn(&SVector<T, N>) -> T,
) -> T {
    if !all_finite(x) {
        sat.non_finite_state = true;
        return T::zero();
    }
    if let Some(u) = clamp_output(eval(x), u_max, sat) {
        return u;
    }
    sat.nan_fallback = true;
    sat.output = true;
    let shrink = T::of_f64(5.421_010_862_427_522e-20); // 2^-64
    let mut xs = *x;
    for _ in 0..2 {
        xs *= shrink;
        let u = eval(&xs);
        if u > T::zero() {
            return u_max;
        } else if u < T::zero() {
            return -u_max;
        }
    }
    T::zero()
}

/// The fast path of a law that is linear in `x` (a dot product or
/// [`horner`](super::traits::horner) with finite coefficients and a finite `κ >= 0`): `u` itself if
/// `|u| <= u_max`, else `None` (the caller then takes the [`sanitized`] path,
/// which re-evaluates).
///
/// One comparison replaces the state check and the output stage: a NaN or
/// ±inf component of `x` makes such a `u` NaN or ±inf (`0 · inf` is NaN,
/// `inf + finite` is inf, `inf − inf` is NaN, and nothing maps them back to
/// a finite value), and `|NaN| <= u_max` is false; so a `u` that passes came
/// from a finite state and needs neither clamping nor the NaN fallback.
#[inline]
pub(super) fn within<T: Real>(u: T, u_max: T) -> Option<T> {
    if u.abs() <= u_max {
        Some(u)
    } else {
        None
    }
}

/// `w(x)` for a law used autonomously (`κ = 1`), sanitised; by the
/// [`within`] fast path if the law is linear. `eval` is the law's evaluation
/// (`eval` or `eval_on_side`, which agree for a linear law).
#[inline]
pub(super) fn sanitized_law<T: Real, const N: usize, W: Law<T, N>>(
    law: &W,
    x: &SVector<T, N>,
    u_max: T,
    sat: &mut Saturation,
    eval: impl Fn(&SVector<T, N>) -> T,
) -> T {
    if let Some(u) = law.linear_row().and_then(|f| within(f.dot(x), u_max)) {
        return u;
    }
    sanitized(x, u_max, sat, eval)
}

/// `u_max`: finite and `> 0`.
pub(super) fn check_u_max<T: Real>(u_max: T) -> Result<T, Error> {
    check_positive("u_max", u_max)
}
