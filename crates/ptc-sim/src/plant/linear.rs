//! [`Linear`]: a controllable single-input linear plant as a [`Plant`].

use super::error::{PlantError, PlantFault};
use super::plant_trait::Plant;
use super::zoh::zoh_matrices;
use nalgebra::{SMatrix, SVector};
use ptc_core::plant::LinearPlant;
use std::sync::OnceLock;

/// `(Φ, Γ)` of the exact zero-order-hold step.
type Zoh<const N: usize> = (SMatrix<f64, N, N>, SVector<f64, N>);

/// `x' = A x + b (u + δ)` with ptc-core's change of coordinates
/// ([`LinearPlant`]): `z = T x`, `u = v − k·z`, `π = δ` (the law's `L`
/// bounds `|δ|` itself, docs/method.md §9.2).
///
/// In continuous mode the closed loop is `z' = T (A x + b (u + δ))` at
/// `x = T⁻¹ z` under `u = v − k·z`: `T A T⁻¹` is the companion matrix with
/// last row `kᵀ` and `T b = e_n` (docs/method.md §9.2), so
/// `z' = (z_2, …, z_n, v + δ)`, the chain itself, and it is evaluated as
/// the chain's shift ([`Plant::chain_rhs`]); `x = T⁻¹ z` and `u` are formed
/// only where the run records them. A reference is on `x_1`, which must then
/// be a flat output (`z_1 = x_1/γ`, the first row of `T` is
/// `(1/γ, 0, …, 0)`).
///
/// The sampled loop steps it exactly ([`Plant::exact_step`]): `x⁺ = Φ x + Γ u`
/// with `Φ = e^{A h}`, `Γ = ∫₀ʰ e^{A s} ds b` (docs/method.md §9.2), computed
/// once for the first period asked for.
#[derive(Debug, Clone)]
pub struct Linear<const N: usize> {
    core: LinearPlant<f64, N>,
    /// `(h, Φ, Γ)` of the first period stepped (`None`: not representable).
    zoh: OnceLock<(f64, Option<Zoh<N>>)>,
}

impl<const N: usize> PartialEq for Linear<N> {
    fn eq(&self, other: &Self) -> bool {
        self.core == other.core
    }
}

impl<const N: usize> Linear<N> {
    /// The plant `(A, b)`; ptc-core's errors ([`PlantError::Core`]): an
    /// uncontrollable or ill-conditioned pair, a non-finite entry.
    pub fn new(a: SMatrix<f64, N, N>, b: SVector<f64, N>) -> Result<Self, PlantError> {
        let core = LinearPlant::new(a, b)?;
        Ok(Self {
            core,
            zoh: OnceLock::new(),
        })
    }

    /// The ptc-core plant (its `T`, `T⁻¹`, `k`, condition number).
    pub fn core(&self) -> &LinearPlant<f64, N> {
        &self.core
    }

    /// `z = T x`.
    #[inline]
    fn z(&self, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.core.transform() * x
    }
}

impl<const N: usize> Plant<N> for Linear<N> {
    #[inline]
    fn dynamics(
        &self,
        _t: f64,
        x: &SVector<f64, N>,
        u: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        Ok(self.core.a() * x + self.core.b() * (u + delta))
    }
    #[inline]
    fn to_chain(&self, _t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.z(x)
    }
    #[inline]
    fn to_plant(&self, _t: f64, z: &SVector<f64, N>) -> SVector<f64, N> {
        self.core.inverse_transform() * z
    }
    #[inline]
    fn feedback(&self, _t: f64, x: &SVector<f64, N>, v: f64) -> Result<f64, PlantFault> {
        Ok(v - self.core.feedback_gain().dot(&self.z(x)))
    }
    #[inline]
    fn chain_input(&self, _t: f64, x: &SVector<f64, N>, u: f64) -> Result<f64, PlantFault> {
        Ok(u + self.core.feedback_gain().dot(&self.z(x)))
    }
    #[inline]
    fn chain_disturbance(
        &self,
        _t: f64,
        _x: &SVector<f64, N>,
        delta: f64,
    ) -> Result<f64, PlantFault> {
        Ok(delta)
    }
    /// `z' = T A T⁻¹ z + T b (v − k·z + δ) = (z_2, …, z_n, v + δ)`: the
    /// companion rows cancel `k·z` exactly (see the type's docs), so the
    /// closed loop is the chain's shift, with no product by `T` per call.
    #[inline]
    fn chain_rhs(
        &self,
        _t: f64,
        z: &SVector<f64, N>,
        v: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        Ok(crate::closed_loop::chain(z, v + delta))
    }
    /// `true`: `u = v − k·z` makes `z' = (z_2, …, z_n, v + δ)` exactly.
    fn closed_loop_is_chain(&self) -> bool {
        true
    }
    fn exact_step(&self, _t: f64, x: &SVector<f64, N>, u: f64, h: f64) -> Option<SVector<f64, N>> {
        let (a, b) = (self.core.a(), self.core.b());
        let (h0, first) = self.zoh.get_or_init(|| (h, zoh_matrices(a, b, h)));
        let (phi, gamma) = if *h0 == h {
            (*first)?
        } else {
            zoh_matrices(a, b, h)?
        };
        Some(phi * x + gamma * u)
    }
    fn reference_scale(&self) -> Result<f64, PlantError> {
        let t = self.core.transform();
        let lead = t.get((0, 0)).copied().unwrap_or(0.0);
        let rest = (1..N).fold(0.0, |m: f64, j| {
            m.max(t.get((0, j)).copied().unwrap_or(0.0).abs())
        });
        // The first row of T is q^T; x1 is a flat output iff q ∝ e1. The
        // entries are computed from W⁻¹, so "zero" means rounding level.
        if lead != 0.0 && lead.is_finite() && rest <= 1e-12 * lead.abs() {
            Ok(lead)
        } else {
            Err(PlantError::ReferenceOutput)
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Vector3};

    #[test]
    fn pushed_through_dynamics_are_the_chain() {
        // A companion-unlike 3×3 with x1 a flat output (upper Hessenberg chain).
        let a = Matrix3::new(0.0, 1.0, 0.0, 0.0, -10.0, 1.0, 0.0, -0.02, -2.0);
        let b = Vector3::new(0.0, 0.0, 2.0);
        let p = Linear::new(a, b).unwrap();
        let z = Vector3::new(0.3, -0.2, 0.9);
        let (v, d) = (1.7, -0.4);
        let zd = p.chain_rhs(0.0, &z, v, d).unwrap();
        assert_eq!(zd, Vector3::new(-0.2, 0.9, v + d));
        // The identity it rests on: the plant's own dynamics pushed through
        // T under the feedback, z' = T (A x + b (u + δ)) at x = T⁻¹ z,
        // u = v − k·z, is the chain (T, k of order 1: rounding ~1e-15).
        let x = p.to_plant(0.0, &z);
        let u = p.feedback(0.0, &x, v).unwrap();
        let pushed = p.core().transform() * p.dynamics(0.0, &x, u, d).unwrap();
        assert!((pushed - zd).amax() < 1e-13, "{pushed} vs {zd}");
        // z1 = x1 / γ with γ = e1ᵀ A² b = 1·1·2 = 2.
        assert!((p.reference_scale().unwrap() - 0.5).abs() < 1e-15);
        // x2 as the first state is not flat: swap x1 and x3.
        let swap = Matrix3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
        let q = Linear::new(swap * a * swap, swap * b).unwrap();
        assert_eq!(q.reference_scale(), Err(PlantError::ReferenceOutput));
        // The exact ZOH step against the integrated step (RK4, 2000 substeps:
        // error ~ (h/2000)⁴ ‖A‖⁴ h, far below 1e-13).
        let (x, u, h) = (Vector3::new(0.4, -1.0, 2.0), 3.0, 0.05);
        let exact = p.exact_step(0.0, &x, u, h).unwrap();
        let f = |y: &Vector3<f64>| a * y + b * u;
        let (mut y, k) = (x, 2000);
        let dt = h / k as f64;
        for _ in 0..k {
            let k1 = f(&y);
            let k2 = f(&(y + k1 * (dt / 2.0)));
            let k3 = f(&(y + k2 * (dt / 2.0)));
            let k4 = f(&(y + k3 * dt));
            y += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        assert!(
            (exact - y).amax() < 1e-12 * (1.0 + y.amax()),
            "{exact} vs {y}"
        );
        // Another period than the first (not cached) is exact too.
        let twice = p
            .exact_step(0.0, &p.exact_step(0.0, &x, u, h).unwrap(), u, h)
            .unwrap();
        let once = p.exact_step(0.0, &x, u, 2.0 * h).unwrap();
        assert!(
            (twice - once).amax() < 1e-13 * (1.0 + once.amax()),
            "{twice} vs {once}"
        );
        // Uncontrollable: b in an invariant subspace.
        let bad = Linear::new(Matrix3::identity(), b);
        assert!(matches!(bad, Err(PlantError::Core(_))));
    }
}
