//! `AldanaLopezLaw::implicit_along`, the sign law's own solve of the
//! implicit equation (docs/method.md §7.8.1), against the law-agnostic
//! bracketing solve of `ImplicitController` over the same law with the
//! hook hidden.

use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::discrete::ImplicitController;
use ptc_core::{
    examples, AldanaLopezLaw, AutonomousController, Controller, ImplicitLine, Law,
    PredefinedTimeController, Real, TimeBaseGenerator,
};

/// The law with `implicit_along` not forwarded: the controller then runs
/// the bracketing solve on exactly the same `w`.
#[derive(Debug, Clone, Copy)]
struct Opaque<T: Real>(AldanaLopezLaw<T>);

impl<T: Real> Law<T, 2> for Opaque<T> {
    fn eval(&self, z: &SVector<T, 2>, kappa: T) -> T {
        self.0.eval(z, kappa)
    }
    fn settling_bound(&self) -> Option<T> {
        self.0.settling_bound()
    }
    fn switching(&self, z: &SVector<T, 2>) -> Option<T> {
        self.0.switching(z)
    }
    fn surface_last(&self, z: &SVector<T, 2>) -> Option<T> {
        self.0.surface_last(z)
    }
    fn eval_on_side(&self, z: &SVector<T, 2>, kappa: T, side: T) -> T {
        self.0.eval_on_side(z, kappa, side)
    }
}

type Redesigned<T> = PredefinedTimeController<T, 2, AldanaLopezLaw<T>, AldanaLopezLaw<T>>;
type Hidden<T> = PredefinedTimeController<T, 2, Opaque<T>, Opaque<T>>;

/// Ex:Polyakov with its own solve, and the same controller with it hidden.
fn pair<T: Real>() -> (Redesigned<T>, Hidden<T>) {
    let own = examples::polyakov::<T>().unwrap();
    let eta = ptc_core::design::eta(1.0, 10.0).unwrap();
    let c = T::of_f64;
    let gain = TimeBaseGenerator::new(c(10.0), c(1.0), c(eta)).unwrap();
    let law = examples::polyakov_law::<T>().unwrap();
    let hidden = PredefinedTimeController::new(gain, Opaque(law), Opaque(law)).unwrap();
    (own, hidden)
}

/// The ZOH step of the double integrator.
fn plant<T: Real>(x: &SVector<T, 2>, u: T, h: T) -> SVector<T, 2> {
    let half = T::of_f64(0.5);
    SVector::from([x[0] + h * x[1] + half * h * h * u, x[1] + h * u])
}

/// The time at which the implicit discretization evaluates the law for the
/// sample at `t`: `t + θh`, or `t` itself when the window ends within the
/// horizon (the gain drops there).
fn prediction_time(t: f64, lead: f64) -> f64 {
    if t < 10.0 && t + lead >= 10.0 {
        t
    } else {
        t + lead
    }
}

/// The tolerance on `u` for a sample:
/// `K (ε |u| + max_i (ε |p_i| + η) / q_i) + 2 μ`, with `x̂ = p + q u`,
/// `p = Φ(θh) x`, `q = Γ(θh) = ((θh)²/2, θh)`, `η` the least subnormal and
/// `μ` the least normal `f32`.
///
/// Both solves place the same root of the same `F`, each to its own
/// rounding. Reaching: `F` is smooth and both solves end within a few
/// `ε |u|` of its root (the bracketing solve's secant test is `64 ε |u|`).
/// Sliding: the root is where `σ(x̂(u))` changes sign. `x̂_i` is rounded at
/// `ε |p_i|` (plus `η` among subnormals), which cancels on the surface near
/// the origin, and since `σ` increases in both components, a shift `δ_i` of
/// `x̂_i` moves the crossing by at most `max_i δ_i / q_i` in `u`. `K = 64`
/// covers the few roundings of `σ` and of the own solve's `z_1` intercept
/// (the observed worst is about 4). `2 μ`: the bracketing solve ends on an
/// absolute bracket width of `μ` for `|u|` below it.
fn tolerance(eps: f64, eta: f64, u: f64, p: &SVector<f64, 2>, q2: f64) -> f64 {
    let q = [0.5 * q2 * q2, q2];
    let crossing = ((eps * p[0].abs() + eta) / q[0]).max((eps * p[1].abs() + eta) / q[1]);
    K_TOL * (eps * u.abs() + crossing) + 2.0 * f64::from(f32::MIN_POSITIVE)
}

/// The factor `K` of [`tolerance`].
const K_TOL: f64 = 64.0;

/// Compares the own solve against the bracketing solve along the sampled
/// loop of Ex:Polyakov (redesigned) from every paper initial state over
/// `[0, 11]` (the window, `Tc`, after it), driven by the own solve,
/// plus the samples at and around `Tc` once per run. Each own result must
/// be a root of `F` to the tolerance (`F(u − δ) <= 0 <= F(u + δ)`, checked
/// by two evaluations of the controller), and equal to the bracketing
/// solve's wherever that one is a root too. Returns (samples where the own
/// solve ran or the state was in the resolution floor, samples, samples
/// where the bracketing result is not a root).
fn compare_along_the_loop<T: Real>(h: f64) -> (u32, u32, u32) {
    let (own, hidden) = pair::<T>();
    let a = ImplicitController::new(own, T::of_f64(h)).unwrap();
    let b = ImplicitController::new(hidden, T::of_f64(h)).unwrap();
    let eps = T::EPSILON.as_f64();
    let eta = if eps > f64::EPSILON {
        f64::from(f32::from_bits(1))
    } else {
        f64::from_bits(1)
    };
    let lead = a.horizon().as_f64() * h;
    let (mut used, mut total, mut off) = (0u32, 0u32, 0u32);
    let stride = ((1e-3 / h).round() as usize).max(1);
    for x0 in examples::POLYAKOV_X0 {
        let mut x = SVector::<T, 2>::from(x0.map(T::of_f64));
        let steps = (11.0 / h).round() as usize;
        for k in 0..steps {
            let t = T::of_f64(k as f64 * h);
            let extra = [
                t,
                T::of_f64(10.0),
                T::of_f64(10.0 - 0.5 * h),
                T::of_f64(10.0 + h),
            ];
            let times = if k == steps / 2 {
                &extra[..]
            } else {
                &extra[..1]
            };
            // Every sample at 1e-2 and 1e-3; every tenth at 1e-4, and all
            // twenty on either side of `Tc`.
            let near_tc = (k as f64 * h - 10.0).abs() <= 20.0 * h;
            if k % stride != 0 && !near_tc && k != steps / 2 {
                x = plant(&x, a.control(t, &x), T::of_f64(h));
                continue;
            }
            for &tk in times {
                let sa = a.step(tk, &x);
                let sb = b.step(tk, &x);
                total += 1;
                assert!(sa.u.finite(), "t = {tk:?}, x = {x:?}");
                let mine = sa.evaluations == 1 && sa.converged;
                // In the resolution floor both take the deadbeat row (the
                // bits are compared below): the own solve is not asked.
                used += u32::from(mine || sa.floor);
                let (ua, ub) = (sa.u.as_f64(), sb.u.as_f64());
                let p = a.predict(&x, T::zero()).map(|v| v.as_f64());
                let tol = tolerance(eps, eta, ua.abs().max(ub.abs()), &p, lead);
                let tp = T::of_f64(prediction_time(tk.as_f64(), lead));
                let f = |u: f64| {
                    let u = T::of_f64(u);
                    (u - b.inner().control(tp, &b.predict(&x, u))).as_f64()
                };
                let is_root = |u: f64| f(u - tol) <= 0.0 && f(u + tol) >= 0.0;
                assert!(
                    !mine || is_root(ua),
                    "h = {h}, t = {tk:?}, x = {x:?}: own {ua:e}: F({:e}) = {:e}, F({:e}) = {:e}",
                    ua - tol,
                    f(ua - tol),
                    ua + tol,
                    f(ua + tol)
                );
                if !mine {
                    assert_eq!(ua.to_bits(), ub.to_bits(), "t = {tk:?}, x = {x:?}");
                } else if is_root(ub) {
                    assert!(
                        (ua - ub).abs() <= tol,
                        "h = {h}, x0 = {x0:?}, t = {tk:?}, x = {x:?}: own {ua:e}, \
                         bracketing {ub:e} (tolerance {tol:e}; {sb:?})"
                    );
                } else {
                    off += 1;
                }
            }
            x = plant(&x, a.control(t, &x), T::of_f64(h));
        }
    }
    (used, total, off)
}

#[test]
fn same_root_as_the_bracketing_solve_f64() {
    for h in [1e-2, 1e-3, 1e-4] {
        let (used, total, off) = compare_along_the_loop::<f64>(h);
        println!("f64 h = {h}: own solve {used} of {total}, bracketing off the root {off}");
        // The own solve declines only where `c <= 0` (κ θ h > 1 at the
        // gain's cap, the last samples of the window).
        assert!(used * 100 >= total * 99, "h = {h}: {used} of {total}");
    }
}

#[test]
fn same_root_as_the_bracketing_solve_f32() {
    for h in [1e-2, 1e-3, 1e-4] {
        let (used, total, off) = compare_along_the_loop::<f32>(h);
        println!("f32 h = {h}: own solve {used} of {total}, bracketing off the root {off}");
        assert!(used * 100 >= total * 99, "h = {h}: {used} of {total}");
    }
}

/// Ex:Polyakov autonomous (`u = w(x)`, `ζ = L`): the line is `z0 = p`,
/// `e = q`, `c = 1`, `m = 0`; the same comparison over the loop from every
/// paper initial state, with the same tolerance.
#[test]
fn autonomous_same_root_as_the_bracketing_solve() {
    let law = examples::polyakov_law::<f64>().unwrap();
    for h in [1e-2, 1e-3, 1e-4] {
        let a =
            ImplicitController::new(examples::polyakov_autonomous::<f64>().unwrap(), h).unwrap();
        let b = ImplicitController::new(AutonomousController::new(Opaque(law)), h).unwrap();
        let lead = a.horizon() * h;
        let mut used = 0u32;
        let mut total = 0u32;
        for x0 in examples::POLYAKOV_X0 {
            let mut x = SVector::from(x0);
            for k in 0..(3.0 / h) as usize {
                let t = k as f64 * h;
                let sa = a.step(t, &x);
                let sb = b.step(t, &x);
                total += 1;
                used += u32::from(sa.evaluations == 1);
                let p = a.predict(&x, 0.0);
                let tol = tolerance(f64::EPSILON, f64::from_bits(1), sa.u.abs(), &p, lead);
                assert!(
                    (sa.u - sb.u).abs() <= tol,
                    "h = {h}, t = {t}, x = {x:?}: {} vs {} ({tol:e})",
                    sa.u,
                    sb.u
                );
                x = plant(&x, sb.u, h);
            }
        }
        // c = 1 and e > 0 always: only the uniqueness bound on |z_1| can
        // decline, which the paper's states never reach.
        assert_eq!(used, total, "h = {h}");
    }
}

/// `F(v) = c v − m − w(z0 + e v)` on a line (`w` the law, `sign(0) = 0`).
fn f_on_line(law: &AldanaLopezLaw<f64>, line: &ImplicitLine<f64, 2>, v: f64) -> f64 {
    line.residual(v, law.eval(&line.point(v), line.kappa))
}

/// The sign change of the increasing `F` by bisection, independently of
/// the law's solve: the bracket grows from `m/c` by doubling, then halves
/// until its ends are adjacent doubles.
fn bisect_on_line(law: &AldanaLopezLaw<f64>, line: &ImplicitLine<f64, 2>) -> f64 {
    let centre = line.m / line.c;
    let mut width = 1e-3 * (1.0 + centre.abs());
    let (mut lo, mut hi) = (centre - width, centre + width);
    while f_on_line(law, line, lo) > 0.0 {
        width *= 2.0;
        lo = centre - width;
    }
    while f_on_line(law, line, hi) < 0.0 {
        width *= 2.0;
        hi = centre + width;
    }
    for _ in 0..2000 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f_on_line(law, line, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The uniqueness condition of docs/method.md §7.8.1 from the law's
/// parameters: `c > 0`, `e_2 > 0`, `e_1 >= 0` and
/// `c e_2 > 6 (γ1²/(2 Tc1²)) β1 e_1 |e_2 z0_1 − e_1 z0_2|`.
fn unique(law: &AldanaLopezLaw<f64>, line: &ImplicitLine<f64, 2>) -> bool {
    let p = law.params();
    let cz1 = law.gamma1() * law.gamma1() / (2.0 * p.tc1 * p.tc1);
    let (z0, e) = (line.z0, line.e);
    line.c > 0.0
        && e[1] > 0.0
        && e[0] >= 0.0
        && line.c * e[1] > 6.0 * cz1 * p.beta1 * e[0] * (e[1] * z0[0] - e[0] * z0[1]).abs()
}

/// A value `sign · 10^x`.
fn signed_decade(x: f64, negative: bool) -> f64 {
    let v = 10f64.powf(x);
    if negative {
        -v
    } else {
        v
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Random lines of the window's shape (`e = (s²/2, s)`, `c = 1 − s`,
    /// `m = z0_2`) and of the autonomous shape (`c = 1`, `m = 0`): where the
    /// uniqueness condition holds the solve returns `Some`, and its `v`
    /// is the independent bisection's sign change to the tolerance of
    /// [`tolerance`] in the line's coordinates (`u = v`, `q = e`).
    #[test]
    fn random_lines_match_a_bisection(
        x1 in -6.0f64..2.0, n1: bool,
        x2 in -6.0f64..2.0, n2: bool,
        ls in -5.0f64..-0.05,
        kappa in 1.0f64..1e3,
        window: bool,
    ) {
        let law = examples::polyakov_law::<f64>().unwrap();
        let s = 10f64.powf(ls);
        let z0 = SVector::from([signed_decade(x1, n1), signed_decade(x2, n2)]);
        let e = SVector::from([0.5 * s * s, s]);
        let line = if window {
            ImplicitLine { z0, e, c: 1.0 - s, m: z0[1], kappa }
        } else {
            ImplicitLine { z0, e, c: 1.0, m: 0.0, kappa: 1.0 }
        };
        let got = law.implicit_along(&line);
        if unique(&law, &line) {
            prop_assert!(got.is_some(), "{line:?}");
        }
        if let Some(v) = got {
            prop_assert!(v.is_finite());
            let expected = bisect_on_line(&law, &line);
            let crossing = ((f64::EPSILON * z0[0].abs()) / e[0]).max(f64::EPSILON * z0[1].abs() / e[1]);
            let tol = K_TOL * (f64::EPSILON * v.abs().max(expected.abs()) + crossing) + 1e-300;
            prop_assert!((v - expected).abs() <= tol, "{line:?}: {v:e} vs {expected:e} ({tol:e})");
        }
    }
}

/// Non-finite input, `c <= 0`, `e_2 <= 0` or `e_1 < 0`: the solve
/// declines (the bracketing solve then runs); it never panics.
#[test]
fn declines_what_it_cannot_show_unique() {
    let law = examples::polyakov_law::<f64>().unwrap();
    let good = ImplicitLine {
        z0: SVector::from([1e-3, -2e-3]),
        e: SVector::from([5e-7, 1e-3]),
        c: 1.0,
        m: 0.0,
        kappa: 1.0,
    };
    assert!(law.implicit_along(&good).is_some());
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..7 {
            let mut line = good;
            match i {
                0 => line.z0[0] = bad,
                1 => line.z0[1] = bad,
                2 => line.e[0] = bad,
                3 => line.e[1] = bad,
                4 => line.c = bad,
                5 => line.m = bad,
                _ => line.kappa = bad,
            }
            // κ = ±inf gives ζ = 0, a finite line: solved; anything else
            // declines.
            let got = law.implicit_along(&line);
            if i == 6 && bad.is_infinite() {
                assert!(got.is_some_and(f64::is_finite), "{line:?}");
            } else {
                assert_eq!(got, None, "{line:?}");
            }
        }
    }
    for (c, e1, e2) in [
        (0.0, 5e-7, 1e-3),
        (-0.5, 5e-7, 1e-3),
        (1.0, -5e-7, 1e-3),
        (1.0, 5e-7, 0.0),
        (1.0, 5e-7, -1e-3),
    ] {
        let line = ImplicitLine {
            c,
            e: SVector::from([e1, e2]),
            ..good
        };
        assert_eq!(law.implicit_along(&line), None, "{line:?}");
    }
    // κ = 0: ζ = L/0 = inf.
    assert_eq!(
        law.implicit_along(&ImplicitLine { kappa: 0.0, ..good }),
        None
    );
    // |z_1| so large that the uniqueness bound fails.
    let far = ImplicitLine {
        z0: SVector::from([1e6, 0.0]),
        e: SVector::from([0.5, 1.0]),
        ..good
    };
    assert!(!unique(&law, &far));
    assert_eq!(law.implicit_along(&far), None);
    // Huge but finite values: `None` or a finite root, never a panic.
    for big in [1e150, 1e300, f64::MAX] {
        let line = ImplicitLine {
            z0: SVector::from([big, -big]),
            ..good
        };
        assert!(law.implicit_along(&line).is_none_or(f64::is_finite));
    }
}

/// `ImplicitController::step` reports the residual `F(u)` of the own
/// solve from one law evaluation: a few ε of `|u|` when reaching; on the
/// surface (sliding) the value on the side `σ(x̂(u))` rounds to, at most
/// the jump `2 κⁿ M`, with `σ(x̂(u))` within rounding of 0.
#[test]
fn step_reports_the_residual() {
    let imp = ImplicitController::new(examples::polyakov::<f64>().unwrap(), 1e-3).unwrap();
    let law = examples::polyakov_law::<f64>().unwrap();
    let (mut sliding, mut reaching) = (0, 0);
    for (t, x) in [
        (1.0, [0.96648985, -0.16769433]),
        (9.99, [9.7e-4, -1.7e-4]),
        (10.5, [9.7e-4, -1.7e-4]),
        (0.0, [1.0, 1.0]),
        (5.0, [-0.3, 0.2]),
        (10.5, [2.0, -1.0]),
    ] {
        let x = SVector::from(x);
        let s = imp.step(t, &x);
        assert_eq!(s.evaluations, 1, "t = {t}");
        assert!(s.converged);
        let kappa = imp.kappa(t + imp.horizon() * 1e-3);
        let xhat = imp.predict(&x, s.u);
        let z = SVector::from([xhat[0], xhat[1] / if t < 10.0 { kappa } else { 1.0 }]);
        let sigma = law.sigma(&z);
        if s.residual.abs() <= 64.0 * f64::EPSILON * s.u.abs() {
            reaching += 1;
        } else {
            sliding += 1;
            let scale = z.amax().max(1e-300);
            assert!(
                sigma.abs() <= 1e-9 * scale.sqrt().max(scale),
                "t = {t}: σ = {sigma:e}"
            );
        }
    }
    assert!(sliding >= 2 && reaching >= 2, "{sliding} {reaching}");
}
