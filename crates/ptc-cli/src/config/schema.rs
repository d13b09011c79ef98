//! [`Config`]: the schema of a configuration file.

use super::output_settings::OutputSettings;
use super::sim_settings::SimSettings;
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::dynamic::{GainSpec, LawSpec, ModeSpec, PlantSpec, PostLawSpec, ReferenceSpec};
use serde::Deserialize;

/// The whole file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Optional title of the figure.
    pub title: Option<String>,
    /// The controller's order (each chain's), `1..=N_MAX`.
    pub n: usize,
    /// Initial state (the plant's: n values, 2n for the two-link arm);
    /// required by `simulate`, ignored by `sweep`.
    pub x0: Option<Vec<f64>>,
    /// `u = w_L0(x)` without the time-base generator (no `[gain]`, no `w_l`).
    #[serde(default)]
    pub autonomous: bool,
    /// The law `w_L0`.
    pub law: LawSpec,
    /// The time-base generator (required unless `autonomous`).
    pub gain: Option<GainSpec>,
    /// `w_L` after `t0 + Tc`: a list of n linear gains `k`
    /// (`w_L(x) = −k_n x_1 − … − k_1 x_n`), or `"same"` (`w_L0` used
    /// autonomously).
    pub w_l: Option<PostLawSpec>,
    /// The disturbance `δ(t)`.
    #[serde(default)]
    pub disturbance: BuiltinDisturbance,
    /// The plant (default: the chain of integrators of order `n`).
    #[serde(default)]
    pub plant: PlantSpec,
    /// The reference to track (default: none, regulation).
    #[serde(default)]
    pub reference: ReferenceSpec,
    /// Continuous (ideal, Filippov) or sampled-data.
    #[serde(default)]
    pub mode: ModeSpec,
    /// Integration settings.
    #[serde(default)]
    pub sim: SimSettings,
    /// What to write.
    #[serde(default)]
    pub output: OutputSettings,
}
