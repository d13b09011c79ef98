//! [`PlantSpec`]: a plant by its parameters (serde: the `ptc` command's
//! `[plant]` table), and [`BuiltPlant`], it validated.

use super::slice_plant::SliceNormalForm;
use crate::plant::{
    DcMotor, Linear, MultiChainPlant, MultiNormalForm, MultiNormalFormPlant, Pendulum, PlantError,
    TwoLinkArm,
};
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The `[plant]` table, tagged by `kind`: `"chain"` (the default),
/// `"linear"` (`a`, `b`), `"dc_motor"`, `"pendulum"`, `"two_link_arm"`
/// (each with its physical parameters, defaulting to the worked example's);
/// unknown fields rejected.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum PlantSpec {
    /// The chain of integrators `x_n' = u + δ`.
    #[default]
    Chain,
    /// `x' = A x + b (u + δ)`: `a` is `n` rows of `n`, `b` has `n` entries.
    Linear {
        /// `A`, row by row.
        a: Vec<Vec<f64>>,
        /// `b`.
        b: Vec<f64>,
    },
    /// The DC motor ([`DcMotor`], `n = 3`, `x = (θ, ω, i)`, `u` in volts).
    DcMotor(DcMotorTable),
    /// The damped pendulum ([`Pendulum`], `n = 2`, `u` a torque).
    Pendulum(PendulumTable),
    /// The two-link arm ([`TwoLinkArm`], two chains of `n = 2`,
    /// `x = (q1, q1', q2, q2')`, `u` the two torques).
    TwoLinkArm(TwoLinkArmTable),
}

/// [`DcMotor`]'s parameters, each defaulting to [`DcMotor::example`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DcMotorTable {
    /// `R` (Ω).
    pub resistance: f64,
    /// `L` (H).
    pub inductance: f64,
    /// `J` (kg·m²).
    pub inertia: f64,
    /// `b` (N·m·s/rad).
    pub friction: f64,
    /// `K_t` (N·m/A).
    pub torque_constant: f64,
    /// `K_e` (V·s/rad).
    pub back_emf_constant: f64,
}

impl Default for DcMotorTable {
    fn default() -> Self {
        let m = DcMotor::example();
        Self {
            resistance: m.resistance,
            inductance: m.inductance,
            inertia: m.inertia,
            friction: m.friction,
            torque_constant: m.torque_constant,
            back_emf_constant: m.back_emf_constant,
        }
    }
}

/// [`Pendulum`]'s parameters, each defaulting to [`Pendulum::example`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PendulumTable {
    /// `m` (kg).
    pub mass: f64,
    /// `l` (m).
    pub length: f64,
    /// `b` (N·m·s/rad).
    pub damping: f64,
    /// `g₀` (m/s²).
    pub gravity: f64,
}

impl Default for PendulumTable {
    fn default() -> Self {
        let p = Pendulum::example();
        Self {
            mass: p.mass,
            length: p.length,
            damping: p.damping,
            gravity: p.gravity,
        }
    }
}

/// [`TwoLinkArm`]'s parameters, each defaulting to [`TwoLinkArm::example`]'s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TwoLinkArmTable {
    /// `m1`, `m2` (kg).
    pub masses: [f64; 2],
    /// `l1`, `l2` (m).
    pub lengths: [f64; 2],
    /// `lc1`, `lc2` (m).
    pub centers: [f64; 2],
    /// `I1`, `I2` (kg·m²).
    pub inertias: [f64; 2],
    /// `g₀` (m/s²).
    pub gravity: f64,
}

impl Default for TwoLinkArmTable {
    fn default() -> Self {
        let a = TwoLinkArm::example();
        Self {
            masses: a.masses,
            lengths: a.lengths,
            centers: a.centers,
            inertias: a.inertias,
            gravity: a.gravity,
        }
    }
}

/// A validated plant of run-time order.
#[derive(Clone)]
pub enum BuiltPlant {
    /// The chain.
    Chain,
    /// `(A, b)` of order `n`, row-major `A`.
    Linear {
        /// The order.
        n: usize,
        /// `A`, row-major.
        a: Vec<f64>,
        /// `b`.
        b: Vec<f64>,
    },
    /// The DC motor.
    DcMotor(DcMotor),
    /// The pendulum.
    Pendulum(Pendulum),
    /// The two-link arm.
    TwoLinkArm(TwoLinkArm),
    /// A user normal form on slices (e.g. Python callables).
    NormalForm(Arc<dyn SliceNormalForm>),
    /// A user multivariable normal form of several chains (e.g. Python
    /// callables returning `f` and `G`).
    MultiNormalForm(Arc<dyn MultiNormalForm>),
}

impl core::fmt::Debug for BuiltPlant {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

impl BuiltPlant {
    /// The kind's name, as in the `[plant]` table (`"normal_form"` for a
    /// user plant).
    pub fn name(&self) -> &'static str {
        match self {
            BuiltPlant::Chain => "chain",
            BuiltPlant::Linear { .. } => "linear",
            BuiltPlant::DcMotor(_) => "dc_motor",
            BuiltPlant::Pendulum(_) => "pendulum",
            BuiltPlant::TwoLinkArm(_) => "two_link_arm",
            BuiltPlant::NormalForm(_) | BuiltPlant::MultiNormalForm(_) => "normal_form",
        }
    }

    /// The order of each chain the plant needs (`None`: any, the chain).
    pub fn chain_order(&self) -> Option<usize> {
        match self {
            BuiltPlant::Chain => None,
            BuiltPlant::Linear { n, .. } => Some(*n),
            BuiltPlant::DcMotor(_) => Some(3),
            BuiltPlant::Pendulum(_) | BuiltPlant::TwoLinkArm(_) => Some(2),
            BuiltPlant::NormalForm(p) => Some(p.n()),
            BuiltPlant::MultiNormalForm(p) => Some(p.order()),
        }
    }

    /// The number of chains (inputs): 2 for the arm, `m` for a user
    /// multivariable normal form, else 1.
    pub fn chains(&self) -> usize {
        match self {
            BuiltPlant::TwoLinkArm(_) => 2,
            BuiltPlant::MultiNormalForm(p) => p.chains(),
            _ => 1,
        }
    }

    /// `true` for a user plant (its calls may be Python's).
    pub fn is_user(&self) -> bool {
        matches!(
            self,
            BuiltPlant::NormalForm(_) | BuiltPlant::MultiNormalForm(_)
        )
    }

    /// `f` on the plant as a [`MultiChainPlant`], if it has several chains
    /// (the arm, a user multivariable normal form); `None` otherwise.
    pub fn with_multi<T>(&self, f: impl FnOnce(&dyn MultiChainPlant) -> T) -> Option<T> {
        match self {
            BuiltPlant::TwoLinkArm(a) => Some(f(a)),
            BuiltPlant::MultiNormalForm(p) => Some(f(&MultiNormalFormPlant::new(p.as_ref()))),
            _ => None,
        }
    }

    /// Checks the plant against the controller's order `n`: the plant's
    /// order must be `n` ([`PlantError::DimensionMismatch`], `"plant"`).
    pub fn check_order(&self, n: usize) -> Result<(), PlantError> {
        match self.chain_order() {
            Some(have) if have != n => Err(PlantError::DimensionMismatch {
                what: "plant",
                have,
                expected: n,
            }),
            _ => Ok(()),
        }
    }

    /// The state length for a controller of order `n`.
    pub fn state_len(&self, n: usize) -> usize {
        n * self.chains()
    }
}

/// The linear plant of order `N` from its row-major `a` and `b`
/// (ptc-core's transform: an uncontrollable or ill-conditioned pair is
/// [`PlantError::Core`]).
pub(super) fn linear<const N: usize>(a: &[f64], b: &[f64]) -> Result<Linear<N>, PlantError> {
    let am = SMatrix::<f64, N, N>::from_fn(|i, j| a.get(i * N + j).copied().unwrap_or(f64::NAN));
    let bv = SVector::<f64, N>::from_fn(|i, _| b.get(i).copied().unwrap_or(f64::NAN));
    Linear::new(am, bv)
}

/// Checks that `(a, b)` (row-major, order `n`) has ptc-core's transform.
fn check_controllable(n: usize, a: &[f64], b: &[f64]) -> Result<(), PlantError> {
    crate::with_n!(n, N => linear::<N>(a, b).map(|_| ()), _ => Ok(()))
}

impl PlantSpec {
    /// The plant, validated: `a` square and `b` of its size (named
    /// [`PlantError::DimensionMismatch`]), finite entries, the physical
    /// parameters in range, and a linear plant's (and the DC motor's) pair
    /// controllable and well conditioned ([`PlantError::Core`]).
    pub fn build(&self) -> Result<BuiltPlant, PlantError> {
        Ok(match self {
            PlantSpec::Chain => BuiltPlant::Chain,
            PlantSpec::Linear { a, b } => {
                let n = a.len();
                if n == 0 || n > crate::dispatch::N_MAX {
                    return Err(PlantError::DimensionMismatch {
                        what: "a",
                        have: n,
                        expected: n.clamp(1, crate::dispatch::N_MAX),
                    });
                }
                if let Some(row) = a.iter().find(|r| r.len() != n) {
                    return Err(PlantError::DimensionMismatch {
                        what: "a (a row)",
                        have: row.len(),
                        expected: n,
                    });
                }
                if b.len() != n {
                    return Err(PlantError::DimensionMismatch {
                        what: "b",
                        have: b.len(),
                        expected: n,
                    });
                }
                let a: Vec<f64> = a.iter().flatten().copied().collect();
                check_controllable(n, &a, b)?;
                BuiltPlant::Linear { n, a, b: b.clone() }
            }
            PlantSpec::DcMotor(m) => {
                let motor = DcMotor {
                    resistance: m.resistance,
                    inductance: m.inductance,
                    inertia: m.inertia,
                    friction: m.friction,
                    torque_constant: m.torque_constant,
                    back_emf_constant: m.back_emf_constant,
                }
                .validate()?;
                let (a, b) = motor.matrices();
                check_controllable(3, a.transpose().as_slice(), b.as_slice())?;
                BuiltPlant::DcMotor(motor)
            }
            PlantSpec::Pendulum(p) => BuiltPlant::Pendulum(
                Pendulum {
                    mass: p.mass,
                    length: p.length,
                    damping: p.damping,
                    gravity: p.gravity,
                }
                .validate()?,
            ),
            PlantSpec::TwoLinkArm(a) => BuiltPlant::TwoLinkArm(
                TwoLinkArm {
                    masses: a.masses,
                    lengths: a.lengths,
                    centers: a.centers,
                    inertias: a.inertias,
                    gravity: a.gravity,
                }
                .validate()?,
            ),
        })
    }
}
