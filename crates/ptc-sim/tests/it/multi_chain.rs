//! Several chains on any plant: the arm written as a multivariable normal
//! form `(f, G)` against the native arm, the named stops of a singular or
//! ill-conditioned decoupling matrix, and sweeps of several chains.

use nalgebra::{Matrix2, Vector2, Vector4};
use ptc_core::{LinearLaw, PredefinedTimeController, TimeBaseGenerator};
use ptc_sim::closed_loop::{SampledOptions, SimOptions};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::plant::{
    simulate_arm, simulate_multi, sweep_multi, MultiNormalForm, MultiNormalFormPlant, PlantError,
    PlantFault, PlantRunError, Sine, TwoLinkArm,
};

fn opts(t_end: f64) -> SimOptions {
    SimOptions {
        rtol: 1e-10,
        atol: 1e-12,
        settle_eps: vec![1e-6, 1e-3],
        grid_dt: Some(0.01),
        ..SimOptions::new(0.0, t_end)
    }
}

type Ctrl = PredefinedTimeController<f64, 2, LinearLaw<f64, 2>, LinearLaw<f64, 2>>;

fn ctrl() -> Ctrl {
    let gain = TimeBaseGenerator::new(2.0, 1.0, 1.0).unwrap();
    PredefinedTimeController::new(
        gain,
        LinearLaw::new([9.0, 18.0]).unwrap(),
        LinearLaw::new([4.0, 4.0]).unwrap(),
    )
    .unwrap()
}

/// The arm as `f = −M⁻¹(c + g)`, `G = M⁻¹` (an independent inverse: the
/// closed form of a 2×2 inverse, not the library's solve).
struct ArmModel(TwoLinkArm);

impl MultiNormalForm for ArmModel {
    fn chains(&self) -> usize {
        2
    }
    fn order(&self) -> usize {
        2
    }
    fn f_g(&self, _t: f64, x: &[f64], f: &mut [f64], g: &mut [f64]) -> Result<(), PlantFault> {
        let xs = Vector4::from_column_slice(x);
        let m = self.0.inertia_matrix(xs.z);
        let det = m.m11 * m.m22 - m.m12 * m.m21;
        let inv = Matrix2::new(m.m22, -m.m12, -m.m21, m.m11) / det;
        let fv = -(inv * self.0.bias(&xs));
        f.copy_from_slice(fv.as_slice());
        g.copy_from_slice(&[inv.m11, inv.m12, inv.m21, inv.m22]);
        Ok(())
    }
    fn g_min(&self) -> f64 {
        0.01
    }
}

/// A constant decoupling matrix `G` and `f = 0`, with `g_min`.
struct Constant(Matrix2<f64>, f64);

impl MultiNormalForm for Constant {
    fn chains(&self) -> usize {
        2
    }
    fn order(&self) -> usize {
        2
    }
    fn f_g(&self, _t: f64, _x: &[f64], f: &mut [f64], g: &mut [f64]) -> Result<(), PlantFault> {
        f.fill(0.0);
        g.copy_from_slice(&[self.0.m11, self.0.m12, self.0.m21, self.0.m22]);
        Ok(())
    }
    fn g_min(&self) -> f64 {
        self.1
    }
}

const R1: Sine = Sine {
    amplitude: 0.5,
    omega: 1.0,
    phase: 0.0,
};
const R2: Sine = Sine {
    amplitude: 0.3,
    omega: 2.0,
    phase: 0.5,
};

#[test]
fn the_arm_as_a_normal_form_runs_as_the_native_arm() {
    let arm = TwoLinkArm::example();
    let model = ArmModel(arm);
    let plant = MultiNormalFormPlant::new(&model);
    let c = ctrl();
    let x0 = Vector4::new(-0.5, 0.0, 1.0, 0.0);
    for sampling in [None, Some(SampledOptions::new(1e-3))] {
        let native = simulate_arm(
            &arm,
            [&c, &c],
            [Some(&R1), Some(&R2)],
            &BuiltinDisturbance::Zero,
            x0,
            &opts(4.0),
            sampling.as_ref(),
        )
        .unwrap()
        .trajectory;
        let user = simulate_multi(
            &plant,
            &[&c, &c],
            &[Some(&R1), Some(&R2)],
            &BuiltinDisturbance::Zero,
            x0.as_slice(),
            &opts(4.0),
            sampling.as_ref(),
        )
        .unwrap()
        .trajectory;
        assert_eq!(user.len(), native.t.len());
        // The same chains in continuous mode; in sampled mode the two forms
        // of q'' (M⁻¹(τ − c − g) and f + G τ) differ by rounding, which the
        // integrator (rtol 1e-10) propagates over 4 s of a stable loop.
        let (dx, du) = (0..user.len()).fold((0.0f64, 0.0f64), |(dx, du), k| {
            let x = Vector4::from_column_slice(&user.x[4 * k..4 * k + 4]);
            let u = Vector2::from_column_slice(&user.u[2 * k..2 * k + 2]);
            let tau = native.tau[k];
            (
                dx.max((x - native.x[k]).amax()),
                du.max((u - tau).amax() / (1.0 + tau.amax())),
            )
        });
        println!(
            "arm as (f, G), sampled = {}: max |dx| = {dx:e}, max |du|/(1 + |u|) = {du:e}",
            sampling.is_some()
        );
        let tol_x = if sampling.is_some() { 1e-8 } else { 0.0 };
        assert!(dx <= tol_x, "dx = {dx:e}");
        assert!(du < 1e-10, "du = {du:e}");
    }
}

#[test]
fn a_singular_or_ill_conditioned_decoupling_matrix_is_a_named_stop() {
    let c = ctrl();
    let none: [Option<&Sine>; 2] = [None, None];
    let cases = [
        // Singular: κ₁ = ∞.
        (
            Constant(Matrix2::new(1.0, 1.0, 1.0, 1.0), 1e-3),
            f64::INFINITY,
        ),
        // κ₁(diag(1, 1e-13)) = 1e13 > 2⁴².
        (Constant(Matrix2::new(1.0, 0.0, 0.0, 1e-13), 1e-20), 1e13),
        // Well conditioned but 1/‖G⁻¹‖₁ = 1e-3 < g_min = 1e-2.
        (Constant(Matrix2::identity() * 1e-3, 1e-2), 1.0),
    ];
    for (model, condition) in cases {
        let plant = MultiNormalFormPlant::new(&model);
        for sampling in [None, Some(SampledOptions::new(1e-2))] {
            let r = simulate_multi(
                &plant,
                &[&c, &c],
                &none,
                &BuiltinDisturbance::Zero,
                &[1.0, 0.0, 0.0, 0.0],
                &opts(1.0),
                sampling.as_ref(),
            );
            match r {
                Err(PlantRunError::Plant(PlantError::IllConditionedDecoupling {
                    t,
                    condition: k,
                    ..
                })) => {
                    assert_eq!(t, 0.0);
                    assert!(
                        (k == condition) || ((k - condition).abs() < 1e-9 * condition),
                        "{k} vs {condition}"
                    );
                }
                other => panic!("{other:?}"),
            }
        }
    }
    // The constant decoupling of a well-conditioned G runs: u = G⁻¹ v.
    let model = Constant(Matrix2::new(2.0, 1.0, 0.0, 1.0), 0.1);
    let r = simulate_multi(
        &MultiNormalFormPlant::new(&model),
        &[&c, &c],
        &none,
        &BuiltinDisturbance::Zero,
        &[1.0, 0.0, -1.0, 0.0],
        &opts(3.0),
        None,
    )
    .unwrap();
    let tr = &r.trajectory;
    for k in (0..tr.len()).step_by(29) {
        let (u1, u2) = (tr.u[2 * k], tr.u[2 * k + 1]);
        assert!((2.0 * u1 + u2 - tr.v[2 * k]).abs() <= 1e-12 * (1.0 + tr.v[2 * k].abs()));
        assert!((u2 - tr.v[2 * k + 1]).abs() <= 1e-12 * (1.0 + tr.v[2 * k + 1].abs()));
    }
    assert!(r.settle_at[0].is_some_and(|t| t <= 2.0 + 1e-9));
}

#[test]
fn a_sweep_of_several_chains_settles_as_the_single_runs() {
    let arm = TwoLinkArm::example();
    let c = ctrl();
    let refs = [Some(&R1), Some(&R2)];
    let x0s = [
        Vector4::new(-0.5, 0.0, 1.0, 0.0),
        Vector4::new(0.2, 1.0, -0.4, 0.5),
        Vector4::new(1.0, -2.0, 0.0, 0.0),
    ];
    // Sampled at h = 1e-3 the loop holds the error near 1e-3 (the sample
    // period's floor), so it settles at 1e-2.
    for (sampling, eps) in [(None, 1e-3), (Some(SampledOptions::new(1e-3)), 1e-2)] {
        let o = SimOptions {
            settle_eps: vec![eps],
            ..opts(4.0)
        };
        let s = sweep_multi::<_, _, _, 2, 4>(
            &arm,
            &[&c, &c],
            &refs,
            &BuiltinDisturbance::Zero,
            &x0s,
            &o,
            sampling.as_ref(),
            ptc_sim::sweep::SweepSettings {
                eps,
                ubst: Some(2.0),
                threads: Some(1),
                progress: None,
            },
        )
        .unwrap();
        assert_eq!(s.n_failed, 0, "{:?}", s.failures);
        for (x0, got) in x0s.iter().zip(&s.settle) {
            let one = simulate_multi(
                &arm,
                &[&c, &c],
                &refs,
                &BuiltinDisturbance::Zero,
                x0.as_slice(),
                &o,
                sampling.as_ref(),
            )
            .unwrap();
            let want = one.settling_time(&o, eps);
            println!(
                "x0 = {x0:?}, sampled = {}: settled at {want:?}",
                sampling.is_some()
            );
            assert!(want.is_some_and(|t| t < 2.0), "{want:?}");
            // The sweep records nothing, but the several-chain run keeps its
            // grid (continuous) or samples (sampled): the same settling time.
            assert_eq!(*got, want);
        }
        assert!(s.slack.is_some_and(|v| v > 0.0));
    }
}
