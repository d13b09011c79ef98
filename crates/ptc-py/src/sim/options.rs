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
/// sampling options; `h`, `noise`, `u_sat`, `divergence_bound`, an
/// implicit `discretization` and `landing = False` are refused in
/// continuous mode, `landing = False` with the explicit discretization
/// (a `ValueError` naming `landing`, in the words of
/// [`SampledOptions::validate`]), and sampled mode requires `h`.
pub fn sim_mode(
    mode: &str,
    h: Option<f64>,
    noise: Option<(f64, u64)>,
    u_sat: Option<f64>,
    divergence_bound: Option<f64>,
    discretization: &str,
    landing: bool,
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
            if !landing {
                return Err(landing_err());
            }
            if h.is_some() || noise.is_some() || u_sat.is_some() || divergence_bound.is_some() {
                return Err(PyValueError::new_err(
                    "h, noise, u_sat and divergence_bound apply to mode=\"sampled\" only",
                ));
            }
            Ok(SimMode::Continuous)
        }
        "sampled" => match h {
            Some(_) if !landing && discretization == Discretization::Explicit => Err(landing_err()),
            Some(h) => Ok(SimMode::Sampled(SampledOptions {
                h,
                noise,
                u_sat,
                discretization,
                landing,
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

/// `landing = False` without the implicit discretization: the simulator's
/// message ([`SampledOptions::validate`]) with Python's `False`.
fn landing_err() -> PyErr {
    value_err(
        "landing",
        "landing = False applies to the implicit discretization only (mode=\"sampled\", discretization=\"implicit\")",
    )
}

/// The memory limit of argument `max_memory`: `None` for the default
/// ([`ptc_sim::dynamic::DEFAULT_MAX_MEMORY`]), an int of bytes (`>= 1`) or a
/// size string such as `"4GiB"` ([`ptc_sim::dynamic::parse_bytes`]); a
/// `ValueError` naming `max_memory` otherwise.
pub fn memory_limit(max_memory: Option<&Bound<'_, PyAny>>) -> PyResult<u64> {
    use ptc_sim::dynamic::{parse_bytes, DEFAULT_MAX_MEMORY};
    let Some(obj) = max_memory else {
        return Ok(DEFAULT_MAX_MEMORY);
    };
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(value_err(
            "max_memory",
            "expected a size in bytes or a string such as \"4GiB\", got a bool",
        ));
    }
    if let Ok(text) = obj.extract::<String>() {
        return parse_bytes(&text).map_err(|e| value_err("max_memory", e));
    }
    match obj.extract::<i128>() {
        Ok(b) if b >= 1 => Ok(u64::try_from(b).unwrap_or(u64::MAX)),
        Ok(b) => Err(value_err(
            "max_memory",
            format!("must be at least 1 byte, got {b}"),
        )),
        Err(_) => Err(value_err(
            "max_memory",
            format!(
                "expected a size in bytes (int) or a string such as \"4GiB\", got {}",
                obj.get_type()
                    .name()
                    .map_or_else(|_| "?".into(), |n| n.to_string())
            ),
        )),
    }
}

/// `estimate` checked against `limit` ([`ptc_sim::dynamic::MemoryEstimate::check`]):
/// a `ValueError` naming `max_memory` and the parameter to change when it
/// does not fit.
pub fn check_memory(estimate: ptc_sim::dynamic::MemoryEstimate, limit: u64) -> PyResult<()> {
    estimate
        .check(limit)
        .map(|_| ())
        .map_err(|e| value_err("max_memory", format!("{e}, or pass a larger max_memory")))
}
