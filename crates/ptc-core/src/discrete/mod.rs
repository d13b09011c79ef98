//! The implicit (consistent) discretization of a controller for firmware
//! under zero-order hold with period `h` (docs/method.md §7.8).
//!
//! Over one period the chain with a held control `u_k` moves exactly as
//!
//! ```text
//! x(t_k + σ) = Φ(σ) x_k + Γ(σ) u_k,   Φ(σ)_ij = σ^(j−i)/(j−i)!  (j >= i),
//!                                     Γ(σ)_i  = σ^(n−i+1)/(n−i+1)!
//! ```
//!
//! (`δ ≡ 0`). The explicit loop holds `u_k = C(t_k, x_k)`; the implicit loop
//! holds the `u` that the law itself would ask for at the state that `u`
//! produces a horizon `θ h` ahead:
//!
//! ```text
//! F(u) = u − sat(C(t_k + θh, Φ(θh) x_k + Γ(θh) u)) = 0,   sat = clamp to [−u_max, u_max]
//! ```
//!
//! Because `sat(·) ∈ [−u_max, u_max]`, `F(−u_max) <= 0 <= F(u_max)`: a root
//! (or, for a law with a jump such as `sign`, the point where `F` changes
//! sign, the set-valued selection that makes implicit sliding free of
//! chattering) is always bracketed. It is found by a safeguarded secant /
//! Illinois regula falsi started at the explicit value, with a bisection (on
//! the ordered bit patterns, so any bracket in `[−u_max, u_max]` collapses
//! in at most 64 halvings) whenever a step leaves the bracket or fails to
//! halve it, under a fixed cap on the number of law evaluations. For a law
//! linear in `x`, `F` is affine and the secant's second step is its root
//! (`u = K Φ x / (1 − K Γ)`), so the call usually costs four law
//! evaluations (the explicit start, the fixed-point step, the secant root,
//! its check), up to six when the law's terms cancel at the root.
//!
//! In the window the redesigned law is `u = κⁿ υ(y)` with `y_i = x_i / κ^(i−1)`;
//! with `κ` frozen over a period, the loop in `y` is the chain sampled with
//! period `s = κ h` (`= Δτ`, the period in the time scale `τ`), so
//! everything depends on `s` only. For a linear `υ = g y`:
//!
//! ```text
//! y⁺ = M(s) y,   M(s) = Φ(s) + Γ(s) g Φ(θs) / (1 − g Γ(θs))
//! ```
//!
//! `M(s) = I + s (J + B g) + O(s²)` as `s → 0` (consistent with the
//! continuous law), and as `s → ∞` it tends to a matrix that depends only on
//! `n` and `θ` whose nonzero eigenvalues are the sampling zeros of
//! `x_1(θh)`: for `θ = 1` these are the zeros of the sampled `1/sⁿ`
//! (`−1` for `n = 2`, `−2 ± √3` for `n = 3`), so evaluating at `t_{k+1}` is
//! stable for every `h` only up to `n = 2`. The default horizon
//! [`default_horizon`] moves them inside the unit circle up to `n = 4`.
//!
//! For a controller with a window `[t0, T)` ([`Controller::window`]) the
//! last samples are the landing ([`ImplicitController::with_landing`]):
//! from `T − (n + 3/2) h` to `T` the call holds the deadbeat row
//! ([`deadbeat_row`]: `u = d · x`, `d_i = −K_i / h^(n−i+1)`,
//! `(Φ(h) + Γ(h) dᵀ)ⁿ = 0`), which puts the undisturbed sampled chain on
//! the origin `n` samples later, at a sample in `[T − 3h/2, T − h/2)`:
//! before `T`.
//!
//! The per-sample call is total: the output is in `[−u_max, u_max]`, never
//! NaN or ±inf; a non-finite state or time gives `u = 0`.

mod bits;
mod floor;
mod landing;
mod solve;
mod step;
mod zoh;

pub use floor::shift_coordinates;
pub use landing::{deadbeat_row, deadbeat_unit};
pub use step::ImplicitStep;

use crate::controller::{Controller, GainChange, LinearForm};
use crate::error::{check_positive, Error};
use crate::real::all_finite;
use crate::Real;
use bits::{clamp_finite, clamp_sym};
use floor::Floor;
use landing::{deadbeat_row_of, landing_start};
use nalgebra::SVector;
use zoh::{steady_row, zoh_coefficients};

/// The default cap on law evaluations per sample (the explicit start value
/// included): enough for the bisection fallback to collapse any bracket to
/// adjacent floating-point values (64 halvings of the bit pattern, at least
/// one every second evaluation).
pub const DEFAULT_MAX_EVALUATIONS: u32 = 132;

/// The default horizon `θ` (in periods) at which the law is evaluated, by
/// plant order: `1` for `n = 1` (deadbeat in the limit `κh → ∞`), `1.25`
/// for `n = 2`, `1.5` for `n = 3`, `2.5` for `n >= 4`.
///
/// The limit `κh → ∞` of the linear loop has spectral radius
/// `1 − 1/θ` (`n = 1`), `0.2` (`n = 2`, `θ = 1.25`), `0.53` (`n = 3`,
/// `θ = 1.5`), `0.90` (`n = 4`, `θ = 2.5`); for `n = 5` no `θ <= 4` is
/// below 1 (docs/method.md §7.8).
pub fn default_horizon(n: usize) -> f64 {
    match n {
        0 | 1 => 1.0,
        2 => 1.25,
        3 => 1.5,
        _ => 2.5,
    }
}

/// The implicit discretization of a controller `C` for the zero-order hold
/// with period `h`: `u_k` solves `u = sat(C(t_k + θh, Φ(θh) x_k + Γ(θh) u))`
/// (see the module docs).
///
/// ```
/// use ptc_core::{discrete::ImplicitController, examples};
/// use ptc_core::nalgebra::SVector;
/// let ctrl = ImplicitController::new(examples::polyakov::<f64>()?, 1e-3)?;
/// let u = ctrl.control(9.99, &SVector::from([1e-3, -2e-3]));
/// assert!(u.is_finite());
/// # Ok::<(), ptc_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct ImplicitController<T: Real, const N: usize, C> {
    inner: C,
    h: T,
    horizon: T,
    u_max: T,
    max_evaluations: u32,
    /// The relative bracket width that ends a solve.
    tolerance: T,
    /// `θ h`.
    lead: T,
    /// `c_m = (θh)^m / m!`, `m = 0 … n−1`: the rows of `Φ(θh)`.
    phi: SVector<T, N>,
    /// `Γ(θh)`, `Γ_i = (θh)^(n−i+1)/(n−i+1)!`.
    gamma: SVector<T, N>,
    /// For a controller with a steady linear law `clamp(r · x, ±c)`
    /// ([`Controller::steady_linear`]): `(w, c)`, the closed form's row
    /// `w = Φ(θh)ᵀ r / (1 − r · Γ(θh))` (`u_k = w · x_k`).
    steady: Option<(SVector<T, N>, T)>,
    /// The deadbeat row `d` for the period `h` ([`deadbeat_row`]), held in
    /// the landing and below the resolution floor; `None` where it
    /// overflows `T` (then neither acts).
    deadbeat: Option<SVector<T, N>>,
    /// The resolution floor ([`ImplicitController::in_floor`]; empty where
    /// it is not representable for this `h`).
    floor: Floor<T, N>,
    /// The landing's start before the inner controller's deadline, if it
    /// has one and the landing is on ([`ImplicitController::with_landing`]).
    landing: Option<T>,
    /// The landing's start, or `−MAX` without a landing: below it neither
    /// the landing nor the steady law acts (one comparison on the window's
    /// path).
    threshold: T,
    /// `t0` when the landing covers the end of the window (`θ <= n + 3/2`),
    /// else `MAX`: in `[fast_from, threshold)` the horizon `t + θh` stays in
    /// the window, whose gain does not drop, so the law is evaluated at
    /// `t + θh` without a gain comparison.
    fast_from: T,
}

impl<T: Real, const N: usize, C: Controller<T, N>> ImplicitController<T, N, C> {
    /// The implicit discretization of `inner` for the period `h` (finite,
    /// `> 0`), with the horizon [`default_horizon`]`(N)`, `u_max = 1e30`
    /// (within range for `f32` too; far above any actuator) and
    /// [`DEFAULT_MAX_EVALUATIONS`].
    pub fn new(inner: C, h: T) -> Result<Self, Error> {
        let h = check_positive("h", h)?;
        // `K` once, for the deadbeat row and the floor's coordinates.
        let unit = deadbeat_unit::<N>();
        let mut s = Self {
            inner,
            h,
            horizon: T::one(),
            u_max: T::of_f64(1e30),
            max_evaluations: DEFAULT_MAX_EVALUATIONS,
            tolerance: T::of_f64(4.0) * T::EPSILON,
            lead: h,
            phi: SVector::zeros(),
            gamma: SVector::zeros(),
            steady: None,
            deadbeat: unit.as_ref().and_then(|k| deadbeat_row_of(k, h)),
            floor: Floor::new(unit.as_ref(), h),
            landing: None,
            threshold: -T::MAX,
            fast_from: T::MAX,
        };
        s.set_horizon(T::of_f64(default_horizon(N)))?;
        s = s.with_landing(true);
        Ok(s)
    }

    /// The same discretization with the landing on (`true`, the default
    /// for a controller with a [`Controller::window`] `(t0, T)`) or off:
    /// from `T − (n + 3/2) h` until the window's end `T` the call holds the
    /// deadbeat row, `u_k = d · x_k` ([`deadbeat_row`]), which takes the
    /// undisturbed sampled chain to the origin `n` samples later, at a
    /// sample in `[T − 3h/2, T − h/2)`. Without it, the window's law
    /// decides the last samples too, and a law whose continuous-time
    /// convergence at `T` is slow (a linear `w_L0` near Lemma 2's margin)
    /// leaves a state of order `h^(1/2)` at `T`.
    pub fn with_landing(mut self, on: bool) -> Self {
        self.landing = if on && self.deadbeat.is_some() {
            self.inner
                .window()
                .and_then(|(_, end)| landing_start::<T, N>(end, self.h))
        } else {
            None
        };
        self.schedule();
        self
    }

    /// `threshold` and `fast_from` from the landing and the horizon.
    fn schedule(&mut self) {
        self.threshold = self.landing.unwrap_or(-T::MAX);
        let covered = self.horizon <= T::of_f64(N as f64 + 1.5);
        self.fast_from = match (self.landing.as_ref(), self.inner.window()) {
            (Some(_), Some((t0, _))) if covered => t0,
            _ => T::MAX,
        };
    }

    /// The time from which the landing acts (`T − (n + 3/2) h`), `None`
    /// when it is off or the controller has no window.
    pub fn landing_start(&self) -> Option<T> {
        self.landing
    }

    /// The resolution floor: `true` if a sample at `x` that would go to
    /// the iterative solve (a law without a closed form) gets the deadbeat
    /// row's control instead ([`deadbeat_row`], `clamp(d · x, ±u_max)`,
    /// [`ImplicitStep::floor`]). The floor is a ball of the deadbeat loop's
    /// shift coordinates (`‖T D_h x‖∞ < F`, docs/method.md §7.8, "The
    /// floor") inside `‖x‖∞ < √MIN_POSITIVE` (`1.1e-19` for `f32`,
    /// `1.5e-154` for `f64`), where the squares and higher powers of the
    /// state that the laws form underflow to subnormal numbers: the
    /// implicit equation can no longer be resolved to relative precision
    /// there, and the solves would spend their evaluation caps on
    /// rounding. The deadbeat loop never leaves the ball, so once the state
    /// enters it the undisturbed chain is at the origin `n` samples later
    /// and stays there.
    pub fn in_floor(&self, x: &SVector<T, N>) -> bool {
        self.floor.contains(x)
    }

    /// The same discretization with the law evaluated `θ` periods ahead
    /// (`θ` finite in `[1, 16]`; `1`: at `t_{k+1}`).
    pub fn with_horizon(mut self, theta: T) -> Result<Self, Error> {
        self.set_horizon(theta)?;
        Ok(self)
    }

    /// The same discretization with the output (and the bracket) limited
    /// to `[−u_max, u_max]` (`u_max` finite, `> 0`): the actuator limit.
    pub fn with_u_max(mut self, u_max: T) -> Result<Self, Error> {
        self.u_max = check_positive("u_max", u_max)?;
        Ok(self)
    }

    /// The same discretization ending a solve once the bracket is narrower
    /// than `rel · max(|lo|, |hi|)` (`rel` finite in `[4ε, 1e-2]`; default
    /// `4ε`, the working precision). A law with a jump (`sign`) takes about
    /// `log2(1/rel)` bisections to place `u` on it, so `rel = 1e-6` roughly
    /// halves its cost, at an error of `rel · |u| · h` in the next state.
    pub fn with_tolerance(mut self, rel: T) -> Result<Self, Error> {
        if !rel.finite() {
            return Err(Error::NonFinite { name: "tolerance" });
        }
        if rel < T::of_f64(4.0) * T::EPSILON || rel > T::of_f64(1e-2) {
            return Err(Error::OutOfRange {
                name: "tolerance",
                range: "[4 eps, 1e-2]",
            });
        }
        self.tolerance = rel;
        Ok(self)
    }

    /// The relative bracket width that ends a solve.
    pub fn tolerance(&self) -> T {
        self.tolerance
    }

    /// The same discretization with at most `n >= 2` law evaluations per
    /// sample (a tighter worst-case time; fewer than
    /// [`DEFAULT_MAX_EVALUATIONS`] may end a solve before convergence).
    pub fn with_max_evaluations(mut self, n: u32) -> Result<Self, Error> {
        if n < 2 {
            return Err(Error::OutOfRange {
                name: "max_evaluations",
                range: "[2, 2^32)",
            });
        }
        self.max_evaluations = n;
        Ok(self)
    }

    fn set_horizon(&mut self, theta: T) -> Result<(), Error> {
        if !theta.finite() {
            return Err(Error::NonFinite { name: "horizon" });
        }
        if theta < T::one() || theta > T::of_f64(16.0) {
            return Err(Error::OutOfRange {
                name: "horizon",
                range: "[1, 16]",
            });
        }
        let lead = theta * self.h;
        let (phi, gamma) = zoh_coefficients::<T, N>(lead);
        if !lead.finite() || !all_finite(&phi) || !all_finite(&gamma) {
            return Err(Error::OutOfRange {
                name: "h",
                range: "values with (θh)^n/n! finite",
            });
        }
        self.steady = self
            .inner
            .steady_linear()
            .and_then(|law| steady_row(law, &phi, &gamma));
        (self.horizon, self.lead, self.phi, self.gamma) = (theta, lead, phi, gamma);
        self.schedule();
        Ok(())
    }

    /// The discretized controller.
    pub fn inner(&self) -> &C {
        &self.inner
    }
    /// The period `h`.
    pub fn period(&self) -> T {
        self.h
    }
    /// The horizon `θ` in periods.
    pub fn horizon(&self) -> T {
        self.horizon
    }
    /// The output limit.
    pub fn u_max(&self) -> T {
        self.u_max
    }
    /// The cap on law evaluations per sample.
    pub fn max_evaluations(&self) -> u32 {
        self.max_evaluations
    }
    /// The gain `κ(t)` of the discretized controller.
    pub fn kappa(&self, t: T) -> T {
        self.inner.kappa(t)
    }

    /// `Φ(θh) x + Γ(θh) u`: the state the held `u` gives `θh` after `x`.
    pub fn predict(&self, x: &SVector<T, N>, u: T) -> SVector<T, N> {
        self.free(x) + self.gamma * u
    }

    /// `Φ(θh) x`: `(Φx)_i = x_i + Σ_{j>i} c_{j−i} x_j` (`c_0 = 1`).
    #[inline]
    fn free(&self, x: &SVector<T, N>) -> SVector<T, N> {
        let mut out = SVector::<T, N>::zeros();
        let coefficients = self.phi.as_slice().get(1..).unwrap_or(&[]);
        for (i, o) in out.iter_mut().enumerate() {
            let mut tail = x.as_slice().get(i..).unwrap_or(&[]).iter();
            let mut acc = tail.next().copied().unwrap_or(T::zero());
            for (xj, c) in tail.zip(coefficients) {
                acc += *c * *xj;
            }
            *o = acc;
        }
        out
    }

    /// The time at which the law is evaluated and the law's linear form
    /// there if it has one ([`Controller::linear_form_at`]): `t + θh`,
    /// or `t` itself when the gain drops over `(t, t + θh]` (`κ(t + θh) <
    /// κ(t)`: the window of a predefined-time controller ends there, and the
    /// law that acts over the period is still the window's). One gain
    /// evaluation at `t + θh` (the form carries it), and at `t` only where
    /// the controller cannot rule out the drop without it
    /// ([`Controller::gain_change`]).
    ///
    /// For a sample the caller has placed before the landing's start: from
    /// `fast_from` on (in the window, with the landing covering its end)
    /// the gain cannot drop up to `t + θh`, and no gain comparison is made.
    #[inline]
    fn prediction(&self, t: T) -> (T, Option<LinearForm<T, N>>) {
        let tp = t + self.lead;
        if t >= self.fast_from {
            return (tp, self.inner.linear_form_at(tp));
        }
        let form = self.inner.linear_form_at(tp);
        let kappa_p = match &form {
            Some(f) => f.kappa,
            None => self.inner.kappa(tp),
        };
        match self.inner.gain_change(t, tp, kappa_p) {
            GainChange::Drops => (t, self.inner.linear_form_at(t)),
            GainChange::Holds => (tp, form),
        }
    }

    /// `min(u_max, c)`: the output limit under a law limited to `±c`.
    #[inline]
    fn limit(&self, c: T) -> T {
        if c < self.u_max {
            c
        } else {
            self.u_max
        }
    }

    /// `v` clamped to `[−u_max, u_max]` (`0` for NaN, which a total
    /// controller never returns).
    #[inline]
    fn sat(&self, v: T) -> T {
        if v > self.u_max {
            self.u_max
        } else if v < -self.u_max {
            -self.u_max
        } else if v.nan() {
            T::zero()
        } else {
            v
        }
    }

    /// The affine map of the closed form for a controller linear in `x` at
    /// the prediction time ([`Controller::linear_form_at`]: `C(tp, x) =
    /// clamp(r · x, ±c)`, `r_i = g_i s^(n−i+1)`): `F(u) = u − sat(a + b u)`
    /// with `a = r · Φ(θh) x`, `b = r · Γ(θh)`, both by Horner's rule in
    /// `s`; returns `(a, b, min(u_max, c))`.
    #[inline]
    fn affine(&self, form: &LinearForm<T, N>, x: &SVector<T, N>) -> (T, T, T) {
        let z = self.free(x);
        let s = form.scale;
        // a = Σ g_i s^(n−i+1) z_i, b = Σ g_i s^(n−i+1) Γ_i in one pass.
        let mut terms = form
            .g
            .iter()
            .zip(z.iter().zip(self.gamma.iter()))
            .map(|(g, (z, c))| (*g * *z, *g * *c));
        let (mut a, mut b) = terms.next().unwrap_or((T::zero(), T::zero()));
        for (ta, tb) in terms {
            a = a * s + ta;
            b = b * s + tb;
        }
        (a * s, b * s, self.limit(form.u_max))
    }

    /// The closed-form solve: for `b < 1`, `F` is increasing and its root is
    /// `u = clamp(a / (1 − b), ±min(u_max, c))` (where the clamp bites, `F`
    /// vanishes at the limit: `a + b u` lies beyond it); for the steady law
    /// the same quotient through the precomputed row, `u = clamp(w · x, …)`.
    /// `None` (the iterative solve then runs) for `b >= 1`, a non-finite
    /// `tp`, or a non-finite quotient (which a non-finite `x` always gives:
    /// it makes `(Φx)_1` non-finite, and `g_1 s^n (Φx)_1` with it; and
    /// every `w_j x_j`).
    #[inline]
    fn closed_form(&self, tp: T, form: &LinearForm<T, N>, x: &SVector<T, N>) -> Option<T> {
        // `0 · tp` is `±0` for a finite `tp` and NaN otherwise: a non-finite
        // time leaves the closed form (`u = 0` from the solve).
        let (a, b, lim) = self.affine(form, x);
        let d = (T::one() - b) + T::zero() * tp;
        if d.nan() || d <= T::zero() {
            return None;
        }
        clamp_finite(a / d, lim)
    }

    /// The closed form of the steady law ([`Controller::steady_at`]: the law
    /// is `clamp(r · x, ±c)` over the whole horizon):
    /// `u = clamp(w · x, ±min(u_max, c))`, the quotient `a/(1 − b)` through
    /// the precomputed row; `None` without a steady row, for a non-finite
    /// `t` or a non-finite `w · x`.
    #[inline]
    fn steady_form(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let (w, c) = self.steady.as_ref()?;
        let lim = self.limit(*c);
        // `0 · t` as `0 · tp` above.
        clamp_finite(w.dot(x) + T::zero() * t, lim)
    }

    /// The control `u_k` to hold over `[t_k, t_k + h)` for the sampled state
    /// `x_k` at `t_k`: [`ImplicitController::step`]`(t, x).u`.
    #[inline]
    pub fn control(&self, t: T, x: &SVector<T, N>) -> T {
        if t >= self.threshold {
            if self.inner.steady_at(t) {
                if let Some(u) = self.steady_form(t, x) {
                    return u;
                }
            } else if let Some(u) = self.landing_form(x) {
                return u;
            }
        }
        let (tp, form) = self.prediction(t);
        if let Some(u) = form.and_then(|form| self.closed_form(tp, &form, x)) {
            return u;
        }
        self.solve(t, tp, x).u
    }

    /// The landing's control, for a sample time the caller has placed in
    /// it (`t >= start` and not [`Controller::steady_at`]):
    /// `clamp(d · x, ±u_max)` (`±u_max` where `d · x` overflows), `0` for a
    /// non-finite `x` (or a NaN `d · x`); `None` without a landing.
    #[inline]
    fn landing_form(&self, x: &SVector<T, N>) -> Option<T> {
        self.landing?;
        self.deadbeat_form(x)
    }

    /// `clamp(d · x, ±u_max)` for the deadbeat row `d` (`±u_max` where
    /// `d · x` overflows), `0` for a non-finite `x` (or a NaN `d · x`);
    /// `None` without a deadbeat row.
    #[inline]
    fn deadbeat_form(&self, x: &SVector<T, N>) -> Option<T> {
        let q = self.deadbeat.as_ref()?.dot(x);
        Some(if q.abs() <= self.u_max {
            q
        } else if q.finite() || (all_finite(x) && !q.nan()) {
            // Beyond the limit, or an overflowed product of a finite state.
            clamp_sym(q, self.u_max)
        } else {
            T::zero()
        })
    }

    /// Solves `F(u) = u − sat(C(t + θh, Φ(θh) x + Γ(θh) u)) = 0` for the
    /// sample `(t, x)` (module docs). Never fails: at most
    /// [`ImplicitController::max_evaluations`] law evaluations, `u` in
    /// `[−u_max, u_max]`; a non-finite `t` or `x` gives `u = 0`.
    pub fn step(&self, t: T, x: &SVector<T, N>) -> ImplicitStep<T> {
        let steady = t >= self.threshold && self.inner.steady_at(t);
        if !steady && t >= self.threshold {
            if let Some(u) = self.landing_form(x) {
                return ImplicitStep {
                    landing: true,
                    ..ImplicitStep::root(u, T::zero(), 0)
                };
            }
        }
        let (tp, form) = self.prediction(t);
        let closed = steady
            .then(|| self.steady_form(t, x))
            .flatten()
            .or_else(|| form.and_then(|form| self.closed_form(tp, &form, x)));
        if let Some(u) = closed {
            // `F(u)` from the affine map, or (a steady law without a
            // linear form) from one law evaluation.
            let (residual, evaluations) = match form {
                Some(form) => {
                    let (a, b, lim) = self.affine(&form, x);
                    (u - clamp_sym(a + b * u, lim), 0)
                }
                None => (u - self.sat(self.inner.control(tp, &self.predict(x, u))), 1),
            };
            return ImplicitStep::root(u, residual, evaluations);
        }
        let solved = self.solve(t, tp, x);
        if solved.evaluations == 0 && solved.converged && !solved.floor {
            // The law's own solve: its residual from one evaluation.
            let u = solved.u;
            return ImplicitStep {
                residual: u - self.sat(self.inner.control(tp, &self.predict(x, u))),
                evaluations: 1,
                ..solved
            };
        }
        solved
    }
}
