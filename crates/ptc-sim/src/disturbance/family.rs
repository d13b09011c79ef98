//! [`DisturbanceFamily`]: a seeded family of disturbances `|δ| <= L`, the
//! disturbance dimension of a sweep and of a worst-case search.

use super::{splitmix64, uniform_pm1, BuiltinDisturbance};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// A family of bounded disturbances, each member reproducible from
/// `(seed, index)` and from its parameters in the unit cube
/// ([`DisturbanceFamily::from_unit`]).
///
/// Serde reads it as a table tagged by `kind` (`"sines"`, `"square"`,
/// `"piecewise_constant"`), unknown fields rejected.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DisturbanceFamily {
    /// `δ = a sin(2π f t + φ)` with `a` uniform in `[0, bound]`, `f`
    /// uniform in `frequency = [f_lo, f_hi]` and `φ` uniform in `[0, 2π)`.
    Sines {
        /// `L`.
        bound: f64,
        /// `[f_lo, f_hi]`, `0 < f_lo <= f_hi`.
        frequency: [f64; 2],
    },
    /// A square wave at the bound ([`BuiltinDisturbance::Square`] of
    /// amplitude `bound`), its period uniform in `period = [P_lo, P_hi]`
    /// and its phase uniform in `[0, 2π)`.
    Square {
        /// `L`.
        bound: f64,
        /// `[P_lo, P_hi]`, `0 < P_lo <= P_hi`.
        period: [f64; 2],
    },
    /// Random piecewise-constant signals
    /// ([`BuiltinDisturbance::PiecewiseConstant`]) with pieces of length
    /// `interval`, each member with its own seed.
    PiecewiseConstant {
        /// `L`.
        bound: f64,
        /// The length of each piece, `> 0`.
        interval: f64,
    },
}

/// How the unit-cube coordinate `u` of a piecewise-constant member maps to
/// its seed: `floor(u · SEED_SPAN)`.
const SEED_SPAN: f64 = 4_294_967_296.0;

impl DisturbanceFamily {
    /// The family's name: `"sines"`, `"square"` or `"piecewise_constant"`.
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Sines { .. } => "sines",
            Self::Square { .. } => "square",
            Self::PiecewiseConstant { .. } => "piecewise_constant",
        }
    }

    /// The bound `L` of every member.
    pub fn bound(&self) -> f64 {
        match *self {
            Self::Sines { bound, .. }
            | Self::Square { bound, .. }
            | Self::PiecewiseConstant { bound, .. } => bound.abs(),
        }
    }

    /// Checks the parameters: a finite `bound >= 0`, ranges finite with
    /// `0 < lo <= hi`, `interval` finite and `> 0`. The message names the
    /// parameter.
    pub fn validate(&self) -> Result<(), String> {
        let name = self.name();
        let bound = match *self {
            Self::Sines { bound, .. }
            | Self::Square { bound, .. }
            | Self::PiecewiseConstant { bound, .. } => bound,
        };
        if !(bound.is_finite() && bound >= 0.0) {
            return Err(format!(
                "disturbance family {name}: bound = {bound:e} must be finite and >= 0"
            ));
        }
        let range = |what: &str, [lo, hi]: [f64; 2]| {
            if lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi {
                Ok(())
            } else {
                Err(format!(
                    "disturbance family {name}: {what} = [{lo:e}, {hi:e}] must be finite with 0 < lo <= hi"
                ))
            }
        };
        match *self {
            Self::Sines { frequency, .. } => range("frequency", frequency),
            Self::Square { period, .. } => range("period", period),
            Self::PiecewiseConstant { interval, .. } => {
                if interval.is_finite() && interval > 0.0 {
                    Ok(())
                } else {
                    Err(format!(
                        "disturbance family {name}: interval = {interval:e} must be finite and > 0"
                    ))
                }
            }
        }
    }

    /// The number of a member's parameters ([`DisturbanceFamily::from_unit`]):
    /// sines 3 (amplitude, frequency, phase), square 2 (period, phase),
    /// piecewise-constant 1 (the seed).
    pub const fn dimension(&self) -> usize {
        match self {
            Self::Sines { .. } => 3,
            Self::Square { .. } => 2,
            Self::PiecewiseConstant { .. } => 1,
        }
    }

    /// The member at the point `u` of the unit cube `[0, 1]^dimension`
    /// (coordinates past `u`'s end are 0, values clamped to `[0, 1]`, NaN
    /// read as 0): sines `a = u₀ L`, `f = f_lo + u₁ (f_hi − f_lo)`,
    /// `φ = 2π u₂` (as [`BuiltinDisturbance::Sine`], period `1/f`); square
    /// `P = P_lo + u₀ (P_hi − P_lo)`, `φ = 2π u₁`; piecewise-constant the
    /// seed `floor(u₀ · 2³²)` (at most `2³² − 1`).
    pub fn from_unit(&self, u: &[f64]) -> BuiltinDisturbance {
        let at = |i: usize| {
            let v = u.get(i).copied().unwrap_or(0.0);
            if v.is_nan() {
                0.0
            } else {
                v.clamp(0.0, 1.0)
            }
        };
        let lerp = |[lo, hi]: [f64; 2], s: f64| lo + s * (hi - lo);
        match *self {
            Self::Sines { bound, frequency } => BuiltinDisturbance::Sine {
                amplitude: at(0) * bound,
                period: 1.0 / lerp(frequency, at(1)),
                phase: 2.0 * PI * at(2),
            },
            Self::Square { bound, period } => BuiltinDisturbance::Square {
                amplitude: bound,
                period: lerp(period, at(0)),
                phase: 2.0 * PI * at(1),
            },
            Self::PiecewiseConstant { bound, interval } => BuiltinDisturbance::PiecewiseConstant {
                bound,
                interval,
                seed: (at(0) * SEED_SPAN).min(SEED_SPAN - 1.0) as u64,
            },
        }
    }

    /// The unit-cube point of member `index` for `seed`: coordinate `k`
    /// uniform in `[0, 1)` from a counter-based hash of
    /// `(seed, index · dimension + k)`.
    pub fn unit_point(&self, seed: u64, index: usize) -> Vec<f64> {
        let d = self.dimension();
        let family_seed = splitmix64(seed ^ 0x6469_7374_6661_6d31);
        (0..d)
            .map(|k| {
                let idx = (index as i64).wrapping_mul(d as i64).wrapping_add(k as i64);
                0.5 * (uniform_pm1(family_seed, idx) + 1.0)
            })
            .collect()
    }

    /// Member `index` for `seed`: [`DisturbanceFamily::from_unit`] at
    /// [`DisturbanceFamily::unit_point`].
    pub fn member(&self, seed: u64, index: usize) -> BuiltinDisturbance {
        self.from_unit(&self.unit_point(seed, index))
    }

    /// The first `count` members for `seed` (a prefix is stable in
    /// `count`).
    pub fn members(&self, count: usize, seed: u64) -> Vec<BuiltinDisturbance> {
        (0..count).map(|j| self.member(seed, j)).collect()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::disturbance::Disturbance;

    const SINES: DisturbanceFamily = DisturbanceFamily::Sines {
        bound: 1.5,
        frequency: [0.1, 2.0],
    };
    const SQUARE: DisturbanceFamily = DisturbanceFamily::Square {
        bound: 0.5,
        period: [1.0, 4.0],
    };
    const PIECES: DisturbanceFamily = DisturbanceFamily::PiecewiseConstant {
        bound: 2.0,
        interval: 0.25,
    };

    #[test]
    fn the_square_wave_has_the_sign_of_its_sine() {
        let d = BuiltinDisturbance::Square {
            amplitude: 0.5,
            period: 2.0,
            phase: 0.3,
        };
        for i in 0..2000 {
            let t = -3.0 + i as f64 * 0.00731;
            let s = (2.0 * PI * t / 2.0 + 0.3).sin();
            // Away from the zeros (where rounding of the two forms differs).
            if s.abs() > 1e-9 {
                assert_eq!(d.eval(t), if s > 0.0 { 0.5 } else { -0.5 }, "t = {t}");
            }
        }
        assert!(d.validate().is_ok());
        assert_eq!(d.bound(), 0.5);
    }

    #[test]
    fn a_piecewise_constant_signal_is_constant_on_each_piece() {
        let d = BuiltinDisturbance::PiecewiseConstant {
            bound: 2.0,
            interval: 0.25,
            seed: 9,
        };
        let mut values = Vec::new();
        for k in 0..400 {
            let a = d.eval(k as f64 * 0.25);
            assert_eq!(a, d.eval(k as f64 * 0.25 + 0.2));
            assert_eq!(a, 2.0 * uniform_pm1(9, k));
            assert!(a.abs() <= 2.0);
            values.push(a);
        }
        // 400 pieces, uniform in [-2, 2): both outer quarters are used
        // (missing one has chance 2·0.75^400).
        assert!(values.iter().any(|v| *v > 1.0) && values.iter().any(|v| *v < -1.0));
    }

    #[test]
    fn members_are_reproducible_bounded_and_fill_their_ranges() {
        for fam in [SINES, SQUARE, PIECES] {
            assert!(fam.validate().is_ok());
            let a = fam.members(200, 7);
            assert_eq!(a, fam.members(200, 7), "{}", fam.name());
            assert_ne!(a, fam.members(200, 8), "{}", fam.name());
            assert_eq!(fam.members(20, 7), a[..20].to_vec());
            for d in &a {
                assert!(d.validate().is_ok());
                assert!(d.bound() <= fam.bound());
                for i in 0..50 {
                    assert!(d.eval(i as f64 * 0.37).abs() <= fam.bound());
                }
            }
        }
        let sines = SINES.members(500, 3);
        let amps: Vec<f64> = sines.iter().map(|d| d.bound()).collect();
        assert!(amps.iter().all(|a| *a <= 1.5) && amps.iter().any(|a| *a > 1.4));
        for d in &sines {
            if let BuiltinDisturbance::Sine { period, phase, .. } = *d {
                assert!((1.0 / period) >= 0.1 - 1e-12 && (1.0 / period) <= 2.0 + 1e-12);
                assert!((0.0..2.0 * PI).contains(&phase));
            }
        }
        for d in SQUARE.members(100, 1) {
            assert_eq!(d.bound(), 0.5, "a square wave is at the bound");
        }
    }

    #[test]
    fn from_unit_maps_the_corners_to_the_ranges_ends() {
        assert_eq!(
            SINES.from_unit(&[1.0, 1.0, 0.0]),
            BuiltinDisturbance::Sine {
                amplitude: 1.5,
                period: 0.5,
                phase: 0.0
            }
        );
        assert_eq!(
            SQUARE.from_unit(&[0.0, 0.5]),
            BuiltinDisturbance::Square {
                amplitude: 0.5,
                period: 1.0,
                phase: PI
            }
        );
        // Out-of-cube and NaN coordinates are clamped.
        assert_eq!(
            SQUARE.from_unit(&[7.0, f64::NAN]),
            SQUARE.from_unit(&[1.0, 0.0])
        );
        assert!(matches!(
            PIECES.from_unit(&[1.0]),
            BuiltinDisturbance::PiecewiseConstant {
                seed: 4_294_967_295,
                ..
            }
        ));
    }

    #[test]
    fn invalid_families_name_the_parameter() {
        let bad = DisturbanceFamily::Sines {
            bound: 1.0,
            frequency: [2.0, 1.0],
        };
        assert!(bad.validate().is_err_and(|m| m.contains("frequency")));
        let bad = DisturbanceFamily::Square {
            bound: f64::NAN,
            period: [1.0, 1.0],
        };
        assert!(bad.validate().is_err_and(|m| m.contains("bound")));
        let bad = DisturbanceFamily::PiecewiseConstant {
            bound: 1.0,
            interval: 0.0,
        };
        assert!(bad.validate().is_err_and(|m| m.contains("interval")));
        let t: DisturbanceFamily =
            toml::from_str("kind = \"sines\"\nbound = 1.0\nfrequency = [0.1, 1.0]").unwrap();
        assert_eq!(
            t,
            DisturbanceFamily::Sines {
                bound: 1.0,
                frequency: [0.1, 1.0]
            }
        );
    }
}
