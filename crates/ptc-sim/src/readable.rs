//! Numbers and states as error messages and notes print them: short, on
//! one line, and never overflowing.
//!
//! A time like `t = -1e308` printed with `{}` takes 310 characters, and
//! `‖x‖₂` computed as `sqrt(Σ x_i²)` is `inf` once a component passes
//! `1e154`. [`num`] switches to scientific notation outside
//! `[1e-5, 1e16)`, [`norm`] falls back to the scaled norm, and [`state`]
//! prints at most [`STATE_ITEMS`] components.

use core::fmt;
use nalgebra::SVector;

/// `‖x‖₂` computed as `m · sqrt(Σ (x_i / m)²)` with `m = max |x_i|`, so that
/// it does not overflow for components above `1e154` (nor underflow below
/// `1e-154`); NaN if a component is NaN, inf if one is infinite.
pub fn scaled_norm(x: &[f64]) -> f64 {
    let m = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if x.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * x.iter().map(|v| (v / m) * (v / m)).sum::<f64>().sqrt()
}

/// How many components of a state [`state`] prints (then `...`).
pub const STATE_ITEMS: usize = 4;

/// A number printed by [`num`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-5..1e16).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// `x` as `{}` prints it inside `[1e-5, 1e16)` (and for 0, ±inf, NaN),
/// else as `{:e}`: `1e308`, not 309 digits; `1e-20`, not 20 zeros. The
/// shortest text that reads back as `x` either way.
pub fn num(x: f64) -> Num {
    Num(x)
}

/// `‖x‖₂`: nalgebra's `sqrt(Σ x_i²)` where that is finite and above
/// `1e-140` (where it loses nothing), else [`scaled_norm`] (`1.4e200` for
/// `[1e200, 1e200]`, not `inf`).
pub fn norm<const N: usize>(x: &SVector<f64, N>) -> f64 {
    let plain = x.norm();
    if plain.is_finite() && plain >= 1e-140 {
        plain
    } else {
        scaled_norm(x.as_slice())
    }
}

/// `[x_1, x_2, ...]` with [`num`], at most [`STATE_ITEMS`] components
/// (`[1, 2, 3, 4, ...]` for more).
pub fn state(x: &[f64]) -> String {
    let mut items: Vec<String> = x
        .iter()
        .take(STATE_ITEMS)
        .map(|v| num(*v).to_string())
        .collect();
    if x.len() > STATE_ITEMS {
        items.push("...".to_string());
    }
    format!("[{}]", items.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_read_back() {
        for (x, text) in [
            (0.0, "0"),
            (9.999999999999932, "9.999999999999932"),
            (-1e308, "-1e308"),
            (1e16, "1e16"),
            (123456789012345.6, "123456789012345.6"),
            (1e-20, "1e-20"),
            (2.5e-5, "0.000025"),
            (2.5e-6, "2.5e-6"),
            (f64::INFINITY, "inf"),
        ] {
            let s = num(x).to_string();
            assert_eq!(s, text);
            assert_eq!(s.parse::<f64>().ok(), Some(x), "{s}");
        }
    }

    #[test]
    fn the_norm_does_not_overflow_and_is_the_plain_one_where_that_is_exact() {
        // 3-4-5 scaled by 1e200: the plain sum of squares overflows.
        let big = norm(&SVector::from([3e200, 4e200]));
        assert!((big / 5e200 - 1.0).abs() <= 4.0 * f64::EPSILON, "{big:e}");
        // In the normal range it is nalgebra's norm bit for bit.
        let v = SVector::<f64, 3>::from([0.3, -1.7, 2.9]);
        assert_eq!(norm(&v), v.norm());
        // 3-4-5 scaled by 1e-200: the plain sum of squares underflows.
        let small = norm(&SVector::from([3e-200, 4e-200]));
        assert!(
            (small / 5e-200 - 1.0).abs() <= 4.0 * f64::EPSILON,
            "{small:e}"
        );
    }

    #[test]
    fn a_state_prints_at_most_four_components() {
        assert_eq!(state(&[1.0, -1e300]), "[1, -1e300]");
        assert_eq!(state(&[1.0, 2.0, 3.0, 4.0, 5.0]), "[1, 2, 3, 4, ...]");
    }
}
