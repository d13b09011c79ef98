//! [`RowSink`]: a run hands every row of one of its trajectories (the
//! accepted steps or the uniform grid) to a callback as it records it, and
//! keeps only an evenly thinned subset of at most `keep` rows, so that a
//! front end can stream a long trajectory to a file in bounded memory.

use std::fmt;
use std::sync::{Arc, Mutex};

/// One recorded row, as handed to a [`RowSink`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row<'a> {
    /// The time.
    pub t: f64,
    /// The state.
    pub x: &'a [f64],
    /// The control applied.
    pub u: f64,
    /// The gain `κ(t)`.
    pub kappa: f64,
    /// The scaled time `τ`.
    pub tau: f64,
    /// The controller phase's [`name`](ptc_core::Phase::name).
    pub phase: &'static str,
    /// How the row was produced ([`Regime::name`](super::Regime::name)).
    pub mode: &'static str,
}

/// Which trajectory of a run a [`RowSink`] receives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Streamed {
    /// Every accepted step (continuous) or sample (sampled-data).
    Steps,
    /// The uniform grid (`grid_dt`; continuous runs only).
    Grid,
}

/// The callback of a [`RowSink`].
type RowFn = dyn FnMut(&Row<'_>) + Send;

/// A callback that receives every row of the trajectory `which` of a run,
/// in time order, as the run records it ([`SimOptions::stream`](super::SimOptions::stream)).
/// The run's result then keeps at most `keep` of those rows (at least 2):
/// every row while there are at most `keep`; past that, every `s`-th row
/// (`s` a power of two, doubled each time the kept rows would exceed
/// `keep`) and the last one. The other trajectory, the settling times and
/// the maxima are unchanged.
#[derive(Clone)]
pub struct RowSink {
    f: Arc<Mutex<RowFn>>,
    /// The trajectory streamed.
    pub which: Streamed,
    /// How many of its rows the result keeps at most.
    pub keep: usize,
}

impl RowSink {
    /// A sink calling `f` on every row of `which`, the result keeping at
    /// most `keep` rows (at least 2).
    pub fn new(which: Streamed, keep: usize, f: impl FnMut(&Row<'_>) + Send + 'static) -> Self {
        Self {
            f: Arc::new(Mutex::new(f)),
            which,
            keep: keep.max(2),
        }
    }

    /// Hands `row` to the callback (a callback that panicked before is
    /// called again: the sink holds no state of its own).
    pub(super) fn send(&self, row: &Row<'_>) {
        let mut f = self.f.lock().unwrap_or_else(|p| p.into_inner());
        f(row);
    }
}

impl fmt::Debug for RowSink {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("RowSink")
            .field("which", &self.which)
            .field("keep", &self.keep)
            .finish_non_exhaustive()
    }
}

impl PartialEq for RowSink {
    /// Two sinks are equal if they share the callback and its settings.
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.f, &other.f) && self.which == other.which && self.keep == other.keep
    }
}
