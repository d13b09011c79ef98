//! [`ReferenceSpec`]: the reference of a tracking run (serde: the `ptc`
//! command's `[reference]` table), and [`BuiltReference`], it validated.

use crate::plant::{PlantError, PlantFault, Polynomial, Reference, Sine, UserError};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The `[reference]` table, tagged by `kind`: `"none"` (the default:
/// regulation), `"sine"` (`amplitude`, `omega`, `phase`), `"polynomial"`
/// (`coeffs`, lowest degree first, and `t0`; one coefficient is a
/// set-point), or `"per_chain"` (`chains`, one reference per chain of a
/// plant with several); unknown fields rejected.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ReferenceSpec {
    /// No reference: regulation to the origin of the chain coordinates.
    #[default]
    None,
    /// `r = amplitude · sin(ω t + phase)`.
    Sine {
        /// The amplitude.
        amplitude: f64,
        /// `ω` (rad per time unit).
        omega: f64,
        /// The phase (rad).
        #[serde(default)]
        phase: f64,
    },
    /// `r = Σ c_j (t − t0)^j`.
    Polynomial {
        /// `c_0, c_1, …`.
        coeffs: Vec<f64>,
        /// The polynomial's time origin.
        #[serde(default)]
        t0: f64,
    },
    /// One reference per chain (a plant with several chains).
    PerChain {
        /// The chains' references, in order.
        chains: Vec<ReferenceSpec>,
    },
}

/// A user reference of run-time order on slices (a Python callable
/// `r(t) -> [r, r', …, r^(n)]`): fills `out[k] = r^(k)(t)` for
/// `k < out.len()`; its error comes out of the run unchanged.
pub trait SliceReference: Send + Sync {
    /// `out[k] = r^(k)(t)`.
    fn eval(&self, t: f64, out: &mut [f64]) -> Result<(), UserError>;
}

/// A validated reference.
#[derive(Clone, Default)]
pub enum BuiltReference {
    /// Regulation.
    #[default]
    None,
    /// A sine.
    Sine(Sine),
    /// A polynomial.
    Polynomial(Polynomial),
    /// A user reference.
    User(Arc<dyn SliceReference>),
    /// One per chain.
    PerChain(Vec<BuiltReference>),
}

impl core::fmt::Debug for BuiltReference {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            BuiltReference::None => f.write_str("None"),
            BuiltReference::Sine(s) => write!(f, "{s:?}"),
            BuiltReference::Polynomial(p) => write!(f, "{p:?}"),
            BuiltReference::User(_) => f.write_str("User"),
            BuiltReference::PerChain(v) => write!(f, "PerChain({v:?})"),
        }
    }
}

impl BuiltReference {
    /// `true` for regulation.
    pub fn is_none(&self) -> bool {
        matches!(self, BuiltReference::None)
    }

    /// The reference of chain `j` of `chains`: its own for
    /// [`BuiltReference::PerChain`] (which must have `chains` entries), the
    /// same one otherwise.
    pub fn chain(&self, j: usize, chains: usize) -> Result<&BuiltReference, PlantError> {
        match self {
            BuiltReference::PerChain(v) => {
                if v.len() != chains {
                    return Err(PlantError::DimensionMismatch {
                        what: "reference (chains)",
                        have: v.len(),
                        expected: chains,
                    });
                }
                v.get(j).ok_or(PlantError::DimensionMismatch {
                    what: "reference (chains)",
                    have: v.len(),
                    expected: chains,
                })
            }
            other => Ok(other),
        }
    }
}

impl Reference for BuiltReference {
    fn exact_derivatives(&self) -> bool {
        matches!(
            self,
            BuiltReference::None | BuiltReference::Sine(_) | BuiltReference::Polynomial(_)
        )
    }

    fn derivatives(&self, t: f64, out: &mut [f64]) -> Result<(), PlantFault> {
        match self {
            BuiltReference::None => {
                out.iter_mut().for_each(|o| *o = 0.0);
                Ok(())
            }
            BuiltReference::Sine(s) => s.derivatives(t, out),
            BuiltReference::Polynomial(p) => p.derivatives(t, out),
            BuiltReference::User(u) => u.eval(t, out).map_err(PlantFault::User),
            // A per-chain reference is split by the run before use.
            BuiltReference::PerChain(_) => {
                Err(PlantError::UnsupportedMode("a per-chain reference for a single chain").into())
            }
        }
    }
}

/// The first non-finite value of `values`, named `name`.
fn finite(name: &'static str, values: &[f64]) -> Result<(), PlantError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(&value) => Err(PlantError::Parameter {
            name,
            value,
            must: "finite",
        }),
        None => Ok(()),
    }
}

impl ReferenceSpec {
    /// The reference, validated (finite parameters, at least one
    /// coefficient).
    pub fn build(&self) -> Result<BuiltReference, PlantError> {
        Ok(match self {
            ReferenceSpec::None => BuiltReference::None,
            ReferenceSpec::Sine {
                amplitude,
                omega,
                phase,
            } => {
                finite("reference.amplitude", &[*amplitude])?;
                finite("reference.omega", &[*omega])?;
                finite("reference.phase", &[*phase])?;
                BuiltReference::Sine(Sine {
                    amplitude: *amplitude,
                    omega: *omega,
                    phase: *phase,
                })
            }
            ReferenceSpec::Polynomial { coeffs, t0 } => {
                if coeffs.is_empty() {
                    return Err(PlantError::DimensionMismatch {
                        what: "reference.coeffs",
                        have: 0,
                        expected: 1,
                    });
                }
                finite("reference.coeffs", coeffs)?;
                finite("reference.t0", &[*t0])?;
                BuiltReference::Polynomial(Polynomial {
                    coeffs: coeffs.clone(),
                    t0: *t0,
                })
            }
            ReferenceSpec::PerChain { chains } => BuiltReference::PerChain(
                chains
                    .iter()
                    .map(ReferenceSpec::build)
                    .collect::<Result<_, _>>()?,
            ),
        })
    }
}
