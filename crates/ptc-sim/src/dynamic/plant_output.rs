//! The results of a run with a plant, the order erased: [`PlantSamples`],
//! [`PlantOutput`].

use super::output::RunOutput;
use crate::plant::{ArmTrajectory, MultiResult, MultiTrajectory, PlantResult, PlantTrajectory};

/// Recorded samples in the plant's terms, row-major.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlantSamples {
    /// The plant's state length.
    pub n: usize,
    /// The plant's input count (chains).
    pub m: usize,
    /// Times.
    pub t: Vec<f64>,
    /// The plant state `x`, `(len, n)`.
    pub x: Vec<f64>,
    /// The plant input `u`, `(len, m)`.
    pub u: Vec<f64>,
    /// The chain input `v`, `(len, m)`.
    pub v: Vec<f64>,
    /// The tracking error `x − x_r(t)`, `(len, n)`.
    pub error: Vec<f64>,
}

impl PlantSamples {
    /// Erases the order of one chain's samples.
    pub fn from_trajectory<const N: usize>(tr: &PlantTrajectory<N>) -> Self {
        Self {
            n: N,
            m: 1,
            t: tr.t.clone(),
            x: tr.x.iter().flat_map(|v| v.iter().copied()).collect(),
            u: tr.u.clone(),
            v: tr.v.clone(),
            error: tr.error.iter().flat_map(|v| v.iter().copied()).collect(),
        }
    }

    /// The arm's samples.
    pub fn from_arm(tr: &ArmTrajectory) -> Self {
        Self {
            n: 4,
            m: 2,
            t: tr.t.clone(),
            x: tr.x.iter().flat_map(|v| v.iter().copied()).collect(),
            u: tr.tau.iter().flat_map(|v| v.iter().copied()).collect(),
            v: tr.v.iter().flat_map(|v| v.iter().copied()).collect(),
            error: tr.error.iter().flat_map(|v| v.iter().copied()).collect(),
        }
    }

    /// The samples of several chains.
    pub fn from_multi(tr: &MultiTrajectory) -> Self {
        Self {
            n: tr.chains * tr.order,
            m: tr.chains,
            t: tr.t.clone(),
            x: tr.x.clone(),
            u: tr.u.clone(),
            v: tr.v.clone(),
            error: tr.error.clone(),
        }
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` if nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// `max |u_j|` over the samples and inputs.
    pub fn max_abs_u(&self) -> f64 {
        self.u.iter().fold(0.0, |m: f64, u| m.max(u.abs()))
    }

    /// The first time after which `‖error‖∞ <= eps` at every later sample
    /// (`None` if the last sample is not within `eps`).
    pub fn settled_after(&self, eps: f64) -> Option<f64> {
        let mut since = None;
        let rows = self.error.chunks_exact(self.n.max(1));
        for (t, e) in self.t.iter().zip(rows) {
            if e.iter().all(|v| v.abs() <= eps) {
                since.get_or_insert(*t);
            } else {
                since = None;
            }
        }
        since
    }
}

/// A run with a plant.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantOutput {
    /// The plant's kind (`"chain"`, `"linear"`, …).
    pub plant: &'static str,
    /// Every recorded step (the grid for several chains in continuous mode).
    pub steps: PlantSamples,
    /// The uniform grid, if asked for.
    pub grid: Option<PlantSamples>,
    /// The simulator's own result (one chain): in the controller's
    /// coordinates in continuous mode, in the plant's in sampled mode.
    pub chain: Option<RunOutput>,
    /// `max |u|` over the recorded samples and inputs.
    pub max_abs_u: f64,
    /// The plant state at the end.
    pub x_end: Vec<f64>,
    /// Right-hand-side evaluations of the integrators.
    pub rhs_evals: usize,
    /// The simulators' notes.
    pub notes: Vec<String>,
}

impl PlantOutput {
    /// Erases the order of a single-chain run of plant `plant`.
    pub fn from_result<const N: usize>(plant: &'static str, r: PlantResult<N>) -> Self {
        let steps = PlantSamples::from_trajectory(&r.steps);
        let grid = r.grid.as_ref().map(PlantSamples::from_trajectory);
        Self {
            plant,
            steps,
            grid,
            max_abs_u: r.max_abs_u,
            x_end: r.x_end.iter().copied().collect(),
            rhs_evals: r.sim.stats.ode.rhs_evals,
            notes: r.sim.notes.clone(),
            chain: Some(RunOutput::from_result(r.sim)),
        }
    }

    /// The arm's run.
    pub fn from_arm(r: crate::plant::ArmResult) -> Self {
        let steps = PlantSamples::from_arm(&r.trajectory);
        Self {
            plant: "two_link_arm",
            max_abs_u: steps.max_abs_u(),
            x_end: r
                .trajectory
                .x
                .last()
                .map(|x| x.iter().copied().collect())
                .unwrap_or_default(),
            steps,
            grid: None,
            chain: None,
            rhs_evals: r.rhs_evals,
            notes: r.notes,
        }
    }

    /// A run of plant `plant` with several chains.
    pub fn from_multi(plant: &'static str, r: MultiResult) -> Self {
        let steps = PlantSamples::from_multi(&r.trajectory);
        Self {
            plant,
            max_abs_u: steps.max_abs_u(),
            x_end: r.x_end,
            steps,
            grid: None,
            chain: None,
            rhs_evals: r.rhs_evals,
            notes: r.notes,
        }
    }

    /// The first time after which the tracking error stays within `eps`
    /// (`‖x − x_r‖∞`, on the grid if there is one, else on the steps).
    pub fn settling_time(&self, eps: f64) -> Option<f64> {
        self.grid.as_ref().unwrap_or(&self.steps).settled_after(eps)
    }
}
