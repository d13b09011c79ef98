//! Error cases: blow-up, step-size collapse near a singular time, step
//! limit, non-finite values, invalid input.

use crate::common::V1;
use nalgebra::SVector;
use ptc_sim::ode::{solve, Control, Dopri5, NonFiniteKind, OdeError, Options, Outcome, Output};

/// y' = y², y(0) = 1: y = 1/(1 − t) blows up at t = 1.
#[test]
fn blow_up_gives_underflow_near_one() {
    let mut f = |_t: f64, y: &V1| V1::new(y[0] * y[0]);
    let err = solve(
        &mut f,
        0.0,
        V1::new(1.0),
        2.0,
        Options::new(),
        &mut [],
        Output::Steps,
    )
    .unwrap_err();
    eprintln!("blow-up: {err}");
    match err {
        OdeError::StepSizeUnderflow { t, y, h } => {
            // The numerical blow-up time lags the exact one slightly
            // (2.4e-7 measured at rtol 1e-6).
            assert!((t - 1.0).abs() < 1e-5, "t = {t}");
            assert!(y[0] > 1e8 && y[0].is_finite(), "y = {}", y[0]);
            assert!(h < 1e-12, "h = {h}");
        }
        other => panic!("expected StepSizeUnderflow, got {other:?}"),
    }
}

#[test]
fn blow_up_with_h_min_fails_early() {
    let mut f = |_t: f64, y: &V1| V1::new(y[0] * y[0]);
    let err = solve(
        &mut f,
        0.0,
        V1::new(1.0),
        2.0,
        Options::new().with_h_min(1e-4),
        &mut [],
        Output::Steps,
    )
    .unwrap_err();
    let t = err.time().unwrap();
    assert!(matches!(err, OdeError::StepSizeUnderflow { .. }));
    assert!(t < 1.0 && t > 0.99, "t = {t}");
    assert!(err.state().unwrap()[0] > 10.0);
}

/// y' = −2y/(1 − t) (a gain ∝ 1/(Tc − t), as for eta = 1): y = (1 − t)²,
/// f is non-finite at t = 1. With a stop at 1, the step size collapses just
/// before it; `underflow_ok_after` makes that the normal end of the phase,
/// and the caller can continue from the last good state.
#[test]
fn collapse_before_singular_stop_is_ok_when_allowed() {
    let mut f = |t: f64, y: &V1| V1::new(-2.0 * y[0] / (1.0 - t));
    let base = Options::new()
        .with_rtol(1e-10)
        .with_atol(1e-14)
        .with_stops(&[1.0]);
    // Without the option: an error carrying the last good state.
    let mut ode = Dopri5::new(0.0, V1::new(1.0), base.clone()).unwrap();
    let err = ode
        .advance(&mut f, 2.0, &mut [], |_| Control::Continue)
        .unwrap_err();
    eprintln!("singular stop: {err}, stats {:?}", ode.stats());
    let OdeError::StepSizeUnderflow { t, y, .. } = err else {
        panic!("expected StepSizeUnderflow, got {err:?}");
    };
    assert!(t < 1.0 && t > 1.0 - 1e-6, "t = {t}");
    assert!(y[0].abs() < 1e-10 && y[0].is_finite());
    assert_eq!(ode.t(), t, "the integrator stays at the last good state");
    // With the option: a normal outcome.
    let mut ode = Dopri5::new(0.0, V1::new(1.0), base.with_underflow_ok_after(0.99)).unwrap();
    let out = ode
        .advance(&mut f, 2.0, &mut [], |_| Control::Continue)
        .unwrap();
    let Outcome::StepSizeCollapse { t, h } = out else {
        panic!("expected StepSizeCollapse, got {out:?}");
    };
    assert!(t > 1.0 - 1e-6 && t < 1.0 && h > 0.0);
    assert!((ode.y()[0] - (1.0 - t).powi(2)).abs() < 1e-10);
    // The caller ends the phase: restart after the singular time with another law.
    ode.reset_state(1.0, *ode.y()).unwrap();
    let mut f2 = |_t: f64, y: &V1| -y;
    assert_eq!(
        ode.advance(&mut f2, 2.0, &mut [], |_| Control::Continue)
            .unwrap(),
        Outcome::Finished
    );
    assert_eq!(ode.t(), 2.0);
}

#[test]
fn max_steps_error() {
    let mut f = |_t: f64, y: &V1| -y;
    let err = solve(
        &mut f,
        0.0,
        V1::new(1.0),
        100.0,
        Options::new()
            .with_rtol(1e-12)
            .with_atol(1e-14)
            .with_max_steps(10),
        &mut [],
        Output::Steps,
    )
    .unwrap_err();
    eprintln!("max steps: {err}");
    let OdeError::TooManySteps { t, y, max_steps } = err else {
        panic!("expected TooManySteps, got {err:?}");
    };
    assert_eq!(max_steps, 10);
    assert!(t > 0.0 && t < 100.0);
    assert!((y[0] - (-t).exp()).abs() < 1e-10);
}

#[test]
fn non_finite_derivative_and_state() {
    let mut f = |_t: f64, _y: &V1| V1::new(f64::NAN);
    let err = solve(
        &mut f,
        0.0,
        V1::new(1.0),
        1.0,
        Options::new(),
        &mut [],
        Output::Steps,
    )
    .unwrap_err();
    assert!(
        matches!(err, OdeError::NonFinite { t, kind: NonFiniteKind::Derivative, .. } if t == 0.0),
        "{err:?}"
    );
    let err = Dopri5::new(0.0, V1::new(f64::INFINITY), Options::new()).unwrap_err();
    assert!(matches!(
        err,
        OdeError::NonFinite {
            kind: NonFiniteKind::State,
            ..
        }
    ));
    // Fixed-step mode cannot reject: a blow-up is a NonFinite error.
    let mut g = |_t: f64, y: &V1| V1::new(y[0] * y[0]);
    let err = solve(
        &mut g,
        0.0,
        V1::new(1e150),
        1.0,
        Options::new().with_fixed_step(0.1),
        &mut [],
        Output::Steps,
    )
    .unwrap_err();
    assert!(matches!(err, OdeError::NonFinite { kind: NonFiniteKind::Step, t, .. } if t == 0.0));
    // NaN produced only by large trial steps is survived by rejection.
    let mut h = |_t: f64, y: &V1| {
        if y[0] < 0.5 {
            V1::new(f64::NAN)
        } else {
            -y
        }
    };
    let sol = solve(
        &mut h,
        0.0,
        V1::new(1.0),
        0.6,
        Options::new().with_h0(1.0),
        &mut [],
        Output::Steps,
    )
    .unwrap();
    assert!(sol.stats.rejected >= 1);
    let e = (sol.y.last().unwrap()[0] - (-0.6_f64).exp()).abs();
    assert!(e < 1e-6, "err {e:e}");
}

#[test]
fn invalid_input_is_rejected() {
    let y0 = V1::new(1.0);
    let bad = [
        Options::new().with_rtol(-1.0),
        Options::new().with_atol(f64::NAN),
        Options::new().with_rtol(0.0).with_atol(0.0),
        Options::new().with_h0(0.0),
        Options::new().with_h_max(f64::NAN),
        Options::new().with_h_min(-1.0),
        Options::new().with_max_steps(0),
        Options::new().with_fixed_step(-0.1),
        Options::new().with_fixed_step(0.0),
        Options::new().with_fixed_step(f64::INFINITY),
        Options::new().with_fixed_step(f64::NAN),
        Options::new().with_stops(&[1.0, 1.0]),
        Options::new().with_stops(&[2.0, 1.0]),
        Options::new().with_stops(&[f64::INFINITY]),
        Options::new().with_event_tol(0.0),
        Options {
            beta: 0.5,
            ..Options::new()
        },
        Options {
            safety: 1.5,
            ..Options::new()
        },
        Options {
            safety: 0.0,
            ..Options::new()
        },
        Options {
            fac_min: 0.0,
            ..Options::new()
        },
        Options {
            fac_max: 0.99,
            ..Options::new()
        },
        Options {
            beta: -1e-3,
            ..Options::new()
        },
    ];
    // The ends of the documented ranges are valid.
    let edges = [
        Options {
            safety: 1.0,
            fac_min: 1.0,
            fac_max: 1.0,
            beta: 0.2,
            ..Options::new()
        },
        Options {
            beta: 0.0,
            ..Options::new()
        },
        Options::new().with_fixed_step(f64::MIN_POSITIVE),
    ];
    for o in edges {
        assert!(Dopri5::new(0.0, y0, o.clone()).is_ok(), "{o:?}");
    }
    for o in bad {
        let r = Dopri5::new(0.0, y0, o.clone());
        assert!(matches!(r, Err(OdeError::InvalidInput(_))), "{o:?}");
    }
    assert!(matches!(
        Dopri5::new(f64::NAN, y0, Options::new()),
        Err(OdeError::InvalidInput(_))
    ));
    let mut ode = Dopri5::new(1.0, y0, Options::new()).unwrap();
    let mut f = |_t: f64, y: &V1| -y;
    assert!(matches!(
        ode.advance(&mut f, 0.5, &mut [], |_| Control::Continue),
        Err(OdeError::InvalidInput(_))
    ));
    assert!(matches!(
        ode.advance(&mut f, f64::NAN, &mut [], |_| Control::Continue),
        Err(OdeError::InvalidInput(_))
    ));
    assert_eq!(
        ode.advance(&mut f, 1.0, &mut [], |_| Control::Continue)
            .unwrap(),
        Outcome::Finished
    );
    // Per-component tolerances are accepted.
    let opts = Options::<2>::new().with_atol(SVector::<f64, 2>::new(1e-9, 1e-3));
    assert!(Dopri5::new(0.0, SVector::<f64, 2>::zeros(), opts).is_ok());
}

/// Hostile inputs and right-hand sides never panic (results may be errors).
#[test]
fn never_panics_on_hostile_inputs() {
    let rhss: [fn(f64, &V1) -> V1; 5] = [
        |_t, y| -y,
        |_t, y| V1::new(y[0] * y[0] * 1e10),
        |t, _y| V1::new(if t > 0.3 { f64::INFINITY } else { 1.0 }),
        |t, y| V1::new((1.0 / (0.5 - t)).powi(3) * y[0]),
        |_t, y| {
            V1::new(if y[0].to_bits() % 3 == 0 {
                f64::NAN
            } else {
                -y[0]
            })
        },
    ];
    let opts = [
        Options::new(),
        Options::new().with_rtol(0.0).with_atol(1e-300),
        Options::new().with_rtol(1e300).with_atol(1e300),
        Options::new().with_h_max(1e-300).with_max_steps(50),
        Options::new().with_fixed_step(1e-300).with_max_steps(50),
        Options::new().with_fixed_step(1e300),
        Options::new().with_h0(1e300),
        Options::new().with_stops(&[-1.0, 1e-300, 0.3, 0.5, 0.5 + 1e-16]),
    ];
    for f in rhss {
        for o in &opts {
            for y0 in [0.0, 1.0, -1e308, 1e-310] {
                let mut f = f;
                let mut events = [
                    ptc_sim::ode::Event::new(
                        |_t, y: &V1| y[0] - 0.5,
                        ptc_sim::ode::Direction::Both,
                        false,
                    ),
                    ptc_sim::ode::Event::new(
                        |t, _y: &V1| if t > 0.2 { f64::NAN } else { -1.0 },
                        ptc_sim::ode::Direction::Rising,
                        true,
                    ),
                ];
                let _ = solve(
                    &mut f,
                    0.0,
                    V1::new(y0),
                    1.0,
                    o.clone(),
                    &mut events,
                    Output::Steps,
                );
            }
        }
    }
}
