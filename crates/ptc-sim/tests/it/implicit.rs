//! The implicit discretization in the sampled loop (docs/method.md §7.8):
//! the paper's redesigned controllers from their initial states, at
//! `h = 1e-3` and `1e-4`, Ex:Polyakov with its disturbance. Measured
//! against the targets: no divergence, `‖x‖ <= 1e-2` before `Tc`, and
//! `sup ‖x‖∞` on `[Tc + 0.1, Tc + 2]` at most `10 h` (Ex:Polyakov) or
//! `1e-6` (the undisturbed laws).

use crate::common::sine;
use nalgebra::SVector;
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0};
use ptc_core::Controller;
use ptc_sim::closed_loop::{
    simulate_sampled, Discretization, SampledOptions, SimOptions, SimResult,
};
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance};

/// One run over `[0, Tc + 2]`.
fn run<C: Controller<f64, N>, D: Disturbance, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0: [f64; N],
    tc: f64,
    h: f64,
    discretization: Discretization,
) -> SimResult<N> {
    let opts = SimOptions {
        settle_eps: vec![1e-2],
        max_steps: 100_000_000,
        ..SimOptions::new(0.0, tc + 2.0)
    };
    let s = SampledOptions {
        discretization,
        ..SampledOptions::new(h)
    };
    simulate_sampled(ctrl, dist, SVector::from(x0), &opts, &s).unwrap()
}

/// `sup ‖x‖∞` over the samples in `[from, to]`.
fn sup_norm<const N: usize>(r: &SimResult<N>, from: f64, to: f64) -> f64 {
    r.steps
        .t
        .iter()
        .zip(&r.steps.x)
        .filter(|(t, _)| **t >= from - 1e-9 && **t <= to + 1e-9)
        .map(|(_, x)| x.amax())
        .fold(0.0, f64::max)
}

/// Checks the three targets; returns the residual.
fn check_goals<const N: usize>(r: &SimResult<N>, tc: f64, bound: f64, what: &str) -> f64 {
    assert!(r.divergence.is_none(), "{what}: {:?}", r.divergence);
    let t = r.settling_time(1e-2);
    assert!(t.is_some_and(|t| t < tc), "{what}: t(‖x‖ <= 1e-2) = {t:?}");
    let residual = sup_norm(r, tc + 0.1, tc + 2.0);
    assert!(
        residual <= bound,
        "{what}: residual {residual:e} > {bound:e}"
    );
    residual
}

#[test]
fn polyakov_with_disturbance_meets_the_targets() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    for h in [1e-3, 1e-4] {
        for x0 in POLYAKOV_X0 {
            let r = run(&ctrl, &sine(), x0, 10.0, h, Discretization::Implicit);
            check_goals(&r, 10.0, 10.0 * h, &format!("h = {h}, x0 = {x0:?}"));
        }
    }
}

#[test]
fn basin_meets_the_targets() {
    let ctrl = examples::basin::<f64>().unwrap();
    for h in [1e-3, 1e-4] {
        for x0 in BASIN_X0 {
            let r = run(
                &ctrl,
                &BuiltinDisturbance::Zero,
                x0,
                65.0,
                h,
                Discretization::Implicit,
            );
            check_goals(&r, 65.0, 1e-6, &format!("h = {h}, x0 = {x0:?}"));
        }
    }
}

/// Ex:Linear meets the targets through the landing (docs/method.md §7.8):
/// its roots clear Lemma 2's margin `α n = 3` by 0.5 only, so `x_3 ~ (Tc −
/// t)^0.5` and one period before `Tc` the state is still of order `√h
/// ‖x0‖`; the deadbeat row over the last samples puts it on the origin at
/// `Tc − h` (the samples `k h` pass through `Tc`), to the rounding of its
/// `n` steps, `~ n ε |Γ u| <= 1e-15` here. So the residual is far below
/// `1e-6` and `‖x‖ <= 1e-2` holds before `Tc`, by `Tc − h` at the latest,
/// from every state, even from `5e4·1`, where the continuous law itself is
/// still at `~ 5e4 √h` one period before `Tc`. The explicit loop leaves
/// `O(h^1.5 ‖x0‖)` (above `1e-6` from every state at `h = 1e-3`).
#[test]
fn linear_meets_the_targets_through_the_landing() {
    let ctrl = examples::linear::<f64>().unwrap();
    for h in [1e-3, 1e-4] {
        for x0 in LINEAR_X0 {
            let what = format!("h = {h}, x0 = {x0:?}");
            let zero = BuiltinDisturbance::Zero;
            let imp = run(&ctrl, &zero, x0, 10.0, h, Discretization::Implicit);
            assert!(imp.divergence.is_none(), "{what}");
            let t = imp.settling_time(1e-2);
            assert!(t.is_some_and(|t| t <= 10.0 - h + 1e-9), "{what}: {t:?}");
            let ri = sup_norm(&imp, 10.1, 12.0);
            assert!(ri <= 1e-12, "{what}: {ri:e}");
            if h == 1e-3 {
                let exp = run(&ctrl, &zero, x0, 10.0, h, Discretization::Explicit);
                let re = sup_norm(&exp, 10.1, 12.0);
                assert!(re > 1e-6, "{what}: explicit {re:e}");
            }
        }
    }
}

/// The explicit default is unchanged by the option: a run with
/// `SampledOptions::new` equals one with `Discretization::Explicit`, and
/// diverges where the explicit loop always did (Ex:Polyakov at Tc).
#[test]
fn explicit_stays_the_default() {
    assert_eq!(
        SampledOptions::new(1e-3).discretization,
        Discretization::Explicit
    );
    assert_eq!(Discretization::default(), Discretization::Explicit);
    for d in [Discretization::Explicit, Discretization::Implicit] {
        assert_eq!(Discretization::from_name(d.name()), Some(d));
    }
    assert_eq!(Discretization::from_name("Implicit"), None);
    let ctrl = examples::polyakov::<f64>().unwrap();
    let r = run(
        &ctrl,
        &sine(),
        POLYAKOV_X0[0],
        10.0,
        1e-3,
        Discretization::Explicit,
    );
    let d = r.divergence.unwrap();
    assert!((d.t - 10.0).abs() < 0.01, "{d:?}");
}
