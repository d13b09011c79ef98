//! The implicit discretization's landing switch in the sampled loop
//! (`SampledOptions::landing`, docs/method.md §7.8 "The landing"): on by
//! default, it takes Ex:Linear to the origin before `Tc`; off, the window's
//! law decides the last samples and leaves the residual the law sets; it
//! applies to the implicit discretization only.

use nalgebra::SVector;
use ptc_core::discrete::ImplicitController;
use ptc_core::examples;
use ptc_sim::closed_loop::{
    chain_zoh_step, simulate_sampled, Discretization, SampledOptions, SimError, SimOptions,
    SimResult,
};
use ptc_sim::disturbance::BuiltinDisturbance;

const TC: f64 = 10.0;
const H: f64 = 1e-3;
const X0: [f64; 3] = [5e4, 5e4, 5e4];

/// Ex:Linear sampled every `H` from `X0` over `[0, Tc + 2]`, undisturbed.
fn run(s: &SampledOptions) -> Result<SimResult<3>, SimError> {
    let ctrl = examples::linear::<f64>().unwrap();
    let opts = SimOptions::new(0.0, TC + 2.0);
    simulate_sampled(
        &ctrl,
        &BuiltinDisturbance::Zero,
        SVector::from(X0),
        &opts,
        s,
    )
}

fn implicit(landing: bool) -> SampledOptions {
    SampledOptions {
        discretization: Discretization::Implicit,
        landing,
        ..SampledOptions::new(H)
    }
}

/// `sup ‖x‖∞` over the samples in `[Tc + 0.1, Tc + 2]`.
fn residual(r: &SimResult<3>) -> f64 {
    r.steps
        .t
        .iter()
        .zip(&r.steps.x)
        .filter(|(t, _)| **t >= TC + 0.1 - 1e-9)
        .map(|(_, x)| x.amax())
        .fold(0.0, f64::max)
}

/// With the landing the deadbeat row puts the state on the origin at
/// `Tc − h`, to the rounding of its `n` steps and of the sample intervals
/// (`(k + 1) h − k h` is `h` to an ulp of `t`), so the residual is below
/// `1e-12`. Without it
/// the law decides the last samples: its roots clear Lemma 2's margin by
/// 0.5 only, so one period before `Tc` the state is `O(√h ‖x0‖)` and `w_L`
/// removes it slowly, a residual `O(h^1.5 ‖x0‖)` (docs/sampled.md: about
/// `3e-3` here): above `1e-6`, and below `1e-1` (the loop still converges).
#[test]
fn the_landing_decides_ex_linears_residual() {
    let on = run(&implicit(true)).unwrap();
    let off = run(&implicit(false)).unwrap();
    assert!(on.divergence.is_none() && off.divergence.is_none());
    let (r_on, r_off) = (residual(&on), residual(&off));
    assert!(r_on < 1e-12, "with the landing: {r_on:e}");
    assert!(
        r_off > 1e-6 && r_off < 1e-1,
        "without the landing: {r_off:e}"
    );
    // The default is the landing on: the same run, bit for bit.
    let default = run(&SampledOptions {
        discretization: Discretization::Implicit,
        ..SampledOptions::new(H)
    })
    .unwrap();
    assert!(SampledOptions::new(H).landing);
    assert_eq!(default.steps.x, on.steps.x);
    assert_eq!(default.steps.u, on.steps.u);
}

/// `landing: false` is the core's `ImplicitController::with_landing(false)`:
/// the recorded samples are those of the loop written out with the exact
/// zero-order-hold step of the chain over `[k h, (k + 1) h]` (the
/// simulator's sample times), bit for bit.
#[test]
fn landing_off_is_the_cores_switch() {
    let ctrl = examples::linear::<f64>().unwrap();
    let imp = ImplicitController::new(ctrl, H)
        .unwrap()
        .with_landing(false);
    assert_eq!(imp.landing_start(), None);
    let r = run(&implicit(false)).unwrap();
    let mut x = SVector::from(X0);
    for (k, (xs, us)) in r.steps.x.iter().zip(&r.steps.u).enumerate() {
        let t = H * k as f64;
        let u = imp.control(t, &x);
        assert_eq!((*xs, *us), (x, u), "sample {k}, t = {t}");
        x = chain_zoh_step(&x, u, H * (k + 1) as f64 - t);
    }
    assert!(r.steps.x.len() >= 12_000);
}

/// The explicit discretization has no landing: `landing: false` with it is
/// refused, naming `landing`, by `validate` and by the simulator.
#[test]
fn landing_off_is_refused_with_the_explicit_discretization() {
    let s = SampledOptions {
        landing: false,
        ..SampledOptions::new(H)
    };
    let msg = s.validate(TC).unwrap_err();
    assert!(msg.contains("landing") && msg.contains("implicit"), "{msg}");
    match run(&s) {
        Err(SimError::InvalidInput(m)) => assert_eq!(m, msg),
        other => panic!("{other:?}"),
    }
    assert_eq!(implicit(false).validate(TC), Ok(()));
}
