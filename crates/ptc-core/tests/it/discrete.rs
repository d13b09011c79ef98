//! The implicit discretization (`ptc_core::discrete`): the solve against
//! closed forms, totality, validation, and the discrete-time guarantee.

use crate::common::zoh;
use nalgebra::{SMatrix, SVector};
use proptest::prelude::*;
use ptc_core::discrete::{default_horizon, ImplicitController, DEFAULT_MAX_EVALUATIONS};
use ptc_core::{examples, AutonomousController, Controller, Error, FnLaw, LinearLaw};

/// The ZOH step of the plant: `x(h) = Φ(h) x + Γ(h) u`.
fn plant<const N: usize>(x: &SVector<f64, N>, u: f64, h: f64) -> SVector<f64, N> {
    let (phi, gamma) = zoh::<N>(h);
    phi * x + gamma * u
}

/// For `u = K x` the root of `F` is `u* = K Φ(θh) x / (1 − K Γ(θh))`.
///
/// Tolerance: `F` is affine, so the secant step lands on the root up to the
/// rounding of two law evaluations; each is a dot product of `n` terms of
/// size at most `|K| |Φ x| + |K Γ| |u|`, so the root is off by at most
/// `~8 n ε` of that scale divided by the slope `1 − K Γ` (>= 1 here).
#[test]
fn linear_law_gives_the_closed_form_root() {
    let k = [6.0, 11.0, 6.0];
    // Through `Controller::linear_at`: the closed form, no law evaluation.
    let ctrl = AutonomousController::new(LinearLaw::<f64, 3>::new(k).unwrap());
    check_linear_root(ctrl, 0);
    // The same law as an opaque function: the iterative solve.
    let law = FnLaw::new(|z: &SVector<f64, 3>, _k: f64| -6.0 * z[0] - 11.0 * z[1] - 6.0 * z[2]);
    check_linear_root(AutonomousController::new(law), 6);
}

/// [`linear_law_gives_the_closed_form_root`] for one controller of the law
/// `u = −6 x_1 − 11 x_2 − 6 x_3`, at most `max_evaluations` per sample.
fn check_linear_root<C: Controller<f64, 3> + Copy>(ctrl: C, max_evaluations: u32) {
    let row = SVector::from([-6.0, -11.0, -6.0]);
    for h in [1e-4, 1e-2, 0.3, 2.0, 50.0] {
        let imp = ImplicitController::new(ctrl, h).unwrap();
        let theta = imp.horizon();
        let (phi, gamma) = zoh::<3>(theta * h);
        for x in [[1.0, 0.0, 0.0], [-3.0, 2.0, 0.5], [1e6, -1e3, 7.0]] {
            let x = SVector::from(x);
            let kphix = row.dot(&(phi * x));
            let slope = 1.0 - row.dot(&gamma);
            let expected = kphix / slope;
            let step = imp.step(0.0, &x);
            let scale =
                (row.abs().dot(&(phi * x).abs()) + row.abs().dot(&gamma) * expected.abs()) / slope;
            assert!(
                (step.u - expected).abs() <= 24.0 * f64::EPSILON * scale,
                "h = {h}, x = {x:?}: {} vs {expected}",
                step.u
            );
            assert!(step.converged);
            assert!(
                step.evaluations <= max_evaluations,
                "h = {h}, x = {x:?}: {} evaluations, residual {:e}, u {:e}",
                step.evaluations,
                step.residual,
                step.u
            );
        }
    }
}

/// Ex:Linear inside the window is linear in `x` at a fixed time: its row
/// `K(t')` is read off the controller at the unit vectors, and the root is
/// the closed form at `t' = t + θh`.
#[test]
fn redesigned_linear_law_gives_the_closed_form_root() {
    let ctrl = examples::linear::<f64>().unwrap();
    for (t, h) in [(1.0, 1e-3), (9.0, 1e-3), (9.99, 1e-3), (9.9, 1e-2)] {
        let imp = ImplicitController::new(ctrl, h).unwrap();
        let tp = t + imp.horizon() * h;
        let row = SVector::<f64, 3>::from_fn(|j, _| {
            let mut e = SVector::<f64, 3>::zeros();
            e[j] = 1.0;
            ctrl.control(tp, &e)
        });
        let (phi, gamma) = zoh::<3>(imp.horizon() * h);
        let x = SVector::from([0.3, -1.0, 2.0]);
        let slope = 1.0 - row.dot(&gamma);
        let expected = row.dot(&(phi * x)) / slope;
        let u = imp.control(t, &x);
        let scale =
            (row.abs().dot(&(phi * x).abs()) + row.abs().dot(&gamma) * expected.abs()) / slope;
        // As above, plus the rows read off at the unit vectors (exact up to
        // the Horner rounding of the controller: a few ε of each entry).
        assert!(
            (u - expected).abs() <= 64.0 * f64::EPSILON * scale,
            "t = {t}: {u} vs {expected}"
        );
    }
}

/// `x' = u`, `u = −M sign(x)`, horizon 1: the implicit selection lands on
/// the origin in one period when `|x| <= M h` (`u = −x/h`, within the
/// set-valued `−M sign(0) = [−M, M]`), and is `−M sign(x)` otherwise.
#[test]
fn sign_law_selects_the_set_valued_root() {
    let m = 2.0;
    let law = FnLaw::new(move |z: &SVector<f64, 1>, _k: f64| -m * z[0].signum());
    let ctrl = AutonomousController::new(law);
    let h = 1e-2;
    let imp = ImplicitController::new(ctrl, h)
        .unwrap()
        .with_horizon(1.0)
        .unwrap();
    for x in [1e-3, -0.019, 3e-9, 0.5, -7.0] {
        let s = imp.step(0.0, &SVector::from([x]));
        let x1 = x + h * s.u;
        if x.abs() <= m * h {
            // The bracket collapses to adjacent doubles around −x/h: the
            // state lands within a few ulps of |x| of the origin.
            // `x + h u` is rounded at the scale of `x`, so the sign change is
            // placed to a few ε of `|x|/h`.
            assert!((s.u + x / h).abs() <= 16.0 * f64::EPSILON * (x / h).abs());
            assert!(
                x1.abs() <= 8.0 * f64::EPSILON * x.abs(),
                "x = {x}: x1 = {x1:e}"
            );
            assert!(s.converged);
        } else {
            assert_eq!(s.u, -m * x.signum());
        }
    }
    // A looser tolerance: fewer bisections, `u` within `rel` of the jump.
    let loose = imp.with_tolerance(1e-6).unwrap();
    let (full, coarse) = (
        imp.step(0.0, &SVector::from([1e-3])),
        loose.step(0.0, &SVector::from([1e-3])),
    );
    assert!(
        coarse.evaluations + 20 <= full.evaluations,
        "{coarse:?} vs {full:?}"
    );
    assert!((coarse.u + 0.1).abs() <= 2e-6 * 0.1);
}

/// The output for non-finite inputs, and the evaluation cap.
#[test]
fn total_on_non_finite_input() {
    let imp = ImplicitController::new(examples::polyakov::<f64>().unwrap(), 1e-3).unwrap();
    for x in [
        [f64::NAN, 0.0],
        [0.0, f64::INFINITY],
        [f64::NEG_INFINITY, 1.0],
    ] {
        let s = imp.step(1.0, &SVector::from(x));
        assert_eq!((s.u, s.evaluations, s.converged), (0.0, 0, false));
    }
    assert_eq!(imp.control(f64::NAN, &SVector::from([1.0, 1.0])), 0.0);
    let capped = imp.with_max_evaluations(3).unwrap();
    let s = capped.step(9.99, &SVector::from([1e-3, -1e-3]));
    assert!(s.evaluations <= 3 && s.u.is_finite());
}

#[test]
fn construction_is_validated() {
    let c = examples::linear::<f64>().unwrap();
    let name = |e: Error| match e {
        Error::NonFinite { name }
        | Error::NotPositive { name }
        | Error::OutOfRange { name, .. } => name,
        other => panic!("unexpected {other:?}"),
    };
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(name(ImplicitController::new(c, h).unwrap_err()), "h");
    }
    let imp = ImplicitController::new(c, 1e-3).unwrap();
    assert_eq!(imp.horizon(), default_horizon(3));
    assert_eq!(imp.max_evaluations(), DEFAULT_MAX_EVALUATIONS);
    for theta in [0.5, 17.0, f64::NAN] {
        assert_eq!(name(imp.with_horizon(theta).unwrap_err()), "horizon");
    }
    for u_max in [0.0, f64::INFINITY] {
        assert_eq!(name(imp.with_u_max(u_max).unwrap_err()), "u_max");
    }
    assert_eq!(
        name(imp.with_max_evaluations(1).unwrap_err()),
        "max_evaluations"
    );
    for rel in [0.0, 0.1, f64::NAN] {
        assert_eq!(name(imp.with_tolerance(rel).unwrap_err()), "tolerance");
    }
    // (θh)^n/n! overflowing is rejected, not propagated.
    assert_eq!(name(ImplicitController::new(c, 1e200).unwrap_err()), "h");
}

/// `f32` works and agrees with `f64` to `f32` precision on a smooth law.
#[test]
fn f32_agrees_with_f64() {
    let x = [0.2, -0.1, 0.05];
    let u64_ = ImplicitController::new(examples::basin::<f64>().unwrap(), 1e-3)
        .unwrap()
        .control(10.0, &SVector::from(x));
    let u32_ = ImplicitController::new(examples::basin::<f32>().unwrap(), 1e-3)
        .unwrap()
        .control(10.0, &SVector::from(x.map(|v| v as f32)));
    // Both solve the same F to their precision; the law's arithmetic
    // (powers, Q⁻¹) in f32 carries ~1e-6 relative error.
    assert!(
        (f64::from(u32_) - u64_).abs() <= 1e-4 * u64_.abs().max(1.0),
        "{u32_} vs {u64_}"
    );
}

/// The sign law's jump in f32: the bisection halves the bracket in f32's
/// own bit patterns, so it does not stop at `u = 0` (the `f64` midpoint of
/// `0` and a positive `f32` rounds back to `0`) but reaches the f64
/// selection, at a state the f32 sampled loop of Ex:Polyakov passes near `Tc`.
#[test]
fn f32_sign_law_jump_matches_f64() {
    let (t, x) = (9.99, [-1.068_437_25e-8, 1.086_376_9e-6]);
    let s64 = ImplicitController::new(examples::polyakov::<f64>().unwrap(), 1e-3)
        .unwrap()
        .step(t, &SVector::from(x));
    let s32 = ImplicitController::new(examples::polyakov::<f32>().unwrap(), 1e-3)
        .unwrap()
        .step(t as f32, &SVector::from(x.map(|v| v as f32)));
    assert!(s32.converged && s64.converged);
    assert!(
        (f64::from(s32.u) - s64.u).abs() <= 1e-5 * s64.u.abs(),
        "{s32:?} vs {s64:?}"
    );
}

/// The closed loop `x⁺ = Φ(h) x + Γ(h) u_k` of a linear law is `x⁺ = M x`;
/// its columns are the loop's response to the unit vectors.
fn loop_matrix<C: Controller<f64, N> + Copy, const N: usize>(
    imp: &ImplicitController<f64, N, C>,
    h: f64,
) -> SMatrix<f64, N, N> {
    SMatrix::<f64, N, N>::from_fn(|i, j| {
        let mut e = SVector::<f64, N>::zeros();
        e[j] = 1.0;
        plant(&e, imp.control(0.0, &e), h)[i]
    })
}

/// `max |(M^(2^k))_ij|` by repeated squaring.
fn power_norm<const N: usize>(m: &SMatrix<f64, N, N>, k: u32) -> f64 {
    let mut p = *m;
    for _ in 0..k {
        p = p * p;
    }
    p.amax()
}

/// Gains `k` of `Π (s + r_i)` for the roots `r_i > 0`.
fn gains_of_roots<const N: usize>(r: [f64; N]) -> [f64; N] {
    // coefficients of Π (s + r_i), highest first, dropping the leading 1.
    let mut c = vec![1.0];
    for ri in r {
        let mut next = vec![0.0; c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] += ci * ri;
        }
        c = next;
    }
    let mut k = [0.0; N];
    k.copy_from_slice(&c[1..]);
    k
}

/// With the horizon 1 (the law at `t_{k+1}`), a third-order loop is
/// unstable once `s = κh` is large: the limit has the sampling zero
/// `−2 − √3` of `1/s³` as an eigenvalue. The default horizon is stable.
#[test]
fn horizon_one_is_unstable_for_n3_at_large_s() {
    let ctrl = AutonomousController::new(LinearLaw::<f64, 3>::new([6.0, 11.0, 6.0]).unwrap());
    let h = 100.0;
    let one = ImplicitController::new(ctrl, h)
        .unwrap()
        .with_horizon(1.0)
        .unwrap();
    assert!(power_norm(&loop_matrix(&one, h), 6) > 1e30);
    let default = ImplicitController::new(ctrl, h).unwrap();
    assert!(power_norm(&loop_matrix(&default, h), 6) < 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The discrete-time guarantee for n = 2 and 3 (docs/method.md §7.8): for
    /// linear laws with real roots in [0.5, 20] and any period
    /// `s ∈ [1e-2, 1e4]`, the implicit loop with the default horizon is
    /// Schur: `M^4096 → 0`. (`ρ(M) <= 1 − c s` for small `s`, so 4096 steps
    /// shrink by at least `e^{−20}`; the bound 1e-3 leaves room for the
    /// transient growth of a non-normal `M`.)
    #[test]
    fn implicit_linear_loop_is_schur_for_any_period(
        r in proptest::array::uniform3(0.5f64..20.0),
        log_s in -2.0f64..4.0,
    ) {
        let s = 10f64.powf(log_s);
        let c3 = AutonomousController::new(LinearLaw::<f64, 3>::new(gains_of_roots(r)).unwrap());
        let m3 = loop_matrix(&ImplicitController::new(c3, s).unwrap(), s);
        prop_assert!(power_norm(&m3, 12) < 1e-3, "n = 3, r = {:?}, s = {}", r, s);
        let c2 = AutonomousController::new(
            LinearLaw::<f64, 2>::new(gains_of_roots([r[0], r[1]])).unwrap());
        let m2 = loop_matrix(&ImplicitController::new(c2, s).unwrap(), s);
        prop_assert!(power_norm(&m2, 12) < 1e-3, "n = 2, r = {:?}, s = {}", r, s);
    }

    /// Every sample is in `[−u_max, u_max]`, finite, within the cap.
    #[test]
    fn every_sample_is_bounded(
        x in proptest::array::uniform2(-1e8f64..1e8),
        t in 0.0f64..12.0,
        log_h in -5.0f64..0.0,
    ) {
        let h = 10f64.powf(log_h);
        let imp = ImplicitController::new(examples::polyakov::<f64>().unwrap(), h).unwrap();
        let s = imp.step(t, &SVector::from(x));
        prop_assert!(s.u.is_finite() && s.u.abs() <= imp.u_max());
        prop_assert!(s.evaluations <= imp.max_evaluations());
    }
}

/// Ex:Polyakov, redesigned, at h = 1e-2 (where the explicit loop diverges
/// right after Tc): the implicit loop on the exact ZOH chain, δ ≡ 0, from
/// the paper's initial states, is within 1e-3 of the origin at Tc and stays
/// there to Tc + 2.
#[test]
fn polyakov_implicit_loop_converges_at_a_coarse_period() {
    let h = 1e-2;
    let imp = ImplicitController::new(examples::polyakov::<f64>().unwrap(), h).unwrap();
    for x0 in examples::POLYAKOV_X0 {
        let mut x = SVector::from(x0);
        let mut worst_after = 0.0f64;
        for k in 0..1200 {
            let t = k as f64 * h;
            if t >= 10.0 {
                worst_after = worst_after.max(x.amax());
            }
            x = plant(&x, imp.control(t, &x), h);
        }
        assert!(worst_after <= 1e-3, "x0 = {x0:?}: {worst_after:e}");
    }
}

/// Where the controller's own output limit bites, the closed form returns
/// the limit, as the iterative solve of the same (opaque) law does: `F`
/// vanishes there, `a + b u` being beyond the limit.
#[test]
fn linear_closed_form_respects_the_output_limit() {
    let lin = AutonomousController::new(LinearLaw::<f64, 2>::new([3.0, 2.0]).unwrap())
        .with_u_max(0.5)
        .unwrap();
    let opaque = AutonomousController::new(FnLaw::new(|z: &SVector<f64, 2>, _k: f64| {
        -2.0 * z[0] - 3.0 * z[1]
    }))
    .with_u_max(0.5)
    .unwrap();
    let (a, b) = (
        ImplicitController::new(lin, 1e-2).unwrap(),
        ImplicitController::new(opaque, 1e-2).unwrap(),
    );
    for x in [[10.0, 0.0], [-4.0, 1.0], [0.01, -0.02]] {
        let x = SVector::from(x);
        let (sa, sb) = (a.step(0.0, &x), b.step(0.0, &x));
        assert_eq!(sa.evaluations, 0);
        assert!(sa.u.abs() <= 0.5 && sa.residual.abs() <= 1e-15, "{sa:?}");
        assert!((sa.u - sb.u).abs() <= 1e-14, "{sa:?} vs {sb:?}");
    }
}

/// `predict(x, u) = Φ(θh) x + Γ(θh) u` for the chain of three integrators,
/// by the Taylor series of `exp(A s)` (exact: `A³ = 0`), `s = θ h`:
/// `(x1 + s x2 + s²/2 x3 + s³/6 u, x2 + s x3 + s²/2 u, x3 + s u)`.
#[test]
fn predict_is_the_held_input_propagation() {
    for theta in [1.0, 2.5] {
        let h = 0.1;
        let ic = ImplicitController::new(examples::linear::<f64>().unwrap(), h)
            .unwrap()
            .with_horizon(theta)
            .unwrap();
        let s = theta * h;
        let (x, u) = (SVector::from([1.0, -2.0, 3.0]), 4.0);
        let want = [
            1.0 - 2.0 * s + 3.0 * s * s / 2.0 + u * s * s * s / 6.0,
            -2.0 + 3.0 * s + u * s * s / 2.0,
            3.0 + u * s,
        ];
        let got = ic.predict(&x, u);
        for i in 0..3 {
            // a few roundings of terms of size <= 4: 8 eps absolute
            assert!(
                (got[i] - want[i]).abs() <= 8.0 * 4.0 * f64::EPSILON,
                "θ = {theta}, {i}: {} vs {}",
                got[i],
                want[i]
            );
        }
    }
}

/// `Controller::linear_form_at` of the predefined-time controller is the
/// explicit law: `s (g_n x_n + s (…))` is the same Horner pass as
/// `control` in the window (bit for bit), `w_L`'s row with `s = 1` after
/// it; `κ` is `Controller::kappa`; and its expansion `g_i s^(n−i+1)` is
/// `linear_at`'s row (tolerance: the two roundings of `κ^(n−i+1)`, a few ε
/// of each entry of the row times `|x|`).
#[test]
fn linear_form_is_the_explicit_law() {
    let ctrl = examples::linear::<f64>().unwrap();
    let x = SVector::from([0.3, -1.0, 2.0]);
    for t in [0.0, 1.0, 9.0, 9.999, 10.0, 12.0] {
        let form = ctrl.linear_form_at(t).unwrap();
        assert_eq!(form.kappa, ctrl.kappa(t));
        assert_eq!(form.horner(&x), ctrl.control(t, &x), "t = {t}");
        let (row, u_max) = ctrl.linear_at(t).unwrap();
        assert_eq!(u_max, form.u_max);
        let expanded =
            SVector::<f64, 3>::from_fn(|i, _| form.g[i] * form.scale.powi((3 - i) as i32));
        for (r, e) in row.iter().zip(expanded.iter()) {
            assert!(
                (r - e).abs() <= 8.0 * f64::EPSILON * r.abs(),
                "t = {t}: {r} vs {e}"
            );
        }
    }
    assert_eq!(ctrl.linear_form_at(10.0).unwrap().scale, 1.0);
}

/// The default `linear_form_at` (a controller that answers only
/// `linear_at`): `linear_at`'s row with `s = 1` and the controller's `κ`.
#[test]
fn default_linear_form_is_the_row() {
    /// Ex:Linear seen through `control`, `kappa` and `linear_at` only.
    #[derive(Clone, Copy)]
    struct RowOnly(ptc_core::examples::LinearExample<f64>);
    impl Controller<f64, 3> for RowOnly {
        fn control(&self, t: f64, x: &SVector<f64, 3>) -> f64 {
            self.0.control(t, x)
        }
        fn diagnostics(&self, t: f64, x: &SVector<f64, 3>) -> ptc_core::Diagnostics<f64> {
            self.0.diagnostics(t, x)
        }
        fn kappa(&self, t: f64) -> f64 {
            self.0.kappa(t)
        }
        fn linear_at(&self, t: f64) -> Option<(SVector<f64, 3>, f64)> {
            self.0.linear_at(t)
        }
    }
    let inner = examples::linear::<f64>().unwrap();
    let ctrl = RowOnly(inner);
    let x = SVector::from([0.3, -1.0, 2.0]);
    for t in [1.0, 9.99, 12.0] {
        let form = ctrl.linear_form_at(t).unwrap();
        let (row, _) = inner.linear_at(t).unwrap();
        assert_eq!((form.g, form.scale, form.kappa), (row, 1.0, inner.kappa(t)));
        // `s = 1`: the Horner pass is the dot product, term by term.
        assert_eq!(
            form.horner(&x),
            (row[0] * x[0] + row[1] * x[1]) + row[2] * x[2]
        );
        // The implicit closed form through either form: the same root up
        // to the rounding of the row's powers of `κ` (as
        // `redesigned_linear_law_gives_the_closed_form_root`).
        let (a, b) = (
            ImplicitController::new(ctrl, 1e-3).unwrap().step(t, &x),
            ImplicitController::new(inner, 1e-3).unwrap().step(t, &x),
        );
        assert_eq!((a.evaluations, b.evaluations), (0, 0));
        assert!(
            (a.u - b.u).abs() <= 1e-12 * b.u.abs(),
            "t = {t}: {} vs {}",
            a.u,
            b.u
        );
    }
}

/// `Controller::gain_change` of the predefined-time controller (which
/// skips `κ(t)` where its phases rule a drop out) against the rule
/// `κ(later) < κ(t)` on a grid across `t0` (re-armed at 5: `κ(t0) = 0.1 <
/// 1`, the gain drops into the window), through the saturation at a low
/// `kappa_max`, and across `t0 + Tc`; `steady_at` exactly when `t` is
/// after the window.
#[test]
fn gain_change_is_the_gain_comparison() {
    use ptc_core::{GainChange, LinearLaw, Phase, PredefinedTimeController, TimeBaseGenerator};
    for kappa_max in [f64::MAX, 3.0, 50.0] {
        let gain = TimeBaseGenerator::new(10.0, 1.0, 1.0)
            .unwrap()
            .with_t0(5.0)
            .unwrap()
            .with_kappa_max(kappa_max)
            .unwrap();
        let w0 = LinearLaw::new([21.0, 134.75, 257.25]).unwrap();
        let wl = LinearLaw::new([6.0, 11.0, 6.0]).unwrap();
        let ctrl = PredefinedTimeController::<f64, 3, _, _>::new(gain, w0, wl).unwrap();
        let mut drops = 0;
        for k in 0..=20_000 {
            let t = 4.0 + k as f64 * 6e-4;
            for lead in [0.0, 1e-3, 1.5e-2, 0.7] {
                let later = t + lead;
                let kl = ctrl.kappa(later);
                let change = ctrl.gain_change(t, later, kl);
                let dropped = kl < ctrl.kappa(t);
                assert_eq!(
                    change == GainChange::Drops,
                    dropped,
                    "t = {t}, later = {later}"
                );
                assert_eq!(ctrl.steady_at(t), gain.phase(t) == Phase::After, "t = {t}");
                drops += usize::from(dropped);
            }
        }
        // Both drops (into the window, out of it) are on the grid.
        assert!(drops > 4, "kappa_max = {kappa_max}: {drops} drops");
    }
}

/// The steady law's precomputed row (after the window, and an autonomous
/// linear controller at every time) gives the closed form's root
/// `u = r Φ(θh) x / (1 − r Γ(θh))` of the plain `(r, c)` (tolerance as in
/// `linear_law_gives_the_closed_form_root`), clamped at the output limit.
#[test]
fn steady_row_is_the_closed_form() {
    let ctrl = examples::linear::<f64>().unwrap();
    let row = SVector::from([-6.0, -11.0, -6.0]);
    for h in [1e-3, 0.2] {
        let imp = ImplicitController::new(ctrl, h).unwrap();
        let (phi, gamma) = zoh::<3>(imp.horizon() * h);
        let slope = 1.0 - row.dot(&gamma);
        for x in [[0.3, -1.0, 2.0], [1e6, -1e3, 7.0]] {
            let x = SVector::from(x);
            let expected = row.dot(&(phi * x)) / slope;
            let scale =
                (row.abs().dot(&(phi * x).abs()) + row.abs().dot(&gamma) * expected.abs()) / slope;
            for t in [10.0, 10.5, 1e3] {
                let step = imp.step(t, &x);
                assert_eq!(step.u, imp.control(t, &x));
                assert_eq!(step.evaluations, 0);
                assert!(
                    (step.u - expected).abs() <= 24.0 * f64::EPSILON * scale,
                    "t = {t}"
                );
                assert!(
                    step.residual.abs() <= 24.0 * f64::EPSILON * scale,
                    "t = {t}"
                );
            }
        }
        let limited = ImplicitController::new(ctrl.with_u_max(2.0).unwrap(), h).unwrap();
        let big = SVector::from([1e3, 0.0, 0.0]);
        assert_eq!(limited.control(10.5, &big), -2.0);
        assert_eq!(limited.control(f64::INFINITY, &big), 0.0);
    }
}

/// The secant steps of the iterative solve converge superlinearly on a
/// smooth law: the Basin law early in the window takes a handful of
/// evaluations (4 to 5 at these states), far below the bisection's dozens
/// (a bracket of `±u_max` halved on the bit patterns). The bound, 10,
/// leaves room for a different rounding and fails if the open steps stop
/// closing in on the root.
#[test]
fn smooth_law_solve_takes_few_evaluations() {
    let ctrl = ImplicitController::new(examples::basin::<f64>().unwrap(), 1e-3).unwrap();
    for (t, x) in [
        (1.0, [1.0, 0.5, -0.2]),
        (5.0, [0.3, -0.4, 0.1]),
        (20.0, [-2.0, 1.0, 0.5]),
    ] {
        let s = ctrl.step(t, &SVector::from(x));
        assert!(s.converged && !s.jump, "t = {t}: {s:?}");
        assert!(s.evaluations <= 10, "t = {t}: {s:?}");
    }
}
