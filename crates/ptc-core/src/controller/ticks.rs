//! [`TickController`]: Theorem 1's controller driven by integer ticks
//! (docs/method.md §2.1): armed at an uptime tick, evaluated at the ticks
//! elapsed since then, so that `f32` firmware keeps the window's time
//! resolution over any uptime.

use super::output::Diagnostics;
use super::predefined::PredefinedTimeController;
use super::state::State;
use crate::clock::TickClock;
use crate::error::Error;
use crate::gain::Phase;
use crate::law::Law;
use crate::real::Real;

/// A [`PredefinedTimeController`] on a tick clock:
///
/// ```text
/// k = now − armed_at                 (integer ticks since the arming)
/// u = κ(k/hz)ⁿ υ(Ω(k/hz)⁻¹ x)         for k < K = ⌈Tc · hz⌉
/// u = w_L(x)                          for k >= K, and before the arming
/// ```
///
/// The gain's own `t0` plays no part: the window starts at the arming tick.
/// The phase is decided on integers ([`TickClock`]); inside the window the
/// controller is evaluated at `t − t0 = k/hz` exactly as
/// [`Controller::control`](crate::Controller::control) is at that time, so
/// the result does not depend on the uptime at which it was armed.
///
/// ```
/// use ptc_core::{examples, TickController};
/// // Ex:Linear in f32 on a 1 kHz SysTick, armed after 30 days of uptime.
/// let mut ctrl = TickController::new(examples::linear::<f32>()?, 1000)?;
/// let now: u64 = 30 * 86_400 * 1000;
/// ctrl.arm(now);
/// let u = ctrl.control(now + 2_500, [50.0f32, 50.0, 50.0]); // 2.5 s after arming
/// assert_eq!(u, ctrl.control_elapsed(2_500, [50.0, 50.0, 50.0]));
/// # Ok::<(), ptc_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy)]
pub struct TickController<T: Real, const N: usize, W0, WL> {
    inner: PredefinedTimeController<T, N, W0, WL>,
    clock: TickClock<T>,
    armed_at: u64,
}

impl<T: Real, const N: usize, W0: Law<T, N>, WL: Law<T, N>> TickController<T, N, W0, WL> {
    /// `inner` on a clock of `hz` ticks per second, armed at tick 0.
    ///
    /// Fails as [`TickClock::new`] does for `hz` and the gain's `Tc`.
    pub fn new(inner: PredefinedTimeController<T, N, W0, WL>, hz: u32) -> Result<Self, Error> {
        let clock = TickClock::new(hz, inner.gain().tc())?;
        Ok(Self {
            inner,
            clock,
            armed_at: 0,
        })
    }

    /// Arms the controller at the uptime tick `now`: the window is
    /// `[now, now + K)` (a set-point change, a new manoeuvre).
    pub fn arm(&mut self, now: u64) {
        self.armed_at = now;
    }

    /// The tick at which the controller was armed.
    pub fn armed_at(&self) -> u64 {
        self.armed_at
    }

    /// The clock (tick rate, window in ticks).
    pub fn clock(&self) -> &TickClock<T> {
        &self.clock
    }

    /// The controller (gain, laws, output limit).
    pub fn inner(&self) -> &PredefinedTimeController<T, N, W0, WL> {
        &self.inner
    }

    /// The control at the uptime tick `now`: [`Self::control_elapsed`] at
    /// `now − armed_at`, or `w_L(x)` if `now` is before the arming.
    #[inline]
    pub fn control(&self, now: u64, x: impl State<T, N>) -> T {
        match now.checked_sub(self.armed_at) {
            Some(k) => self.control_elapsed(k, x),
            None => self.inner.control_elapsed(None, &x.to_svector()),
        }
    }

    /// The control `k` ticks after the arming. Total: never panics, never
    /// NaN or ±inf.
    #[inline]
    pub fn control_elapsed(&self, k: u64, x: impl State<T, N>) -> T {
        self.inner
            .control_elapsed(self.clock.elapsed_in_window(k), &x.to_svector())
    }

    /// The control with diagnostics at the uptime tick `now` (phase
    /// [`Phase::Before`] before the arming).
    pub fn diagnostics(&self, now: u64, x: impl State<T, N>) -> Diagnostics<T> {
        match now.checked_sub(self.armed_at) {
            Some(k) => self.diagnostics_elapsed(k, x),
            None => self
                .inner
                .diagnostics_elapsed(None, Phase::Before, &x.to_svector()),
        }
    }

    /// The control with diagnostics `k` ticks after the arming.
    pub fn diagnostics_elapsed(&self, k: u64, x: impl State<T, N>) -> Diagnostics<T> {
        self.inner.diagnostics_elapsed(
            self.clock.elapsed_in_window(k),
            self.clock.phase(k),
            &x.to_svector(),
        )
    }
}
