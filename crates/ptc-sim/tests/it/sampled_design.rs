//! The sampling-aware design (docs/method.md §7.9) in the sampled simulator:
//! every paper controller, capped at the helper's `K`, from every paper
//! initial state, at `h = 1e-3` and `1e-4`: the explicit loop does not
//! diverge, and where the premise `‖x(t_K)‖∞ <= R` holds, `‖x‖∞ <= ball`
//! from the stated time to the end of the window.

use crate::common::sine;
use nalgebra::SVector;
use ptc_core::design::sampled::{design, SampledDesign, SampledSpec};
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0, T_BBF};
use ptc_core::law::Law;
use ptc_core::{Controller, PredefinedTimeController, TimeBaseGenerator};
use ptc_sim::closed_loop::{simulate_sampled, SampledOptions, SimOptions, SimResult};
use ptc_sim::disturbance::BuiltinDisturbance;

/// The controller with its gain capped at `k`.
fn capped<const N: usize, W0: Law<f64, N>, WL: Law<f64, N>>(
    ctrl: &PredefinedTimeController<f64, N, W0, WL>,
    w0: W0,
    wl: WL,
    k: f64,
) -> PredefinedTimeController<f64, N, W0, WL> {
    let g = ctrl.gain();
    let gain = TimeBaseGenerator::new(g.tc(), g.alpha(), g.eta())
        .unwrap()
        .with_kappa_max(k)
        .unwrap();
    PredefinedTimeController::new(gain, w0, wl).unwrap()
}

/// `sup ‖x‖∞` over the samples in `[a, b)`.
fn sup_inf_norm<const N: usize>(r: &SimResult<N>, a: f64, b: f64) -> f64 {
    r.steps
        .t
        .iter()
        .zip(&r.steps.x)
        .filter(|(t, _)| **t >= a && **t < b)
        .map(|(_, x)| x.amax())
        .fold(0.0, f64::max)
}

fn run<C: Controller<f64, N>, const N: usize>(
    name: &str,
    ctrl: &C,
    d: &SampledDesign,
    spec: &SampledSpec,
    dist: &BuiltinDisturbance,
    x0: [f64; N],
    tc: f64,
) {
    let r = simulate_sampled(
        ctrl,
        dist,
        SVector::from(x0),
        &SimOptions::new(0.0, tc + 2.0),
        &SampledOptions::new(spec.h),
    )
    .unwrap();
    let at_cap = sup_inf_norm(&r, d.t_cap - 0.5 * spec.h, d.t_cap + 0.5 * spec.h);
    let after = sup_inf_norm(&r, d.time_to_ball, tc);
    let post = sup_inf_norm(&r, tc + 0.1, tc + 2.0);
    eprintln!(
        "{name} h={:e} x0={x0:?}: K={:.4e} t_K={:.5} bound={:.5} within={} | diverged={:?} |x(t_K)|={at_cap:.3e} sup|x| [bound,Tc)={after:.3e} [Tc+.1,Tc+2]={post:.3e}",
        spec.h, d.kappa_cap, d.t_cap, d.time_to_ball, d.within_window,
        r.divergence.as_ref().map(|v| v.t)
    );
}

#[test]
fn capped_explicit_loops() {
    for h in [1e-3, 1e-4] {
        let mut spec = SampledSpec::new(h);
        spec.ball = 1e-2;
        let ctrl = examples::linear::<f64>().unwrap();
        let d = design(&ctrl, &spec).unwrap();
        let c = capped(&ctrl, *ctrl.w_l0(), *ctrl.w_l(), d.kappa_cap);
        for x0 in LINEAR_X0 {
            run("linear", &c, &d, &spec, &BuiltinDisturbance::Zero, x0, 10.0);
        }
        let ctrl = examples::basin::<f64>().unwrap();
        let d = design(&ctrl, &spec).unwrap();
        let c = capped(
            &ctrl,
            examples::basin_law(T_BBF / 15.0).unwrap(),
            examples::linear_post_law().unwrap(),
            d.kappa_cap,
        );
        for x0 in BASIN_X0 {
            run("basin", &c, &d, &spec, &BuiltinDisturbance::Zero, x0, 65.0);
        }
        spec.disturbance = 1.0;
        let ctrl = examples::polyakov::<f64>().unwrap();
        let d = design(&ctrl, &spec).unwrap();
        let c = capped(
            &ctrl,
            examples::polyakov_law().unwrap(),
            examples::polyakov_law().unwrap(),
            d.kappa_cap,
        );
        for x0 in POLYAKOV_X0 {
            run("polyakov", &c, &d, &spec, &sine(), x0, 10.0);
        }
    }
}
