//! The controller traits: [`Controller`], what firmware calls once per
//! control period, and [`SwitchingController`], what a simulator needs
//! beyond it.

use super::output::Diagnostics;
use crate::real::Real;
use nalgebra::SVector;

/// A state-feedback controller for the chain of `N` integrators, evaluated
/// once per control period: what firmware calls.
///
/// A simulator needs more (where the law switches, its one-sided limits,
/// the times its formula changes); that is [`SwitchingController`], a
/// subtrait whose methods all have defaults, as embedded-hal layers
/// `StatefulOutputPin` on `OutputPin`.
pub trait Controller<T: Real, const N: usize> {
    /// The control `u(t, x)`. Total: never panics, never NaN or ±inf.
    fn control(&self, t: T, x: &SVector<T, N>) -> T;

    /// The control with diagnostics (costs a logarithm more, for `τ`).
    fn diagnostics(&self, t: T, x: &SVector<T, N>) -> Diagnostics<T>;

    /// The gain `κ(t)` the controller applies at `t` (saturated at
    /// `kappa_max`; `1` outside the window and for an autonomous
    /// controller): what [`Controller::diagnostics`] reports as `kappa`,
    /// without evaluating the law. The default is `κ ≡ 1`.
    fn kappa(&self, t: T) -> T {
        let _ = t;
        T::one()
    }

    /// If `u(t, ·)` is linear in `x` at this `t`, `u(t, x) = clamp(r · x,
    /// ±u_max)` for every `x` with `r · x` finite, the pair `(r, u_max)`
    /// (an entry of `r` may be `±inf` where the gain overflows: a caller
    /// checks that what it computes from `r` is finite); `None` (the
    /// default) when it is not or not known. The implicit
    /// discretization ([`ImplicitController`](crate::ImplicitController))
    /// then solves its equation in closed form instead of iterating.
    fn linear_at(&self, t: T) -> Option<(SVector<T, N>, T)> {
        let _ = t;
        None
    }

    /// What the gain does from `t` to a later time `later` whose gain
    /// `kappa_later = κ(later)` the caller has: [`GainChange::Drops`] when
    /// `κ(later) < κ(t)` (the end of a predefined-time window between
    /// them), else [`GainChange::Holds`]. The default evaluates `κ(t)`; a
    /// controller that knows where its gain can drop answers without
    /// `κ(t)` where it can.
    fn gain_change(&self, t: T, later: T, kappa_later: T) -> GainChange {
        let _ = later;
        if kappa_later < self.kappa(t) {
            GainChange::Drops
        } else {
            GainChange::Holds
        }
    }

    /// [`Controller::linear_at`] in the factored form that Horner's rule
    /// evaluates: `u(t, x) = clamp(s (g_n x_n + s (g_{n−1} x_{n−1} + … +
    /// s g_1 x_1)), ±u_max)`, i.e. `r_i = g_i s^(n−i+1)`, with the gain
    /// `κ(t)` ([`Controller::kappa`]) alongside. The default is
    /// `linear_at`'s row with `s = 1`; the predefined-time controller
    /// answers `g` (its redesigned law's row in `y = Ω⁻¹ x`) and `s = κ`,
    /// so a caller evaluating the law at several states (the implicit
    /// discretization) needs one gain evaluation and no row of powers.
    fn linear_form_at(&self, t: T) -> Option<LinearForm<T, N>> {
        self.linear_at(t).map(|(g, u_max)| LinearForm {
            g,
            scale: T::one(),
            kappa: self.kappa(t),
            u_max,
        })
    }

    /// The linear law `u = clamp(r · x, ±u_max)` that the controller
    /// applies wherever [`Controller::steady_at`] is `true` (the
    /// predefined-time controller's linear
    /// `w_L` after the window; an autonomous controller's linear law):
    /// `(r, u_max)`, so that a caller can precompute from the row once.
    /// `None` (the default) when there is none.
    fn steady_linear(&self) -> Option<(SVector<T, N>, T)> {
        None
    }

    /// `true` where the controller applies its steady law at `t` and at
    /// every later time (`κ` constant from `t` on): after a predefined-time
    /// window, and always for an autonomous controller. The default is
    /// `false`.
    fn steady_at(&self, t: T) -> bool {
        let _ = t;
        false
    }

    /// The implicit discretization's equation `u = C(t, p + q u)` solved
    /// by the controller's law itself ([`Law::implicit_along`](crate::Law::implicit_along) on the
    /// [`ImplicitLine`](crate::ImplicitLine) the controller forms at `t`): `Some(u)` with `u`
    /// finite and within the controller's output limit, or `None` (the
    /// default; also where the law does not solve it) and the implicit
    /// discretization runs its law-agnostic solve.
    fn implicit_control(&self, t: T, p: &SVector<T, N>, q: &SVector<T, N>) -> Option<T> {
        let _ = (t, p, q);
        None
    }

    /// The window `(t0, T)` of a predefined-time controller (`T = t0 +
    /// Tc`): in `[t0, T)` its gain `κ` is nondecreasing (up to the rounding
    /// of `1/(1/κ)` at `kappa_max`, an ulp), and by `T` it brings the
    /// undisturbed chain to the origin; `None` (the default) for a
    /// controller that makes no such promise. The implicit discretization
    /// lands the sampled chain on the origin by the first sample at or
    /// after `T − h/2` and needs no gain comparison inside the window
    /// ([`ImplicitController`](crate::ImplicitController)).
    fn window(&self) -> Option<(T, T)> {
        None
    }
}

/// What a controller's gain does between two times
/// ([`Controller::gain_change`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GainChange {
    /// `κ(later) < κ(t)`: the gain drops (a window ends in between).
    Drops,
    /// `κ(later) >= κ(t)`.
    Holds,
}

/// A control law linear in `x` at one time, factored for Horner's rule:
/// `u(x) = clamp(s (g_n x_n + s (g_{n−1} x_{n−1} + … + s g_1 x_1)), ±u_max)`
/// ([`Controller::linear_form_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearForm<T, const N: usize> {
    /// The coefficients `g`; `u = Σ g_i s^(n−i+1) x_i`.
    pub g: SVector<T, N>,
    /// The Horner variable `s` (`κ` in the predefined-time window, else `1`).
    pub scale: T,
    /// The controller's gain `κ(t)`, as [`Controller::kappa`] reports it.
    pub kappa: T,
    /// The output limit.
    pub u_max: T,
}

impl<T: Real, const N: usize> LinearForm<T, N> {
    /// `Σ g_i s^(n−i+1) x_i` by Horner's rule in `s` (no clamp):
    /// `s (g_n x_n + s (g_{n−1} x_{n−1} + … + s g_1 x_1))`.
    #[inline]
    pub fn horner(&self, x: &SVector<T, N>) -> T {
        horner(&self.g, x, self.scale)
    }
}

/// `s (g_n x_n + s (g_{n−1} x_{n−1} + … + s g_1 x_1))`: a linear law by
/// Horner's rule in `s` (2n flops), as the predefined-time controller's
/// window evaluates it with `s = κ` and [`LinearForm::horner`] does.
#[inline]
pub(crate) fn horner<T: Real, const N: usize>(g: &SVector<T, N>, x: &SVector<T, N>, s: T) -> T {
    let mut terms = g.iter().zip(x.iter()).map(|(gi, xi)| *gi * *xi);
    let Some(first) = terms.next() else {
        return T::zero();
    };
    terms.fold(first, |acc, term| acc * s + term) * s
}

/// What a simulator needs of a [`Controller`] beyond `u(t, x)`: the
/// switching surface `σ(t, x) = 0` of a discontinuous law, the law's
/// one-sided limits on it, and the times `t_k` at which the controller's
/// formula changes.
///
/// Every method has a default that is right for a controller that is
/// continuous in `x` and has one formula for all `t`; such a controller is
/// simulated after an empty `impl SwitchingController<T, N> for X {}`.
///
/// ```
/// use ptc_core::{Controller, Diagnostics, Phase, Saturation, SwitchingController};
/// use ptc_core::nalgebra::SVector;
///
/// /// `u = −x_1 − 2 x_2`, as firmware would write it.
/// struct Pd;
/// impl Controller<f64, 2> for Pd {
///     fn control(&self, _t: f64, x: &SVector<f64, 2>) -> f64 {
///         -x[0] - 2.0 * x[1]
///     }
///     fn diagnostics(&self, t: f64, x: &SVector<f64, 2>) -> Diagnostics<f64> {
///         let u = self.control(t, x);
///         Diagnostics { u, phase: Phase::After, kappa: 1.0, tau: 0.0, upsilon: u,
///                       saturation: Saturation::default() }
///     }
/// }
/// // Continuous, one formula: the defaults fit.
/// impl SwitchingController<f64, 2> for Pd {}
///
/// let x = SVector::from([1.0, 1.0]);
/// assert_eq!(Pd.switching(0.0, &x), None);
/// assert_eq!(Pd.control_on_side(0.0, &x, -1.0), -3.0);
/// assert_eq!(Pd.switch_times(), [None, None]);
/// ```
pub trait SwitchingController<T: Real, const N: usize>: Controller<T, N> {
    /// The switching function `σ` of the law active at `(t, x)`, evaluated
    /// in that law's coordinates, if the law is discontinuous; `None` (the
    /// default) for a continuous law.
    ///
    /// Override it when `u` jumps across a surface `σ(t, x) = 0`: the
    /// simulator then locates the crossings and slides on the surface
    /// instead of chattering across it.
    fn switching(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let _ = (t, x);
        None
    }

    /// The control with a discontinuous law held on one side of its switching
    /// surface (`side = ±1`, see [`Law::eval_on_side`](crate::Law::eval_on_side)); equal to
    /// [`Controller::control`] for continuous laws and for `side = sign(σ)`.
    /// The default is [`Controller::control`].
    ///
    /// Override it together with [`SwitchingController::switching`]: the
    /// simulator needs both one-sided limits to form the equivalent control
    /// on the surface.
    fn control_on_side(&self, t: T, x: &SVector<T, N>, side: T) -> T {
        let _ = side;
        self.control(t, x)
    }

    /// The times at which the controller's formula changes (`t0` and
    /// `t0 + Tc` for the predefined-time controller): a simulator must not
    /// step across them. The default, `[None, None]`, says there are none.
    ///
    /// Override it when `u` is discontinuous in `t` (a window, a re-armed
    /// manoeuvre): an adaptive integrator stepping across such a time loses
    /// accuracy or stalls.
    fn switch_times(&self) -> [Option<T>; 2] {
        [None, None]
    }

    /// The `x_n` on the switching surface of the law active at `t`
    /// (`SwitchingController::switching(t, x) = 0`) given `x_1 … x_{n−1}`
    /// (the `x_n` passed in is ignored), if the law knows its surface in
    /// closed form ([`Law::surface_last`](crate::Law::surface_last)); `None` (the default) otherwise.
    /// May be non-finite where the arithmetic overflows.
    ///
    /// Optional even for a discontinuous law: without it the simulator finds
    /// the surface by a root search on `σ`; with it, directly.
    fn surface_last(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let _ = (t, x);
        None
    }
}
