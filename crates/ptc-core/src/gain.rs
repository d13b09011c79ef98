//! The time-base generator `κ(t)` (the gain) and the time scaling
//! `τ = φ(t)`: docs/method.md §2 (the paper's §3, eq. (TBG), Lemma 1).
//!
//! ```text
//! κ(t)    = η / (α (Tc − η (t − t0)))      for t ∈ [t0, t0 + Tc)
//! κ(t)    = 1                               otherwise
//! κ'(t)   = α κ(t)²                         (inside the window)
//! τ = φ(t)      = −(1/α) ln(1 − η (t − t0)/Tc)
//! t = φ⁻¹(τ)    = (Tc/η)(1 − exp(−α τ)) + t0,      dt/dτ = 1/κ
//! Ω(t)    = diag(1, κ, κ², …, κ^(n−1)),          x = Ω y
//! ```
//!
//! `κ` is increasing on the window, so `η / (α Tc (1 − η))` is both its bound
//! and its value at the end of the window (Corollary 2); it is infinite when
//! `η = 1`. To never produce `inf`, the gain saturates at a configurable
//! `kappa_max` (see [`TimeBaseGenerator::with_kappa_max`]).

use crate::error::{check_finite, check_positive, Error};
use crate::real::positive;
use crate::real::Real;
use nalgebra::SVector;

/// Where a time lies relative to the window `[t0, t0 + Tc)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Phase {
    /// `t < t0`: the controller is not armed yet; `κ = 1` and `u = w_L(x)`.
    Before,
    /// `t0 <= t < t0 + Tc`: the redesigned law `u = κⁿ υ(Ω⁻¹ x)`.
    Window,
    /// `t >= t0 + Tc` (or `t` is NaN): `κ = 1` and `u = w_L(x)`.
    After,
}

impl Phase {
    /// The phase's lowercase name: `"before"`, `"window"` or `"after"` (the
    /// spelling of the `ptc` command's CSV and of the Python bindings).
    ///
    /// ```
    /// assert_eq!(ptc_core::Phase::Window.name(), "window");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Phase::Before => "before",
            Phase::Window => "window",
            Phase::After => "after",
        }
    }
}

/// The time-base generator: the gain `κ(t)` and the time scaling `φ`.
///
/// Configuration (`Tc`, `α`, `η`, `t0`, `kappa_max`) is validated once in the
/// constructor; every method afterwards is total (no panic, no `Result`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeBaseGenerator<T> {
    tc: T,
    alpha: T,
    eta: T,
    t0: T,
    kappa_max: T,
    /// `α Tc / η = 1/κ(t0)`.
    kinv0: T,
    /// `1 / kappa_max`.
    kinv_min: T,
}

impl<T: Real> TimeBaseGenerator<T> {
    /// A gain with UBST `tc`, rate `alpha` and `eta`, armed at `t0 = 0`.
    ///
    /// Requires `tc > 0`, `alpha > 0`, `0 < eta <= 1`, all finite. The
    /// saturation level defaults to `kappa_max = η / (α Tc ε)` (ε the machine
    /// epsilon): the gain at `Tc − t = Tc ε`, below which `Tc − t` is not
    /// resolvable in the float type anyway (≈ 4.5e14 in f64 and 8.4e5 in f32
    /// for Ex:Linear). For `η < 1` it never binds unless `1 − η < ε`.
    ///
    /// ```
    /// use ptc_core::TimeBaseGenerator;
    /// let g = TimeBaseGenerator::<f64>::new(10.0, 1.0, 1.0)?;
    /// assert_eq!(g.kappa(0.0), 0.1); // κ(t0) = η/(α Tc)
    /// assert_eq!(g.kappa(5.0), 0.2);
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(tc: T, alpha: T, eta: T) -> Result<Self, Error> {
        let tc = check_positive("tc", tc)?;
        let alpha = check_positive("alpha", alpha)?;
        let eta = check_positive("eta", eta)?;
        if eta > T::one() {
            return Err(Error::OutOfRange {
                name: "eta",
                range: "(0, 1]",
            });
        }
        let kinv0 = alpha * tc / eta;
        let kappa_max = T::one() / (kinv0 * T::EPSILON);
        if !positive(kinv0) || !positive(kappa_max) {
            return Err(Error::OutOfRange {
                name: "tc",
                range: "a range where alpha*tc/eta and its inverse are finite",
            });
        }
        Ok(Self {
            tc,
            alpha,
            eta,
            t0: T::zero(),
            kappa_max,
            kinv0,
            kinv_min: T::one() / kappa_max,
        })
    }

    /// The same gain armed at `t0` (finite).
    ///
    /// ```
    /// use ptc_core::TimeBaseGenerator;
    /// let g = TimeBaseGenerator::<f64>::new(10.0, 1.0, 1.0)?.with_t0(2.0)?;
    /// assert_eq!(g.kappa(2.0), 0.1);
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn with_t0(mut self, t0: T) -> Result<Self, Error> {
        self.rearm(t0)?;
        Ok(self)
    }

    /// The same gain saturated at `kappa_max` instead of the default.
    ///
    /// Requires `kappa(t0) = η/(α Tc) <= kappa_max`, finite.
    ///
    /// ```
    /// use ptc_core::TimeBaseGenerator;
    /// let g = TimeBaseGenerator::<f32>::new(10.0, 1.0, 1.0)?.with_kappa_max(1e3)?;
    /// assert_eq!(g.kappa(10.0 - 1e-6), 1e3); // saturated near Tc
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn with_kappa_max(mut self, kappa_max: T) -> Result<Self, Error> {
        let kappa_max = check_positive("kappa_max", kappa_max)?;
        if kappa_max * self.kinv0 < T::one() {
            return Err(Error::OutOfRange {
                name: "kappa_max",
                range: "[eta/(alpha*tc), MAX]",
            });
        }
        self.kappa_max = kappa_max;
        self.kinv_min = T::one() / kappa_max;
        Ok(self)
    }

    /// Re-arms the gain at a new start time `t0` (a set-point change, a new
    /// manoeuvre). Fails only if `t0` is not finite, leaving `self` unchanged.
    pub fn rearm(&mut self, t0: T) -> Result<(), Error> {
        self.t0 = check_finite("t0", t0)?;
        Ok(())
    }

    /// `Tc`, the predefined upper bound of the settling time.
    pub fn tc(&self) -> T {
        self.tc
    }
    /// `α`.
    pub fn alpha(&self) -> T {
        self.alpha
    }
    /// `η`.
    pub fn eta(&self) -> T {
        self.eta
    }
    /// The start time `t0`.
    pub fn t0(&self) -> T {
        self.t0
    }
    /// The saturation level of `κ`.
    pub fn kappa_max(&self) -> T {
        self.kappa_max
    }

    /// The bound of the gain on the window, `η / (α Tc (1 − η))`
    /// (Corollary 2); `None` when `η = 1` (unbounded).
    pub fn bound(&self) -> Option<T> {
        if self.eta < T::one() {
            Some(self.eta / (self.alpha * self.tc * (T::one() - self.eta)))
        } else {
            None
        }
    }

    /// The phase of time `t`.
    #[inline]
    pub fn phase(&self, t: T) -> Phase {
        let dt = t - self.t0;
        if dt < T::zero() {
            Phase::Before
        } else if dt < self.tc {
            Phase::Window
        } else {
            Phase::After
        }
    }

    /// Inside the window, `(1/κ(t), saturated)` where
    /// `1/κ = α (Tc − η (t − t0)) / η = α Tc/η − α (t − t0)`, floored at
    /// `1/kappa_max`; `None` outside the window.
    #[inline]
    pub fn kappa_inv_in_window(&self, t: T) -> Option<(T, bool)> {
        let dt = t - self.t0;
        if dt >= T::zero() && dt < self.tc {
            Some(self.kappa_inv_elapsed(dt))
        } else {
            None
        }
    }

    /// `(1/κ, saturated)` at the elapsed time `dt = t − t0` of a time that
    /// the caller knows to be inside the window (a [`TickClock`](crate::TickClock)
    /// decides it on integers): `1/κ = α Tc/η − α dt`, floored at
    /// `1/kappa_max`.
    #[inline]
    pub fn kappa_inv_elapsed(&self, dt: T) -> (T, bool) {
        let kinv = self.kinv0 - self.alpha * dt;
        if kinv > self.kinv_min {
            (kinv, false)
        } else {
            (self.kinv_min, true)
        }
    }

    /// `κ(t)`, saturated at `kappa_max`; `1` outside the window.
    #[inline]
    pub fn kappa(&self, t: T) -> T {
        match self.kappa_inv_in_window(t) {
            Some((kinv, false)) => T::one() / kinv,
            Some((_, true)) => self.kappa_max,
            None => T::one(),
        }
    }

    /// `κ'(t) = α κ²` inside the window where `κ` is not saturated, else 0.
    #[inline]
    pub fn kappa_dot(&self, t: T) -> T {
        match self.kappa_inv_in_window(t) {
            Some((kinv, false)) => {
                // (α/κ⁻¹)/κ⁻¹ avoids the underflow of κ⁻² for tiny α; an
                // overflow saturates at MAX (never inf).
                let v = (self.alpha / kinv) / kinv;
                if v.finite() {
                    v
                } else {
                    T::MAX
                }
            }
            _ => T::zero(),
        }
    }

    /// `τ = φ(t) = −(1/α) ln(1 − η (t − t0)/Tc)` inside the window (computed
    /// with `ln_1p` for accuracy near `t0`); `0` before it; its value at the end
    /// of the window after it, `−ln(1 − η)/α` (for `η = 1`, the `τ` at which
    /// `κ` saturates, `ln(kappa_max · α Tc/η)/α`). Consistent with the
    /// saturated gain: `τ = ln(κ(t)/κ(t0))/α`.
    pub fn tau(&self, t: T) -> T {
        self.tau_elapsed(t - self.t0)
    }

    /// `τ` at the elapsed time `dt = t − t0` (see [`Self::tau`]).
    pub fn tau_elapsed(&self, dt: T) -> T {
        let tau_sat = (self.kinv0 / self.kinv_min).ln() / self.alpha;
        if dt <= T::zero() {
            return T::zero();
        }
        // A NaN `t` is `Phase::After` (see `phase`), so it gets the value after
        // the window, like any later `t` (not `tau_sat`, which for `η < 1` is
        // not the end-of-window value).
        let dt = if dt < self.tc { dt } else { self.tc };
        let arg = self.eta * dt / self.tc;
        if arg >= T::one() {
            return tau_sat;
        }
        let tau = -(-arg).ln_1p() / self.alpha;
        if tau < tau_sat {
            tau
        } else {
            tau_sat
        }
    }

    /// `t = φ⁻¹(τ) = (Tc/η)(1 − exp(−α τ)) + t0`, computed as
    /// `t0 − (Tc/η) expm1(−α τ)`. Maps `[0, ∞)` onto `[t0, t0 + Tc/η)`.
    pub fn t_of_tau(&self, tau: T) -> T {
        self.t0 - (self.tc / self.eta) * (-self.alpha * tau).exp_m1()
    }

    /// `y = Ω(t)⁻¹ x`, i.e. `y_i = x_i / κ^(i−1)`, computed by multiplying
    /// with `1/κ` (finite, never a division by a huge `κ`); `y = x` outside
    /// the window.
    #[inline]
    pub fn omega_inv<const N: usize>(&self, t: T, x: &SVector<T, N>) -> SVector<T, N> {
        match self.kappa_inv_in_window(t) {
            Some((kinv, _)) => scale_by_powers(x, kinv),
            None => *x,
        }
    }

    /// `x = Ω(t) y`, i.e. `x_i = κ^(i−1) y_i` (saturated `κ`).
    #[inline]
    pub fn omega<const N: usize>(&self, t: T, y: &SVector<T, N>) -> SVector<T, N> {
        scale_by_powers(y, self.kappa(t))
    }
}

/// `v_i · r^(i−1)` for `i = 1..n`, by running products (no `powi`).
#[inline]
pub(crate) fn scale_by_powers<T: Real, const N: usize>(v: &SVector<T, N>, r: T) -> SVector<T, N> {
    let mut out = *v;
    let mut p = T::one();
    for c in out.iter_mut() {
        *c *= p;
        p *= r;
    }
    out
}
