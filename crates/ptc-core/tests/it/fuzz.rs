//! The parameter-and-state fuzz target (proptest): every constructor of
//! ptc-core on hostile parameters, and the per-sample calls of what they
//! build on hostile states and times, in `f64` and `f32`.
//!
//! Hostile means NaN, ±inf, ±0, subnormals of both types, `MIN_POSITIVE`,
//! `±MAX`, magnitudes from 1e-330 to 1e309 (so 1e±300 in `f64` and values
//! beyond `f32::MAX` that round to inf in `f32`), all bit patterns, and
//! times at, just before and just after the window's end `t0 + Tc` (and
//! `t0 + Tc/η`, where `κ` has its pole). The contract checked: a
//! constructor returns a typed error or a value whose `control()` is finite,
//! within `±u_max`, equal to `diagnostics().u`, and nothing panics
//! (docs/method.md §7.3, the output stage).
//!
//! Each property runs proptest's default case count (256, or
//! `PROPTEST_CASES`); each case evaluates several states and times.
//! TESTING.md gives the command for 10⁶ cases.

use nalgebra::SVector;
use proptest::prelude::*;
use ptc_core::design::{self, sampled};
use ptc_core::plant::{
    FeedbackLinearized, LinearFeedback, LinearPlant, NormalForm, NormalFormFeedback,
    PolynomialReference, SineReference, Tracking,
};
use ptc_core::{
    AldanaLopezLaw, AldanaLopezParams, AutonomousController, AuxiliarySystem, BasinLaw,
    BhatBernsteinLaw, Controller, FnLaw, ImplicitController, Law, LinearLaw,
    PredefinedTimeController, Real, TickClock, TickController, TimeBaseGenerator,
};

/// Values every parameter and state is tried with.
const SPECIAL: [f64; 30] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-310,
    f64::MAX,
    f64::MIN,
    1e300,
    -1e300,
    1e-300,
    -1e-300,
    1e154,
    3.4028234663852886e38, // f32::MAX
    -3.4028234663852886e38,
    1e39,
    1.1754943508222875e-38, // f32::MIN_POSITIVE
    1e-40,                  // an f32 subnormal
    1.401298464324817e-45,  // the least f32 subnormal
    f64::EPSILON,
    1.1920928955078125e-7, // f32::EPSILON
    1.0 - f64::EPSILON,
    1e30,
];

/// A hostile `f64`.
fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => prop::sample::select(&SPECIAL[..]),
        3 => -10.0f64..10.0,
        3 => (-330.0f64..309.0, any::<bool>())
            .prop_map(|(e, neg)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) }),
        1 => prop::num::f64::ANY,
    ]
}

/// A parameter: mostly in a usable range, often hostile.
fn param() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 1e-2f64..1e2,
        2 => hostile(),
    ]
}

/// A time relative to a window `[t0, t0 + Tc)`: `Ok(frac)` means
/// `t0 + frac · Tc` (computed in the controller's type), except `Ok(2.0)`,
/// the pole `t0 + Tc/η`; `Err(t)` an absolute time.
fn time() -> impl Strategy<Value = Result<f64, f64>> {
    let fracs = [
        0.0,
        1e-12,
        0.5,
        1.0 - 1e-7,
        1.0 - 1e-15,
        1.0,
        1.0 + 1e-15,
        1.0 + 1e-7,
        2.0,
        -1e-7,
    ];
    prop_oneof![
        3 => prop::sample::select(fracs.to_vec()).prop_map(Ok),
        1 => (0.0f64..1.0).prop_map(Ok),
        2 => hostile().prop_map(Err),
    ]
}

/// Several hostile `(t, x)` samples for one case.
fn samples<const N: usize>() -> impl Strategy<Value = Vec<(Result<f64, f64>, [f64; N])>> {
    prop::collection::vec((time(), prop::array::uniform(hostile())), 6)
}

/// The time of a sample for a window `[t0, t0 + tc)`, with `t0 + tc` (and
/// the pole `t0 + tc/eta`) formed in `T`.
fn at<T: Real>(t: Result<f64, f64>, t0: T, tc: T, eta: T) -> T {
    match t {
        Ok(2.0) => t0 + tc / eta,
        Ok(f) => t0 + T::of_f64(f) * tc,
        Err(t) => T::of_f64(t),
    }
}

fn state<T: Real, const N: usize>(x: &[f64; N]) -> SVector<T, N> {
    SVector::from(x.map(T::of_f64))
}

/// The per-sample contract of a controller with output limit `u_max`.
fn check<T: Real, const N: usize, C: Controller<T, N>>(
    c: &C,
    t: T,
    x: &SVector<T, N>,
    u_max: T,
) -> Result<(), TestCaseError> {
    let u = c.control(t, x);
    let xs = x.map(|v| v.as_f64());
    prop_assert!(
        u.finite(),
        "u = {} at t = {} x = {:?}",
        u.as_f64(),
        t.as_f64(),
        xs
    );
    prop_assert!(
        u.abs() <= u_max,
        "|u| = {} > {}",
        u.as_f64(),
        u_max.as_f64()
    );
    let d = c.diagnostics(t, x);
    prop_assert!(
        d.u == u,
        "diagnostics u = {} vs control {} at t = {} x = {:?}",
        d.u.as_f64(),
        u.as_f64(),
        t.as_f64(),
        xs
    );
    prop_assert!(
        d.kappa.finite() && d.kappa > T::zero(),
        "kappa {}",
        d.kappa.as_f64()
    );
    prop_assert!(!d.tau.nan() && !d.upsilon.nan());
    prop_assert!(c.kappa(t).finite());
    Ok(())
}

/// Checks `c` (and, when `u_max` is given and valid, `c.with_u_max`) on
/// the samples.
fn check_all<T: Real, const N: usize, C: Controller<T, N>>(
    c: &C,
    gain: &TimeBaseGenerator<T>,
    u_max: T,
    samples: &[(Result<f64, f64>, [f64; N])],
) -> Result<(), TestCaseError> {
    for (t, x) in samples {
        let t = at(*t, gain.t0(), gain.tc(), gain.eta());
        check(c, t, &state(x), u_max)?;
    }
    Ok(())
}

/// A gain from hostile parameters, or `None` if they are rejected.
fn gain<T: Real>(
    tc: f64,
    alpha: f64,
    eta: f64,
    t0: f64,
    kmax: f64,
) -> Option<TimeBaseGenerator<T>> {
    let g = TimeBaseGenerator::new(T::of_f64(tc), T::of_f64(alpha), T::of_f64(eta)).ok()?;
    let g = g.with_t0(T::of_f64(t0)).unwrap_or(g);
    Some(g.with_kappa_max(T::of_f64(kmax)).unwrap_or(g))
}

/// The gains of `(s + r1)(s + r2)(s + r3)`: Hurwitz with every root left of
/// `−min r_i`, computed here by the elementary symmetric polynomials.
fn poly3(r: [f64; 3]) -> [f64; 3] {
    [
        r[0] + r[1] + r[2],
        r[0] * r[1] + r[0] * r[2] + r[1] * r[2],
        r[0] * r[1] * r[2],
    ]
}

/// Roots left of `−3α` for a redesigned linear `w_L0` (Lemma 2), or
/// arbitrary values.
fn gains3() -> impl Strategy<Value = Result<[f64; 3], [f64; 3]>> {
    prop_oneof![
        3 => prop::array::uniform3(-3.0f64..3.0).prop_map(|e| Ok(e.map(|e| 10f64.powf(e)))),
        1 => prop::array::uniform3(hostile()).prop_map(Err),
    ]
}

/// The linear gains: for `Ok(s)`, roots at `3α + s_i`; for `Err(k)`, `k`.
fn linear_gains(g: Result<[f64; 3], [f64; 3]>, alpha: f64) -> [f64; 3] {
    match g {
        Ok(s) => poly3(s.map(|s| 3.0 * alpha + s)),
        Err(k) => k,
    }
}

fn u_max_of<T: Real>(u_max: f64) -> Option<T> {
    let u = T::of_f64(u_max);
    (u.finite() && u > T::zero()).then_some(u)
}

/// A predefined-time controller with `w_L0 = w0`, `w_L = wl`, checked
/// with and without an output limit.
fn check_predefined<T: Real, const N: usize, W0: Law<T, N> + Clone, WL: Law<T, N> + Clone>(
    g: TimeBaseGenerator<T>,
    w0: W0,
    wl: WL,
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; N])],
) -> Result<(), TestCaseError> {
    let Ok(c) = PredefinedTimeController::<T, N, W0, WL>::new(g, w0, wl) else {
        return Ok(());
    };
    check_all(&c, &g, T::MAX, samples)?;
    match (u_max_of::<T>(u_max), c.clone().with_u_max(T::of_f64(u_max))) {
        (Some(m), Ok(cm)) => check_all(&cm, &g, m, samples)?,
        (None, Err(_)) => {}
        (m, r) => prop_assert!(
            false,
            "with_u_max({u_max}): {:?} vs {}",
            m.map(|m| m.as_f64()),
            r.is_ok()
        ),
    }
    Ok(())
}

/// An autonomous controller of `w`, checked with and without a limit.
fn check_autonomous<T: Real, const N: usize, W: Law<T, N> + Clone>(
    w: W,
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; N])],
) -> Result<(), TestCaseError> {
    let g = TimeBaseGenerator::new(T::one(), T::one(), T::one()).unwrap();
    let c = AutonomousController::new(w.clone());
    check_all(&c, &g, T::MAX, samples)?;
    if let Ok(cm) = AutonomousController::new(w).with_u_max(T::of_f64(u_max)) {
        let m = u_max_of::<T>(u_max);
        prop_assert!(m.is_some(), "with_u_max({u_max}) accepted");
        check_all(&cm, &g, m.unwrap(), samples)?;
    }
    Ok(())
}

/// A plant `x_n' = f + g u` with constant, possibly hostile, `f` and `g`.
#[derive(Clone, Copy)]
struct Fixed(f64, f64);
impl<T: Real, const N: usize> NormalForm<T, N> for Fixed {
    fn f(&self, _t: T, _x: &SVector<T, N>) -> T {
        T::of_f64(self.0)
    }
    fn g(&self, _t: T, _x: &SVector<T, N>) -> T {
        T::of_f64(self.1)
    }
}

type Gain = (f64, f64, f64, f64, f64);
fn gain_params() -> impl Strategy<Value = Gain> {
    (
        param(),
        param(),
        prop_oneof![2 => Just(1.0), 2 => 1e-3f64..1.0, 1 => hostile()],
        param(),
        hostile(),
    )
}

fn linear_case<T: Real>(
    (tc, alpha, eta, t0, kmax): Gain,
    k0: Result<[f64; 3], [f64; 3]>,
    kl: Result<[f64; 3], [f64; 3]>,
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; 3])],
) -> Result<(), TestCaseError> {
    let (Ok(w0), Ok(wl)) = (
        LinearLaw::<T, 3>::new(linear_gains(k0, alpha).map(T::of_f64)),
        LinearLaw::<T, 3>::new(linear_gains(kl, 0.0).map(T::of_f64)),
    ) else {
        return Ok(());
    };
    check_autonomous(wl, u_max, samples)?;
    let Some(g) = gain::<T>(tc, alpha, eta, t0, kmax) else {
        return Ok(());
    };
    check_predefined(g, w0, wl, u_max, samples)
}

fn basin_case<T: Real>(
    g: Gain,
    k: Result<[f64; 3], [f64; 3]>,
    eps: (f64, f64, f64, f64),
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; 3])],
) -> Result<(), TestCaseError> {
    let (eps1, eps2, rho, tbbf) = eps;
    let Ok(w) = BasinLaw::<T, 3>::new(
        linear_gains(k, 0.0).map(T::of_f64),
        T::of_f64(eps1),
        T::of_f64(eps2),
    ) else {
        return Ok(());
    };
    let w = w.with_ubst(T::of_f64(tbbf)).unwrap_or(w);
    let w = w.with_rho(T::of_f64(rho)).unwrap_or(w);
    check_autonomous(w, u_max, samples)?;
    let Some(gn) = gain::<T>(g.0, g.1, g.2, g.3, g.4) else {
        return Ok(());
    };
    check_predefined(gn, w, w, u_max, samples)
}

fn aldana_case<T: Real>(
    g: Gain,
    p: [f64; 10],
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; 2])],
) -> Result<(), TestCaseError> {
    let p = p.map(T::of_f64);
    let params = AldanaLopezParams {
        alpha1: p[0],
        beta1: p[1],
        alpha2: p[2],
        beta2: p[3],
        p: p[4],
        q: p[5],
        k: p[6],
        tc1: p[7],
        tc2: p[8],
        l: p[9],
    };
    let Ok(w) = AldanaLopezLaw::<T>::new(params) else {
        return Ok(());
    };
    check_autonomous(w, u_max, samples)?;
    let Some(gn) = gain::<T>(g.0, g.1, g.2, g.3, g.4) else {
        return Ok(());
    };
    check_predefined(gn, w, w, u_max, samples)
}

/// Aldana-López parameters: Ex:Polyakov's (`α1 = α2 = 4`, `β1 = β2 = 1/4`,
/// `p = 1/2`, `q = 3`, `k = 3/2`, `Tc1 = Tc2 = 5`, `L = 1`) each scaled by
/// a factor in `[0.9, 1.1)` (which keeps `k p <= 0.91 < 1 < 3.6 <= k q`),
/// or hostile.
fn aldana_params() -> impl Strategy<Value = [f64; 10]> {
    let base = [4.0, 0.25, 4.0, 0.25, 0.5, 3.0, 1.5, 5.0, 5.0, 1.0];
    prop::array::uniform10(prop_oneof![
        6 => (0.9f64..1.1).prop_map(Ok),
        1 => hostile().prop_map(Err),
    ])
    .prop_map(move |f| {
        let mut v = base;
        for i in 0..10 {
            v[i] = match f[i] {
                Ok(s) => base[i] * s,
                Err(h) => h,
            };
        }
        v
    })
}

fn bhat_fn_case<T: Real>(
    g: Gain,
    a: f64,
    c: (f64, f64, f64),
    u_max: f64,
    samples: &[(Result<f64, f64>, [f64; 2])],
) -> Result<(), TestCaseError> {
    let gn = gain::<T>(g.0, g.1, g.2, g.3, g.4);
    if let Ok(w) = BhatBernsteinLaw::<T, 2>::new(T::of_f64(a)) {
        check_autonomous(w, u_max, samples)?;
        if let Some(gn) = gn {
            check_predefined(gn, w, w, u_max, samples)?;
        }
    }
    // A user law returning hostile values: c0 z_1 + c1 κ + c2.
    let (c0, c1, c2) = (T::of_f64(c.0), T::of_f64(c.1), T::of_f64(c.2));
    let f = move |z: &SVector<T, 2>, k: T| c0 * z[0] + c1 * k + c2;
    let w = FnLaw::new(f);
    let w = w.with_settling_bound(T::of_f64(a)).unwrap_or(w);
    check_autonomous(w, u_max, samples)?;
    if let Some(gn) = gn {
        check_predefined(gn, w, w, u_max, samples)?;
    }
    Ok(())
}

/// Ex:Linear in `T` (`Tc = 10`, `α = 1`, `η = 1`).
fn ex_linear<T: Real>() -> PredefinedTimeController<T, 3, LinearLaw<T, 3>, LinearLaw<T, 3>> {
    ptc_core::examples::linear::<T>().unwrap()
}

fn plants_case<T: Real>(
    a: [f64; 9],
    b: [f64; 3],
    cond: f64,
    fg: (f64, f64, f64),
    reference: [f64; 4],
    samples: &[(Result<f64, f64>, [f64; 3])],
) -> Result<(), TestCaseError> {
    let c = ex_linear::<T>();
    let g = *c.gain();
    let am = nalgebra::SMatrix::<T, 3, 3>::from_row_slice(&a.map(T::of_f64));
    let bv = SVector::<T, 3>::from(b.map(T::of_f64));
    let plants = [
        LinearPlant::new(am, bv),
        LinearPlant::with_max_condition(am, bv, T::of_f64(cond)),
    ];
    for plant in plants.into_iter().flatten() {
        prop_assert!(plant.condition_number().finite());
        let fb = LinearFeedback::new(plant, c);
        check_all(&fb, &g, T::MAX, samples)?;
        for (_, x) in samples {
            let x = state::<T, 3>(x);
            let _ = plant.to_chain(&x);
            let _ = plant.from_chain(&x);
        }
    }
    if let Ok(nf) = NormalFormFeedback::new(Fixed(fg.0, fg.1), T::of_f64(fg.2)) {
        let fl = FeedbackLinearized::new(nf, c);
        check_all(&fl, &g, T::MAX, samples)?;
    }
    let r = reference.map(T::of_f64);
    if let Ok(s) = SineReference::new(r[0], r[1], r[2]) {
        check_all(&Tracking::new(c, s), &g, T::MAX, samples)?;
    }
    if let Ok(p) = PolynomialReference::new(r) {
        check_all(&Tracking::new(c, p), &g, T::MAX, samples)?;
    }
    Ok(())
}

fn implicit_case<T: Real>(
    h: f64,
    theta: f64,
    u_max: f64,
    rel: f64,
    evals: u32,
    samples: &[(Result<f64, f64>, [f64; 3])],
) -> Result<(), TestCaseError> {
    let c = ex_linear::<T>();
    let g = *c.gain();
    let Ok(ic) = ImplicitController::new(c, T::of_f64(h)) else {
        return Ok(());
    };
    let ic = ic.with_horizon(T::of_f64(theta)).unwrap_or(ic);
    let ic = ic.with_tolerance(T::of_f64(rel)).unwrap_or(ic);
    let ic = ic.with_max_evaluations(evals).unwrap_or(ic);
    let ic = ic.with_u_max(T::of_f64(u_max)).unwrap_or(ic);
    let m = ic.u_max();
    prop_assert!(m.finite() && m > T::zero());
    for (t, x) in samples {
        let t = at(*t, g.t0(), g.tc(), g.eta());
        let x = state::<T, 3>(x);
        let u = ic.control(t, &x);
        prop_assert!(u.finite() && u.abs() <= m, "implicit u = {}", u.as_f64());
        let s = ic.step(t, &x);
        prop_assert!(
            s.u == u,
            "step u = {} vs control {}",
            s.u.as_f64(),
            u.as_f64()
        );
    }
    Ok(())
}

fn tick_case<T: Real>(
    hz: u32,
    armed: u64,
    nows: [u64; 4],
    samples: &[(Result<f64, f64>, [f64; 3])],
) -> Result<(), TestCaseError> {
    let Ok(mut tc) = TickController::new(ex_linear::<T>(), hz) else {
        return Ok(());
    };
    tc.arm(armed);
    for (now, (_, x)) in nows.iter().zip(samples) {
        let x = state::<T, 3>(x);
        let u = tc.control(*now, x);
        prop_assert!(u.finite(), "tick u = {} at {now}", u.as_f64());
        prop_assert!(tc.diagnostics(*now, x).u == u);
        let ue = tc.control_elapsed(*now, x);
        prop_assert!(ue.finite());
        prop_assert!(tc.diagnostics_elapsed(*now, x).u == ue);
    }
    Ok(())
}

proptest! {
    #[test]
    fn fuzz_time_base_generator(g in gain_params(), ts in prop::collection::vec(time(), 8)) {
        fn each<T: Real>(g: Gain, ts: &[Result<f64, f64>]) -> Result<(), TestCaseError> {
            let Some(gn) = gain::<T>(g.0, g.1, g.2, g.3, g.4) else { return Ok(()) };
            let kmax = gn.kappa_max();
            prop_assert!(kmax.finite() && kmax > T::zero());
            if let Some(b) = gn.bound() {
                prop_assert!(!b.nan());
            }
            for t in ts {
                let t = at(*t, gn.t0(), gn.tc(), gn.eta());
                let k = gn.kappa(t);
                prop_assert!(k.finite() && k > T::zero() && k <= kmax.max(T::one()), "kappa {}", k.as_f64());
                let kd = gn.kappa_dot(t);
                prop_assert!(kd.finite() && kd >= T::zero(), "kappa_dot {}", kd.as_f64());
                prop_assert!(!gn.tau(t).nan());
                let _ = gn.phase(t);
                // y_i = x_i κ^−(i−1) may overflow for a tiny κ: only no panic.
                let _ = gn.omega_inv(t, &SVector::<T, 3>::repeat(T::one()));
            }
            Ok(())
        }
        each::<f64>(g, &ts)?;
        each::<f32>(g, &ts)?;
    }

    #[test]
    fn fuzz_auxiliary_and_clock(alpha in param(), hz in any::<u32>(), tc in param(), ks in prop::array::uniform4(any::<u64>())) {
        // Q has entries α^(i−1): it overflows for α^(N−1) > MAX, which the
        // constructor accepts (the gain built on such an α is rejected).
        if let Ok(a) = AuxiliarySystem::<f64, 4>::new(alpha) {
            let _ = a.upsilon_from(1.0, &a.to_z(&SVector::repeat(1.0)));
        }
        if let Ok(a) = AuxiliarySystem::<f32, 3>::new(alpha as f32) {
            let _ = a.upsilon_from(1.0, &a.to_z(&SVector::repeat(1.0)));
        }
        if let Ok(c) = TickClock::<f32>::new(hz, tc as f32) {
            for k in ks {
                let _ = c.phase(k);
                if let Some(e) = c.elapsed_in_window(k) {
                    prop_assert!(e.is_finite() && e >= 0.0);
                }
            }
        }
    }

    #[test]
    fn fuzz_linear_controller(g in gain_params(), k0 in gains3(), kl in gains3(), u_max in param(),
                              s in samples::<3>()) {
        linear_case::<f64>(g, k0, kl, u_max, &s)?;
        linear_case::<f32>(g, k0, kl, u_max, &s)?;
    }

    #[test]
    fn fuzz_basin_controller(g in gain_params(), k in gains3(),
                             eps in (prop_oneof![3 => 0.01f64..0.99, 1 => hostile()], param(), param(), param()),
                             u_max in param(), s in samples::<3>()) {
        basin_case::<f64>(g, k, eps, u_max, &s)?;
        basin_case::<f32>(g, k, eps, u_max, &s)?;
    }

    #[test]
    fn fuzz_aldana_lopez_controller(g in gain_params(), p in aldana_params(), u_max in param(),
                                    s in samples::<2>()) {
        aldana_case::<f64>(g, p, u_max, &s)?;
        aldana_case::<f32>(g, p, u_max, &s)?;
    }

    #[test]
    fn fuzz_bhat_bernstein_and_user_law(g in gain_params(), a in param(), c in (hostile(), hostile(), hostile()),
                                        u_max in param(), s in samples::<2>()) {
        bhat_fn_case::<f64>(g, a, c, u_max, &s)?;
        bhat_fn_case::<f32>(g, a, c, u_max, &s)?;
    }

    #[test]
    fn fuzz_plants(a in prop::array::uniform9(param()), b in prop::array::uniform3(param()), cond in param(),
                   fg in (hostile(), hostile(), param()), r in prop::array::uniform4(param()),
                   s in samples::<3>()) {
        plants_case::<f64>(a, b, cond, fg, r, &s)?;
        plants_case::<f32>(a, b, cond, fg, r, &s)?;
    }

    #[test]
    fn fuzz_implicit_controller(h in param(), theta in prop_oneof![1.0f64..16.0, hostile()], u_max in param(),
                                rel in prop_oneof![1e-15f64..1e-2, hostile()], evals in 0u32..64,
                                s in samples::<3>()) {
        implicit_case::<f64>(h, theta, u_max, rel, evals, &s)?;
        implicit_case::<f32>(h, theta, u_max, rel, evals, &s)?;
    }

    #[test]
    fn fuzz_tick_controller(hz in prop_oneof![Just(1000u32), any::<u32>()], armed in any::<u64>(),
                            nows in prop::array::uniform4(any::<u64>()), s in samples::<3>()) {
        tick_case::<f64>(hz, armed, nows, &s)?;
        tick_case::<f32>(hz, armed, nows, &s)?;
    }

    /// The design helpers return a typed error or a value in their
    /// documented range, valid for the constructors.
    #[test]
    fn fuzz_design_helpers(tc in param(), alpha in param(), t_f in param(), t_hat in param(), target in param(),
                           h in param(), safety in param()) {
        if let Ok(e) = design::eta(alpha, t_f) {
            prop_assert!((f64::MIN_POSITIVE..=1.0).contains(&e), "eta = {e}");
            if let Ok(g) = TimeBaseGenerator::new(tc, alpha, e) {
                prop_assert!(g.eta() == e);
            }
        }
        if let Ok(Some(b)) = design::gain_bound(tc, alpha, t_f) {
            // (exp(α T_f) − 1)/(α Tc) may underflow to 0 for T_f → 0, Tc → MAX.
            prop_assert!(b.is_finite() && b >= 0.0, "gain_bound = {b}");
        }
        if let Ok(u) = design::least_ubst(tc, alpha, t_f, t_hat) {
            prop_assert!(u.is_finite() && u >= 0.0 && u <= tc, "least_ubst = {u}");
        }
        if let Ok(sl) = design::slack(tc, alpha, t_f, t_hat) {
            prop_assert!(sl.is_finite() && sl >= 0.0 && sl <= tc, "slack = {sl}");
        }
        if let Ok(a) = design::alpha_for_gain_budget(tc, t_f, target) {
            prop_assert!(a.is_finite() && a > 0.0, "alpha_for_gain_budget = {a}");
            let e = design::eta(a, t_f);
            prop_assert!(e.is_ok(), "eta of alpha_for_gain_budget: {e:?}");
            // α Tc/η may still overflow for Tc near MAX: the gain's own
            // typed error then.
            let _ = TimeBaseGenerator::new(tc, a, e.unwrap());
        }
        if let Ok(a) = design::alpha_for_slack(tc, t_f, t_hat, target) {
            prop_assert!(a.is_finite() && a > 0.0, "alpha_for_slack = {a}");
            let e = design::eta(a, t_f);
            prop_assert!(e.is_ok(), "eta of alpha_for_slack: {e:?}");
            let _ = TimeBaseGenerator::new(tc, a, e.unwrap());
        }
        if let Ok(k) = sampled::kappa_cap(alpha, h, safety) {
            prop_assert!(k.is_finite() && k >= f64::MIN_POSITIVE, "kappa_cap = {k}");
        }
    }
}
