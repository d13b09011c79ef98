//! Several chains (vector relative degree; docs/method.md §9.4): `m` chain
//! controllers evaluated in one call ([`MultiChain`]), and the
//! multivariable normal form with its decoupling feedback
//! ([`MultiNormalForm`], [`MultiNormalFormFeedback`]):
//!
//! ```text
//! y_j⁽ᴺ⁾ = f_j(x) + Σ_k G_jk(x) (u_k + δ_k)   (j = 1..m)
//! u = G(x)⁻¹ (v − f(x))   ⇒   y_j⁽ᴺ⁾ = v_j + π_j,   π = G δ
//! ```
//!
//! Every chain has the same order `N` (the state is an `N × m` matrix whose
//! column `j` is `(y_j, y_j', …, y_j⁽ᴺ⁻¹⁾)`): stable Rust has no
//! const-generic arithmetic for a stacked state of mixed orders. Plants with
//! mixed relative degrees are a documented limit of this module; pad the
//! lower-order chains with your own integrators, or evaluate their
//! controllers separately.

use super::error::PlantError;
use super::safe::saturate_all;
use crate::controller::Controller;
use crate::gauss_jordan::{invert, norm_1};
use crate::real::{all_finite, Real};
use nalgebra::{SMatrix, SVector};

/// `m` chain controllers, one per chain of order `N`: each with its own
/// gain (independent `Tc`, `α`, `η`, law), or one controller copied to all
/// ([`MultiChain::shared`]). All are of one type `C`; for mixed laws use an
/// enum over them.
///
/// ```
/// use ptc_core::plant::MultiChain;
/// use ptc_core::{examples, Controller};
/// use nalgebra::SMatrix;
/// let chains = MultiChain::<_, 2>::shared(examples::linear::<f64>()?);
/// let x = SMatrix::<f64, 3, 2>::from_columns(&[[1.0, 0.0, 0.0].into(), [0.0; 3].into()]);
/// let v = chains.control(0.0, &x);
/// assert_eq!(v[0], examples::linear::<f64>()?.control(0.0, &x.column(0).into_owned()));
/// assert_eq!(v[1], 0.0);
/// # Ok::<(), ptc_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct MultiChain<C, const M: usize> {
    controllers: [C; M],
}

impl<C, const M: usize> MultiChain<C, M> {
    /// Chain `j` is driven by `controllers[j]`.
    pub fn new(controllers: [C; M]) -> Self {
        Self { controllers }
    }

    /// The same controller (so the same `Tc`) on every chain.
    pub fn shared(controller: C) -> Self
    where
        C: Clone,
    {
        Self {
            controllers: core::array::from_fn(|_| controller.clone()),
        }
    }

    /// The controllers.
    pub fn controllers(&self) -> &[C; M] {
        &self.controllers
    }

    /// The controllers, mutably (to re-arm them).
    pub fn controllers_mut(&mut self) -> &mut [C; M] {
        &mut self.controllers
    }

    /// `v_j = C_j(t, x_j)` for every chain, `x_j` column `j` of `x`. Each
    /// `v_j` is its controller's total output (never NaN).
    #[inline]
    pub fn control<T: Real, const N: usize>(&self, t: T, x: &SMatrix<T, N, M>) -> SVector<T, M>
    where
        C: Controller<T, N>,
    {
        let mut v = SVector::<T, M>::zeros();
        for ((vj, c), xj) in v
            .iter_mut()
            .zip(self.controllers.iter())
            .zip(x.column_iter())
        {
            *vj = c.control(t, &xj.into_owned());
        }
        v
    }
}

/// A plant in multivariable normal form with `m` chains of order `N`:
/// implement `f` and the decoupling matrix `G` of
/// `y_j⁽ᴺ⁾ = f_j(t, x) + Σ_k G_jk(t, x)(u_k + δ_k)`. `x` is the `N × m`
/// matrix of the chains' states (column `j`: `y_j` and its derivatives).
///
/// Neither may panic; non-finite values are met by
/// [`MultiNormalFormFeedback::input`]'s safe output.
///
/// A two-link arm `M(q) q'' + c(q, q') + g(q) = τ` has `f = −M⁻¹(c + g)`,
/// `G = M⁻¹`, and `u = G⁻¹(v − f) = M v + c + g`: the computed torque.
pub trait MultiNormalForm<T: Real, const N: usize, const M: usize> {
    /// The drift `f(t, x)`.
    fn f(&self, t: T, x: &SMatrix<T, N, M>) -> SVector<T, M>;
    /// The decoupling matrix `G(t, x)`.
    fn g(&self, t: T, x: &SMatrix<T, N, M>) -> SMatrix<T, M, M>;
}

/// The decoupling feedback `u = G(x)⁻¹ (v − f(x))` of a
/// [`MultiNormalForm`] plant, by a fixed-size Gauss–Jordan inverse with
/// partial pivoting.
///
/// **Threshold.** `G` counts as singular when its 1-norm condition number
/// `κ₁(G) = ‖G‖₁ ‖G⁻¹‖₁` exceeds [`MultiNormalFormFeedback::default_max_condition`]
/// `= 2⁻¹⁰ / ε_T` (`4.4e12` in `f64`, `8192` in `f32`): the computed `u` has
/// a relative error of up to about `κ₁ ε_T`, and this keeps it below about
/// `1e-3` — the rule of [`LinearPlant`](super::LinearPlant). `κ₁` is not
/// scaled, so it is meaningful when the inputs are in comparable units;
/// otherwise set your own threshold with
/// [`MultiNormalFormFeedback::with_max_condition`].
///
/// **Safe output `u = 0`** (all components) when `G` is singular or
/// ill-conditioned by that threshold, or any of `x`, `v`, `f`, `G` is not
/// finite: the inverse model is then unbounded or unknown, and zero is the
/// actuators' neutral and the core's output for a non-finite state (see
/// [`NormalFormFeedback`](super::NormalFormFeedback)). Overflowing
/// components give `±MAX`.
#[derive(Debug, Clone, Copy)]
pub struct MultiNormalFormFeedback<P, T> {
    plant: P,
    max_condition: T,
}

impl<P, T: Real> MultiNormalFormFeedback<P, T> {
    /// The default threshold on `κ₁(G)`: `2⁻¹⁰ / ε_T`.
    pub fn default_max_condition() -> T {
        T::of_f64(1.0 / 1024.0) / T::EPSILON
    }

    /// The feedback for `plant`, with the default threshold.
    pub fn new(plant: P) -> Self {
        Self {
            plant,
            max_condition: Self::default_max_condition(),
        }
    }

    /// The feedback with your own threshold on `κ₁(G)` (finite, `>= 1`).
    pub fn with_max_condition(plant: P, max_condition: T) -> Result<Self, PlantError> {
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
        Ok(Self {
            plant,
            max_condition,
        })
    }

    /// The plant.
    pub fn plant(&self) -> &P {
        &self.plant
    }

    /// The threshold on `κ₁(G)`.
    pub fn max_condition(&self) -> T {
        self.max_condition
    }

    /// `u = G(t, x)⁻¹ (v − f(t, x))`; zeros where `G` is singular or
    /// ill-conditioned or anything is non-finite (see the type's docs).
    #[inline]
    pub fn input<const N: usize, const M: usize>(
        &self,
        t: T,
        x: &SMatrix<T, N, M>,
        v: &SVector<T, M>,
    ) -> SVector<T, M>
    where
        P: MultiNormalForm<T, N, M>,
    {
        if !(all_finite(v) && x.iter().all(|c| c.finite())) {
            return SVector::zeros();
        }
        let g = self.plant.g(t, x);
        if !g.iter().all(|c| c.finite()) {
            return SVector::zeros();
        }
        let Some(g_inv) = invert(&g) else {
            return SVector::zeros();
        };
        let condition = norm_1(&g) * norm_1(&g_inv);
        if !(condition.finite() && condition <= self.max_condition) {
            return SVector::zeros();
        }
        let f = self.plant.f(t, x);
        if !all_finite(&f) {
            return SVector::zeros();
        }
        let r = saturate_all(v - f);
        saturate_all(g_inv * r)
    }
}

/// `m` chain controllers composed with the decoupling feedback of a
/// [`MultiNormalForm`] plant: `u(t, x) = G⁻¹ (v − f)` with
/// `v = MultiChain::control(t, x)`, in one call.
#[derive(Debug, Clone, Copy)]
pub struct MultiLinearized<P, C, T, const M: usize> {
    feedback: MultiNormalFormFeedback<P, T>,
    chains: MultiChain<C, M>,
}

impl<P, C, T: Real, const M: usize> MultiLinearized<P, C, T, M> {
    /// `chains` on the plant of `feedback`.
    pub fn new(feedback: MultiNormalFormFeedback<P, T>, chains: MultiChain<C, M>) -> Self {
        Self { feedback, chains }
    }

    /// The decoupling feedback.
    pub fn feedback(&self) -> &MultiNormalFormFeedback<P, T> {
        &self.feedback
    }

    /// The chain controllers.
    pub fn chains(&self) -> &MultiChain<C, M> {
        &self.chains
    }

    /// The chain controllers, mutably (to re-arm them).
    pub fn chains_mut(&mut self) -> &mut MultiChain<C, M> {
        &mut self.chains
    }

    /// `(u, v)`: the plant inputs and the chain controllers' outputs.
    #[inline]
    pub fn control_with_chain<const N: usize>(
        &self,
        t: T,
        x: &SMatrix<T, N, M>,
    ) -> (SVector<T, M>, SVector<T, M>)
    where
        P: MultiNormalForm<T, N, M>,
        C: Controller<T, N>,
    {
        let v = self.chains.control(t, x);
        (self.feedback.input(t, x, &v), v)
    }

    /// The plant inputs `u = G⁻¹ (v − f)`.
    #[inline]
    pub fn control<const N: usize>(&self, t: T, x: &SMatrix<T, N, M>) -> SVector<T, M>
    where
        P: MultiNormalForm<T, N, M>,
        C: Controller<T, N>,
    {
        self.control_with_chain(t, x).0
    }
}
