//! Output on a uniform grid of times, sampled from the dense output.

use nalgebra::SVector;

use super::StepView;

/// A uniform output grid `tₖ = t0 + k·dt`, `k = 0 … count−1` (each time
/// computed by one multiplication, no accumulated rounding).
///
/// Feed it every accepted step from the observer with
/// [`sample`](Self::sample); it emits the grid points that fall in the
/// step `[t_prev, t]`, evaluated on the step's dense output (the step-end
/// state exactly when a grid point coincides with it). Grid points before
/// the first step's start are skipped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UniformGrid {
    t0: f64,
    dt: f64,
    count: usize,
    next: usize,
}

impl UniformGrid {
    /// A grid of `count` points from `t0` with spacing `dt`; `None` unless
    /// `t0` is finite, `dt` finite and > 0.
    pub fn new(t0: f64, dt: f64, count: usize) -> Option<Self> {
        if t0.is_finite() && dt.is_finite() && dt > 0.0 {
            Some(Self {
                t0,
                dt,
                count,
                next: 0,
            })
        } else {
            None
        }
    }

    /// The `k`-th grid time `t0 + k·dt`.
    pub fn time(&self, k: usize) -> f64 {
        self.t0 + k as f64 * self.dt
    }

    /// Number of grid points.
    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether the grid has no points.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Last grid time (`t0` for an empty grid).
    pub fn last_time(&self) -> f64 {
        self.time(self.count.saturating_sub(1))
    }

    /// Index of the next grid point to be emitted.
    pub fn next_index(&self) -> usize {
        self.next
    }

    /// Whether every grid point has been emitted or skipped.
    pub fn is_done(&self) -> bool {
        self.next >= self.count
    }

    /// Emits `out(k, tₖ, y(tₖ))` for every pending grid point `tₖ ≤ step.t`
    /// (skipping those before `step.t_prev`).
    pub fn sample<const N: usize>(
        &mut self,
        step: &StepView<'_, N>,
        mut out: impl FnMut(usize, f64, SVector<f64, N>),
    ) {
        while self.next < self.count {
            let tk = self.time(self.next);
            if tk > step.t {
                break;
            }
            if tk >= step.t_prev {
                let y = if tk == step.t {
                    *step.y
                } else {
                    step.dense.eval(tk)
                };
                out(self.next, tk, y);
            }
            self.next = self.next.saturating_add(1);
        }
    }
}
