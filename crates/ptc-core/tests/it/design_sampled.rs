//! The sampling-aware design (docs/method.md §7.10) against independently
//! computed values: closed forms of the sampled loop's spectral radius
//! (`n = 1, 2`), polynomials built from known roots, explicit matrix powers,
//! and the paper examples.

use nalgebra::{SMatrix, SVector};
use proptest::prelude::*;
use ptc_core::design::sampled::{
    char_poly, contraction, cover_initial, critical_period_linear, critical_period_probed, design,
    is_schur, kappa_cap, linear_loop_is_stable, loop_matrix, probe_loop, zoh_step, SampledSpec,
};
use ptc_core::{examples, Controller, Error};

/// `ρ` of `z² − tr z + det` in closed form.
fn rho2(tr: f64, det: f64) -> f64 {
    let disc = tr * tr - 4.0 * det;
    if disc >= 0.0 {
        let s = disc.sqrt();
        ((tr + s) / 2.0).abs().max(((tr - s) / 2.0).abs())
    } else {
        det.sqrt()
    }
}

/// Double integrator with PD, `υ = −k1 y1 − k2 y2`: `M(Δ)` has
/// `tr = 2 − k2 Δ − k1 Δ²/2`, `det = 1 − k2 Δ + k1 Δ²/2` (by hand from
/// `Φ = [[1, Δ], [0, 1]]`, `Γ = (Δ²/2, Δ)`).
fn pd_tr_det(k1: f64, k2: f64, d: f64) -> (f64, f64) {
    (
        2.0 - k2 * d - k1 * d * d / 2.0,
        1.0 - k2 * d + k1 * d * d / 2.0,
    )
}

/// Jury's conditions on that pair give `Δ* = min(2 k2/k1, 2/k2, r)`, `r` the
/// smaller root of `k1 Δ²/2 − k2 Δ + 2` when real (`det > −1` fails past it).
fn pd_delta_star(k1: f64, k2: f64) -> f64 {
    let mut d = (2.0 * k2 / k1).min(2.0 / k2);
    let disc = k2 * k2 - 4.0 * k1;
    if disc >= 0.0 {
        d = d.min((k2 - disc.sqrt()) / k1);
    }
    d
}

#[test]
fn zoh_step_matches_the_matrix_exponential_series() {
    // n = 3, Δ = 0.3: Φ y + Γ v written out.
    let y = SVector::from([1.0, -2.0, 0.5]);
    let (v, d) = (4.0, 0.3);
    let want = [
        1.0 - 2.0 * d + 0.5 * d * d / 2.0 + v * d * d * d / 6.0,
        -2.0 + 0.5 * d + v * d * d / 2.0,
        0.5 + v * d,
    ];
    let got = zoh_step(&y, v, d);
    for i in 0..3 {
        assert!((got[i] - want[i]).abs() < 1e-15, "{got:?}");
    }
}

#[test]
fn pd_loop_matrix_trace_and_determinant() {
    let (k1, k2, d) = (3.0, 2.5, 0.4);
    let m = loop_matrix(&SVector::from([-k1, -k2]), d);
    let (tr, det) = pd_tr_det(k1, k2, d);
    assert!((m.trace() - tr).abs() < 1e-14);
    assert!((m.determinant() - det).abs() < 1e-14);
    let p = char_poly(&m);
    assert!(
        (p[0] + tr).abs() < 1e-14 && (p[1] - det).abs() < 1e-14,
        "{p:?}"
    );
}

#[test]
fn first_order_critical_period_is_two_over_k() {
    for k in [0.01, 1.0, 7.0, 1e4] {
        let d = critical_period_linear(&SVector::from([-k])).unwrap();
        assert!((d - 2.0 / k).abs() <= 1e-10 * (2.0 / k), "k = {k}: {d}");
    }
}

#[test]
fn pd_critical_period_matches_jury_closed_form() {
    // Complex and real frozen roots; k2² < 4 k1 and k2² >= 4 k1.
    for (k1, k2) in [
        (1.0, 3.0),
        (4.0, 1.0),
        (2.0, 2.0),
        (100.0, 20.0),
        (0.5, 5.0),
    ] {
        let d = critical_period_linear(&SVector::from([-k1, -k2])).unwrap();
        let want = pd_delta_star(k1, k2);
        assert!(
            (d - want).abs() <= 1e-9 * want,
            "({k1}, {k2}): {d} vs {want}"
        );
    }
}

#[test]
fn ex_linear_frozen_loop_critical_period_by_matrix_powers() {
    // Ex:Linear's frozen loop μ³ + 18μ² + 114.75μ + 257.25 (method §2.4):
    // g = (−257.25, −114.75, −18). Independent check: ‖M^2000‖ decays just
    // below Δ* and grows just above it.
    let g = SVector::from([-257.25, -114.75, -18.0]);
    let d = critical_period_linear(&g).unwrap();
    let pow = |delta: f64| {
        let m = loop_matrix(&g, delta);
        let mut p = SMatrix::<f64, 3, 3>::identity();
        for _ in 0..2000 {
            p = m * p;
        }
        p.norm()
    };
    assert!(pow(0.99 * d) < 1e-2, "{}", pow(0.99 * d));
    assert!(pow(1.01 * d) > 1e2, "{}", pow(1.01 * d));
}

#[test]
fn unstable_or_invalid_gains_are_rejected() {
    assert!(matches!(
        critical_period_linear(&SVector::from([1.0, -1.0])),
        Err(Error::NotHurwitz { name: "g" })
    ));
    assert!(matches!(
        critical_period_linear(&SVector::from([f64::NAN, -1.0])),
        Err(Error::NonFinite { name: "g" })
    ));
    assert!(matches!(
        kappa_cap(0.5, 1e-3, 1.0),
        Err(Error::OutOfRange { name: "safety", .. })
    ));
    assert!(matches!(
        kappa_cap(0.5, 0.0, 0.5),
        Err(Error::NotPositive { name: "h" })
    ));
    // c Δ*/h = 1e-2 · 1e-300 / 1e10 underflows: no valid kappa_max; at
    // MIN_POSITIVE exactly (Δ* = MIN_POSITIVE, c/h = 0.5/0.5) it is kept;
    // c Δ*/h = 0.5/5e-324 overflows to MAX.
    assert!(matches!(
        kappa_cap(1e-300, 1e10, 1e-2),
        Err(Error::OutOfRange { name: "h", .. })
    ));
    assert_eq!(
        kappa_cap(f64::MIN_POSITIVE, 0.5, 0.5).unwrap(),
        f64::MIN_POSITIVE
    );
    assert_eq!(kappa_cap(1.0, 5e-324, 0.5).unwrap(), f64::MAX);
    let ctrl = examples::linear::<f64>().unwrap();
    let mut spec = SampledSpec::new(1e-3);
    spec.ball = -1.0;
    assert!(matches!(
        design(&ctrl, &spec),
        Err(Error::NotPositive { name: "ball" })
    ));
}

#[test]
fn contraction_bounds_every_power() {
    let m = loop_matrix(&SVector::from([-257.25, -114.75, -18.0]), 0.05);
    let c = contraction(&m).unwrap();
    let norm_inf = |a: &SMatrix<f64, 3, 3>| {
        (0..3)
            .map(|i| (0..3).map(|j| a[(i, j)].abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let mut p = SMatrix::<f64, 3, 3>::identity();
    for j in 0..(5 * c.samples_to_halve) {
        let bound = c.transient * 0.5f64.powi((j / c.samples_to_halve) as i32);
        assert!(norm_inf(&p) <= bound * (1.0 + 1e-12), "j = {j}");
        p = m * p;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Schur–Cohn agrees with the roots of a cubic built from them.
    #[test]
    fn schur_matches_known_roots(r in 0.05f64..1.6, re in -1.5f64..1.5, im in 0.0f64..1.5) {
        // (z − r)(z² − 2 re z + re² + im²)
        let (a, b) = (-2.0 * re, re * re + im * im);
        let p = [a - r, b - r * a, -r * b];
        let rho = r.max(b.sqrt());
        prop_assume!((rho - 1.0).abs() > 1e-6);
        prop_assert_eq!(is_schur(&p), rho < 1.0);
    }

    /// The PD loop's Schur test agrees with the closed-form ρ at any Δ.
    #[test]
    fn pd_schur_matches_closed_form_rho(k1 in 0.1f64..50.0, k2 in 0.1f64..20.0, d in 1e-3f64..3.0) {
        let (tr, det) = pd_tr_det(k1, k2, d);
        let rho = rho2(tr, det);
        prop_assume!((rho - 1.0).abs() > 1e-9);
        prop_assert_eq!(linear_loop_is_stable(&SVector::from([-k1, -k2]), d), rho < 1.0);
    }

    /// Below Δ* the PD loop is stable on a grid, just above it it is not.
    #[test]
    fn pd_critical_period_is_the_supremum(k1 in 0.1f64..50.0, k2 in 0.1f64..20.0) {
        let g = SVector::from([-k1, -k2]);
        let d = critical_period_linear(&g).unwrap();
        for j in 1..=20 {
            prop_assert!(linear_loop_is_stable(&g, d * j as f64 / 20.5));
        }
        prop_assert!(!linear_loop_is_stable(&g, d * (1.0 + 1e-6)));
    }
}

#[test]
fn paper_examples_designs() {
    // One period here (the probe searches are slow unoptimised); the
    // sampled runs at 1e-3 and 1e-4 are in ptc-sim's sampled_design tests.
    {
        let h = 1e-3;
        let mut spec = SampledSpec::new(h);
        spec.ball = 1e-2;
        // Ex:Linear: proved; Δ* of g = Q⁻ᵀ(f + ā) is the frozen loop's.
        let d = design(&examples::linear::<f64>().unwrap(), &spec).unwrap();
        let g = SVector::from([-257.25, -114.75, -18.0]);
        let ds = critical_period_linear(&g).unwrap();
        assert!(d.proved && d.capped);
        assert!((d.delta_star - ds).abs() <= 1e-9 * ds, "{d:?} vs {ds}");
        assert!((d.kappa_cap - 0.5 * ds / h).abs() <= 1e-9 * d.kappa_cap);
        assert!((d.t_cap - (10.0 - 1.0 / d.kappa_cap)).abs() < 1e-9);
        // the documented time_to_ball = t_K + samples_to_ball · h, and
        // within_window = (time_to_ball <= t0 + Tc), with samples > 0
        assert!(d.samples_to_ball > 0, "{d:?}");
        assert_eq!(d.time_to_ball, d.t_cap + d.samples_to_ball as f64 * h);
        assert_eq!(d.within_window, d.time_to_ball <= 10.0);
        assert_eq!(d.delta, d.kappa_cap * h);
        // Ex:Basin1: measured; the cap binds well below the bound 5.03e4.
        let d = design(&examples::basin::<f64>().unwrap(), &spec).unwrap();
        assert!(!d.proved && d.capped && d.within_window, "{d:?}");
        assert!(d.kappa_cap * h <= 0.5 * d.delta_star * (1.0 + 1e-12));
        assert!(d.samples_to_ball > 0, "{d:?}");
        assert_eq!(d.time_to_ball, d.t_cap + d.samples_to_ball as f64 * h);
        // Ex:Polyakov with its disturbance bound.
        spec.disturbance = 1.0;
        let d = design(&examples::polyakov::<f64>().unwrap(), &spec).unwrap();
        assert!(!d.proved && d.capped, "{d:?}");
    }
}

/// A period so long that `c Δ*/h` falls below the initial gain: the cap is
/// clamped up to `κ(t0) = η/(α Tc)` (`0.1` for Ex:Linear, `Tc = 10`,
/// `α = η = 1`), which the gain has from `t0` on, so `t_K = t0`; the base
/// loop at `κ(t0) h = 0.75 Δ*` is still stable, so the design stands.
#[test]
fn cap_below_the_initial_gain_is_raised_to_it() {
    let g = SVector::from([-257.25, -114.75, -18.0]);
    let ds = critical_period_linear(&g).unwrap();
    let kappa0 = 1.0 / (1.0 * 10.0);
    let h = 0.75 * ds / kappa0;
    let mut spec = SampledSpec::new(h);
    spec.ball = 1e-2;
    let d = design(&examples::linear::<f64>().unwrap(), &spec).unwrap();
    assert!(0.5 * ds / h < kappa0, "the raw cap must be below κ(t0)");
    assert!((d.kappa_cap - kappa0).abs() <= 1e-15, "{d:?}");
    assert!(d.capped && d.t_cap.abs() <= 1e-12, "{d:?}");
    assert!((d.delta - 0.75 * ds).abs() <= 1e-12 * ds, "{d:?}");
}

#[test]
fn noise_lowers_the_linear_cap_to_its_ball() {
    let ctrl = examples::linear::<f64>().unwrap();
    let mut spec = SampledSpec::new(1e-4);
    spec.ball = 1e-2;
    let quiet = design(&ctrl, &spec).unwrap();
    spec.noise = 1e-6;
    let noisy = design(&ctrl, &spec).unwrap();
    assert!(noisy.kappa_cap < quiet.kappa_cap, "{noisy:?} {quiet:?}");
    // At the returned cap the certified noise ball is within ball/2.
    let g = SVector::from([-257.25, -114.75, -18.0]);
    let r = ptc_core::design::sampled::linear_noise_ball(&g, noisy.delta, 1e-6).unwrap();
    assert!(noisy.kappa_cap.powi(2) * r <= 0.5 * spec.ball * (1.0 + 1e-9));
}

/// Ex:Polyakov from the paper's initial states at h = 1e-3: from `‖x0‖∞ <= 1`
/// the explicit loop reaches the cap's radius and the design covers it;
/// from (10, 10) and (100, 100) it diverges before the gain reaches any
/// cap (the cubic and `|σ|^q` terms at `κ(t0) = 0.1`), which the design
/// reports as `initial_radius` infeasible.
#[test]
fn initial_radius_is_covered_or_named_infeasible() {
    use ptc_core::design::sampled::cover_initial;
    let ctrl = examples::polyakov::<f64>().unwrap();
    let h = 1e-3;
    let mut spec = SampledSpec::new(h);
    spec.ball = 1e-2;
    spec.disturbance = examples::POLYAKOV_L;
    spec.initial_radius = Some(1.0);
    let d = design(&ctrl, &spec).unwrap();
    let c = d.initial.unwrap();
    assert!(!c.diverged && c.radius_at_cap <= d.radius, "{d:?}");
    assert_eq!(d.radius, spec.radius);
    for x0 in examples::POLYAKOV_X0 {
        let r0 = x0[0].abs().max(x0[1].abs());
        let c = cover_initial(&ctrl, d.t_cap, h, r0, 0.0, examples::POLYAKOV_L);
        assert_eq!(c.diverged, r0 > 1.0, "x0 = {x0:?}: {c:?}");
    }
    spec.initial_radius = Some(100.0);
    match design(&ctrl, &spec) {
        Err(Error::Infeasible { name, .. }) => assert_eq!(name, "initial_radius"),
        other => panic!("{other:?}"),
    }
    spec.initial_radius = Some(-1.0);
    match design(&ctrl, &spec) {
        Err(Error::NotPositive { name }) => assert_eq!(name, "initial_radius"),
        other => panic!("{other:?}"),
    }
}

/// Ex:Linear from (50, 50, 50) with a radius at `t_K` far below what the
/// loop reaches there: the design starts again from the measured radius
/// (its cap does not depend on it), and its guarantee covers the run.
#[test]
fn initial_radius_raises_the_guarantee_radius() {
    let ctrl = examples::linear::<f64>().unwrap();
    let mut spec = SampledSpec::new(1e-3);
    spec.ball = 1e-2;
    let plain = design(&ctrl, &spec).unwrap();
    spec.radius = 1e-12;
    spec.initial_radius = Some(50.0);
    let d = design(&ctrl, &spec).unwrap();
    let c = d.initial.unwrap();
    assert!(
        c.radius_at_cap > 1e-12 && c.radius_at_cap <= d.radius,
        "{d:?}"
    );
    assert_eq!(d.radius, 2.0 * c.radius_at_cap);
    assert_eq!(d.kappa_cap, plain.kappa_cap);
    // The samples of the run: ⌈(t_K − t0)/h⌉.
    assert_eq!(c.samples, (d.t_cap / 1e-3).ceil() as u32);
}

/// The ball of [`probe_loop`] is closed (`‖y‖∞ <= ball`): with `υ ≡ 0` the
/// first-order loop holds every probe where it starts, and the probes of
/// scale 1 (all of size 1 for `n = 1`) start on the ball's boundary, so they
/// are inside from the first sample on.
#[test]
fn probes_on_the_ball_boundary_are_inside() {
    let o = probe_loop::<1>(&|_| 0.0, 0.1, 1.0, 1.0, 0.0, 0.0, 8);
    assert!(o.converged && !o.diverged, "{o:?}");
    assert_eq!(o.samples_to_ball, 0);
    assert_eq!(o.peak, 1.0);
    // Just outside: every sample of a scale-1 probe is out of the ball.
    let o = probe_loop::<1>(&|_| 0.0, 0.1, 1.0, 1.0 - 1e-12, 0.0, 0.0, 8);
    assert!(!o.converged && o.samples_to_ball == 8, "{o:?}");
}

/// `cover_initial` with measurement noise against the loop its doc states,
/// written out here: `x_{j+1} = Φ(h) x_j + Γ(h) C(t_j, x_j + ν_j)` with the
/// alternating `ν_j = (−1)^j a (1, −1, 1)` from the probes `R0 s d`
/// (`d = ±e_i, ±(1, 1, 1), ±(1, −1, 1)`, `s = 1, 0.1, 0.01`). The same
/// operations in the same order: equal to the last bit. A constant error
/// moves the linear loop elsewhere by far more than that.
#[test]
fn initial_cover_applies_the_alternating_noise() {
    let ctrl = examples::linear::<f64>().unwrap();
    let (h, t_cap, r0, a) = (1e-2, 0.5, 1.0, 0.1);
    let alt = SVector::from([1.0, -1.0, 1.0]);
    let mut dirs = Vec::new();
    for i in 0..3 {
        let mut e = SVector::<f64, 3>::zeros();
        e[i] = 1.0;
        dirs.extend([e, -e]);
    }
    let ones = SVector::from([1.0, 1.0, 1.0]);
    dirs.extend([ones, -ones, alt, -alt]);
    let run = |alternating: bool| {
        let mut worst = 0.0f64;
        for s in [1.0, 0.1, 0.01] {
            for d in &dirs {
                let mut x = d * (r0 * s);
                for j in 0..50u32 {
                    let nu = if alternating && j % 2 == 1 { -a } else { a };
                    let u = ctrl.control(j as f64 * h, &(x + alt * nu));
                    x = zoh_step(&x, u, h);
                }
                worst = worst.max(x.amax());
            }
        }
        worst
    };
    let c = cover_initial(&ctrl, t_cap, h, r0, a, 0.0);
    assert_eq!(c.samples, 50);
    assert!(!c.diverged);
    assert_eq!(c.radius_at_cap, run(true));
    assert!((c.radius_at_cap - run(false)).abs() > 1e-6, "{c:?}");
}

/// `critical_period_probed` needs at least 4 samples per probe run (the
/// documented range `[4, u32::MAX]`): 3 is named, 4 and 5 run.
#[test]
fn probed_critical_period_names_too_few_samples() {
    let upsilon = |y: &SVector<f64, 1>| -y[0];
    let run = |samples| critical_period_probed(&upsilon, 1e-3, 1.0, 1e-2, 0.0, 0.0, samples);
    match run(3) {
        Err(Error::OutOfRange { name, .. }) => assert_eq!(name, "samples"),
        other => panic!("{other:?}"),
    }
    assert!(run(4).is_ok());
    assert!(run(5).is_ok());
}
