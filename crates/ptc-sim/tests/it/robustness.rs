//! Robustness of the continuous and sampled simulators: Ex:Linear ends phase
//! 1 cleanly at the expected step-size collapse (a note, no error); no run
//! of the paper's examples records a NaN or an infinity (a diverging sampled
//! run stops first); invalid options and initial states are errors, not
//! panics.

use crate::common::sine;
use nalgebra::SVector;
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0};
use ptc_sim::closed_loop::{
    simulate, simulate_sampled, SampledOptions, SimError, SimOptions, Trajectory,
};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::ode::Method;

fn all_finite<const N: usize>(what: &str, tr: &Trajectory<N>) {
    assert!(!tr.is_empty(), "{what}: nothing recorded");
    for k in 0..tr.len() {
        let ok = tr.x[k].iter().all(|v| v.is_finite())
            && tr.t[k].is_finite()
            && tr.u[k].is_finite()
            && tr.kappa[k].is_finite()
            && tr.tau[k].is_finite();
        assert!(
            ok,
            "{what}: non-finite sample at t = {}: x = {:?}, u = {}, kappa = {}, tau = {}",
            tr.t[k],
            tr.x[k].as_slice(),
            tr.u[k],
            tr.kappa[k],
            tr.tau[k]
        );
    }
}

/// Phase 1 ends at Tc either at the stop itself or, where the step size
/// collapses just before it (Dormand–Prince 5(4) on every initial state;
/// DOP853, the default at these tolerances, on some: from x0 = 50·1 its
/// steps reach the stop), with a note and the state carried over.
#[test]
fn linear_ends_phase_one_cleanly_at_the_collapse() {
    let ctrl = examples::linear::<f64>().unwrap();
    for (x0, method) in LINEAR_X0
        .into_iter()
        .flat_map(|x0| [(x0, Method::Dopri5), (x0, Method::Auto)])
    {
        let opts = SimOptions {
            method,
            ..SimOptions::new(0.0, 12.0)
        };
        let r = simulate(&ctrl, &BuiltinDisturbance::Zero, SVector::from(x0), &opts)
            .expect("the collapse before Tc is not an error");
        let note = r.notes.iter().find(|n| n.contains("collapsed"));
        eprintln!("linear {x0:?} {method}: {note:?}");
        if method == Method::Dopri5 {
            assert!(note.is_some(), "no collapse note: {:?}", r.notes);
        }
        // Phase 1 ended at Tc = 10 and the run went on to the end under w_L.
        assert!(r.steps.t.contains(&10.0));
        assert_eq!(*r.steps.t.last().unwrap(), 12.0);
        // The state carried over to Tc is tiny (theory: exactly 0).
        let k = r.steps.t.iter().position(|&t| t == 10.0).unwrap();
        assert!(r.steps.x[k].norm() < 1e-9, "{:?}", r.steps.x[k]);
        all_finite("linear", &r.steps);
    }
}

#[test]
fn no_run_records_a_non_finite_value() {
    let grid = |t_end: f64, cut| SimOptions {
        grid_dt: Some(0.01),
        origin_cutoff: cut,
        ..SimOptions::new(0.0, t_end)
    };
    let zero = BuiltinDisturbance::Zero;
    let lin = examples::linear::<f64>().unwrap();
    let basin = examples::basin::<f64>().unwrap();
    let basin_a = examples::basin_autonomous::<f64>().unwrap();
    let pol = examples::polyakov::<f64>().unwrap();
    let pol_a = examples::polyakov_autonomous::<f64>().unwrap();
    for x0 in LINEAR_X0 {
        let r = simulate(&lin, &zero, SVector::from(x0), &grid(12.0, None)).unwrap();
        all_finite("linear steps", &r.steps);
        all_finite("linear grid", r.grid.as_ref().unwrap());
    }
    for x0 in BASIN_X0 {
        for r in [
            simulate(&basin, &zero, SVector::from(x0), &grid(70.0, Some(1e-12))).unwrap(),
            simulate(&basin_a, &zero, SVector::from(x0), &grid(60.0, Some(1e-12))).unwrap(),
        ] {
            all_finite("basin steps", &r.steps);
            all_finite("basin grid", r.grid.as_ref().unwrap());
        }
    }
    for x0 in POLYAKOV_X0 {
        for r in [
            simulate(&pol, &sine(), SVector::from(x0), &grid(12.0, None)).unwrap(),
            simulate(&pol_a, &sine(), SVector::from(x0), &grid(12.0, None)).unwrap(),
        ] {
            all_finite("polyakov steps", &r.steps);
            all_finite("polyakov grid", r.grid.as_ref().unwrap());
        }
    }
    // Sampled near the singular end of Ex:Linear (κ → ∞ at Tc).
    let r = simulate_sampled(
        &lin,
        &zero,
        SVector::from(LINEAR_X0[2]),
        &SimOptions::new(0.0, 12.0),
        &SampledOptions::new(1e-3),
    )
    .unwrap();
    all_finite("linear sampled", &r.steps);
    // Sampled runs that diverge stop before any value is non-finite.
    let r = simulate_sampled(
        &basin,
        &zero,
        SVector::from(BASIN_X0[0]),
        &SimOptions::new(0.0, 70.0),
        &SampledOptions::new(1e-2),
    )
    .unwrap();
    assert!(r.divergence.is_some());
    all_finite("basin sampled (diverges)", &r.steps);
    let r = simulate_sampled(
        &pol,
        &sine(),
        SVector::from(POLYAKOV_X0[0]),
        &SimOptions::new(0.0, 12.0),
        &SampledOptions::new(1e-3),
    )
    .unwrap();
    assert!(r.divergence.is_some());
    all_finite("polyakov sampled (diverges)", &r.steps);
}

fn invalid<T: std::fmt::Debug>(what: &str, r: Result<T, SimError>) {
    match r {
        Err(SimError::InvalidInput(m)) => eprintln!("{what}: {m}"),
        other => panic!("{what}: expected InvalidInput, got {other:?}"),
    }
}

#[test]
fn invalid_input_is_an_error_not_a_panic() {
    let ctrl = examples::linear::<f64>().unwrap();
    let zero = BuiltinDisturbance::Zero;
    let x0 = SVector::from(LINEAR_X0[0]);
    let base = SimOptions::new(0.0, 12.0);
    let cases: Vec<(&str, SimOptions)> = vec![
        ("t_end < t_start", SimOptions::new(5.0, 1.0)),
        ("t_end NaN", SimOptions::new(0.0, f64::NAN)),
        (
            "rtol 0",
            SimOptions {
                rtol: 0.0,
                ..base.clone()
            },
        ),
        (
            "atol -1",
            SimOptions {
                atol: -1.0,
                ..base.clone()
            },
        ),
        (
            "h_max 0",
            SimOptions {
                h_max: 0.0,
                ..base.clone()
            },
        ),
        (
            "eps 0",
            SimOptions {
                settle_eps: vec![1e-3, 0.0],
                ..base.clone()
            },
        ),
        (
            "cutoff NaN",
            SimOptions {
                origin_cutoff: Some(f64::NAN),
                ..base.clone()
            },
        ),
        (
            "collapse window 1",
            SimOptions {
                collapse_window: 1.0,
                ..base.clone()
            },
        ),
        (
            "grid_dt 0",
            SimOptions {
                grid_dt: Some(0.0),
                ..base.clone()
            },
        ),
        (
            "grid_dt tiny",
            SimOptions {
                grid_dt: Some(1e-12),
                ..base.clone()
            },
        ),
        (
            "divergence_bound 0",
            SimOptions {
                divergence_bound: Some(0.0),
                ..base.clone()
            },
        ),
    ];
    for (what, o) in &cases {
        invalid(what, simulate(&ctrl, &zero, x0, o));
        invalid(
            what,
            simulate_sampled(&ctrl, &zero, x0, o, &SampledOptions::new(1e-2)),
        );
    }
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let x = SVector::<f64, 3>::new(1.0, bad, 0.0);
        invalid("x0 non-finite", simulate(&ctrl, &zero, x, &base));
        invalid(
            "x0 non-finite (sampled)",
            simulate_sampled(&ctrl, &zero, x, &base, &SampledOptions::new(1e-2)),
        );
    }
    let sampled: Vec<(&str, SampledOptions)> = vec![
        ("h 0", SampledOptions::new(0.0)),
        ("h NaN", SampledOptions::new(f64::NAN)),
        ("h -1", SampledOptions::new(-1.0)),
        ("h absurd (>1e8 samples)", SampledOptions::new(1e-12)),
        (
            "noise -1",
            SampledOptions {
                noise: Some((-1.0, 0)),
                ..SampledOptions::new(1e-2)
            },
        ),
        (
            "u_sat 0",
            SampledOptions {
                u_sat: Some(0.0),
                ..SampledOptions::new(1e-2)
            },
        ),
        (
            "u_sat inf",
            SampledOptions {
                u_sat: Some(f64::INFINITY),
                ..SampledOptions::new(1e-2)
            },
        ),
    ];
    for (what, s) in &sampled {
        invalid(what, simulate_sampled(&ctrl, &zero, x0, &base, s));
    }
    // x0 = (50, 50, 50) is already beyond a bound of 10.
    let o = SimOptions {
        divergence_bound: Some(10.0),
        ..base.clone()
    };
    invalid(
        "x0 beyond divergence_bound",
        simulate_sampled(&ctrl, &zero, x0, &o, &SampledOptions::new(1e-2)),
    );
    // Too small a step budget is an integrator error (with t), not a panic.
    let r = simulate(
        &ctrl,
        &zero,
        x0,
        &SimOptions {
            max_steps: 10,
            ..base.clone()
        },
    );
    assert!(matches!(r, Err(SimError::Integrator { .. })), "{r:?}");
}

/// A law returning ∞, or a disturbance of 1e308 (whose state overflows in
/// one step), is reported as what it is, with the time and state, not as a
/// step-size underflow with a hint about `origin_cutoff`.
#[test]
fn a_non_finite_right_hand_side_is_named() {
    use ptc_core::{AutonomousController, FnLaw};
    let x0 = SVector::from([1.0, 0.0]);
    let opts = SimOptions::new(0.0, 1.0);
    let inf_law =
        AutonomousController::new(FnLaw::new(|_: &SVector<f64, 2>, _: f64| f64::INFINITY));
    let big = BuiltinDisturbance::Constant { value: 1e308 };
    let zero_law = AutonomousController::new(FnLaw::new(|_: &SVector<f64, 2>, _: f64| 0.0));
    for (what, r) in [
        (
            "law",
            simulate(&inf_law, &BuiltinDisturbance::Zero, x0, &opts),
        ),
        ("disturbance", simulate(&zero_law, &big, x0, &opts)),
    ] {
        let msg = match r {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{what}: the run succeeded"),
        };
        eprintln!("{what}: {msg}");
        assert!(!msg.contains("underflow"), "{what}: {msg}");
        assert!(!msg.contains("origin_cutoff"), "{what}: {msg}");
        assert!(
            msg.contains("non-finite") || msg.contains("overflow"),
            "{what}: {msg}"
        );
        assert!(msg.contains("x = ["), "{what}: {msg}");
        assert!(msg.len() <= 200 && !msg.contains('\n'), "{what}: {msg}");
    }
}

/// Invalid options are named with their value, on one short line: an
/// infinite span is not blamed on the grid, `max_steps = 0` is not an
/// integration failure at `t = NaN`, and a time of `-1e308` is not printed
/// in 310 digits.
#[test]
fn invalid_options_are_named_on_one_short_line() {
    let x0 = SVector::from([1.0, 0.0]);
    let law = ptc_core::AutonomousController::new(
        ptc_core::LinearLaw::<f64, 2>::new([3.0, 2.0]).unwrap(),
    );
    let span = SimOptions {
        grid_dt: Some(1.0),
        ..SimOptions::new(-1e308, 1e308)
    };
    let steps = SimOptions {
        max_steps: 0,
        ..SimOptions::new(0.0, 1.0)
    };
    let far = SimOptions::new(-1e308, -9e307);
    let big = BuiltinDisturbance::Constant { value: 1e308 };
    for (opts, dist, want) in [
        (
            &span,
            &BuiltinDisturbance::Zero,
            "t_end - t_start = 1e308 - (-1e308)",
        ),
        (&steps, &BuiltinDisturbance::Zero, "max_steps = 0"),
        (&far, &big, "at t = -1e308"),
    ] {
        let msg = match simulate(&law, dist, x0, opts) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{want}: the run succeeded"),
        };
        eprintln!("{msg}");
        assert!(msg.contains(want), "{want}: {msg}");
        assert!(!msg.contains("NaN") && !msg.contains("grid_dt"), "{msg}");
        assert!(msg.len() <= 200 && !msg.contains('\n'), "{msg}");
    }
}
