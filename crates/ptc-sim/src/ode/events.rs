//! Events: sign changes of user functions `g(t, y)`, located on the dense
//! output by the Illinois (modified regula falsi) method.

use core::fmt;

use nalgebra::SVector;

use super::dense::DenseOutput;

/// Which sign changes of `g` count as an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `g` goes from `< 0` to `≥ 0`.
    Rising,
    /// `g` goes from `> 0` to `≤ 0`.
    Falling,
    /// Either.
    Both,
}

/// The direction of a located crossing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Crossing {
    /// `g` went from negative to non-negative.
    Rising,
    /// `g` went from positive to non-positive.
    Falling,
}

/// A boxed event function.
type BoxedEventFn<'a, const N: usize> = Box<dyn FnMut(f64, &SVector<f64, N>) -> f64 + 'a>;

/// An event function `g(t, y) → f64` with its direction filter and whether
/// it ends the integration.
///
/// Detection compares the signs of `g` at the two ends of each accepted
/// step: a step where `g` starts exactly at 0 does not fire, and an even
/// number of crossings inside one step is not seen (limit `h_max` if that
/// matters). The located time is the right end of the final root bracket,
/// i.e. a point where `g` already has its new sign (or is 0), so that
/// restarting there does not fire the same event again.
pub struct Event<'a, const N: usize> {
    g: BoxedEventFn<'a, N>,
    /// Which crossings count.
    pub direction: Direction,
    /// Whether the integration ends at this event.
    pub terminal: bool,
}

impl<'a, const N: usize> Event<'a, N> {
    /// Wraps an event function (boxed once, here; nothing is allocated per
    /// step).
    pub fn new(
        g: impl FnMut(f64, &SVector<f64, N>) -> f64 + 'a,
        direction: Direction,
        terminal: bool,
    ) -> Self {
        Self {
            g: Box::new(g),
            direction,
            terminal,
        }
    }

    /// Evaluates `g(t, y)`.
    pub fn eval(&mut self, t: f64, y: &SVector<f64, N>) -> f64 {
        (self.g)(t, y)
    }
}

impl<const N: usize> fmt::Debug for Event<'_, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Event")
            .field("direction", &self.direction)
            .field("terminal", &self.terminal)
            .finish_non_exhaustive()
    }
}

/// A located event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventHit<const N: usize> {
    /// Index of the event in the slice passed to `advance`.
    pub index: usize,
    /// Event time.
    pub t: f64,
    /// State at the event time (from the dense output).
    pub y: SVector<f64, N>,
    /// Direction of the crossing.
    pub crossing: Crossing,
    /// Whether the event was terminal.
    pub terminal: bool,
}

/// Sign-change test between the two ends of a step.
pub(crate) fn detect(direction: Direction, g_old: f64, g_new: f64) -> Option<Crossing> {
    let rising = g_old < 0.0 && g_new >= 0.0;
    let falling = g_old > 0.0 && g_new <= 0.0;
    match direction {
        Direction::Rising | Direction::Both if rising => Some(Crossing::Rising),
        Direction::Falling | Direction::Both if falling => Some(Crossing::Falling),
        _ => None,
    }
}

/// Locates the crossing of `g(t, u(t))` (u = dense output) in `(a, b]`,
/// where `g(a) = g_a` has the old sign and `g(b) = g_b` the new sign (or 0).
///
/// Illinois method: regula falsi, halving the function value kept at a
/// bracket end that is retained twice in a row; a bisection step is forced
/// whenever two iterations did not halve the bracket. Stops when the bracket
/// width is ≤ `rel_tol·max(|a|, |b|)`, when `g = 0` exactly, when the bracket
/// consists of adjacent floats, or after 200 iterations. Returns the right
/// bracket end and the state there.
pub(crate) fn locate<const N: usize>(
    event: &mut Event<'_, N>,
    dense: &DenseOutput<N>,
    crossing: Crossing,
    (mut a, mut g_a): (f64, f64),
    (mut b, mut g_b): (f64, f64),
    rel_tol: f64,
    evals: &mut usize,
) -> (f64, SVector<f64, N>) {
    let new_side = |v: f64| match crossing {
        Crossing::Rising => v >= 0.0,
        Crossing::Falling => v <= 0.0,
    };
    let mut y_b = dense.eval(b);
    if g_b == 0.0 {
        return (b, y_b);
    }
    // +1: the last update moved b; -1: it moved a.
    let mut side = 0_i32;
    let mut force_bisect = false;
    let mut width_ref = b - a;
    for iter in 0..200_u32 {
        let width = b - a;
        if width <= rel_tol * a.abs().max(b.abs()) {
            break;
        }
        let mid = a + 0.5 * width;
        if !(mid > a && mid < b) {
            break; // adjacent floating-point numbers
        }
        let c = if force_bisect {
            mid
        } else {
            let s = b - g_b * (b - a) / (g_b - g_a);
            if s > a && s < b {
                s
            } else {
                mid
            }
        };
        let y_c = dense.eval(c);
        let g_c = event.eval(c, &y_c);
        *evals = evals.saturating_add(1);
        if g_c == 0.0 {
            return (c, y_c);
        }
        if new_side(g_c) {
            b = c;
            g_b = g_c;
            y_b = y_c;
            if side == 1 {
                g_a *= 0.5;
            }
            side = 1;
        } else {
            // Old side, or NaN (treated as not yet crossed).
            a = c;
            g_a = g_c;
            if side == -1 {
                g_b *= 0.5;
            }
            side = -1;
        }
        if iter % 2 == 1 {
            let w = b - a;
            force_bisect = w > 0.5 * width_ref;
            width_ref = w;
        } else {
            force_bisect = false;
        }
        if !g_a.is_finite() {
            // Keep the secant formula usable after a NaN sample.
            g_a = match crossing {
                Crossing::Rising => -1.0,
                Crossing::Falling => 1.0,
            };
            force_bisect = true;
        }
    }
    (b, y_b)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn detect_filters_directions() {
        assert_eq!(detect(Direction::Rising, -1.0, 1.0), Some(Crossing::Rising));
        assert_eq!(detect(Direction::Rising, 1.0, -1.0), None);
        assert_eq!(
            detect(Direction::Falling, 1.0, -1.0),
            Some(Crossing::Falling)
        );
        assert_eq!(detect(Direction::Falling, -1.0, 1.0), None);
        assert_eq!(detect(Direction::Both, -1.0, 0.0), Some(Crossing::Rising));
        assert_eq!(detect(Direction::Both, 0.0, 1.0), None);
        assert_eq!(detect(Direction::Both, f64::NAN, 1.0), None);
        assert_eq!(detect(Direction::Both, 1.0, f64::NAN), None);
    }
}
