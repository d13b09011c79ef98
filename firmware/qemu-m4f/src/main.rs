//! The on-target correctness test: the paper's controllers in f32 in a sampled
//! closed loop, checked against the host's f32 run (bit for bit, ULP bound
//! below) and against the host's f64 run (tolerance below); then the implicit
//! discretization of the paper's three controllers (Ex:Polyakov with its
//! disturbance), checked bit for bit against the host's f32 run and for
//! convergence into a residual ball by `Tc`. Exits nonzero on any mismatch.
#![no_std]
#![no_main]

#[allow(dead_code)]
#[path = "common.rs"]
mod common;
#[path = "rt.rs"]
mod rt;

use common::*;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use ptc_core::{examples, Controller, Error, ImplicitController};

include!(concat!(env!("OUT_DIR"), "/expected.rs"));

/// Largest allowed distance, in units in the last place, between the target's
/// f32 values and the host's f32 values at the checkpoints. Measured: 0 (the
/// whole trajectories are bit-identical, checked by the checksum too).
const ULP_BOUND: u32 = 0;
/// Largest allowed `|f32 − f64| / scale` at the checkpoints before `k_break`,
/// where `scale` is the largest `|·|` of that quantity (u, or x_i) over those
/// checkpoints of the f64 run.
const F64_TOL: f64 = 1e-3;
/// Largest allowed relative error of the f32 law against the f64 law at the
/// same sample.
const LAW_TOL: f64 = 1e-3;

/// Distance in ULPs between two finite f32 (monotone integer mapping).
fn ulps(a: f32, b: f32) -> u32 {
    fn key(v: f32) -> u32 {
        let b = v.to_bits();
        if b & 0x8000_0000 != 0 {
            !b
        } else {
            b | 0x8000_0000
        }
    }
    key(a).abs_diff(key(b))
}

fn check<const N: usize, C: Controller<f32, N>>(
    name: &str,
    c: Result<C, Error>,
    x0s: &[[f64; N]; 3],
    tc: f64,
    exp: &[Expected<N>; 3],
) -> bool {
    let c = match c {
        Ok(c) => c,
        Err(e) => {
            hprintln!("FAIL {}: construction: {:?}", name, e);
            return false;
        }
    };
    let mut ok = true;
    for (r, (x0, e)) in x0s.iter().zip(exp.iter()).enumerate() {
        let mut max_ulp = 0u32;
        let mut got = [(0.0f32, [0.0f32; N]); NCP];
        let (sum, sum_k_break) = simulate(&c, *x0, tc, |j, u, x| got[j] = (u, *x));
        for ((gu, gx), (eu, ex)) in got.iter().zip(e.cp32.iter()) {
            max_ulp = max_ulp.max(ulps(*gu, *eu));
            for (g, v) in gx.iter().zip(ex.iter()) {
                max_ulp = max_ulp.max(ulps(*g, *v));
            }
        }
        // (a) The law itself, f32 on the target against f64 on the host at
        // the same samples (t, x): relative error of u (f64 clamped to the
        // f32 range, as the f32 law saturates there), at the samples where
        // the state and u are in f32's normal range (a subnormal has fewer
        // than 24 significant bits: no relative accuracy to check).
        let normal = |v: f64| v == 0.0 || v.abs() >= f64::from(f32::MIN_POSITIVE);
        let mut err_law = 0.0f64;
        let mut law_compared = 0usize;
        for ((gu, gx), u) in got.iter().zip(e.u64_at_x32.iter()) {
            let u = u.clamp(-f64::from(f32::MAX), f64::from(f32::MAX));
            if !(normal(u) && gx.iter().all(|v| normal(f64::from(*v)))) {
                continue;
            }
            law_compared += 1;
            let d = (f64::from(*gu) - u).abs();
            if d > 0.0 {
                err_law = err_law.max(d / u.abs().max(f64::from(f32::MIN_POSITIVE)));
            }
        }
        // (b) The closed loop, f32 on the target against the host's f64 run,
        // at the checkpoints before either run's k_break (where the sampled
        // loop still follows the continuous one), each quantity relative to
        // its largest |value| over those checkpoints.
        let k_break = sum_k_break.min(e.k_break64);
        let cps = checkpoints(tc);
        let mut su = 0.0f64;
        let mut sx = [0.0f64; N];
        let mut compared = 0usize;
        for ((u, x), &k) in e.cp64.iter().zip(cps.iter()) {
            if k < k_break {
                su = su.max(u.abs());
                for (s, v) in sx.iter_mut().zip(x.iter()) {
                    *s = s.max(v.abs());
                }
            }
        }
        let mut err = 0.0f64;
        for (((gu, gx), (u, x)), &k) in got.iter().zip(e.cp64.iter()).zip(cps.iter()) {
            if k >= k_break {
                continue;
            }
            compared += 1;
            if su > 0.0 {
                err = err.max((f64::from(*gu) - u).abs() / su);
            }
            for ((g, v), s) in gx.iter().zip(x.iter()).zip(sx.iter()) {
                if *s > 0.0 {
                    err = err.max((f64::from(*g) - v).abs() / s);
                }
            }
        }
        let sum_ok = sum == e.sum32;
        let pass = sum_ok
            && max_ulp <= ULP_BOUND
            && err_law <= LAW_TOL
            && err <= F64_TOL
            && err.is_finite();
        hprintln!(
            "{} {} x0#{}: f32 host/target {} (max {} ULP); law vs f64 {:.2e} at {} cps; loop vs f64 {:.2e} over {} cps (t < {})",
            if pass { "ok  " } else { "FAIL" },
            name,
            r,
            if sum_ok { "bit-identical" } else { "DIFFER" },
            max_ulp,
            err_law,
            law_compared,
            err,
            compared,
            k_break as f64 * H
        );
        ok &= pass;
    }
    ok
}

/// The residual ball of the implicit loop: `sup ‖x_k‖∞` over the samples in
/// `[Tc, Tc + AFTER)` must be at most `abs + rel · ‖x0‖∞`.
struct Ball {
    abs: f64,
    rel: f64,
}

/// Ex:Linear: the landing (the deadbeat row over the last samples before
/// `Tc`) puts the state on the origin at `Tc` up to the rounding of its
/// `n` steps, `~ n ε |Γ(h) u|` with `|u| ~ |x_3| / h`, proportional to
/// `x0` (the loop is linear): f64 `8.1e-20, 8.7e-19, 5.6e-17` from
/// `‖x0‖∞ = 50, 500, 5e4`; in f32 (`ε = 6e-8`) measured `1.5e-13 ‖x0‖∞`
/// to `1.8e-12 ‖x0‖∞`. The ball is `1e-10 ‖x0‖∞`, 55× the largest.
const BALL_LINEAR: Ball = Ball {
    abs: 0.0,
    rel: 1e-10,
};
/// Ex:Basin1: the state is below `1e-52` after `Tc` (docs/sampled.md,
/// f64); in f32 that is below the smallest normal (`1.2e-38`; f32
/// measured: below `3e-35`). The ball is `1e-6`, the
/// target for the undisturbed laws in docs/sampled.md.
const BALL_BASIN: Ball = Ball {
    abs: 1e-6,
    rel: 0.0,
};
/// Ex:Polyakov with `δ = sin(2πt/5)`: the implicit sliding mode leaves the
/// disturbance's variation over one period, `1.73e-6` in f64 from every
/// initial state (docs/sampled.md); f32 adds its rounding of the state and
/// of `sin(ω t)` (`6e-8` relative to `δ`, per period; f32 measured:
/// `1.728e-6`). The ball, `1e-4`, is 58× the f64 value and 100× below
/// docs/sampled.md's target `10 h = 1e-2`.
const BALL_POLYAKOV: Ball = Ball {
    abs: 1e-4,
    rel: 0.0,
};

/// The implicit sampled loop of `c` from each of `x0s`: bit-identical to
/// the host's f32 run (checksum over every `(u_k, x_k)`, the residual, the
/// law evaluations), and inside `ball` by `Tc`.
fn check_implicit<const N: usize, C: Controller<f32, N>>(
    name: &str,
    c: Result<ImplicitController<f32, N, C>, Error>,
    x0s: &[[f64; N]],
    tc: f64,
    ball: &Ball,
    disturb: impl Fn(f32, &mut [f32; N]) + Copy,
    exp: &[ImplicitExpected],
) -> bool {
    let c = match c {
        Ok(c) => c,
        Err(e) => {
            hprintln!("FAIL {}: construction: {:?}", name, e);
            return false;
        }
    };
    let mut ok = true;
    for (r, (x0, e)) in x0s.iter().zip(exp.iter()).enumerate() {
        let run = simulate_implicit(&c, *x0, tc, tc + AFTER, disturb);
        let same = run.sum == e.sum32
            && run.residual.to_bits() == e.residual32.to_bits()
            && run.peak.to_bits() == e.peak32.to_bits()
            && run.evaluations == e.evaluations32
            && run.max_evaluations == e.max_evaluations32;
        let x0n = x0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let radius = ball.abs + ball.rel * x0n;
        let inside = f64::from(run.residual) <= radius && e.residual64 <= radius;
        let pass = same && inside;
        hprintln!(
            "{} implicit {} x0#{}: f32 host/target {}; sup|x|inf [Tc, Tc+{}) = {:.3e} (f64 {:.3e}) <= {:.1e} {}; max|x|inf before Tc {:.3e}; law evaluations {:.1}/sample (max {})",
            if pass { "ok  " } else { "FAIL" },
            name,
            r,
            if same { "bit-identical" } else { "DIFFER" },
            AFTER,
            run.residual,
            e.residual64,
            radius,
            if inside { "inside" } else { "OUTSIDE" },
            run.peak,
            run.evaluations as f64 / ((tc + AFTER) / H),
            run.max_evaluations
        );
        ok &= pass;
    }
    ok
}

#[entry]
fn main() -> ! {
    hprintln!(
        "ptc-core closed-loop check: h = {} s, {} checkpoints/run, ULP bound {}, f64 tolerance {:e}",
        H,
        NCP,
        ULP_BOUND,
        F64_TOL
    );
    let mut ok = true;
    ok &= check(
        "linear n=3",
        examples::linear::<f32>(),
        &examples::LINEAR_X0,
        TC_LINEAR,
        &LINEAR3,
    );
    ok &= check(
        "linear n=2",
        linear2::<f32>(),
        &linear2_x0(),
        TC_LINEAR,
        &LINEAR2,
    );
    ok &= check(
        "basin  n=3",
        examples::basin::<f32>(),
        &examples::BASIN_X0,
        TC_BASIN,
        &BASIN,
    );
    ok &= check(
        "aldana n=2",
        examples::polyakov::<f32>(),
        &examples::POLYAKOV_X0,
        TC_POLYAKOV,
        &ALDANA,
    );
    let none = |_: f32, _: &mut [f32; 3]| {};
    ok &= check_implicit(
        "linear n=3",
        implicit(examples::linear::<f32>()),
        &examples::LINEAR_X0,
        TC_LINEAR,
        &BALL_LINEAR,
        none,
        &IMPLICIT_LINEAR,
    );
    ok &= check_implicit(
        "basin  n=3",
        implicit(examples::basin::<f32>()),
        &examples::BASIN_X0,
        TC_BASIN,
        &BALL_BASIN,
        none,
        &IMPLICIT_BASIN,
    );
    let sine = SineDisturbance::<f32>::polyakov();
    ok &= check_implicit(
        "aldana n=2 + sin",
        implicit(examples::polyakov::<f32>()),
        &examples::POLYAKOV_X0,
        TC_POLYAKOV,
        &BALL_POLYAKOV,
        |t, x| sine.apply(t, x),
        &IMPLICIT_POLYAKOV,
    );
    hprintln!("{}", if ok { "ALL PASSED" } else { "SOME FAILED" });
    rt::exit(ok)
}
