//! The laws w_L0 (docs/method.md §5) against direct transcriptions, the redesigned
//! controller against `κⁿ υ(Ω⁻¹ x)` computed here, `w_L` outside the window,
//! the design helpers against closed forms, and the `Error` messages.
//!
//! Tolerance for a law value: each term is a few correctly rounded
//! operations (powf is within 1 ulp), so the sum is within ~10 eps of the
//! sum of the terms' absolute values `S`; we allow `1e-13 S` (≈ 450 eps),
//! and for the controller, whose κ goes through `1/κ` and its `n`-th power,
//! `1e-11 S` (cond of κ ≤ 100 on the sampled times, times n = 3).

use crate::common::sig_ref;
use nalgebra::SVector;
use ptc_core::real::{sig, sign};
use ptc_core::{
    design, examples, AldanaLopezLaw, AldanaLopezParams, BasinLaw, Controller, Error, Law,
    LinearLaw, TimeBaseGenerator,
};

/// (value, scale) of the Basin law, transcribed from docs/method.md §5 (T2 corrected).
fn basin_ref<const N: usize>(k: [f64; N], e1: f64, e2: f64, rho: f64, z: &[f64; N]) -> (f64, f64) {
    let n = N as f64;
    let (mut w, mut s) = (0.0, 0.0);
    for i in 1..=N {
        let im1 = (i - 1) as f64;
        let arg = z[i - 1] / rho.powi(i as i32 - 1);
        let g = sig_ref(arg, (n - n * e1) / (n - im1 * e1))
            + sig_ref(arg, (n + n * e2) / (n + im1 * e2));
        let term = -k[N - i] * g * rho.powi(N as i32);
        w += term;
        s += term.abs();
    }
    (w, s)
}

const ZS: [[f64; 3]; 6] = [
    [1.0, 2.0, 3.0],
    [-0.3, 5.0, -40.0],
    [1e-3, -1e-5, 7.0],
    [100.0, -250.0, 1e4],
    [0.0, 0.0, 0.0],
    [0.0, -2.0, 0.0],
];

#[test]
fn sig_and_sign_at_zero() {
    for p in [0.0, 0.1, 0.5, 1.0, 3.0, 1e-9] {
        assert_eq!(sig(0.0f64, p), 0.0);
        assert_eq!(sig(-0.0f64, p), 0.0);
        assert_eq!(sig(0.0f32, p as f32), 0.0);
        assert_eq!(sig(-8.0f64, 1.0 / 3.0 * 3.0), -8.0);
    }
    assert_eq!(sig(-8.0f64, 1.0 / 3.0), -(8f64.powf(1.0 / 3.0)));
    assert_eq!(sig(2.0f64, 1.0), 2.0);
    assert_eq!(sign(0.0f64), 0.0);
    assert_eq!(sign(-0.0f64), 0.0);
    assert_eq!(sign(f64::NAN), 0.0);
    assert_eq!(sign(-3.0f64), -1.0);
    assert_eq!(sign(1e-300f64), 1.0);
    assert_eq!(sign(0.0f32), 0.0);
}

#[test]
fn linear_law_formula() {
    let w = LinearLaw::<f64, 3>::new([21.0, 134.75, 257.25]).unwrap();
    for z in ZS {
        let want = -257.25 * z[0] - 134.75 * z[1] - 21.0 * z[2];
        let s = 257.25 * z[0].abs() + 134.75 * z[1].abs() + 21.0 * z[2].abs();
        assert!((w.eval(&SVector::from(z), 1.0) - want).abs() <= 1e-13 * s);
        assert_eq!(
            w.eval(&SVector::from(z), 1.0),
            w.eval(&SVector::from(z), 123.0)
        );
    }
    assert_eq!(
        w.linear_row().unwrap(),
        SVector::from([-257.25, -134.75, -21.0])
    );
}

#[test]
fn basin_law_formula() {
    let (e1, e2) = (3.0 / 22.0, 3.0 / 18.0);
    for rho in [1.0, 578.38 / 15.0, 0.5] {
        let w = BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], e1, e2)
            .unwrap()
            .with_rho(rho)
            .unwrap();
        for z in ZS {
            let (want, s) = basin_ref([3.0, 3.0, 1.0], e1, e2, rho, &z);
            let got = w.eval(&SVector::from(z), 1.0);
            assert!(
                (got - want).abs() <= 1e-13 * s,
                "rho {rho}, z {z:?}: {got} vs {want}"
            );
            assert!(!got.is_nan());
        }
    }
    let w = examples::basin_law::<f64>(578.38 / 15.0).unwrap();
    assert!((w.settling_bound().unwrap() - 15.0).abs() < 1e-12);
    assert_eq!(w.eval(&SVector::from([0.0; 3]), 1.0), 0.0);
    // n = 2 too
    let w2 = BasinLaw::<f64, 2>::new([3.0, 2.0], 0.2, 0.3)
        .unwrap()
        .with_rho(2.0)
        .unwrap();
    let (want, s) = basin_ref([3.0, 2.0], 0.2, 0.3, 2.0, &[0.7, -1.3]);
    assert!((w2.eval(&SVector::from([0.7, -1.3]), 1.0) - want).abs() <= 1e-13 * s);
}

struct Al {
    a1: f64,
    b1: f64,
    a2: f64,
    b2: f64,
    p: f64,
    q: f64,
    k: f64,
    t1: f64,
    t2: f64,
    l: f64,
}

const PAPER: Al = Al {
    a1: 4.0,
    b1: 0.25,
    a2: 4.0,
    b2: 0.25,
    p: 0.5,
    q: 3.0,
    k: 1.5,
    t1: 5.0,
    t2: 5.0,
    l: 1.0,
};

impl Al {
    fn law(&self) -> AldanaLopezLaw<f64> {
        AldanaLopezLaw::new(AldanaLopezParams {
            alpha1: self.a1,
            beta1: self.b1,
            alpha2: self.a2,
            beta2: self.b2,
            p: self.p,
            q: self.q,
            k: self.k,
            tc1: self.t1,
            tc2: self.t2,
            l: self.l,
        })
        .unwrap()
    }
    fn gammas(&self) -> (f64, f64) {
        let g1 = libm::tgamma(0.25).powi(2) / (2.0 * self.a1.sqrt() * libm::tgamma(0.5))
            * (self.a1 / self.b1).powf(0.25);
        let mp = (1.0 - self.k * self.p) / (self.q - self.p);
        let mq = (self.k * self.q - 1.0) / (self.q - self.p);
        let g2 = libm::tgamma(mp) * libm::tgamma(mq)
            / (self.a2.powf(self.k) * libm::tgamma(self.k) * (self.q - self.p))
            * (self.a2 / self.b2).powf(mp);
        (g1, g2)
    }
    /// (sigma, scale of sigma)
    fn sigma(&self, z: &[f64; 2]) -> (f64, f64) {
        let (g1, _) = self.gammas();
        let c = 2.0 * g1 * g1 / (self.t1 * self.t1);
        let inner = sig_ref(z[1], 2.0) + c * (self.a1 * z[0] + self.b1 * sig_ref(z[0], 3.0));
        let sc = z[1] * z[1] + c * (self.a1 * z[0].abs() + self.b1 * z[0].abs().powi(3));
        (z[1] + sig_ref(inner, 0.5), z[1].abs() + sc.sqrt())
    }
    /// (w, scale of w), with zeta = L kappa^-2
    fn w(&self, z: &[f64; 2], kappa: f64) -> (f64, f64) {
        let (g1, g2) = self.gammas();
        let (s, _) = self.sigma(z);
        let m = s.abs();
        let reach =
            g2 / self.t2 * (self.a2 * m.powf(self.p) + self.b2 * m.powf(self.q)).powf(self.k);
        let zeta = self.l * kappa.powi(-2);
        let mag = reach
            + g1 * g1 / (2.0 * self.t1 * self.t1) * (self.a1 + 3.0 * self.b1 * z[0] * z[0])
            + zeta;
        (-mag * sign_ref(s), mag)
    }
}

fn sign_ref(s: f64) -> f64 {
    if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[test]
fn aldana_lopez_sigma_and_w() {
    let other = Al {
        a1: 1.0,
        b1: 2.0,
        a2: 0.5,
        b2: 3.0,
        p: 0.3,
        q: 2.0,
        k: 1.0,
        t1: 2.0,
        t2: 3.0,
        l: 0.5,
    };
    for al in [PAPER, other] {
        let law = al.law();
        let (g1, g2) = al.gammas();
        assert!((law.gamma1() / g1 - 1.0).abs() < 1e-14 && (law.gamma2() / g2 - 1.0).abs() < 1e-14);
        for z in [
            [1.0, 1.0],
            [10.0, -10.0],
            [-100.0, 100.0],
            [0.01, -0.3],
            [0.0, 2.0],
            [-3.0, 0.0],
        ] {
            let (s, ss) = al.sigma(&z);
            let got = law.sigma(&SVector::from(z));
            // sqrt halves the relative error of its argument: 1e-13 of the scale
            assert!((got - s).abs() <= 1e-13 * ss, "sigma {z:?}: {got} vs {s}");
            assert!(s.abs() > 1e-6 * ss, "test point too close to sigma = 0");
            for kappa in [1.0, 2.0, 100.0, 1e6] {
                let (w, ws) = al.w(&z, kappa);
                let got = law.eval(&SVector::from(z), kappa);
                // |sigma|^q with q = 3 amplifies sigma's relative error 3 k times
                assert!(
                    (got - w).abs() <= 1e-12 * ws,
                    "w {z:?} kappa {kappa}: {got} vs {w}"
                );
            }
        }
        // at the origin: sigma = 0, sign(0) = 0, w = 0 (never NaN)
        assert_eq!(law.sigma(&SVector::from([0.0, 0.0])), 0.0);
        assert_eq!(law.eval(&SVector::from([0.0, 0.0]), 1.0), 0.0);
        assert_eq!(
            law.switching(&SVector::from([1.0, 1.0])),
            Some(law.sigma(&SVector::from([1.0, 1.0])))
        );
        assert_eq!(law.settling_bound(), Some(al.t1 + al.t2));
    }
}

#[test]
fn redesigned_basin_matches_kappa_n_upsilon() {
    let ctrl = examples::basin::<f64>().unwrap();
    let (tc, eta) = (65.0, 1.0 - (-15.0f64).exp());
    let rho = 578.38 / 15.0;
    let (e1, e2) = (3.0 / 22.0, 3.0 / 18.0);
    for x in examples::BASIN_X0
        .iter()
        .chain([[0.3, -0.2, 0.1], [-50.0, 3.0, 1e3]].iter())
    {
        for t in [0.0, 1.0, 10.0, 32.5, 50.0, 60.0, 64.0, 64.35] {
            let k = eta / (tc - eta * t); // alpha = 1
            let y = [x[0], x[1] / k, x[2] / (k * k)];
            let z = [y[0], y[1], y[2] - y[1]]; // Q^-1 for n = 3, alpha = 1
            let (w, ws) = basin_ref([3.0, 3.0, 1.0], e1, e2, rho, &z);
            let ups = w + 2.0 * z[1] + 3.0 * z[2]; // + a3 z1 + a2 z2 + a1 z3, a = (3, 2, 0)
            let s = k.powi(3) * (ws + 2.0 * z[1].abs() + 3.0 * z[2].abs());
            let u_ref = k.powi(3) * ups;
            let u = ctrl.control(t, &SVector::from(*x));
            assert!(
                (u - u_ref).abs() <= 1e-11 * s,
                "x {x:?} t {t}: {u} vs {u_ref}"
            );
            let d = ctrl.diagnostics(t, &SVector::from(*x));
            assert_eq!(d.u, u);
            assert!((d.upsilon - ups).abs() <= 1e-11 * s / k.powi(3));
        }
        // w_L = -6x1 - 11x2 - 6x3 after Tc and before t0
        let wl = -6.0 * x[0] - 11.0 * x[1] - 6.0 * x[2];
        for t in [65.0, 100.0, -1.0] {
            let u = ctrl.control(t, &SVector::from(*x));
            assert!(
                (u - wl).abs() <= 1e-14 * (6.0 * x[0].abs() + 11.0 * x[1].abs() + 6.0 * x[2].abs())
            );
        }
    }
}

#[test]
fn redesigned_polyakov_matches_kappa_n_upsilon() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    let (tc, eta) = (10.0, 1.0 - (-10.0f64).exp());
    for x in examples::POLYAKOV_X0
        .iter()
        .chain([[-2.0, 0.5], [0.1, -3.0]].iter())
    {
        for t in [0.0, 0.5, 2.0, 5.0, 8.0, 9.5, 9.9] {
            let k = eta / (tc - eta * t);
            let z = [x[0], x[1] / k]; // Q = I for n = 2
            let (s, ss) = PAPER.sigma(&z);
            if s.abs() < 1e-6 * ss {
                continue; // sign() may legitimately differ at the switching surface
            }
            let (w, ws) = PAPER.w(&z, k); // zeta = L kappa^-2 (T4)
            let u_ref = k * k * (w + z[1]); // + a2 z1 + a1 z2, a = (1, 0)
            let u = ctrl.control(t, &SVector::from(*x));
            let scale = k * k * (ws + z[1].abs());
            assert!(
                (u - u_ref).abs() <= 1e-11 * scale,
                "x {x:?} t {t}: {u} vs {u_ref}"
            );
            // kappa^2 zeta = L: the disturbance-rejection term in u is exactly L
        }
        // after Tc: the autonomous law with zeta = L
        let (s, ss) = PAPER.sigma(x);
        if s.abs() > 1e-6 * ss {
            let (w, ws) = PAPER.w(x, 1.0);
            for t in [10.0, 20.0, -0.5] {
                let u = ctrl.control(t, &SVector::from(*x));
                assert!((u - w).abs() <= 1e-12 * ws, "after Tc: {u} vs {w}");
            }
        }
    }
}

#[test]
fn design_helpers_closed_forms() {
    for (alpha, tf, tc) in [
        (1.0, 15.0, 65.0),
        (1.0, 10.0, 10.0),
        (0.3, 2.0, 1.0),
        (5.0, 0.1, 3.0),
    ] {
        let eta = design::eta(alpha, tf).unwrap();
        let want = 1.0 - (-alpha * tf).exp();
        assert!(
            (eta - want).abs() <= 2.0 * f64::EPSILON,
            "eta {eta} vs {want}"
        );
        let b = design::gain_bound(tc, alpha, tf).unwrap().unwrap();
        let want_b = ((alpha * tf).exp() - 1.0) / (alpha * tc);
        // exp(x) - 1 loses ~eps/(1 - e^-x) relative for small x
        let tol = 4.0 * f64::EPSILON * (1.0 + 1.0 / (1.0 - (-alpha * tf).exp()));
        assert!((b / want_b - 1.0).abs() <= tol, "bound {b} vs {want_b}");
        // = eta/(alpha Tc (1 - eta)) = TimeBaseGenerator::bound
        let g = TimeBaseGenerator::new(tc, alpha, eta).unwrap();
        let gb = g.bound().unwrap();
        // 1 - eta carries eps/(1 - eta) relative error
        assert!(
            (gb / b - 1.0).abs() <= 4.0 * f64::EPSILON / (1.0 - eta) + tol,
            "{gb} vs {b}"
        );
        for t_hat in [tf, 0.5 * tf, 0.1 * tf] {
            let lu = design::least_ubst(tc, alpha, tf, t_hat).unwrap();
            let want = tc / eta * (1.0 - (-alpha * t_hat).exp());
            assert!(
                (lu - want).abs()
                    <= 8.0 * f64::EPSILON * tc / eta.min(1.0) / (alpha * t_hat).min(1.0)
            );
            let s = design::slack(tc, alpha, tf, t_hat).unwrap();
            assert!((s - (tc - want)).abs() <= 16.0 * f64::EPSILON * tc / (alpha * t_hat).min(1.0));
            assert!(s >= -1e-12 * tc);
        }
        assert!(design::slack(tc, alpha, tf, tf).unwrap().abs() <= 1e-12 * tc);
        assert!(design::least_ubst(tc, alpha, tf, 1.01 * tf).is_err());
    }
    assert_eq!(design::eta(1.0, f64::INFINITY).unwrap(), 1.0);
    assert_eq!(design::gain_bound(10.0, 1.0, f64::INFINITY).unwrap(), None);
    assert!(
        design::eta(1.0, 0.0).is_err()
            && design::eta(1.0, f64::NAN).is_err()
            && design::eta(0.0, 1.0).is_err()
    );
}

#[test]
fn design_inverse_relations() {
    for (tc, tf, budget) in [(10.0, 10.0, 100.0), (65.0, 15.0, 1e4), (1.0, 2.0, 2.5)] {
        let a = design::alpha_for_gain_budget(tc, tf, budget).unwrap();
        let b = design::gain_bound(tc, a, tf).unwrap().unwrap();
        assert!(
            b <= budget * (1.0 + 1e-12) && (b / budget - 1.0).abs() < 1e-10,
            "{b} vs {budget}"
        );
        // the largest such alpha: a bit more exceeds the budget
        assert!(
            design::gain_bound(tc, a * (1.0 + 1e-9), tf)
                .unwrap()
                .unwrap()
                > budget
        );
        // infeasible below the infimum T_f/Tc
        assert!(matches!(
            design::alpha_for_gain_budget(tc, tf, 0.99 * tf / tc),
            Err(Error::Infeasible { name: "budget", .. })
        ));
    }
    for (tc, tf, t_hat, target) in [
        (10.0, 10.0, 4.0, 0.5),
        (65.0, 15.0, 3.0, 1.0),
        (1.0, 5.0, 1.0, 0.01),
    ] {
        let a = design::alpha_for_slack(tc, tf, t_hat, target).unwrap();
        let s = design::slack(tc, a, tf, t_hat).unwrap();
        assert!(
            s <= target * (1.0 + 1e-9) && (s / target - 1.0).abs() < 1e-9,
            "{s} vs {target}"
        );
        // the smallest such alpha: a bit less leaves more slack
        assert!(design::slack(tc, a * (1.0 - 1e-7), tf, t_hat).unwrap() > target);
        // infeasible: already within target at alpha -> 0, s(0+) = Tc (1 - T^/T_f)
        let s0 = tc * (1.0 - t_hat / tf);
        assert!(matches!(
            design::alpha_for_slack(tc, tf, t_hat, 1.01 * s0),
            Err(Error::Infeasible { name: "target", .. })
        ));
    }
}

fn msg(e: Error) -> String {
    e.to_string()
}

#[test]
fn error_messages_name_the_parameter() {
    let m = msg(TimeBaseGenerator::<f64>::new(-1.0, 1.0, 1.0).unwrap_err());
    assert!(m.contains("`tc`") && m.contains("> 0"), "{m}");
    let m = msg(TimeBaseGenerator::<f64>::new(1.0, f64::NAN, 1.0).unwrap_err());
    assert!(m.contains("`alpha`") && m.contains("finite"), "{m}");
    let m = msg(TimeBaseGenerator::<f64>::new(1.0, 1.0, 1.5).unwrap_err());
    assert!(m.contains("`eta`") && m.contains("(0, 1]"), "{m}");
    let m = msg(TimeBaseGenerator::<f64>::new(1.0, 1.0, 1.0)
        .unwrap()
        .with_kappa_max(0.5)
        .unwrap_err());
    assert!(m.contains("`kappa_max`"), "{m}");
    let m = msg(LinearLaw::<f64, 2>::new([-1.0, 1.0]).unwrap_err());
    assert!(m.contains("`k`") && m.contains("Hurwitz"), "{m}");
    let m = msg(LinearLaw::<f64, 2>::new([f64::INFINITY, 1.0]).unwrap_err());
    assert!(m.contains("`k`") && m.contains("finite"), "{m}");
    let m = msg(BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 1.5, 0.1).unwrap_err());
    assert!(m.contains("`eps1`") && m.contains("(0, 1)"), "{m}");
    let m = msg(BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 0.1, 0.1)
        .unwrap()
        .with_rho(0.0)
        .unwrap_err());
    assert!(m.contains("`rho`"), "{m}");
    let base = AldanaLopezParams {
        alpha1: 4.0,
        beta1: 0.25,
        alpha2: 4.0,
        beta2: 0.25,
        p: 0.5,
        q: 3.0,
        k: 1.5,
        tc1: 5.0,
        tc2: 5.0,
        l: 1.0,
    };
    let m = msg(AldanaLopezLaw::<f64>::new(AldanaLopezParams { p: 0.7, ..base }).unwrap_err());
    assert!(m.contains("`p`") && m.contains("k*p < 1"), "{m}");
    let m = msg(AldanaLopezLaw::<f64>::new(AldanaLopezParams { q: 0.6, ..base }).unwrap_err());
    assert!(m.contains("`q`") && m.contains("k*q > 1"), "{m}");
    let m = msg(AldanaLopezLaw::<f64>::new(AldanaLopezParams { l: -1.0, ..base }).unwrap_err());
    assert!(m.contains("`l`"), "{m}");
    let m = msg(AldanaLopezLaw::<f64>::new(AldanaLopezParams { beta2: 0.0, ..base }).unwrap_err());
    assert!(m.contains("`beta2`"), "{m}");
    // the root condition and eta
    let gain = TimeBaseGenerator::new(10.0, 1.0, 1.0).unwrap();
    let r = ptc_core::PredefinedTimeController::<f64, 2, _, _>::new(
        gain,
        LinearLaw::new([3.0, 2.0]).unwrap(),
        LinearLaw::new([3.0, 2.0]).unwrap(),
    );
    let m = msg(r.err().unwrap());
    assert!(
        m.contains("`k`") && m.contains("-2") && m.contains("Lemma 2"),
        "{m}"
    );
    let gain = TimeBaseGenerator::new(65.0, 1.0, 0.5).unwrap();
    let r = ptc_core::PredefinedTimeController::new(
        gain,
        examples::basin_law::<f64>(578.38 / 15.0).unwrap(),
        examples::linear_post_law().unwrap(),
    );
    let m = msg(r.err().unwrap());
    assert!(m.contains("`eta`"), "{m}");
    let m = msg(ptc_core::AuxiliarySystem::<f64, 0>::new(1.0).unwrap_err());
    assert!(m.contains("n = 0"), "{m}");
    let m = msg(design::alpha_for_gain_budget(10.0, 10.0, 0.5).unwrap_err());
    assert!(m.contains("`budget`"), "{m}");
}

/// `FixedPow` against `powf` in f64 and f32: integer exponents 1..=4 and
/// half-integers 1/2..=7/2 by products and one `sqrt` are within
/// `(n + 1/2) ε` of the exact power (one rounding per product, `sqrt`
/// correctly rounded), `powf` within about 1 ulp: we allow `(n + 2) ε`
/// relative (n = the integer part), over `m` and `m^e` in the normal range
/// (`[1e-290, 1e290]` in f64, `[1e-35, 1e35]` in f32). Other exponents go
/// to `powf` itself (equal bit for bit). Never ∞ where `powf` is finite
/// (the overflow threshold), `0^e = 0`, NaN gives NaN.
#[test]
fn fixed_pow_matches_powf() {
    use ptc_core::real::FixedPow;
    let exps = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0];
    for e in exps {
        let n = libm::trunc(e);
        let p = FixedPow::<f64>::new(e);
        let tol = (n + 2.0) * f64::EPSILON;
        let (lo, hi) = ((-290.0 / e).max(-290.0), (290.0 / e).min(290.0));
        let mut worst = 0.0f64;
        for i in 0..=20_000 {
            let m = 10f64.powf(lo + (hi - lo) * i as f64 / 20_000.0);
            let (got, want) = (p.of(m), m.powf(e));
            let rel = ((got - want) / want).abs();
            worst = worst.max(rel / f64::EPSILON);
            assert!(rel <= tol, "f64 e = {e}, m = {m:e}: {got:e} vs {want:e}");
        }
        assert!(worst <= n + 2.0, "f64 e = {e}: worst {worst} eps");
        let pf = FixedPow::<f32>::new(e as f32);
        let tolf = (n as f32 + 2.0) * f32::EPSILON;
        let (lo, hi) = ((-35.0 / e).max(-35.0), (35.0 / e).min(35.0));
        for i in 0..=20_000 {
            let m = 10f64.powf(lo + (hi - lo) * i as f64 / 20_000.0) as f32;
            let (got, want) = (pf.of(m), m.powf(e as f32));
            let rel = ((got - want) / want).abs();
            assert!(rel <= tolf, "f32 e = {e}, m = {m:e}: {got:e} vs {want:e}");
        }
        // Edges.
        assert_eq!(p.of(0.0), 0.0);
        assert!(p.of(f64::NAN).is_nan());
        assert_eq!(p.of(f64::INFINITY), f64::INFINITY);
        let edge = f64::MAX.powf(1.0 / e);
        for m in [
            edge,
            edge * (1.0 - 4.0 * f64::EPSILON),
            edge * (1.0 + 4.0 * f64::EPSILON),
        ] {
            let want = m.powf(e);
            let got = p.of(m);
            assert!(
                !want.is_finite() || got.is_finite(),
                "e = {e}, m = {m:e}: {got:e}"
            );
        }
    }
    for e in [0.3, 0.7, 1.25, 4.5, 5.0, 7.0 / 3.0] {
        let p = FixedPow::<f64>::new(e);
        for m in [1e-200, 0.3, 1.0, 7.5, 1e100] {
            assert_eq!(p.of(m).to_bits(), m.powf(e).to_bits(), "general e = {e}");
        }
    }
}

/// The Aldana-López law with `FixedPow` powers and `sqrt` for `sig(·, 1/2)`
/// against its `powf` transcription (docs/method.md §5, T4: `ζ = L κ⁻²`) at Ex:Polyakov's
/// exponents (`p = 1/2, q = 3, k = 3/2`, all by products and `sqrt`) and at
/// general ones (`powf`): within `1e-13` of the sum of the terms' magnitudes
/// (the header's law tolerance).
#[test]
fn aldana_lopez_fixed_pow_matches_powf_transcription() {
    for (p, q, k) in [(0.5, 3.0, 1.5), (0.3, 2.7, 1.2)] {
        let pa = AldanaLopezParams {
            alpha1: 4.0,
            beta1: 0.25,
            alpha2: 4.0,
            beta2: 0.25,
            p,
            q,
            k,
            tc1: 5.0,
            tc2: 5.0,
            l: 1.0,
        };
        let w = AldanaLopezLaw::<f64>::new(pa).unwrap();
        let (g1, g2) = (w.gamma1(), w.gamma2());
        for &z1 in &[-30.0f64, -1.0, -1e-6, 0.0, 2e-9, 0.4, 12.0] {
            for &z2 in &[-50.0f64, -0.3, 0.0, 1e-7, 0.9, 40.0] {
                for &kappa in &[1.0, 0.37, 25.0] {
                    let cs = 2.0 * g1 * g1 / 25.0;
                    let s = z2 + sig_ref(z2 * z2.abs() + cs * (4.0 * z1 + 0.25 * z1.powi(3)), 0.5);
                    let m = s.abs();
                    let reach = g2 / 5.0 * (4.0 * m.powf(p) + 0.25 * m.powf(q)).powf(k);
                    let rest = g1 * g1 / 50.0 * (4.0 + 0.75 * z1 * z1) + 1.0 / (kappa * kappa);
                    let want = -(reach + rest) * sign(s);
                    let z = SVector::from([z1, z2]);
                    assert!((w.sigma(&z) - s).abs() <= 1e-13 * (z2.abs() + s.abs() + 1.0));
                    let got = w.eval(&z, kappa);
                    assert!(
                        (got - want).abs() <= 1e-13 * (reach + rest),
                        "p {p} z = ({z1}, {z2}), kappa {kappa}: {got} vs {want}"
                    );
                }
            }
        }
    }
}

/// The Basin law's exponents `(n − n ε1)/(n − (i−1) ε1)` and
/// `(n + n ε2)/(n + (i−1) ε2)` for Ex:Basin1 (`n = 3`, `ε1 = 3/22`,
/// `ε2 = 1/6`), by hand: 19/22, 19/21, 19/20 and 7/6, 21/19, 21/20; and
/// the declared `T_BBF`.
#[test]
fn basin_exponents_and_declared_ubst() {
    let w = ptc_core::BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 3.0 / 22.0, 1.0 / 6.0).unwrap();
    assert_eq!(w.ubst_unscaled(), None);
    let (lo, hi) = w.exponents();
    let want_lo = [19.0 / 22.0, 19.0 / 21.0, 19.0 / 20.0];
    let want_hi = [7.0 / 6.0, 21.0 / 19.0, 21.0 / 20.0];
    for i in 0..3 {
        // two roundings of ε and three operations: 4 ulps
        assert!(
            (lo[i] - want_lo[i]).abs() <= 4.0 * f64::EPSILON,
            "{i}: {}",
            lo[i]
        );
        assert!(
            (hi[i] - want_hi[i]).abs() <= 4.0 * f64::EPSILON,
            "{i}: {}",
            hi[i]
        );
    }
    let w = w.with_ubst(578.38).unwrap();
    assert_eq!(w.ubst_unscaled(), Some(578.38));
}

/// `ρ` whose `ρⁿ` underflows to 0 (`1/ρ` finite) or overflows is out of
/// range, named; the smallest `ρ` with a normal `ρ³` is accepted.
#[test]
fn basin_rho_with_a_zero_or_infinite_power_is_rejected() {
    let law = || BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 3.0 / 22.0, 3.0 / 18.0).unwrap();
    for rho in [1e-200, 1e150] {
        match law().with_rho(rho) {
            Err(Error::OutOfRange { name, .. }) => assert_eq!(name, "rho"),
            other => panic!("rho = {rho:e}: {other:?}"),
        }
    }
    assert!(law().with_rho(1e-100).is_ok());
}

/// A controller without a window (the autonomous one) reports no switch
/// times: the simulators then place no stop.
#[test]
fn an_autonomous_controller_has_no_switch_times() {
    let ctrl = ptc_core::examples::basin_autonomous::<f64>().unwrap();
    assert_eq!(
        ptc_core::SwitchingController::switch_times(&ctrl),
        [None, None]
    );
}
