//! [`PredefinedTimeController`]: Theorem 1's controller, `u = κⁿ υ(Ω⁻¹ x)`
//! in the window `[t0, t0 + Tc)` and `w_L(x)` outside it.

use super::output::{check_u_max, sanitized, sanitized_law, within, Diagnostics, Saturation};
use super::traits::{horner, Controller, GainChange, LinearForm, SwitchingController};
use crate::auxiliary::AuxiliarySystem;
use crate::error::Error;
use crate::gain::{scale_by_powers, TimeBaseGenerator};
use crate::law::{ImplicitLine, Law};
use crate::real::all_finite;
use crate::real::Real;
use nalgebra::SVector;

/// The gain inside the window: `κ`, `1/κ`, and whether `κ` was held at
/// `kappa_max`.
#[derive(Debug, Clone, Copy)]
struct WindowGain<T> {
    /// `κ(t)`, saturated at `kappa_max`.
    kappa: T,
    /// `1/κ(t) = α Tc/η − α (t − t0)`, computed directly.
    kappa_inv: T,
    /// `κ` was held at `kappa_max`.
    saturated: bool,
}

/// The [`WindowGain`] at `t` inside the window, `None` outside it.
#[inline]
fn window_gain<T: Real>(gain: &TimeBaseGenerator<T>, t: T) -> Option<WindowGain<T>> {
    gain.kappa_inv_in_window(t)
        .map(|kinv| window_gain_of(gain, kinv))
}

/// The [`WindowGain`] of `(1/κ, saturated)`.
#[inline]
fn window_gain_of<T: Real>(
    gain: &TimeBaseGenerator<T>,
    (kappa_inv, saturated): (T, bool),
) -> WindowGain<T> {
    WindowGain {
        kappa: if saturated {
            gain.kappa_max()
        } else {
            T::one() / kappa_inv
        },
        kappa_inv,
        saturated,
    }
}

/// The predefined-time controller of Theorem 1: the redesigned law `w_L0`
/// inside `[t0, t0 + Tc)`, the law `w_L` outside it.
///
/// Configuration (the gain, `Q`, the laws, the linear fast path) is computed
/// once in [`PredefinedTimeController::new`]; [`Controller::control`] only
/// evaluates.
#[derive(Debug, Clone, Copy)]
pub struct PredefinedTimeController<T: Real, const N: usize, W0, WL> {
    gain: TimeBaseGenerator<T>,
    aux: AuxiliarySystem<T, N>,
    w0: W0,
    wl: WL,
    u_max: T,
    /// For a linear `w_L0`: `g = (f + ā)ᵀ Q⁻¹`, so `υ(y) = g · y`.
    linear: Option<SVector<T, N>>,
}

impl<T: Real, const N: usize, W0: Law<T, N>, WL: Law<T, N>> PredefinedTimeController<T, N, W0, WL> {
    /// The controller `u = κⁿ υ(Ω⁻¹ x)` in the window, `w_L(x)` outside it.
    ///
    /// Checks Theorem 1's premises that can be checked: `η >= 1 − exp(−α T_f)`
    /// with `T_f = w_L0.settling_bound()` (so `η = 1` when it is unknown or
    /// infinite), and for a linear `w_L0`, Lemma 2: every root of
    /// `sⁿ + k_1 sⁿ⁻¹ + … + k_n` has `Re λ < −α n` (Routh–Hurwitz on
    /// the shifted polynomial).
    ///
    /// ```
    /// use ptc_core::{Controller, LinearLaw, PredefinedTimeController, TimeBaseGenerator};
    /// use ptc_core::nalgebra::SVector;
    /// let gain = TimeBaseGenerator::new(10.0, 1.0, 1.0)?;
    /// let w0 = LinearLaw::new([21.0, 134.75, 257.25])?;
    /// let wl = LinearLaw::new([6.0, 11.0, 6.0])?;
    /// let ctrl = PredefinedTimeController::<f64, 3, _, _>::new(gain, w0, wl)?;
    /// let u = ctrl.control(0.0, &SVector::from([50.0, 50.0, 50.0]));
    /// assert!(u.is_finite());
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(gain: TimeBaseGenerator<T>, w0: W0, wl: WL) -> Result<Self, Error> {
        let aux = AuxiliarySystem::<T, N>::new(gain.alpha())?;
        let alpha = gain.alpha().as_f64();
        let eta = gain.eta().as_f64();
        let required = match w0.settling_bound() {
            Some(tf) => -libm::expm1(-alpha * tf.as_f64()),
            None => 1.0,
        };
        if eta < required - 4.0 * T::EPSILON.as_f64() {
            return Err(Error::EtaTooSmall { required });
        }
        let linear = match w0.linear_row() {
            Some(f) => {
                // k_i = −f_{n+1−i}
                let mut k = -f;
                k.as_mut_slice().reverse();
                let margin = alpha * N as f64;
                if !crate::hurwitz::roots_left_of(&crate::hurwitz::to_f64_array(&k), margin) {
                    return Err(Error::RootCondition { required: margin });
                }
                let g = aux.q_inv().transpose() * (f + aux.coefficients_rev());
                if !all_finite(&g) {
                    return Err(Error::OutOfRange {
                        name: "k",
                        range: "values with g = (f + a)ᵀ Q⁻¹ finite",
                    });
                }
                Some(g)
            }
            None => None,
        };
        Ok(Self {
            gain,
            aux,
            w0,
            wl,
            u_max: T::MAX,
            linear,
        })
    }

    /// The same controller with the output clamped to `±u_max` (finite,
    /// `> 0`): actuator saturation.
    ///
    /// ```
    /// use ptc_core::{examples, Controller};
    /// use ptc_core::nalgebra::SVector;
    /// let ctrl = examples::linear::<f64>()?.with_u_max(100.0)?;
    /// assert_eq!(ctrl.control(9.9, &SVector::from([5e4, 5e4, 5e4])).abs(), 100.0);
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn with_u_max(mut self, u_max: T) -> Result<Self, Error> {
        self.u_max = check_u_max(u_max)?;
        Ok(self)
    }

    /// The gain (time-base generator).
    pub fn gain(&self) -> &TimeBaseGenerator<T> {
        &self.gain
    }
    /// The auxiliary system (`a_i`, `Q`, `Q⁻¹`).
    pub fn auxiliary(&self) -> &AuxiliarySystem<T, N> {
        &self.aux
    }
    /// The redesigned law `w_L0`.
    pub fn w_l0(&self) -> &W0 {
        &self.w0
    }
    /// The post-window law `w_L`.
    pub fn w_l(&self) -> &WL {
        &self.wl
    }
    /// The output limit.
    pub fn u_max(&self) -> T {
        self.u_max
    }

    /// Re-arms the controller at a new start time `t0` (set-point change,
    /// new manoeuvre); fails only for a non-finite `t0`.
    pub fn rearm(&mut self, t0: T) -> Result<(), Error> {
        self.gain.rearm(t0)
    }

    /// `z = Q⁻¹ Ω(t)⁻¹ x` inside the window (`x` outside it): the coordinates
    /// in which the active law is evaluated.
    pub fn z_coordinates(&self, t: T, x: &SVector<T, N>) -> SVector<T, N> {
        self.z_in_window(t, x).unwrap_or(*x)
    }

    /// `z = Q⁻¹ Ω(t)⁻¹ x` if `t` is inside the window, else `None` (one
    /// window test gives both the phase and `1/κ`).
    #[inline]
    fn z_in_window(&self, t: T, x: &SVector<T, N>) -> Option<SVector<T, N>> {
        self.gain
            .kappa_inv_in_window(t)
            .map(|(kinv, _)| self.aux.to_z(&scale_by_powers(x, kinv)))
    }

    /// `υ(y)` at `y = Ω⁻¹ x` for the given gain (Proposition 1), with `w`
    /// the law's evaluation `w_L0(z, κ)` (or its continuation from one side).
    #[inline]
    fn upsilon(&self, x: &SVector<T, N>, kinv: T, w: impl Fn(&SVector<T, N>) -> T) -> T {
        let y = scale_by_powers(x, kinv);
        match self.linear {
            Some(g) => g.dot(&y),
            None => {
                let z = self.aux.to_z(&y);
                self.aux.upsilon_from(w(&z), &z)
            }
        }
    }

    /// `κⁿ υ(Ω⁻¹ x)`: for a linear law by Horner's rule in `κ` on `x`
    /// (`u = κ (g_n x_n + κ (g_{n−1} x_{n−1} + …))`), otherwise `υ` times
    /// `κ`, `n` times.
    #[inline]
    fn window_law(
        &self,
        x: &SVector<T, N>,
        kinv: T,
        kappa: T,
        w: impl Fn(&SVector<T, N>) -> T,
    ) -> T {
        match self.linear {
            Some(g) => horner(&g, x, kappa),
            None => {
                let mut u = self.upsilon(x, kinv, w);
                for _ in 0..N {
                    u *= kappa;
                }
                u
            }
        }
    }

    /// `u` at `(t, x)` with `w_L0(z, κ)` given by `w0(z, κ)` and `w_L(x)` by `wl(x)`.
    #[inline]
    fn evaluate(
        &self,
        t: T,
        x: &SVector<T, N>,
        sat: &mut Saturation,
        w0: impl Fn(&SVector<T, N>, T) -> T,
        wl: impl Fn(&SVector<T, N>) -> T,
    ) -> T {
        self.evaluate_with(window_gain(&self.gain, t), x, sat, w0, wl)
    }

    /// [`Self::evaluate`] with the window gain (or `None` outside the
    /// window) already computed.
    #[inline]
    fn evaluate_with(
        &self,
        gain: Option<WindowGain<T>>,
        x: &SVector<T, N>,
        sat: &mut Saturation,
        w0: impl Fn(&SVector<T, N>, T) -> T,
        wl: impl Fn(&SVector<T, N>) -> T,
    ) -> T {
        match gain {
            Some(WindowGain {
                kappa,
                kappa_inv: kinv,
                saturated,
            }) => {
                sat.kappa = saturated;
                if let Some(u) = self
                    .linear
                    .and_then(|g| within(horner(&g, x, kappa), self.u_max))
                {
                    return u;
                }
                sanitized(x, self.u_max, sat, |x| {
                    self.window_law(x, kinv, kappa, |z| w0(z, kappa))
                })
            }
            None => sanitized_law(&self.wl, x, self.u_max, sat, wl),
        }
    }
}

impl<T: Real, const N: usize, W0: Law<T, N>, WL: Law<T, N>> Controller<T, N>
    for PredefinedTimeController<T, N, W0, WL>
{
    #[inline]
    fn control(&self, t: T, x: &SVector<T, N>) -> T {
        let mut sat = Saturation::default();
        self.evaluate(
            t,
            x,
            &mut sat,
            |z, kappa| self.w0.eval(z, kappa),
            |x| self.wl.eval(x, T::one()),
        )
    }

    fn diagnostics(&self, t: T, x: &SVector<T, N>) -> Diagnostics<T> {
        // One window test for both `u` and `υ`.
        self.diagnostics_with(
            window_gain(&self.gain, t),
            self.gain.phase(t),
            self.gain.tau(t),
            x,
        )
    }

    #[inline]
    fn kappa(&self, t: T) -> T {
        self.gain.kappa(t)
    }

    /// In the window, for a linear `w_L0`: `r_i = g_i κ^(n−i+1)` (the row
    /// that Horner's rule in `κ` evaluates; `±inf` where it overflows, which
    /// no finite `r · x` then comes from); outside it, `w_L`'s row.
    #[inline]
    fn linear_at(&self, t: T) -> Option<(SVector<T, N>, T)> {
        let row = match window_gain(&self.gain, t) {
            Some(WindowGain { kappa, .. }) => {
                let mut row = self.linear?;
                let mut p = kappa;
                for r in row.iter_mut().rev() {
                    *r *= p;
                    p *= kappa;
                }
                row
            }
            None => self.wl.linear_row()?,
        };
        Some((row, self.u_max))
    }

    /// `κ` is `1` outside the window and nondecreasing inside it (`1/κ`
    /// decreases, `κ = 1/(1/κ)` is monotone in its rounding too), except
    /// where it meets `kappa_max`: it can drop only across a phase change
    /// or onto `kappa_max`, and only then is `κ(t)` evaluated.
    #[inline]
    fn gain_change(&self, t: T, later: T, kappa_later: T) -> GainChange {
        let (dt, dl) = (t - self.gain.t0(), later - self.gain.t0());
        let tc = self.gain.tc();
        if dt >= T::zero() && dl < tc {
            // Both in the window (`t <= later`).
            if kappa_later < self.gain.kappa_max() {
                return GainChange::Holds;
            }
        } else if self.steady_at(t) {
            // Both after the window (`later >= t`): `κ = 1` at both.
            return GainChange::Holds;
        } else if dl < T::zero() {
            // Both before the window: `κ = 1` at both.
            return GainChange::Holds;
        }
        if kappa_later < self.gain.kappa(t) {
            GainChange::Drops
        } else {
            GainChange::Holds
        }
    }

    /// `t − t0 >= Tc`: after the window, where `w_L` acts.
    #[inline]
    fn steady_at(&self, t: T) -> bool {
        t - self.gain.t0() >= self.gain.tc()
    }

    /// In the window, for a linear `w_L0`: `g` and `s = κ(t)` (the
    /// explicit call's Horner form); outside it, `w_L`'s row with `s = 1`.
    #[inline]
    fn linear_form_at(&self, t: T) -> Option<LinearForm<T, N>> {
        let (g, kappa) = match self.gain.kappa_inv_in_window(t) {
            Some(kinv) => (self.linear?, window_gain_of(&self.gain, kinv).kappa),
            None => (self.wl.linear_row()?, T::one()),
        };
        Some(LinearForm {
            g,
            scale: kappa,
            kappa,
            u_max: self.u_max,
        })
    }

    /// A linear `w_L`'s row: the law after the window.
    #[inline]
    fn steady_linear(&self) -> Option<(SVector<T, N>, T)> {
        Some((self.wl.linear_row()?, self.u_max))
    }

    /// In the window: `w_L0`'s solve on the line `z0 = Q⁻¹ Ω⁻¹ p`,
    /// `e = κⁿ Q⁻¹ Ω⁻¹ q`, `c = 1 − ā · e`, `m = ā · z0` ([`ImplicitLine`]),
    /// `u = κⁿ v`; outside it `w_L`'s on `z0 = p`, `e = q`, `c = 1`, `m = 0`.
    #[inline]
    fn implicit_control(&self, t: T, p: &SVector<T, N>, q: &SVector<T, N>) -> Option<T> {
        let u = match window_gain(&self.gain, t) {
            Some(WindowGain {
                kappa,
                kappa_inv: kinv,
                ..
            }) => {
                let mut kn = T::one();
                for _ in 0..N {
                    kn *= kappa;
                }
                let z0 = self.aux.to_z(&scale_by_powers(p, kinv));
                let e = self.aux.to_z(&scale_by_powers(q, kinv)) * kn;
                let line = ImplicitLine {
                    z0,
                    e,
                    c: T::one() - self.aux.upsilon_from(T::zero(), &e),
                    m: self.aux.upsilon_from(T::zero(), &z0),
                    kappa,
                };
                self.w0.implicit_along(&line)? * kn
            }
            None => self.wl.implicit_along(&ImplicitLine::autonomous(p, q))?,
        };
        (u.finite() && u.abs() <= self.u_max).then_some(u)
    }

    /// `(t0, t0 + Tc)`.
    #[inline]
    fn window(&self) -> Option<(T, T)> {
        Some((self.gain.t0(), self.gain.t0() + self.gain.tc()))
    }
}

impl<T: Real, const N: usize, W0: Law<T, N>, WL: Law<T, N>> PredefinedTimeController<T, N, W0, WL> {
    /// `u` at the elapsed time `dt = t − t0` of a time the caller has placed
    /// in the window (`Some(dt)`) or outside it (`None`): what
    /// [`TickController`](crate::TickController) calls after deciding the
    /// phase on integers.
    #[inline]
    pub(crate) fn control_elapsed(&self, dt: Option<T>, x: &SVector<T, N>) -> T {
        let mut sat = Saturation::default();
        self.evaluate_with(
            dt.map(|dt| window_gain_of(&self.gain, self.gain.kappa_inv_elapsed(dt))),
            x,
            &mut sat,
            |z, kappa| self.w0.eval(z, kappa),
            |x| self.wl.eval(x, T::one()),
        )
    }

    /// [`Controller::diagnostics`] at the elapsed time `dt` (as
    /// [`Self::control_elapsed`]) in the given phase.
    pub(crate) fn diagnostics_elapsed(
        &self,
        dt: Option<T>,
        phase: crate::gain::Phase,
        x: &SVector<T, N>,
    ) -> Diagnostics<T> {
        let tau = match (dt, phase) {
            (Some(dt), _) => self.gain.tau_elapsed(dt),
            (None, crate::gain::Phase::Before) => T::zero(),
            (None, _) => self.gain.tau_elapsed(self.gain.tc()),
        };
        self.diagnostics_with(
            dt.map(|dt| window_gain_of(&self.gain, self.gain.kappa_inv_elapsed(dt))),
            phase,
            tau,
            x,
        )
    }

    /// The diagnostics for a window gain (or `None`), phase and `τ`.
    fn diagnostics_with(
        &self,
        gain: Option<WindowGain<T>>,
        phase: crate::gain::Phase,
        tau: T,
        x: &SVector<T, N>,
    ) -> Diagnostics<T> {
        let mut saturation = Saturation::default();
        let u = self.evaluate_with(
            gain,
            x,
            &mut saturation,
            |z, kappa| self.w0.eval(z, kappa),
            |x| self.wl.eval(x, T::one()),
        );
        let (kappa, upsilon) = match gain {
            Some(WindowGain {
                kappa,
                kappa_inv: kinv,
                ..
            }) => {
                let mut ignore = Saturation::default();
                let ups = sanitized(x, T::MAX, &mut ignore, |x| {
                    self.upsilon(x, kinv, |z| self.w0.eval(z, kappa))
                });
                (kappa, ups)
            }
            None => (T::one(), u),
        };
        Diagnostics {
            u,
            phase,
            kappa,
            tau,
            upsilon,
            saturation,
        }
    }
}

impl<T: Real, const N: usize, W0: Law<T, N>, WL: Law<T, N>> SwitchingController<T, N>
    for PredefinedTimeController<T, N, W0, WL>
{
    fn switching(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        match self.z_in_window(t, x) {
            Some(z) => self.w0.switching(&z),
            None => self.wl.switching(x),
        }
    }

    /// Inside the window `z = Q⁻¹ y`, `y = Ω⁻¹ x` (`y_i = κ^−(i−1) x_i`), and
    /// `Q⁻¹` is unit lower triangular, so `z_1 … z_{n−1}` do not depend on
    /// `x_n` and `z_n = y_n + Σ_{j<n} (Q⁻¹)_{nj} y_j`: the law's surface
    /// value `z_n*` gives `y_n = z_n* − Σ_{j<n} (Q⁻¹)_{nj} y_j` and
    /// `x_n = y_n / κ^−(n−1)`. Outside it `z = x`.
    fn surface_last(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        let Some((kinv, _)) = self.gain.kappa_inv_in_window(t) else {
            return self.wl.surface_last(x);
        };
        let y = scale_by_powers(x, kinv);
        let zn = self.w0.surface_last(&self.aux.to_z(&y))?;
        // The sum as `to_z` forms it, so that σ at the result sees this `z_n`.
        let last_row = self.aux.q_inv().row(N.saturating_sub(1));
        let mut acc = T::zero();
        for (qv, yv) in last_row.iter().zip(y.iter()).take(N.saturating_sub(1)) {
            acc += *qv * *yv;
        }
        let mut p = T::one();
        for _ in 1..N {
            p *= kinv;
        }
        Some((zn - acc) / p)
    }

    fn switch_times(&self) -> [Option<T>; 2] {
        [Some(self.gain.t0()), Some(self.gain.t0() + self.gain.tc())]
    }

    fn control_on_side(&self, t: T, x: &SVector<T, N>, side: T) -> T {
        let mut sat = Saturation::default();
        self.evaluate(
            t,
            x,
            &mut sat,
            |z, kappa| self.w0.eval_on_side(z, kappa, side),
            |x| self.wl.eval_on_side(x, T::one(), side),
        )
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::examples;

    /// `σ` at `x_2 = surface_last(t, x)` is ~0 relative to the scale of `z`
    /// (the law's coordinates), and `σ` is below 0 just under it.
    fn check_on_surface<C: SwitchingController<f64, 2>>(
        c: &C,
        t: f64,
        x1: f64,
        z_of: impl Fn(&SVector<f64, 2>) -> SVector<f64, 2>,
    ) {
        let x2 = c.surface_last(t, &SVector::from([x1, 5.0])).unwrap();
        let on = SVector::from([x1, x2]);
        let s = c.switching(t, &on).unwrap();
        let z = z_of(&on);
        let scale = z.amax().max(f64::MIN_POSITIVE);
        assert!(
            s.abs() <= 8.0 * f64::EPSILON * scale,
            "t = {t}, x1 = {x1:e}: sigma = {s:e}, z = {z:?}"
        );
        let below = SVector::from([x1, x2 - 1e-6 * x2.abs().max(1e-300)]);
        assert!(
            c.switching(t, &below).unwrap() < 0.0,
            "t = {t}, x1 = {x1:e}"
        );
    }

    /// Inside the window (`κ` from 1/10 to saturated), after it, and for
    /// the autonomous controller; a linear law has no surface.
    #[test]
    fn surface_last_is_on_the_switching_surface() {
        let ctrl = examples::polyakov::<f64>().unwrap();
        let auto = examples::polyakov_autonomous::<f64>().unwrap();
        let tc = ctrl.gain().t0() + ctrl.gain().tc();
        for x1 in [0.0, 1e-200, -3e-9, 0.7, -12.0, 1e40, -1e60] {
            for t in [0.0, 1.0, 5.0, 9.0, 9.999, tc - 1e-12, tc, tc + 3.0] {
                check_on_surface(&ctrl, t, x1, |x| ctrl.z_coordinates(t, x));
            }
            check_on_surface(&auto, 0.0, x1, |x| *x);
        }
        let lin = examples::linear::<f64>().unwrap();
        assert_eq!(lin.surface_last(1.0, &SVector::from([1.0, 2.0, 3.0])), None);
    }
}
