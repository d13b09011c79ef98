//! Time as integer ticks since the controller was armed: what a timer
//! interrupt counts (docs/method.md §2.1).
//!
//! ```text
//! window:   k < K,   K = ⌈Tc · hz⌉          (k/hz < Tc, decided on integers)
//! elapsed:  t − t0 = k / hz                 (one rounding, relative to k/hz)
//! ```
//!
//! An `f32` uptime in seconds has a spacing of `2.4e-4 s` at one hour and
//! `0.25 s` at 30 days, so a controller re-armed at the current uptime sees
//! its window's times rounded by that much. Counting ticks since the
//! arming keeps the elapsed time `k/hz` exact to half an ulp of itself,
//! whatever the uptime, and the phase (window or after) exact.

use crate::error::Error;
use crate::gain::Phase;
use crate::real::Real;

/// A tick rate and the window `[0, Tc)` in whole ticks.
///
/// Built for one `Tc` (the controller's) by [`TickClock::new`]; tick `k`
/// after the arming is in the window iff `k/hz < Tc` exactly, i.e.
/// `k < K = ⌈Tc · hz⌉` (computed exactly from the bits of `Tc`).
///
/// ```
/// use ptc_core::TickClock;
/// let clock = TickClock::<f32>::new(1000, 10.0)?; // SysTick at 1 kHz, Tc = 10 s
/// assert_eq!(clock.window_ticks(), 10_000);
/// assert_eq!(clock.elapsed_in_window(9_999), Some(9.999));
/// assert_eq!(clock.elapsed_in_window(10_000), None); // t − t0 = Tc: after
/// # Ok::<(), ptc_core::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TickClock<T> {
    hz: u32,
    /// `hz` in `T` (exact for `hz < 2^24` in `f32`).
    hz_t: T,
    /// `K = ⌈Tc · hz⌉`, at most `u32::MAX`.
    window: u32,
}

impl<T: Real> TickClock<T> {
    /// The clock of a timer at `hz` ticks per second for a window of
    /// length `tc` seconds.
    ///
    /// Requires `hz > 0`, `tc > 0` finite, and `⌈tc · hz⌉ < 2^32` (the
    /// window's ticks fit a `u32`: 49 days at 1 kHz).
    pub fn new(hz: u32, tc: T) -> Result<Self, Error> {
        if hz == 0 {
            return Err(Error::NotPositive { name: "hz" });
        }
        let tc = crate::error::check_positive("tc", tc)?;
        let window = ceil_times(tc.as_f64(), hz)
            .and_then(|k| u32::try_from(k).ok())
            .ok_or(Error::OutOfRange {
                name: "hz",
                range: "values with ceil(tc*hz) below 2^32",
            })?;
        Ok(Self {
            hz,
            hz_t: T::of_u32(hz),
            window,
        })
    }

    /// The tick rate (ticks per second).
    pub fn hz(&self) -> u32 {
        self.hz
    }

    /// `K = ⌈Tc · hz⌉`: the first tick after the window.
    pub fn window_ticks(&self) -> u32 {
        self.window
    }

    /// The phase of tick `k` after the arming: [`Phase::Window`] for
    /// `k < K`, else [`Phase::After`].
    #[inline]
    pub fn phase(&self, k: u64) -> Phase {
        if k < u64::from(self.window) {
            Phase::Window
        } else {
            Phase::After
        }
    }

    /// The elapsed time `k/hz` (seconds, rounded once: within half an ulp of
    /// itself for `k, hz < 2^24` in `f32`, `2^53` in `f64`) if tick `k` is in
    /// the window, else `None`.
    #[inline]
    pub fn elapsed_in_window(&self, k: u64) -> Option<T> {
        if k < u64::from(self.window) {
            // k < K <= u32::MAX: the conversion is lossless.
            Some(T::of_u32(k as u32) / self.hz_t)
        } else {
            None
        }
    }
}

/// `⌈v · hz⌉` for a finite `v > 0`, exactly (from the bits of `v`), if it
/// fits a `u64`.
fn ceil_times(v: f64, hz: u32) -> Option<u64> {
    let bits = v.to_bits();
    let biased = ((bits >> 52) & 0x7FF) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    // v = m · 2^e exactly.
    let (m, e) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), biased - 1075)
    };
    let p = u128::from(m) * u128::from(hz); // < 2^85
    let k = if e >= 0 {
        if e > 64 {
            return None;
        }
        p.checked_shl(e as u32)?
    } else {
        let sh = e.unsigned_abs();
        if sh >= 128 {
            u128::from(p != 0)
        } else {
            let q = p >> sh;
            let rem = p & ((1u128 << sh) - 1);
            q + u128::from(rem != 0)
        }
    };
    u64::try_from(k).ok()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// `⌈v hz⌉` against exact rational arithmetic on small cases, and the
    /// tie cases where `v · hz` is an integer.
    #[test]
    fn ceil_times_is_exact() {
        assert_eq!(ceil_times(10.0, 1000), Some(10_000));
        assert_eq!(ceil_times(65.0, 1000), Some(65_000));
        // 0.1 in f64 is 0.1000000000000000055…: 0.1 · 10 > 1.
        assert_eq!(ceil_times(0.1, 10), Some(2));
        // 0.1f32 = 0.100000001490116…: · 1000 = 100.0000014…
        assert_eq!(ceil_times(f64::from(0.1f32), 1000), Some(101));
        assert_eq!(ceil_times(0.5, 3), Some(2));
        assert_eq!(ceil_times(f64::MIN_POSITIVE, 1), Some(1));
        assert_eq!(ceil_times(5e-324, u32::MAX), Some(1));
        assert_eq!(ceil_times(1e30, 1), None);
        // Every k/8 for k < 200 at 8 Hz: exactly k ticks.
        for k in 1..200u64 {
            assert_eq!(ceil_times(k as f64 / 8.0, 8), Some(k));
        }
    }

    /// The window in ticks: `k/hz < Tc` on integers, including a `Tc`
    /// that is not a multiple of the tick.
    #[test]
    fn phase_is_exact_in_ticks() {
        let c = TickClock::<f32>::new(1000, 10.0).unwrap();
        assert_eq!(c.phase(0), Phase::Window);
        assert_eq!(c.phase(9_999), Phase::Window);
        assert_eq!(c.phase(10_000), Phase::After);
        assert_eq!(c.phase(u64::MAX), Phase::After);
        let c = TickClock::<f64>::new(3, 0.5).unwrap(); // ticks at 1/3 s
        assert_eq!(c.window_ticks(), 2);
        assert_eq!(c.elapsed_in_window(1), Some(1.0 / 3.0));
        assert_eq!(c.elapsed_in_window(2), None);
        assert_eq!(
            TickClock::<f32>::new(0, 1.0),
            Err(Error::NotPositive { name: "hz" })
        );
        assert!(TickClock::<f32>::new(1000, f32::INFINITY).is_err());
        assert!(TickClock::<f64>::new(u32::MAX, 2.0).is_err());
    }

    /// The elapsed time is `k/hz` rounded once, at any `k` in the window.
    #[test]
    fn elapsed_is_k_over_hz_rounded_once() {
        let c = TickClock::<f32>::new(1000, 65.0).unwrap();
        for k in (0..65_000u64).step_by(7) {
            let want = k as f64 / 1000.0;
            let got = f64::from(c.elapsed_in_window(k).unwrap());
            assert!(
                (got - want).abs() <= 0.5 * f64::from(f32::EPSILON) * want,
                "k = {k}"
            );
        }
    }
}
