//! The erased controller, run and sweep are the generic ones, bit for bit
//! (continuous and sampled).

use super::*;

#[test]
fn the_erased_controller_is_the_generic_one() {
    let spec = linear_spec();
    let n = spec.order(None).unwrap();
    assert_eq!(n, 3);
    let ctrl = spec.build(n).unwrap();
    assert_eq!(
        ctrl.info(),
        ControllerInfo {
            tc_end: Some(10.0),
            ubst: Some(10.0),
            eta: Some(1.0)
        }
    );
    let want = examples::linear::<f64>().unwrap();
    let mut ts = Vec::new();
    let mut xs = Vec::new();
    for t in [-1.0, 0.0, 3.0, 9.99, 10.0, 12.0] {
        for x in states::<3>() {
            let got = ctrl.control(t, x.as_slice());
            assert_eq!(got.to_bits(), want.control(t, &x).to_bits());
            assert_eq!(ctrl.diagnostics(t, x.as_slice()), want.diagnostics(t, &x));
            ts.push(t);
            xs.extend(x.iter());
        }
    }
    let many = ctrl.control_many(&ts, &xs, ts.len(), &|| false);
    assert_eq!(many.len(), ts.len());
    for (i, u) in many.iter().enumerate() {
        let x = SVector::<f64, 3>::from_column_slice(&xs[3 * i..3 * i + 3]);
        assert_eq!(u.to_bits(), want.control(ts[i], &x).to_bits());
    }
    // One time broadcast over the rows; a stop after the first row.
    assert_eq!(
        ctrl.control_many(&[1.0], &xs, ts.len(), &|| false).len(),
        ts.len()
    );
    assert_eq!(ctrl.control_many(&ts, &xs, ts.len(), &|| true).len(), 1);
    assert_eq!(
        ctrl.diagnostics_many(&ts, &xs[..3], ts.len(), &|| false)
            .len(),
        ts.len()
    );
}

#[test]
fn the_erased_run_is_the_generic_run_ex_linear() {
    let ctrl = linear_spec().build(3).unwrap();
    let want = examples::linear::<f64>().unwrap();
    let mut opts = SimOptions::new(0.0, 12.0);
    opts.grid_dt = Some(0.05);
    let dist = BuiltinDisturbance::Zero;
    for x0 in examples::LINEAR_X0 {
        let got = simulate(ctrl.as_ref(), &dist, &x0, &opts, &SimMode::Continuous).unwrap();
        let generic = simulate_n(&want, &dist, SVector::from(x0), &opts).unwrap();
        assert_eq!(got, RunOutput::from_result(generic.clone()));
        assert_eq!(got.n, 3);
        assert_eq!(got.steps.len(), generic.steps.len());
        assert_eq!(got.steps.state(1), Some(generic.steps.x[1].as_slice()));
        assert_eq!(got.steps.phase.first(), Some(&"window"));
        assert_eq!(got.settling_time(1e-6), generic.settling_time(1e-6));
    }
    let mode = SimMode::Sampled(SampledOptions::new(1e-3));
    assert_eq!(mode.name(), "sampled");
    let x0 = examples::LINEAR_X0[0];
    let got = simulate(ctrl.as_ref(), &dist, &x0, &opts, &mode).unwrap();
    let generic = crate::closed_loop::simulate_sampled(
        &want,
        &dist,
        SVector::from(x0),
        &opts,
        &SampledOptions::new(1e-3),
    )
    .unwrap();
    assert_eq!(got, RunOutput::from_result(generic));
    assert!(matches!(
        simulate(
            ctrl.as_ref(),
            &dist,
            &[1.0, 2.0],
            &opts,
            &SimMode::Continuous
        ),
        Err(crate::closed_loop::SimError::InvalidInput(_))
    ));
}

#[test]
fn the_erased_run_is_the_generic_run_ex_polyakov() {
    let spec = polyakov_spec();
    let ctrl = spec.build(spec.order(None).unwrap()).unwrap();
    let want = examples::polyakov::<f64>().unwrap();
    assert_eq!(ctrl.info().eta, Some(want.gain().eta()));
    let dist = BuiltinDisturbance::Sine {
        amplitude: 1.0,
        period: 5.0,
        phase: 0.0,
    };
    let opts = SimOptions::new(0.0, 12.0);
    for x0 in examples::POLYAKOV_X0 {
        let got = simulate(ctrl.as_ref(), &dist, &x0, &opts, &SimMode::Continuous).unwrap();
        let generic = simulate_n(&want, &dist, SVector::from(x0), &opts).unwrap();
        assert_eq!(got, RunOutput::from_result(generic));
        assert!(got.steps.mode.contains(&"sliding"));
    }
    // Autonomous, through the sweep: the same settling times as the
    // generic sweep.
    let auto =
        ControllerSpec::from_tables(true, LawSpec::AldanaLopez(polyakov_params()), None, None)
            .unwrap()
            .build(2)
            .unwrap();
    assert_eq!(auto.info().ubst, Some(10.0));
    let x0s: Vec<f64> = examples::POLYAKOV_X0.iter().flatten().copied().collect();
    let got = sweep(
        auto.as_ref(),
        &dist,
        &x0s,
        &opts,
        &SimMode::Continuous,
        crate::sweep::SweepSettings::new(1e-3)
            .with_ubst(10.0)
            .with_threads(1),
    )
    .unwrap();
    let states: Vec<SVector<f64, 2>> = examples::POLYAKOV_X0
        .iter()
        .map(|x| SVector::from(*x))
        .collect();
    let generic = crate::sweep::sweep(
        &examples::polyakov_autonomous::<f64>().unwrap(),
        &dist,
        &states,
        &opts,
        crate::sweep::SweepSettings::new(1e-3)
            .with_ubst(10.0)
            .with_threads(1),
    )
    .unwrap();
    assert_eq!(got, SweepOutput::from_result(generic));
}

/// Ex:Polyakov (redesigned, `Tc = 10`) swept sampled at `h = 1e-3` with
/// its disturbance `sin(2πt/5)` from its paper initial states and a few
/// more, with the given discretization.
fn polyakov_sampled_sweep(discretization: Discretization) -> (SweepOutput, SweepOutput) {
    let spec = polyakov_spec();
    let ctrl = spec.build(spec.order(None).unwrap()).unwrap();
    let dist = BuiltinDisturbance::Sine {
        amplitude: 1.0,
        period: 5.0,
        phase: 0.0,
    };
    let opts = SimOptions::new(0.0, 12.0);
    let sampled = SampledOptions {
        discretization,
        ..SampledOptions::new(1e-3)
    };
    let mut states: Vec<SVector<f64, 2>> = examples::POLYAKOV_X0
        .iter()
        .map(|x| SVector::from(*x))
        .collect();
    states.extend([
        SVector::from([1.0, 1.0]),
        SVector::from([-2.0, 0.5]),
        SVector::from([0.3, -4.0]),
    ]);
    let x0s: Vec<f64> = states.iter().flat_map(|x| x.iter().copied()).collect();
    let got = sweep(
        ctrl.as_ref(),
        &dist,
        &x0s,
        &opts,
        &SimMode::Sampled(sampled),
        crate::sweep::SweepSettings::new(2e-2)
            .with_ubst(10.0)
            .with_threads(2),
    )
    .unwrap();
    let generic = crate::sweep::sweep_sampled(
        &examples::polyakov::<f64>().unwrap(),
        &dist,
        &states,
        &opts,
        &sampled,
        crate::sweep::SweepSettings::new(2e-2)
            .with_ubst(10.0)
            .with_threads(1),
    )
    .unwrap();
    (got, SweepOutput::from_result(generic))
}

#[test]
fn a_sampled_implicit_sweep_of_ex_polyakov_settles_within_the_bound() {
    let (got, generic) = polyakov_sampled_sweep(Discretization::Implicit);
    assert_eq!(got, generic);
    assert_eq!(got.n_failed, 0, "{:?}", got.failures);
    assert_eq!(got.unsettled, 0);
    assert!(got.settle.iter().all(|t| t.is_some_and(|t| t <= 10.0)));
    assert!(got.slack.is_some_and(|s| s >= 0.0));
}

#[test]
fn a_sampled_explicit_sweep_of_ex_polyakov_reports_its_divergences() {
    let (got, generic) = polyakov_sampled_sweep(Discretization::Explicit);
    assert_eq!(got, generic);
    assert!(got.n_failed > 0);
    assert!(
        got.failures
            .iter()
            .all(|f| f.starts_with("x0 = ") && f.contains("diverged at t = ")),
        "{:?}",
        got.failures
    );
}

#[test]
fn sweep_chunks_absorb_into_one_sweep() {
    let chunk = |settle: Vec<Option<f64>>, x: f64, failures: usize| SweepOutput {
        max_settle: settle.iter().flatten().copied().reduce(f64::max),
        argmax: Some(vec![x]),
        unsettled: settle.iter().filter(|s| s.is_none()).count(),
        settle,
        slack: None,
        failures: vec!["f".into(); failures],
        n_failed: failures,
        rhs_evals: 10,
        note: None,
        ..SweepOutput::default()
    };
    let mut all = SweepOutput::default();
    all.absorb(chunk(vec![Some(1.0), None], 1.0, 7));
    all.absorb(chunk(vec![Some(3.0)], 2.0, 7));
    all.absorb(chunk(vec![Some(3.0), Some(2.0)], 3.0, 0));
    all.set_slack(Some(4.0));
    assert_eq!(all.settle.len(), 5);
    assert_eq!(
        (all.max_settle, all.argmax.clone()),
        (Some(3.0), Some(vec![2.0]))
    );
    assert_eq!(
        (
            all.unsettled,
            all.failures.len(),
            all.n_failed,
            all.rhs_evals
        ),
        (1, MAX_FAILURES, 14, 30)
    );
    assert_eq!(all.slack, Some(1.0));
}
