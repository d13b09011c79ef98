//! What a run with a plant returns: [`PlantTrajectory`], [`PlantResult`].

use crate::closed_loop::SimResult;
use nalgebra::SVector;

/// A run's samples in the plant's terms.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlantTrajectory<const N: usize> {
    /// Times.
    pub t: Vec<f64>,
    /// The plant state `x`.
    pub x: Vec<SVector<f64, N>>,
    /// The plant input `u`.
    pub u: Vec<f64>,
    /// The chain input `v` (the reference's `ρ` plus the controller's output).
    pub v: Vec<f64>,
    /// The tracking error `x − x_r(t)`, `x_r = Z⁻¹(t, R(t))` the plant state
    /// the reference stands for (`x` itself for regulation).
    pub error: Vec<SVector<f64, N>>,
    /// The controller's coordinates `e = Z(t, x) − R(t)`.
    pub e: Vec<SVector<f64, N>>,
}

impl<const N: usize> PlantTrajectory<N> {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` if nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// `max |u|` over the samples.
    pub fn max_abs_u(&self) -> f64 {
        self.u.iter().fold(0.0, |m: f64, u| m.max(u.abs()))
    }

    /// The first time after which `‖error‖∞ <= eps` at every later sample
    /// (`None` if the last sample is not within `eps`).
    pub fn settled_after(&self, eps: f64) -> Option<f64> {
        let mut since = None;
        for (t, e) in self.t.iter().zip(&self.error) {
            if e.amax() <= eps {
                since.get_or_insert(*t);
            } else {
                since = None;
            }
        }
        since
    }
}

/// A closed-loop run with a plant.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantResult<const N: usize> {
    /// The simulator's result: in continuous mode in the controller's
    /// coordinates (`x` is `e`, `u` the controller's output `w`), in sampled
    /// mode in the plant's (`x`, `u`); its settling times are on `‖e‖₂`.
    pub sim: SimResult<N>,
    /// Every recorded step in the plant's terms.
    pub steps: PlantTrajectory<N>,
    /// The uniform grid in the plant's terms, if asked for.
    pub grid: Option<PlantTrajectory<N>>,
    /// `max |u|` of the plant input over the recorded samples.
    pub max_abs_u: f64,
    /// The plant state at the end.
    pub x_end: SVector<f64, N>,
}
