//! The initial states a sampling-aware design must cover (docs/method.md
//! §7.10.1): the explicit ZOH loop of the capped controller, run from the
//! probe states of radius `R0` at `t0` until the gain reaches its cap.
//!
//! The cap `K` bounds the gain from above only. Between `t0` and `t_K` the
//! loop runs at the gains `κ(t) ∈ [κ(t0), K]`, i.e. (frozen-gain
//! conjugacy) the base loop at the periods `κ(t) h`, from states of size
//! `R0` in `x`, `R0 / κ^(i−1)` in `y`. A law whose terms grow faster than
//! linearly (`β z³`, `|σ|^q`) can be unstable there for large states even
//! at the smallest period: no cap cures that, so the design reports it
//! instead of promising a time it cannot meet.

use super::probes::{probe_direction, PROBE_SCALES};
use super::zoh::zoh_step;
use crate::controller::Controller;
use crate::controller::PredefinedTimeController;
use crate::law::Law;
use nalgebra::SVector;

/// What [`cover_initial`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialCover {
    /// The largest `‖x(t_K)‖∞` over the probe runs (`∞` if one diverged).
    pub radius_at_cap: f64,
    /// Some run became non-finite or left `1e6 · R0` before `t_K`.
    pub diverged: bool,
    /// The samples of each run (`⌈(t_K − t0)/h⌉`).
    pub samples: u32,
}

/// The explicit ZOH loop `x_{j+1} = Φ(h) x_j + Γ(h) (u_j + L)`,
/// `u_j = C(t_j, x_j + ν_j)` (`ν_j` the alternating measurement error of
/// [`super::probe_loop`]), from each probe state `R0 · s · d` at `t0` (the
/// probe set of [`super::probe_loop`]) for the samples `t_j < t_K`: the
/// largest `‖x(t_K)‖∞`. Before `t_K` the gain is below the cap, so the
/// controller as built is the capped one there. At most
/// `3 (2n + 4) · ⌈(t_K − t0)/h⌉` control calls. A measurement, not a proof.
pub fn cover_initial<const N: usize, W0: Law<f64, N>, WL: Law<f64, N>>(
    ctrl: &PredefinedTimeController<f64, N, W0, WL>,
    t_cap: f64,
    h: f64,
    r0: f64,
    noise: f64,
    disturbance: f64,
) -> InitialCover {
    let t0 = ctrl.gain().t0();
    let samples = libm::ceil(((t_cap - t0) / h).max(0.0)).min(u32::MAX as f64) as u32;
    let limit = 1e6 * r0;
    let alt = probe_direction::<N>(2 * N + 2);
    let norm = |x: &SVector<f64, N>| x.iter().map(|v| libm::fabs(*v)).fold(0.0, f64::max);
    let mut out = InitialCover {
        radius_at_cap: 0.0,
        diverged: false,
        samples,
    };
    for scale in PROBE_SCALES {
        for d in 0..(2 * N + 4) {
            let mut x = probe_direction::<N>(d) * (r0 * scale);
            for j in 0..samples {
                let t = t0 + j as f64 * h;
                let nu = if j & 1 == 0 { noise } else { -noise };
                let u = ctrl.control(t, &(x + alt * nu));
                x = zoh_step(&x, u + disturbance, h);
                let nrm = norm(&x);
                if !(nrm.is_finite() && nrm <= limit) {
                    out.diverged = true;
                    out.radius_at_cap = f64::INFINITY;
                    return out;
                }
            }
            out.radius_at_cap = out.radius_at_cap.max(norm(&x));
        }
    }
    out
}
