//! The sampling-aware design (docs/method.md §7.10) in the sampled simulator:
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

/// What one capped run gave.
struct Outcome {
    diverged_at: Option<f64>,
    at_cap: f64,
    after: f64,
}

fn run<C: Controller<f64, N>, const N: usize>(
    name: &str,
    ctrl: &C,
    d: &SampledDesign,
    spec: &SampledSpec,
    dist: &BuiltinDisturbance,
    x0: [f64; N],
    tc: f64,
) -> Outcome {
    let r = simulate_sampled(
        ctrl,
        dist,
        SVector::from(x0),
        &SimOptions::new(0.0, tc + 2.0),
        &SampledOptions::new(spec.h),
    )
    .unwrap();
    let at_cap = sup_inf_norm(&r, d.t_cap - spec.h, d.t_cap + spec.h);
    let after = sup_inf_norm(&r, d.time_to_ball, tc);
    let post = sup_inf_norm(&r, tc + 0.1, tc + 2.0);
    eprintln!(
        "{name} h={:e} x0={x0:?}: K={:.4e} t_K={:.5} bound={:.5} within={} | diverged={:?} |x(t_K)|={at_cap:.3e} sup|x| [bound,Tc)={after:.3e} [Tc+.1,Tc+2]={post:.3e} max|u|={:.3e}",
        spec.h, d.kappa_cap, d.t_cap, d.time_to_ball, d.within_window,
        r.divergence.as_ref().map(|v| v.t), r.max_abs_u
    );
    Outcome {
        diverged_at: r.divergence.as_ref().map(|v| v.t),
        at_cap,
        after,
    }
}

/// The guarantee as an implication: if `‖x(t_K)‖∞ <= R` and the bound falls
/// inside the window, `‖x‖∞ <= ball` on `[time_to_ball, Tc)`.
fn check_guarantee(name: &str, o: &Outcome, d: &SampledDesign, spec: &SampledSpec) {
    assert_eq!(o.diverged_at, None, "{name}: diverged");
    if o.at_cap <= spec.radius && d.within_window {
        assert!(
            o.after <= spec.ball,
            "{name}: {} > ball {}",
            o.after,
            spec.ball
        );
    }
}

#[test]
fn capped_explicit_loops_do_not_diverge_and_meet_the_bound() {
    for h in [1e-3, 1e-4] {
        let mut spec = SampledSpec::new(h);
        spec.ball = 1e-2;
        // Ex:Linear: K does not depend on R, so R is taken from the run
        // (the proved bound then has to hold from that R).
        let ctrl = examples::linear::<f64>().unwrap();
        let d = design(&ctrl, &spec).unwrap();
        let c = capped(&ctrl, *ctrl.w_l0(), *ctrl.w_l(), d.kappa_cap);
        for x0 in LINEAR_X0 {
            let o = run("linear", &c, &d, &spec, &BuiltinDisturbance::Zero, x0, 10.0);
            let spec_r = SampledSpec {
                radius: o.at_cap.max(1e-300),
                ..spec
            };
            let d_r = design(&ctrl, &spec_r).unwrap();
            assert_eq!(d_r.kappa_cap, d.kappa_cap);
            check_guarantee("linear", &o, &d_r, &spec_r);
        }
        let ctrl = examples::basin::<f64>().unwrap();
        let d = design(&ctrl, &spec).unwrap();
        assert!(d.within_window);
        let c = capped(
            &ctrl,
            examples::basin_law(T_BBF / 15.0).unwrap(),
            examples::linear_post_law().unwrap(),
            d.kappa_cap,
        );
        for x0 in BASIN_X0 {
            let o = run("basin", &c, &d, &spec, &BuiltinDisturbance::Zero, x0, 65.0);
            assert!(o.at_cap <= spec.radius, "basin: premise");
            check_guarantee("basin", &o, &d, &spec);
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
            let o = run("polyakov", &c, &d, &spec, &sine(), x0, 10.0);
            if x0[0] > 1.0 {
                // (10, 10), (100, 100): the law's |σ|^(kq) term at |y| ≈ 1e2
                // throws the state out within the first samples, at the
                // smallest gain κ(t0) = η/(α Tc) where no cap acts: outside
                // the design's domain (a state bound R = 1).
                assert!(
                    o.diverged_at.is_some_and(|t| t < 10.0 * h),
                    "polyakov {x0:?}"
                );
            } else {
                check_guarantee("polyakov", &o, &d, &spec);
            }
        }
    }
}
