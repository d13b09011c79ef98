//! `BasinLaw::implicit_along`, the Basin law's own solve of the implicit
//! equation (docs/method.md §7.8.2): the same root as the law-agnostic
//! bracketing solve, total on any line, and a root wherever `φ` is
//! increasing.

use crate::common::sig_ref;
use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::discrete::ImplicitController;
use ptc_core::{
    examples, AuxiliarySystem, BasinLaw, Controller, ImplicitLine, Law, PredefinedTimeController,
    Real, TimeBaseGenerator,
};

/// The law without its own solve: `implicit_along` is the default `None`,
/// so the controller's implicit discretization runs the bracketing solve.
#[derive(Debug, Clone, Copy)]
struct Bracketing<L>(L);

impl<T: Real, const N: usize, L: Law<T, N>> Law<T, N> for Bracketing<L> {
    fn eval(&self, z: &SVector<T, N>, kappa: T) -> T {
        self.0.eval(z, kappa)
    }
    fn settling_bound(&self) -> Option<T> {
        self.0.settling_bound()
    }
}

/// The Ex:Basin1 law's terms `k_{n+1−i} ρⁿ |g_i(ρ^−(i−1) z_i)|` by `powf`.
fn term_sizes(law: &BasinLaw<f64, 3>, z: &SVector<f64, 3>) -> f64 {
    let (lo, hi) = law.exponents();
    let (k, rho) = (law.gains(), law.rho());
    (0..3)
        .map(|i| {
            let s = z[i] * rho.powi(-(i as i32));
            k[2 - i] * rho.powi(3) * (sig_ref(s, lo[i]) + sig_ref(s, hi[i])).abs()
        })
        .sum()
}

/// Ex:Basin1 redesigned (in `T`) with and without the law's own solve.
type Basin<T, W> = PredefinedTimeController<T, 3, W, ptc_core::LinearLaw<T, 3>>;
/// The pair: with the own solve, with the bracketing solve.
type Pair<T> = (
    Basin<T, BasinLaw<T, 3>>,
    Basin<T, Bracketing<BasinLaw<T, 3>>>,
);
fn basin_pair<T: Real>() -> Pair<T> {
    let own = examples::basin::<T>().unwrap();
    let eta = ptc_core::design::eta(1.0, 15.0).unwrap();
    let gain = TimeBaseGenerator::new(T::of_f64(65.0), T::one(), T::of_f64(eta)).unwrap();
    let law = examples::basin_law::<T>(T::of_f64(examples::T_BBF / 15.0)).unwrap();
    let bracketing =
        PredefinedTimeController::new(gain, Bracketing(law), examples::linear_post_law().unwrap())
            .unwrap();
    (own, bracketing)
}

/// The bound on `|u_own − u_bracketing|` at `(t, x)`, from the f64 model.
///
/// Both solves end where `F(u) = u − C(t', x̂(u))` is zero to its rounding:
/// the computed `F` is a sum of terms of total size
/// `S = |u| + κⁿ (|ā · z| + Σ |k ρⁿ g_i|)` (the law's terms cancel: `S`
/// may exceed `|u|` by 1e4, §5.2.1), each rounded to a few ε (the f32 term
/// within 0.56 ulp, the products, the sums, and the line's own `z0`, `e`
/// rounded once), so `|F(u_j)| <= 32 ε S + 16 ε |u|` at either root (the
/// bracketing solve's stop `16 ε |u|`, the own solve's `4 ε size` and
/// its resolution `2 ε |v|`). With the slope `F'` at the root (a central
/// difference in f64) the roots are within `2 (32 ε S + 16 ε |u|)/F'`, plus
/// the bracketing solve's absolute stop (`f32::MIN_POSITIVE`) twice.
fn tolerance(eps: f64, t: f64, x: &SVector<f64, 3>, u: f64, h: f64, window: bool) -> f64 {
    let (own, _) = basin_pair::<f64>();
    let imp = ImplicitController::new(own, h).unwrap();
    let law = examples::basin_law::<f64>(examples::T_BBF / 15.0).unwrap();
    let aux = AuxiliarySystem::<f64, 3>::new(1.0).unwrap();
    let tc = 65.0;
    let lead = imp.horizon() * h;
    let tp = if t < tc && t + lead >= tc {
        t
    } else {
        t + lead
    };
    let f = |u: f64| u - own.control(tp, &imp.predict(x, u));
    let d = 1e-4 * u.abs() + 1e-300;
    let slope = ((f(u + d) - f(u - d)) / (2.0 * d)).abs();
    // Every term's size with its argument's parts taken apart (the line's
    // `z0 + e v` and `Q⁻¹` cancel too): `|Q⁻¹| (|Ω⁻¹ p| + |Ω⁻¹ q u|)`.
    let (p, q) = (imp.predict(x, 0.0), imp.predict(&SVector::zeros(), 1.0));
    let size = if window {
        let kappa = own.kappa(tp);
        let omega = |v: &SVector<f64, 3>| {
            SVector::<f64, 3>::from([v[0].abs(), v[1].abs() / kappa, v[2].abs() / (kappa * kappa)])
        };
        let y = omega(&p) + omega(&q) * u.abs();
        let z = aux.q_inv().abs() * y;
        let abar = aux.coefficients_rev();
        let lin: f64 = (0..3).map(|i| (abar[i] * z[i]).abs()).sum();
        u.abs() + kappa.powi(3) * (lin + 1.2 * term_sizes(&law, &z))
    } else {
        u.abs() + 17.0 * (p.abs() + q.abs() * u.abs()).max()
    };
    2.0 * (32.0 * eps * size + 16.0 * eps * u.abs()) / slope + 2.0 * f64::from(f32::MIN_POSITIVE)
}

/// Samples of the implicit loop from every paper initial state (f64 plant,
/// control in `T`), at h = 1e-2, 1e-3, 1e-4, while `‖x‖∞ > 1e-12`, the same
/// states scaled by 1e-3 near `Tc` (`κ` at its largest), and at `Tc` and
/// after it: the own solve and the bracketing one agree within
/// [`tolerance`], and the own solve is the one used in the window.
fn same_root<T: Real>() {
    let (own, brk) = basin_pair::<T>();
    let eps = T::EPSILON.as_f64();
    let mut own_used = 0;
    let mut compared = 0;
    for h in [1e-2, 1e-3, 1e-4] {
        let a = ImplicitController::new(own, T::of_f64(h)).unwrap();
        let b = ImplicitController::new(brk, T::of_f64(h)).unwrap();
        let every = ((1.0 / h) as usize / 4).max(1);
        for x0 in examples::BASIN_X0 {
            let mut x = SVector::<f64, 3>::from(x0);
            let steps = (65.5 / h) as usize;
            for k in 0..steps {
                let t = k as f64 * h;
                let xt = x.map(T::of_f64);
                let ua = a.control(T::of_f64(t), &xt);
                if k % every == 0 && x.abs().max() > 1e-12 {
                    let window = t < 65.0;
                    let near = [(t, x), (65.0 - 10.0 * h, x * 1e-3), (65.0, x * 1e-3)];
                    for (tt, xx) in near {
                        let xx32 = xx.map(T::of_f64);
                        let sa = a.step(T::of_f64(tt), &xx32);
                        let sb = b.step(T::of_f64(tt), &xx32);
                        let (ua, ub) = (sa.u.as_f64(), sb.u.as_f64());
                        assert!(ua.is_finite());
                        let tol = tolerance(eps, tt, &xx, ub, h, tt < 65.0 && window);
                        assert!(
                            (ua - ub).abs() <= tol,
                            "h = {h}, t = {tt}, x = {xx:?}: own {ua:e}, bracketing {ub:e}, tol {tol:e}"
                        );
                        compared += 1;
                        if sa.evaluations == 1 && tt < 65.0 {
                            own_used += 1;
                        }
                    }
                }
                let u = ua.as_f64();
                x = SVector::from([
                    x[0] + h * x[1] + h * h / 2.0 * x[2] + h * h * h / 6.0 * u,
                    x[1] + h * x[2] + h * h / 2.0 * u,
                    x[2] + h * u,
                ]);
                if x.abs().max() < 1e-12 {
                    break;
                }
            }
        }
    }
    assert!(
        own_used * 10 >= compared * 5,
        "own solve used {own_used} of {compared}"
    );
}

#[test]
fn same_root_as_the_bracketing_solve_f64() {
    same_root::<f64>();
}

#[test]
fn same_root_as_the_bracketing_solve_f32() {
    same_root::<f32>();
}

/// Ex:Basin1 autonomous (`ρ = 1`, `c = 1`, `m = 0`, `e = Γ(θh) > 0`):
/// the own solve and the bracketing one agree within `64 ε S / F'` (the
/// terms' size `S`, as in [`tolerance`] without the window's `κ`).
#[test]
fn autonomous_same_root() {
    let own = examples::basin_autonomous::<f64>().unwrap();
    let brk =
        ptc_core::AutonomousController::new(Bracketing(examples::basin_law::<f64>(1.0).unwrap()));
    let law = examples::basin_law::<f64>(1.0).unwrap();
    for h in [1e-2, 1e-3, 1e-4] {
        let a = ImplicitController::new(own, h).unwrap();
        let b = ImplicitController::new(brk, h).unwrap();
        for x in [
            [1.0, 0.0, 0.0],
            [-3.0, 2.0, 0.5],
            [1e-6, -1e-3, 7.0],
            [0.3, -0.2, 1e-9],
        ] {
            let x = SVector::from(x);
            let (sa, sb) = (a.step(0.0, &x), b.step(0.0, &x));
            assert_eq!(sa.evaluations, 1, "the own solve is used");
            let (p, q) = (a.predict(&x, 0.0), a.predict(&SVector::zeros(), 1.0));
            let size = sb.u.abs() + 1.2 * term_sizes(&law, &(p.abs() + q.abs() * sb.u.abs()));
            let f = |u: f64| u - own.control(0.0, &a.predict(&x, u));
            let d = 1e-4 * sb.u.abs() + 1e-300;
            let slope = (f(sb.u + d) - f(sb.u - d)) / (2.0 * d);
            let tol = 64.0 * f64::EPSILON * size / slope;
            assert!(
                (sa.u - sb.u).abs() <= tol,
                "h = {h}, x = {x:?}: {} vs {}",
                sa.u,
                sb.u
            );
        }
    }
}

/// `φ(v) = c v − m − w(z0 + e v)` by `powf` (the reference transcription).
fn phi_ref(law: &BasinLaw<f64, 3>, line: &ImplicitLine<f64, 3>, v: f64) -> (f64, f64) {
    let z = line.point(v);
    let (lo, hi) = law.exponents();
    let (k, rho) = (law.gains(), law.rho());
    let mut w = 0.0;
    let mut size = (line.c * v).abs() + line.m.abs();
    for i in 0..3 {
        let s = z[i] * rho.powi(-(i as i32));
        let t = -k[2 - i] * rho.powi(3) * (sig_ref(s, lo[i]) + sig_ref(s, hi[i]));
        w += t;
        size += t.abs();
    }
    (line.c * v - line.m - w, size)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Random lines with `e >= 0` and `c > 0` (so `φ` is increasing, checked
    /// at the root's neighbours): the own solve finds the root, `|φ(v)|`
    /// within the rounding of its terms (`16 ε S`, the terms' size in
    /// f64 plus `φ'`'s share of the resolution `2 ε |v|`, at most `φ' 4 ε |v|`
    /// with `φ'` bounded by the secant over `±1e-6 |v|`).
    #[test]
    fn random_increasing_lines_have_their_root_found(
        z0 in prop::array::uniform3(-10.0f64..10.0),
        le in prop::array::uniform3(-8.0f64..1.0),
        lc in -3.0f64..2.0,
        m in -100.0f64..100.0,
        lscale in -6.0f64..0.0,
        rho in 0.5f64..40.0,
    ) {
        let law = examples::basin_law::<f64>(rho).unwrap();
        let sc = 10f64.powf(lscale);
        let line = ImplicitLine {
            z0: SVector::from(z0) * sc,
            e: SVector::from(le.map(|l| 10f64.powf(l))),
            c: 10f64.powf(lc),
            m: m * sc,
            kappa: 1.0,
        };
        let v = law.implicit_along(&line);
        prop_assert!(v.is_some(), "{line:?}");
        let v = v.unwrap();
        prop_assert!(v.is_finite());
        let (f, size) = phi_ref(&law, &line, v);
        let d = 1e-6 * v.abs() + 1e-300;
        let (fl, _) = phi_ref(&law, &line, v - d);
        let (fh, _) = phi_ref(&law, &line, v + d);
        prop_assert!(fl <= fh, "increasing");
        let slope = (fh - fl) / (2.0 * d);
        prop_assert!(f.abs() <= 16.0 * f64::EPSILON * size + 4.0 * f64::EPSILON * v.abs() * slope,
            "phi = {f:e}, size = {size:e}, v = {v:e}");
    }

    /// The same lines in f32: a root to the f32 rounding (`64 ε32 S`).
    #[test]
    fn random_lines_in_f32(
        z0 in prop::array::uniform3(-10.0f32..10.0),
        le in prop::array::uniform3(-6.0f32..1.0),
        lc in -2.0f32..1.0,
        m in -100.0f32..100.0,
    ) {
        let law = examples::basin_law::<f32>(38.56).unwrap();
        let line = ImplicitLine {
            z0: SVector::from(z0) * 1e-3,
            e: SVector::from(le.map(|l| 10f32.powf(l))),
            c: 10f32.powf(lc),
            m: m * 1e-3,
            kappa: 1.0,
        };
        let v = law.implicit_along(&line);
        prop_assert!(v.is_some(), "{line:?}");
        let v = f64::from(v.unwrap());
        let law64 = examples::basin_law::<f64>(f64::from(38.56f32)).unwrap();
        let line64 = ImplicitLine {
            z0: line.z0.map(f64::from), e: line.e.map(f64::from),
            c: f64::from(line.c), m: f64::from(line.m), kappa: 1.0,
        };
        let (f, size) = phi_ref(&law64, &line64, v);
        let eps = f64::from(f32::EPSILON);
        let d = 1e-4 * v.abs() + 1e-30;
        let slope = (phi_ref(&law64, &line64, v + d).0 - phi_ref(&law64, &line64, v - d).0) / (2.0 * d);
        prop_assert!(f.abs() <= 64.0 * eps * size + 4.0 * eps * v.abs() * slope,
            "phi = {f:e}, size = {size:e}, v = {v:e}");
    }
}

/// Lines the own solve leaves to the bracketing solve: non-finite inputs, a
/// negative `e_i` (`φ` not shown monotone), `c <= 0` with `e = 0`.
#[test]
fn lines_it_cannot_handle_give_none() {
    let law = examples::basin_law::<f64>(38.56).unwrap();
    let good = ImplicitLine {
        z0: SVector::from([1e-3, -2e-3, 5e-4]),
        e: SVector::from([1e-4, 1e-3, 1e-2]),
        c: 0.5,
        m: 0.0,
        kappa: 1.0,
    };
    assert!(law.implicit_along(&good).is_some());
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut l = good;
        l.z0[1] = bad;
        assert_eq!(law.implicit_along(&l), None);
        let mut l = good;
        l.e[2] = bad;
        assert_eq!(law.implicit_along(&l), None);
        let mut l = good;
        l.c = bad;
        assert_eq!(law.implicit_along(&l), None);
        let mut l = good;
        l.m = bad;
        assert_eq!(law.implicit_along(&l), None);
    }
    let mut l = good;
    l.e[2] = -1e-3;
    assert_eq!(law.implicit_along(&l), None);
    let mut l = good;
    l.e = SVector::zeros();
    l.c = 0.0;
    assert_eq!(law.implicit_along(&l), None);
    l.c = -1.0;
    assert_eq!(law.implicit_along(&l), None);
    // Overflowing terms: a value past f64 gives None, never ∞.
    let mut l = good;
    l.z0[0] = 1e300;
    assert!(law.implicit_along(&l).is_none_or(|v| v.is_finite()));
    // The zero line: v = 0 exactly.
    let zero = ImplicitLine {
        z0: SVector::zeros(),
        m: 0.0,
        ..good
    };
    assert_eq!(law.implicit_along(&zero), Some(0.0));
}

/// `Real::log2_rough` and `Real::exp2_rough` against `log2` and `exp2` of
/// f64 in every binade (normal `f32` and `f64`, 64 significands each):
/// within the fits' stated `1.9e-4` absolute and `1.7e-4` relative (plus
/// the `f32` rounding of the polynomial, a few `2^−24` of its value
/// `|log2 x| <= 128`, so `2e-5`, and of `y`'s fraction).
#[test]
fn rough_log2_and_exp2_are_within_their_fits() {
    for e in -126..128 {
        for j in 0..64 {
            let x = 2f64.powi(e) * (1.0 + f64::from(j) / 64.0);
            let got = f64::from((x as f32).log2_rough());
            assert!(
                (got - x.log2()).abs() <= 1.9e-4 + 2e-5,
                "f32 log2 {x:e}: {got}"
            );
            let got = x.log2_rough();
            assert!(
                (got - x.log2()).abs() <= 1.9e-4 + 1e-12,
                "f64 log2 {x:e}: {got}"
            );
        }
    }
    for e in [-1022, -500, -1, 0, 1, 500, 1023] {
        let x = 2f64.powi(e) * 1.3;
        assert!((x.log2_rough() - x.log2()).abs() <= 1.9e-4 + 1e-12);
    }
    for k in -12_600..12_700 {
        let y = f64::from(k) * 0.01;
        let got = f64::from((y as f32).exp2_rough());
        let want = f64::from(y as f32).exp2();
        assert!(
            (got / want - 1.0).abs() <= 1.7e-4 + 1e-6,
            "f32 exp2 {y}: {got:e}"
        );
        let got = (y * 8.0).exp2_rough();
        let want = (y * 8.0).exp2();
        assert!(
            (got / want - 1.0).abs() <= 1.7e-4 + 1e-12,
            "f64 exp2 {y}: {got:e}"
        );
    }
    // Clamped and total: finite and positive for any input.
    for y in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30] {
        let v = y.exp2_rough();
        assert!(v.is_finite() && v > 0.0, "{y}");
        let v = f64::from(y).exp2_rough();
        assert!(v.is_finite() && v > 0.0, "{y}");
    }
}
