//! The plant layer: the three worked examples' predefined-time claims, the
//! chain through the plant path against the chain itself, the sampled loop
//! on a plant, and the named errors.

use nalgebra::{SVector, Vector2, Vector3, Vector4};
use ptc_core::{examples, LinearLaw, PredefinedTimeController, TimeBaseGenerator};
use ptc_sim::closed_loop::{simulate, SampledOptions, SimOptions};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::plant::{
    simulate_arm, simulate_plant, simulate_plant_sampled, Chain, DcMotor, NormalFormPlant,
    Pendulum, Plant, PlantError, PlantFault, PlantRunError, Polynomial, Sine, TwoLinkArm,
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

/// A linear plant with its closed loop in chain coordinates computed the
/// general way, the plant's own dynamics pushed through `T` under the
/// feedback: `z' = T (A x + b (U(x, v) + δ))` at `x = T⁻¹ z`. It does not
/// declare [`Plant::closed_loop_is_chain`], so every run takes the general
/// path (the plant evaluated per right-hand side).
struct PushedThrough<const N: usize>(ptc_sim::plant::Linear<N>);

impl<const N: usize> Plant<N> for PushedThrough<N> {
    fn dynamics(
        &self,
        t: f64,
        x: &SVector<f64, N>,
        u: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        self.0.dynamics(t, x, u, delta)
    }
    fn to_chain(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.to_chain(t, x)
    }
    fn to_plant(&self, t: f64, z: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.to_plant(t, z)
    }
    fn feedback(&self, t: f64, x: &SVector<f64, N>, v: f64) -> Result<f64, PlantFault> {
        self.0.feedback(t, x, v)
    }
    fn chain_input(&self, t: f64, x: &SVector<f64, N>, u: f64) -> Result<f64, PlantFault> {
        self.0.chain_input(t, x, u)
    }
    fn chain_disturbance(
        &self,
        t: f64,
        x: &SVector<f64, N>,
        delta: f64,
    ) -> Result<f64, PlantFault> {
        self.0.chain_disturbance(t, x, delta)
    }
    fn chain_rhs(
        &self,
        t: f64,
        z: &SVector<f64, N>,
        v: f64,
        delta: f64,
    ) -> Result<SVector<f64, N>, PlantFault> {
        let x = self.0.to_plant(t, z);
        let u = self.0.feedback(t, &x, v)?;
        Ok(self.0.core().transform() * self.0.dynamics(t, &x, u, delta)?)
    }
    fn reference_scale(&self) -> Result<f64, PlantError> {
        self.0.reference_scale()
    }
}

/// The worked 2×2 of docs/method.md §9.2 (`x1' = x1 + 2 x2 + u`,
/// `x2' = 3 x1 + 4 x2`), not in chain form.
fn linear_2x2() -> ptc_sim::plant::Linear<2> {
    let a = nalgebra::Matrix2::new(1.0, 2.0, 3.0, 4.0);
    ptc_sim::plant::Linear::new(a, Vector2::new(1.0, 0.0)).unwrap()
}

#[test]
fn linear_regulation_runs_the_chain_itself() {
    // The DC motor under Ex:Linear from x0 against the chain from z0 = T x0:
    // the same run, to the last bit, in the controller's coordinates.
    let motor = DcMotor::example().plant().unwrap();
    let ctrl = examples::linear::<f64>().unwrap();
    let x0 = motor.to_plant(0.0, &Vector3::new(50.0, 50.0, 50.0));
    let o = opts(12.0);
    let none = None::<&Polynomial>;
    let p = simulate_plant(&ctrl, &motor, none, &BuiltinDisturbance::Zero, x0, &o).unwrap();
    let z0 = motor.to_chain(0.0, &x0);
    let chain = simulate(&ctrl, &BuiltinDisturbance::Zero, z0, &o).unwrap();
    assert_eq!(p.sim.steps.x, chain.steps.x);
    assert_eq!(p.sim.steps.u, chain.steps.u);
    assert_eq!(p.sim.settling, chain.settling);
    assert_eq!(p.sim.stats.ode.rhs_evals, chain.stats.ode.rhs_evals);
    // The plant's terms are formed from it: x = T⁻¹ z, u = v − k·z.
    let k = motor.core().feedback_gain();
    for ((x, z), (u, v)) in p
        .steps
        .x
        .iter()
        .zip(&chain.steps.x)
        .zip(p.steps.u.iter().zip(&chain.steps.u))
    {
        assert_eq!(*x, motor.to_plant(0.0, z));
        assert_eq!(*u, v - k.dot(&motor.to_chain(0.0, x)));
    }

    // The sign law on a 2×2 plant under a disturbance: sliding (Filippov)
    // through the plant is the chain's sliding, π = δ.
    let plant = linear_2x2();
    let pol = examples::polyakov::<f64>().unwrap();
    let dist = BuiltinDisturbance::Sine {
        amplitude: examples::POLYAKOV_L,
        period: 5.0,
        phase: 0.0,
    };
    let x0 = Vector2::new(0.5, -1.0);
    let p = simulate_plant(&pol, &plant, none, &dist, x0, &opts(15.0)).unwrap();
    let chain = simulate(&pol, &dist, plant.to_chain(0.0, &x0), &opts(15.0)).unwrap();
    assert!(
        p.sim.notes.iter().any(|n| n.contains("sliding")),
        "{:?}",
        p.sim.notes
    );
    assert_eq!(p.sim.notes, chain.notes);
    assert_eq!(p.sim.steps.x, chain.steps.x);
    assert_eq!(p.sim.steps.u, chain.steps.u);
    assert_eq!(p.sim.settling, chain.settling);
}

#[test]
fn linear_shortcut_matches_the_pushed_through_plant() {
    // Both paths apply to every continuous run of a linear plant: the
    // shortcut (the chain's shift; for regulation the chain's own run) and
    // the general one (T A x + T b (v − k·z + δ) per evaluation). They
    // differ in rounding (~1e-16 ‖T‖ ‖z‖ per evaluation), so the step sizes
    // chosen differ and the runs agree to the integrators' global error, not
    // bit for bit: rtol = 1e-10 on states of order 1-50 over 1e3-1e4 steps
    // leaves each within ~1e-8 of the exact solution (measured: 1e-11 for
    // the linear law, 1.3e-8 for Basin), hence 1e-7 on the grid.
    let motor = DcMotor::example().plant().unwrap();
    let general = PushedThrough(motor.clone());
    let target = Polynomial {
        coeffs: vec![1.0],
        t0: 0.0,
    };
    for (name, law, reference) in [
        ("linear, set-point", 0, Some(&target)),
        ("basin, set-point", 1, Some(&target)),
        ("linear, regulation", 0, None),
    ] {
        let x0 = match reference {
            Some(_) => Vector3::zeros(),
            None => Vector3::new(1.0, -2.0, 0.5),
        };
        let run = |p: &dyn Plant<3>| {
            let z = BuiltinDisturbance::Zero;
            let r = if law == 0 {
                simulate_plant(
                    &examples::linear::<f64>().unwrap(),
                    p,
                    reference,
                    &z,
                    x0,
                    &opts(12.0),
                )
            } else {
                simulate_plant(&basin_tc10(), p, reference, &z, x0, &opts(12.0))
            };
            r.unwrap()
        };
        let (a, b) = (run(&motor), run(&general));
        let (ga, gb) = (a.grid.as_ref().unwrap(), b.grid.as_ref().unwrap());
        assert_eq!(ga.t, gb.t);
        // The settling (on the 0.01 grid) is the same grid point.
        for eps in [1e-3, 1e-6] {
            assert_eq!(ga.settled_after(eps), gb.settled_after(eps), "{name} {eps}");
        }
        let dx =
            ga.x.iter()
                .zip(&gb.x)
                .fold(0.0f64, |m, (p, q)| m.max((p - q).amax()));
        // max |u| on the grid; over the integrator's steps it is set by a
        // spike in the last ~1e-13 s before Tc, where κⁿ (~1e39) multiplies
        // a state at rounding level: rounding, not the loop.
        let (ua, ub) = (ga.max_abs_u(), gb.max_abs_u());
        println!(
            "{name}: max|dx| on the grid {dx:e}, grid max|u| {ua} vs {ub}, steps {} vs {} (rhs {} vs {})",
            a.max_abs_u, b.max_abs_u, a.sim.stats.ode.rhs_evals, b.sim.stats.ode.rhs_evals
        );
        assert!(dx < 1e-7, "{name}: {dx:e}");
        assert!((ua - ub).abs() < 1e-6 * ua, "{name}: {ua} vs {ub}");
    }
}
