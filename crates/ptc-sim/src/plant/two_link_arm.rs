//! The two-link planar arm, a native plant of two chains (computed torque).

use super::error::{check_parameters, PlantError, PlantFault};
use super::multi_plant::MultiChainPlant;
use nalgebra::{Matrix2, Vector2, Vector4};

/// A planar two-link arm in a vertical plane (Spong, Hutchinson and
/// Vidyasagar, *Robot Modeling and Control*, §7.4.1, the planar elbow):
/// `M(q) q'' + c(q, q') + g(q) = τ`, joint angles `q = (q1, q2)` (rad,
/// `q1` from the horizontal, `q2` relative to link 1), torques `τ` (N·m).
///
/// ```text
/// M11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos q2) + I1 + I2
/// M12 = m2 (lc2² + l1 lc2 cos q2) + I2,    M22 = m2 lc2² + I2
/// h   = −m2 l1 lc2 sin q2:  c = (h (2 q1' q2' + q2'²), −h q1'²)
/// g   = ((m1 lc1 + m2 l1) g₀ cos q1 + m2 lc2 g₀ cos(q1 + q2), m2 lc2 g₀ cos(q1 + q2))
/// ```
///
/// The state is chain-major, `x = (q1, q1', q2, q2')`: two chains of order
/// 2. The computed torque `τ = M(q) v + c + g` is the multivariable normal
/// form's `u = G⁻¹(v − f)` (`G = M⁻¹`, `f = −M⁻¹(c + g)`), giving `q'' = v`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TwoLinkArm {
    /// Link masses `m1`, `m2` (kg).
    pub masses: [f64; 2],
    /// Link lengths `l1`, `l2` (m).
    pub lengths: [f64; 2],
    /// Distances of the links' centres of mass from their joints `lc1`,
    /// `lc2` (m).
    pub centers: [f64; 2],
    /// The links' inertias about their centres of mass `I1`, `I2` (kg·m²).
    pub inertias: [f64; 2],
    /// The gravity `g₀` (m/s²).
    #[serde(default = "super::pendulum::standard_gravity")]
    pub gravity: f64,
}

impl TwoLinkArm {
    /// The worked example's arm: two uniform 1 kg, 1 m links
    /// (`lc = 0.5 m`, `I = m l²/12 = 1/12 kg·m²`), `g₀ = 9.80665 m/s²`.
    pub fn example() -> Self {
        Self {
            masses: [1.0, 1.0],
            lengths: [1.0, 1.0],
            centers: [0.5, 0.5],
            inertias: [1.0 / 12.0, 1.0 / 12.0],
            gravity: super::pendulum::standard_gravity(),
        }
    }

    /// The parameters checked: masses, lengths finite and > 0, centres,
    /// inertias and gravity finite and >= 0.
    pub fn validate(&self) -> Result<Self, PlantError> {
        let [m1, m2] = self.masses;
        let [l1, l2] = self.lengths;
        let [c1, c2] = self.centers;
        let [i1, i2] = self.inertias;
        check_parameters(&[
            ("masses[0]", m1, true),
            ("masses[1]", m2, true),
            ("lengths[0]", l1, true),
            ("lengths[1]", l2, true),
            ("centers[0]", c1, false),
            ("centers[1]", c2, false),
            ("inertias[0]", i1, false),
            ("inertias[1]", i2, false),
            ("gravity", self.gravity, false),
        ])?;
        Ok(*self)
    }

    /// `M(q)`.
    pub fn inertia_matrix(&self, q2: f64) -> Matrix2<f64> {
        let [m1, m2] = self.masses;
        let [l1, _] = self.lengths;
        let [c1, c2] = self.centers;
        let [i1, i2] = self.inertias;
        let cos2 = q2.cos();
        let m11 = m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * cos2) + i1 + i2;
        let m12 = m2 * (c2 * c2 + l1 * c2 * cos2) + i2;
        let m22 = m2 * c2 * c2 + i2;
        Matrix2::new(m11, m12, m12, m22)
    }

    /// `c(q, q') + g(q)` at the chain-major state `x`.
    pub fn bias(&self, x: &Vector4<f64>) -> Vector2<f64> {
        let [m1, m2] = self.masses;
        let [l1, _] = self.lengths;
        let [c1, c2] = self.centers;
        let (q1, dq1, q2, dq2) = (x.x, x.y, x.z, x.w);
        let h = -m2 * l1 * c2 * q2.sin();
        let g0 = self.gravity;
        let g2 = m2 * c2 * g0 * (q1 + q2).cos();
        let g1 = (m1 * c1 + m2 * l1) * g0 * q1.cos() + g2;
        Vector2::new(h * (2.0 * dq1 * dq2 + dq2 * dq2) + g1, -h * dq1 * dq1 + g2)
    }

    /// The computed torque `τ = M(q) v + c + g` for the joint accelerations
    /// `v` at `x`.
    pub fn computed_torque(&self, x: &Vector4<f64>, v: &Vector2<f64>) -> Vector2<f64> {
        self.inertia_matrix(x.z) * v + self.bias(x)
    }

    /// `q'' = M(q)⁻¹ (τ − c − g)`; [`PlantError::SingularDecoupling`] if
    /// `M` is singular or not finite (`t` names the time).
    pub fn accelerations(
        &self,
        t: f64,
        x: &Vector4<f64>,
        tau: &Vector2<f64>,
    ) -> Result<Vector2<f64>, PlantError> {
        let m = self.inertia_matrix(x.z);
        let rhs = tau - self.bias(x);
        let det = m.determinant();
        // M is symmetric positive definite for physical parameters; a
        // determinant at rounding level of its entries is singular.
        let scale = m.amax() * m.amax();
        if !(det.is_finite() && det > 1e-14 * scale && rhs.iter().all(|v| v.is_finite())) {
            return Err(PlantError::SingularDecoupling { t });
        }
        let inv = Matrix2::new(m.m22, -m.m12, -m.m21, m.m11) / det;
        Ok(inv * rhs)
    }
}

/// The chain-major state `(q1, q1', q2, q2')` of a slice (0 past its end).
fn state(x: &[f64]) -> Vector4<f64> {
    Vector4::from_fn(|i, _| x.get(i).copied().unwrap_or(0.0))
}

/// The pair of a slice (0 past its end).
fn pair(v: &[f64]) -> Vector2<f64> {
    Vector2::from_fn(|i, _| v.get(i).copied().unwrap_or(0.0))
}

/// Copies `from` into the front of `to`.
fn write(to: &mut [f64], from: &Vector2<f64>) {
    for (o, v) in to.iter_mut().zip(from.iter()) {
        *o = *v;
    }
}

/// Two chains of order 2: `u = τ = M(q) v + c + g` (the computed torque)
/// and `a(x, τ) = M(q)⁻¹ (τ − c − g)`.
impl MultiChainPlant for TwoLinkArm {
    fn chains(&self) -> usize {
        2
    }
    fn order(&self) -> usize {
        2
    }
    fn feedback(&self, _t: f64, x: &[f64], v: &[f64], u: &mut [f64]) -> Result<(), PlantFault> {
        write(u, &self.computed_torque(&state(x), &pair(v)));
        Ok(())
    }
    fn top_derivatives(
        &self,
        t: f64,
        x: &[f64],
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), PlantFault> {
        write(out, &self.accelerations(t, &state(x), &pair(u))?);
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn computed_torque_gives_the_asked_accelerations() {
        let arm = TwoLinkArm::example();
        let x = Vector4::new(0.4, -0.7, 1.1, 0.3);
        let v = Vector2::new(2.0, -3.0);
        let tau = arm.computed_torque(&x, &v);
        let qdd = arm.accelerations(0.0, &x, &tau).unwrap();
        assert!((qdd - v).amax() < 1e-13);
    }

    #[test]
    fn energy_is_conserved_without_torque_or_gravity() {
        // d/dt (½ q'ᵀ M q') = q'ᵀ(τ − c − g) + ½ q'ᵀ Ṁ q' = 0 for τ = 0,
        // g₀ = 0 (skew symmetry of Ṁ − 2C): checked by a central difference.
        let arm = TwoLinkArm {
            gravity: 0.0,
            ..TwoLinkArm::example()
        };
        let energy = |x: &Vector4<f64>| {
            let dq = Vector2::new(x.y, x.w);
            0.5 * dq.dot(&(arm.inertia_matrix(x.z) * dq))
        };
        let x = Vector4::new(0.2, 1.3, -0.8, -0.6);
        let f = |x: &Vector4<f64>| {
            let a = arm.accelerations(0.0, x, &Vector2::zeros()).unwrap();
            Vector4::new(x.y, a.x, x.w, a.y)
        };
        let h = 1e-6;
        let rate = (energy(&(x + f(&x) * h)) - energy(&(x - f(&x) * h))) / (2.0 * h);
        assert!(rate.abs() < 1e-8, "dE/dt = {rate}");
        assert!(energy(&x) > 0.1);
    }

    #[test]
    fn bad_parameters_are_named() {
        let arm = TwoLinkArm {
            masses: [1.0, f64::NAN],
            ..TwoLinkArm::example()
        };
        assert!(matches!(
            arm.validate(),
            Err(PlantError::Parameter {
                name: "masses[1]",
                ..
            })
        ));
    }
}
