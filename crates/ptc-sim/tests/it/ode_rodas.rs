//! RODAS behind the integrator's interface: convergence orders in
//! fixed-step mode (4th order for the solution, with an analytic and with
//! a finite-difference Jacobian, autonomous and not; 3rd for the dense
//! output), stiff problems against a reference, hard stops and events.
//! (The step-size collapse before a singular gain is exercised on the
//! paper's Ex:Linear in `methods.rs`.)

use crate::common::{V1, V2, V3};
use nalgebra::SMatrix;
use ptc_sim::ode::{
    solve, Control, Crossing, DenseOrder, DenseOutput, Direction, Dopri5, Event, Method, OdeSystem,
    Options, Outcome, Output,
};

fn rodas<const N: usize>() -> Options<N> {
    Options::new().with_method(Method::Rodas)
}

fn orders(errs: &[f64]) -> Vec<f64> {
    errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// The harmonic oscillator `y₁' = y₂, y₂' = −y₁` with its Jacobian.
struct Oscillator;

impl OdeSystem<2> for Oscillator {
    fn rhs(&mut self, _t: f64, y: &V2) -> V2 {
        V2::new(y[1], -y[0])
    }
    fn jacobian(&mut self, _t: f64, _y: &V2) -> Option<SMatrix<f64, 2, 2>> {
        Some(SMatrix::<f64, 2, 2>::new(0.0, 1.0, -1.0, 0.0))
    }
}

fn oscillator_exact(t: f64) -> V2 {
    V2::new(t.cos(), -t.sin())
}

/// Fixed steps over `[0, 8π]` of the oscillator: the global error falls as
/// `h⁴`, with the system's Jacobian (7 evaluations per step: 5 stages,
/// `f(t_new, y_new)`, the difference in `t`) and with forward differences
/// (2 more per step, `N = 2`), whose `O(sqrt(ε))` error is far below the
/// truncation error here.
#[test]
fn fixed_step_global_error_is_fourth_order() {
    let t_end = 8.0 * std::f64::consts::PI;
    for analytic in [true, false] {
        let errs: Vec<f64> = [32usize, 64, 128, 256]
            .iter()
            .map(|&n| {
                let opts = rodas().with_fixed_step(t_end / n as f64);
                let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), opts).unwrap();
                assert_eq!(ode.method(), Method::Rodas);
                let out = if analytic {
                    ode.advance(&mut Oscillator, t_end, &mut [], |_| Control::Continue)
                } else {
                    let mut f = |_t: f64, y: &V2| V2::new(y[1], -y[0]);
                    ode.advance(&mut f, t_end, &mut [], |_| Control::Continue)
                };
                assert_eq!(out.unwrap(), Outcome::Finished);
                let s = ode.stats();
                assert_eq!(s.accepted, n);
                assert_eq!(s.jacobian_evals, n);
                assert_eq!(s.lu_decompositions, n);
                let per_step = if analytic { 7 } else { 9 };
                assert_eq!(s.rhs_evals, 1 + per_step * n);
                assert_eq!(s.jacobian_rhs_evals, (per_step - 6) * n);
                (ode.y() - oscillator_exact(t_end)).amax()
            })
            .collect();
        let p = orders(&errs);
        eprintln!("rodas oscillator (analytic J: {analytic}) errors {errs:?}, orders {p:.3?}");
        for q in &p {
            assert!((3.7..4.4).contains(q), "order {q}");
        }
    }
}

/// A non-autonomous problem, `y' = cos(t)·y`, `y = e^(sin t)`, on
/// `[0, 1]`: the `∂f/∂t` terms of the stages (here by a forward
/// difference) keep the 4th order (measured 4.05, 4.04, 4.15).
#[test]
fn fixed_step_order_non_autonomous() {
    let t_end = 1.0f64;
    let errs: Vec<f64> = [16usize, 32, 64, 128]
        .iter()
        .map(|&n| {
            let opts = rodas().with_fixed_step(t_end / n as f64);
            let mut ode = Dopri5::new(0.0, V1::new(1.0), opts).unwrap();
            let mut f = |t: f64, y: &V1| y * t.cos();
            ode.advance(&mut f, t_end, &mut [], |_| Control::Continue)
                .unwrap();
            (ode.y()[0] - t_end.sin().exp()).abs()
        })
        .collect();
    let p = orders(&errs);
    eprintln!("rodas y' = cos(t) y errors {errs:?}, orders {p:.3?}");
    for q in &p {
        assert!((3.8..4.4).contains(q), "order {q}");
    }
}

/// One step of size `h` of the oscillator: the interpolant's error at
/// `θ = 0.4` is `O(h⁴)` (order 3); it hits both ends exactly.
#[test]
fn dense_output_is_third_order() {
    let errs: Vec<f64> = [0.1, 0.05, 0.025, 0.0125]
        .iter()
        .map(|&h| {
            let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), rodas().with_fixed_step(h)).unwrap();
            let mut dense: Option<DenseOutput<2>> = None;
            ode.advance(&mut Oscillator, h, &mut [], |s| {
                dense = Some(*s.dense);
                Control::Continue
            })
            .unwrap();
            let d = dense.unwrap();
            assert_eq!(d.order(), DenseOrder::Rodas3);
            assert_eq!(d.eval(0.0), V2::new(1.0, 0.0));
            assert_eq!(d.eval(h), *ode.y());
            let tm = 0.4 * h;
            (d.eval(tm) - oscillator_exact(tm)).amax()
        })
        .collect();
    let p = orders(&errs);
    eprintln!("rodas dense errors {errs:?}, slopes {p:.3?}");
    for q in &p {
        assert!((3.6..4.4).contains(q), "dense slope {q}");
    }
}

/// Robertson's chemical kinetics (Hairer–Wanner II, §IV.1), stiff with
/// eigenvalues down to about −1e4 on `[0, 40]`, against a DOP853 run at
/// rtol 1e-12 (an explicit method, held to `h ≈ 3e-4` by stability, but
/// accurate): RODAS at rtol 1e-8 agrees to 1e-6 relative in every
/// component, for a small fraction of DOP853's evaluations at the same
/// tolerance. The conservation `y₁ + y₂ + y₃ = 1` holds to 1e-10 (every
/// Rosenbrock stage preserves linear invariants, up to the
/// forward-difference Jacobian's error).
#[test]
fn robertson_against_a_reference() {
    let mut f = |_t: f64, y: &V3| {
        V3::new(
            -0.04 * y[0] + 1e4 * y[1] * y[2],
            0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] * y[1],
            3e7 * y[1] * y[1],
        )
    };
    let y0 = V3::new(1.0, 0.0, 0.0);
    let t_end = 40.0;
    let run = |f: &mut dyn FnMut(f64, &V3) -> V3, m: Method, rtol: f64, atol: f64| {
        let opts = Options::new()
            .with_method(m)
            .with_rtol(rtol)
            .with_atol(atol)
            .with_max_steps(1_000_000);
        let mut sys = |t: f64, y: &V3| f(t, y);
        solve(&mut sys, 0.0, y0, t_end, opts, &mut [], Output::Steps).unwrap()
    };
    let reference = run(&mut f, Method::Dop853, 1e-12, 1e-16);
    let r = run(&mut f, Method::Rodas, 1e-8, 1e-12);
    let d8 = run(&mut f, Method::Dop853, 1e-8, 1e-12);
    let (want, got) = (*reference.y.last().unwrap(), *r.y.last().unwrap());
    eprintln!(
        "robertson t = 40: reference {want:?} ({} evals); rodas {got:?} ({} evals, {} Jacobians, {} rejected); dop853 at 1e-8: {} evals",
        reference.stats.rhs_evals, r.stats.rhs_evals, r.stats.jacobian_evals, r.stats.rejected, d8.stats.rhs_evals
    );
    for (g, w) in got.iter().zip(want.iter()) {
        assert!((g - w).abs() <= 1e-6 * w.abs(), "{g} vs {w}");
    }
    assert!((got.sum() - 1.0).abs() < 1e-10, "{}", got.sum());
    assert!(r.stats.rhs_evals * 20 < d8.stats.rhs_evals);
}

/// An L-stable method on `y' = λ(y − cos t) − sin t` with `λ = −1e6`
/// (solution `cos t` once the transient has died): steps far beyond the
/// explicit stability limit `|hλ| ≈ 3`, and the solution is accurate.
#[test]
fn very_stiff_linear_problem() {
    let lambda = -1e6;
    let mut f = |t: f64, y: &V1| V1::new(lambda * (y[0] - t.cos()) - t.sin());
    let opts = rodas().with_rtol(1e-8).with_atol(1e-10);
    let sol = solve(
        &mut f,
        0.0,
        V1::new(2.0),
        10.0,
        opts,
        &mut [],
        Output::Steps,
    )
    .unwrap();
    let y = sol.y.last().unwrap()[0];
    eprintln!(
        "stiff linear: y(10) = {y} vs {}, {} steps",
        10f64.cos(),
        sol.stats.accepted
    );
    assert!((y - 10f64.cos()).abs() < 1e-7);
    assert!(sol.stats.accepted < 2000, "{}", sol.stats.accepted);
}

/// Hard stops: the step ends bitwise at each stop, and the right-hand side
/// can change there (`y' = −y`, then `y' = −3y`); the new right-hand side
/// gets a new Jacobian.
#[test]
fn hard_stops_are_hit_exactly_and_the_rhs_can_switch() {
    let opts = rodas()
        .with_rtol(1e-10)
        .with_atol(1e-14)
        .with_stops(&[0.3, 0.7]);
    let mut ode = Dopri5::new(0.0, V1::new(1.0), opts).unwrap();
    let mut p1 = |_t: f64, y: &V1| -y;
    let out = ode.advance(&mut p1, 2.0, &mut [], |_| Control::Continue);
    assert_eq!(out.unwrap(), Outcome::Stop { index: 0, t: 0.3 });
    assert_eq!(ode.t(), 0.3);
    let mut p2 = |_t: f64, y: &V1| -3.0 * y;
    let out = ode.advance(&mut p2, 2.0, &mut [], |_| Control::Continue);
    assert_eq!(out.unwrap(), Outcome::Stop { index: 1, t: 0.7 });
    let out = ode.advance(&mut p2, 2.0, &mut [], |_| Control::Continue);
    assert_eq!(out.unwrap(), Outcome::Finished);
    assert_eq!(ode.t(), 2.0);
    let exact = (-0.3f64).exp() * (-3.0 * 1.7f64).exp();
    assert!(
        (ode.y()[0] - exact).abs() < 1e-9 * exact,
        "{} vs {exact}",
        ode.y()[0]
    );
    assert_eq!(ode.stats().starts, 3);
}

/// Events located on the interpolant: the zeros of `cos t` of the
/// oscillator, and a terminal event that ends the run at the first.
#[test]
fn events_on_the_interpolant() {
    let opts = rodas().with_rtol(1e-10).with_atol(1e-12);
    let mut zero = |_t: f64, y: &V2| y[0];
    let mut events = [Event::new(&mut zero, Direction::Both, false)];
    let sol = solve(
        &mut Oscillator,
        0.0,
        V2::new(1.0, 0.0),
        10.0,
        opts.clone(),
        &mut events,
        Output::Steps,
    )
    .unwrap();
    let pi = std::f64::consts::PI;
    let want = [0.5 * pi, 1.5 * pi, 2.5 * pi];
    assert_eq!(sol.events.len(), 3);
    // The global error of the run, not the interpolant's, bounds these.
    for (hit, w) in sol.events.iter().zip(want) {
        assert!((hit.t - w).abs() < 1e-8, "{} vs {w}", hit.t);
    }
    assert_eq!(sol.events[0].crossing, Crossing::Falling);
    let mut zero = |_t: f64, y: &V2| y[0];
    let mut events = [Event::new(&mut zero, Direction::Falling, true)];
    let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), opts).unwrap();
    let out = ode
        .advance(&mut Oscillator, 10.0, &mut events, |_| Control::Continue)
        .unwrap();
    let Outcome::TerminalEvent(hit) = out else {
        panic!("{out:?}");
    };
    assert!((hit.t - 0.5 * pi).abs() < 1e-8);
    assert_eq!(ode.t(), hit.t);
}
