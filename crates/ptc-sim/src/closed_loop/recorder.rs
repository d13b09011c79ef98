//! What both closed-loop simulators record: the samples (every accepted
//! step or sample, and the optional uniform grid `t_k = t_start + k dt`),
//! the settling times `min { t : ‖x(t)‖₂ <= eps }`, and the maxima of `|u|`
//! and `κ`.

use super::result::{Regime, Settling, Trajectory};
use super::row_sink::{Row, RowSink, Streamed};
use nalgebra::SVector;
use ptc_core::{Controller, Diagnostics, Phase};

/// One row as stored: `(t, x, u, κ, τ, phase, regime)`.
type Stored<const N: usize> = (f64, SVector<f64, N>, f64, f64, f64, Phase, Regime);

/// Keeps every other element of `v` (those at even positions).
fn halve<T>(v: &mut Vec<T>) {
    let mut i = 0usize;
    v.retain(|_| {
        i += 1;
        i % 2 == 1
    });
}

/// A trajectory being recorded; with a [`RowSink`], every row goes to the
/// sink and only every `stride`-th row (and the last) is kept, `stride`
/// doubling whenever more than `sink.keep` rows would be kept.
#[derive(Debug, Clone)]
struct Kept<const N: usize> {
    traj: Trajectory<N>,
    sink: Option<RowSink>,
    /// Rows seen so far.
    seen: usize,
    /// Every `stride`-th row seen is kept.
    stride: usize,
    /// The last row seen, if it was not kept.
    last: Option<Stored<N>>,
}

impl<const N: usize> Kept<N> {
    fn new(sink: Option<RowSink>) -> Self {
        Self {
            traj: Trajectory::default(),
            sink,
            seen: 0,
            stride: 1,
            last: None,
        }
    }

    fn push(&mut self, row: Stored<N>) {
        let (t, x, u, kappa, tau, phase, regime) = row;
        let Some(sink) = &self.sink else {
            self.traj.push(t, x, u, kappa, tau, phase, regime);
            return;
        };
        sink.send(&Row {
            t,
            x: x.as_slice(),
            u,
            kappa,
            tau,
            phase: phase.name(),
            mode: regime.name(),
        });
        let keep = sink.keep;
        let kept = self.seen.is_multiple_of(self.stride);
        self.seen += 1;
        if !kept {
            self.last = Some(row);
            return;
        }
        self.last = None;
        self.traj.push(t, x, u, kappa, tau, phase, regime);
        if self.traj.len() > keep {
            // The rows kept are those seen at multiples of `stride`; keeping
            // every other one leaves the multiples of `2 stride`.
            if self.traj.len().is_multiple_of(2) {
                self.last = Some(row);
            }
            let tr = &mut self.traj;
            halve(&mut tr.t);
            halve(&mut tr.x);
            halve(&mut tr.u);
            halve(&mut tr.kappa);
            halve(&mut tr.tau);
            halve(&mut tr.phase);
            halve(&mut tr.mode);
            self.stride = self.stride.saturating_mul(2);
        }
    }

    /// The state of the last row seen.
    fn last_state(&self) -> Option<SVector<f64, N>> {
        match &self.last {
            Some(row) => Some(row.1),
            None => self.traj.x.last().copied(),
        }
    }

    /// The kept rows, the last row seen included.
    fn finish(mut self) -> Trajectory<N> {
        if let Some((t, x, u, kappa, tau, phase, regime)) = self.last.take() {
            self.traj.push(t, x, u, kappa, tau, phase, regime);
        }
        self.traj
    }
}

/// The uniform output grid `t_k = start + k dt` and the samples on it so far.
#[derive(Debug, Clone)]
struct Grid<const N: usize> {
    /// The samples at `t_0 … t_{next−1}`.
    samples: Kept<N>,
    /// The spacing `dt`.
    dt: f64,
    /// `t_0`.
    start: f64,
    /// The index `k` of the next grid time.
    next: usize,
}

/// The running maxima `max |u|` and `max κ` over the recorded samples.
#[derive(Debug, Clone, Copy)]
struct Maxima {
    abs_u: f64,
    kappa: f64,
}

impl Maxima {
    /// One sample `(u, κ)` seen.
    fn see(&mut self, u: f64, kappa: f64) {
        self.abs_u = self.abs_u.max(u.abs());
        self.kappa = self.kappa.max(kappa);
    }
}

/// Appends one sample with its diagnostics to `traj` and updates `maxima`.
fn push_sample<const N: usize>(
    traj: &mut Kept<N>,
    maxima: &mut Maxima,
    sample: Sample<'_, N>,
    d: &Diagnostics<f64>,
) {
    maxima.see(sample.u, d.kappa);
    traj.push((
        sample.t,
        *sample.x,
        sample.u,
        d.kappa,
        d.tau,
        d.phase,
        sample.regime,
    ));
}

/// One point to record: the state `x` at `t` and the control `u` applied
/// there, produced in `regime`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Sample<'a, const N: usize> {
    /// The time.
    pub(super) t: f64,
    /// The state.
    pub(super) x: &'a SVector<f64, N>,
    /// The control applied.
    pub(super) u: f64,
    /// How the point was produced.
    pub(super) regime: Regime,
}

/// Everything recorded over a run, for the result.
#[derive(Debug, Clone)]
pub(super) struct Recording<const N: usize> {
    /// The accepted points (steps or samples).
    pub(super) steps: Trajectory<N>,
    /// The uniform grid, if one was asked for.
    pub(super) grid: Option<Trajectory<N>>,
    /// The settling times, one per threshold.
    pub(super) settling: Vec<Settling>,
    /// `max |u|` over the recorded points.
    pub(super) max_abs_u: f64,
    /// `max κ` over the recorded points.
    pub(super) max_kappa: f64,
}

/// Records the points of a run, the grid, the settling times and the maxima.
#[derive(Debug, Clone)]
pub(super) struct Recorder<const N: usize> {
    steps: Kept<N>,
    /// Whether accepted points are kept (otherwise only their maxima).
    record_steps: bool,
    grid: Option<Grid<N>>,
    t_end: f64,
    settling: Vec<Settling>,
    maxima: Maxima,
}

impl<const N: usize> Recorder<N> {
    /// A recorder for a run ending at `t_end` with the settling thresholds
    /// `settle_eps`, keeping every accepted point if `record_steps`, and a
    /// uniform grid from `t_start` if `grid_dt` is given; `stream` receives
    /// the rows of its trajectory ([`RowSink`]).
    pub(super) fn new(
        settle_eps: &[f64],
        record_steps: bool,
        grid_dt: Option<f64>,
        (t_start, t_end): (f64, f64),
        stream: Option<&RowSink>,
    ) -> Self {
        let sink = |which| stream.filter(|s| s.which == which).cloned();
        Self {
            steps: Kept::new(sink(Streamed::Steps)),
            record_steps,
            grid: grid_dt.map(|dt| Grid {
                samples: Kept::new(sink(Streamed::Grid)),
                dt,
                start: t_start,
                next: 0,
            }),
            t_end,
            settling: settle_eps
                .iter()
                .map(|&eps| Settling { eps, t: None })
                .collect(),
            maxima: Maxima {
                abs_u: 0.0,
                kappa: 0.0,
            },
        }
    }

    /// One point whose diagnostics the caller has (the sampled simulator's
    /// `d` is of the measured state, which may differ from `x`): always kept.
    pub(super) fn sample(&mut self, sample: Sample<'_, N>, d: &Diagnostics<f64>) {
        push_sample(&mut self.steps, &mut self.maxima, sample, d);
    }

    /// One accepted point (end of a step, a switch, a mode change), with the
    /// controller's diagnostics at it; if points are not kept, only the
    /// maxima (`κ(t)` costs no law evaluation, the diagnostics would cost
    /// one more, and a logarithm for `τ`).
    pub(super) fn point<C: Controller<f64, N> + ?Sized>(
        &mut self,
        ctrl: &C,
        sample: Sample<'_, N>,
    ) {
        if self.record_steps {
            let d = ctrl.diagnostics(sample.t, sample.x);
            push_sample(&mut self.steps, &mut self.maxima, sample, &d);
        } else {
            self.maxima.see(sample.u, ctrl.kappa(sample.t));
        }
    }

    /// Grid points up to and including `t` (and `t_end`), from
    /// `state(t_k) -> (x, u)`.
    pub(super) fn grid_until<C: Controller<f64, N> + ?Sized>(
        &mut self,
        ctrl: &C,
        t: f64,
        regime: Regime,
        mut state: impl FnMut(f64) -> (SVector<f64, N>, f64),
    ) {
        let Some(grid) = self.grid.as_mut() else {
            return;
        };
        loop {
            let tg = grid.start + grid.dt * (grid.next as f64);
            if tg > t || tg > self.t_end {
                break;
            }
            let (x, u) = state(tg);
            let d = ctrl.diagnostics(tg, &x);
            let sample = Sample {
                t: tg,
                x: &x,
                u,
                regime,
            };
            push_sample(&mut grid.samples, &mut self.maxima, sample, &d);
            grid.next += 1;
        }
    }

    /// Threshold `k` is reached at `t` (unless it was earlier).
    pub(super) fn settle(&mut self, k: usize, t: f64) {
        if let Some(s) = self.settling.get_mut(k) {
            if s.t.is_none() {
                s.t = Some(t);
            }
        }
    }

    /// Every threshold not yet reached is reached at `t`.
    pub(super) fn settle_all_at(&mut self, t: f64) {
        for s in self.settling.iter_mut() {
            if s.t.is_none() {
                s.t = Some(t);
            }
        }
    }

    /// Every threshold not yet reached with `eps >= norm` is reached at `t`.
    pub(super) fn settle_within(&mut self, t: f64, norm: f64) {
        for s in self.settling.iter_mut() {
            if s.t.is_none() && norm <= s.eps {
                s.t = Some(t);
            }
        }
    }

    /// The indices of the thresholds not yet reached.
    pub(super) fn unsettled(&self) -> Vec<usize> {
        (0..self.settling.len())
            .filter(|&k| self.settling.get(k).is_some_and(|s| s.t.is_none()))
            .collect()
    }

    /// Threshold `k`'s `eps` (0 if there is none).
    pub(super) fn eps(&self, k: usize) -> f64 {
        self.settling.get(k).map_or(0.0, |s| s.eps)
    }

    /// `max κ` so far.
    pub(super) fn max_kappa(&self) -> f64 {
        self.maxima.kappa
    }

    /// The state of the last kept point.
    pub(super) fn last_state(&self) -> Option<SVector<f64, N>> {
        self.steps.last_state()
    }

    /// What was recorded.
    pub(super) fn finish(self) -> Recording<N> {
        Recording {
            steps: self.steps.finish(),
            grid: self.grid.map(|g| g.samples.finish()),
            settling: self.settling,
            max_abs_u: self.maxima.abs_u,
            max_kappa: self.maxima.kappa,
        }
    }
}
