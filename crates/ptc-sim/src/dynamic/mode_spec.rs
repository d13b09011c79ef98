//! [`ModeSpec`]: the simulator of a run as the `ptc` command's `[mode]`
//! table.

use super::mode::SimMode;
use crate::closed_loop::{Discretization, SampledOptions, SimOptions};
use serde::{Deserialize, Serialize};

/// The `[mode]` table: `kind = "continuous"` (the default) or
/// `kind = "sampled"` with `h`, `noise`, `noise_seed` (default 0), `u_sat`,
/// `divergence_bound`, `discretization` (`"explicit"`, the default, or
/// `"implicit"`) and `landing` (default `true`; `false` turns the implicit
/// discretization's landing off, [`SampledOptions::landing`]); unknown
/// fields rejected.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ModeSpec {
    /// Ideal continuous time.
    #[default]
    Continuous,
    /// Sampled-data: a zero-order hold every `h`.
    Sampled {
        /// The control period `h > 0`.
        h: f64,
        /// Uniform measurement noise amplitude.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        noise: Option<f64>,
        /// The noise's seed.
        #[serde(default)]
        noise_seed: u64,
        /// Actuator saturation `|u| <= u_sat`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        u_sat: Option<f64>,
        /// Stop as diverged once some `|x_i|` exceeds this
        /// ([`SimOptions::divergence_bound`]).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        divergence_bound: Option<f64>,
        /// How the held control is computed ([`Discretization`]).
        #[serde(default)]
        discretization: Discretization,
        /// The implicit discretization's landing ([`SampledOptions::landing`];
        /// default `true`).
        #[serde(default = "landing_on")]
        landing: bool,
    },
}

/// The default of `landing` in the `[mode]` table: on, as in
/// [`SampledOptions::new`].
fn landing_on() -> bool {
    true
}

impl ModeSpec {
    /// The simulator, validated against the span of `opts`; a sampled mode
    /// also sets `opts.divergence_bound`. The message says what is wrong.
    pub fn to_mode(&self, opts: &mut SimOptions) -> Result<SimMode, String> {
        match *self {
            ModeSpec::Continuous => Ok(SimMode::Continuous),
            ModeSpec::Sampled {
                h,
                noise,
                noise_seed,
                u_sat,
                divergence_bound,
                discretization,
                landing,
            } => {
                let s = SampledOptions {
                    h,
                    noise: noise.map(|a| (a, noise_seed)),
                    u_sat,
                    discretization,
                    landing,
                };
                s.validate(opts.t_end - opts.t_start)?;
                opts.divergence_bound = divergence_bound;
                opts.validate()?;
                Ok(SimMode::Sampled(s))
            }
        }
    }
}
