//! [`SweepSettings`]: what every sweep entry point takes besides the runs
//! themselves (the settling threshold, the bound the sample is held
//! against, the threads and a progress callback).

use core::fmt;

/// `progress(done, total)`, called from worker threads as runs finish.
pub type Progress<'a> = &'a (dyn Fn(usize, usize) + Sync);

/// How a sweep runs and what it measures:
///
/// * `eps`: the settling threshold of [`super::SweepResult::settle`] and
///   [`super::SweepResult::max_settle`] (on `‖x‖₂`, or the tracking error);
/// * `ubst`: the bound to compare with, `slack = ubst − max_settle`;
/// * `threads`: `None` for rayon's global pool (all cores), `Some(n)` for a
///   pool of [`super::ThreadCount::for_machine`]`(n, states)` threads;
/// * `progress`: called with `(done, total)` as runs finish.
///
/// ```
/// use ptc_sim::sweep::SweepSettings;
/// let s = SweepSettings::new(1e-6).with_ubst(10.0).with_threads(2);
/// assert_eq!((s.eps, s.ubst, s.threads), (1e-6, Some(10.0), Some(2)));
/// ```
#[derive(Clone, Copy)]
pub struct SweepSettings<'a> {
    /// The settling threshold.
    pub eps: f64,
    /// The bound the largest settling time is held against.
    pub ubst: Option<f64>,
    /// The worker threads asked for (`None`: the global pool).
    pub threads: Option<usize>,
    /// The progress callback.
    pub progress: Option<Progress<'a>>,
}

impl<'a> SweepSettings<'a> {
    /// Settling at `eps`, no bound, the global pool, no progress callback.
    pub fn new(eps: f64) -> Self {
        Self {
            eps,
            ubst: None,
            threads: None,
            progress: None,
        }
    }

    /// The same settings with the bound `ubst`.
    pub fn with_ubst(self, ubst: f64) -> Self {
        Self {
            ubst: Some(ubst),
            ..self
        }
    }

    /// The same settings with `threads` worker threads (`0`: all cores).
    pub fn with_threads(self, threads: usize) -> Self {
        Self {
            threads: Some(threads),
            ..self
        }
    }

    /// The same settings with a progress callback.
    pub fn with_progress(self, progress: Progress<'a>) -> Self {
        Self {
            progress: Some(progress),
            ..self
        }
    }
}

impl fmt::Debug for SweepSettings<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SweepSettings")
            .field("eps", &self.eps)
            .field("ubst", &self.ubst)
            .field("threads", &self.threads)
            .field("progress", &self.progress.map(|_| "Fn(done, total)"))
            .finish()
    }
}
