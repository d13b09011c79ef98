//! The simulator options that `_simulate` and `_sweep` both take.

use crate::errors::value_err;
use ptc_sim::closed_loop::{Discretization, SampledOptions, SimOptions};
use ptc_sim::dynamic::SimMode;
use ptc_sim::ode::Method;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// `SimOptions` over `[0, t_end]` with tolerances `rtol`/`atol`, the
/// origin cut-off and the settling thresholds `settle_eps`; every other
/// option at its default.
pub fn run_options(
    t_end: f64,
    rtol: f64,
    atol: f64,
    origin_cutoff: Option<f64>,
    settle_eps: Vec<f64>,
) -> SimOptions {
    SimOptions {
        t_end,
        rtol,
        atol,
        origin_cutoff,
        settle_eps,
        ..SimOptions::default()
    }
}

/// The integrator named `name` (`"auto"`, `"dopri5"`, `"dop853"`,
/// `"rodas"`); a `ValueError` naming `method` otherwise.
pub fn method_of(name: &str) -> PyResult<Method> {
    name.parse::<Method>()
        .map_err(|e| value_err("method", format!("{e}, got {name:?}")))
}

/// The simulator of `mode` (`"continuous"` or `"sampled"`) with the
/// sampling options; `h`, `noise`, `u_sat`, `divergence_bound` and an
/// implicit `discretization` are refused in continuous mode, and sampled
/// mode requires `h`.
pub fn sim_mode(
    mode: &str,
    h: Option<f64>,
    noise: Option<(f64, u64)>,
    u_sat: Option<f64>,
    divergence_bound: Option<f64>,
    discretization: &str,
) -> PyResult<SimMode> {
    let discretization = Discretization::from_name(discretization).ok_or_else(|| {
        value_err(
            "discretization",
            format!("expected \"explicit\" or \"implicit\", got {discretization:?}"),
        )
    })?;
    match mode {
        "continuous" => {
            if discretization != Discretization::Explicit {
                return Err(value_err(
                    "discretization",
                    "an implicit discretization applies to mode=\"sampled\" only",
                ));
            }
            if h.is_some() || noise.is_some() || u_sat.is_some() || divergence_bound.is_some() {
                return Err(PyValueError::new_err(
                    "h, noise, u_sat and divergence_bound apply to mode=\"sampled\" only",
                ));
            }
            Ok(SimMode::Continuous)
        }
        "sampled" => match h {
            Some(h) => Ok(SimMode::Sampled(SampledOptions {
                h,
                noise,
                u_sat,
                discretization,
            })),
            None => Err(value_err(
                "h",
                "mode=\"sampled\" requires the sampling period h",
            )),
        },
        other => Err(value_err(
            "mode",
            format!("expected \"continuous\" or \"sampled\", got {other:?}"),
        )),
    }
}
