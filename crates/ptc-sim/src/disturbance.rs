//! Matched disturbances `δ(t)`, `|δ| <= L`: a trait, closures, and a small
//! menu of built-ins (the `ptc simulate` config's `disturbance` table).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

mod family;

pub use family::DisturbanceFamily;

/// A disturbance `δ(t)` entering with the control: `x_n' = u + δ(t)`.
pub trait Disturbance: Sync {
    /// `δ(t)`.
    fn eval(&self, t: f64) -> f64;
    /// `true` if `δ ≡ 0` (then a continuous law can hold the origin, and the
    /// simulator may stop integrating once the state has converged).
    fn is_zero(&self) -> bool {
        false
    }
}

impl<F: Fn(f64) -> f64 + Sync> Disturbance for F {
    fn eval(&self, t: f64) -> f64 {
        self(t)
    }
}

/// The built-in disturbances.
///
/// Serde reads and writes them as a table tagged by `kind` (`"zero"`,
/// `"sine"`, `"constant"`, `"random"`, `"square"`, `"piecewise_constant"`)
/// with the variant's fields, `phase` and
/// `seed` defaulting to 0, unknown fields rejected: the `ptc` command's
/// `[disturbance]` table (`docs/config.md`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BuiltinDisturbance {
    /// `δ ≡ 0`.
    #[default]
    Zero,
    /// `δ = amplitude · sin(2π t / period + phase)` (Ex:Polyakov: amplitude 1, period 5).
    Sine {
        /// Amplitude (`= L`).
        amplitude: f64,
        /// Period.
        period: f64,
        /// Phase in radians.
        #[serde(default)]
        phase: f64,
    },
    /// `δ ≡ value`.
    Constant {
        /// The value.
        value: f64,
    },
    /// A seeded bounded random signal: piecewise linear between knots every
    /// `interval` time units, knot values uniform in `[−bound, bound]` from a
    /// counter-based hash of `(seed, knot index)` — continuous, reproducible,
    /// independent of evaluation order (safe for adaptive solvers and threads).
    Random {
        /// `L`.
        bound: f64,
        /// Knot spacing.
        interval: f64,
        /// Seed.
        #[serde(default)]
        seed: u64,
    },
    /// A square wave at the bound: `δ = amplitude` where
    /// `sin(2π t / period + phase) >= 0`, `−amplitude` where it is negative
    /// (the sign of that sine, `+1` at its zeros).
    Square {
        /// Amplitude (`= L`).
        amplitude: f64,
        /// Period.
        period: f64,
        /// Phase in radians.
        #[serde(default)]
        phase: f64,
    },
    /// A seeded random piecewise-constant signal: `δ = bound · r_k` on
    /// `[k·interval, (k+1)·interval)`, `r_k` uniform in `[−1, 1)` from a
    /// counter-based hash of `(seed, k)` (reproducible, independent of
    /// evaluation order).
    PiecewiseConstant {
        /// `L`.
        bound: f64,
        /// The length of each constant piece.
        interval: f64,
        /// Seed.
        #[serde(default)]
        seed: u64,
    },
}

impl BuiltinDisturbance {
    /// The bound `L` with `|δ(t)| <= L`.
    pub fn bound(&self) -> f64 {
        match *self {
            Self::Zero => 0.0,
            Self::Sine { amplitude, .. } => amplitude.abs(),
            Self::Constant { value } => value.abs(),
            Self::Random { bound, .. } => bound.abs(),
            Self::Square { amplitude, .. } => amplitude.abs(),
            Self::PiecewiseConstant { bound, .. } => bound.abs(),
        }
    }

    /// Checks the parameters (finite; `period`, `interval > 0`).
    pub fn validate(&self) -> Result<(), String> {
        let ok = match *self {
            Self::Zero => true,
            Self::Sine {
                amplitude,
                period,
                phase,
            } => amplitude.is_finite() && phase.is_finite() && period.is_finite() && period > 0.0,
            Self::Constant { value } => value.is_finite(),
            Self::Random {
                bound, interval, ..
            }
            | Self::PiecewiseConstant {
                bound, interval, ..
            } => bound.is_finite() && interval.is_finite() && interval > 0.0,
            Self::Square {
                amplitude,
                period,
                phase,
            } => amplitude.is_finite() && phase.is_finite() && period.is_finite() && period > 0.0,
        };
        if ok {
            Ok(())
        } else {
            Err(format!(
                "invalid disturbance {self:?}: parameters must be finite, period/interval > 0"
            ))
        }
    }
}

/// SplitMix64: a counter-based 64-bit hash.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform sample in `[−1, 1]` for `(seed, index)`.
pub(crate) fn uniform_pm1(seed: u64, index: i64) -> f64 {
    let h = splitmix64(seed ^ splitmix64(index as u64));
    // 53 random bits → [0, 1) → [−1, 1)
    ((h >> 11) as f64) * (2.0 / (1u64 << 53) as f64) - 1.0
}

impl Disturbance for BuiltinDisturbance {
    fn eval(&self, t: f64) -> f64 {
        match *self {
            Self::Zero => 0.0,
            Self::Sine {
                amplitude,
                period,
                phase,
            } => amplitude * (2.0 * PI * t / period + phase).sin(),
            Self::Constant { value } => value,
            Self::Random {
                bound,
                interval,
                seed,
            } => {
                let s = t / interval;
                let k = s.floor();
                let frac = s - k;
                let k = k as i64;
                let a = uniform_pm1(seed, k);
                let b = uniform_pm1(seed, k.wrapping_add(1));
                bound * (a + (b - a) * frac)
            }
            Self::Square {
                amplitude,
                period,
                phase,
            } => {
                // The fraction of the period past the sine's last upward
                // zero: the sine is >= 0 on [0, 1/2).
                let cycle = (t / period + phase / (2.0 * PI)).rem_euclid(1.0);
                if cycle < 0.5 {
                    amplitude
                } else {
                    -amplitude
                }
            }
            Self::PiecewiseConstant {
                bound,
                interval,
                seed,
            } => bound * uniform_pm1(seed, (t / interval).floor() as i64),
        }
    }
    fn is_zero(&self) -> bool {
        match *self {
            Self::Zero => true,
            Self::Sine { amplitude, .. } => amplitude == 0.0,
            Self::Constant { value } => value == 0.0,
            Self::Random { bound, .. } | Self::PiecewiseConstant { bound, .. } => bound == 0.0,
            Self::Square { amplitude, .. } => amplitude == 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_respect_their_bounds() {
        let d = BuiltinDisturbance::Random {
            bound: 2.0,
            interval: 0.1,
            seed: 7,
        };
        let mut max = 0.0f64;
        for i in 0..10_000 {
            let v = d.eval(i as f64 * 0.0037 - 5.0);
            assert!(v.abs() <= 2.0);
            max = max.max(v.abs());
        }
        assert!(
            max > 1.5,
            "the random signal should use its range, max {max}"
        );
        let s = BuiltinDisturbance::Sine {
            amplitude: 1.0,
            period: 5.0,
            phase: 0.0,
        };
        assert!((s.eval(1.25) - 1.0).abs() < 1e-15);
        assert!(BuiltinDisturbance::Zero.is_zero());
        assert!(s.validate().is_ok());
        assert!(BuiltinDisturbance::Sine {
            amplitude: 1.0,
            period: 0.0,
            phase: 0.0
        }
        .validate()
        .is_err());
    }

    #[test]
    fn random_is_reproducible_and_continuous() {
        let d = BuiltinDisturbance::Random {
            bound: 1.0,
            interval: 1.0,
            seed: 42,
        };
        assert_eq!(d.eval(3.3), d.eval(3.3));
        assert!((d.eval(4.0 - 1e-12) - d.eval(4.0)).abs() < 1e-9);
    }

    #[test]
    #[allow(clippy::unwrap_used)]
    fn serde_round_trip_in_the_config_spelling() {
        let all = [
            BuiltinDisturbance::Zero,
            BuiltinDisturbance::Sine {
                amplitude: 1.0,
                period: 5.0,
                phase: 0.25,
            },
            BuiltinDisturbance::Constant { value: -0.5 },
            BuiltinDisturbance::Random {
                bound: 2.0,
                interval: 0.1,
                seed: 7,
            },
        ];
        for d in all {
            let text = toml::to_string(&d).unwrap();
            let back: BuiltinDisturbance = toml::from_str(&text).unwrap();
            assert_eq!(back, d, "{text}");
        }
        let sine: BuiltinDisturbance =
            toml::from_str("kind = \"sine\"\namplitude = 1\nperiod = 5").unwrap();
        assert_eq!(
            sine,
            BuiltinDisturbance::Sine {
                amplitude: 1.0,
                period: 5.0,
                phase: 0.0
            }
        );
        let random: BuiltinDisturbance =
            toml::from_str("kind = \"random\"\nbound = 1.0\ninterval = 0.5").unwrap();
        assert_eq!(
            random,
            BuiltinDisturbance::Random {
                bound: 1.0,
                interval: 0.5,
                seed: 0
            }
        );
        assert_eq!(BuiltinDisturbance::default(), BuiltinDisturbance::Zero);
    }

    #[test]
    fn serde_rejects_unknown_fields_and_kinds() {
        let extra =
            toml::from_str::<BuiltinDisturbance>("kind = \"constant\"\nvalue = 1\nvalu = 2");
        assert!(extra
            .map_err(|e| e.to_string())
            .is_err_and(|m| m.contains("unknown field")));
        assert!(toml::from_str::<BuiltinDisturbance>("kind = \"square\"").is_err());
        assert!(toml::from_str::<BuiltinDisturbance>("kind = \"sine\"\namplitude = 1").is_err());
    }
}
