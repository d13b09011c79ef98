//! The measured (nonlinear) design: the probe set (directions and scales),
//! the base loop run from it, and the critical period it measures.

use super::search::scan_then_bisect;
use super::zoh::zoh_step;
use crate::error::{check_nonnegative, check_positive, Error};
use nalgebra::SVector;

/// The probe directions: `±e_i`, `±(1, 1, …)`, `±(1, −1, 1, …)`; index
/// `0 <= d < 2n + 4`.
pub(super) fn probe_direction<const N: usize>(d: usize) -> SVector<f64, N> {
    let sign = if d & 1 == 0 { 1.0 } else { -1.0 };
    let k = d / 2;
    let mut v = SVector::<f64, N>::zeros();
    for (i, vi) in v.iter_mut().enumerate() {
        *vi = if k < N {
            if i == k {
                sign
            } else {
                0.0
            }
        } else if k == N || i & 1 == 0 {
            sign
        } else {
            -sign
        };
    }
    v
}

/// The probe set's scales (fractions of the radius).
pub(super) const PROBE_SCALES: [f64; 3] = [1.0, 0.1, 0.01];

/// The most samples per probe run in [`super::SampledSpec::new`].
pub const DEFAULT_PROBE_SAMPLES: u32 = 200_000;

/// What [`probe_loop`] measures at one period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbeOutcome {
    /// Every probe ended inside the ball: in it for the last quarter of the
    /// samples, finite and below `1e6` times the probe radius throughout.
    pub converged: bool,
    /// Over the probes, the most samples before the trajectory stayed in the
    /// ball for good (the run's length if it never did).
    pub samples_to_ball: u32,
    /// The largest `‖y‖∞` seen on any probe.
    pub peak: f64,
    /// Some probe left the bound `1e6 · max(radius, ball)` or became non-finite.
    pub diverged: bool,
}

/// Runs the base ZOH loop `y_{k+1} = Φ(Δ) y_k + Γ(Δ) (υ(y_k + ν_k) + d)` for
/// `samples` samples from each of the `3 (2n + 4)` probe states
/// `radius · s · d` (`s ∈ {1, 0.1, 0.01}`, `d` in `±e_i`, `±(1, …, 1)`,
/// `±(1, −1, 1, …)`), with the deterministic measurement error
/// `ν_k = (−1)^k noise · (1, −1, 1, …)` and the constant disturbance `d`,
/// and reports whether all of them end in the ball `‖y‖∞ <= ball`. Bounded work: at most
/// `3 (2n + 4) · samples` evaluations of `υ`. A measurement, not a proof.
pub fn probe_loop<const N: usize>(
    upsilon: &impl Fn(&SVector<f64, N>) -> f64,
    delta: f64,
    radius: f64,
    ball: f64,
    noise: f64,
    disturbance: f64,
    samples: u32,
) -> ProbeOutcome {
    let limit = 1e6 * radius.max(ball);
    let tail = samples - samples / 4;
    let mut out = ProbeOutcome {
        converged: true,
        samples_to_ball: 0,
        peak: 0.0,
        diverged: false,
    };
    let alt = probe_direction::<N>(2 * N + 2);
    for scale in PROBE_SCALES {
        for d in 0..(2 * N + 4) {
            let mut y = probe_direction::<N>(d) * (radius * scale);
            let mut last_out = 0u32;
            let mut ok = true;
            for k in 0..samples {
                let nrm = y.iter().map(|v| libm::fabs(*v)).fold(0.0, f64::max);
                if !(nrm.is_finite() && nrm <= limit) {
                    ok = false;
                    out.diverged = true;
                    last_out = samples;
                    out.peak = f64::MAX;
                    break;
                }
                out.peak = out.peak.max(nrm);
                if nrm > ball {
                    last_out = k + 1;
                }
                let nu = if k & 1 == 0 { noise } else { -noise };
                let v = upsilon(&(y + alt * nu)) + disturbance;
                let v = if v.is_finite() { v } else { f64::MAX };
                y = zoh_step(&y, v, delta);
            }
            if !ok || last_out > tail {
                out.converged = false;
            }
            out.samples_to_ball = out.samples_to_ball.max(last_out);
        }
    }
    out
}

/// The critical period of a nonlinear base loop, measured: the largest `Δ`
/// on the scan grid of [`super::critical_period_linear`] (starting at
/// `start`) up to which [`probe_loop`] converges at every grid point,
/// refined by bisection (which assumes the stable set is an interval
/// there). `0` if it fails at `start`.
pub fn critical_period_probed<const N: usize>(
    upsilon: &impl Fn(&SVector<f64, N>) -> f64,
    start: f64,
    radius: f64,
    ball: f64,
    noise: f64,
    disturbance: f64,
    samples: u32,
) -> Result<f64, Error> {
    check_positive("start", start)?;
    check_positive("radius", radius)?;
    check_positive("ball", ball)?;
    check_nonnegative("noise", noise)?;
    if samples < 4 {
        return Err(Error::OutOfRange {
            name: "samples",
            range: "[4, u32::MAX]",
        });
    }
    if !disturbance.is_finite() {
        return Err(Error::NonFinite {
            name: "disturbance",
        });
    }
    Ok(scan_then_bisect(start, |d| {
        probe_loop(upsilon, d, radius, ball, noise, disturbance, samples).converged
    }))
}
