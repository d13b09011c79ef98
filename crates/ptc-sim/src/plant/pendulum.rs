//! The damped pendulum, a native [`NormalForm`] plant.

use super::error::{check_parameters, PlantError, PlantFault};
use super::normal_form::NormalForm;
use nalgebra::SVector;

/// A damped pendulum driven by a torque at its pivot:
/// `m l² θ'' + b θ' + m g₀ l sin θ = τ + δ`, state `x = (θ, θ')` (rad,
/// rad/s), input `u = τ` (N·m), `δ` a disturbance torque (N·m). In normal
/// form `f = −(g₀/l) sin θ − b θ'/(m l²)`, `g = 1/(m l²)` (constant, so
/// `g_min = g`), `π = δ/(m l²)`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pendulum {
    /// The bob's mass `m` (kg).
    pub mass: f64,
    /// The rod's length `l` (m).
    pub length: f64,
    /// The viscous friction at the pivot `b` (N·m·s/rad).
    pub damping: f64,
    /// The gravity `g₀` (m/s²).
    #[serde(default = "standard_gravity")]
    pub gravity: f64,
}

/// The standard gravity, 9.80665 m/s².
pub fn standard_gravity() -> f64 {
    9.80665
}

impl Pendulum {
    /// The worked example's pendulum: `m = 1 kg`, `l = 0.5 m`,
    /// `b = 0.1 N·m·s/rad`, `g₀ = 9.80665 m/s²`.
    pub fn example() -> Self {
        Self {
            mass: 1.0,
            length: 0.5,
            damping: 0.1,
            gravity: standard_gravity(),
        }
    }

    /// Checks the parameters: `m`, `l` finite and > 0, `b`, `g₀` finite and >= 0.
    pub fn validate(&self) -> Result<Self, PlantError> {
        check_parameters(&[
            ("mass", self.mass, true),
            ("length", self.length, true),
            ("damping", self.damping, false),
            ("gravity", self.gravity, false),
        ])?;
        Ok(*self)
    }

    /// `m l²` (kg·m²).
    pub fn inertia(&self) -> f64 {
        self.mass * self.length * self.length
    }
}

/// The pendulum is of order 2; at another order `N` (which the run-time
/// layer rejects first, [`PlantError::DimensionMismatch`]) `θ` and `θ'` are
/// the first two states.
impl<const N: usize> NormalForm<N> for Pendulum {
    fn f_g(&self, _t: f64, x: &SVector<f64, N>) -> Result<(f64, f64), PlantFault> {
        let ml2 = self.inertia();
        let theta = x.get(0).copied().unwrap_or(0.0);
        let omega = x.get(1).copied().unwrap_or(0.0);
        let f = -(self.gravity / self.length) * theta.sin() - self.damping * omega / ml2;
        Ok((f, 1.0 / ml2))
    }

    fn g_min(&self) -> f64 {
        // g is constant: its own value, less a rounding margin.
        (1.0 - 1e-12) / self.inertia()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn normal_form_is_newtons_law() {
        let p = Pendulum::example();
        let x = SVector::<f64, 2>::new(0.3, -1.2);
        let (f, g) = NormalForm::<2>::f_g(&p, 0.0, &x).unwrap();
        let tau = 0.7;
        // θ'' from m l² θ'' = τ − b θ' − m g₀ l sin θ, computed directly.
        let m = 1.0;
        let l = 0.5;
        let direct = (tau - 0.1 * -1.2 - m * 9.80665 * l * 0.3f64.sin()) / (m * l * l);
        assert!((f + g * tau - direct).abs() < 1e-13);
        assert!(Pendulum { mass: 0.0, ..p }.validate().is_err());
        assert!(Pendulum {
            damping: f64::NAN,
            ..p
        }
        .validate()
        .is_err());
    }
}
