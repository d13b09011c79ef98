//! [`LinearPlant`]: a controllable single-input linear plant
//! `x' = A x + b (u + δ)` and its change of coordinates to the chain of
//! integrators (the Brunovsky / controller form; docs/method.md §9.2).
//!
//! ```text
//! W   = [b, Ab, …, Aⁿ⁻¹b]                 (controllability matrix)
//! qᵀ  = e_nᵀ W⁻¹                           (last row of W⁻¹: qᵀAᵏ⁻¹b = 0, k < n; qᵀAⁿ⁻¹b = 1)
//! T   = [qᵀ; qᵀA; …; qᵀAⁿ⁻¹],  z = T x     (z_i' = z_{i+1}, z_n' = qᵀAⁿx + u + δ)
//! kᵀ  = qᵀAⁿ T⁻¹,              u = v − k·z (z_n' = v + δ: the chain, π = δ)
//! ```

use super::error::{check_all_finite, PlantError};
use super::safe::{saturate, saturate_all};
use crate::gauss_jordan::{invert, norm_1};
use crate::real::{all_finite, Real};
use nalgebra::{SMatrix, SVector};

/// A controllable single-input linear plant `x' = A x + b (u + δ)`, with
/// the change of coordinates `z = T x` that makes it the chain
/// `z_i' = z_{i+1}`, `z_n' = v + δ` under `u = v − k·z`.
///
/// Everything is computed once in [`LinearPlant::new`], in `f64` whatever
/// `T` is, and rounded to `T`; the per-sample calls
/// ([`to_chain`](LinearPlant::to_chain), [`from_chain`](LinearPlant::from_chain),
/// [`input`](LinearPlant::input)) are fixed matrix products.
///
/// **Threshold.** [`LinearPlant::new`] rejects the pair when the 1-norm
/// condition number `κ` of the column-scaled controllability matrix
/// `W_s = W D⁻¹` (`D = diag(‖W e_j‖₁)`, so every column of `W_s` has unit
/// 1-norm) exceeds [`LinearPlant::default_max_condition`]
/// `= 2⁻¹⁰ / ε_T`: `4.4e12` for `f64`, `8192` for `f32`. Why: `q`, hence
/// `T` and `k`, come out of `W⁻¹` with a relative error of about `n κ ε`
/// (here ε of `f64`, negligible), but the per-sample `z = T x` and `k·z`
/// run in `T`'s precision, and an error of `ε_T` in `x` (its rounding, at
/// best) reaches `z` amplified by up to the condition of `T`, which `κ`
/// bounds up to the factor of the characteristic polynomial's Hankel
/// matrix (`T W = H`, docs/method.md §9.2). `κ ε_T <= 2⁻¹⁰` keeps that
/// worst-case loss below about three significant digits — the least for the
/// chain controller's settling claim to mean something above the noise
/// floor. A plant with badly scaled units (a micro-henry inductance next to
/// radians) can have a large `κ` that a change of units removes; for such a
/// plant rescale the state, or pass your own threshold to
/// [`LinearPlant::with_max_condition`].
///
/// ```
/// use ptc_core::plant::LinearPlant;
/// use nalgebra::{Matrix2, Vector2};
/// // x1' = x1 + 2 x2 + u, x2' = 3 x1 + 4 x2 (docs/method.md §9.2's worked 2×2)
/// let p = LinearPlant::new(Matrix2::new(1.0, 2.0, 3.0, 4.0), Vector2::new(1.0, 0.0))?;
/// // det(sI − A) = s² − 5s − 2, so k = (2, 5)
/// assert!((p.feedback_gain() - Vector2::new(2.0, 5.0)).amax() < 1e-14);
/// let x = Vector2::new(0.5, -1.0);
/// let z = p.to_chain(&x);
/// assert!((p.from_chain(&z) - x).amax() < 1e-15);
/// # Ok::<(), ptc_core::plant::PlantError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPlant<T: Real, const N: usize> {
    a: SMatrix<T, N, N>,
    b: SVector<T, N>,
    t: SMatrix<T, N, N>,
    t_inv: SMatrix<T, N, N>,
    k: SVector<T, N>,
    condition: T,
}

impl<T: Real, const N: usize> LinearPlant<T, N> {
    /// The threshold [`LinearPlant::new`] applies to the condition number of
    /// the column-scaled controllability matrix: `2⁻¹⁰ / ε_T` (`2⁴²` for
    /// `f64`, `2¹³` for `f32`; see the type's docs for why).
    pub fn default_max_condition() -> T {
        T::of_f64(1.0 / 1024.0) / T::EPSILON
    }

    /// The plant `x' = A x + b (u + δ)`, with the transform to the chain.
    ///
    /// Errors: a non-finite entry (`"a"`, `"b"`); `N = 0`; an uncontrollable
    /// or ill-conditioned pair ([`PlantError::Uncontrollable`], threshold
    /// [`LinearPlant::default_max_condition`]); a transform that overflows
    /// `T` ([`PlantError::NotRepresentable`]).
    pub fn new(a: SMatrix<T, N, N>, b: SVector<T, N>) -> Result<Self, PlantError> {
        Self::with_max_condition(a, b, Self::default_max_condition())
    }

    /// [`LinearPlant::new`] with your own threshold on the condition number
    /// (finite, `>= 1`).
    pub fn with_max_condition(
        a: SMatrix<T, N, N>,
        b: SVector<T, N>,
        max_condition: T,
    ) -> Result<Self, PlantError> {
        check_all_finite("a", a.iter().copied())?;
        check_all_finite("b", b.iter().copied())?;
        if !max_condition.finite() {
            return Err(PlantError::NonFinite {
                name: "max_condition",
            });
        }
        if max_condition < T::one() {
            return Err(PlantError::OutOfRange {
                name: "max_condition",
                range: "[1, ∞)",
            });
        }
        if N == 0 {
            return Err(PlantError::UnsupportedDimension {
                n: N,
                supported: "n >= 1",
            });
        }
        let max = max_condition.as_f64();
        let a64 = a.map(|v| v.as_f64());
        let b64 = b.map(|v| v.as_f64());
        let uncontrollable = |condition: f64| PlantError::Uncontrollable { condition, max };

        // W = [b, Ab, …], then W_s = W D⁻¹ with unit-1-norm columns.
        let mut w = SMatrix::<f64, N, N>::zeros();
        let mut v = b64;
        for mut col in w.column_iter_mut() {
            col.copy_from(&v);
            v = a64 * v;
        }
        let mut d = SVector::<f64, N>::zeros();
        for (dj, col) in d.iter_mut().zip(w.column_iter()) {
            *dj = col.iter().map(|c| c.abs()).sum();
        }
        if !d.iter().all(|dj| *dj > 0.0 && dj.is_finite()) {
            return Err(uncontrollable(f64::INFINITY));
        }
        let mut ws = w;
        for (mut col, dj) in ws.column_iter_mut().zip(d.iter()) {
            col /= *dj;
        }
        let ws_inv = invert(&ws).ok_or(uncontrollable(f64::INFINITY))?;
        let condition = norm_1(&ws) * norm_1(&ws_inv);
        if condition.is_nan() || condition > max {
            return Err(uncontrollable(condition));
        }

        // qᵀ = last row of W⁻¹ = D⁻¹ W_s⁻¹: row n of W_s⁻¹ over d_n.
        let d_last = d.get(N - 1).copied().unwrap_or(1.0);
        let mut row = ws_inv.row(N - 1).into_owned() / d_last;
        let mut t64 = SMatrix::<f64, N, N>::zeros();
        for mut r in t64.row_iter_mut() {
            r.copy_from(&row);
            row *= a64;
        }
        // `row` is now qᵀAⁿ.
        let t_inv64 = invert(&t64).ok_or(PlantError::NotRepresentable {
            name: "inverse_transform",
        })?;
        let k64 = (row * t_inv64).transpose();

        let t = t64.map(T::of_f64);
        let t_inv = t_inv64.map(T::of_f64);
        let k = k64.map(T::of_f64);
        if !all_finite_matrix(&t) {
            return Err(PlantError::NotRepresentable { name: "transform" });
        }
        if !all_finite_matrix(&t_inv) {
            return Err(PlantError::NotRepresentable {
                name: "inverse_transform",
            });
        }
        if !all_finite(&k) {
            return Err(PlantError::NotRepresentable {
                name: "feedback_gain",
            });
        }
        Ok(Self {
            a,
            b,
            t,
            t_inv,
            k,
            condition: T::of_f64(condition),
        })
    }

    /// `A`.
    pub fn a(&self) -> &SMatrix<T, N, N> {
        &self.a
    }

    /// `b`.
    pub fn b(&self) -> &SVector<T, N> {
        &self.b
    }

    /// `T = [qᵀ; qᵀA; …; qᵀAⁿ⁻¹]`, with `z = T x` the chain state.
    pub fn transform(&self) -> &SMatrix<T, N, N> {
        &self.t
    }

    /// `T⁻¹`, with `x = T⁻¹ z`.
    pub fn inverse_transform(&self) -> &SMatrix<T, N, N> {
        &self.t_inv
    }

    /// `z = T x`: the chain state of the plant state `x`.
    ///
    /// Safe output: a non-finite `x` gives `z = 0` (a failed sensor: the
    /// chain controller sees the origin, where every law of the core outputs
    /// `0`, its own output for a non-finite state); a component that
    /// overflows gives `±MAX` (never NaN or ±∞).
    #[inline]
    pub fn to_chain(&self, x: &SVector<T, N>) -> SVector<T, N> {
        if !all_finite(x) {
            return SVector::zeros();
        }
        saturate_all(self.t * x)
    }

    /// `x = T⁻¹ z`: the plant state of the chain state `z`. Safe output as
    /// for [`LinearPlant::to_chain`].
    #[inline]
    pub fn from_chain(&self, z: &SVector<T, N>) -> SVector<T, N> {
        if !all_finite(z) {
            return SVector::zeros();
        }
        saturate_all(self.t_inv * z)
    }

    /// `k` with `kᵀ = qᵀAⁿT⁻¹`: the last row of `T A T⁻¹` (the companion
    /// matrix of `det(sI − A) = sⁿ + c_{n−1}sⁿ⁻¹ + … + c_0`, so
    /// `k = −(c_0, …, c_{n−1})`).
    pub fn feedback_gain(&self) -> &SVector<T, N> {
        &self.k
    }

    /// The plant input `u = v − k·z` that makes `z_n' = v + δ`.
    ///
    /// Safe output: a non-finite `z` or `v` gives `u = 0` (the core's
    /// output for a non-finite state), an overflow `±MAX`, never NaN.
    #[inline]
    pub fn input(&self, z: &SVector<T, N>, v: T) -> T {
        if !(v.finite() && all_finite(z)) {
            return T::zero();
        }
        saturate(v - self.k.dot(z))
    }

    /// `κ₁(W_s) = ‖W_s‖₁ ‖W_s⁻¹‖₁` of the column-scaled controllability
    /// matrix (see the type's docs).
    pub fn condition_number(&self) -> T {
        self.condition
    }
}

/// `true` if every entry of `m` is finite.
fn all_finite_matrix<T: Real, const R: usize, const C: usize>(m: &SMatrix<T, R, C>) -> bool {
    m.iter().all(|v| v.finite())
}
