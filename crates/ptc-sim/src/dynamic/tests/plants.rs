//! The plant layer through the erased controller: the tables, the runs
//! against the generic plant runs, the named errors, and a user plant's own
//! error coming through unchanged.

use super::*;
use crate::plant::{self, PlantError, PlantRunError, UserError};

fn plant(text: &str) -> PlantSpec {
    toml::from_str(text).unwrap()
}

fn polyakov_ctrl() -> Arc<dyn DynController> {
    let spec = ControllerSpec::from_tables(
        false,
        LawSpec::AldanaLopez(polyakov_params()),
        Some(GainSpec {
            tc: 10.0,
            alpha: 1.0,
            eta: EtaSpec::Auto,
            t0: 0.0,
            kappa_max: None,
        }),
        Some(PostLawSpec::Same),
    )
    .unwrap();
    spec.build(2).unwrap()
}

#[test]
fn the_tables_parse_with_their_defaults() {
    assert_eq!(plant("kind = \"chain\""), PlantSpec::Chain);
    let m = plant("kind = \"dc_motor\"\nresistance = 2.0");
    let PlantSpec::DcMotor(t) = m else {
        panic!("{m:?}")
    };
    assert_eq!(t.resistance, 2.0);
    assert_eq!(t.inductance, plant::DcMotor::example().inductance);
    assert!(toml::from_str::<PlantSpec>("kind = \"pendulum\"\nmas = 1.0").is_err());
    let r: ReferenceSpec = toml::from_str(
        "kind = \"per_chain\"\nchains = [{ kind = \"sine\", amplitude = 1.0, omega = 2.0 }, { kind = \"none\" }]",
    )
    .unwrap();
    assert!(matches!(r.build().unwrap(), BuiltReference::PerChain(v) if v.len() == 2));
}

#[test]
fn the_erased_pendulum_run_is_the_generic_one() {
    let ctrl = polyakov_ctrl();
    let p = plant("kind = \"pendulum\"").build().unwrap();
    let reference = ReferenceSpec::Polynomial {
        coeffs: vec![0.5],
        t0: 0.0,
    }
    .build()
    .unwrap();
    let dist = BuiltinDisturbance::Constant { value: 0.1 };
    let opts = SimOptions::new(0.0, 11.0);
    let got = simulate_plant(
        ctrl.as_ref(),
        &p,
        &reference,
        &dist,
        &[0.0, 0.0],
        &opts,
        &SimMode::Continuous,
    )
    .unwrap();
    let want = plant::simulate_plant(
        &examples::polyakov::<f64>().unwrap(),
        &plant::NormalFormPlant::new(plant::Pendulum::example()),
        Some(&plant::Polynomial {
            coeffs: vec![0.5],
            t0: 0.0,
        }),
        &dist,
        SVector::<f64, 2>::zeros(),
        &opts,
    )
    .unwrap();
    assert_eq!(got.steps.u, want.steps.u);
    assert_eq!(got.max_abs_u, want.max_abs_u);
    assert!(got.settling_time(1e-6).is_some_and(|t| t < 10.0));
}

#[test]
fn dimension_mismatches_are_named() {
    let ctrl = polyakov_ctrl();
    let none = BuiltReference::None;
    let z = BuiltinDisturbance::Zero;
    let o = SimOptions::new(0.0, 1.0);
    let c = SimMode::Continuous;
    // A third-order plant under a second-order controller.
    let motor = plant("kind = \"dc_motor\"").build().unwrap();
    let r = simulate_plant(ctrl.as_ref(), &motor, &none, &z, &[0.0; 3], &o, &c);
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::DimensionMismatch {
            what: "plant",
            have: 3,
            expected: 2
        }))
    ));
    // x0 of the wrong length.
    let pend = plant("kind = \"pendulum\"").build().unwrap();
    let r = simulate_plant(ctrl.as_ref(), &pend, &none, &z, &[0.0; 3], &o, &c);
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::DimensionMismatch {
            what: "x0",
            have: 3,
            expected: 2
        }))
    ));
    // The arm needs 4 values, and a per-chain reference of 2.
    let arm = plant("kind = \"two_link_arm\"").build().unwrap();
    let r = simulate_plant(ctrl.as_ref(), &arm, &none, &z, &[0.0; 2], &o, &c);
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::DimensionMismatch {
            what: "x0",
            have: 2,
            expected: 4
        }))
    ));
    let three = BuiltReference::PerChain(vec![BuiltReference::None; 3]);
    let r = simulate_plant(ctrl.as_ref(), &arm, &three, &z, &[0.0; 4], &o, &c);
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::DimensionMismatch {
            what: "reference (chains)",
            ..
        }))
    ));
    // a not square, b of another size.
    for text in [
        "kind = \"linear\"\na = [[0.0, 1.0], [0.0]]\nb = [0.0, 1.0]",
        "kind = \"linear\"\na = [[0.0, 1.0], [0.0, 0.0]]\nb = [1.0]",
    ] {
        assert!(matches!(
            plant(text).build(),
            Err(PlantError::DimensionMismatch { .. })
        ));
    }
    // An uncontrollable pair, named by ptc-core: at construction, and at the
    // run for a plant built without the spec.
    let uncontrollable = |e: &PlantError| {
        matches!(
            e,
            PlantError::Core(ptc_core::plant::PlantError::Uncontrollable { .. })
        )
    };
    let spec = plant("kind = \"linear\"\na = [[1.0, 0.0], [0.0, 1.0]]\nb = [1.0, 1.0]");
    assert!(spec.build().is_err_and(|e| uncontrollable(&e)));
    let unc = BuiltPlant::Linear {
        n: 2,
        a: vec![1.0, 0.0, 0.0, 1.0],
        b: vec![1.0, 1.0],
    };
    let r = simulate_plant(ctrl.as_ref(), &unc, &none, &z, &[0.0; 2], &o, &c);
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::Core(
            ptc_core::plant::PlantError::Uncontrollable { .. }
        )))
    ));
}

/// `x'' = f + g u` with a user error once `t > 0.5`, or `g = 1/(1 + 10 t)`
/// falling below `g_min = 0.1` at `t = 0.9` for good.
struct User {
    fail: bool,
}

#[derive(Debug)]
struct Raised;

impl core::fmt::Display for Raised {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("raised by the user's f")
    }
}

impl std::error::Error for Raised {}

impl SliceNormalForm for User {
    fn n(&self) -> usize {
        2
    }
    fn f(&self, t: f64, x: &[f64]) -> Result<f64, UserError> {
        if self.fail && t > 0.5 {
            return Err(Arc::new(Raised));
        }
        Ok(-x.first().copied().unwrap_or(0.0).sin())
    }
    fn g(&self, t: f64, _x: &[f64]) -> Result<f64, UserError> {
        Ok(if self.fail {
            1.0
        } else {
            1.0 / (1.0 + 10.0 * t)
        })
    }
    fn g_min(&self) -> f64 {
        0.1
    }
}

#[test]
fn a_user_plants_error_and_g_below_g_min_stop_the_run() {
    let ctrl = polyakov_ctrl();
    let o = SimOptions::new(0.0, 2.0);
    let none = BuiltReference::None;
    let z = BuiltinDisturbance::Zero;
    for mode in [
        SimMode::Continuous,
        SimMode::Sampled(SampledOptions::new(1e-2)),
    ] {
        let raising = BuiltPlant::NormalForm(Arc::new(User { fail: true }));
        match simulate_plant(ctrl.as_ref(), &raising, &none, &z, &[1.0, 0.0], &o, &mode) {
            Err(PlantRunError::User(e)) => {
                assert!(e.downcast_ref::<Raised>().is_some(), "{e}");
            }
            other => panic!("{other:?}"),
        }
        // g crosses g_min = 0.1 at t = 0.9: caught at the first evaluation
        // after it (a step or a sample of 0.01 later at most, here).
        let fading = BuiltPlant::NormalForm(Arc::new(User { fail: false }));
        match simulate_plant(ctrl.as_ref(), &fading, &none, &z, &[1.0, 0.0], &o, &mode) {
            Err(PlantRunError::Plant(PlantError::GainBelowMin { t, .. })) => {
                assert!(t > 0.9 && t < 1.2, "t = {t}");
            }
            other => panic!("{other:?}"),
        }
    }
}

#[test]
fn a_plant_sweep_settles_every_state() {
    let ctrl = polyakov_ctrl();
    let pend = plant("kind = \"pendulum\"").build().unwrap();
    let x0s = [0.0, 0.0, 1.0, -1.0, -2.0, 3.0];
    let s = sweep_plant(
        ctrl.as_ref(),
        &pend,
        &BuiltReference::None,
        &BuiltinDisturbance::Zero,
        &x0s,
        &SimOptions::new(0.0, 11.0),
        &SimMode::Continuous,
        crate::sweep::SweepSettings::new(1e-6)
            .with_ubst(10.0)
            .with_threads(1),
    )
    .unwrap();
    assert_eq!(s.n_failed, 0, "{:?}", s.failures);
    assert!(s.max_settle.is_some_and(|t| t < 10.0));
}

#[test]
fn an_arm_sweep_runs_every_state_of_the_plant() {
    let ctrl = polyakov_ctrl();
    let arm = plant("kind = \"two_link_arm\"").build().unwrap();
    // Two states of the arm (4 values each).
    let x0s = [0.0, 0.0, 0.5, 0.0, -1.0, 1.0, 0.0, -0.5];
    // (Sampled sweeps of several chains: tests/it/multi_chain.rs.)
    {
        let (mode, eps) = (SimMode::Continuous, 1e-6);
        let s = sweep_plant(
            ctrl.as_ref(),
            &arm,
            &BuiltReference::None,
            &BuiltinDisturbance::Zero,
            &x0s,
            &SimOptions::new(0.0, 11.0),
            &mode,
            crate::sweep::SweepSettings {
                eps,
                ubst: Some(10.0),
                threads: Some(1),
                progress: None,
            },
        )
        .unwrap();
        assert_eq!(s.n_failed, 0, "{:?}", s.failures);
        assert_eq!(s.settle.len(), 2);
        assert!(s.max_settle.is_some_and(|t| t < 10.0), "{:?}", s.max_settle);
        assert_eq!(s.argmax.as_ref().map(Vec::len), Some(4));
    }
    // Three values are not a whole number of arm states.
    let bad = sweep_plant(
        ctrl.as_ref(),
        &arm,
        &BuiltReference::None,
        &BuiltinDisturbance::Zero,
        &[0.0; 6],
        &SimOptions::new(0.0, 1.0),
        &SimMode::Continuous,
        crate::sweep::SweepSettings {
            eps: 1e-6,
            ubst: None,
            threads: Some(1),
            progress: None,
        },
    );
    assert!(bad.is_err_and(|m| m.contains("plant states of 4 values")));
}

#[test]
fn a_plant_model_at_one_point_closes_the_chain() {
    // dynamics(x, feedback(x, v)) has the chain's top derivative v, for one
    // chain (in chain coordinates z = Z x: z_n' = v) and several (y_j'' = v_j).
    let motor = plant("kind = \"dc_motor\"").build().unwrap();
    let x = [0.3, -1.0, 0.2];
    let u = motor.feedback(0.0, &x, &[2.5]).unwrap();
    let xd = motor.dynamics(0.0, &x, &u, 0.0).unwrap();
    // z = T x is linear: z' = T x', so z_3' is to_chain of x' (up to T's rounding).
    let zd = motor.to_chain(0.0, &xd).unwrap();
    assert!((zd[2] - 2.5).abs() < 1e-9, "{zd:?}");
    let arm = plant("kind = \"two_link_arm\"").build().unwrap();
    let x = [0.4, -0.7, 1.1, 0.3];
    let u = arm.feedback(0.0, &x, &[2.0, -3.0]).unwrap();
    let xd = arm.dynamics(0.0, &x, &u, 0.5).unwrap();
    assert_eq!(arm.to_chain(0.0, &x).unwrap(), x.to_vec());
    assert_eq!((xd[0], xd[2]), (x[1], x[3]));
    assert!(
        (xd[1] - 2.5).abs() < 1e-12 && (xd[3] + 2.5).abs() < 1e-12,
        "{xd:?}"
    );
    // z_1 = s x_1 for the motor (its angle is a flat output).
    let s = motor.reference_scale(3).unwrap();
    let z = motor.to_chain(0.0, &[1.0, 0.0, 0.0]).unwrap();
    assert!(
        (z[0] - s).abs() <= 1e-12 * s.abs() && s != 1.0,
        "{s} vs {z:?}"
    );
    assert!(matches!(
        arm.feedback(0.0, &x, &[1.0]),
        Err(PlantRunError::Plant(PlantError::DimensionMismatch {
            what: "v",
            ..
        }))
    ));
}
