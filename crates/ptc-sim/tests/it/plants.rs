//! The plant layer: the three worked examples' predefined-time claims, the
//! chain through the plant path against the chain itself, the sampled loop
//! on a plant, and the named errors.

use nalgebra::{SVector, Vector2, Vector3, Vector4};
use ptc_core::{examples, LinearLaw, PredefinedTimeController, TimeBaseGenerator};
use ptc_sim::closed_loop::{simulate, SampledOptions, SimOptions};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::plant::{
    simulate_arm, simulate_plant, simulate_plant_sampled, Chain, DcMotor, NormalFormPlant,
    Pendulum, PlantError, PlantRunError, Polynomial, Sine, TwoLinkArm,
};

fn opts(t_end: f64) -> SimOptions {
    SimOptions {
        rtol: 1e-10,
        atol: 1e-12,
        settle_eps: vec![1e-6],
        grid_dt: Some(0.01),
        ..SimOptions::new(0.0, t_end)
    }
}

/// Ex:Basin1's law and post-law with `Tc = 10` (η is the law's, so the
/// claim holds for any `Tc`).
fn basin_tc10() -> examples::BasinExample<f64> {
    let eta = 1.0 - (-15.0f64).exp();
    let gain = TimeBaseGenerator::new(10.0, 1.0, eta).unwrap();
    let law = examples::basin_law(examples::T_BBF / 15.0).unwrap();
    PredefinedTimeController::new(gain, law, examples::linear_post_law().unwrap()).unwrap()
}

#[test]
fn dc_motor_reaches_the_set_point_before_tc() {
    let motor = DcMotor::example().plant().unwrap();
    let target = Polynomial {
        coeffs: vec![1.0],
        t0: 0.0,
    };
    let x0 = Vector3::zeros();
    for (name, r) in [
        (
            "linear",
            simulate_plant(
                &examples::linear::<f64>().unwrap(),
                &motor,
                Some(&target),
                &BuiltinDisturbance::Zero,
                x0,
                &opts(12.0),
            ),
        ),
        (
            "basin",
            simulate_plant(
                &basin_tc10(),
                &motor,
                Some(&target),
                &BuiltinDisturbance::Zero,
                x0,
                &opts(12.0),
            ),
        ),
    ] {
        let r = r.unwrap();
        let grid = r.grid.as_ref().unwrap();
        let settled = grid.settled_after(1e-6).unwrap();
        println!(
            "dc motor {name}: settled (|x - x_r| <= 1e-6) at {settled}, max|u| = {} V, rhs = {}",
            r.max_abs_u, r.sim.stats.ode.rhs_evals
        );
        // The linear law is asymptotic in τ with η = 1: it arrives at Tc
        // itself; Basin's η < 1 arrives before. Both are within 1e-3 of the
        // set-point (angle, speed and current) before 0.99 Tc.
        assert!(settled <= 10.0 + 1e-9, "{name}: {settled}");
        assert!(grid.settled_after(1e-3).unwrap() < 9.9, "{name}");
        // The angle is at 1 rad, at rest, with no current, and u = 0 there.
        let xe = r.x_end;
        assert!((xe - Vector3::new(1.0, 0.0, 0.0)).amax() < 1e-6, "{xe}");
        assert!(r.max_abs_u.is_finite());
        // The recorded states obey the plant: θ' = ω along the grid
        // (central differences of θ against ω, O(dt²) ≈ 1e-4 · |θ'''|).
        for k in 1..grid.len() - 1 {
            let dth = (grid.x[k + 1].x - grid.x[k - 1].x) / 0.02;
            assert!(
                (dth - grid.x[k].y).abs() < 2e-3 * (1.0 + grid.x[k].y.abs()),
                "k = {k}"
            );
        }
    }
}

#[test]
fn pendulum_settles_against_a_disturbance_torque_with_sliding() {
    let pend = NormalFormPlant::new(Pendulum::example().validate().unwrap());
    // π = δ/(m l²) = 4 δ: |δ| <= 0.2 N·m keeps |π| <= 0.8 < L = 1.
    let dist = BuiltinDisturbance::Sine {
        amplitude: 0.2,
        period: 5.0,
        phase: 0.0,
    };
    let target = Polynomial {
        coeffs: vec![std::f64::consts::FRAC_PI_4],
        t0: 0.0,
    };
    let ctrl = examples::polyakov::<f64>().unwrap();
    let r = simulate_plant(
        &ctrl,
        &pend,
        Some(&target),
        &dist,
        Vector2::zeros(),
        &opts(15.0),
    )
    .unwrap();
    assert!(
        r.sim.notes.iter().any(|n| n.contains("sliding")),
        "{:?}",
        r.sim.notes
    );
    let settled = r.grid.as_ref().unwrap().settled_after(1e-6).unwrap();
    println!(
        "pendulum: settled at {settled}, max|u| = {} N·m, notes {:?}",
        r.max_abs_u, r.sim.notes
    );
    assert!(settled < 10.0);
    // Held at π/4 against gravity and δ: u = m g₀ l sin θ* − δ at rest.
    let last = r.steps.len() - 1;
    let (t, u) = (r.steps.t[last], r.steps.u[last]);
    let d = 0.2 * (2.0 * std::f64::consts::PI * t / 5.0).sin();
    let hold = 9.80665 * 0.5 * std::f64::consts::FRAC_PI_4.sin() - d;
    assert!((u - hold).abs() < 1e-4, "u = {u}, expected {hold}");
}

#[test]
fn two_link_arm_tracks_before_tc_in_both_modes() {
    let arm = TwoLinkArm::example();
    let gain = TimeBaseGenerator::new(2.0, 1.0, 1.0).unwrap();
    // Roots −3, −6 of s² + 9 s + 18 (Lemma 2 needs roots left of −α(n−1)).
    let ctrl = PredefinedTimeController::new(
        gain,
        LinearLaw::new([9.0, 18.0]).unwrap(),
        LinearLaw::new([4.0, 4.0]).unwrap(),
    )
    .unwrap();
    let r1 = Sine {
        amplitude: 0.5,
        omega: 1.0,
        phase: 0.0,
    };
    let r2 = Sine {
        amplitude: 0.3,
        omega: 2.0,
        phase: 0.5,
    };
    let x0 = Vector4::new(-0.5, 0.0, 1.0, 0.0);
    let r = simulate_arm(
        &arm,
        [&ctrl, &ctrl],
        [Some(&r1), Some(&r2)],
        &BuiltinDisturbance::Zero,
        x0,
        &opts(4.0),
        None,
    )
    .unwrap();
    let tr = &r.trajectory;
    let settled = tr.settled_after(1e-6).unwrap();
    println!(
        "arm continuous: settled at {settled}, max|tau| = {:?}",
        tr.max_abs_tau()
    );
    // A linear w_L0 with η = 1 arrives at Tc itself (and within 1e-3 well before).
    assert!(settled <= 2.0 + 1e-9);
    assert!(tr.settled_after(1e-3).unwrap() < 1.98);
    // The torques are the arm's: its forward dynamics give back q'' = v.
    for k in (0..tr.len()).step_by(37) {
        let a = arm.accelerations(tr.t[k], &tr.x[k], &tr.tau[k]).unwrap();
        assert!((a - tr.v[k]).amax() < 1e-9 * (1.0 + tr.v[k].amax()));
    }
    let s = simulate_arm(
        &arm,
        [&ctrl, &ctrl],
        [Some(&r1), Some(&r2)],
        &BuiltinDisturbance::Zero,
        x0,
        &opts(4.0),
        Some(&SampledOptions::new(1e-3)),
    )
    .unwrap();
    let err_end = s.trajectory.error.last().unwrap().amax();
    println!(
        "arm sampled: |e(4)| = {err_end:e}, max|tau| = {:?}",
        s.trajectory.max_abs_tau()
    );
    assert!(err_end < 1e-3);
}

impl ArmLen for ptc_sim::plant::ArmTrajectory {
    fn len(&self) -> usize {
        self.t.len()
    }
}
trait ArmLen {
    fn len(&self) -> usize;
}

#[test]
fn the_chain_through_the_plant_path_is_the_chain() {
    let ctrl = examples::linear::<f64>().unwrap();
    let x0 = SVector::<f64, 3>::new(50.0, 50.0, 50.0);
    let o = SimOptions {
        settle_eps: vec![1e-6],
        ..SimOptions::new(0.0, 12.0)
    };
    let a = simulate(&ctrl, &BuiltinDisturbance::Zero, x0, &o).unwrap();
    let b = simulate_plant::<_, _, Polynomial, _, 3>(
        &ctrl,
        &Chain,
        None,
        &BuiltinDisturbance::Zero,
        x0,
        &o,
    )
    .unwrap();
    assert_eq!(a.steps.x, b.steps.x);
    assert_eq!(a.steps.u, b.steps.u);
    assert_eq!(a.settling, b.sim.settling);
}

#[test]
fn sampled_motor_with_noise_and_saturation() {
    let motor = DcMotor::example().plant().unwrap();
    let target = Polynomial {
        coeffs: vec![1.0],
        t0: 0.0,
    };
    let ctrl = examples::linear::<f64>().unwrap();
    let run = |s: &SampledOptions| {
        simulate_plant_sampled(
            &ctrl,
            &motor,
            Some(&target),
            &BuiltinDisturbance::Zero,
            Vector3::zeros(),
            &SimOptions::new(0.0, 12.0),
            s,
        )
        .unwrap()
    };
    // Noise-free, h = 1 ms: at the set-point by Tc (the sampled floor ~1e-4).
    let clean = run(&SampledOptions::new(1e-3));
    let err = clean.steps.error.last().unwrap().amax();
    println!(
        "sampled motor: |x - x_r| at 12 = {err:e}, max|u| = {}",
        clean.max_abs_u
    );
    assert!(err < 1e-3);
    // The noise reaches u through κⁿ near Tc: the saturation at the plant's
    // input clips it, and the loop stays bounded.
    let mut s = SampledOptions::new(1e-3);
    s.u_sat = Some(20.0);
    s.noise = Some((1e-6, 3));
    let noisy = run(&s);
    assert!(noisy.max_abs_u <= 20.0);
    assert!(noisy.sim.notes.iter().any(|n| n.contains("saturated")));
    assert!(noisy.steps.x.iter().all(|x| x.amax() < 10.0));
}

#[test]
fn bad_input_gets_named_errors() {
    // A reference on a linear plant whose x1 is not flat.
    let (a, b) = DcMotor::example().matrices();
    let swap = nalgebra::Matrix3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0);
    let p = ptc_sim::plant::Linear::new(swap * a * swap, swap * b).unwrap();
    let target = Polynomial {
        coeffs: vec![1.0],
        t0: 0.0,
    };
    let ctrl = examples::linear::<f64>().unwrap();
    let r = simulate_plant(
        &ctrl,
        &p,
        Some(&target),
        &BuiltinDisturbance::Zero,
        Vector3::zeros(),
        &opts(1.0),
    );
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::ReferenceOutput))
    ));
    // A non-finite reference.
    let inf = Polynomial {
        coeffs: vec![f64::INFINITY],
        t0: 0.0,
    };
    let r = simulate_plant(
        &ctrl,
        &Chain,
        Some(&inf),
        &BuiltinDisturbance::Zero,
        Vector3::zeros(),
        &opts(1.0),
    );
    assert!(matches!(
        r,
        Err(PlantRunError::Plant(PlantError::NonFiniteReference { .. }))
    ));
}
