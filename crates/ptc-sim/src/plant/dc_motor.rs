//! The DC motor, a native third-order linear plant.

use super::error::{check_parameters, PlantError};
use super::linear::Linear;
use nalgebra::{Matrix3, Vector3};

/// An armature-controlled DC motor with a rigid load:
/// `J θ'' = K_t i − b θ'`, `L i' = V − R i − K_e θ'`, state
/// `x = (θ, ω, i)` (rad, rad/s, A), input `u = V` (V); a disturbance `δ` is
/// a voltage at the armature. As `x' = A x + b (u + δ)`:
///
/// ```text
/// A = [0 1 0; 0 −b/J K_t/J; 0 −K_e/L −R/L],  b = (0, 0, 1/L)
/// ```
///
/// not in chain form; `θ` is a flat output (`γ = K_t/(J L)`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DcMotor {
    /// Armature resistance `R` (Ω).
    pub resistance: f64,
    /// Armature inductance `L` (H).
    pub inductance: f64,
    /// Rotor (and load) inertia `J` (kg·m²).
    pub inertia: f64,
    /// Viscous friction `b` (N·m·s/rad).
    pub friction: f64,
    /// Torque constant `K_t` (N·m/A).
    pub torque_constant: f64,
    /// Back-EMF constant `K_e` (V·s/rad).
    pub back_emf_constant: f64,
}

impl DcMotor {
    /// The worked example's motor, the DC motor of Messner and Tilbury's
    /// *Control Tutorials for MATLAB and Simulink* ("DC Motor Speed: System
    /// Modeling"): `R = 1 Ω`, `L = 0.5 H`, `J = 0.01 kg·m²`,
    /// `b = 0.1 N·m·s/rad`, `K_t = K_e = 0.01` (N·m/A, V·s/rad).
    pub fn example() -> Self {
        Self {
            resistance: 1.0,
            inductance: 0.5,
            inertia: 0.01,
            friction: 0.1,
            torque_constant: 0.01,
            back_emf_constant: 0.01,
        }
    }

    /// The parameters checked: `R`, `L`, `J`, `K_t` finite and > 0, `b`,
    /// `K_e` finite and >= 0.
    pub fn validate(&self) -> Result<Self, PlantError> {
        check_parameters(&[
            ("resistance", self.resistance, true),
            ("inductance", self.inductance, true),
            ("inertia", self.inertia, true),
            ("friction", self.friction, false),
            ("torque_constant", self.torque_constant, true),
            ("back_emf_constant", self.back_emf_constant, false),
        ])?;
        Ok(*self)
    }

    /// `(A, b)` (see the type's docs).
    pub fn matrices(&self) -> (Matrix3<f64>, Vector3<f64>) {
        let (j, l) = (self.inertia, self.inductance);
        let a = Matrix3::new(
            0.0,
            1.0,
            0.0,
            0.0,
            -self.friction / j,
            self.torque_constant / j,
            0.0,
            -self.back_emf_constant / l,
            -self.resistance / l,
        );
        (a, Vector3::new(0.0, 0.0, 1.0 / l))
    }

    /// The motor as a [`Linear`] plant (parameters validated).
    pub fn plant(&self) -> Result<Linear<3>, PlantError> {
        let (a, b) = self.validate()?.matrices();
        Linear::new(a, b)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use crate::plant::Plant;

    #[test]
    fn state_equations_are_the_motors() {
        let m = DcMotor::example();
        let p = m.plant().unwrap();
        let x = Vector3::new(0.2, 1.5, -0.3);
        let volts = 2.0;
        let xd = p.dynamics(0.0, &x, volts, 0.0).unwrap();
        // J ω' = K_t i − b ω and L i' = V − R i − K_e ω, by hand.
        let omega_dot = (0.01 * -0.3 - 0.1 * 1.5) / 0.01;
        let i_dot = (2.0 - 1.0 * -0.3 - 0.01 * 1.5) / 0.5;
        assert!((xd - Vector3::new(1.5, omega_dot, i_dot)).amax() < 1e-14);
        // θ is flat with γ = K_t/(J L) = 2.
        assert!((p.reference_scale().unwrap() - 0.5).abs() < 1e-15);
        let bad = DcMotor {
            inductance: -1.0,
            ..m
        };
        assert!(matches!(
            bad.plant(),
            Err(PlantError::Parameter {
                name: "inductance",
                ..
            })
        ));
    }
}
